//! The edge tweak (section 2.1, eq. 6–17) against an independent solution of the same
//! constrained least-squares problem, and a small case worked by hand.
//!
//! `cargo test -p shapeblend --test edge_tweak -- --nocapture` prints the largest differences.

mod common;

use std::f64::consts::PI;

use common::*;
use kurbo::{Point, Vec2};
use proptest::prelude::*;
use shapeblend::{Blend, BlendOptions, Closure, EdgeTweak, Ring};

/// Random small pairs of compatible keys (3 to 7 vertices) and a blend parameter.
fn small_pair() -> impl Strategy<Value = (Vec<Point>, Vec<Point>, f64)> {
    (3usize..=7).prop_flat_map(|n| {
        (
            star_params(n),
            star_params(n),
            (1.0f64..2.5, -PI..PI, 1.0f64..2.5, -PI..PI),
            0.3f64..3.0,
            0.0f64..1.0,
        )
            .prop_map(|(pa, pb, (sa, ra, sb, rb), scale, t)| {
                let b = star(&pb, sb, rb, (1.0, -2.0))
                    .into_iter()
                    .map(|p| (p.to_vec2() * scale).to_point())
                    .collect();
                (star(&pa, sa, ra, (0.0, 0.0)), b, t)
            })
    })
}

/// Minimise `Σ S_i²/w_i` subject to `Σ (L̄_i + S_i)(cos α_i, sin α_i) = 0` with the full
/// (n + 2)-unknown KKT system and dense elimination (see `common::kkt_lengths`); weights from
/// eq. 7 computed here; compare with `EdgeTweak::close` and with the edge lengths of the frame
/// `Blend::at` returns.
#[test]
fn edge_tweak_matches_an_independent_kkt_solution() {
    let (worst_w, worst_close, worst_frame) = (Max::default(), Max::default(), Max::default());
    check(small_pair(), |(a, b, t)| {
        let (la, lb) = (edge_lengths(&a), edge_lengths(&b));
        let w = eq7_weights(&la, &lb);
        // Directions of the in-between, from each key's own unwrapped directions (eq. 8):
        // α_i(t) = (1 − t) α_Ai + t α_Bi. A common rotation of every α_i (whatever 2π branch
        // the second key is taken on) does not change the tweaked lengths, so no branch
        // convention of the code under test enters here.
        let (da, db) = (unwrapped_directions(&a), unwrapped_directions(&b));
        let alpha: Vec<f64> = da.iter().zip(&db).map(|(x, y)| x + t * (y - x)).collect();
        let lbar: Vec<f64> = la.iter().zip(&lb).map(|(x, y)| x + t * (y - x)).collect();
        let want = kkt_lengths(&lbar, &alpha, &w);
        let per: f64 = lbar.iter().sum();

        // The weights of eq. 7.
        let tweak = EdgeTweak::new(&la, &lb);
        for (got, w) in tweak.weights().iter().zip(&w) {
            let rel = worst_w.record((got - w).abs() / w);
            prop_assert!(rel <= 1e-12, "weight {got} vs {w}");
        }

        // EdgeTweak::close on the same L̄ and directions.
        let dirs: Vec<Vec2> = alpha.iter().map(|a| Vec2::new(a.cos(), a.sin())).collect();
        let mut got = vec![0.0; lbar.len()];
        let report = tweak.close(&lbar, &dirs, &mut got).unwrap();
        for (g, k) in got.iter().zip(&want) {
            let rel = worst_close.record((g - k).abs() / per);
            prop_assert!(rel <= 1e-10, "close: {g} vs KKT {k}: {rel:e}");
        }
        let gap = lbar
            .iter()
            .zip(&dirs)
            .fold(Vec2::ZERO, |s, (l, d)| s + *l * *d);
        prop_assert!((report.gap - gap).hypot() <= 1e-12 * per);
        let max_rel = lbar
            .iter()
            .zip(&want)
            .map(|(l, k)| (k - l).abs() / l)
            .fold(0.0, f64::max);
        prop_assert!((report.max_relative - max_rel).abs() <= 1e-8 * max_rel.max(1.0));
        prop_assert_eq!(
            report.non_positive,
            want.iter().filter(|l| **l <= 0.0).count()
        );

        // The frame from Blend::at with the edge tweak (auto may keep the area with the wire
        // for such random keys): its edge lengths (closing edge included) are |L_i|.
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            ..BlendOptions::default()
        };
        let blend = Blend::new(
            &Ring::new(a.clone()).unwrap(),
            &Ring::new(b.clone()).unwrap(),
            &options,
        )
        .unwrap();
        prop_assert_eq!(blend.branch_moves(), 0);
        let frame = blend.at(t).unwrap();
        for (g, k) in edge_lengths(&frame.points).iter().zip(&want) {
            let rel = worst_frame.record((g - k.abs()).abs() / per);
            prop_assert!(rel <= 1e-10, "frame edge {g} vs KKT {k}: {rel:e}");
        }
        prop_assert_eq!(frame.diagnostics.non_positive_edges, report.non_positive);
        Ok(())
    });
    println!(
        "edge tweak vs KKT: weights {:.3e} (relative), EdgeTweak::close {:.3e}, \
         Blend::at edge lengths {:.3e} (/ Σ L̄)",
        worst_w.get(),
        worst_close.get(),
        worst_frame.get()
    );
}

