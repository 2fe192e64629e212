//! An output folder built aside and moved into place whole: the sweeps write into a
//! [`Staging`] folder (a `tempfile` directory next to the destination, in its parent), and
//! [`Staging::commit`] renames each entry into the destination, replacing entries of the same
//! name and keeping the others. Until then the destination is untouched; a staging folder
//! that is not committed is removed, with the destination's parents that were created for it
//! (if they are left empty).

use crate::error::{Error, Result};
use std::fs;
use std::path::{Path, PathBuf};
use tempfile::TempDir;

/// A folder whose entries become those of `out` on [`Staging::commit`].
pub struct Staging {
    /// `None` once committed.
    dir: Option<TempDir>,
    out: PathBuf,
    /// The parents of `out` that did not exist, innermost first.
    created: Vec<PathBuf>,
}

/// Removes `path`, a folder or a file, if it exists.
fn remove(path: &Path) -> Result<()> {
    let gone = if path.is_dir() {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    };
    match gone {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(path, e)),
        _ => Ok(()),
    }
}

impl Staging {
    /// A staging folder for `out`, in `out`'s parent (created if needed).
    pub fn new(out: &Path) -> Result<Staging> {
        let parent = match out.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let created: Vec<PathBuf> = parent
            .ancestors()
            .take_while(|p| !p.as_os_str().is_empty() && !p.exists())
            .map(Path::to_path_buf)
            .collect();
        crate::io::ensure_dir(parent)?;
        let name = out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let mut staging = Staging {
            dir: None,
            out: out.to_path_buf(),
            created,
        };
        let dir = tempfile::Builder::new()
            .prefix(&format!(".{name}.staging-"))
            .tempdir_in(parent)
            .map_err(|e| Error::io(parent, e))?;
        staging.dir = Some(dir);
        Ok(staging)
    }

    /// The folder to write into.
    pub fn path(&self) -> &Path {
        self.dir.as_ref().map_or(self.out.as_path(), TempDir::path)
    }

    /// Moves every entry of the staging folder into `out` (created if needed), in name order,
    /// replacing entries of the same name.
    pub fn commit(mut self) -> Result<()> {
        let Some(dir) = self.dir.take() else {
            return Ok(());
        };
        let from = dir.path();
        crate::io::ensure_dir(&self.out)?;
        let mut names: Vec<_> = fs::read_dir(from)
            .and_then(|entries| entries.map(|e| e.map(|e| e.file_name())).collect())
            .map_err(|e| Error::io(from, e))?;
        names.sort();
        for name in names {
            let to = self.out.join(&name);
            remove(&to)?;
            fs::rename(from.join(&name), &to).map_err(|e| Error::io(&to, e))?;
        }
        dir.close().map_err(|e| Error::io(&self.out, e))?;
        self.created.clear();
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if let Some(dir) = self.dir.take() {
            let _ = dir.close();
        }
        // Empty after a commit.
        for d in &self.created {
            let _ = fs::remove_dir(d); // only if empty
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    }

    #[test]
    fn commit_replaces_what_it_wrote_and_keeps_the_rest() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("out");
        fs::create_dir(&out).unwrap();
        fs::write(out.join("mine.txt"), "kept").unwrap();
        fs::write(out.join("a.csv"), "old").unwrap();
        let s = Staging::new(&out).unwrap();
        assert!(s.path().starts_with(root.path()) && !s.path().starts_with(&out));
        fs::write(s.path().join("a.csv"), "new").unwrap();
        fs::create_dir(s.path().join("sub")).unwrap();
        s.commit().unwrap();
        assert_eq!(names(&out), ["a.csv", "mine.txt", "sub"]);
        assert_eq!(fs::read_to_string(out.join("a.csv")).unwrap(), "new");
        assert_eq!(names(root.path()), ["out"], "the staging folder is left");
    }

    #[test]
    fn a_dropped_staging_leaves_nothing_it_made() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("new/deeper/out");
        let s = Staging::new(&out).unwrap();
        fs::write(s.path().join("a.csv"), "x").unwrap();
        drop(s);
        assert!(names(root.path()).is_empty(), "{:?}", names(root.path()));
    }
}
