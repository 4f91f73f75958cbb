//! `shapeblend blend k0 k1 k2 …`: a motion through three or more keys.
//!
//! The keys' contours go through a [`ShapeSequence`]: each key's contours are paired
//! with the next key's (as two-key blends pair them) into tracks, each track moves through the
//! keys it is drawn in on C¹ splines (one structure for all its keys), and grows from or
//! shrinks to a point where it appears or leaves (open paths: by order, by arc length).
//! Frame times are global (`t = 0` at the first key, `1` at the last, the keys at
//! `--key-times`), eased per segment between keys.

use kurbo::Point;
use shapeblend::{Outline, ShapeSequence, Track};
use shapeblend_io::{Contour, FrameData, ReadOptions, Styling};

use crate::blend_cmd::{output_options, BlendCmd};
use crate::fail::{from_lib, Failure};
use crate::keys::{read_key, Key};
use crate::matching::{correspond_options, drawn_size, pair_by, size_order, unpartnered_notes};
use crate::output::{write_panels, write_stdout};

/// Options of `blend` that a motion through three or more keys does not take: refused, never
/// ignored.
fn refuse_options(cmd: &BlendCmd) -> Result<(), Failure> {
    let b = &cmd.blend;
    let refused = [
        (!b.pins.is_empty(), "--pin"),
        (!b.distances.is_empty(), "--distance"),
        (b.keep_area, "--keep-area"),
        (cmd.export_matched.is_some(), "--export-matched"),
        (cmd.show_correspondence.is_some(), "--show-correspondence"),
        (b.simplify.is_some(), "--simplify"),
        (
            matches!(b.anchor_path, Some(crate::options::AnchorPathArg::Route(_))),
            "--anchor-path FILE",
        ),
    ];
    if let Some((_, flag)) = refused.iter().find(|(on, _)| *on) {
        return Err(Failure::usage(format!(
            "{flag} works on two keys; a blend through {} keys does not take it yet",
            2 + cmd.more.len()
        )));
    }
    if b.closure == crate::options::ClosureArg::Wire {
        return Err(Failure::usage(
            "--closure wire works on two keys; a blend through more keys closes by the edge tweak",
        ));
    }
    Ok(())
}

/// `--turns` per segment (empty: one count for every segment, in the options); checked
/// against the segments by [`crate::options::BlendArgs::check_turns`] before the run.
fn segment_turns(cmd: &BlendCmd) -> Vec<i32> {
    match cmd.blend.turns.len() {
        0 | 1 => Vec::new(),
        _ => cmd.blend.turns.clone(),
    }
}

