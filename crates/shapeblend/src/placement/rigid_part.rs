//! The part of an outline that moves most rigidly between two matched keys.
//!
//! Section 3 of the paper places each in-between by an anchor point and an angle line and
//! leaves their choice to the animator; for an arm swinging about the elbow the good choice
//! is a vertex and an edge of a part that does not bend (the paper's `P_0` and `L_0` when
//! they lie on the upper arm). [`find_rigid_part`] finds such a part on two keys whose vertex
//! `i` corresponds to vertex `i`:
//!
//! 1. an edge is *kept* when its length changes by at most [`RIGID_LENGTH_TOLERANCE`] times the
//!    size of the keys (the larger diagonal of their bounding boxes), and two consecutive kept
//!    edges are *joined* when the turning angle between them (eq. 1) changes by at most
//!    [`RIGID_ANGLE_TOLERANCE`];
//! 2. a *run* is a maximal chain of joined kept edges. A run of one edge only counts when the
//!    turning angles at both its ends are kept too (its line is then fixed relative to both
//!    neighbours; a lone edge of unchanged length is otherwise too likely a coincidence);
//! 3. each run is verified by a least-squares rigid fit (Procrustes: the rotation
//!    `atan2(Σ a′×b′, Σ a′·b′)` of the centred vertices `a′` of the first key onto `b′` of the
//!    second): the root-mean-square residual, divided by the run's extent (the largest
//!    distance of a vertex from the run's centroid), must be at most [`RIGID_RESIDUAL`];
//! 4. runs whose vertices span an area come before runs whose vertices lie on a line (their
//!    spread across the line, the root-mean-square distance from the best-fitting line, is at
//!    most [`COLLINEAR_TOLERANCE`] times the extent): points on a line can slide along it
//!    and still fit a rigid motion exactly. (On the `snake6-wave` limb the two halves of a
//!    segment's side keep their lengths while sliding with the miters; the round cap is the
//!    rigid part.) A collinear run wins only when no other passes, as on limbs with flat caps;
//! 5. of the runs left, the longest by arc length in the first key wins. Runs within
//!    [`PART_TIE`] of the longest count as tied, and of those the one that moves least (the
//!    smallest root-mean-square displacement of its vertices from the first key to the second)
//!    wins: on an articulated chain the two end caps are equally long, and the root's cap,
//!    which turns only with the base, moves on the arc about a fixed joint (the tip's path is
//!    a composition of rotations). Remaining ties go to the run starting at the lowest vertex.
//!
//! When no run passes, two drawings of one pose, or keys whose correspondence put vertices a
//! little apart, may still share a part that moves **nearly rigidly** (a torso that stays
//! while a leg swings). The second search, [`find_near_rigid_part`], takes the longest
//! cyclic run of vertices whose rigid fit leaves a residual no larger than that of a
//! [`NEAR_RIGID_SHARE`] of the ring at a root-mean-square [`NEAR_RIGID_TOLERANCE`] times the
//! size of the keys, spanning at least that share of the first key's perimeter and not
//! collinear. The residual of a run
//! comes in O(1) from running sums (below), and a two-pointer sweep visits every start once,
//! so the search is O(n). Such a part is placed by its fit
//! ([`RigidPart::exact`] is false), not by a line through two of its vertices.
//!
//! When neither search finds a part, there is no rigid part ([`None`]) and the placement
//! falls back to the area centroid and the vertex fit ([`crate::AngleLine::VertexFit`]).
//!
//! **The fit from sums.** For points `a_k`, `b_k` (k in the run, `m` of them) the least
//! residual of a rigid motion is `Σ|a′|² + Σ|b′|² − 2·√(D² + C²)` with the centred sums
//! `D = Σ a·b − Σa·Σb/m`, `C = Σ a×b − Σa×Σb/m`, `Σ|a′|² = Σ|a|² − |Σa|²/m` (the optimal
//! rotation is `atan2(C, D)`): six running sums per run, updated as it grows or shrinks.

