//! Blends of two compatible rings: the intrinsic method of the paper and linear vertex paths.
//!
//! Given two rings with the same vertex count, where vertex `i` of the first travels to vertex
//! `i` of the second, [`Blend::new`] precomputes everything that depends only on the keys:
//! lengths `L_Ai`, `L_Bi` (eq. 2), unwrapped directions `α̃_Ai`, `α̃_Bi` (eq. 8, with the turning
//! branches reconciled), the edge-tweak weights (eq. 7) and the placement (section 3). Then
//! [`Blend::at`] computes one in-between in a few passes over the vertices (for the edge
//! tweak fused into three passes, eight edges at a time: see `closure/lanes.rs`):
//!
//! 1. interpolate `L̄_i = (1 − t)·L_Ai + t·L_Bi` (eq. 5) and the directions
//!    `α_i = (1 − t)·α̃_Ai + t·α̃_Bi`, which is eq. 3 for `α_0` and eq. 4 with eq. 8 for the rest
//!    (interpolating the cumulative sums equals summing the interpolated angles, and does not
//!    accumulate rounding);
//! 2. close the polygon ([`BlendOptions::closure`]: the [`EdgeTweak`], eq. 6–17, the
//!    [`Wire`], section 2.2, or the automatic choice between them, [`crate::closure::auto`]);
//! 3. walk the edges, `P_{i+1} = P_i + L_i·(cos α_i, sin α_i)` (eq. 18);
//! 4. place it by its anchor and angle line.
//!
//! The branch of the second key's directions is chosen so that the length-weighted mean edge
//! rotation lies in [−π, π]: the in-betweens turn the shorter way and the frame does not
//! depend on which vertex is labelled 0.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};

use crate::branches;
use crate::closure::auto::{self, AutoChoice};
#[cfg(feature = "simd")]
use crate::closure::lanes::{LaneOutcome, LaneScratch, LaneTweak, Placing, WalkSums};
use crate::closure::{
    Closure, Constraint, EdgeTweak, TweakReport, Wire, WireFailure, WireReport, WireScratch,
    WireSettings, AUTO_THRESHOLD, DEFAULT_BEND_WEIGHT, MAX_ITERATIONS,
};
use crate::error::{Error, Result};
use crate::intrinsic::IntrinsicForm;
use crate::placement::{Anchor, AnchorPath, AngleLine, Placement, RigidPart, WalkStats};
use crate::ring::Ring;
use crate::rotation_field::{corrected, shape_turns, DEFAULT_ROTATION_WINDOW};

mod build;
mod frame;
mod options;
mod plan;
mod sequence;
#[cfg(test)]
mod tests;

pub use frame::{Frame, FrameDiagnostics};
pub use options::{BlendOptions, Method, AXIS_TOLERANCE};
use plan::{Plan, WirePlan};
pub use sequence::{frame_times, Sequence};

/// The precomputed blend of two compatible rings.
///
/// ```
/// use shapeblend::{Blend, BlendOptions, Ring};
/// use kurbo::{Affine, Point};
/// let a = Ring::new(vec![Point::new(0., 0.), Point::new(4., 0.), Point::new(4., 1.), Point::new(0., 1.)])?;
/// // The same bar turned by 90° about the origin.
/// let b = Ring::new(a.points().iter().map(|&p| Affine::rotate(std::f64::consts::FRAC_PI_2) * p).collect())?;
/// let blend = Blend::new(&a, &b, &BlendOptions::default())?;
/// let mid = blend.at(0.5)?;
/// // The intrinsic in-between is the bar turned by 45°: its long edge keeps length 4.
/// assert!(((mid.points[1] - mid.points[0]).hypot() - 4.0).abs() < 1e-12);
/// # Ok::<(), shapeblend::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Blend {
    contour: usize,
    a: Ring,
    b: Ring,
    plan: Plan,
    la: Vec<f64>,
    lb: Vec<f64>,
    da: Vec<f64>,
    db: Vec<f64>,
    tweak: EdgeTweak,
    auto: Option<(AutoChoice, f64)>,
    placement: Option<Placement>,
    branch_moves: usize,
    mean_rotation: f64,
    /// The rotation field's shape turns `δ_i` ([`crate::rotation_field`]); `None` when every
    /// edge rotates with the field (the paper's interpolation).
    shape_turn: Option<Vec<f64>>,
}

