//! Edge tweaking (section 2.1): close the polygon by the least weighted change of lengths.
//!
//! With the angles fixed, write each length as the interpolated length plus a tweak (eq. 6):
//!
//! ```text
//! L_i = (1 − t)·L_Ai + t·L_Bi + S_i = L̄_i + S_i
//! ```
//!
//! and choose the tweaks `S_i` that minimise `f = Σ S_i² / L_ABi²` subject to closure,
//! `Σ (L̄_i + S_i)·(cos α_i, sin α_i) = 0`. The weights follow eq. 7,
//! `L_ABi = max(|L_Ai − L_Bi|, L_tol)` with `L_tol = 10⁻⁴ · max_i |L_Ai − L_Bi|`: an edge that
//! has the same length in both keys keeps (nearly) that length in every in-between.
//!
//! Setting the gradient of the Lagrangian `Φ = f + λ₁φ₁ + λ₂φ₂` to zero gives
//! `S_i = −½·L_ABi²·(λ₁ cos α_i + λ₂ sin α_i)` (eq. 17), and substituting into the two closure
//! equations the 2 × 2 system (eq. 9)
//!
//! ```text
//! E λ₁ + F λ₂ = U,    F λ₁ + G λ₂ = V,
//! E = Σ L_ABi² cos² α_i,  F = Σ L_ABi² sin α_i cos α_i,  G = Σ L_ABi² sin² α_i   (eq. 10–12)
//! U = 2 Σ L̄_i cos α_i,    V = 2 Σ L̄_i sin α_i                                    (eq. 13–14)
//! ```
//!
//! solved by Cramer's rule (eq. 15–16) when `EG − F² ≠ 0`.
//!
//! Two rules beyond the paper, both documented constants:
//!
//! * **Rigid motions.** When every `|L_Ai − L_Bi|` is zero, eq. 7 has no scale; all weights are
//!   then equal. Differences at rounding level (≤ [`RIGID_TOL`] × the mean key length) count
//!   as zero, so a rigidly moved key is not weighted by noise.
//! * **Singularity.** The system is singular when all edge directions are parallel; we refuse
//!   when `EG − F² ≤ 10⁻¹⁴·(E + G)²`.

use kurbo::Vec2;

/// Fraction of the largest length difference used as `L_tol` (eq. 7).
pub const TOL_FRACTION: f64 = 1e-4;

/// Length differences up to this fraction of the mean key edge length count as zero.
pub const RIGID_TOL: f64 = 1e-12;

/// The edge-tweak closure of one pair of keys: the weights `L_ABi²` of eq. 7, computed once.
///
/// ```
/// use shapeblend::EdgeTweak;
/// use kurbo::Vec2;
/// // A unit square whose bottom edge is too long by 0.5; only edges 0 and 2 differ between
/// // the keys, so they take (almost) all of the correction.
/// let tweak = EdgeTweak::new(&[1.0, 1.0, 1.0, 1.0], &[2.0, 1.0, 2.0, 1.0]);
/// let dirs = [Vec2::new(1., 0.), Vec2::new(0., 1.), Vec2::new(-1., 0.), Vec2::new(0., -1.)];
/// let mut out = [0.0; 4];
/// let report = tweak.close(&[1.5, 1.0, 1.0, 1.0], &dirs, &mut out).unwrap();
/// assert!((report.gap.x - 0.5).abs() < 1e-12);
/// assert!((out[0] - 1.25).abs() < 1e-12 && (out[2] - 1.25).abs() < 1e-12);
/// assert!((out[1] - 1.0).abs() < 1e-6);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeTweak {
    weights: Vec<f64>,
    /// `1 / max_i L_ABi²`: [`EdgeTweak::close`] works with the weights divided by their
    /// largest, which leaves the minimiser unchanged (the objective is only scaled) but keeps
    /// `E, F, G` and `EG − F²` of order one whatever the size of the shape; with raw `L_ABi²`
    /// the determinant (∝ size⁴) overflows for shapes larger than about 1e77 and underflows
    /// for shapes smaller than about 1e−77, and valid rings were refused as "all edges
    /// parallel".
    inv_max_weight: f64,
}

