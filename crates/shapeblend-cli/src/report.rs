//! `shapeblend report`: the quality of every method on one pair of keys, side by side.
//!
//! For each method ([`methods`]: linear paths, the edge tweak, and further closures as the
//! library gains them) the keys are blended into `--frames` evenly spaced in-betweens and each
//! frame is measured with [`shapeblend::metrics`]: signed area, perimeter, largest and mean
//! relative change of edge lengths against the interpolated lengths of eq. 5, the closure gap
//! and tweak of the intrinsic methods, and the self-intersections (pairs of crossing or
//! touching non-adjacent edges of one contour, the first pair named). Over the whole sequence
//! the report counts the vertices whose turning angle changes non-monotonically (section 4,
//! tolerance [`shapeblend::metrics::ANGLE_TOL`]). Shapes of several contours add up areas,
//! perimeters and counts over contours and take the largest changes. Crossings between two
//! different contours (a hole drifting through its outline) are not self-intersections; they
//! are counted apart, as `contour_crossings` (pairs of edges of two contours that cross or
//! touch, [`shapeblend::metrics::crossings_among_capped`]) with the first pair named.
//!
//! The in-betweens of untrusted keys can crowd many edges into one cell of the grid that
//! finds the self-intersections, which makes the count quadratic. Each contour of each frame is
//! therefore counted by [`shapeblend::metrics::self_intersections_capped`] with a cap of
//! [`MAX_FRAME_PAIR_TESTS`] candidate edge-pair tests, the cap of the keys' check
//! ([`crate::crossing::MAX_PAIR_TESTS`], 20 million, about 0.2 s in a release build). Outlines
//! of even edge lengths need far fewer (a wavy 10⁵-vertex ring fewer than 3 per vertex), so
//! reports of 10⁵-vertex keys stay fast and complete. When a frame's count stops at the cap it
//! is a lower bound: the JSON says `"self_intersections_complete": false` for that frame (true
//! otherwise; the method's `"frames_with_incomplete_self_intersections"` counts them), and the
//! text table shows the count as `≥N` and says how many frames were not fully checked. The
//! crossings between each pair of contours are counted with the same cap
//! ([`shapeblend::metrics::crossings_among_capped`]; pairs whose bounding boxes are apart are
//! skipped in O(1), so many small contours stay cheap); a count cut short gives
//! `"contour_crossings_complete": false` for the frame and is counted by the method's
//! `"frames_with_incomplete_contour_crossings"`.
//!
//! Formats: `json` (`{"methods": {"linear": {"frames": [{"t", "area", "perimeter",
//! "self_intersections", "self_intersections_complete", "contour_crossings",
//! "contour_crossings_complete", "max_length_change", …}], "non_monotonic_angles": …}, …}}`), `text`
//! (a table per method) and `svg` (signed area and largest length change over `t`, one line
//! per method, on value axes with round ticks whose left margin fits the labels; on the area
//! chart a ring marks each frame that self-intersects, a cross each frame whose contours cross
//! each other, and a dashed square each frame whose crossing counts were cut short by the
//! cap, explained in a key and a note under the legend).

use std::fmt::Write as _;
use std::path::PathBuf;

use kurbo::Point;
use serde_json::{json, Value};
use shapeblend::metrics::{crossings_among_capped, AngleTracker, FrameMetrics, ANGLE_TOL};
use shapeblend::{Blend, BlendOptions, Closure, Method, ShapeBlend};

use crate::fail::{from_lib, Failure};
use crate::keys;
use crate::options::BlendArgs;
use crate::output;
use shapeblend::{ContourPair, Outline, Ring};
use shapeblend_io::ReadOptions;
use shapeblend_io::{charts_svg, Chart, Legend, Mark, MarkKind, Series};

/// Output formats of the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// A readable table per method.
    Text,
    /// Machine-readable JSON.
    Json,
    /// Small charts of area and length change over t.
    Svg,
}

