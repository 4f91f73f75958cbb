//! A first guess of the starting pair: the cyclic shift that best aligns the two rings as curves.
//!
//! Both rings are resampled at `K` points evenly spaced in arc length, centred on their mean and
//! scaled to unit RMS radius. Written as complex numbers `a_k`, `b_k`, the misfit of shift `s`
//! after the best rotation about the centre is `2 − 2·|Σ_k conj(a_k)·b_(k+s)|` (orthogonal
//! Procrustes), so the best shifts maximise that modulus. But nearly round contours (a font's
//! counters) fit about equally well at every shift once rotation is free; so when the best fit
//! *without* rotation, `max_s Re Σ conj(a_k)·b_(k+s)`, is within 0.1% of the best free fit, the
//! keys are taken as upright: the unrotated fit's best shifts come first among the candidates
//! and B is not turned before bending is measured. This ignores position, size and
//! rotation, costs `O(K²)` (independent of the vertex counts beyond resampling), and is usually
//! within a few vertices of the least-work start; the band and the local search do the rest.
//! The rotation of the best shift also serves to turn B onto A before the bending work is
//! evaluated (see [`super::costs`]).

use kurbo::{Point, Vec2};

use super::ring::arc_samples;

/// Other candidates must score at least this fraction of the best one (near-symmetric shapes).
const CLOSE_SCORE: f64 = 0.9;

/// Keys count as upright (not rotated) when the best unrotated fit reaches this fraction of the
/// best fit with free rotation.
const UPRIGHT_FIT: f64 = 0.999;

/// Number of arc-length samples per ring.
const SAMPLES: usize = 256;

fn normalized_samples(ring: &[Point]) -> Vec<Vec2> {
    let pts: Vec<Vec2> = arc_samples(ring, SAMPLES)
        .into_iter()
        .map(Point::to_vec2)
        .collect();
    let mean = pts.iter().fold(Vec2::ZERO, |s, p| s + *p) / SAMPLES as f64;
    let rms = (pts.iter().map(|p| (*p - mean).hypot2()).sum::<f64>() / SAMPLES as f64).sqrt();
    let scale = if rms > 0.0 { 1.0 / rms } else { 1.0 };
    pts.iter().map(|p| (*p - mean) * scale).collect()
}

/// A candidate alignment of B onto A.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Alignment {
    /// A's arc 0 goes to B's arc `shift · perimeter`.
    pub(crate) shift: f64,
    /// B is A turned by this angle (radians) about the centres, for this shift.
    pub(crate) rotation: f64,
}

/// Up to `count` candidate alignments, best first: the distinct local optima over the shifts
/// that score within [`CLOSE_SCORE`] of the best — for upright keys first those of the
/// unrotated fit, then those of the free one.
pub(crate) fn candidate_shifts(a: &[Point], b: &[Point], count: usize) -> Vec<Alignment> {
    let sa = normalized_samples(a);
    let sb = normalized_samples(b);
    let sums: Vec<(f64, f64)> = (0..SAMPLES)
        .map(|s| {
            let (mut re, mut im) = (0.0, 0.0);
            for k in 0..SAMPLES {
                let (p, q) = (sa[k], sb[(k + s) % SAMPLES]);
                re += p.dot(q);
                im += p.cross(q);
            }
            (re, im)
        })
        .collect();
    // Fit of each shift with the best rotation, and without rotating.
    let free: Vec<f64> = sums.iter().map(|(re, im)| re.hypot(*im)).collect();
    let fixed: Vec<f64> = sums.iter().map(|(re, _)| *re).collect();
    let best = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    let upright = best(&fixed) >= UPRIGHT_FIT * best(&free);
    let mut chosen: Vec<usize> = Vec::new();
    if upright {
        chosen = local_optima(&fixed, count.div_ceil(2), &[]);
    }
    let more = local_optima(&free, count - chosen.len().min(count), &chosen);
    chosen.extend(more);
    chosen.truncate(count);
    chosen
        .into_iter()
        .map(|s| Alignment {
            shift: s as f64 / SAMPLES as f64,
            rotation: if upright {
                0.0
            } else {
                sums[s].1.atan2(sums[s].0)
            },
        })
        .collect()
}

/// Up to `count` distinct local maxima of the cyclic `score`, best first, at least `SAMPLES/16`
/// apart from each other and from `taken`, each within [`CLOSE_SCORE`] of the best.
fn local_optima(score: &[f64], count: usize, taken: &[usize]) -> Vec<usize> {
    let mut peaks: Vec<usize> = (0..SAMPLES)
        .filter(|&s| {
            let l = score[(s + SAMPLES - 1) % SAMPLES];
            let r = score[(s + 1) % SAMPLES];
            score[s] >= l && score[s] >= r
        })
        .collect();
    peaks.sort_by(|x, y| score[*y].total_cmp(&score[*x]));
    let top = peaks.first().map_or(0.0, |&s| score[s]);
    let min_gap = SAMPLES / 16;
    let mut chosen: Vec<usize> = Vec::new();
    for s in peaks {
        if chosen.len() >= count || score[s] < CLOSE_SCORE * top {
            break;
        }
        let far = taken.iter().chain(&chosen).all(|&c| {
            let d = s.abs_diff(c);
            d.min(SAMPLES - d) >= min_gap
        });
        if far {
            chosen.push(s);
        }
    }
    chosen
}

/// The rotation of B onto A when vertex 0 goes to vertex 0 (index correspondence).
pub(crate) fn rotation_at_zero_shift(a: &[Point], b: &[Point]) -> f64 {
    let (sa, sb) = (normalized_samples(a), normalized_samples(b));
    let (re, im) = sa.iter().zip(&sb).fold((0.0, 0.0), |(re, im), (p, q)| {
        (re + p.dot(*q), im + p.cross(*q))
    });
    im.atan2(re)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::correspond::ring::cumulative_arc;

    #[test]
    fn recovers_the_shift_of_a_rotated_copy() {
        // An irregular ring and a rotated, scaled copy starting a quarter of the way round.
        let a: Vec<Point> = (0..64)
            .map(|k| {
                let t = k as f64 / 64.0 * std::f64::consts::TAU;
                let r = 1.0 + 0.3 * (3.0 * t).sin() + 0.1 * (5.0 * t).cos();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect();
        let rot = kurbo::Affine::rotate(0.8) * kurbo::Affine::scale(2.5);
        let b: Vec<Point> = (0..64).map(|k| rot * a[(k + 16) % 64]).collect();
        let shifts = candidate_shifts(&a, &b, 3);
        // A's vertex 0 is B's vertex 48, at 48/64 of B's perimeter (up to the resampling).
        let cum = cumulative_arc(&b);
        let expect = cum[48] / cum[64];
        assert!(
            (shifts[0].shift - expect).abs() < 2.0 / SAMPLES as f64,
            "{shifts:?} vs {expect}"
        );
        assert!((shifts[0].rotation - 0.8).abs() < 0.05, "{shifts:?}");
        // Index alignment of the unshifted copy.
        let c: Vec<Point> = a.iter().map(|p| rot * *p).collect();
        assert!((rotation_at_zero_shift(&a, &c) - 0.8).abs() < 1e-9);
    }
}
