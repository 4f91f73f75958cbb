//! `shapeblend blend`: read two keys, match their contours, blend, write.

use shapeblend::{BlendOptions, ContourPair, Method, Outline, ShapeBlend, ShapeFrame};
use shapeblend_io::{Color, Contour, FrameData, OutputOptions, Overlays, ReadOptions, SheetLayout};

use crate::fail::{from_lib, Failure};
use crate::keys::read_key;
use crate::options::{BlendArgs, FormatArg, IoArgs, SheetArg};
use crate::output::{to_frame_data, write_panels, write_stdout};

/// Options of `shapeblend blend`.
#[derive(clap::Args, Debug)]
pub struct BlendCmd {
    /// First key (t = 0): `x.json`, `x.svg`, `x.svg#id`, `font.ttf#A`, `font.ttf#g@wght=900`.
    pub a: String,
    /// Second key (t = 1, or the second of several).
    pub b: String,
    /// Further keys: with three or more the in-betweens move through every key, smoothly (C¹),
    /// the last at t = 1.
    #[arg(value_name = "MORE")]
    pub more: Vec<String>,
    /// Times of the keys, comma-separated and increasing, e.g. 0,0.4,1 (scaled so that the
    /// first is t = 0 and the last t = 1) [default: evenly spaced].
    #[arg(long = "key-times", allow_hyphen_values = true)]
    pub key_times: Option<String>,
    /// Blend parameter of one frame (repeatable).
    #[arg(long = "t", allow_hyphen_values = true)]
    pub t: Vec<f64>,
    /// Number of evenly spaced frames, t = k/(N−1) [default: 11 when no --t is given].
    #[arg(long)]
    pub frames: Option<usize>,
    /// Allow --t outside [0, 1] (within [−100, 101]).
    #[arg(long)]
    pub extrapolate: bool,
    /// Timing of the frames, as CSS: linear, ease, ease-in, ease-out, ease-in-out,
    /// cubic-bezier(x1,y1,x2,y2), steps(n[,position]), step-start, step-end (one per segment
    /// between keys; two keys have one). Frame k of N shows t = easing(k/(N−1)).
    #[arg(long, default_value = "linear")]
    pub ease: String,
    /// Length of the animation in seconds: round(duration × fps) frames, both keys included
    /// (instead of --frames).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    #[command(flatten)]
    pub blend: BlendArgs,
    #[command(flatten)]
    pub io: IoArgs,
    /// Write the two matched keys into this folder: `a.json`, `b.json` and `a.svg`, `b.svg`
    /// (paths with one command structure, ready for CSS, SMIL or vector drawables).
    #[arg(long = "export-matched")]
    pub export_matched: Option<std::path::PathBuf>,
    /// Draw both keys with a line between every matched pair of points into this SVG file.
    #[arg(long = "show-correspondence")]
    pub show_correspondence: Option<String>,
    /// Print per-frame diagnostics on standard error.
    #[arg(long, short)]
    pub verbose: bool,
    /// Output: .json, .svg (animated, or --sheet), .gif, .png (animated PNG), a folder `dir/`
    /// or a pattern `frame-%03d.png`; `-` or absent for JSON on standard output.
    #[arg(short, long)]
    pub output: Option<String>,
}

/// Largest number of frames one run may ask for.
pub const MAX_FRAMES: usize = 100_000;

/// How far `--extrapolate` may go beyond [0, 1].
pub const MAX_EXTRAPOLATION: f64 = 100.0;

/// Most output points (frames × vertices, × 2 with `--compare`) one run may make: the frames
/// and their JSON are held in memory, so this caps what a run can take (a few hundred MB).
pub const MAX_OUTPUT_POINTS: usize = 4_000_000;

/// Most pixels one raster output may render, over all its frames (about 4 000 frames at the
/// default 480 × 480, or 15 frames at 16 384 × 16 384).
pub const MAX_RASTER_PIXELS: f64 = 4.0e9;