/// Options of `shapeblend report`.
#[derive(clap::Args, Debug)]
pub struct ReportCmd {
    /// First key (t = 0), as for `blend` (`x.json`, `x.svg#id`, `font.ttf#A`, …); closed
    /// contours only.
    a: String,
    /// Second key (t = 1).
    b: String,
    /// Number of evenly spaced frames, t = k/(N−1).
    #[arg(long, default_value_t = 11)]
    frames: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Placement options (anchor, angle line, turns) apply to every method; --method and
    /// --closure are ignored, since every method is reported.
    #[command(flatten)]
    blend: BlendArgs,
    /// Output file; `-` or absent for standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Largest number of frames of one report.
pub const MAX_REPORT_FRAMES: usize = 10_000;

/// Most candidate edge pairs the self-intersection count of one contour of one frame may test
/// (the keys' cap); see the module documentation.
pub const MAX_FRAME_PAIR_TESTS: u64 = crate::crossing::MAX_PAIR_TESTS;

/// The methods compared, in order: their names in the report and their options, built on
/// `base` (placement, wire settings, constraints). `edges` is the edge tweak alone, so it
/// drops the area and distance constraints (which imply the wire); `wire` and `auto` keep them.
pub fn methods(base: &BlendOptions) -> Vec<(&'static str, BlendOptions)> {
    let with = |method: Method, closure: Closure| BlendOptions {
        method,
        closure,
        ..base.clone()
    };
    vec![
        ("linear", with(Method::Linear, base.closure)),
        (
            "edges",
            BlendOptions {
                keep_area: false,
                distances: Vec::new(),
                ..with(Method::Intrinsic, Closure::EdgeTweak)
            },
        ),
        ("wire", with(Method::Intrinsic, Closure::Wire)),
        ("auto", with(Method::Intrinsic, Closure::Auto)),
    ]
}

/// The name of a closure in the report.
fn closure_name(c: Closure) -> &'static str {
    match c {
        Closure::EdgeTweak => "edges",
        Closure::Wire => "wire",
        Closure::Auto => "auto",
        _ => "other",
    }
}

/// The measures of one frame, over all contours.
#[derive(Clone, Debug, Default)]
pub struct FrameRow {
    /// Blend parameter.
    pub t: f64,
    /// Sum of signed areas.
    pub area: f64,
    /// Sum of perimeters.
    pub perimeter: f64,
    /// Largest relative length change.
    pub max_length_change: f64,
    /// Mean relative length change over all edges.
    pub mean_length_change: f64,
    /// Largest closure gap before the tweak.
    pub closure_gap: f64,
    /// Largest relative tweak.
    pub max_relative_tweak: f64,
    /// Pairs of crossing non-adjacent edges (a lower bound if
    /// [`self_intersections_incomplete`](FrameRow::self_intersections_incomplete)).
    pub self_intersections: usize,
    /// Whether the count of some contour stopped at the cap ([`MAX_FRAME_PAIR_TESTS`]).
    pub self_intersections_incomplete: bool,
    /// The first such pair: contour and edges.
    pub first_crossing: Option<(usize, usize, usize)>,
    /// Pairs of edges of two different contours that cross or touch (a lower bound if
    /// [`contour_crossings_incomplete`](FrameRow::contour_crossings_incomplete)).
    pub contour_crossings: usize,
    /// Whether the count of some pair of contours stopped at the cap ([`MAX_FRAME_PAIR_TESTS`]).
    pub contour_crossings_incomplete: bool,
    /// The first such pair: `(contour, edge)` of each, the first contour lower.
    pub first_contour_crossing: Option<((usize, usize), (usize, usize))>,
    /// The closure that produced the frame (of its first contour; `None` for linear paths).
    pub closure: Option<&'static str>,
    /// Largest number of wire iterations over the contours.
    pub wire_iterations: usize,
}

/// The report of one method.
#[derive(Clone, Debug)]
pub struct MethodReport {
    /// Method name.
    pub name: &'static str,
    /// One row per frame.
    pub frames: Vec<FrameRow>,
    /// Vertices whose turning angle is not monotone over the sequence.
    pub non_monotonic_angles: usize,
    /// The first such vertex: contour and vertex.
    pub first_non_monotonic: Option<(usize, usize)>,
}

/// The measured contours: the rings of both keys, and for each contour the distance pairs of
/// `--distance C:I,J` on it (contours beyond the end of `distances` have none).
type Measured<'a> = (&'a [Ring], &'a [Ring], &'a [Vec<(usize, usize)>]);

