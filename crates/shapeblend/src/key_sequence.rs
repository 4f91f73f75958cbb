//! Blends through more than two keys: one motion, smooth through every key.
//!
//! Character animation has key poses, not key pairs (the paper's horse in figure 7 has four).
//! A [`KeySequence`] takes `N ≥ 2` compatible rings — equal vertex counts, vertex `i` of every
//! key one point of the character (see [`crate::correspond::correspond_keys`]) — at increasing
//! key times `τ_0 < τ_1 < … < τ_{N−1}`, and interpolates the paper's intrinsic variables
//! through all of them at once instead of pair by pair:
//!
//! * the **edge lengths** `L_ki` (eq. 2) and the **directions** `α̃_ki` (eq. 3–4 with eq. 8;
//!   each key's turning-angle branches reconciled with the key before it, and its mean
//!   rotation taken within `[−π, π]` of it, as [`crate::Blend`] does for two keys) are each
//!   interpolated over `τ` by a **monotone cubic Hermite** spline (Fritsch–Carlson: at an
//!   inner key the tangent is the weighted harmonic mean of the two neighbouring secants, or
//!   0 where they differ in sign; at the ends the secant). The curve is C¹ through every key,
//!   passes through the keys exactly, and never leaves the range of its two neighbouring key
//!   values between them, so a length that is positive at the keys stays positive;
//! * the polygon is closed by the **edge tweak** (eq. 6–17) with eq. 7's weights taken from
//!   the range of each edge's length over all keys (`max_k L_ki − min_k L_ki`, which is
//!   `|L_Ai − L_Bi|` for two keys): one set of weights for the whole motion, so the tweak,
//!   and the motion, stay C¹ at the keys, where it is zero;
//! * the frame is walked (eq. 18) and placed by its **anchor**: the area centroid (or vertex
//!   `k` with [`Anchor::Vertex`]) moves on the same kind of spline through the keys' anchors.
//!   Its orientation is that of the interpolated directions (the angle line of
//!   [`AngleLine::MeanRotation`]).
//! * **Open polylines** (strokes, [`KeySequence::open`]) need no closure. With
//!   [`AngleLine::Auto`] they are turned by the vertex fit, as two keys turn them
//!   ([`crate::OpenBlend`]): the least-squares rotation of the first key onto the frame is
//!   the spline through the keys' own (`ω_k`, key 0 onto key `k`, on the branch of the
//!   directions). And their size guard ([`crate::SIZE_GUARD`], checked at `¼, ½, ¾` of every
//!   segment against the interpolated root-mean-square radius) puts strokes that unroll or
//!   tangle on straight lines through the keys ([`KeySequence::straightened`]).
//!
//! With two keys a sequence is exactly [`crate::Blend`] (every option of it), at
//! `t = (τ − τ_0)/(τ_1 − τ_0)`. With more, the sequence takes the options that make sense for
//! a motion through keys: [`Method`], the edge tweak (the default [`Closure::Auto`] means it),
//! the anchor `auto`/`centroid`/`vertex:K`, the angle line `auto`/`mean` and whole extra
//! turns per segment ([`KeySequence::with_turns`]); the paper's
//! interpolation of directions is used (no rotation field), and others are refused.
//! [`Method::Linear`] moves every vertex on the straight lines between consecutive keys (what
//! peers do).
//!
//! ```
//! use kurbo::{Affine, Point};
//! use shapeblend::{BlendOptions, KeySequence, Ring};
//! // A bar turning by 90° and then by 90° more, about the origin.
//! let bar = vec![Point::new(0., 0.), Point::new(4., 0.), Point::new(4., 1.), Point::new(0., 1.)];
//! let turned = |a: f64| Ring::new(bar.iter().map(|&p| Affine::rotate(a) * p).collect()).unwrap();
//! let keys = [turned(0.0), turned(std::f64::consts::FRAC_PI_2), turned(std::f64::consts::PI)];
//! let seq = KeySequence::new(&keys, &[0.0, 0.5, 1.0], &BlendOptions::default())?;
//! // The frame at a key's time is that key.
//! let mid = seq.at(0.5)?;
//! for (p, q) in mid.points.iter().zip(keys[1].points()) {
//!     assert!(p.distance(*q) < 1e-9);
//! }
//! // In between, the bar keeps its length: it turns, it does not wither.
//! let f = seq.at(0.3)?;
//! assert!(((f.points[1] - f.points[0]).hypot() - 4.0).abs() < 1e-9);
//! # Ok::<(), shapeblend::Error>(())
//! ```

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};

