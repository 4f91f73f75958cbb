//! Stretching and bending work (Sederberg & Greenwood 1992, as collected in
//! `shared/papers/correspondence-sg92.md`).
//!
//! **Stretching.** An edge of length `L0` in one key that becomes length `L1` in the other costs
//!
//! ```text
//! W_s = k_s · |L1 − L0|^e_s / ((1 − c_s)·min(L0, L1) + c_s·max(L0, L1))
//! ```
//!
//! so an edge that collapses to a point (`L1 = 0`) costs `k_s · L0^(e_s − 1) / c_s`, finite.
//!
//! **Bending.** At a corner with incoming edge vector `u` and outgoing `v`, the pair
//! `P = (u·v, u×v)` has polar angle equal to the corner's turning angle. Blending the edge vectors
//! linearly, `u(t) = (1−t)·u_a + t·u_b` and likewise `v(t)`, makes `P(t)` a quadratic Bézier with
//! control points `P_a`, `½(u_a·v_b + u_b·v_a, u_a×v_b + u_b×v_a)`, `P_b`. Following its polar
//! angle from `t = 0` to `1` gives
//!
//! * `Δθ`, the net change of the turning angle,
//! * `Δθ*`, how far the angle moves non-monotonically: half of (total variation − `Δθ`), i.e. the
//!   size of the excursion beyond the direct path,
//! * whether the angle passes through a fold: the turning angle reaches ±π, i.e. the interior
//!   angle of the notes passes through zero and the in-between has a spike.
//!
//! and the work `W_b = k_b · (Δθ + m_b·Δθ*)^e_b`, plus `p_b` for a fold. The polar angle of a
//! quadratic is monotone between the roots of `P × P'`, itself a quadratic, so the analysis is
//! exact (up to floating point) and in the common case costs no trigonometry at all: the turning
//! angles of each key are computed once per vertex.

use std::f64::consts::PI;

use kurbo::Vec2;

use super::error::CorrespondError;

/// How lengths are measured before they enter the stretching work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LengthUnit {
    /// Each key is scaled to the same perimeter, `(m + n) / 2`, so the mean edge length is 1:
    /// the work then ignores a difference of size between the keys, and stretching and bending
    /// keep the same balance whatever the input units (an icon in a 24-unit box, a silhouette in
    /// pixels). This is the default.
    #[default]
    MeanEdge,
    /// Lengths in input units, literally as in the notes. Keys of different sizes then pay for
    /// the change of size on every edge.
    Input,
}

/// The unit of the angles in the bending work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleUnit {
    /// Degrees (the default). The notes give no unit; in degrees the published constants are
    /// balanced: the fold penalty `p_b = 1000` equals the work of a 31.6° mismatch, and a 30°
    /// corner mismatch (900) outweighs collapsing a mean-length edge (2), so corners match
    /// corners, while on densely sampled smooth outlines (turns of a degree or less) stretching
    /// decides and points spread by arc length.
    #[default]
    Degrees,
    /// Radians: bending then weighs about 3300 times less and `p_b` forbids folds outright.
    Radians,
}

/// How the change of a corner's angle is measured in the bending work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BendMeasure {
    /// As in the notes: follow the turning angle while the two edge vectors at the corner are
    /// blended *linearly* (after turning B onto A by one global rotation), giving `Δθ`, `Δθ*`
    /// and folds exactly ([`angle_travel`]). This is the default.
    ///
    /// On shapes whose parts turn by different amounts (an articulated limb: the upper arm swings
    /// by 90°, the forearm by 210°) no single rotation suits every corner, and a joint that
    /// really bends by 120° may be charged for 240° of travel, excursions and folds that the
    /// intrinsic blend never shows (see `correspond/LIMBS.md`).
    #[default]
    LinearBlend,
    /// As the intrinsic blend moves a corner: its turning angle is interpolated directly, so
    /// `Δθ = |θ_b − θ_a|` (both in `(−π, π]`), `Δθ* = 0` and there is no fold. Invariant under
    /// rotating either key, with no global rotation involved. Together with
    /// [`AngleUnit::Radians`] it recovers the known correspondence of most articulated limbs
    /// (`examples/limb_correspondence.rs`), but the fast start search agrees less often with the
    /// exhaustive one on unrelated shapes, whose work then has many nearly equal minima.
    TurningAngle,
}