/// Whether each pair's contour is closed (for writing).
pub fn closed_flags(pairs: &[ContourPair]) -> Vec<bool> {
    pairs
        .iter()
        .map(|p| {
            matches!(
                p,
                ContourPair::Matched(Outline::Closed(_), _)
                    | ContourPair::Grows {
                        to: Outline::Closed(_),
                        ..
                    }
                    | ContourPair::Shrinks {
                        from: Outline::Closed(_),
                        ..
                    }
            )
        })
        .collect()
}

/// Blend every frame, checking that each is finite.
pub fn blend_frames(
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

/// The blend of `pairs` with `options` for rings, `open` for open polylines, and the distance
/// pairs `distances[k]` (of `--distance C:I,J`, see [`crate::matching::Matched::distances`])
/// added to the options of contour `k`.
pub fn shape_blend(
    pairs: &[ContourPair],
    options: &BlendOptions,
    open: &BlendOptions,
    distances: &[Vec<(usize, usize)>],
    context: &str,
) -> Result<ShapeBlend, Failure> {
    ShapeBlend::new(pairs, |k| {
        if pairs[k].is_open() {
            open.clone()
        } else {
            crate::matching::with_contour_distances(options, distances, k)
        }
    })
    .map_err(|e| from_lib(context, e))
}

/// The frames of `pairs` blended by `method` with the other settings of `options` (for rings,
/// for open polylines) and the per-contour `distances` (as in [`shape_blend`]), as the formats
/// crate's frames.
pub fn method_frames(
    pairs: &[ContourPair],
    options: (&BlendOptions, &BlendOptions),
    distances: &[Vec<(usize, usize)>],
    method: Method,
    times: &[f64],
    context: &str,
) -> Result<Vec<FrameData>, Failure> {
    let with = |o: &BlendOptions| BlendOptions {
        method,
        ..o.clone()
    };
    let blend = shape_blend(
        pairs,
        &with(options.0),
        &with(options.1),
        distances,
        context,
    )?;
    Ok(to_frame_data(
        &blend_frames(&blend, times, context)?,
        &closed_flags(pairs),
    ))
}

/// `options` with the drawn route of `--anchor-path FILE`, if that is what it names: the first
/// contour of the file (a closed one from its first vertex round to it again).
pub fn with_route(
    mut options: shapeblend::BlendOptions,
    args: &BlendArgs,
    read: &ReadOptions,
) -> Result<shapeblend::BlendOptions, Failure> {
    let Some(crate::options::AnchorPathArg::Route(spec)) = &args.anchor_path else {
        return Ok(options);
    };
    let key = read_key(spec, read, crate::keys::Crossings::Keep)?;
    let Some(first) = key.outlines.first() else {
        return Err(Failure::input(format!(
            "{spec}: the route file has no contour"
        )));
    };
    let mut points = first.points().to_vec();
    if matches!(first, Outline::Closed(_)) {
        points.push(points[0]);
    }
    let route = shapeblend::placement::Route::new(points)
        .ok_or_else(|| Failure::input(format!("{spec}: the route has no length")))?;
    options.anchor_route = Some(route);
    Ok(options)
}

/// [`MAX_OUTPUT_POINTS`] against `frames` frames of `vertices` vertices (twice with
/// `--compare`): a usage error beyond it.
pub fn check_output_points(vertices: usize, frames: usize, compare: bool) -> Result<(), Failure> {
    let panels = if compare { 2 } else { 1 };
    let points = vertices.saturating_mul(frames).saturating_mul(panels);
    if points > MAX_OUTPUT_POINTS {
        return Err(Failure::usage(format!(
            "{frames} frame(s) of {vertices} vertices{} make {points} points, more than the limit of {MAX_OUTPUT_POINTS}; ask for fewer frames",
            if compare { ", twice (--compare)," } else { "" }
        )));
    }
    Ok(())
}

/// The output's format: from its name, or `--format` (`None`: JSON on standard output).
pub fn output_kind(cmd: &BlendCmd) -> Result<Option<shapeblend_io::OutputKind>, Failure> {
    use shapeblend_io::OutputKind;
    let Some(out) = cmd.output.as_deref().filter(|o| *o != "-") else {
        if cmd.io.format.is_some() {
            return Err(Failure::usage(
                "--format lottie writes a file; give -o anim.json",
            ));
        }
        return Ok(None);
    };
    let kind = OutputKind::from_name(out).map_err(|e| Failure::usage(e.to_string()))?;
    Ok(Some(match (cmd.io.format, kind) {
        (None, kind) => kind,
        (Some(FormatArg::Lottie), OutputKind::Json | OutputKind::Lottie) => OutputKind::Lottie,
        (Some(FormatArg::Lottie), _) => {
            return Err(Failure::usage(format!(
                "--format lottie writes JSON; name the output .json or .lottie.json, not {out}"
            )))
        }
    }))
}

/// Build the output options from the flags.
pub fn output_options(
    io: &IoArgs,
    keys: Option<(&[ContourPair], bool)>,
) -> Result<OutputOptions, Failure> {
    let background = Color::parse_css(&io.background)
        .map_err(|e| Failure::usage(format!("--background: {e}")))?;
    if !(io.fps.is_finite() && io.fps > 0.0 && io.fps <= 1000.0) {
        return Err(Failure::usage("--fps must be a number in (0, 1000]"));
    }
    if io.size == 0 || io.size > 16384 {
        return Err(Failure::usage("--size must be between 1 and 16384 pixels"));
    }
    let mut overlays = Overlays::default();
    if let Some((pairs, show)) = keys {
        if show {
            let key = |first: bool| -> Vec<Contour> {
                pairs
                    .iter()
                    .filter_map(|p| match (p, first) {
                        (ContourPair::Matched(a, _), true)
                        | (ContourPair::Shrinks { from: a, .. }, true) => Some(a),
                        (ContourPair::Matched(_, b), false)
                        | (ContourPair::Grows { to: b, .. }, false) => Some(b),
                        _ => None,
                    })
                    .map(|o| Contour {
                        points: o.points().to_vec(),
                        closed: matches!(o, Outline::Closed(_)),
                    })
                    .collect()
            };
            overlays.keys = vec![key(true), key(false)];
        }
    }
    if let Some(k) = io.paths {
        let every = if k > 0 {
            k
        } else {
            let most = keys
                .map(|(pairs, _)| pairs.iter().map(pair_len).max().unwrap_or(1))
                .unwrap_or(1);
            most.div_ceil(60).max(1)
        };
        overlays.paths_every = Some(every);
    }
    Ok(OutputOptions {
        size: io.size,
        fps: io.fps,
        background,
        sheet: io.sheet.map(|s| match s {
            SheetArg::Grid => SheetLayout::Grid {
                columns: io.columns,
            },
            SheetArg::Onion => SheetLayout::Onion,
        }),
        overlays,
        lottie: io.format == Some(FormatArg::Lottie),
        keyframe_tolerance: match io.keyframe_tolerance {
            Some(t) if !(t.is_finite() && t >= 0.0) => {
                return Err(Failure::usage(format!(
                    "--keyframe-tolerance must be a number of pixels, 0 or more, got {t}"
                )))
            }
            Some(t) => t,
            None => 0.0,
        },
        ..OutputOptions::default()
    })
}

/// Options that the run could not honour are usage errors naming both sides, never ignored.
/// `kind` is the output's, `None` for JSON on standard output.
pub fn refuse_ignored_combinations(
    cmd: &BlendCmd,
    kind: Option<&shapeblend_io::OutputKind>,
) -> Result<(), Failure> {
    use shapeblend_io::OutputKind;
    cmd.blend.check_turns(1 + cmd.more.len())?;
    let out = cmd.output.as_deref().filter(|o| *o != "-");
    let target = out.map_or("JSON on standard output".to_string(), |o| format!("-o {o}"));
    let json = matches!(
        kind,
        None | Some(OutputKind::Json) | Some(OutputKind::Lottie)
    );
    let io = &cmd.io;
    if json {
        // JSON holds the frames' coordinates: nothing is drawn.
        let drawn = [
            (io.sheet.is_some(), "--sheet"),
            (io.paths.is_some(), "--paths"),
            (io.show_keys, "--show-keys"),
            (io.columns.is_some(), "--columns"),
        ];
        if let Some((_, flag)) = drawn.iter().find(|(on, _)| *on) {
            return Err(Failure::usage(format!(
                "{flag} draws on a picture, but {target} writes JSON frames; write .svg, .png, .gif or a folder/"
            )));
        }
        if io.compare.is_some() {
            return Err(Failure::usage(format!(
                "--compare draws a second blend beside this one, but {target} holds one sequence of frames; write .svg, .png, .gif or a folder/, or run --method linear on its own"
            )));
        }
    }
    if io.keyframe_tolerance.is_some() && !matches!(kind, Some(OutputKind::Lottie)) {
        return Err(Failure::usage(format!(
            "--keyframe-tolerance thins Lottie keyframes, but {target} is not a Lottie file; write .lottie.json or add --format lottie"
        )));
    }
    if io.sheet.is_some() && !matches!(kind, Some(OutputKind::Svg) | Some(OutputKind::Apng)) {
        return Err(Failure::usage(format!(
            "--sheet draws one static picture, into .svg or .png; {target} cannot hold it"
        )));
    }
    if io.columns.is_some() && !matches!(io.sheet, Some(crate::options::SheetArg::Grid)) {
        return Err(Failure::usage(
            "--columns lays out a grid sheet; add --sheet (or --sheet grid)",
        ));
    }
    let wants_wire = cmd.blend.keep_area || !cmd.blend.distances.is_empty();
    if wants_wire && cmd.blend.closure == crate::options::ClosureArg::Edges {
        let what = if cmd.blend.keep_area {
            "--keep-area"
        } else {
            "--distance"
        };
        return Err(Failure::usage(format!(
            "{what} is kept by the wire closure, but --closure edges changes edge lengths only; drop --closure edges (or use --closure wire)"
        )));
    }
    Ok(())
}

fn pair_len(p: &ContourPair) -> usize {
    match p {
        ContourPair::Matched(a, _) => a.points().len(),
        ContourPair::Grows { to, .. } => to.points().len(),
        ContourPair::Shrinks { from, .. } => from.points().len(),
    }
}

/// Run `shapeblend blend`. Warnings (repairs, self-crossing keys, folding in-betweens) are
/// printed only when the run succeeds, after the output is written; a failure prints its one
/// line and nothing else.
pub fn run(cmd: &BlendCmd) -> Result<(), Failure> {
    let mut warnings = Vec::new();
    run_collecting(cmd, &mut warnings)?;
    for w in warnings {
        if w.starts_with("note: ") {
            eprintln!("shapeblend: {w}");
        } else {
            eprintln!("shapeblend: warning: {w}");
        }
    }
    Ok(())
}

fn run_collecting(cmd: &BlendCmd, warnings: &mut Vec<String>) -> Result<(), Failure> {
    let key_times = crate::timing::key_times(cmd)?;
    let times = crate::timing::times(cmd, &key_times)?;
    if let Some(tol) = cmd.io.tolerance {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(Failure::usage("--tolerance must be a positive number"));
        }
    }
    // Check the drawing options and the output's name before any work, even when the options
    // end up unused (JSON output).
    let drawing = output_options(&cmd.io, None)?;
    let kind = output_kind(cmd)?;
    refuse_ignored_combinations(cmd, kind.as_ref())?;
    if let Some(file) = &cmd.show_correspondence {
        crate::exports::check_correspondence_file(file)?;
    }
    if let Some(kind) = &kind {
        let raster = !matches!(
            kind,
            shapeblend_io::OutputKind::Svg
                | shapeblend_io::OutputKind::Json
                | shapeblend_io::OutputKind::Lottie
        );
        let frames = if cmd.io.sheet.is_some() {
            1
        } else {
            times.len()
        } as f64;
        let pixels = frames * f64::from(cmd.io.size) * f64::from(cmd.io.size);
        if raster && pixels > MAX_RASTER_PIXELS {
            return Err(Failure::usage(format!(
                "{frames} frame(s) of {0}×{0} pixels is more than the limit of {MAX_RASTER_PIXELS:e} pixels; ask for fewer frames or a smaller --size",
                cmd.io.size
            )));
        }
    }
    if !cmd.more.is_empty() {
        return crate::sequence_cmd::run(cmd, &times, &key_times, warnings);
    }
    let read = ReadOptions {
        tolerance: cmd.io.tolerance,
    };
    let a = read_key(&cmd.a, &read, cmd.io.crossings())?;
    let b = read_key(&cmd.b, &read, cmd.io.crossings())?;
    let context = format!("{}, {}", a.name, b.name);
    let matched = crate::matching::match_keys(&a, &b, &cmd.blend)?;
    let pairs = matched.pairs;
    let vertices: usize = pairs.iter().map(pair_len).sum();
    check_output_points(vertices, times.len(), cmd.io.compare.is_some())?;
    warnings.extend(a.warnings.iter().cloned());
    warnings.extend(b.warnings.iter().cloned());
    warnings.extend(matched.notes.iter().map(|n| format!("note: {n}")));
    if let Some(dir) = &cmd.export_matched {
        let keys = crate::exports::KeysAsRead {
            a: &a.outlines,
            b: &b.outlines,
        };
        crate::exports::export_matched(dir, &pairs, &matched.contours, &keys, &matched.styling)?;
    }
    if let Some(file) = &cmd.show_correspondence {
        crate::exports::show_correspondence(file, &pairs, drawing.size, drawing.background)?;
    }
    let options = with_route(cmd.blend.options(), &cmd.blend, &read)?;
    let open = cmd.blend.options();
    let blend = shape_blend(&pairs, &options, &open, &matched.distances, &context)?;
    if cmd.verbose {
        for contour in blend.contours() {
            eprintln!(
                "contour {}: placement {}",
                contour.contour(),
                placement_summary(contour)
            );
        }
    }
    let frames = blend_frames(&blend, &times, &context)?;
    report(cmd, &pairs, &frames, warnings);
    let turns = cmd.blend.turns.iter().any(|&k| k != 0);
    warnings.extend(guard_warnings(
        &pairs,
        &matched.contours,
        (&blend, &frames),
        turns,
    ));
    warnings.extend(straightened_note(&blend, &matched.contours));
    let closed = closed_flags(&pairs);
    let data = to_frame_data(&frames, &closed);
    let compare = match cmd.io.compare {
        Some(_) => Some(method_frames(
            &pairs,
            (&options, &open),
            &matched.distances,
            Method::Linear,
            &times,
            &context,
        )?),
        None => None,
    };
    let out = cmd.output.as_deref().unwrap_or("-");
    if out == "-" {
        if compare.is_some() {
            return Err(Failure::usage(
                "--compare draws pictures; give -o with .svg, .gif or .png",
            ));
        }
        let json = shapeblend_io::frames_to_json(&data);
        return write_stdout(json.as_bytes());
    }
    let opts = output_options(&cmd.io, Some((&pairs, cmd.io.show_keys)))?;
    let panels = crate::output::panels(&cmd.blend, &data, compare.as_deref());
    let styling = matched.styling.for_contours(&data[0].contours);
    let written = write_panels(out, &panels, &styling, &opts)?;
    if cmd.verbose {
        for w in written {
            eprintln!("wrote {}", w.display());
        }
    }
    Ok(())
}

