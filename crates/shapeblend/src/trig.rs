//! Sine and cosine for the directions of a frame, without a library call per edge.
//!
//! Every intrinsic in-between needs `(cos α_i, sin α_i)` for each of its `n` edges (eq. 18),
//! and the library `sin_cos` (two calls into libm, with branches for every range) is the
//! largest cost of a frame that calls it per edge. This is the classical fdlibm method written without branches or calls, so that the compiler can
//! run it over many edges at once:
//!
//! 1. reduce `x = k·π/2 + r`, `|r| ≤ π/4`, with `k` rounded by adding and subtracting
//!    `1.5·2⁵²` and `π/2` split into three parts (Cody–Waite), exact for `|k| < 2²⁰`;
//! 2. evaluate fdlibm's minimax polynomials `__kernel_sin` and `__kernel_cos` (degree 13 and
//!    14, error below one ulp on `|r| ≤ π/4`);
//! 3. pick and negate by the quadrant `k mod 4`, with bit operations.
//!
//! The result differs from `f64::sin_cos` by at most a few units in the last place
//! (the tests check 4·10⁻¹⁶ absolute over `|x| ≤ 10⁵`). Arguments beyond [`FAST_LIMIT`]
//! (or not finite) go through `f64::sin_cos`.

// The constants are fdlibm's, digit for digit as published.
#![allow(clippy::excessive_precision)]

/// Largest `|x|` reduced by the three-part Cody–Waite split (`|k| < 2²⁰` quarter turns).
pub(crate) const FAST_LIMIT: f64 = 1.0e6;

const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_2: f64 = 6.077_100_506_303_965_976_6e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_455_8e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;
/// `π/2` rounded to double, and the rest `π/2 − PIO2_HI` rounded (the two-part split of
/// [`sin_cos_fused`]).
#[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
const PIO2_HI: f64 = std::f64::consts::FRAC_PI_2;
#[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
const PIO2_LO: f64 = 6.123_233_995_736_766e-17;
const ROUNDER: f64 = 6_755_399_441_055_744.0; // 1.5·2⁵²

