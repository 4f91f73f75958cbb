//! Quality measures of in-betweens: what the paper argues by, as numbers.
//!
//! *Why one long file:* each measure is short, but the crossing counts need their grid and
//! exact predicates (a third of the code), and two fifths of the file are the tests.
//!
//! The paper's claims about intrinsic blending are qualitative — a rotating arm does not wither
//! (figure 1), angles change more nearly monotonically than under linear paths (figure 6,
//! section 4), and the outline does not fold. This module turns each claim into a measure that
//! can be computed for any method on any pair of keys:
//!
//! * **Area and perimeter** ([`signed_area`], [`perimeter`]): a withering arm loses area; a
//!   blend of two rigid poses should keep both (nearly) constant.
//! * **Length change** ([`length_change`]): how far each edge length of an in-between is from
//!   its interpolated value `L̄_i = (1 − t)·L_Ai + t·L_Bi` (eq. 5), relative to `L̄_i`. The edge
//!   tweak changes lengths on purpose (eq. 6), so this is its cost; linear paths change them as
//!   a side effect (a rotating edge shortens).
//! * **Self-intersections** ([`self_intersections`]): pairs of non-adjacent edges that share a
//!   point (crossing or touching), decided exactly with Shewchuk's adaptive orientation
//!   predicates (the `robust` crate), so the count does not depend on rounding. Candidate pairs
//!   come from a sparse uniform grid whose cell is the mean edge length, so the cost is about
//!   linear in the number of vertices for outlines of even edge lengths (10⁵ vertices take
//!   milliseconds). A folded in-between has at least one such pair; a simple polygon has none.
//!   [`self_intersections_capped`] bounds the work for untrusted input (and says when it
//!   stopped short); [`crossings_between`] counts the pairs of edges of two polygons (two
//!   contours of one shape) that meet, on the same grid, and [`crossings_among_capped`] those
//!   of every pair of contours of a shape (pairs whose bounding boxes are apart cost O(1)).
//! * **Non-monotonic angles** ([`non_monotonic_angles`]): over a sequence of frames, the number
//!   of vertices whose turning angle first rises and later falls (or the reverse) by more than
//!   [`ANGLE_TOL`]. Intrinsic in-betweens interpolate the angles linearly, so they are monotone
//!   by construction; linear paths need not be (section 4).
//! * **Error against the truth** ([`truth_error`]): for articulated limbs
//!   (`articulated`, a feature) the true in-between is known. After moving both polygons so that
//!   their area centroids coincide (the anchor of the default placement), the error is the
//!   largest distance between corresponding vertices divided by a reference length (the
//!   benchmark uses the limb's total segment length). Rotation is *not* aligned: turning the
//!   right amount is part of what is measured.
//!
//! Everything here is pure computation on slices of points; [`FrameMetrics::measure`] bundles
//! the per-frame measures.

use kurbo::{Point, Vec2};
use robust::{orient2d, Coord};

use crate::intrinsic::{nearest_branch, wrap_angle};
use crate::ring::{area_centroid, signed_area};

/// Tolerance, in radians, of [`non_monotonic_angles`]: a turning angle may move against its
/// overall trend by up to this much and still count as monotone. Angles measured from `f64`
/// coordinates carry rounding of about `1e-16 × |P| / L` (coordinate size over edge length),
/// far below this for any sensible outline; real kinks move angles by 10⁻³ rad and more.
pub const ANGLE_TOL: f64 = 1e-7;

/// Sum of the edge lengths of the closed polygon.
pub fn perimeter(points: &[Point]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| (points[(i + 1) % n] - points[i]).hypot())
        .sum()
}

/// How edge lengths differ from their expected values.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LengthChange {
    /// Largest `|L_i − L̄_i| / L̄_i`.
    pub max: f64,
    /// Mean of `|L_i − L̄_i| / L̄_i`.
    pub mean: f64,
    /// The edge where the largest change occurs.
    pub worst_edge: Option<usize>,
}

/// Relative change of the edge lengths of the closed polygon `points` against `expected`
/// (normally the interpolated lengths `L̄_i` of eq. 5). Edges beyond the shorter of the two
/// slices are ignored; an expected length of zero gives an infinite change unless the edge
/// has zero length too.
pub fn length_change(points: &[Point], expected: &[f64]) -> LengthChange {
    let n = points.len().min(expected.len());
    let mut out = LengthChange::default();
    if n == 0 {
        return out;
    }
    let mut sum = 0.0;
    for (i, &e) in expected.iter().enumerate().take(n) {
        let l = (points[(i + 1) % points.len()] - points[i]).hypot();
        let d = (l - e).abs();
        let rel = if d == 0.0 { 0.0 } else { d / e.abs() };
        sum += rel;
        if out.worst_edge.is_none() || rel > out.max {
            out.max = rel;
            out.worst_edge = Some(i);
        }
    }
    out.mean = sum / n as f64;
    out
}

/// Edge pairs of closed polygons that share a point: the result of [`self_intersections`],
/// [`self_intersections_capped`] and [`crossings_between`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Crossings {
    /// Number of unordered pairs of edges that share at least one point (for one polygon:
    /// pairs of non-adjacent edges).
    pub count: usize,
    /// The first such pair `(i, j)` in lexicographic order (edge `i` runs from `P_i` to
    /// `P_{i+1 mod n}`). For one polygon `i < j`; for [`crossings_between`] `i` is an edge of
    /// the first polygon and `j` one of the second.
    pub first: Option<(usize, usize)>,
    /// Whether every pair was decided. `false` when [`self_intersections_capped`] reached its
    /// cap — `count` is then a lower bound, and `first` is the first pair found so far — or
    /// when a coordinate is not finite (nothing is decided: `count` is 0).
    pub complete: bool,
}

impl Default for Crossings {
    /// No pairs, and nothing left undecided (the result for fewer than four vertices).
    fn default() -> Crossings {
        Crossings {
            count: 0,
            first: None,
            complete: true,
        }
    }
}

fn coord(p: Point) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// Whether the closed segments `ab` and `cd` share a point (crossing, touching or overlapping),
/// decided exactly.
pub fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let d1 = orient2d(coord(a), coord(b), coord(c));
    let d2 = orient2d(coord(a), coord(b), coord(d));
    let d3 = orient2d(coord(c), coord(d), coord(a));
    let d4 = orient2d(coord(c), coord(d), coord(b));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    // Touching or collinear: a point exactly on the other segment's line must lie within its
    // bounding box (exact comparisons of input coordinates).
    let within = |p: Point, q: Point, r: Point| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    (d1 == 0.0 && within(a, b, c))
        || (d2 == 0.0 && within(a, b, d))
        || (d3 == 0.0 && within(c, d, a))
        || (d4 == 0.0 && within(c, d, b))
}

