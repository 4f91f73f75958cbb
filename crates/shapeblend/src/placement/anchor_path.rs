//! Anchor point paths: the straight chord and the arc of a rigid motion (section 3).
//!
//! Section 3 of the paper leaves the anchor point's path free ("a parabolic anchor path
//! simulates the effects of gravity"). Four paths are offered here, all from the anchor's
//! position `a_A` in the first key to `a_B` in the second:
//!
//! * the **chord**, `a(t) = (1 − t)·a_A + t·a_B`;
//! * the **parabola** of free fall under an acceleration `g` (the paper's diver):
//!   `a(t) = (1 − t)·a_A + t·a_B + ½·g·t·(t − 1)`;
//! * a **route** the animator draws ([`Route`], a polyline `r(s)` traversed at constant speed,
//!   `s` the fraction of its length): `a(t) = r(t) + (1 − t)·(a_A − r(0)) + t·(a_B − r(1))`,
//!   the route's shape bent linearly so that it starts at the first key's anchor and ends at
//!   the second's (a route drawn from anchor to anchor is followed exactly);
//! * the **arc** of a rotation by `Δ` about a fixed centre `c`: when the part of the outline
//!   that carries the anchor moves rigidly, `p_B = c + R(Δ)·(p_A − c)` for each of its points,
//!   and the in-between of that part is the same rotation by `t·Δ`, so the anchor lies on
//!   `a(t) = c + R(t·Δ)·(a_A − c)`. This is how the parts of a limb move about a joint.
//!
//! The centre is never needed. Write `d = a_B − a_A` and `J = R(π/2)`. Since
//! `R(φ) − I = 2·sin(φ/2)·J·R(φ/2)`, the condition at `t = 1` gives
//! `a_A − c = J⁻¹·R(−Δ/2)·d / (2·sin(Δ/2))`, and then
//!
//! ```text
//! a(t) = a_A + (R(tΔ) − I)·(a_A − c)
//!      = a_A + s(t)·R((t − 1)·Δ/2)·d,     s(t) = sin(tΔ/2) / sin(Δ/2)
//!                                               = t · sinc(tΔ/2) / sinc(Δ/2).
//! ```
//!
//! The last form has no division by `Δ`: as `Δ → 0`, `s(t) → t` and the rotation `→ I`, so
//! the arc tends continuously to the chord (and equals it at `Δ = 0`). It gives `a_A` at
//! `t = 0` and `a_B` at `t = 1` for every `Δ`.
//!
//! With whole extra turns (`|Δ| > π`) `sin(Δ/2)` vanishes at `Δ = 2πk`, `k ≠ 0`: a rotation by
//! whole turns has no centre that carries `a_A` to `a_B ≠ a_A`, and near it the centre runs
//! off to infinity. [`AnchorPath::arc`] therefore returns the chord when
//! `|sin(Δ/2)| < ARC_MIN_SINE` and `|Δ| > π` (the only place where the path jumps, and only
//! for extra turns).

use std::sync::Arc;

use kurbo::{Point, Vec2};

/// A path drawn for the anchor: a polyline traversed by arc length (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    points: Arc<[Point]>,
    /// Normalised arc length of each point.
    params: Arc<[f64]>,
}

impl Route {
    /// The route through `points` (at least two, finite, of positive length); `None` else.
    /// Repeated points are fine (they add no length).
    pub fn new(points: Vec<Point>) -> Option<Route> {
        if points.len() < 2 || points.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
            return None;
        }
        let params = crate::open::arc_parameters(&points)?;
        Some(Route {
            points: points.into(),
            params: params.into(),
        })
    }

    /// The first point.
    pub fn start(&self) -> Point {
        self.points[0]
    }

    /// The last point.
    pub fn end(&self) -> Point {
        self.points[self.points.len() - 1]
    }

    /// The point at fraction `s` of the route's length (beyond [0, 1]: on the lines of the
    /// end segments).
    pub fn at(&self, s: f64) -> Point {
        crate::open::at_parameter(&self.points, &self.params, s, true)
    }
}

/// Below this `|sin(Δ/2)|` a rotation of more than half a turn is taken as whole turns and
/// [`AnchorPath::arc`] returns the chord: the centre would lie more than `|d|/(2·0.1) = 5·|d|`
/// from the anchor and the arc would be a loop that wide. Rotations with `|Δ| ≤ π` always
/// keep `|sin(Δ/2)| ≥ |Δ|/π` and are never affected.
pub const ARC_MIN_SINE: f64 = 0.1;