impl Blend {
    /// Precompute the blend of `a` into `b` (contour 0 in messages).
    pub fn new(a: &Ring, b: &Ring, options: &BlendOptions) -> Result<Blend> {
        Blend::for_contour(a, b, options, 0)
    }

    /// What [`Closure::Auto`] decided for this blend, and the largest excess it measured
    /// at [`AUTO_PROBES`](crate::closure::auto::AUTO_PROBES); `None` when auto was not asked
    /// for (or extra constraints imply the wire).
    pub fn auto_choice(&self) -> Option<(AutoChoice, f64)> {
        self.auto
    }

    /// The closure every frame of this blend uses first: constraints imply the wire, auto
    /// resolves to its choice; `None` for linear blends.
    pub fn effective_closure(&self) -> Option<Closure> {
        self.plan.closure()
    }

    /// Number of vertices.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.la.len()
    }

    /// The first key.
    pub fn key_a(&self) -> &Ring {
        &self.a
    }

    /// The second key.
    pub fn key_b(&self) -> &Ring {
        &self.b
    }

    /// How many turning angles of the second key were moved by ±2π to match branches.
    pub fn branch_moves(&self) -> usize {
        self.branch_moves
    }

    /// The length-weighted mean rotation of the edges from the first key to the second, in
    /// [−π, π].
    pub fn mean_rotation(&self) -> f64 {
        self.mean_rotation
    }

    /// The contour index that errors of this blend name.
    pub fn contour(&self) -> usize {
        self.contour
    }

    /// The rigid part of the outline that [`Anchor::Auto`] or [`AngleLine::Auto`] resolved
    /// to (see [`crate::placement::find_rigid_part`]); `None` when neither was asked for, no
    /// part is rigid (the placement then falls back to the centroid and the vertex fit),
    /// or the blend is linear.
    pub fn rigid_part(&self) -> Option<RigidPart> {
        self.placement.as_ref().and_then(Placement::rigid_part)
    }

    /// The rotation of the angle line from the first key to the second, whole turns included
    /// (`Δ + 2π·turns`, section 3): how far and which way round the in-between turns;
    /// `None` for linear blends.
    pub fn rotation(&self) -> Option<f64> {
        self.placement.as_ref().map(Placement::line_rotation)
    }

    /// The anchor as resolved (a vertex, the centroid or the vertex mean; never
    /// [`Anchor::Auto`]) and the path it moves on; `None` for linear blends.
    pub fn anchor_path(&self) -> Option<(Anchor, AnchorPath)> {
        self.placement.as_ref().map(Placement::anchor_path)
    }

    /// Interpolated lengths `L̄_i` (eq. 5, with the rotation field's shape turns).
    pub fn interpolated_lengths(&self, t: f64) -> Vec<f64> {
        let targets = self.targets();
        (0..self.len()).map(|i| targets.length(i, t)).collect()
    }

    /// Interpolated directions `α_i` (eq. 3, 4 and 8, with the rotation field's shape
    /// turns), in the interpolating frame.
    pub fn interpolated_directions(&self, t: f64) -> Vec<f64> {
        let spin = self.placement.as_ref().map_or(0.0, |p| p.frame_spin(t));
        let targets = self.targets();
        (0..self.len())
            .map(|i| targets.direction(i, t) + spin)
            .collect()
    }

    /// The keys' intrinsic variables and the shape turns, for the targets of a frame.
    fn targets(&self) -> Targets<'_> {
        Targets {
            la: &self.la,
            lb: &self.lb,
            da: &self.da,
            db: &self.db,
            shape_turn: self.shape_turn.as_deref(),
        }
    }

    /// The in-between at `t` (`t` = 0 and 1 give the keys; other values extrapolate).
    pub fn at(&self, t: f64) -> Result<Frame> {
        let mut points = Vec::with_capacity(self.len());
        let diagnostics = self.at_into(t, &mut points)?;
        Ok(Frame {
            t,
            points,
            diagnostics,
        })
    }

    /// The in-between at `t`, written into `points` (cleared first), for callers that reuse
    /// buffers.
    pub fn at_into(&self, t: f64, points: &mut Vec<Point>) -> Result<FrameDiagnostics> {
        self.at_with(t, &mut Scratch::default(), points)
    }

    /// The in-between at `t`, written into `points` (resized to the vertex count; cleared on
    /// error), with the working buffers of `scratch` reused: after the first call with a blend
    /// of the same size, an edge-tweak frame allocates nothing. The result is the same as
    /// [`Blend::at`]'s.
    pub fn at_with(
        &self,
        t: f64,
        scratch: &mut Scratch,
        points: &mut Vec<Point>,
    ) -> Result<FrameDiagnostics> {
        points.resize(self.len(), Point::ZERO);
        let r = self.at_into_slice(t, scratch, points);
        if r.is_err() {
            points.clear();
        }
        r
    }

    /// The in-between at `t`, written into `out`, which must hold exactly [`Blend::len`]
    /// points ([`Error::OutputLength`] otherwise; on any error its contents are unspecified).
    /// For callers that keep frames in buffers of their own, such as one array of all the
    /// frames of an animation:
    ///
    /// ```
    /// use shapeblend::{Blend, BlendOptions, Ring, Scratch};
    /// use kurbo::Point;
    /// let a = Ring::new(vec![Point::new(0., 0.), Point::new(4., 0.), Point::new(4., 1.), Point::new(0., 1.)])?;
    /// let b = Ring::new(vec![Point::new(0., 0.), Point::new(0., 4.), Point::new(-1., 4.), Point::new(-1., 0.)])?;
    /// let blend = Blend::new(&a, &b, &BlendOptions::default())?;
    /// let (frames, n) = (5, blend.len());
    /// let mut all = vec![Point::ZERO; frames * n];
    /// let mut scratch = Scratch::default();
    /// for (k, out) in all.chunks_exact_mut(n).enumerate() {
    ///     blend.at_into_slice(k as f64 / 4.0, &mut scratch, out)?;
    /// }
    /// assert_eq!(&all[4 * n..], blend.at(1.0)?.points.as_slice());
    /// # Ok::<(), shapeblend::Error>(())
    /// ```
    pub fn at_into_slice(
        &self,
        t: f64,
        scratch: &mut Scratch,
        out: &mut [Point],
    ) -> Result<FrameDiagnostics> {
        if out.len() != self.len() {
            return Err(Error::OutputLength {
                expected: self.len(),
                found: out.len(),
            });
        }
        if !t.is_finite() {
            return Err(Error::NonFiniteT(t));
        }
        match (&self.placement, &self.plan) {
            (Some(placement), Plan::Tweak { .. } | Plan::Wire(_)) => {
                #[cfg(feature = "simd")]
                if let Plan::Tweak { lanes: Some(lanes) } = &self.plan {
                    if let Some(r) = self.lane_frame(lanes, t, placement, scratch, out) {
                        return r;
                    }
                }
                self.fill_directions(t, placement.frame_spin(t), scratch);
                self.close_walk_place_into(t, placement, scratch, out)
            }
            _ => {
                let keys = self.a.points().iter().zip(self.b.points());
                for (o, (p, q)) in out.iter_mut().zip(keys) {
                    *o = p.lerp(*q, t);
                }
                Ok(FrameDiagnostics::default())
            }
        }
    }

    /// An edge-tweak frame by the lane kernel (`closure/lanes.rs`); `None` when the
    /// kernel does not take the frame ([`LaneOutcome::OutOfRange`]: a direction beyond the
    /// range of its sine and cosine, or a frame beyond the range of its stored units), and
    /// the plain path then computes it.
    #[cfg(feature = "simd")]
    fn lane_frame(
        &self,
        lanes: &LaneTweak,
        t: f64,
        placement: &Placement,
        scratch: &mut Scratch,
        points: &mut [Point],
    ) -> Option<Result<FrameDiagnostics>> {
        let outcome = lanes.frame(t, &mut scratch.lanes, points, &placing(placement, t));
        self.lane_diagnostics(outcome, t, placement, points)
    }

    /// The diagnostics of a lane-kernel frame, placing it first when the kernel could not.
    #[cfg(feature = "simd")]
    fn lane_diagnostics(
        &self,
        outcome: LaneOutcome,
        t: f64,
        placement: &Placement,
        points: &mut [Point],
    ) -> Option<Result<FrameDiagnostics>> {
        let report = match outcome {
            LaneOutcome::OutOfRange => return None,
            LaneOutcome::Singular => {
                return Some(Err(Error::ClosureSingular {
                    contour: self.contour,
                    t,
                }));
            }
            LaneOutcome::Done(report) => report,
        };
        let tweak = TweakReport {
            gap: report.gap,
            max_relative: report.max_relative,
            non_positive: report.non_positive,
            first_non_positive: report.first_non_positive,
        };
        let mut diag = FrameDiagnostics::edge_tweak(&tweak, report.max_change);
        if !report.placed {
            match placement.map_for(t, points, None, report.scale) {
                Ok((map, rotation)) => {
                    crate::closure::lanes::transform(points, map);
                    diag.rotation = rotation;
                }
                Err(e) => return Some(Err(e)),
            }
        }
        Some(Ok(diag))
    }

    /// Steps 2–4 with the unit directions already in `scratch.dirs`.
    fn close_walk_place(
        &self,
        t: f64,
        placement: &Placement,
        scratch: &mut Scratch,
        points: &mut Vec<Point>,
    ) -> Result<FrameDiagnostics> {
        let mut diag = self.walk_directions(t, scratch, points)?;
        // Step 4: section 3.
        diag.rotation = placement.place(t, points, scratch.stats.as_ref())?;
        Ok(diag)
    }

    /// [`Blend::close_walk_place`] into `out` (of the vertex count): the plain path walks
    /// into a vector of its own, `scratch.frame`, which is copied into `out` on success.
    fn close_walk_place_into(
        &self,
        t: f64,
        placement: &Placement,
        scratch: &mut Scratch,
        out: &mut [Point],
    ) -> Result<FrameDiagnostics> {
        let mut points = std::mem::take(&mut scratch.frame);
        let r = self.close_walk_place(t, placement, scratch, &mut points);
        if r.is_ok() {
            out.copy_from_slice(&points);
        }
        scratch.frame = points;
        r
    }

    /// Step 1, directions: `scratch.dirs[i] = (cos α_i, sin α_i)` with
    /// `α_i = α̃_Ai + t·(α̃_Bi − α̃_Ai) + spin` (eq. 3–4/8), by the branch-free sine and cosine
    /// of [`crate::trig`] (within a few ulps of `f64::sin_cos`), with `f64::sin_cos` for the
    /// rare angles beyond its range.
    fn fill_directions(&self, t: f64, spin: f64, scratch: &mut Scratch) {
        let n = self.da.len();
        let dirs = &mut scratch.dirs;
        // Every entry is overwritten below.
        dirs.resize(n, Vec2::ZERO);
        if self.shape_turn.is_some() {
            let targets = self.targets();
            for (i, d) in dirs.iter_mut().enumerate() {
                let (s, c) = (targets.direction(i, t) + spin).sin_cos();
                *d = Vec2::new(c, s);
            }
            return;
        }
        let (da, db, dirs) = (&self.da[..n], &self.db[..n], &mut dirs[..n]);
        let mut far = false;
        for i in 0..n {
            let x = da[i] + t * (db[i] - da[i]) + spin;
            far |= !crate::trig::in_fast_range(x);
            let (s, c) = crate::trig::sin_cos_reduced(x);
            dirs[i] = Vec2::new(c, s);
        }
        if far {
            for i in 0..n {
                let x = da[i] + t * (db[i] - da[i]) + spin;
                if !crate::trig::in_fast_range(x) {
                    let (s, c) = x.sin_cos();
                    dirs[i] = Vec2::new(c, s);
                }
            }
        }
    }

    /// Steps 1–3: the unplaced in-between at `t` (directions turned by `spin`), starting at
    /// the origin, written into `points` (cleared first).
    fn walk(&self, t: f64, spin: f64, points: &mut Vec<Point>) -> Result<FrameDiagnostics> {
        let mut scratch = Scratch::default();
        self.fill_directions(t, spin, &mut scratch);
        self.walk_directions(t, &mut scratch, points)
    }

    /// Steps 1 (lengths, eq. 5), 2 (close: eq. 6–17 or section 2.2) and 3 (eq. 18) with the
    /// unit directions already in `scratch.dirs`; `points` is cleared first. The edge tweak
    /// takes a fused path (eq. 17 and the walk in one pass, recording the vertex sum and
    /// bounding box for the placement in `scratch.stats`); the wire is as in section 2.2.
    fn walk_directions(
        &self,
        t: f64,
        scratch: &mut Scratch,
        points: &mut Vec<Point>,
    ) -> Result<FrameDiagnostics> {
        points.clear();
        scratch.stats = None;
        let n = self.len();
        // Eq. 5.
        scratch.lbar.clear();
        if self.shape_turn.is_some() {
            let targets = self.targets();
            scratch.lbar.extend((0..n).map(|i| targets.length(i, t)));
        } else {
            scratch
                .lbar
                .extend(self.la.iter().zip(&self.lb).map(|(a, b)| a + t * (b - a)));
        }
        let Plan::Wire(plan) = &self.plan else {
            return self.tweak_and_walk(t, scratch, points);
        };
        let Scratch {
            lbar,
            dirs,
            lengths,
            wire_dirs,
            wire,
            stats,
            ..
        } = scratch;
        // Step 2: close (section 2.2, or eq. 6–17 when auto's wire fails).
        lengths.resize(n, 0.0);
        let extra = plan.constraints_at(t);
        let solved = self.close_by_wire(t, plan, lbar, dirs, &extra, lengths, wire_dirs, wire);
        let (diag, wired) = match solved {
            Ok(report) => (FrameDiagnostics::wire(&report), true),
            // Only auto's own choice of the wire may fall back to the edge tweak.
            Err(Error::WireNotConverged { .. } | Error::WireSingular { .. }) if plan.falls_back => {
                let report =
                    self.tweak
                        .close(lbar, dirs, lengths)
                        .ok_or(Error::ClosureSingular {
                            contour: self.contour,
                            t,
                        })?;
                let change = lengths
                    .iter()
                    .zip(lbar.iter())
                    .map(|(l, b)| (l - b).abs())
                    .fold(0.0, f64::max);
                let diag = FrameDiagnostics {
                    wire_failed: true,
                    ..FrameDiagnostics::edge_tweak(&report, change)
                };
                (diag, false)
            }
            Err(e) => return Err(e),
        };
        let walk = if wired { &wire_dirs[..n] } else { &dirs[..n] };
        // Step 3: eq. 18, recording the vertex sum and bounding box for the placement as
        // the fused edge-tweak walk does.
        let lengths = &lengths[..n];
        points.reserve(n);
        let mut p = Point::ZERO;
        points.push(p);
        let (mut sum, mut lo, mut hi) = (Vec2::ZERO + p.to_vec2(), p, p);
        for i in 0..n - 1 {
            p += lengths[i] * walk[i];
            points.push(p);
            sum += p.to_vec2();
            lo.x = if p.x < lo.x { p.x } else { lo.x };
            hi.x = if p.x > hi.x { p.x } else { hi.x };
            lo.y = if p.y < lo.y { p.y } else { lo.y };
            hi.y = if p.y > hi.y { p.y } else { hi.y };
        }
        *stats = Some(WalkStats { sum, lo, hi });
        Ok(diag)
    }

    /// The edge tweak (eq. 9–17) and the walk (eq. 18) in one pass over the edges, with the
    /// diagnostics of [`EdgeTweak::close`] and the vertex sum and bounding box in
    /// `scratch.stats`.
    fn tweak_and_walk(
        &self,
        t: f64,
        scratch: &mut Scratch,
        points: &mut Vec<Point>,
    ) -> Result<FrameDiagnostics> {
        let n = self.len();
        let (lbar, dirs) = (&scratch.lbar[..n], &scratch.dirs[..n]);
        let m = self
            .tweak
            .multipliers(lbar, dirs)
            .ok_or(Error::ClosureSingular {
                contour: self.contour,
                t,
            })?;
        let mut report = TweakReport {
            gap: m.gap(),
            ..TweakReport::default()
        };
        let mut max_change = 0.0_f64;
        points.reserve(n);
        let mut p = Point::ZERO;
        points.push(p);
        let (mut sum, mut lo, mut hi) = (Vec2::ZERO + p.to_vec2(), p, p);
        let weights = &self.tweak.weights()[..n];
        for i in 0..n {
            let (l, d) = (lbar[i], dirs[i]);
            let s = self.tweak.tweak(weights[i], d, &m);
            let length = l + s;
            report.track(i, s, l, length);
            // As `f64::max` folds it (NaN ignored), without its NaN handling per edge.
            let change = (length - l).abs();
            if change > max_change {
                max_change = change;
            }
            if i + 1 == n {
                break;
            }
            p += length * d;
            points.push(p);
            sum += p.to_vec2();
            if p.x < lo.x {
                lo.x = p.x;
            }
            if p.x > hi.x {
                hi.x = p.x;
            }
            if p.y < lo.y {
                lo.y = p.y;
            }
            if p.y > hi.y {
                hi.y = p.y;
            }
        }
        scratch.stats = Some(WalkStats { sum, lo, hi });
        Ok(FrameDiagnostics::edge_tweak(&report, max_change))
    }

    /// Close by the wire of `plan`, writing the closed polygon's lengths into `lengths` and
    /// its directions into `out` (both resized to the vertex count).
    #[allow(clippy::too_many_arguments)]
    fn close_by_wire(
        &self,
        t: f64,
        plan: &WirePlan,
        lbar: &[f64],
        dirs: &[Vec2],
        extra: &[Constraint],
        lengths: &mut [f64],
        out: &mut Vec<Vec2>,
        scratch: &mut WireScratch,
    ) -> Result<WireReport> {
        let contour = self.contour;
        // Every entry is overwritten by a successful solve.
        out.resize(dirs.len(), Vec2::ZERO);
        plan.wire
            .close_with(lbar, dirs, extra, &plan.settings, lengths, out, scratch)
            .map_err(|f| match f {
                WireFailure::NotConverged {
                    iterations,
                    residual,
                    unmet,
                } => Error::WireNotConverged {
                    contour,
                    t,
                    iterations,
                    residual,
                    unmet,
                },
                WireFailure::Singular { .. } => Error::WireSingular { contour, t },
                WireFailure::BadConstraint { index } => Error::InvalidOption(format!(
                    "contour {contour}: constraint {index} names a missing or repeated vertex"
                )),
                WireFailure::Mismatch => Error::InvalidOption(format!(
                    "contour {contour}: the wire's inputs have mismatched lengths"
                )),
            })
    }

    /// `count` evenly spaced in-betweens, `t = k/(count − 1)`, with reused buffers (see
    /// [`Sequence`]); the same frames as [`Blend::frames`], bit for bit.
    pub fn sequence(&self, count: usize) -> Sequence<'_> {
        Sequence::new(self, count)
    }

    /// `count` evenly spaced in-betweens, `t = k/(count − 1)` (just `t = 0` when `count` is 1).
    pub fn frames(&self, count: usize) -> impl Iterator<Item = Result<Frame>> + '_ {
        frame_times(count).map(move |t| self.at(t))
    }
}

