//! What a renderer fills: self-crossing contours split into simple ones by their fill rule.
//!
//! A contour that crosses itself is drawn by its fill rule: a point is inside where the
//! winding number is non-zero (`nonzero`) or odd (`evenodd`). The blend, however, sees one
//! ring, and interpolating a ring that crosses itself balloons (Inter's `e` is one such
//! contour: its bar crosses the bowl). [`resolve_shapes`] replaces the contours of chosen
//! shapes by the boundary of the region the fill rule fills — outer boundaries and holes,
//! none of them crossing — computed by [i_overlay](https://docs.rs/i_overlay)'s simplification
//! on a 64-bit integer grid spanning the shape (a relative precision of about 10⁻¹⁸ of its
//! size, far below any flattening tolerance). The output merges collinear vertices, so the
//! contours of a resolved shape no longer have the input's vertex numbering; shapes not chosen
//! are left exactly as they were.

use i_overlay::core::fill_rule::FillRule as OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use kurbo::Point;

use crate::geom;
use crate::model::{Contour, Drawing, FillRule, Styling};

/// The simple contours that `contours` (closed, of one shape) fill under `rule`: outer
/// boundaries with positive signed area, holes negative, in i_overlay's order (each outer
/// boundary followed by its holes). Empty when they fill nothing.
///
/// ```
/// use kurbo::Point;
/// use shapeblend_io::{filled_region, Contour, FillRule};
/// // A bow tie: one contour crossing itself at (1, 1), two triangles filled.
/// let tie = Contour::closed([(0., 0.), (2., 2.), (2., 0.), (0., 2.)].map(Point::from).to_vec());
/// let simple = filled_region(&[tie], FillRule::NonZero);
/// assert_eq!(simple.len(), 2);
/// assert!(simple.iter().all(|c| c.points.len() == 3 && c.signed_area() > 0.0));
/// ```
pub fn filled_region(contours: &[Contour], rule: FillRule) -> Vec<Contour> {
    let closed: Vec<&Contour> = contours
        .iter()
        .filter(|c| c.closed && c.points.len() >= 3)
        .collect();
    // The overlay runs on a unit-sized copy (centred, scaled by the largest extent), so that
    // coordinates of any magnitude map onto its integer grid alike; an empty or non-finite
    // extent resolves nothing.
    let Some(bounds) = geom::bounds(closed.iter().copied()) else {
        return Vec::new();
    };
    let extent = bounds.width().max(bounds.height());
    let centre = bounds.center();
    if !(extent.is_finite() && extent > 0.0 && centre.x.is_finite() && centre.y.is_finite()) {
        return Vec::new();
    }
    let paths: Vec<Vec<[f64; 2]>> = closed
        .iter()
        .map(|c| {
            c.points
                .iter()
                .map(|p| [(p.x - centre.x) / extent, (p.y - centre.y) / extent])
                .collect()
        })
        .collect();
    let rule = match rule {
        FillRule::NonZero => OverlayRule::NonZero,
        FillRule::EvenOdd => OverlayRule::EvenOdd,
    };
    let shapes = paths.simplify_shape_as::<i64>(rule);
    // Each i_overlay shape is its outer boundary, then its holes: outer positive, holes
    // negative (touching contours, as the points of a star, would confuse a winding probe).
    let mut out = Vec::new();
    for shape in shapes {
        for (k, path) in shape.into_iter().enumerate() {
            let mut c = Contour::closed(
                path.into_iter()
                    .map(|[x, y]| Point::new(centre.x + x * extent, centre.y + y * extent))
                    .collect(),
            );
            if c.points.len() < 3 {
                continue;
            }
            if (c.signed_area() > 0.0) != (k == 0) {
                geom::reverse_ring(&mut c.points);
            }
            out.push(c);
        }
    }
    out
}