/// Run the blend through `cmd.a`, `cmd.b` and `cmd.more` at the frame times `times` (global,
/// 0 at the first key and 1 at the last) with key times `key_times`.
pub fn run(
    cmd: &BlendCmd,
    times: &[f64],
    key_times: &[f64],
    warnings: &mut Vec<String>,
) -> Result<(), Failure> {
    refuse_options(cmd)?;
    let read = ReadOptions {
        tolerance: cmd.io.tolerance,
    };
    let specs: Vec<&String> = [&cmd.a, &cmd.b].into_iter().chain(&cmd.more).collect();
    let keys: Vec<Key> = specs
        .iter()
        .map(|s| read_key(s, &read, cmd.io.crossings()))
        .collect::<Result<_, _>>()?;
    for key in &keys {
        warnings.extend(key.warnings.iter().cloned());
    }
    let rings: Vec<Vec<Outline>> = keys.iter().map(|k| k.outlines.clone()).collect();
    let names: Vec<&str> = keys.iter().map(|k| k.name.as_str()).collect();
    let seq = ShapeSequence::new(
        &rings,
        key_times,
        pair_by(&cmd.blend),
        &correspond_options(&cmd.blend),
        (&cmd.blend.options(), &cmd.blend.sequence_open_options()),
        &segment_turns(cmd),
    )
    .map_err(|e| from_lib(&names.join(", "), e))?;
    let tracks = seq.tracks();
    // The contours without a partner in the key before (growing) or after (shrinking), by
    // key: (contour, point).
    type Alone = Vec<(usize, Option<Point>)>;
    let mut alone: Vec<(Alone, Alone)> = vec![Default::default(); keys.len()];
    for t in tracks {
        let (f, l) = (t.first_key, t.last_key());
        if let Some(p) = t.grows_from {
            alone[f].0.push((t.contours[0], Some(p)));
        }
        if let Some(p) = t.shrinks_to {
            alone[l].1.push((t.contours[t.contours.len() - 1], Some(p)));
        }
    }
    for (k, (growing, shrinking)) in alone.iter_mut().enumerate() {
        growing.sort_by_key(|x| x.0);
        shrinking.sort_by_key(|x| x.0);
        let before = k.checked_sub(1).map(|j| names[j]);
        let after = names.get(k + 1).copied();
        let notes = unpartnered_notes(("contour", names[k], before), "grows from", growing)
            .into_iter()
            .chain(unpartnered_notes(
                ("contour", names[k], after),
                "shrinks to",
                shrinking,
            ));
        warnings.extend(notes.map(|n| format!("note: {n}")));
    }
    let name = |k: usize| {
        let t = &tracks[k];
        match t.first_key {
            0 => t.contours[0].to_string(),
            f => format!("{} of {}", t.contours[0], names[f]),
        }
    };
    warnings.extend(crate::blend_cmd::straightened_message(
        &seq.straightened(),
        name,
        "of the first key",
        "--angle-line mean",
    ));
    let styling = track_styling(&keys, tracks, key_times);
    let vertices: usize = seq.lens().sum();
    crate::blend_cmd::check_output_points(vertices, times.len(), cmd.io.compare.is_some())?;
    let (data, folded) = frames_of(&seq, times, &names, cmd.verbose)?;
    for c in folded {
        warnings.push(format!(
            "contour {c}: some in-betweens have tweaked edge lengths that are not positive; they fold there"
        ));
    }
    let out = cmd.output.as_deref().unwrap_or("-");
    if out == "-" {
        return write_stdout(shapeblend_io::frames_to_json(&data).as_bytes());
    }
    let mut opts = output_options(&cmd.io, None)?;
    if cmd.io.show_keys {
        opts.overlays.keys = keys
            .iter()
            .map(|key| {
                key.outlines
                    .iter()
                    .map(|o| Contour {
                        points: o.points().to_vec(),
                        closed: matches!(o, Outline::Closed(_)),
                    })
                    .collect()
            })
            .collect();
    }
    // `--compare linear`: the same tracks on straight vertex paths between the keys.
    let compare = match cmd.io.compare {
        Some(_) => {
            let linear = shapeblend::BlendOptions {
                method: shapeblend::Method::Linear,
                ..cmd.blend.options()
            };
            // The same matching, not matched again.
            let lin = seq
                .with_options((&linear, &linear))
                .map_err(|e| from_lib(&names.join(", "), e))?;
            Some(frames_of(&lin, times, &names, false)?.0)
        }
        None => None,
    };
    let panels = crate::output::panels(&cmd.blend, &data, compare.as_deref());
    let written = write_panels(
        out,
        &panels,
        &styling.for_contours(&data[0].contours),
        &opts,
    )?;
    if cmd.verbose {
        for w in written {
            eprintln!("wrote {}", w.display());
        }
    }
    Ok(())
}

