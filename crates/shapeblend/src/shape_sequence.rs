//! Shapes of several contours through more than two keys: contour tracks.
//!
//! Keys drawn as real drawings do not all have the same contours: a speed line appears, a
//! crescent moon has one contour and a gibbous one another. The contours of each key are paired
//! with those of the next ([`pair_contours`], by relative area and position or by order; open
//! paths by order), and the pairs chain into **tracks**: a track is one contour of the character, drawn in a run of
//! consecutive keys `f … l`. Within its run a track moves through its keys as a
//! [`KeySequence`] does (one structure for all its keys by [`correspond_keys`], or for open
//! paths by arc length, [`correspond_open_keys`]; C¹ splines through them); in the segment
//! before its first key it grows from a point (scaled about the point its pairing gives, as
//! two-key blends grow an unpartnered contour; an open path about its first point), and in the
//! segment after its last it shrinks to one; further away it is that point (it draws nothing). Every
//! track has the same vertex count in every frame, so the frames animate.

use kurbo::Point;

use crate::correspond::{
    correspond_keys, correspond_open_keys, pair_contours, CorrespondOptions, PairBy, Pairing,
};
use crate::error::{Error, Result};
use crate::ring::Ring;
use crate::{BlendOptions, FrameDiagnostics, KeySequence, Outline, Polyline};

/// One contour of the character through a sequence of keys.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// The first key it is drawn in.
    pub first_key: usize,
    /// Its contour in each key of its run: `contours[i]` in key `first_key + i`.
    pub contours: Vec<usize>,
    /// The point it grows from in the segment before its first key (`None` from key 0).
    pub grows_from: Option<Point>,
    /// The point it shrinks to in the segment after its last key (`None` to the last key).
    pub shrinks_to: Option<Point>,
    /// Whether it is a closed contour (else an open path).
    pub closed: bool,
}

impl Track {
    /// The last key it is drawn in.
    pub fn last_key(&self) -> usize {
        self.first_key + self.contours.len() - 1
    }
}

#[derive(Clone, Debug)]
enum Motion {
    /// Drawn in two keys or more.
    Keys(Box<KeySequence>),
    /// Drawn in one key only.
    Still(Vec<Point>),
}

/// Shapes of several closed contours through `N ≥ 2` keys at increasing times.
#[derive(Clone, Debug)]
pub struct ShapeSequence {
    times: Vec<f64>,
    tracks: Vec<Track>,
    /// Each track's keys, matched into one structure (one ring or polyline per key it is
    /// drawn in).
    matched: Vec<Vec<Vec<Point>>>,
    /// Whole extra turns per segment between keys.
    turns: Vec<i32>,
    motions: Vec<Motion>,
}