/// The constants of the work model, with the published defaults of the notes.
///
/// ```
/// use shapeblend::correspond::WorkParams;
/// let p = WorkParams::default();
/// assert_eq!((p.k_s, p.e_s, p.c_s), (1.0, 2.0, 0.5));
/// assert_eq!((p.k_b, p.e_b, p.m_b, p.p_b), (1.0, 2.0, 10.0, 1000.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorkParams {
    /// Stretching stiffness `k_s` (≥ 0). Default 1.
    pub k_s: f64,
    /// Stretching exponent `e_s` (≥ 1). Default 2.
    pub e_s: f64,
    /// Collapse penalty `c_s` in `(0, 1]`: weight of the longer length in the denominator, which
    /// keeps the work of an edge collapsing to a point finite. Default 0.5.
    pub c_s: f64,
    /// Bending stiffness `k_b` (≥ 0). Default 1.
    pub k_b: f64,
    /// Bending exponent `e_b` (≥ 1). Default 2.
    pub e_b: f64,
    /// Weight `m_b` (≥ 0) of the non-monotonic angle change `Δθ*`. Default 10.
    pub m_b: f64,
    /// Penalty `p_b` (≥ 0) for an angle passing through a fold. Default 1000.
    pub p_b: f64,
    /// How lengths are measured. Default [`LengthUnit::MeanEdge`].
    pub length_unit: LengthUnit,
    /// The unit of `Δθ` and `Δθ*`. Default [`AngleUnit::Degrees`].
    pub angle_unit: AngleUnit,
    /// How `Δθ` and `Δθ*` are measured. Default [`BendMeasure::LinearBlend`].
    pub bend_measure: BendMeasure,
}

impl Default for WorkParams {
    fn default() -> Self {
        WorkParams {
            k_s: 1.0,
            e_s: 2.0,
            c_s: 0.5,
            k_b: 1.0,
            e_b: 2.0,
            m_b: 10.0,
            p_b: 1000.0,
            length_unit: LengthUnit::MeanEdge,
            angle_unit: AngleUnit::Degrees,
            bend_measure: BendMeasure::LinearBlend,
        }
    }
}

impl WorkParams {
    /// The articulated variant of these constants: bending measured as the intrinsic blend
    /// moves a corner ([`BendMeasure::TurningAngle`]), in [`AngleUnit::Radians`] (see
    /// `correspond/LIMBS.md`).
    ///
    /// ```
    /// use shapeblend::correspond::{AngleUnit, BendMeasure, WorkParams};
    /// let l = WorkParams::default().limbs_variant();
    /// assert_eq!((l.angle_unit, l.bend_measure), (AngleUnit::Radians, BendMeasure::TurningAngle));
    /// assert_eq!(l.k_s, WorkParams::default().k_s);
    /// ```
    pub fn limbs_variant(&self) -> WorkParams {
        WorkParams {
            angle_unit: AngleUnit::Radians,
            bend_measure: BendMeasure::TurningAngle,
            ..*self
        }
    }