/// Blend `a` into `b` by one method (`options`, with `distances[k]` added to those of contour
/// `k`) and measure every one of `frames` evenly spaced frames.
///
/// Frames are taken in order of `t`, all contours of one frame together, so that the pairs of
/// contours can be checked against each other ([`crossings_among_capped`]: one scan of each
/// contour for its bounding box, then O(1) for a pair of contours whose boxes are apart; only
/// pairs whose boxes overlap are tested, with the cap `max_pair_tests` per pair).
/// Self-intersections are counted with the cap `max_pair_tests` per contour (the report uses
/// [`MAX_FRAME_PAIR_TESTS`]).
fn measure_capped(
    name: &'static str,
    (a, b, distances): Measured<'_>,
    options: &BlendOptions,
    frames: usize,
    context: &str,
    max_pair_tests: u64,
) -> Result<MethodReport, Failure> {
    if a.len() != b.len() {
        return Err(Failure::input(format!(
            "{context}: the keys have {} and {} contours; pairing by order needs equal counts",
            a.len(),
            b.len()
        )));
    }
    let pairs: Vec<ContourPair> = a
        .iter()
        .zip(b)
        .map(|(x, y)| ContourPair::Matched(Outline::Closed(x.clone()), Outline::Closed(y.clone())))
        .collect();
    let blend = ShapeBlend::new(&pairs, |k| {
        crate::matching::with_contour_distances(options, distances, k)
    });
    let blend = blend.map_err(|e| from_lib(context, e))?;
    let contours: Vec<&Blend> = blend.contours().collect();
    let mut sequences: Vec<_> = contours.iter().map(|c| c.sequence(frames)).collect();
    let mut angles = vec![AngleTracker::new(ANGLE_TOL); contours.len()];
    let mut rows = Vec::with_capacity(frames);
    for t in shapeblend::frame_times(frames) {
        let mut row = FrameRow {
            t,
            ..FrameRow::default()
        };
        // (contour, points) of this frame.
        let mut outlines: Vec<(usize, Vec<Point>)> = Vec::with_capacity(contours.len());
        for (k, (contour, sequence)) in contours.iter().zip(&mut sequences).enumerate() {
            let Some(frame) = sequence.next() else {
                continue;
            };
            let frame = frame.map_err(|e| from_lib(context, e))?;
            if frame
                .points
                .iter()
                .any(|p| !(p.x.is_finite() && p.y.is_finite()))
            {
                return Err(Failure::input(format!(
                    "{context}: the {name} in-between at t = {} is not finite (coordinates too large?)",
                    frame.t
                )));
            }
            let m = FrameMetrics::measure_capped(
                &frame.points,
                &contour.interpolated_lengths(frame.t),
                max_pair_tests,
            );
            let n = frame.points.len();
            row.area += m.area;
            row.perimeter += m.perimeter;
            row.max_length_change = row.max_length_change.max(m.length.max);
            row.mean_length_change += m.length.mean * n as f64;
            row.closure_gap = row.closure_gap.max(frame.diagnostics.closure_gap);
            row.max_relative_tweak = row
                .max_relative_tweak
                .max(frame.diagnostics.max_relative_tweak);
            row.self_intersections += m.crossings.count;
            row.self_intersections_incomplete |= !m.crossings.complete;
            if row.closure.is_none() {
                row.closure = frame.diagnostics.closure.map(closure_name);
            }
            row.wire_iterations = row.wire_iterations.max(frame.diagnostics.iterations);
            if row.first_crossing.is_none() {
                row.first_crossing = m.crossings.first.map(|(i, j)| (k, i, j));
            }
            angles[k].push(&frame.points);
            outlines.push((k, frame.points));
        }
        let polygons: Vec<&[Point]> = outlines.iter().map(|(_, p)| p.as_slice()).collect();
        let c = crossings_among_capped(&polygons, max_pair_tests);
        row.contour_crossings = c.count;
        row.contour_crossings_incomplete = !c.complete;
        row.first_contour_crossing = c
            .first
            .map(|((n, i), (m, j))| ((outlines[n].0, i), (outlines[m].0, j)));
        rows.push(row);
    }
    let edges_total: usize = contours.iter().map(|c| c.len()).sum();
    for row in &mut rows {
        row.mean_length_change /= edges_total.max(1) as f64;
    }
    let mut report = MethodReport {
        name,
        frames: rows,
        non_monotonic_angles: 0,
        first_non_monotonic: None,
    };
    for (k, tracker) in angles.iter().enumerate() {
        let nm = tracker.finish();
        report.non_monotonic_angles += nm.count;
        if report.first_non_monotonic.is_none() {
            report.first_non_monotonic = nm.first.map(|v| (k, v));
        }
    }
    Ok(report)
}