impl ShapeSequence {
    /// The tracks of `keys` (each a list of outlines) at `times`: closed contours paired key to
    /// key `by` their area and position or their order and matched with `correspond`, open
    /// paths paired by order and matched by arc length; rings blended with `blend` and open
    /// paths with `open` (the options of [`KeySequence`]), with `turns[k]` whole extra turns in the
    /// segment from key `k` to key `k + 1` (empty: [`BlendOptions::turns`] in every segment).
    /// Errors name the track (its index in [`ShapeSequence::tracks`]) as the contour.
    pub fn new(
        keys: &[Vec<Outline>],
        times: &[f64],
        by: PairBy,
        correspond: &CorrespondOptions,
        (blend, open): (&BlendOptions, &BlendOptions),
        turns: &[i32],
    ) -> Result<ShapeSequence> {
        if keys.len() < 2 || times.len() != keys.len() {
            return Err(Error::InvalidOption(format!(
                "a key sequence needs at least two keys and one time per key ({} keys, {} times)",
                keys.len(),
                times.len()
            )));
        }
        let every = vec![blend.turns; keys.len() - 1];
        let turns = if turns.is_empty() { &every[..] } else { turns };
        if turns.len() + 1 != keys.len() {
            return Err(Error::InvalidOption(format!(
                "{} turn counts for {} segments between keys",
                turns.len(),
                keys.len() - 1
            )));
        }
        // Each key's closed contours and open paths, by their index in the key.
        let kinds = |key: &[Outline], closed: bool| -> Vec<usize> {
            (0..key.len())
                .filter(|&c| matches!(key[c], Outline::Closed(_)) == closed)
                .collect()
        };
        let mut tracks: Vec<Track> = Vec::new();
        let mut current: Vec<Option<usize>> = vec![None; keys[0].len()];
        for (c, slot) in current.iter_mut().enumerate() {
            *slot = Some(tracks.len());
            tracks.push(Track {
                first_key: 0,
                contours: vec![c],
                grows_from: None,
                shrinks_to: None,
                closed: matches!(keys[0][c], Outline::Closed(_)),
            });
        }
        for k in 0..keys.len() - 1 {
            let (a, b) = (&keys[k], &keys[k + 1]);
            let mut next = vec![None; b.len()];
            // Closed contours by the pairing, as indices into the key's outlines.
            let (ca, cb) = (kinds(a, true), kinds(b, true));
            let points = |key: &[Outline], list: &[usize]| -> Vec<Vec<Point>> {
                list.iter().map(|&c| key[c].points().to_vec()).collect()
            };
            let pairs = pair_contours(&points(a, &ca), &points(b, &cb), by).map_err(|e| {
                Error::Correspondence {
                    what: format!("keys {k} and {}", k + 1),
                    source: Box::new(e),
                }
            })?;
            let mut moves: Vec<(Option<usize>, Option<usize>, Option<Point>)> = pairs
                .into_iter()
                .map(|p| match p {
                    Pairing::Matched { a, b } => (Some(ca[a]), Some(cb[b]), None),
                    Pairing::ShrinksTo { a, point, .. } => (Some(ca[a]), None, Some(point)),
                    Pairing::GrowsFrom { b, point, .. } => (None, Some(cb[b]), Some(point)),
                })
                .collect();
            // Open paths by order; an extra one grows from, or shrinks to, its first point.
            let (oa, ob) = (kinds(a, false), kinds(b, false));
            for i in 0..oa.len().max(ob.len()) {
                moves.push(match (oa.get(i), ob.get(i)) {
                    (Some(&x), Some(&y)) => (Some(x), Some(y), None),
                    (Some(&x), None) => (Some(x), None, Some(a[x].points()[0])),
                    (None, Some(&y)) => (None, Some(y), Some(b[y].points()[0])),
                    (None, None) => continue,
                });
            }
            for (from, to, point) in moves {
                match (from, to) {
                    (Some(x), Some(y)) => {
                        if let Some(t) = current[x] {
                            tracks[t].contours.push(y);
                            next[y] = Some(t);
                        }
                    }
                    (Some(x), None) => {
                        if let Some(t) = current[x] {
                            tracks[t].shrinks_to = point;
                        }
                    }
                    (None, Some(y)) => {
                        next[y] = Some(tracks.len());
                        tracks.push(Track {
                            first_key: k + 1,
                            contours: vec![y],
                            grows_from: point,
                            shrinks_to: None,
                            closed: matches!(b[y], Outline::Closed(_)),
                        });
                    }
                    (None, None) => {}
                }
            }
            current = next;
        }
        // One structure per track for all the keys it is drawn in.
        let mut matched = Vec::with_capacity(tracks.len());
        for (id, track) in tracks.iter().enumerate() {
            let rings: Vec<Vec<Point>> = track
                .contours
                .iter()
                .enumerate()
                .map(|(i, &c)| keys[track.first_key + i][c].points().to_vec())
                .collect();
            let fail = |source| Error::Correspondence {
                what: format!("contour {id}"),
                source: Box::new(source),
            };
            matched.push(match (rings.len(), track.closed) {
                (1, _) => rings,
                (_, true) => correspond_keys(&rings, correspond).map_err(fail)?,
                (_, false) => correspond_open_keys(&rings).ok_or_else(|| {
                    fail(crate::correspond::CorrespondError::ZeroPerimeter {
                        key: crate::Key::First,
                    })
                })?,
            });
        }
        let motions = motions(&tracks, &matched, times, turns, (blend, open))?;
        Ok(ShapeSequence {
            times: times.to_vec(),
            tracks,
            matched,
            turns: turns.to_vec(),
            motions,
        })
    }

