//! The *correspond* step: pair the contours of two keys and match their vertices.
//!
//! * `--correspond index`: contour k travels to contour k and vertex i to vertex i (equal counts
//!   needed);
//! * `--correspond auto|least-work`: contours are paired by area and position (or by order);
//!   closed pairs are matched by least work ([`shapeblend::correspond`]), open polylines by arc
//!   length; a contour without a partner grows from, or shrinks to, a point.
//!
//! What the matching did that a user should know (a reversed key, a growing contour) is said on
//! standard error.

use kurbo::Point;
use shapeblend::correspond::{
    correspond, correspond_contours, correspond_open, AngleUnit, BendMeasure, ContourMatch,
    CorrespondOptions, PairBy, WorkParams,
};
use shapeblend::{ContourPair, Outline, Polyline, Ring};
use shapeblend_io::{Shape, Styling};

use crate::fail::{from_correspond, from_lib, Failure};
use crate::keys::Key;
use crate::options::{BlendArgs, CorrespondArg, PairByArg, WorkArg};

/// Most vertices of one contour that least-work matching takes without `--simplify` (its cost
/// grows with the size: about 0.5 s at 10⁴ × 10⁴ here).
pub const MAX_MATCH_VERTICES: usize = 100_000;

/// The matched keys: one pair per output contour, with the styling of each.
pub struct Matched {
    /// Contour pairs ready for the blend.
    pub pairs: Vec<ContourPair>,
    /// Styling of the output contours (from the key each came from).
    pub styling: Styling,
    /// What was done, one line each.
    pub notes: Vec<String>,
    /// For each closed least-work pair: (output contour, the matched points).
    pub lines: Vec<(Vec<Point>, Vec<Point>)>,
}

fn closed_points(o: &Outline) -> Option<&[Point]> {
    match o {
        Outline::Closed(r) => Some(r.points()),
        Outline::Open(_) => None,
    }
}

fn ring(points: Vec<Point>, k: usize, ctx: &str) -> Result<Outline, Failure> {
    Ring::with_contour(points, k)
        .map(Outline::Closed)
        .map_err(|e| from_lib(ctx, e))
}

fn polyline(points: Vec<Point>, k: usize, ctx: &str) -> Result<Outline, Failure> {
    Polyline::with_contour(points, k)
        .map(Outline::Open)
        .map_err(|e| from_lib(ctx, e))
}

/// The least-work options the flags ask for: `--work`, `--pin`, `--simplify`.
fn correspond_options(args: &BlendArgs) -> CorrespondOptions {
    let work = match args.work {
        WorkArg::Shapes => WorkParams::default(),
        WorkArg::Limbs => WorkParams {
            angle_unit: AngleUnit::Radians,
            bend_measure: BendMeasure::TurningAngle,
            ..WorkParams::default()
        },
    };
    CorrespondOptions {
        work,
        pins: args.pins.clone(),
        simplify: args.simplify,
        ..CorrespondOptions::default()
    }
}

/// How `--pair-by` pairs the contours of two keys.
fn pair_by(args: &BlendArgs) -> PairBy {
    match args.pair_by {
        PairByArg::Area => PairBy::AreaAndPosition,
        PairByArg::Order => PairBy::Order,
    }
}

