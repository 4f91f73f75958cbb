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
//!
//! **Contour numbers.** `C` of `--pin C:I:J` and `--distance C:I,J`, and every contour number in
//! the messages, count the contours of a key from 0 in the order of its file (the order the
//! formats crate reads them: JSON `contours`, SVG elements and subpaths in document order, glyph
//! contours in font order), closed contours and open paths alike. The library sees the closed
//! contours only; its contour indices are turned back into these numbers before they are shown.

use kurbo::Point;
use shapeblend::correspond::{
    correspond_outlines, CorrespondOptions, PairBy, Strategy, WorkModel, WorkParams,
};
use shapeblend::{BlendOptions, ContourPair, Outline};
use shapeblend_io::{Shape, Styling};

use crate::fail::{from_correspond, Failure};
use crate::keys::Key;
use crate::options::{BlendArgs, CorrespondArg, DistanceArg, PairByArg, WorkArg};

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
    /// For each output contour: the contour of the first key and of the second key it comes
    /// from (`None` for the missing partner of a contour that grows or shrinks), in the keys'
    /// numbering (see the module documentation).
    pub contours: Vec<(Option<usize>, Option<usize>)>,
    /// For each output contour: the vertex pairs of `--distance C:I,J` on it, checked against
    /// the matched contour (the `I,J` ones, for every contour, are in
    /// [`BlendArgs::options`]). Blend contour `k` with these added to its options.
    pub distances: Vec<Vec<(usize, usize)>>,
}

fn closed_points(o: &Outline) -> Option<&[Point]> {
    match o {
        Outline::Closed(r) => Some(r.points()),
        Outline::Open(_) => None,
    }
}

/// The least-work options the flags ask for: `--work`, `--simplify`. Without pins: those go to
/// their contour pair (see [`contour_pins`]).
pub fn correspond_options(args: &BlendArgs) -> CorrespondOptions {
    let work = match args.work {
        WorkArg::Shapes | WorkArg::Auto => WorkParams::default(),
        WorkArg::Limbs => WorkParams::default().limbs_variant(),
    };
    let model = match args.work {
        WorkArg::Auto => WorkModel::Auto,
        WorkArg::Shapes | WorkArg::Limbs => WorkModel::Given,
    };
    let strategy = match args.correspond {
        CorrespondArg::Auto | CorrespondArg::Index => Strategy::Auto,
        CorrespondArg::LeastWork => Strategy::LeastWork,
        CorrespondArg::Turning => Strategy::Turning,
        CorrespondArg::ArcLength => Strategy::ArcLength,
    };
    CorrespondOptions {
        work,
        model,
        strategy,
        simplify: args.simplify,
        ..CorrespondOptions::default()
    }
}

/// The pins of the flags as `(contour, I, J)`, the contour numbered in the first key's file
/// order. `I:J` is for keys of one contour each (a usage error otherwise, exit 2); a contour
/// that does not exist or is an open path is bad input (exit 1, as a pin vertex out of range
/// is), said here in the flag's own words.
fn contour_pins(
    a: &Key,
    b: &Key,
    args: &BlendArgs,
    ctx: &str,
) -> Result<Vec<(usize, usize, usize)>, Failure> {
    let single = a.outlines.len() == 1 && b.outlines.len() == 1;
    let mut pins = Vec::with_capacity(args.pins.len());
    for p in &args.pins {
        let c = match p.contour {
            Some(c) => c,
            None if single => 0,
            None => {
                return Err(Failure::usage(format!(
                    "--pin {p}: the keys have {} and {} contours; say which contour of the first key with --pin C:{p} (C counts its contours from 0 in file order, open paths included)",
                    a.outlines.len(),
                    b.outlines.len(),
                )))
            }
        };
        if !matches!(a.outlines.get(c), Some(Outline::Closed(_))) {
            let n = a.outlines.len();
            return Err(Failure::input(if c >= n {
                format!(
                    "{ctx}: --pin {p}: contour {c} does not exist ({} has {n} contour(s), 0 to {})",
                    a.name,
                    n.saturating_sub(1)
                )
            } else {
                format!(
                    "{ctx}: --pin {p}: contour {c} of {} is an open path; pins apply to closed contours (open paths are matched by arc length)",
                    a.name
                )
            }));
        }
        pins.push((c, p.a, p.b));
    }
    Ok(pins)
}

