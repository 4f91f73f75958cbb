//! `shapeblend`: blend 2-D shapes from the command line.
//!
//! The data flow is *read → correspond → blend → place → write*: [`keys`] reads key files
//! through the formats crate, the library matches, blends and places, [`output`] writes.
//! Failures print one line on standard error and exit with 1 (bad input) or 2 (bad usage);
//! nothing is written on failure.
#![forbid(unsafe_code)]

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
mod sequence_cmd;
mod studio;
mod timing;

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
    /// Serve a page on 127.0.0.1 to load keys, scrub, compare, pin and export.
    Studio(studio::StudioCmd),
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
        Command::Studio(cmd) => studio::run(cmd),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("shapeblend: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// The long help of every subcommand.
    fn helps() -> Vec<(String, String)> {
        let mut cli = super::Cli::command();
        cli.build();
        cli.get_subcommands_mut()
            .map(|c| (c.get_name().to_string(), c.render_long_help().to_string()))
            .collect()
    }

    #[test]
    fn help_shows_values_not_constant_names() {
        for (name, help) in helps() {
            // Value placeholders (`<BEND_WEIGHT>`) are clap's, not constants.
            let mut text = String::new();
            let mut inside = false;
            for c in help.chars() {
                match c {
                    '<' => inside = true,
                    '>' => inside = false,
                    _ if !inside => text.push(c),
                    _ => {}
                }
            }
            for word in text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
                let constant = word.len() > 3
                    && word.contains('_')
                    && word.chars().all(|c| c.is_ascii_uppercase() || c == '_');
                assert!(!constant, "{name} --help names the constant {word}");
            }
        }
        // The values it shows are the constants' own.
        let blend = helps()
            .into_iter()
            .find(|(n, _)| n == "blend")
            .map(|(_, h)| h)
            .unwrap_or_default();
        let limit = crate::blend_cmd::MAX_EXTRAPOLATION;
        assert!(
            blend.contains(&format!("[−{limit}, {}]", 1.0 + limit)),
            "{blend}"
        );
        let bend = shapeblend::closure::DEFAULT_BEND_WEIGHT;
        assert!(
            blend.contains(&format!("stiffer) [default: {bend}]")),
            "{blend}"
        );
        let window = shapeblend::rotation_field::DEFAULT_ROTATION_WINDOW;
        assert!(blend.contains(&format!("[default: {window}]")), "{blend}");
    }
}