/// The guards of the in-betweens (`shapeblend::correspond::FrameGuard`), said once per contour
/// and guard with the range of frames that trip it: an area outside 0.7–1.4× the interpolated
/// area, or a turn outside the keys' own range of orientation. Frames at the keys (t = 0, 1)
/// and beyond them are not judged. `numbers` gives each output contour's contour numbers in
/// the two keys (`Matched::contours`), which the messages name. With `turns` (whole extra
/// turns asked for), turning outside the keys' range is what was asked and is not judged.
/// A contour that `blend` turns by a half turn the other way round than its matching implies
/// (with the rest of its shape) is judged against the turn it takes.
pub fn guard_warnings(
    pairs: &[ContourPair],
    numbers: &[(Option<usize>, Option<usize>)],
    (blend, frames): (&shapeblend::ShapeBlend, &[ShapeFrame]),
    turns: bool,
) -> Vec<String> {
    use shapeblend::correspond::{KeyGuards, AREA_GUARD};
    let rotation_of = |k: usize| {
        blend
            .contours()
            .find(|b| b.contour() == k)
            .and_then(|b| b.rotation())
    };
    let mut out = Vec::new();
    for (k, pair) in pairs.iter().enumerate() {
        let ContourPair::Matched(Outline::Closed(ra), Outline::Closed(rb)) = pair else {
            continue;
        };
        let (a, b) = (ra.points(), rb.points());
        let name = match numbers.get(k) {
            Some((Some(i), Some(j))) if i == j => format!("contour {i}"),
            Some((Some(i), Some(j))) => {
                format!("contour {i} of the first key / contour {j} of the second key")
            }
            _ => format!("contour {k}"),
        };
        let mut guards = KeyGuards::new(a, b);
        if let Some(r) = rotation_of(k) {
            // The other way round of a half turn (`ShapeBlend::new`).
            if (r - guards.rotation()).abs() > std::f64::consts::PI {
                guards = guards.with_rotation(r);
            }
        }
        let mut area: Vec<(f64, f64)> = Vec::new();
        let mut turn: Vec<(f64, f64)> = Vec::new();
        for f in frames.iter().filter(|f| f.t > 0.0 && f.t < 1.0) {
            let Some(c) = f.contours.get(k) else { continue };
            if c.points.len() != a.len() {
                continue;
            }
            let g = guards.check(&c.points, f.t);
            if g.area_tripped() {
                area.push((f.t, g.area_ratio));
            }
            if g.turn_excess > 0.0 && !turns {
                turn.push((f.t, g.turn_excess));
            }
        }
        let judged = frames.iter().filter(|f| f.t > 0.0 && f.t < 1.0).count();
        let range = |v: &[(f64, f64)]| {
            let ts: Vec<f64> = v.iter().map(|x| x.0).collect();
            frames_span(&ts, judged, ("in-between", "in-betweens"))
        };
        if !area.is_empty() {
            let worst = area.iter().map(|x| x.1).fold(1.0, |w: f64, r| {
                if (r.ln()).abs() > w.ln().abs() {
                    r
                } else {
                    w
                }
            });
            out.push(format!(
                "{name}: {} {} the interpolated area (as much as {worst:.2}×; the guard is {}–{}×); try --keep-area, --pin or another --correspond",
                range(&area),
                if area.len() == 1 { "has an area far from" } else { "have areas far from" },
                AREA_GUARD.0,
                AREA_GUARD.1
            ));
        }
        if !turn.is_empty() {
            let worst = turn.iter().map(|x| x.1).fold(0.0, f64::max);
            out.push(format!(
                "{name}: {} {} outside the keys' own range of orientation (by up to {:.0}°); the matching may be off: see --show-correspondence, try --pin",
                range(&turn),
                if turn.len() == 1 { "turns" } else { "turn" },
                worst.to_degrees()
            ));
        }
    }
    out
}

