//! One correspondence for a whole sequence of keys.

use kurbo::Point;

use super::compatible::Origin;
use super::ring::{cumulative_arc, signed_area};
use super::{correspond, CorrespondError, CorrespondOptions};

/// Matches `N ≥ 2` rings so that vertex `i` of every output ring is one point of the character:
/// the rings returned have equal vertex counts, and the first starts at vertex 0 of `keys[0]`.
///
/// Consecutive keys are matched ([`correspond`] of key `k − 1` and key `k`, with `opts`), so
/// each segment of the sequence is matched as a two-key blend of its keys would be. Every
/// matching keeps every vertex of both rings and adds points on their edges; the chain carries
/// them along: the points that matching `k` adds on key `k − 1` are added to the structure so
/// far (to each earlier ring on the segment between the partners of the two points around it,
/// at the same fraction of arc length along key `k − 1`), and ring `k` puts each point of the
/// structure where matching `k` sends that place of key `k − 1`. Places closer than 10⁻¹² of
/// the perimeter merge. Keys that wind the other way than the first are reversed first. Two
/// keys give [`correspond`]'s rings, from vertex 0 of the first.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::{correspond_keys, CorrespondOptions};
/// let square = |s: f64, n: usize| -> Vec<Point> {
///     (0..4 * n).map(|k| {
///         let (side, f) = (k / n, (k % n) as f64 / n as f64);
///         match side { 0 => Point::new(f * s, 0.), 1 => Point::new(s, f * s), 2 => Point::new(s - f * s, s), _ => Point::new(0., s - f * s) }
///     }).collect()
/// };
/// let keys = [square(1.0, 1), square(2.0, 2), square(3.0, 3)];
/// let rings = correspond_keys(&keys, &CorrespondOptions::default()).unwrap();
/// assert!(rings.iter().all(|r| r.len() == rings[0].len()));
/// assert_eq!(rings[0][0], Point::new(0., 0.));
/// ```
pub fn correspond_keys(
    keys: &[Vec<Point>],
    opts: &CorrespondOptions,
) -> Result<Vec<Vec<Point>>, CorrespondError> {
    let Some(first) = keys.first() else {
        return Ok(Vec::new());
    };
    // One winding for all (a reversed key would run its places backwards).
    let sign = signed_area(first).signum();
    let keys: Vec<Vec<Point>> = keys
        .iter()
        .map(|k| {
            let mut k = k.clone();
            if signed_area(&k).signum() * sign < 0.0 {
                k.reverse();
            }
            k
        })
        .collect();
    let first = &keys[0];
    let mut rings = vec![first.clone()];
    // The places of the structure's points along the last key, increasing from the first.
    let mut places: Vec<f64> = cumulative_arc(first)[..first.len()].to_vec();
    for k in 1..keys.len() {
        let (prev, key) = (&keys[k - 1], &keys[k]);
        let (cum_a, cum_b) = (cumulative_arc(prev), cumulative_arc(key));
        let (per_a, per_b) = (cum_a[prev.len()], cum_b[key.len()]);
        let c = correspond(prev, key, opts)?;
        let eps = 1e-12 * per_a;
        // The matched pairs in order of their place along the previous key, unwrapped to
        // [p0, p0 + per_a); and each partner's place along this key.
        let p0 = places[0];
        let unwrap = |x: f64| if x < p0 - eps { x + per_a } else { x };
        let mut matched: Vec<(f64, Point, f64)> = c
            .origin_a
            .iter()
            .zip(&c.b)
            .zip(&c.origin_b)
            .map(|((oa, &q), ob)| (unwrap(place(&cum_a, oa)), q, place(&cum_b, ob)))
            .collect();
        matched.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut union: Vec<f64> = places
            .iter()
            .copied()
            .chain(matched.iter().map(|m| m.0))
            .collect();
        union.sort_by(f64::total_cmp);
        let mut merged: Vec<f64> = Vec::with_capacity(union.len());
        for x in union {
            if merged.last().is_none_or(|&y| x - y > eps) && x < p0 + per_a - eps {
                merged.push(x);
            }
        }
        // The segment of an increasing cyclic list of places (period `per`) that holds `x`,
        // and the fraction along it.
        let locate = |list: &[f64], x: f64, per: f64| -> (usize, usize, f64) {
            let n = list.len();
            let i = list.partition_point(|&p| p <= x + eps);
            let (i, lo) = if i == 0 {
                (n - 1, list[n - 1] - per)
            } else {
                (i - 1, list[i - 1])
            };
            let (j, hi) = if i + 1 < n {
                (i + 1, list[i + 1])
            } else {
                (0, list[0] + per)
            };
            let f = if hi > lo {
                ((x - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (i, j, f)
        };
        // The structure so far, with the new places.
        for ring in &mut rings {
            let old = std::mem::take(ring);
            *ring = merged
                .iter()
                .map(|&x| {
                    let (i, j, f) = locate(&places, x, per_a);
                    old[i].lerp(old[j], f)
                })
                .collect();
        }
        // This key: where the matching sends each place, and its place along this key.
        let match_places: Vec<f64> = matched.iter().map(|m| m.0).collect();
        let mut next_places = Vec::with_capacity(merged.len());
        let ring: Vec<Point> = merged
            .iter()
            .map(|&x| {
                let (i, j, f) = locate(&match_places, x, per_a);
                let (bi, bj) = (matched[i].2, matched[j].2);
                let bj = if bj < bi - 1e-12 * per_b {
                    bj + per_b
                } else {
                    bj
                };
                next_places.push(bi + f * (bj - bi));
                matched[i].1.lerp(matched[j].1, f)
            })
            .collect();
        // Increasing from the first, as the next step expects.
        for i in 1..next_places.len() {
            while next_places[i] < next_places[i - 1] {
                next_places[i] += per_b;
            }
        }
        rings.push(ring);
        places = next_places;
    }
    Ok(rings)
}

/// The place (arc length from vertex 0) along a key, of cumulative arc lengths `cum`, of a
/// point of a matching.
fn place(cum: &[f64], o: &Origin) -> f64 {
    let per = cum[cum.len() - 1];
    match *o {
        Origin::Vertex(i) => cum[i],
        Origin::OnEdge { from, to, t } => {
            let span = if to > from {
                cum[to] - cum[from]
            } else {
                per - cum[from] + cum[to]
            };
            (cum[from] + t * span).rem_euclid(per)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blob(n: usize, phase: f64, scale: f64) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * (k as f64 + phase) / n as f64;
                let r = scale * (1.0 + 0.3 * (3.0 * a).cos());
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    #[test]
    fn every_key_keeps_its_vertices_and_its_pairs() {
        let keys = [blob(30, 0.0, 1.0), blob(41, 0.3, 1.2), blob(23, 0.7, 0.9)];
        let opts = CorrespondOptions::default();
        let rings = correspond_keys(&keys, &opts).unwrap();
        assert_eq!(rings.len(), 3);
        let n = rings[0].len();
        assert!(rings.iter().all(|r| r.len() == n));
        assert_eq!(rings[0][0], keys[0][0]);
        for (k, key) in keys.iter().enumerate() {
            // Every input vertex is in its output ring.
            for p in key {
                let near = rings[k]
                    .iter()
                    .map(|q| q.distance(*p))
                    .fold(f64::INFINITY, f64::min);
                assert!(near < 1e-9, "key {k}: {p:?} lost ({near:e})");
            }
            // No zero-length edge.
            for i in 0..n {
                assert!(
                    rings[k][i].distance(rings[k][(i + 1) % n]) > 0.0,
                    "key {k}, edge {i}"
                );
            }
        }
        // The pairs of each consecutive matching are kept: a segment is matched as two keys
        // would be.
        for k in 1..3 {
            let c = correspond(&keys[k - 1], &keys[k], &opts).unwrap();
            for (p, q) in c.pairs() {
                let i = rings[k - 1]
                    .iter()
                    .position(|x| x.distance(p) < 1e-9)
                    .unwrap_or_else(|| panic!("key {}: {p:?} lost", k - 1));
                assert!(rings[k][i].distance(q) < 1e-9, "key {k}: {p:?} -> {q:?}");
            }
        }
    }
}
