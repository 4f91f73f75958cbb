//! The articulated benchmark: in-betweens of limbs against their true in-betweens.
//!
//! A limb of rigid segments ([`shapeblend::articulated`]) has a known true in-between at every
//! `t`: the outline of the pose whose base direction and joint bends are interpolated. Each
//! case below blends two poses of one limb by every method and compares 21 evenly spaced
//! frames with the truth:
//!
//! * **error**: the largest, over the frames, of [`metrics::truth_error`] — the largest
//!   distance between corresponding vertices after aligning area centroids, as a percentage
//!   of the limb's total segment length (rotation is not aligned);
//! * **area**: the largest relative change of the signed area from the truth's area at the
//!   same `t`;
//! * **folded**: frames with at least one self-intersection ([`metrics::self_intersections`]),
//!   also for the truth (a limb bent far enough overlaps itself, so a fold is not always the
//!   method's fault);
//! * **non-monotonic**: vertices whose turning angle is not monotone over the sequence.
//!
//! A second table blends real pairs — MPEG-7 horses and the Kimia human figure, copies in
//! `crates/shapeblend/tests/data` — after least-work vertex correspondence
//! ([`shapeblend::correspond`], default options). They have no true in-between, so it gives
//! what needs none: frames that fold, the largest change of area from the interpolated area
//! `(1 − t)·A_A + t·A_B`, the largest relative length change against eq. 5, and the vertices
//! with non-monotonic angles.
//!
//! `cargo run --release -p shapeblend --example quality_table` prints the markdown tables of
//! `BENCHMARKS.md`; with `--export FILE` it also writes the cases (keys and true frames) as
//! JSON for `scripts/peer-flubber.sh`, and with `--export-timing DIR` the timing keys of
//! [`shapeblend::articulated::timing_limb`] at 230 and 10⁴ vertices.

use std::f64::consts::PI;
use std::fmt::Write as _;

use kurbo::Point;
use shapeblend::articulated::{timing_limb, Cap, Limb, Pose};
use shapeblend::metrics::{self, non_monotonic_angles, ANGLE_TOL};
use shapeblend::{frame_times, Blend, BlendOptions, Closure, Method, Ring};

const FRAMES: usize = 21;

struct Case {
    name: &'static str,
    limb: Limb,
    a: Pose,
    b: Pose,
}

fn deg(d: f64) -> f64 {
    d * PI / 180.0
}

fn pose(base: f64, joints: &[f64]) -> Pose {
    Pose {
        base: deg(base),
        joints: joints.iter().map(|&j| deg(j)).collect(),
    }
}