/// The open polylines that the size guard put on straight lines (`shapeblend::open`), said
/// once for all of them: a drawing's strokes matched to strokes of another build.
pub fn straightened_note(
    blend: &shapeblend::ShapeBlend,
    numbers: &[(Option<usize>, Option<usize>)],
) -> Option<String> {
    let strayed: Vec<(usize, f64)> = blend
        .open_contours()
        .filter_map(|(k, b)| b.straightened().map(|r| (k, r)))
        .collect();
    let name = |k: usize| match numbers.get(k) {
        Some((Some(i), _)) => i.to_string(),
        _ => k.to_string(),
    };
    straightened_message(&strayed, name, "of the first key", "--angle-line fit")
}

/// The note of [`straightened_note`] for `strayed` (contour, ratio) pairs named by `name`,
/// `whose` saying where the numbers count, `keep` the option that keeps them intrinsic.
pub fn straightened_message(
    strayed: &[(usize, f64)],
    name: impl Fn(usize) -> String,
    whose: &str,
    keep: &str,
) -> Option<String> {
    use shapeblend::SIZE_GUARD;
    let worst = strayed
        .iter()
        .map(|x| x.1)
        .max_by(|x, y| x.ln().abs().total_cmp(&y.ln().abs()))?;
    let mut listed: Vec<String> = strayed.iter().take(6).map(|x| name(x.0)).collect();
    if strayed.len() > listed.len() {
        listed.push("…".to_string());
    }
    let one = strayed.len() == 1;
    Some(format!(
        "note: {} open contour{} {whose} ({}) move{} on straight lines: {} intrinsic in-betweens reach {worst:.2}× the interpolated size (the guard is {}–{}×); {keep} (for every contour) keeps {} intrinsic",
        strayed.len(),
        if one { "" } else { "s" },
        listed.join(", "),
        if one { "s" } else { "" },
        if one { "its" } else { "their" },
        SIZE_GUARD.0,
        SIZE_GUARD.1,
        if one { "it" } else { "them" },
    ))
}

