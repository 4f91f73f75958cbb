//! Pairing the contours of two multi-contour keys.
//!
//! **Holes.** The sign of each contour's shoelace area ([`signed_area`]) is compared with that of
//! the key's largest contour (by absolute area): same sign means an outer contour, opposite sign
//! a hole. This works for either convention (y-up counter-clockwise outers as in fonts' PostScript
//! outlines, or clockwise ones as in TrueType and many SVGs) as long as each key is consistent.
//! Holes pair only with holes, outer contours only with outer contours.
//!
//! **By area and position** ([`PairBy::AreaAndPosition`], the default): contour `i` of A and `j`
//! of B of the same kind cost `|ln(area_i / area_j)| + 4·|c_i − c_j|`, with areas relative to the
//! key's total and centroids `c` relative to the key's bounding box (so a key moved or scaled as
//! a whole pairs the same way); the cheapest pairs are taken greedily. **By order**
//! ([`PairBy::Order`]): contour `k` with contour `k`.
//!
//! A contour left without a partner **grows from** (second key) or **shrinks to** (first key) a
//! point of its *nearest partner* in the other key: the smallest contour that contains its
//! centroid — then the point is that centroid, inside the partner — or else the contour with the
//! vertex nearest that centroid — then the point is that vertex, on the partner.

use kurbo::Point;

use super::error::{CorrespondError, Key};
use super::ring::{centroid, contains, signed_area, validate};

/// How the contours of two keys are paired.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PairBy {
    /// By relative area and position within each key (the default).
    #[default]
    AreaAndPosition,
    /// Contour `k` with contour `k`, as given.
    Order,
}

/// One entry of a contour pairing ([`pair_contours`]): which contour goes to which (the blend's
/// own pair of outlines is [`crate::ContourPair`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pairing {
    /// Contour `a` of the first key travels to contour `b` of the second.
    Matched {
        /// Contour index in the first key.
        a: usize,
        /// Contour index in the second key.
        b: usize,
    },
    /// Contour `a` of the first key has no partner and shrinks to `point`.
    ShrinksTo {
        /// Contour index in the first key.
        a: usize,
        /// The nearest contour of the second key, on or inside which `point` lies (`None` if the
        /// second key has no contours; `point` is then the contour's own centroid).
        near: Option<usize>,
        /// Where it shrinks to.
        point: Point,
    },
    /// Contour `b` of the second key has no partner and grows from `point`.
    GrowsFrom {
        /// Contour index in the second key.
        b: usize,
        /// The nearest contour of the first key (as in [`Pairing::ShrinksTo`]).
        near: Option<usize>,
        /// Where it grows from.
        point: Point,
    },
}

struct Features {
    hole: bool,
    area: f64,
    centroid: Point,
    rel_area: f64,
    rel_pos: Point,
}

