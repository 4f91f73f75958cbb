//! Keys that share points: the second key made by moving some points of the first.
//!
//! Animation tools make a key by editing the last one: a limb's points are dragged, a few
//! points are added where the outline needs more, and every other point stays exactly where
//! it was. Keys of equal vertex count keep their labelling for that reason (`structure.rs`);
//! with points added the counts differ and no labelling is given, yet the points that stayed
//! say more than any search: each is the same point of the drawing in both keys.
//!
//! The **shared points** are the vertices of A that have a vertex of B at the same place
//! (within [`SAME_POINT`] times the larger perimeter; the nearest when several are). Those
//! that lie in the same cyclic order round both rings (the longest such chain,
//! [`shared_pins`]) pin the matching when they are at least [`SHARED`] of the smaller ring's
//! vertices: the default matching (`select.rs`) then judges two more candidates
//! ([`shared_candidates`]), the runs between them matched by least work of limbs or by arc
//! length.
//!
//! Cost: `O((n_A + n_B) log n)`: a sort of B's vertices by `x`, a search per vertex of A, and
//! a longest increasing subsequence from a few starts.

use kurbo::Point;

use super::arc_map::ArcMap;
use super::ring::{cumulative_arc, perimeter};
use super::working::Keys;
use super::{correspond_least_work, CorrespondOptions, Correspondence};

/// Two vertices at most this times the larger perimeter apart are the same point.
pub(crate) const SAME_POINT: f64 = 1e-9;

/// Fraction of the smaller ring's vertices that must be shared (in order) for the shared
/// points to pin the matching.
pub(crate) const SHARED: f64 = 0.5;

/// Starts tried for the chain (evenly spaced over the shared pairs): a start off the longest
/// chain only shortens it, and one of these lies on it unless it is short.
const CHAIN_STARTS: usize = 16;

/// The shared points of rings `a` and `b` (working order: the same winding) that lie in the
/// same cyclic order round both, as `(i, j)` vertex pairs in the order of `a` — or nothing
/// when they are fewer than [`SHARED`] of the smaller ring's vertices (module docs).
pub(super) fn shared_pins(a: &[Point], b: &[Point]) -> Vec<(usize, usize)> {
    let (na, nb) = (a.len(), b.len());
    if na < 3 || nb < 3 {
        return Vec::new();
    }
    let tol = SAME_POINT * perimeter(a).max(perimeter(b));
    let pairs = same_points(a, b, tol);
    let needed = (SHARED * na.min(nb) as f64).ceil() as usize;
    if pairs.len() < needed.max(3) {
        return Vec::new();
    }
    let step = pairs.len().div_ceil(CHAIN_STARTS).max(1);
    let best = (0..pairs.len())
        .step_by(step)
        .map(|s| chain_from(&pairs, s, nb))
        .max_by_key(Vec::len)
        .unwrap_or_default();
    if best.len() < needed.max(3) {
        return Vec::new();
    }
    best
}

/// For every vertex of `a`, the nearest vertex of `b` within `tol` (each vertex of `b` kept
/// for the nearest vertex of `a` only), as `(i, j)` in the order of `a`.
fn same_points(a: &[Point], b: &[Point], tol: f64) -> Vec<(usize, usize)> {
    let mut by_x: Vec<usize> = (0..b.len()).collect();
    by_x.sort_by(|&p, &q| b[p].x.total_cmp(&b[q].x));
    let mut nearest: Vec<Option<(usize, f64)>> = vec![None; a.len()];
    let mut taken: Vec<Option<(usize, f64)>> = vec![None; b.len()];
    for (i, p) in a.iter().enumerate() {
        let from = by_x.partition_point(|&k| b[k].x < p.x - tol);
        for &j in by_x[from..].iter().take_while(|&&k| b[k].x <= p.x + tol) {
            let d = b[j].distance(*p);
            if d <= tol && nearest[i].is_none_or(|(_, e)| d < e) {
                nearest[i] = Some((j, d));
            }
        }
        if let Some((j, d)) = nearest[i] {
            if taken[j].is_none_or(|(_, e)| d < e) {
                taken[j] = Some((i, d));
            }
        }
    }
    (0..a.len())
        .filter_map(|i| {
            let (j, _) = nearest[i]?;
            (taken[j].map(|(k, _)| k) == Some(i)).then_some((i, j))
        })
        .collect()
}

