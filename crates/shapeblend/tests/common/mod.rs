//! Helpers shared by the integration tests. Everything here is written from the paper and
//! elementary geometry, not from the code under test.

#![allow(dead_code)]

pub mod limbs;
pub mod rings;

use std::cell::Cell;
use std::f64::consts::{PI, TAU};

use kurbo::{Point, Vec2};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};

/// A bounded, reproducible proptest configuration: 64 cases, a fixed seed (CI runs the same
/// cases every time), no regression files written into the source tree. For a deeper run set
/// `PROPTEST_CASES` (and `PROPTEST_RNG_SEED` for other cases), e.g.
/// `PROPTEST_CASES=5000 PROPTEST_RNG_SEED=7 cargo test -p shapeblend --release`.
pub fn config() -> Config {
    let env = Config::default(); // reads PROPTEST_CASES, PROPTEST_RNG_SEED
    let set = |name: &str| std::env::var_os(name).is_some();
    Config {
        cases: if set("PROPTEST_CASES") { env.cases } else { 64 },
        rng_seed: if set("PROPTEST_RNG_SEED") {
            env.rng_seed
        } else {
            RngSeed::Fixed(0x5ea7_be11)
        },
        failure_persistence: None,
        ..env
    }
}

/// Run `test` on `strategy` with [`config`], panicking with proptest's report on failure.
pub fn check<S: Strategy>(strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S::Value: std::fmt::Debug,
{
    let mut runner = TestRunner::new(config());
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{e}");
    }
}

/// The largest value recorded (for the measurement printouts).
#[derive(Default)]
pub struct Max(Cell<f64>);

impl Max {
    pub fn record(&self, v: f64) -> f64 {
        assert!(!v.is_nan(), "measured a NaN difference");
        if v > self.0.get() {
            self.0.set(v);
        }
        v
    }
    pub fn get(&self) -> f64 {
        self.0.get()
    }
}

pub fn pts(v: &[(f64, f64)]) -> Vec<Point> {
    v.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

/// Shape parameters of a random star-shaped ring: per vertex a jitter of its angle inside its
/// sector and a radius.
pub fn star_params(n: usize) -> impl Strategy<Value = Vec<(f64, f64)>> {
    proptest::collection::vec((0.1f64..0.9, 0.3f64..1.0), n)
}

/// A counter-clockwise star-shaped (hence simple) ring: vertex `i` at angle
/// `2π(i + jitter_i)/n` and radius `r_i` about the origin, then stretched by `stretch` along x,
/// rotated by `rot` and moved to `centre`. The angles increase strictly within one turn, so the
/// ring is simple and counter-clockwise; a linear map keeps that.
pub fn star(params: &[(f64, f64)], stretch: f64, rot: f64, centre: (f64, f64)) -> Vec<Point> {
    let n = params.len() as f64;
    let (s, c) = rot.sin_cos();
    params
        .iter()
        .enumerate()
        .map(|(i, &(j, r))| {
            let a = TAU * (i as f64 + j) / n;
            let (x, y) = (stretch * r * a.cos(), r * a.sin());
            Point::new(centre.0 + c * x - s * y, centre.1 + s * x + c * y)
        })
        .collect()
}

pub fn wrap(a: f64) -> f64 {
    let mut r = a.rem_euclid(TAU);
    if r > PI {
        r -= TAU;
    }
    r
}

pub fn edges(p: &[Point]) -> Vec<Vec2> {
    let n = p.len();
    (0..n).map(|i| p[(i + 1) % n] - p[i]).collect()
}

/// Edge lengths of the closed polygon, including the closing edge `P_{n−1} → P_0`.
pub fn edge_lengths(p: &[Point]) -> Vec<f64> {
    edges(p).iter().map(|e| e.hypot()).collect()
}

pub fn perimeter(p: &[Point]) -> f64 {
    edge_lengths(p).iter().sum()
}

pub fn diameter(p: &[Point]) -> f64 {
    let mut d: f64 = 0.0;
    for a in p {
        for b in p {
            d = d.max((*a - *b).hypot());
        }
    }
    d
}

pub fn max_dist(a: &[Point], b: &[Point]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| (*p - *q).hypot())
        .fold(0.0, f64::max)
}

