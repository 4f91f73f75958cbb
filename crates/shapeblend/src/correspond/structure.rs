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

/// The structural candidates of keys of equal vertex count, best first: shift 0 and possibly
/// one other (see the module docs); empty when the counts differ. A shift `s` means vertex `i`
/// of `a` ↔ vertex `i + s` of `b`; `b` runs the same way as `a`; `near` is a shift to try
/// when the rings are too large for every shift (e.g. the one of the arc-length offset).
pub(crate) fn structural_shifts(a: &[Point], b: &[Point], near: usize) -> Vec<usize> {
    let n = a.len();
    if n < 3 || b.len() != n {
        return Vec::new();
    }
    let (pa, pb) = (Profile::of(a), Profile::of(b));
    let shifts: Vec<usize> = if n <= ALL_SHIFTS_UP_TO {
        (1..n).collect()
    } else {
        (0..=16)
            .map(|d| (near + n + d - 8) % n)
            .filter(|&s| s != 0)
            .collect()
    };
    let at_zero = kept(&pa, &pb, 0);
    let best = shifts.iter().map(|&s| (s, kept(&pa, &pb, s))).fold(
        None,
        |acc: Option<(usize, f64)>, x| match acc {
            Some(b) if b.1 >= x.1 => Some(b),
            _ => Some(x),
        },
    );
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
