//! Exclusive locks between goalcom processes run side by side: a lock is a file (for example
//! `DIR/batch.lock`, `DIR/.summary.csv.lock`) locked with the operating system's advisory file
//! lock (`flock` on Unix, through the standard library's `File::lock`), which the kernel
//! releases when its holder ends, even by `kill -9`.
//!
//! The holder writes its pid into the file and removes the file when it lets go, so a folder
//! keeps no lock file after a clean run. Removing a lock file is safe because a taker checks,
//! once it holds the lock, that the path still names the file it locked (and starts again if
//! not). A lock file that is still there with a pid in it when a taker gets the lock was left
//! by a holder that ended without letting go (killed): [`FileLock::stale`] names it.

use crate::error::{Error, Result};
use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

/// What to do when another process holds the lock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wait {
    /// Wait for it (the caller is told once who holds it).
    Block,
    /// Give up at once: [`FileLock::take`] returns [`Taken::Busy`].
    Fail,
}

/// What [`FileLock::take`] got.
pub enum Taken {
    /// The lock, held until it is dropped.
    Held(FileLock),
    /// Another process holds it (with [`Wait::Fail`]); its pid if it has written it yet.
    Busy(Option<u32>),
}

/// A held lock; dropping it removes the lock file and lets go.
#[derive(Debug)]
pub struct FileLock {
    path: PathBuf,
    file: Option<File>,
    stale: Option<u32>,
}

/// The pid written in a lock file, if any.
fn pid_in(file: &mut File) -> Option<u32> {
    let mut text = String::new();
    file.seek(SeekFrom::Start(0)).ok()?;
    file.read_to_string(&mut text).ok()?;
    text.trim().parse().ok()
}

/// Whether `path` still names `file` (the same device and inode).
fn still_named(file: &File, path: &Path) -> std::io::Result<bool> {
    let held = file.metadata()?;
    match fs::metadata(path) {
        Ok(named) => Ok(named.dev() == held.dev() && named.ino() == held.ino()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
        Err(e) => Err(e),
    }
}

/// The lock file that guards `path`: `.NAME.lock` beside it.
pub fn beside(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.lock"))
}

impl FileLock {
    /// Takes the lock `path` (creating the file), waiting for its holder; `waiting` is called
    /// once, with the holder's pid if known, before the first wait.
    pub fn take(path: &Path, wait: Wait, mut waiting: impl FnMut(Option<u32>)) -> Result<Taken> {
        let io = |e: std::io::Error| Error::io(path, e);
        let mut told = false;
        loop {
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(path)
                .map_err(io)?;
            match file.try_lock() {
                Ok(()) => {}
                Err(TryLockError::WouldBlock) => {
                    let holder = pid_in(&mut file);
                    if wait == Wait::Fail {
                        return Ok(Taken::Busy(holder));
                    }
                    if !told {
                        waiting(holder);
                        told = true;
                    }
                    file.lock().map_err(io)?;
                }
                Err(TryLockError::Error(e)) => return Err(io(e)),
            }
            // The holder before us may have removed the file it held: then this one is no
            // longer the lock (a newer file may be), so start again.
            if !still_named(&file, path).map_err(io)? {
                continue;
            }
            let stale = pid_in(&mut file);
            file.set_len(0).map_err(io)?;
            file.seek(SeekFrom::Start(0)).map_err(io)?;
            writeln!(file, "{}", std::process::id()).map_err(io)?;
            file.flush().map_err(io)?;
            return Ok(Taken::Held(FileLock {
                path: path.to_path_buf(),
                file: Some(file),
                stale,
            }));
        }
    }

    /// Takes the lock `path`, waiting silently (for locks held a few milliseconds).
    pub fn wait_for(path: &Path) -> Result<FileLock> {
        match FileLock::take(path, Wait::Block, |_| {})? {
            Taken::Held(lock) => Ok(lock),
            Taken::Busy(_) => unreachable!("Wait::Block waits"),
        }
    }

    /// The pid of a holder that ended without letting go (its lock file was still there).
    pub fn stale(&self) -> Option<u32> {
        self.stale
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for FileLock {
    fn drop(&mut self) {
        // Remove the file while still holding it, then let go (closing the file unlocks it).
        let _ = fs::remove_file(&self.path);
        drop(self.file.take());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_is_busy_for_others_and_gone_when_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.lock");
        let Taken::Held(held) = FileLock::take(&path, Wait::Fail, |_| {}).unwrap() else {
            panic!("free lock busy")
        };
        assert_eq!(held.stale(), None);
        // Another open file description (as another process has) is refused.
        match FileLock::take(&path, Wait::Fail, |_| {}).unwrap() {
            Taken::Busy(pid) => assert_eq!(pid, Some(std::process::id())),
            Taken::Held(_) => panic!("taken twice"),
        }
        drop(held);
        assert!(!path.exists());
    }

    #[test]
    fn a_waiter_gets_the_lock_when_it_is_let_go() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.lock");
        let held = FileLock::wait_for(&path).unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        let waiter = {
            let path = path.clone();
            std::thread::spawn(move || {
                let Taken::Held(lock) = FileLock::take(&path, Wait::Block, |pid| {
                    tx.send(pid).unwrap();
                })
                .unwrap() else {
                    panic!("Block gave Busy")
                };
                lock.stale()
            })
        };
        assert_eq!(rx.recv().unwrap(), Some(std::process::id()));
        drop(held);
        assert_eq!(waiter.join().unwrap(), None, "a clean release is not stale");
        assert!(!path.exists());
    }

    #[test]
    fn a_file_left_with_a_pid_is_stale_and_taken_over() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.lock");
        fs::write(&path, "4242\n").unwrap();
        let lock = FileLock::wait_for(&path).unwrap();
        assert_eq!(lock.stale(), Some(4242));
        assert_eq!(
            fs::read_to_string(&path).unwrap(),
            format!("{}\n", std::process::id())
        );
    }
}
