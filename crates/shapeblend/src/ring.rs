//! Validated closed rings.
//!
//! A [`Ring`] is a closed polygon `P_0 … P_{n−1}` (the first vertex is not repeated at the end);
//! edge `i` runs from `P_i` to `P_{i+1 mod n}`. Construction checks what the intrinsic
//! description of section 2 needs: at least three vertices, finite coordinates whose lengths do
//! not overflow, no zero-length edge (an edge without a direction has no turning angle) and not
//! all vertices on one line.
//!
//! Area and moments use the shoelace formulas with the standard (y-up, counter-clockwise
//! positive) sign convention: a counter-clockwise ring in a y-up frame has positive signed area.

use kurbo::{Point, Vec2};

use crate::error::{Error, Result};

/// Relative tolerance below which a ring counts as collinear: every vertex lies within
/// `COLLINEAR_TOL × diameter` of the line through the two vertices farthest apart.
pub const COLLINEAR_TOL: f64 = 1e-12;

/// A validated closed polygon.
///
/// ```
/// use shapeblend::Ring;
/// use kurbo::Point;
/// let square = Ring::new(vec![
///     Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0),
/// ]).unwrap();
/// assert_eq!(square.len(), 4);
/// assert!((square.signed_area() - 1.0).abs() < 1e-15);
/// assert!(Ring::new(vec![Point::ZERO, Point::new(1.0, 0.0)]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Ring {
    points: Vec<Point>,
}

impl Ring {
    /// Validate `points` as contour 0.
    pub fn new(points: Vec<Point>) -> Result<Ring> {
        Ring::with_contour(points, 0)
    }

    /// Validate `points`; errors name contour `contour`.
    pub fn with_contour(points: Vec<Point>, contour: usize) -> Result<Ring> {
        let n = points.len();
        if n < 3 {
            return Err(Error::TooFewVertices { contour, count: n });
        }
        for (vertex, p) in points.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(Error::NonFinite { contour, vertex });
            }
        }
        for i in 0..n {
            let j = (i + 1) % n;
            let d = points[j] - points[i];
            // Also an edge so short that its length underflows to 0 (coordinates near 1e-162
            // and below): lengths and directions of such an edge are meaningless.
            if d.hypot() == 0.0 {
                return Err(Error::ZeroLengthEdge {
                    contour,
                    vertex: i,
                    next: j,
                });
            }
            if !d.hypot().is_finite() || !d.x.is_finite() || !d.y.is_finite() {
                return Err(Error::Overflow { contour, vertex: i });
            }
        }
        let ring = Ring { points };
        if !ring.signed_area().is_finite() {
            return Err(Error::Overflow { contour, vertex: 0 });
        }
        if ring.is_collinear() {
            return Err(Error::Collinear { contour });
        }
        Ok(ring)
    }

    /// The vertices.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Consume the ring, returning its vertices.
    pub fn into_points(self) -> Vec<Point> {
        self.points
    }

    /// Number of vertices (equal to the number of edges).
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Edge vector `i`, from `P_i` to `P_{i+1 mod n}`.
    pub fn edge(&self, i: usize) -> Vec2 {
        let n = self.points.len();
        self.points[(i + 1) % n] - self.points[i]
    }

    /// Sum of the edge lengths.
    pub fn perimeter(&self) -> f64 {
        (0..self.len()).map(|i| self.edge(i).hypot()).sum()
    }

    /// Signed area (positive for counter-clockwise in a y-up frame).
    pub fn signed_area(&self) -> f64 {
        signed_area(&self.points)
    }

    /// Area centroid; the vertex mean when the signed area vanishes (see [`area_centroid`]).
    pub fn centroid(&self) -> Point {
        area_centroid(&self.points)
    }

    /// Mean of the vertices.
    pub fn vertex_mean(&self) -> Point {
        vertex_mean(&self.points)
    }

    /// A copy whose vertex `k` becomes vertex 0 (a relabelling of the start vertex).
    pub fn rotated_start(&self, k: usize) -> Ring {
        let mut p = self.points.clone();
        p.rotate_left(k % self.len());
        Ring { points: p }
    }

    /// A copy with the vertex order reversed (the orientation flips).
    pub fn reversed(&self) -> Ring {
        let mut p = self.points.clone();
        p.reverse();
        Ring { points: p }
    }

    fn is_collinear(&self) -> bool {
        let p = &self.points;
        // The vertex farthest from P_0, then the vertex farthest from that one: a diameter.
        let far = |from: Point| {
            p.iter()
                .copied()
                .max_by(|a, b| (*a - from).hypot2().total_cmp(&(*b - from).hypot2()))
                .unwrap_or(from)
        };
        let a = far(p[0]);
        let b = far(a);
        let d = b - a;
        let len = d.hypot();
        if len == 0.0 {
            return true;
        }
        let dist = p
            .iter()
            .map(|q| (d.cross(*q - a) / len).abs())
            .fold(0.0_f64, f64::max);
        dist <= COLLINEAR_TOL * len
    }
}