fn features(key: &[Vec<Point>], which: Key) -> Result<Vec<Features>, CorrespondError> {
    for (k, c) in key.iter().enumerate() {
        validate(c, which).map_err(|e| e.in_contour(k))?;
    }
    let areas: Vec<f64> = key.iter().map(|c| signed_area(c)).collect();
    let outer_sign = areas
        .iter()
        .copied()
        .max_by(|x, y| x.abs().total_cmp(&y.abs()))
        .map_or(1.0, f64::signum);
    let total: f64 = areas
        .iter()
        .map(|a| a.abs())
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let (mut lo, mut hi) = (
        Point::new(f64::MAX, f64::MAX),
        Point::new(f64::MIN, f64::MIN),
    );
    for p in key.iter().flatten() {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let size = (hi.x - lo.x).max(hi.y - lo.y).max(f64::MIN_POSITIVE);
    Ok(key
        .iter()
        .zip(&areas)
        .map(|(c, &area)| {
            let centroid = centroid(c);
            Features {
                hole: area * outer_sign < 0.0,
                area: area.abs(),
                centroid,
                rel_area: (area.abs() / total).max(1e-300),
                rel_pos: ((centroid - lo) / size).to_point(),
            }
        })
        .collect())
}

/// The nearest partner of a contour with centroid `c` among `others`, and the point on or inside
/// it.
fn nearest_partner(c: Point, others: &[Vec<Point>], feats: &[Features]) -> (Option<usize>, Point) {
    let containing = (0..others.len())
        .filter(|&k| contains(&others[k], c))
        .min_by(|&x, &y| feats[x].area.total_cmp(&feats[y].area));
    if let Some(k) = containing {
        return (Some(k), c);
    }
    let mut best: Option<(usize, Point, f64)> = None;
    for (k, ring) in others.iter().enumerate() {
        for &p in ring {
            let d = p.distance(c);
            if best.is_none_or(|(_, _, bd)| d < bd) {
                best = Some((k, p, d));
            }
        }
    }
    match best {
        Some((k, p, _)) => (Some(k), p),
        None => (None, c),
    }
}

/// Pairs the contours of key `a` with those of key `b`.
///
/// Returns the matched pairs in the order of `a`, then the contours of `a` that shrink, then
/// those of `b` that grow. Errors: an invalid contour (wrapped with its index), or with
/// [`PairBy::Order`] a hole facing an outer contour.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::{pair_contours, Pairing, PairBy};
/// let square = |x: f64, s: f64| vec![Point::new(x, 0.), Point::new(x + s, 0.), Point::new(x + s, s), Point::new(x, s)];
/// // Key a: a big square and a small one on its right; key b: the same, listed the other way round.
/// let a = vec![square(0., 4.), square(6., 1.)];
/// let b = vec![square(6., 1.2), square(0., 4.2)];
/// let pairs = pair_contours(&a, &b, PairBy::AreaAndPosition).unwrap();
/// assert_eq!(pairs, vec![Pairing::Matched { a: 0, b: 1 }, Pairing::Matched { a: 1, b: 0 }]);
/// ```
pub fn pair_contours(
    a: &[Vec<Point>],
    b: &[Vec<Point>],
    by: PairBy,
) -> Result<Vec<Pairing>, CorrespondError> {
    let fa = features(a, Key::First)?;
    let fb = features(b, Key::Second)?;
    let mut partner_of_a: Vec<Option<usize>> = vec![None; a.len()];
    let mut taken_b = vec![false; b.len()];
    match by {
        PairBy::Order => {
            for k in 0..a.len().min(b.len()) {
                if fa[k].hole != fb[k].hole {
                    return Err(CorrespondError::KindMismatch { a: k, b: k });
                }
                partner_of_a[k] = Some(k);
                taken_b[k] = true;
            }
        }
        PairBy::AreaAndPosition => {
            let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
            for (i, x) in fa.iter().enumerate() {
                for (j, y) in fb.iter().enumerate() {
                    if x.hole == y.hole {
                        let cost = (x.rel_area / y.rel_area).ln().abs()
                            + 4.0 * x.rel_pos.distance(y.rel_pos);
                        candidates.push((cost, i, j));
                    }
                }
            }
            candidates.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
            for (_, i, j) in candidates {
                if partner_of_a[i].is_none() && !taken_b[j] {
                    partner_of_a[i] = Some(j);
                    taken_b[j] = true;
                }
            }
        }
    }
    let mut out: Vec<Pairing> = partner_of_a
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.map(|j| Pairing::Matched { a: i, b: j }))
        .collect();
    for (i, p) in partner_of_a.iter().enumerate() {
        if p.is_none() {
            let (near, point) = nearest_partner(fa[i].centroid, b, &fb);
            out.push(Pairing::ShrinksTo { a: i, near, point });
        }
    }
    for (j, taken) in taken_b.iter().enumerate() {
        if !taken {
            let (near, point) = nearest_partner(fb[j].centroid, a, &fa);
            out.push(Pairing::GrowsFrom { b: j, near, point });
        }
    }
    Ok(out)
}