/// Count the pairs of non-adjacent edges of the closed polygon `points` that share a point.
///
/// Edges `i` and `j` are adjacent when they share a vertex (`j = i ± 1 mod n`); those pairs
/// are not tested. Candidate pairs are the edges that pass through a common cell of a sparse
/// uniform grid whose cell is the mean edge length (see [`self_intersections_capped`]); each
/// candidate is then decided exactly by [`segments_intersect`]. The work has no bound: many
/// tiny edges in one cell cost the square of their number, so untrusted input wants
/// [`self_intersections_capped`]. A non-finite coordinate gives `count` 0 and `complete`
/// false.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::self_intersections;
/// // A bow tie: edges 0 and 2 cross.
/// let bow = [Point::new(0., 0.), Point::new(2., 2.), Point::new(2., 0.), Point::new(0., 2.)];
/// let c = self_intersections(&bow);
/// assert_eq!((c.count, c.first, c.complete), (1, Some((0, 2)), true));
/// ```
pub fn self_intersections(points: &[Point]) -> Crossings {
    self_intersections_capped(points, u64::MAX)
}

/// [`self_intersections`] that stops after `max_pair_tests` candidate pairs.
///
/// **Grid.** Every edge is entered into each cell of side `h` (the mean edge length) that its
/// segment passes through: per column of cells the segment's part in the column gives a range
/// of rows. Entering widens both by a margin of 16 ε (ε the machine epsilon) of the polygon's
/// extent plus 10⁻⁹ `h` — more than the rounding of computing the cells — so two edges that
/// share a point always share a cell. The cells are sorted; then for `i = 0, 1, …` every edge
/// `j > i` met in one of edge `i`'s cells is a candidate, decided once, exactly. An edge of
/// length `L` has at most about `6 + 4.3 L/h` entries (usually two or three), so there are at
/// most about `10 n` in all and for outlines of even edge lengths the cost is about linear in
/// the number of vertices (10⁵ vertices take milliseconds); the cap bounds the quadratic case,
/// many short edges crowded into one cell (say, one long edge and many tiny ones).
///
/// **Cap.** A candidate pair costs one test each time it is met in a shared cell (edges `i`
/// and `j > i` meeting in two cells cost two). When the tests would exceed `max_pair_tests` the
/// count stops and [`Crossings::complete`] is false: `count` is then a lower bound. Since edges
/// are taken in order, every pair `(i, j)` whose `i` is below the edge being tested when the
/// cap was reached has been decided, so a `first` pair from such an `i` is the true first.
/// Memory is linear in the number of grid entries whatever the cap.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::self_intersections_capped;
/// // The pentagram {5/2}: five pairs, but a cap of two tests stops short.
/// let star: Vec<Point> = (0..5)
///     .map(|k| {
///         let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
///         Point::new(a.cos(), a.sin())
///     })
///     .collect();
/// assert_eq!(self_intersections_capped(&star, 1000).count, 5);
/// let cut = self_intersections_capped(&star, 2);
/// assert!(!cut.complete && cut.count <= 2);
/// ```
pub fn self_intersections_capped(points: &[Point], max_pair_tests: u64) -> Crossings {
    let n = points.len();
    if n < 4 {
        return Crossings::default();
    }
    meeting_pairs(&closed_edges(&[points]), Pairs::Within, max_pair_tests)
}

/// Count the pairs of an edge of the closed polygon `a` and an edge of the closed polygon `b`
/// that share a point (crossing, touching or overlapping), such as two contours of one shape
/// that cut into each other. `first` is `(edge of a, edge of b)`. The grid and the exact tests
/// are those of [`self_intersections_capped`], on the edges of both polygons, testing only
/// pairs of one edge from each; polygons whose bounding boxes are apart are not gridded at
/// all. Uncapped, as [`self_intersections`] ([`crossings_between_capped`] bounds the work); a
/// non-finite coordinate gives `count` 0 and `complete` false.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::crossings_between;
/// let square = |x: f64, y: f64| [Point::new(x, y), Point::new(x + 2., y), Point::new(x + 2., y + 2.), Point::new(x, y + 2.)];
/// // Two squares overlapping at a corner: each of two edges of one cuts an edge of the other.
/// let c = crossings_between(&square(0., 0.), &square(1., 1.));
/// assert_eq!((c.count, c.first), (2, Some((1, 0))));
/// assert_eq!(crossings_between(&square(0., 0.), &square(5., 0.)).count, 0);
/// ```
pub fn crossings_between(a: &[Point], b: &[Point]) -> Crossings {
    crossings_between_capped(a, b, u64::MAX)
}

/// [`crossings_between`] with at most `max_pair_tests` exact pair tests, for untrusted input
/// as in [`self_intersections_capped`]: when the cap is reached the count so far is returned
/// with `complete` false (a lower bound).
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::crossings_between_capped;
/// let square = |x: f64, y: f64| [Point::new(x, y), Point::new(x + 2., y), Point::new(x + 2., y + 2.), Point::new(x, y + 2.)];
/// let c = crossings_between_capped(&square(0., 0.), &square(1., 1.), 1000);
/// assert_eq!((c.count, c.complete), (2, true));
/// let cut = crossings_between_capped(&square(0., 0.), &square(1., 1.), 1);
/// assert!(!cut.complete && cut.count <= 1);
/// ```
pub fn crossings_between_capped(a: &[Point], b: &[Point], max_pair_tests: u64) -> Crossings {
    crossings_across((a, Extent::of(a)), (b, Extent::of(b)), max_pair_tests)
}

/// Edge pairs of two different contours of one shape that share a point: the result of
/// [`crossings_among_capped`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContourCrossings {
    /// Number of pairs of an edge of one contour and an edge of another that share a point
    /// (a lower bound unless [`complete`](Self::complete)).
    pub count: usize,
    /// The first such pair, `((k, i), (l, j))`: edge `i` of contour `k` and edge `j` of
    /// contour `l > k`, from the first pair of contours `(k, l)` in lexicographic order that
    /// has one (within it, the [`Crossings::first`] of [`crossings_between_capped`]).
    pub first: Option<((usize, usize), (usize, usize))>,
    /// Whether every pair of contours was fully decided (see [`Crossings::complete`]).
    pub complete: bool,
}