/// The path of the anchor point from the first key to the second.
#[derive(Clone, Debug, PartialEq)]
pub enum AnchorPath {
    /// The straight line `a(t) = (1 − t)·from + t·to`.
    Chord {
        /// Position in the first key.
        from: Point,
        /// Position in the second key.
        to: Point,
    },
    /// The parabola of a body thrown from `from` that falls to `to` in one unit of `t` under
    /// the constant acceleration `gravity` (section 3: "a parabolic anchor path simulates the
    /// effects of gravity"): `a(t) = (1 − t)·from + t·to + ½·gravity·t·(t − 1)`.
    Parabola {
        /// Position in the first key.
        from: Point,
        /// Position in the second key.
        to: Point,
        /// The acceleration, user units per unit of `t` squared.
        gravity: Vec2,
    },
    /// A drawn route, bent to run from `from` to `to` (see the module docs).
    Route {
        /// Position in the first key.
        from: Point,
        /// Position in the second key.
        to: Point,
        /// The route.
        route: Route,
    },
    /// The arc of a rotation by `rotation` about a fixed centre,
    /// `a(t) = c + R(t·rotation)·(from − c)`, with `c` the centre that takes `from` to `to`.
    Arc {
        /// Position in the first key.
        from: Point,
        /// Position in the second key.
        to: Point,
        /// The rotation `Δ` from the first key to the second, radians (whole turns included).
        rotation: f64,
    },
}

