//! Writing results: JSON on standard output, or any format of the formats crate by the
//! extension of `-o`, with a progress bar for long renders.

use std::io::Write;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use shapeblend::ShapeFrame;
use shapeblend_io::{Contour, FrameData, OutputOptions, Panel, Styling};

use crate::fail::Failure;

/// Frames of the core as frames of the formats crate; `closed[k]` says whether contour `k` is
/// a ring.
pub fn to_frame_data(frames: &[ShapeFrame], closed: &[bool]) -> Vec<FrameData> {
    frames
        .iter()
        .map(|f| FrameData {
            t: f.t,
            contours: f
                .contours
                .iter()
                .zip(closed)
                .map(|(c, &closed)| Contour {
                    points: c.points.clone(),
                    closed,
                })
                .collect(),
        })
        .collect()
}

/// Write to standard output (for `-o -` or no `-o`).
pub fn write_stdout(bytes: &[u8]) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    out.write_all(bytes)
        .and_then(|_| out.flush())
        .map_err(|e| Failure::input(format!("standard output: {e}")))
}

/// Write `panels` to `name` (format by extension), showing a progress bar on standard error
/// once a render has taken more than a second (never when standard error is not a terminal).
pub fn write_panels(
    name: &str,
    panels: &[Panel],
    styling: &Styling,
    opts: &OutputOptions,
) -> Result<Vec<PathBuf>, Failure> {
    // A folder output (`dir/`) is created; any other output needs its folder to exist.
    if !name.ends_with('/') && !name.ends_with(std::path::MAIN_SEPARATOR) {
        if let Some(dir) = std::path::Path::new(name).parent() {
            if !dir.as_os_str().is_empty() && !dir.is_dir() {
                // Name what stands in the way: a file where a folder is needed, or nothing.
                let msg = if dir.exists() {
                    format!("{name}: {} is a file, not a folder", dir.display())
                } else {
                    format!("{name}: the folder {} does not exist", dir.display())
                };
                return Err(Failure::input(msg));
            }
        }
    }
    let start = Instant::now();
    let mut bar: Option<ProgressBar> = None;
    let mut progress = |done: usize, total: usize| {
        if bar.is_none() && start.elapsed() > Duration::from_secs(1) && done < total {
            let b = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} frames") {
                b.set_style(style.progress_chars("=> "));
            }
            b.set_message(format!("writing {name}"));
            bar = Some(b);
        }
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let result = shapeblend_io::write_output(name, panels, styling, opts, &mut progress);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    result.map_err(|e| Failure::input(e.to_string()))
}

/// The panels of a run: its frames, and with `--compare` the straight-path frames beside them,
/// each captioned with its method (captions only where there is something to compare).
pub fn panels<'a>(
    args: &crate::options::BlendArgs,
    frames: &'a [FrameData],
    compare: Option<&'a [FrameData]>,
) -> Vec<Panel<'a>> {
    let label = match args.method {
        crate::options::MethodArg::Intrinsic => "intrinsic",
        crate::options::MethodArg::Linear => "linear",
    };
    let mut panels = vec![Panel {
        label: compare.is_some().then_some(label),
        frames,
    }];
    if let Some(c) = compare {
        panels.push(Panel {
            label: Some("linear"),
            frames: c,
        });
    }
    panels
}