/// [`crossings_between_capped`] on every pair of `contours` (closed polygons), added up: the
/// total count, the first pair and whether every pair was fully decided are exactly those of
/// calling it on each pair `(k, l)`, `k < l`, in order, with the cap `max_pair_tests` for
/// each pair.
///
/// The bounding box of each contour is found once (a scan of its points); two contours whose
/// boxes are apart cannot share a point, so such a pair costs one comparison of boxes, O(1),
/// and is neither gridded nor tested. The pairs whose boxes overlap are gridded as in
/// [`crossings_between_capped`]. The number of pairs compared is still `K(K − 1)/2` for `K`
/// contours, and in the worst case (every box overlapping every other, such as nested
/// contours) every pair is gridded, so the cost is quadratic in the number of contours.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::crossings_among_capped;
/// let square = |x: f64, y: f64| vec![Point::new(x, y), Point::new(x + 2., y), Point::new(x + 2., y + 2.), Point::new(x, y + 2.)];
/// // Two squares overlapping at a corner, and one far away.
/// let shapes = [square(0., 0.), square(50., 0.), square(1., 1.)];
/// let contours: Vec<&[Point]> = shapes.iter().map(Vec::as_slice).collect();
/// let c = crossings_among_capped(&contours, 1000);
/// assert_eq!((c.count, c.first, c.complete), (2, Some(((0, 1), (2, 0))), true));
/// ```
pub fn crossings_among_capped(contours: &[&[Point]], max_pair_tests: u64) -> ContourCrossings {
    let extents: Vec<Extent> = contours.iter().map(|c| Extent::of(c)).collect();
    let mut out = ContourCrossings {
        count: 0,
        first: None,
        complete: true,
    };
    for (k, (a, ea)) in contours.iter().zip(&extents).enumerate() {
        for (l, (b, eb)) in contours.iter().zip(&extents).enumerate().skip(k + 1) {
            let c = crossings_across((*a, *ea), (*b, *eb), max_pair_tests);
            out.count += c.count;
            out.complete &= c.complete;
            if out.first.is_none() {
                out.first = c.first.map(|(i, j)| ((k, i), (l, j)));
            }
        }
    }
    out
}

/// What [`crossings_across`] needs to know of a polygon before gridding it.
#[derive(Clone, Copy, Debug)]
enum Extent {
    /// No points.
    Empty,
    /// A coordinate is not finite.
    NonFinite,
    /// The smallest and largest coordinates.
    Box(Point, Point),
}

impl Extent {
    /// The extent of `points`, in one scan.
    fn of(points: &[Point]) -> Extent {
        let Some(&p0) = points.first() else {
            return Extent::Empty;
        };
        let finite = |p: &Point| p.x.is_finite() && p.y.is_finite();
        if !points.iter().all(finite) {
            return Extent::NonFinite;
        }
        let (lo, hi) = points.iter().fold((p0, p0), |(lo, hi), p| {
            (
                Point::new(lo.x.min(p.x), lo.y.min(p.y)),
                Point::new(hi.x.max(p.x), hi.y.max(p.y)),
            )
        });
        Extent::Box(lo, hi)
    }
}

/// [`crossings_between_capped`] of `a` and `b`, given their extents: nothing for an empty
/// polygon, nothing decided for a non-finite one, nothing for boxes apart (in O(1)), else the
/// grid.
fn crossings_across(
    (a, ea): (&[Point], Extent),
    (b, eb): (&[Point], Extent),
    max_pair_tests: u64,
) -> Crossings {
    match (ea, eb) {
        (Extent::Empty, _) | (_, Extent::Empty) => Crossings::default(),
        (Extent::NonFinite, _) | (_, Extent::NonFinite) => Crossings {
            complete: false,
            ..Crossings::default()
        },
        (Extent::Box(la, ha), Extent::Box(lb, hb)) => {
            if la.x > hb.x || lb.x > ha.x || la.y > hb.y || lb.y > ha.y {
                Crossings::default()
            } else {
                meeting_pairs(
                    &closed_edges(&[a, b]),
                    Pairs::Across { split: a.len() },
                    max_pair_tests,
                )
            }
        }
    }
}

/// The edges of closed polygons, one after the other.
fn closed_edges(polygons: &[&[Point]]) -> Vec<(Point, Point)> {
    polygons
        .iter()
        .flat_map(|ps| (0..ps.len()).map(move |i| (ps[i], ps[(i + 1) % ps.len()])))
        .collect()
}

/// Which pairs of edges [`meeting_pairs`] tests.
#[derive(Clone, Copy, Debug)]
enum Pairs {
    /// The edges of one closed polygon: every pair of non-adjacent edges.
    Within,
    /// Edges `0..split` of one polygon and `split..` of another: every pair of one from each;
    /// `first` names the second edge from `split`.
    Across { split: usize },
}

/// The pairs of `edges` selected by `pairs` that share a point, by the grid described at
/// [`self_intersections_capped`], stopping after `max_pair_tests` candidate visits.
fn meeting_pairs(edges: &[(Point, Point)], pairs: Pairs, max_pair_tests: u64) -> Crossings {
    let Some(grid) = Grid::new(edges) else {
        return Crossings {
            complete: false,
            ..Crossings::default()
        };
    };
    let m = edges.len();
    let (firsts, partners_from) = match pairs {
        Pairs::Within => (m, 0),
        Pairs::Across { split } => (split, split),
    };
    let mut out = Crossings::default();
    // The last edge `i` that tested `j`, so that a pair met in several cells is decided once.
    let mut tested_by = vec![usize::MAX; m];
    let mut tests: u64 = 0;
    for i in 0..firsts {
        for &pos in grid.cells_of(i) {
            let end = grid.cell_end[pos];
            // Entries of a cell are sorted by edge: the partners of `i` follow it.
            let from =
                pos + 1 + grid.entries[pos + 1..end].partition_point(|e| e.2 < partners_from);
            for entry in &grid.entries[from..end] {
                tests += 1;
                if tests > max_pair_tests {
                    out.complete = false;
                    return out;
                }
                let j = entry.2;
                if tested_by[j] == i {
                    continue;
                }
                tested_by[j] = i;
                if matches!(pairs, Pairs::Within) && (j == i + 1 || (i == 0 && j == m - 1)) {
                    continue;
                }
                let ((a, b), (c, d)) = (edges[i], edges[j]);
                if segments_intersect(a, b, c, d) {
                    out.count += 1;
                    let pair = (i, j - partners_from);
                    if out.first.is_none_or(|f| pair < f) {
                        out.first = Some(pair);
                    }
                }
            }
        }
    }
    out
}

