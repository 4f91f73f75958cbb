//! `shapeblend`: blend 2-D shapes from the command line.
//!
//! The data flow is *read → correspond → blend → place → write*: [`keys`] reads key files,
//! the library blends and places, [`output`] writes. Failures print one line on standard
//! error and exit with 1 (bad input) or 2 (bad usage); nothing is written on failure.

mod bench;
mod demo;
mod fail;
mod keys;
mod options;
mod output;
mod report;
mod sheet;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use shapeblend::{frame_times, ShapeBlend, ShapeFrame};

use crate::fail::{from_lib, Failure};
use crate::options::BlendArgs;

/// Blend 2-D shapes by intrinsic interpolation (Sederberg, Gao, Wang & Mu 1993).
#[derive(Parser, Debug)]
#[command(name = "shapeblend", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Blend two keys and write the in-betweens.
    Blend(BlendCmd),
    /// Blend built-in keys and write example outputs into a folder.
    Demo(demo::DemoCmd),
    /// Measure every method on two keys: area, lengths, self-intersections, angles.
    Report(report::ReportCmd),
    /// Time one frame of each method against the linear floor.
    Bench(bench::BenchCmd),
}

#[derive(clap::Args, Debug)]
struct BlendCmd {
    /// First key (t = 0): JSON `[[x, y], …]` or `{"contours": [[[x, y], …], …]}`.
    a: PathBuf,
    /// Second key (t = 1).
    b: PathBuf,
    /// Blend parameter of one frame (repeatable).
    #[arg(long = "t", allow_hyphen_values = true)]
    t: Vec<f64>,
    /// Number of evenly spaced frames, t = k/(N−1) (default 11 when no --t is given).
    #[arg(long)]
    frames: Option<usize>,
    /// Allow --t outside [0, 1] (extrapolation).
    #[arg(long)]
    extrapolate: bool,
    #[command(flatten)]
    blend: BlendArgs,
    /// Print per-frame diagnostics on standard error.
    #[arg(long, short)]
    verbose: bool,
    /// Output file (JSON); `-` or absent for standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Largest number of frames one run may ask for.
const MAX_FRAMES: usize = 100_000;

fn times(cmd: &BlendCmd) -> Result<Vec<f64>, Failure> {
    if !cmd.t.is_empty() && cmd.frames.is_some() {
        return Err(Failure::usage("give either --t or --frames, not both"));
    }
    if let Some(n) = cmd.frames {
        if n == 0 || n > MAX_FRAMES {
            return Err(Failure::usage(format!(
                "--frames must be between 1 and {MAX_FRAMES}, got {n}"
            )));
        }
        return Ok(frame_times(n).collect());
    }
    if cmd.t.is_empty() {
        return Ok(frame_times(11).collect());
    }
    for &t in &cmd.t {
        if !t.is_finite() {
            return Err(Failure::usage(format!("--t {t} is not a finite number")));
        }
        if !cmd.extrapolate && !(0.0..=1.0).contains(&t) {
            return Err(Failure::usage(format!(
                "--t {t} is outside [0, 1]; add --extrapolate to allow it"
            )));
        }
    }
    Ok(cmd.t.clone())
}

/// Blend every frame, checking that each is finite.
pub(crate) fn blend_frames(
    blend: &ShapeBlend,
    times: &[f64],
    context: &str,
) -> Result<Vec<ShapeFrame>, Failure> {
    let mut frames = Vec::with_capacity(times.len());
    for &t in times {
        let f = blend.at(t).map_err(|e| from_lib(context, e))?;
        if f.contours
            .iter()
            .flat_map(|c| c.points.iter())
            .any(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(Failure::input(format!(
                "{context}: the in-between at t = {t} is not finite (coordinates too large?)"
            )));
        }
        frames.push(f);
    }
    Ok(frames)
}

fn run_blend(cmd: &BlendCmd) -> Result<(), Failure> {
    let times = times(cmd)?;
    let a = keys::read_key(&cmd.a)?;
    let b = keys::read_key(&cmd.b)?;
    let context = format!("{}, {}", a.name, b.name);
    let options = cmd.blend.options();
    let blend =
        ShapeBlend::new(&a.contours, &b.contours, &options).map_err(|e| from_lib(&context, e))?;
    let frames = blend_frames(&blend, &times, &context)?;
    for f in &frames {
        for (k, c) in f.contours.iter().enumerate() {
            let d = &c.diagnostics;
            if cmd.verbose {
                eprintln!(
                    "t={:.6} contour {k}: closure gap {:.3e}, max relative tweak {:.3e}, rotation {:.6} rad",
                    f.t, d.closure_gap, d.max_relative_tweak, d.rotation
                );
            }
            if let Some(w) = d.warning() {
                eprintln!("shapeblend: warning: t={} contour {k}: {w}", f.t);
            }
        }
    }
    let json = output::frames_json(&frames);
    match cmd.output.as_deref() {
        None => output::write_stdout(json.as_bytes()),
        Some(p) if p.as_os_str() == "-" => output::write_stdout(json.as_bytes()),
        Some(p) => output::write_atomic(p, json.as_bytes()),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match &cli.command {
        Command::Blend(cmd) => run_blend(cmd),
        Command::Demo(cmd) => demo::run(cmd),
        Command::Report(cmd) => report::run(cmd),
        Command::Bench(cmd) => bench::run(cmd),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("shapeblend: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}
