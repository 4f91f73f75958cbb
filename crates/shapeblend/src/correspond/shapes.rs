//! Corresponding whole shapes: pairing their contours, then matching each pair.

use kurbo::Point;

use super::contours::{collapsed_partner, pair_contours, CollapsedPartner, PairBy, Pairing};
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
        /// The nearest contour of the second shape (see [`Pairing::ShrinksTo`]).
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
/// exactly one contour ([`CorrespondOptions::per_contour_pair`]); to pin contours of
/// multi-contour shapes, use [`correspond_contours_pinned`]. Errors about a pair are wrapped in
/// [`CorrespondError::InPair`], naming its contour in each shape.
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
    correspond_contours_pinned(a, b, by, opts, &[])
}

/// As [`correspond_contours`], with pins per contour: a pin `(C, I, J)` sends vertex `I` of
/// contour `C` of `a` to vertex `J` of the contour of `b` that contour `C` is paired with. The
/// pins of each pair are added to those of [`CorrespondOptions::per_contour_pair`] (which keeps
/// `opts.pins` only when both shapes have one contour) and must satisfy the rules of
/// [`CorrespondOptions::pins`] for that pair.
///
/// Errors besides those of [`correspond_contours`]:
/// [`CorrespondError::PinContourOutOfRange`] when `C` is not a contour of `a`, and
/// [`CorrespondError::PinnedContourUnpaired`] when the pairing leaves contour `C` without a
/// partner; a pin whose `I` or `J` does not exist in its pair is a
/// [`CorrespondError::PinOutOfRange`] wrapped in [`CorrespondError::InPair`].
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::{correspond_contours_pinned, ContourMatch, CorrespondOptions, PairBy};
/// let square = |x: f64, s: f64| vec![Point::new(x, 0.), Point::new(x + s, 0.), Point::new(x + s, s), Point::new(x, s)];
/// let a = vec![square(0., 4.), square(6., 1.)];
/// let b = vec![square(0., 4.), square(6., 1.)];
/// // Vertex 0 of the small square goes to vertex 2 of its partner.
/// let m = correspond_contours_pinned(&a, &b, PairBy::Order, &CorrespondOptions::default(), &[(1, 0, 2)]).unwrap();
/// let ContourMatch::Matched { a: 1, b: 1, correspondence: c } = &m[1] else { panic!() };
/// let k = c.a.iter().position(|p| *p == a[1][0]).unwrap();
/// assert_eq!(c.b[k], b[1][2]);
/// ```
pub fn correspond_contours_pinned(
    a: &[Vec<Point>],
    b: &[Vec<Point>],
    by: PairBy,
    opts: &CorrespondOptions,
    pins: &[(usize, usize, usize)],
) -> Result<Vec<ContourMatch>, CorrespondError> {
    if let Some(&pin) = pins.iter().find(|p| p.0 >= a.len()) {
        return Err(CorrespondError::PinContourOutOfRange {
            pin,
            count: a.len(),
        });
    }
    let per_pair = opts.per_contour_pair(a.len(), b.len());
    let pairs = pair_contours(a, b, by)?;
    let paired = |c: usize| {
        pairs
            .iter()
            .any(|p| matches!(p, Pairing::Matched { a: i, .. } if *i == c))
    };
    if let Some(&pin) = pins.iter().find(|p| !paired(p.0)) {
        return Err(CorrespondError::PinnedContourUnpaired { pin });
    }
    pairs
        .into_iter()
        .map(|pair| match pair {
            Pairing::Matched { a: i, b: j } => {
                let mut options = per_pair.clone();
                let own = pins.iter().filter(|p| p.0 == i).map(|p| (p.1, p.2));
                options.pins.extend(own);
                correspond(&a[i], &b[j], &options)
                    .map(|correspondence| ContourMatch::Matched {
                        a: i,
                        b: j,
                        correspondence,
                    })
                    .map_err(|e| e.in_pair(i, j))
            }
            Pairing::ShrinksTo { a: i, near, point } => Ok(ContourMatch::ShrinksTo {
                a: i,
                near,
                pair: collapsed_partner(&a[i], point),
            }),
            Pairing::GrowsFrom { b: j, near, point } => Ok(ContourMatch::GrowsFrom {
                b: j,
                near,
                pair: collapsed_partner(&b[j], point),
            }),
        })
        .collect()
}