/// The sparse uniform grid of [`self_intersections_capped`].
struct Grid {
    /// `(column, row, edge)`, sorted.
    entries: Vec<(i64, i64, usize)>,
    /// For each entry, the end of its cell's run in `entries`.
    cell_end: Vec<usize>,
    /// The entries of edge `e` are `by_edge[starts[e]..starts[e + 1]]` (positions in `entries`).
    starts: Vec<usize>,
    by_edge: Vec<usize>,
}

impl Grid {
    /// The grid of `edges`, or `None` when a coordinate is not finite.
    ///
    /// Cells are computed in local coordinates `q = p/4 − lo/4` (`lo` the lower corner of the
    /// bounding box), which cannot overflow; quartering is exact and the subtraction is
    /// monotone, so its rounding (at most ε/2 of the extent) stays inside the margin.
    fn new(edges: &[(Point, Point)]) -> Option<Grid> {
        let finite = |p: Point| p.x.is_finite() && p.y.is_finite();
        if !edges.iter().all(|&(a, b)| finite(a) && finite(b)) {
            return None;
        }
        let m = edges.len();
        let ends = edges.iter().flat_map(|&(a, b)| [a, b]);
        let lo = ends.fold(Point::new(f64::INFINITY, f64::INFINITY), |lo, p| {
            Point::new(lo.x.min(0.25 * p.x), lo.y.min(0.25 * p.y))
        });
        let local = |p: Point| Point::new(0.25 * p.x - lo.x, 0.25 * p.y - lo.y);
        let mut extent: f64 = 0.0;
        let mut mean = 0.0;
        for &(a, b) in edges {
            let (a, b) = (local(a), local(b));
            extent = extent.max(a.x).max(a.y).max(b.x).max(b.y);
            mean += (b - a).hypot() / m as f64;
        }
        // Cell side: the mean edge length, but at most 10⁹ cells across (so an edge spans a
        // bounded number of cells), and positive.
        let mut h = mean;
        if h <= 0.0 || extent / h > 1e9 {
            h = extent / 1e9;
        }
        if h <= 0.0 {
            h = if extent > 0.0 { extent } else { 1.0 };
        }
        let margin = 16.0 * f64::EPSILON * extent + 1e-9 * h + 64.0 * f64::from_bits(1);
        let cell = |v: f64| (v / h).floor() as i64;
        let mut entries: Vec<(i64, i64, usize)> = Vec::with_capacity(3 * m);
        for (e, &(a, b)) in edges.iter().enumerate() {
            let (a, b) = (local(a), local(b));
            let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
            let (c0, c1) = (cell(x0 - margin), cell(x1 + margin));
            for cx in c0..=c1 {
                let (y0, y1) = if c0 == c1 || a.x == b.x {
                    (a.y.min(b.y), a.y.max(b.y))
                } else {
                    // The part of the segment over column cx, widened by the margin.
                    let xa = (cx as f64 * h - margin).max(x0);
                    let xb = ((cx + 1) as f64 * h + margin).min(x1);
                    let y_at = |x: f64| a.y + (b.y - a.y) * ((x - a.x) / (b.x - a.x));
                    let (ya, yb) = (y_at(xa), y_at(xb));
                    (ya.min(yb), ya.max(yb))
                };
                for cy in cell(y0 - margin)..=cell(y1 + margin) {
                    entries.push((cx, cy, e));
                }
            }
        }
        entries.sort_unstable();
        let mut cell_end = vec![0; entries.len()];
        let mut k = 0;
        while k < entries.len() {
            let (cx, cy, _) = entries[k];
            let end = k + entries[k..].partition_point(|e| (e.0, e.1) == (cx, cy));
            cell_end[k..end].fill(end);
            k = end;
        }
        let mut starts = vec![0; m + 1];
        for &(_, _, e) in &entries {
            starts[e + 1] += 1;
        }
        for e in 0..m {
            starts[e + 1] += starts[e];
        }
        let mut next = starts.clone();
        let mut by_edge = vec![0; entries.len()];
        for (pos, &(_, _, e)) in entries.iter().enumerate() {
            by_edge[next[e]] = pos;
            next[e] += 1;
        }
        Some(Grid {
            entries,
            cell_end,
            starts,
            by_edge,
        })
    }

    /// Positions in `entries` of edge `e`'s cells.
    fn cells_of(&self, e: usize) -> &[usize] {
        &self.by_edge[self.starts[e]..self.starts[e + 1]]
    }
}

/// Turning angle at each vertex of the closed polygon, `θ_i = α_i − α_{i−1}` wrapped into
/// (−π, π] (eq. 1; vertex 0 turns from edge `n − 1` to edge 0).
pub fn turning_angles(points: &[Point]) -> Vec<f64> {
    let n = points.len();
    let dir = |i: usize| {
        let e: Vec2 = points[(i + 1) % n] - points[i];
        e.y.atan2(e.x)
    };
    (0..n)
        .map(|i| wrap_angle(dir(i) - dir((i + n - 1) % n)))
        .collect()
}

/// Vertices whose turning angle changes non-monotonically over a sequence of frames.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NonMonotonic {
    /// Number of such vertices.
    pub count: usize,
    /// The first such vertex.
    pub first: Option<usize>,
}

/// Count the vertices whose turning angle is not monotone over `frames` (in order of `t`).
///
/// The angle of each vertex is followed from frame to frame on the branch nearest its previous
/// value (so a turn through ±π is not a jump). A sequence counts as monotone when it never
/// falls more than `tol` below its running maximum, or never rises more than `tol` above its
/// running minimum; a vertex that does both is counted. Frames with a different vertex count
/// than the first are ignored. [`AngleTracker`] does the same one frame at a time.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::{non_monotonic_angles, ANGLE_TOL};
/// // A square whose vertex 2 moves out and back in: the angles at 1, 2 and 3 go and return.
/// let f = |d: f64| vec![Point::new(0., 0.), Point::new(1., 0.), Point::new(1. + d, 1. + d), Point::new(0., 1.)];
/// let frames = [f(0.0), f(0.3), f(0.0)];
/// let refs: Vec<&[Point]> = frames.iter().map(|v| v.as_slice()).collect();
/// assert_eq!(non_monotonic_angles(&refs, ANGLE_TOL).count, 3);
/// ```
pub fn non_monotonic_angles(frames: &[&[Point]], tol: f64) -> NonMonotonic {
    let mut tracker = AngleTracker::new(tol);
    for f in frames {
        tracker.push(f);
    }
    tracker.finish()
}

