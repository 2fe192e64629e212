//! `goalcom doctor`: checks what the co-simulation needs and says, for each missing piece,
//! what to install. Every check runs the venv's own programs as child processes, so a broken
//! piece is reported, never fatal to the doctor itself.

use super::report::Report;
use crate::error::Result;
use crate::sumo::bridge::display_available;
use crate::sumo::venv::{self, Search, Venv};
use std::fmt;
use std::path::{Path, PathBuf};
use std::process::Command;

/// `goalcom doctor`.
#[derive(clap::Args)]
pub struct DoctorArgs {}

impl DoctorArgs {
    /// Runs every check.
    pub fn run(self) -> Result<Doctor> {
        Ok(Doctor::examine())
    }
}

/// One check: what it looked at, what it found, and what to do if it failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// What was checked.
    pub name: &'static str,
    /// Passed.
    pub ok: bool,
    /// Needed by every co-simulation (a failed optional check, such as a display, is a note).
    pub required: bool,
    /// What was found.
    pub found: String,
    /// What to do when it failed.
    pub fix: String,
}

impl Check {
    fn new(
        name: &'static str,
        required: bool,
        result: std::result::Result<String, (String, String)>,
    ) -> Check {
        let (ok, found, fix) = match result {
            Ok(found) => (true, found, String::new()),
            Err((found, fix)) => (false, found, fix),
        };
        Check {
            name,
            ok,
            required,
            found,
            fix,
        }
    }
}

/// The doctor's findings.
pub struct Doctor {
    /// Every check, in the order a co-simulation needs them.
    pub checks: Vec<Check>,
}

/// The Debian/Ubuntu package of a shared library the PyPI libsumo wheel does not bundle.
pub fn debian_package(library: &str) -> Option<&'static str> {
    const PACKAGES: [(&str, &str); 12] = [
        ("libGL.so", "libgl1"),
        ("libGLX.so", "libglx0"),
        ("libGLdispatch.so", "libglvnd0"),
        ("libX11.so", "libx11-6"),
        ("libXext.so", "libxext6"),
        ("libXrender.so", "libxrender1"),
        ("libxcb.so", "libxcb1"),
        ("libXau.so", "libxau6"),
        ("libXdmcp.so", "libxdmcp6"),
        ("libXft.so", "libxft2"),
        ("libfontconfig.so", "libfontconfig1"),
        ("libXcursor.so", "libxcursor1"),
    ];
    PACKAGES
        .iter()
        .find(|(lib, _)| library.starts_with(lib))
        .map(|(_, pkg)| *pkg)
}

/// The libraries `ldd` reports as "not found".
pub fn missing_libraries(ldd_output: &str) -> Vec<String> {
    ldd_output
        .lines()
        .filter(|l| l.contains("not found"))
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .collect()
}

/// Runs `program args…`; its stdout, or its last stderr line as the error.
fn output(program: &Path, args: &[&str]) -> std::result::Result<String, String> {
    let out = Command::new(program)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", program.display()))?;
    if out.status.success() {
        return Ok(String::from_utf8_lossy(&out.stdout).trim().to_string());
    }
    let err = String::from_utf8_lossy(&out.stderr);
    Err(err.lines().last().unwrap_or("failed").trim().to_string())
}

/// The pinned `name==version` lines of a requirements file.
fn pins(path: &Path) -> Vec<(String, String)> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.split('#').next()?.trim().split_once("=="))
        .map(|(n, v)| (n.trim().to_string(), v.trim().to_string()))
        .collect()
}

impl Doctor {
    /// Runs every check.
    pub fn examine() -> Doctor {
        let mut checks = vec![interpreter()];
        let located = venv::locate(&Search::from_env());
        let venv = match located {
            Ok(Some(v)) => {
                checks.push(Check::new("venv", true, Ok(v.root.display().to_string())));
                Some(v)
            }
            Ok(None) => {
                let fix = "run any SUMO command (e.g. `goalcom demo`): it creates .venv from python/requirements.txt; or set GOALCOM_VENV".to_string();
                checks.push(Check::new("venv", true, Err(("none found".into(), fix))));
                None
            }
            Err(e) => {
                let fix = "unset GOALCOM_VENV or point it at a usable venv".to_string();
                checks.push(Check::new("venv", true, Err((e.to_string(), fix))));
                None
            }
        };
        if let Some(v) = &venv {
            checks.extend(venv_checks(v));
        }
        checks.push(display());
        Doctor { checks }
    }
}

fn interpreter() -> Check {
    let python = PathBuf::from(venv::PYTHON);
    let result = match output(&python, &["-c", "import sys; print('%d.%d' % sys.version_info[:2])"]) {
        Ok(v) if v == venv::PYTHON_VERSION => Ok(format!("{} ({v})", python.display())),
        Ok(v) => Err((
            format!("{} is Python {v}, goalcom was built against {}", python.display(), venv::PYTHON_VERSION),
            "rebuild goalcom (cargo build --release) with the interpreter you want, or restore the old one".into(),
        )),
        Err(e) => Err((
            e,
            format!("install Python {} at {} (goalcom links its libpython), or rebuild goalcom", venv::PYTHON_VERSION, python.display()),
        )),
    };
    Check::new("python", true, result)
}

