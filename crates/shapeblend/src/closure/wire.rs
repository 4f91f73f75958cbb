//! The wire model (section 2.2): close the polygon by changing lengths *and* turning angles.
//!
//! *Why one long file:* the model's derivation (below) is the spec the code is checked
//! against, and the solver's pieces — the structured step, the line search, the rescue paths —
//! share one iteration's state (`State`, `Rows`, `Moments`); split apart they would pass it
//! all around. The dense Newton step lives in `dense.rs`, the direction-variable solver in
//! `newton.rs`; the last hundred lines are its tests.
//!
//! The paper treats the unclosed interpolated polygon "as a piece of wire which can possibly
//! stretch, but which can only bend at polygon vertices", with stiffness inversely
//! proportional to how much each edge length and each vertex angle changes between the keys,
//! and takes "the unique equilibrium shape" when the two ends are forced to meet. The formulas
//! are in a thesis we do not have; this module is our design.
//!
//! # Variables
//!
//! Starting from the interpolated polygon (lengths `L̄_i`, eq. 5, directions `α_i`, eq. 3–4/8)
//! the wire changes every edge length by `s_i` and every turning angle by `δ_i`
//! (`i = 0 … n−1`; `δ_0` is the turn at vertex 0 from edge `n−1` to edge 0):
//!
//! ```text
//! ℓ_i = L̄_i + s_i,    φ_i = δ_1 + … + δ_i  (φ_0 = 0),    e_i = (cos(α_i + φ_i), sin(α_i + φ_i)),
//! v_i = ℓ_i e_i,       P_0 = 0,  P_{i+1} = P_i + v_i                                    (eq. 18)
//! ```
//!
//! so changing `δ_j` rotates edges `j … n−1` rigidly about `P_j`. Every vertex is treated
//! alike, vertex 0 included: the turns must still add up to the keys' total turning,
//! `Σ δ_i = 0` (one constraint row), so the result does not depend on which vertex is
//! labelled 0. (Without that row, a bend at vertex 0 would be free and the wire would close
//! the gap by swinging whole limbs about it.)
//!
//! # Stiffness and the objective
//!
//! Compliances (inverse stiffnesses) come from the keys, like eq. 7:
//!
//! * edges: `σ_Li = L_ABi = max(|L_Ai − L_Bi|, L_tol)` — exactly the edge tweak's weights,
//!   with its rigid-motion rule ([`super::RIGID_TOL`]);
//! * vertices: `σ_θi = max(|θ_Ai − θ_Bi|, θ_tol)` with `θ_tol = TOL_FRACTION · max_i |θ_Ai − θ_Bi|`;
//!   when every `|θ_Ai − θ_Bi| ≤ ANGLE_RIGID_TOL` all `σ_θi` are equal.
//!
//! Each family is normalised by its largest member, so that the softest edge and the softest
//! vertex have compliance 1, and the two families are made comparable by one length,
//!
//! ```text
//! λ_bend = bend_weight · P̄ / (2π)          (P̄: mean perimeter of the keys)
//! ```
//!
//! A turn of `δ` at the softest vertex costs as much as a change of `λ_bend·δ` in the softest
//! edge's length. `P̄/2π` is the radius of a circle with the shape's perimeter: a turn `δ` at
//! a vertex moves the far side of the shape by about that radius times `δ`, so with
//! `bend_weight = 1` bending and stretching are charged by the displacement they cause.
//! (A mean edge length would make the balance depend on how finely the outline is sampled;
//! the perimeter does not.) The objective, in squared length units, is
//!
//! ```text
//! f(s, δ) = Σ_i s_i² / c_Li  +  Σ_i δ_i² / c_θi,
//! c_Li = (σ_Li / max σ_L)²,   c_θi = (σ_θi / max σ_θ)² / λ_bend²
//! ```
//!
//! minimised subject to the constraint rows `g(s, δ) = 0`:
//!
//! * closure, 2 rows: `Σ ℓ_i e_i = 0`;
//! * turning, 1 row: `Σ δ_i = 0` (absent when `bend_weight = ∞`: then `δ ≡ 0`);
//! * optional extra rows ([`Constraint`]): signed area `½ Σ P_i × P_{i+1} = A*` and distances
//!   `|P_J − P_I| = d*` (section 4's "distance between specified pairs of non-adjacent polygon
//!   vertices").
//!
//! `bend_weight = ∞` (rigid angles) makes every `c_θi` zero and the problem is the edge
//! tweak's (section 2.1, eq. 6–17) exactly: the same weights, the same constraint.
//!
//! # The Newton step
//!
//! With `x = (s, δ)`, the diagonal compliance `W = diag(c_L, c_θ)` and the `k × (2n)` Jacobian
//! `J` of the `k` constraint rows, the Lagrangian is `Φ = xᵀW⁻¹x + 2νᵀg(x)` (the factor 2 only
//! scales `ν`). A Gauss–Newton step (sequential quadratic programming without the constraints'
//! curvature) linearises the constraints at the current `x` and solves the quadratic problem
//! `min xₙᵀW⁻¹xₙ` s.t. `g(x) + J(xₙ − x) = 0` exactly:
//!
//! ```text
//! xₙ = W Jᵀ ν,    (J W Jᵀ) ν = J x − g(x)        — a k × k system
//! ```
//!
//! which is eq. 9–17 again when `δ ≡ 0` (then `k = 2`, `J W Jᵀ` is eq. 10–12 and `xₙ` is
//! eq. 17 with `ν = −λ/2`). A fixed point satisfies `W⁻¹x = Jᵀν` and `g = 0`: the exact
//! first-order conditions of the wire problem. The Jacobian columns are cheap:
//!
//! ```text
//! ∂(Σ v_i)/∂s_i = e_i,     ∂(Σ v_i)/∂δ_j = perp(Σ_{i≥j} v_i) = perp(P_n − P_j)   (j ≥ 1)
//! ∂(Σ δ_i)/∂δ_j = 1
//! ```
//!
//! so, with the closure and turning rows only (`k = 3`, or 2 for rigid angles), the entries
//! of `J W Jᵀ` and `J x` are moments such as `Σ c_θj (P_n − P_j)(P_n − P_j)ᵀ`, expanded into
//! sums over `P_j` that the forward pass gathers while it evaluates `g` (one `sin_cos` per
//! rotated edge), and the update `s_i = c_Li ν_c·e_i`, `δ_i = c_θi (ν_c·perp(P_n − P_i) + ν_t)`
//! is fused into the next forward pass: one `O(n)` sweep per step (three passes over each block
//! of [`STEP_BLOCK`] edges — update and direction changes, the turns in a loop without
//! branches, then vertices and moments — in edge order, so the sums are those of one pass).
//!
//! Gauss–Newton converges only linearly (the neglected curvature `ν·∇²g` sets the rate).
//! After `GN_STEPS` (5) steps, and from the start when there are extra rows, the solver
//! switches to Newton steps that include the closure's curvature. In *direction* variables
//! (`φ_i`, the change of edge `i`'s direction, `δ_i = φ_i − φ_{i−1}`) the closure is separable,
//! so its curvature is block diagonal and the Hessian of the Lagrangian is block tridiagonal:
//! each step factors one tridiagonal matrix and solves it `k + 1` times, `O(n k)`; the
//! multipliers again come from a `k × k` system. The area and distance rows contribute their
//! gradients (`∂A/∂v_i = ½ perp(P_i + P_{i+1} − P_n)`, `∂|P_J − P_I|/∂v_i = u` for
//! `I ≤ i < J`, `u` the unit chord) but not their curvature, which is dense. See the `newton`
//! module for the formulas.
//!
//! `k × k` systems are solved by Cholesky after symmetric diagonal scaling; a pivot below
//! `PIVOT_TOL` (10⁻¹³) is reported as [`WireFailure::Singular`] (for instance, contradictory
//! distances). With extra rows, when a step increases the largest scaled residual it is
//! halved (at most `MAX_HALVINGS` (30) times); a curved Newton step that does so, or whose
//! Hessian is not positive definite, is replaced by the plain one. Without them (Newton after
//! slow Gauss–Newton) every iterate is closed exactly by the lengths — for given directions
//! the closure is linear in them, and the cheapest closing lengths are the edge tweak's,
//! eq. 9–17 — so the wire problem becomes the unconstrained minimisation of the energy over
//! the directions, and a step is halved until the energy decreases (Armijo). There the
//! interpolated polygon can be an unstable shape of the wire (its energy concave along some
//! turn: a soft edge between soft vertices buckles), so a Newton step is taken only when its
//! model is convex on the closed polygons, which allows an indefinite Hessian; otherwise with
//! a fraction of the curvature, down to none. A residual merit would crawl there: the
//! equilibrium can lie far along a shallow valley of the energy.
//!
//! Convergence: the closure gap `|Σ ℓ_i e_i| ≤ GAP_TOL · Σ L̄_i`, each extra row within
//! [`EXTRA_TOL`] of its target (relative), and the vertices are within [`STEP_TOL`] `· Σ L̄_i`
//! of the equilibrium (so the result is the equilibrium, not just some closed polygon). That
//! distance is estimated from the last two steps: a step bounds how far any vertex moved
//! (`Σ|Δs_i| + ½ Σ L̄ · Σ|Δδ_i|`), and with the observed contraction `ρ` (the ratio of the
//! last two step bounds) the rest of the way is at most `step · ρ/(1 − ρ)`.
//! With extra rows two things keep the steps honest. Once every row is within its tolerance,
//! a step must lower the exact penalty `f + Σ μ_a |g_a|` (`μ_a` twice the row's multiplier),
//! not merely stay feasible: the area's curvature, left out of the step, can otherwise make
//! feasible full steps swing about the equilibrium with growing amplitude (glyph pairs such as
//! Inter's `k` → `h` under `keep_area` did), and once a curved step fails to contract only plain
//! ones follow, halved when they stall. Before that, an accepted step that leaves more than half
//! of the largest scaled residual is followed by shorter trial steps while they do better (plain
//! steps can swing in two-cycles). And when the solve from the interpolated polygon runs out of
//! steps, the wire is closed without the extra rows (the robust solve) and the rows are met
//! from there; and if that runs out too, a ring of at most `DENSE_MAX_EDGES` (400) edges is
//! solved by Newton's method on the full Hessian, every row's curvature included (the dense
//! reference, `closure/dense.rs`), from the interpolated polygon.
//!
//! Otherwise, after `max_iterations`, [`WireFailure::NotConverged`], which says which row is
//! left unmet and by how much ([`Unmet`]) — unless every row is within [`LOOSE_FACTOR`] times
//! its tolerance, and then the nearer iterate is kept (how often each happens on glyph pairs:
//! `BENCHMARKS.md`, *The wire on glyph pairs*).
//!
//! # Frame
//!
//! The wire's bends turn the edges; a turn that is the same for all edges is a rigid rotation
//! that neither the objective nor the constraints see. We fix it so that the length-weighted
//! mean direction change `Σ L̄_i φ_i / Σ L̄_i` is zero: the in-between keeps the orientation of
//! the interpolating frame, which is what [`crate::AngleLine::MeanRotation`] places by
//! (other angle lines measure the closed in-between itself and are unaffected).

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};