/// The `--distance` flags checked against the matched contours: for each output contour, the
/// pairs of `C:I,J` on it. `I,J` (every matched closed contour) is checked on every one so the
/// message can name the contour; its pairs stay in [`BlendArgs::options`]. Every problem is a
/// usage error (exit 2), as a distance vertex out of range has always been.
fn contour_distances(
    a: &Key,
    b: &Key,
    distances: &[DistanceArg],
    m: &Matched,
) -> Result<Vec<Vec<(usize, usize)>>, Failure> {
    let mut out = vec![Vec::new(); m.pairs.len()];
    let closed_len = |k: usize| match &m.pairs[k] {
        ContourPair::Matched(Outline::Closed(r), _) => Some(r.points().len()),
        _ => None,
    };
    for d in distances {
        let (i, j) = d.vertices;
        if i == j {
            return Err(Failure::usage(format!(
                "--distance {d}: a distance needs two different vertices"
            )));
        }
        let check = |k: usize, c: usize, every: bool| -> Result<(), Failure> {
            let n = closed_len(k).unwrap_or(0);
            match [i, j].into_iter().find(|&v| v >= n) {
                None => Ok(()),
                Some(v) => Err(Failure::usage(format!(
                    "--distance {d}: vertex {v} does not exist: contour {c} of {} has {n} vertices after matching (0 to {}){}",
                    a.name,
                    n.saturating_sub(1),
                    if every {
                        "; I,J applies to every matched closed contour, C:I,J to contour C only"
                    } else {
                        ""
                    }
                ))),
            }
        };
        match d.contour {
            None => {
                let mut kept = 0;
                for (k, (ca, _)) in m.contours.iter().enumerate() {
                    if let (Some(c), Some(_)) = (ca, closed_len(k)) {
                        check(k, *c, true)?;
                        kept += 1;
                    }
                }
                if kept == 0 {
                    return Err(Failure::usage(format!(
                        "--distance {d}: {} and {} have no matched closed contour to keep it on (distances are kept on closed contours, by the wire)",
                        a.name, b.name
                    )));
                }
            }
            Some(c) => {
                let n = a.outlines.len();
                if c >= n {
                    return Err(Failure::usage(format!(
                        "--distance {d}: contour {c} does not exist ({} has {n} contour(s), 0 to {})",
                        a.name,
                        n.saturating_sub(1)
                    )));
                }
                if matches!(a.outlines[c], Outline::Open(_)) {
                    return Err(Failure::usage(format!(
                        "--distance {d}: contour {c} of {} is an open path; distances are kept on closed contours (by the wire)",
                        a.name
                    )));
                }
                let Some(k) = m.contours.iter().position(|x| x.0 == Some(c)) else {
                    return Err(Failure::usage(format!(
                        "--distance {d}: contour {c} of {} was not blended",
                        a.name
                    )));
                };
                if closed_len(k).is_none() {
                    return Err(Failure::usage(format!(
                        "--distance {d}: contour {c} of {} has no partner in {} (it shrinks to a point); distances are kept on matched contours",
                        a.name, b.name
                    )));
                }
                check(k, c, false)?;
                out[k].push((i, j));
            }
        }
    }
    Ok(out)
}

/// The note for `kind` (contour, open contour) `contour` of the key `of` that has no partner
/// (in the key `partner`, when there are more than two): it `verb`s ("grows from", "shrinks
/// to") the point `at`, or its own first point (`None`, for open paths).
pub fn unpartnered(
    kind: &str,
    contour: usize,
    of: &str,
    partner: Option<&str>,
    verb: &str,
    at: Option<Point>,
) -> String {
    let partner = partner.map_or(String::new(), |p| format!(" in {p}"));
    let at = at.map_or("its first point".to_string(), |p| {
        format!("({:.4}, {:.4})", p.x, p.y)
    });
    format!("{kind} {contour} of {of} has no partner{partner}; it {verb} {at}")
}

/// Most contours of one kind in one key that get a note each; more are said in one note.
pub const LISTED_UNPARTNERED: usize = 3;

