//! The wire's Newton–Lagrange solver in direction variables (see [`super::Wire`]).
//!
//! *Why one long file:* one solver (its system, step and convergence test read the same
//! variables); an eighth of the file is its tests.
//!
//! Variables: the length changes `s_i` and the *direction* changes `φ_i` of the edges, with
//! `φ_0 = 0` fixing the free rotation; the turn changes are the cyclic differences
//! `δ_i = φ_i − φ_{i−1}` (`δ_0 = −φ_{n−1}`), so `Σ δ_i = 0` holds identically and needs no
//! row. In these variables
//!
//! * the objective `Σ s_i²/c_Li + Σ δ_i²/c_θi` has the Hessian `Q = 2·diag(1/c_L) ⊕ 2T` with
//!   `T` tridiagonal (`T_mm = κ_m + κ_{m+1}`, `T_{m,m+1} = −κ_{m+1}`, `κ_i = 1/c_θi`,
//!   `κ_n ≡ κ_0`);
//! * every row's derivative is local to one edge: `∂g/∂s_i`, `∂g/∂φ_i = ∂g/∂v_i · perp(v_i)`;
//! * the closure rows `Σ ℓ_i e_i` are separable, so their curvature is block diagonal: per
//!   edge `∂²(ν·ℓ_i e_i)/∂s_i∂φ_i = ν·perp(e_i)`, `∂²/∂φ_i² = −ℓ_i ν·e_i`.
//!
//! A Newton (SQP) step at `x` with multipliers `ν` solves
//!
//! ```text
//! [H  Jᵀ] [dx]   [−∇f]       H = Q + ν_c·∇²(closure)     (the extra rows' curvature is left
//! [J  0 ] [ν'] = [−g ]                                    out: Gauss–Newton for them)
//! ```
//!
//! by `y₀ = H⁻¹∇f`, `Y_a = H⁻¹J_aᵀ`, `(J Y) ν' = g − J y₀` (the `k × k` system) and
//! `dx = −(y₀ + Y ν')`. `H` is block tridiagonal: eliminating each `s_i` leaves a tridiagonal
//! system in `φ`, factored once per step (`LDLᵀ`) and solved `k + 1` times — `O(n k)`.
//!
//! With extra rows (the solve from the start, [`solve`]): when a pivot of `H` is not positive
//! the step is taken without the curvature (`H = Q`, the Gauss–Newton step, whose fixed points
//! are the same); the merit is the largest scaled residual.
//!
//! Without extra rows (the continuation of slow Gauss–Newton, [`solve_closed`]) every iterate
//! is kept closed by the edge tweak's lengths, the merit is the objective, and `H` need not be
//! positive definite. The closure's curvature `−ℓ_i ν_c·e_i` can exceed the stiffness
//! `2(κ_m + κ_{m+1})` of soft vertices (section 2.2: the bending stiffness is inversely
//! proportional to the keys' angle change, so a vertex whose angle changes a lot is soft), and
//! then `H` has negative pivots although the equilibrium is a strict minimum. What the step
//! needs is that the quadratic model be convex on the linearised constraints, `ZᵀHZ ≻ 0` for a
//! basis `Z` of `ker J`, i.e. that the KKT matrix `[H Jᵀ; J 0]` have `dim x` positive and `k`
//! negative eigenvalues. Its inertia is that of `H` plus that of the Schur complement
//! `−J H⁻¹ Jᵀ` (Haynsworth), so the condition is: `J H⁻¹ Jᵀ` has exactly as many negative
//! eigenvalues as `H` (the tridiagonal factor's negative pivots; the `s` block is positive).
//! The `k × k` system is solved by Cholesky when `H ≻ 0` and by a symmetric eigen
//! decomposition otherwise ([`solve_with_inertia`]). When the condition fails, less of the
//! curvature is tried, down to none.

use kurbo::{Point, Vec2};

use super::wire::{
    merit_of, remaining, solve_spd, solve_spd_in_place, turn, unmet_of, Constraint, WireFailure,
    MAX_HALVINGS, PIVOT_TOL,
};

/// Problem data of one solve.
pub(crate) struct Problem<'a> {
    pub lbar: &'a [f64],
    pub dirs: &'a [Vec2],
    pub extra: &'a [Constraint],
    pub cl: &'a [f64],
    pub ct: &'a [f64],
    pub tols: &'a [f64],
    pub perimeter: f64,
    pub step_tol: f64,
    pub max_iterations: usize,
}

/// The iterate and the polygon it makes.
pub(crate) struct Iterate {
    pub s: Vec<f64>,
    /// Direction changes, `phi[0] = 0`.
    pub phi: Vec<f64>,
    pub e: Vec<Vec2>,
    pub v: Vec<Vec2>,
    pub p: Vec<Point>,
    pub resid: Vec<f64>,
}

impl Iterate {
    pub(crate) fn new(n: usize, k: usize) -> Iterate {
        Iterate {
            s: vec![0.0; n],
            phi: vec![0.0; n],
            e: vec![Vec2::ZERO; n],
            v: vec![Vec2::ZERO; n],
            p: vec![Point::ZERO; n + 1],
            resid: vec![0.0; k],
        }
    }