use super::edge_tweak::{EdgeTweak, TOL_FRACTION};
use super::newton;

/// Closure tolerance: the gap must be at most this times the in-between's perimeter.
pub const GAP_TOL: f64 = 1e-12;

/// Relative tolerance of the extra rows (area, distances).
pub const EXTRA_TOL: f64 = 1e-11;

/// The estimated distance of the vertices from the equilibrium must be at most this times
/// the perimeter.
pub const STEP_TOL: f64 = 1e-10;

/// Turning-angle differences between the keys up to this (radians) count as zero.
pub const ANGLE_RIGID_TOL: f64 = 1e-12;

/// A solve with extra rows that runs out of steps (from the interpolated polygon and again
/// from the closed wire) keeps its iterate when every row is within this many times its
/// tolerance — a gap of at most `10⁴ · GAP_TOL` of the perimeter, extra rows within
/// `10⁴ · EXTRA_TOL` of their targets, far below any visible difference — instead of failing.
pub const LOOSE_FACTOR: f64 = 1e4;

/// Default bound on the number of Newton steps.
pub const MAX_ITERATIONS: usize = 200;

/// Gauss–Newton steps (cheap, linearly convergent) before switching to Newton steps with
/// the closure's curvature (quadratically convergent), when there are no extra rows.
pub(crate) const GN_STEPS: usize = 5;

/// Edges per block of the Gauss–Newton step's passes: small enough that a block's data stay in
/// the first-level cache between them.
const STEP_BLOCK: usize = 256;

/// Most step halvings per Newton step.
pub(crate) const MAX_HALVINGS: usize = 30;

/// Smallest pivot (relative, after diagonal scaling) of the `k × k` system.
pub(crate) const PIVOT_TOL: f64 = 1e-13;

/// An extra equality constraint on the closed in-between.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Constraint {
    /// Signed area (shoelace, counter-clockwise positive) equal to `target`.
    Area {
        /// Required signed area.
        target: f64,
    },
    /// `|P_j − P_i| = target`.
    Distance {
        /// First vertex.
        i: usize,
        /// Second vertex.
        j: usize,
        /// Required distance.
        target: f64,
    },
}

/// Settings of one wire solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WireSettings {
    /// Most Newton steps before [`WireFailure::NotConverged`].
    pub max_iterations: usize,
}

impl Default for WireSettings {
    fn default() -> Self {
        WireSettings {
            max_iterations: MAX_ITERATIONS,
        }
    }
}

/// What one wire solve did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WireReport {
    /// Closure gap of the interpolated polygon, `Σ L̄_i e_i`, before closing.
    pub gap: Vec2,
    /// Newton steps taken.
    pub iterations: usize,
    /// Largest `|ℓ_i − L̄_i|`.
    pub max_length_change: f64,
    /// Largest `|ℓ_i − L̄_i| / L̄_i`.
    pub max_relative: f64,
    /// Largest `|δ_i|`, radians.
    pub max_angle_change: f64,
    /// Number of lengths `ℓ_i` that are not positive.
    pub non_positive: usize,
    /// The first such edge.
    pub first_non_positive: Option<usize>,
    /// Final closure gap divided by the perimeter `Σ L̄_i`.
    pub relative_gap: f64,
}

/// Why a wire solve failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WireFailure {
    /// The residuals or the step did not fall below their tolerances.
    NotConverged {
        /// Steps taken.
        iterations: usize,
        /// Largest residual divided by its tolerance (1 would pass).
        residual: f64,
        /// What is left unmet, and by how much.
        unmet: Unmet,
    },
    /// The `k × k` system is singular: the constraints are dependent or cannot be met by
    /// the compliant edges and vertices.
    Singular {
        /// The step at which it happened (0-based).
        iteration: usize,
    },
    /// A distance constraint names a vertex that does not exist, or the same vertex twice.
    BadConstraint {
        /// Position of the constraint in the list.
        index: usize,
    },
    /// The inputs have mismatched lengths.
    Mismatch,
}