    /// Checks every constant against its domain.
    pub fn validate(&self) -> Result<(), CorrespondError> {
        let check = |name, value: f64, ok: bool, expected| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(CorrespondError::InvalidParameter {
                    name,
                    expected,
                    value,
                })
            }
        };
        check("k_s", self.k_s, self.k_s >= 0.0, "finite and ≥ 0")?;
        check("e_s", self.e_s, self.e_s >= 1.0, "finite and ≥ 1")?;
        check(
            "c_s",
            self.c_s,
            self.c_s > 0.0 && self.c_s <= 1.0,
            "in (0, 1]",
        )?;
        check("k_b", self.k_b, self.k_b >= 0.0, "finite and ≥ 0")?;
        check("e_b", self.e_b, self.e_b >= 1.0, "finite and ≥ 1")?;
        check("m_b", self.m_b, self.m_b >= 0.0, "finite and ≥ 0")?;
        check("p_b", self.p_b, self.p_b >= 0.0, "finite and ≥ 0")
    }

    /// The stretching work `W_s` of an edge of length `l0` that becomes `l1`.
    ///
    /// ```
    /// use shapeblend::correspond::WorkParams;
    /// let p = WorkParams::default();
    /// assert_eq!(p.stretch_work(2.0, 2.0), 0.0);
    /// // |1 − 3|² / (0.5·1 + 0.5·3) = 2
    /// assert_eq!(p.stretch_work(1.0, 3.0), 2.0);
    /// // collapsing an edge of length 2 to a point: 2² / (0.5·2) = 4
    /// assert_eq!(p.stretch_work(2.0, 0.0), 4.0);
    /// ```
    ///
    /// For valid constants and lengths the work is never NaN: it is 0 when `k_s` or the
    /// powered difference is 0, even where `|L1 − L0|^e_s` overflows or the denominator
    /// underflows, and `+∞` when it overflows.
    #[inline]
    pub fn stretch_work(&self, l0: f64, l1: f64) -> f64 {
        let diff = (l1 - l0).abs();
        if diff == 0.0 {
            return 0.0;
        }
        let (lo, hi) = if l0 < l1 { (l0, l1) } else { (l1, l0) };
        let denom = (1.0 - self.c_s) * lo + self.c_s * hi;
        let work = self.k_s * pow(diff, self.e_s) / denom;
        // NaN only as 0·∞ (k_s = 0) or 0/0 (an underflowing power over an underflowing
        // denominator): no work either way.
        if work.is_nan() {
            0.0
        } else {
            work
        }
    }

    /// Radians to the configured angle unit.
    #[inline]
    fn angle_scale(&self) -> f64 {
        match self.angle_unit {
            AngleUnit::Degrees => 180.0 / PI,
            AngleUnit::Radians => 1.0,
        }
    }

    /// The bending work `W_b` of a turn whose angle travels as described by `travel` (radians,
    /// converted to [`angle_unit`](Self::angle_unit)).
    ///
    /// ```
    /// use shapeblend::correspond::{AngleTravel, WorkParams};
    /// let p = WorkParams::default();
    /// let ten_degrees = AngleTravel { net: 10f64.to_radians(), excess: 0.0, folds: false };
    /// assert!((p.bend_work(ten_degrees) - 100.0).abs() < 1e-9);
    /// ```
    ///
    /// Never NaN for valid constants and a finite travel: `k_b = 0` gives no base work even
    /// where the power overflows (a fold still costs `p_b`).
    #[inline]
    pub fn bend_work(&self, travel: AngleTravel) -> f64 {
        let scale = self.angle_scale();
        let base = if self.k_b == 0.0 {
            0.0
        } else {
            self.k_b * pow((travel.net + self.m_b * travel.excess) * scale, self.e_b)
        };
        if travel.folds {
            base + self.p_b
        } else {
            base
        }
    }

    /// The bending work of corner `a` of the first key becoming corner `b` of the second,
    /// measured as [`bend_measure`](Self::bend_measure) says.
    ///
    /// ```
    /// use kurbo::Vec2;
    /// use shapeblend::correspond::{BendMeasure, Corner, WorkParams};
    /// let x = Vec2::new(1.0, 0.0);
    /// // A corner turning 60° left whose second key is turned by 170°.
    /// let a = Corner::new(x, Vec2::from_angle(60f64.to_radians()));
    /// let turn = |v: Vec2| Vec2::from_angle(v.angle() + 170f64.to_radians());
    /// let b = Corner::new(turn(a.u), turn(a.v));
    /// let p = WorkParams { bend_measure: BendMeasure::TurningAngle, ..WorkParams::default() };
    /// assert!(p.corner_work(&a, &b) < 1e-9);
    /// ```
    #[inline]
    pub fn corner_work(&self, a: &Corner, b: &Corner) -> f64 {
        match self.bend_measure {
            BendMeasure::LinearBlend => self.bend_work(angle_travel(a, b)),
            BendMeasure::TurningAngle => self.corner_work_moderate(a, b),
        }
    }

    /// [`corner_work`](Self::corner_work) for edge vectors whose largest coordinate is known
    /// to be within [`SAFE_SIZE`], without checking.
    #[inline]
    pub(crate) fn corner_work_moderate(&self, a: &Corner, b: &Corner) -> f64 {
        match self.bend_measure {
            BendMeasure::LinearBlend => self.bend_work(travel(a, b)),
            BendMeasure::TurningAngle => self.bend_work(AngleTravel {
                net: (b.angle - a.angle).abs(),
                excess: 0.0,
                folds: false,
            }),
        }
    }

    /// The bending work of a corner of turning angle `angle` that blends to (or from) a straight
    /// angle: `k_b · |angle|^e_b` (`angle` in radians, converted to
    /// [`angle_unit`](Self::angle_unit)). Used where one key's vertex maps into the other key's
    /// edge.
    #[inline]
    pub fn straighten_work(&self, angle: f64) -> f64 {
        if self.k_b == 0.0 {
            return 0.0;
        }
        self.k_b * pow(angle.abs() * self.angle_scale(), self.e_b)
    }
}

