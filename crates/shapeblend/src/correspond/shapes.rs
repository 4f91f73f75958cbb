//! Corresponding whole shapes: pairing their contours, then matching each pair.

use kurbo::Point;

use super::contours::{collapsed_partner, pair_contours, CollapsedPartner, ContourPair, PairBy};
use super::error::CorrespondError;
use super::{correspond, CorrespondOptions, Correspondence};

/// One contour pair of two shapes, matched.
#[derive(Clone, Debug, PartialEq)]
pub enum ContourMatch {
    /// Contour `a` of the first shape and contour `b` of the second, matched by least work.
    Matched {
        /// Contour index in the first shape.
        a: usize,
        /// Contour index in the second shape.
        b: usize,
        /// Their correspondence.
        correspondence: Correspondence,
    },
    /// Contour `a` of the first shape shrinks to a point; blend `pair` linearly.
    ShrinksTo {
        /// Contour index in the first shape.
        a: usize,
        /// The nearest contour of the second shape (see [`ContourPair::ShrinksTo`]).
        near: Option<usize>,
        /// The contour and its collapsed copy (`pair.ring` is the first key).
        pair: CollapsedPartner,
    },
    /// Contour `b` of the second shape grows from a point; blend `pair` linearly.
    GrowsFrom {
        /// Contour index in the second shape.
        b: usize,
        /// The nearest contour of the first shape.
        near: Option<usize>,
        /// The contour and its collapsed copy (`pair.collapsed` is the first key).
        pair: CollapsedPartner,
    },
}

/// Pairs the contours of shapes `a` and `b` ([`pair_contours`]) and matches every pair with
/// [`correspond`]; unpartnered contours get their [`collapsed_partner`].
///
/// `opts.pins` name vertices of single contours, so they are used only when both shapes have
/// exactly one contour; with several contours, call [`correspond`] on a pair to pin it. Errors
/// about a pair are wrapped with the index of its contour in the first shape.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::{correspond_contours, ContourMatch, CorrespondOptions, PairBy};
/// let square = |x: f64, s: f64| vec![Point::new(x, 0.), Point::new(x + s, 0.), Point::new(x + s, s), Point::new(x, s)];
/// let a = vec![square(0., 4.)];
/// let b = vec![square(0., 4.), square(6., 1.)];
/// let m = correspond_contours(&a, &b, PairBy::AreaAndPosition, &CorrespondOptions::default()).unwrap();
/// assert!(matches!(m[0], ContourMatch::Matched { a: 0, b: 0, .. }));
/// assert!(matches!(m[1], ContourMatch::GrowsFrom { b: 1, near: Some(0), .. }));
/// ```
pub fn correspond_contours(
    a: &[Vec<Point>],
    b: &[Vec<Point>],
    by: PairBy,
    opts: &CorrespondOptions,
) -> Result<Vec<ContourMatch>, CorrespondError> {
    let per_pair = opts.per_contour_pair(a.len(), b.len());
    pair_contours(a, b, by)?
        .into_iter()
        .map(|pair| match pair {
            ContourPair::Matched { a: i, b: j } => correspond(&a[i], &b[j], &per_pair)
                .map(|correspondence| ContourMatch::Matched {
                    a: i,
                    b: j,
                    correspondence,
                })
                .map_err(|e| e.in_contour(i)),
            ContourPair::ShrinksTo { a: i, near, point } => Ok(ContourMatch::ShrinksTo {
                a: i,
                near,
                pair: collapsed_partner(&a[i], point),
            }),
            ContourPair::GrowsFrom { b: j, near, point } => Ok(ContourMatch::GrowsFrom {
                b: j,
                near,
                pair: collapsed_partner(&b[j], point),
            }),
        })
        .collect()
}
