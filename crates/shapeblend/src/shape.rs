//! Shapes of several contours, each blended on its own.
//!
//! A shape is a list of contours: closed rings ([`Ring`]) and open polylines ([`Polyline`]).
//! Contours are blended pairwise, each with its own anchor and angle line. A contour without a
//! partner in the other key (an eye that opens, a hole that closes) grows from, or shrinks to,
//! a point: its in-between at `t` is the contour scaled about that point by `t` (growing) or
//! `1 − t` (shrinking). A ring collapsed to a point has no intrinsic form, so this similarity
//! is the natural blend there.

use kurbo::Point;

use crate::blend::{frame_times, Blend, BlendOptions, Frame, FrameDiagnostics};
use crate::error::{Error, Result};
use crate::open::{OpenBlend, Polyline};
use crate::ring::Ring;

/// One contour of a key: closed or open.
#[derive(Clone, Debug, PartialEq)]
pub enum Outline {
    /// A closed ring.
    Closed(Ring),
    /// An open polyline.
    Open(Polyline),
}

impl Outline {
    /// The points.
    pub fn points(&self) -> &[Point] {
        match self {
            Outline::Closed(r) => r.points(),
            Outline::Open(p) => p.points(),
        }
    }
}

/// How one contour travels from the first key to the second.
#[derive(Clone, Debug, PartialEq)]
pub enum ContourPair {
    /// Compatible contours (same kind and count; vertex `i` travels to vertex `i`).
    Matched(Outline, Outline),
    /// A contour of the second key only, growing from `from` (in the second key's frame).
    Grows {
        /// The contour as it is in the second key.
        to: Outline,
        /// The point it grows from.
        from: Point,
    },
    /// A contour of the first key only, shrinking to `to`.
    Shrinks {
        /// The contour as it is in the first key.
        from: Outline,
        /// The point it shrinks to.
        to: Point,
    },
}

#[derive(Clone, Debug)]
enum Part {
    Closed(Box<Blend>),
    Open(Box<OpenBlend>),
    Scale {
        points: Vec<Point>,
        centre: Point,
        grows: bool,
    },
}

/// The blend of two shapes, contour by contour.
#[derive(Clone, Debug)]
pub struct ShapeBlend {
    parts: Vec<Part>,
}

/// One in-between of a [`ShapeBlend`].
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeFrame {
    /// Blend parameter.
    pub t: f64,
    /// One frame per contour.
    pub contours: Vec<Frame>,
}

impl ContourPair {
    /// Whether the pair's contours are open polylines (the options they take differ: a
    /// polyline is placed by a vertex and an edge).
    pub fn is_open(&self) -> bool {
        matches!(
            self,
            ContourPair::Matched(Outline::Open(_), _)
                | ContourPair::Grows {
                    to: Outline::Open(_),
                    ..
                }
                | ContourPair::Shrinks {
                    from: Outline::Open(_),
                    ..
                }
        )
    }
}

/// Contours that turn by a half turn go round the way the largest contour goes.
///
/// A half turn has no sense of its own: a `6` turned into a `9` turns its outline and its
/// counter by ±π each, and which sign each contour's angle line takes (section 3) is decided
/// by rounding. Turned opposite ways, the counter leaves the outline half way. So every
/// matched closed contour whose rotation ([`Blend::rotation`]) is within
/// [`TURN_MARGIN`](crate::correspond::TURN_MARGIN) of a half turn, and nearer the largest
/// contour's (by the first key's area) the other way round, is built again with a whole turn
/// the other way (`turns = ∓1`); a contour given turns of its own is left as it is.
fn half_turns_agree(
    mut parts: Vec<Part>,
    pairs: &[ContourPair],
    options: &impl Fn(usize) -> BlendOptions,
) -> Result<Vec<Part>> {
    use std::f64::consts::{PI, TAU};
    let reference = parts
        .iter()
        .filter_map(|p| match p {
            Part::Closed(b) => Some((b.key_a().signed_area().abs(), b.rotation()?)),
            _ => None,
        })
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, rotation)| rotation);
    let Some(reference) = reference else {
        return Ok(parts);
    };
    for (k, part) in parts.iter_mut().enumerate() {
        let Part::Closed(blend) = part else { continue };
        let Some(rotation) = blend.rotation() else {
            continue;
        };
        let other_way = rotation - TAU.copysign(rotation);
        let half_turn = rotation.abs() > PI - crate::correspond::TURN_MARGIN;
        if !half_turn || (other_way - reference).abs() >= (rotation - reference).abs() {
            continue;
        }
        let mut o = options(k);
        if o.turns != 0 {
            continue;
        }
        o.turns = if rotation > 0.0 { -1 } else { 1 };
        if let Some(ContourPair::Matched(Outline::Closed(a), Outline::Closed(b))) = pairs.get(k) {
            **blend = Blend::for_contour(a, b, &o, k)?;
        }
    }
    Ok(parts)
}

