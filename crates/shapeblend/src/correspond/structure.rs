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
//! shift 0 and the shifts near the uniform arc-length offset.

use kurbo::Point;

use crate::intrinsic::wrap_angle;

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

fn turns(ring: &[Point]) -> Vec<f64> {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let back = ring[i] - ring[(i + n - 1) % n];
            let ahead = ring[(i + 1) % n] - ring[i];
            back.cross(ahead).atan2(back.dot(ahead))
        })
        .collect()
}

fn log_lengths(ring: &[Point]) -> Vec<f64> {
    let n = ring.len();
    (0..n)
        .map(|i| (ring[(i + 1) % n] - ring[i]).hypot().ln())
        .collect()
}

/// The fraction of vertices kept by shift `s` (see the module docs).
fn kept(ta: &[f64], tb: &[f64], la: &[f64], lb: &[f64], s: usize) -> f64 {
    let n = ta.len();
    let mut ratios: Vec<f64> = (0..n).map(|i| lb[(i + s) % n] - la[i]).collect();
    let finite = ratios.iter().all(|r| r.is_finite());
    if !finite {
        return 0.0;
    }
    ratios.sort_by(f64::total_cmp);
    let rho = ratios[n / 2];
    let count = (0..n)
        .filter(|&i| {
            let j = (i + s) % n;
            wrap_angle(ta[i] - tb[j]).abs() <= ANGLE_KEPT
                && (lb[j] - la[i] - rho).abs() <= LENGTH_KEPT
        })
        .count();
    count as f64 / n as f64
}

/// The structural candidates of keys of equal vertex count, best first: shift 0 and possibly
/// one other (see the module docs); empty when the counts differ. A shift `s` means vertex `i`
/// of `a` ↔ vertex `i + s` of `b`; `b` runs the same way as `a`; `near` is a shift to try
/// when the rings are too large for every shift (e.g. the one of the arc-length offset).
pub(crate) fn structural_shifts(a: &[Point], b: &[Point], near: usize) -> Vec<usize> {
    let n = a.len();
    if n < 3 || b.len() != n {
        return Vec::new();
    }
    let (ta, tb) = (turns(a), turns(b));
    let (la, lb) = (log_lengths(a), log_lengths(b));
    let shifts: Vec<usize> = if n <= ALL_SHIFTS_UP_TO {
        (1..n).collect()
    } else {
        (0..=16)
            .map(|d| (near + n + d - 8) % n)
            .filter(|&s| s != 0)
            .collect()
    };
    let at_zero = kept(&ta, &tb, &la, &lb, 0);
    let best = shifts
        .iter()
        .map(|&s| (s, kept(&ta, &tb, &la, &lb, s)))
        .fold(None, |acc: Option<(usize, f64)>, x| match acc {
            Some(b) if b.1 >= x.1 => Some(b),
            _ => Some(x),
        });
    match best {
        Some((s, k)) if k >= SAME_STRUCTURE && k > at_zero + SHIFT_TIE => vec![0, s],
        _ => vec![0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::articulated::benchmark_cases;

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
            let (ta, tb) = (turns(&a), turns(&shifted));
            let (la, lb) = (log_lengths(&a), log_lengths(&shifted));
            assert_eq!(kept(&ta, &tb, &la, &lb, s[1]), 1.0, "{}: {s:?}", case.name);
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
