//! Atomic file output: every file this crate writes goes through [`write_atomic`].

use crate::error::IoError;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically: the bytes go to a temporary file in the same folder
/// (`tempfile::NamedTempFile::new_in`), which is flushed, synced and then renamed over `path`.
/// A failure at any step removes the temporary file and leaves any existing `path` untouched.
/// The new file gets the permissions of the file it replaces, or those of a newly created file
/// (0666 less the umask on Unix), not the temporary file's private 0600.
///
/// The folder must exist.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let err = |source: std::io::Error| IoError::Write {
        path: path.display().to_string(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if path.is_dir() {
        return Err(err(std::io::Error::other("is a folder")));
    }
    let mut builder = tempfile::Builder::new();
    builder.prefix(".shapeblend-").suffix(".tmp");
    // A temporary file is private (0600) by default; the output should get the permissions a
    // plain `File::create` would give (0666 less the umask) — or keep those of the file it
    // replaces.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(path)
            .map(|m| m.permissions().mode() & 0o7777)
            .unwrap_or(0o666);
        builder.permissions(std::fs::Permissions::from_mode(mode));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(err)?;
    tmp.write_all(bytes).map_err(err)?;
    tmp.as_file().sync_all().map_err(err)?;
    tmp.persist(path).map_err(|e| err(e.error))?;
    Ok(())
}