use crate::closure::{Closure, EdgeTweak, TweakReport};
use crate::error::{Error, Result};
use crate::intrinsic::{
    mean_rotation, nearest_branch, unwrap_directions, wrap_angle, IntrinsicForm,
};
use crate::open::{farthest_size_ratio, outside_size_guard, rms_radius, Polyline};
use crate::placement::{Anchor, AngleLine};
use crate::ring::{area_centroid, procrustes_rotation, vertex_mean, Ring};
use crate::{Blend, BlendOptions, Frame, FrameDiagnostics, Method, OpenBlend};

/// A blend through `N ≥ 2` compatible keys at increasing times.
///
/// Lengths and directions of every edge, and the anchor, move on monotone cubic Hermite
/// splines through the keys (C¹, exact at the keys, no overshoot between them); the polygon is
/// closed by the edge tweak with eq. 7's weights from each edge's range of lengths over the
/// keys. Two keys give exactly [`Blend`]. More take [`Method`], the edge tweak, the anchor
/// `auto`/`centroid`/`vertex:K` and the angle line `auto`/`mean`, with the paper's
/// interpolation of directions; the other options are refused ([`Error::InvalidOption`]).
#[derive(Clone, Debug)]
pub struct KeySequence {
    times: Vec<f64>,
    motion: Motion,
    /// The size guard's worst ratio when it put an open polyline on straight lines.
    straightened: Option<f64>,
}

#[derive(Clone, Debug)]
enum Motion {
    /// Two keys: the pair's blend.
    Pair(Box<Blend>),
    /// Straight vertex paths between consecutive keys.
    Linear(Vec<Vec<Point>>),
    /// Two open polylines: the pair's blend.
    OpenPair(Box<OpenBlend>),
    /// The intrinsic variables on splines through the keys.
    Intrinsic(Box<Splines>),
}

/// The splines of an intrinsic key sequence: per key, every edge's length and direction and
/// the anchor, with their Hermite tangents.
#[derive(Clone, Debug)]
struct Splines {
    /// `lengths[k][i]`, `directions[k][i]`: key `k`, edge `i`.
    lengths: Vec<Vec<f64>>,
    directions: Vec<Vec<f64>>,
    /// Tangents `d/dτ` of the same, per key.
    length_slopes: Vec<Vec<f64>>,
    direction_slopes: Vec<Vec<f64>>,
    /// The anchor of each key, and its tangents.
    anchors: Vec<Point>,
    anchor_slopes: Vec<Vec2>,
    /// `None`: the area centroid (the vertex mean of a polyline); else this vertex.
    anchor_vertex: Option<usize>,
    /// The edge tweak of a closed ring; `None` for an open polyline, which needs no closure.
    tweak: Option<EdgeTweak>,
    /// The vertex fit of an open polyline ([`AngleLine::Auto`]): the first key, and the
    /// rotation `ω_k` of the first key onto each key with its tangents.
    fit: Option<(Vec<Point>, Vec<f64>, Vec<f64>)>,
    contour: usize,
}

impl KeySequence {
    /// The sequence through `keys` at `times` (strictly increasing, finite, one per key);
    /// errors name contour 0.
    pub fn new(keys: &[Ring], times: &[f64], options: &BlendOptions) -> Result<KeySequence> {
        KeySequence::for_contour(keys, times, options, 0)
    }

    /// As [`KeySequence::new`]; errors name contour `contour`. [`BlendOptions::turns`] adds
    /// that many whole turns to every segment between keys (see
    /// [`KeySequence::with_turns`] for one count per segment).
    pub fn for_contour(
        keys: &[Ring],
        times: &[f64],
        options: &BlendOptions,
        contour: usize,
    ) -> Result<KeySequence> {
        let turns = vec![options.turns; keys.len().saturating_sub(1)];
        KeySequence::with_turns(keys, times, options, &turns, contour)
    }

