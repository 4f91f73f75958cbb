//! Keys of the same structure: vertex `i` of one is vertex `i + s` of the other.
//!
//! Animation tools make a second key by moving the points of the first, and articulated
//! figures keep their vertex layout when a limb turns: the keys then have equal vertex counts
//! and vertex `i` *is* the same point of the character in both. No search can do better than
//! keeping that, and a search that knows nothing of it may do worse (least work spreads an
//! elbow's bend over inserted vertices, or matches a nearly symmetric limb end to end).
//!
//! A vertex is **kept** by the shift `s` when its turning angle and the length of the edge
//! after it agree with vertex `i + s` of B: `|θ_A(i) − θ_B(i+s)| ≤` [`ANGLE_KEPT`] and
//! `|ln(L_A(i)/L_B(i+s)) − ρ| ≤` [`LENGTH_KEPT`], `ρ` the median log ratio of the lengths
//! (so a uniformly scaled key keeps every vertex). Keys of equal vertex count get the
//! *structural candidates* of [`structural_shifts`]: the given labelling (shift 0), and the
//! best other shift when it keeps at least [`SAME_STRUCTURE`] of the vertices and more than
//! [`SHIFT_TIE`] above shift 0 (a key whose path was restarted elsewhere). Whether one of them
//! is kept is decided by their in-betweens (`select.rs`): near a joint a pose change moves
//! miter points, so the fraction kept alone cannot tell a turned limb from a new drawing.
//!
//! Cost: `O(n²)` over every shift up to [`ALL_SHIFTS_UP_TO`] vertices, beyond that only the
//! shift 0 and the shifts near the uniform arc-length offset. Most shifts are ruled out by
//! [`kept_bound`], an upper bound on the kept count in `O(n)` without the median (issue 14's
//! speed budget); only the shifts it cannot rule out get the exact count, so the candidates
//! are those of the plain search over every shift (`structural_shifts_reference` in the tests).

use kurbo::Point;

use super::ring::edge_lengths;
use crate::intrinsic::wrap_angle;
use crate::metrics::turning_angles;

/// Largest difference of turning angles (radians) of a kept vertex.
pub(crate) const ANGLE_KEPT: f64 = 0.05;

/// Largest difference of log edge lengths (after the median ratio) of a kept vertex.
pub(crate) const LENGTH_KEPT: f64 = 0.05;

/// Fraction of kept vertices above which the keys have the same structure.
pub(crate) const SAME_STRUCTURE: f64 = 0.6;

/// Shifts keeping within this fraction of the best count as tied.
pub(crate) const SHIFT_TIE: f64 = 0.05;

/// Up to this many vertices every shift is tried.
pub(crate) const ALL_SHIFTS_UP_TO: usize = 4096;

/// What the kept test compares: each vertex's turning angle (eq. 1) and the log length of the
/// edge after it.
struct Profile {
    turn: Vec<f64>,
    log_length: Vec<f64>,
}

impl Profile {
    fn of(ring: &[Point]) -> Profile {
        Profile {
            turn: turning_angles(ring),
            log_length: edge_lengths(ring).into_iter().map(f64::ln).collect(),
        }
    }
}

/// The fraction of vertices kept by shift `s` (see the module docs).
fn kept(a: &Profile, b: &Profile, s: usize) -> f64 {
    let (ta, tb, la, lb) = (&a.turn, &b.turn, &a.log_length, &b.log_length);
    let n = ta.len();
    let mut ratios: Vec<f64> = (0..n).map(|i| lb[(i + s) % n] - la[i]).collect();
    let finite = ratios.iter().all(|r| r.is_finite());
    if !finite {
        return 0.0;
    }
    // The median ratio: the element a full sort would put at n / 2, in linear time.
    let (_, &mut rho, _) = ratios.select_nth_unstable_by(n / 2, f64::total_cmp);
    let count = (0..n)
        .filter(|&i| {
            let j = (i + s) % n;
            wrap_angle(ta[i] - tb[j]).abs() <= ANGLE_KEPT
                && (lb[j] - la[i] - rho).abs() <= LENGTH_KEPT
        })
        .count();
    count as f64 / n as f64
}

