//! Finding the Python venv that holds libsumo, and creating it when there is none.
//!
//! Search order (the first usable one wins):
//! 1. `GOALCOM_VENV`: an explicit choice. If it is set but unusable that is an error, not a
//!    silent fall-through (a typo must not be papered over by another venv).
//! 2. `VIRTUAL_ENV`: an active venv, if it has libsumo (an unrelated active venv is skipped).
//! 3. `<project root>/.venv`, created by [`locate_or_install`] when missing.
//!
//! The project root is the nearest directory, from the current directory upward, whose
//! `python/requirements.txt` names libsumo; failing that, the source tree the binary was built
//! from (`CARGO_MANIFEST_DIR` at compile time), if it still exists. `cargo run` and
//! `cargo test` therefore work from anywhere inside the checkout, and an installed binary
//! works inside the checkout or, while its source tree exists, anywhere.
//!
//! A venv is *usable* when `<venv>/<platlib>/libsumo` is a directory (platlib as the linked
//! interpreter's `sysconfig` spells it, e.g. `lib/python3.11/site-packages`) and it carries no
//! [`INCOMPLETE`] marker. Creation holds an exclusive lock on `<venv>.lock` (flock, released
//! when the process ends, however it ends), writes the marker first and removes it last, so a
//! venv whose creation failed or was interrupted never counts as usable; the next creator
//! removes it and starts again. The venv is built in place, not in a temporary directory that
//! is renamed afterwards, because venvs are not relocatable: pip's and sumo's launcher scripts
//! carry the absolute path of the venv's python in their `#!` line.
//!
//! Nothing here starts Python; `super::runtime` does.

use crate::error::{Error, Result};
use std::fs::{self, OpenOptions};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Instant;

/// The interpreter pyo3 links against (from `build.rs`); its `-m venv` creates the venv.
pub const PYTHON: &str = env!("GOALCOM_PYTHON");
/// That interpreter's `major.minor`, e.g. `3.11`.
pub const PYTHON_VERSION: &str = env!("GOALCOM_PY_VERSION");
/// The venv-relative site-packages of that interpreter, e.g. `lib/python3.11/site-packages`.
pub const PLATLIB: &str = env!("GOALCOM_PY_PLATLIB");
/// Marker file inside a venv that is being created; its presence makes the venv unusable.
pub const INCOMPLETE: &str = ".goalcom-incomplete";
/// The requirements file, relative to the project root.
pub const REQUIREMENTS: &str = "python/requirements.txt";

const CONTEXT: &str = "python runtime";

/// Where a venv was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The `GOALCOM_VENV` environment variable.
    GoalcomVenv,
    /// The active `VIRTUAL_ENV`.
    VirtualEnv,
    /// The project's `.venv`, already there.
    Project,
    /// The project's `.venv`, created by this call.
    Installed,
}

/// A usable venv: one whose site-packages has libsumo.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Venv {
    /// The venv's root directory.
    pub root: PathBuf,
    /// Where it was found.
    pub source: Source,
}

impl Venv {
    /// The venv's site-packages (platlib) directory.
    pub fn site_packages(&self) -> PathBuf {
        site_packages(&self.root)
    }

    /// The venv's Python interpreter (for scripts such as `python/plot.py`).
    pub fn python(&self) -> PathBuf {
        self.root.join("bin").join("python")
    }

    /// The venv's `sumo` launcher (from eclipse-sumo; a Python script that sets SUMO_HOME and
    /// runs the binary as its child).
    pub fn sumo_binary(&self) -> PathBuf {
        self.root.join("bin").join("sumo")
    }

    /// The eclipse-sumo wheel's SUMO_HOME (its `bin/`, `data/`), as the launcher sets it.
    pub fn sumo_home(&self) -> PathBuf {
        self.site_packages().join("sumo")
    }

    /// The `sumo` executable itself, without the launcher's Python start (run it with
    /// `SUMO_HOME` = [`Venv::sumo_home`]): bare SUMO, for benchmarks.
    pub fn sumo_executable(&self) -> PathBuf {
        self.sumo_home().join("bin").join("sumo")
    }
}

/// The site-packages (platlib) directory of the venv at `root`.
pub fn site_packages(root: &Path) -> PathBuf {
    root.join(PLATLIB)
}

/// Whether the venv at `root` has libsumo and is not half-created.
pub fn is_usable(root: &Path) -> bool {
    site_packages(root).join("libsumo").is_dir() && !root.join(INCOMPLETE).exists()
}

/// What the search looks at. [`Search::from_env`] fills it from the process; tests build it.
#[derive(Debug, Clone, Default)]
pub struct Search {
    /// `GOALCOM_VENV` (unset or empty: `None`).
    pub goalcom_venv: Option<PathBuf>,
    /// `VIRTUAL_ENV` (unset or empty: `None`).
    pub virtual_env: Option<PathBuf>,
    /// The project root (see the module docs), where `.venv` lives.
    pub project_root: Option<PathBuf>,
}