/// What a wire solve that did not converge left unmet: the row with the largest scaled
/// residual, in the row's own relative terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unmet {
    /// The polygon stays open by `relative_gap` of its perimeter.
    Closure {
        /// `|Σ ℓ_i e_i|` over the perimeter.
        relative_gap: f64,
    },
    /// The signed area stays `relative` (of the target) away from it.
    Area {
        /// `|area − target| / |target|`.
        relative: f64,
    },
    /// Distance constraint `index` (in the order given) stays `relative` away from its target.
    Distance {
        /// Position of the constraint in the list.
        index: usize,
        /// `|distance − target| / target`.
        relative: f64,
    },
    /// Every row is within its tolerance, but the vertices did not settle at the equilibrium
    /// (the steps did not shrink below [`STEP_TOL`] of the perimeter).
    Equilibrium,
}

impl std::fmt::Display for Unmet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Unmet::Closure { relative_gap } => {
                write!(
                    f,
                    "the polygon stays open by {relative_gap:.1e} of its perimeter"
                )
            }
            Unmet::Area { relative } => {
                write!(f, "the area stays {relative:.1e} (relative) off its target")
            }
            Unmet::Distance { index, relative } => {
                write!(
                    f,
                    "distance {index} stays {relative:.1e} (relative) off its target"
                )
            }
            Unmet::Equilibrium => write!(
                f,
                "every constraint is met but the wire did not settle at its equilibrium"
            ),
        }
    }
}

/// The row of `resid` (scaled by `tols`) that is furthest from met, described: rows are the
/// closure's two, then the turning row when `turning`, then `extra`'s.
pub(crate) fn unmet_of(
    resid: &[f64],
    tols: &[f64],
    extra: &[Constraint],
    turning: bool,
    perimeter: f64,
) -> Unmet {
    let first_extra = 2 + usize::from(turning);
    let mut worst = (resid[0].hypot(resid[1]) / tols[0], 0);
    for a in 2..resid.len() {
        let m = resid[a].abs() / tols[a];
        if m > worst.0 || m.is_nan() {
            worst = (m, a);
        }
    }
    if worst.0 <= 1.0 {
        return Unmet::Equilibrium;
    }
    match worst.1 {
        0 => Unmet::Closure {
            relative_gap: resid[0].hypot(resid[1]) / perimeter,
        },
        a if a < first_extra => Unmet::Equilibrium,
        a => match extra[a - first_extra] {
            Constraint::Area { target } => Unmet::Area {
                relative: resid[a].abs() / target.abs(),
            },
            Constraint::Distance { target, .. } => Unmet::Distance {
                index: a - first_extra,
                relative: resid[a].abs() / target.abs(),
            },
        },
    }
}

/// The wire closure of one pair of keys: compliances of edges and vertices, computed once.
///
/// ```
/// use shapeblend::closure::{Wire, WireSettings};
/// use kurbo::Vec2;
/// // A unit square (keys: square and a 1 × 2 rectangle) whose last edge was turned.
/// let (la, lb) = ([1.0, 1.0, 1.0, 1.0], [1.0, 2.0, 1.0, 2.0]);
/// let rot = [0.0, 0.0, 0.0, 0.3]; // key B turns edge 3 by 0.3 rad
/// let wire = Wire::new(&la, &lb, &rot, 1.0).unwrap();
/// let (t, a) = (0.5, std::f64::consts::FRAC_PI_2);
/// let dirs: Vec<Vec2> = (0..4).map(|i| Vec2::from_angle(a * i as f64 + t * rot[i])).collect();
/// let lbar = [1.0, 1.5, 1.0, 1.5];
/// let (mut l, mut d) = (vec![0.0; 4], vec![Vec2::ZERO; 4]);
/// let report = wire.close(&lbar, &dirs, &[], &WireSettings::default(), &mut l, &mut d).unwrap();
/// let gap: Vec2 = l.iter().zip(&d).map(|(l, d)| *l * *d).fold(Vec2::ZERO, |s, v| s + v);
/// assert!(gap.hypot() < 1e-12 * 5.0);
/// assert!(report.max_angle_change > 0.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Wire {
    length_compliance: Vec<f64>,
    angle_compliance: Vec<f64>,
    bend_length: f64,
}

/// `(sin x, cos x)`; by Taylor polynomials for `|x| ≤ 0.5` (the first omitted terms are below
/// 5·10⁻¹⁷ relative), which is where the wire's turns almost always are, else by the library.
#[inline]
fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > 0.5 {
        return x.sin_cos();
    }
    taylor_sin_cos(x)
}

/// The Taylor polynomials of [`sin_cos`], for `|x| ≤ 0.5` (garbage far beyond), without a
/// branch so that a loop over many edges can run them side by side.
#[inline(always)]
fn taylor_sin_cos(x: f64) -> (f64, f64) {
    let z = x * x;
    // sin x = x (1 − z/3! + z²/5! − … − z⁶/13!), cos x = 1 − z/2! + … + z⁷/14!.
    let s = x
        * (1.0
            + z * (-1.0 / 6.0
                + z * (1.0 / 120.0
                    + z * (-1.0 / 5040.0
                        + z * (1.0 / 362_880.0
                            + z * (-1.0 / 39_916_800.0 + z * (1.0 / 6_227_020_800.0)))))));
    let c = 1.0
        + z * (-0.5
            + z * (1.0 / 24.0
                + z * (-1.0 / 720.0
                    + z * (1.0 / 40_320.0
                        + z * (-1.0 / 3_628_800.0
                            + z * (1.0 / 479_001_600.0 + z * (-1.0 / 87_178_291_200.0)))))));
    (s, c)
}

/// Unit vector `d` turned by `phi`.
#[inline]
pub(crate) fn turn(d: Vec2, phi: f64) -> Vec2 {
    if phi == 0.0 {
        return d;
    }
    let (s, c) = sin_cos(phi);
    Vec2::new(c * d.x - s * d.y, s * d.x + c * d.y)
}

/// `out[i] = turn(dirs[i], phi[i])` for every edge, the same numbers, in a loop without
/// branches (the polynomials of [`sin_cos`] for all, then the library for the rare
/// `|φ_i| > 0.5`).
fn turn_all(dirs: &[Vec2], phi: &[f64], out: &mut [Vec2]) {
    let n = dirs.len();
    let (phi, out) = (&phi[..n], &mut out[..n]);
    let mut far = false;
    for i in 0..n {
        let x = phi[i];
        far |= x.abs() > 0.5;
        let (s, c) = taylor_sin_cos(x);
        let d = dirs[i];
        let r = Vec2::new(c * d.x - s * d.y, s * d.x + c * d.y);
        out[i] = if x == 0.0 { d } else { r };
    }
    if far {
        for i in 0..n {
            if phi[i].abs() > 0.5 {
                out[i] = turn(dirs[i], phi[i]);
            }
        }
    }
}