/// Signed area of a closed polygon by the shoelace formula, computed about the first vertex to
/// limit cancellation.
pub fn signed_area(points: &[Point]) -> f64 {
    let Some(&o) = points.first() else {
        return 0.0;
    };
    let n = points.len();
    let mut twice = 0.0;
    for i in 0..n {
        let a = points[i] - o;
        let b = points[(i + 1) % n] - o;
        twice += a.cross(b);
    }
    0.5 * twice
}

/// Mean of the vertices (the origin for an empty slice).
pub fn vertex_mean(points: &[Point]) -> Point {
    if points.is_empty() {
        return Point::ZERO;
    }
    let s = points.iter().fold(Vec2::ZERO, |acc, p| acc + p.to_vec2());
    (s / points.len() as f64).to_point()
}

/// The least-squares (Procrustes) rotation taking `from` onto `to`, vertex to vertex, about
/// their vertex means (radians in (−π, π]; 0 for empty or degenerate input).
///
/// ```
/// use kurbo::Point;
/// use shapeblend::procrustes_rotation;
/// let a = [Point::new(1.0, 0.0), Point::new(0.0, 1.0), Point::new(-1.0, 0.0)];
/// let b: Vec<Point> = a.iter().map(|p| Point::new(-p.y, p.x)).collect(); // turned by 90°
/// assert!((procrustes_rotation(&a, &b) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn procrustes_rotation(from: &[Point], to: &[Point]) -> f64 {
    procrustes_rotation_of(from.iter().copied().zip(to.iter().copied()))
}

/// [`procrustes_rotation`] of the pairs `(from, to)` of an iterator (walked twice).
pub fn procrustes_rotation_of(pairs: impl Iterator<Item = (Point, Point)> + Clone) -> f64 {
    rigid_fit_of(pairs).rotation
}

/// The least-squares rigid fit (Procrustes) of the points `a` of some pairs onto their
/// partners `b`, about their means (`a′`, `b′` the centred points; `D = Σ a′·b′`,
/// `C = Σ a′×b′`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RigidFit {
    /// The pairs fitted.
    pub count: f64,
    /// The rotation, `atan2(C, D)` ([`procrustes_rotation`]; 0 for no pairs).
    pub rotation: f64,
    /// The least sum of squared distances of a rigid motion of the `a` onto the `b`:
    /// `Σ|a′|² + Σ|b′|² − 2·√(D² + C²)`, at least 0.
    pub residual: f64,
    /// `Σ|a′|² + Σ|b′|²`, the pairs' spread about their means (the residual's bound).
    pub spread: f64,
}

/// The [`RigidFit`] of the pairs `(a, b)` of an iterator (walked twice).
pub(crate) fn rigid_fit_of(pairs: impl Iterator<Item = (Point, Point)> + Clone) -> RigidFit {
    let (mut m, mut sa, mut sb) = (0.0, Vec2::ZERO, Vec2::ZERO);
    for (p, q) in pairs.clone() {
        m += 1.0;
        sa += p.to_vec2();
        sb += q.to_vec2();
    }
    if m == 0.0 {
        return RigidFit {
            count: 0.0,
            rotation: 0.0,
            residual: 0.0,
            spread: 0.0,
        };
    }
    let (ma, mb) = (sa / m, sb / m);
    let (mut dot, mut cross, mut spread) = (0.0, 0.0, 0.0);
    for (p, q) in pairs {
        let (u, v) = (p.to_vec2() - ma, q.to_vec2() - mb);
        dot += u.dot(v);
        cross += u.cross(v);
        spread += u.hypot2() + v.hypot2();
    }
    RigidFit {
        count: m,
        rotation: cross.atan2(dot),
        residual: (spread - 2.0 * dot.hypot(cross)).max(0.0),
        spread,
    }
}