    /// Forward pass: directions, edges, vertices and all residuals.
    pub(crate) fn evaluate(&mut self, pr: &Problem<'_>) {
        let n = pr.lbar.len();
        let mut p = Point::ZERO;
        let mut twice_area = 0.0;
        self.p[0] = p;
        for i in 0..n {
            let e = turn(pr.dirs[i], self.phi[i]);
            let v = (pr.lbar[i] + self.s[i]) * e;
            self.e[i] = e;
            self.v[i] = v;
            twice_area += p.to_vec2().cross(v);
            p += v;
            self.p[i + 1] = p;
        }
        self.resid[0] = p.x;
        self.resid[1] = p.y;
        for (r, c) in pr.extra.iter().enumerate() {
            self.resid[2 + r] = match *c {
                Constraint::Area { target } => 0.5 * twice_area - target,
                Constraint::Distance { i, j, target } => (self.p[j] - self.p[i]).hypot() - target,
            };
        }
    }
}

/// Smallest negative pivot of the tridiagonal factor, relative to the row's entries: an
/// indefinite `LDLᵀ` without pivoting is stable only while no pivot is small.
const NEGATIVE_PIVOT_TOL: f64 = 1e-8;

/// Symmetric tridiagonal `LDLᵀ` factor of the `φ` system (unknowns `φ_1 … φ_{n−1}`).
struct Tridiagonal {
    d: Vec<f64>,
    l: Vec<f64>,
    /// Number of negative pivots: by Sylvester's law, of negative eigenvalues.
    negative: usize,
}

impl Tridiagonal {
    /// Factor diagonal `diag` and off-diagonal `off` (`off[m]` couples `m` and `m + 1`);
    /// `None` when a pivot is too small (positive pivots as small as [`PIVOT_TOL`] relative
    /// to the off-diagonals, negative ones down to [`NEGATIVE_PIVOT_TOL`] relative to the
    /// row) or not finite.
    fn factor(mut diag: Vec<f64>, off: &[f64]) -> Option<Tridiagonal> {
        let m = diag.len();
        let mut l = vec![0.0; m];
        let mut negative = 0;
        for j in 0..m {
            let own = diag[j].abs();
            if j > 0 {
                l[j] = off[j - 1] / diag[j - 1];
                diag[j] -= l[j] * off[j - 1];
            }
            let scale =
                if j > 0 { off[j - 1].abs() } else { 0.0 } + off.get(j).map_or(0.0, |o| o.abs());
            let d = diag[j];
            if !d.is_finite() {
                return None;
            }
            if d > PIVOT_TOL * scale {
                continue;
            }
            if d < -NEGATIVE_PIVOT_TOL * (own + scale) {
                negative += 1;
                continue;
            }
            return None;
        }
        Some(Tridiagonal {
            d: diag,
            l,
            negative,
        })
    }

    fn solve(&self, r: &mut [f64]) {
        let m = r.len();
        for j in 1..m {
            r[j] -= self.l[j] * r[j - 1];
        }
        for (x, d) in r.iter_mut().zip(&self.d) {
            *x /= d;
        }
        for j in (0..m.saturating_sub(1)).rev() {
            r[j] -= self.l[j + 1] * r[j + 1];
        }
    }
}

/// `H` of one step, ready to solve `H z = r`.
struct Hessian<'a> {
    cl: &'a [f64],
    /// `b_i = ν_c·perp(e_i)` (zero without curvature).
    b: Vec<f64>,
    /// The factored `φ` system; `None` when angles are rigid.
    phi: Option<Tridiagonal>,
}

impl Hessian<'_> {
    /// Solve `H z = r` for `r = (r_s, r_φ)` in place (`r_φ[0]` is ignored, `z_φ[0] = 0`).
    fn solve(&self, rs: &mut [f64], rp: &mut [f64]) {
        let n = rs.len();
        match &self.phi {
            Some(t) => {
                for i in 1..n {
                    rp[i] -= self.b[i] * 0.5 * self.cl[i] * rs[i];
                }
                t.solve(&mut rp[1..]);
                rp[0] = 0.0;
                for i in 0..n {
                    rs[i] = 0.5 * self.cl[i] * (rs[i] - self.b[i] * rp[i]);
                }
            }
            None => {
                for (x, c) in rs.iter_mut().zip(self.cl) {
                    *x *= 0.5 * c;
                }
                rp.iter_mut().for_each(|x| *x = 0.0);
            }
        }
    }
}