/// The longest chain of `pairs` (in the order of `a`) that starts at `pairs[start]`, goes
/// once round `a` and whose vertices of `b` go round `b` in order, less than once.
fn chain_from(pairs: &[(usize, usize)], start: usize, nb: usize) -> Vec<(usize, usize)> {
    let j0 = pairs[start].1;
    // Positions of b counted from j0; every pair after the start in a's cyclic order.
    let seq: Vec<(usize, usize)> = pairs[start..]
        .iter()
        .chain(&pairs[..start])
        .copied()
        .collect();
    let key = |k: usize| (seq[k].1 + nb - j0) % nb;
    // Longest strictly increasing subsequence of the keys (patience sorting), the start kept.
    let mut tails: Vec<usize> = vec![0]; // indices into seq
    let mut before: Vec<Option<usize>> = vec![None; seq.len()];
    for (k, link) in before.iter_mut().enumerate().skip(1) {
        if key(k) == 0 {
            continue; // j0 itself again: impossible, each vertex of b is taken once
        }
        let at = tails.partition_point(|&t| key(t) < key(k));
        if at == 0 {
            continue; // would come before the start
        }
        *link = Some(tails[at - 1]);
        if at == tails.len() {
            tails.push(k);
        } else {
            tails[at] = k;
        }
    }
    let mut chain = Vec::with_capacity(tails.len());
    let mut k = tails.last().copied();
    while let Some(x) = k {
        chain.push(seq[x]);
        k = before[x];
    }
    chain.reverse();
    // Back to the order of a from its lowest index.
    chain.sort_by_key(|&(i, _)| i);
    chain
}

/// The candidates of the points both keys share ([`shared_pins`] of the working rings), none
/// when they share too few: the shared points matched to each other, and the runs between
/// them by least work of limbs (pinned there; `limbs` its options) or by proportion of arc
/// length ([`shared_map`]).
pub(super) fn shared_candidates(
    (a, b): (&[Point], &[Point]),
    keys: &Keys,
    limbs: &CorrespondOptions,
    opts: &CorrespondOptions,
) -> Vec<Correspondence> {
    let shared = shared_pins(&keys.a, &keys.b);
    if shared.is_empty() {
        return Vec::new();
    }
    let pinned = CorrespondOptions {
        pins: shared
            .iter()
            .map(|&(i, j)| (keys.index_a[i], keys.index_b[j]))
            .collect(),
        ..limbs.clone()
    };
    let along = shared_map(keys, &shared).map(|map| keys.along(&map, opts));
    correspond_least_work(a, b, &pinned)
        .ok()
        .into_iter()
        .chain(along)
        .collect()
}

/// The map between arc fractions through `pins`, the points both working rings share
/// ([`shared_pins`]), straight between them (`None` when they share too few): each shared
/// point goes onto itself, the runs between by proportion of arc length, which is exact for
/// a run moved rigidly (a limb turned), whatever points either key adds along it.
fn shared_map(keys: &Keys, pins: &[(usize, usize)]) -> Option<ArcMap> {
    let (ca, cb) = (cumulative_arc(&keys.a), cumulative_arc(&keys.b));
    let (pa, pb) = (*ca.last()?, *cb.last()?);
    let v0 = cb[pins.first()?.1] / pb;
    let knots: Vec<(f64, f64)> = pins
        .iter()
        .map(|&(i, j)| {
            let v = cb[j] / pb;
            // Unwrapped: the pins go round B once from the first.
            (ca[i] / pa, if v < v0 { v + 1.0 } else { v })
        })
        .collect();
    ArcMap::through(&knots)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(n: usize) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                Point::new(
                    (2.0 + (3.0 * t).cos()) * t.cos(),
                    (2.0 + (3.0 * t).cos()) * t.sin(),
                )
            })
            .collect()
    }

    #[test]
    fn points_that_stay_are_found_in_order_with_points_added_and_the_start_moved() {
        let a = ring(40);
        // B: A with vertices 10..15 moved, a point added after every fourth, started at 7.
        let mut b: Vec<Point> = Vec::new();
        for (k, p) in a.iter().enumerate() {
            let moved = (10..15).contains(&k);
            b.push(if moved {
                *p + kurbo::Vec2::new(0.3, 0.1)
            } else {
                *p
            });
            if k % 4 == 3 {
                b.push(p.midpoint(a[(k + 1) % 40]));
            }
        }
        b.rotate_left(7);
        let pins = shared_pins(&a, &b);
        assert_eq!(pins.len(), 35);
        for &(i, j) in &pins {
            assert_eq!(a[i], b[j]);
            assert!(!(10..15).contains(&i));
        }
        // In order round both.
        let js: Vec<usize> = pins
            .iter()
            .map(|&(_, j)| (j + b.len() - pins[0].1) % b.len())
            .collect();
        assert!(js.windows(2).all(|w| w[0] < w[1]), "{js:?}");
    }

    #[test]
    fn too_few_shared_points_pin_nothing() {
        let a = ring(40);
        let mut b: Vec<Point> = a.iter().map(|p| *p + kurbo::Vec2::new(0.0, 0.5)).collect();
        for p in b.iter_mut().take(15) {
            *p -= kurbo::Vec2::new(0.0, 0.5);
        }
        assert!(shared_pins(&a, &b).is_empty());
    }
}