    /// As [`KeySequence::for_contour`], with `turns[k]` whole extra turns of the outline's
    /// orientation in the segment from key `k` to key `k + 1` (one count per segment; the
    /// options' [`BlendOptions::turns`] is not used). The directions of each key are taken
    /// on the branch that turns the shorter way from the key before it, plus these turns.
    pub fn with_turns(
        keys: &[Ring],
        times: &[f64],
        options: &BlendOptions,
        turns: &[i32],
        contour: usize,
    ) -> Result<KeySequence> {
        KeySequence::assemble(
            times,
            keys.iter().map(Ring::len).collect(),
            (options, turns, contour),
            |pair| {
                let blend = Blend::for_contour(&keys[0], &keys[1], pair, contour)?;
                Ok(Motion::Pair(Box::new(blend)))
            },
            || keys.iter().map(|k| k.points().to_vec()).collect(),
            || Splines::new(keys, times, options, turns, contour),
        )
    }

    /// The sequence through the open polylines `keys` (strokes; equal point counts, point `i`
    /// of every key one point of the stroke, see
    /// [`crate::correspond::correspond_open_keys`]) at `times`, with `turns[k]` whole extra
    /// turns in segment `k`. Lengths and directions move on the same splines as a ring's, and
    /// no closure is needed; the anchor is vertex `K` with [`Anchor::Vertex`], else the vertex
    /// mean. Two keys give exactly [`OpenBlend`].
    pub fn open(
        keys: &[Polyline],
        times: &[f64],
        options: &BlendOptions,
        turns: &[i32],
        contour: usize,
    ) -> Result<KeySequence> {
        KeySequence::assemble(
            times,
            keys.iter().map(Polyline::len).collect(),
            (options, turns, contour),
            |pair| {
                let blend = OpenBlend::new(&keys[0], &keys[1], pair, contour)?;
                Ok(Motion::OpenPair(Box::new(blend)))
            },
            || keys.iter().map(|k| k.points().to_vec()).collect(),
            || Splines::open(keys, times, options, turns, contour),
        )
        .map(|seq| seq.guard_size(keys))
    }

    /// The sequence of keys with vertex counts `lens`, checked, with its motion: the pair's
    /// blend (`pair`, given the options with the segment's turns) for two keys, straight paths
    /// between the keys' `points` for [`Method::Linear`], else the `splines`.
    fn assemble(
        times: &[f64],
        lens: Vec<usize>,
        (options, turns, contour): (&BlendOptions, &[i32], usize),
        pair: impl FnOnce(&BlendOptions) -> Result<Motion>,
        points: impl FnOnce() -> Vec<Vec<Point>>,
        splines: impl FnOnce() -> Result<Splines>,
    ) -> Result<KeySequence> {
        let keys = lens.len();
        check_times(keys, times, contour)?;
        check_counts(lens.into_iter(), keys, turns, contour)?;
        let motion = if keys == 2 {
            pair(&BlendOptions {
                turns: turns[0],
                ..options.clone()
            })?
        } else if options.method == Method::Linear {
            Motion::Linear(points())
        } else {
            Motion::Intrinsic(Box::new(splines()?))
        };
        Ok(KeySequence {
            times: times.to_vec(),
            motion,
            straightened: None,
        })
    }

    /// When the size guard put this open polyline on straight lines through the keys
    /// ([`AngleLine::Auto`] only; module docs): the frame's size over the interpolated size,
    /// the ratio farthest from 1. `None`: the motion is what its method says. Two keys: as
    /// [`OpenBlend::straightened`].
    pub fn straightened(&self) -> Option<f64> {
        match &self.motion {
            Motion::OpenPair(b) => b.straightened(),
            _ => self.straightened,
        }
    }

    /// The size guard of an open polyline through three or more keys (module docs).
    fn guard_size(mut self, keys: &[Polyline]) -> KeySequence {
        let Motion::Intrinsic(s) = &self.motion else {
            return self;
        };
        if s.fit.is_none() {
            return self;
        }
        let radii: Vec<f64> = keys.iter().map(|k| rms_radius(k.points())).collect();
        let probes = (0..keys.len() - 1).flat_map(|k| [0.25, 0.5, 0.75].map(|u| (k, u)));
        let worst = farthest_size_ratio(probes.filter_map(|(k, u)| {
            let tau = self.times[k] + u * (self.times[k + 1] - self.times[k]);
            let frame = s.at(&self.times, tau).ok()?;
            Some((frame.points, (1.0 - u) * radii[k] + u * radii[k + 1]))
        }));
        if let Some(worst) = outside_size_guard(worst) {
            self.motion = Motion::Linear(keys.iter().map(|k| k.points().to_vec()).collect());
            self.straightened = Some(worst);
        }
        self
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Number of vertices.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        match &self.motion {
            Motion::Pair(b) => b.len(),
            Motion::OpenPair(b) => b.len(),
            Motion::Linear(keys) => keys[0].len(),
            Motion::Intrinsic(s) => s.lengths[0].len() + usize::from(s.tweak.is_none()),
        }
    }