fn limb(segments: &[f64], width: f64, cap: Cap, pieces: usize) -> Limb {
    Limb {
        cap,
        pieces,
        ..Limb::new(segments.to_vec(), width)
    }
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "arm: swing 90°, elbow 0→120° (demo)",
            limb: limb(&[3.0, 2.6], 0.7, Cap::Round(6), 6),
            a: pose(0.0, &[0.0]),
            b: pose(90.0, &[120.0]),
        },
        Case {
            name: "thin arm, flat caps: same motion",
            limb: limb(&[3.0, 2.6], 0.2, Cap::Flat, 6),
            a: pose(0.0, &[0.0]),
            b: pose(90.0, &[120.0]),
        },
        Case {
            name: "wide arm (width 1.5): same motion",
            limb: limb(&[3.0, 2.6], 1.5, Cap::Round(8), 6),
            a: pose(0.0, &[0.0]),
            b: pose(90.0, &[120.0]),
        },
        Case {
            name: "big bend: elbow 0→170°",
            limb: limb(&[3.0, 3.0], 0.5, Cap::Round(6), 8),
            a: pose(0.0, &[0.0]),
            b: pose(0.0, &[170.0]),
        },
        Case {
            name: "rigid turn by 170°, elbow fixed at 45°",
            limb: limb(&[3.0, 2.0], 0.6, Cap::Round(6), 6),
            a: pose(0.0, &[45.0]),
            b: pose(170.0, &[45.0]),
        },
        Case {
            name: "3 joints: base 0→45°, each 0→60°",
            limb: limb(&[2.0, 2.0, 2.0, 2.0], 0.5, Cap::Round(6), 5),
            a: pose(0.0, &[0.0, 0.0, 0.0]),
            b: pose(45.0, &[60.0, 60.0, 60.0]),
        },
        Case {
            name: "6 joints curl: each 0→50°",
            limb: limb(&[1.5; 7], 0.4, Cap::Round(6), 4),
            a: pose(0.0, &[0.0; 6]),
            b: pose(0.0, &[50.0; 6]),
        },
        Case {
            name: "S to mirrored S: joints (−60°, 60°)→(60°, −60°)",
            limb: limb(&[2.0, 2.0, 2.0], 0.5, Cap::Round(6), 5),
            a: pose(0.0, &[-60.0, 60.0]),
            b: pose(30.0, &[60.0, -60.0]),
        },
        Case {
            name: "finely sampled arm (pieces 40, caps 24)",
            limb: limb(&[3.0, 2.6], 0.7, Cap::Round(24), 40),
            a: pose(0.0, &[0.0]),
            b: pose(90.0, &[120.0]),
        },
    ]
}

/// The methods compared (names as in `shapeblend report`).
fn methods() -> Vec<(&'static str, BlendOptions)> {
    vec![
        (
            "linear",
            BlendOptions {
                method: Method::Linear,
                ..BlendOptions::default()
            },
        ),
        (
            "edges",
            BlendOptions {
                closure: Closure::EdgeTweak,
                ..BlendOptions::default()
            },
        ),
        (
            "wire",
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
        ),
        (
            "auto",
            BlendOptions {
                closure: Closure::Auto,
                ..BlendOptions::default()
            },
        ),
    ]
}

#[derive(Default)]
struct Score {
    error: f64,
    area: f64,
    folded: usize,
    non_monotonic: usize,
}

fn score(case: &Case, options: &BlendOptions) -> Result<Score, shapeblend::Error> {
    let a = Ring::new(case.limb.outline(&case.a))?;
    let b = Ring::new(case.limb.outline(&case.b))?;
    let blend = Blend::new(&a, &b, options)?;
    let reference: f64 = case.limb.segments.iter().sum();
    let mut s = Score::default();
    let mut kept = Vec::new();
    for (frame, t) in blend.sequence(FRAMES).zip(frame_times(FRAMES)) {
        let frame = frame?;
        let truth = case.limb.outline(&case.a.lerp(&case.b, t));
        s.error = s
            .error
            .max(metrics::truth_error(&frame.points, &truth, reference));
        let (area, true_area) = (
            shapeblend::signed_area(&frame.points),
            shapeblend::signed_area(&truth),
        );
        s.area = s.area.max((area - true_area).abs() / true_area.abs());
        if metrics::self_intersections(&frame.points).count > 0 {
            s.folded += 1;
        }
        kept.push(frame.points);
    }
    let refs: Vec<&[Point]> = kept.iter().map(|v| v.as_slice()).collect();
    s.non_monotonic = non_monotonic_angles(&refs, ANGLE_TOL).count;
    Ok(s)
}

/// Frames of the true in-between that self-intersect (a limb bent far enough folds itself).
fn truth_folded(case: &Case) -> usize {
    frame_times(FRAMES)
        .filter(|&t| {
            let truth = case.limb.outline(&case.a.lerp(&case.b, t));
            metrics::self_intersections(&truth).count > 0
        })
        .count()
}

/// The real pairs: first contours of two silhouettes of `crates/shapeblend/tests/data`.
const REAL_PAIRS: [(&str, &str); 5] = [
    ("horse-01", "horse-02"),
    ("horse-02", "horse-03"),
    ("horse-03", "horse-04"),
    ("figure-01", "figure-02"),
    ("figure-03", "figure-05"),
];