/// The notes for the contours of one kind (contour, open contour) of the key `of` that have no
/// partner (in the key `partner`, when there are more than two) and all `verb` ("grows
/// from", "shrinks to") a point: one note each ([`unpartnered`]) for up to
/// [`LISTED_UNPARTNERED`], else one note that lists their numbers in runs (a drawing of 200
/// strokes that the other key lacks gets one line, not 200).
pub fn unpartnered_notes(
    (kind, of, partner): (&str, &str, Option<&str>),
    verb: &str,
    contours: &[(usize, Option<Point>)],
) -> Vec<String> {
    if contours.len() <= LISTED_UNPARTNERED {
        return contours
            .iter()
            .map(|&(c, at)| unpartnered(kind, c, of, partner, verb, at))
            .collect();
    }
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for &(c, _) in contours {
        match runs.last_mut() {
            Some((_, last)) if *last + 1 == c => *last = c,
            _ => runs.push((c, c)),
        }
    }
    let list: Vec<String> = runs
        .iter()
        .map(|&(x, y)| {
            if x == y {
                format!("{x}")
            } else {
                format!("{x}–{y}")
            }
        })
        .collect();
    let point = if contours.iter().all(|(_, at)| at.is_none()) {
        "its first point"
    } else {
        "a point of the nearest contour of the other key"
    };
    let partner = partner.map_or(String::new(), |p| format!(" in {p}"));
    vec![format!(
        "{} {kind}s of {of} have no partner{partner} ({}); each {verb} {point}",
        contours.len(),
        list.join(", ")
    )]
}

/// How `--pair-by` pairs the contours of two keys.
pub fn pair_by(args: &BlendArgs) -> PairBy {
    match args.pair_by {
        PairByArg::Area => PairBy::AreaAndPosition,
        PairByArg::Order => PairBy::Order,
    }
}

/// `options` with the distance pairs of `--distance C:I,J` on contour `k` added
/// (`distances` as in [`Matched::distances`]; none beyond its end).
pub fn with_contour_distances(
    options: &BlendOptions,
    distances: &[Vec<(usize, usize)>],
    k: usize,
) -> BlendOptions {
    let mut o = options.clone();
    o.distances
        .extend(distances.get(k).into_iter().flatten().copied());
    o
}

/// Match two keys as the flags say; `--distance C:I,J` is checked and its pairs put in
/// [`Matched::distances`], for the caller to add to the options of their contour.
pub fn match_keys(a: &Key, b: &Key, args: &BlendArgs) -> Result<Matched, Failure> {
    let mut m = match_contours(a, b, args)?;
    m.distances = contour_distances(a, b, &args.distances, &m)?;
    Ok(m)
}