use kurbo::{Point, Rect, Vec2};

use crate::intrinsic::wrap_angle;
use crate::metrics::turning_angles;
use crate::ring::Ring;

/// Largest change of an edge's length, relative to the size of the keys (the larger diagonal
/// of their bounding boxes), for the edge to count as kept. Exact copies differ by rounding
/// (≈ 10⁻¹⁶); coordinates written with six significant digits by ≈ 10⁻⁶.
pub const RIGID_LENGTH_TOLERANCE: f64 = 1e-5;

/// Largest change of the turning angle between two consecutive kept edges, in radians, for
/// them to belong to one rigid run.
pub const RIGID_ANGLE_TOLERANCE: f64 = 1e-4;

/// Largest root-mean-square residual of the rigid (Procrustes) fit of a run, relative to the
/// run's extent, for the run to count as rigid.
pub const RIGID_RESIDUAL: f64 = 1e-5;

/// Largest root-mean-square residual of a nearly rigid part's fit, relative to the size of
/// the keys (the larger diagonal of their bounding boxes).
pub const NEAR_RIGID_TOLERANCE: f64 = 0.015;

/// Smallest share of the first key's perimeter that a nearly rigid part must span.
pub const NEAR_RIGID_SHARE: f64 = 0.25;

/// Runs whose arc length is within this fraction of the longest count as equally long.
pub const PART_TIE: f64 = 0.01;

/// A run whose vertices lie within this fraction of its extent (root mean square) of a line
/// counts as collinear, and yields to runs that span an area.
pub const COLLINEAR_TOLERANCE: f64 = 1e-3;

/// A part of the outline that moves rigidly from the first key to the second: the vertices
/// `first, first + 1, …` (cyclically) joined by `edges` edges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidPart {
    /// The part's first vertex.
    pub first: usize,
    /// Number of edges; the part has `edges + 1` vertices, or all `n` when it is the whole
    /// ring (`edges == n`).
    pub edges: usize,
    /// Arc length in the first key.
    pub length: f64,
    /// Rotation of the least-squares rigid fit from the first key to the second, in
    /// (−π, π].
    pub rotation: f64,
    /// Root-mean-square residual of that fit, relative to the part's extent.
    pub residual: f64,
    /// Root-mean-square displacement of the part's vertices from the first key to the second.
    pub displacement: f64,
    /// Whether the part's vertices lie on a line (see [`COLLINEAR_TOLERANCE`]).
    pub collinear: bool,
    /// Whether every edge of the part keeps its length and turning angle (the first search);
    /// false for a nearly rigid part ([`find_near_rigid_part`]).
    pub exact: bool,
}

impl RigidPart {
    /// The part's vertex indices in order, for a ring of `n` vertices.
    pub fn vertices(&self, n: usize) -> impl Iterator<Item = usize> + Clone {
        let count = if self.edges >= n { n } else { self.edges + 1 };
        let first = self.first;
        (0..count).map(move |k| (first + k) % n)
    }

    /// The two far-apart vertices of the angle line: the first vertex and the vertex of the
    /// part farthest from it in `points` (the first key; the later one on ties).
    pub fn line_vertices(&self, points: &[Point]) -> (usize, usize) {
        let from = self.first;
        let mut to = (from + 1) % points.len();
        let mut far = 0.0;
        for k in self.vertices(points.len()).skip(1) {
            let d = (points[k] - points[from]).hypot2();
            if d >= far {
                (far, to) = (d, k);
            }
        }
        (from, to)
    }

    /// The anchor vertex: the middle vertex of the part (by index along it).
    pub fn anchor_vertex(&self, n: usize) -> usize {
        let count = if self.edges >= n { n } else { self.edges + 1 };
        (self.first + count / 2) % n
    }
}

/// The larger diagonal of the two keys' bounding boxes.
fn size(a: &[Point], b: &[Point]) -> f64 {
    let diagonal = |p: &[Point]| {
        let first = Rect::from_points(p[0], p[0]);
        let bounds = p.iter().fold(first, |r, q| r.union_pt(*q));
        bounds.size().to_vec2().hypot()
    };
    diagonal(a).max(diagonal(b))
}

