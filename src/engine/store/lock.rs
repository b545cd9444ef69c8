//! One writer per store: an exclusive `File::lock` on `LOCK`, which holds the writer's pid.
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::Path;

/// Held for the lifetime of a writing command; released on drop (or process death).
pub struct StoreLock {
    _file: File,
}

/// Outcome of trying to take the lock without waiting.
pub enum TryLock {
    Acquired(StoreLock),
    /// Held by another process; its pid as written in the lock file, if readable.
    Held {
        pid: Option<u32>,
    },
}

impl StoreLock {
    /// Takes the lock, waiting if `wait`; writes our pid into the file once held.
    pub fn acquire(root: &Path, wait: bool) -> std::io::Result<TryLock> {
        let path = root.join("LOCK");
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)?;
        if wait {
            if let Err(std::fs::TryLockError::WouldBlock) = file.try_lock() {
                let pid = read_pid(&path);
                eprintln!(
                    "dag: store {} is locked by pid {}; waiting (use --no-wait to fail instead)",
                    root.display(),
                    pid.map(|p| p.to_string()).unwrap_or_else(|| "?".into())
                );
                file.lock()?;
            }
        } else {
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Ok(TryLock::Held {
                        pid: read_pid(&path),
                    });
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(e),
            }
        }
        file.set_len(0)?;
        file.seek(SeekFrom::Start(0))?;
        writeln!(file, "{}", std::process::id())?;
        file.flush()?;
        Ok(TryLock::Acquired(StoreLock { _file: file }))
    }
}

fn read_pid(path: &Path) -> Option<u32> {
    let mut s = String::new();
    File::open(path).ok()?.read_to_string(&mut s).ok()?;
    s.trim().parse().ok()
}