/// Row `a`'s derivatives for edge `i`: `(∂g_a/∂s_i, ∂g_a/∂φ_i)`.
fn row_terms(pr: &Problem<'_>, it: &Iterate, chords: &[Vec2], a: usize, i: usize) -> (f64, f64) {
    let (e, v) = (it.e[i], it.v[i]);
    match a {
        0 => (e.x, -v.y),
        1 => (e.y, v.x),
        _ => match pr.extra[a - 2] {
            Constraint::Area { .. } => {
                let n = pr.lbar.len();
                let w = (it.p[i].to_vec2() + it.p[i + 1].to_vec2()) - it.p[n].to_vec2();
                (0.5 * w.cross(e), 0.5 * w.dot(v))
            }
            Constraint::Distance { i: x, j: y, .. } => {
                let (lo, hi) = if x < y { (x, y) } else { (y, x) };
                if i >= lo && i < hi {
                    let u = chords[a - 2];
                    (u.dot(e), v.cross(u))
                } else {
                    (0.0, 0.0)
                }
            }
        },
    }
}

/// Unit chords of the distance rows; `None` when one has zero length.
fn chords(pr: &Problem<'_>, it: &Iterate) -> Option<Vec<Vec2>> {
    pr.extra
        .iter()
        .map(|c| match *c {
            Constraint::Area { .. } => Some(Vec2::ZERO),
            Constraint::Distance { i, j, .. } => {
                let (lo, hi) = if i < j { (i, j) } else { (j, i) };
                let d = it.p[hi] - it.p[lo];
                let len = d.hypot();
                (len > 0.0).then(|| d / len)
            }
        })
        .collect()
}

/// One step from `it`; returns `(ds, dφ, ν')`, or `None` when `H` (with the curvature of
/// `nu`, if given) or the `k × k` system is singular, or the model is not convex on the
/// linearised constraints. With `indefinite` false, `H` itself must be positive definite (the
/// test of the solve with extra rows, whose curvature `H` leaves out).
#[allow(clippy::type_complexity)]
fn step(
    pr: &Problem<'_>,
    it: &Iterate,
    nu: Option<&[f64]>,
    indefinite: bool,
) -> Option<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let n = pr.lbar.len();
    let k = it.resid.len();
    let angles = pr.ct.iter().any(|&c| c > 0.0);
    let chords = chords(pr, it)?;
    // Curvature of the closure rows.
    let mut b = vec![0.0; n];
    let mut h = vec![0.0; n];
    if let Some(nu) = nu {
        let nc = Vec2::new(nu[0], nu[1]);
        for i in 0..n {
            let e = it.e[i];
            b[i] = nc.dot(Vec2::new(-e.y, e.x));
            h[i] = -(pr.lbar[i] + it.s[i]) * nc.dot(e);
        }
    }
    let phi = if angles {
        // Unknowns φ_1 … φ_{n−1}: index m − 1.
        let kappa = |i: usize| 1.0 / pr.ct[i % n];
        let mut diag = Vec::with_capacity(n - 1);
        let mut off = Vec::with_capacity(n - 2);
        for m in 1..n {
            let d = 2.0 * (kappa(m) + kappa(m + 1)) + h[m] - b[m] * b[m] * 0.5 * pr.cl[m];
            diag.push(d);
            if m + 1 < n {
                off.push(-2.0 * kappa(m + 1));
            }
        }
        let t = Tridiagonal::factor(diag, &off)?;
        if t.negative > 0 && !indefinite {
            return None;
        }
        Some(t)
    } else {
        None
    };
    let hess = Hessian { cl: pr.cl, b, phi };
    // ∇f = (2 s/c_L, 2 T φ).
    let mut y0s: Vec<f64> = (0..n).map(|i| 2.0 * it.s[i] / pr.cl[i]).collect();
    let mut y0p = vec![0.0; n];
    if angles {
        let delta = |i: usize| it.phi[i] - it.phi[(i + n - 1) % n];
        for (m, y) in y0p.iter_mut().enumerate().skip(1) {
            let next = (m + 1) % n;
            *y = 2.0 * (delta(m) / pr.ct[m] - delta(next) / pr.ct[next]);
        }
    }
    hess.solve(&mut y0s, &mut y0p);
    // Y_a = H⁻¹ J_aᵀ, and J itself.
    let mut js = vec![vec![0.0; n]; k];
    let mut jp = vec![vec![0.0; n]; k];
    for a in 0..k {
        for i in 0..n {
            let (x, y) = row_terms(pr, it, &chords, a, i);
            js[a][i] = x;
            jp[a][i] = if i > 0 { y } else { 0.0 };
        }
    }
    let mut ys = js.clone();
    let mut yp = jp.clone();
    for a in 0..k {
        hess.solve(&mut ys[a], &mut yp[a]);
    }
    let dot = |a: usize, zs: &[f64], zp: &[f64]| -> f64 {
        let mut t = 0.0;
        for i in 0..n {
            t += js[a][i] * zs[i] + jp[a][i] * zp[i];
        }
        t
    };
    let mut m = vec![0.0; k * k];
    let mut rhs = vec![0.0; k];
    for a in 0..k {
        for c in a..k {
            let x = dot(a, &ys[c], &yp[c]);
            m[a * k + c] = x;
            m[c * k + a] = x;
        }
        rhs[a] = it.resid[a] - dot(a, &y0s, &y0p);
    }
    // A minimum of the model needs `J H⁻¹ Jᵀ` to have as many negative eigenvalues as `H`
    // (module documentation); with `H ≻ 0` that is Cholesky's positive definiteness.
    let negative = hess.phi.as_ref().map_or(0, |t| t.negative);
    let nu_new = if negative == 0 {
        solve_spd(&mut m, rhs, k)?
    } else {
        solve_with_inertia(&mut m, rhs, k, negative)?
    };
    let mut ds = y0s;
    let mut dp = y0p;
    for i in 0..n {
        let mut zs = ds[i];
        let mut zp = dp[i];
        for a in 0..k {
            zs += nu_new[a] * ys[a][i];
            zp += nu_new[a] * yp[a][i];
        }
        ds[i] = -zs;
        dp[i] = -zp;
    }
    dp[0] = 0.0;
    Some((ds, dp, nu_new))
}