/// Whether all of `a` moves onto `b` (vertex `i` ↔ vertex `i`) nearly rigidly: the
/// root-mean-square residual of the least-squares rigid fit is at most
/// [`NEAR_RIGID_TOLERANCE`] times the size of the keys. For open polylines, which are placed
/// as a whole.
pub(crate) fn is_nearly_rigid(a: &[Point], b: &[Point]) -> bool {
    if a.is_empty() || a.len() != b.len() {
        return false;
    }
    let fit = crate::ring::rigid_fit_of(a.iter().copied().zip(b.iter().copied()));
    (fit.residual / fit.count).sqrt() <= NEAR_RIGID_TOLERANCE * size(a, b)
}

/// The least-squares rigid fit of `a[k]` onto `b[k]` over the part's vertices: rotation,
/// residual relative to extent, root-mean-square displacement and collinearity.
fn procrustes(a: &[Point], b: &[Point], vertices: &[usize]) -> (f64, f64, f64, bool) {
    let m = vertices.len() as f64;
    let mean = |p: &[Point]| {
        let s = vertices.iter().fold(Vec2::ZERO, |s, &k| s + p[k].to_vec2());
        (s / m).to_point()
    };
    let (ca, cb) = (mean(a), mean(b));
    let (mut dot, mut cross, mut extent, mut moved) = (0.0, 0.0, 0.0_f64, 0.0);
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for &k in vertices {
        let (p, q) = (a[k] - ca, b[k] - cb);
        dot += p.dot(q);
        cross += p.cross(q);
        extent = extent.max(p.hypot());
        moved += (b[k] - a[k]).hypot2();
        (sxx, sxy, syy) = (sxx + p.x * p.x, sxy + p.x * p.y, syy + p.y * p.y);
    }
    // The smaller eigenvalue of the scatter matrix: the squared distances from the best line.
    let across = 0.5 * (sxx + syy) - (0.25 * (sxx - syy).powi(2) + sxy * sxy).sqrt();
    let collinear = across.max(0.0) / m <= (COLLINEAR_TOLERANCE * extent).powi(2);
    let rotation = cross.atan2(dot);
    let (s, c) = rotation.sin_cos();
    let residual: f64 = vertices
        .iter()
        .map(|&k| {
            let (p, q) = (a[k] - ca, b[k] - cb);
            (Vec2::new(c * p.x - s * p.y, s * p.x + c * p.y) - q).hypot2()
        })
        .sum();
    let relative = if extent > 0.0 {
        (residual / m).sqrt() / extent
    } else {
        f64::INFINITY
    };
    (rotation, relative, (moved / m).sqrt(), collinear)
}

/// The part of the outline that moves most rigidly from `a` to `b` (vertex `i` ↔ vertex `i`),
/// as described in the [module documentation](crate::placement): an exactly rigid part, else a nearly
/// rigid one ([`find_near_rigid_part`]); `None` when neither exists or the keys differ in
/// vertex count.
pub fn find_rigid_part(a: &Ring, b: &Ring) -> Option<RigidPart> {
    find_exact_part(a, b).or_else(|| find_near_rigid_part(a, b))
}

/// Running sums of a run of matched points `p` (first key), `q` (second key), both about
/// fixed origins, and of their displacements `d` (see the module docs).
#[derive(Clone, Copy, Default)]
struct FitSums {
    m: f64,
    sa: Vec2,
    sb: Vec2,
    saa: f64,
    sbb: f64,
    dot: f64,
    cross: f64,
    /// `Σ|d|²`.
    moved: f64,
    /// `Σ p_x²`, `Σ p_x·p_y`, `Σ p_y²`: the scatter of the first key's points.
    sxx: f64,
    sxy: f64,
    syy: f64,
}