/// The report as JSON.
pub fn to_json(reports: &[MethodReport]) -> Value {
    let mut methods = serde_json::Map::new();
    for r in reports {
        let frames: Vec<Value> = r
            .frames
            .iter()
            .map(|f| {
                json!({
                    "t": f.t,
                    "area": f.area,
                    "perimeter": f.perimeter,
                    "self_intersections": f.self_intersections,
                    "self_intersections_complete": !f.self_intersections_incomplete,
                    "first_crossing": f.first_crossing.map(|(c, i, j)| json!({"contour": c, "edges": [i, j]})),
                    "contour_crossings": f.contour_crossings,
                    "contour_crossings_complete": !f.contour_crossings_incomplete,
                    "first_contour_crossing": f.first_contour_crossing.map(|((k, i), (l, j))| json!({"contours": [k, l], "edges": [i, j]})),
                    "max_length_change": f.max_length_change,
                    "mean_length_change": f.mean_length_change,
                    "closure_gap": f.closure_gap,
                    "max_relative_tweak": f.max_relative_tweak,
                    "closure": f.closure,
                    "wire_iterations": f.wire_iterations,
                })
            })
            .collect();
        methods.insert(
            r.name.to_string(),
            json!({
                "frames": frames,
                "non_monotonic_angles": r.non_monotonic_angles,
                "first_non_monotonic": r.first_non_monotonic.map(|(c, v)| json!({"contour": c, "vertex": v})),
                "frames_with_self_intersections": r.frames.iter().filter(|f| f.self_intersections > 0).count(),
                "frames_with_contour_crossings": r.frames.iter().filter(|f| f.contour_crossings > 0).count(),
                "frames_with_incomplete_self_intersections": incomplete_frames(r),
                "frames_with_incomplete_contour_crossings": r.frames.iter().filter(|f| f.contour_crossings_incomplete).count(),
            }),
        );
    }
    json!({ "methods": methods, "angle_tolerance": ANGLE_TOL })
}

/// How many frames of a method have a self-intersection count that stopped at the cap.
fn incomplete_frames(r: &MethodReport) -> usize {
    r.frames
        .iter()
        .filter(|f| f.self_intersections_incomplete)
        .count()
}

/// A frame's self-intersection count for the text table: `≥N` when it stopped at the cap.
fn crosses(f: &FrameRow) -> String {
    if f.self_intersections_incomplete {
        format!("≥{}", f.self_intersections)
    } else {
        f.self_intersections.to_string()
    }
}

/// The report as a text table per method.
pub fn to_text(reports: &[MethodReport]) -> String {
    let mut s = String::new();
    for r in reports {
        let folded = r.frames.iter().filter(|f| f.self_intersections > 0).count();
        let cut = r.frames.iter().filter(|f| f.contour_crossings > 0).count();
        let unchecked = incomplete_frames(r);
        let unchecked_between = r
            .frames
            .iter()
            .filter(|f| f.contour_crossings_incomplete)
            .count();
        let _ = writeln!(
            s,
            "{}: {} frame(s) with self-intersections, {} with contours crossing each other, {} vertex angle(s) non-monotonic{}{}{}",
            r.name,
            folded,
            cut,
            r.non_monotonic_angles,
            r.first_non_monotonic
                .map(|(c, v)| format!(" (first: contour {c}, vertex {v})"))
                .unwrap_or_default(),
            if unchecked > 0 {
                format!("; {unchecked} frame(s) not fully checked for self-intersections (counts marked ≥)")
            } else {
                String::new()
            },
            if unchecked_between > 0 {
                format!("; {unchecked_between} frame(s) not fully checked for crossings between contours")
            } else {
                String::new()
            }
        );
        let _ = writeln!(
            s,
            "  {:>6}  {:>12}  {:>12}  {:>10}  {:>10}  {:>10}  {:>10}  {:>7}  first crossing",
            "t", "area", "perimeter", "max dL/L", "mean dL/L", "gap", "tweak", "crosses"
        );
        for f in &r.frames {
            let _ = writeln!(
                s,
                "  {:>6.3}  {:>12.6}  {:>12.6}  {:>10.3e}  {:>10.3e}  {:>10.3e}  {:>10.3e}  {:>7}  {}",
                f.t,
                f.area,
                f.perimeter,
                f.max_length_change,
                f.mean_length_change,
                f.closure_gap,
                f.max_relative_tweak,
                crosses(f),
                f.first_crossing
                    .map(|(c, i, j)| format!("contour {c}: edges {i} and {j}"))
                    .unwrap_or_else(|| "-".to_string())
            );
        }
        s.push('\n');
    }
    s
}