/// Sums gathered by a forward pass, from which the `k × k` system of the closure and
/// turning rows is assembled without another pass (used when there are no extra rows).
/// With `u_j = P_n − P_j`, `Σ_{j≥1} c_θj u_j u_jᵀ = S0·P_nP_nᵀ − P_n S1ᵀ − S1 P_nᵀ + S2`.
#[derive(Clone, Copy, Debug, Default)]
struct Moments {
    /// `Σ c_Li e_i e_iᵀ` (xx, xy, yy).
    ee: [f64; 3],
    /// `Σ e_i s_i`.
    es: Vec2,
    /// `Σ_{j≥1} c_θj`.
    s0: f64,
    /// `Σ_{j≥1} c_θj P_j`.
    s1: Vec2,
    /// `Σ_{j≥1} c_θj P_j P_jᵀ` (xx, xy, yy).
    s2: [f64; 3],
    /// `Σ_j c_θj` (with `j = 0`).
    ct: f64,
    /// `Σ_{j≥1} δ_j`.
    d0: f64,
    /// `Σ_{j≥1} δ_j P_j`.
    d1: Vec2,
}

/// Rows of the Gauss–Newton system without extra rows: closure (2) and, unless the angles
/// are rigid, turning (1).
struct Rows {
    turning: bool,
    k: usize,
}

impl Rows {
    fn turning_row(&self) -> usize {
        2
    }
}

/// Gauss–Newton state: the iterate, its directions, its end point `P_n` (the gap) and the
/// moments of its forward pass.
struct State {
    s: Vec<f64>,
    delta: Vec<f64>,
    e: Vec<Vec2>,
    pn: Point,
    mom: Moments,
}

/// Reusable working buffers of [`Wire::close_with`]: the Gauss–Newton iterate, the previous
/// one and the direction changes, kept between frames so that a frame closed by
/// Gauss–Newton steps allocates nothing once they have grown to the vertex count. The
/// contents carry nothing from one solve to the next.
#[derive(Clone, Debug, Default)]
pub struct WireScratch {
    s: Vec<f64>,
    delta: Vec<f64>,
    e: Vec<Vec2>,
    old_s: Vec<f64>,
    old_d: Vec<f64>,
    phi: Vec<f64>,
}

impl Wire {
    /// Compliances from the key lengths `la`, `lb` and the per-edge rotations
    /// `rotation_i = α̃_Bi − α̃_Ai` (so `θ_Bi − θ_Ai = rotation_i − rotation_{i−1}`, cyclically),
    /// with `bend_weight > 0` (`f64::INFINITY` for rigid angles). `None` when the slices
    /// differ in length, are empty, or `bend_weight` is not positive.
    pub fn new(la: &[f64], lb: &[f64], rotation: &[f64], bend_weight: f64) -> Option<Wire> {
        let n = la.len();
        if n == 0
            || lb.len() != n
            || rotation.len() != n
            || bend_weight.is_nan()
            || bend_weight <= 0.0
        {
            return None;
        }
        let tweak = EdgeTweak::new(la, lb);
        let wmax = tweak.weights().iter().copied().fold(0.0_f64, f64::max);
        let length_compliance = if wmax > 0.0 {
            tweak.weights().iter().map(|w| w / wmax).collect()
        } else {
            vec![1.0; n]
        };
        let perimeter = 0.5 * (la.iter().sum::<f64>() + lb.iter().sum::<f64>());
        let bend_length = bend_weight * perimeter / TAU;
        let dtheta: Vec<f64> = (0..n)
            .map(|i| (rotation[i] - rotation[(i + n - 1) % n]).abs())
            .collect();
        let max_d = dtheta.iter().copied().fold(0.0_f64, f64::max);
        let angle_compliance = if bend_length.is_infinite() {
            vec![0.0; n]
        } else if max_d <= ANGLE_RIGID_TOL {
            vec![1.0 / (bend_length * bend_length); n]
        } else {
            let tol = TOL_FRACTION * max_d;
            dtheta
                .iter()
                .map(|d| {
                    let r = d.max(tol) / max_d;
                    r * r / (bend_length * bend_length)
                })
                .collect()
        };
        Some(Wire {
            length_compliance,
            angle_compliance,
            bend_length,
        })
    }

    /// Compliances `c_Li` of the edges (dimensionless, largest 1).
    pub fn length_compliance(&self) -> &[f64] {
        &self.length_compliance
    }

    /// Compliances `c_θi` of the vertices (per squared length; zero for rigid angles).
    pub fn angle_compliance(&self) -> &[f64] {
        &self.angle_compliance
    }

    /// The length `λ_bend = bend_weight · P̄/2π` that makes turns comparable to stretches.
    pub fn bend_length(&self) -> f64 {
        self.bend_length
    }

    /// Close the polygon with interpolated lengths `lbar` and unit directions `dirs` (the
    /// interpolating frame), subject also to `extra`. Writes the closed polygon's lengths
    /// `ℓ_i` into `lengths` and its unit directions into `out_dirs`; walking them (eq. 18)
    /// gives the in-between.
    pub fn close(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        extra: &[Constraint],
        settings: &WireSettings,
        lengths: &mut [f64],
        out_dirs: &mut [Vec2],
    ) -> Result<WireReport, WireFailure> {
        let mut scratch = WireScratch::default();
        self.close_with(lbar, dirs, extra, settings, lengths, out_dirs, &mut scratch)
    }

    /// [`Wire::close`] with reusable working buffers: the same result, without allocating
    /// per frame once `scratch` has grown to the vertex count (the Gauss–Newton path; the
    /// curved Newton steps, taken with extra rows or when Gauss–Newton is slow, still
    /// allocate).
    #[allow(clippy::too_many_arguments)]
    pub fn close_with(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        extra: &[Constraint],
        settings: &WireSettings,
        lengths: &mut [f64],
        out_dirs: &mut [Vec2],
        scratch: &mut WireScratch,
    ) -> Result<WireReport, WireFailure> {
        let n = self.length_compliance.len();
        if lbar.len() != n || dirs.len() != n || lengths.len() != n || out_dirs.len() != n {
            return Err(WireFailure::Mismatch);
        }
        for (index, c) in extra.iter().enumerate() {
            if let Constraint::Distance { i, j, target } = *c {
                if i >= n || j >= n || i == j || !target.is_finite() {
                    return Err(WireFailure::BadConstraint { index });
                }
            } else if let Constraint::Area { target } = *c {
                if !target.is_finite() {
                    return Err(WireFailure::BadConstraint { index });
                }
            }
        }
        let turning = self.angle_compliance.iter().any(|&c| c > 0.0);
        let perimeter: f64 = lbar.iter().map(|l| l.abs()).sum();
        let step_tol = STEP_TOL * perimeter;
        if extra.is_empty() {
            let rows = Rows {
                turning,
                k: 2 + usize::from(turning),
            };
            let tols = tolerances(extra, turning, perimeter);
            // The buffers of `scratch`, sized to `n`: the iterate starts at zero, the rest is
            // overwritten before it is read.
            let mut st = State {
                s: std::mem::take(&mut scratch.s),
                delta: std::mem::take(&mut scratch.delta),
                e: std::mem::take(&mut scratch.e),
                pn: Point::ZERO,
                mom: Moments::default(),
            };
            st.s.clear();
            st.s.resize(n, 0.0);
            st.delta.clear();
            st.delta.resize(n, 0.0);
            st.e.resize(n, Vec2::ZERO);
            let mut old = (
                std::mem::take(&mut scratch.old_s),
                std::mem::take(&mut scratch.old_d),
            );
            old.0.resize(n, 0.0);
            old.1.resize(n, 0.0);
            let mut resid = [0.0; 3];
            let resid = &mut resid[..rows.k];
            self.evaluate_start(lbar, dirs, &rows, &mut st, resid);
            let gap0 = st.pn.to_vec2();
            let budget = settings.max_iterations.min(GN_STEPS);
            let done = self.gauss_newton(
                lbar, dirs, &rows, &tols, step_tol, budget, &mut st, resid, &mut old,
            )?;
            (scratch.old_s, scratch.old_d) = old;
            match done {
                Some(iterations) => {
                    let mut phi = std::mem::take(&mut scratch.phi);
                    directions_into(&st.delta, &mut phi);
                    let report = finish(
                        lbar, &st.s, &phi, &st.e, gap0, iterations, perimeter, lengths, out_dirs,
                    );
                    scratch.phi = phi;
                    (scratch.s, scratch.delta, scratch.e) = (st.s, st.delta, st.e);
                    Ok(report)
                }
                None if budget >= settings.max_iterations => Err(WireFailure::NotConverged {
                    iterations: budget,
                    residual: merit_of(resid, &tols),
                    unmet: unmet_of(resid, &tols, extra, turning, perimeter),
                }),
                None => {
                    // Slow: continue from here with Newton steps that include the curvature.
                    let tols = tolerances(extra, false, perimeter);
                    let pr = newton::Problem {
                        lbar,
                        dirs,
                        extra,
                        cl: &self.length_compliance,
                        ct: &self.angle_compliance,
                        tols: &tols,
                        perimeter,
                        step_tol,
                        max_iterations: settings.max_iterations,
                    };
                    let mut it = newton::Iterate::new(n, 2);
                    it.s.copy_from_slice(&st.s);
                    directions_into(&st.delta, &mut it.phi);
                    (scratch.s, scratch.delta, scratch.e) = (st.s, st.delta, st.e);
                    it.evaluate(&pr);
                    let iterations = newton::solve(&pr, &mut it, budget)?;
                    Ok(finish(
                        lbar, &it.s, &it.phi, &it.e, gap0, iterations, perimeter, lengths, out_dirs,
                    ))
                }
            }
        } else {
            let tols = tolerances(extra, false, perimeter);
            let pr = newton::Problem {
                lbar,
                dirs,
                extra,
                cl: &self.length_compliance,
                ct: &self.angle_compliance,
                tols: &tols,
                perimeter,
                step_tol,
                max_iterations: settings.max_iterations,
            };
            let mut it = newton::Iterate::new(n, 2 + extra.len());
            it.evaluate(&pr);
            let gap0 = it.p[n].to_vec2();
            let (it, iterations) = match newton::solve(&pr, &mut it, 0) {
                Ok(iterations) => (it, iterations),
                Err(direct) => {
                    self.rescue(&pr, settings, (lengths, out_dirs, scratch), it, direct)?
                }
            };
            Ok(finish(
                lbar, &it.s, &it.phi, &it.e, gap0, iterations, perimeter, lengths, out_dirs,
            ))
        }
    }