/// [`non_monotonic_angles`] one frame at a time, in memory proportional to the vertex count
/// (not to the number of frames).
#[derive(Clone, Debug)]
pub struct AngleTracker {
    tol: f64,
    current: Vec<f64>,
    run_max: Vec<f64>,
    run_min: Vec<f64>,
    fell: Vec<bool>,
    rose: Vec<bool>,
    started: bool,
}

impl AngleTracker {
    /// A tracker with tolerance `tol` radians (normally [`ANGLE_TOL`]).
    pub fn new(tol: f64) -> AngleTracker {
        AngleTracker {
            tol,
            current: Vec::new(),
            run_max: Vec::new(),
            run_min: Vec::new(),
            fell: Vec::new(),
            rose: Vec::new(),
            started: false,
        }
    }

    /// Add the next frame (ignored when its vertex count differs from the first frame's).
    pub fn push(&mut self, frame: &[Point]) {
        if !self.started {
            self.started = true;
            let start = turning_angles(frame);
            self.run_max = start.clone();
            self.run_min = start.clone();
            self.fell = vec![false; start.len()];
            self.rose = vec![false; start.len()];
            self.current = start;
            return;
        }
        if frame.len() != self.current.len() {
            return;
        }
        for (i, th) in turning_angles(frame).into_iter().enumerate() {
            let v = nearest_branch(th, self.current[i]);
            self.current[i] = v;
            if v < self.run_max[i] - self.tol {
                self.fell[i] = true;
            }
            if v > self.run_min[i] + self.tol {
                self.rose[i] = true;
            }
            self.run_max[i] = self.run_max[i].max(v);
            self.run_min[i] = self.run_min[i].min(v);
        }
    }

    /// The vertices counted so far.
    pub fn finish(&self) -> NonMonotonic {
        let mut out = NonMonotonic::default();
        for (i, (f, r)) in self.fell.iter().zip(&self.rose).enumerate() {
            if *f && *r {
                out.count += 1;
                out.first.get_or_insert(i);
            }
        }
        out
    }
}

/// Error of an in-between against the true one: the largest distance between corresponding
/// vertices after both are moved so that their area centroids lie at the origin, divided by
/// `reference` (the benchmark passes the limb's total segment length, so 0.01 means "off by
/// 1 % of the limb"). Extra vertices of the longer slice are ignored.
pub fn truth_error(points: &[Point], truth: &[Point], reference: f64) -> f64 {
    let (c, ct) = (area_centroid(points), area_centroid(truth));
    let worst = points
        .iter()
        .zip(truth)
        .map(|(p, q)| ((*p - c) - (*q - ct)).hypot())
        .fold(0.0, f64::max);
    worst / reference
}

/// The per-frame measures of one in-between.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameMetrics {
    /// Signed area.
    pub area: f64,
    /// Perimeter.
    pub perimeter: f64,
    /// Length change against the interpolated lengths.
    pub length: LengthChange,
    /// Self-intersections.
    pub crossings: Crossings,
}

impl FrameMetrics {
    /// Measure the in-between `points`, whose interpolated edge lengths are `expected`.
    pub fn measure(points: &[Point], expected: &[f64]) -> FrameMetrics {
        FrameMetrics::measure_capped(points, expected, u64::MAX)
    }