fn silhouette(name: &str) -> Result<Vec<Point>, String> {
    let path = format!("{}/tests/data/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
    json["contours"][0]
        .as_array()
        .ok_or_else(|| format!("{path}: no contour"))?
        .iter()
        .map(|p| match (p[0].as_f64(), p[1].as_f64()) {
            (Some(x), Some(y)) => Ok(Point::new(x, y)),
            _ => Err(format!("{path}: a point is not [x, y]")),
        })
        .collect()
}

/// Scores of one method on a real pair (no truth): folded frames, largest relative area
/// change from the interpolated area, largest relative length change, non-monotonic angles.
fn real_score(a: &Ring, b: &Ring, options: &BlendOptions) -> Result<Score, shapeblend::Error> {
    let blend = Blend::new(a, b, options)?;
    let (area_a, area_b) = (a.signed_area(), b.signed_area());
    let mut s = Score::default();
    let mut tracker = metrics::AngleTracker::new(ANGLE_TOL);
    for frame in blend.sequence(FRAMES) {
        let frame = frame?;
        let m = metrics::FrameMetrics::measure(&frame.points, &blend.interpolated_lengths(frame.t));
        let expected = area_a + frame.t * (area_b - area_a);
        s.area = s.area.max((m.area - expected).abs() / expected.abs());
        s.error = s.error.max(m.length.max);
        if m.crossings.count > 0 {
            s.folded += 1;
        }
        tracker.push(&frame.points);
    }
    s.non_monotonic = tracker.finish().count;
    Ok(s)
}

fn real_table(names: &[&str], methods: &[(&str, BlendOptions)]) -> String {
    let mut out = String::new();
    let _ = write!(out, "| pair | vertices after correspondence |");
    for name in names {
        let _ = write!(out, " {name} folded |");
    }
    for name in names {
        let _ = write!(out, " {name} area % |");
    }
    for name in names {
        let _ = write!(out, " {name} max length change % |");
    }
    for name in names {
        let _ = write!(out, " {name} non-monotonic |");
    }
    out.push('\n');
    let _ = writeln!(out, "|{}", "---|".repeat(2 + 4 * names.len()));
    for (ka, kb) in REAL_PAIRS {
        let row = (|| -> Result<String, String> {
            let (pa, pb) = (silhouette(ka)?, silhouette(kb)?);
            let c = shapeblend::correspond::correspond(
                &pa,
                &pb,
                &shapeblend::correspond::CorrespondOptions::least_work(),
            )
            .map_err(|e| e.to_string())?;
            let a = Ring::new(c.a.clone()).map_err(|e| e.to_string())?;
            let b = Ring::new(c.b.clone()).map_err(|e| e.to_string())?;
            let mut scores = Vec::new();
            for (_, options) in methods {
                scores.push(real_score(&a, &b, options).map_err(|e| e.to_string())?);
            }
            let mut r = format!("| {ka} → {kb} | {} |", a.len());
            for s in &scores {
                let _ = write!(r, " {}/{FRAMES} |", s.folded);
            }
            for s in &scores {
                let _ = write!(r, " {:.3} |", 100.0 * s.area);
            }
            for s in &scores {
                let _ = write!(r, " {:.2} |", 100.0 * s.error);
            }
            for s in &scores {
                let _ = write!(r, " {} |", s.non_monotonic);
            }
            Ok(r)
        })();
        match row {
            Ok(r) => {
                let _ = writeln!(out, "{r}");
            }
            Err(e) => {
                let _ = writeln!(out, "| {ka} → {kb} | failed: {e} |");
            }
        }
    }
    out
}

fn points_json(p: &[Point]) -> String {
    let items: Vec<String> = p.iter().map(|q| format!("[{:?},{:?}]", q.x, q.y)).collect();
    format!("[{}]", items.join(","))
}

fn export_cases(cases: &[Case], names: &[&str], scores: &[Vec<Score>]) -> String {
    let mut s = String::from("{\"frames\": ");
    let _ = write!(s, "{FRAMES}, \"cases\": [");
    for (k, c) in cases.iter().enumerate() {
        if k > 0 {
            s.push(',');
        }
        let truth: Vec<String> = frame_times(FRAMES)
            .map(|t| points_json(&c.limb.outline(&c.a.lerp(&c.b, t))))
            .collect();
        let own: Vec<String> = names
            .iter()
            .zip(&scores[k])
            .map(|(n, s)| format!("{n:?}: {:?}", s.error))
            .collect();
        let _ = write!(
            s,
            "\n{{\"name\": {:?}, \"shapeblend\": {{{}}}, \"reference\": {:?}, \"a\": {}, \"b\": {}, \"truth\": [{}]}}",
            c.name,
            own.join(", "),
            c.limb.segments.iter().sum::<f64>(),
            points_json(&c.limb.outline(&c.a)),
            points_json(&c.limb.outline(&c.b)),
            truth.join(",")
        );
    }
    s.push_str("]}\n");
    s
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
    };
    let cases = cases();
    let methods = methods();
    let names: Vec<&str> = methods.iter().map(|(n, _)| *n).collect();
    let mut all = Vec::new();
    for case in &cases {
        let mut scores = Vec::new();
        for (name, options) in &methods {
            match score(case, options) {
                Ok(s) => scores.push(s),
                Err(e) => {
                    eprintln!("quality_table: {}: {name}: {e}", case.name);
                    std::process::exit(1);
                }
            }
        }
        all.push(scores);
    }
    if let Some(path) = flag("--export") {
        if let Err(e) = std::fs::write(path, export_cases(&cases, &names, &all)) {
            eprintln!("quality_table: {path}: {e}");
            std::process::exit(1);
        }
    }
    if let Some(dir) = flag("--export-timing") {
        for n in [230, 10_000] {
            let (limb, pa, pb) = timing_limb(n);
            let text = format!(
                "{{\"a\": {}, \"b\": {}}}\n",
                points_json(&limb.outline(&pa)),
                points_json(&limb.outline(&pb))
            );
            let path = format!("{dir}/timing-{n}.json");
            if let Err(e) = std::fs::write(&path, text) {
                eprintln!("quality_table: {path}: {e}");
                std::process::exit(1);
            }
        }
    }
    let mut out = String::new();
    let _ = write!(out, "| case | vertices |");
    for name in &names {
        let _ = write!(out, " {name} error % |");
    }
    for name in &names {
        let _ = write!(out, " {name} area % |");
    }
    let _ = write!(out, " truth folded |");
    for name in &names {
        let _ = write!(out, " {name} folded |");
    }
    for name in &names {
        let _ = write!(out, " {name} non-monotonic |");
    }
    out.push('\n');
    let _ = writeln!(out, "|{}", "---|".repeat(3 + 4 * names.len()));
    for (case, scores) in cases.iter().zip(&all) {
        let n = case.limb.outline(&case.a).len();
        let _ = write!(out, "| {} | {n} |", case.name);
        for s in scores {
            let _ = write!(out, " {:.3} |", 100.0 * s.error);
        }
        for s in scores {
            let _ = write!(out, " {:.3} |", 100.0 * s.area);
        }
        let _ = write!(out, " {}/{FRAMES} |", truth_folded(case));
        for s in scores {
            let _ = write!(out, " {}/{FRAMES} |", s.folded);
        }
        for s in scores {
            let _ = write!(out, " {} |", s.non_monotonic);
        }
        out.push('\n');
    }
    print!("{out}");
    println!();
    print!("{}", real_table(&names, &methods));
}