    /// After the solve with extra rows from the interpolated polygon ran out (`failed`, its
    /// last iterate, and `direct`, its failure), in this order: close the wire without the
    /// extra rows (the robust solve) and meet the rows from there; for a ring of at most
    /// `DENSE_MAX_EDGES` edges, Newton on the full Hessian from the interpolated polygon (the
    /// iterates of a solve that ran out may have wandered far, edges wound round); else keep
    /// the nearer of the two iterates if every row is within [`LOOSE_FACTOR`] of its
    /// tolerance (the step's curvature, left out, can make the last digits crawl), or fail
    /// as the direct solve did. `lengths`, `out_dirs` and `scratch` are working space.
    fn rescue(
        &self,
        pr: &newton::Problem<'_>,
        settings: &WireSettings,
        (lengths, out_dirs, scratch): (&mut [f64], &mut [Vec2], &mut WireScratch),
        failed: newton::Iterate,
        direct: WireFailure,
    ) -> Result<(newton::Iterate, usize), WireFailure> {
        let (n, rows) = (pr.lbar.len(), 2 + pr.extra.len());
        let mut restarted = None;
        if let Ok(free) =
            self.close_with(pr.lbar, pr.dirs, &[], settings, lengths, out_dirs, scratch)
        {
            let mut from_closed = iterate_from(pr.lbar, pr.dirs, lengths, out_dirs, rows);
            from_closed.evaluate(pr);
            match newton::solve(pr, &mut from_closed, free.iterations) {
                Ok(iterations) => return Ok((from_closed, iterations)),
                Err(_) => restarted = Some(from_closed),
            }
        }
        if n <= super::dense::DENSE_MAX_EDGES {
            let mut fresh = newton::Iterate::new(n, rows);
            fresh.evaluate(pr);
            if let Ok(iterations) = super::dense::solve(pr, &mut fresh, 0) {
                return Ok((fresh, iterations));
            }
        }
        let nearer = match restarted {
            Some(r) if merit_of(&r.resid, pr.tols) < merit_of(&failed.resid, pr.tols) => r,
            _ => failed,
        };
        match direct {
            WireFailure::NotConverged { iterations, .. }
                if merit_of(&nearer.resid, pr.tols) <= LOOSE_FACTOR =>
            {
                Ok((nearer, iterations))
            }
            _ => Err(direct),
        }
    }

    /// At most `budget` Gauss–Newton steps without extra rows (see the module documentation);
    /// `Some(steps)` when converged, `None` when the budget ran out first.
    #[allow(clippy::too_many_arguments)]
    fn gauss_newton(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        rows: &Rows,
        tols: &[f64],
        step_tol: f64,
        budget: usize,
        st: &mut State,
        resid: &mut [f64],
        old: &mut (Vec<f64>, Vec<f64>),
    ) -> Result<Option<usize>, WireFailure> {
        let n = lbar.len();
        let perimeter = step_tol / STEP_TOL;
        let mut merit = merit_of(resid, tols);
        let (old_s, old_d) = (&mut old.0, &mut old.1);
        let mut iterations = 0;
        let mut last_step = f64::INFINITY;
        let mut prev_step = f64::INFINITY;
        while !(merit <= 1.0 && (iterations == 0 || remaining(last_step, prev_step) <= step_tol)) {
            if iterations >= budget {
                return Ok(None);
            }
            let singular = WireFailure::Singular {
                iteration: iterations,
            };
            // The current x moves to old_s/old_d (for halving and the step size); the step
            // overwrites every entry of st.s/st.delta.
            let nu = self.fast_multipliers(rows, st, resid).ok_or(singular)?;
            std::mem::swap(&mut st.s, old_s);
            std::mem::swap(&mut st.delta, old_d);
            let moved = self.fast_step(lbar, dirs, rows, st, &nu, resid, (old_s, old_d));
            iterations += 1;
            let mut halvings = 0;
            loop {
                let m = merit_of(resid, tols);
                if m <= merit.max(1.0) || halvings >= MAX_HALVINGS {
                    if !m.is_finite() {
                        return Err(WireFailure::NotConverged {
                            iterations,
                            residual: m,
                            unmet: unmet_of(resid, tols, &[], rows.turning, perimeter),
                        });
                    }
                    merit = m;
                    break;
                }
                // The step made things worse: halve it, x ← x_old + (x − x_old)/2.
                halvings += 1;
                for i in 0..n {
                    st.s[i] = old_s[i] + 0.5 * (st.s[i] - old_s[i]);
                    st.delta[i] = old_d[i] + 0.5 * (st.delta[i] - old_d[i]);
                }
                self.evaluate(lbar, dirs, rows, st, resid);
            }
            prev_step = last_step;
            last_step = if halvings == 0 {
                moved.0 + 0.5 * perimeter * moved.1
            } else {
                step_size(st, old_s, old_d, perimeter)
            };
        }
        Ok(Some(iterations))
    }