/// Solve the symmetric `k × k` system `m x = rhs` if `m` has exactly `negative` negative
/// eigenvalues, none of them (after scaling to a unit diagonal) within [`PIVOT_TOL`] of zero
/// relative to the largest; else `None`. By the cyclic Jacobi eigenvalue method (`k` is the
/// number of rows, a handful), `x = V Λ⁻¹ Vᵀ rhs`.
fn solve_with_inertia(
    m: &mut [f64],
    mut rhs: Vec<f64>,
    k: usize,
    negative: usize,
) -> Option<Vec<f64>> {
    // Scale to a unit |diagonal|: a congruence, which keeps the inertia.
    let mut scale = vec![0.0; k];
    for a in 0..k {
        let d = m[a * k + a].abs();
        if !(d > 0.0 && d.is_finite()) {
            return None;
        }
        scale[a] = 1.0 / d.sqrt();
    }
    for a in 0..k {
        for b in 0..k {
            m[a * k + b] *= scale[a] * scale[b];
        }
        rhs[a] *= scale[a];
    }
    let mut v = vec![0.0; k * k];
    for a in 0..k {
        v[a * k + a] = 1.0;
    }
    for _sweep in 0..64 {
        let mut off = 0.0;
        let mut diag = 0.0;
        for a in 0..k {
            for b in 0..k {
                let x = m[a * k + b] * m[a * k + b];
                if a == b {
                    diag += x;
                } else {
                    off += x;
                }
            }
        }
        if off.is_nan() || off <= 1e-32 * diag {
            break;
        }
        for p in 0..k {
            for q in p + 1..k {
                let apq = m[p * k + q];
                if apq == 0.0 {
                    continue;
                }
                // The rotation that zeroes m_pq: t = tan θ, the smaller root of
                // t² + 2t·cot 2θ − 1 = 0 with cot 2θ = (m_qq − m_pp)/(2 m_pq).
                let theta = (m[q * k + q] - m[p * k + p]) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for r in 0..k {
                    let (x, y) = (m[r * k + p], m[r * k + q]);
                    m[r * k + p] = c * x - s * y;
                    m[r * k + q] = s * x + c * y;
                }
                for r in 0..k {
                    let (x, y) = (m[p * k + r], m[q * k + r]);
                    m[p * k + r] = c * x - s * y;
                    m[q * k + r] = s * x + c * y;
                }
                for r in 0..k {
                    let (x, y) = (v[r * k + p], v[r * k + q]);
                    v[r * k + p] = c * x - s * y;
                    v[r * k + q] = s * x + c * y;
                }
            }
        }
    }
    let lambda: Vec<f64> = (0..k).map(|a| m[a * k + a]).collect();
    let largest = lambda.iter().fold(0.0_f64, |x, l| x.max(l.abs()));
    if !largest.is_finite()
        || lambda
            .iter()
            .any(|l| l.is_nan() || l.abs() <= PIVOT_TOL * largest)
        || lambda.iter().filter(|&&l| l < 0.0).count() != negative
    {
        return None;
    }
    // x = V Λ⁻¹ Vᵀ rhs, then undo the scaling.
    let w: Vec<f64> = (0..k)
        .map(|a| (0..k).map(|r| v[r * k + a] * rhs[r]).sum::<f64>() / lambda[a])
        .collect();
    for r in 0..k {
        rhs[r] = scale[r] * (0..k).map(|a| v[r * k + a] * w[a]).sum::<f64>();
    }
    Some(rhs)
}

/// The convergence test of both solves: every scaled residual within its tolerance
/// (`merit ≤ 1`) and, after a first step, the vertices' remaining movement (from the last two
/// steps) within `pr.step_tol`.
fn converged(pr: &Problem<'_>, merit: f64, iterations: usize, steps: (f64, f64)) -> bool {
    merit <= 1.0 && (iterations == 0 || remaining(steps.0, steps.1) <= pr.step_tol)
}