/// Area moments of a closed polygon about its area centroid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaMoments {
    /// Signed area.
    pub area: f64,
    /// Area centroid.
    pub centroid: Point,
    /// Central second moments divided by the area: `∫x²/A`, `∫xy/A`, `∫y²/A` about the centroid
    /// (positive whatever the orientation).
    pub sxx: f64,
    /// See `sxx`.
    pub sxy: f64,
    /// See `sxx`.
    pub syy: f64,
}

impl AreaMoments {
    /// Direction of the major principal axis, in (−π/2, π/2], and its anisotropy
    /// `(λ_max − λ_min) / (λ_max + λ_min)` in [0, 1] (0: isotropic, the axis is undefined).
    pub fn principal_axis(&self) -> (f64, f64) {
        let diff = self.sxx - self.syy;
        let angle = 0.5 * (2.0 * self.sxy).atan2(diff);
        let spread = diff.hypot(2.0 * self.sxy); // no under/overflow of the squares
        let trace = self.sxx + self.syy;
        let anisotropy = if trace > 0.0 { spread / trace } else { 0.0 };
        let angle = if angle <= -std::f64::consts::FRAC_PI_2 {
            angle + std::f64::consts::PI
        } else {
            angle
        };
        (angle, anisotropy)
    }
}

/// A polygon whose signed area is at most this fraction of its perimeter squared counts as
/// flat: it has no centroid or moments.
pub const DEGENERATE_AREA: f64 = 1e-14;

/// The rule of [`DEGENERATE_AREA`] decided first against an upper bound on the perimeter
/// (with a margin of 10⁻⁶ for its rounding), which settles it for any polygon that is not
/// nearly flat; only when it cannot is the `perimeter` itself computed.
pub(crate) fn is_flat(area: f64, perimeter_bound: f64, perimeter: impl FnOnce() -> f64) -> bool {
    let bound = perimeter_bound * (1.0 + 1e-6);
    area.abs() <= DEGENERATE_AREA * bound * bound && {
        let per = perimeter();
        area.abs() <= DEGENERATE_AREA * per * per
    }
}

/// Area, centroid and central second moments (Green's theorem over the edges).
///
/// Returns `None` when the signed area is zero relative to the size of the polygon
/// (`|A| ≤ 1e-14 · perimeter²`), where the centroid and moments do not exist.
pub fn area_moments(points: &[Point]) -> Option<AreaMoments> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let o = vertex_mean(points);
    // Work in units of the largest coordinate offset from the vertex mean: the sums below are
    // of degree 2 to 4 in the coordinates and would overflow (or underflow) for shapes larger
    // than about 1e77 (smaller than about 1e−77) although the results are representable.
    let scale = points
        .iter()
        .map(|p| (*p - o).x.abs().max((*p - o).y.abs()))
        .fold(0.0_f64, f64::max);
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let (mut a2, mut cx, mut cy, mut ixx, mut ixy, mut iyy, mut per) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..n {
        let p = (points[i] - o) / scale;
        let q = (points[(i + 1) % n] - o) / scale;
        let c = p.cross(q);
        a2 += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
        ixx += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
        iyy += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
        ixy += (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y) * c;
        per += (q - p).hypot();
    }
    let area = 0.5 * a2;
    if area.is_nan() || area.abs() <= DEGENERATE_AREA * per * per {
        return None;
    }
    let c = Vec2::new(cx / (6.0 * area), cy / (6.0 * area));
    // Moments about the vertex mean, then the parallel-axis theorem to the centroid.
    let sxx = ixx / 12.0 / area - c.x * c.x;
    let syy = iyy / 12.0 / area - c.y * c.y;
    let sxy = ixy / 24.0 / area - c.x * c.y;
    // Back to the caller's units.
    let s2 = scale * scale;
    Some(AreaMoments {
        area: area * s2,
        centroid: o + c * scale,
        sxx: sxx * s2,
        sxy: sxy * s2,
        syy: syy * s2,
    })
}

/// Area centroid of a closed polygon; the vertex mean when the area vanishes.
pub fn area_centroid(points: &[Point]) -> Point {
    match area_moments(points) {
        Some(m) => m.centroid,
        None => vertex_mean(points),
    }
}