    /// Add edge/vertex `i` (vertex `P_i = p`, direction `e`, changes `s`, `d`, compliances
    /// `cl`, `ct`) to the moments.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn gather(mom: &mut Moments, i: usize, p: Point, e: Vec2, s: f64, d: f64, cl: f64, ct: f64) {
        mom.ee[0] += cl * e.x * e.x;
        mom.ee[1] += cl * e.x * e.y;
        mom.ee[2] += cl * e.y * e.y;
        mom.es += s * e;
        mom.ct += ct;
        if i > 0 {
            let q = p.to_vec2();
            mom.s0 += ct;
            mom.s1 += ct * q;
            mom.s2[0] += ct * q.x * q.x;
            mom.s2[1] += ct * q.x * q.y;
            mom.s2[2] += ct * q.y * q.y;
            mom.d0 += d;
            mom.d1 += d * q;
        }
    }

    /// `ν` of the closure (and turning) rows from the moments of the last forward pass.
    fn fast_multipliers(&self, rows: &Rows, st: &State, resid: &[f64]) -> Option<[f64; 3]> {
        let m = &st.mom;
        let a = st.pn.to_vec2();
        let k = rows.k;
        let mut mat = [0.0; 9];
        let mat = &mut mat[..k * k];
        // Σ c_θ u uᵀ with u_j = a − P_j; perp(u) perp(u)ᵀ = [[u_y², −u_x u_y], [−u_x u_y, u_x²]].
        let uxx = m.s0 * a.x * a.x - 2.0 * a.x * m.s1.x + m.s2[0];
        let uxy = m.s0 * a.x * a.y - a.x * m.s1.y - a.y * m.s1.x + m.s2[1];
        let uyy = m.s0 * a.y * a.y - 2.0 * a.y * m.s1.y + m.s2[2];
        mat[0] = m.ee[0] + uyy;
        mat[1] = m.ee[1] - uxy;
        mat[k] = mat[1];
        mat[k + 1] = m.ee[2] + uxx;
        let jd = m.d0 * a - m.d1; // Σ_{j≥1} δ_j (a − P_j)
        let mut jx = [m.es.x - jd.y, m.es.y + jd.x, 0.0];
        if rows.turning {
            let t = rows.turning_row();
            let c = m.s0 * a - m.s1; // Σ_{j≥1} c_θj (a − P_j)
            mat[t] = -c.y;
            mat[k + t] = c.x;
            mat[t * k] = -c.y;
            mat[t * k + 1] = c.x;
            mat[t * k + t] = m.ct;
            jx[t] = resid[t]; // J_turn · x = Σ δ_j, which is the turning residual itself
        }
        let mut rhs = [0.0; 3];
        for r in 0..k {
            rhs[r] = jx[r] - resid[r];
        }
        solve_spd_in_place(mat, &mut rhs[..k], k).then_some(rhs)
    }

    /// One step without extra rows, fused with the next forward pass: for each `i`, the new
    /// `s_i = c_Li ν_c·e_i` and `δ_i = c_θi (ν_c·perp(P_n − P_i) + ν_t)` from the old
    /// direction and vertex, then the new direction, edge and vertex (block by block, see the
    /// module documentation).
    ///
    /// Returns `(Σ|s_i − old_s_i|, Σ|δ_i − old_δ_i|)` for the step size.
    #[allow(clippy::too_many_arguments)]
    fn fast_step(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        rows: &Rows,
        st: &mut State,
        nu: &[f64],
        resid: &mut [f64],
        old: (&[f64], &[f64]),
    ) -> (f64, f64) {
        let (mut moved_s, mut moved_d) = (0.0, 0.0);
        let n = lbar.len();
        // Every slice has length n (checked once here rather than per edge).
        let (dirs, cl, ct) = (
            &dirs[..n],
            &self.length_compliance[..n],
            &self.angle_compliance[..n],
        );
        let (old_s, old_d) = (&old.0[..n], &old.1[..n]);
        let (st_s, st_d, st_e) = (&mut st.s[..n], &mut st.delta[..n], &mut st.e[..n]);
        let a = st.pn.to_vec2();
        let nc = Vec2::new(nu[0], nu[1]);
        let nt = if rows.turning {
            nu[rows.turning_row()]
        } else {
            0.0
        };
        let mut phi = 0.0;
        let mut turn_sum = 0.0;
        // The old vertices are not stored: they are summed again from the old lengths and
        // directions, in the same order, so they are the same numbers.
        let mut old_p = Vec2::ZERO;
        let mut p = Point::ZERO;
        let mut mom = Moments::default();
        // Three passes over each block of edges, in order (so every sum is the one a single
        // pass would make); a block stays in the first-level cache between them.
        let mut phis = [0.0; STEP_BLOCK];
        let mut start = 0;
        while start < n {
            let m = STEP_BLOCK.min(n - start);
            let r = start..start + m;
            let (phis, dirs, lbar, cl, ct) = (
                &mut phis[..m],
                &dirs[r.clone()],
                &lbar[r.clone()],
                &cl[r.clone()],
                &ct[r.clone()],
            );
            let (old_s, old_d) = (&old_s[r.clone()], &old_d[r.clone()]);
            let (st_s, st_d, st_e) = (
                &mut st_s[r.clone()],
                &mut st_d[r.clone()],
                &mut st_e[r.clone()],
            );
            // 1. The step and the new direction changes, from the old directions and
            // vertices.
            for j in 0..m {
                let vertex = start + j > 0;
                let old_e = st_e[j];
                let s = cl[j] * nc.dot(old_e);
                let g = if vertex {
                    let u = a - old_p;
                    nc.dot(Vec2::new(-u.y, u.x))
                } else {
                    0.0
                };
                let d = ct[j] * (g + nt);
                st_s[j] = s;
                st_d[j] = d;
                moved_s += (s - old_s[j]).abs();
                moved_d += (d - old_d[j]).abs();
                if vertex {
                    phi += d;
                }
                turn_sum += d;
                phis[j] = phi;
                old_p += (lbar[j] + old_s[j]) * old_e;
            }
            // 2. The new directions, independent edge by edge.
            turn_all(dirs, phis, st_e);
            // 3. The new vertices and the moments (vertex 0 first, alone, so that the loop
            // over the rest has no test for it).
            let (mut q, mut bm) = (p, mom);
            let first = usize::from(start == 0);
            if first == 1 {
                Self::gather(&mut bm, 0, q, st_e[0], st_s[0], st_d[0], cl[0], ct[0]);
                q += (lbar[0] + st_s[0]) * st_e[0];
            }
            for j in first..m {
                let (e, s) = (st_e[j], st_s[j]);
                Self::gather(&mut bm, 1, q, e, s, st_d[j], cl[j], ct[j]);
                q += (lbar[j] + s) * e;
            }
            (p, mom) = (q, bm);
            start += m;
        }
        st.pn = p;
        st.mom = mom;
        resid[0] = p.x;
        resid[1] = p.y;
        if rows.turning {
            resid[rows.turning_row()] = turn_sum;
        }
        (moved_s, moved_d)
    }

    /// [`Wire::evaluate`] at the start, `s = δ = 0` (the entries of `st.s` and `st.delta`
    /// are not read): the directions are `dirs` and the edges `L̄_i·dirs_i`, and the sums of
    /// `s` and `δ` in the moments and the turning residual are zero, so only the rest is
    /// summed. The same numbers as `evaluate` with zero `s` and `δ`.
    fn evaluate_start(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        rows: &Rows,
        st: &mut State,
        resid: &mut [f64],
    ) {
        let n = lbar.len();
        let (dirs, cl, ct) = (
            &dirs[..n],
            &self.length_compliance[..n],
            &self.angle_compliance[..n],
        );
        let es = &mut st.e[..n];
        let mut p = Point::ZERO;
        let mut mom = Moments::default();
        for i in 0..n {
            let e = dirs[i];
            es[i] = e;
            let (cl, ct) = (cl[i], ct[i]);
            mom.ee[0] += cl * e.x * e.x;
            mom.ee[1] += cl * e.x * e.y;
            mom.ee[2] += cl * e.y * e.y;
            mom.ct += ct;
            if i > 0 {
                let q = p.to_vec2();
                mom.s0 += ct;
                mom.s1 += ct * q;
                mom.s2[0] += ct * q.x * q.x;
                mom.s2[1] += ct * q.x * q.y;
                mom.s2[2] += ct * q.y * q.y;
            }
            p += lbar[i] * e;
        }
        st.pn = p;
        st.mom = mom;
        resid[0] = p.x;
        resid[1] = p.y;
        if rows.turning {
            resid[rows.turning_row()] = 0.0;
        }
    }

    /// Forward pass: directions, edge vectors, vertices and the residuals of all rows.
    fn evaluate(
        &self,
        lbar: &[f64],
        dirs: &[Vec2],
        rows: &Rows,
        st: &mut State,
        resid: &mut [f64],
    ) {
        let n = lbar.len();
        let (dirs, cl, ct) = (
            &dirs[..n],
            &self.length_compliance[..n],
            &self.angle_compliance[..n],
        );
        let (s, delta, es) = (&st.s[..n], &st.delta[..n], &mut st.e[..n]);
        let mut phi = 0.0;
        let mut p = Point::ZERO;
        let mut turn_sum = 0.0;
        let mut mom = Moments::default();
        for i in 0..n {
            let d = delta[i];
            if i > 0 {
                phi += d;
            }
            turn_sum += d;
            let e = turn(dirs[i], phi);
            let v = (lbar[i] + s[i]) * e;
            es[i] = e;
            Self::gather(&mut mom, i, p, e, s[i], d, cl[i], ct[i]);
            p += v;
        }
        st.pn = p;
        st.mom = mom;
        resid[0] = p.x;
        resid[1] = p.y;
        if rows.turning {
            resid[rows.turning_row()] = turn_sum;
        }
    }
}

