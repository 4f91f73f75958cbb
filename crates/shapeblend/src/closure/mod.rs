//! Closing the interpolated polygon.
//!
//! Interpolating lengths and angles (eq. 4–5) gives a polygon that in general does not close:
//! the edge vectors `L_i·(cos α_i, sin α_i)` do not sum to zero. Section 2 offers two repairs:
//!
//! * [`EdgeTweak`] (section 2.1): keep the angles, change the lengths by the least weighted
//!   amount, in closed form by Lagrange multipliers (eq. 6–17);
//! * a wire model (section 2.2) that also bends the angles (see the issue tracker).

mod edge_tweak;

pub use edge_tweak::{EdgeTweak, TweakReport, RIGID_TOL, TOL_FRACTION};

/// Which closure to use for intrinsic in-betweens.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[non_exhaustive]
pub enum Closure {
    /// Change edge lengths only (section 2.1, eq. 6–17).
    #[default]
    EdgeTweak,
}