impl FitSums {
    fn add(&mut self, p: Vec2, q: Vec2, d: Vec2, sign: f64) {
        self.m += sign;
        self.sa += sign * p;
        self.sb += sign * q;
        self.saa += sign * p.hypot2();
        self.sbb += sign * q.hypot2();
        self.dot += sign * p.dot(q);
        self.cross += sign * p.cross(q);
        self.moved += sign * d.hypot2();
        self.sxx += sign * p.x * p.x;
        self.sxy += sign * p.x * p.y;
        self.syy += sign * p.y * p.y;
    }

    /// Root-mean-square displacement.
    fn displacement(&self) -> f64 {
        (self.moved.max(0.0) / self.m).sqrt()
    }

    /// Whether the first key's points lie near a line: the root-mean-square spread across
    /// the best line at most [`COLLINEAR_TOLERANCE`] times the spread along it.
    fn collinear(&self) -> bool {
        let c = self.sa / self.m;
        let (xx, xy, yy) = (
            self.sxx / self.m - c.x * c.x,
            self.sxy / self.m - c.x * c.y,
            self.syy / self.m - c.y * c.y,
        );
        let root = (0.25 * (xx - yy).powi(2) + xy * xy).sqrt();
        let (across, along) = (0.5 * (xx + yy) - root, 0.5 * (xx + yy) + root);
        across.max(0.0) <= COLLINEAR_TOLERANCE.powi(2) * along
    }

    /// The least sum of squared residuals of a rigid motion.
    fn residual(&self) -> f64 {
        if self.m < 1.0 {
            return 0.0;
        }
        let d = self.dot - self.sa.dot(self.sb) / self.m;
        let c = self.cross - self.sa.cross(self.sb) / self.m;
        let spread =
            (self.saa - self.sa.hypot2() / self.m) + (self.sbb - self.sb.hypot2() / self.m);
        (spread - 2.0 * d.hypot(c)).max(0.0)
    }
}