impl ShapeBlend {
    /// Precompute the blend of contour pairs, `pairs[k]` blended with `options(k)` (contour `k`
    /// in messages). Options per pair serve settings that belong to one contour, such as
    /// [`BlendOptions::distances`], which name its vertices, and those of open polylines
    /// ([`ContourPair::is_open`]); `|_| options.clone()` blends every pair alike. Pairs that
    /// grow or shrink are scaled linearly about their point and take no options.
    ///
    /// ```
    /// use kurbo::Point;
    /// use shapeblend::{BlendOptions, ContourPair, Outline, Ring, ShapeBlend};
    /// let ring = |s: f64, x: f64| {
    ///     let p = [(0., 0.), (s, 0.), (s, s), (0., s)].map(|(a, b)| Point::new(a + x, b));
    ///     Outline::Closed(Ring::new(p.to_vec()).unwrap())
    /// };
    /// let pairs = [
    ///     ContourPair::Matched(ring(2., 0.), ring(4., 0.)),
    ///     ContourPair::Matched(ring(1., 9.), ring(1., 9.)),
    /// ];
    /// // Keep the diagonal 0–2 of the first contour only.
    /// let keep = BlendOptions { distances: vec![(0, 2)], ..BlendOptions::default() };
    /// let blend = ShapeBlend::new(&pairs, |k| if k == 0 { keep.clone() } else { BlendOptions::default() })?;
    /// let mid = blend.at(0.5)?;
    /// let d = (mid.contours[0].points[2] - mid.contours[0].points[0]).hypot();
    /// assert!((d - 3.0 * 2f64.sqrt()).abs() < 1e-6);
    /// # Ok::<(), shapeblend::Error>(())
    /// ```
    pub fn new(
        pairs: &[ContourPair],
        options: impl Fn(usize) -> BlendOptions,
    ) -> Result<ShapeBlend> {
        let parts = pairs
            .iter()
            .enumerate()
            .map(|(k, pair)| {
                Ok(match pair {
                    ContourPair::Matched(Outline::Closed(a), Outline::Closed(b)) => {
                        Part::Closed(Box::new(Blend::for_contour(a, b, &options(k), k)?))
                    }
                    ContourPair::Matched(Outline::Open(a), Outline::Open(b)) => {
                        Part::Open(Box::new(OpenBlend::new(a, b, &options(k), k)?))
                    }
                    ContourPair::Matched(..) => {
                        return Err(Error::ClosedOpenMismatch { contour: k })
                    }
                    ContourPair::Grows { to, from } => Part::Scale {
                        points: to.points().to_vec(),
                        centre: *from,
                        grows: true,
                    },
                    ContourPair::Shrinks { from, to } => Part::Scale {
                        points: from.points().to_vec(),
                        centre: *to,
                        grows: false,
                    },
                })
            })
            .collect::<Result<Vec<Part>>>()?;
        let parts = half_turns_agree(parts, pairs, &options)?;
        Ok(ShapeBlend { parts })
    }

    /// The blends of the matched closed contours.
    pub fn contours(&self) -> impl Iterator<Item = &Blend> {
        self.parts.iter().filter_map(|p| match p {
            Part::Closed(b) => Some(b.as_ref()),
            _ => None,
        })
    }

    /// The blends of the matched open polylines, with their contour numbers.
    pub fn open_contours(&self) -> impl Iterator<Item = (usize, &OpenBlend)> {
        self.parts.iter().enumerate().filter_map(|(k, p)| match p {
            Part::Open(b) => Some((k, b.as_ref())),
            _ => None,
        })
    }

    /// Number of contours.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// The in-between at `t`.
    pub fn at(&self, t: f64) -> Result<ShapeFrame> {
        let contours = self
            .parts
            .iter()
            .map(|part| match part {
                Part::Closed(b) => b.at(t),
                Part::Open(b) => b.at(t),
                Part::Scale {
                    points,
                    centre,
                    grows,
                } => {
                    let s = if *grows { t } else { 1.0 - t };
                    Ok(Frame {
                        t,
                        points: points
                            .iter()
                            .map(|p| *centre + s * (*p - *centre))
                            .collect(),
                        diagnostics: FrameDiagnostics::default(),
                    })
                }
            })
            .collect::<Result<_>>()?;
        Ok(ShapeFrame { t, contours })
    }

    /// `count` evenly spaced in-betweens (see [`frame_times`]).
    pub fn frames(&self, count: usize) -> impl Iterator<Item = Result<ShapeFrame>> + '_ {
        frame_times(count).map(move |t| self.at(t))
    }
}
