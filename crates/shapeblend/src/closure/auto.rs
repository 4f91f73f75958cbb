//! The automatic choice between the edge tweak and the wire (section 2.2: "some simple
//! examples can be found where the edge lengths may change more than is desirable … This can
//! be detected by checking the values of `S_i`").
//!
//! [`Closure::Auto`](super::Closure::Auto) decides once per blend (so that consecutive frames
//! do not jump between two closures). At the probe times [`AUTO_PROBES`] it closes with the
//! [`EdgeTweak`](super::EdgeTweak) (cheap, closed form) and measures how far each tweaked
//! length `L_i = L̄_i + S_i` leaves the range spanned by the keys:
//!
//! ```text
//! excess_i = max(0, L_i − max(L_Ai, L_Bi), min(L_Ai, L_Bi) − L_i) / L̄_i
//! ```
//!
//! The tweak is *excessive* when some `excess_i` exceeds [`AUTO_THRESHOLD`] or some tweaked
//! length is not positive; then every frame is closed by the [`Wire`](super::Wire), with
//! bending weight [`DEFAULT_BEND_WEIGHT`] unless the options say otherwise.
//!
//! The tweak *balloons* when, for keys of one orientation (whose interpolated area stays away
//! from zero), a probe's closed polygon has an area outside [`AUTO_AREA_RANGE`] × the
//! interpolated area `(1 − t)·A_A + t·A_B`. Two different drawings matched as well as they can
//! be do that: a bust and a standing figure, whose interpolated lengths and angles close into
//! a polygon twice as fat as either key. Then every frame is closed by the wire *keeping the
//! interpolated area* (as `keep_area` asks), which changes lengths and angles as little as
//! that allows. This is decided before the excess.
//!
//! If the wire does not converge for a frame, that frame keeps the edge tweak's answer and its
//! diagnostics say so.
//!
//! # Why the excess and not `|S_i| / L̄_i`
//!
//! A length that the truth changes a lot — the inner side of a sharply bending joint — gets
//! a large relative tweak, and there the edge tweak is right: for a limb with one joint it
//! reproduces the true in-between to rounding error. A side of a rigid-segment limb moves
//! monotonically between its key lengths as the joint angle does, so a closed length
//! *outside* the keys' range is the sign that the edge tweak is forcing the closure. The
//! threshold and the bending weight were chosen on random articulated limbs
//! (`examples/auto_tune.rs`) and the articulated benchmark; the figures are in
//! `BENCHMARKS.md` (*Closure: the automatic choice*).

/// Largest excess `excess_i` (see the module documentation) that auto accepts.
pub const AUTO_THRESHOLD: f64 = 0.1;

/// Default `bend_weight` of the wire (see [`Wire`](super::Wire)): with it a turn and a
/// stretch are charged by the displacement they cause (how it was chosen: `BENCHMARKS.md`,
/// *Closure: the automatic choice*).
pub const DEFAULT_BEND_WEIGHT: f64 = 1.0;

/// Blend parameters at which auto probes the edge tweak.
pub const AUTO_PROBES: [f64; 3] = [0.25, 0.5, 0.75];

/// A probe's area outside this range times the interpolated area makes auto keep the area
/// with the wire (the same range as the correspondence's area guard,
/// [`crate::correspond::AREA_GUARD`]).
pub const AUTO_AREA_RANGE: (f64, f64) = crate::correspond::AREA_GUARD;

/// What the policy decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AutoChoice {
    /// The tweak is acceptable.
    KeepEdgeTweak,
    /// The tweak is excessive: use the wire.
    UseWire,
    /// The tweak balloons (or shrivels): use the wire, keeping the interpolated area.
    KeepArea,
}

/// Largest `excess_i` of closed lengths `lengths` against key lengths `la`, `lb` and
/// interpolated lengths `lbar` (all of one length; infinite for a non-positive `lbar`).
///
/// ```
/// use shapeblend::closure::auto::excess;
/// // Keys 1 and 2, interpolated 1.5; a tweaked 2.3 leaves the range by 0.3 = 0.2 × 1.5.
/// assert!((excess(&[1.0], &[2.0], &[1.5], &[2.3]) - 0.2).abs() < 1e-12);
/// assert_eq!(excess(&[1.0], &[2.0], &[1.5], &[1.9]), 0.0);
/// ```
pub fn excess(la: &[f64], lb: &[f64], lbar: &[f64], lengths: &[f64]) -> f64 {
    let mut worst = 0.0_f64;
    for (((&a, &b), &m), &l) in la.iter().zip(lb).zip(lbar).zip(lengths) {
        let out = (l - a.max(b)).max(a.min(b) - l).max(0.0);
        let e = if m > 0.0 { out / m } else { f64::INFINITY };
        if e.is_nan() || e > worst {
            worst = if e.is_nan() { f64::INFINITY } else { e };
        }
    }
    worst
}

/// The policy: [`AutoChoice::UseWire`] when `excess` exceeds `threshold` (or is not a
/// number) or some tweaked length is not positive.
///
/// ```
/// use shapeblend::closure::auto::choose;
/// use shapeblend::closure::AutoChoice;
/// assert_eq!(choose(0.05, 0, 0.1), AutoChoice::KeepEdgeTweak);
/// assert_eq!(choose(0.2, 0, 0.1), AutoChoice::UseWire);
/// assert_eq!(choose(0.0, 1, 0.1), AutoChoice::UseWire);
/// ```
pub fn choose(excess: f64, non_positive: usize, threshold: f64) -> AutoChoice {
    if non_positive > 0 || excess.is_nan() || excess > threshold {
        AutoChoice::UseWire
    } else {
        AutoChoice::KeepEdgeTweak
    }
}