/// An unpartnered contour and its degenerate counterpart, ready to be blended.
///
/// A ring of zero size has zero edge lengths and undefined angles, so it **cannot go through the
/// intrinsic blend**: blend such a pair linearly instead, each vertex `v` of [`ring`](Self::ring)
/// moving on the straight line between [`point`](Self::point) and `v` (for a growing contour from
/// the point at the start to `v` at the end; for a shrinking one the other way round).
#[derive(Clone, Debug, PartialEq)]
pub struct CollapsedPartner {
    /// The contour as given.
    pub ring: Vec<Point>,
    /// The same number of vertices, all at [`point`](Self::point): a compatible degenerate copy.
    pub collapsed: Vec<Point>,
    /// The point the contour grows from or shrinks to.
    pub point: Point,
}

/// The compatible pair of an unpartnered `contour` and a copy collapsed to `point` (see
/// [`CollapsedPartner`] for how to blend it).
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::collapsed_partner;
/// let tri = vec![Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
/// let pair = collapsed_partner(&tri, Point::new(0.25, 0.25));
/// assert_eq!(pair.collapsed, vec![Point::new(0.25, 0.25); 3]);
/// ```
pub fn collapsed_partner(contour: &[Point], point: Point) -> CollapsedPartner {
    CollapsedPartner {
        ring: contour.to_vec(),
        collapsed: vec![point; contour.len()],
        point,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, s: f64, ccw: bool) -> Vec<Point> {
        let mut v = vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ];
        if !ccw {
            v.reverse();
        }
        v
    }

    #[test]
    fn holes_pair_with_holes_and_extras_grow_inside() {
        // a: outer with one hole; b: outer with two holes (the second new).
        let a = vec![square(0., 0., 10., true), square(2., 2., 2., false)];
        let b = vec![
            square(6., 6., 2., false),
            square(0., 0., 10., true),
            square(2., 2., 2.2, false),
        ];
        let pairs = pair_contours(&a, &b, PairBy::AreaAndPosition).unwrap();
        assert_eq!(pairs[0], Pairing::Matched { a: 0, b: 1 });
        assert_eq!(pairs[1], Pairing::Matched { a: 1, b: 2 });
        // The new hole grows from its own centroid, inside a's outer contour.
        assert_eq!(
            pairs[2],
            Pairing::GrowsFrom {
                b: 0,
                near: Some(0),
                point: Point::new(7., 7.)
            }
        );
    }

    #[test]
    fn order_refuses_a_hole_against_an_outer() {
        let a = vec![square(0., 0., 10., true), square(2., 2., 2., false)];
        let b = vec![square(2., 2., 2., false), square(0., 0., 10., true)];
        let err = pair_contours(&a, &b, PairBy::Order).unwrap_err();
        assert_eq!(
            err.to_string(),
            "contour 0 of the first key / contour 0 of the second key: an outer contour cannot pair with a hole (pairing by order)"
        );
    }

    #[test]
    fn a_contour_outside_everything_shrinks_to_the_nearest_vertex() {
        let a = vec![square(0., 0., 4., true), square(10., 0., 1., true)];
        let b = vec![square(0., 0., 4., true)];
        let pairs = pair_contours(&a, &b, PairBy::AreaAndPosition).unwrap();
        assert_eq!(
            pairs[1],
            Pairing::ShrinksTo {
                a: 1,
                near: Some(0),
                point: Point::new(4., 0.)
            }
        );
    }

    #[test]
    fn invalid_contours_are_named() {
        let a = vec![square(0., 0., 4., true), vec![Point::ORIGIN]];
        let err = pair_contours(&a, &[], PairBy::Order).unwrap_err();
        assert_eq!(
            err.to_string(),
            "contour 1: the first key has 1 vertices; a ring needs at least 3"
        );
    }
}
