//! Placement of the intrinsic in-between: anchor point path and angle line (section 3).
//!
//! An intrinsic description is invariant to rigid motion, so every in-between must be told
//! where to stand and which way to face:
//!
//! * the **anchor point** ([`Anchor`]) — a vertex, the area centroid or the vertex mean —
//!   moves on the straight line between its positions in the two keys,
//!   `a(t) = (1 − t)·a_A + t·a_B`, or, for [`Anchor::Auto`], on the arc of a rigid motion
//!   ([`AnchorPath`]);
//! * the **angle line** ([`AngleLine`]) — an edge, the line through two vertices, the principal
//!   axis of area, or the mean edge rotation — turns from its direction `φ_A` in the first key
//!   to `φ_B` in the second, `φ(t) = φ_A + t·(Δ + 2π·turns)`, where `Δ` is the shorter rotation
//!   (`|Δ| ≤ π`) and `turns` adds whole spins.
//!
//! The in-between built from the interpolated intrinsic form is rotated about its own anchor
//! until its angle line has direction `φ(t)`, then moved so that its anchor lies on `a(t)`.
//!
//! **Automatic placement** ([`Anchor::Auto`], [`AngleLine::Auto`], the defaults for rings) is
//! resolved once, when the blend is built: [`find_rigid_part`] looks for the part of the
//! outline that moves most rigidly between the matched keys (a forearm swinging about the
//! elbow leaves the upper arm rigid). When there is one, the angle line is the line through
//! two far-apart vertices of that part ([`RigidPart::line_vertices`], its rotation `Δ` taken
//! on the branch of the part's own edges in the interpolating frame), and the anchor is a
//! vertex of the part ([`RigidPart::anchor_vertex`]) moving on the arc of a rotation by the
//! angle line's `Δ + 2π·turns` about a fixed centre ([`AnchorPath::Arc`]): that is exactly how
//! a rigid part moves, so a rigid motion of the whole ring is reproduced at every `t`. When
//! no part is rigid (two drawings in different poses), `Auto` is the area centroid on the
//! chord and the vertex fit, exactly as [`Anchor::Centroid`] and [`AngleLine::VertexFit`] —
//! unless the centroid **strays**: when the area centroid of some in-between at the probe
//! times [`CENTROID_PROBES`] lies outside the disc about its vertex mean that holds all its
//! vertices, the anchor of the whole blend is the vertex
//! mean instead. The centroid of a simple polygon lies in its convex hull, inside that disc,
//! so this changes nothing for in-betweens that do not cross themselves; it takes over where
//! an in-between folds so that its signed area nearly cancels and the "centroid", moments
//! over that area, lies far from every vertex (a large contour of one drawing matched to a
//! tiny one of another), which would throw the in-between far off the picture. The choice is
//! made once, when the blend is built, so every frame is still a function of `t` alone.
//!
//! The **vertex fit** turns the in-between so that the least-squares (Procrustes) rotation
//! of the first key onto it, vertex to vertex, is `t·ω`, `ω` being that rotation of the first
//! key onto the second. It asks nothing of single edges, so it suits two drawings whose
//! small edges turn every way between the keys: the mean edge rotation of such keys is a
//! mean of that noise and can turn the in-between away from both keys (a tumble); the fit
//! follows the whole outline, and the in-between's orientation never leaves `[0, ω]`.
//!
//! The principal axis is a line without a direction, so `Δ` is known only modulo π. The
//! in-betweens are built in a frame whose edge directions interpolate those of the keys
//! (`α_i(t) = (1 − t)·α̃_Ai + t·α̃_Bi`, with the branch of the second key chosen so that the
//! length-weighted mean edge rotation `ρ̄` lies in [−π, π]). In that frame the axis of the
//! unplaced in-between moves continuously with `t`; [`crate::Blend::new`] samples it at 65
//! values of `t` and follows it modulo π. The axis rotation `Δ` is the change along that
//! track (congruent modulo π to the measured axes of the keys), and the axis of each
//! in-between is taken on the side nearest the track. (When the track cannot be followed
//! because some sampled in-between has no defined axis, `Δ` is the value nearest to `ρ̄` and
//! the side the one nearest `φ(t)`.) Nothing depends on vertex
//! labels, so relabelling the start vertex of both keys leaves every in-between unchanged, and
//! nothing flips by 180° between consecutive frames. [`AngleLine::MeanRotation`] uses that
//! interpolating frame itself: it needs no axis and works for round shapes.