/// The failure of a solve that stops after `iterations` steps: its residual is the larger of
/// the merit and the last step in units of `pr.step_tol`.
pub(super) fn not_converged(
    pr: &Problem<'_>,
    it: &Iterate,
    iterations: usize,
    merit: f64,
    last_step: f64,
) -> WireFailure {
    WireFailure::NotConverged {
        iterations,
        residual: merit.max(last_step / pr.step_tol),
        unmet: unmet_of(&it.resid, pr.tols, pr.extra, false, pr.perimeter),
    }
}

/// Bound on how far a vertex moved: `Σ|Δs_i| + (P/2)·Σ|Δδ_i|`.
pub(super) fn step_size(pr: &Problem<'_>, ds: &[f64], dp: &[f64], tau: f64) -> f64 {
    let n = ds.len();
    let s: f64 = ds.iter().map(|x| x.abs()).sum();
    let d: f64 = (0..n).map(|i| (dp[i] - dp[(i + n - 1) % n]).abs()).sum();
    tau * (s + 0.5 * pr.perimeter * d)
}

/// Fractions of the closure's curvature tried, in order, for a step without extra rows: the
/// full Newton step first, then less curvature, down to none (`H = Q`, the Gauss–Newton step,
/// whose model is always convex).
const CURVATURE_FRACTIONS: [f64; 6] = [1.0, 0.5, 0.25, 0.125, 0.0625, 0.0];

/// Armijo's constant: a step must lower the objective by this fraction of the decrease its
/// slope promises.
const ARMIJO: f64 = 1e-4;

/// Rounding slack of the objective's decrease test, relative to the objective (a sum of `2n`
/// positive terms), so that the last steps, whose decrease is below rounding, still pass.
const OBJECTIVE_SLACK: f64 = 1e-12;

/// Close `it`'s polygon by its lengths alone, at least cost: for its directions `e_i` (from
/// `it.phi`), the edge tweak's solution (eq. 9–17, with the wire's compliances `c_L` for the
/// weights `L_AB²`): `s_i = −½ c_Li ν·e_i` with `(Σ c_Li e_i e_iᵀ) ν = 2 Σ L̄_i e_i`. The
/// closure is linear in the lengths, so this is exact, and `ν` is the closure rows' multiplier
/// (`∂f/∂s_i + ν·e_i = 0`). Evaluates `it`; `None` when all edges are parallel.
fn project(pr: &Problem<'_>, it: &mut Iterate) -> Option<Vec2> {
    let n = pr.lbar.len();
    let (mut m, mut g) = ([0.0; 4], Vec2::ZERO);
    for i in 0..n {
        let e = turn(pr.dirs[i], it.phi[i]);
        let c = pr.cl[i];
        m[0] += c * e.x * e.x;
        m[1] += c * e.x * e.y;
        m[3] += c * e.y * e.y;
        g += pr.lbar[i] * e;
        it.e[i] = e;
    }
    m[2] = m[1];
    let mut nu = [2.0 * g.x, 2.0 * g.y];
    if !solve_spd_in_place(&mut m, &mut nu, 2) {
        return None;
    }
    let nu = Vec2::new(nu[0], nu[1]);
    for i in 0..n {
        it.s[i] = -0.5 * pr.cl[i] * nu.dot(it.e[i]);
    }
    it.evaluate(pr);
    Some(nu)
}

/// The wire objective `f = Σ s_i²/c_Li + Σ δ_i²/c_θi` at `it` (rigid vertices do not turn).
pub(super) fn objective(pr: &Problem<'_>, it: &Iterate) -> f64 {
    let n = pr.lbar.len();
    let mut f = 0.0;
    for i in 0..n {
        f += it.s[i] * it.s[i] / pr.cl[i];
        if pr.ct[i] > 0.0 {
            let d = it.phi[i] - it.phi[(i + n - 1) % n];
            f += d * d / pr.ct[i];
        }
    }
    f
}

/// `∇f·(ds, dφ)`, the objective's slope along a step.
fn slope(pr: &Problem<'_>, it: &Iterate, ds: &[f64], dp: &[f64]) -> f64 {
    let n = pr.lbar.len();
    let mut d = 0.0;
    for i in 0..n {
        d += 2.0 * it.s[i] * ds[i] / pr.cl[i];
        if pr.ct[i] > 0.0 {
            let j = (i + n - 1) % n;
            d += 2.0 * (it.phi[i] - it.phi[j]) * (dp[i] - dp[j]) / pr.ct[i];
        }
    }
    d
}

