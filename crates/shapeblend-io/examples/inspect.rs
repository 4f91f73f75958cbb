//! Prints what the readers make of inputs: contours, points, open/closed, holes, view box.
//!
//! ```text
//! cargo run -p shapeblend-io --example inspect -- FILE[#SELECTOR]... [--tolerance T] [--png OUT.png]
//! ```
//! With `--png`, the last input is also drawn into OUT.png (480 px).

use shapeblend_io::{read_input, write_output, FrameData, OutputOptions, Panel, ReadOptions};

fn main() {
    let mut opts = ReadOptions::default();
    let mut specs = Vec::new();
    let mut png: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--tolerance" {
            opts.tolerance = args.next().and_then(|t| t.parse().ok());
        } else if a == "--png" {
            png = args.next();
        } else {
            specs.push(a);
        }
    }
    let mut failed = false;
    let mut last = None;
    for s in specs {
        match read_input(&s, &opts) {
            Ok(d) => {
                let holes = d.contours.iter().filter(|c| c.is_hole()).count();
                let open = d.contours.iter().filter(|c| !c.closed).count();
                let points: usize = d.contours.iter().map(|c| c.points.len()).sum();
                println!(
                    "{s}: {} contours ({holes} holes, {open} open), {points} points, {} shapes, view box {:?}",
                    d.contours.len(),
                    d.styling.shapes.len(),
                    d.view_box
                );
                last = Some(d);
            }
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
            }
        }
    }
    if let (Some(out), Some(d)) = (png, last) {
        let frames = [FrameData {
            t: 0.0,
            contours: d.contours.clone(),
        }];
        let panels = [Panel {
            label: None,
            frames: &frames,
        }];
        match write_output(
            &out,
            &panels,
            &d.styling,
            &OutputOptions::default(),
            &mut |_, _| {},
        ) {
            Ok(files) => println!(
                "wrote {}",
                files
                    .iter()
                    .map(|f| f.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
            }
        }
    }
    if failed {
        std::process::exit(1);
    }
}
