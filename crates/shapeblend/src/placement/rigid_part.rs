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
//! When no run passes, there is no rigid part ([`None`]) and the placement falls back to the
//! area centroid and the mean rotation.

use kurbo::{Point, Vec2};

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
}

impl RigidPart {
    /// The part's vertex indices in order, for a ring of `n` vertices.
    pub fn vertices(&self, n: usize) -> impl Iterator<Item = usize> {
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
        let (mut lo, mut hi) = (p[0], p[0]);
        for q in p {
            lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
            hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
        }
        (hi - lo).hypot()
    };
    diagonal(a).max(diagonal(b))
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
/// as described in the [module documentation](self); `None` when no part is rigid or the
/// keys differ in vertex count.
pub fn find_rigid_part(a: &Ring, b: &Ring) -> Option<RigidPart> {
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
}
