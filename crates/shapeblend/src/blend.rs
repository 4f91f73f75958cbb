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
use crate::closure::lanes::{LaneOutcome, LaneScratch, LaneTweak, Placing, WalkSums};
use crate::closure::{
    Closure, Constraint, EdgeTweak, TweakReport, Wire, WireFailure, WireScratch, WireSettings,
    AUTO_THRESHOLD, DEFAULT_BEND_WEIGHT, MAX_ITERATIONS,
};
use crate::error::{Error, Result};
use crate::intrinsic::IntrinsicForm;
use crate::placement::{Anchor, AnchorPath, AngleLine, Placement, RigidPart, WalkStats};
use crate::ring::Ring;
use crate::rotation_field::{corrected, shape_turns, DEFAULT_ROTATION_WINDOW};

/// How vertices travel between the keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Interpolate the intrinsic form (the paper's method).
    #[default]
    Intrinsic,
    /// Straight-line vertex paths, `P_i(t) = (1 − t)·P_Ai + t·P_Bi`: the baseline.
    Linear,
}

/// Default anisotropy below which the principal axis counts as undefined.
pub const AXIS_TOLERANCE: f64 = 1e-6;

/// Options of a blend.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendOptions {
    /// Intrinsic or linear.
    pub method: Method,
    /// How intrinsic in-betweens are closed (default [`Closure::Auto`]). Extra constraints
    /// ([`keep_area`](Self::keep_area), [`distances`](Self::distances)) imply the wire,
    /// whatever is asked for here.
    pub closure: Closure,
    /// The wire's bending weight: a turn of `δ` at the softest vertex costs like a change
    /// of `bend_weight · P̄/2π · δ` in the softest edge (see [`Wire`]); `f64::INFINITY`
    /// makes angles rigid. Must be positive.
    pub bend_weight: f64,
    /// [`Closure::Auto`] uses the wire when some edge-tweaked length leaves the range of its
    /// key lengths by more than this fraction of itself (or is not positive); see
    /// [`crate::closure::auto`]. Must not be negative.
    pub auto_threshold: f64,
    /// Make each in-between's signed area `(1 − t)·area(A) + t·area(B)` (implies the wire).
    pub keep_area: bool,
    /// Pairs of vertices `(I, J)` whose distance in each in-between is
    /// `(1 − t)·|P_AI − P_AJ| + t·|P_BI − P_BJ|` (section 4; implies the wire). In a
    /// [`ShapeBlend`](crate::ShapeBlend) built with one set of options the pairs apply to
    /// every contour; [`ShapeBlend::from_pairs_by_contour`](crate::ShapeBlend::from_pairs_by_contour)
    /// gives each contour pair options of its own.
    pub distances: Vec<(usize, usize)>,
    /// Most Newton steps of the wire per in-between.
    pub wire_max_iterations: usize,
    /// Anchor point (section 3; default [`Anchor::Auto`]: a vertex of the most rigid part,
    /// on the arc of its rotation, else the area centroid).
    pub anchor: Anchor,
    /// Angle line (section 3; default [`AngleLine::Auto`]: a line of the most rigid part,
    /// else the vertex fit).
    pub angle_line: AngleLine,
    /// Whole extra turns added to the angle line's rotation from the first key to the second.
    pub turns: i32,
    /// The principal axis is undefined when `(λ_max − λ_min)/(λ_max + λ_min)` of the area
    /// second moment is at most this.
    pub axis_tolerance: f64,
    /// Window of the rotation field on either side of each edge, in mean perimeters (default
    /// [`DEFAULT_ROTATION_WINDOW`]): the part of an edge's change of direction that its
    /// neighbourhood does not share is blended as straight lines blend it, not as a rotation
    /// (see [`crate::rotation_field`]). 0 interpolates every direction (the paper's eq. 3–4).
    /// Must be in [0, 0.5].
    pub rotation_window: f64,
}

impl Default for BlendOptions {
    fn default() -> Self {
        BlendOptions {
            method: Method::Intrinsic,
            closure: Closure::Auto,
            bend_weight: DEFAULT_BEND_WEIGHT,
            auto_threshold: AUTO_THRESHOLD,
            keep_area: false,
            distances: Vec::new(),
            wire_max_iterations: MAX_ITERATIONS,
            anchor: Anchor::Auto,
            angle_line: AngleLine::Auto,
            turns: 0,
            axis_tolerance: AXIS_TOLERANCE,
            rotation_window: DEFAULT_ROTATION_WINDOW,
        }
    }
}

/// What happened while computing one in-between.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameDiagnostics {
    /// Length of the closure gap before closing, `|Σ L̄_i·(cos α_i, sin α_i)|`.
    pub closure_gap: f64,
    /// The closure that produced the frame (`None` for linear blends); never
    /// [`Closure::Auto`]: auto reports its choice.
    pub closure: Option<Closure>,
    /// Newton steps of the wire (0 for the edge tweak, which is closed-form).
    pub iterations: usize,
    /// Largest relative length change `max |L_i − L̄_i| / L̄_i` (for the edge tweak,
    /// `max |S_i| / L̄_i`).
    pub max_relative_tweak: f64,
    /// Largest length change `max |L_i − L̄_i|`.
    pub max_length_change: f64,
    /// Largest turning-angle change made by the wire, radians (0 for the edge tweak).
    pub max_angle_change: f64,
    /// [`Closure::Auto`] chose the wire but it did not converge, so the frame is the edge
    /// tweak's.
    pub wire_failed: bool,
    /// Number of edges whose closed length is not positive (the in-between folds there).
    pub non_positive_edges: usize,
    /// The first such edge.
    pub first_non_positive_edge: Option<usize>,
    /// Rotation applied by the placement, in radians.
    pub rotation: f64,
}