/// The solution of eq. 9: the multipliers of eq. 15–16 and the gap they close.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Multipliers {
    l1: f64,
    l2: f64,
    gap: Vec2,
}

impl Multipliers {
    /// Eq. 13–16 from the sums of eq. 10–12 (with the scaled weights) and the gap
    /// `Σ L̄_i·(cos α_i, sin α_i)`, or `None` when the system is singular
    /// (`EG − F² ≤ 10⁻¹⁴·(E + G)²`).
    pub(crate) fn solve(e: f64, f: f64, g: f64, gap: Vec2) -> Option<Multipliers> {
        let (u, v) = (2.0 * gap.x, 2.0 * gap.y); // eq. 13–14
        let det = e * g - f * f;
        if det.is_nan() || det <= 1e-14 * (e + g) * (e + g) {
            return None;
        }
        Some(Multipliers {
            l1: (u * g - f * v) / det, // eq. 15
            l2: (e * v - f * u) / det, // eq. 16
            gap,
        })
    }

    /// The closure gap `Σ L̄_i·(cos α_i, sin α_i)`.
    pub(crate) fn gap(&self) -> Vec2 {
        self.gap
    }

    /// `(λ₁, λ₂)` of eq. 15–16.
    #[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
    pub(crate) fn lambdas(&self) -> (f64, f64) {
        (self.l1, self.l2)
    }
}

/// What one closure did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TweakReport {
    /// Closure gap before the tweak: `Σ L̄_i·(cos α_i, sin α_i)`.
    pub gap: Vec2,
    /// Largest relative tweak `max |S_i| / L̄_i`.
    pub max_relative: f64,
    /// Number of tweaked lengths that are not positive.
    pub non_positive: usize,
    /// The first edge whose tweaked length is not positive.
    pub first_non_positive: Option<usize>,
}

impl TweakReport {
    /// Account for edge `i`, tweaked by `s` from `l` to `out`.
    #[inline(always)]
    pub(crate) fn track(&mut self, i: usize, s: f64, l: f64, out: f64) {
        // Divide only when the ratio may be a new maximum (a division per edge is a large
        // part of the cost of a frame).
        if s.abs() > self.max_relative * l.abs() {
            let rel = s.abs() / l.abs();
            if rel > self.max_relative {
                self.max_relative = rel;
            }
        }
        if out.is_nan() || out <= 0.0 {
            self.non_positive += 1;
            self.first_non_positive.get_or_insert(i);
        }
    }
}

