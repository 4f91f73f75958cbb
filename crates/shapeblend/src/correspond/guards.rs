//! The guards of the default matching's judge (`select.rs`): an in-between's area against the
//! interpolated area, and its turn against the keys' own range of orientation.
//!
//! The **area guard**: the frame's signed area over `(1 − t)·area_A + t·area_B` must lie in
//! [`AREA_GUARD`]. The **turn guard**: the least-squares (Procrustes) rotation of the matched A
//! onto the frame, vertex to vertex, must lie in `[min(0, ω), max(0, ω)]` widened by
//! [`TURN_MARGIN`], `ω` being that rotation of A onto B. A half turn has no sense of its own:
//! when the matched keys are congruent ([`CONGRUENT_RESIDUAL`]) and `ω` is within the margin of
//! ±π, the frame may turn either way round.

use kurbo::Point;

use super::ring::signed_area;
use crate::ring::procrustes_rotation;

/// A frame's area outside this range times the interpolated area trips a guard.
pub const AREA_GUARD: (f64, f64) = (0.7, 1.4);

/// Radians by which the in-between may turn beyond the keys' own range of orientation.
pub const TURN_MARGIN: f64 = 0.35;

/// The guards of one in-between (see the module docs): its area against the interpolated area
/// and its turn outside the keys' range of orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameGuard {
    /// The frame's signed area over `(1 − t)·area_A + t·area_B`.
    pub area_ratio: f64,
    /// Radians the frame turns outside `[min(0, ω), max(0, ω)]` widened by [`TURN_MARGIN`]
    /// (0 inside).
    pub turn_excess: f64,
}

/// What the guards need of two compatible keys, computed once for all their in-betweens.
#[derive(Clone, Copy, Debug)]
pub struct KeyGuards<'a> {
    a: &'a [Point],
    area_a: f64,
    area_b: f64,
    /// `ω`: [`procrustes_rotation`]`(a, b)`, or the rotation given to
    /// [`KeyGuards::with_rotation`].
    omega: f64,
    /// Whether the keys are congruent under their matching ([`CONGRUENT_RESIDUAL`]): when `ω`
    /// is a half turn within [`TURN_MARGIN`], the in-betweens may turn either way round.
    congruent: bool,
}

impl<'a> KeyGuards<'a> {
    /// The guards of the in-betweens of the compatible rings `a`, `b` (vertex `i` travels to
    /// vertex `i`); the range of orientation is the one this matching implies.
    pub fn new(a: &'a [Point], b: &[Point]) -> KeyGuards<'a> {
        // One least-squares fit gives both ω and the congruence.
        let fit = crate::ring::rigid_fit_of(a.iter().copied().zip(b.iter().copied()));
        KeyGuards {
            a,
            area_a: signed_area(a),
            area_b: signed_area(b),
            omega: fit.rotation,
            congruent: fit.residual <= CONGRUENT_RESIDUAL * fit.spread,
        }
    }

    /// The same keys with the range of orientation `[min(0, ω), max(0, ω)]` (widened by
    /// [`TURN_MARGIN`]) for the given `ω`: the rotation a blend takes rather than the one
    /// their matching implies (a half turn that a shape's contours all take the same way round,
    /// [`crate::ShapeBlend::new`]).
    pub fn with_rotation(self, omega: f64) -> KeyGuards<'a> {
        KeyGuards { omega, ..self }
    }

    /// `ω`, the rotation the range of orientation is measured against.
    pub fn rotation(&self) -> f64 {
        self.omega
    }

    /// The guards of `frame`, the in-between at `t` (vertex `i` travels with vertex `i` of
    /// the keys).
    pub fn check(&self, frame: &[Point], t: f64) -> FrameGuard {
        let expected = (1.0 - t) * self.area_a + t * self.area_b;
        let turn = procrustes_rotation(self.a, frame);
        let mut excess = turn_excess(turn, self.omega);
        if self.congruent && self.omega.abs() > std::f64::consts::PI - TURN_MARGIN {
            // A half turn has no sense of its own.
            let other_way = self.omega - std::f64::consts::TAU.copysign(self.omega);
            excess = excess.min(turn_excess(turn, other_way));
        }
        FrameGuard {
            area_ratio: signed_area(frame) / expected,
            turn_excess: excess,
        }
    }
}

/// Radians by which `turn` lies outside `[min(0, ω), max(0, ω)]` widened by [`TURN_MARGIN`].
fn turn_excess(turn: f64, omega: f64) -> f64 {
    let (lo, hi) = (omega.min(0.0) - TURN_MARGIN, omega.max(0.0) + TURN_MARGIN);
    (lo - turn).max(turn - hi).max(0.0)
}

/// Keys whose least-squares rigid fit, vertex to vertex, leaves a residual of at most this
/// fraction of their spread are congruent under their matching: when it turns them by a half
/// turn (within [`TURN_MARGIN`]), their in-betweens may go either way round.
pub const CONGRUENT_RESIDUAL: f64 = 1e-6;

impl FrameGuard {
    /// Whether the area left [`AREA_GUARD`] (or is not comparable).
    pub fn area_tripped(&self) -> bool {
        !(AREA_GUARD.0..=AREA_GUARD.1).contains(&self.area_ratio)
    }
}