mod anchor_path;
mod rigid_part;
pub(crate) use rigid_part::is_nearly_rigid;

use std::f64::consts::{PI, TAU};

use kurbo::{Affine, Point, Vec2};

use crate::blend::BlendOptions;
#[cfg(feature = "simd")]
use crate::closure::lanes::WalkSums;
use crate::error::{Error, Key, Result};
use crate::intrinsic::{nearest_branch, wrap_angle};
use crate::ring::{
    area_moments, is_flat, procrustes_rotation, procrustes_rotation_of, vertex_mean, AreaMoments,
    Ring,
};

pub use anchor_path::{AnchorPath, Route, ARC_MIN_SINE};
pub use rigid_part::{
    find_near_rigid_part, find_rigid_part, RigidPart, COLLINEAR_TOLERANCE, NEAR_RIGID_SHARE,
    NEAR_RIGID_TOLERANCE, PART_TIE, RIGID_ANGLE_TOLERANCE, RIGID_LENGTH_TOLERANCE, RIGID_RESIDUAL,
};

/// The point whose path fixes translation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Anchor {
    /// A vertex of the most rigid part of the outline, moving on the arc of that part's
    /// rotation; the area centroid on the chord when no part is rigid, or the vertex mean
    /// where that centroid strays (see the [module documentation](self)). The default; an open polyline ([`crate::OpenBlend`])
    /// takes it as its vertex mean, on the arc of the fit's rotation when the whole polyline
    /// moves nearly rigidly (`crate::open`).
    #[default]
    Auto,
    /// Vertex `k` (the paper's choice is `P_0`).
    Vertex(usize),
    /// The area centroid (index-free; "good for objects in free fall").
    Centroid,
    /// The mean of the vertices.
    VertexMean,
}

/// The line whose rotation fixes orientation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleLine {
    /// The line through two far-apart vertices of the most rigid part of the outline; the
    /// vertex fit ([`AngleLine::VertexFit`]) when no part is rigid (see the [module documentation](self)). The
    /// default; an open polyline ([`crate::OpenBlend`]) takes it as the vertex fit, with
    /// its size guard ([`crate::SIZE_GUARD`]).
    #[default]
    Auto,
    /// Edge `k`, directed from `P_k` to `P_{k+1}` (the paper's figure 3 uses `L_0`).
    Edge(usize),
    /// The line from vertex `i` to vertex `j`.
    Vertices(usize, usize),
    /// The major principal axis of area; an error when it is not well defined.
    PrincipalAxis,
    /// The length-weighted mean rotation of the edges (index-free, always defined).
    MeanRotation,
    /// The least-squares fit of the vertices: the in-between at `t` is turned so that the
    /// Procrustes rotation of the first key onto it, vertex to vertex, is `t·ω`, where `ω` is
    /// that rotation of the first key onto the second (index-free up to the correspondence,
    /// always defined; `|ω| ≤ π`). Robust where the keys are two drawings whose small edges
    /// turn every way: the mean edge rotation is then a mean of noise, the fit follows the
    /// whole outline.
    VertexFit,
}

/// What the walk of an in-between (eq. 18) learns about its vertices on the way, so that the
/// placement need not pass over them again: their sum in order (the vertex mean is
/// `sum / n`, exactly as [`vertex_mean`] computes it) and their bounding box.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct WalkStats {
    /// `Σ P_i`, summed from `P_0` to `P_{n−1}`.
    pub(crate) sum: Vec2,
    /// Smallest coordinates.
    pub(crate) lo: Point,
    /// Largest coordinates.
    pub(crate) hi: Point,
}

