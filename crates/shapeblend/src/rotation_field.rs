//! The rotation field: which part of each edge's change of direction is a rotation.
//!
//! The paper interpolates every edge's direction, `α_i(t) = α_Ai + t·ρ_i` with
//! `ρ_i = α_Bi − α_Ai` its rotation in the interpolating frame (eq. 3, 4 and 8), and every
//! length, `L̄_i(t) = (1 − t)·L_Ai + t·L_Bi` (eq. 5). That is right where edges rotate with the
//! parts they belong to: along a forearm swinging about the elbow `ρ_i` is one angle, and the
//! forearm turns without withering. Between two **drawings** of a figure the matched edges are
//! not the same pieces of the outline: a corner of one key meets the middle of an edge of the
//! other, and `ρ_i` jumps by tens of degrees from edge to edge around the angle the part
//! really turns by. Interpolated as rotations, those jumps keep every edge at full length
//! where straight-line paths would shorten it, the in-between gains perimeter in the wrong
//! places, and the closure spreads the excess over the whole outline.
//!
//! The field separates the two. Its **rotation** `ρ̄_i` is the weighted median of `ρ` over
//! the edges within a window of arc length around edge `i` (weights: the mean of the two keys'
//! edge lengths; the window: [`BlendOptions::rotation_window`](crate::BlendOptions) times the
//! mean perimeter on either side, at most [`MAX_WINDOW_EDGES`] edges each way). A median keeps
//! steps: a part that turns by one angle, next to a part that turns by another, keeps both
//! angles up to where they meet. And an edge that turns exactly with a neighbour (within
//! [`RUN_TOLERANCE`]) belongs to a rigid run and keeps its own rotation whatever the median
//! says, so articulated keys whose parts have two edges or more blend exactly as before
//! (a lone edge that turns with no neighbour reads as shape change, like the noise). The rest,
//! `δ_i = ρ_i − ρ̄_i`, is **shape change**, and is blended as straight-line paths blend it, in
//! the frame turned by `t·ρ̄_i`:
//!
//! ```text
//! e_i(t) = R(α_Ai + t·ρ̄_i) · ((1 − t)·L_Ai + t·L_Bi·e^{iδ_i})
//! L̄_i(t) = |(1 − t)·L_Ai + t·L_Bi·e^{iδ_i}|,   α_i(t) = α_Ai + t·ρ̄_i + arg(…)
//! ```
//!
//! At `t = 0` and `t = 1` these are the keys' own lengths and directions; where `δ_i = 0` they
//! are the paper's eq. 3–5 exactly. Edges whose `|δ_i|` is at most [`SHAPE_TURN_TOLERANCE`]
//! count as pure rotation, and when every edge does, the blend is the paper's, bit for bit.
//! The closure (section 2.1 or 2.2) then closes these targets as it closes the paper's.

/// Edges each way that a window takes at most (long rings get a narrower window).
pub const MAX_WINDOW_EDGES: usize = 64;

/// A shape turn `|δ_i|` (radians) at most this counts as none: the edge rotates with the
/// field.
pub const SHAPE_TURN_TOLERANCE: f64 = 1e-9;

/// Two consecutive edges whose rotations differ by at most this (radians) turn together: a
/// run of such edges is a rigid part and keeps its rotation exactly.
pub const RUN_TOLERANCE: f64 = 1e-9;

/// Default window (either side, in mean perimeters) of the rotation field.
pub const DEFAULT_ROTATION_WINDOW: f64 = 0.06;