#[inline]
fn pow(x: f64, e: f64) -> f64 {
    if e == 2.0 {
        x * x
    } else if e == 1.0 {
        x
    } else {
        x.powf(e)
    }
}

/// How the turning angle at a vertex travels during a linear blend of its two edge vectors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngleTravel {
    /// `Δθ`: the absolute net change of the turning angle, in radians.
    pub net: f64,
    /// `Δθ*`: half of (total variation − `Δθ`), the non-monotonic excursion, in radians.
    pub excess: f64,
    /// Whether the turning angle reaches ±π (the corner folds flat) on the way.
    pub folds: bool,
}

/// A corner of a key: incoming edge `u`, outgoing edge `v`, and its turning angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    /// Incoming edge vector (previous vertex → this vertex).
    pub u: Vec2,
    /// Outgoing edge vector (this vertex → next vertex).
    pub v: Vec2,
    /// `(u·v, u×v)`, whose polar angle is the turning angle.
    p: Vec2,
    /// The signed turning angle in `(−π, π]` (positive turns left in y-up axes).
    pub angle: f64,
}

/// Edge vectors with a coordinate beyond these are divided by their largest coordinate before
/// the angle analysis: its products reach fourth powers of the coordinates, which would
/// otherwise overflow (NaN angles) or underflow (corners taken as degenerate). The angles do
/// not change.
const SAFE_SIZE: (f64, f64) = (1e-60, 1e60);

/// The largest absolute coordinate of some vectors.
#[inline]
pub(crate) fn largest_coordinate(vs: &[Vec2]) -> f64 {
    vs.iter().fold(0.0, |s, v| s.max(v.x.abs()).max(v.y.abs()))
}

/// Whether a (finite, non-zero) largest coordinate `s` is outside [`SAFE_SIZE`].
#[inline]
pub(crate) fn needs_rescale(s: f64) -> bool {
    (s > SAFE_SIZE.1 && s.is_finite()) || (s < SAFE_SIZE.0 && s > 0.0)
}

/// `v / s` coordinate by coordinate (kurbo's `Vec2 / f64` multiplies by `1 / s`, which
/// overflows for a subnormal `s`).
#[inline]
pub(crate) fn divided(v: Vec2, s: f64) -> Vec2 {
    Vec2::new(v.x / s, v.y / s)
}

impl Corner {
    /// The corner with edge vectors `u` (in) and `v` (out).
    ///
    /// The angle is exact (up to rounding) for any finite vectors, however large or small.
    pub fn new(u: Vec2, v: Vec2) -> Corner {
        let size = largest_coordinate(&[u, v]);
        let p = Vec2::new(u.dot(v), u.cross(v));
        let angle = if needs_rescale(size) {
            let (su, sv) = (divided(u, size), divided(v, size));
            su.cross(sv).atan2(su.dot(sv))
        } else {
            p.y.atan2(p.x)
        };
        Corner { u, v, p, angle }
    }
}