/// What a closed contour's placement resolved to, for `--verbose`.
fn placement_summary(blend: &shapeblend::Blend) -> String {
    use shapeblend::placement::AnchorPath;
    let part = match blend.rigid_part() {
        Some(p) => {
            let n = blend.len();
            let last = p.vertices(n).last().unwrap_or(p.first);
            format!(
                "{} part: vertices {}..{last} ({} edges, length {:.6}, rotation {:.6} rad, fit residual {:.1e}), ",
                if p.exact { "rigid" } else { "nearly rigid" },
                p.first, p.edges, p.length, p.rotation, p.residual
            )
        }
        None => String::new(),
    };
    let anchor = match blend.anchor_path() {
        Some((anchor, ref path @ AnchorPath::Arc { rotation, .. })) => match path.centre() {
            Some(c) => format!(
                "anchor {anchor:?} on the arc of {rotation:.6} rad about ({:.6}, {:.6})",
                c.x, c.y
            ),
            None => format!("anchor {anchor:?} on the arc of {rotation:.3e} rad (the chord)"),
        },
        Some((anchor, AnchorPath::Chord { .. })) => format!("anchor {anchor:?} on the chord"),
        Some((anchor, AnchorPath::Route { .. })) => format!("anchor {anchor:?} on the drawn route"),
        Some((anchor, AnchorPath::Parabola { gravity, .. })) => format!(
            "anchor {anchor:?} on the parabola of gravity ({:.6}, {:.6})",
            gravity.x, gravity.y
        ),
        None => "linear".to_string(),
    };
    format!("{part}{anchor}")
}