/// Anchor and angle line of one contour, with what depends only on the keys precomputed.
#[derive(Clone, Debug)]
pub(crate) struct Placement {
    contour: usize,
    /// The anchor, resolved: never [`Anchor::Auto`].
    anchor: Anchor,
    /// Whether the anchor is the area centroid because [`Anchor::Auto`] found no rigid part
    /// (it then yields to the vertex mean where the centroid strays: see
    /// [`Placement::anchor_at_vertex_mean`]).
    auto_centroid: bool,
    /// The path of the anchor from the first key to the second.
    path: AnchorPath,
    /// Whether the path is the arc of the line's rotation ([`Anchor::Auto`] with a part);
    /// [`Placement::set_axis_track`] then renews it.
    arc: bool,
    /// The rigid part that [`Anchor::Auto`] or [`AngleLine::Auto`] resolved to, if any.
    part: Option<RigidPart>,
    mean_rotation: f64,
    line: LinePlan,
    spin: f64,
    axis_tolerance: f64,
    /// For the principal axis: the axis direction of the unplaced in-between sampled at
    /// `t = k/(len − 1)` and unwrapped modulo π into a continuous track (empty when it could
    /// not be followed; see [`Placement::set_axis_track`]).
    axis_track: Vec<f64>,
    /// For the vertex fit: the vertices fitted (every vertex, or a nearly rigid part's) and
    /// their positions in the first key (both empty for other lines).
    fit_indices: Vec<usize>,
    fit_from: Vec<Point>,
}

/// The times at which a blend checks whether the centroid of its in-betweens strays (module
/// docs): `t = k/8`, `k = 1 … 7`.
pub const CENTROID_PROBES: [f64; 7] = [0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875];

/// Number of intervals at which [`Placement::set_axis_track`] samples the in-between's axis.
pub(crate) const AXIS_TRACK_INTERVALS: usize = 64;

/// The parameters `t = k / AXIS_TRACK_INTERVALS`, `k = 0 … AXIS_TRACK_INTERVALS`.
pub(crate) fn axis_track_times() -> impl Iterator<Item = f64> {
    (0..=AXIS_TRACK_INTERVALS).map(|k| k as f64 / AXIS_TRACK_INTERVALS as f64)
}

#[derive(Clone, Copy, Debug)]
enum LinePlan {
    /// A directed line measured on the in-between: `from → to`.
    Directed {
        from: usize,
        to: usize,
        phi_a: f64,
        delta: f64,
    },
    Axis {
        phi_a: f64,
        delta: f64,
    },
    Mean,
    /// The vertex fit: Procrustes rotation `omega` of the first key onto the second.
    Fit {
        omega: f64,
    },
}

fn check_index(contour: usize, what: &'static str, index: usize, len: usize) -> Result<()> {
    if index < len {
        Ok(())
    } else {
        Err(Error::IndexOutOfRange {
            contour,
            what,
            index,
            len,
        })
    }
}

