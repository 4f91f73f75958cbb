//! Open polylines: strokes and other outlines without a closing edge.
//!
//! An open polyline `P_0 … P_{n−1}` has `n − 1` edges and turning angles at its inner vertices
//! only. Its intrinsic description needs no closure: interpolating lengths (eq. 5) and
//! directions (eq. 3, 4, 8) and walking the edges (eq. 18) gives an in-between that is already
//! valid. Placement follows section 3 with the same [`Anchor`] and [`AngleLine`] choices as
//! rings, except that a polyline has no area: [`Anchor::Centroid`] means its vertex mean and
//! [`AngleLine::PrincipalAxis`] is refused. Automatic placement is for rings: on a polyline
//! [`Anchor::Auto`] and [`AngleLine::Auto`] (the defaults of [`BlendOptions`]) keep the
//! behaviour those defaults had before it, the vertex mean and the mean rotation. By default (in the command line) an open polyline
//! is anchored at its first point and oriented by its first edge.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};

use crate::blend::{BlendOptions, Frame, FrameDiagnostics, Method};
use crate::error::{Error, Result};
use crate::intrinsic::{unwrap_directions, wrap_angle};
use crate::placement::{Anchor, AngleLine};
use crate::ring::vertex_mean;

/// Normalised arc-length parameters of the points of `p` (0 at the first, 1 at the last);
/// `None` for a total length that is zero or not finite.
pub(crate) fn arc_parameters(p: &[Point]) -> Option<Vec<f64>> {
    let mut s = Vec::with_capacity(p.len());
    let mut acc = 0.0;
    s.push(0.0);
    for w in p.windows(2) {
        acc += (w[1] - w[0]).hypot();
        s.push(acc);
    }
    if !(acc > 0.0 && acc.is_finite()) {
        return None;
    }
    s.iter_mut().for_each(|x| *x /= acc);
    Some(s)
}

/// The point of the polyline `p` at normalised arc length `u` (`s`: its [`arc_parameters`]),
/// on the segment that holds it (zero-length segments skipped). Beyond [0, 1] it is the end
/// point, or with `extend` a point on the line of the end segment.
pub(crate) fn at_parameter(p: &[Point], s: &[f64], u: f64, extend: bool) -> Point {
    let k = s.partition_point(|&x| x <= u).clamp(1, p.len() - 1);
    let (s0, s1) = (s[k - 1], s[k]);
    let f = if s1 > s0 { (u - s0) / (s1 - s0) } else { 0.0 };
    p[k - 1].lerp(p[k], if extend { f } else { f.clamp(0.0, 1.0) })
}

/// A validated open polyline: at least two points, finite, no zero-length edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    points: Vec<Point>,
}

impl Polyline {
    /// Validate `points`; errors name contour `contour`.
    pub fn with_contour(points: Vec<Point>, contour: usize) -> Result<Polyline> {
        if points.len() < 2 {
            return Err(Error::TooFewPoints {
                contour,
                count: points.len(),
            });
        }
        for (vertex, p) in points.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(Error::NonFinite { contour, vertex });
            }
        }
        for i in 0..points.len() - 1 {
            let d = points[i + 1] - points[i];
            // Also an edge so short that its length underflows to 0 (coordinates near 1e-162
            // and below): lengths and directions of such an edge are meaningless.
            if d.hypot() == 0.0 {
                return Err(Error::ZeroLengthEdge {
                    contour,
                    vertex: i,
                    next: i + 1,
                });
            }
            if !(d.hypot().is_finite()) {
                return Err(Error::Overflow { contour, vertex: i });
            }
        }
        Ok(Polyline { points })
    }

    /// Validate `points` as contour 0.
    pub fn new(points: Vec<Point>) -> Result<Polyline> {
        Polyline::with_contour(points, 0)
    }

    /// The points.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Number of points.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Edge lengths and directions unwrapped along the path (eq. 2, eq. 8 with the turns at
    /// the inner vertices).
    pub(crate) fn lengths_and_directions(&self) -> (Vec<f64>, Vec<f64>) {
        let edges: Vec<Vec2> = self.points.windows(2).map(|w| w[1] - w[0]).collect();
        let raw: Vec<f64> = edges.iter().map(|e| e.y.atan2(e.x)).collect();
        let turning: Vec<f64> = (0..raw.len())
            .map(|i| {
                if i == 0 {
                    0.0
                } else {
                    wrap_angle(raw[i] - raw[i - 1])
                }
            })
            .collect();
        (
            edges.iter().map(|e| e.hypot()).collect(),
            unwrap_directions(&raw, &turning),
        )
    }
}