/// Slack (radians) of the angle test in [`kept_bound`]: far above the rounding of
/// [`wrap_angle`] (about `1e-15`), far below [`ANGLE_KEPT`].
const BOUND_SLACK: f64 = 1e-9;

/// Width of the bins of log length ratios in [`kept_bound`]: more than `2·`[`LENGTH_KEPT`], so
/// the ratios of the vertices kept around any median fall into two adjacent bins. A power of
/// two, so that the bin of a ratio is an exact multiplication.
const RATIO_BIN: f64 = 0.125;

/// The log length ratios `lb(j) − la(i)` lie in `[base, base + span]`; their bins, when there
/// are few enough of them (at most `4·n + 16`) to be cleared for every shift.
struct RatioBins {
    base: f64,
    counts: Vec<u32>,
}

impl RatioBins {
    fn new(a: &Profile, b: &Profile) -> Option<RatioBins> {
        let (la, lb) = (&a.log_length, &b.log_length);
        let lo = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let base = lo(lb) - hi(la);
        let span = hi(lb) - lo(la) - base;
        let bins = (span / RATIO_BIN).ceil() + 3.0;
        let limit = (4 * la.len() + 16) as f64;
        (base.is_finite() && bins.is_finite() && bins <= limit).then(|| RatioBins {
            base,
            counts: vec![0; bins as usize],
        })
    }
}

/// An upper bound on the number of vertices that shift `s` keeps ([`kept`] times `n`), in
/// `O(n)` and without the median: the vertices whose angles may agree (a test looser than
/// [`ANGLE_KEPT`] by [`BOUND_SLACK`], without [`wrap_angle`]'s remainder), and of those, when
/// `bins` is given, the most whose log length ratios fall into two adjacent bins of
/// [`RATIO_BIN`] — every vertex kept has its ratio within [`LENGTH_KEPT`] of the median `ρ`,
/// an interval of width `2·LENGTH_KEPT < RATIO_BIN` that meets at most two adjacent bins
/// (the bin index `⌊(r − base) / RATIO_BIN⌋` is monotone in `r` under rounding).
fn kept_bound(a: &Profile, b: &Profile, s: usize, bins: Option<&mut RatioBins>) -> usize {
    let (ta, tb) = (&a.turn, &b.turn);
    let n = ta.len();
    // |wrap(d)| ≤ ANGLE_KEPT only if |d| ≤ ANGLE_KEPT or |d| ≥ 2π − ANGLE_KEPT (up to
    // rounding); NaN counts as may-agree.
    let (near, far) = (
        ANGLE_KEPT + BOUND_SLACK,
        std::f64::consts::TAU - ANGLE_KEPT - BOUND_SLACK,
    );
    let may_agree = |x: f64, y: f64| {
        let d = (x - y).abs();
        !(d > near && d < far)
    };
    let s = s % n.max(1);
    let Some(bins) = bins else {
        // Vertex i meets vertex i + s of B: the two runs of B without the wrap.
        let count = |xs: &[f64], ys: &[f64]| {
            xs.iter()
                .zip(ys)
                .filter(|&(&x, &y)| may_agree(x, y))
                .count()
        };
        return count(&ta[..n - s], &tb[s..]) + count(&ta[n - s..], &tb[..s]);
    };
    let (la, lb) = (&a.log_length, &b.log_length);
    bins.counts.fill(0);
    let last = bins.counts.len() - 1;
    let scale = 1.0 / RATIO_BIN;
    for i in 0..n {
        let j = if i + s >= n { i + s - n } else { i + s };
        if may_agree(ta[i], tb[j]) {
            // `as usize` saturates (and takes NaN to 0): still monotone.
            let k = (((lb[j] - la[i]) - bins.base) * scale) as usize;
            bins.counts[k.min(last)] += 1;
        }
    }
    bins.counts
        .windows(2)
        .map(|w| (w[0] + w[1]) as usize)
        .max()
        .unwrap_or(n)
}

/// The shifts other than 0 that [`structural_shifts`] compares.
fn shifts_to_try(n: usize, near: usize) -> Vec<usize> {
    if n <= ALL_SHIFTS_UP_TO {
        (1..n).collect()
    } else {
        (0..=16)
            .map(|d| (near + n + d - 8) % n)
            .filter(|&s| s != 0)
            .collect()
    }
}

