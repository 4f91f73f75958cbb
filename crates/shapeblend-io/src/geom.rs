//! Small geometry helpers shared by the readers and writers: area, winding, bounds, cleaning
//! and orientation.

use crate::model::{Contour, FillRule};
use kurbo::{Point, Rect};

/// Signed area of a ring with the math formula `½ Σ (xᵢ yᵢ₊₁ − xᵢ₊₁ yᵢ)` on raw coordinates.
pub fn signed_area(points: &[Point]) -> f64 {
    let n = points.len();
    if n < 3 {
        return 0.0;
    }
    let mut s = 0.0;
    for i in 0..n {
        let a = points[i];
        let b = points[(i + 1) % n];
        s += a.x * b.y - b.x * a.y;
    }
    0.5 * s
}

/// Winding number of ring `points` around `p` (+1 for each positive-area turn).
pub fn winding(points: &[Point], p: Point) -> i32 {
    let n = points.len();
    let mut w = 0;
    for i in 0..n {
        let a = points[i];
        let b = points[(i + 1) % n];
        let cross = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if a.y <= p.y {
            if b.y > p.y && cross > 0.0 {
                w += 1;
            }
        } else if b.y <= p.y && cross < 0.0 {
            w -= 1;
        }
    }
    w
}

/// The bounding box of the points of `contours` (`None` if there are none).
pub fn bounds<'a>(contours: impl Iterator<Item = &'a Contour>) -> Option<Rect> {
    let mut r: Option<Rect> = None;
    for c in contours {
        for &p in &c.points {
            r = Some(match r {
                None => Rect::from_points(p, p),
                Some(r) => r.union_pt(p),
            });
        }
    }
    r
}

/// Removes consecutive duplicate points (within `eps`) and, for a ring, the closing repeat of
/// the first point.
pub fn dedup(points: &mut Vec<Point>, closed: bool, eps: f64) {
    points.dedup_by(|b, a| a.distance(*b) <= eps);
    if closed {
        while points.len() > 1 && points[0].distance(points[points.len() - 1]) <= eps {
            points.pop();
        }
    }
}

/// A keep-mask for [`dedup`]: `mask[i]` says whether point `i` survives. Used by the font
/// reader to remove the same points from every instance of a variable glyph.
pub fn dedup_mask(points: &[Point], closed: bool, eps: f64) -> Vec<bool> {
    let mut mask = vec![true; points.len()];
    let mut last: Option<Point> = None;
    for (i, &p) in points.iter().enumerate() {
        if let Some(l) = last {
            if l.distance(p) <= eps {
                mask[i] = false;
                continue;
            }
        }
        last = Some(p);
    }
    if closed {
        if let Some(&first) = points.first() {
            for i in (1..points.len()).rev() {
                if !mask[i] {
                    continue;
                }
                if points[i].distance(first) <= eps {
                    mask[i] = false;
                } else {
                    break;
                }
            }
        }
    }
    mask
}

/// Whether the closed contour `points` encloses no area: fewer than 3 points, or every point
/// within `eps` of the line through the two points farthest apart (found as the farthest
/// point from the first, then the farthest from that one). A figure eight whose signed area
/// cancels is *not* flat: its points are far from any one line.
pub fn has_no_area(points: &[Point], eps: f64) -> bool {
    if points.len() < 3 {
        return true;
    }
    let far = |from: Point| {
        points
            .iter()
            .copied()
            .max_by(|a, b| {
                a.distance_squared(from)
                    .total_cmp(&b.distance_squared(from))
            })
            .unwrap_or(from)
    };
    let a = far(points[0]);
    let b = far(a);
    let d = b - a;
    let len = d.hypot();
    if len <= eps {
        return true;
    }
    points.iter().all(|q| (d.cross(*q - a) / len).abs() <= eps)
}

/// Reverses a ring keeping its first point first: `[p0, pn-1, …, p1]`.
pub fn reverse_ring(points: &mut [Point]) {
    if points.len() > 2 {
        points[1..].reverse();
    }
}

