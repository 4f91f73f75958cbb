//! `shapeblend blend k0 k1 k2 …`: a motion through three or more keys.
//!
//! The contours of every key are paired with those of the first (as two-key blends pair
//! them); each contour of the first key must find a partner in every key, and the keys must
//! be closed contours (open paths, and contours that grow or shrink, belong to two-key blends
//! for now). Each contour's keys get one structure ([`correspond_keys`]) and move through a
//! [`KeySequence`]: lengths, directions and the anchor on C¹ splines through every key, closed
//! by the edge tweak. Frame times are global (`t = 0` at the first key, `1` at the last, the
//! keys at `--key-times`), eased per segment between keys.

use shapeblend::correspond::{correspond_keys, correspond_outlines};
use shapeblend::{ContourPair, KeySequence, Outline, Ring};
use shapeblend_io::{Contour, FrameData, Panel, ReadOptions};

use crate::blend_cmd::{output_options, BlendCmd};
use crate::fail::{from_correspond, from_lib, Failure};
use crate::keys::{read_key, Key};
use crate::matching::{correspond_options, pair_by};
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
        (cmd.io.compare.is_some(), "--compare"),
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

/// The closed contours of `key`, or a failure naming its first open path.
fn closed_contours(key: &Key) -> Result<Vec<Vec<kurbo::Point>>, Failure> {
    key.outlines
        .iter()
        .enumerate()
        .map(|(k, o)| match o {
            Outline::Closed(r) => Ok(r.points().to_vec()),
            Outline::Open(_) => Err(Failure::input(format!(
                "{}: contour {k} is an open path; a blend through more than two keys takes closed contours only",
                key.name
            ))),
        })
        .collect()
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
        .map(|s| read_key(s, &read, cmd.io.resolve_crossings))
        .collect::<Result<_, _>>()?;
    for key in &keys {
        warnings.extend(key.warnings.iter().cloned());
    }
    let contours: Vec<Vec<Vec<kurbo::Point>>> =
        keys.iter().map(closed_contours).collect::<Result<_, _>>()?;
    let options = correspond_options(&cmd.blend);
    // The partner in key k of each contour of the first key: paired as two-key blends pair.
    let first = &keys[0];
    let mut partner: Vec<Vec<usize>> = vec![Vec::with_capacity(keys.len()); first.outlines.len()];
    for (c, p) in partner.iter_mut().enumerate() {
        p.push(c);
    }
    for key in &keys[1..] {
        let ctx = format!("{}, {}", first.name, key.name);
        let matches = correspond_outlines(
            &first.outlines,
            &key.outlines,
            pair_by(&cmd.blend),
            &options,
            &[],
        )
        .map_err(|e| from_correspond(&ctx, e))?;
        let mut found = vec![None; first.outlines.len()];
        for m in &matches {
            match (m.from, &m.pair) {
                ((Some(i), Some(j)), ContourPair::Matched(..)) => found[i] = Some(j),
                ((Some(i), None), _) => {
                    return Err(Failure::input(format!(
                        "{ctx}: contour {i} of {} has no partner in {}; a blend through more than two keys needs every contour in every key",
                        first.name, key.name
                    )))
                }
                ((None, Some(j)), _) => {
                    return Err(Failure::input(format!(
                        "{ctx}: contour {j} of {} has no partner in {}; a blend through more than two keys needs every contour in every key",
                        key.name, first.name
                    )))
                }
                _ => {}
            }
        }
        for (c, f) in found.into_iter().enumerate() {
            partner[c].push(f.unwrap_or(c));
        }
    }
    let blend_options = cmd.blend.options();
    let mut sequences = Vec::with_capacity(partner.len());
    for (c, p) in partner.iter().enumerate() {
        let ctx = format!("{}: contour {c}", first.name);
        let rings: Vec<Vec<kurbo::Point>> = p
            .iter()
            .enumerate()
            .map(|(k, &j)| contours[k][j].clone())
            .collect();
        let matched = correspond_keys(&rings, &options).map_err(|e| from_correspond(&ctx, e))?;
        let rings: Vec<Ring> = matched
            .into_iter()
            .map(|r| Ring::with_contour(r, c))
            .collect::<Result<_, _>>()
            .map_err(|e| from_lib(&first.name, e))?;
        let seq = KeySequence::for_contour(&rings, key_times, &blend_options, c)
            .map_err(|e| from_lib(&first.name, e))?;
        sequences.push(seq);
    }
    let vertices: usize = sequences.iter().map(KeySequence::len).sum();
    let points = vertices.saturating_mul(times.len());
    if points > crate::blend_cmd::MAX_OUTPUT_POINTS {
        return Err(Failure::usage(format!(
            "{} frame(s) of {vertices} vertices make {points} points, more than the limit of {}; ask for fewer frames",
            times.len(),
            crate::blend_cmd::MAX_OUTPUT_POINTS
        )));
    }
    let mut data = Vec::with_capacity(times.len());
    let mut folded = Vec::new();
    for &t in times {
        let mut frame = FrameData {
            t,
            contours: Vec::with_capacity(sequences.len()),
        };
        for (c, seq) in sequences.iter().enumerate() {
            let f = seq.at(t).map_err(|e| from_lib(&first.name, e))?;
            if f.points
                .iter()
                .any(|p| !(p.x.is_finite() && p.y.is_finite()))
            {
                return Err(Failure::input(format!(
                    "{}: contour {c}: the in-between at t = {t} is not finite",
                    first.name
                )));
            }
            if f.diagnostics.non_positive_edges > 0 && !folded.contains(&c) {
                folded.push(c);
            }
            if cmd.verbose {
                eprintln!(
                    "t={t:.6} contour {c}: closure edges, gap before {:.3e}, max relative length change {:.3e}",
                    f.diagnostics.closure_gap, f.diagnostics.max_relative_tweak
                );
            }
            frame.contours.push(Contour {
                points: f.points,
                closed: true,
            });
        }
        data.push(frame);
    }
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
        opts.overlays.keys = contours
            .iter()
            .map(|key| {
                key.iter()
                    .map(|p| Contour {
                        points: p.clone(),
                        closed: true,
                    })
                    .collect()
            })
            .collect();
    }
    let panels = [Panel {
        label: None,
        frames: &data,
    }];
    let styling = first.drawing.styling.for_contours(&data[0].contours);
    let written = write_panels(out, &panels, &styling, &opts)?;
    if cmd.verbose {
        for w in written {
            eprintln!("wrote {}", w.display());
        }
    }
    Ok(())
}