fn direction(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

fn axis_of(points: &[Point], tolerance: f64) -> Option<(f64, AreaMoments)> {
    let m = area_moments(points)?;
    let (angle, anisotropy) = m.principal_axis();
    (anisotropy > tolerance).then_some((angle, m))
}

impl Placement {
    /// Precompute the placement of a blend of `a` into `b` with the anchor, angle line, turns
    /// and axis tolerance of `options`. `mean_rotation` is `ρ̄`, the
    /// length-weighted mean rotation of the edges in the interpolating frame, and
    /// `frame_directions` the edge directions `(α̃_A, α̃_B)` of the two keys in that frame.
    pub(crate) fn new(
        a: &Ring,
        b: &Ring,
        options: &BlendOptions,
        mean_rotation: f64,
        frame_directions: (&[f64], &[f64]),
        contour: usize,
    ) -> Result<Placement> {
        let (anchor, line, axis_tolerance) =
            (options.anchor, options.angle_line, options.axis_tolerance);
        let n = a.len();
        let wants_part = anchor == Anchor::Auto || line == AngleLine::Auto;
        let part = if wants_part {
            find_rigid_part(a, b)
        } else {
            None
        };
        // Section 3: Auto resolves to a vertex of the rigid part and the line through two of
        // its vertices, or to the centroid and the vertex fit without one.
        let (anchor, arc) = match (anchor, part) {
            // A nearly rigid part that is the whole ring has no vertex better than another:
            // its area centroid moves on the arc.
            (Anchor::Auto, Some(p)) if !p.exact && p.edges >= n => (Anchor::Centroid, true),
            (Anchor::Auto, Some(p)) => (Anchor::Vertex(p.anchor_vertex(n)), true),
            (Anchor::Auto, None) => (Anchor::Centroid, false),
            (other, _) => (other, false),
        };
        let (anchor_a, anchor_b) = match anchor {
            Anchor::Vertex(k) => {
                check_index(contour, "anchor vertex", k, n)?;
                (a.points()[k], b.points()[k])
            }
            Anchor::Centroid | Anchor::Auto => (a.centroid(), b.centroid()),
            Anchor::VertexMean => (a.vertex_mean(), b.vertex_mean()),
        };
        let directed = |from: usize, to: usize| {
            let phi_a = direction(a.points()[to] - a.points()[from]);
            let phi_b = direction(b.points()[to] - b.points()[from]);
            LinePlan::Directed {
                from,
                to,
                phi_a,
                delta: wrap_angle(phi_b - phi_a),
            }
        };
        let line = match line {
            AngleLine::Auto => match part {
                // A nearly rigid part is placed by the fit of its own vertices, on the branch
                // of its edges in the interpolating frame (see below).
                Some(p) if !p.exact => {
                    let (da, db) = frame_directions;
                    let omega = procrustes_rotation_of(
                        p.vertices(n).map(|k| (a.points()[k], b.points()[k])),
                    );
                    let frame = da
                        .get(p.first)
                        .zip(db.get(p.first))
                        .map_or(omega, |(a, b)| b - a);
                    LinePlan::Fit {
                        omega: nearest_branch(omega, frame),
                    }
                }
                Some(p) => {
                    let (from, to) = p.line_vertices(a.points());
                    let LinePlan::Directed { phi_a, delta, .. } = directed(from, to) else {
                        unreachable!("`directed` makes a directed line")
                    };
                    // The part's edges turn by the same angle in the interpolating frame up to
                    // 2π (they are rigid); take the line's rotation on their branch, so that
                    // the placement does not spin the frame by whole turns against them.
                    let (da, db) = frame_directions;
                    let frame = da
                        .get(p.first)
                        .zip(db.get(p.first))
                        .map_or(delta, |(a, b)| b - a);
                    LinePlan::Directed {
                        from,
                        to,
                        phi_a,
                        delta: nearest_branch(delta, frame),
                    }
                }
                None => LinePlan::Fit {
                    omega: procrustes_rotation(a.points(), b.points()),
                },
            },
            AngleLine::Edge(k) => {
                check_index(contour, "angle-line edge", k, n)?;
                directed(k, (k + 1) % n)
            }
            AngleLine::Vertices(i, j) => {
                check_index(contour, "angle-line vertex", i, n)?;
                check_index(contour, "angle-line vertex", j, n)?;
                if i == j {
                    return Err(Error::InvalidOption(format!(
                        "contour {contour}: the angle line needs two different vertices, got {i} and {j}"
                    )));
                }
                directed(i, j)
            }
            AngleLine::PrincipalAxis => {
                let (phi_a, _) =
                    axis_of(a.points(), axis_tolerance).ok_or(Error::UndefinedAxis {
                        contour,
                        key: Key::First,
                    })?;
                let (axis_b, _) =
                    axis_of(b.points(), axis_tolerance).ok_or(Error::UndefinedAxis {
                        contour,
                        key: Key::Second,
                    })?;
                // Δ ≡ axis_b − φ_A (mod π), nearest the mean edge rotation ρ̄.
                let phi_b = axis_b + PI * ((phi_a + mean_rotation - axis_b) / PI).round();
                LinePlan::Axis {
                    phi_a,
                    delta: phi_b - phi_a,
                }
            }
            AngleLine::MeanRotation => LinePlan::Mean,
            AngleLine::VertexFit => LinePlan::Fit {
                omega: procrustes_rotation(a.points(), b.points()),
            },
        };
        let fit_indices: Vec<usize> = match (line, part) {
            (LinePlan::Fit { .. }, Some(p)) if options.angle_line == AngleLine::Auto => {
                p.vertices(n).collect()
            }
            (LinePlan::Fit { .. }, _) => (0..n).collect(),
            _ => Vec::new(),
        };
        let fit_from = fit_indices.iter().map(|&k| a.points()[k]).collect();
        let mut placement = Placement {
            contour,
            anchor,
            auto_centroid: options.anchor == Anchor::Auto && part.is_none(),
            path: AnchorPath::Chord {
                from: anchor_a,
                to: anchor_b,
            },
            arc,
            part,
            mean_rotation,
            line,
            spin: TAU * f64::from(options.turns),
            axis_tolerance,
            axis_track: Vec::new(),
            fit_indices,
            fit_from,
        };
        if let Some(route) = &options.anchor_route {
            // The drawn route replaces the chord or the arc; the anchor stays the one chosen.
            placement.arc = false;
            placement.path = AnchorPath::Route {
                from: anchor_a,
                to: anchor_b,
                route: route.clone(),
            };
        }
        if let Some(gravity) = options.anchor_gravity {
            // The parabola replaces the chord or the arc; the anchor stays the one chosen.
            placement.arc = false;
            placement.path = AnchorPath::Parabola {
                from: anchor_a,
                to: anchor_b,
                gravity,
            };
        }
        placement.renew_arc();
        Ok(placement)
    }

    /// The rotation of the angle line from the first key to the second, whole turns included:
    /// `Δ + 2π·turns` (for the mean rotation, `ρ̄ + 2π·turns`).
    pub(crate) fn line_rotation(&self) -> f64 {
        let delta = match self.line {
            LinePlan::Directed { delta, .. } | LinePlan::Axis { delta, .. } => delta,
            LinePlan::Mean => self.mean_rotation,
            LinePlan::Fit { omega } => omega,
        };
        delta + self.spin
    }

    /// For an arc path, make it the arc of the angle line's current rotation.
    fn renew_arc(&mut self) {
        if self.arc {
            let (from, to) = match self.path {
                AnchorPath::Chord { from, to }
                | AnchorPath::Arc { from, to, .. }
                | AnchorPath::Route { from, to, .. }
                | AnchorPath::Parabola { from, to, .. } => (from, to),
            };
            self.path = AnchorPath::arc(from, to, self.line_rotation());
        }
    }

    /// Whether the anchor is the area centroid only for want of a rigid part (see the
    /// module docs): such an anchor yields to the vertex mean where an in-between's centroid
    /// strays from its vertices.
    pub(crate) fn centroid_may_yield(&self) -> bool {
        self.auto_centroid
    }

    /// Anchor every in-between at its vertex mean, on the same kind of path between the
    /// keys' vertex means `a`, `b` (module docs: a straying centroid).
    pub(crate) fn anchor_at_vertex_mean(&mut self, a: Point, b: Point) {
        self.anchor = Anchor::VertexMean;
        self.auto_centroid = false;
        self.path = self.path.with_ends(a, b);
    }

    /// The rigid part that automatic placement resolved to, if any.
    pub(crate) fn rigid_part(&self) -> Option<RigidPart> {
        self.part
    }

    /// The anchor as resolved (never [`Anchor::Auto`]) and its path.
    pub(crate) fn anchor_path(&self) -> (Anchor, AnchorPath) {
        (self.anchor, self.path.clone())
    }

    /// Whether [`Placement::set_axis_track`] should be called (principal-axis lines only).
    pub(crate) fn wants_axis_track(&self) -> bool {
        matches!(self.line, LinePlan::Axis { .. })
    }

    /// The axis of the unplaced in-between `q(t)` (the interpolating frame, before any
    /// rotation) at `t = k/(samples.len() − 1)`, in (−π/2, π/2], or `None` where it is not
    /// defined.
    ///
    /// The axis of `q(t)` moves continuously with `t` while it is defined. The rotation
    /// `Δ` is taken as the change of that continuous track from the first key to the
    /// second (congruent modulo π to the measured axes, as it must be), and each in-between
    /// takes the side of its axis nearest the track. Choosing `Δ` instead as the value nearest
    /// the mean edge rotation `ρ̄` could disagree with the track by π; the correction
    /// `φ(t) − axis(q(t))` then had to grow from 0 to π across the blend and the side choice
    /// flipped the in-between by 180° where it crossed π/2. When some sample has no defined
    /// axis the track cannot be followed and the `ρ̄` rule is kept.
    pub(crate) fn set_axis_track(&mut self, samples: &[Option<f64>]) {
        let LinePlan::Axis { phi_a, delta } = &mut self.line else {
            return;
        };
        if samples.len() < 2 || samples.iter().any(Option::is_none) {
            return;
        }
        let mut track = Vec::with_capacity(samples.len());
        let mut prev = *phi_a;
        for axis in samples.iter().flatten() {
            prev = axis + PI * ((prev - axis) / PI).round();
            track.push(prev);
        }
        // The end of the track is the second key's axis up to rounding; use the measured
        // axis on the track's side so that the second key comes back exactly.
        let end = track[track.len() - 1];
        let phi_b = *phi_a + *delta;
        let phi_b = phi_b + PI * ((end - phi_b) / PI).round();
        *delta = phi_b - *phi_a;
        self.axis_track = track;
        self.renew_arc();
    }

    /// The principal-axis direction of an unplaced in-between, with this placement's
    /// tolerance.
    pub(crate) fn axis_of(&self, q: &[Point]) -> Option<f64> {
        axis_of(q, self.axis_tolerance).map(|(angle, _)| angle)
    }

    /// The tracked axis direction at `t` (piecewise linear between samples, extended
    /// linearly beyond [0, 1]), or `None` without a track.
    fn tracked_axis(&self, t: f64) -> Option<f64> {
        let n = self.axis_track.len();
        if n < 2 {
            return None;
        }
        let x = t * (n - 1) as f64;
        let k = (x.floor().max(0.0) as usize).min(n - 2);
        let (a, b) = (self.axis_track[k], self.axis_track[k + 1]);
        Some(a + (x - k as f64) * (b - a))
    }

    /// The extra rotation added to every direction of the interpolating frame at `t` (only
    /// the mean-rotation line spins the frame itself).
    pub(crate) fn frame_spin(&self, t: f64) -> f64 {
        match self.line {
            LinePlan::Mean => self.spin * t,
            _ => 0.0,
        }
    }

    /// The rate of [`Placement::frame_spin`]: `frame_spin(t) = t · spin_rate()`.
    #[cfg_attr(not(feature = "simd"), allow(dead_code))] // used by the lane kernel only
    pub(crate) fn spin_rate(&self) -> f64 {
        match self.line {
            LinePlan::Mean => self.spin,
            _ => 0.0,
        }
    }

    /// The translation that places an in-between walked from the origin before it is walked:
    /// known when the angle line turns no vertex (`mean`) and the anchor is `P_0`, the
    /// paper's choice, which the walk starts at; `None` otherwise.
    #[cfg(feature = "simd")]
    pub(crate) fn translation_before_walk(&self, t: f64) -> Option<Vec2> {
        matches!(
            (self.line, self.anchor),
            (LinePlan::Mean, Anchor::Vertex(0))
        )
        .then(|| self.path.at(t).to_vec2())
    }

    /// Whether placing an in-between reads its vertices (an angle line through some of them,
    /// or a fit): its walk's sums cannot place it.
    #[cfg(feature = "simd")]
    pub(crate) fn reads_vertices(&self) -> bool {
        !matches!(self.line, LinePlan::Mean)
    }

    /// The translation that places an in-between walked from the origin, read off the sums
    /// of its walk, when the angle line turns no vertex (`mean`, whose rotation is in the
    /// frame spin); `None` for other lines, which need [`Placement::place`]. The anchor rules
    /// are those of `place`: the area centroid falls back to the vertex mean for a flat
    /// polygon.
    #[cfg(feature = "simd")]
    pub(crate) fn translation_from_sums(&self, t: f64, sums: &WalkSums) -> Option<Vec2> {
        if !matches!(self.line, LinePlan::Mean) {
            return None;
        }
        let own = match self.anchor {
            Anchor::Vertex(k) => sums.vertex(k),
            Anchor::VertexMean => sums.vertex_mean(),
            Anchor::Centroid | Anchor::Auto => {
                sums.centroid().unwrap_or_else(|| sums.vertex_mean())
            }
        };
        Some(self.path.at(t) - own)
    }

    /// Rotate and move the in-between `q` (built in the interpolating frame) into place.
    /// Returns the rotation applied, in radians.
    /// `stats`, when given, must be those of `q` (see [`WalkStats`]).
    pub(crate) fn place(&self, t: f64, q: &mut [Point], stats: Option<&WalkStats>) -> Result<f64> {
        let (map, rotation) = self.map_for(t, q, stats, 1.0)?;
        for p in q.iter_mut() {
            *p = map * *p;
        }
        Ok(rotation)
    }

    /// The map that places the in-between `q`, walked in units `scale` times smaller than the
    /// keys' (1, or the lane kernel's stored units), and the rotation it applies: the
    /// rotation and the anchor are read off `q` as it is (uniform scaling changes neither the
    /// angle line's direction nor where the anchor sits on the shape), and the map scales,
    /// turns and moves every vertex in one pass ([`Placement::place`] applies it).
    /// `stats`, when given, must be those of `q` (see [`WalkStats`]).
    pub(crate) fn map_for(
        &self,
        t: f64,
        q: &[Point],
        stats: Option<&WalkStats>,
        scale: f64,
    ) -> Result<(Affine, f64)> {
        let mut moments = None;
        let rotation = match self.line {
            LinePlan::Mean => 0.0,
            LinePlan::Directed {
                from,
                to,
                phi_a,
                delta,
            } => {
                let v = q[to] - q[from];
                if v.x == 0.0 && v.y == 0.0 {
                    return Err(Error::DegenerateAngleLine {
                        contour: self.contour,
                        i: from,
                        j: to,
                        t,
                    });
                }
                phi_a + t * (delta + self.spin) - direction(v)
            }
            LinePlan::Axis { phi_a, delta } => {
                let (axis, m) = axis_of(q, self.axis_tolerance).ok_or(Error::UndefinedAxisAt {
                    contour: self.contour,
                    t,
                })?;
                moments = Some(m);
                let predicted = phi_a + t * delta;
                let reference = self.tracked_axis(t).unwrap_or(predicted);
                let side = nearest_axis_side(axis, reference);
                predicted + t * self.spin - side
            }
            // The fit's rotation is interpolated like a line's: t·(ω + 2π·turns).
            LinePlan::Fit { omega } => {
                let fitted = self.fit_from.iter().zip(&self.fit_indices);
                let turn = procrustes_rotation_of(fitted.map(|(&p, &k)| (p, q[k])));
                t * (omega + self.spin) - turn
            }
        };
        let own_anchor = match self.anchor {
            Anchor::Vertex(k) => q[k],
            Anchor::Centroid | Anchor::Auto => match moments {
                Some(m) => m.centroid,
                None => area_centroid_only(q, stats),
            },
            Anchor::VertexMean => match stats {
                Some(s) if !q.is_empty() => (s.sum / q.len() as f64).to_point(),
                _ => vertex_mean(q),
            },
        };
        let target = self.path.at(t);
        let map = Affine::translate(target.to_vec2())
            * Affine::rotate(rotation)
            * Affine::scale(scale)
            * Affine::translate(-own_anchor.to_vec2());
        Ok((map, rotation))
    }
}

/// [`crate::ring::area_centroid`] without the second moments, in one pass without index
/// arithmetic. Like [`crate::ring::area_moments`] it works in units of the largest coordinate
/// offset from the vertex mean (so huge and tiny shapes do not overflow), but rounded up to a
/// power of two, so that scaling is an exact multiplication instead of a division per
/// coordinate; the centroid agrees with `area_centroid` to rounding (≈ 10⁻¹⁶ relative).
///
/// With the walk's `stats` the vertex mean and the largest offset come without a pass of
/// their own (the largest offset from the mean is attained at a side of the bounding box,
/// since subtraction rounds monotonically, so it is the same number). The rule "the area
/// vanishes when `|A| ≤ 10⁻¹⁴·perimeter²`" is decided first against the cheaper bound
/// `Σ (|Δx| + |Δy|) ≥ perimeter`; only when that bound cannot settle it is the perimeter summed
/// (with `sqrt(Δx² + Δy²)`), so the decision is the rule's own.
fn area_centroid_only(points: &[Point], stats: Option<&WalkStats>) -> Point {
    let n = points.len();
    let (o, largest) = match stats {
        Some(s) if n > 0 => {
            let o = (s.sum / n as f64).to_point();
            let largest = (s.hi.x - o.x)
                .abs()
                .max((o.x - s.lo.x).abs())
                .max((s.hi.y - o.y).abs())
                .max((o.y - s.lo.y).abs());
            (o, largest)
        }
        _ => {
            let o = vertex_mean(points);
            let largest = points
                .iter()
                .map(|p| (*p - o).x.abs().max((*p - o).y.abs()))
                .fold(0.0_f64, f64::max);
            (o, largest)
        }
    };
    if n < 3 || !(largest > 0.0 && largest.is_finite()) {
        return o;
    }
    // 2^e ≥ largest, and its reciprocal, both exact (e is far from the exponent limits).
    let e = largest.log2().ceil().clamp(-1000.0, 1000.0) as i32;
    let (scale, inv) = (2f64.powi(e), 2f64.powi(-e));
    let (mut a2, mut cx, mut cy, mut l1) = (0.0, 0.0, 0.0, 0.0);
    let mut add = |p: Point, q: Point| {
        let (p, q) = ((p - o) * inv, (q - o) * inv);
        let c = p.cross(q);
        a2 += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
        l1 += (q.x - p.x).abs() + (q.y - p.y).abs();
    };
    for w in points.windows(2) {
        add(w[0], w[1]);
    }
    add(points[n - 1], points[0]);
    let area = 0.5 * a2;
    if area.is_nan() {
        return o;
    }
    // l1 ≥ perimeter up to rounding.
    let flat = is_flat(area, l1, || {
        let scaled = |p: Point| (p - o) * inv;
        let mut per = (scaled(points[0]) - scaled(points[n - 1])).hypot2().sqrt();
        for w in points.windows(2) {
            per += (scaled(w[1]) - scaled(w[0])).hypot2().sqrt();
        }
        per
    });
    if flat {
        return o;
    }
    o + Vec2::new(cx / (6.0 * area), cy / (6.0 * area)) * scale
}

/// The direction `axis + kπ` nearest to `reference`.
fn nearest_axis_side(axis: f64, reference: f64) -> f64 {
    // (For huge extrapolated `t` the rounding may miss by a multiple of π; the result is
    // still a direction of the axis, which is all the placement needs.)
    let a = axis + PI * ((reference - axis) / PI).round();
    nearest_branch(a, reference)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_side_is_nearest() {
        assert!((nearest_axis_side(0.1, 3.0) - (0.1 + PI)).abs() < 1e-12);
        assert!((nearest_axis_side(0.1, -3.0) - (0.1 - PI)).abs() < 1e-12);
        assert!((nearest_axis_side(0.1, 0.2) - 0.1).abs() < 1e-12);
    }
}
