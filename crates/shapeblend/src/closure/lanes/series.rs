//! The sums of step 1 near a reference time, as power series in `t − t_r`.
//!
//! Near `t_r` every direction is its reference direction turned by `e^{i(t − t_r)(ρ_i + σ)}`,
//! so the closure's sums (eq. 10–14) are power series in `t − t_r` whose coefficients depend
//! on the keys alone: summed once, they give every frame's sums in a few hundred operations,
//! and the frame's first pass need only turn the directions ([`SumSeries`]).

use multiversion::multiversion;
use multiversion::target::target_cfg_f;

use super::{madd, DirectionSums, LaneTweak, LANES};

/// Terms kept of the series of `Σ L̄_i·d_i` in `X = R·(t − t_r)`, `|X| ≤ π/4`: the first term
/// left out is below `(π/4)¹⁸/18! = 2·10⁻¹⁸` of the sum of the terms' sizes.
pub(super) const SERIES_TERMS: usize = 18;

/// Terms kept of the series of `Σ (u_i·d_i)²` in `2X`, `|2X| ≤ π/2`: the first left out is
/// below `(π/2)²³/23! = 1.3·10⁻¹⁸` of the sum of the terms' sizes.
pub(super) const SQUARE_SERIES_TERMS: usize = 23;

/// Lane sums of one complex coefficient: real parts, imaginary parts.
pub(super) type LaneComplex = [[f64; LANES]; 2];

/// The sums of step 1 (eq. 10–14, per lane) of every frame near one reference `t_r`, as power
/// series in `X = R·(t − t_r)` with `R = max |ρ_i + σ|`.
///
/// A frame near the reference turns each direction by `e^{i(t − t_r)(ρ_i + σ)}`, so with
/// `z_i = u_i·d_i(t_r)` (the reference's direction, see the [module docs](self)) and
/// `q_i = (ρ_i + σ)/R ∈ [−1, 1]`:
///
/// ```text
/// Σ L̄_i/u_i · u_i d_i(t)  =  Σ_k (A_k + t·B_k)·(iX)^k,   A_k = Σ_i (L_Ai/u_i)·z_i·q_i^k/k!,
///                                                        B_k = Σ_i ((L_Bi − L_Ai)/u_i)·z_i·q_i^k/k!
/// Σ (u_i d_i(t))²         =  Σ_k W_k·(2iX)^k,           W_k = Σ_i z_i²·q_i^k/k!
/// ```
///
/// (complex numbers for vectors), and eq. 10–12 follow from `(u d)² = u²(cos 2α + i sin 2α)`:
/// `E = (Σu² + Re)/2`, `G = (Σu² − Re)/2`, `F = Im/2`; eq. 13–14 are the first sum. The
/// coefficients are summed by the first frame that uses the reference (about 25 vector
/// operations an edge, once); then a frame evaluates them
/// (Horner, about 170 vector operations whatever the ring's size) instead of summing over
/// the edges, and its first pass only turns the directions. The series are truncated where
/// the terms left out are below `2·10⁻¹⁸` of the sum of the terms' sizes (see
/// [`SERIES_TERMS`]); the sums agree with the pass's to `10⁻¹⁴` of `Σ u_i²` and
/// `Σ |L̄_i|` (tested). Only for a ring whose edges are nearly all parallel, where `EG − F²`
/// is tiny against `(E + G)²`, can that change the multipliers noticeably:
/// [`LaneTweak::finish`] then sees the lanes fail to meet (by more than `10⁻¹²` of the
/// frame's size) and the pass sums them.
#[derive(Clone, Debug)]
pub(super) struct SumSeries {
    /// `R`, or 1 when no edge turns.
    pub(super) rate: f64,
    /// `Σ u_i²` per lane: `E_j + G_j` at every `t`.
    pub(super) weight: [f64; LANES],
    /// `A_k`.
    pub(super) la: [LaneComplex; SERIES_TERMS],
    /// `B_k`.
    pub(super) dl: [LaneComplex; SERIES_TERMS],
    /// `W_k`.
    pub(super) square: [LaneComplex; SQUARE_SERIES_TERMS],
}

impl SumSeries {
    /// The series of a reference whose directions (times `u_i`) are `c`, `s`, for the edges
    /// of `plan` (rows of `LANES`; `R = plan.max_rate`): [`series_terms`].
    pub(super) fn new(plan: &LaneTweak, c: &[f64], s: &[f64]) -> SumSeries {
        let rate = if plan.max_rate > 0.0 {
            plan.max_rate
        } else {
            1.0
        };
        let rows = (c, s, &plan.rot[..], &plan.u[..]);
        series_terms(rows, (&plan.la, &plan.dl), rate)
    }

    /// The lane sums of step 1 at `t`, `dt = t − t_r` from the reference (`|R·dt| ≤ π/4`):
    /// [`series_sums`].
    pub(super) fn sums(&self, t: f64, dt: f64) -> DirectionSums {
        series_sums(self, (t, dt))
    }
}

lane_kernel! {
    /// The lane sums of step 1 at `(t, dt)` from `series` (Horner's rule in `i·R·dt` and
    /// `2i·R·dt`, eight lanes at a time).
    fn series_sums(series: &SumSeries, at: (f64, f64)) -> DirectionSums = series_sums_body::<FMA>;
}