    /// The in-between at time `tau` (the first key's time and before it give the first key's
    /// motion extended; likewise after the last).
    pub fn at(&self, tau: f64) -> Result<Frame> {
        if !tau.is_finite() {
            return Err(Error::NonFiniteT(tau));
        }
        let (k, u) = segment(&self.times, tau);
        match &self.motion {
            Motion::Pair(blend) => {
                let mut f = blend.at(u)?;
                f.t = tau;
                Ok(f)
            }
            Motion::OpenPair(blend) => {
                let mut f = blend.at(u)?;
                f.t = tau;
                Ok(f)
            }
            Motion::Linear(keys) => {
                let (a, b) = (&keys[k], &keys[k + 1]);
                Ok(Frame {
                    t: tau,
                    points: a.iter().zip(b).map(|(p, q)| p.lerp(*q, u)).collect(),
                    diagnostics: FrameDiagnostics::default(),
                })
            }
            Motion::Intrinsic(s) => s.at(&self.times, tau),
        }
    }
}

/// The segment `k` (keys `k`, `k + 1`) that `tau` falls in, and its local parameter
/// `u = (τ − τ_k)/(τ_{k+1} − τ_k)` (outside the keys: the end segment, `u` beyond [0, 1]).
fn segment(times: &[f64], tau: f64) -> (usize, f64) {
    let last = times.len() - 2;
    let k = times[1..=last].partition_point(|&t| t <= tau);
    let (t0, t1) = (times[k], times[k + 1]);
    (k, (tau - t0) / (t1 - t0))
}

/// Fritsch–Carlson tangents of the data `y` at `x` (strictly increasing): the weighted harmonic
/// mean of the neighbouring secants at inner points (0 where they differ in sign or one is 0),
/// the end secants at the ends. The cubic Hermite interpolant with these tangents is monotone
/// between consecutive data (it never overshoots them).
pub(crate) fn monotone_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    let mut m = vec![0.0; n];
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for k in 1..n - 1 {
        let (d0, d1) = (d[k - 1], d[k]);
        if d0 * d1 > 0.0 {
            let (h0, h1) = (h[k - 1], h[k]);
            let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            m[k] = (w0 + w1) / (w0 / d0 + w1 / d1);
        }
    }
    m
}

/// The cubic Hermite interpolant on segment `k` at local parameter `u`, with the values `y0`,
/// `y1` and tangents `m0`, `m1` (per unit of `τ`) over a segment of length `h`; beyond the
/// ends (`u` outside [0, 1]) the line of the end value and tangent.
fn hermite(u: f64, h: f64, (y0, y1): (f64, f64), (m0, m1): (f64, f64)) -> f64 {
    if u < 0.0 {
        return y0 + m0 * u * h;
    }
    if u > 1.0 {
        return y1 + m1 * (u - 1.0) * h;
    }
    let (u2, u3) = (u * u, u * u * u);
    let h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
    let h10 = u3 - 2.0 * u2 + u;
    let h01 = -2.0 * u3 + 3.0 * u2;
    let h11 = u3 - u2;
    h00 * y0 + h10 * h * m0 + h01 * y1 + h11 * h * m1
}