/// The longest nearly rigid part of `a` → `b` (see the [module documentation](crate::placement)), or
/// `None`. Runs are grown from each start while the sum of their squared residuals stays
/// within `(τ·size)²·n·share` (τ = [`NEAR_RIGID_TOLERANCE`], size the keys' size, n the
/// vertex count, share [`NEAR_RIGID_SHARE`]), so that a run spanning that share of the ring
/// stays within τ·size of a rigid motion, root mean square; of the runs that are not collinear (the
/// root-mean-square spread across their best line at most [`COLLINEAR_TOLERANCE`] times the
/// spread along it), the longest by arc length in the first key wins if it spans
/// [`NEAR_RIGID_SHARE`] of the perimeter, ties ([`PART_TIE`]) going to the one that moves
/// least.
pub fn find_near_rigid_part(a: &Ring, b: &Ring) -> Option<RigidPart> {
    let (pa, pb) = (a.points(), b.points());
    let n = pa.len();
    if n != pb.len() || n < 3 {
        return None;
    }
    let size = size(pa, pb);
    // Σ residual² ≤ (τ·size)²·n·share: monotone in the run (a longer run never fits better),
    // so the longest fitting run from each start is well defined, whatever the labels, and a
    // run spanning the share of the ring has a root-mean-square residual of at most τ·size.
    let bound = (NEAR_RIGID_TOLERANCE * size).powi(2) * n as f64 * NEAR_RIGID_SHARE;
    // Origins at the keys' vertex means keep the running sums well conditioned.
    let (oa, ob) = (a.vertex_mean().to_vec2(), b.vertex_mean().to_vec2());
    let at = |k: usize| {
        let (p, q) = (pa[k % n], pb[k % n]);
        (p.to_vec2() - oa, q.to_vec2() - ob, q - p)
    };
    let la: Vec<f64> = (0..n).map(|i| a.edge(i).hypot()).collect();
    let perimeter: f64 = la.iter().sum();
    // Arc length from vertex s to vertex e (s ≤ e < s + n) along the first key.
    let mut prefix = Vec::with_capacity(2 * n + 1);
    prefix.push(0.0);
    for k in 0..2 * n {
        prefix.push(prefix[k] + la[k % n]);
    }
    let fits = |sums: &FitSums| sums.residual() <= bound;
    // Two pointers: the run is vertices s..e (e exclusive), at most n of them.
    let mut sums = FitSums::default();
    let mut e = 0;
    // (first vertex, vertex count, arc length, root-mean-square displacement) of the
    // longest fitting run from each start that is not collinear.
    let mut runs: Vec<(usize, usize, f64, f64)> = Vec::new();
    for s in 0..n {
        if e < s + 1 {
            sums = FitSums::default();
            let (p, q, d) = at(s);
            sums.add(p, q, d, 1.0);
            e = s + 1;
        }
        while e < s + n {
            let (p, q, d) = at(e);
            let mut grown = sums;
            grown.add(p, q, d, 1.0);
            if !fits(&grown) {
                break;
            }
            sums = grown;
            e += 1;
        }
        if e - s == n {
            // The whole ring fits: one part, from vertex 0.
            runs.push((0, n, perimeter, sums.displacement()));
            break;
        }
        if e - s >= 3 && !sums.collinear() {
            runs.push((s, e - s, prefix[e - 1] - prefix[s], sums.displacement()));
        }
        let (p, q, d) = at(s);
        sums.add(p, q, d, -1.0);
    }
    let longest = runs.iter().map(|r| r.2).fold(0.0, f64::max);
    if longest < NEAR_RIGID_SHARE * perimeter {
        return None;
    }
    // Of the runs tied for longest, the one that moves least (the first on ties).
    let &(first, count, length, _) = runs
        .iter()
        .filter(|r| r.2 >= (1.0 - PART_TIE) * longest)
        .min_by(|x, y| x.3.total_cmp(&y.3))?;
    let vertices: Vec<usize> = (0..count).map(|k| (first + k) % n).collect();
    let (rotation, residual, displacement, collinear) = procrustes(pa, pb, &vertices);
    Some(RigidPart {
        first,
        edges: if count == n { n } else { count - 1 },
        length,
        rotation,
        residual,
        displacement,
        collinear,
        exact: false,
    })
}