impl Search {
    /// The search as this process sees it: environment and current directory.
    pub fn from_env() -> Search {
        let var = |name: &str| {
            std::env::var_os(name)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from)
        };
        let cwd = std::env::current_dir().ok();
        Search {
            goalcom_venv: var("GOALCOM_VENV"),
            virtual_env: var("VIRTUAL_ENV"),
            project_root: cwd.as_deref().and_then(find_project_root),
        }
    }
}

/// Whether `dir/python/requirements.txt` exists and names libsumo.
fn is_project_root(dir: &Path) -> bool {
    fs::read_to_string(dir.join(REQUIREMENTS)).is_ok_and(|text| {
        text.lines()
            .any(|l| l.trim_start().to_ascii_lowercase().starts_with("libsumo"))
    })
}

/// The nearest project root at or above `start`, else the compile-time source tree.
pub fn find_project_root(start: &Path) -> Option<PathBuf> {
    if let Some(dir) = start.ancestors().find(|d| is_project_root(d)) {
        return Some(dir.to_path_buf());
    }
    let built_from = Path::new(env!("CARGO_MANIFEST_DIR"));
    is_project_root(built_from).then(|| built_from.to_path_buf())
}

/// The first usable venv in search order, or `None` if the project's `.venv` must be created.
/// Errors if `GOALCOM_VENV` is set but unusable.
pub fn locate(search: &Search) -> Result<Option<Venv>> {
    if let Some(root) = &search.goalcom_venv {
        if !is_usable(root) {
            return Err(Error::input(
                "GOALCOM_VENV",
                format!(
                    "{} has no libsumo ({} missing{}); unset it to use the project's .venv",
                    root.display(),
                    site_packages(root).join("libsumo").display(),
                    if root.join(INCOMPLETE).exists() {
                        ", or its creation did not finish"
                    } else {
                        ""
                    }
                ),
            ));
        }
        return Ok(Some(Venv {
            root: root.clone(),
            source: Source::GoalcomVenv,
        }));
    }
    if let Some(root) = search.virtual_env.as_ref().filter(|r| is_usable(r)) {
        return Ok(Some(Venv {
            root: root.clone(),
            source: Source::VirtualEnv,
        }));
    }
    if let Some(root) = &search.project_root {
        let venv = root.join(".venv");
        if is_usable(&venv) {
            return Ok(Some(Venv {
                root: venv,
                source: Source::Project,
            }));
        }
    }
    Ok(None)
}

/// [`locate`], and if nothing is found, creates `<project root>/.venv` with [`PYTHON`] and
/// installs `python/requirements.txt` into it (one line on stderr before, one after).
pub fn locate_or_install(search: &Search) -> Result<Venv> {
    if let Some(venv) = locate(search)? {
        return Ok(venv);
    }
    let Some(project) = &search.project_root else {
        return Err(Error::sumo(
            CONTEXT,
            format!(
                "no venv with libsumo (GOALCOM_VENV and VIRTUAL_ENV unset or without libsumo) \
                 and no project root to create .venv in (no {REQUIREMENTS} naming libsumo in \
                 the current directory or its parents, nor in {}); run inside the goalcom \
                 checkout or set GOALCOM_VENV",
                env!("CARGO_MANIFEST_DIR")
            ),
        ));
    };
    let root = project.join(".venv");
    let requirements = project.join(REQUIREMENTS);
    let installed = ensure_venv(&root, |venv| install(venv, &requirements))?;
    Ok(Venv {
        root,
        source: if installed {
            Source::Installed
        } else {
            Source::Project
        },
    })
}

/// The lock file that serialises creation of the venv at `root`: `<root>.lock` beside it.
pub fn lock_path(root: &Path) -> PathBuf {
    let mut name = root.file_name().unwrap_or_default().to_os_string();
    name.push(".lock");
    root.with_file_name(name)
}

