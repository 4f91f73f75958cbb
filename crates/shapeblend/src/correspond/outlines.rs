//! Corresponding keys of closed and open outlines, as they come from files.
//!
//! A drawing mixes closed contours (filled regions and their holes) and open paths (strokes).
//! [`correspond_outlines`] makes one list of contour pairs ready for
//! [`ShapeBlend`](crate::ShapeBlend) out of two such keys:
//!
//! * the **closed** contours are paired and matched as [`correspond_contours_pinned`] does
//!   (pairing by [`PairBy`], each pair by [`correspond`]); a closed contour without a partner
//!   grows from, or shrinks to, a point of its nearest partner ([`collapsed_partner`](super::collapsed_partner));
//! * the **open** paths are paired by order and matched by arc length ([`correspond_open`]); an
//!   open path without a partner grows from, or shrinks to, its own first point;
//! * the closed pairs come first, in the order of the pairing, then the open ones.
//!
//! **Contour numbers** — of pins, in errors, in [`OutlineMatch::from`] — are indices into the
//! given slices, closed contours and open paths alike (the order of the file a key was read
//! from), not into the closed contours alone.

use super::error::{CorrespondError, Key};
use super::{
    correspond, correspond_contours_pinned, correspond_open, ContourMatch, CorrespondOptions,
    Correspondence, PairBy,
};
use crate::{ContourPair, Outline, Polyline, Ring};

/// One contour pair of [`correspond_outlines`].
#[derive(Clone, Debug, PartialEq)]
pub struct OutlineMatch {
    /// The pair, ready to blend (its outlines name output contour `k`, the index of this match).
    pub pair: ContourPair,
    /// The contour of the first key and of the second that the pair comes from; `None` for the
    /// missing partner of a contour that grows or shrinks.
    pub from: (Option<usize>, Option<usize>),
    /// The correspondence of a matched closed pair (whether the second key was reversed, where
    /// every output vertex comes from); `None` for open paths and unpartnered contours.
    pub correspondence: Option<Correspondence>,
}

