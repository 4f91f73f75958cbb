//! One in-between and what its computation says about it.

use super::*;

/// What happened while computing one in-between.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameDiagnostics {
    /// Length of the closure gap before closing, `|Σ L̄_i·(cos α_i, sin α_i)|`.
    pub closure_gap: f64,
    /// The closure that produced the frame (`None` for linear blends); never
    /// [`Closure::Auto`]: auto reports its choice.
    pub closure: Option<Closure>,
    /// Newton steps of the wire (0 for the edge tweak, which is closed-form).
    pub iterations: usize,
    /// Largest relative length change `max |L_i − L̄_i| / L̄_i` (for the edge tweak,
    /// `max |S_i| / L̄_i`).
    pub max_relative_tweak: f64,
    /// Largest length change `max |L_i − L̄_i|`.
    pub max_length_change: f64,
    /// Largest turning-angle change made by the wire, radians (0 for the edge tweak).
    pub max_angle_change: f64,
    /// [`Closure::Auto`] chose the wire but it did not converge, so the frame is the edge
    /// tweak's.
    pub wire_failed: bool,
    /// Number of edges whose closed length is not positive (the in-between folds there).
    pub non_positive_edges: usize,
    /// The first such edge.
    pub first_non_positive_edge: Option<usize>,
    /// Rotation applied by the placement, in radians.
    pub rotation: f64,
}

impl FrameDiagnostics {
    /// A one-line warning when a closed length is not positive, or when auto wanted the
    /// wire and could not have it.
    pub fn warning(&self) -> Option<String> {
        let fold = self.first_non_positive_edge.map(|e| {
            format!(
                "{} tweaked edge length(s) are not positive (first: edge {e}); the in-between folds there",
                self.non_positive_edges
            )
        });
        match (fold, self.wire_failed) {
            (Some(f), true) => Some(format!(
                "{f}; the wire closure did not converge, so the edge tweak was kept"
            )),
            (Some(f), false) => Some(f),
            (None, true) => Some(
                "the edge tweak changes lengths too much, but the wire closure did not converge; the edge tweak was kept"
                    .to_string(),
            ),
            (None, false) => None,
        }
    }
}

/// One in-between.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Blend parameter.
    pub t: f64,
    /// Vertices (same count and order as the keys).
    pub points: Vec<Point>,
    /// Diagnostics (all zero for linear blends).
    pub diagnostics: FrameDiagnostics,
}