    /// The same tracks and matching blended with other options (`blend` for rings, `open`
    /// for open paths): straight paths beside the intrinsic ones, say, without matching the
    /// keys again.
    pub fn with_options(
        &self,
        (blend, open): (&BlendOptions, &BlendOptions),
    ) -> Result<ShapeSequence> {
        let motions = motions(
            &self.tracks,
            &self.matched,
            &self.times,
            &self.turns,
            (blend, open),
        )?;
        Ok(ShapeSequence {
            motions,
            ..self.clone()
        })
    }

    /// The tracks, in the order of the frames' contours: first those of the first key's
    /// contours, in its order, then the ones that appear later, in order of appearance.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// The tracks (by index) whose open paths the size guard put on straight lines through
    /// their keys ([`KeySequence::straightened`]), with the ratio of size that tripped it.
    pub fn straightened(&self) -> Vec<(usize, f64)> {
        self.motions
            .iter()
            .enumerate()
            .filter_map(|(k, m)| match m {
                Motion::Keys(seq) => seq.straightened().map(|r| (k, r)),
                Motion::Still(_) => None,
            })
            .collect()
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Every track's vertex count.
    pub fn lens(&self) -> impl Iterator<Item = usize> + '_ {
        self.matched.iter().map(|m| m[0].len())
    }

    /// The in-between at time `tau`: one contour per track, with its diagnostics (zero where
    /// the track grows, shrinks or is absent).
    pub fn at(&self, tau: f64) -> Result<Vec<(Vec<Point>, FrameDiagnostics)>> {
        if !tau.is_finite() {
            return Err(Error::NonFiniteT(tau));
        }
        let times = &self.times;
        let mut out = Vec::with_capacity(self.tracks.len());
        for ((track, motion), rings) in self.tracks.iter().zip(&self.motions).zip(&self.matched) {
            let (first, last) = (&rings[0], &rings[rings.len() - 1]);
            let (f, l) = (track.first_key, track.last_key());
            let scaled = |ring: &[Point], about: Point, s: f64| -> Vec<Point> {
                ring.iter().map(|p| about + (*p - about) * s).collect()
            };
            let frame = match (track.grows_from, track.shrinks_to) {
                (Some(p), _) if tau < times[f] => {
                    let u = (tau - times[f - 1]) / (times[f] - times[f - 1]);
                    (
                        scaled(first, p, u.clamp(0.0, 1.0)),
                        FrameDiagnostics::default(),
                    )
                }
                (_, Some(p)) if tau > times[l] => {
                    let u = (tau - times[l]) / (times[l + 1] - times[l]);
                    (
                        scaled(last, p, 1.0 - u.clamp(0.0, 1.0)),
                        FrameDiagnostics::default(),
                    )
                }
                _ => match motion {
                    Motion::Keys(seq) => {
                        let f = seq.at(tau)?;
                        (f.points, f.diagnostics)
                    }
                    Motion::Still(ring) => (ring.clone(), FrameDiagnostics::default()),
                },
            };
            out.push(frame);
        }
        Ok(out)
    }
}