/// Whether some crossing count of a frame (self-intersections or crossings between contours)
/// stopped at the cap, so that it is a lower bound.
fn cut_short(f: &FrameRow) -> bool {
    f.self_intersections_incomplete || f.contour_crossings_incomplete
}

/// The report as an SVG document: signed area and largest length change over `t`, one
/// coloured line per method (earlier methods wider, so that lines that coincide stay visible),
/// with a legend. On the area chart, rings mark the frames that self-intersect, crosses the
/// frames whose contours cross each other, and dashed squares the frames whose crossing
/// counts were cut short by the cap; a key under the legend explains the markers (the squares
/// only when there are such frames, with a note), and a method's counts of frames in the
/// legend are shown as `≥N` if any of them was cut short. The left margin of each chart fits
/// its widest tick label.
pub fn to_svg(reports: &[MethodReport]) -> String {
    let unchecked: usize = reports
        .iter()
        .map(|r| r.frames.iter().filter(|f| cut_short(f)).count())
        .sum();
    let any_between = reports
        .iter()
        .flat_map(|r| &r.frames)
        .any(|f| f.contour_crossings > 0 || f.contour_crossings_incomplete);
    let series = |value: &dyn Fn(&FrameRow) -> f64, marked: bool| -> Vec<Series> {
        reports
            .iter()
            .map(|r| Series {
                points: r.frames.iter().map(|f| (f.t, value(f))).collect(),
                marks: if marked { frame_marks(r) } else { Vec::new() },
            })
            .collect()
    };
    let charts = [
        Chart {
            title: "signed area".into(),
            series: series(&|f| f.area, true),
        },
        Chart {
            title: "largest relative length change".into(),
            series: series(&|f| f.max_length_change, false),
        },
    ];
    let texts = reports
        .iter()
        .map(|r| {
            let folded = r.frames.iter().filter(|f| f.self_intersections > 0).count();
            let at_least = if incomplete_frames(r) > 0 { "≥" } else { "" };
            let mut text = format!("{} ({at_least}{folded} frames folded", r.name);
            if any_between {
                let between = r.frames.iter().filter(|f| f.contour_crossings > 0).count();
                let at_least = if r.frames.iter().any(|f| f.contour_crossings_incomplete) {
                    "≥"
                } else {
                    ""
                };
                let _ = write!(text, ", {at_least}{between} with contours crossing");
            }
            text.push(')');
            text
        })
        .collect();
    let mut marks = vec![
        (MarkKind::Ring, "frame self-intersects".to_string()),
        (MarkKind::Cross, "contours cross each other".to_string()),
    ];
    if unchecked > 0 {
        marks.push((
            MarkKind::Square,
            "dashed squares: not fully checked".to_string(),
        ));
    }
    let legend = Legend {
        series: texts,
        marks,
        note: (unchecked > 0).then(|| format!("Dashed squares: {unchecked} frame(s) whose crossing counts stopped at the pair-test cap; their counts are lower bounds.")),
    };
    charts_svg(&charts, &legend)
}