/// Unwrapped edge directions: `α_0 = atan2(e_0)`, `α_i = α_{i−1} + wrap(atan2 e_i − atan2 e_{i−1})`
/// (eq. 1 and 8).
pub fn unwrapped_directions(p: &[Point]) -> Vec<f64> {
    let raw: Vec<f64> = edges(p).iter().map(|e| e.y.atan2(e.x)).collect();
    let mut out = vec![raw[0]];
    for i in 1..raw.len() {
        let prev = out[i - 1];
        out.push(prev + wrap(raw[i] - raw[i - 1]));
    }
    out
}

/// Turning angle at vertex `i` (from edge `i−1` to edge `i`), wrapped into (−π, π].
pub fn turning_at(p: &[Point], i: usize) -> f64 {
    let e = edges(p);
    let n = e.len();
    let (a, b) = (e[(i + n - 1) % n], e[i]);
    wrap(b.y.atan2(b.x) - a.y.atan2(a.x))
}

/// Area centroid by the shoelace formulas, about the first vertex.
pub fn centroid(p: &[Point]) -> Point {
    let o = p[0];
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let a = p[i] - o;
        let b = p[(i + 1) % p.len()] - o;
        let c = a.x * b.y - a.y * b.x;
        a2 += c;
        cx += (a.x + b.x) * c;
        cy += (a.y + b.y) * c;
    }
    Point::new(o.x + cx / (3.0 * a2), o.y + cy / (3.0 * a2))
}

/// Dense Gaussian elimination with partial pivoting: solves `m x = r`.
pub fn solve_dense(mut m: Vec<Vec<f64>>, mut r: Vec<f64>) -> Vec<f64> {
    let n = r.len();
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .unwrap();
        assert!(m[piv][col] != 0.0, "singular KKT system");
        m.swap(col, piv);
        r.swap(col, piv);
        let pivot = m[col].clone();
        for row in col + 1..n {
            let f = m[row][col] / pivot[col];
            if f != 0.0 {
                for (x, p) in m[row][col..].iter_mut().zip(&pivot[col..]) {
                    *x -= f * p;
                }
                r[row] -= f * r[col];
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s: f64 = m[row][row + 1..]
            .iter()
            .zip(&x[row + 1..])
            .fold(r[row], |s, (a, b)| s - a * b);
        x[row] = s / m[row][row];
    }
    x
}

/// Weights of eq. 7 computed from the key lengths: `w_i = L_ABi²` with
/// `L_ABi = max(|L_Ai − L_Bi|, 10⁻⁴·max_k |L_Ak − L_Bk|)`.
pub fn eq7_weights(la: &[f64], lb: &[f64]) -> Vec<f64> {
    let diffs: Vec<f64> = la.iter().zip(lb).map(|(a, b)| (a - b).abs()).collect();
    let max = diffs.iter().copied().fold(0.0, f64::max);
    assert!(max > 0.0, "eq. 7 needs some length difference");
    diffs.iter().map(|d| d.max(1e-4 * max).powi(2)).collect()
}

/// The tweaked lengths `L̄_i + S_i` minimising `Σ S_i²/w_i` subject to
/// `Σ (L̄_i + S_i)(cos α_i, sin α_i) = 0`, by the full KKT system in the unknowns
/// `(S_0 … S_{n−1}, λ_1, λ_2)`:
///
/// ```text
/// 2 S_i / w_i + λ_1 cos α_i + λ_2 sin α_i = 0          (i = 0 … n−1)
/// Σ S_i cos α_i = −Σ L̄_i cos α_i,   Σ S_i sin α_i = −Σ L̄_i sin α_i
/// ```
pub fn kkt_lengths(lbar: &[f64], alpha: &[f64], w: &[f64]) -> Vec<f64> {
    let n = lbar.len();
    let mut m = vec![vec![0.0; n + 2]; n + 2];
    let mut r = vec![0.0; n + 2];
    for i in 0..n {
        let (s, c) = alpha[i].sin_cos();
        m[i][i] = 2.0 / w[i];
        m[i][n] = c;
        m[i][n + 1] = s;
        m[n][i] = c;
        m[n + 1][i] = s;
        r[n] -= lbar[i] * c;
        r[n + 1] -= lbar[i] * s;
    }
    let x = solve_dense(m, r);
    (0..n).map(|i| lbar[i] + x[i]).collect()
}