impl Splines {
    fn new(
        keys: &[Ring],
        times: &[f64],
        options: &BlendOptions,
        turns: &[i32],
        contour: usize,
    ) -> Result<Splines> {
        check_options(options, contour)?;
        let anchor_vertex = checked_anchor(options, keys[0].len(), contour)?;
        let forms: Vec<IntrinsicForm> = keys.iter().map(IntrinsicForm::new).collect();
        if let Some(k) =
            (1..keys.len()).find(|&k| forms[k].signed_area() * forms[0].signed_area() < 0.0)
        {
            return Err(Error::OppositeOrientation {
                contour,
                area_a: forms[0].signed_area(),
                area_b: forms[k].signed_area(),
            });
        }
        let lengths: Vec<Vec<f64>> = forms.iter().map(|f| f.lengths().to_vec()).collect();
        // Directions: each key on the branch that continues the key before it (eq. 8 and the
        // mean rotation within [−π, π], as for two keys).
        let mut directions: Vec<Vec<f64>> = vec![forms[0].directions().to_vec()];
        let mut turning = forms[0].turning().to_vec();
        for k in 1..keys.len() {
            let mut theta = forms[k].turning().to_vec();
            let moves = crate::branches::reconcile(
                &turning,
                &mut theta,
                forms[k - 1].turning_number(),
                forms[k].turning_number(),
            );
            let raw = forms[k].directions();
            let mut d = if moves == 0 {
                raw.to_vec()
            } else {
                unwrap_directions(raw, &theta)
            };
            shorter_way(
                &directions[k - 1],
                &mut d,
                (&lengths[k - 1], &lengths[k]),
                turns[k - 1],
            );
            directions.push(d);
            turning = theta;
        }
        let anchors = keys
            .iter()
            .map(|k| match anchor_vertex {
                Some(v) => k.points()[v],
                None => area_centroid(k.points()),
            })
            .collect();
        Ok(Splines::build(
            (lengths, directions),
            anchors,
            anchor_vertex,
            times,
            true,
            contour,
        ))
    }

    /// The splines through `N` open polylines (see [`KeySequence::open`]).
    fn open(
        keys: &[Polyline],
        times: &[f64],
        options: &BlendOptions,
        turns: &[i32],
        contour: usize,
    ) -> Result<Splines> {
        check_options(options, contour)?;
        let anchor_vertex = checked_anchor(options, keys[0].len(), contour)?;
        let (mut lengths, mut directions): (Vec<Vec<f64>>, Vec<Vec<f64>>) =
            (Vec::new(), Vec::new());
        for (k, key) in keys.iter().enumerate() {
            let (l, mut d) = key.lengths_and_directions();
            if k > 0 {
                shorter_way(
                    &directions[k - 1],
                    &mut d,
                    (&lengths[k - 1], &l),
                    turns[k - 1],
                );
            }
            lengths.push(l);
            directions.push(d);
        }
        let anchors = keys
            .iter()
            .map(|k| match anchor_vertex {
                Some(v) => k.points()[v],
                None => vertex_mean(k.points()),
            })
            .collect();
        // The vertex fit: ω_k of the first key onto key k, on the branch of the directions
        // (their length-weighted mean rotation from the first key).
        let fit = (options.angle_line == AngleLine::Auto).then(|| {
            let first = keys[0].points();
            let omegas: Vec<f64> = (0..keys.len())
                .map(|k| {
                    let mean =
                        mean_rotation(&directions[0], &directions[k], (&lengths[0], &lengths[k]));
                    nearest_branch(procrustes_rotation(first, keys[k].points()), mean)
                })
                .collect();
            let slopes = monotone_slopes(times, &omegas);
            (first.to_vec(), omegas, slopes)
        });
        let mut splines = Splines::build(
            (lengths, directions),
            anchors,
            anchor_vertex,
            times,
            false,
            contour,
        );
        splines.fit = fit;
        Ok(splines)
    }

    /// The tangents of every spline, and the tweak's weights for a ring.
    fn build(
        (lengths, directions): (Vec<Vec<f64>>, Vec<Vec<f64>>),
        anchors: Vec<Point>,
        anchor_vertex: Option<usize>,
        times: &[f64],
        closed: bool,
        contour: usize,
    ) -> Splines {
        let n = lengths[0].len();
        let keys = lengths.len();
        let column =
            |data: &[Vec<f64>], i: usize| -> Vec<f64> { data.iter().map(|v| v[i]).collect() };
        let per_edge = |data: &[Vec<f64>]| -> Vec<Vec<f64>> {
            let slopes: Vec<Vec<f64>> = (0..n)
                .map(|i| monotone_slopes(times, &column(data, i)))
                .collect();
            // Transposed to per key.
            (0..keys)
                .map(|k| slopes.iter().map(|s| s[k]).collect())
                .collect()
        };
        let length_slopes = per_edge(&lengths);
        let direction_slopes = per_edge(&directions);
        let xs: Vec<f64> = anchors.iter().map(|p| p.x).collect();
        let ys: Vec<f64> = anchors.iter().map(|p| p.y).collect();
        let (mx, my) = (monotone_slopes(times, &xs), monotone_slopes(times, &ys));
        let anchor_slopes = mx.iter().zip(&my).map(|(x, y)| Vec2::new(*x, *y)).collect();
        // Eq. 7 with each edge's range of lengths over the keys.
        let range = |fold: fn(f64, f64) -> f64, start: f64| -> Vec<f64> {
            (0..n)
                .map(|i| column(&lengths, i).into_iter().fold(start, fold))
                .collect()
        };
        let tweak = closed.then(|| {
            EdgeTweak::new(
                &range(f64::min, f64::INFINITY),
                &range(f64::max, f64::NEG_INFINITY),
            )
        });
        Splines {
            lengths,
            directions,
            length_slopes,
            direction_slopes,
            anchors,
            anchor_slopes,
            anchor_vertex,
            tweak,
            fit: None,
            contour,
        }
    }