/// Whether a shift keeping the fraction `k` of the vertices is offered beside shift 0, which
/// keeps `at_zero`.
fn offered(k: f64, at_zero: f64) -> bool {
    k >= SAME_STRUCTURE && k > at_zero + SHIFT_TIE
}

/// The structural candidates of keys of equal vertex count, best first: shift 0 and possibly
/// one other (see the module docs); empty when the counts differ. A shift `s` means vertex `i`
/// of `a` ↔ vertex `i + s` of `b`; `b` runs the same way as `a`; `near` is a shift to try
/// when the rings are too large for every shift (e.g. the one of the arc-length offset).
///
/// The other shift is the first of those that keep the most vertices, if it is [`offered`]. So
/// only shifts that could be offered and could beat the best so far need their exact count:
/// the others are skipped on [`kept_bound`] (a bound `b` gives `b / n ≥ kept`, as the same
/// division of a smaller count cannot give more).
pub(crate) fn structural_shifts(a: &[Point], b: &[Point], near: usize) -> Vec<usize> {
    let n = a.len();
    if n < 3 || b.len() != n {
        return Vec::new();
    }
    let (pa, pb) = (Profile::of(a), Profile::of(b));
    let at_zero = kept(&pa, &pb, 0);
    let mut bins = RatioBins::new(&pa, &pb);
    let mut best: Option<(usize, f64)> = None;
    for s in shifts_to_try(n, near) {
        let could = |bound: usize| {
            let k = bound as f64 / n as f64;
            offered(k, at_zero) && best.is_none_or(|(_, b)| k > b)
        };
        if !could(kept_bound(&pa, &pb, s, None)) || !could(kept_bound(&pa, &pb, s, bins.as_mut())) {
            continue;
        }
        let k = kept(&pa, &pb, s);
        if offered(k, at_zero) && best.is_none_or(|(_, b)| k > b) {
            best = Some((s, k));
        }
    }
    match best {
        Some((s, _)) => vec![0, s],
        None => vec![0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::articulated::benchmark_cases;
    use crate::test_rng::uniform;

    /// The plain search: every shift's exact count, the first of the best kept if offered.
    fn structural_shifts_reference(a: &[Point], b: &[Point], near: usize) -> Vec<usize> {
        let n = a.len();
        if n < 3 || b.len() != n {
            return Vec::new();
        }
        let (pa, pb) = (Profile::of(a), Profile::of(b));
        let at_zero = kept(&pa, &pb, 0);
        let best = shifts_to_try(n, near)
            .into_iter()
            .map(|s| (s, kept(&pa, &pb, s)))
            .fold(None, |acc: Option<(usize, f64)>, x| match acc {
                Some(b) if b.1 >= x.1 => Some(b),
                _ => Some(x),
            });
        match best {
            Some((s, k)) if offered(k, at_zero) => vec![0, s],
            _ => vec![0],
        }
    }

    /// A blob of `n` vertices, jittered along and across the outline.
    fn jittered(n: usize, seed: u64, along: f64, across: f64) -> Vec<Point> {
        let mut rnd = uniform(seed);
        (0..n)
            .map(|k| {
                let t = (k as f64 + along * (rnd() - 0.5)) / n as f64 * std::f64::consts::TAU;
                let r = 1.0 + 0.3 * (3.0 * t).sin() + 0.1 * (5.0 * t).cos() + across * rnd();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    #[test]
    fn the_bound_is_never_below_the_count() {
        for seed in 0..20 {
            let n = 20 + seed as usize * 7;
            let a = jittered(n, seed, 0.3, 0.002 * seed as f64);
            let b = jittered(n, seed + 99, 0.3 * (seed % 3) as f64, 0.001);
            let (pa, pb) = (Profile::of(&a), Profile::of(&b));
            let mut bins = RatioBins::new(&pa, &pb);
            assert!(bins.is_some());
            for s in 0..n {
                let count = kept(&pa, &pb, s) * n as f64;
                assert!(kept_bound(&pa, &pb, s, None) as f64 >= count.round());
                assert!(kept_bound(&pa, &pb, s, bins.as_mut()) as f64 >= count.round());
            }
        }
    }

    #[test]
    fn the_pruned_search_equals_the_plain_one() {
        let mut pairs: Vec<(Vec<Point>, Vec<Point>)> = Vec::new();
        for case in benchmark_cases() {
            let a = case.key_a();
            let n = a.len();
            let m = kurbo::Affine::rotate(0.3) * kurbo::Affine::scale(2.0);
            for k in [0, 1, n / 3, n / 2] {
                let shifted: Vec<Point> = (0..n).map(|i| m * a[(i + k) % n]).collect();
                pairs.push((a.clone(), shifted));
            }
            pairs.push((a.clone(), case.key_b()));
        }
        for seed in 0..30 {
            let n = 12 + seed as usize * 11;
            let (along, across) = (0.5 * (seed % 4) as f64, 0.0005 * (seed % 5) as f64);
            let a = jittered(n, seed, along, across);
            // Restarted, perturbed copies and other drawings.
            let k = (seed as usize * 5) % n;
            let b: Vec<Point> = (0..n)
                .map(|i| a[(i + k) % n] + kurbo::Vec2::new(0.0, 1e-3 * (seed % 2) as f64))
                .collect();
            pairs.push((a.clone(), b));
            pairs.push((a.clone(), jittered(n, seed + 7, along, across)));
            // A regular polygon: every shift keeps every vertex.
            let regular: Vec<Point> = (0..n)
                .map(|i| {
                    let t = i as f64 / n as f64 * std::f64::consts::TAU;
                    Point::new(t.cos(), t.sin())
                })
                .collect();
            pairs.push((regular.clone(), regular));
            // A repeated vertex: a zero-length edge (no finite log length).
            let mut d = a.clone();
            d[1] = d[0];
            pairs.push((d, a));
        }
        // Beyond ALL_SHIFTS_UP_TO: only the shifts near `near`.
        let big = jittered(ALL_SHIFTS_UP_TO + 300, 5, 0.2, 0.0);
        let n = big.len();
        let restarted: Vec<Point> = (0..n).map(|i| big[(i + 77) % n]).collect();
        pairs.push((big.clone(), restarted));
        let mut offers = [0, 0];
        for (a, b) in &pairs {
            for near in [0, a.len() / 2, a.len().saturating_sub(77)] {
                let fast = structural_shifts(a, b, near);
                assert_eq!(
                    fast,
                    structural_shifts_reference(a, b, near),
                    "{} vertices, near {near}",
                    a.len()
                );
                offers[fast.len() - 1] += 1;
            }
        }
        // Both outcomes occur.
        assert!(offers[0] > 0 && offers[1] > 0, "{offers:?}");
    }

    #[test]
    fn a_restarted_copy_offers_its_shift() {
        for case in benchmark_cases() {
            let a = case.key_a();
            let n = a.len();
            let k = n / 3;
            let m = kurbo::Affine::rotate(0.3) * kurbo::Affine::scale(2.0);
            let shifted: Vec<Point> = (0..n).map(|i| m * a[(i + k) % n]).collect();
            // Vertex i of A is vertex i − k of the restarted copy.
            let s = structural_shifts(&a, &shifted, 0);
            assert_eq!((s.len(), s[0]), (2, 0), "{}", case.name);
            // n − k, or a shift that a symmetric limb cannot tell from it.
            let (pa, pb) = (Profile::of(&a), Profile::of(&shifted));
            assert_eq!(kept(&pa, &pb, s[1]), 1.0, "{}: {s:?}", case.name);
            assert_eq!(structural_shifts(&a, &a, 0), vec![0], "{}", case.name);
        }
    }

    #[test]
    fn other_drawings_offer_only_the_labelling_and_other_counts_nothing() {
        let blob = |n: usize, w: f64| -> Vec<Point> {
            (0..n)
                .map(|k| {
                    let t = k as f64 / n as f64 * std::f64::consts::TAU;
                    let r = 1.0 + 0.3 * (w * t).cos();
                    Point::new(r * t.cos(), r * t.sin())
                })
                .collect()
        };
        assert_eq!(
            structural_shifts(&blob(40, 3.0), &blob(40, 5.0), 0),
            vec![0]
        );
        assert!(structural_shifts(&blob(40, 3.0), &blob(41, 3.0), 0).is_empty());
    }
}
