//! `shapeblend demo`: blend built-in keys and write example outputs.

use std::path::{Path, PathBuf};

use shapeblend::articulated::{Cap, Limb, Pose};
use shapeblend::{frame_times, BlendOptions, ContourPair, Method, Outline, Ring};
use shapeblend_io::{Color, OutputOptions, Overlays, Panel, SheetLayout, Style, Styling};

use crate::blend_cmd::method_frames;
use crate::fail::{from_lib, Failure};
use crate::output::write_panels;

/// Options of the demo.
#[derive(clap::Args, Debug)]
pub struct DemoCmd {
    /// Folder to write into (created if missing).
    #[arg(short, long, default_value = "shapeblend-demo")]
    output: PathBuf,
    /// Number of frames.
    #[arg(long, default_value_t = 24)]
    frames: usize,
}

/// The built-in articulated arm: an upper arm and forearm with round caps, swinging up by 90°
/// while the elbow bends by 120° — the case where linear vertex paths make the arm wither.
pub fn demo_arm() -> (Vec<kurbo::Point>, Vec<kurbo::Point>) {
    let arm = Limb {
        cap: Cap::Round(6),
        pieces: 6,
        ..Limb::new(vec![3.0, 2.6], 0.7)
    };
    let a = Pose {
        base: 0.0,
        joints: vec![0.0],
    };
    let b = Pose {
        base: std::f64::consts::FRAC_PI_2,
        joints: vec![120f64.to_radians()],
    };
    // Data are y-up; pictures are y-down: mirror so the arm swings up on screen.
    let flip = |v: Vec<kurbo::Point>| {
        v.into_iter()
            .map(|p| kurbo::Point::new(p.x, -p.y))
            .collect()
    };
    (flip(arm.outline(&a)), flip(arm.outline(&b)))
}

fn file(dir: &Path, name: &str) -> Result<String, Failure> {
    dir.join(name)
        .to_str()
        .map(str::to_string)
        .ok_or_else(|| Failure::usage(format!("{}: the folder name is not UTF-8", dir.display())))
}

/// Run the demo.
pub fn run(cmd: &DemoCmd) -> Result<(), Failure> {
    if cmd.frames < 2 || cmd.frames > 1000 {
        return Err(Failure::usage("--frames must be between 2 and 1000"));
    }
    std::fs::create_dir_all(&cmd.output).map_err(|e| {
        Failure::input(format!(
            "{}: cannot create the folder: {e}",
            cmd.output.display()
        ))
    })?;
    let (a, b) = demo_arm();
    let ring = |p| Ring::new(p).map_err(|e| from_lib("built-in arm", e));
    let pairs = vec![ContourPair::Matched(
        Outline::Closed(ring(a)?),
        Outline::Closed(ring(b)?),
    )];
    let times: Vec<f64> = frame_times(cmd.frames).collect();
    let options = BlendOptions::default();
    let sequences = [Method::Intrinsic, Method::Linear]
        .into_iter()
        .map(|m| method_frames(&pairs, (&options, &options), &[], m, &times, "built-in arm"))
        .collect::<Result<Vec<_>, _>>()?;
    let style = Style {
        fill: Some(shapeblend_io::Paint::Color(Color::rgb(0x4a, 0x7b, 0xd1))),
        ..Style::default()
    };
    let styling = Styling::single(1, style);
    let intrinsic = Panel {
        label: Some("intrinsic"),
        frames: &sequences[0],
    };
    let linear = Panel {
        label: Some("linear"),
        frames: &sequences[1],
    };
    // Captions only where there is something to compare.
    let (alone, linear_alone) = (uncaptioned(intrinsic), uncaptioned(linear));
    let base = OutputOptions::default();
    // Eight evenly spaced frames, both keys included, for the static sheet.
    let every_third: Vec<_> = sequences
        .iter()
        .map(|s| {
            (0..8)
                .map(|k| s[(k * (s.len() - 1) + 3) / 7].clone())
                .collect::<Vec<_>>()
        })
        .collect();
    let sheet_panels = [
        Panel {
            label: Some("intrinsic"),
            frames: &every_third[0],
        },
        Panel {
            label: Some("linear"),
            frames: &every_third[1],
        },
    ];
    let jobs: Vec<(String, Vec<Panel>, OutputOptions)> = vec![
        (file(&cmd.output, "arm.json")?, vec![alone], base.clone()),
        (
            file(&cmd.output, "arm-linear.json")?,
            vec![linear_alone],
            base.clone(),
        ),
        (file(&cmd.output, "arm.svg")?, vec![alone], base.clone()),
        (
            file(&cmd.output, "arm-compare.gif")?,
            vec![intrinsic, linear],
            OutputOptions {
                overlays: Overlays {
                    paths_every: Some(7),
                    ..Overlays::default()
                },
                ..base.clone()
            },
        ),
        (
            file(&cmd.output, "arm-sheet.svg")?,
            sheet_panels.to_vec(),
            OutputOptions {
                sheet: Some(SheetLayout::Grid { columns: None }),
                ..base.clone()
            },
        ),
    ];
    for (name, panels, opts) in &jobs {
        for path in write_panels(name, panels, &styling, opts)? {
            println!("wrote {}", path.display());
        }
    }
    // The keys themselves, for the README's examples.
    let (a, b) = demo_arm();
    write_key(
        &cmd.output,
        "a",
        &[shapeblend_io::Contour::closed(a)],
        &styling,
    )?;
    write_key(
        &cmd.output,
        "b",
        &[shapeblend_io::Contour::closed(b)],
        &styling,
    )?;
    for (name, bytes) in [
        ("walk.svg", WALK),
        ("run.svg", RUN),
        ("human-handsdown.svg", HANDS_DOWN),
        ("human-greeting.svg", GREETING),
        ("human-handsup.svg", HANDS_UP),
    ] {
        let path = cmd.output.join(name);
        shapeblend_io::write_atomic(&path, bytes).map_err(|e| Failure::input(e.to_string()))?;
        println!("wrote {}", path.display());
    }
    icons(cmd, &times)?;
    println!("the icons are Material Design Icons (Pictogrammers Free License), see https://pictogrammers.com");
    Ok(())
}