/// The precomputed blend of two open polylines with the same number of points.
#[derive(Clone, Debug)]
pub struct OpenBlend {
    a: Vec<Point>,
    b: Vec<Point>,
    method: Method,
    la: Vec<f64>,
    lb: Vec<f64>,
    da: Vec<f64>,
    db: Vec<f64>,
    anchor: (Point, Point, Anchor),
    line: Option<(usize, usize, f64, f64)>,
    spin: f64,
}

impl OpenBlend {
    /// Precompute the blend of `a` into `b`; errors name contour `contour`.
    pub fn new(
        a: &Polyline,
        b: &Polyline,
        options: &BlendOptions,
        contour: usize,
    ) -> Result<OpenBlend> {
        let n = a.len();
        if n != b.len() {
            return Err(Error::VertexCountMismatch {
                contour,
                a: n,
                b: b.len(),
            });
        }
        let (la, da) = a.lengths_and_directions();
        let (lb, mut db) = b.lengths_and_directions();
        // Second key's branch: length-weighted mean edge rotation in [−π, π].
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..la.len() {
            num += (la[i] + lb[i]) * (db[i] - da[i]);
            den += la[i] + lb[i];
        }
        let shift = -TAU * (num / den / TAU).round();
        db.iter_mut().for_each(|d| *d += shift);
        let check = |what: &'static str, index: usize| {
            if index < n {
                Ok(index)
            } else {
                Err(Error::IndexOutOfRange {
                    contour,
                    what,
                    index,
                    len: n,
                })
            }
        };
        let anchor = match options.anchor {
            Anchor::Vertex(k) => {
                let k = check("anchor vertex", k)?;
                (a.points[k], b.points[k], Anchor::Vertex(k))
            }
            Anchor::Auto | Anchor::Centroid | Anchor::VertexMean => (
                vertex_mean(&a.points),
                vertex_mean(&b.points),
                Anchor::VertexMean,
            ),
        };
        let directed = |i: usize, j: usize| {
            let phi = |p: &[Point]| {
                let v = p[j] - p[i];
                v.y.atan2(v.x)
            };
            let pa = phi(&a.points);
            (i, j, pa, wrap_angle(phi(&b.points) - pa))
        };
        let line = match options.angle_line {
            AngleLine::Edge(k) => {
                if k + 1 >= n {
                    return Err(Error::IndexOutOfRange {
                        contour,
                        what: "angle-line edge",
                        index: k,
                        len: n - 1,
                    });
                }
                Some(directed(k, k + 1))
            }
            AngleLine::Vertices(i, j) => {
                let (i, j) = (check("angle-line vertex", i)?, check("angle-line vertex", j)?);
                if i == j {
                    return Err(Error::InvalidOption(format!(
                        "contour {contour}: the angle line needs two different vertices, got {i} and {j}"
                    )));
                }
                Some(directed(i, j))
            }
            AngleLine::PrincipalAxis => {
                return Err(Error::InvalidOption(format!(
                    "contour {contour} is an open polyline: it has no principal axis of area; use edge:K, vertices:I,J or mean"
                )))
            }
            AngleLine::VertexFit => {
                return Err(Error::InvalidOption(format!(
                    "contour {contour} is an open polyline: the vertex fit is for closed contours; use edge:K, vertices:I,J or mean"
                )))
            }
            AngleLine::Auto | AngleLine::MeanRotation => None,
        };
        Ok(OpenBlend {
            a: a.points.clone(),
            b: b.points.clone(),
            method: options.method,
            la,
            lb,
            da,
            db,
            anchor,
            line,
            spin: TAU * f64::from(options.turns),
        })
    }

    /// Number of points.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.a.len()
    }

    /// The in-between at `t`.
    pub fn at(&self, t: f64) -> Result<Frame> {
        if !t.is_finite() {
            return Err(Error::NonFiniteT(t));
        }
        if self.method == Method::Linear {
            let points = self
                .a
                .iter()
                .zip(&self.b)
                .map(|(p, q)| p.lerp(*q, t))
                .collect();
            return Ok(Frame {
                t,
                points,
                diagnostics: FrameDiagnostics::default(),
            });
        }
        let frame_spin = if self.line.is_none() {
            self.spin * t
        } else {
            0.0
        };
        // eq. 3–5 and 8, then eq. 18: no closure is needed for an open polyline.
        let mut points = Vec::with_capacity(self.len());
        let mut p = Point::ZERO;
        points.push(p);
        for i in 0..self.la.len() {
            let l = self.la[i] + t * (self.lb[i] - self.la[i]);
            let alpha = self.da[i] + t * (self.db[i] - self.da[i]) + frame_spin;
            p += l * Vec2::from_angle(alpha);
            points.push(p);
        }
        let rotation = match self.line {
            None => 0.0,
            Some((i, j, phi_a, delta)) => {
                let v = points[j] - points[i];
                phi_a + t * (delta + self.spin) - v.y.atan2(v.x)
            }
        };
        let own = match self.anchor.2 {
            Anchor::Vertex(k) => points[k],
            _ => vertex_mean(&points),
        };
        let target = self.anchor.0.lerp(self.anchor.1, t);
        let map = kurbo::Affine::translate(target.to_vec2())
            * kurbo::Affine::rotate(rotation)
            * kurbo::Affine::translate(-own.to_vec2());
        points.iter_mut().for_each(|q| *q = map * *q);
        Ok(Frame {
            t,
            points,
            diagnostics: FrameDiagnostics {
                rotation,
                ..FrameDiagnostics::default()
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_polyline_reproduces_keys_and_keeps_lengths() {
        let a = Polyline::new(vec![
            Point::new(0., 0.),
            Point::new(2., 0.),
            Point::new(3., 1.),
        ])
        .unwrap();
        let b = Polyline::new(vec![
            Point::new(5., 5.),
            Point::new(5., 7.),
            Point::new(4., 8.),
        ])
        .unwrap();
        let opts = BlendOptions {
            anchor: Anchor::Vertex(0),
            angle_line: AngleLine::Edge(0),
            ..BlendOptions::default()
        };
        let blend = OpenBlend::new(&a, &b, &opts, 0).unwrap();
        for (t, key) in [(0.0, &a), (1.0, &b)] {
            let f = blend.at(t).unwrap();
            for (p, q) in f.points.iter().zip(key.points()) {
                assert!((*p - *q).hypot() < 1e-12, "t={t}: {p:?} vs {q:?}");
            }
        }
        // Rigid motion: lengths stay 2 and √2 throughout, the anchor moves straight.
        let mid = blend.at(0.5).unwrap();
        assert!(((mid.points[1] - mid.points[0]).hypot() - 2.0).abs() < 1e-12);
        assert!(((mid.points[2] - mid.points[1]).hypot() - 2f64.sqrt()).abs() < 1e-12);
        assert!((mid.points[0] - Point::new(2.5, 2.5)).hypot() < 1e-12);
        assert_eq!(mid.points.len(), 3);
    }

    #[test]
    fn open_polyline_refuses_principal_axis() {
        let a = Polyline::new(vec![Point::new(0., 0.), Point::new(2., 0.)]).unwrap();
        let opts = BlendOptions {
            angle_line: AngleLine::PrincipalAxis,
            ..BlendOptions::default()
        };
        assert!(OpenBlend::new(&a, &a, &opts, 0).is_err());
        assert!(Polyline::new(vec![Point::new(0., 0.)]).is_err());
    }
}
