//! The wire with extra rows by Newton's method on the full Hessian, for small rings.
//!
//! The structured solver ([`super::newton`]) leaves the extra rows' curvature out of its
//! step: the area `A = ½ Σ_{j<i} v_j × v_i` couples every pair of edges, so its Hessian is
//! dense, and the block-tridiagonal factor cannot hold it. Where a row's multiplier is large
//! the steps then converge slowly, or swing. For rings of at most [`DENSE_MAX_EDGES`] edges —
//! glyphs flattened at the default tolerance have tens — a dense solve is cheap, and this
//! module takes the exact step: sequential quadratic programming with the Hessian of the
//! Lagrangian `f + Σ_a λ_a g_a`, every row's curvature included.
//!
//! Variables as in [`super::newton`]: length changes `s_i` and direction changes `φ_i`
//! (`φ_0 = 0`; no `φ` when the angles are rigid). With `d_p = ∂v_i/∂x_p` for a variable `p` of
//! edge `i` (`e_i` for `s_i`, `perp(v_i)` for `φ_i`), and `∂²v_i/∂s_i∂φ_i = perp(e_i)`,
//! `∂²v_i/∂φ_i² = −v_i`:
//!
//! * closure `Σ v_i`: gradient `d_p`, curvature only within an edge, `∂²v_i`;
//! * area: gradient `½ w_i × d_p` with `w_i = P_i − Σ_{k>i} v_k`; curvature `½ w_i × ∂²v_i`
//!   within an edge and `½ d_p × d_q` between a variable `p` of edge `j` and `q` of edge `i`,
//!   `j < i`;
//! * distance `|D|`, `D = P_J − P_I = σ Σ_{I'≤k<J'} v_k` (`σ = ±1`, `[I', J')` the edges between):
//!   gradient `σ u·d_p` (`u = D/|D|`) on those edges; curvature `d_pᵀ(I − uuᵀ)d_q / |D|`
//!   between them and `σ u·∂²v_i` within one.
//!
//! Each step solves the KKT system `[H Jᵀ; J 0] (dx, λ) = (−∇f, −g)` by Gaussian elimination
//! with partial pivoting. It is globalised by the exact penalty `f + Σ μ_a |g_a|`
//! (`μ_a ≥ 2|λ_a|`) with Armijo backtracking, from a step shortened so that no edge turns by
//! more than `π/4`; a step that does not descend the penalty is taken again with `H`
//! regularised by a multiple of the objective's Hessian, which is positive definite.
//! Convergence is the wire's: every row within its tolerance and the vertices within
//! `step_tol` of the equilibrium.

use kurbo::Vec2;

use super::newton::{infeasibility, not_converged, penalty, step_size, Iterate, Problem};
use super::wire::{merit_of, remaining, Constraint, WireFailure, MAX_HALVINGS};

/// Largest ring the dense solver takes: `(2n + k)²` numbers and `(2n)³/3` operations a step.
pub const DENSE_MAX_EDGES: usize = 400;

/// Most change of an edge's direction in one step (radians).
const MAX_TURN: f64 = std::f64::consts::FRAC_PI_4;

/// Armijo's constant of the penalty's decrease.
const ARMIJO: f64 = 1e-4;

/// Rounding slack of the penalty's decrease test, relative to the penalty.
const SLACK: f64 = 1e-12;

/// `perp(v) = (−v.y, v.x)`: `v` turned by a quarter turn.
fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// The variables' layout: `s_i` at `i`, `φ_i` (`i ≥ 1`) at `n + i − 1` when the angles bend.
struct Layout {
    n: usize,
    angles: bool,
}

impl Layout {
    fn len(&self) -> usize {
        if self.angles {
            2 * self.n - 1
        } else {
            self.n
        }
    }

    /// The variables of edge `i`: `s_i`, and `φ_i` when it is one.
    fn of_edge(&self, i: usize) -> impl Iterator<Item = (usize, bool)> {
        let phi = (self.angles && i > 0).then_some((self.n + i - 1, true));
        std::iter::once((i, false)).chain(phi)
    }
}

