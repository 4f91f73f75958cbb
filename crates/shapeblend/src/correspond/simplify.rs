//! Simplifying dense rings before matching (Douglas–Peucker on a closed ring).
//!
//! The ring is cut at *anchors* — the vertices to keep (pins), or, if fewer than two are given,
//! vertex 0 (or the first kept vertex) and the vertex farthest from it — and each open chain
//! between consecutive anchors is simplified by Douglas–Peucker: the vertex farthest from the
//! chord is kept if its distance exceeds the tolerance, and both halves are processed in turn. At
//! least three vertices are always kept.

use kurbo::{Line, ParamCurveNearest, Point};

use super::error::CorrespondError;

fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    if a == b {
        return p.distance(a);
    }
    let near = Line::new(a, b).nearest(p, 1e-12);
    near.distance_sq.sqrt()
}

/// The indices (ascending) of the vertices of the closed ring `points` kept by Douglas–Peucker
/// simplification with `tolerance` (in input units), always including the valid indices of
/// `keep`. Rings of at most three vertices are returned whole.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::simplify;
/// // A square with an extra point in the middle of each side.
/// let ring: Vec<Point> = [(0., 0.), (1., 0.), (2., 0.), (2., 1.), (2., 2.), (1., 2.), (0., 2.), (0., 1.)]
///     .iter().map(|&(x, y)| Point::new(x, y)).collect();
/// assert_eq!(simplify(&ring, 0.01, &[]).unwrap(), vec![0, 2, 4, 6]);
/// assert_eq!(simplify(&ring, 0.01, &[5]).unwrap(), vec![0, 2, 4, 5, 6]);
/// ```
pub fn simplify(
    points: &[Point],
    tolerance: f64,
    keep: &[usize],
) -> Result<Vec<usize>, CorrespondError> {
    if !(tolerance.is_finite() && tolerance >= 0.0) {
        return Err(CorrespondError::InvalidTolerance(tolerance));
    }
    let n = points.len();
    if n <= 3 {
        return Ok((0..n).collect());
    }
    let mut kept = vec![false; n];
    let mut anchors: Vec<usize> = keep.iter().copied().filter(|&k| k < n).collect();
    anchors.sort_unstable();
    anchors.dedup();
    if anchors.len() < 2 {
        let first = anchors.first().copied().unwrap_or(0);
        let far = (0..n)
            .max_by(|&x, &y| {
                let dx = points[x].distance(points[first]);
                let dy = points[y].distance(points[first]);
                dx.total_cmp(&dy)
            })
            .unwrap_or(0);
        anchors = vec![first, far];
        anchors.sort_unstable();
        anchors.dedup();
    }
    for &k in &anchors {
        kept[k] = true;
    }
    // Each chain: from anchor to the next one around the ring (unrolled indices).
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for (x, &from) in anchors.iter().enumerate() {
        let next = anchors[(x + 1) % anchors.len()];
        let to = if next > from { next } else { next + n };
        stack.push((from, to));
    }
    while let Some((from, to)) = stack.pop() {
        if to <= from + 1 {
            continue;
        }
        let (pa, pb) = (points[from % n], points[to % n]);
        let (mut worst, mut at) = (-1.0, from);
        for k in from + 1..to {
            let d = distance_to_segment(points[k % n], pa, pb);
            if d > worst {
                worst = d;
                at = k;
            }
        }
        if worst > tolerance {
            kept[at % n] = true;
            stack.push((from, at));
            stack.push((at, to));
        }
    }
    // At least a triangle: add the vertex farthest from the kept ones' chords.
    while kept.iter().filter(|&&k| k).count() < 3 {
        let ks: Vec<usize> = (0..n).filter(|&k| kept[k]).collect();
        let far = (0..n).filter(|&k| !kept[k]).max_by(|&x, &y| {
            let d =
                |k: usize| distance_to_segment(points[k], points[ks[0]], points[ks[ks.len() - 1]]);
            d(x).total_cmp(&d(y))
        });
        match far {
            Some(k) => kept[k] = true,
            None => break,
        }
    }
    Ok((0..n).filter(|&k| kept[k]).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_circle_keeps_few_vertices_within_tolerance() {
        let ring: Vec<Point> = (0..1000)
            .map(|k| {
                let t = k as f64 / 1000.0 * std::f64::consts::TAU;
                Point::new(10.0 * t.cos(), 10.0 * t.sin())
            })
            .collect();
        let kept = simplify(&ring, 0.05, &[123, 777]).unwrap();
        assert!(kept.contains(&123) && kept.contains(&777));
        assert!(kept.len() < 100, "{}", kept.len());
        // Every dropped vertex is within the tolerance of the simplified ring.
        for (x, &k) in kept.iter().enumerate() {
            let next = kept[(x + 1) % kept.len()];
            let end = if next > k { next } else { next + 1000 };
            for v in k + 1..end {
                let d = distance_to_segment(ring[v % 1000], ring[k], ring[next]);
                assert!(d <= 0.05 + 1e-12);
            }
        }
    }

    #[test]
    fn collinear_ring_keeps_a_triangle_and_bad_tolerance_is_refused() {
        let ring: Vec<Point> = (0..6).map(|k| Point::new(k as f64, 0.0)).collect();
        assert_eq!(simplify(&ring, 1.0, &[]).unwrap().len(), 3);
        assert!(simplify(&ring, -1.0, &[]).is_err());
        assert!(simplify(&ring, f64::NAN, &[]).is_err());
    }
}