/// Makes the venv at `root` usable, running `install` at most once across threads and
/// processes. Returns whether this call ran `install`.
///
/// Under an exclusive lock on [`lock_path`]: if another creator finished meanwhile, nothing is
/// done; a venv left half-created by a failed or killed creator (it has the [`INCOMPLETE`]
/// marker) is removed; a directory that is not ours and has no libsumo is an error (it is not
/// deleted). Then the directory is created with the marker, `install` fills it, and the marker
/// is removed only if `install` succeeded and libsumo is there. On failure the directory is
/// removed again.
pub fn ensure_venv<F>(root: &Path, install: F) -> Result<bool>
where
    F: FnOnce(&Path) -> Result<()>,
{
    if is_usable(root) {
        return Ok(false);
    }
    if let Some(parent) = root.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    }
    let lock_file = lock_path(root);
    let lock = OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&lock_file)
        .map_err(|e| Error::io(&lock_file, e))?;
    lock.lock().map_err(|e| Error::io(&lock_file, e))?;
    // From here on we are the only creator; the lock is released when `lock` is dropped.
    if is_usable(root) {
        return Ok(false);
    }
    let marker = root.join(INCOMPLETE);
    if root.exists() {
        if marker.exists() {
            fs::remove_dir_all(root).map_err(|e| Error::io(root, e))?;
        } else {
            return Err(Error::sumo(
                CONTEXT,
                format!(
                    "{} exists but has no libsumo ({} missing); install into it with \
                     `{}/bin/pip install -r {REQUIREMENTS}` or remove it",
                    root.display(),
                    site_packages(root).join("libsumo").display(),
                    root.display()
                ),
            ));
        }
    }
    fs::create_dir_all(root).map_err(|e| Error::io(root, e))?;
    fs::write(
        &marker,
        "goalcom is creating this venv; it is unusable while this file exists\n",
    )
    .map_err(|e| Error::io(&marker, e))?;
    let result = install(root).and_then(|()| {
        if site_packages(root).join("libsumo").is_dir() {
            fs::remove_file(&marker).map_err(|e| Error::io(&marker, e))
        } else {
            Err(Error::sumo(
                CONTEXT,
                format!(
                    "installing into {} finished but {} is missing",
                    root.display(),
                    site_packages(root).join("libsumo").display()
                ),
            ))
        }
    });
    if result.is_err() {
        // Best effort: even if removal fails, the marker keeps the venv unusable.
        let _ = fs::remove_dir_all(root);
    }
    drop(lock);
    result.map(|()| true)
}

/// Fails with `<what> (<who><exit status>; <last stderr line>)` unless `out` succeeded.
fn succeeded(out: &Output, who: &str, what: impl FnOnce() -> String) -> Result<()> {
    if out.status.success() {
        return Ok(());
    }
    Err(Error::sumo(
        CONTEXT,
        format!(
            "{} ({who}{}; {})",
            what(),
            out.status,
            last_line(&out.stderr)
        ),
    ))
}

/// The last non-empty line of a child's output.
fn last_line(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes)
        .lines()
        .map(str::trim)
        .rfind(|l| !l.is_empty())
        .unwrap_or("no output")
        .to_string()
}

