//! The intrinsic description of a ring: edge lengths and turning angles (section 2, fig. 3).
//!
//! For a closed ring `P_0 … P_{n−1}` the paper describes the polygon "turtle-graphics" style:
//!
//! * `L_i = |P_{i+1} − P_i|`, the edge lengths (eq. 2);
//! * `α_i`, the directed angle from the x-axis to edge `i`;
//! * `θ_i = α_i − α_{i−1}`, the turning angle at vertex `i` (eq. 1), wrapped into (−π, π]
//!   (counter-clockwise positive). Vertex 0 turns from edge `n−1` to edge 0.
//!
//! Walking the edges and adding the turning angles gives the *unwrapped* directions
//! `α̃_i = α_0 + Σ_{k=1..i} θ_k` (eq. 8). Going once round adds `Σ θ_i = 2π·w` where `w` is the
//! turning number (+1 for a simple counter-clockwise ring, −1 for a clockwise one).

use std::f64::consts::{PI, TAU};

use kurbo::Vec2;

use crate::ring::Ring;

/// Wrap an angle into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let mut r = a.rem_euclid(TAU);
    if r > PI {
        r -= TAU;
    }
    r
}

/// The angle `a + 2πk` nearest to `near`.
pub fn nearest_branch(a: f64, near: f64) -> f64 {
    a + TAU * ((near - a) / TAU).round()
}

/// The length-weighted mean rotation `ρ̄ = Σ w_i·(to_i − from_i) / Σ w_i` of the directions
/// `from` onto `to`, with `w_i = la_i + lb_i` (the two keys' edge lengths): the rotation whose
/// branch, within `[−π, π]` of 0, the second key's directions are taken on (eq. 8 across keys).
pub(crate) fn mean_rotation(from: &[f64], to: &[f64], (la, lb): (&[f64], &[f64])) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..from.len() {
        let w = la[i] + lb[i];
        num += w * (to[i] - from[i]);
        den += w;
    }
    num / den
}

/// Intrinsic description of a [`Ring`]: edge lengths, directions and turning angles.
///
/// ```
/// use shapeblend::{IntrinsicForm, Ring};
/// use kurbo::Point;
/// let tri = Ring::new(vec![Point::new(0., 0.), Point::new(2., 0.), Point::new(0., 2.)]).unwrap();
/// let f = IntrinsicForm::new(&tri);
/// assert_eq!(f.turning_number(), 1);
/// assert!((f.lengths()[1] - 8f64.sqrt()).abs() < 1e-15);
/// // Turning angles: π/2 at vertex 0, 3π/4 at vertices 1 and 2.
/// assert!((f.turning()[1] - 0.75 * std::f64::consts::PI).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IntrinsicForm {
    lengths: Vec<f64>,
    directions: Vec<f64>,
    turning: Vec<f64>,
    turning_number: i32,
    signed_area: f64,
}

impl IntrinsicForm {
    /// Compute the intrinsic form of `ring`.
    pub fn new(ring: &Ring) -> IntrinsicForm {
        let n = ring.len();
        let edges: Vec<Vec2> = (0..n).map(|i| ring.edge(i)).collect();
        let lengths = edges.iter().map(|e| e.hypot()).collect();
        let raw: Vec<f64> = edges.iter().map(|e| e.y.atan2(e.x)).collect();
        let turning: Vec<f64> = (0..n)
            .map(|i| wrap_angle(raw[i] - raw[(i + n - 1) % n]))
            .collect();
        let directions = unwrap_directions(&raw, &turning);
        let total: f64 = turning.iter().sum();
        let turning_number = (total / TAU).round() as i32;
        IntrinsicForm {
            lengths,
            directions,
            turning,
            turning_number,
            signed_area: ring.signed_area(),
        }
    }

    /// Edge lengths `L_i` (eq. 2).
    pub fn lengths(&self) -> &[f64] {
        &self.lengths
    }

    /// Unwrapped edge directions `α̃_i` (eq. 8), starting with `α_0` in (−π, π].
    pub fn directions(&self) -> &[f64] {
        &self.directions
    }

    /// Turning angles `θ_i` in (−π, π] (eq. 1); `θ_0` turns from edge `n−1` to edge 0.
    pub fn turning(&self) -> &[f64] {
        &self.turning
    }

    /// Turning number `Σ θ_i / 2π`.
    pub fn turning_number(&self) -> i32 {
        self.turning_number
    }

    /// Signed area of the ring.
    pub fn signed_area(&self) -> f64 {
        self.signed_area
    }
}

/// Unwrapped directions from the raw `atan2` directions and (possibly re-branched) turning
/// angles: `α̃_0 = raw_0`, `α̃_i = α̃_{i−1} + θ_i` (eq. 8), each snapped to the branch of its
/// own `raw_i` so that rounding does not accumulate along the ring.
pub fn unwrap_directions(raw: &[f64], turning: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(raw.len());
    let mut prev = match raw.first() {
        Some(&a) => a,
        None => return out,
    };
    out.push(prev);
    for i in 1..raw.len() {
        prev = nearest_branch(raw[i], prev + turning[i]);
        out.push(prev);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Point;

    #[test]
    fn wrap_is_half_open() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((nearest_branch(0.1, 20.0) - (0.1 + 3.0 * TAU)).abs() < 1e-12);
    }

    #[test]
    fn clockwise_square_turns_minus_one() {
        let r = Ring::new(vec![
            Point::new(0., 0.),
            Point::new(0., 1.),
            Point::new(1., 1.),
            Point::new(1., 0.),
        ])
        .unwrap();
        let f = IntrinsicForm::new(&r);
        assert_eq!(f.turning_number(), -1);
        for &th in f.turning() {
            assert!((th + PI / 2.0).abs() < 1e-15);
        }
        // Unwrapped directions descend by π/2 per edge.
        let d = f.directions();
        for i in 1..4 {
            assert!((d[i] - d[i - 1] + PI / 2.0).abs() < 1e-15);
        }
    }
}