/// The shape turns `δ_i = ρ_i − ρ̄_i` of rotations `rho` (radians, one per edge) under the
/// weighted median over a window of `window` times the total weight on either side of each
/// edge (see the [module documentation](self)); `None` when every `|δ_i|` is at most
/// [`SHAPE_TURN_TOLERANCE`] (the field is the rotations themselves) or `window` is 0.
///
/// `weights` are the edges' lengths along the ring (positive; the window is measured in
/// them, from edge midpoint to edge midpoint). The window slides along the ring, kept sorted
/// (O(n·w) for windows of w edges); a plain version that sorts every window is the reference
/// that the tests compare it with, bit for bit.
pub(crate) fn shape_turns(rho: &[f64], weights: &[f64], window: f64) -> Option<Vec<f64>> {
    let reach = reach(rho, weights, window)?;
    let n = rho.len();
    // Edges in rigid runs keep their rotation: when every edge is in one, nothing is left
    // to compute (articulated keys, rigid motions).
    if (0..n).all(|i| in_run(rho, i)) {
        return None;
    }
    let mut sorted: Vec<Entry> = Vec::with_capacity(2 * MAX_WINDOW_EDGES + 1);
    // The window of edge i is the unrolled positions lo..=hi (edge p mod n at position p).
    let (mut lo, mut hi) = (0_isize, -1_isize);
    let entry = |p: isize| Entry::of(rho, weights, p.rem_euclid(n as isize) as usize);
    let mut delta = vec![0.0; n];
    let mut any = false;
    for i in 0..n {
        let (back, ahead) = extent(weights, i, reach);
        let (want_lo, want_hi) = (i as isize - back as isize, (i + ahead) as isize);
        if want_lo > hi || want_hi < lo {
            sorted.clear();
            (lo, hi) = (want_lo, want_lo - 1);
        }
        while hi < want_hi {
            hi += 1;
            insert(&mut sorted, entry(hi));
        }
        while hi > want_hi {
            remove(&mut sorted, entry(hi));
            hi -= 1;
        }
        while lo > want_lo {
            lo -= 1;
            insert(&mut sorted, entry(lo));
        }
        while lo < want_lo {
            remove(&mut sorted, entry(lo));
            lo += 1;
        }
        if in_run(rho, i) {
            continue;
        }
        let d = rho[i] - median_of_sorted(&sorted);
        if d.abs() > SHAPE_TURN_TOLERANCE {
            delta[i] = d;
            any = true;
        }
    }
    any.then_some(delta)
}

/// Whether edge `i` turns with a neighbour (within [`RUN_TOLERANCE`]): then it belongs to a
/// rigid run and keeps its rotation.
fn in_run(rho: &[f64], i: usize) -> bool {
    let n = rho.len();
    let near = |j: usize| (rho[i] - rho[j]).abs() <= RUN_TOLERANCE;
    near((i + n - 1) % n) || near((i + 1) % n)
}

/// One edge in a window: its rotation, its weight, and its index (which orders equal
/// rotations, so that every sum runs in one order).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Entry {
    value: f64,
    weight: f64,
    edge: usize,
}

impl Entry {
    fn of(rho: &[f64], weights: &[f64], edge: usize) -> Entry {
        Entry {
            value: rho[edge],
            weight: weights[edge],
            edge,
        }
    }
}

/// Rotation first, then edge index.
fn order(x: &Entry, y: &Entry) -> std::cmp::Ordering {
    x.value.total_cmp(&y.value).then(x.edge.cmp(&y.edge))
}

fn insert(sorted: &mut Vec<Entry>, e: Entry) {
    let k = sorted.partition_point(|x| order(x, &e).is_lt());
    sorted.insert(k, e);
}

fn remove(sorted: &mut Vec<Entry>, e: Entry) {
    let k = sorted.partition_point(|x| order(x, &e).is_lt());
    if sorted.get(k).is_some_and(|x| x.edge == e.edge) {
        sorted.remove(k);
    }
}

/// The window's reach in weight, or `None` when there is no field to compute.
fn reach(rho: &[f64], weights: &[f64], window: f64) -> Option<f64> {
    let n = rho.len();
    if window.is_nan() || window <= 0.0 || n < 3 || weights.len() != n {
        return None;
    }
    let total: f64 = weights.iter().sum();
    (total > 0.0 && total.is_finite()).then_some(window * total)
}

/// How many edges the window of edge `i` takes backwards and forwards: those whose midpoint
/// lies within `reach` of edge `i`'s, at most [`MAX_WINDOW_EDGES`] and fewer than half the
/// ring each way.
fn extent(weights: &[f64], i: usize, reach: f64) -> (usize, usize) {
    let n = weights.len();
    let side = MAX_WINDOW_EDGES.min((n - 1) / 2);
    let count = |forwards: bool| {
        let mut gap = 0.5 * weights[i];
        let mut k = 0;
        while k < side {
            let j = if forwards {
                (i + k + 1) % n
            } else {
                (i + n - k - 1) % n
            };
            if gap + 0.5 * weights[j] > reach {
                break;
            }
            gap += weights[j];
            k += 1;
        }
        k
    };
    (count(false), count(true))
}

/// The weighted median of a window sorted by [`order`]: the smallest value at which the
/// weight at or below it reaches half the window's (both sums in that order).
fn median_of_sorted(sorted: &[Entry]) -> f64 {
    let half = 0.5 * sorted.iter().map(|e| e.weight).sum::<f64>();
    let mut below = 0.0;
    for e in sorted {
        below += e.weight;
        if below >= half {
            return e.value;
        }
    }
    sorted.last().map_or(0.0, |e| e.value)
}