/// `d_p` for the variable of edge `i` (`phi`: its direction, else its length).
fn d(it: &Iterate, i: usize, phi: bool) -> Vec2 {
    if phi {
        perp(it.v[i])
    } else {
        it.e[i]
    }
}

/// `∂²v_i` for the pair of variables of edge `i` (`(phi, phi)`, mixed, or none).
fn dd(it: &Iterate, i: usize, a: bool, b: bool) -> Vec2 {
    match (a, b) {
        (true, true) => -it.v[i],
        (true, false) | (false, true) => perp(it.e[i]),
        (false, false) => Vec2::ZERO,
    }
}

/// The objective `Σ s²/c_L + Σ δ²/c_θ`, its gradient and its Hessian (dense, `m × m`).
fn objective(pr: &Problem<'_>, it: &Iterate, lay: &Layout) -> (f64, Vec<f64>, Vec<f64>) {
    let (n, m) = (lay.n, lay.len());
    let mut f = 0.0;
    let mut g = vec![0.0; m];
    let mut h = vec![0.0; m * m];
    for i in 0..n {
        f += it.s[i] * it.s[i] / pr.cl[i];
        g[i] = 2.0 * it.s[i] / pr.cl[i];
        h[i * m + i] = 2.0 / pr.cl[i];
    }
    if lay.angles {
        // δ_k = φ_k − φ_{k−1} (cyclic, φ_0 = 0): each turn touches at most two variables.
        let var = |k: usize| (k > 0).then(|| n + k - 1);
        for k in 0..n {
            let kappa = 1.0 / pr.ct[k];
            let prev = (k + n - 1) % n;
            let delta = it.phi[k] - it.phi[prev];
            f += delta * delta * kappa;
            let terms = [(var(k), 1.0), (var(prev), -1.0)];
            for &(a, sa) in &terms {
                let Some(a) = a else { continue };
                g[a] += 2.0 * kappa * delta * sa;
                for &(b, sb) in &terms {
                    if let Some(b) = b {
                        h[a * m + b] += 2.0 * kappa * sa * sb;
                    }
                }
            }
        }
    }
    (f, g, h)
}

/// The rows' Jacobian (`k × m`) and the Hessian of `Σ_a λ_a g_a` added into `h`.
fn rows(pr: &Problem<'_>, it: &Iterate, lay: &Layout, lambda: &[f64], h: &mut [f64]) -> Vec<f64> {
    let (n, m) = (lay.n, lay.len());
    let k = 2 + pr.extra.len();
    let mut jac = vec![0.0; k * m];
    let pn = it.p[n].to_vec2();
    // Closure: gradient d_p, curvature ∂²v_i within an edge.
    let lc = Vec2::new(lambda[0], lambda[1]);
    for i in 0..n {
        for (p, a) in lay.of_edge(i) {
            let dp = d(it, i, a);
            jac[p] = dp.x;
            jac[m + p] = dp.y;
            for (q, b) in lay.of_edge(i) {
                h[p * m + q] += lc.dot(dd(it, i, a, b));
            }
        }
    }
    for (r, c) in pr.extra.iter().enumerate() {
        let row = 2 + r;
        let la = lambda[row];
        match *c {
            Constraint::Area { .. } => {
                // w_i = P_i − Σ_{k>i} v_k = 2 P_i + v_i − P_n.
                for i in 0..n {
                    let w = 2.0 * it.p[i].to_vec2() + it.v[i] - pn;
                    for (p, a) in lay.of_edge(i) {
                        jac[row * m + p] = 0.5 * w.cross(d(it, i, a));
                        for (q, b) in lay.of_edge(i) {
                            h[p * m + q] += la * 0.5 * w.cross(dd(it, i, a, b));
                        }
                    }
                }
                // Between edges j < i: ½ d_p × d_q, symmetric.
                for j in 0..n {
                    for i in j + 1..n {
                        for (p, a) in lay.of_edge(j) {
                            for (q, b) in lay.of_edge(i) {
                                let x = la * 0.5 * d(it, j, a).cross(d(it, i, b));
                                h[p * m + q] += x;
                                h[q * m + p] += x;
                            }
                        }
                    }
                }
            }
            Constraint::Distance { i: vi, j: vj, .. } => {
                let dv = it.p[vj] - it.p[vi];
                let len = dv.hypot();
                if len == 0.0 {
                    continue;
                }
                let u = dv / len;
                let (lo, hi, sign) = if vj > vi {
                    (vi, vj, 1.0)
                } else {
                    (vj, vi, -1.0)
                };
                let proj = |x: Vec2, y: Vec2| (x.dot(y) - x.dot(u) * y.dot(u)) / len;
                for e in lo..hi {
                    for (p, a) in lay.of_edge(e) {
                        let dp = d(it, e, a);
                        jac[row * m + p] = sign * u.dot(dp);
                        for (q, b) in lay.of_edge(e) {
                            h[p * m + q] += la * sign * u.dot(dd(it, e, a, b));
                        }
                        for f in lo..hi {
                            for (q, b) in lay.of_edge(f) {
                                h[p * m + q] += la * proj(dp, d(it, f, b));
                            }
                        }
                    }
                }
            }
        }
    }
    jac
}

