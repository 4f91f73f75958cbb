//! Writes every output format from real inputs, as a demonstration and a manual check.
//!
//! ```text
//! cargo run -p shapeblend-io --example formats -- OUT_DIR [FONT]
//! ```
//!
//! Reads the glyph `g` of the Inter variable font (default `tests/data/Inter.var.ttf`) at
//! weights 100 and 900 — the same outline structure, so a vertex-by-vertex linear blend is
//! possible without the core — and writes the blend in every format, plus a comparison of the
//! linear blend against the font's own intermediate instances. Prints each file written.

use shapeblend_io::{
    read_input, write_output, Contour, FrameData, OutputOptions, Overlays, Panel, ReadOptions,
    SheetLayout,
};

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn lerp_frames(a: &[Contour], b: &[Contour], n: usize) -> Vec<FrameData> {
    (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            let contours = a
                .iter()
                .zip(b)
                .map(|(ca, cb)| Contour {
                    points: ca
                        .points
                        .iter()
                        .zip(&cb.points)
                        .map(|(p, q)| p.lerp(*q, t))
                        .collect(),
                    closed: ca.closed,
                })
                .collect();
            FrameData { t, contours }
        })
        .collect()
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = std::path::PathBuf::from(args.next().ok_or("usage: formats OUT_DIR [FONT]")?);
    let font = args.next().unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/Inter.var.ttf").to_string()
    });
    std::fs::create_dir_all(&out)?;
    let ro = ReadOptions::default();
    let thin = read_input(&format!("{font}#g@wght=100"), &ro)?;
    let bold = read_input(&format!("{font}#g@wght=900"), &ro)?;
    let n = 12;
    let linear = lerp_frames(&thin.contours, &bold.contours, n);
    // The font's own instances at the same steps of the weight axis.
    let instances: Vec<FrameData> = (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            let d = read_input(&format!("{font}#g@wght={}", 100.0 + 800.0 * t), &ro)?;
            Ok(FrameData {
                t,
                contours: d.contours,
            })
        })
        .collect::<Result<_, shapeblend_io::IoError>>()?;
    let one = [Panel {
        label: None,
        frames: &linear,
    }];
    let both = [
        Panel {
            label: Some("font instances"),
            frames: &instances,
        },
        Panel {
            label: Some("linear"),
            frames: &linear,
        },
    ];
    let st = &thin.styling;
    let base = OutputOptions {
        size: 240,
        fps: 12.0,
        ..OutputOptions::default()
    };
    let report = |files: Vec<std::path::PathBuf>| {
        for f in files {
            println!("wrote {}", f.display());
        }
    };
    let p = |name: &str| out.join(name).display().to_string();
    let mut quiet = |_: usize, _: usize| {};
    report(write_output(&p("g.svg"), &one, st, &base, &mut quiet)?);
    report(write_output(&p("g.gif"), &one, st, &base, &mut quiet)?);
    report(write_output(&p("g.png"), &one, st, &base, &mut quiet)?);
    report(write_output(&p("g.json"), &one, st, &base, &mut quiet)?);
    report(write_output(&p("frames/"), &one, st, &base, &mut quiet)?);
    report(write_output(&p("g-%03d.png"), &one, st, &base, &mut quiet)?);
    let sheet = OutputOptions {
        sheet: Some(SheetLayout::Grid { columns: None }),
        ..base.clone()
    };
    report(write_output(
        &p("g-sheet.svg"),
        &one,
        st,
        &sheet,
        &mut quiet,
    )?);
    let onion = OutputOptions {
        sheet: Some(SheetLayout::Onion),
        ..base.clone()
    };
    report(write_output(
        &p("g-onion.svg"),
        &one,
        st,
        &onion,
        &mut quiet,
    )?);
    let compare = OutputOptions {
        sheet: Some(SheetLayout::Grid { columns: None }),
        size: 1200,
        overlays: Overlays {
            keys: vec![thin.contours.clone(), bold.contours.clone()],
            paths_every: Some(6),
        },
        ..base.clone()
    };
    report(write_output(
        &p("compare.svg"),
        &both,
        st,
        &compare,
        &mut quiet,
    )?);
    report(write_output(
        &p("compare.png"),
        &both,
        st,
        &compare,
        &mut quiet,
    )?);
    let anim_compare = OutputOptions {
        size: 480,
        overlays: Overlays {
            keys: vec![thin.contours.clone(), bold.contours.clone()],
            paths_every: Some(3),
        },
        ..base.clone()
    };
    let mut bar = |done: usize, total: usize| eprint!("\rcompare.gif {done}/{total}");
    report(write_output(
        &p("compare.gif"),
        &both,
        st,
        &anim_compare,
        &mut bar,
    )?);
    eprintln!();
    // Also an MDI icon through the same path (its own frames only: the icon pair needs the core).
    let walk = read_input(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mdi/walk.svg"),
        &ro,
    )?;
    let still = [Panel {
        label: None,
        frames: &[FrameData {
            t: 0.0,
            contours: walk.contours.clone(),
        }],
    }];
    report(write_output(
        &p("walk.png"),
        &still,
        &walk.styling,
        &base,
        &mut quiet,
    )?);
    Ok(())
}
