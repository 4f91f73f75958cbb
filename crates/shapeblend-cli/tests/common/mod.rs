//! Helpers shared by the command-line tests: the binary, run in a folder, and its files.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `shapeblend` binary built for the tests.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_shapeblend"))
}

/// `shapeblend args…` run in `dir`, whatever its exit status.
pub fn run(dir: &Path, args: &[&str]) -> Output {
    bin()
        .current_dir(dir)
        .args(args)
        .output()
        .expect("spawn shapeblend")
}

/// The standard error of a run, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `text` written to `dir/name`; its path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The points of a stroke, `(x, y)`.
pub type Stroke = Vec<(f64, f64)>;

/// Two strokes of different build, as two drawings give them: a short straight tick at the
/// centre of a 100-unit view, and a loop (a circle of radius 20 about the same centre drawn
/// as one open stroke), 24 points each.
pub fn tick_and_loop() -> (Stroke, Stroke) {
    let tick = (0..24).map(|k| (48.0 + 0.2 * k as f64, 50.0)).collect();
    let lap = (0..24)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 23.0;
            (50.0 + 20.0 * a.cos(), 50.0 + 20.0 * a.sin())
        })
        .collect();
    (tick, lap)
}