/// Solve the dense `size × size` system `a x = b` in place by Gaussian elimination with
/// partial pivoting; `false` when a pivot is zero or not finite.
fn solve_dense(a: &mut [f64], b: &mut [f64], size: usize) -> bool {
    for col in 0..size {
        let (piv, big) = (col..size)
            .map(|r| (r, a[r * size + col].abs()))
            .fold((col, -1.0), |x, y| if y.1 > x.1 { y } else { x });
        if !(big > 0.0 && big.is_finite()) {
            return false;
        }
        if piv != col {
            for c in 0..size {
                a.swap(piv * size + c, col * size + c);
            }
            b.swap(piv, col);
        }
        let pivot = a[col * size + col];
        for r in col + 1..size {
            let factor = a[r * size + col] / pivot;
            if factor == 0.0 {
                continue;
            }
            for c in col..size {
                a[r * size + c] -= factor * a[col * size + c];
            }
            b[r] -= factor * b[col];
        }
    }
    for col in (0..size).rev() {
        let mut x = b[col];
        for c in col + 1..size {
            x -= a[col * size + c] * b[c];
        }
        b[col] = x / a[col * size + col];
    }
    b.iter().all(|x| x.is_finite())
}

/// The KKT step from `it` with multipliers `lambda` and `h` regularised by `reg` times the
/// objective's Hessian: `(dx, λ_new, ∇f)`, or `None` when the system is singular.
fn kkt_step(
    pr: &Problem<'_>,
    it: &Iterate,
    lay: &Layout,
    lambda: &[f64],
    reg: f64,
) -> Option<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let m = lay.len();
    let k = 2 + pr.extra.len();
    let (_, grad, hf) = objective(pr, it, lay);
    let mut h: Vec<f64> = hf.iter().map(|x| (1.0 + reg) * x).collect();
    let jac = rows(pr, it, lay, lambda, &mut h);
    let size = m + k;
    let mut a = vec![0.0; size * size];
    let mut b = vec![0.0; size];
    for p in 0..m {
        a[p * size..p * size + m].copy_from_slice(&h[p * m..(p + 1) * m]);
        for r in 0..k {
            a[p * size + m + r] = jac[r * m + p];
            a[(m + r) * size + p] = jac[r * m + p];
        }
        b[p] = -grad[p];
    }
    for r in 0..k {
        b[m + r] = -it.resid[r];
    }
    solve_dense(&mut a, &mut b, size).then(|| {
        let lambda_new = b[m..].to_vec();
        b.truncate(m);
        (b, lambda_new, grad)
    })
}