/// The marks of a method's frames on the area chart: a ring (class `self-intersection`) on
/// every frame that crosses itself, a cross (class `contour-crossing`) on every frame whose
/// contours cross each other, and a dashed square (class `cut-short`) on every frame whose
/// crossing counts were cut short by the cap ([`cut_short`]), each with a tooltip.
fn frame_marks(r: &MethodReport) -> Vec<Mark> {
    let mut marks = Vec::new();
    for (k, f) in r.frames.iter().enumerate() {
        let at = format!("{}, t = {:.3}", r.name, f.t);
        let mut mark = |kind, class: &str, tooltip: String| {
            marks.push(Mark {
                point: k,
                kind,
                class: class.to_string(),
                tooltip,
            })
        };
        if f.self_intersections > 0 {
            mark(
                MarkKind::Ring,
                "self-intersection",
                format!("{at}: {} pair(s) of edges of one contour cross", crosses(f)),
            );
        }
        if f.contour_crossings > 0 {
            let at_least = if f.contour_crossings_incomplete {
                "≥"
            } else {
                ""
            };
            mark(
                MarkKind::Cross,
                "contour-crossing",
                format!(
                    "{at}: {at_least}{} pair(s) of edges of two contours cross",
                    f.contour_crossings
                ),
            );
        }
        if cut_short(f) {
            mark(
                MarkKind::Square,
                "cut-short",
                format!("{at}: crossing counts cut short by the pair-test cap (lower bounds)"),
            );
        }
    }
    marks
}

