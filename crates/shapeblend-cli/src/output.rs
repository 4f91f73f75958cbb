//! Writing results: JSON frames, and atomic file writes.

use std::io::Write;
use std::path::Path;

use serde::Serialize;
use shapeblend::ShapeFrame;

use crate::fail::Failure;
use crate::keys::io_reason;

#[derive(Serialize)]
struct FramesJson<'a> {
    frames: Vec<FrameJson<'a>>,
}

#[derive(Serialize)]
struct FrameJson<'a> {
    t: f64,
    contours: Vec<Vec<[f64; 2]>>,
    #[serde(skip)]
    _frame: std::marker::PhantomData<&'a ()>,
}

/// The frames as `{"frames": [{"t": …, "contours": [[[x, y], …], …]}, …]}` with full `f64`
/// precision (shortest round-trip representation).
pub fn frames_json(frames: &[ShapeFrame]) -> String {
    let doc = FramesJson {
        frames: frames
            .iter()
            .map(|f| FrameJson {
                t: f.t,
                contours: f
                    .contours
                    .iter()
                    .map(|c| c.points.iter().map(|p| [p.x, p.y]).collect())
                    .collect(),
                _frame: std::marker::PhantomData,
            })
            .collect(),
    };
    // Serialising plain numbers and lists cannot fail; non-finite numbers become null, and
    // the blend never produces them (checked before writing).
    serde_json::to_string(&doc).unwrap_or_else(|_| String::from("{\"frames\":[]}"))
}

/// Write `bytes` to `path` atomically: into a temporary file in the same folder, then renamed
/// over the target. A failure leaves no partial file and the old file (if any) untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    let name = path.display().to_string();
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(Failure::input(format!(
            "{name}: the folder {} does not exist",
            dir.display()
        )));
    }
    if path.is_dir() {
        return Err(Failure::input(format!("{name}: is a folder")));
    }
    let fail =
        |e: std::io::Error| Failure::input(format!("{name}: cannot write: {}", io_reason(&e)));
    let mut tmp = tempfile::Builder::new()
        .prefix(".shapeblend-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(fail)?;
    tmp.write_all(bytes).map_err(fail)?;
    tmp.as_file().sync_all().map_err(fail)?;
    tmp.persist(path).map_err(|e| fail(e.error))?;
    Ok(())
}

/// Write to standard output (for `-o -` or no `-o`).
pub fn write_stdout(bytes: &[u8]) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    out.write_all(bytes)
        .and_then(|_| out.flush())
        .map_err(|e| Failure::input(format!("standard output: {e}")))
}