/// The styling of the tracks: the shapes of every key, each track in the shape of the key it
/// first appears in; a contour that appears later in a shape whose other contours were drawn
/// before (a hole that opens) takes the style their track has, so it is cut out of the same
/// fill under the same fill rule. Each shape takes at each key's time the style that key
/// draws the largest of its tracks in ([`Shape::stops`](shapeblend_io::Shape::stops)), so
/// the frame at every key is drawn in that key's colours (closed contours by area before
/// open ones; a shape whose tracks go to differently coloured shapes is not split, unlike
/// two keys' shapes in `matching.rs`).
fn track_styling(keys: &[Key], tracks: &[Track], key_times: &[f64]) -> Styling {
    let mut styling = Styling {
        shapes: Vec::new(),
        shape_of: Vec::with_capacity(tracks.len()),
    };
    let mut offsets = Vec::with_capacity(keys.len());
    for key in keys {
        offsets.push(styling.shapes.len());
        styling
            .shapes
            .extend(key.drawing.styling.shapes.iter().cloned());
    }
    if styling.shapes.is_empty() {
        styling
            .shapes
            .push(shapeblend_io::Shape::new(None, Default::default()));
    }
    let shape_in = |k: usize, c: usize| {
        keys[k]
            .drawing
            .styling
            .shape_of
            .get(c)
            .copied()
            .unwrap_or(0)
    };
    for (id, t) in tracks.iter().enumerate() {
        let (f, c) = (t.first_key, t.contours[0]);
        let own = shape_in(f, c);
        // An earlier track drawn in key f with a contour of the same shape.
        let shared = tracks[..id].iter().enumerate().find_map(|(j, o)| {
            let i = f.checked_sub(o.first_key)?;
            let oc = *o.contours.get(i)?;
            (o.first_key < f && shape_in(f, oc) == own).then(|| styling.shape_of[j])
        });
        styling
            .shape_of
            .push(shared.unwrap_or_else(|| (offsets[f] + own).min(styling.shapes.len() - 1)));
    }
    // The style of each shape at each key: that of the key's shape of its largest track.
    let size = |k: usize, c: usize| keys[k].outlines.get(c).map_or((false, 0.0), drawn_size);
    for s in 0..styling.shapes.len() {
        let mut stops = Vec::new();
        for (k, &at) in key_times.iter().enumerate().take(keys.len()) {
            let largest = tracks
                .iter()
                .zip(&styling.shape_of)
                .filter(|(t, &ts)| ts == s && t.first_key <= k && k <= t.last_key())
                .map(|(t, _)| t.contours[k - t.first_key])
                .max_by(|&x, &y| size_order(size(k, x), size(k, y)));
            if let Some(c) = largest {
                let own = offsets[k] + shape_in(k, c);
                if let Some(shape) = styling.shapes.get(own) {
                    stops.push((at, shape.style.clone()));
                }
            }
        }
        styling.shapes[s] = styling.shapes[s].clone().with_stops(stops);
    }
    styling
}

/// The frames of `seq` at `times`, checked finite, and the tracks whose tweaked lengths fold
/// somewhere (`verbose`: each frame's closure on standard error).
fn frames_of(
    seq: &ShapeSequence,
    times: &[f64],
    names: &[&str],
    verbose: bool,
) -> Result<(Vec<FrameData>, Vec<usize>), Failure> {
    let mut data = Vec::with_capacity(times.len());
    let mut folded = Vec::new();
    for &t in times {
        let contours = seq.at(t).map_err(|e| from_lib(&names.join(", "), e))?;
        let mut frame = FrameData {
            t,
            contours: Vec::with_capacity(contours.len()),
        };
        for (c, ((points, diagnostics), track)) in
            contours.into_iter().zip(seq.tracks()).enumerate()
        {
            if points.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
                return Err(Failure::input(format!(
                    "{}: contour {c}: the in-between at t = {t} is not finite",
                    names.join(", ")
                )));
            }
            if diagnostics.non_positive_edges > 0 && !folded.contains(&c) {
                folded.push(c);
            }
            if verbose {
                eprintln!(
                    "t={t:.6} contour {c}: gap before {:.3e}, max relative length change {:.3e}",
                    diagnostics.closure_gap, diagnostics.max_relative_tweak
                );
            }
            frame.contours.push(Contour {
                points,
                closed: track.closed,
            });
        }
        data.push(frame);
    }
    Ok((data, folded))
}