fn match_contours(a: &Key, b: &Key, args: &BlendArgs) -> Result<Matched, Failure> {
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
        styling.shapes.push(Shape::new(None, Default::default()));
    }
    let mut m = Matched {
        pairs: Vec::new(),
        styling,
        notes: Vec::new(),
        lines: Vec::new(),
        contours: Vec::new(),
        distances: Vec::new(),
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
            m.contours.push((Some(k), Some(k)));
        }
        return Ok(m);
    }
    if matches!(
        args.correspond,
        CorrespondArg::Turning | CorrespondArg::ArcLength
    ) && !args.pins.is_empty()
    {
        return Err(Failure::usage(
            "--pin needs --correspond auto or least-work (pins name vertices for the least-work programme)",
        ));
    }
    let options = correspond_options(args);
    // Closed contours by the correspondence strategy, open ones by arc length, each kind paired separately.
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
    let pins = contour_pins(a, b, args, &ctx)?;
    let matches = correspond_outlines(&a.outlines, &b.outlines, pair_by(args), &options, &pins)
        .map_err(|e| from_correspond(&ctx, e))?;
    // A contour of the second key that grows from a point belongs to the shape (path) of that
    // key's contours it was drawn with: draw it in the shape of the first key that those
    // contours were matched to, so that a hole the second key adds is cut out of the same
    // fill, under the same fill rule, instead of being filled on its own layer.
    let shape_of_b = |jb: usize| b.drawing.styling.shape_of.get(jb).copied().unwrap_or(0);
    let mut shape_for_b: Vec<(usize, usize)> = Vec::new();
    for x in &matches {
        if let (Some(ia), Some(jb), Some(_)) = (x.from.0, x.from.1, &x.correspondence) {
            let sb = shape_of_b(jb);
            if !shape_for_b.iter().any(|(s, _)| *s == sb) {
                shape_for_b.push((sb, style_a(ia)));
            }
        }
    }
    let style_grown = |jb: usize| {
        let sb = shape_of_b(jb);
        shape_for_b
            .iter()
            .find(|(s, _)| *s == sb)
            .map_or_else(|| style_b(jb), |(_, sa)| *sa)
    };
    // The contours without a partner, closed ([0]) and open ([1]): (shrinking, growing), each
    // (contour, the point it shrinks to or grows from).
    type Alone = Vec<(usize, Option<Point>)>;
    let mut alone: [(Alone, Alone); 2] = Default::default();
    for x in matches {
        let open = matches!(
            x.pair,
            ContourPair::Matched(Outline::Open(_), _)
                | ContourPair::Grows {
                    to: Outline::Open(_),
                    ..
                }
                | ContourPair::Shrinks {
                    from: Outline::Open(_),
                    ..
                }
        );
        match (&x.pair, x.from) {
            (ContourPair::Matched(..), (Some(ia), Some(jb))) => {
                if let Some(c) = &x.correspondence {
                    if c.reversed_b {
                        m.notes.push(format!(
                            "contour {jb} of {} runs the other way; it was reversed to match contour {ia} of {}",
                            b.name, a.name
                        ));
                    }
                    m.lines.push((c.a.clone(), c.b.clone()));
                }
                m.styling.shape_of.push(style_a(ia));
            }
            (ContourPair::Grows { from, .. }, (_, Some(jb))) => {
                let at = (!open).then_some(*from);
                alone[usize::from(open)].1.push((jb, at));
                m.styling
                    .shape_of
                    .push(if open { style_b(jb) } else { style_grown(jb) });
            }
            (ContourPair::Shrinks { to, .. }, (Some(ia), _)) => {
                let at = (!open).then_some(*to);
                alone[usize::from(open)].0.push((ia, at));
                m.styling.shape_of.push(style_a(ia));
            }
            _ => m.styling.shape_of.push(0),
        }
        m.contours.push(x.from);
        m.pairs.push(x.pair);
    }
    for (open, (shrinking, growing)) in alone.iter().enumerate() {
        let kind = if open == 1 { "open contour" } else { "contour" };
        m.notes.extend(unpartnered_notes(
            (kind, &a.name, None),
            "shrinks to",
            shrinking,
        ));
        m.notes.extend(unpartnered_notes(
            (kind, &b.name, None),
            "grows from",
            growing,
        ));
    }
    end_styles(&mut m.styling, &m.pairs, &m.contours, b_offset, shape_of_b);
    Ok(m)
}

/// How large an outline counts when a shape takes the style of its largest contour: closed
/// contours by area, before every open one ([`size_order`]).
pub fn drawn_size(o: &Outline) -> (bool, f64) {
    match o {
        Outline::Closed(r) => (true, r.signed_area().abs()),
        Outline::Open(_) => (false, 0.0),
    }
}

/// The order of two [`drawn_size`]s, smaller first.
pub fn size_order(x: (bool, f64), y: (bool, f64)) -> std::cmp::Ordering {
    x.0.cmp(&y.0).then(x.1.total_cmp(&y.1))
}

