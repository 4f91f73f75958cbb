//! Quality measures of in-betweens: what the paper argues by, as numbers.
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
//! * **Non-monotonic angles** ([`non_monotonic_angles`]): over a sequence of frames, the number
//!   of vertices whose turning angle first rises and later falls (or the reverse) by more than
//!   [`ANGLE_TOL`]. Intrinsic in-betweens interpolate the angles linearly, so they are monotone
//!   by construction; linear paths need not be (section 4).
//! * **Error against the truth** ([`truth_error`]): for articulated limbs
//!   ([`crate::articulated`]) the true in-between is known. After moving both polygons so that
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
use crate::ring::area_centroid;

/// Tolerance, in radians, of [`non_monotonic_angles`]: a turning angle may move against its
/// overall trend by up to this much and still count as monotone. Angles measured from `f64`
/// coordinates carry rounding of about `1e-16 × |P| / L` (coordinate size over edge length),
/// far below this for any sensible outline; real kinks move angles by 10⁻³ rad and more.
pub const ANGLE_TOL: f64 = 1e-7;

/// Signed area by the shoelace formula (positive counter-clockwise in a y-up frame).
pub fn signed_area(points: &[Point]) -> f64 {
    crate::ring::signed_area(points)
}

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

/// Self-intersections of a closed polygon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Crossings {
    /// Number of unordered pairs of non-adjacent edges that share at least one point.
    pub count: usize,
    /// The first such pair `(i, j)`, `i < j`, in lexicographic order (edge `i` runs from
    /// `P_i` to `P_{i+1 mod n}`).
    pub first: Option<(usize, usize)>,
}

fn coord(p: Point) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// Whether the closed segments `ab` and `cd` share a point, decided exactly.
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
/// grid (cell size: the mean edge length; each edge is entered into every cell its segment
/// passes through, with the row range widened by 10⁻⁹ of a cell so that rounding cannot drop a
/// cell); each candidate is then decided exactly by [`segments_intersect`]. Non-finite
/// coordinates are not supported (the blend never produces them).
///
/// ```
/// use kurbo::Point;
/// use shapeblend::metrics::self_intersections;
/// // A bow tie: edges 0 and 2 cross.
/// let bow = [Point::new(0., 0.), Point::new(2., 2.), Point::new(2., 0.), Point::new(0., 2.)];
/// let c = self_intersections(&bow);
/// assert_eq!((c.count, c.first), (1, Some((0, 2))));
/// ```
pub fn self_intersections(points: &[Point]) -> Crossings {
    let n = points.len();
    if n < 4 {
        return Crossings::default();
    }
    let seg = |i: usize| (points[i], points[(i + 1) % n]);
    let (mut lo, mut hi) = (points[0], points[0]);
    for p in points {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let extent = (hi.x - lo.x).max(hi.y - lo.y);
    let mut h = perimeter(points) / n as f64;
    if !(h > 0.0 && h.is_finite()) || extent / h > 1e9 {
        h = extent.max(f64::MIN_POSITIVE) / 1e9;
    }
    let h = if h > 0.0 { h } else { 1.0 };
    let cell = |v: f64, o: f64| ((v - o) / h).floor() as i64;
    // (cell, edge) entries.
    let mut entries: Vec<(i64, i64, u32)> = Vec::with_capacity(3 * n);
    for i in 0..n {
        let (a, b) = seg(i);
        let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
        let (c0, c1) = (cell(x0, lo.x), cell(x1, lo.x));
        for cx in c0..=c1 {
            // The part of the segment inside column cx (closed slab).
            let sx0 = (lo.x + cx as f64 * h).max(x0);
            let sx1 = (lo.x + (cx + 1) as f64 * h).min(x1);
            let y_at = |x: f64| {
                if b.x == a.x {
                    None
                } else {
                    Some(a.y + (b.y - a.y) * ((x - a.x) / (b.x - a.x)))
                }
            };
            let (ya, yb) = match (y_at(sx0), y_at(sx1)) {
                (Some(p), Some(q)) if c0 != c1 => (p, q),
                _ => (a.y, b.y),
            };
            let slack = 1e-9 * h;
            let (r0, r1) = (
                cell(ya.min(yb) - slack, lo.y),
                cell(ya.max(yb) + slack, lo.y),
            );
            for cy in r0..=r1 {
                entries.push((cx, cy, i as u32));
            }
        }
    }
    entries.sort_unstable();
    let mut candidates: Vec<(u32, u32)> = Vec::new();
    let mut k = 0;
    while k < entries.len() {
        let mut end = k + 1;
        while end < entries.len()
            && entries[end].0 == entries[k].0
            && entries[end].1 == entries[k].1
        {
            end += 1;
        }
        for p in k..end {
            for q in p + 1..end {
                let (i, j) = (entries[p].2, entries[q].2);
                if i != j {
                    candidates.push((i.min(j), i.max(j)));
                }
            }
        }
        k = end;
    }
    candidates.sort_unstable();
    candidates.dedup();
    let mut out = Crossings::default();
    for (i, j) in candidates {
        let (i, j) = (i as usize, j as usize);
        if j == i + 1 || (i == 0 && j == n - 1) {
            continue;
        }
        let (a, b) = seg(i);
        let (c, d) = seg(j);
        if segments_intersect(a, b, c, d) {
            out.count += 1;
            out.first.get_or_insert((i, j));
        }
    }
    out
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
        FrameMetrics {
            area: signed_area(points),
            perimeter: perimeter(points),
            length: length_change(points, expected),
            crossings: self_intersections(points),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (64-bit LCG, top bits), so the tests need no crate.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Plain floating-point segment test (random inputs are never degenerate).
    fn cross(a: Point, b: Point, c: Point, d: Point) -> bool {
        let o = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
        let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
        d1 * d2 < 0.0 && d3 * d4 < 0.0
    }

    fn brute(points: &[Point]) -> (usize, Option<(usize, usize)>) {
        let n = points.len();
        let (mut count, mut first) = (0, None);
        for i in 0..n {
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue;
                }
                if cross(points[i], points[i + 1], points[j], points[(j + 1) % n]) {
                    count += 1;
                    if first.is_none() {
                        first = Some((i, j));
                    }
                }
            }
        }
        (count, first)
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
}