/// `drawing` with the closed contours of each shape in `shapes` (indices into
/// `drawing.styling.shapes`) replaced by [`filled_region`] under the shape's fill rule, in the
/// place of the shape's first contour (its open contours follow them). A shape that would fill
/// nothing is left as it was. Returns the new drawing and, for each shape resolved, its index
/// and how many contours it had and has.
pub fn resolve_shapes(
    drawing: &Drawing,
    shapes: &[usize],
) -> (Drawing, Vec<(usize, usize, usize)>) {
    let groups = drawing.styling.groups();
    let mut replaced: Vec<Option<Vec<Contour>>> = vec![None; groups.len()];
    let mut report = Vec::new();
    for &s in shapes {
        let Some(idx) = groups.get(s) else { continue };
        let rule = drawing.styling.shapes[s].style.fill_rule;
        let closed: Vec<Contour> = idx
            .iter()
            .map(|&i| drawing.contours[i].clone())
            .filter(|c| c.closed)
            .collect();
        let mut simple = filled_region(&closed, rule);
        if simple.is_empty() {
            continue;
        }
        simple.extend(
            idx.iter()
                .map(|&i| &drawing.contours[i])
                .filter(|c| !c.closed)
                .cloned(),
        );
        report.push((s, idx.len(), simple.len()));
        replaced[s] = Some(simple);
    }
    let mut contours = Vec::with_capacity(drawing.contours.len());
    let mut shape_of = Vec::with_capacity(drawing.contours.len());
    let mut done = vec![false; groups.len()];
    for (i, c) in drawing.contours.iter().enumerate() {
        let s = drawing.styling.shape_of[i];
        match &replaced[s] {
            None => {
                contours.push(c.clone());
                shape_of.push(s);
            }
            Some(new) if !done[s] => {
                done[s] = true;
                contours.extend(new.iter().cloned());
                shape_of.extend(std::iter::repeat_n(s, new.len()));
            }
            Some(_) => {}
        }
    }
    (
        Drawing {
            contours,
            styling: Styling {
                shapes: drawing.styling.shapes.clone(),
                shape_of,
            },
            view_box: drawing.view_box,
            dropped: drawing.dropped.clone(),
        },
        report,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(v: &[(f64, f64)]) -> Contour {
        Contour::closed(v.iter().map(|&(x, y)| Point::new(x, y)).collect())
    }

    /// A pentagram (one contour, its centre wound twice): nonzero fills the centre, even-odd
    /// leaves it empty (five separate points of the star).
    #[test]
    fn the_rule_decides() {
        let star: Vec<(f64, f64)> = (0..5)
            .map(|k| {
                let a = (k as f64 * 144.0).to_radians();
                (a.cos(), a.sin())
            })
            .collect();
        let star = ring(&star);
        let nz = filled_region(std::slice::from_ref(&star), FillRule::NonZero);
        let eo = filled_region(&[star], FillRule::EvenOdd);
        let area = |cs: &[Contour]| cs.iter().map(Contour::signed_area).sum::<f64>();
        assert_eq!(nz.len(), 1, "{nz:?}");
        assert_eq!(nz[0].points.len(), 10);
        assert_eq!(eo.len(), 5, "{eo:?}");
        assert!(eo
            .iter()
            .all(|c| c.points.len() == 3 && c.signed_area() > 0.0));
        // The inner pentagon: what nonzero fills and even-odd does not.
        let r =
            (36f64.to_radians().cos() - 36f64.to_radians().sin() * 36f64.to_radians().tan()).abs();
        let pentagon = 2.5 * r * r * 72f64.to_radians().sin();
        assert!(
            (area(&nz) - area(&eo) - pentagon).abs() < 1e-9,
            "{} {}",
            area(&nz),
            area(&eo)
        );
    }

    /// Only the chosen shape changes; the others keep their contours bit for bit and their
    /// place.
    #[test]
    fn only_chosen_shapes_change() {
        let tie = ring(&[(0., 0.), (2., 2.), (2., 0.), (0., 2.)]);
        let sq = ring(&[(5., 0.), (6., 0.), (6., 1.), (5., 1.)]);
        let d = Drawing {
            contours: vec![sq.clone(), tie, sq.clone()],
            styling: Styling {
                shapes: vec![crate::model::Shape::new(None, Default::default()); 3],
                shape_of: vec![0, 1, 2],
            },
            view_box: kurbo::Rect::new(0.0, 0.0, 6.0, 2.0),
            dropped: Vec::new(),
        };
        let (r, report) = resolve_shapes(&d, &[1]);
        assert_eq!(report, vec![(1, 1, 2)]);
        assert_eq!(r.contours.len(), 4);
        assert_eq!(r.styling.shape_of, vec![0, 1, 1, 2]);
        assert_eq!(r.contours[0], sq);
        assert_eq!(r.contours[3], sq);
    }
}
