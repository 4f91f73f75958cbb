//! The work of each step of the dynamic programme, precomputed per vertex of both keys.
//!
//! A cell `(i, j)` of the grid pairs vertex `i` of key A with vertex `j` of key B. Leaving a cell
//! takes one of three steps, and the step pays for what it settles:
//!
//! * [`Step::Diagonal`]: edge `i → i+1` of A maps to edge `j → j+1` of B. Stretching work of the
//!   two lengths; bending work of corner `i` of A becoming corner `j` of B.
//! * [`Step::AlongA`]: edge `i → i+1` of A collapses onto vertex `j` of B. Stretching work of that
//!   edge to length zero; corner `i` of A blends to a straight angle (B is "inside an edge").
//! * [`Step::AlongB`]: the mirror image.
//!
//! Each vertex of each key is left exactly once along a path, so every corner is charged exactly
//! once, at the step that leaves it. Because the bending charge depends only on the step leaving a
//! cell, the programme needs no per-step state (the notes' "(cell, incoming step)" state is
//! folded into the cell that the step leaves).
//!
//! The bending analysis of the notes follows the edge vectors along a *linear* blend, which is
//! not invariant under rotating one key: a copy turned by 120° would look like it folds. So B's
//! edge vectors are first turned by the rotation that best aligns B onto A (from
//! [`super::guess`]); lengths are scaled by the [`LengthUnit`]. The work is then invariant under
//! similarity transforms of either key.

use kurbo::{Point, Vec2};

use super::ring::{edge_lengths, perimeter};
use super::work::{divided, largest_coordinate, needs_rescale, Corner, LengthUnit, WorkParams};

/// One step on the correspondence grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Step {
    /// Both keys advance by one edge.
    Diagonal,
    /// Key A advances, key B stays at its vertex.
    AlongA,
    /// Key B advances, key A stays at its vertex.
    AlongB,
}

impl Step {
    /// How far the step moves in `(A, B)`.
    pub(crate) fn delta(self) -> (usize, usize) {
        match self {
            Step::Diagonal => (1, 1),
            Step::AlongA => (1, 0),
            Step::AlongB => (0, 1),
        }
    }
}

/// Per-vertex data of one key, scaled to the work's length unit.
struct KeyData {
    lengths: Vec<f64>,
    corners: Vec<Corner>,
    straighten: Vec<f64>,
    /// The (capped) work of collapsing each edge onto a vertex of the other key.
    collapse: Vec<f64>,
}

/// The edge vectors `k → k+1` of `ring`, scaled by `scale` and turned by `rotation` radians.
fn edge_vectors(ring: &[Point], scale: f64, rotation: f64) -> Vec<Vec2> {
    let n = ring.len();
    let (sin, cos) = rotation.sin_cos();
    (0..n)
        .map(|k| {
            let e = (ring[(k + 1) % n] - ring[k]) * scale;
            Vec2::new(cos * e.x - sin * e.y, sin * e.x + cos * e.y)
        })
        .collect()
}

impl KeyData {
    /// `edges` from [`edge_vectors`]; the corners are made of them divided by `bend_div`.
    fn new(
        ring: &[Point],
        scale: f64,
        edges: &[Vec2],
        bend_div: f64,
        params: &WorkParams,
        cap: f64,
    ) -> KeyData {
        let n = ring.len();
        let bend = |k: usize| {
            if bend_div == 1.0 {
                edges[k]
            } else {
                divided(edges[k], bend_div)
            }
        };
        let corners: Vec<Corner> = (0..n)
            .map(|k| Corner::new(bend((k + n - 1) % n), bend(k)))
            .collect();
        let straighten: Vec<f64> = corners
            .iter()
            .map(|c| params.straighten_work(c.angle))
            .collect();
        let lengths: Vec<f64> = edge_lengths(ring).iter().map(|l| l * scale).collect();
        let collapse = lengths
            .iter()
            .zip(&straighten)
            .map(|(&l, &s)| (params.stretch_work(l, 0.0) + s).min(cap))
            .collect();
        KeyData {
            lengths,
            corners,
            straighten,
            collapse,
        }
    }
}