/// Creates a venv at `root` with [`PYTHON`] and pip-installs `requirements` into it.
fn install(root: &Path, requirements: &Path) -> Result<()> {
    let started = Instant::now();
    eprintln!(
        "goalcom: no Python venv with libsumo found; creating {} with {PYTHON} and installing {} \
         (downloads about 280 MB, about 1 GB on disk; 20–40 s)",
        root.display(),
        requirements.display()
    );
    let out = Command::new(PYTHON)
        .args(["-m", "venv"])
        .arg(root)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| {
            Error::sumo(
                CONTEXT,
                format!(
                    "cannot run {PYTHON}, the Python goalcom was built against ({e}); reinstall \
                     it, or rebuild goalcom with PYO3_PYTHON=<python3>, or set GOALCOM_VENV to a \
                     venv with libsumo"
                ),
            )
        })?;
    succeeded(&out, "", || {
        format!(
            "could not create {} with `{PYTHON} -m venv`",
            root.display()
        )
    })?;
    let pip = root.join("bin").join("pip");
    let out = Command::new(&pip)
        .args(["install", "--disable-pip-version-check", "-r"])
        .arg(requirements)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| Error::sumo(CONTEXT, format!("cannot run {} ({e})", pip.display())))?;
    succeeded(&out, "pip ", || {
        format!(
            "could not install {} into {}",
            requirements.display(),
            root.display()
        )
    })?;
    eprintln!(
        "goalcom: installed {} into {} in {:.0} s",
        requirements.display(),
        root.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::{Arc, Barrier};
    use std::time::Duration;

    /// A fake install: what a real one leaves behind that `is_usable` looks at.
    fn fake_install(root: &Path) -> Result<()> {
        fs::create_dir_all(site_packages(root).join("libsumo")).map_err(|e| Error::io(root, e))
    }

    #[test]
    fn concurrent_first_use_installs_once() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join(".venv");
        let runs = Arc::new(AtomicUsize::new(0));
        let barrier = Arc::new(Barrier::new(4));
        let handles: Vec<_> = (0..4)
            .map(|_| {
                let (root, runs, barrier) = (root.clone(), runs.clone(), barrier.clone());
                std::thread::spawn(move || {
                    barrier.wait();
                    ensure_venv(&root, |r| {
                        runs.fetch_add(1, Ordering::SeqCst);
                        // While we install, the others must wait, not use a half venv.
                        fake_install(r)?;
                        std::thread::sleep(Duration::from_millis(200));
                        assert!(!is_usable(r), "a venv under construction counted as usable");
                        Ok(())
                    })
                    .unwrap()
                })
            })
            .collect();
        let installed: Vec<bool> = handles.into_iter().map(|h| h.join().unwrap()).collect();
        assert_eq!(runs.load(Ordering::SeqCst), 1);
        assert_eq!(installed.iter().filter(|&&i| i).count(), 1);
        assert!(is_usable(&root));
        assert!(lock_path(&root).exists());
    }

    #[test]
    fn failed_install_leaves_nothing_usable_and_is_retried() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join(".venv");
        let err = ensure_venv(&root, |r| {
            fake_install(r)?; // half done: libsumo is there, but the install then fails
            Err(Error::sumo(CONTEXT, "pip exited with exit status: 1"))
        })
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "python runtime: pip exited with exit status: 1"
        );
        assert!(!is_usable(&root));
        assert!(!root.exists());
        assert!(ensure_venv(&root, fake_install).unwrap());
        assert!(is_usable(&root));
        assert!(!ensure_venv(&root, |_| panic!("must not reinstall")).unwrap());
    }

    #[test]
    fn interrupted_install_is_removed_and_redone() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join(".venv");
        // What a killed creator leaves: libsumo partly there, marker still present.
        fake_install(&root).unwrap();
        fs::write(root.join(INCOMPLETE), "").unwrap();
        fs::write(root.join("leftover"), "").unwrap();
        assert!(!is_usable(&root));
        assert!(ensure_venv(&root, fake_install).unwrap());
        assert!(is_usable(&root));
        assert!(!root.join("leftover").exists());
    }

    #[test]
    fn foreign_directory_without_libsumo_is_an_error_and_kept() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join(".venv");
        fs::create_dir_all(root.join("bin")).unwrap();
        let err = ensure_venv(&root, |_| panic!("must not install")).unwrap_err();
        let msg = err.to_string();
        assert!(msg.starts_with("python runtime: "), "{msg}");
        assert!(msg.contains("exists but has no libsumo"), "{msg}");
        assert!(root.join("bin").exists());
    }

    #[test]
    fn search_order() {
        let dir = tempfile::tempdir().unwrap();
        let make = |name: &str| {
            let root = dir.path().join(name);
            fake_install(&root).unwrap();
            root
        };
        let (explicit, active) = (make("explicit"), make("active"));
        let project = dir.path().join("project");
        make("project/.venv");
        let bare = dir.path().join("bare");
        fs::create_dir_all(&bare).unwrap();
        let search = |g: Option<&PathBuf>, v: Option<&PathBuf>| Search {
            goalcom_venv: g.cloned(),
            virtual_env: v.cloned(),
            project_root: Some(project.clone()),
        };
        let found = |s: &Search| locate(s).unwrap().map(|v| (v.root, v.source));
        assert_eq!(
            found(&search(Some(&explicit), Some(&active))),
            Some((explicit.clone(), Source::GoalcomVenv))
        );
        assert_eq!(
            found(&search(None, Some(&active))),
            Some((active.clone(), Source::VirtualEnv))
        );
        assert_eq!(
            found(&search(None, Some(&bare))),
            Some((project.join(".venv"), Source::Project))
        );
        let err = locate(&search(Some(&bare), Some(&active))).unwrap_err();
        assert!(err.to_string().starts_with("GOALCOM_VENV: "), "{err}");
        let nothing = Search {
            project_root: Some(bare.clone()),
            ..Search::default()
        };
        assert_eq!(found(&nothing), None);
        let err = locate_or_install(&Search::default()).unwrap_err();
        assert!(err.to_string().contains("no project root"), "{err}");
    }

    #[test]
    fn project_root_is_found_upward_and_must_name_libsumo() {
        let dir = tempfile::tempdir().unwrap();
        let deep = dir.path().join("a/b/c");
        fs::create_dir_all(&deep).unwrap();
        fs::create_dir_all(dir.path().join("a/python")).unwrap();
        fs::write(dir.path().join("a/python/requirements.txt"), "numpy\n").unwrap();
        // Not ours (no libsumo): falls through to the compile-time source tree.
        assert_eq!(
            find_project_root(&deep),
            Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")))
        );
        fs::write(
            dir.path().join("a/python/requirements.txt"),
            "# x\nlibsumo==1.28.0\n",
        )
        .unwrap();
        assert_eq!(find_project_root(&deep), Some(dir.path().join("a")));
    }

    #[test]
    fn build_time_python_facts_are_consistent() {
        assert!(
            PLATLIB.contains(&format!("python{PYTHON_VERSION}")),
            "{PLATLIB}"
        );
        assert!(Path::new(PYTHON).is_absolute(), "{PYTHON}");
    }
}