/// A case worked by hand.
///
/// Keys (both counter-clockwise):
///
/// ```text
/// A = (0,0), (2,0), (0,2)      B = (0,0), (2,0), (2,2)
/// ```
///
/// Edges of A: e0 = (2,0), e1 = (−2,2), e2 = (0,−2), so L_A = [2, 2√2, 2] and the unwrapped
/// directions (eq. 8) are α_A = [0, 3π/4, 3π/2] (turning π/2, 3π/4, 3π/4: total 2π).
/// Edges of B: e0 = (2,0), e1 = (0,2), e2 = (−2,−2), so L_B = [2, 2, 2√2] and
/// α_B = [0, π/2, 5π/4] (turning 3π/4, π/2, 3π/4).
///
/// At t = 1/2:
/// * α = [0, 5π/8, 11π/8]. With s = sin(π/8), c = cos(π/8):
///   5π/8 = π/2 + π/8 gives (cos, sin) = (−s, c); 11π/8 = 3π/2 − π/8 gives (−s, −c).
/// * L̄ = [2, 1 + √2, 1 + √2] (eq. 5).
/// * |L_A − L_B| = [0, 2√2 − 2, 2√2 − 2], so L_tol = 10⁻⁴(2√2 − 2) and (eq. 7)
///   L_AB = [10⁻⁴ d, d, d] with d = 2√2 − 2: edge 0, the same length in both keys, is
///   10⁸ times stiffer than the others.
/// * Gap before the tweak: 2·(1, 0) + (1 + √2)·[(−s, c) + (−s, −c)] = (2 − 2(1 + √2)s, 0)
///   ≈ (0.152241, 0): the y parts cancel.
/// * The problem is symmetric under y ↦ −y (it swaps edges 1 and 2, fixes edge 0 and the gap),
///   so λ₂ = 0 and, by eq. 17, S_1 = S_2 = S = −½d²λ₁(−s) and S_0 = −½(10⁻⁴d)²λ₁, i.e.
///   S_0 = −k·S with k = 10⁻⁸/s.
/// * The x closure equation: (2 + S_0) + 2(1 + √2 + S)(−s) = 0, i.e. S_0 − 2sS = −g with
///   g = 2 − 2(1 + √2)s. Hence S = g / (2s + k).
/// * Neglecting k (edge 0 rigid): S = g/(2s) = 1/s − (1 + √2), so L_1 = L_2 = L̄_1 + S = 1/s
///   = 1/sin(π/8) ≈ 2.6131259, and L_0 = 2.
///   (Check: 2 + 2·(1/s)·(−s) = 0 — the walked triangle closes.) Exactly, L_0 = 2 − kS
///   differs from 2 by about 5·10⁻⁹.
#[test]
fn worked_triangle() {
    let a = pts(&[(0., 0.), (2., 0.), (0., 2.)]);
    let b = pts(&[(0., 0.), (2., 0.), (2., 2.)]);
    let (s, c) = (PI / 8.0).sin_cos();
    let r2 = 2f64.sqrt();

    // The intermediate quantities, against the formulas above.
    let alpha: Vec<f64> = unwrapped_directions(&a)
        .iter()
        .zip(unwrapped_directions(&b))
        .map(|(x, y)| 0.5 * (x + y))
        .collect();
    for (got, want) in alpha.iter().zip([0.0, 5.0 * PI / 8.0, 11.0 * PI / 8.0]) {
        assert!((got - want).abs() < 1e-15);
    }
    assert!(
        ((5.0 * PI / 8.0).cos() + s).abs() < 1e-15 && ((5.0 * PI / 8.0).sin() - c).abs() < 1e-15
    );
    let (la, lb) = (edge_lengths(&a), edge_lengths(&b));
    let d = 2.0 * r2 - 2.0;
    let w = eq7_weights(&la, &lb);
    assert!((w[0] - (1e-4 * d).powi(2)).abs() < 1e-20);
    assert!((w[1] - d * d).abs() < 1e-15 && (w[2] - d * d).abs() < 1e-15);

    let g = 2.0 - 2.0 * (1.0 + r2) * s;
    assert!((g - 0.152_240_934_977_427).abs() < 1e-12);
    let k = 1e-8 / s;
    let big_s = g / (2.0 * s + k);
    let exact = [2.0 - k * big_s, 1.0 + r2 + big_s, 1.0 + r2 + big_s];
    // The hand value, to the precision the rigid-edge approximation allows.
    assert!((1.0 / s - 2.613_125_929_752_753).abs() < 1e-12);
    for (l, approx) in exact.iter().zip([2.0, 1.0 / s, 1.0 / s]) {
        assert!((l - approx).abs() < 1e-7);
    }

    // The in-between from the library: edge lengths (closing edge included).
    let blend = Blend::new(
        &Ring::new(a).unwrap(),
        &Ring::new(b).unwrap(),
        &BlendOptions::default(),
    )
    .unwrap();
    let frame = blend.at(0.5).unwrap();
    let got = edge_lengths(&frame.points);
    println!("worked triangle at t = 1/2: edge lengths {got:?}; hand {exact:?}");
    for (l, approx) in got.iter().zip([2.0, 1.0 / s, 1.0 / s]) {
        assert!((l - approx).abs() < 1e-6, "{got:?}");
    }
    for (l, e) in got.iter().zip(&exact) {
        assert!((l - e).abs() < 1e-12, "{got:?} vs {exact:?}");
    }
    // Diagnostics: the gap before the tweak is g, the largest relative tweak S / (1 + √2).
    assert!((frame.diagnostics.closure_gap - g).abs() < 1e-12);
    assert!((frame.diagnostics.max_relative_tweak - big_s.abs() / (1.0 + r2)).abs() < 1e-12);
    assert_eq!(frame.diagnostics.warning(), None);
    // The tip angles: the in-between is isosceles with turning 5π/8, 5π/8, 3π/4.
    for (i, want) in [5.0 * PI / 8.0, 5.0 * PI / 8.0, 0.75 * PI]
        .iter()
        .enumerate()
    {
        assert!((turning_at(&frame.points, i) - want).abs() < 1e-9);
    }
}

/// Rigid keys (all |L_A − L_B| zero): eq. 7 has no scale and all weights are equal; a frame
/// that needs no tweak gets none.
#[test]
fn rigid_keys_need_no_tweak() {
    let a = pts(&[(0., 0.), (3., 0.), (3., 1.), (0., 2.)]);
    let b: Vec<Point> = a.iter().map(|p| Point::new(-p.y + 5.0, p.x)).collect();
    let tweak = EdgeTweak::new(&edge_lengths(&a), &edge_lengths(&b));
    assert!(tweak.weights().iter().all(|&w| w == tweak.weights()[0]));
    let blend = Blend::new(
        &Ring::new(a).unwrap(),
        &Ring::new(b).unwrap(),
        &BlendOptions::default(),
    )
    .unwrap();
    for f in blend.frames(11) {
        let f = f.unwrap();
        assert!(f.diagnostics.closure_gap < 1e-14 && f.diagnostics.max_relative_tweak < 1e-14);
    }
}