/// The venv's packages, `import libsumo`, its system libraries, and SUMO's programs.
fn venv_checks(v: &Venv) -> Vec<Check> {
    let python = v.python();
    let requirements = venv::find_project_root(&v.root)
        .unwrap_or_else(|| v.root.clone())
        .join(venv::REQUIREMENTS);
    let mut checks = Vec::new();
    for (name, pinned) in pins(&requirements) {
        let code = format!("import importlib.metadata as m; print(m.version({name:?}))");
        let result = match output(&python, &["-c", &code]) {
            Ok(found) if found == pinned => Ok(format!("{name} {found}")),
            Ok(found) => Err((
                format!("{name} {found}, pinned {pinned}"),
                format!("{} -m pip install {name}=={pinned}", python.display()),
            )),
            Err(_) => Err((
                format!("{name} not installed"),
                format!(
                    "{} -m pip install -r {}",
                    python.display(),
                    requirements.display()
                ),
            )),
        };
        checks.push(Check::new("package", true, result));
    }
    checks.push(libraries(v));
    let import = output(&python, &["-c", "import libsumo; print(libsumo.__file__)"]);
    checks.push(Check::new(
        "import libsumo",
        true,
        import.map_err(|e| (e, "see the system libraries above; then reinstall the venv (delete it and run goalcom demo)".into())),
    ));
    for (name, binary, required) in [("sumo", "sumo", true), ("sumo-gui", "sumo-gui", false)] {
        let path = v.root.join("bin").join(binary);
        let result = match output(&path, &["--version"]) {
            Ok(text) => Ok(text.lines().next().unwrap_or_default().to_string()),
            Err(e) => Err((
                e,
                format!(
                    "{} -m pip install eclipse-sumo (pinned in {})",
                    python.display(),
                    requirements.display()
                ),
            )),
        };
        checks.push(Check::new(name, required, result));
    }
    checks
}

/// The shared libraries `_libsumo*.so` needs that this machine lacks (`ldd`).
fn libraries(v: &Venv) -> Check {
    let dir = v.site_packages().join("libsumo");
    let so = std::fs::read_dir(&dir).ok().and_then(|entries| {
        entries.flatten().map(|e| e.path()).find(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("_libsumo"))
        })
    });
    let Some(so) = so else {
        return Check::new(
            "system libraries",
            true,
            Err((
                format!("no _libsumo*.so in {}", dir.display()),
                "reinstall libsumo in the venv".into(),
            )),
        );
    };
    let result = match output(Path::new("ldd"), &[&so.to_string_lossy()]) {
        Ok(text) => {
            let missing = missing_libraries(&text);
            if missing.is_empty() {
                Ok(format!("every library of {} is found", so.display()))
            } else {
                let mut pkgs: Vec<&str> =
                    missing.iter().filter_map(|l| debian_package(l)).collect();
                pkgs.dedup();
                let unknown: Vec<&String> = missing
                    .iter()
                    .filter(|l| debian_package(l).is_none())
                    .collect();
                let mut fix = format!("apt install {}", pkgs.join(" "));
                if !unknown.is_empty() {
                    fix.push_str(&format!(
                        "; find the others with `apt-file search` ({unknown:?})"
                    ));
                }
                Err((format!("missing {}", missing.join(", ")), fix))
            }
        }
        Err(e) => Err((e, "install ldd (Debian: libc-bin)".into())),
    };
    Check::new("system libraries", true, result)
}

fn display() -> Check {
    let result = if display_available() {
        Ok("DISPLAY or WAYLAND_DISPLAY is set (goalcom sumo --gui can open sumo-gui)".to_string())
    } else {
        Err((
            "no DISPLAY or WAYLAND_DISPLAY: --gui is unavailable".to_string(),
            "run on a desktop, or under Xvfb: apt install xvfb; xvfb-run goalcom sumo --gui …"
                .to_string(),
        ))
    };
    Check::new("display", false, result)
}

impl fmt::Display for Doctor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in &self.checks {
            let mark = match (c.ok, c.required) {
                (true, _) => "ok     ",
                (false, true) => "MISSING",
                (false, false) => "note   ",
            };
            writeln!(f, "{mark} {:<17} {}", c.name, c.found)?;
            if !c.ok {
                writeln!(f, "        {:<17} → {}", "", c.fix)?;
            }
        }
        let missing = self.checks.iter().filter(|c| c.required && !c.ok).count();
        match missing {
            0 => writeln!(f, "everything the co-simulation needs is here"),
            n => writeln!(f, "{n} required piece(s) missing: see → above"),
        }
    }
}

impl Report for Doctor {
    fn failure(&self) -> Option<String> {
        let missing: Vec<&str> = self
            .checks
            .iter()
            .filter(|c| c.required && !c.ok)
            .map(|c| c.name)
            .collect();
        (!missing.is_empty()).then(|| format!("doctor: missing {}", missing.join(", ")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ldd_lines_name_the_missing_libraries_and_their_packages() {
        let ldd = "\tlinux-vdso.so.1 (0x00007ffd)\n\tlibGL.so.1 => not found\n\tlibX11.so.6 => not found\n\tlibm.so.6 => /lib/x86_64-linux-gnu/libm.so.6 (0x7f)\n\tlibfoo.so.3 => not found\n";
        let missing = missing_libraries(ldd);
        assert_eq!(missing, ["libGL.so.1", "libX11.so.6", "libfoo.so.3"]);
        let pkgs: Vec<_> = missing.iter().map(|l| debian_package(l)).collect();
        assert_eq!(pkgs, [Some("libgl1"), Some("libx11-6"), None]);
    }

    #[test]
    fn pins_are_read_from_requirement_lines() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("r.txt");
        std::fs::write(
            &f,
            "# comment\nlibsumo==1.28.0\n  traci == 1.28.0  # helper\nnumpy>=2\n",
        )
        .unwrap();
        assert_eq!(
            pins(&f),
            [
                ("libsumo".into(), "1.28.0".into()),
                ("traci".into(), "1.28.0".into())
            ]
        );
    }
}
