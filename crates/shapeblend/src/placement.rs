//! Placement of the intrinsic in-between: anchor point path and angle line (section 3).
//!
//! An intrinsic description is invariant to rigid motion, so every in-between must be told
//! where to stand and which way to face:
//!
//! * the **anchor point** ([`Anchor`]) — a vertex, the area centroid or the vertex mean —
//!   moves on the straight line between its positions in the two keys,
//!   `a(t) = (1 − t)·a_A + t·a_B`;
//! * the **angle line** ([`AngleLine`]) — an edge, the line through two vertices, the principal
//!   axis of area, or the mean edge rotation — turns from its direction `φ_A` in the first key
//!   to `φ_B` in the second, `φ(t) = φ_A + t·(Δ + 2π·turns)`, where `Δ` is the shorter rotation
//!   (`|Δ| ≤ π`) and `turns` adds whole spins.
//!
//! The in-between built from the interpolated intrinsic form is rotated about its own anchor
//! until its angle line has direction `φ(t)`, then moved so that its anchor lies on `a(t)`.
//!
//! The principal axis is a line without a direction, so `Δ` is known only modulo π. The
//! in-betweens are built in a frame whose edge directions interpolate those of the keys
//! (`α_i(t) = (1 − t)·α̃_Ai + t·α̃_Bi`, with the branch of the second key chosen so that the
//! length-weighted mean edge rotation `ρ̄` lies in [−π, π]); the axis rotation `Δ` is the one
//! congruent modulo π to the measured axes that is nearest to `ρ̄`, and the axis of each
//! in-between is taken on the side nearest its predicted direction. Nothing depends on vertex
//! labels, so relabelling the start vertex of both keys leaves every in-between unchanged, and
//! nothing flips by 180° between consecutive frames. [`AngleLine::MeanRotation`] uses that
//! interpolating frame itself: it needs no axis and works for round shapes.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use kurbo::{Affine, Point, Vec2};

use crate::blend::BlendOptions;
use crate::error::{Error, Key, Result};
use crate::intrinsic::{nearest_branch, wrap_angle};
use crate::ring::{area_moments, vertex_mean, AreaMoments, Ring};

/// The point whose path fixes translation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Anchor {
    /// Vertex `k` (the paper's choice is `P_0`).
    Vertex(usize),
    /// The area centroid (index-free; "good for objects in free fall").
    #[default]
    Centroid,
    /// The mean of the vertices.
    VertexMean,
}

/// The line whose rotation fixes orientation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleLine {
    /// Edge `k`, directed from `P_k` to `P_{k+1}` (the paper's figure 3 uses `L_0`).
    Edge(usize),
    /// The line from vertex `i` to vertex `j`.
    Vertices(usize, usize),
    /// The major principal axis of area; an error when it is not well defined.
    PrincipalAxis,
    /// The length-weighted mean rotation of the edges (index-free, always defined).
    #[default]
    MeanRotation,
}

/// Anchor and angle line of one contour, with what depends only on the keys precomputed.
#[derive(Clone, Debug)]
pub(crate) struct Placement {
    contour: usize,
    anchor: Anchor,
    anchor_a: Point,
    anchor_b: Point,
    line: LinePlan,
    spin: f64,
    axis_tolerance: f64,
}

#[derive(Clone, Copy, Debug)]
enum LinePlan {
    /// A directed line measured on the in-between: `from → to`.
    Directed {
        from: usize,
        to: usize,
        phi_a: f64,
        delta: f64,
    },
    Axis {
        phi_a: f64,
        delta: f64,
    },
    Mean,
}

fn check_index(contour: usize, what: &'static str, index: usize, len: usize) -> Result<()> {
    if index < len {
        Ok(())
    } else {
        Err(Error::IndexOutOfRange {
            contour,
            what,
            index,
            len,
        })
    }
}