/// `sin(x)/x`, with its Taylor series near 0 (exact to rounding for `|x| < 10⁻⁴`, where the
/// next term `x⁴/120` is below 10⁻¹⁸).
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl AnchorPath {
    /// The same kind of path between other ends (an arc keeps its rotation).
    pub(crate) fn with_ends(&self, from: Point, to: Point) -> AnchorPath {
        match self {
            AnchorPath::Chord { .. } => AnchorPath::Chord { from, to },
            AnchorPath::Parabola { gravity, .. } => AnchorPath::Parabola {
                from,
                to,
                gravity: *gravity,
            },
            AnchorPath::Route { route, .. } => AnchorPath::Route {
                from,
                to,
                route: route.clone(),
            },
            AnchorPath::Arc { rotation, .. } => AnchorPath::arc(from, to, *rotation),
        }
    }

    /// The arc of a rotation by `rotation` from `from` to `to`, or the chord when the
    /// rotation is whole turns (see [`ARC_MIN_SINE`]) or not finite.
    pub fn arc(from: Point, to: Point, rotation: f64) -> AnchorPath {
        let near_whole_turns =
            rotation.abs() > std::f64::consts::PI && (0.5 * rotation).sin().abs() < ARC_MIN_SINE;
        if !rotation.is_finite() || near_whole_turns {
            AnchorPath::Chord { from, to }
        } else {
            AnchorPath::Arc { from, to, rotation }
        }
    }

    /// The anchor's position at `t` (`from` at 0, `to` at 1; other values extrapolate).
    pub fn at(&self, t: f64) -> Point {
        match *self {
            AnchorPath::Chord { from, to } => from.lerp(to, t),
            AnchorPath::Route {
                from,
                to,
                ref route,
            } => route.at(t) + (from - route.start()) * (1.0 - t) + (to - route.end()) * t,
            // Free fall from `from` to `to` in one unit of t: a(t) = a_A + v·t + ½·g·t² with
            // v = d − ½·g, that is the chord plus ½·g·t·(t − 1).
            AnchorPath::Parabola { from, to, gravity } => {
                from.lerp(to, t) + gravity * (0.5 * t * (t - 1.0))
            }
            AnchorPath::Arc { from, to, rotation } => {
                // a(t) = a_A + s(t)·R((t − 1)Δ/2)·d, s(t) = t·sinc(tΔ/2)/sinc(Δ/2).
                let half = 0.5 * rotation;
                let s = t * sinc(t * half) / sinc(half);
                let d = to - from;
                let (sin, cos) = ((t - 1.0) * half).sin_cos();
                from + s * Vec2::new(cos * d.x - sin * d.y, sin * d.x + cos * d.y)
            }
        }
    }

    /// The fixed centre of the arc, `c = a_A − J⁻¹·R(−Δ/2)·d / (2·sin(Δ/2))`; `None` for
    /// the chord and for rotations too small to place a centre (`|sin(Δ/2)| < 10⁻⁹`), where
    /// the arc is the chord to rounding.
    pub fn centre(&self) -> Option<Point> {
        let AnchorPath::Arc { from, to, rotation } = *self else {
            return None;
        };
        let half = 0.5 * rotation;
        let sine = half.sin();
        if sine.abs() < 1e-9 {
            return None;
        }
        let d = to - from;
        // R(−Δ/2)·d, then J⁻¹ = R(−π/2): (x, y) ↦ (y, −x).
        let (s, c) = (-half).sin_cos();
        let r = Vec2::new(c * d.x - s * d.y, s * d.x + c * d.y);
        Some(from - Vec2::new(r.y, -r.x) / (2.0 * sine))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rotate_about(p: Point, c: Point, angle: f64) -> Point {
        let v = p - c;
        let (s, co) = angle.sin_cos();
        c + Vec2::new(co * v.x - s * v.y, s * v.x + co * v.y)
    }

    #[test]
    fn arc_follows_the_rotation_about_its_centre() {
        let (c, from) = (Point::new(1.0, -2.0), Point::new(4.0, 2.0));
        for rotation in [0.3, -2.0, 3.1, 2.5 + std::f64::consts::TAU] {
            let to = rotate_about(from, c, rotation);
            let path = AnchorPath::arc(from, to, rotation);
            let centre = path.centre().unwrap();
            assert!((centre - c).hypot() < 1e-12, "{rotation}: {centre:?}");
            for t in [-0.5, 0.0, 0.25, 0.5, 0.9, 1.0, 1.5] {
                let want = rotate_about(from, c, t * rotation);
                assert!((path.at(t) - want).hypot() < 1e-12, "{rotation} {t}");
            }
            assert_eq!(path.at(0.0), from);
        }
    }

    #[test]
    fn arc_tends_to_the_chord() {
        let (from, to) = (Point::new(0.5, 1.0), Point::new(3.0, -1.0));
        let chord = AnchorPath::Chord { from, to };
        for t in [0.0, 0.3, 0.5, 1.0, 2.0] {
            assert_eq!(AnchorPath::arc(from, to, 0.0).at(t), chord.at(t));
            let mut previous = f64::INFINITY;
            for rotation in [1e-1, 1e-3, 1e-5, 1e-8, 1e-12, 1e-300] {
                let gap = (AnchorPath::arc(from, to, rotation).at(t) - chord.at(t)).hypot();
                // The arc departs from the chord linearly in Δ: |a(t) − chord| ≤ |Δ|·|d|.
                assert!(gap <= rotation * 4.0 + 1e-15, "{rotation} {t}: {gap}");
                assert!(gap <= previous + 1e-15);
                previous = gap;
            }
        }
    }

    #[test]
    fn a_route_is_followed_by_arc_length_and_bent_to_the_anchors() {
        let route = Route::new(vec![
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(3.0, 1.0),
        ])
        .unwrap();
        assert_eq!(route.at(0.0), Point::new(0.0, 0.0));
        assert_eq!(route.at(0.75), Point::new(3.0, 0.0));
        assert_eq!(route.at(0.875), Point::new(3.0, 0.5));
        assert_eq!(route.at(1.0), Point::new(3.0, 1.0));
        assert_eq!(route.at(1.5), Point::new(3.0, 3.0));
        // Drawn from anchor to anchor: followed exactly.
        let (from, to) = (route.start(), route.end());
        let exact = AnchorPath::Route {
            from,
            to,
            route: route.clone(),
        };
        assert_eq!(exact.at(0.5), route.at(0.5));
        // Elsewhere: bent linearly, the ends on the anchors.
        let (from, to) = (Point::new(1.0, 1.0), Point::new(5.0, 2.0));
        let bent = AnchorPath::Route { from, to, route };
        assert_eq!(bent.at(0.0), from);
        assert!((bent.at(1.0) - to).hypot() < 1e-15);
        assert!(Route::new(vec![Point::ZERO, Point::ZERO]).is_none());
        assert!(Route::new(vec![Point::ZERO]).is_none());
    }

    #[test]
    fn whole_turns_fall_back_to_the_chord() {
        let (from, to) = (Point::new(0.0, 0.0), Point::new(1.0, 0.0));
        let tau = std::f64::consts::TAU;
        assert_eq!(
            AnchorPath::arc(from, to, tau),
            AnchorPath::Chord { from, to }
        );
        assert!(matches!(
            AnchorPath::arc(from, to, tau + 0.5),
            AnchorPath::Arc { .. }
        ));
        // Ends are exact either way.
        let p = AnchorPath::arc(from, to, tau + 0.5);
        assert!((p.at(1.0) - to).hypot() < 1e-15);
    }
}