/// Run the report.
pub fn run(cmd: &ReportCmd) -> Result<(), Failure> {
    if cmd.frames == 0 || cmd.frames > MAX_REPORT_FRAMES {
        return Err(Failure::usage(format!(
            "--frames must be between 1 and {MAX_REPORT_FRAMES}, got {}",
            cmd.frames
        )));
    }
    let read = ReadOptions::default();
    let a = keys::read_key(&cmd.a, &read, keys::Crossings::default())?;
    let b = keys::read_key(&cmd.b, &read, keys::Crossings::default())?;
    let context = format!("{}, {}", a.name, b.name);
    let matched = crate::matching::match_keys(&a, &b, &cmd.blend)?;
    for note in &matched.notes {
        eprintln!("shapeblend: note: {note}");
    }
    let (ra, rb, kept) = rings(&matched.pairs, &context)?;
    // The distances of `--distance C:I,J`, by measured ring.
    let distances: Vec<Vec<(usize, usize)>> = kept
        .iter()
        .map(|&k| matched.distances.get(k).cloned().unwrap_or_default())
        .collect();
    cmd.blend.check_turns(1)?;
    let base = cmd.blend.options();
    let reports = methods(&base)
        .into_iter()
        .map(|(name, options)| {
            // The edge tweak alone keeps no distances (see `methods`).
            let edges =
                options.method == Method::Intrinsic && options.closure == Closure::EdgeTweak;
            let extra: &[Vec<(usize, usize)>] = if edges { &[] } else { &distances };
            let contours = (&ra[..], &rb[..], extra);
            measure_capped(
                name,
                contours,
                &options,
                cmd.frames,
                &context,
                MAX_FRAME_PAIR_TESTS,
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let text = match cmd.format {
        Format::Json => {
            let mut j = to_json(&reports).to_string();
            j.push('\n');
            j
        }
        Format::Text => to_text(&reports),
        Format::Svg => to_svg(&reports),
    };
    match cmd.output.as_deref() {
        None => output::write_stdout(text.as_bytes()),
        Some(p) if p.as_os_str() == "-" => output::write_stdout(text.as_bytes()),
        Some(p) => shapeblend_io::write_atomic(p, text.as_bytes())
            .map_err(|e| Failure::input(e.to_string())),
    }
}

/// The matched closed contours of both keys, and the index in `pairs` of each. The measures
/// are of rings: open polylines and contours that grow from or shrink to a point are left
/// out, with a note on standard error.
#[allow(clippy::type_complexity)]
fn rings(
    pairs: &[ContourPair],
    context: &str,
) -> Result<(Vec<Ring>, Vec<Ring>, Vec<usize>), Failure> {
    let (mut ra, mut rb, mut kept) = (Vec::new(), Vec::new(), Vec::new());
    for (k, p) in pairs.iter().enumerate() {
        match p {
            ContourPair::Matched(Outline::Closed(a), Outline::Closed(b)) => {
                ra.push(a.clone());
                rb.push(b.clone());
                kept.push(k);
            }
            _ => eprintln!(
                "shapeblend: note: {context}: contour {k} is open or has no partner; the report measures matched closed contours only"
            ),
        }
    }
    if ra.is_empty() {
        return Err(Failure::input(format!(
            "{context}: no matched closed contours to measure"
        )));
    }
    Ok((ra, rb, kept))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A regular polygon of `n` vertices: simple, so it has no self-intersections.
    fn polygon(n: usize, r: f64) -> Ring {
        let points = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        Ring::new(points).expect("a regular polygon is a valid ring")
    }

    /// The SVG of a report marks exactly the frames whose JSON says a crossing count is
    /// incomplete: one dashed square each (and a note), none and no note when all are complete.
    fn assert_svg_marks(svg: &str, json: &Value) {
        let methods = json["methods"].as_object().expect("methods");
        let cut = methods
            .values()
            .flat_map(|m| m["frames"].as_array().expect("frames"))
            .filter(|f| {
                f["self_intersections_complete"] == false
                    || f["contour_crossings_complete"] == false
            })
            .count();
        assert_eq!(
            svg.matches("<rect class=\"cut-short\"").count(),
            cut,
            "{svg}"
        );
        let note = "frame(s) whose crossing counts stopped at the pair-test cap";
        assert_eq!(svg.contains(note), cut > 0, "{svg}");
        assert_eq!(svg.contains("squares: not fully checked"), cut > 0, "{svg}");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    }

    /// A count cut short by the cap is marked in the JSON (an added key; the old ones stay) and
    /// in the text; a complete one is not.
    #[test]
    fn capped_self_intersection_counts_are_marked() {
        let (a, b) = (vec![polygon(100, 1.0)], vec![polygon(100, 2.0)]);
        let base = BlendOptions::default();
        let run = |cap: u64| -> Vec<MethodReport> {
            methods(&base)
                .into_iter()
                .map(|(name, o)| measure_capped(name, (&a, &b, &[]), &o, 2, "a, b", cap))
                .collect::<Result<_, _>>()
                .unwrap_or_else(|f| panic!("{}", f.message))
        };
        // Every in-between is a scaled 100-gon. Its adjacent edges share a vertex, hence a grid
        // cell, and each such pair costs a test: at least 100, so a cap of 10 stops the count
        // with nothing found; the default cap lets it finish.
        let (cut, full) = (run(10), run(MAX_FRAME_PAIR_TESTS));
        for (reports, complete) in [(&cut, false), (&full, true)] {
            let json = to_json(reports);
            for r in reports.iter() {
                let m = &json["methods"][r.name];
                let frames = m["frames"].as_array().expect("frames");
                assert_eq!(frames.len(), 2);
                for f in frames {
                    assert_eq!(f["self_intersections"], 0, "{f}");
                    assert_eq!(f["self_intersections_complete"], complete, "{f}");
                    for key in [
                        "t",
                        "area",
                        "perimeter",
                        "first_crossing",
                        "contour_crossings",
                    ] {
                        assert!(f.get(key).is_some(), "{key} missing from {f}");
                    }
                }
                assert_eq!(m["frames_with_self_intersections"], 0);
                let unchecked = if complete { 0 } else { 2 };
                assert_eq!(m["frames_with_incomplete_self_intersections"], unchecked);
            }
            let svg = to_svg(reports);
            assert_svg_marks(&svg, &json);
            let text = to_text(reports);
            assert_eq!(text.contains("≥0"), !complete, "{text}");
            assert_eq!(
                text.contains(
                    "; 2 frame(s) not fully checked for self-intersections (counts marked ≥)"
                ),
                !complete,
                "{text}"
            );
        }
    }

    #[test]
    fn capped_contour_crossing_counts_are_marked() {
        // An outline and a hole of the same size, the hole shifted half a radius: every
        // in-between has contours that cut each other. Their edges share grid cells, so a cap of
        // one pair test stops the count; the default cap lets it finish.
        let shifted = |r: Ring, dx: f64| {
            Ring::new(
                r.points()
                    .iter()
                    .map(|p| *p + kurbo::Vec2::new(dx, 0.0))
                    .collect(),
            )
            .unwrap()
        };
        let a = vec![polygon(40, 1.0), shifted(polygon(40, 1.0), 0.5)];
        let b = vec![polygon(40, 2.0), shifted(polygon(40, 2.0), 1.0)];
        let o = BlendOptions::default();
        for (cap, complete) in [(1, false), (MAX_FRAME_PAIR_TESTS, true)] {
            let r = measure_capped("edges", (&a, &b, &[]), &o, 3, "a, b", cap)
                .unwrap_or_else(|f| panic!("{}", f.message));
            let json = to_json(std::slice::from_ref(&r));
            let m = &json["methods"]["edges"];
            for f in m["frames"].as_array().expect("frames") {
                assert_eq!(f["contour_crossings_complete"], complete, "{f}");
                if complete {
                    assert!(f["contour_crossings"].as_u64() > Some(0), "{f}");
                }
            }
            let unchecked = if complete { 0 } else { 3 };
            assert_eq!(m["frames_with_incomplete_contour_crossings"], unchecked);
            assert_svg_marks(&to_svg(std::slice::from_ref(&r)), &json);
            let text = to_text(std::slice::from_ref(&r));
            let note = "; 3 frame(s) not fully checked for crossings between contours";
            assert_eq!(text.contains(note), !complete, "{text}");
        }
    }

    /// The value axis and the markers of the SVG charts.
    mod chart {
        use super::*;

        fn shifted(r: Ring, dx: f64) -> Ring {
            Ring::new(
                r.points()
                    .iter()
                    .map(|p| *p + kurbo::Vec2::new(dx, 0.0))
                    .collect(),
            )
            .unwrap()
        }

        fn reports(a: &[Ring], b: &[Ring]) -> Vec<MethodReport> {
            methods(&BlendOptions::default())
                .into_iter()
                .map(|(name, o)| {
                    measure_capped(name, (a, b, &[]), &o, 11, "a, b", MAX_FRAME_PAIR_TESTS)
                })
                .collect::<Result<_, _>>()
                .unwrap_or_else(|f| panic!("{}", f.message))
        }

        /// How many frames of all methods satisfy `p`.
        fn frames(reports: &[MethodReport], p: impl Fn(&FrameRow) -> bool) -> usize {
            reports
                .iter()
                .flat_map(|r| &r.frames)
                .filter(|f| p(f))
                .count()
        }

        /// Frames whose contours cross each other get a cross, a marker of its own that the
        /// key explains; keys whose contours stay apart get none.
        #[test]
        fn crossing_contours_are_marked() {
            // An outline and a same-sized hole shifted by half a radius cut each other in every
            // frame; two rings five radii apart never meet.
            let crossing = (
                vec![polygon(40, 1.0), shifted(polygon(40, 1.0), 0.5)],
                vec![polygon(40, 2.0), shifted(polygon(40, 2.0), 1.0)],
            );
            let apart = (
                vec![polygon(40, 1.0), shifted(polygon(40, 1.0), 5.0)],
                vec![polygon(40, 2.0), shifted(polygon(40, 2.0), 10.0)],
            );
            for ((a, b), cross) in [(crossing, true), (apart, false)] {
                let r = reports(&a, &b);
                let svg = to_svg(&r);
                let crossed = frames(&r, |f| f.contour_crossings > 0);
                assert_eq!(crossed > 0, cross, "{svg}");
                assert_eq!(
                    svg.matches("class=\"contour-crossing\"").count(),
                    crossed,
                    "{svg}"
                );
                // Not a ring: those are for self-intersections, and there are none.
                assert_eq!(frames(&r, |f| f.self_intersections > 0), 0);
                assert!(!svg.contains("class=\"self-intersection\""), "{svg}");
                assert!(svg.contains("contours cross each other"), "{svg}");
                // The legend counts them per method when there are any.
                assert_eq!(svg.contains("with contours crossing"), cross, "{svg}");
            }
        }

        /// The arm of `shapeblend demo` folds under linear paths: rings, one per folded frame,
        /// and no crosses (it is one contour).
        #[test]
        fn folded_frames_are_ringed() {
            let (a, b) = crate::demo::demo_arm();
            let (a, b) = (vec![Ring::new(a).unwrap()], vec![Ring::new(b).unwrap()]);
            let r = reports(&a, &b);
            let svg = to_svg(&r);
            let folded = frames(&r, |f| f.self_intersections > 0);
            assert!(folded > 0);
            assert_eq!(
                svg.matches("class=\"self-intersection\"").count(),
                folded,
                "{svg}"
            );
            assert!(!svg.contains("class=\"contour-crossing\""), "{svg}");
        }
    }
}