/// Move `it` to `base + tau·dx` (variables in [`Layout`] order) and evaluate it.
fn apply(
    pr: &Problem<'_>,
    it: &mut Iterate,
    lay: &Layout,
    base: &(Vec<f64>, Vec<f64>),
    dx: &[f64],
    tau: f64,
) {
    let n = lay.n;
    for i in 0..n {
        it.s[i] = base.0[i] + tau * dx[i];
        it.phi[i] = if lay.angles && i > 0 {
            base.1[i] + tau * dx[n + i - 1]
        } else {
            base.1[i]
        };
    }
    it.evaluate(pr);
}

/// Solve from `it` (evaluated, with `2 + extra` rows) by the dense Newton method, counting
/// steps from `first_iteration` up to `pr.max_iterations`. Returns the number of steps.
pub(crate) fn solve(
    pr: &Problem<'_>,
    it: &mut Iterate,
    first_iteration: usize,
) -> Result<usize, WireFailure> {
    let n = pr.lbar.len();
    let lay = Layout {
        n,
        angles: pr.ct.iter().any(|&c| c > 0.0),
    };
    let k = 2 + pr.extra.len();
    let mut lambda = vec![0.0; k];
    let mut mu = vec![0.0_f64; k];
    let mut merit = merit_of(&it.resid, pr.tols);
    let mut iterations = first_iteration;
    let (mut last_step, mut prev_step) = (f64::INFINITY, f64::INFINITY);
    let converged = |merit: f64, iterations: usize, steps: (f64, f64)| {
        merit <= 1.0 && iterations > first_iteration && remaining(steps.0, steps.1) <= pr.step_tol
    };
    while !converged(merit, iterations, (last_step, prev_step)) {
        if iterations >= pr.max_iterations {
            return Err(not_converged(pr, it, iterations, merit, last_step));
        }
        let singular = WireFailure::Singular {
            iteration: iterations,
        };
        iterations += 1;
        let base = (it.s.clone(), it.phi.clone());
        // The exact step; regularised until it descends the penalty.
        let mut reg = 0.0;
        let mut accepted = None;
        for _ in 0..8 {
            let Some((dx, lambda_new, grad)) = kkt_step(pr, it, &lay, &lambda, reg) else {
                reg = if reg == 0.0 { 1e-3 } else { 10.0 * reg };
                continue;
            };
            for (w, l) in mu.iter_mut().zip(&lambda_new) {
                *w = w.max(2.0 * l.abs());
            }
            let psi = penalty(pr, it, &mu);
            let slope: f64 =
                grad.iter().zip(&dx).map(|(g, x)| g * x).sum::<f64>() - infeasibility(it, &mu);
            if slope > SLACK * psi.abs() {
                reg = if reg == 0.0 { 1e-3 } else { 10.0 * reg };
                continue;
            }
            accepted = Some((dx, lambda_new, psi, slope));
            break;
        }
        let (dx, lambda_new, psi, slope) = accepted.ok_or(singular)?;
        // No edge turns by more than MAX_TURN in one step: a Newton step far from the
        // solution would otherwise wind edges round by whole turns.
        let turn = if lay.angles {
            dx[n..].iter().fold(0.0_f64, |a, x| a.max(x.abs()))
        } else {
            0.0
        };
        let mut tau = if turn > MAX_TURN {
            MAX_TURN / turn
        } else {
            1.0
        };
        let mut halvings = 0;
        loop {
            apply(pr, it, &lay, &base, &dx, tau);
            let p = penalty(pr, it, &mu);
            if p.is_finite() && p <= psi + ARMIJO * tau * slope.min(0.0) + SLACK * psi.abs() {
                break;
            }
            if halvings >= MAX_HALVINGS {
                apply(pr, it, &lay, &base, &dx, 0.0);
                return Err(WireFailure::NotConverged {
                    iterations,
                    residual: merit,
                    unmet: super::wire::unmet_of(&it.resid, pr.tols, pr.extra, false, pr.perimeter),
                });
            }
            halvings += 1;
            tau *= 0.5;
        }
        lambda = lambda_new;
        merit = merit_of(&it.resid, pr.tols);
        prev_step = last_step;
        // A bound on how far a vertex moved: Σ|Δs| + (P/2)·Σ|Δδ|.
        let ds: Vec<f64> = (0..n).map(|i| it.s[i] - base.0[i]).collect();
        let dp: Vec<f64> = (0..n).map(|i| it.phi[i] - base.1[i]).collect();
        last_step = step_size(pr, &ds, &dp, 1.0);
    }
    Ok(iterations)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows' gradients and the Lagrangian's curvature against central differences.
    #[test]
    fn derivatives_match_differences() {
        let n = 7;
        let (lbar, dirs) = crate::closure::test_polygon(n);
        let cl: Vec<f64> = (0..n).map(|i| 0.5 + 0.07 * i as f64).collect();
        let ct: Vec<f64> = (0..n).map(|i| 0.3 + 0.05 * i as f64).collect();
        let extra = [
            Constraint::Area { target: 1.0 },
            Constraint::Distance {
                i: 1,
                j: 5,
                target: 1.0,
            },
            Constraint::Distance {
                i: 6,
                j: 2,
                target: 1.0,
            },
        ];
        let tols = vec![1.0; 5];
        let pr = Problem {
            lbar: &lbar,
            dirs: &dirs,
            extra: &extra,
            cl: &cl,
            ct: &ct,
            tols: &tols,
            perimeter: 10.0,
            step_tol: 1e-9,
            max_iterations: 10,
        };
        let lay = Layout { n, angles: true };
        let m = lay.len();
        let lambda = [0.3, -0.7, 1.1, 0.4, -0.9];
        let mut it = Iterate::new(n, 5);
        for i in 0..n {
            it.s[i] = 0.05 * (i as f64 - 3.0);
            it.phi[i] = if i > 0 { 0.02 * (i * i) as f64 } else { 0.0 };
        }
        it.evaluate(&pr);
        let mut h = vec![0.0; m * m];
        let jac = rows(&pr, &it, &lay, &lambda, &mut h);
        let (_, grad, hf) = objective(&pr, &it, &lay);
        // The Lagrangian's gradient at x + ε e_q, by the rows and the objective.
        let lagrangian_grad = |x: &[f64]| -> Vec<f64> {
            let mut t = Iterate::new(n, 5);
            let base = (vec![0.0; n], vec![0.0; n]);
            apply(&pr, &mut t, &lay, &base, x, 1.0);
            let mut scratch = vec![0.0; m * m];
            let j = rows(&pr, &t, &lay, &lambda, &mut scratch);
            let (_, g, _) = objective(&pr, &t, &lay);
            (0..m)
                .map(|p| g[p] + (0..5).map(|r| lambda[r] * j[r * m + p]).sum::<f64>())
                .collect()
        };
        let x0: Vec<f64> = (0..n)
            .map(|i| it.s[i])
            .chain((1..n).map(|i| it.phi[i]))
            .collect();
        let eps = 1e-6;
        // Rows: their values at x ± ε.
        let values = |x: &[f64]| {
            let mut t = Iterate::new(n, 5);
            let base = (vec![0.0; n], vec![0.0; n]);
            apply(&pr, &mut t, &lay, &base, x, 1.0);
            t.resid.clone()
        };
        for q in 0..m {
            let (mut xp, mut xm) = (x0.clone(), x0.clone());
            xp[q] += eps;
            xm[q] -= eps;
            let (vp, vm) = (values(&xp), values(&xm));
            for r in 0..5 {
                let fd = (vp[r] - vm[r]) / (2.0 * eps);
                assert!(
                    (fd - jac[r * m + q]).abs() < 1e-6,
                    "row {r}, var {q}: {fd} vs {}",
                    jac[r * m + q]
                );
            }
            let (gp, gm) = (lagrangian_grad(&xp), lagrangian_grad(&xm));
            for p in 0..m {
                let fd = (gp[p] - gm[p]) / (2.0 * eps);
                let exact = h[p * m + q] + hf[p * m + q];
                assert!((fd - exact).abs() < 1e-5, "H[{p},{q}]: {fd} vs {exact}");
            }
        }
        assert_eq!(grad.len(), m);
    }
}