/// Decides which closed contours of one filled shape are holes under `rule`, and orients them:
/// outer boundaries get positive signed area, holes negative. Returns, for each contour,
/// whether it was reversed. Open contours are left alone.
///
/// A contour is a hole when the region just inside it is unfilled while the region just
/// outside is filled. The winding of the *other* contours at one of its vertices gives the
/// outside value (assuming contours of one shape do not cross, as in icons and glyphs); the
/// contour's own orientation adds ±1 inside. Under even-odd, a contour is a hole when an odd
/// number of the others contain it.
pub fn orient_for_fill(contours: &mut [Contour], rule: FillRule) -> Vec<bool> {
    let n = contours.len();
    let mut hole = vec![false; n];
    for i in 0..n {
        let c = &contours[i];
        if !c.closed || c.points.len() < 3 {
            continue;
        }
        let probe = c.points[0];
        let mut w = 0;
        let mut depth = 0;
        for (j, o) in contours.iter().enumerate() {
            if j == i || !o.closed || o.points.len() < 3 {
                continue;
            }
            let wj = winding(&o.points, probe);
            w += wj;
            if wj != 0 {
                depth += 1;
            }
        }
        let own = if signed_area(&c.points) >= 0.0 { 1 } else { -1 };
        hole[i] = match rule {
            FillRule::EvenOdd => depth % 2 == 1,
            FillRule::NonZero => w != 0 && w + own == 0,
        };
    }
    let mut reversed = vec![false; n];
    for (i, c) in contours.iter_mut().enumerate() {
        if !c.closed || c.points.len() < 3 {
            continue;
        }
        let a = signed_area(&c.points);
        let want_positive = !hole[i];
        if (a >= 0.0) != want_positive {
            reverse_ring(&mut c.points);
            reversed[i] = true;
        }
    }
    reversed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dedup_mask_matches_dedup() {
        let pts = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 0.0),
            Point::new(0.0, 0.0),
        ];
        let mask = dedup_mask(&pts, true, 1e-9);
        let kept: Vec<Point> = pts
            .iter()
            .zip(&mask)
            .filter(|(_, k)| **k)
            .map(|(p, _)| *p)
            .collect();
        let mut d = pts.clone();
        dedup(&mut d, true, 1e-9);
        assert_eq!(kept, d);
        assert_eq!(d.len(), 3);
    }

    #[test]
    fn winding_and_area_agree() {
        let sq = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        assert!(signed_area(&sq) > 0.0);
        assert_eq!(winding(&sq, Point::new(0.5, 0.5)), 1);
        let mut rev = sq;
        reverse_ring(&mut rev);
        assert_eq!(rev[0], sq[0]);
        assert_eq!(winding(&rev, Point::new(0.5, 0.5)), -1);
        assert_eq!(winding(&sq, Point::new(2.0, 0.5)), 0);
    }

    #[test]
    fn no_area_means_flat_within_eps() {
        let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        // On one line, in any order (a sliver that goes out and back).
        assert!(has_no_area(&p(&[(0.0, 0.0), (0.0, 2.0), (0.0, 1.0)]), 1e-9));
        // Fewer than 3 points, or all within eps of one point.
        assert!(has_no_area(&p(&[(0.0, 0.0), (1.0, 1.0)]), 1e-9));
        assert!(has_no_area(
            &p(&[(0.0, 0.0), (1e-10, 0.0), (0.0, 1e-10)]),
            1e-9
        ));
        // Off the line by more than eps: an area, however thin.
        assert!(!has_no_area(
            &p(&[(0.0, 0.0), (10.0, 0.0), (5.0, 1e-6)]),
            1e-9
        ));
        assert!(has_no_area(
            &p(&[(0.0, 0.0), (10.0, 0.0), (5.0, 1e-10)]),
            1e-9
        ));
        // A figure eight: signed area 0, two filled lobes.
        let eight = p(&[(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)]);
        assert_eq!(signed_area(&eight), 0.0);
        assert!(!has_no_area(&eight, 1e-9));
    }
}
