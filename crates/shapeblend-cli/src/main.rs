//! `shapeblend`: blend 2-D shapes from the command line.
//!
//! The data flow is *read → correspond → blend → place → write*: [`keys`] reads key files
//! through the formats crate, the library matches, blends and places, [`output`] writes.
//! Failures print one line on standard error and exit with 1 (bad input) or 2 (bad usage);
//! nothing is written on failure.

mod bench;
mod blend_cmd;
mod crossing;
mod demo;
mod exports;
mod fail;
mod keys;
mod matching;
mod options;
mod output;
mod report;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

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
    Blend(Box<blend_cmd::BlendCmd>),
    /// Blend built-in keys and write example outputs into a folder.
    Demo(demo::DemoCmd),
    /// Measure every method on two keys: area, lengths, self-intersections, angles.
    Report(Box<report::ReportCmd>),
    /// Time one frame of each method against the linear floor.
    Bench(bench::BenchCmd),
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
        Command::Blend(cmd) => blend_cmd::run(cmd),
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
