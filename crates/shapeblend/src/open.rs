//! Open polylines: strokes and other outlines without a closing edge.
//!
//! An open polyline `P_0 … P_{n−1}` has `n − 1` edges and turning angles at its inner vertices
//! only. Its intrinsic description needs no closure: interpolating lengths (eq. 5) and
//! directions (eq. 3, 4, 8) and walking the edges (eq. 18) gives an in-between that is already
//! valid. Placement follows section 3 with the same [`Anchor`] and [`AngleLine`] choices as
//! rings, except that a polyline has no area: [`Anchor::Centroid`] means its vertex mean and
//! [`AngleLine::PrincipalAxis`] is refused.
//!
//! **Automatic placement** ([`Anchor::Auto`], [`AngleLine::Auto`], the defaults of
//! [`BlendOptions`]) anchors a polyline at its vertex mean and turns it by the vertex fit
//! ([`AngleLine::VertexFit`]): the least-squares rotation of the first key onto the
//! in-between, vertex to vertex, is `t·ω`, `ω` that rotation onto the second key. A stroke's
//! single edges may turn every way between two drawings (a zigzag hatching matched to a
//! smooth one); its first edge, or the mean of its edge rotations, then swings the whole
//! stroke away from both keys, and the fit does not.
//!
//! **The size guard.** Two strokes of different build — a short tick matched to a closed
//! loop, a zigzag to a straight line — have intrinsic in-betweens that unroll or tangle into
//! something much larger than either key: no closure reins them in. With automatic
//! orientation the blend measures the in-betweens at `t = ¼, ½, ¾`: when the root mean square
//! distance of some frame's vertices from their mean leaves [[`SIZE_GUARD`]`.0`,
//! [`SIZE_GUARD`]`.1`] × the interpolated one `(1 − t)·r_A + t·r_B`, the pair moves on straight
//! lines instead ([`OpenBlend::straightened`] says by how much it strayed). A stroke that
//! bends (a limb, a hair, a rolled-up line) stays within it: a straight line rolled into a
//! circle passes through 1.1×.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};

use crate::blend::{BlendOptions, Frame, FrameDiagnostics, Method};
use crate::error::{Error, Result};
use crate::intrinsic::{mean_rotation, unwrap_directions, wrap_angle};
use crate::placement::{Anchor, AnchorPath, AngleLine};
use crate::ring::{procrustes_rotation, vertex_mean};

/// The range of an open polyline's size (root mean square distance of its vertices from
/// their mean) over the interpolated size in which automatic placement keeps its intrinsic
/// in-betweens; outside, the pair moves on straight lines (module docs).
pub const SIZE_GUARD: (f64, f64) = (0.7, 1.4);

/// The times at which the size guard measures the in-betweens.
const GUARD_TIMES: [f64; 3] = [0.25, 0.5, 0.75];