/// The Newton iterate (`k` rows) of a closed wire given by its `lengths` and unit directions
/// `out_dirs`: `s_i = ℓ_i − L̄_i` and `φ_i` the change of edge `i`'s direction from `dirs[i]`,
/// less edge 0's (the Newton variables fix `φ_0 = 0`; a common turn is a rigid rotation),
/// unwrapped edge by edge.
fn iterate_from(
    lbar: &[f64],
    dirs: &[Vec2],
    lengths: &[f64],
    out_dirs: &[Vec2],
    k: usize,
) -> newton::Iterate {
    let n = lbar.len();
    let mut it = newton::Iterate::new(n, k);
    let angle = |i: usize| dirs[i].cross(out_dirs[i]).atan2(dirs[i].dot(out_dirs[i]));
    let first = angle(0);
    let mut prev = 0.0;
    for i in 0..n {
        it.s[i] = lengths[i] - lbar[i];
        let raw = angle(i) - first;
        // The nearest branch to the previous edge's change.
        let phi = raw - TAU * ((raw - prev) / TAU).round();
        it.phi[i] = if i == 0 { 0.0 } else { phi };
        prev = it.phi[i];
    }
    it
}

/// Direction changes `φ_i = δ_1 + … + δ_i` (`φ_0 = 0`) from turn changes, into `phi`
/// (resized to match).
fn directions_into(delta: &[f64], phi: &mut Vec<f64>) {
    phi.clear();
    let mut acc = 0.0;
    phi.extend(delta.iter().enumerate().map(|(i, d)| {
        if i > 0 {
            acc += d;
        }
        acc
    }));
}

/// The closed polygon from the solution — length changes `s`, direction changes `phi` and
/// unit directions `e` — with the free rotation fixed (`Σ L̄_i φ_i = 0`, see the module
/// documentation): its lengths into `lengths`, its directions into `out_dirs`, and the report.
#[allow(clippy::too_many_arguments)]
fn finish(
    lbar: &[f64],
    s: &[f64],
    phi: &[f64],
    e: &[Vec2],
    gap0: Vec2,
    iterations: usize,
    perimeter: f64,
    lengths: &mut [f64],
    out_dirs: &mut [Vec2],
) -> WireReport {
    let n = lbar.len();
    let (s, phi, e, lengths, out_dirs) = (
        &s[..n],
        &phi[..n],
        &e[..n],
        &mut lengths[..n],
        &mut out_dirs[..n],
    );
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..n {
        num += lbar[i] * phi[i];
        den += lbar[i];
    }
    let psi = if den != 0.0 { -num / den } else { 0.0 };
    let (sp, cp) = psi.sin_cos();
    let mut report = WireReport {
        gap: gap0,
        iterations,
        ..WireReport::default()
    };
    let mut closed = Vec2::ZERO;
    // φ of the previous edge, cyclically (edge n − 1 before edge 0).
    let mut prev_phi = phi[n - 1];
    for i in 0..n {
        let d = e[i];
        out_dirs[i] = Vec2::new(cp * d.x - sp * d.y, sp * d.x + cp * d.y);
        let l = lbar[i] + s[i];
        lengths[i] = l;
        closed += l * d;
        // The maxima as `f64::max` folds them from zero (a NaN never wins), without its NaN
        // handling per edge.
        let ds = s[i].abs();
        if ds > report.max_length_change {
            report.max_length_change = ds;
        }
        let rel = ds / lbar[i].abs();
        if rel > report.max_relative {
            report.max_relative = rel;
        }
        let turn = (phi[i] - prev_phi).abs();
        prev_phi = phi[i];
        if turn > report.max_angle_change {
            report.max_angle_change = turn;
        }
        if l.is_nan() || l <= 0.0 {
            report.non_positive += 1;
            report.first_non_positive.get_or_insert(i);
        }
    }
    report.relative_gap = closed.hypot() / perimeter;
    report
}

/// A bound on how far any vertex moved in a step: `Σ|Δs_i| + (P/2)·Σ|Δδ_j|` (a turn `Δδ_j`
/// moves a vertex by `|Δδ_j|` times its distance from `P_j`, at most half the perimeter).
fn step_size(st: &State, old_s: &[f64], old_d: &[f64], perimeter: f64) -> f64 {
    let ds: f64 = st.s.iter().zip(old_s).map(|(a, b)| (a - b).abs()).sum();
    let dd: f64 = st.delta.iter().zip(old_d).map(|(a, b)| (a - b).abs()).sum();
    ds + 0.5 * perimeter * dd
}