/// The body of [`series_sums`], with or without fused multiply-adds.
#[inline(always)]
fn series_sums_body<const FMA: bool>(series: &SumSeries, (t, dt): (f64, f64)) -> DirectionSums {
    let x = series.rate * dt;
    // Σ_k (A_k + t·B_k)(i·x)^k: p ← (A_k + t·B_k) + i·x·p, from the last term.
    let (mut gx, mut gy) = ([0.0; LANES], [0.0; LANES]);
    for (a, b) in series.la.iter().zip(&series.dl).rev() {
        for j in 0..LANES {
            let re = madd::<FMA>(t, b[0][j], a[0][j]);
            let im = madd::<FMA>(t, b[1][j], a[1][j]);
            (gx[j], gy[j]) = (madd::<FMA>(-x, gy[j], re), madd::<FMA>(x, gx[j], im));
        }
    }
    // Σ_k W_k (2i·x)^k.
    let y = 2.0 * x;
    let (mut sr, mut si) = ([0.0; LANES], [0.0; LANES]);
    for w in series.square.iter().rev() {
        for j in 0..LANES {
            (sr[j], si[j]) = (
                madd::<FMA>(-y, si[j], w[0][j]),
                madd::<FMA>(y, sr[j], w[1][j]),
            );
        }
    }
    let mut sums = DirectionSums::new();
    for j in 0..LANES {
        // (u·d)² = u²·(cos 2α + i sin 2α): eq. 10–12.
        sums.e[j] = 0.5 * (series.weight[j] + sr[j]);
        sums.g[j] = 0.5 * (series.weight[j] - sr[j]);
        sums.f[j] = 0.5 * si[j];
    }
    sums.gx = gx;
    sums.gy = gy;
    sums
}

lane_kernel! {
    /// The [`SumSeries`] in `X = rate·(t − t_r)` of the rows `(c, s, ρ + σ, u)` of a
    /// reference's directions and `(la, dl)`: row by row, eight lanes at a time (about 25
    /// vector operations an edge).
    fn series_terms(
        rows: (&[f64], &[f64], &[f64], &[f64]),
        lengths: (&[f64], &[f64]),
        rate: f64,
    ) -> SumSeries = series_terms_body::<FMA>;
}

/// The body of [`series_terms`], with or without fused multiply-adds.
#[inline(always)]
fn series_terms_body<const FMA: bool>(
    (c, s, rot, u): (&[f64], &[f64], &[f64], &[f64]),
    (la, dl): (&[f64], &[f64]),
    rate: f64,
) -> SumSeries {
    // 1/(k + 1), so that z·q^k/k! is a product, term by term.
    let inverse: [f64; SQUARE_SERIES_TERMS] = std::array::from_fn(|k| 1.0 / (k + 1) as f64);
    let chunks = |a| <[f64]>::as_chunks::<LANES>(a).0;
    let (c, s, rot, u, la, dl) = (
        chunks(c),
        chunks(s),
        chunks(rot),
        chunks(u),
        chunks(la),
        chunks(dl),
    );
    // Fixed-size accumulators, which the compiler keeps apart and vectorises.
    let zero = [[0.0; LANES]; 2];
    let mut weight = [0.0; LANES];
    let (mut acc_la, mut acc_dl) = ([zero; SERIES_TERMS], [zero; SERIES_TERMS]);
    let mut acc_square = [zero; SQUARE_SERIES_TERMS];
    let rows = c.iter().zip(s).zip(rot).zip(u).zip(la).zip(dl);
    for (((((c, s), rot), u), la), dl) in rows {
        let q: [f64; LANES] = std::array::from_fn(|j| rot[j] / rate);
        for j in 0..LANES {
            weight[j] = madd::<FMA>(u[j], u[j], weight[j]);
        }
        // z·q^k/k!, k = 0, 1, …
        let (mut pr, mut pi) = (*c, *s);
        for k in 0..SERIES_TERMS {
            for j in 0..LANES {
                acc_la[k][0][j] = madd::<FMA>(la[j], pr[j], acc_la[k][0][j]);
                acc_la[k][1][j] = madd::<FMA>(la[j], pi[j], acc_la[k][1][j]);
                acc_dl[k][0][j] = madd::<FMA>(dl[j], pr[j], acc_dl[k][0][j]);
                acc_dl[k][1][j] = madd::<FMA>(dl[j], pi[j], acc_dl[k][1][j]);
                let f = q[j] * inverse[k];
                (pr[j], pi[j]) = (pr[j] * f, pi[j] * f);
            }
        }
        // z²·q^k/k!.
        let mut pr: [f64; LANES] = std::array::from_fn(|j| madd::<FMA>(c[j], c[j], -(s[j] * s[j])));
        let mut pi: [f64; LANES] = std::array::from_fn(|j| 2.0 * c[j] * s[j]);
        for (k, w) in acc_square.iter_mut().enumerate() {
            for j in 0..LANES {
                w[0][j] += pr[j];
                w[1][j] += pi[j];
                let f = q[j] * inverse[k];
                (pr[j], pi[j]) = (pr[j] * f, pi[j] * f);
            }
        }
    }
    SumSeries {
        rate,
        weight,
        la: acc_la,
        dl: acc_dl,
        square: acc_square,
    }
}