/// Whether the area centroid of `points` lies outside the disc about their vertex mean that
/// holds them all (beyond its radius by more than 10⁻⁹ of it): a centroid that no simple
/// polygon has, since a simple polygon's centroid lies in its convex hull. A polygon whose
/// area is flat ([`area_moments`] is `None`) has no centroid and does not stray.
pub(crate) fn centroid_strays(points: &[Point]) -> bool {
    let Some(m) = area_moments(points) else {
        return false;
    };
    let mean = vertex_mean(points);
    let radius2 = points
        .iter()
        .map(|p| (*p - mean).hypot2())
        .fold(0.0_f64, f64::max);
    (m.centroid - mean).hypot2() > radius2 * (1.0 + 2e-9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_centroid_strays_only_from_a_folded_polygon() {
        let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(Point::from);
        assert!(!centroid_strays(&square));
        // A long thin L: its centroid is off the vertex mean but inside the disc.
        let l = [
            (0.0, 0.0),
            (10.0, 0.0),
            (10.0, 0.1),
            (0.1, 0.1),
            (0.1, 10.0),
            (0.0, 10.0),
        ]
        .map(Point::from);
        assert!(!centroid_strays(&l));
        // A bow tie whose two loops nearly cancel: its "centroid" is far outside it.
        let bow = [(0.0, 0.0), (2.0, 1.0), (2.0, 0.0), (0.0, 1.02)].map(Point::from);
        let c = area_centroid(&bow);
        assert!(c.x.abs() > 10.0, "{c:?}");
        assert!(centroid_strays(&bow));
        // No area, no centroid: nothing strays.
        let flat = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)].map(Point::from);
        assert!(!centroid_strays(&flat));
    }

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn validation_names_contour_and_vertex() {
        let e = Ring::with_contour(pts(&[(0., 0.), (1., 0.)]), 3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "contour 3 has 2 vertices; a ring needs at least 3"
        );
        let e = Ring::with_contour(pts(&[(0., 0.), (1., f64::NAN), (0., 1.)]), 1).unwrap_err();
        assert_eq!(
            e,
            Error::NonFinite {
                contour: 1,
                vertex: 1
            }
        );
        let e = Ring::new(pts(&[(0., 0.), (1., 0.), (1., 0.), (0., 1.)])).unwrap_err();
        assert_eq!(
            e,
            Error::ZeroLengthEdge {
                contour: 0,
                vertex: 1,
                next: 2
            }
        );
        let e = Ring::new(pts(&[(0., 0.), (1., 0.), (0., 1.), (0., 0.)])).unwrap_err();
        assert!(matches!(
            e,
            Error::ZeroLengthEdge {
                vertex: 3,
                next: 0,
                ..
            }
        ));
        let e = Ring::new(pts(&[(0., 0.), (1., 1.), (3., 3.)])).unwrap_err();
        assert_eq!(e, Error::Collinear { contour: 0 });
        let e = Ring::new(pts(&[(0., 0.), (1e308, 0.), (-1e308, 1e308)])).unwrap_err();
        assert!(matches!(e, Error::Overflow { .. }));
    }

    #[test]
    fn moments_of_a_rectangle() {
        // A 4 × 2 rectangle centred at (5, 1): ∫x²/A = 4²/12, ∫y²/A = 2²/12.
        let r = pts(&[(3., 0.), (7., 0.), (7., 2.), (3., 2.)]);
        let m = area_moments(&r).unwrap();
        assert!((m.area - 8.0).abs() < 1e-12);
        assert!((m.centroid - Point::new(5.0, 1.0)).hypot() < 1e-12);
        assert!((m.sxx - 16.0 / 12.0).abs() < 1e-12);
        assert!((m.syy - 4.0 / 12.0).abs() < 1e-12);
        assert!(m.sxy.abs() < 1e-12);
        let (angle, aniso) = m.principal_axis();
        assert!(angle.abs() < 1e-12);
        assert!((aniso - 0.6).abs() < 1e-12);
        // Clockwise: the same moments.
        let mut cw = r.clone();
        cw.reverse();
        let m2 = area_moments(&cw).unwrap();
        assert!((m2.area + 8.0).abs() < 1e-12);
        assert!((m2.sxx - m.sxx).abs() < 1e-12);
    }
}
