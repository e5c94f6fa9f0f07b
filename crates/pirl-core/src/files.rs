use std::fs::{File, TryLockError};
use std::io;
use std::path::Path;

/// The name of the lock file [`lock_dir`] keeps in a directory.
pub const LOCK_FILE: &str = ".pirl.lock";

/// A run's hold on its output directory; released when dropped, or when the process ends
/// however it ends (the operating system's lock, not the file's presence, is what counts).
#[derive(Debug)]
pub struct DirLock {
    _file: File,
}

/// Creates `dir` if need be and takes it for this run: a second run writing into the same
/// directory would interleave its files with this one's, so it is refused
/// ([`io::ErrorKind::WouldBlock`], with a message that says so).
pub fn lock_dir(dir: &Path) -> io::Result<DirLock> {
    std::fs::create_dir_all(dir)?;
    let file = File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.join(LOCK_FILE))?;
    match file.try_lock() {
        Ok(()) => Ok(DirLock { _file: file }),
        Err(TryLockError::WouldBlock) => Err(io::Error::new(
            io::ErrorKind::WouldBlock,
            format!("another run is writing into {}", dir.display()),
        )),
        Err(TryLockError::Error(e)) => Err(e),
    }
}

/// Writes `bytes` to `path` through a temporary file renamed into place, so that readers (and
/// a run interrupted mid-write) see the old file or the new one, never part of one.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    std::fs::write(&temporary, bytes)?;
    std::fs::rename(&temporary, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_holds_the_bytes_and_no_partial_file_is_left() {
        let dir = std::env::temp_dir().join(format!("pirl-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("out.json");
        write_atomically(&path, b"{}").unwrap();
        write_atomically(&path, b"[1]").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"[1]");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn a_directory_is_one_run_s_at_a_time() {
        let dir = std::env::temp_dir().join(format!("pirl-lock-{}", std::process::id()));
        let held = lock_dir(&dir).unwrap();
        let refused = lock_dir(&dir).unwrap_err();
        assert_eq!(refused.kind(), io::ErrorKind::WouldBlock);
        assert!(refused.to_string().contains("another run"), "{refused}");
        drop(held);
        drop(lock_dir(&dir).unwrap());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