/// How an open blend turns its in-betweens (section 3).
#[derive(Clone, Copy, Debug)]
enum OpenLine {
    /// The edges' own interpolated directions (the mean edge rotation).
    Mean,
    /// The line from vertex `i` to vertex `j`, at `phi_a` in the first key, turning by `delta`.
    Directed {
        i: usize,
        j: usize,
        phi_a: f64,
        delta: f64,
    },
    /// The vertex fit: the first key's least-squares rotation onto the in-between is `t·ω`.
    Fit { omega: f64 },
}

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
    /// The anchor's path from `anchor.0` to `anchor.1`.
    path: AnchorPath,
    line: OpenLine,
    spin: f64,
    /// The size guard's worst ratio when it put the pair on straight lines.
    straightened: Option<f64>,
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
        let shift = -TAU * (mean_rotation(&da, &db, (&la, &lb)) / TAU).round();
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
            OpenLine::Directed {
                i,
                j,
                phi_a: pa,
                delta: wrap_angle(phi(&b.points) - pa),
            }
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
                directed(k, k + 1)
            }
            AngleLine::Vertices(i, j) => {
                let (i, j) = (check("angle-line vertex", i)?, check("angle-line vertex", j)?);
                if i == j {
                    return Err(Error::InvalidOption(format!(
                        "contour {contour}: the angle line needs two different vertices, got {i} and {j}"
                    )));
                }
                directed(i, j)
            }
            AngleLine::PrincipalAxis => {
                return Err(Error::InvalidOption(format!(
                    "contour {contour} is an open polyline: it has no principal axis of area; use edge:K, vertices:I,J or mean"
                )))
            }
            AngleLine::Auto | AngleLine::VertexFit => OpenLine::Fit {
                omega: procrustes_rotation(&a.points, &b.points),
            },
            AngleLine::MeanRotation => OpenLine::Mean,
        };
        let spin = TAU * f64::from(options.turns);
        // A polyline that moves nearly rigidly as a whole turns about the motion's fixed
        // point: its vertex mean follows the arc of the fit's rotation, not the chord, so a
        // rigid motion stays rigid (automatic placement; section 3 leaves the path open).
        let path = match line {
            OpenLine::Fit { omega }
                if options.anchor == Anchor::Auto
                    && options.angle_line == AngleLine::Auto
                    && crate::placement::is_nearly_rigid(&a.points, &b.points) =>
            {
                AnchorPath::arc(anchor.0, anchor.1, omega + spin)
            }
            _ => AnchorPath::Chord {
                from: anchor.0,
                to: anchor.1,
            },
        };
        let mut blend = OpenBlend {
            a: a.points.clone(),
            b: b.points.clone(),
            method: options.method,
            la,
            lb,
            da,
            db,
            anchor,
            path,
            line,
            spin,
            straightened: None,
        };
        if options.angle_line == AngleLine::Auto && options.method == Method::Intrinsic {
            blend.straightened = blend.size_guard();
        }
        Ok(blend)
    }

    /// The size guard (module docs): [`OpenBlend::size_ratio`] when it leaves [`SIZE_GUARD`].
    fn size_guard(&self) -> Option<f64> {
        outside_size_guard(self.size_ratio())
    }

    /// The in-between's size over the interpolated size, the ratio farthest from 1 over
    /// [`GUARD_TIMES`] ([`farthest_size_ratio`]).
    fn size_ratio(&self) -> f64 {
        let (ra, rb) = (rms_radius(&self.a), rms_radius(&self.b));
        farthest_size_ratio(GUARD_TIMES.iter().filter_map(|&t| {
            let frame = self.at(t).ok()?;
            Some((frame.points, (1.0 - t) * ra + t * rb))
        }))
    }

    /// When the size guard put this pair on straight lines (automatic placement only; module
    /// docs): the in-between's size over the interpolated size, the ratio farthest from 1 at
    /// `t = ¼, ½, ¾`. `None`: the in-betweens are intrinsic.
    pub fn straightened(&self) -> Option<f64> {
        self.straightened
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
        if self.method == Method::Linear || self.straightened.is_some() {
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
        let frame_spin = match self.line {
            OpenLine::Mean => self.spin * t,
            _ => 0.0,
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
            OpenLine::Mean => 0.0,
            OpenLine::Directed { i, j, phi_a, delta } => {
                let v = points[j] - points[i];
                phi_a + t * (delta + self.spin) - v.y.atan2(v.x)
            }
            // The fit's rotation is interpolated like a line's: t·(ω + 2π·turns); the walk's
            // own turn from A is taken on the branch nearest t·ω.
            OpenLine::Fit { omega } => {
                let turn = procrustes_rotation(&self.a, &points);
                wrap_angle(t * omega - turn) + t * self.spin
            }
        };
        let own = match self.anchor.2 {
            Anchor::Vertex(k) => points[k],
            _ => vertex_mean(&points),
        };
        let target = self.path.at(t);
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

/// `ratio` (a [`farthest_size_ratio`]) when it leaves [`SIZE_GUARD`]: the guard trips.
pub(crate) fn outside_size_guard(ratio: f64) -> Option<f64> {
    (!(SIZE_GUARD.0..=SIZE_GUARD.1).contains(&ratio)).then_some(ratio)
}

/// Of `frames` (a frame's points and its interpolated size), the ratio of size
/// ([`rms_radius`]) to the interpolated size farthest from 1 (1 when none has a size; frames
/// whose interpolated size is not positive are skipped; a NaN ratio counts as infinitely far).
pub(crate) fn farthest_size_ratio(frames: impl Iterator<Item = (Vec<Point>, f64)>) -> f64 {
    let mut worst = 1.0f64;
    for (points, expected) in frames {
        if expected.is_nan() || expected <= 0.0 {
            continue;
        }
        let ratio = rms_radius(&points) / expected;
        if ratio.is_nan() {
            worst = f64::INFINITY;
        } else if ratio.ln().abs() > worst.ln().abs() {
            worst = ratio;
        }
    }
    worst
}

/// The root mean square distance of `p`'s points from their mean (the size the guard
/// compares).
pub(crate) fn rms_radius(p: &[Point]) -> f64 {
    let c = vertex_mean(p);
    let sum: f64 = p.iter().map(|q| (*q - c).hypot2()).sum();
    (sum / p.len().max(1) as f64).sqrt()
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

    fn circle(n: usize, r: f64, closed: bool) -> Vec<Point> {
        let m = if closed { n - 1 } else { n };
        (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / m as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    /// A short tick matched to a loop unrolls into something far larger than either key; the
    /// guard puts it on straight lines. A straight line rolled into a circle of its own length
    /// stays intrinsic (it passes through about 1.1× the interpolated size).
    #[test]
    fn the_size_guard_straightens_strokes_that_unroll() {
        let tick: Vec<Point> = (0..40).map(|k| Point::new(0.1 * k as f64, 0.0)).collect();
        let lap = std::f64::consts::TAU;
        let loop_ = circle(40, 40.0 / lap * 3.0, true);
        let (a, b) = (Polyline::new(tick).unwrap(), Polyline::new(loop_).unwrap());
        let auto = OpenBlend::new(&a, &b, &BlendOptions::default(), 0).unwrap();
        let ratio = auto.straightened().expect("the tick unrolls");
        assert!(ratio > SIZE_GUARD.1, "{ratio}");
        let linear = BlendOptions {
            method: Method::Linear,
            ..BlendOptions::default()
        };
        let straight = OpenBlend::new(&a, &b, &linear, 0).unwrap();
        for t in [0.0, 0.3, 0.5, 1.0] {
            assert_eq!(auto.at(t).unwrap().points, straight.at(t).unwrap().points);
        }
        // Asked for by name, the placement is the user's: no guard.
        let fit = BlendOptions {
            angle_line: AngleLine::VertexFit,
            ..BlendOptions::default()
        };
        assert_eq!(
            OpenBlend::new(&a, &b, &fit, 0).unwrap().straightened(),
            None
        );

        let line: Vec<Point> = (0..64).map(|k| Point::new(k as f64, 0.0)).collect();
        let rolled = circle(64, 63.0 / lap, false);
        let (a, b) = (Polyline::new(line).unwrap(), Polyline::new(rolled).unwrap());
        let auto = OpenBlend::new(&a, &b, &BlendOptions::default(), 0).unwrap();
        assert_eq!(auto.straightened(), None);
        let worst = auto.size_ratio();
        assert!(worst > 1.0 && worst < 1.2, "{worst}");
    }
}