fn report(
    cmd: &BlendCmd,
    pairs: &[ContourPair],
    frames: &[ShapeFrame],
    warnings: &mut Vec<String>,
) {
    for f in frames {
        for (k, c) in f.contours.iter().enumerate() {
            let d = &c.diagnostics;
            if cmd.verbose {
                // How far the frame has turned from the first key (least squares, vertex to
                // vertex), beside the turn the placement step applied to the unplaced frame.
                let turned = match pairs.get(k) {
                    Some(ContourPair::Matched(Outline::Closed(ra), _))
                        if ra.len() == c.points.len() =>
                    {
                        format!(
                            ", turned {:.6} rad from the first key",
                            shapeblend::procrustes_rotation(ra.points(), &c.points)
                        )
                    }
                    _ => String::new(),
                };
                let closure = match d.closure {
                    Some(shapeblend::Closure::Wire) => "wire",
                    Some(_) => "edges",
                    None => "none",
                };
                eprintln!(
                    "t={:.6} contour {k}: closure {closure} ({} iterations{}), gap before {:.3e}, max relative length change {:.3e}, max length change {:.3e}, max angle change {:.3e} rad{turned}, placement turn {:.6} rad",
                    f.t,
                    d.iterations,
                    if d.wire_failed { ", wire failed" } else { "" },
                    d.closure_gap,
                    d.max_relative_tweak,
                    d.max_length_change,
                    d.max_angle_change,
                    d.rotation
                );
            }
        }
    }
    warnings.extend(frame_warnings(frames));
}