/// The step costs of one pair of rings.
///
/// The programmes add step costs along paths of at most `m + n` steps, so [`step`](Self::step)
/// caps each cost at `f64::MAX / (2·(m + n + 2))` (a NaN counts as the cap): no sum overflows,
/// so every region that connects its ends has a path (huge constants or exponents, or lengths
/// in input units, once made every path infinite and the search fail), and the least-work path
/// is the true one whenever its work is below the cap. [`exact`](Self::exact) is the uncapped
/// cost, for the reported work, which may then overflow
/// ([`CorrespondError::WorkOverflow`](super::CorrespondError::WorkOverflow)).
pub(crate) struct StepCosts {
    params: WorkParams,
    rotation_b: f64,
    a: KeyData,
    b: KeyData,
    cap: f64,
}

impl StepCosts {
    /// Precomputes the per-vertex data of rings `a` and `b` (both valid, same orientation),
    /// with B turned by `rotation_b` radians.
    pub(crate) fn new(a: &[Point], b: &[Point], rotation_b: f64, params: &WorkParams) -> StepCosts {
        let (sa, sb) = match params.length_unit {
            LengthUnit::Input => (1.0, 1.0),
            LengthUnit::MeanEdge => {
                let target = 0.5 * (a.len() + b.len()) as f64;
                (target / perimeter(a), target / perimeter(b))
            }
        };
        let cap = f64::MAX / (2 * (a.len() + b.len() + 2)) as f64;
        let (ea, eb) = (edge_vectors(a, sa, 0.0), edge_vectors(b, sb, rotation_b));
        // Only lengths in input units can be this large or small; bending is then measured on
        // the vectors of both keys divided alike, which changes no angle (see `angle_travel`).
        let largest = largest_coordinate(&ea).max(largest_coordinate(&eb));
        let bend_div = if needs_rescale(largest) { largest } else { 1.0 };
        StepCosts {
            params: *params,
            rotation_b,
            a: KeyData::new(a, sa, &ea, bend_div, params, cap),
            b: KeyData::new(b, sb, &eb, bend_div, params, cap),
            cap,
        }
    }

    /// The costs of other rings (subsampled ones) with the same constants and rotation.
    pub(crate) fn for_rings(&self, a: &[Point], b: &[Point]) -> StepCosts {
        StepCosts::new(a, b, self.rotation_b, &self.params)
    }

    /// Vertex count of key A.
    pub(crate) fn m(&self) -> usize {
        self.a.lengths.len()
    }

    /// Vertex count of key B.
    pub(crate) fn n(&self) -> usize {
        self.b.lengths.len()
    }

    /// The work of `step` leaving cell `(i, j)`, with `i < m` and `j < n`, capped (see the
    /// type's docs): what the programmes add up.
    #[inline]
    pub(crate) fn step(&self, step: Step, i: usize, j: usize) -> f64 {
        match step {
            // `f64::min` returns the cap for a NaN.
            Step::Diagonal => self.diagonal(i, j).min(self.cap),
            Step::AlongA => self.a.collapse[i],
            Step::AlongB => self.b.collapse[j],
        }
    }

    /// The work of `step` leaving cell `(i, j)`, uncapped.
    #[inline]
    pub(crate) fn exact(&self, step: Step, i: usize, j: usize) -> f64 {
        let p = &self.params;
        match step {
            Step::Diagonal => self.diagonal(i, j),
            Step::AlongA => p.stretch_work(self.a.lengths[i], 0.0) + self.a.straighten[i],
            Step::AlongB => p.stretch_work(0.0, self.b.lengths[j]) + self.b.straighten[j],
        }
    }

    #[inline]
    fn diagonal(&self, i: usize, j: usize) -> f64 {
        let p = &self.params;
        p.stretch_work(self.a.lengths[i], self.b.lengths[j])
            + p.corner_work_moderate(&self.a.corners[i], &self.b.corners[j])
    }
}