    /// [`measure`](FrameMetrics::measure) with the self-intersections counted by
    /// [`self_intersections_capped`]: after `max_pair_tests` candidate pairs the count stops
    /// and [`Crossings::complete`] is false.
    pub fn measure_capped(points: &[Point], expected: &[f64], max_pair_tests: u64) -> FrameMetrics {
        FrameMetrics {
            area: signed_area(points),
            perimeter: perimeter(points),
            length: length_change(points, expected),
            crossings: self_intersections_capped(points, max_pair_tests),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_rng::Lcg;

    /// Plain floating-point segment test (random inputs are never degenerate).
    fn cross(a: Point, b: Point, c: Point, d: Point) -> bool {
        let o = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
        let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
        d1 * d2 < 0.0 && d3 * d4 < 0.0
    }

    fn edge(points: &[Point], i: usize) -> (Point, Point) {
        (points[i], points[(i + 1) % points.len()])
    }

    type Meet = fn(Point, Point, Point, Point) -> bool;

    /// All pairs of edge `i` of `a` and edge `j` of `b` that `meet`, in lexicographic order,
    /// but those for which `skip(i, j)`: the count and the first.
    fn brute_pairs(
        a: &[Point],
        b: &[Point],
        skip: impl Fn(usize, usize) -> bool,
        meet: Meet,
    ) -> (usize, Option<(usize, usize)>) {
        let (mut count, mut first) = (0, None);
        for i in 0..a.len() {
            for j in (0..b.len()).filter(|&j| !skip(i, j)) {
                let ((p, q), (r, s)) = (edge(a, i), edge(b, j));
                if meet(p, q, r, s) {
                    count += 1;
                    first.get_or_insert((i, j));
                }
            }
        }
        (count, first)
    }

    /// All pairs of non-adjacent edges of one closed polygon that `meet`.
    fn brute_within(points: &[Point], meet: Meet) -> (usize, Option<(usize, usize)>) {
        let n = points.len();
        brute_pairs(
            points,
            points,
            |i, j| j < i + 2 || (i == 0 && j == n - 1),
            meet,
        )
    }

    fn brute(points: &[Point]) -> (usize, Option<(usize, usize)>) {
        brute_within(points, cross)
    }

    #[test]
    fn grid_count_matches_brute_force_on_random_polygons() {
        let mut rng = Lcg(7);
        let mut total = 0;
        for case in 0..60 {
            let n = 4 + case * 3;
            // Mix of wild polygons (many crossings) and star-shaped wiggly ones (few).
            let pts: Vec<Point> = if case % 2 == 0 {
                (0..n)
                    .map(|_| Point::new(10.0 * rng.next(), 3.0 * rng.next()))
                    .collect()
            } else {
                (0..n)
                    .map(|k| {
                        let a = std::f64::consts::TAU * k as f64 / n as f64;
                        let r = 1.0 + 0.9 * rng.next();
                        Point::new(r * a.cos(), r * a.sin())
                    })
                    .collect()
            };
            let c = self_intersections(&pts);
            let (count, first) = brute(&pts);
            assert_eq!((c.count, c.first), (count, first), "case {case}, n = {n}");
            total += count;
        }
        assert!(
            total > 1000,
            "the random cases should cross often ({total})"
        );
    }

    #[test]
    fn long_edges_and_touching_are_found() {
        // A long thin zigzag closed by one long edge that a short edge touches at a vertex.
        let mut pts: Vec<Point> = (0..50)
            .map(|k| Point::new(k as f64 * 0.1, if k % 2 == 0 { 0.0 } else { 0.05 }))
            .collect();
        pts.push(Point::new(4.9, -1.0));
        pts.push(Point::new(2.0, 0.0)); // touches the zigzag at vertex 20 = (2.0, 0.0)
        pts.push(Point::new(0.0, -1.0));
        let c = self_intersections(&pts);
        // Edges 50 (from (4.9, −1) to (2, 0)) and 51 touch edges 19 and 20 at (2, 0).
        assert_eq!(c.count, 4);
        assert_eq!(c.first, Some((19, 50)));
        let simple = [
            Point::new(0., 0.),
            Point::new(1., 0.),
            Point::new(1., 1.),
            Point::new(0., 1.),
        ];
        assert_eq!(self_intersections(&simple).count, 0);
    }

    /// Exact segment test on small integer coordinates in `i64` arithmetic: an oracle that
    /// shares nothing with [`segments_intersect`].
    fn meet_exact(a: Point, b: Point, c: Point, d: Point) -> bool {
        let q = |p: Point| (p.x as i64, p.y as i64);
        let (a, b, c, d) = (q(a), q(b), q(c), q(d));
        let o = |p: (i64, i64), r: (i64, i64), s: (i64, i64)| {
            ((r.0 - p.0) * (s.1 - p.1) - (r.1 - p.1) * (s.0 - p.0)).signum()
        };
        let on = |p: (i64, i64), r: (i64, i64), s: (i64, i64)| {
            s.0 >= p.0.min(r.0) && s.0 <= p.0.max(r.0) && s.1 >= p.1.min(r.1) && s.1 <= p.1.max(r.1)
        };
        let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
        (d1 * d2 < 0 && d3 * d4 < 0)
            || (d1 == 0 && on(a, b, c))
            || (d2 == 0 && on(a, b, d))
            || (d3 == 0 && on(c, d, a))
            || (d4 == 0 && on(c, d, b))
    }

    /// All pairs of non-adjacent edges, by [`meet_exact`].
    fn brute_exact(points: &[Point]) -> (usize, Option<(usize, usize)>) {
        brute_within(points, meet_exact)
    }

    /// Random polygons on a small integer lattice, where touching, collinear overlaps and
    /// repeated vertices are common.
    fn lattice_polygon(rng: &mut Lcg, n: usize, side: f64) -> Vec<Point> {
        (0..n)
            .map(|_| Point::new((side * rng.next()).floor(), (side * rng.next()).floor()))
            .collect()
    }

    #[test]
    fn grid_agrees_with_exact_brute_force_on_lattice_polygons() {
        let mut rng = Lcg(0x2545_f491_4f6c_dd1d);
        let (mut total, mut degenerate) = (0, 0);
        for case in 0..400 {
            let n = 4 + case % 37;
            let side = [3.0, 8.0, 40.0][case % 3];
            let pts = lattice_polygon(&mut rng, n, side);
            let want = brute_exact(&pts);
            let c = self_intersections(&pts);
            assert_eq!((c.count, c.first), want, "case {case}: {pts:?}");
            assert!(c.complete);
            // A cap that is not reached changes nothing.
            assert_eq!(self_intersections_capped(&pts, 1 << 40), c);
            total += want.0;
            // Pairs that only touch or overlap (no proper crossing) are the degenerate ones.
            degenerate += want.0 - brute(&pts).0;
        }
        assert!(
            total > 2000 && degenerate > 300,
            "{total} pairs, {degenerate} degenerate"
        );
    }

    #[test]
    fn touching_collinear_and_star_cases() {
        let p = Point::new;
        // A vertex lying on a non-adjacent edge: edge 2–3 ends at (2, 0) on edge 0–1, and so
        // does edge 3–4 start there.
        let touch = [p(0., 0.), p(4., 0.), p(4., 4.), p(2., 0.), p(0., 4.)];
        let c = self_intersections(&touch);
        assert_eq!((c.count, c.first, c.complete), (2, Some((0, 2)), true));
        // An edge running back along an earlier one (collinear overlap).
        let back = [
            p(0., 0.),
            p(3., 0.),
            p(3., 1.),
            p(2., 0.),
            p(1., 0.),
            p(1., -1.),
        ];
        assert_eq!(self_intersections(&back), {
            let (count, first) = brute_exact(&back);
            Crossings {
                count,
                first,
                complete: true,
            }
        });
        assert!(self_intersections(&back).count >= 2);
        // The pentagram {5/2}: every edge crosses the two edges it is not adjacent to.
        let star: Vec<Point> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                p(a.cos(), a.sin())
            })
            .collect();
        assert_eq!(self_intersections(&star).count, 5);
        // A fine convex ring and a triangle: nothing, and complete.
        let circle: Vec<Point> = (0..1000)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 1000.0;
                p(a.cos(), a.sin())
            })
            .collect();
        assert_eq!(self_intersections(&circle), Crossings::default());
        assert_eq!(
            self_intersections(&[p(0., 0.), p(1., 0.), p(0., 1.)]),
            Crossings::default()
        );
    }

    #[test]
    fn capped_count_says_when_it_stopped_short() {
        let mut rng = Lcg(11);
        let pts: Vec<Point> = (0..60)
            .map(|_| Point::new(10.0 * rng.next(), 3.0 * rng.next()))
            .collect();
        let full = self_intersections(&pts);
        assert!(full.complete && full.count > 100, "{full:?}");
        let none = self_intersections_capped(&pts, 0);
        assert_eq!((none.count, none.first, none.complete), (0, None, false));
        // Raising the cap only adds pairs, and once it suffices the count is the full one.
        let mut last = 0;
        let mut cap = 0;
        loop {
            let c = self_intersections_capped(&pts, cap);
            assert!(c.count >= last && c.count <= full.count, "cap {cap}");
            last = c.count;
            if c.complete {
                assert_eq!(c, full, "cap {cap}");
                break;
            }
            assert!(cap < 1_000_000, "never completes");
            cap += 1 + cap / 8;
        }
        assert!(cap > 100, "the cap should bite on this polygon ({cap})");
    }

    #[test]
    fn crowded_cell_is_cut_short_by_the_cap() {
        // One long edge out and back, and 1000 tiny edges zigzagging inside one grid cell:
        // the mean edge length is about 2.8, so every tiny edge shares the cell with every
        // other — the quadratic case the cap is for.
        let mut pts = vec![Point::new(0.0, 0.0)];
        for k in 0..1000 {
            let y = if k % 2 == 0 { 0.0 } else { 1e-3 };
            pts.push(Point::new(1000.0 + 1e-6 * k as f64, 1000.0 + y));
        }
        pts.push(Point::new(1000.0, 999.0));
        let c = self_intersections_capped(&pts, 10_000);
        assert!(!c.complete && c.count <= 10_000, "{c:?}");
        // Uncapped, the count is exact (the tiny edges are not adjacent to each other but
        // the zigzag only meets at shared vertices, so the answer is small).
        let full = self_intersections(&pts);
        assert!(full.complete);
        assert_eq!((full.count, full.first), brute(&pts));
    }

    #[test]
    fn non_finite_and_extreme_coordinates_neither_panic_nor_hang() {
        let p = Point::new;
        let bow = |s: f64| [p(0., 0.), p(2. * s, 2. * s), p(2. * s, 0.), p(0., 2. * s)];
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut pts = bow(1.0).to_vec();
            pts[2].x = bad;
            let c = self_intersections(&pts);
            assert_eq!((c.count, c.complete), (0, false));
            assert!(!crossings_between(&pts, &bow(1.0)).complete);
        }
        // Extents that overflow f64 and tiny ones still give a bounded grid. (The exact
        // predicate is only exact while its products do not overflow or underflow, about
        // 1e±150, which is also what a `Ring` accepts.)
        for s in [1e-150, 1e150] {
            let c = self_intersections(&bow(s));
            assert_eq!(
                (c.count, c.first, c.complete),
                (1, Some((0, 2)), true),
                "{s}"
            );
        }
        let wide = [
            p(-1.7e308, 0.),
            p(1.7e308, 1.),
            p(1.7e308, 0.),
            p(-1.7e308, 1.),
        ];
        assert!(self_intersections(&wide).complete);
        // All vertices equal: every non-adjacent pair touches.
        let dot = [p(1., 1.); 6];
        assert_eq!(self_intersections(&dot).count, 6 * 3 / 2);
    }

    /// All pairs of an edge of `a` and an edge of `b`, by [`meet_exact`].
    fn brute_between(a: &[Point], b: &[Point]) -> (usize, Option<(usize, usize)>) {
        brute_pairs(a, b, |_, _| false, meet_exact)
    }

    #[test]
    fn crossings_between_agree_with_brute_force() {
        let mut rng = Lcg(99);
        let mut total = 0;
        for case in 0..300 {
            let a = lattice_polygon(&mut rng, 3 + case % 11, 10.0);
            let mut b = lattice_polygon(&mut rng, 3 + case % 7, 6.0);
            // Shift b about so that it is sometimes apart from a.
            let dx = (case % 5) as f64 * 3.0;
            b.iter_mut().for_each(|p| p.x += dx);
            let c = crossings_between(&a, &b);
            assert_eq!((c.count, c.first), brute_between(&a, &b), "case {case}");
            assert!(c.complete);
            total += c.count;
        }
        assert!(total > 1000, "{total}");
        let p = Point::new;
        let sq = |x: f64, y: f64, s: f64| [p(x, y), p(x + s, y), p(x + s, y + s), p(x, y + s)];
        // Nested (a hole in an outline): nothing. Corner to corner: the two edges at the
        // corner of each meet the two of the other. Identical: each edge meets itself and its
        // two neighbours.
        assert_eq!(crossings_between(&sq(0., 0., 4.), &sq(1., 1., 1.)).count, 0);
        assert_eq!(crossings_between(&sq(0., 0., 1.), &sq(1., 1., 1.)).count, 4);
        let c = crossings_between(&sq(0., 0., 1.), &sq(0., 0., 1.));
        assert_eq!((c.count, c.first), (12, Some((0, 0))));
        assert_eq!(
            crossings_between(&[], &sq(0., 0., 1.)),
            Crossings::default()
        );
    }

    /// Many contours far apart (a grid of small lattice polygons, each crossing itself but none
    /// another) and one pair that cuts each other, placed among them: the total over all pairs
    /// is the brute-force total, the first pair is the brute-force first, and a small cap gives
    /// exactly what [`crossings_between_capped`] gives pair by pair.
    #[test]
    fn crossings_among_many_contours_agree_with_brute_force() {
        let mut rng = Lcg(2024);
        let mut shapes: Vec<Vec<Point>> = (0..150)
            .map(|k| {
                let mut c = lattice_polygon(&mut rng, 4 + k % 9, 4.0);
                let (dx, dy) = (20.0 * (k % 15) as f64, 20.0 * (k / 15) as f64);
                c.iter_mut().for_each(|p| *p += kurbo::Vec2::new(dx, dy));
                c
            })
            .collect();
        // Contours 40 and 97 meet: 97 is moved onto 40 so that their first vertices coincide
        // (by whole units: the brute force decides on integer coordinates).
        let offset = shapes[40][0] - shapes[97][0];
        shapes[97].iter_mut().for_each(|p| *p += offset);
        let contours: Vec<&[Point]> = shapes.iter().map(Vec::as_slice).collect();
        let (mut count, mut first) = (0, None);
        for k in 0..contours.len() {
            for l in k + 1..contours.len() {
                let (c, f) = brute_between(contours[k], contours[l]);
                count += c;
                if first.is_none() {
                    first = f.map(|(i, j)| ((k, i), (l, j)));
                }
            }
        }
        assert!(count > 0, "the moved pair should cut each other");
        assert_eq!(first.map(|((k, _), (l, _))| (k, l)), Some((40, 97)));
        let all = crossings_among_capped(&contours, u64::MAX);
        assert_eq!((all.count, all.first, all.complete), (count, first, true));
        for cap in [1, 3, 1000] {
            let (mut count, mut first, mut complete) = (0, None, true);
            for k in 0..contours.len() {
                for l in k + 1..contours.len() {
                    let c = crossings_between_capped(contours[k], contours[l], cap);
                    count += c.count;
                    complete &= c.complete;
                    if first.is_none() {
                        first = c.first.map(|(i, j)| ((k, i), (l, j)));
                    }
                }
            }
            let among = crossings_among_capped(&contours, cap);
            assert_eq!(
                (among.count, among.first, among.complete),
                (count, first, complete)
            );
        }
        assert!(!crossings_among_capped(&contours, 1).complete);
        // A contour that is not finite leaves its pairs undecided; an empty one has none.
        let nan = [Point::new(f64::NAN, 0.0); 4];
        let c = crossings_among_capped(&[contours[40], &nan, contours[97], &[]], u64::MAX);
        let pair = crossings_between(contours[40], contours[97]);
        assert_eq!((c.count, c.complete), (pair.count, false));
        assert_eq!(c.first, pair.first.map(|(i, j)| ((0, i), (2, j))));
    }

    #[test]
    fn large_simple_polygon_is_fast_and_clean() {
        let n = 100_000;
        let pts: Vec<Point> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                let r = 1.0 + 0.01 * (37.0 * a).sin();
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let start = std::time::Instant::now();
        assert_eq!(self_intersections(&pts).count, 0);
        // Generous bound for an unoptimised build on a shared machine.
        assert!(start.elapsed().as_secs_f64() < 10.0);
    }

    #[test]
    fn monotone_and_non_monotone_angles() {
        // Vertex 2 of a square moves out diagonally and back: the turning angles at 1, 2 and
        // 3 rise (or fall) and return; vertex 0 keeps its right angle.
        let f = |d: f64| {
            vec![
                Point::new(0., 0.),
                Point::new(1., 0.),
                Point::new(1. + d, 1. + d),
                Point::new(0., 1.),
            ]
        };
        let go_back: Vec<Vec<Point>> = [0.0, 0.1, 0.2, 0.1, 0.0].iter().map(|&d| f(d)).collect();
        let refs: Vec<&[Point]> = go_back.iter().map(|v| v.as_slice()).collect();
        let r = non_monotonic_angles(&refs, ANGLE_TOL);
        assert_eq!((r.count, r.first), (3, Some(1)));
        // Moving out only: every angle changes monotonically.
        let out: Vec<Vec<Point>> = [0.0, 0.1, 0.2, 0.3].iter().map(|&d| f(d)).collect();
        let refs: Vec<&[Point]> = out.iter().map(|v| v.as_slice()).collect();
        assert_eq!(non_monotonic_angles(&refs, ANGLE_TOL).count, 0);
        // A wobble smaller than the tolerance does not count.
        let tiny: Vec<Vec<Point>> = [0.0, 1e-9, 0.0].iter().map(|&d| f(d)).collect();
        let refs: Vec<&[Point]> = tiny.iter().map(|v| v.as_slice()).collect();
        assert_eq!(non_monotonic_angles(&refs, ANGLE_TOL).count, 0);
    }

    #[test]
    fn angles_followed_through_pi() {
        // The turning angle at vertex 1 goes 170°, 180°, 190° (= −170° wrapped): monotone.
        let f = |deg: f64| {
            let a = deg.to_radians();
            vec![
                Point::new(0., 0.),
                Point::new(1., 0.),
                Point::new(1. + a.cos(), a.sin()),
                Point::new(0.5, -2.0),
            ]
        };
        let frames: Vec<Vec<Point>> = [170.0, 175.0, 180.0, 185.0, 190.0]
            .iter()
            .map(|&d| f(d))
            .collect();
        let refs: Vec<&[Point]> = frames.iter().map(|v| v.as_slice()).collect();
        // Vertices 2 and 3 follow P_2 round its arc monotonically and vertex 0 is fixed, so
        // nothing counts; without branch following vertex 1 would jump by −2π and count.
        assert_eq!(non_monotonic_angles(&refs, ANGLE_TOL).count, 0);
    }

    #[test]
    fn length_change_and_truth_error() {
        let sq = [
            Point::new(0., 0.),
            Point::new(2., 0.),
            Point::new(2., 2.),
            Point::new(0., 2.),
        ];
        let c = length_change(&sq, &[2.0, 2.0, 1.0, 4.0]);
        // Changes 0, 0, 1 (2 vs 1) and 0.5 (2 vs 4): max 1 at edge 2, mean 0.375.
        assert_eq!(c.worst_edge, Some(2));
        assert!((c.max - 1.0).abs() < 1e-15 && (c.mean - 0.375).abs() < 1e-15);
        assert!((perimeter(&sq) - 8.0).abs() < 1e-15);
        assert!((signed_area(&sq) - 4.0).abs() < 1e-15);
        // A translated copy has no error; moving one vertex by 0.5 (and the centroid with it)
        // gives an error near 0.5 / reference.
        let moved: Vec<Point> = sq.iter().map(|p| *p + Vec2::new(5.0, -1.0)).collect();
        assert!(truth_error(&moved, &sq, 2.0) < 1e-15);
        let mut bent = sq;
        bent[2] = Point::new(2.5, 2.0);
        let e = truth_error(&bent, &sq, 1.0);
        assert!(e > 0.3 && e < 0.5, "{e}");
    }

    /// The capped frame measures differ from the uncapped ones only in the crossings.
    #[test]
    fn frame_metrics_capped() {
        // The pentagram {5/2}: five pairs of crossing edges.
        let star: Vec<Point> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                Point::new(a.cos(), a.sin())
            })
            .collect();
        let lengths: Vec<f64> = (0..5)
            .map(|i| star[i].distance(star[(i + 1) % 5]))
            .collect();
        let full = FrameMetrics::measure(&star, &lengths);
        assert_eq!((full.crossings.count, full.crossings.complete), (5, true));
        assert_eq!(FrameMetrics::measure_capped(&star, &lengths, 1000), full);
        let cut = FrameMetrics::measure_capped(&star, &lengths, 2);
        assert!(!cut.crossings.complete && cut.crossings.count <= 2);
        assert_eq!(
            (cut.area, cut.perimeter, cut.length),
            (full.area, full.perimeter, full.length)
        );
    }
}
