//! Small geometric helpers on closed rings given as `&[Point]` (first vertex not repeated).

use kurbo::Point;

use super::error::{CorrespondError, Key};

/// Checks that `ring` can be matched: at least three finite vertices, a perimeter that is
/// neither zero nor too large for an `f64`.
pub(crate) fn validate(ring: &[Point], key: Key) -> Result<(), CorrespondError> {
    if ring.len() < 3 {
        return Err(CorrespondError::TooFewVertices {
            key,
            count: ring.len(),
        });
    }
    if let Some(vertex) = ring
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite()))
    {
        return Err(CorrespondError::NonFinite { key, vertex });
    }
    // Finite coordinates give a perimeter in [0, ∞], never NaN: an edge length √(dx² + dy²)
    // overflows once a coordinate difference passes about 1.34e154 (or the sum of the edges
    // does).
    let perimeter = perimeter(ring);
    if !perimeter.is_finite() {
        return Err(CorrespondError::PerimeterOverflow { key });
    }
    if perimeter <= 0.0 {
        return Err(CorrespondError::ZeroPerimeter { key });
    }
    Ok(())
}

pub(crate) use crate::ring::signed_area;

/// The perimeter of the closed ring.
pub(crate) fn perimeter(ring: &[Point]) -> f64 {
    edge_lengths(ring).iter().sum()
}

/// Lengths of the edges `k → k+1` (cyclically).
pub(crate) fn edge_lengths(ring: &[Point]) -> Vec<f64> {
    let n = ring.len();
    (0..n)
        .map(|k| ring[k].distance(ring[(k + 1) % n]))
        .collect()
}

/// Arc length from vertex 0 to each vertex, plus the perimeter as a last entry (`n + 1` values).
pub(crate) fn cumulative_arc(ring: &[Point]) -> Vec<f64> {
    let mut cum = Vec::with_capacity(ring.len() + 1);
    let mut s = 0.0;
    cum.push(0.0);
    for len in edge_lengths(ring) {
        s += len;
        cum.push(s);
    }
    cum
}

/// Fractional vertex position of arc length `s` (in `[0, perimeter]`): `k + t` means the point
/// at parameter `t` on edge `k`.
pub(crate) fn arc_to_position(cum: &[f64], s: f64) -> f64 {
    let (k, t) = arc_to_edge(cum, s);
    k as f64 + t
}

/// [`arc_to_position`] as the edge `k` and the parameter `t` in `[0, 1]` along it.
pub(crate) fn arc_to_edge(cum: &[f64], s: f64) -> (usize, f64) {
    let n = cum.len() - 1;
    // First index with cum[k] > s, minus one.
    let k = cum.partition_point(|&c| c <= s).clamp(1, n) - 1;
    let len = cum[k + 1] - cum[k];
    let t = if len > 0.0 {
        ((s - cum[k]) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (k, t)
}

/// The point at arc length `s` along the ring from vertex 0.
pub(crate) fn point_at_arc(ring: &[Point], cum: &[f64], s: f64) -> Point {
    let n = ring.len();
    let pos = arc_to_position(cum, s.clamp(0.0, cum[n]));
    let k = (pos.floor() as usize).min(n - 1);
    ring[k].lerp(ring[(k + 1) % n], pos - k as f64)
}

/// `count` points of the ring evenly spaced in arc length, from vertex 0.
pub(crate) fn arc_samples(ring: &[Point], count: usize) -> Vec<Point> {
    let cum = cumulative_arc(ring);
    let per = cum[ring.len()];
    (0..count)
        .map(|k| point_at_arc(ring, &cum, per * k as f64 / count as f64))
        .collect()
}

pub(crate) use crate::ring::area_centroid as centroid;

/// Whether `p` lies inside the ring (even-odd rule).
pub(crate) fn contains(ring: &[Point], p: Point) -> bool {
    let n = ring.len();
    let mut inside = false;
    for k in 0..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if x > p.x {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<Point> {
        vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
        ]
    }

    #[test]
    fn square_area_centroid_and_arc() {
        let sq = square();
        assert_eq!(signed_area(&sq), 4.0);
        assert_eq!(centroid(&sq), Point::new(1.0, 1.0));
        let cum = cumulative_arc(&sq);
        assert_eq!(cum, vec![0.0, 2.0, 4.0, 6.0, 8.0]);
        assert_eq!(arc_to_position(&cum, 3.0), 1.5);
        assert_eq!(point_at_arc(&sq, &cum, 7.0), Point::new(0.0, 1.0));
        assert!(contains(&sq, Point::new(0.5, 1.5)));
        assert!(!contains(&sq, Point::new(2.5, 1.5)));
    }

    #[test]
    fn validation_names_the_problem() {
        let two = [Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        assert!(matches!(
            validate(&two, Key::First),
            Err(CorrespondError::TooFewVertices { count: 2, .. })
        ));
        let mut bad = square();
        bad[2].y = f64::NAN;
        assert!(matches!(
            validate(&bad, Key::Second),
            Err(CorrespondError::NonFinite {
                vertex: 2,
                key: Key::Second
            })
        ));
        let flat = [Point::new(1.0, 1.0); 3];
        assert!(matches!(
            validate(&flat, Key::First),
            Err(CorrespondError::ZeroPerimeter { .. })
        ));
    }

    /// Finite coordinates whose perimeter overflows are not a zero perimeter.
    #[test]
    fn an_overflowing_perimeter_is_named() {
        // The difference overflows: from x = -1e308 to x = 1e308 is 2e308 > f64::MAX ≈ 1.8e308.
        let wide = [
            Point::new(-1e308, 0.0),
            Point::new(1e308, 0.0),
            Point::new(0.0, 1e308),
        ];
        // The differences are finite but their squares are not: (1e155)² = 1e310 (lengths are
        // √(dx² + dy²), so they overflow from differences of about 1.34e154).
        let square = [
            Point::new(0.0, 0.0),
            Point::new(1e155, 0.0),
            Point::new(1e155, 1e155),
            Point::new(0.0, 1e155),
        ];
        for (ring, key) in [(&wide[..], Key::First), (&square[..], Key::Second)] {
            assert_eq!(perimeter(ring), f64::INFINITY);
            assert_eq!(
                validate(ring, key),
                Err(CorrespondError::PerimeterOverflow { key })
            );
        }
        // A hundred times smaller, the squares are 1e306 and the ring is valid.
        let smaller = square.map(|p| Point::new(p.x / 100.0, p.y / 100.0));
        assert!((perimeter(&smaller) / 4e153 - 1.0).abs() < 1e-12);
        assert_eq!(validate(&smaller, Key::First), Ok(()));
    }
}
