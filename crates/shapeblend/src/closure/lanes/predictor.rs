//! The area centroid of a frame alone, predicted, so that its walk can write it in place.
//!
//! Anchored at the area centroid (section 3), a frame cannot be placed before its walk has
//! summed the area moments, which would cost a third pass. But the unplaced frame's centroid
//! is an analytic function of `t`, so a Chebyshev interpolant through a few frames of a
//! reference's interval predicts it; the walk writes every vertex where the prediction puts
//! it and sums the moments that check it ([`CentroidPredictor`]).

use kurbo::Point;

use super::{LaneOutcome, LaneScratch, LaneTweak, Placing, Reference, WalkSums};

impl Reference {
    /// The [`CentroidPredictor`] for a frame placed at the area centroid near this reference
    /// of `plan`, once [`PREDICTOR_AFTER`] such frames have asked: building it costs
    /// [`PREDICTOR_NODES`] frames, which a blend asked for a frame or two should not pay.
    pub(super) fn predictor(&self, plan: &LaneTweak) -> Option<&CentroidPredictor> {
        use std::sync::atomic::Ordering::Relaxed;
        if self.predictor.get().is_none()
            && self.centroid_frames.fetch_add(1, Relaxed) < PREDICTOR_AFTER
        {
            return None;
        }
        self.predictor
            .get_or_init(|| plan.centroid_predictor(self))
            .as_ref()
    }
}

/// Frames placed at the area centroid near a reference that are computed in passes before
/// its [`CentroidPredictor`] is built.
pub(super) const PREDICTOR_AFTER: usize = 32;

/// Chebyshev nodes of a [`CentroidPredictor`].
pub(super) const PREDICTOR_NODES: usize = 16;

/// How far a frame's area centroid may lie from the predicted one, in units of the frame's
/// size `|1 − t|·Σ L_A + |t|·Σ L_B`, for the frame to keep the place it was walked at (the
/// tests' predictions are within `4·10⁻¹⁵`).
pub(super) const PREDICTOR_TOL: f64 = 3e-14;

/// The area centroid of the unplaced frames near one reference (`P_0` at the origin, real
/// units), as a function of `t` on `[t_r − h, t_r + h]`, `h = 1/(2K)`: Chebyshev
/// interpolation at [`PREDICTOR_NODES`] frames computed the ordinary way.
///
/// The centroid of the in-between is an analytic function of `t` (eq. 3–18 are: directions
/// turn, lengths interpolate, the multipliers solve a linear system, the moments are
/// polynomials in the vertices), and over a reference's interval the directions turn by at
/// most `π/2`, so a few Chebyshev terms represent it to rounding for ordinary shapes. A frame
/// placed at the area centroid then needs no pass after its walk: the walk writes each vertex
/// where the predicted centroid puts it, and sums the area moments as it goes; the frame
/// keeps that place when its own centroid lies within [`PREDICTOR_TOL`] of its size from the
/// predicted one (so its centroid is on the anchor path to that tolerance, about the
/// rounding error of computing the centroid), else it is computed again in three passes.
#[derive(Clone, Debug)]
pub(super) struct CentroidPredictor {
    /// The interval's centre and half-width.
    pub(super) mid: f64,
    pub(super) half: f64,
    /// Chebyshev coefficients of the two coordinates.
    pub(super) x: [f64; PREDICTOR_NODES],
    pub(super) y: [f64; PREDICTOR_NODES],
}

impl CentroidPredictor {
    /// The predicted centroid at `t`, or `None` outside the interval.
    pub(super) fn at(&self, t: f64) -> Option<Point> {
        let u = (t - self.mid) / self.half;
        if u.is_nan() || u.abs() > 1.0 {
            return None;
        }
        // Clenshaw's recurrence for c₀/2 + Σ c_k T_k(u).
        let clenshaw = |c: &[f64; PREDICTOR_NODES]| {
            let (mut b1, mut b2) = (0.0, 0.0);
            for &ck in c[1..].iter().rev() {
                (b1, b2) = (2.0 * u * b1 - b2 + ck, b1);
            }
            u * b1 - b2 + 0.5 * c[0]
        };
        Some(Point::new(clenshaw(&self.x), clenshaw(&self.y)))
    }
}

impl LaneTweak {
    /// How many references have built their [`CentroidPredictor`] (for tests).
    #[cfg(test)]
    pub(crate) fn predictors_built(&self) -> usize {
        let built = |r: &&Reference| r.predictor.get().is_some_and(|p| p.is_some());
        self.references.iter().filter(built).count()
    }

    /// The area centroid of the frame at `t` walked from the origin (real units), computed in
    /// passes (`scratch` sized for the plan, `points` of the vertex count); `None` when the
    /// frame is flat or not computed by the kernel.
    pub(super) fn unplaced_centroid(
        &self,
        t: f64,
        scratch: &mut LaneScratch,
        points: &mut [Point],
    ) -> Option<Point> {
        let centroid = std::cell::Cell::new(None);
        let read = |sums: &WalkSums| {
            centroid.set(sums.centroid());
            None
        };
        let outcome = self.frame_by_pass(t, scratch, points, &Placing::FromSums(read, None), None);
        matches!(outcome, LaneOutcome::Done(_))
            .then(|| centroid.get())
            .flatten()
    }

    /// The [`CentroidPredictor`] of reference `r`, from [`PREDICTOR_NODES`] frames computed
    /// in passes; `None` when some of them is flat or not computed by the kernel.
    pub(super) fn centroid_predictor(&self, r: &Reference) -> Option<CentroidPredictor> {
        let half = 0.5 / self.references.len() as f64;
        let mut scratch = LaneScratch::default();
        self.size_scratch(&mut scratch);
        let mut points = vec![Point::ZERO; self.n];
        let nodes = PREDICTOR_NODES as f64;
        let angle = |k: usize, m: usize| std::f64::consts::PI * k as f64 * (m as f64 + 0.5) / nodes;
        let mut values = [Point::ZERO; PREDICTOR_NODES];
        for (m, value) in values.iter_mut().enumerate() {
            let t = r.at + half * angle(1, m).cos();
            *value = self.unplaced_centroid(t, &mut scratch, &mut points)?;
        }
        // c_k = (2/N)·Σ_m f(cos θ_m)·cos(k·θ_m), θ_m = π(m + ½)/N.
        let coefficients = |f: fn(Point) -> f64| {
            std::array::from_fn(|k| {
                let sum: f64 = (0..PREDICTOR_NODES)
                    .map(|m| f(values[m]) * angle(k, m).cos())
                    .sum();
                2.0 * sum / nodes
            })
        };
        Some(CentroidPredictor {
            mid: r.at,
            half,
            x: coefficients(|p| p.x),
            y: coefficients(|p| p.y),
        })
    }
}