const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)` from `s = sin r`, `c = cos r` where `x = k·π/2 + r` and `q` holds `k` in
/// its low bits (two's complement): quadrant `k mod 4` gives `(s, c)`, `(c, −s)`, `(−s, −c)`,
/// `(−c, s)`, picked and negated with bit operations.
#[inline(always)]
fn by_quadrant(q: u64, s: f64, c: f64) -> (f64, f64) {
    let swap = q & 1 == 1;
    let (sv, cv) = if swap { (c, s) } else { (s, c) };
    let sin_sign = (q & 2) << 62;
    let cos_sign = (q.wrapping_add(1) & 2) << 62;
    (
        f64::from_bits(sv.to_bits() ^ sin_sign),
        f64::from_bits(cv.to_bits() ^ cos_sign),
    )
}

/// Whether `x` is within the range of [`sin_cos_reduced`] (false for NaN).
#[inline(always)]
pub(crate) fn in_fast_range(x: f64) -> bool {
    x.abs() <= FAST_LIMIT
}

/// `(sin x, cos x)` for `|x| ≤ FAST_LIMIT`, branch-free (garbage beyond; see [`sin_cos`]).
#[inline(always)]
pub(crate) fn sin_cos_reduced(x: f64) -> (f64, f64) {
    let shifted = x * FRAC_2_PI + ROUNDER;
    let k = shifted - ROUNDER;
    let q = shifted.to_bits();
    // r = x − k·π/2, the product of each part with k exact for |k| < 2²⁰.
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3 - k * PIO2_3T;
    let (s, c) = sin_cos_quarter(r);
    by_quadrant(q, s, c)
}

/// `(sin r, cos r)` for `|r| ≤ π/4` (step 2 alone: fdlibm's polynomials, below one ulp;
/// garbage beyond), branch-free.
#[inline(always)]
pub(crate) fn sin_cos_quarter(r: f64) -> (f64, f64) {
    let z = r * r;
    let s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c =
        w + (((1.0 - w) - hz) + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
    (s, c)
}

/// [`sin_cos_reduced`] with fused multiply-adds (`a·b + c` rounded once), about two thirds
/// of its instructions where the target has FMA. Only for code compiled for such targets
/// (the lane kernel of [`crate::closure::lanes`] selects it at run time): elsewhere
/// `mul_add` is a correctly rounded library call, the same result much slower.
///
/// Two simplifications that FMA makes safe: the reduction `r = x − k·π/2` needs two parts of
/// `π/2` instead of four (the first product is exact inside the FMA, and the second part's
/// own error, `|k|·7·10⁻³³`, is far below the tolerance), and the cosine is a plain Horner
/// polynomial in `z = r²` (fdlibm's extra-precision step for `1 − z/2` is dropped, at a
/// cost of at most one ulp). The tests check it against the library like the others.
#[inline(always)]
#[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
pub(crate) fn sin_cos_fused(x: f64) -> (f64, f64) {
    let shifted = x.mul_add(FRAC_2_PI, ROUNDER);
    let k = shifted - ROUNDER;
    let q = shifted.to_bits();
    let r = (-k).mul_add(PIO2_LO, (-k).mul_add(PIO2_HI, x));
    let (s, c) = sin_cos_quarter_fused(r);
    by_quadrant(q, s, c)
}

/// [`sin_cos_quarter`] with fused multiply-adds and the plain Horner cosine of
/// [`sin_cos_fused`] (for targets with FMA only, as that is).
#[inline(always)]
#[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
pub(crate) fn sin_cos_quarter_fused(r: f64) -> (f64, f64) {
    let z = r * r;
    let ps = z.mul_add(
        z.mul_add(z.mul_add(z.mul_add(z.mul_add(S6, S5), S4), S3), S2),
        S1,
    );
    let s = (r * z).mul_add(ps, r);
    let pc = z.mul_add(
        z.mul_add(z.mul_add(z.mul_add(z.mul_add(C6, C5), C4), C3), C2),
        C1,
    );
    let c = z.mul_add(z.mul_add(pc, -0.5), 1.0);
    (s, c)
}

/// `(sin x, cos x)` to within a few ulps of `f64::sin_cos`.
#[cfg_attr(not(test), allow(dead_code))]
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    let fast = sin_cos_reduced(x);
    if in_fast_range(x) {
        fast
    } else {
        x.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_library_to_a_few_ulps() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0.0_f64;
        for k in 0..200_000 {
            let span = [1.0, 10.0, 1e3, 1e5][k % 4];
            let x = span * (2.0 * next() - 1.0);
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            worst = worst.max((s - es).abs()).max((c - ec).abs());
            let (s, c) = sin_cos_fused(x);
            worst = worst.max((s - es).abs()).max((c - ec).abs());
        }
        assert!(worst <= 4e-16, "{worst:e}");
        // The polynomials alone, within their quarter turn.
        let mut worst = 0.0_f64;
        for k in 0..20_000 {
            let r = std::f64::consts::FRAC_PI_4 * (2.0 * next() - 1.0) * [1.0, 1e-3][k % 2];
            let (es, ec) = r.sin_cos();
            for (s, c) in [sin_cos_quarter(r), sin_cos_quarter_fused(r)] {
                worst = worst.max((s - es).abs()).max((c - ec).abs());
            }
        }
        assert!(worst <= 2.3e-16, "{worst:e}");
        // Quadrant boundaries, signs and exact points.
        for (x, s, c) in [
            (0.0, 0.0, 1.0),
            (std::f64::consts::FRAC_PI_2, 1.0, 0.0),
            (std::f64::consts::PI, 0.0, -1.0),
            (-std::f64::consts::FRAC_PI_2, -1.0, 0.0),
            (3.0 * std::f64::consts::FRAC_PI_2, -1.0, 0.0),
        ] {
            let (fs, fc) = sin_cos(x);
            assert!((fs - s).abs() < 1e-15 && (fc - c).abs() < 1e-15, "{x}");
        }
        // Beyond the fast range, and non-finite arguments, as the library.
        for x in [2e6, -3.5e12, f64::NAN, f64::INFINITY] {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            assert!(s.to_bits() == es.to_bits() && c.to_bits() == ec.to_bits());
        }
    }
}