/// The first search of the [module documentation](crate::placement): runs of edges that keep their
/// lengths and turning angles, verified by their fit.
fn find_exact_part(a: &Ring, b: &Ring) -> Option<RigidPart> {
    let (pa, pb) = (a.points(), b.points());
    let n = pa.len();
    if n != pb.len() || n < 2 {
        return None;
    }
    let length_tolerance = RIGID_LENGTH_TOLERANCE * size(pa, pb);
    let la: Vec<f64> = (0..n).map(|i| a.edge(i).hypot()).collect();
    let kept: Vec<bool> = (0..n)
        .map(|i| (la[i] - b.edge(i).hypot()).abs() <= length_tolerance)
        .collect();
    // Turning angle at vertex v, from edge v − 1 to edge v (eq. 1), kept?
    let (ta, tb) = (turning_angles(pa), turning_angles(pb));
    let joint: Vec<bool> = (0..n)
        .map(|v| wrap_angle(tb[v] - ta[v]).abs() <= RIGID_ANGLE_TOLERANCE)
        .collect();
    // Edge i is joined to edge i + 1.
    let link = |i: usize| kept[i] && kept[(i + 1) % n] && joint[(i + 1) % n];
    let mut runs = Vec::new();
    match (0..n).find(|&i| !link((i + n - 1) % n)) {
        // Every edge joined to the next: the whole ring.
        None => runs.push((0, n)),
        Some(start) => {
            let mut current: Option<(usize, usize)> = None;
            for k in 0..n {
                let i = (start + k) % n;
                if !kept[i] {
                    continue;
                }
                let (first, edges) = current.unwrap_or((i, 0));
                current = Some((first, edges + 1));
                if !link(i) {
                    runs.extend(current.take());
                }
            }
            runs.extend(current);
        }
    }
    runs.sort_unstable();
    let mut parts = Vec::new();
    for (first, edges) in runs {
        if edges == 1 && !(joint[first] && joint[(first + 1) % n]) {
            continue;
        }
        let mut part = RigidPart {
            first,
            edges,
            length: (0..edges).map(|k| la[(first + k) % n]).sum(),
            rotation: 0.0,
            residual: 0.0,
            displacement: 0.0,
            collinear: false,
            exact: true,
        };
        let vertices: Vec<usize> = part.vertices(n).collect();
        (
            part.rotation,
            part.residual,
            part.displacement,
            part.collinear,
        ) = procrustes(pa, pb, &vertices);
        if part.residual <= RIGID_RESIDUAL {
            parts.push(part);
        }
    }
    if parts.iter().any(|p| !p.collinear) {
        parts.retain(|p| !p.collinear);
    }
    let longest = parts.iter().map(|p| p.length).fold(0.0, f64::max);
    parts
        .into_iter()
        .filter(|p| p.length >= (1.0 - PART_TIE) * longest)
        // `min_by` keeps the first of equal elements: the lowest first vertex.
        .min_by(|p, q| p.displacement.total_cmp(&q.displacement))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::articulated::benchmark_cases;

    fn ring(p: Vec<Point>) -> Ring {
        Ring::new(p).unwrap()
    }

    #[test]
    fn a_rigid_motion_is_one_part_the_whole_ring() {
        let a = vec![
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(3.0, 1.0),
            Point::new(1.0, 2.0),
        ];
        let (s, c) = 0.7f64.sin_cos();
        let b: Vec<Point> = a
            .iter()
            .map(|p| Point::new(c * p.x - s * p.y + 5.0, s * p.x + c * p.y - 1.0))
            .collect();
        let part = find_rigid_part(&ring(a), &ring(b)).unwrap();
        assert_eq!((part.first, part.edges), (0, 4));
        assert!((part.rotation - 0.7).abs() < 1e-12);
        assert!(part.residual < 1e-12);
    }

    #[test]
    fn limbs_choose_the_root_cap() {
        for case in benchmark_cases() {
            let (a, b) = (ring(case.key_a()), ring(case.key_b()));
            let part = find_rigid_part(&a, &b).unwrap_or_else(|| panic!("{}", case.name));
            // The base cap ends at vertex 0, the right corner at the base.
            let last = part.vertices(a.len()).last().unwrap();
            assert_eq!(last, 0, "{}: {part:?}", case.name);
            assert!((part.rotation - wrap_angle(case.b.base - case.a.base)).abs() < 1e-9);
        }
    }

    #[test]
    fn different_shapes_have_no_rigid_part() {
        let a = ring(vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 1.0),
            Point::new(0.0, 1.0),
        ]);
        let b = ring(vec![
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.2),
            Point::new(2.5, 1.5),
            Point::new(-0.5, 1.2),
        ]);
        assert_eq!(find_rigid_part(&a, &b), None);
    }

    #[test]
    fn a_lone_edge_needs_its_angles() {
        // Edge 0 keeps its length, but the angles at both its ends change: no part.
        let a = ring(vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 1.0),
            Point::new(0.0, 1.0),
        ]);
        let b = ring(vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.6, 1.3),
            Point::new(-0.4, 1.1),
        ]);
        assert_eq!(find_rigid_part(&a, &b), None);
    }

    /// A blob of `n` vertices, its second key with the vertices of the arc `limb` (a range of
    /// indices) turned by `angle` about the arc's first vertex and every vertex pushed by up
    /// to `noise` along a fixed pseudo-random pattern.
    fn posed_blob(n: usize, limb: std::ops::Range<usize>, angle: f64, noise: f64) -> (Ring, Ring) {
        let a: Vec<Point> = (0..n)
            .map(|i| {
                let th = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 1.0 + 0.25 * (3.0 * th).cos();
                Point::new(r * th.cos(), r * th.sin())
            })
            .collect();
        let pivot = a[limb.start];
        let (s, c) = angle.sin_cos();
        let b: Vec<Point> = a
            .iter()
            .enumerate()
            .map(|(i, &p)| {
                let p = if limb.contains(&i) {
                    let v = p - pivot;
                    pivot + Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
                } else {
                    p
                };
                let k = i as f64;
                p + noise * Vec2::new((k * 1.7).sin(), (k * 2.3).cos())
            })
            .collect();
        (ring(a), ring(b))
    }

    #[test]
    fn a_body_that_nearly_stays_is_a_near_rigid_part() {
        // The limb (vertices 10..20 of 60) turns by 50°; the rest stays within 0.2 % of the
        // size: no exact part, a near one covering the body.
        let (a, b) = posed_blob(60, 10..20, 50f64.to_radians(), 0.005);
        assert_eq!(find_exact_part(&a, &b), None);
        let part = find_rigid_part(&a, &b).unwrap();
        assert!(!part.exact);
        let body: Vec<usize> = part.vertices(60).collect();
        assert!(body.len() >= 40, "{part:?}");
        // It may reach a few limb vertices near the pivot (the fit is root-mean-square),
        // never the limb's far half.
        assert!(body.iter().all(|k| !(15..20).contains(k)), "{part:?}");
        assert!(part.rotation.abs() < 0.01, "{part:?}");
        // Without the noise the exact search finds the body first.
        let (a, b) = posed_blob(60, 10..20, 50f64.to_radians(), 0.0);
        assert!(find_rigid_part(&a, &b).unwrap().exact);
    }

    #[test]
    fn running_sums_fit_like_the_direct_fit() {
        // The reference: the residual of the direct Procrustes fit about the run's centroid.
        let (a, b) = posed_blob(40, 5..15, 0.9, 0.02);
        let (pa, pb) = (a.points(), b.points());
        for (first, count) in [(0, 3), (3, 17), (30, 20), (0, 40)] {
            let vertices: Vec<usize> = (0..count).map(|k| (first + k) % 40).collect();
            let mut sums = FitSums::default();
            let o = Vec2::new(0.3, -0.2);
            for &k in &vertices {
                sums.add(pa[k].to_vec2() - o, pb[k].to_vec2() + o, pb[k] - pa[k], 1.0);
            }
            let (rotation, _, displacement, _) = procrustes(pa, pb, &vertices);
            let m = count as f64;
            let mean =
                |p: &[Point]| vertices.iter().fold(Vec2::ZERO, |s, &k| s + p[k].to_vec2()) / m;
            let (ca, cb) = (mean(pa), mean(pb));
            let (s, c) = rotation.sin_cos();
            let direct: f64 = vertices
                .iter()
                .map(|&k| {
                    let (p, q) = (pa[k].to_vec2() - ca, pb[k].to_vec2() - cb);
                    (Vec2::new(c * p.x - s * p.y, s * p.x + c * p.y) - q).hypot2()
                })
                .sum();
            assert!(
                (sums.residual() - direct).abs() <= 1e-12 * (1.0 + direct),
                "{first}+{count}"
            );
            assert!(
                (sums.displacement() - displacement).abs() <= 1e-12,
                "{first}+{count}"
            );
        }
    }

    #[test]
    fn two_drawings_have_no_near_rigid_part() {
        // Lobes of other depths and a phase shift: no quarter of the outline fits within
        // 1.5 % of the size.
        let blob = |depth: f64, phase: f64| -> Ring {
            ring(
                (0..48)
                    .map(|i| {
                        let th = std::f64::consts::TAU * i as f64 / 48.0;
                        let r = 1.0 + depth * (3.0 * th + phase).cos();
                        Point::new(r * th.cos(), r * th.sin())
                    })
                    .collect(),
            )
        };
        assert_eq!(find_rigid_part(&blob(0.25, 0.0), &blob(0.4, 0.5)), None);
    }
}