/// Match two keys as the flags say.
pub fn match_keys(a: &Key, b: &Key, args: &BlendArgs) -> Result<Matched, Failure> {
    let ctx = format!("{}, {}", a.name, b.name);
    if let Some(tol) = args.simplify {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(Failure::usage("--simplify must be a positive number"));
        }
    }
    let mut styling = Styling {
        shapes: a.drawing.styling.shapes.clone(),
        shape_of: Vec::new(),
    };
    let b_offset = styling.shapes.len();
    styling
        .shapes
        .extend(b.drawing.styling.shapes.iter().cloned());
    let style_a = |k: usize| a.drawing.styling.shape_of.get(k).copied().unwrap_or(0);
    let style_b = |k: usize| b_offset + b.drawing.styling.shape_of.get(k).copied().unwrap_or(0);
    if styling.shapes.is_empty() {
        styling.shapes.push(Shape {
            id: None,
            style: Default::default(),
        });
    }
    let mut m = Matched {
        pairs: Vec::new(),
        styling,
        notes: Vec::new(),
        lines: Vec::new(),
    };
    if args.correspond == CorrespondArg::Index {
        if !args.pins.is_empty() || args.simplify.is_some() {
            return Err(Failure::usage(
                "--pin and --simplify need --correspond least-work",
            ));
        }
        if a.outlines.len() != b.outlines.len() {
            return Err(Failure::input(format!(
                "{ctx}: the keys have {} and {} contours; --correspond index needs equal counts",
                a.outlines.len(),
                b.outlines.len()
            )));
        }
        for (k, (x, y)) in a.outlines.iter().zip(&b.outlines).enumerate() {
            if x.points().len() != y.points().len() {
                return Err(Failure::input(format!(
                    "{ctx}: contour {k}: the keys have {} and {} vertices; --correspond index needs equal counts",
                    x.points().len(),
                    y.points().len()
                )));
            }
            m.pairs.push(ContourPair::Matched(x.clone(), y.clone()));
            m.styling.shape_of.push(style_a(k));
        }
        return Ok(m);
    }
    let options = correspond_options(args);
    // Closed contours by least work, open ones by arc length, each kind paired separately.
    let closed = |key: &Key| -> Vec<(usize, Vec<Point>)> {
        key.outlines
            .iter()
            .enumerate()
            .filter_map(|(k, o)| closed_points(o).map(|p| (k, p.to_vec())))
            .collect()
    };
    let (ca, cb) = (closed(a), closed(b));
    if args.simplify.is_none() {
        for (key, list) in [(a, &ca), (b, &cb)] {
            if let Some((k, p)) = list.iter().find(|(_, p)| p.len() > MAX_MATCH_VERTICES) {
                return Err(Failure::usage(format!(
                    "{}: contour {k} has {} vertices, more than least-work matching takes ({MAX_MATCH_VERTICES}); add --simplify TOL or use --correspond index",
                    key.name,
                    p.len()
                )));
            }
        }
    }
    let single = a.outlines.len() == 1 && b.outlines.len() == 1;
    if !args.pins.is_empty() && !single {
        return Err(Failure::usage(
            "--pin needs keys of one contour each (pin vertices name that contour)",
        ));
    }
    let by = pair_by(args);
    let ra: Vec<Vec<Point>> = ca.iter().map(|(_, p)| p.clone()).collect();
    let rb: Vec<Vec<Point>> = cb.iter().map(|(_, p)| p.clone()).collect();
    let matches = if ra.is_empty() && rb.is_empty() {
        Vec::new()
    } else if ra.len() == 1 && rb.len() == 1 {
        // One closed contour each: match directly. `correspond_contours` would pair them the
        // same way (a lone contour is never a hole, so it is matched whatever `--pair-by`) and
        // match them with the same options (`per_contour_pair(1, 1)` keeps the pins), so a
        // match comes out the same; but its errors are wrapped as "contour 0: …", an index
        // among the closed contours only, which for a single contour says nothing and, beside
        // open contours, may not be the key's contour number. Kept for those messages.
        let c = correspond(&ra[0], &rb[0], &options).map_err(|e| from_correspond(&ctx, e))?;
        vec![ContourMatch::Matched {
            a: 0,
            b: 0,
            correspondence: c,
        }]
    } else {
        correspond_contours(&ra, &rb, by, &options).map_err(|e| from_correspond(&ctx, e))?
    };
    for item in matches {
        let k = m.pairs.len();
        match item {
            ContourMatch::Matched {
                a: i,
                b: j,
                correspondence: c,
            } => {
                let (ia, jb) = (ca[i].0, cb[j].0);
                if c.reversed_b {
                    m.notes.push(format!(
                        "contour {jb} of {} runs the other way; it was reversed to match contour {ia} of {}",
                        b.name, a.name
                    ));
                }
                m.lines.push((c.a.clone(), c.b.clone()));
                m.pairs.push(ContourPair::Matched(
                    ring(c.a, k, &ctx)?,
                    ring(c.b, k, &ctx)?,
                ));
                m.styling.shape_of.push(style_a(ia));
            }
            ContourMatch::GrowsFrom { b: j, pair, .. } => {
                let jb = cb[j].0;
                m.notes.push(format!(
                    "contour {jb} of {} has no partner; it grows from ({:.4}, {:.4})",
                    b.name, pair.point.x, pair.point.y
                ));
                m.pairs.push(ContourPair::Grows {
                    to: ring(pair.ring, k, &ctx)?,
                    from: pair.point,
                });
                m.styling.shape_of.push(style_b(jb));
            }
            ContourMatch::ShrinksTo { a: i, pair, .. } => {
                let ia = ca[i].0;
                m.notes.push(format!(
                    "contour {ia} of {} has no partner; it shrinks to ({:.4}, {:.4})",
                    a.name, pair.point.x, pair.point.y
                ));
                m.pairs.push(ContourPair::Shrinks {
                    from: ring(pair.ring, k, &ctx)?,
                    to: pair.point,
                });
                m.styling.shape_of.push(style_a(ia));
            }
        }
    }
    // Open polylines: paired by order, matched by arc length; extras grow or shrink at their
    // first point.
    let open = |key: &Key| -> Vec<(usize, Vec<Point>)> {
        key.outlines
            .iter()
            .enumerate()
            .filter(|(_, o)| matches!(o, Outline::Open(_)))
            .map(|(k, o)| (k, o.points().to_vec()))
            .collect()
    };
    let (oa, ob) = (open(a), open(b));
    for idx in 0..oa.len().max(ob.len()) {
        let k = m.pairs.len();
        match (oa.get(idx), ob.get(idx)) {
            (Some((ia, pa)), Some((_, pb))) => {
                let (x, y) = correspond_open(pa, pb).ok_or_else(|| {
                    Failure::input(format!("{ctx}: open contour {ia} has zero length"))
                })?;
                m.pairs.push(ContourPair::Matched(
                    polyline(x, k, &ctx)?,
                    polyline(y, k, &ctx)?,
                ));
                m.styling.shape_of.push(style_a(*ia));
            }
            (Some((ia, pa)), None) => {
                m.notes.push(format!(
                    "open contour {ia} of {} has no partner; it shrinks to its first point",
                    a.name
                ));
                m.pairs.push(ContourPair::Shrinks {
                    from: polyline(pa.clone(), k, &ctx)?,
                    to: pa[0],
                });
                m.styling.shape_of.push(style_a(*ia));
            }
            (None, Some((jb, pb))) => {
                m.notes.push(format!(
                    "open contour {jb} of {} has no partner; it grows from its first point",
                    b.name
                ));
                m.pairs.push(ContourPair::Grows {
                    to: polyline(pb.clone(), k, &ctx)?,
                    from: pb[0],
                });
                m.styling.shape_of.push(style_b(*jb));
            }
            (None, None) => {}
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::keys;
    use clap::Parser;
    use shapeblend_io::ReadOptions;

    /// The matching flags as parsed from a command line.
    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        blend: BlendArgs,
    }

    /// `BlendArgs` parsed from `args`, as the command line would.
    fn flags(args: &[&str]) -> BlendArgs {
        Flags::try_parse_from(std::iter::once("t").chain(args.iter().copied()))
            .unwrap_or_else(|e| panic!("{e}"))
            .blend
    }

    /// Two poses of one figure (Kimia-99, one closed contour each), from the copies under
    /// `crates/shapeblend/tests/data` (licence and source in its README).
    fn figures() -> (Key, Key) {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../shapeblend/tests/data");
        let read = |f: &str| {
            keys::read_key(&format!("{dir}/{f}"), &ReadOptions::default())
                .unwrap_or_else(|e| panic!("{f}: {e}"))
        };
        (read("figure-01.json"), read("figure-05.json"))
    }

    /// With one closed contour per key the direct match is what `correspond_contours` gives,
    /// under every option it takes: the work constants, pins, simplification, pairing.
    #[test]
    fn single_contours_match_as_correspond_contours_would() {
        let (a, b) = figures();
        let (pa, pb) = (
            vec![a.outlines[0].points().to_vec()],
            vec![b.outlines[0].points().to_vec()],
        );
        for args in [
            &[][..],
            &["--work", "limbs"],
            &["--pin", "0:25"],
            &["--pin", "3:0", "--pin", "40:60", "--work", "limbs"],
            &["--simplify", "1.5"],
            &["--pair-by", "order"],
        ] {
            let f = flags(args);
            let m = match_keys(&a, &b, &f).unwrap_or_else(|e| panic!("{args:?}: {e}"));
            let (options, by) = (correspond_options(&f), pair_by(&f));
            let library = correspond_contours(&pa, &pb, by, &options)
                .unwrap_or_else(|e| panic!("{args:?}: {e}"));
            let [ContourMatch::Matched {
                a: 0,
                b: 0,
                correspondence: c,
            }] = &library[..]
            else {
                panic!("{args:?}: {library:?}");
            };
            assert_eq!(m.lines, vec![(c.a.clone(), c.b.clone())], "{args:?}");
            assert_eq!(m.pairs.len(), 1, "{args:?}");
            for (x, y) in &f.pins {
                // A pinned vertex of the first key travels to its pinned partner.
                let k = c.a.iter().position(|p| *p == pa[0][*x]);
                assert_eq!(k.map(|k| c.b[k]), Some(pb[0][*y]), "{args:?}");
            }
        }
    }

    /// The one difference: an error about the lone pair is not wrapped with a contour index.
    #[test]
    fn single_contour_errors_name_no_contour() {
        let (a, b) = figures();
        let too_far = format!("0:{}", b.outlines[0].points().len() + 5);
        let e = match match_keys(&a, &b, &flags(&["--pin", &too_far])) {
            Ok(_) => panic!("a pin beyond the second key's vertices is refused"),
            Err(e) => e,
        };
        assert_eq!(e.code, 1);
        assert!(e.message.contains("pin"), "{}", e.message);
        assert!(!e.message.contains("contour 0"), "{}", e.message);
        let (pa, pb) = (
            vec![a.outlines[0].points().to_vec()],
            vec![b.outlines[0].points().to_vec()],
        );
        let options = correspond_options(&flags(&["--pin", &too_far]));
        let library = correspond_contours(&pa, &pb, PairBy::AreaAndPosition, &options);
        assert!(
            library.is_err_and(|e| e.to_string().starts_with("contour 0: ")),
            "correspond_contours wraps the error"
        );
    }
}