/// The same panel without its caption (a single sequence has nothing to compare).
fn uncaptioned(p: Panel<'_>) -> Panel<'_> {
    Panel { label: None, ..p }
}

/// A key of the demo as the README's examples take it: `name.json` (a shape, as `blend`
/// reads it) and `name.svg` (one filled path).
fn write_key(
    dir: &Path,
    name: &str,
    contours: &[shapeblend_io::Contour],
    styling: &Styling,
) -> Result<(), Failure> {
    let fail = |e: shapeblend_io::IoError| Failure::input(e.to_string());
    let json = serde_json::json!({
        "contours": contours.iter().map(|c| c.points.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>()).collect::<Vec<_>>()
    });
    let text = serde_json::to_string_pretty(&json)
        .map_err(|e| Failure::input(format!("{name}.json: {e}")))?;
    let bounds = shapeblend_io::bounds(contours.iter()).unwrap_or(kurbo::Rect::ZERO);
    let margin = 0.1 * bounds.width().max(bounds.height());
    let view = bounds.inflate(margin, margin);
    let scene = shapeblend_io::Scene {
        view,
        items: vec![shapeblend_io::Item::Shapes {
            offset: kurbo::Vec2::ZERO,
            contours,
            alpha: 1.0,
            t: 0.0,
        }],
    };
    let svg = shapeblend_io::scene_to_svg(&scene, styling, None, None);
    for (file, bytes) in [("json", text.into_bytes()), ("svg", svg.into_bytes())] {
        let path = dir.join(format!("{name}.{file}"));
        shapeblend_io::write_atomic(&path, &bytes).map_err(fail)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

const WALK: &[u8] = include_bytes!("../assets/mdi/walk.svg");
const RUN: &[u8] = include_bytes!("../assets/mdi/run.svg");
/// Three poses of one figure, for the README's motion through three keys.
const HANDS_DOWN: &[u8] = include_bytes!("../assets/mdi/human-handsdown.svg");
const GREETING: &[u8] = include_bytes!("../assets/mdi/human-greeting.svg");
const HANDS_UP: &[u8] = include_bytes!("../assets/mdi/human-handsup.svg");

/// The real icon pair: MDI `walk` into `run`, matched by least work.
fn icons(cmd: &DemoCmd, times: &[f64]) -> Result<(), Failure> {
    let read = |bytes: &[u8], name: &str| -> Result<crate::keys::Key, Failure> {
        let d = shapeblend_io::read_svg(bytes, name, None, &Default::default())
            .map_err(|e| Failure::input(e.to_string()))?;
        crate::keys::key_from_drawing(name, d)
    };
    let (a, b) = (read(WALK, "walk.svg")?, read(RUN, "run.svg")?);
    let args = crate::options::BlendArgs {
        method: crate::options::MethodArg::Intrinsic,
        closure: crate::options::ClosureArg::Auto,
        bend_weight: None,
        rotation_window: None,
        keep_area: false,
        distances: Vec::new(),
        anchor: None,
        angle_line: None,
        turns: vec![0],
        anchor_path: None,
        correspond: crate::options::CorrespondArg::Auto,
        pins: Vec::new(),
        pair_by: crate::options::PairByArg::Area,
        work: crate::options::WorkArg::Shapes,
        simplify: None,
    };
    let matched = crate::matching::match_keys(&a, &b, &args)?;
    let (options, open) = (args.options(), args.options());
    let sequences = [Method::Intrinsic, Method::Linear]
        .into_iter()
        .map(|m| {
            method_frames(
                &matched.pairs,
                (&options, &open),
                &matched.distances,
                m,
                times,
                "walk.svg, run.svg",
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let styling = matched.styling.for_contours(&sequences[0][0].contours);
    let intrinsic = Panel {
        label: Some("intrinsic"),
        frames: &sequences[0],
    };
    let linear = Panel {
        label: Some("linear"),
        frames: &sequences[1],
    };
    let base = OutputOptions::default();
    for (name, panels, opts) in [
        ("walk-run.gif", vec![uncaptioned(intrinsic)], base.clone()),
        ("walk-run.svg", vec![uncaptioned(intrinsic)], base.clone()),
        (
            "walk-run-compare.svg",
            vec![intrinsic, linear],
            OutputOptions {
                sheet: Some(SheetLayout::Grid { columns: Some(8) }),
                ..base.clone()
            },
        ),
    ] {
        for path in write_panels(&file(&cmd.output, name)?, &panels, &styling, &opts)? {
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