/// Wraps an angle into `(−π, π]`.
#[inline]
fn wrap(a: f64) -> f64 {
    if a > PI {
        a - 2.0 * PI
    } else if a <= -PI {
        a + 2.0 * PI
    } else {
        a
    }
}

/// `atan2(y, x)` to within about 1e-5 radians, several times faster than the library's: the
/// sweeps of the non-monotonic case need many of them and not their last digits.
#[inline]
fn fast_atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (lo, hi) = if ax < ay { (ax, ay) } else { (ay, ax) };
    if hi == 0.0 {
        return 0.0;
    }
    let a = lo / hi;
    let s = a * a;
    // Minimax polynomial for atan on [0, 1] (Abramowitz & Stegun 4.4.49, |error| ≤ 1e-5).
    let mut r = a
        * (0.999_866_0
            + s * (-0.330_299_5 + s * (0.180_141_0 + s * (-0.085_133_0 + s * 0.020_835_1))));
    if ay > ax {
        r = std::f64::consts::FRAC_PI_2 - r;
    }
    if x < 0.0 {
        r = PI - r;
    }
    if y < 0.0 {
        -r
    } else {
        r
    }
}

/// Whether the origin lies in the closed triangle `p0 p1 p2`.
#[inline]
fn origin_in_triangle(p0: Vec2, p1: Vec2, p2: Vec2) -> bool {
    let d0 = p0.cross(p1);
    let d1 = p1.cross(p2);
    let d2 = p2.cross(p0);
    let has_neg = d0 < 0.0 || d1 < 0.0 || d2 < 0.0;
    let has_pos = d0 > 0.0 || d1 > 0.0 || d2 > 0.0;
    if !has_neg && !has_pos {
        // All three on one line through the origin: inside only if they surround it.
        return p0.dot(p1) <= 0.0 || p1.dot(p2) <= 0.0 || p0.dot(p2) <= 0.0;
    }
    !(has_neg && has_pos)
}

/// The quadratic `P(t) = c + b·t + a·t²`.
#[derive(Clone, Copy)]
struct Quad {
    a: Vec2,
    b: Vec2,
    c: Vec2,
}

impl Quad {
    fn eval(&self, t: f64) -> Vec2 {
        self.c + (self.b + self.a * t) * t
    }
    fn deriv(&self, t: f64) -> Vec2 {
        self.b + self.a * (2.0 * t)
    }
    /// Signed polar-angle sweep of the piece over `[t0, t1]`, subdividing until the origin is
    /// outside each piece's control triangle (then the sweep is below π and `atan2` is exact).
    fn sweep(&self, t0: f64, t1: f64, depth: u32) -> f64 {
        let q0 = self.eval(t0);
        let q2 = self.eval(t1);
        let q1 = q0 + self.deriv(t0) * (0.5 * (t1 - t0));
        if depth == 0 || !origin_in_triangle(q0, q1, q2) {
            fast_atan2(q0.cross(q2), q0.dot(q2))
        } else {
            let tm = 0.5 * (t0 + t1);
            self.sweep(t0, tm, depth - 1) + self.sweep(tm, t1, depth - 1)
        }
    }
}

/// Whether `a·t² + b·t + c` may change sign in (0, 1) — a cheap test without square roots;
/// `false` guarantees that it does not.
#[inline]
fn may_change_sign_in_unit(a: f64, b: f64, c: f64) -> bool {
    let (g0, g1) = (c, a + b + c);
    if g0 == 0.0 || g1 == 0.0 || (g0 < 0.0) != (g1 < 0.0) {
        return true;
    }
    if a != 0.0 {
        let t = -b / (2.0 * a);
        if t > 0.0 && t < 1.0 {
            let gm = c - b * b / (4.0 * a);
            return gm == 0.0 || (gm < 0.0) != (g0 < 0.0);
        }
    }
    false
}