    fn at(&self, times: &[f64], tau: f64) -> Result<Frame> {
        let (k, u) = segment(times, tau);
        let h = times[k + 1] - times[k];
        let n = self.lengths[0].len();
        let spline = |data: &[Vec<f64>], slopes: &[Vec<f64>], i: usize| {
            hermite(
                u,
                h,
                (data[k][i], data[k + 1][i]),
                (slopes[k][i], slopes[k + 1][i]),
            )
        };
        let lbar: Vec<f64> = (0..n)
            .map(|i| spline(&self.lengths, &self.length_slopes, i))
            .collect();
        let dirs: Vec<Vec2> = (0..n)
            .map(|i| Vec2::from_angle(spline(&self.directions, &self.direction_slopes, i)))
            .collect();
        // Eq. 6–17 for a ring (a polyline needs no closure), then the walk (eq. 18).
        let (lengths, report) = match &self.tweak {
            Some(tweak) => {
                let mut lengths = vec![0.0; n];
                let report =
                    tweak
                        .close(&lbar, &dirs, &mut lengths)
                        .ok_or(Error::ClosureSingular {
                            contour: self.contour,
                            t: tau,
                        })?;
                (lengths, report)
            }
            None => (lbar.clone(), TweakReport::default()),
        };
        let vertices = if self.tweak.is_some() { n } else { n + 1 };
        let mut points = Vec::with_capacity(vertices);
        let mut p = Point::ZERO;
        points.push(p);
        for i in 0..vertices - 1 {
            p += lengths[i] * dirs[i];
            points.push(p);
        }
        // An open polyline's vertex fit: turned so that the first key's least-squares rotation
        // onto it is the spline of ω through the keys.
        if let Some((first, omegas, slopes)) = &self.fit {
            let target = hermite(u, h, (omegas[k], omegas[k + 1]), (slopes[k], slopes[k + 1]));
            let turn = wrap_angle(target - procrustes_rotation(first, &points));
            let rotate = kurbo::Affine::rotate(turn);
            points.iter_mut().for_each(|q| *q = rotate * *q);
        }
        // Placement: the anchor on its spline.
        let (a0, a1) = (self.anchors[k], self.anchors[k + 1]);
        let (m0, m1) = (self.anchor_slopes[k], self.anchor_slopes[k + 1]);
        let anchor = Point::new(
            hermite(u, h, (a0.x, a1.x), (m0.x, m1.x)),
            hermite(u, h, (a0.y, a1.y), (m0.y, m1.y)),
        );
        let own = match (self.anchor_vertex, &self.tweak) {
            (Some(v), _) => points[v],
            (None, Some(_)) => area_centroid(&points),
            (None, None) => vertex_mean(&points),
        };
        let shift = anchor - own;
        for q in &mut points {
            *q += shift;
        }
        let max_length_change = lengths
            .iter()
            .zip(&lbar)
            .map(|(l, b)| (l - b).abs())
            .fold(0.0, f64::max);
        Ok(Frame {
            t: tau,
            points,
            diagnostics: FrameDiagnostics {
                closure_gap: report.gap.hypot(),
                closure: self.tweak.as_ref().map(|_| Closure::EdgeTweak),
                max_relative_tweak: report.max_relative,
                max_length_change,
                non_positive_edges: report.non_positive,
                first_non_positive_edge: report.first_non_positive,
                ..FrameDiagnostics::default()
            },
        })
    }
}