impl EdgeTweak {
    /// Weights from the key lengths (eq. 7, with the rigid-motion rule above).
    ///
    /// `la` and `lb` must have the same length.
    pub fn new(la: &[f64], lb: &[f64]) -> EdgeTweak {
        debug_assert_eq!(la.len(), lb.len());
        let n = la.len().max(1) as f64;
        let mean = la.iter().chain(lb).sum::<f64>() / (2.0 * n);
        let max_diff = la
            .iter()
            .zip(lb)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0_f64, f64::max);
        let weights = if max_diff <= RIGID_TOL * mean {
            vec![1.0; la.len()]
        } else {
            let tol = TOL_FRACTION * max_diff; // L_tol, eq. 7
            la.iter()
                .zip(lb)
                .map(|(a, b)| {
                    let w = (a - b).abs().max(tol); // L_ABi, eq. 7
                    w * w
                })
                .collect()
        };
        let max_weight = weights.iter().copied().fold(0.0_f64, f64::max);
        let inv_max_weight = if max_weight > 0.0 && max_weight.is_finite() {
            1.0 / max_weight
        } else {
            1.0
        };
        EdgeTweak {
            weights,
            inv_max_weight,
        }
    }

    /// The weights `L_ABi²`.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Close a polygon with interpolated lengths `lbar` and unit edge directions `dirs`,
    /// writing `L_i = L̄_i + S_i` into `lengths`. Returns `None` when the system of eq. 9 is
    /// singular (all directions parallel).
    pub fn close(&self, lbar: &[f64], dirs: &[Vec2], lengths: &mut [f64]) -> Option<TweakReport> {
        let m = self.multipliers(lbar, dirs)?;
        let mut report = TweakReport {
            gap: m.gap,
            ..TweakReport::default()
        };
        for (i, (((&w, &l), d), out)) in self
            .weights
            .iter()
            .zip(lbar)
            .zip(dirs)
            .zip(lengths.iter_mut())
            .enumerate()
        {
            let s = self.tweak(w, *d, &m);
            *out = l + s;
            report.track(i, s, l, *out);
        }
        Some(report)
    }

    /// Eq. 9–16: the closure gap and the multipliers `λ₁`, `λ₂`, or `None` when the system is
    /// singular. [`EdgeTweak::close`] is this, then [`EdgeTweak::tweak`] for every edge.
    pub(crate) fn multipliers(&self, lbar: &[f64], dirs: &[Vec2]) -> Option<Multipliers> {
        let (mut e, mut f, mut g, mut gap) = (0.0, 0.0, 0.0, Vec2::ZERO);
        let k = self.inv_max_weight;
        for ((&w, &l), d) in self.weights.iter().zip(lbar).zip(dirs) {
            let w = w * k; // scaled weights, same minimiser (see `inv_max_weight`)
            e += w * d.x * d.x; // eq. 10
            f += w * d.x * d.y; // eq. 11
            g += w * d.y * d.y; // eq. 12
            gap += l * *d;
        }
        Multipliers::solve(e, f, g, gap)
    }

    /// The weights divided by their largest (see `inv_max_weight`): the `w_i` of
    /// [`EdgeTweak::tweak`] as it uses them.
    #[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
    pub(crate) fn scaled_weights(&self) -> impl Iterator<Item = f64> + '_ {
        let k = self.inv_max_weight;
        self.weights.iter().map(move |w| w * k)
    }

    /// Eq. 17: the tweak `S_i` of an edge of weight `w` (an entry of
    /// [`EdgeTweak::weights`]) and direction `d`.
    #[inline(always)]
    pub(crate) fn tweak(&self, w: f64, d: Vec2, m: &Multipliers) -> f64 {
        -0.5 * (w * self.inv_max_weight) * (m.l1 * d.x + m.l2 * d.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigid_keys_get_equal_weights() {
        let t = EdgeTweak::new(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0 + 1e-15]);
        assert_eq!(t.weights(), &[1.0, 1.0, 1.0]);
        let t = EdgeTweak::new(&[1.0, 2.0, 3.0], &[1.0, 2.5, 3.0]);
        assert_eq!(t.weights()[1], 0.25);
        assert!((t.weights()[0] - (0.5e-4f64).powi(2)).abs() < 1e-24);
    }

    #[test]
    fn closure_is_scale_invariant() {
        // Regression: with raw weights L_AB² the determinant EG − F² (∝ size⁴) overflowed
        // (underflowed) for shapes of size ≳ 1e77 (≲ 1e−77) and closure was refused.
        let dirs = [
            Vec2::new(1., 0.),
            Vec2::new(0., 1.),
            Vec2::new(-1., 0.),
            Vec2::new(0., -1.),
        ];
        let mut unit = [0.0; 4];
        EdgeTweak::new(&[1.0, 1.0, 1.0, 1.0], &[2.0, 1.0, 2.0, 1.5])
            .close(&[1.5, 1.0, 1.0, 1.25], &dirs, &mut unit)
            .unwrap();
        for s in [1e-120, 1e120] {
            let scaled = |v: [f64; 4]| v.map(|x| x * s);
            let mut out = [0.0; 4];
            EdgeTweak::new(&scaled([1.0; 4]), &scaled([2.0, 1.0, 2.0, 1.5]))
                .close(&scaled([1.5, 1.0, 1.0, 1.25]), &dirs, &mut out)
                .unwrap();
            for (o, u) in out.iter().zip(unit) {
                assert!((o / s - u).abs() < 1e-12, "{s:e}: {out:?} vs {unit:?}");
            }
        }
    }

    #[test]
    fn parallel_edges_are_singular() {
        let t = EdgeTweak::new(&[1.0, 1.0], &[2.0, 1.0]);
        let dirs = [Vec2::new(1.0, 0.0), Vec2::new(-1.0, 0.0)];
        assert!(t.close(&[1.5, 1.0], &dirs, &mut [0.0; 2]).is_none());
    }
}
