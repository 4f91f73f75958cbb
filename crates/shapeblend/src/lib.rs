//! # shapeblend
//!
//! 2-D shape blending by intrinsic interpolation, after T. W. Sederberg, P. Gao, G. Wang and
//! H. Mu, *2-D Shape Blending: An Intrinsic Solution to the Vertex Path Problem* (SIGGRAPH
//! 1993).
//!
//! Linear vertex paths move every vertex on a straight line from one key to the other, so a
//! rotating arm withers and kinks appear. The intrinsic method instead interpolates how the
//! outline is *drawn* — edge lengths and turning angles, like turtle graphics (eq. 1–5) — then
//! closes the resulting polygon with the least weighted change of edge lengths ([`EdgeTweak`],
//! eq. 6–17) or, where that would stretch edges too much, of lengths and angles together
//! ([`Wire`], section 2.2; [`Closure::Auto`] chooses), optionally keeping the area and chosen
//! vertex distances ([`BlendOptions::keep_area`], [`BlendOptions::distances`], section 4),
//! walks its edges (eq. 18), and places it by an anchor point path and an angle line
//! (section 3, [`Anchor`], [`AngleLine`]).
//!
//! The data flow is *read → correspond → blend → place → write*; this crate holds the pure
//! computation (no I/O):
//!
//! * [`Ring`]: validated closed polygons; [`IntrinsicForm`]: their lengths and angles;
//! * [`Blend`]: the blend of two compatible rings (same vertex count, vertex `i` travels to
//!   vertex `i`), by the intrinsic method or by linear paths ([`Method`]); [`OpenBlend`] for
//!   open polylines (no closure needed); [`ShapeBlend`] for several contours;
//! * [`rotation_field`]: which part of each edge's change of direction is the rotation of
//!   its part (interpolated as the paper does) and which is shape change between two
//!   drawings (blended like straight paths);
//! * [`closure`]: closing the interpolated polygon; [`placement`]: anchor and angle line;
//! * `articulated` (feature `articulated`, off by default): limbs of rigid segments whose true
//!   in-betweens are known, and the benchmark built from them, for tests, benchmarks and demos.
//!
//! **Speed and reproducibility.** With the feature `simd` (on by default) an edge-tweak frame
//! runs eight edges at a time in a kernel compiled for AVX-512, AVX2 + FMA and the target's
//! baseline, picked at run time; without it, and for the frames the kernel does not take, the
//! reference path computes the frame, and the tests check that the two agree. A frame is a function of the blend and `t` alone: the same `t` gives the
//! same frame, bit for bit, whatever was computed before, alone or in a [`Blend::sequence`],
//! on one thread or several (tested). Between processors with and without FMA frames differ
//! in the last bits (well below 10⁻¹² of the shape's size).
//!
//! The example builds its keys with the `articulated` feature:
//!
//! ```
//! # #[cfg(feature = "articulated")] {
//! use shapeblend::{Blend, BlendOptions, Method, Ring};
//! use shapeblend::articulated::{Limb, Pose};
//!
//! // A two-segment arm that swings by 90° while its elbow bends by 120°.
//! let arm = Limb::new(vec![3.0, 2.5], 0.6);
//! let (pa, pb) = (Pose { base: 0.0, joints: vec![0.0] }, Pose { base: 1.5708, joints: vec![2.0944] });
//! let a = Ring::new(arm.outline(&pa))?;
//! let b = Ring::new(arm.outline(&pb))?;
//! let intrinsic = Blend::new(&a, &b, &BlendOptions::default())?.at(0.5)?;
//! let linear = Blend::new(&a, &b, &BlendOptions { method: Method::Linear, ..Default::default() })?.at(0.5)?;
//! // The true in-between is the arm with interpolated angles (here, placed at the same
//! // centroid). The intrinsic in-between matches it; linear paths make the arm wither.
//! let truth = arm.outline(&pa.lerp(&pb, 0.5));
//! let error = |p: &[kurbo::Point]| {
//!     let (c, ct) = (shapeblend::area_centroid(p), shapeblend::area_centroid(&truth));
//!     p.iter().zip(&truth).map(|(p, q)| ((*p - c) - (*q - ct)).hypot()).fold(0.0, f64::max)
//! };
//! assert!(error(&intrinsic.points) < 1e-6);
//! assert!(error(&linear.points) > 1.0);
//! # }
//! # Ok::<(), shapeblend::Error>(())
//! ```
//!
//! Tolerances are stated where they are used: [`COLLINEAR_TOL`],
//! [`closure::TOL_FRACTION`] and [`closure::RIGID_TOL`] (eq. 7), [`AXIS_TOLERANCE`], the
//! wire's [`closure::GAP_TOL`], [`closure::EXTRA_TOL`] and [`closure::STEP_TOL`], auto's
//! [`closure::AUTO_THRESHOLD`], and the size guard of open polylines, [`SIZE_GUARD`].

#![warn(missing_docs)]
#![forbid(unsafe_code)]

#[cfg(any(test, feature = "articulated"))]
pub mod articulated;
mod blend;
mod branches;
pub mod closure;
pub mod correspond;
mod easing;
mod error;
mod intrinsic;
mod key_sequence;
pub mod metrics;
mod open;
pub mod placement;
mod ring;
pub mod rotation_field;
mod shape;
mod shape_sequence;
#[cfg(test)]
mod test_rng;
mod trig;

pub use blend::{
    frame_times, Blend, BlendOptions, Frame, FrameDiagnostics, Method, Scratch, Sequence,
    AXIS_TOLERANCE,
};
pub use closure::{Closure, Constraint, EdgeTweak, Wire};
pub use easing::{Easing, StepPosition, BEZIER_TOLERANCE};
pub use error::{Error, Key, Result};
pub use intrinsic::{nearest_branch, unwrap_directions, wrap_angle, IntrinsicForm};
pub use key_sequence::KeySequence;
pub use open::{OpenBlend, Polyline, SIZE_GUARD};
pub use placement::{Anchor, AngleLine};
pub use ring::{
    area_centroid, area_moments, procrustes_rotation, procrustes_rotation_of, signed_area,
    vertex_mean, AreaMoments, Ring, COLLINEAR_TOL, DEGENERATE_AREA,
};
pub use shape::{ContourPair, Outline, ShapeBlend, ShapeFrame};
pub use shape_sequence::{ShapeSequence, Track};