/// The options a sequence of more than two keys takes (see [`KeySequence`]).
fn check_options(options: &BlendOptions, contour: usize) -> Result<()> {
    let refuse = |what: &str| {
        Err(Error::InvalidOption(format!(
            "contour {contour}: {what} is not available with more than two keys"
        )))
    };
    if options.keep_area || !options.distances.is_empty() {
        return refuse("keeping the area or distances (the wire)");
    }
    if options.closure == Closure::Wire {
        return refuse("the wire closure");
    }
    if options.anchor_gravity.is_some() || options.anchor_route.is_some() {
        return refuse("a gravity anchor path or a drawn route");
    }
    if !matches!(
        options.angle_line,
        AngleLine::Auto | AngleLine::MeanRotation | AngleLine::Edge(_)
    ) {
        // The edge tweak changes lengths only: every edge keeps its interpolated direction,
        // so an edge's line is the mean rotation's.
        return refuse("an angle line other than auto, mean or edge:K");
    }
    Ok(())
}

/// The anchor vertex of the options (`None`: the centroid), checked against `n` vertices.
fn checked_anchor(options: &BlendOptions, n: usize, contour: usize) -> Result<Option<usize>> {
    match options.anchor {
        Anchor::Auto | Anchor::Centroid => Ok(None),
        Anchor::Vertex(v) if v < n => Ok(Some(v)),
        Anchor::Vertex(v) => Err(Error::IndexOutOfRange {
            contour,
            what: "anchor vertex",
            index: v,
            len: n,
        }),
        Anchor::VertexMean => Err(Error::InvalidOption(format!(
            "contour {contour}: the vertex-mean anchor is not available with more than two keys"
        ))),
    }
}

/// `d` (a key's directions) moved by whole turns so that its length-weighted mean rotation from
/// `prev` (the key before) lies in `[−π, π]` (the shorter way round, as for two keys), plus
/// `turns` whole turns; the two keys' edge lengths weigh the edges.
fn shorter_way(prev: &[f64], d: &mut [f64], (lp, lk): (&[f64], &[f64]), turns: i32) {
    let shift = -TAU * (mean_rotation(prev, d, (lp, lk)) / TAU).round() + TAU * f64::from(turns);
    for x in d.iter_mut() {
        *x += shift;
    }
}

/// At least two keys, one time per key, the times finite and increasing.
fn check_times(keys: usize, times: &[f64], contour: usize) -> Result<()> {
    if keys < 2 || times.len() != keys {
        return Err(Error::InvalidOption(format!(
                "contour {contour}: a key sequence needs at least two keys and one time per key ({} keys, {} times)",
                keys,
                times.len()
            )));
    }
    if times.iter().any(|t| !t.is_finite()) || times.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Error::InvalidOption(format!(
            "the key times must be finite and increasing, got {times:?}"
        )));
    }
    Ok(())
}

/// Every key of `n` vertices as the first, one turn count per segment.
fn check_counts(
    mut lens: impl Iterator<Item = usize>,
    keys: usize,
    turns: &[i32],
    contour: usize,
) -> Result<()> {
    if turns.len() + 1 != keys {
        return Err(Error::InvalidOption(format!(
            "contour {contour}: {} turn counts for {} segments between keys",
            turns.len(),
            keys - 1
        )));
    }
    let n = lens.next().unwrap_or(0);
    if let Some(m) = lens.find(|&m| m != n) {
        return Err(Error::VertexCountMismatch {
            contour,
            a: n,
            b: m,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monotone_slopes_do_not_overshoot() {
        let x = [0.0, 0.3, 0.5, 1.0];
        let y = [1.0, 5.0, 5.2, 0.1];
        let m = monotone_slopes(&x, &y);
        for k in 0..3 {
            let (lo, hi) = (y[k].min(y[k + 1]), y[k].max(y[k + 1]));
            for j in 0..=100 {
                let u = j as f64 / 100.0;
                let v = hermite(u, x[k + 1] - x[k], (y[k], y[k + 1]), (m[k], m[k + 1]));
                assert!(
                    v >= lo - 1e-12 && v <= hi + 1e-12,
                    "segment {k}, u = {u}: {v}"
                );
            }
        }
        // A turn in the data (5.2 is a maximum): a flat tangent there.
        assert_eq!(m[2], 0.0);
    }

    #[test]
    fn segments_cover_the_times() {
        let t = [0.0, 0.4, 1.0];
        assert_eq!(segment(&t, 0.0), (0, 0.0));
        assert_eq!(segment(&t, 0.4), (1, 0.0));
        assert_eq!(segment(&t, 1.0), (1, 1.0));
        assert_eq!(segment(&t, -0.2).0, 0);
        assert_eq!(segment(&t, 1.5).0, 1);
    }
}
