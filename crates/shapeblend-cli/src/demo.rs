//! `shapeblend demo`: blend built-in keys and write example outputs.

use std::path::PathBuf;

use shapeblend::articulated::{Cap, Limb, Pose};
use shapeblend::{frame_times, BlendOptions, Method, Ring, ShapeBlend};

use crate::fail::{from_lib, Failure};
use crate::output::{frames_json, write_atomic};
use crate::sheet::{sheet_svg, SheetRow};

/// Options of the demo.
#[derive(clap::Args, Debug)]
pub struct DemoCmd {
    /// Folder to write into (created if missing).
    #[arg(short, long, default_value = "shapeblend-demo")]
    output: PathBuf,
    /// Number of frames.
    #[arg(long, default_value_t = 9)]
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
    (arm.outline(&a), arm.outline(&b))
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
    let (a, b) = (vec![ring(a)?], vec![ring(b)?]);
    let times: Vec<f64> = frame_times(cmd.frames).collect();
    let mut rows = Vec::new();
    for (label, method) in [("intrinsic", Method::Intrinsic), ("linear", Method::Linear)] {
        let options = BlendOptions {
            method,
            ..BlendOptions::default()
        };
        let blend = ShapeBlend::new(&a, &b, &options).map_err(|e| from_lib("built-in arm", e))?;
        let frames = crate::blend_frames(&blend, &times, "built-in arm")?;
        let path = cmd.output.join(format!("arm-{label}.json"));
        write_atomic(&path, frames_json(&frames).as_bytes())?;
        println!("wrote {}", path.display());
        rows.push((label, frames));
    }
    let sheet_rows: Vec<SheetRow> = rows
        .iter()
        .map(|(label, frames)| SheetRow { label, frames })
        .collect();
    let path = cmd.output.join("arm-sheet.svg");
    write_atomic(&path, sheet_svg(&sheet_rows).as_bytes())?;
    println!("wrote {}", path.display());
    Ok(())
}