fn direction(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

fn axis_of(points: &[Point], tolerance: f64) -> Option<(f64, AreaMoments)> {
    let m = area_moments(points)?;
    let (angle, anisotropy) = m.principal_axis();
    (anisotropy > tolerance).then_some((angle, m))
}

impl Placement {
    /// Precompute the placement of a blend of `a` into `b` with the anchor, angle line, turns
    /// and axis tolerance of `options`. `mean_rotation` is `ρ̄`, the
    /// length-weighted mean rotation of the edges in the interpolating frame.
    pub(crate) fn new(
        a: &Ring,
        b: &Ring,
        options: &BlendOptions,
        mean_rotation: f64,
        contour: usize,
    ) -> Result<Placement> {
        let (anchor, line, axis_tolerance) =
            (options.anchor, options.angle_line, options.axis_tolerance);
        let n = a.len();
        let (anchor_a, anchor_b) = match anchor {
            Anchor::Vertex(k) => {
                check_index(contour, "anchor vertex", k, n)?;
                (a.points()[k], b.points()[k])
            }
            Anchor::Centroid => (a.centroid(), b.centroid()),
            Anchor::VertexMean => (a.vertex_mean(), b.vertex_mean()),
        };
        let directed = |from: usize, to: usize| {
            let phi_a = direction(a.points()[to] - a.points()[from]);
            let phi_b = direction(b.points()[to] - b.points()[from]);
            LinePlan::Directed {
                from,
                to,
                phi_a,
                delta: wrap_angle(phi_b - phi_a),
            }
        };
        let line = match line {
            AngleLine::Edge(k) => {
                check_index(contour, "angle-line edge", k, n)?;
                directed(k, (k + 1) % n)
            }
            AngleLine::Vertices(i, j) => {
                check_index(contour, "angle-line vertex", i, n)?;
                check_index(contour, "angle-line vertex", j, n)?;
                if i == j {
                    return Err(Error::InvalidOption(format!(
                        "contour {contour}: the angle line needs two different vertices, got {i} and {j}"
                    )));
                }
                directed(i, j)
            }
            AngleLine::PrincipalAxis => {
                let (phi_a, _) =
                    axis_of(a.points(), axis_tolerance).ok_or(Error::UndefinedAxis {
                        contour,
                        key: Key::A,
                    })?;
                let (axis_b, _) =
                    axis_of(b.points(), axis_tolerance).ok_or(Error::UndefinedAxis {
                        contour,
                        key: Key::B,
                    })?;
                // Δ ≡ axis_b − φ_A (mod π), nearest the mean edge rotation ρ̄.
                let phi_b = axis_b + PI * ((phi_a + mean_rotation - axis_b) / PI).round();
                LinePlan::Axis {
                    phi_a,
                    delta: phi_b - phi_a,
                }
            }
            AngleLine::MeanRotation => LinePlan::Mean,
        };
        Ok(Placement {
            contour,
            anchor,
            anchor_a,
            anchor_b,
            line,
            spin: TAU * f64::from(options.turns),
            axis_tolerance,
        })
    }

    /// The extra rotation added to every direction of the interpolating frame at `t` (only
    /// the mean-rotation line spins the frame itself).
    pub(crate) fn frame_spin(&self, t: f64) -> f64 {
        match self.line {
            LinePlan::Mean => self.spin * t,
            _ => 0.0,
        }
    }

    /// The rate of [`Placement::frame_spin`]: `frame_spin(t) = t · spin_rate()`.
    pub(crate) fn spin_rate(&self) -> f64 {
        match self.line {
            LinePlan::Mean => self.spin,
            _ => 0.0,
        }
    }

    /// Rotate and move the in-between `q` (built in the interpolating frame) into place.
    /// Returns the rotation applied, in radians.
    pub(crate) fn place(&self, t: f64, q: &mut [Point]) -> Result<f64> {
        let mut moments = None;
        let rotation = match self.line {
            LinePlan::Mean => 0.0,
            LinePlan::Directed {
                from,
                to,
                phi_a,
                delta,
            } => {
                let v = q[to] - q[from];
                if v.x == 0.0 && v.y == 0.0 {
                    return Err(Error::DegenerateAngleLine {
                        contour: self.contour,
                        i: from,
                        j: to,
                        t,
                    });
                }
                phi_a + t * (delta + self.spin) - direction(v)
            }
            LinePlan::Axis { phi_a, delta } => {
                let (axis, m) = axis_of(q, self.axis_tolerance).ok_or(Error::UndefinedAxisAt {
                    contour: self.contour,
                    t,
                })?;
                moments = Some(m);
                let predicted = phi_a + t * delta;
                let side = nearest_axis_side(axis, predicted);
                predicted + t * self.spin - side
            }
        };
        let own_anchor = match self.anchor {
            Anchor::Vertex(k) => q[k],
            Anchor::Centroid => match moments {
                Some(m) => m.centroid,
                None => area_centroid_only(q),
            },
            Anchor::VertexMean => vertex_mean(q),
        };
        let target = self.anchor_a.lerp(self.anchor_b, t);
        let map = Affine::translate(target.to_vec2())
            * Affine::rotate(rotation)
            * Affine::translate(-own_anchor.to_vec2());
        for p in q.iter_mut() {
            *p = map * *p;
        }
        Ok(rotation)
    }
}

/// [`crate::ring::area_centroid`] without the second moments, in one pass without index
/// arithmetic: the same sums in the same order, so the same centroid bit for bit. Only the
/// perimeter, which decides whether the area vanishes (`|A| ≤ 10⁻¹⁴·perimeter²`), is summed
/// with `sqrt(dx² + dy²)` instead of `hypot`, which differs by at most an ulp per edge.
fn area_centroid_only(points: &[Point]) -> Point {
    let o = vertex_mean(points);
    let (mut a2, mut cx, mut cy, mut per) = (0.0, 0.0, 0.0, 0.0);
    let mut add = |p: Point, q: Point| {
        let (p, q) = (p - o, q - o);
        let c = p.cross(q);
        a2 += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
        per += (q - p).hypot2().sqrt();
    };
    for w in points.windows(2) {
        add(w[0], w[1]);
    }
    if let (Some(&last), Some(&first)) = (points.last(), points.first()) {
        add(last, first);
    }
    let area = 0.5 * a2;
    if points.len() < 3 || area.is_nan() || area.abs() <= 1e-14 * per * per {
        return o;
    }
    o + Vec2::new(cx / (6.0 * area), cy / (6.0 * area))
}

/// The direction `axis + kπ` nearest to `predicted`.
fn nearest_axis_side(axis: f64, predicted: f64) -> f64 {
    let a = axis + PI * ((predicted - axis) / PI).round();
    debug_assert!((a - predicted).abs() <= FRAC_PI_2 + 1e-9);
    // Keep to the same 2π branch as `predicted` (only the difference matters).
    nearest_branch(a, predicted)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_side_is_nearest() {
        assert!((nearest_axis_side(0.1, 3.0) - (0.1 + PI)).abs() < 1e-12);
        assert!((nearest_axis_side(0.1, -3.0) - (0.1 - PI)).abs() < 1e-12);
        assert!((nearest_axis_side(0.1, 0.2) - 0.1).abs() < 1e-12);
    }
}
