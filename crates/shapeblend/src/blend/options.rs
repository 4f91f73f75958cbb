//! What a blend is asked for: the method, the closure, the placement and their tolerances.

use super::*;

/// How vertices travel between the keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Interpolate the intrinsic form (the paper's method).
    #[default]
    Intrinsic,
    /// Straight-line vertex paths, `P_i(t) = (1 − t)·P_Ai + t·P_Bi`: the baseline.
    Linear,
}

/// Default anisotropy below which the principal axis counts as undefined.
pub const AXIS_TOLERANCE: f64 = 1e-6;

/// Options of a blend.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendOptions {
    /// Intrinsic or linear.
    pub method: Method,
    /// How intrinsic in-betweens are closed (default [`Closure::Auto`]). Extra constraints
    /// ([`keep_area`](Self::keep_area), [`distances`](Self::distances)) imply the wire,
    /// whatever is asked for here.
    pub closure: Closure,
    /// The wire's bending weight: a turn of `δ` at the softest vertex costs like a change
    /// of `bend_weight · P̄/2π · δ` in the softest edge (see [`Wire`]); `f64::INFINITY`
    /// makes angles rigid. Must be positive.
    pub bend_weight: f64,
    /// [`Closure::Auto`] uses the wire when some edge-tweaked length leaves the range of its
    /// key lengths by more than this fraction of itself (or is not positive), and the wire
    /// keeping the interpolated area when the tweaked area leaves
    /// [`AUTO_AREA_RANGE`](crate::closure::AUTO_AREA_RANGE); see [`crate::closure::auto`].
    /// Must not be negative.
    pub auto_threshold: f64,
    /// Make each in-between's signed area `(1 − t)·area(A) + t·area(B)` (implies the wire).
    pub keep_area: bool,
    /// Pairs of vertices `(I, J)` whose distance in each in-between is
    /// `(1 − t)·|P_AI − P_AJ| + t·|P_BI − P_BJ|` (section 4; implies the wire). In a
    /// [`ShapeBlend`](crate::ShapeBlend) the options are per contour pair
    /// ([`ShapeBlend::new`](crate::ShapeBlend::new)), so the pairs name vertices of one contour.
    pub distances: Vec<(usize, usize)>,
    /// Most Newton steps of the wire per in-between.
    pub wire_max_iterations: usize,
    /// Anchor point (section 3; default [`Anchor::Auto`]: a vertex of the most rigid part,
    /// on the arc of its rotation, else the area centroid).
    pub anchor: Anchor,
    /// Angle line (section 3; default [`AngleLine::Auto`]: a line of the most rigid part,
    /// else the vertex fit).
    pub angle_line: AngleLine,
    /// Whole extra turns added to the angle line's rotation from the first key to the second.
    pub turns: i32,
    /// The principal axis is undefined when `(λ_max − λ_min)/(λ_max + λ_min)` of the area
    /// second moment is at most this.
    pub axis_tolerance: f64,
    /// Window of the rotation field on either side of each edge, in mean perimeters (default
    /// [`DEFAULT_ROTATION_WINDOW`]): the part of an edge's change of direction that its
    /// neighbourhood does not share is blended as straight lines blend it, not as a rotation
    /// (see [`crate::rotation_field`]). 0 interpolates every direction (the paper's eq. 3–4).
    /// Must be in [0, 0.5].
    pub rotation_window: f64,
    /// Move the anchor on the parabola of free fall under this acceleration (user units per
    /// unit of `t` squared; y down in SVG, so `(0, g)` with `g > 0` falls down the screen)
    /// instead of the chord or the arc ([`crate::placement::AnchorPath::Parabola`]).
    pub anchor_gravity: Option<Vec2>,
    /// Move the anchor along this drawn route instead of the chord or the arc, bent to start
    /// at the first key's anchor and end at the second's
    /// ([`crate::placement::AnchorPath::Route`]). Not with [`BlendOptions::anchor_gravity`].
    pub anchor_route: Option<crate::placement::Route>,
}

impl Default for BlendOptions {
    fn default() -> Self {
        BlendOptions {
            method: Method::Intrinsic,
            closure: Closure::Auto,
            bend_weight: DEFAULT_BEND_WEIGHT,
            auto_threshold: AUTO_THRESHOLD,
            keep_area: false,
            distances: Vec::new(),
            wire_max_iterations: MAX_ITERATIONS,
            anchor: Anchor::Auto,
            angle_line: AngleLine::Auto,
            turns: 0,
            axis_tolerance: AXIS_TOLERANCE,
            rotation_window: DEFAULT_ROTATION_WINDOW,
            anchor_gravity: None,
            anchor_route: None,
        }
    }
}