/// Which of `total` frames (`noun`: singular, plural) a warning concerns, for their
/// parameters `ts`: "the frame at t = 0.250", or "18 of 24 frames, t = 0.130–0.870,".
fn frames_span(ts: &[f64], total: usize, noun: (&str, &str)) -> String {
    let (lo, hi) = ts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &t| {
            (l.min(t), h.max(t))
        });
    if ts.len() == 1 {
        format!("the {} at t = {lo:.3}", noun.0)
    } else {
        format!("{} of {total} {}, t = {lo:.3}–{hi:.3},", ts.len(), noun.1)
    }
}

/// The frames' own warnings (folded edges, a wire that did not converge), once per contour
/// with the frames they concern, not once per frame.
pub fn frame_warnings(frames: &[ShapeFrame]) -> Vec<String> {
    let contours = frames.iter().map(|f| f.contours.len()).max().unwrap_or(0);
    let mut out = Vec::new();
    for k in 0..contours {
        // (t, folded edges, first folded edge) and the t of frames whose wire failed.
        let mut folds: Vec<(f64, usize, Option<usize>)> = Vec::new();
        // Whether a folded frame was closed by the wire (then "try the wire" is no advice).
        let mut wire_folds = false;
        let mut failed: Vec<f64> = Vec::new();
        for f in frames {
            let Some(d) = f.contours.get(k).map(|c| &c.diagnostics) else {
                continue;
            };
            if d.non_positive_edges > 0 {
                folds.push((f.t, d.non_positive_edges, d.first_non_positive_edge));
                wire_folds |= d.closure == Some(shapeblend::Closure::Wire);
            }
            if d.wire_failed {
                failed.push(f.t);
            }
        }
        let span = |ts: &[f64]| frames_span(ts, frames.len(), ("frame", "frames"));
        if let Some(&(t0, _, first)) = folds.first() {
            let most = folds.iter().map(|x| x.1).max().unwrap_or(0);
            let ts: Vec<f64> = folds.iter().map(|x| x.0).collect();
            let at = first.map_or(String::new(), |e| {
                format!("; first at edge {e}, t = {t0:.3}")
            });
            let (which, advice) = if wire_folds {
                ("closed edge length(s)", "try another --correspond or --pin")
            } else {
                (
                    "tweaked edge length(s)",
                    "try --closure wire or another --correspond",
                )
            };
            out.push(format!(
                "contour {k}: {} {} (up to {most} {which} not positive{at}); {advice}",
                span(&ts),
                if ts.len() == 1 { "folds" } else { "fold" }
            ));
        }
        if !failed.is_empty() {
            out.push(format!(
                "contour {k}: the wire closure did not converge for {}; the edge tweak was kept there",
                span(&failed)
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use shapeblend::{Frame, FrameDiagnostics};

    fn frames(count: usize, fold: impl Fn(usize) -> bool) -> Vec<ShapeFrame> {
        (0..count)
            .map(|k| {
                let t = k as f64 / (count - 1) as f64;
                let folded = fold(k);
                ShapeFrame {
                    t,
                    contours: vec![Frame {
                        t,
                        points: Vec::new(),
                        diagnostics: FrameDiagnostics {
                            non_positive_edges: if folded { 1 + k % 3 } else { 0 },
                            first_non_positive_edge: folded.then_some(7),
                            wire_failed: k == 5,
                            ..FrameDiagnostics::default()
                        },
                    }],
                }
            })
            .collect()
    }

    #[test]
    fn frame_warnings_are_said_once_per_contour_with_their_frames() {
        // 24 frames, t = k/23: frames 3..=20 fold, frame 5's wire failed.
        let w = frame_warnings(&frames(24, |k| (3..=20).contains(&k)));
        assert_eq!(w.len(), 2, "{w:?}");
        assert_eq!(
            w[0],
            "contour 0: 18 of 24 frames, t = 0.130–0.870, fold (up to 3 tweaked edge length(s) not positive; first at edge 7, t = 0.130); try --closure wire or another --correspond"
        );
        assert!(
            w[1].contains("did not converge for the frame at t = 0.217"),
            "{}",
            w[1]
        );
        // Full-precision parameters are gone.
        assert!(!w.iter().any(|s| s.contains("0.13043478")), "{w:?}");
        assert!(frame_warnings(&frames(5, |_| false))
            .iter()
            .all(|s| !s.contains("fold")));
    }
}
