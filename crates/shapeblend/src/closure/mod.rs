//! Closing the interpolated polygon.
//!
//! Interpolating lengths and angles (eq. 4–5) gives a polygon that in general does not close:
//! the edge vectors `L_i·(cos α_i, sin α_i)` do not sum to zero. Section 2 offers two repairs,
//! and we add a policy that chooses between them:
//!
//! * [`EdgeTweak`] (section 2.1): keep the angles, change the lengths by the least weighted
//!   amount, in closed form by Lagrange multipliers (eq. 6–17);
//! * [`Wire`] (section 2.2): change lengths *and* turning angles, each with a stiffness from
//!   the keys, by a Newton iteration whose linear system is `k × k` (`k` = 2 closure rows, one
//!   turning row and one per extra [`Constraint`]: area, distances); for small rings whose
//!   extra rows the structured step cannot meet, Newton on the full Hessian (`dense.rs`);
//! * [`Closure::Auto`] ([`auto`]): the edge tweak, unless it changes some length too much, in
//!   which case the wire.

pub mod auto;
mod dense;
mod edge_tweak;
#[cfg(feature = "simd")]
pub(crate) mod lanes;
mod newton;
mod wire;

pub use auto::{AutoChoice, AUTO_AREA_RANGE, AUTO_PROBES, AUTO_THRESHOLD, DEFAULT_BEND_WEIGHT};
pub use edge_tweak::{EdgeTweak, TweakReport, RIGID_TOL, TOL_FRACTION};
pub use wire::{
    Constraint, Unmet, Wire, WireFailure, WireReport, WireScratch, WireSettings, ANGLE_RIGID_TOL,
    EXTRA_TOL, GAP_TOL, LOOSE_FACTOR, MAX_ITERATIONS, STEP_TOL,
};

/// Which closure to use for intrinsic in-betweens.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Closure {
    /// Change edge lengths only (section 2.1, eq. 6–17).
    EdgeTweak,
    /// The wire model: change lengths and turning angles (section 2.2, [`Wire`]).
    Wire,
    /// The edge tweak, switching to the wire when the tweak is excessive, and to the wire
    /// keeping the interpolated area when the tweak's in-betweens balloon ([`auto`]).
    #[default]
    Auto,
}

/// A small open polygon for the solvers' derivative tests: `n` interpolated lengths
/// `1 + 0.1·i` and directions a little off the regular `n`-gon's.
#[cfg(test)]
pub(crate) fn test_polygon(n: usize) -> (Vec<f64>, Vec<kurbo::Vec2>) {
    let lbar = (0..n).map(|i| 1.0 + 0.1 * i as f64).collect();
    let dirs = (0..n)
        .map(|i| {
            kurbo::Vec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64 + 0.05 * i as f64)
        })
        .collect();
    (lbar, dirs)
}