/// Roots in the open interval (0, 1) of `a·t² + b·t + c`, ascending.
fn roots_in_unit(a: f64, b: f64, c: f64) -> ([f64; 2], usize) {
    let mut out = [0.0; 2];
    let mut n = 0;
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return (out, 0);
    }
    let (a, b, c) = (a / scale, b / scale, c / scale);
    let mut push = |t: f64| {
        if t > 1e-12 && t < 1.0 - 1e-12 {
            out[n] = t;
            n += 1;
        }
    };
    if a.abs() < 1e-12 {
        if b.abs() > 1e-12 {
            push(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc > 0.0 {
            let sq = disc.sqrt();
            // Numerically stable pair.
            let q = -0.5 * (b + b.signum() * sq);
            let (r1, r2) = (q / a, if q != 0.0 { c / q } else { -b / a - q / a });
            let (r1, r2) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
            push(r1);
            push(r2);
        }
    }
    (out, n)
}

/// How the turning angle travels when corner `a` blends linearly into corner `b`.
///
/// ```
/// use kurbo::Vec2;
/// use shapeblend::correspond::{angle_travel, Corner};
/// // A right-angle left turn blending to a straight corner: the angle changes by π/2, monotonically.
/// let a = Corner::new(Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0));
/// let b = Corner::new(Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.0));
/// let t = angle_travel(&a, &b);
/// assert!((t.net - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert_eq!(t.excess, 0.0);
/// assert!(!t.folds);
/// ```
pub fn angle_travel(a: &Corner, b: &Corner) -> AngleTravel {
    let size = largest_coordinate(&[a.u, a.v, b.u, b.v]);
    if needs_rescale(size) {
        // A common scale changes no angle; afterwards the largest coordinate is 1.
        let (a, b) = (
            Corner::new(divided(a.u, size), divided(a.v, size)),
            Corner::new(divided(b.u, size), divided(b.v, size)),
        );
        return travel(&a, &b);
    }
    travel(a, b)
}

/// [`angle_travel`] for a largest coordinate within [`SAFE_SIZE`] (the products below reach
/// fourth powers of the coordinates).
fn travel(a: &Corner, b: &Corner) -> AngleTravel {
    let p0 = a.p;
    let p2 = b.p;
    let p1 = Vec2::new(
        0.5 * (a.u.dot(b.v) + b.u.dot(a.v)),
        0.5 * (a.u.cross(b.v) + b.u.cross(a.v)),
    );
    let quad = Quad {
        a: p0 - p1 * 2.0 + p2,
        b: (p1 - p0) * 2.0,
        c: p0,
    };
    // The polar angle turns where P × P' = −(a×b)·t² + 2(c×a)·t + c×b changes sign.
    let (ga, gb, gc) = (
        -quad.a.cross(quad.b),
        2.0 * quad.c.cross(quad.a),
        quad.c.cross(quad.b),
    );
    let (roots, n_roots) = if may_change_sign_in_unit(ga, gb, gc) {
        roots_in_unit(ga, gb, gc)
    } else {
        ([0.0; 2], 0)
    };
    if !origin_in_triangle(p0, p1, p2) {
        // The curve stays in a triangle that misses the origin, so its polar angle spans less
        // than π and each monotone piece's sweep is the angle between its end points (measured
        // point to point, so that tiny sweeps keep a tiny relative error).
        let mut phi = a.angle;
        let (mut net, mut total, mut lo, mut hi) = (0.0, 0.0, a.angle, a.angle);
        let mut q_prev = p0;
        let ends = roots[..n_roots].iter().map(|&t| quad.eval(t)).chain([p2]);
        for q in ends {
            let sweep = if n_roots == 0 {
                wrap(b.angle - a.angle)
            } else {
                fast_atan2(q_prev.cross(q), q_prev.dot(q))
            };
            q_prev = q;
            phi += sweep;
            net += sweep;
            total += sweep.abs();
            lo = lo.min(phi);
            hi = hi.max(phi);
        }
        return AngleTravel {
            net: net.abs(),
            excess: 0.5 * (total - net.abs()).max(0.0),
            folds: hi > PI || lo < -PI,
        };
    }
    let mut ts = [0.0; 4];
    ts[1..1 + n_roots].copy_from_slice(&roots[..n_roots]);
    ts[1 + n_roots] = 1.0;
    let (mut phi, mut total, mut lo, mut hi) = (a.angle, 0.0, a.angle, a.angle);
    let mut net = 0.0;
    for w in ts[..2 + n_roots].windows(2) {
        let s = quad.sweep(w[0], w[1], 6);
        phi += s;
        net += s;
        total += s.abs();
        lo = lo.min(phi);
        hi = hi.max(phi);
    }
    AngleTravel {
        net: net.abs(),
        excess: 0.5 * (total - net.abs()).max(0.0),
        folds: hi > PI || lo < -PI,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_atan2_is_close() {
        for k in 0..10_000 {
            let t = k as f64 / 10_000.0 * std::f64::consts::TAU - PI;
            let (y, x) = (3.0 * t.sin(), 3.0 * t.cos());
            assert!((fast_atan2(y, x) - y.atan2(x)).abs() < 2e-5, "{t}");
        }
        assert_eq!(fast_atan2(0.0, 0.0), 0.0);
    }

    fn corner_from_angle(angle: f64) -> Corner {
        Corner::new(Vec2::new(1.0, 0.0), Vec2::new(angle.cos(), angle.sin()))
    }

    #[test]
    fn identical_corners_cost_nothing() {
        let c = corner_from_angle(0.7);
        let t = angle_travel(&c, &c);
        assert!(t.net.abs() < 1e-12 && t.excess == 0.0 && !t.folds);
        assert_eq!(WorkParams::default().bend_work(t), 0.0);
    }

    #[test]
    fn net_change_matches_the_angle_difference() {
        for (x, y) in [(0.3, -0.4), (-1.0, 1.2), (2.0, 2.5), (0.0, -2.9)] {
            let t = angle_travel(&corner_from_angle(x), &corner_from_angle(y));
            assert!((t.net - (y - x).abs()).abs() < 1e-9, "{x} → {y}: {t:?}");
            assert!(!t.folds, "{x} → {y}");
        }
    }

    #[test]
    fn left_turn_to_right_turn_through_a_fold_is_penalised() {
        // 170° left turn becoming a 170° right turn: edge vectors blend through the spike.
        let a = corner_from_angle(170f64.to_radians());
        let b = corner_from_angle(-170f64.to_radians());
        let t = angle_travel(&a, &b);
        assert!(t.folds, "{t:?}");
        assert!((t.net - 20f64.to_radians()).abs() < 1e-9, "{t:?}");
        let w = WorkParams::default().bend_work(t);
        assert!(w > 1000.0);
    }

    #[test]
    fn non_monotonic_travel_is_measured() {
        // The edge vectors rotate against each other: u turns left, v turns right, with
        // lengths that make the angle overshoot. Check against dense sampling.
        let a = Corner::new(Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.2));
        let b = Corner::new(Vec2::new(-0.2, 3.0), Vec2::new(1.0, 0.1));
        let t = angle_travel(&a, &b);
        let samples = 20_000;
        let mut prev = a.angle;
        let (mut tv, mut net) = (0.0, 0.0);
        for k in 1..=samples {
            let s = k as f64 / samples as f64;
            let u = a.u.lerp(b.u, s);
            let v = a.v.lerp(b.v, s);
            let ang = u.cross(v).atan2(u.dot(v));
            let d = wrap(ang - prev);
            tv += d.abs();
            net += d;
            prev = ang;
        }
        assert!((t.net - net.abs()).abs() < 1e-6, "{t:?} vs {net}");
        assert!(
            (t.excess - 0.5 * (tv - net.abs())).abs() < 1e-6,
            "{t:?} vs {tv}"
        );
    }

    #[test]
    fn invalid_parameters_are_named() {
        let p = WorkParams {
            c_s: 0.0,
            ..WorkParams::default()
        };
        let e = p.validate().unwrap_err().to_string();
        assert_eq!(e, "work parameter c_s must be in (0, 1], got 0");
    }
}