/// The styles the output's shapes end in (their [`Shape::stops`] at `t = 0` and `1`): a red square that becomes a blue
/// circle turns blue on the way, and the frame at `t = 1` is drawn as the second key is.
///
/// The output draws its contours in the first key's shapes (paths), so that the frame at
/// `t = 0` is the first key as drawn. A shape whose contours travel to contours of several
/// shapes of the second key (the parts of one figure that the second key colours
/// differently) is split into one shape per partner, each right after the last, in the first
/// key's order — unless it has holes, which must stay cut out of the same fill: then it
/// takes the partner of its largest contour (closed contours by area before open ones). A
/// shape whose contours all shrink keeps its style. The second key's shapes drawn for its
/// own contours (those that grow with no partner in their shape) go right after the last
/// shape whose partner the second key draws before them, so that they are stacked at
/// `t = 1` much as that key stacks them (the first key's shapes keep their order).
fn end_styles(
    styling: &mut Styling,
    pairs: &[ContourPair],
    from: &[(Option<usize>, Option<usize>)],
    b_offset: usize,
    shape_of_b: impl Fn(usize) -> usize,
) {
    let larger = |x: (bool, f64), y: (bool, f64)| size_order(x, y).is_gt();
    // For every output contour drawn in a shape of the first key: the second key's shape
    // of its partner (matched, or the contour that grows), and its size.
    let n = b_offset.min(styling.shapes.len());
    let mut partner: Vec<Option<(usize, (bool, f64))>> = vec![None; pairs.len()];
    let mut holes = vec![false; n];
    for (k, (pair, &(_, jb))) in pairs.iter().zip(from).enumerate() {
        let s = styling.shape_of[k];
        if s >= n {
            continue; // drawn in a shape of the second key already
        }
        let outline = match pair {
            ContourPair::Matched(x, _) => x,
            ContourPair::Grows { to, .. } => to,
            ContourPair::Shrinks { .. } => continue,
        };
        if let Outline::Closed(r) = outline {
            holes[s] |= r.signed_area() < 0.0;
        }
        if let Some(jb) = jb {
            partner[k] = Some((b_offset + shape_of_b(jb), drawn_size(outline)));
        }
    }
    // Per shape of the first key, its partners' styles (each named by the first partner
    // shape drawn in it) in order of first appearance, with the size of the largest contour
    // of each: partners drawn alike need no split.
    let same = |x: usize, y: usize| styling.shapes[x].style == styling.shapes[y].style;
    let mut partners: Vec<Vec<(usize, (bool, f64))>> = vec![Vec::new(); n];
    for (k, p) in partner.iter_mut().enumerate() {
        let Some((sb, sz)) = p else { continue };
        let list = &mut partners[styling.shape_of[k]];
        if let Some(&(first, _)) = list.iter().find(|(s, _)| same(*s, *sb)) {
            *sb = first;
        }
        let (sb, sz) = (*sb, *sz);
        match list.iter_mut().find(|(s, _)| *s == sb) {
            Some(entry) if larger(sz, entry.1) => entry.1 = sz,
            Some(_) => {}
            None => list.push((sb, sz)),
        }
    }
    // The new shapes: each of the first key's followed by its splits (`partner_of`: the
    // second key's shape each ends in); then the second key's.
    let old = std::mem::take(&mut styling.shapes);
    let mut partner_of: Vec<Option<usize>> = Vec::with_capacity(n);
    let mut index_of = vec![(0usize, Vec::new()); n]; // (new index, [(sb, new index)])
    for (sa, list) in partners.iter().enumerate() {
        let base = &old[sa];
        let ending = |sb: usize| {
            let stops = vec![(0.0, base.style.clone()), (1.0, old[sb].style.clone())];
            base.clone().with_stops(stops)
        };
        let largest = list
            .iter()
            .copied()
            .reduce(|x, y| if larger(y.1, x.1) { y } else { x });
        index_of[sa].0 = styling.shapes.len();
        if holes[sa] || list.len() < 2 {
            styling
                .shapes
                .push(largest.map_or_else(|| base.clone(), |(sb, _)| ending(sb)));
            partner_of.push(largest.map(|(sb, _)| sb));
            continue;
        }
        // One shape per partner; the first partner's contours keep the shape itself.
        styling.shapes.push(ending(list[0].0));
        partner_of.push(Some(list[0].0));
        for &(sb, _) in &list[1..] {
            index_of[sa].1.push((sb, styling.shapes.len()));
            styling.shapes.push(ending(sb));
            partner_of.push(Some(sb));
        }
    }
    // The second key's own shapes (its contours that grow with no partner in their shape)
    // go where that key draws them: right after the last shape whose partner it draws
    // before them (at the bottom if none), in its order.
    let mut order: Vec<(usize, usize)> =
        (0..styling.shapes.len()).map(|p| (2 * p + 1, p)).collect();
    for sb in n..old.len() {
        let below = partner_of.iter().rposition(|q| q.is_some_and(|q| q < sb));
        order.push((
            below.map_or(0, |p| 2 * p + 2),
            sb - n + styling.shapes.len(),
        ));
    }
    order.sort_by_key(|&(key, _)| key); // stable: the second key's order among equals
    let b_start = styling.shapes.len();
    let mut all: Vec<Option<Shape>> = styling.shapes.drain(..).map(Some).collect();
    all.extend(old.into_iter().skip(n).map(Some));
    let mut new_index = vec![0; all.len()];
    for (to, &(_, from)) in order.iter().enumerate() {
        new_index[from] = to;
        styling.shapes.extend(all[from].take());
    }
    for (k, s) in styling.shape_of.iter_mut().enumerate() {
        let at = if *s >= n {
            b_start + (*s - n)
        } else {
            let (own, splits) = &index_of[*s];
            let split = partner[k].and_then(|(sb, _)| splits.iter().find(|(x, _)| *x == sb));
            split.map_or(*own, |&(_, i)| i)
        };
        *s = new_index[at];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::keys;
    use clap::Parser;
    use shapeblend::correspond::{correspond_contours, correspond_contours_pinned, ContourMatch};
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
            keys::read_key(
                &format!("{dir}/{f}"),
                &ReadOptions::default(),
                keys::Crossings::Keep,
            )
            .unwrap_or_else(|e| panic!("{f}: {e}"))
        };
        (read("figure-01.json"), read("figure-05.json"))
    }

    #[test]
    fn many_unpartnered_contours_are_one_note_with_their_numbers_in_runs() {
        let few = unpartnered_notes(
            ("contour", "b.svg", None),
            "grows from",
            &[(2, Some(Point::new(1.0, 2.0)))],
        );
        assert_eq!(
            few,
            vec!["contour 2 of b.svg has no partner; it grows from (1.0000, 2.0000)".to_string()]
        );
        let many: Vec<(usize, Option<Point>)> =
            [1, 2, 3, 5, 7, 8].iter().map(|&c| (c, None)).collect();
        assert_eq!(
            unpartnered_notes(("open contour", "a.svg", None), "shrinks to", &many),
            vec![
                "6 open contours of a.svg have no partner (1–3, 5, 7–8); each shrinks to its first point"
                    .to_string()
            ]
        );
    }

    /// With one closed contour per key the direct match is what `correspond_contours` gives
    /// (pins in the options) and what `correspond_contours_pinned` gives (pins on contour 0),
    /// under every option they take: the work constants, pins (`I:J` and `0:I:J`),
    /// simplification, pairing.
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
            &["--work", "auto"],
            &["--pin", "0:25"],
            &["--pin", "0:0:25"],
            &["--pin", "3:0", "--pin", "40:60", "--work", "limbs"],
            &["--pin", "0:3:0", "--pin", "40:60", "--work", "limbs"],
            &["--simplify", "1.5"],
            &["--pair-by", "order"],
        ] {
            let f = flags(args);
            let m = match_keys(&a, &b, &f).unwrap_or_else(|e| panic!("{args:?}: {e}"));
            let (options, by) = (correspond_options(&f), pair_by(&f));
            let pins: Vec<(usize, usize)> = f.pins.iter().map(|p| (p.a, p.b)).collect();
            let in_options = CorrespondOptions {
                pins: pins.clone(),
                ..options.clone()
            };
            let on_contour: Vec<_> = pins.iter().map(|&(i, j)| (0, i, j)).collect();
            for library in [
                correspond_contours(&pa, &pb, by, &in_options),
                correspond_contours_pinned(&pa, &pb, by, &options, &on_contour),
            ] {
                let library = library.unwrap_or_else(|e| panic!("{args:?}: {e}"));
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
                assert_eq!(m.contours, vec![(Some(0), Some(0))], "{args:?}");
                for (x, y) in &pins {
                    // A pinned vertex of the first key travels to its pinned partner.
                    let k = c.a.iter().position(|p| *p == pa[0][*x]);
                    assert_eq!(k.map(|k| c.b[k]), Some(pb[0][*y]), "{args:?}");
                }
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
        let options = CorrespondOptions {
            pins: vec![(0, b.outlines[0].points().len() + 5)],
            ..correspond_options(&flags(&[]))
        };
        let library = correspond_contours(&pa, &pb, PairBy::AreaAndPosition, &options);
        assert!(
            library.is_err_and(|e| e
                .to_string()
                .starts_with("contour 0 of the first key / contour 0 of the second key: ")),
            "correspond_contours wraps the error"
        );
    }

    /// A key of the two figures side by side: contour 0 is `first`, contour 1 is `second`
    /// moved right by 500 (so the pairing by area and position keeps them apart).
    fn side_by_side(first: &Key, second: &Key, name: &str) -> Key {
        let moved: Vec<Point> = second.outlines[0]
            .points()
            .iter()
            .map(|p| Point::new(p.x + 500.0, p.y))
            .collect();
        let drawing = shapeblend_io::Drawing {
            contours: vec![
                shapeblend_io::Contour {
                    points: first.outlines[0].points().to_vec(),
                    closed: true,
                },
                shapeblend_io::Contour {
                    points: moved,
                    closed: true,
                },
            ],
            ..first.drawing.clone()
        };
        keys::key_from_drawing(name, drawing).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Pins of different contours go to their own pair, each vertex to its partner; `I:J` on
    /// keys of several contours is a usage error that suggests `C:I:J`.
    #[test]
    fn contour_pins_go_to_their_own_pair() {
        let (f1, f5) = figures();
        let (a, b) = (side_by_side(&f1, &f5, "a"), side_by_side(&f5, &f1, "b"));
        let f = flags(&["--pin", "0:3:20", "--pin", "1:10:4", "--pin", "1:30:40"]);
        let m = match_keys(&a, &b, &f).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(m.contours, vec![(Some(0), Some(0)), (Some(1), Some(1))]);
        for p in &f.pins {
            let c = p.contour.unwrap();
            let (ka, kb) = (a.outlines[c].points(), b.outlines[c].points());
            let (la, lb) = &m.lines[c];
            let k = la.iter().position(|q| *q == ka[p.a]);
            assert_eq!(k.map(|k| lb[k]), Some(kb[p.b]), "{p}");
        }
        let e = match match_keys(&a, &b, &flags(&["--pin", "3:20"])) {
            Ok(_) => panic!("I:J on two contours is refused"),
            Err(e) => e,
        };
        assert_eq!(e.code, 2);
        assert!(e.message.contains("--pin C:3:20"), "{}", e.message);
    }

    /// Contour numbers in errors are the keys' own, open paths counted: with an open path
    /// first, closed contour 0 of the library is contour 1 of the key.
    #[test]
    fn pair_errors_name_the_keys_contours() {
        let (f1, f5) = figures();
        let with_path = |k: &Key, name: &str| {
            let mut d = k.drawing.clone();
            d.contours = vec![
                shapeblend_io::Contour {
                    points: vec![Point::new(0.0, 0.0), Point::new(1.0, 1.0)],
                    closed: false,
                },
                d.contours[0].clone(),
            ];
            keys::key_from_drawing(name, d).unwrap_or_else(|e| panic!("{e}"))
        };
        let a = with_path(&f1, "a");
        let b = side_by_side(&f5, &f1, "b");
        let too_far = format!("1:0:{}", b.outlines[0].points().len() + 5);
        let e = match match_keys(&a, &b, &flags(&["--pin", &too_far])) {
            Ok(_) => panic!("a pin beyond its partner's vertices is refused"),
            Err(e) => e,
        };
        assert_eq!(e.code, 1);
        let pair = m_pair(&a, &b, &flags(&[]));
        assert_eq!(pair, (Some(1), Some(0)));
        assert!(
            e.message
                .contains("contour 1 of the first key / contour 0 of the second key: pin "),
            "{}",
            e.message
        );
        for (pin, needle) in [
            ("0:0:0", "contour 0 of a is an open path"),
            (
                "2:0:0",
                "contour 2 does not exist (a has 2 contour(s), 0 to 1)",
            ),
        ] {
            let e = match match_keys(&a, &b, &flags(&["--pin", pin])) {
                Ok(_) => panic!("{pin} is refused"),
                Err(e) => e,
            };
            assert_eq!(e.code, 1, "{pin}");
            assert!(e.message.contains(needle), "{pin}: {}", e.message);
        }
    }

    /// The pair of the first key's closed contour (the first matched pair).
    fn m_pair(a: &Key, b: &Key, f: &BlendArgs) -> (Option<usize>, Option<usize>) {
        let m = match_keys(a, b, f).unwrap_or_else(|e| panic!("{e}"));
        m.contours
            .iter()
            .zip(&m.pairs)
            .find(|(_, p)| matches!(p, ContourPair::Matched(Outline::Closed(_), _)))
            .map(|(c, _)| *c)
            .unwrap_or((None, None))
    }
}