/// [`solve`] without extra rows: a reduced-space Newton method that keeps every iterate
/// closed. The closure is linear in the lengths, so for any directions the least-cost closing
/// lengths are the edge tweak's ([`project`]), and the wire problem is the unconstrained
/// minimisation of `F(φ) = f(s*(φ), φ)` — the equilibrium of section 2.2, a minimum of the
/// wire's energy. Each step is the SQP step at `(s*(φ), φ)` with the projection's `ν` (its
/// `φ` part is Newton's step on `F`; the reduced Hessian `ZᵀHZ` is `F''`), then `φ` moves
/// along it and the lengths are projected again, with Armijo backtracking on `F` itself.
///
/// Why not the residual as the merit: when soft vertices meet a soft edge the start can lie
/// where `F` is concave (the straight wire buckles), and the equilibrium far along a shallow
/// valley; steps that keep the closure residual from growing then crawl along it. Where
/// `F''` is not positive definite the inertia test of [`step`] rejects the full curvature and
/// a fraction of it is tried ([`CURVATURE_FRACTIONS`]), down to the Gauss–Newton model; every
/// accepted model is convex on the tangent, so its step descends `F`.
fn solve_closed(
    pr: &Problem<'_>,
    it: &mut Iterate,
    first_iteration: usize,
) -> Result<usize, WireFailure> {
    let n = pr.lbar.len();
    let singular = |iteration| WireFailure::Singular { iteration };
    let mut nu = project(pr, it).ok_or(singular(first_iteration))?;
    let mut merit = merit_of(&it.resid, pr.tols);
    let mut f = objective(pr, it);
    let mut iterations = first_iteration;
    let mut last_step = f64::INFINITY;
    let mut prev_step = f64::INFINITY;
    let (mut old_s, mut old_p) = (vec![0.0; n], vec![0.0; n]);
    while !converged(pr, merit, iterations, (last_step, prev_step)) {
        if iterations >= pr.max_iterations {
            return Err(not_converged(pr, it, iterations, merit, last_step));
        }
        let (ds, dp) = CURVATURE_FRACTIONS
            .iter()
            .find_map(|&theta| {
                let curvature = [theta * nu.x, theta * nu.y];
                let r = step(pr, it, (theta > 0.0).then_some(&curvature[..]), true)?;
                Some((r.0, r.1))
            })
            .ok_or(singular(iterations))?;
        let descent = slope(pr, it, &ds, &dp).min(0.0);
        old_s.copy_from_slice(&it.s);
        old_p.copy_from_slice(&it.phi);
        iterations += 1;
        let mut tau = 1.0;
        let mut halvings = 0;
        loop {
            for i in 0..n {
                it.phi[i] = old_p[i] + tau * dp[i];
            }
            if let Some(nu_new) = project(pr, it) {
                let f_new = objective(pr, it);
                // F(φ + τ dφ) ≤ F(φ) + c τ F'·dφ, up to rounding.
                if f_new <= f + ARMIJO * tau * descent + OBJECTIVE_SLACK * f {
                    (nu, f) = (nu_new, f_new);
                    merit = merit_of(&it.resid, pr.tols);
                    break;
                }
            }
            if halvings >= MAX_HALVINGS {
                return Err(not_converged(pr, it, iterations, merit, last_step));
            }
            halvings += 1;
            tau *= 0.5;
        }
        // How far the vertices moved (the projection changed the lengths by more than τ ds).
        for i in 0..n {
            old_s[i] = it.s[i] - old_s[i];
            old_p[i] = it.phi[i] - old_p[i];
        }
        prev_step = last_step;
        last_step = step_size(pr, &old_s, &old_p, 1.0);
    }
    Ok(iterations)
}

/// Each penalty weight is at least this times its row's multiplier: the exact penalty
/// `f + Σ μ_a |g_a|` has the constrained minimum as its own when `μ_a > |λ_a|`, and the SQP
/// step of a positive definite model descends it.
const PENALTY_MARGIN: f64 = 2.0;

/// An accepted step of the infeasible phase that leaves more than this fraction of the
/// largest scaled residual is followed by shorter trial steps ([`MAX_SHORTENINGS`] at most).
const SLOW_REDUCTION: f64 = 0.5;

/// Feasible plain steps whose size is more than this fraction of the previous one's are
/// followed by a half step.
const STALL_RATIO: f64 = 0.8;

/// Most halvings tried after a slow step.
const MAX_SHORTENINGS: usize = 6;

/// `it` moved to `old + tau·d` (lengths and directions) and evaluated.
fn move_along(
    pr: &Problem<'_>,
    it: &mut Iterate,
    (old_s, old_p): (&[f64], &[f64]),
    (ds, dp): (&[f64], &[f64]),
    tau: f64,
) {
    for i in 0..pr.lbar.len() {
        it.s[i] = old_s[i] + tau * ds[i];
        it.phi[i] = old_p[i] + tau * dp[i];
    }
    it.evaluate(pr);
}

/// The exact penalty at `it` and its slope along the step `d`, after raising each weight
/// `mu_a` to at least [`PENALTY_MARGIN`] times the step's multiplier `nu_a`.
fn penalty_model(
    pr: &Problem<'_>,
    it: &Iterate,
    mu: &mut [f64],
    nu: &[f64],
    (ds, dp): (&[f64], &[f64]),
) -> (f64, f64) {
    for (m, l) in mu.iter_mut().zip(nu) {
        *m = m.max(PENALTY_MARGIN * l.abs());
    }
    (
        penalty(pr, it, mu),
        slope(pr, it, ds, dp) - infeasibility(it, mu),
    )
}

/// `Σ μ_a |g_a|` at `it` (its residuals).
pub(super) fn infeasibility(it: &Iterate, mu: &[f64]) -> f64 {
    it.resid.iter().zip(mu).map(|(r, m)| m * r.abs()).sum()
}