impl FrameDiagnostics {
    /// A one-line warning when a closed length is not positive, or when auto wanted the
    /// wire and could not have it.
    pub fn warning(&self) -> Option<String> {
        let fold = self.first_non_positive_edge.map(|e| {
            format!(
                "{} tweaked edge length(s) are not positive (first: edge {e}); the in-between folds there",
                self.non_positive_edges
            )
        });
        match (fold, self.wire_failed) {
            (Some(f), true) => Some(format!(
                "{f}; the wire closure did not converge, so the edge tweak was kept"
            )),
            (Some(f), false) => Some(f),
            (None, true) => Some(
                "the edge tweak changes lengths too much, but the wire closure did not converge; the edge tweak was kept"
                    .to_string(),
            ),
            (None, false) => None,
        }
    }
}

/// One in-between.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Blend parameter.
    pub t: f64,
    /// Vertices (same count and order as the keys).
    pub points: Vec<Point>,
    /// Diagnostics (all zero for linear blends).
    pub diagnostics: FrameDiagnostics,
}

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
    method: Method,
    la: Vec<f64>,
    lb: Vec<f64>,
    da: Vec<f64>,
    db: Vec<f64>,
    tweak: EdgeTweak,
    /// The edge tweak's data dealt into SIMD lanes, when frames are edge-tweak frames.
    lanes: Option<LaneTweak>,
    wire: Option<Wire>,
    closure: Closure,
    auto: Option<(AutoChoice, f64)>,
    settings: WireSettings,
    area: Option<(f64, f64)>,
    distances: Vec<(usize, usize, f64, f64)>,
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

    /// Precompute the blend of `a` into `b`; errors name contour `contour`.
    pub fn for_contour(
        a: &Ring,
        b: &Ring,
        options: &BlendOptions,
        contour: usize,
    ) -> Result<Blend> {
        if a.len() != b.len() {
            return Err(Error::VertexCountMismatch {
                contour,
                a: a.len(),
                b: b.len(),
            });
        }
        if !(options.axis_tolerance >= 0.0 && options.axis_tolerance < 1.0) {
            return Err(Error::InvalidOption(format!(
                "axis tolerance {} is outside [0, 1)",
                options.axis_tolerance
            )));
        }
        let fa = IntrinsicForm::new(a);
        let fb = IntrinsicForm::new(b);
        if fa.signed_area() * fb.signed_area() < 0.0 {
            return Err(Error::OppositeOrientation {
                contour,
                area_a: fa.signed_area(),
                area_b: fb.signed_area(),
            });
        }
        // Turning-angle branches (item 4): make Σθ_A = Σθ_B with the fewest 2π moves.
        let mut theta_b = fb.turning().to_vec();
        let branch_moves = branches::reconcile(
            fa.turning(),
            &mut theta_b,
            fa.turning_number(),
            fb.turning_number(),
        );
        let da = fa.directions().to_vec();
        let mut db = if branch_moves == 0 {
            fb.directions().to_vec()
        } else {
            let raw: Vec<f64> = fb.directions().to_vec();
            crate::intrinsic::unwrap_directions(&raw, &theta_b)
        };
        // Branch of the second key: length-weighted mean rotation ρ̄ in [−π, π].
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..a.len() {
            let w = fa.lengths()[i] + fb.lengths()[i];
            num += w * (db[i] - da[i]);
            den += w;
        }
        let rho = num / den;
        let shift = -TAU * (rho / TAU).round();
        for d in &mut db {
            *d += shift;
        }
        let mean_rotation = rho + shift;
        let la = fa.lengths().to_vec();
        let lb = fb.lengths().to_vec();
        if !(0.0..=0.5).contains(&options.rotation_window) {
            return Err(Error::InvalidOption(format!(
                "rotation window {} is outside [0, 0.5]",
                options.rotation_window
            )));
        }
        let shape_turn = match options.method {
            Method::Intrinsic => {
                let rotation: Vec<f64> = da.iter().zip(&db).map(|(a, b)| b - a).collect();
                let weights: Vec<f64> = la.iter().zip(&lb).map(|(a, b)| 0.5 * (a + b)).collect();
                shape_turns(&rotation, &weights, options.rotation_window)
            }
            Method::Linear => None,
        };
        let tweak = EdgeTweak::new(&la, &lb);
        if options.bend_weight.is_nan() || options.bend_weight <= 0.0 {
            return Err(Error::InvalidOption(format!(
                "bend weight {} is not positive",
                options.bend_weight
            )));
        }
        if options.auto_threshold.is_nan() || options.auto_threshold < 0.0 {
            return Err(Error::InvalidOption(format!(
                "auto threshold {} is negative or not a number",
                options.auto_threshold
            )));
        }
        let n = a.len();
        let mut distances = Vec::with_capacity(options.distances.len());
        for &(i, j) in &options.distances {
            for k in [i, j] {
                if k >= n {
                    return Err(Error::IndexOutOfRange {
                        contour,
                        what: "distance vertex",
                        index: k,
                        len: n,
                    });
                }
            }
            if i == j {
                return Err(Error::InvalidOption(format!(
                    "contour {contour}: a distance needs two different vertices, got {i} and {j}"
                )));
            }
            let d = |r: &Ring| (r.points()[j] - r.points()[i]).hypot();
            distances.push((i, j, d(a), d(b)));
        }
        let area = options
            .keep_area
            .then(|| (fa.signed_area(), fb.signed_area()));
        let wants_wire =
            options.closure != Closure::EdgeTweak || area.is_some() || !distances.is_empty();
        let wire = if wants_wire && options.method == Method::Intrinsic {
            let rotation: Vec<f64> = da.iter().zip(&db).map(|(a, b)| b - a).collect();
            Wire::new(&la, &lb, &rotation, options.bend_weight)
        } else {
            None
        };
        let auto = (options.closure == Closure::Auto
            && options.method == Method::Intrinsic
            && area.is_none()
            && distances.is_empty())
        .then(|| {
            let targets = Targets {
                la: &la,
                lb: &lb,
                da: &da,
                db: &db,
                shape_turn: shape_turn.as_deref(),
            };
            auto_probe(&tweak, &targets, options.auto_threshold)
        });
        let placement = match options.method {
            Method::Intrinsic => Some(Placement::new(
                a,
                b,
                options,
                mean_rotation,
                (&da, &db),
                contour,
            )?),
            Method::Linear => None,
        };
        let mut blend = Blend {
            contour,
            a: a.clone(),
            b: b.clone(),
            method: options.method,
            la,
            lb,
            da,
            db,
            tweak,
            lanes: None,
            wire,
            closure: options.closure,
            auto,
            settings: WireSettings {
                max_iterations: options.wire_max_iterations,
            },
            area,
            distances,
            placement,
            branch_moves,
            mean_rotation,
            shape_turn,
        };
        if let (Some(placement), Method::Intrinsic) = (&blend.placement, blend.method) {
            // The lane kernel interpolates eq. 3–5 only; with shape turns the plain path
            // computes every frame.
            if blend.effective_closure() == Closure::EdgeTweak && blend.shape_turn.is_none() {
                blend.lanes = LaneTweak::new(
                    &blend.la,
                    &blend.lb,
                    (&blend.da, &blend.db),
                    &blend.tweak,
                    placement.spin_rate(),
                );
            }
        }
        // A principal-axis line follows the axis of the unplaced in-between through the
        // blend (see `Placement::set_axis_track`): sample it once here.
        if let Some(placement) = &blend.placement {
            if placement.wants_axis_track() {
                let mut q = Vec::with_capacity(blend.len());
                let samples: Vec<Option<f64>> = crate::placement::axis_track_times()
                    .map(|t| {
                        blend
                            .walk(t, 0.0, &mut q)
                            .ok()
                            .and_then(|_| placement.axis_of(&q))
                    })
                    .collect();
                if let Some(p) = blend.placement.as_mut() {
                    p.set_axis_track(&samples);
                }
            }
        }
        Ok(blend)
    }

    /// What [`Closure::Auto`] decided for this blend, and the largest excess it measured
    /// at [`AUTO_PROBES`](crate::closure::auto::AUTO_PROBES); `None` when auto was not asked
    /// for (or extra constraints imply the wire).
    pub fn auto_choice(&self) -> Option<(AutoChoice, f64)> {
        self.auto
    }

    /// The closure every frame of this blend uses first: constraints imply the wire, auto
    /// resolves to its choice.
    pub fn effective_closure(&self) -> Closure {
        if self.area.is_some() || !self.distances.is_empty() {
            return Closure::Wire;
        }
        match (self.closure, self.auto) {
            (Closure::Auto, Some((AutoChoice::UseWire, _))) => Closure::Wire,
            (Closure::Auto, _) => Closure::EdgeTweak,
            (c, _) => c,
        }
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
        match (&self.placement, self.method) {
            (Some(placement), Method::Intrinsic) => {
                if let Some(lanes) = &self.lanes {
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

    /// An edge-tweak frame by the lane kernel ([`crate::closure::lanes`]); `None` when the
    /// kernel does not take the frame ([`LaneOutcome::OutOfRange`]: a direction beyond the
    /// range of its sine and cosine, or a frame beyond the range of its stored units), and
    /// the plain path then computes it.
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
        let mut diag = FrameDiagnostics {
            closure_gap: report.gap.hypot(),
            closure: Some(Closure::EdgeTweak),
            iterations: 0,
            max_relative_tweak: report.max_relative,
            max_length_change: report.max_change,
            max_angle_change: 0.0,
            non_positive_edges: report.non_positive,
            first_non_positive_edge: report.first_non_positive,
            ..FrameDiagnostics::default()
        };
        if !report.placed {
            match placement.place(t, points, None) {
                Ok(rotation) => diag.rotation = rotation,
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
        if self.effective_closure() == Closure::EdgeTweak {
            return self.tweak_and_walk(t, scratch, points);
        }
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
        let mut diag = FrameDiagnostics::default();
        let extra = self.constraints_at(t);
        let mut wired = false;
        let effective = self.effective_closure();
        // Only auto's own choice of the wire may fall back to the edge tweak; an explicit
        // request, and the constraints, report the wire's failure.
        let auto_wire = matches!(self.auto, Some((AutoChoice::UseWire, _)));
        if effective == Closure::Wire && !auto_wire {
            self.close_by_wire(t, lbar, dirs, &extra, lengths, wire_dirs, wire, &mut diag)?;
            wired = true;
        } else {
            if effective == Closure::Wire {
                // Auto chose the wire; keep the edge tweak only if the wire fails.
                match self.close_by_wire(t, lbar, dirs, &extra, lengths, wire_dirs, wire, &mut diag)
                {
                    Ok(()) => wired = true,
                    Err(Error::WireNotConverged { .. } | Error::WireSingular { .. }) => {
                        diag.wire_failed = true;
                    }
                    Err(e) => return Err(e),
                }
            }
            if !wired {
                let report =
                    self.tweak
                        .close(lbar, dirs, lengths)
                        .ok_or(Error::ClosureSingular {
                            contour: self.contour,
                            t,
                        })?;
                diag.closure = Some(Closure::EdgeTweak);
                diag.iterations = 0;
                diag.closure_gap = report.gap.hypot();
                diag.max_relative_tweak = report.max_relative;
                diag.max_length_change = lengths
                    .iter()
                    .zip(lbar.iter())
                    .map(|(l, b)| (l - b).abs())
                    .fold(0.0, f64::max);
                diag.max_angle_change = 0.0;
                diag.non_positive_edges = report.non_positive;
                diag.first_non_positive_edge = report.first_non_positive;
            }
        }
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
        Ok(FrameDiagnostics {
            closure_gap: report.gap.hypot(),
            closure: Some(Closure::EdgeTweak),
            iterations: 0,
            max_relative_tweak: report.max_relative,
            max_length_change: max_change,
            max_angle_change: 0.0,
            non_positive_edges: report.non_positive,
            first_non_positive_edge: report.first_non_positive,
            ..FrameDiagnostics::default()
        })
    }

    /// The extra constraints at `t`: area and distances interpolated between the keys.
    fn constraints_at(&self, t: f64) -> Vec<Constraint> {
        let lerp = |a: f64, b: f64| a + t * (b - a);
        self.area
            .iter()
            .map(|&(a, b)| Constraint::Area { target: lerp(a, b) })
            .chain(
                self.distances
                    .iter()
                    .map(|&(i, j, a, b)| Constraint::Distance {
                        i,
                        j,
                        target: lerp(a, b),
                    }),
            )
            .collect()
    }

    /// Close by the wire, writing the closed polygon's lengths into `lengths` and its
    /// directions into `out` (both resized to the vertex count).
    #[allow(clippy::too_many_arguments)]
    fn close_by_wire(
        &self,
        t: f64,
        lbar: &[f64],
        dirs: &[Vec2],
        extra: &[Constraint],
        lengths: &mut [f64],
        out: &mut Vec<Vec2>,
        scratch: &mut WireScratch,
        diag: &mut FrameDiagnostics,
    ) -> Result<()> {
        let contour = self.contour;
        let wire = self.wire.as_ref().ok_or_else(|| {
            Error::InvalidOption(format!(
                "contour {contour}: the wire closure was not prepared"
            ))
        })?;
        // Every entry is overwritten by a successful solve.
        out.resize(dirs.len(), Vec2::ZERO);
        let report = wire
            .close_with(lbar, dirs, extra, &self.settings, lengths, out, scratch)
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
            })?;
        *diag = FrameDiagnostics {
            closure_gap: report.gap.hypot(),
            closure: Some(Closure::Wire),
            iterations: report.iterations,
            max_relative_tweak: report.max_relative,
            max_length_change: report.max_length_change,
            max_angle_change: report.max_angle_change,
            non_positive_edges: report.non_positive,
            first_non_positive_edge: report.first_non_positive,
            ..FrameDiagnostics::default()
        };
        Ok(())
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
fn placing(placement: &Placement, t: f64) -> Placing<impl Fn(&WalkSums) -> Option<Vec2> + '_> {
    match placement.translation_before_walk(t) {
        Some(shift) => Placing::Known(shift),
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

fn auto_probe(tweak: &EdgeTweak, targets: &Targets<'_>, threshold: f64) -> (AutoChoice, f64) {
    let (la, lb) = (targets.la, targets.lb);
    let n = la.len();
    let mut worst = 0.0_f64;
    let mut lengths = vec![0.0; n];
    for &t in &auto::AUTO_PROBES {
        let lbar: Vec<f64> = (0..n).map(|i| targets.length(i, t)).collect();
        // A rotation of all directions does not change the tweak, so the frame spin is
        // left out.
        let dirs: Vec<Vec2> = (0..n)
            .map(|i| Vec2::from_angle(targets.direction(i, t)))
            .collect();
        match tweak.close(&lbar, &dirs, &mut lengths) {
            Some(report) if report.non_positive == 0 => {
                worst = worst.max(auto::excess(la, lb, &lbar, &lengths));
            }
            // Folded or singular: the edge tweak cannot be trusted here.
            _ => worst = f64::INFINITY,
        }
    }
    (auto::choose(worst, 0, threshold), worst)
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
    lanes: LaneScratch,
    /// The plain path's vertices for [`Blend::at_into_slice`].
    frame: Vec<Point>,
}

/// Evenly spaced in-betweens of a [`Blend`], one after another.
///
/// Each frame is [`Blend::at`]'s at its `t`, bit for bit (a frame is a function of the blend
/// and `t` alone, however it is asked for); the sequence reuses its buffers, so
/// [`Sequence::next_into`] and [`Sequence::next_into_slice`] make a whole sequence without
/// allocating.
///
/// ```
/// use shapeblend::{Blend, BlendOptions, Ring};
/// use kurbo::Point;
/// let a = Ring::new(vec![Point::new(0., 0.), Point::new(4., 0.), Point::new(4., 1.), Point::new(0., 1.)])?;
/// let b = Ring::new(vec![Point::new(0., 0.), Point::new(0., 4.), Point::new(-1., 4.), Point::new(-1., 0.)])?;
/// let blend = Blend::new(&a, &b, &BlendOptions::default())?;
/// for frame in blend.sequence(50) {
///     let frame = frame?;
///     assert_eq!(frame.points, blend.at(frame.t)?.points);
/// }
/// # Ok::<(), shapeblend::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Sequence<'a> {
    blend: &'a Blend,
    count: usize,
    next: usize,
    scratch: Scratch,
}

impl<'a> Sequence<'a> {
    fn new(blend: &'a Blend, count: usize) -> Sequence<'a> {
        Sequence {
            blend,
            count,
            next: 0,
            scratch: Scratch::default(),
        }
    }

    /// The parameter of frame `k`, as [`frame_times`] gives it.
    fn time(&self, k: usize) -> f64 {
        if self.count <= 1 {
            0.0
        } else if k + 1 == self.count {
            1.0
        } else {
            k as f64 / (self.count - 1) as f64
        }
    }

    /// The next frame written into `points` (resized to the vertex count; cleared on error):
    /// its `t` and diagnostics, or `None` after the last frame. Reusing `points` makes a
    /// whole sequence allocation-free.
    pub fn next_into(
        &mut self,
        points: &mut Vec<Point>,
    ) -> Option<Result<(f64, FrameDiagnostics)>> {
        if self.next >= self.count {
            return None;
        }
        points.resize(self.blend.len(), Point::ZERO);
        let r = self.next_into_slice(points)?;
        if r.is_err() {
            points.clear();
        }
        Some(r)
    }

    /// The next frame written into `out`, which must hold exactly [`Blend::len`] points
    /// ([`Error::OutputLength`] otherwise, and the frame is skipped; on any error the contents
    /// of `out` are unspecified), as [`Blend::at_into_slice`] does; `None` after the last
    /// frame.
    pub fn next_into_slice(
        &mut self,
        out: &mut [Point],
    ) -> Option<Result<(f64, FrameDiagnostics)>> {
        if self.next >= self.count {
            return None;
        }
        let t = self.time(self.next);
        self.next += 1;
        Some(
            self.blend
                .at_into_slice(t, &mut self.scratch, out)
                .map(|d| (t, d)),
        )
    }
}

impl Iterator for Sequence<'_> {
    type Item = Result<Frame>;

    fn next(&mut self) -> Option<Result<Frame>> {
        let mut points = Vec::with_capacity(self.blend.len());
        let r = self.next_into(&mut points)?;
        Some(r.map(|(t, diagnostics)| Frame {
            t,
            points,
            diagnostics,
        }))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.count - self.next.min(self.count);
        (left, Some(left))
    }
}

/// `count` evenly spaced parameters `t = k/(count − 1)`, `k = 0 … count − 1`.
pub fn frame_times(count: usize) -> impl Iterator<Item = f64> {
    (0..count).map(move |k| {
        if count <= 1 {
            0.0
        } else if k + 1 == count {
            1.0
        } else {
            k as f64 / (count - 1) as f64
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::articulated::{Cap, Limb, Pose};

    fn arm_blend(options: &BlendOptions, joints: usize) -> Blend {
        let limb = Limb {
            cap: Cap::Round(5),
            pieces: 4,
            ..Limb::new(vec![2.0; joints + 1], 0.4)
        };
        let pa = Pose {
            base: 0.2,
            joints: vec![0.1; joints],
        };
        let pb = Pose {
            base: 2.0,
            joints: vec![0.9; joints],
        };
        let a = Ring::new(limb.outline(&pa)).unwrap();
        let b = Ring::new(limb.outline(&pb)).unwrap();
        Blend::new(&a, &b, options).unwrap()
    }

    /// The three-joint arm blended by the edge tweak (the lane kernel), placed by the area
    /// centroid (whose target the lane kernel predicts) and the mean rotation.
    fn edge_tweak_arm() -> Blend {
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            anchor: Anchor::Centroid,
            angle_line: AngleLine::MeanRotation,
            ..BlendOptions::default()
        };
        arm_blend(&options, 3)
    }

    /// The lane kernel and placement of an edge-tweak blend.
    fn lane_parts(blend: &Blend) -> (&LaneTweak, &Placement) {
        (
            blend.lanes.as_ref().unwrap(),
            blend.placement.as_ref().unwrap(),
        )
    }

    fn diameter(points: &[Point]) -> f64 {
        let (mut lo, mut hi) = (points[0], points[0]);
        for p in points {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        (hi - lo).hypot()
    }

    #[test]
    fn sequence_matches_independent_frames() {
        let cases = [
            BlendOptions::default(),
            BlendOptions {
                turns: 2,
                ..BlendOptions::default()
            },
            BlendOptions {
                angle_line: AngleLine::Edge(3),
                anchor: Anchor::Vertex(0),
                ..BlendOptions::default()
            },
            BlendOptions {
                anchor: Anchor::Vertex(0),
                closure: Closure::EdgeTweak,
                // The paper's interpolation: the lane kernel's domain.
                rotation_window: 0.0,
                ..BlendOptions::default()
            },
            BlendOptions {
                method: Method::Linear,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::EdgeTweak,
                // The paper's interpolation: the lane kernel's domain.
                rotation_window: 0.0,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
        ];
        for (c, options) in cases.iter().enumerate() {
            let blend = arm_blend(options, 3);
            for count in [1, 2, 3, 1000] {
                let frames: Vec<Frame> = blend.sequence(count).map(|f| f.unwrap()).collect();
                assert_eq!(frames.len(), count);
                let times: Vec<f64> = frame_times(count).collect();
                for (f, &t) in frames.iter().zip(&times) {
                    assert_eq!(f.t, t);
                    let exact = blend.at(t).unwrap();
                    let scale = diameter(&exact.points);
                    let worst = f
                        .points
                        .iter()
                        .zip(&exact.points)
                        .map(|(p, q)| (*p - *q).hypot())
                        .fold(0.0, f64::max);
                    assert!(
                        worst <= 1e-12 * scale,
                        "case {c}, count {count}, t = {t}: {worst:e} vs {scale}"
                    );
                    let (d, e) = (f.diagnostics, exact.diagnostics);
                    assert!((d.rotation - e.rotation).abs() <= 1e-12);
                    assert!((d.closure_gap - e.closure_gap).abs() <= 1e-12 * scale);
                }
            }
        }
    }

    #[test]
    fn reused_scratch_gives_identical_frames() {
        let blend = arm_blend(&BlendOptions::default(), 2);
        let other = arm_blend(&BlendOptions::default(), 5);
        let mut scratch = Scratch::default();
        let mut points = Vec::new();
        for t in [0.0, 0.3, 0.77, 1.0, 1.4] {
            // Interleave a blend of another size so the buffers really are reused.
            other.at_with(t, &mut scratch, &mut points).unwrap();
            let d = blend.at_with(t, &mut scratch, &mut points).unwrap();
            let exact = blend.at(t).unwrap();
            assert_eq!(points, exact.points);
            assert_eq!(d, exact.diagnostics);
        }
    }

    #[test]
    fn frames_written_into_slices_equal_frames_in_vectors() {
        let cases = [
            (BlendOptions::default(), 0.37),
            (
                BlendOptions {
                    method: Method::Linear,
                    ..BlendOptions::default()
                },
                0.37,
            ),
            (
                BlendOptions {
                    closure: Closure::Wire,
                    ..BlendOptions::default()
                },
                0.37,
            ),
            // The lane kernel (above) and the plain path it falls back to beyond the range
            // of its sine and cosine.
            (
                BlendOptions {
                    closure: Closure::EdgeTweak,
                    // The paper's interpolation: the lane kernel's domain.
                    rotation_window: 0.0,
                    turns: 1,
                    ..BlendOptions::default()
                },
                1e6,
            ),
        ];
        for (options, t) in &cases {
            let blend = arm_blend(options, 3);
            let n = blend.len();
            let exact = blend.at(*t).unwrap();
            let mut scratch = Scratch::default();
            // An odd offset into a larger buffer, whose other points must stay untouched.
            let mut buf = vec![Point::new(-7.0, 7.0); n + 13];
            let d = blend
                .at_into_slice(*t, &mut scratch, &mut buf[5..5 + n])
                .unwrap();
            assert_eq!(&buf[5..5 + n], exact.points.as_slice());
            assert_eq!(d, exact.diagnostics);
            assert!(buf[..5]
                .iter()
                .chain(&buf[5 + n..])
                .all(|p| *p == Point::new(-7.0, 7.0)));
            let short = blend.at_into_slice(*t, &mut scratch, &mut buf[..n - 1]);
            assert_eq!(
                short,
                Err(Error::OutputLength {
                    expected: n,
                    found: n - 1
                })
            );
            // Sequences: the same frames into a slice as into a vector.
            let mut seq = blend.sequence(40);
            let mut vec_seq = blend.sequence(40);
            let mut points = Vec::new();
            while let Some(r) = seq.next_into_slice(&mut buf[..n]) {
                let (ts, ds) = r.unwrap();
                let (tv, dv) = vec_seq.next_into(&mut points).unwrap().unwrap();
                assert_eq!((ts, ds), (tv, dv));
                assert_eq!(&buf[..n], points.as_slice());
            }
            assert!(vec_seq.next_into(&mut points).is_none());
            let mut seq = blend.sequence(3);
            let wrong = seq.next_into_slice(&mut buf[..n + 1]).unwrap();
            assert!(matches!(wrong, Err(Error::OutputLength { found, .. }) if found == n + 1));
        }
    }

    #[test]
    fn vectors_are_resized_to_the_frame_and_cleared_on_error() {
        let blend = arm_blend(&BlendOptions::default(), 2);
        let mut scratch = Scratch::default();
        let mut points = vec![Point::ZERO; 3 * blend.len()];
        blend.at_with(0.5, &mut scratch, &mut points).unwrap();
        assert_eq!(points, blend.at(0.5).unwrap().points);
        assert!(blend.at_with(f64::NAN, &mut scratch, &mut points).is_err());
        assert!(points.is_empty());
    }

    #[test]
    fn wire_frames_with_reused_buffers_match_a_plain_reference() {
        // The optimised wire frame (`at_with`, buffers reused across blends of other sizes)
        // against a straightforward one: directions by `f64::sin_cos`, `Wire::close` with
        // fresh buffers, a plain walk and the placement without walk statistics.
        let cases = [
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                bend_weight: 0.05,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                keep_area: true,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                distances: vec![(0, 7)],
                ..BlendOptions::default()
            },
        ];
        let mut scratch = Scratch::default();
        let mut points = Vec::new();
        let mut compared = 0;
        for (c, options) in cases.iter().enumerate() {
            // Joint counts of the small arms; 0 is the bench's timing limb at about 10³
            // vertices, which the Gauss–Newton step takes in several blocks.
            for joints in [1, 3, 6, 0] {
                let blend = if joints == 0 {
                    let (limb, pa, pb) = crate::articulated::timing_limb(1000);
                    let a = Ring::new(limb.outline(&pa)).unwrap();
                    let b = Ring::new(limb.outline(&pb)).unwrap();
                    Blend::new(&a, &b, options).unwrap()
                } else {
                    arm_blend(options, joints)
                };
                let other = arm_blend(options, joints + 2);
                let wire = blend.wire.as_ref().unwrap();
                let placement = blend.placement.as_ref().unwrap();
                for t in [0.0, 0.15, 0.37, 0.5, 0.8, 1.0, 1.2] {
                    let Ok(d) = blend.at_with(t, &mut scratch, &mut points) else {
                        assert!(blend.at(t).is_err(), "case {c}, t = {t}");
                        continue;
                    };
                    let lbar = blend.interpolated_lengths(t);
                    let dirs: Vec<Vec2> = blend
                        .interpolated_directions(t)
                        .iter()
                        .map(|a| Vec2::new(a.cos(), a.sin()))
                        .collect();
                    let n = lbar.len();
                    let (mut lengths, mut out) = (vec![0.0; n], vec![Vec2::ZERO; n]);
                    let extra = blend.constraints_at(t);
                    let r = wire
                        .close(
                            &lbar,
                            &dirs,
                            &extra,
                            &blend.settings,
                            &mut lengths,
                            &mut out,
                        )
                        .unwrap();
                    let mut q = vec![Point::ZERO];
                    for i in 0..n - 1 {
                        let p = q[i] + lengths[i] * out[i];
                        q.push(p);
                    }
                    let rotation = placement.place(t, &mut q, None).unwrap();
                    let scale = diameter(&q);
                    let worst = points
                        .iter()
                        .zip(&q)
                        .map(|(p, q)| (*p - *q).hypot())
                        .fold(0.0, f64::max);
                    assert!(
                        worst <= 1e-13 * scale,
                        "case {c}, {joints} joints, t = {t}: {worst:e} vs {scale}"
                    );
                    assert_eq!(d.iterations, r.iterations);
                    assert!((d.rotation - rotation).abs() <= 1e-13);
                    assert!((d.max_angle_change - r.max_angle_change).abs() <= 1e-13);
                    assert!((d.max_length_change - r.max_length_change).abs() <= 1e-13 * scale);
                    assert_eq!(d.non_positive_edges, r.non_positive);
                    compared += 1;
                    // Let a blend of another size use the buffers in between.
                    let _ = other.at_with(t, &mut scratch, &mut points);
                }
            }
        }
        assert!(compared >= 95, "{compared} frames compared");
    }

    #[test]
    fn fused_edge_tweak_reports_what_the_closure_reports() {
        // The frame's diagnostics against `EdgeTweak::close` on the interpolated lengths and
        // directions (computed here with `f64::sin_cos`), and its edges against the closed
        // lengths.
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            ..BlendOptions::default()
        };
        let blend = arm_blend(&options, 3);
        let (fa, fb) = (
            IntrinsicForm::new(blend.key_a()),
            IntrinsicForm::new(blend.key_b()),
        );
        let tweak = EdgeTweak::new(fa.lengths(), fb.lengths());
        for t in [0.0, 0.2, 0.5, 0.9, 1.0] {
            let frame = blend.at(t).unwrap();
            let lbar = blend.interpolated_lengths(t);
            let dirs: Vec<Vec2> = blend
                .interpolated_directions(t)
                .iter()
                .map(|a| Vec2::new(a.cos(), a.sin()))
                .collect();
            let mut lengths = vec![0.0; lbar.len()];
            let r = tweak.close(&lbar, &dirs, &mut lengths).unwrap();
            let d = frame.diagnostics;
            assert_eq!(d.closure, Some(Closure::EdgeTweak));
            assert!((d.closure_gap - r.gap.hypot()).abs() < 1e-12);
            assert!((d.max_relative_tweak - r.max_relative).abs() < 1e-12);
            let change = lengths
                .iter()
                .zip(&lbar)
                .map(|(l, b)| (l - b).abs())
                .fold(0.0, f64::max);
            assert!((d.max_length_change - change).abs() < 1e-12);
            assert_eq!(d.non_positive_edges, r.non_positive);
            let n = frame.points.len();
            for (i, l) in lengths.iter().enumerate() {
                let e = (frame.points[(i + 1) % n] - frame.points[i]).hypot();
                assert!((e - l).abs() < 1e-12, "t = {t}, edge {i}: {e} vs {l}");
            }
        }
    }

    /// A star-shaped ring of `n` vertices: radius `1 + a·sin(2θ + φ) + 0.1·sin 5θ` (an
    /// elongated shape, so its principal axis is defined), scaled by `size`.
    fn star(n: usize, a: f64, phi: f64, size: f64) -> Ring {
        Ring::new(
            (0..n)
                .map(|i| {
                    let th = TAU * i as f64 / n as f64;
                    let r = size * (1.0 + a * (2.0 * th + phi).sin() + 0.1 * (5.0 * th).sin());
                    Point::new(r * th.cos() + 0.3 * size, r * th.sin() - 0.1 * size)
                })
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn lane_kernel_matches_the_plain_path() {
        // Every lane layout (n < 8 with empty lanes, n = 8m exactly, one pad, seven pads),
        // every anchor and angle line, interpolation and extrapolation, huge and tiny shapes:
        // the lane kernel's frame and diagnostics against steps 1–4 done plainly.
        let placements = [
            (Anchor::Centroid, AngleLine::MeanRotation),
            (Anchor::VertexMean, AngleLine::MeanRotation),
            (Anchor::Vertex(2), AngleLine::MeanRotation),
            // P_0: placed before the walk, written in place.
            (Anchor::Vertex(0), AngleLine::MeanRotation),
            (Anchor::Centroid, AngleLine::Edge(1)),
            (Anchor::Vertex(0), AngleLine::PrincipalAxis),
            // No rigid part in these stars: the fallback, centroid and vertex fit.
            (Anchor::Centroid, AngleLine::VertexFit),
            (Anchor::Auto, AngleLine::Auto),
        ];
        let mut compared = 0;
        for n in [3, 4, 5, 7, 8, 9, 15, 16, 17, 56, 57, 63, 64, 65, 200, 1001] {
            for size in [1.0, 1e-150, 3e150] {
                let (a, b) = (star(n, 0.3, 0.0, size), star(n, 0.2, 1.3, 1.7 * size));
                for &(anchor, angle_line) in &placements {
                    let options = BlendOptions {
                        closure: Closure::EdgeTweak,
                        // The paper's interpolation: the lane kernel's domain.
                        rotation_window: 0.0,
                        anchor,
                        angle_line,
                        ..BlendOptions::default()
                    };
                    let blend = Blend::new(&a, &b, &options).unwrap();
                    assert!(blend.lanes.is_some());
                    let placement = blend.placement.as_ref().unwrap();
                    for t in [-0.6, 0.0, 0.3, 0.5, 1.0, 1.8] {
                        let mut scratch = Scratch::default();
                        let mut lane_points = Vec::new();
                        let lane = blend.at_with(t, &mut scratch, &mut lane_points);
                        let mut plain_points = Vec::new();
                        blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
                        let plain =
                            blend.close_walk_place(t, placement, &mut scratch, &mut plain_points);
                        let (lane, plain) = match (lane, plain) {
                            (Ok(l), Ok(p)) => (l, p),
                            (Err(l), Err(p)) => {
                                assert_eq!(l.to_string(), p.to_string());
                                continue;
                            }
                            (l, p) => panic!("n = {n}, t = {t}: {l:?} vs {p:?}"),
                        };
                        let d = diameter(&plain_points);
                        for (p, q) in lane_points.iter().zip(&plain_points) {
                            assert!(
                                (*p - *q).hypot() <= 1e-12 * d,
                                "n = {n}, size {size}, {anchor:?}, {angle_line:?}, t = {t}: {p:?} vs {q:?}"
                            );
                        }
                        assert_eq!(lane_points.len(), plain_points.len());
                        let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-9 * scale;
                        assert!(close(lane.closure_gap, plain.closure_gap, d));
                        assert!(close(lane.max_length_change, plain.max_length_change, d));
                        assert!(close(
                            lane.max_relative_tweak,
                            plain.max_relative_tweak,
                            1.0
                        ));
                        assert!(close(lane.rotation, plain.rotation, 1.0));
                        assert_eq!(lane.non_positive_edges, plain.non_positive_edges);
                        assert_eq!(lane.first_non_positive_edge, plain.first_non_positive_edge);
                        assert_eq!(lane.closure, plain.closure);
                        compared += 1;
                    }
                }
            }
        }
        assert!(compared > 1500, "{compared}");
    }

    /// Two 61-pointed stars blended by the edge tweak, whose far extrapolations (t = 2 … 5,
    /// −2, −4) fold edges.
    fn folding_stars() -> Blend {
        let (a, b) = (star(61, 0.3, 0.0, 1.0), star(61, 0.45, 2.0, 0.5));
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            ..BlendOptions::default()
        };
        Blend::new(&a, &b, &options).unwrap()
    }

    #[test]
    fn auto_placement_agrees_between_the_lane_kernel_and_the_plain_path() {
        // Automatic placement on an arm (a rigid base cap: a directed line and the arc
        // anchor), with auto anchor or line alone and with extra turns: frames alone, by the
        // plain steps and in a sequence agree.
        let placements = [
            (Anchor::Auto, AngleLine::Auto, 0),
            (Anchor::Auto, AngleLine::MeanRotation, 0),
            (Anchor::Auto, AngleLine::Edge(2), 0),
            (Anchor::Centroid, AngleLine::Auto, 0),
            (Anchor::Auto, AngleLine::Auto, 1),
        ];
        for (anchor, angle_line, turns) in placements {
            let options = BlendOptions {
                closure: Closure::EdgeTweak,
                // The paper's interpolation: the lane kernel's domain.
                rotation_window: 0.0,
                anchor,
                angle_line,
                turns,
                ..BlendOptions::default()
            };
            let blend = arm_blend(&options, 3);
            assert!(blend.lanes.is_some() && blend.rigid_part().is_some());
            let placement = blend.placement.as_ref().unwrap();
            let count = 41;
            let sequence: Vec<Frame> = blend.sequence(count).map(|f| f.unwrap()).collect();
            for (k, frame) in sequence.iter().enumerate() {
                let t = frame.t;
                let alone = blend.at(t).unwrap();
                let mut scratch = Scratch::default();
                let mut plain = Vec::new();
                blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
                blend
                    .close_walk_place(t, placement, &mut scratch, &mut plain)
                    .unwrap();
                let d = diameter(&plain);
                for ((p, q), r) in alone.points.iter().zip(&plain).zip(&frame.points) {
                    assert!(
                        (*p - *q).hypot() <= 1e-12 * d,
                        "{anchor:?} {angle_line:?} {k}"
                    );
                    assert!(
                        (*r - *q).hypot() <= 1e-12 * d,
                        "{anchor:?} {angle_line:?} {k}"
                    );
                }
            }
        }
    }

    #[test]
    fn lane_frames_are_a_function_of_t_alone() {
        // A frame is the same, bit for bit, whether the blend is fresh or has made 240 frames
        // near every reference before (a centroid predictor built after 32 frames once
        // changed the last digits), and it is the plain path's to 10⁻¹³ of its size.
        let blend = edge_tweak_arm();
        let (_, placement) = lane_parts(&blend);
        let mut scratch = Scratch::default();
        let mut points = Vec::new();
        let mut worst = 0.0_f64;
        let times: Vec<f64> = (0..=240).map(|k| k as f64 / 240.0).collect();
        let warm: Vec<Frame> = times.iter().map(|&t| blend.at(t).unwrap()).collect();
        for (&t, lane) in times.iter().zip(&warm) {
            let fresh = edge_tweak_arm().at(t).unwrap();
            assert_eq!(fresh.points, lane.points, "t = {t}");
            assert_eq!(blend.at(t).unwrap().points, lane.points, "t = {t}, again");
            blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
            blend
                .close_walk_place(t, placement, &mut scratch, &mut points)
                .unwrap();
            let size = diameter(&points);
            for (p, q) in lane.points.iter().zip(&points) {
                worst = worst.max((*p - *q).hypot() / size);
            }
        }
        assert!(worst <= 1e-13, "{worst:e}");
    }

    #[test]
    fn lane_kernel_counts_folded_edges_like_the_plain_path() {
        // Far extrapolation folds edges: the count and the first folded edge agree.
        let blend = folding_stars();
        let placement = blend.placement.as_ref().unwrap();
        let mut folded = 0;
        for t in [2.0, 3.0, 5.0, -2.0, -4.0] {
            let mut scratch = Scratch::default();
            let mut points = Vec::new();
            let lane = blend.at_with(t, &mut scratch, &mut points).unwrap();
            blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
            let plain = blend
                .close_walk_place(t, placement, &mut scratch, &mut points)
                .unwrap();
            assert_eq!(lane.non_positive_edges, plain.non_positive_edges, "t = {t}");
            assert_eq!(lane.first_non_positive_edge, plain.first_non_positive_edge);
            folded += lane.non_positive_edges;
        }
        assert!(folded > 0, "no folded edge: the test does not test");
    }

    #[test]
    fn directions_beyond_the_fast_range_take_the_plain_path() {
        // |α| > 10⁶ at t = 10⁶ (the mean rotation spins the frame's directions by 2π·t): the
        // lane kernel declines and the plain path computes it.
        let (a, b) = (star(20, 0.3, 0.0, 1.0), star(20, 0.2, 1.3, 1.0));
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            anchor: Anchor::Centroid,
            angle_line: AngleLine::MeanRotation,
            turns: 1,
            ..BlendOptions::default()
        };
        let blend = Blend::new(&a, &b, &options).unwrap();
        let lanes = blend.lanes.as_ref().unwrap();
        let placement = blend.placement.as_ref().unwrap();
        let t = 1e6;
        let mut scratch = Scratch::default();
        let mut points = vec![Point::ZERO; 20];
        assert!(blend
            .lane_frame(lanes, t, placement, &mut scratch, &mut points)
            .is_none());
        let frame = blend.at(t).unwrap();
        assert_eq!(frame.points.len(), 20);
        assert!(frame
            .points
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite()));
    }

    #[test]
    fn sequences_are_the_frames_alone() {
        // Every frame of a sequence is the frame alone at its t, bit for bit: edge tweak
        // (lane kernel), with a rigid-part anchor (default) and the area centroid, and the
        // wire.
        for opts in [
            BlendOptions::default(),
            BlendOptions {
                anchor: Anchor::Centroid,
                angle_line: AngleLine::MeanRotation,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
        ] {
            let blend = arm_blend(
                &BlendOptions {
                    rotation_window: 0.0,
                    ..opts
                },
                3,
            );
            for frame in blend.sequence(70) {
                let frame = frame.unwrap();
                assert_eq!(
                    frame.points,
                    blend.at(frame.t).unwrap().points,
                    "t = {}",
                    frame.t
                );
            }
        }
    }
}