/// The motion of every track through its matched keys (`turns`: one count per segment of the
/// whole sequence).
fn motions(
    tracks: &[Track],
    matched: &[Vec<Vec<Point>>],
    times: &[f64],
    turns: &[i32],
    (blend, open): (&BlendOptions, &BlendOptions),
) -> Result<Vec<Motion>> {
    tracks
        .iter()
        .zip(matched)
        .enumerate()
        .map(|(id, (track, rings))| {
            if rings.len() == 1 {
                return Ok(Motion::Still(rings[0].clone()));
            }
            let span = &times[track.first_key..=track.last_key()];
            let own_turns = &turns[track.first_key..track.last_key()];
            let seq = if track.closed {
                let rings: Vec<Ring> = rings
                    .iter()
                    .map(|r| Ring::with_contour(r.clone(), id))
                    .collect::<Result<_>>()?;
                KeySequence::with_turns(&rings, span, blend, own_turns, id)?
            } else {
                let lines: Vec<Polyline> = rings
                    .iter()
                    .map(|r| Polyline::with_contour(r.clone(), id))
                    .collect::<Result<_>>()?;
                KeySequence::open(&lines, span, open, own_turns, id)?
            };
            Ok(Motion::Keys(Box::new(seq)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, s: f64) -> Outline {
        Outline::Closed(
            Ring::new(vec![
                Point::new(x, 0.0),
                Point::new(x + s, 0.0),
                Point::new(x + s, s),
                Point::new(x, s),
            ])
            .unwrap(),
        )
    }

    /// A body in every key, a mark that appears in the second key and leaves after it.
    #[test]
    fn contours_that_come_and_go_grow_and_shrink() {
        let keys = vec![
            vec![square(0.0, 10.0)],
            vec![square(1.0, 10.0), square(20.0, 2.0)],
            vec![square(2.0, 10.0)],
        ];
        let times = [0.0, 0.5, 1.0];
        let seq = ShapeSequence::new(
            &keys,
            &times,
            PairBy::AreaAndPosition,
            &CorrespondOptions::default(),
            (&BlendOptions::default(), &BlendOptions::default()),
            &[],
        )
        .unwrap();
        let tracks = seq.tracks();
        assert_eq!(tracks.len(), 2);
        assert_eq!((tracks[0].first_key, tracks[0].last_key()), (0, 2));
        assert_eq!((tracks[1].first_key, tracks[1].last_key()), (1, 1));
        let (grow, shrink) = (tracks[1].grows_from.unwrap(), tracks[1].shrinks_to.unwrap());
        let area = |p: &[Point]| crate::ring::signed_area(p).abs();
        // Absent at the first and last keys (all at its point), whole at the second, growing
        // and shrinking in between.
        let at = |t: f64| seq.at(t).unwrap();
        assert!(at(0.0)[1].0.iter().all(|p| *p == grow));
        assert!(at(1.0)[1].0.iter().all(|p| *p == shrink));
        assert!((area(&at(0.5)[1].0) - 4.0).abs() < 1e-12);
        assert!((area(&at(0.25)[1].0) - 1.0).abs() < 1e-12);
        assert!((area(&at(0.75)[1].0) - 1.0).abs() < 1e-12);
        // The body passes through all three keys.
        for (k, &t) in times.iter().enumerate() {
            let body = &at(t)[0].0;
            for (p, q) in body.iter().zip(keys[k][0].points()) {
                assert!(p.distance(*q) < 1e-9, "key {k}");
            }
        }
    }
    /// Pairing by order that would pair a hole with an outer contour is a correspondence
    /// error naming the keys, not an option error.
    #[test]
    fn pairing_errors_name_the_keys() {
        let hole = |x: f64, s: f64| {
            let Outline::Closed(r) = square(x, s) else {
                unreachable!()
            };
            let mut p = r.points().to_vec();
            p.reverse();
            Outline::Closed(Ring::new(p).unwrap())
        };
        let keys = vec![
            vec![square(0.0, 10.0), hole(2.0, 2.0)],
            vec![hole(2.0, 2.0), square(0.0, 10.0)],
            vec![square(0.0, 10.0), hole(2.0, 2.0)],
        ];
        let options = BlendOptions::default();
        let e = ShapeSequence::new(
            &keys,
            &[0.0, 0.5, 1.0],
            PairBy::Order,
            &CorrespondOptions::default(),
            (&options, &options),
            &[],
        )
        .unwrap_err();
        assert!(matches!(e, Error::Correspondence { .. }), "{e:?}");
        assert!(e.to_string().starts_with("keys 0 and 1: "), "{e}");
    }
}
