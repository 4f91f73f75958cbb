//! The wire's Newton–Lagrange solver in direction variables (see [`super::Wire`]).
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
//! system in `φ`, factored once per step (`LDLᵀ`) and solved `k + 1` times — `O(n k)`. When a
//! pivot is not positive (the curvature makes `H` indefinite) the step is taken without the
//! curvature (`H = Q`, the Gauss–Newton step, whose fixed points are the same).

use kurbo::{Point, Vec2};

use super::wire::{
    merit_of, remaining, solve_spd, turn, Constraint, WireFailure, MAX_HALVINGS, PIVOT_TOL,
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

/// Symmetric tridiagonal `LDLᵀ` factor of the `φ` system (unknowns `φ_1 … φ_{n−1}`).
struct Tridiagonal {
    d: Vec<f64>,
    l: Vec<f64>,
}

impl Tridiagonal {
    /// Factor diagonal `diag` and off-diagonal `off` (`off[m]` couples `m` and `m + 1`);
    /// `None` when a pivot is not positive.
    fn factor(mut diag: Vec<f64>, off: &[f64]) -> Option<Tridiagonal> {
        let m = diag.len();
        let mut l = vec![0.0; m];
        for j in 0..m {
            if j > 0 {
                l[j] = off[j - 1] / diag[j - 1];
                diag[j] -= l[j] * off[j - 1];
            }
            let scale =
                if j > 0 { off[j - 1].abs() } else { 0.0 } + off.get(j).map_or(0.0, |o| o.abs());
            if diag[j].is_nan() || diag[j] <= PIVOT_TOL * scale || !diag[j].is_finite() {
                return None;
            }
        }
        Some(Tridiagonal { d: diag, l })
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
/// `nu`, if given) or the `k × k` system is singular.
#[allow(clippy::type_complexity)]
fn step(
    pr: &Problem<'_>,
    it: &Iterate,
    nu: Option<&[f64]>,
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
        Some(Tridiagonal::factor(diag, &off)?)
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
    let nu_new = solve_spd(&mut m, rhs, k)?;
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

/// Bound on how far a vertex moved: `Σ|Δs_i| + (P/2)·Σ|Δδ_i|`.
fn step_size(pr: &Problem<'_>, ds: &[f64], dp: &[f64], tau: f64) -> f64 {
    let n = ds.len();
    let s: f64 = ds.iter().map(|x| x.abs()).sum();
    let d: f64 = (0..n).map(|i| (dp[i] - dp[(i + n - 1) % n]).abs()).sum();
    tau * (s + 0.5 * pr.perimeter * d)
}

/// Iterate from `it` (already evaluated) until converged. Returns the number of steps.
pub(crate) fn solve(
    pr: &Problem<'_>,
    it: &mut Iterate,
    first_iteration: usize,
) -> Result<usize, WireFailure> {
    let n = pr.lbar.len();
    let mut merit = merit_of(&it.resid, pr.tols);
    let mut iterations = first_iteration;
    let mut last_step = f64::INFINITY;
    let mut prev_step = f64::INFINITY;
    let mut nu: Option<Vec<f64>> = None;
    let (mut old_s, mut old_p) = (vec![0.0; n], vec![0.0; n]);
    while !(merit <= 1.0 && (iterations == 0 || remaining(last_step, prev_step) <= pr.step_tol)) {
        if iterations >= pr.max_iterations {
            return Err(WireFailure::NotConverged {
                iterations,
                residual: merit.max(last_step / pr.step_tol),
            });
        }
        let singular = WireFailure::Singular {
            iteration: iterations,
        };
        old_s.copy_from_slice(&it.s);
        old_p.copy_from_slice(&it.phi);
        // With curvature when a multiplier estimate exists, else (or if that fails) without.
        let mut curved = nu.is_some();
        let (mut ds, mut dp, mut nu_new) = match step(pr, it, nu.as_deref()) {
            Some(r) => r,
            None if curved => {
                curved = false;
                step(pr, it, None).ok_or(singular)?
            }
            None => return Err(singular),
        };
        iterations += 1;
        let mut tau = 1.0;
        let mut halvings = 0;
        loop {
            for i in 0..n {
                it.s[i] = old_s[i] + tau * ds[i];
                it.phi[i] = old_p[i] + tau * dp[i];
            }
            it.evaluate(pr);
            let m = merit_of(&it.resid, pr.tols);
            if m <= merit.max(1.0) {
                merit = m;
                break;
            }
            if curved {
                // The curved step made things worse: take the plain one from the old point.
                curved = false;
                it.s.copy_from_slice(&old_s);
                it.phi.copy_from_slice(&old_p);
                it.evaluate(pr);
                (ds, dp, nu_new) = step(pr, it, None).ok_or(singular)?;
                continue;
            }
            if halvings >= MAX_HALVINGS || !m.is_finite() {
                return Err(WireFailure::NotConverged {
                    iterations,
                    residual: m,
                });
            }
            halvings += 1;
            tau *= 0.5;
        }
        prev_step = last_step;
        last_step = step_size(pr, &ds, &dp, tau);
        nu = Some(nu_new);
    }
    Ok(iterations)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows' derivatives agree with central differences.
    #[test]
    fn row_derivatives_match_differences() {
        let n = 7;
        let lbar: Vec<f64> = (0..n).map(|i| 1.0 + 0.1 * i as f64).collect();
        let dirs: Vec<Vec2> = (0..n)
            .map(|i| {
                Vec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64 + 0.05 * i as f64)
            })
            .collect();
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