/// Pairs and matches the outlines of two keys, closed contours and open paths alike:
///
/// * the closed contours are paired and matched as [`correspond_contours_pinned`] does; one
///   without a partner grows from, or shrinks to, a point of its nearest partner;
/// * the open paths are paired by order and matched by arc length ([`correspond_open`]); one
///   without a partner grows from, or shrinks to, its own first point;
/// * the closed pairs come first, in the order of the pairing, then the open ones.
///
/// Contour numbers — of pins, in errors, in [`OutlineMatch::from`] — are indices into `a` and
/// `b` (the order of the files the keys were read from), open paths counted.
///
/// A pin `(C, I, J)` sends vertex `I` of contour `C` of `a` (a closed contour) to vertex `J` of
/// the contour it is paired with. When each key is a single closed contour, `opts.pins` apply
/// to it too and errors are not wrapped with contour numbers (there is only one pair).
///
/// Errors: those of [`correspond_contours_pinned`], renumbered to the keys' contours;
/// [`CorrespondError::PinOnOpenPath`] for a pin on an open path; and
/// [`CorrespondError::Unblendable`] should a matched contour not make a valid outline.
///
/// ```
/// use kurbo::Point;
/// use shapeblend::correspond::{correspond_outlines, CorrespondOptions, PairBy};
/// use shapeblend::{ContourPair, Outline, Polyline, Ring};
/// let square = |s: f64| Ring::new(vec![Point::new(0., 0.), Point::new(s, 0.), Point::new(s, s), Point::new(0., s)]);
/// let stroke = Polyline::new(vec![Point::new(0., 5.), Point::new(4., 5.)])?;
/// // The first key: a stroke, then a square; the second: a bigger square only.
/// let a = [Outline::Open(stroke), Outline::Closed(square(4.)?)];
/// let b = [Outline::Closed(square(6.)?)];
/// let m = correspond_outlines(&a, &b, PairBy::AreaAndPosition, &CorrespondOptions::default(), &[]).unwrap();
/// assert_eq!(m[0].from, (Some(1), Some(0)));
/// assert!(matches!(m[0].pair, ContourPair::Matched(Outline::Closed(_), Outline::Closed(_))));
/// // The stroke has no partner: it shrinks to its first point.
/// assert_eq!(m[1].from, (Some(0), None));
/// assert!(matches!(m[1].pair, ContourPair::Shrinks { to, .. } if to == Point::new(0., 5.)));
/// # Ok::<(), shapeblend::Error>(())
/// ```
pub fn correspond_outlines(
    a: &[Outline],
    b: &[Outline],
    by: PairBy,
    opts: &CorrespondOptions,
    pins: &[(usize, usize, usize)],
) -> Result<Vec<OutlineMatch>, CorrespondError> {
    let closed = |key: &[Outline]| -> Vec<(usize, Vec<kurbo::Point>)> {
        key.iter()
            .enumerate()
            .filter_map(|(k, o)| match o {
                Outline::Closed(r) => Some((k, r.points().to_vec())),
                Outline::Open(_) => None,
            })
            .collect()
    };
    let (ca, cb) = (closed(a), closed(b));
    // Pins in the closed contours' numbering.
    let mut closed_pins = Vec::with_capacity(pins.len());
    for &pin in pins {
        match a.get(pin.0) {
            None => {
                return Err(CorrespondError::PinContourOutOfRange {
                    pin,
                    count: a.len(),
                })
            }
            Some(Outline::Open(_)) => return Err(CorrespondError::PinOnOpenPath { pin }),
            Some(Outline::Closed(_)) => {
                let k = ca.iter().position(|(n, _)| *n == pin.0).unwrap_or(0);
                closed_pins.push((k, pin.1, pin.2));
            }
        }
    }
    let first = |k: usize| ca.get(k).map_or(k, |c| c.0);
    let second = |k: usize| cb.get(k).map_or(k, |c| c.0);
    let (ra, rb): (Vec<_>, Vec<_>) = (
        ca.iter().map(|c| c.1.clone()).collect(),
        cb.iter().map(|c| c.1.clone()).collect(),
    );
    let matches = if ra.is_empty() && rb.is_empty() {
        Vec::new()
    } else if a.len() == 1 && b.len() == 1 && ra.len() == 1 && rb.len() == 1 {
        // One closed contour each: the lone pair, matched with every pin, its errors unwrapped.
        let options = CorrespondOptions {
            pins: opts
                .pins
                .iter()
                .copied()
                .chain(closed_pins.iter().map(|&(_, i, j)| (i, j)))
                .collect(),
            ..opts.clone()
        };
        vec![ContourMatch::Matched {
            a: 0,
            b: 0,
            correspondence: correspond(&ra[0], &rb[0], &options)?,
        }]
    } else {
        correspond_contours_pinned(&ra, &rb, by, opts, &closed_pins)
            .map_err(|e| e.renumber_contours(&first, &second))?
    };
    let mut out = Vec::with_capacity(matches.len() + a.len().max(b.len()));
    let unblendable = |e| CorrespondError::Unblendable(Box::new(e));
    let ring = |points, k| {
        Ring::with_contour(points, k)
            .map(Outline::Closed)
            .map_err(unblendable)
    };
    let polyline = |points, k| {
        Polyline::with_contour(points, k)
            .map(Outline::Open)
            .map_err(unblendable)
    };
    for item in matches {
        let k = out.len();
        out.push(match item {
            ContourMatch::Matched {
                a: i,
                b: j,
                correspondence: c,
            } => OutlineMatch {
                pair: ContourPair::Matched(ring(c.a.clone(), k)?, ring(c.b.clone(), k)?),
                from: (Some(first(i)), Some(second(j))),
                correspondence: Some(c),
            },
            ContourMatch::GrowsFrom { b: j, pair, .. } => OutlineMatch {
                pair: ContourPair::Grows {
                    to: ring(pair.ring, k)?,
                    from: pair.point,
                },
                from: (None, Some(second(j))),
                correspondence: None,
            },
            ContourMatch::ShrinksTo { a: i, pair, .. } => OutlineMatch {
                pair: ContourPair::Shrinks {
                    from: ring(pair.ring, k)?,
                    to: pair.point,
                },
                from: (Some(first(i)), None),
                correspondence: None,
            },
        });
    }
    let open = |key: &[Outline]| -> Vec<(usize, Polyline)> {
        key.iter()
            .enumerate()
            .filter_map(|(k, o)| match o {
                Outline::Open(p) => Some((k, p.clone())),
                Outline::Closed(_) => None,
            })
            .collect()
    };
    let (oa, ob) = (open(a), open(b));
    for idx in 0..oa.len().max(ob.len()) {
        let k = out.len();
        out.push(match (oa.get(idx), ob.get(idx)) {
            (Some((ia, pa)), Some((jb, pb))) => {
                let (x, y) = correspond_open(pa.points(), pb.points()).ok_or_else(|| {
                    CorrespondError::ZeroPerimeter { key: Key::First }.in_contour(*ia)
                })?;
                OutlineMatch {
                    pair: ContourPair::Matched(polyline(x, k)?, polyline(y, k)?),
                    from: (Some(*ia), Some(*jb)),
                    correspondence: None,
                }
            }
            (Some((ia, pa)), None) => OutlineMatch {
                pair: ContourPair::Shrinks {
                    to: pa.points()[0],
                    from: Outline::Open(pa.clone()),
                },
                from: (Some(*ia), None),
                correspondence: None,
            },
            (None, Some((jb, pb))) => OutlineMatch {
                pair: ContourPair::Grows {
                    from: pb.points()[0],
                    to: Outline::Open(pb.clone()),
                },
                from: (None, Some(*jb)),
                correspondence: None,
            },
            (None, None) => continue,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Point;

    fn square(x: f64, s: f64) -> Vec<Point> {
        vec![
            Point::new(x, 0.),
            Point::new(x + s, 0.),
            Point::new(x + s, s),
            Point::new(x, s),
        ]
    }

    fn closed(p: Vec<Point>) -> Outline {
        Outline::Closed(Ring::new(p).unwrap())
    }

    fn open(p: Vec<Point>) -> Outline {
        Outline::Open(Polyline::new(p).unwrap())
    }

    /// The closed contours match as `correspond_contours_pinned` matches them alone; contour
    /// numbers (pins, `from`) count the open paths too.
    #[test]
    fn closed_contours_match_as_alone_numbered_with_the_open_ones() {
        let path = vec![Point::new(0., 9.), Point::new(3., 9.), Point::new(5., 8.)];
        let a = [
            open(path.clone()),
            closed(square(0., 4.)),
            closed(square(6., 1.)),
        ];
        let b = [closed(square(0., 4.)), closed(square(6., 1.)), open(path)];
        let opts = CorrespondOptions::default();
        let m = correspond_outlines(&a, &b, PairBy::Order, &opts, &[(2, 0, 2)]).unwrap();
        let alone = correspond_contours_pinned(
            &[square(0., 4.), square(6., 1.)],
            &[square(0., 4.), square(6., 1.)],
            PairBy::Order,
            &opts,
            &[(1, 0, 2)],
        )
        .unwrap();
        let from: Vec<_> = m.iter().map(|x| x.from).collect();
        assert_eq!(
            from,
            [(Some(1), Some(0)), (Some(2), Some(1)), (Some(0), Some(2))]
        );
        for (x, y) in m.iter().zip(&alone) {
            let ContourMatch::Matched { correspondence, .. } = y else {
                panic!("{y:?}")
            };
            assert_eq!(x.correspondence.as_ref(), Some(correspondence));
        }
        // The pin on contour 2 of the first key: its vertex 0 travels to vertex 2 of its partner.
        let c = m[1].correspondence.as_ref().unwrap();
        let k = c.a.iter().position(|p| *p == Point::new(6., 0.)).unwrap();
        assert_eq!(c.b[k], Point::new(7., 1.));
        assert!(matches!(
            m[2].pair,
            ContourPair::Matched(Outline::Open(_), Outline::Open(_))
        ));
    }

    #[test]
    fn pins_name_contours_of_the_key() {
        let a = [
            open(vec![Point::ZERO, Point::new(1., 1.)]),
            closed(square(0., 4.)),
        ];
        let b = [closed(square(0., 4.))];
        let opts = CorrespondOptions::default();
        let e = correspond_outlines(&a, &b, PairBy::Order, &opts, &[(0, 0, 0)]).unwrap_err();
        assert_eq!(e, CorrespondError::PinOnOpenPath { pin: (0, 0, 0) });
        let e = correspond_outlines(&a, &b, PairBy::Order, &opts, &[(2, 0, 0)]).unwrap_err();
        assert_eq!(
            e,
            CorrespondError::PinContourOutOfRange {
                pin: (2, 0, 0),
                count: 2
            }
        );
        // A pin out of range on the pair names the key's contour 1, not the closed contour 0.
        let e = correspond_outlines(&a, &b, PairBy::Order, &opts, &[(1, 0, 9)]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("contour 1 of the first key / contour 0 of the second key: pin"),
            "{e}"
        );
    }

    #[test]
    fn unpartnered_open_paths_grow_from_their_first_point() {
        let path = vec![Point::new(2., 9.), Point::new(3., 9.)];
        let a = [closed(square(0., 4.))];
        let b = [closed(square(0., 4.)), open(path.clone())];
        let m =
            correspond_outlines(&a, &b, PairBy::Order, &CorrespondOptions::default(), &[]).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m[1].from, (None, Some(1)));
        assert_eq!(
            m[1].pair,
            ContourPair::Grows {
                to: open(path),
                from: Point::new(2., 9.)
            }
        );
    }
}
