//! Correspondence of open polylines by arc length.
//!
//! Strokes have fixed ends (first point to first point, last to last), so no start search is
//! needed. Both polylines are parametrised by normalised arc length `s ∈ [0, 1]`; each gets a
//! point at every parameter where either has a vertex, so both keep all their own vertices and
//! vertex `i` of one travels to vertex `i` of the other.

use kurbo::Point;

use crate::open::{arc_parameters, at_parameter};

/// Two compatible open polylines made from `a` and `b` (each with at least two points) by
/// inserting points at the other's arc-length parameters. Parameters closer than `1e-9` merge.
/// Returns `None` when either has zero length.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::correspond_open;
/// let a = [Point::new(0., 0.), Point::new(2., 0.)];
/// let b = [Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 3.)];
/// let (pa, pb) = correspond_open(&a, &b).unwrap();
/// assert_eq!(pa.len(), 3);
/// assert_eq!(pb, b.to_vec());
/// assert!((pa[1] - Point::new(0.5, 0.)).hypot() < 1e-12);
/// ```
pub fn correspond_open(a: &[Point], b: &[Point]) -> Option<(Vec<Point>, Vec<Point>)> {
    let mut both = correspond_open_keys(&[a.to_vec(), b.to_vec()])?;
    let pb = both.pop()?;
    let pa = both.pop()?;
    Some((pa, pb))
}

/// [`correspond_open`] for any number of polylines (keys of a sequence): each gets a point at
/// every parameter where any of them has a vertex, so all keep their own vertices and vertex
/// `i` of every output is the same place along the stroke. `None` when one has fewer than two
/// points or zero length.
pub fn correspond_open_keys(keys: &[Vec<Point>]) -> Option<Vec<Vec<Point>>> {
    if keys.iter().any(|k| k.len() < 2) {
        return None;
    }
    let params: Vec<Vec<f64>> = keys
        .iter()
        .map(|k| arc_parameters(k))
        .collect::<Option<_>>()?;
    let mut all: Vec<f64> = params.iter().flatten().copied().collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    Some(
        keys.iter()
            .zip(&params)
            .map(|(k, s)| all.iter().map(|&u| at_parameter(k, s, u, false)).collect())
            .collect(),
    )
}