/// How the lane kernel places a frame at `t`: by the translation known before the walk when
/// there is one (the anchor `P_0`), else by the one read off the walk's sums.
#[cfg(feature = "simd")]
fn placing(placement: &Placement, t: f64) -> Placing<impl Fn(&WalkSums) -> Option<Vec2> + '_> {
    match placement.translation_before_walk(t) {
        Some(shift) => Placing::Known(shift),
        None if placement.reads_vertices() => Placing::Later,
        None => Placing::FromSums(move |sums: &WalkSums| placement.translation_from_sums(t, sums)),
    }
}

/// Auto's decision for a blend: the largest excess of the edge tweak over the probe times.
/// The targets of a frame: the keys' lengths and directions in the interpolating frame and
/// the rotation field's shape turns (eq. 3–5 where there are none; see
/// [`crate::rotation_field`]).
struct Targets<'a> {
    la: &'a [f64],
    lb: &'a [f64],
    da: &'a [f64],
    db: &'a [f64],
    shape_turn: Option<&'a [f64]>,
}

impl Targets<'_> {
    /// `L̄_i(t)`.
    fn length(&self, i: usize, t: f64) -> f64 {
        let (a, b) = (self.la[i], self.lb[i]);
        match self.shape_turn.map(|d| d[i]) {
            Some(delta) if delta != 0.0 => corrected(a, b, delta, t).0,
            _ => a + t * (b - a),
        }
    }

    /// `α_i(t)`, without the frame spin.
    fn direction(&self, i: usize, t: f64) -> f64 {
        let (a, b) = (self.da[i], self.db[i]);
        match self.shape_turn.map(|d| d[i]) {
            // α_Ai + t·ρ̄_i + arg((1 − t)·L_Ai + t·L_Bi·e^{iδ_i}), ρ̄_i = ρ_i − δ_i.
            Some(delta) if delta != 0.0 => {
                a + t * (b - a - delta) + corrected(self.la[i], self.lb[i], delta, t).1
            }
            _ => a + t * (b - a),
        }
    }
}

/// Reusable working buffers of [`Blend::at_with`] and [`Sequence`]: interpolated lengths, unit
/// edge directions, closed lengths and directions and the solver's buffers (for the wire) and
/// what the walk learnt for the placement.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    lbar: Vec<f64>,
    dirs: Vec<Vec2>,
    lengths: Vec<f64>,
    wire_dirs: Vec<Vec2>,
    wire: WireScratch,
    stats: Option<WalkStats>,
    #[cfg(feature = "simd")]
    lanes: LaneScratch,
    /// The plain path's vertices for [`Blend::at_into_slice`].
    frame: Vec<Point>,
}