/// Length and direction offset of one edge's target at `t` with shape turn `delta`:
/// `(|(1 − t)·la + t·lb·e^{iδ}|, arg(…))` (see the [module documentation](self)).
#[inline]
pub(crate) fn corrected(la: f64, lb: f64, delta: f64, t: f64) -> (f64, f64) {
    let (s, c) = delta.sin_cos();
    let (x, y) = ((1.0 - t) * la + t * lb * c, t * lb * s);
    (x.hypot(y), y.atan2(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference of [`shape_turns`]: every window gathered and sorted on its own.
    fn shape_turns_reference(rho: &[f64], weights: &[f64], window: f64) -> Option<Vec<f64>> {
        let reach = reach(rho, weights, window)?;
        let n = rho.len();
        let mut delta = vec![0.0; n];
        let mut any = false;
        for i in 0..n {
            let (back, ahead) = extent(weights, i, reach);
            let mut taken: Vec<Entry> = (0..=back + ahead)
                .map(|k| Entry::of(rho, weights, (i + n - back + k) % n))
                .collect();
            taken.sort_by(order);
            if in_run(rho, i) {
                continue;
            }
            let d = rho[i] - median_of_sorted(&taken);
            if d.abs() > SHAPE_TURN_TOLERANCE {
                delta[i] = d;
                any = true;
            }
        }
        any.then_some(delta)
    }

    #[test]
    fn steps_are_kept_and_spikes_removed() {
        // Two parts turning by 0 and 1 rad, one noisy edge in each.
        let mut rho = vec![0.0; 20];
        rho.extend(vec![1.0; 20]);
        rho[5] = 0.6;
        rho[30] = 0.2;
        let w = vec![1.0; 40];
        let delta = shape_turns(&rho, &w, 0.06).unwrap();
        for (i, d) in delta.iter().enumerate() {
            let want = match i {
                5 => 0.6,
                30 => -0.8,
                _ => 0.0,
            };
            assert!((d - want).abs() < 1e-15, "edge {i}: {d}");
        }
        // A clean step: no shape turn at all.
        rho[5] = 0.0;
        rho[30] = 1.0;
        assert_eq!(shape_turns(&rho, &w, 0.06), None);
        assert_eq!(shape_turns(&rho, &w, 0.0), None);
    }

    #[test]
    fn the_corrected_target_ends_at_the_keys() {
        for delta in [0.0, 0.4, -2.9] {
            let (l0, p0) = corrected(2.0, 3.0, delta, 0.0);
            let (l1, p1) = corrected(2.0, 3.0, delta, 1.0);
            assert!((l0 - 2.0).abs() < 1e-15 && p0.abs() < 1e-15);
            assert!((l1 - 3.0).abs() < 1e-15 && (p1 - delta).abs() < 1e-15);
        }
        // Without a shape turn: eq. 5 and no offset.
        let (l, p) = corrected(2.0, 3.0, 0.0, 0.3);
        assert!((l - 2.3).abs() < 1e-15 && p == 0.0);
    }

    #[test]
    fn the_weighted_median_follows_the_weights() {
        let e = |value, weight, edge| Entry {
            value,
            weight,
            edge,
        };
        let mut p = vec![e(3.0, 1.0, 0), e(1.0, 1.0, 1), e(2.0, 5.0, 2)];
        p.sort_by(order);
        assert_eq!(median_of_sorted(&p), 2.0);
        let mut p = vec![e(3.0, 10.0, 0), e(1.0, 1.0, 1), e(2.0, 1.0, 2)];
        p.sort_by(order);
        assert_eq!(median_of_sorted(&p), 3.0);
    }

    #[test]
    fn the_sliding_window_agrees_with_the_reference() {
        // Noisy rotations on uneven edges, rings short and long (windows capped), bit for bit.
        let mut fields = 0;
        for n in [3, 4, 7, 40, 300, 1000] {
            for window in [0.01, 0.06, 0.3, 0.5] {
                let rho: Vec<f64> = (0..n)
                    .map(|i| {
                        let x = i as f64;
                        let spike = if i % 9 == 0 { 1.5 } else { 0.0 };
                        (x * 0.05).sin() + 0.4 * (x * 7.3).sin() + spike
                    })
                    .collect();
                let w: Vec<f64> = (0..n).map(|i| 1.0 + 0.9 * (i as f64 * 3.1).sin()).collect();
                let fast = shape_turns(&rho, &w, window);
                fields += usize::from(fast.is_some());
                assert_eq!(
                    fast,
                    shape_turns_reference(&rho, &w, window),
                    "n {n} window {window}"
                );
            }
        }
        // Most of them have shape turns (short rings with narrow windows have none).
        assert!(
            fields >= 16,
            "{fields} fields of 24: the test does not test"
        );
    }
}
