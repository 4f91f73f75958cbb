//! One correspondence for a whole sequence of keys.

use kurbo::Point;

use super::compatible::Origin;
use super::ring::cumulative_arc;
use super::{correspond, CorrespondError, CorrespondOptions};

/// Matches `N ≥ 2` rings so that vertex `i` of every output ring is one point of the character:
/// the rings returned have equal vertex counts, and the first starts at vertex 0 of `keys[0]`.
///
/// Each key `k ≥ 1` is matched with the first ([`correspond`], with `opts`); every matching
/// keeps every vertex of both rings and adds points on the first key's edges. The output's
/// first ring is the first key with the points of *all* the matchings (their union, by arc
/// length along it; points within 10⁻¹² of the perimeter merged), and ring `k` puts each of
/// them where matching `k` sends that place of the first key: on the segment between the
/// partners of the two matched points around it, at the same fraction. So each matching's
/// own pairs are kept, and the sequence has one structure. Two keys give [`correspond`]'s
/// rings, from vertex 0 of the first.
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
    let cum = cumulative_arc(first);
    let n0 = first.len();
    let per = cum[n0];
    // The arc position along the first key of an output vertex of a matching.
    let place = |o: &Origin| -> f64 {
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
    };
    let mut matchings = Vec::with_capacity(keys.len().saturating_sub(1));
    for key in &keys[1..] {
        let c = correspond(first, key, opts)?;
        let s: Vec<f64> = c.origin_a.iter().map(place).collect();
        matchings.push((s, c.b));
    }
    // The union of the places, from vertex 0 of the first key.
    let mut all: Vec<f64> = cum[..n0].to_vec();
    for (s, _) in &matchings {
        all.extend(s.iter().copied());
    }
    all.sort_by(f64::total_cmp);
    let eps = 1e-12 * per;
    let mut union: Vec<f64> = Vec::with_capacity(all.len());
    for x in all {
        if union.last().is_none_or(|&y| x - y > eps) && per - x > eps {
            union.push(x);
        }
    }
    let on_first = |x: f64| -> Point {
        let i = cum[..n0].partition_point(|&c| c <= x).saturating_sub(1);
        let len = cum[i + 1] - cum[i];
        let f = if len > 0.0 { (x - cum[i]) / len } else { 0.0 };
        first[i].lerp(first[(i + 1) % n0], f)
    };
    let mut out = vec![union.iter().map(|&x| on_first(x)).collect::<Vec<Point>>()];
    for (s, b) in &matchings {
        let m = s.len();
        // The matched points in order of place: the matching's own order, turned to start at
        // its smallest place.
        let start = (0..m).min_by(|&i, &j| s[i].total_cmp(&s[j])).unwrap_or(0);
        let order: Vec<usize> = (0..m).map(|k| (start + k) % m).collect();
        let places: Vec<f64> = order.iter().map(|&k| s[k]).collect();
        let ring = union
            .iter()
            .map(|&x| {
                // The last matched place at or before x (cyclically), and the next one.
                let j = places.partition_point(|&p| p <= x + eps).saturating_sub(1);
                let (p0, p1) = (
                    places[j],
                    places.get(j + 1).copied().unwrap_or(places[0] + per),
                );
                let (q0, q1) = (b[order[j]], b[order[(j + 1) % m]]);
                let span = p1 - p0;
                let f = if span > 0.0 {
                    ((x - p0) / span).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                q0.lerp(q1, f)
            })
            .collect();
        out.push(ring);
    }
    Ok(out)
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
        // The pairs of each matching with the first key are kept.
        for k in 1..3 {
            let c = correspond(&keys[0], &keys[k], &opts).unwrap();
            for (p, q) in c.pairs() {
                let i = rings[0].iter().position(|x| x.distance(p) < 1e-9).unwrap();
                assert!(rings[k][i].distance(q) < 1e-9, "key {k}: {p:?} -> {q:?}");
            }
        }
    }
}