/// Estimated distance from the current iterate to the fixed point after steps of sizes
/// `prev` then `last`: `last·ρ/(1 − ρ)` with the observed contraction `ρ = last/prev`
/// (`last` itself after a single step; infinite when the steps do not shrink).
pub(crate) fn remaining(last: f64, prev: f64) -> f64 {
    if !prev.is_finite() {
        return last;
    }
    let rho = last / prev;
    if rho < 1.0 {
        last * rho / (1.0 - rho)
    } else if last == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// Tolerance of each row: closure rows (2), then the turning row if `turning`, then
/// `extra`.
fn tolerances(extra: &[Constraint], turning: bool, perimeter: f64) -> Vec<f64> {
    let mut tols = vec![GAP_TOL * perimeter; 2];
    if turning {
        tols.push(GAP_TOL);
    }
    for c in extra {
        tols.push(match *c {
            Constraint::Area { target } => {
                EXTRA_TOL * target.abs().max(1e-6 * perimeter * perimeter)
            }
            Constraint::Distance { target, .. } => EXTRA_TOL * target.abs().max(1e-6 * perimeter),
        });
    }
    tols
}

/// Largest residual relative to its tolerance; the two closure rows count as one vector.
pub(crate) fn merit_of(resid: &[f64], tols: &[f64]) -> f64 {
    let mut m = resid[0].hypot(resid[1]) / tols[0];
    for a in 2..resid.len() {
        m = m.max(resid[a].abs() / tols[a]);
    }
    if m.is_nan() {
        f64::INFINITY
    } else {
        m
    }
}

/// Solve the symmetric positive semi-definite `k × k` system `m x = rhs` by Cholesky after
/// scaling to a unit diagonal. `None` when a pivot is below `PIVOT_TOL` (10⁻¹³).
pub(crate) fn solve_spd(m: &mut [f64], mut rhs: Vec<f64>, k: usize) -> Option<Vec<f64>> {
    solve_spd_in_place(m, &mut rhs, k).then_some(rhs)
}

/// [`solve_spd`] with the solution written over `rhs`; `false` when a pivot is below
/// `PIVOT_TOL` (10⁻¹³). Allocates nothing for `k ≤ 8`.
pub(crate) fn solve_spd_in_place(m: &mut [f64], rhs: &mut [f64], k: usize) -> bool {
    let mut small = [0.0; 8];
    let mut large = Vec::new();
    let scale: &mut [f64] = if k <= small.len() {
        &mut small[..k]
    } else {
        large.resize(k, 0.0);
        &mut large
    };
    for a in 0..k {
        let d = m[a * k + a];
        if d.is_nan() || d <= 0.0 || !d.is_finite() {
            return false;
        }
        scale[a] = 1.0 / d.sqrt();
    }
    for a in 0..k {
        for b in 0..k {
            m[a * k + b] *= scale[a] * scale[b];
        }
        rhs[a] *= scale[a];
    }
    // Cholesky: m = L Lᵀ, L stored in the lower triangle.
    for j in 0..k {
        let mut d = m[j * k + j];
        for p in 0..j {
            d -= m[j * k + p] * m[j * k + p];
        }
        if d.is_nan() || d <= PIVOT_TOL {
            return false;
        }
        let d = d.sqrt();
        m[j * k + j] = d;
        for i in j + 1..k {
            let mut x = m[i * k + j];
            for p in 0..j {
                x -= m[i * k + p] * m[j * k + p];
            }
            m[i * k + j] = x / d;
        }
    }
    for i in 0..k {
        let mut x = rhs[i];
        for p in 0..i {
            x -= m[i * k + p] * rhs[p];
        }
        rhs[i] = x / m[i * k + i];
    }
    for i in (0..k).rev() {
        let mut x = rhs[i];
        for p in i + 1..k {
            x -= m[p * k + i] * rhs[p];
        }
        rhs[i] = x / m[i * k + i];
    }
    for a in 0..k {
        rhs[a] *= scale[a];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dense Newton solver (the reference: every row's curvature in its step) and the
    /// structured one reach the same equilibrium when both converge: a wobbly 12-gon asked to
    /// keep an area 8 % above its own and a distance.
    #[test]
    fn dense_reference_agrees_with_the_structured_solver() {
        let n = 12;
        let la: Vec<f64> = (0..n).map(|i| 1.0 + 0.2 * ((i * 7) % 5) as f64).collect();
        let lb: Vec<f64> = (0..n).map(|i| 1.1 + 0.15 * ((i * 3) % 4) as f64).collect();
        let rotation: Vec<f64> = (0..n).map(|i| 0.1 * ((i * 5) % 3) as f64 - 0.1).collect();
        let wire = Wire::new(&la, &lb, &rotation, 1.0).expect("valid");
        let lbar: Vec<f64> = la.iter().zip(&lb).map(|(a, b)| 0.5 * (a + b)).collect();
        let dirs: Vec<Vec2> = (0..n)
            .map(|i| Vec2::from_angle(TAU * i as f64 / n as f64 + 0.08 * ((i * 2) % 3) as f64))
            .collect();
        // The area of the regular 12-gon of mean side, and more.
        let side = lbar.iter().sum::<f64>() / n as f64;
        let regular = 3.0 * (2.0 + 3f64.sqrt()) * side * side;
        let extra = [
            Constraint::Area {
                target: 1.08 * regular,
            },
            Constraint::Distance {
                i: 0,
                j: 6,
                target: 3.6 * side,
            },
        ];
        let settings = WireSettings::default();
        let (mut lengths, mut out) = (vec![0.0; n], vec![Vec2::ZERO; n]);
        wire.close(&lbar, &dirs, &extra, &settings, &mut lengths, &mut out)
            .expect("the structured solver converges");
        let perimeter: f64 = lbar.iter().sum();
        let tols = tolerances(&extra, false, perimeter);
        let pr = newton::Problem {
            lbar: &lbar,
            dirs: &dirs,
            extra: &extra,
            cl: wire.length_compliance(),
            ct: wire.angle_compliance(),
            tols: &tols,
            perimeter,
            step_tol: STEP_TOL * perimeter,
            max_iterations: 200,
        };
        let mut it = newton::Iterate::new(n, 2 + extra.len());
        it.evaluate(&pr);
        super::super::dense::solve(&pr, &mut it, 0).expect("the dense solver converges");
        let structured = iterate_from(&lbar, &dirs, &lengths, &out, 2 + extra.len());
        for i in 0..n {
            assert!((it.s[i] - structured.s[i]).abs() < 1e-8, "s_{i}");
            assert!((it.phi[i] - structured.phi[i]).abs() < 1e-8, "φ_{i}");
        }
    }

    /// The unmet row is the one furthest from its tolerance, in its own relative terms.
    #[test]
    fn unmet_names_the_worst_row() {
        let extra = [
            Constraint::Area { target: 50.0 },
            Constraint::Distance {
                i: 0,
                j: 2,
                target: 4.0,
            },
        ];
        let tols = tolerances(&extra, false, 40.0);
        // The area 1e-3 off (scaled: far above the rest).
        let resid = [0.0, 0.0, 0.05, 0.0];
        let u = unmet_of(&resid, &tols, &extra, false, 40.0);
        assert_eq!(u, Unmet::Area { relative: 1e-3 });
        assert_eq!(
            u.to_string(),
            "the area stays 1.0e-3 (relative) off its target"
        );
        // The gap.
        let resid = [3e-6, 4e-6, 0.0, 0.0];
        let Unmet::Closure { relative_gap } = unmet_of(&resid, &tols, &extra, false, 40.0) else {
            panic!("not the closure");
        };
        assert!((relative_gap - 1.25e-7).abs() < 1e-20);
        // The second distance, with a turning row before the extra rows.
        let tols = tolerances(&extra, true, 40.0);
        let resid = [0.0, 0.0, 0.0, 0.0, -0.2];
        assert_eq!(
            unmet_of(&resid, &tols, &extra, true, 40.0),
            Unmet::Distance {
                index: 1,
                relative: 0.05
            }
        );
        // Everything within tolerance: only the equilibrium is missing.
        let resid = [0.0; 5];
        assert_eq!(
            unmet_of(&resid, &tols, &extra, true, 40.0),
            Unmet::Equilibrium
        );
    }
}