/// The exact (ℓ1) penalty `f + Σ μ_a |g_a|` at `it`.
pub(super) fn penalty(pr: &Problem<'_>, it: &Iterate, mu: &[f64]) -> f64 {
    objective(pr, it) + infeasibility(it, mu)
}

/// Iterate from `it` (already evaluated) until converged. Returns the number of steps.
pub(crate) fn solve(
    pr: &Problem<'_>,
    it: &mut Iterate,
    first_iteration: usize,
) -> Result<usize, WireFailure> {
    if pr.extra.is_empty() {
        return solve_closed(pr, it, first_iteration);
    }
    let n = pr.lbar.len();
    let mut merit = merit_of(&it.resid, pr.tols);
    let mut iterations = first_iteration;
    let mut last_step = f64::INFINITY;
    let mut prev_step = f64::INFINITY;
    let mut nu: Option<Vec<f64>> = None;
    // Weights of the exact penalty, per row, never decreasing (see `penalty`).
    let mut mu = vec![0.0_f64; it.resid.len()];
    let mut plain_only = false;
    let (mut old_s, mut old_p) = (vec![0.0; n], vec![0.0; n]);
    while !converged(pr, merit, iterations, (last_step, prev_step)) {
        if iterations >= pr.max_iterations {
            return Err(not_converged(pr, it, iterations, merit, last_step));
        }
        let singular = WireFailure::Singular {
            iteration: iterations,
        };
        old_s.copy_from_slice(&it.s);
        old_p.copy_from_slice(&it.phi);
        // With curvature when a multiplier estimate exists and curved steps still contract,
        // else (or if that fails) without.
        let mut curved = nu.is_some() && !plain_only;
        let (mut ds, mut dp, mut nu_new) =
            match step(pr, it, nu.as_deref().filter(|_| curved), false) {
                Some(r) => r,
                None if curved => {
                    curved = false;
                    step(pr, it, None, false).ok_or(singular)?
                }
                None => return Err(singular),
            };
        iterations += 1;
        // Feasible (every row within its tolerance): a step must lower the exact penalty
        // `f + Σ μ_a |g_a|` by Armijo's rule, so that steps that stay feasible cannot wander
        // (the area's curvature, left out of H, can make full steps oscillate with growing
        // amplitude); infeasible: it must not raise the largest scaled residual.
        let feasible = merit <= 1.0;
        let (mut psi, mut descent) = if feasible {
            penalty_model(pr, it, &mut mu, &nu_new, (&ds, &dp))
        } else {
            (0.0, 0.0)
        };
        // Feasible steps that no longer contract swing about the equilibrium: half steps.
        let mut tau = if feasible && !curved && last_step > STALL_RATIO * prev_step {
            0.5
        } else {
            1.0
        };
        let mut halvings = 0;
        loop {
            move_along(pr, it, (&old_s, &old_p), (&ds, &dp), tau);
            let m = merit_of(&it.resid, pr.tols);
            let accepted = if feasible {
                let p = penalty(pr, it, &mu);
                p.is_finite()
                    && p <= psi + ARMIJO * tau * descent.min(0.0) + OBJECTIVE_SLACK * psi.abs()
            } else {
                m <= merit.max(1.0)
            };
            if accepted && !feasible && m > SLOW_REDUCTION * merit {
                // Accepted but slow (a step that overshoots, then one back: plain steps can
                // swing in two-cycles when the neglected curvature is large): shorter steps,
                // while each does better than the last.
                let mut best = (m, tau);
                for _ in 0..MAX_SHORTENINGS {
                    let t = 0.5 * best.1;
                    move_along(pr, it, (&old_s, &old_p), (&ds, &dp), t);
                    let mt = merit_of(&it.resid, pr.tols);
                    if mt >= best.0 {
                        break;
                    }
                    best = (mt, t);
                }
                tau = best.1;
                move_along(pr, it, (&old_s, &old_p), (&ds, &dp), tau);
                merit = best.0;
                break;
            }
            if accepted {
                merit = m;
                break;
            }
            if curved {
                // The curved step made things worse: take the plain one from the old point.
                curved = false;
                it.s.copy_from_slice(&old_s);
                it.phi.copy_from_slice(&old_p);
                it.evaluate(pr);
                (ds, dp, nu_new) = step(pr, it, None, false).ok_or(singular)?;
                if feasible {
                    (psi, descent) = penalty_model(pr, it, &mut mu, &nu_new, (&ds, &dp));
                }
                continue;
            }
            if halvings >= MAX_HALVINGS || !m.is_finite() {
                return Err(WireFailure::NotConverged {
                    iterations,
                    residual: m,
                    unmet: unmet_of(&it.resid, pr.tols, pr.extra, false, pr.perimeter),
                });
            }
            halvings += 1;
            tau *= 0.5;
        }
        prev_step = last_step;
        last_step = step_size(pr, &ds, &dp, tau);
        if curved && feasible && last_step > prev_step {
            plain_only = true;
        }
        nu = Some(nu_new);
    }
    Ok(iterations)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The symmetric indefinite solve returns `m⁻¹ rhs` exactly when `m` has the stated number
    /// of negative eigenvalues.
    #[test]
    fn solve_with_inertia_checks_the_count() {
        let cases: [(&[f64], usize, usize); 3] = [
            // Eigenvalues 3 and −1: positive diagonal, so only the inertia tells.
            (&[1.0, 2.0, 2.0, 1.0], 2, 1),
            (&[4.0, 1.0, 0.5, 1.0, -3.0, 0.2, 0.5, 0.2, 2.0], 3, 1),
            (&[-2.0, 0.3, 0.3, -1.0], 2, 2),
        ];
        for (m, k, negative) in cases {
            let rhs: Vec<f64> = (0..k).map(|a| 1.0 + a as f64).collect();
            for wrong in [negative - 1, negative + 1] {
                assert!(solve_with_inertia(&mut m.to_vec(), rhs.clone(), k, wrong).is_none());
            }
            let x = solve_with_inertia(&mut m.to_vec(), rhs.clone(), k, negative).unwrap();
            for a in 0..k {
                let r: f64 = (0..k).map(|b| m[a * k + b] * x[b]).sum();
                assert!((r - rhs[a]).abs() < 1e-14, "row {a}: {r} vs {}", rhs[a]);
            }
        }
        // Singular.
        assert!(solve_with_inertia(&mut [1.0, 1.0, 1.0, 1.0], vec![1.0, 2.0], 2, 0).is_none());
    }

    /// The tridiagonal factor counts negative pivots (Sylvester) and solves indefinite systems.
    #[test]
    fn tridiagonal_counts_negative_pivots() {
        let (diag, off) = (vec![3.0, -2.0, 4.0, 1.0], vec![1.0, 0.5, -1.5]);
        let t = Tridiagonal::factor(diag.clone(), &off).unwrap();
        // Leading minors 3, −7, −28.75, −13: pivots 3, −7/3, 28.75/7, 13/28.75.
        assert_eq!(t.negative, 1);
        let mut x = vec![1.0, -1.0, 2.0, 0.5];
        let b = x.clone();
        t.solve(&mut x);
        for i in 0..4 {
            let mut r = diag[i] * x[i];
            if i > 0 {
                r += off[i - 1] * x[i - 1];
            }
            if i + 1 < 4 {
                r += off[i] * x[i + 1];
            }
            assert!((r - b[i]).abs() < 1e-13, "row {i}: {r} vs {}", b[i]);
        }
    }

    /// The rows' derivatives agree with central differences.
    #[test]
    fn row_derivatives_match_differences() {
        let n = 7;
        let (lbar, dirs) = crate::closure::test_polygon(n);
        let extra = [
            Constraint::Area { target: 1.0 },
            Constraint::Distance {
                i: 1,
                j: 4,
                target: 1.0,
            },
            Constraint::Distance {
                i: 6,
                j: 2,
                target: 1.0,
            },
        ];
        let (cl, ct) = (vec![1.0; n], vec![1.0; n]);
        let tols = [1.0; 5];
        let pr = Problem {
            lbar: &lbar,
            dirs: &dirs,
            extra: &extra,
            cl: &cl,
            ct: &ct,
            tols: &tols,
            perimeter: 1.0,
            step_tol: 1.0,
            max_iterations: 1,
        };
        let mut it = Iterate::new(n, 5);
        for i in 0..n {
            it.s[i] = 0.03 * (i as f64).sin();
            it.phi[i] = if i > 0 { 0.02 * (i as f64).cos() } else { 0.0 };
        }
        it.evaluate(&pr);
        let ch = chords(&pr, &it).unwrap();
        let h = 1e-6;
        for i in 0..n {
            for a in 0..5 {
                let (ds, dp) = row_terms(&pr, &it, &ch, a, i);
                let mut plus = Iterate::new(n, 5);
                let mut minus = Iterate::new(n, 5);
                for (x, sign) in [(&mut plus, 1.0), (&mut minus, -1.0)] {
                    x.s = it.s.clone();
                    x.phi = it.phi.clone();
                    x.s[i] += sign * h;
                    x.evaluate(&pr);
                }
                let fd = (plus.resid[a] - minus.resid[a]) / (2.0 * h);
                assert!((fd - ds).abs() < 1e-6, "row {a} s_{i}: {ds} vs {fd}");
                if i > 0 {
                    for (x, sign) in [(&mut plus, 1.0), (&mut minus, -1.0)] {
                        x.s = it.s.clone();
                        x.phi = it.phi.clone();
                        x.phi[i] += sign * h;
                        x.evaluate(&pr);
                    }
                    let fd = (plus.resid[a] - minus.resid[a]) / (2.0 * h);
                    assert!((fd - dp).abs() < 1e-6, "row {a} phi_{i}: {dp} vs {fd}");
                }
            }
        }
    }
}
