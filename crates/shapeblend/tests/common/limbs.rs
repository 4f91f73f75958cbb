//! Measuring the least-work correspondence on articulated limbs, whose true correspondence is
//! known (vertex `i` of one pose is vertex `i` of the other). Shared by
//! `tests/correspond_limbs.rs` and `examples/limb_correspondence.rs`.
//!
//! Key B is shifted cyclically before matching so the known start is hidden. A vertex `i` of A
//! is *matched* when its partner on B lies within one vertex of B's vertex `i` (between
//! vertices `i − 1` and `i + 1` along B) or within 2% of B's perimeter in arc length from it.
//! The blend error is the worst over [`BENCHMARK_TIMES`] of the largest distance between an
//! output vertex that is an input vertex `i` of A and vertex `i` of the true in-between, after
//! moving both outlines' area centroids to the origin, divided by the skeleton length (as
//! [`BenchmarkCase::error`], which gives the same figure for the true correspondence).

#![allow(dead_code)]

use std::f64::consts::FRAC_PI_2;

use kurbo::Point;
use shapeblend::area_centroid;
use shapeblend::articulated::{
    benchmark_cases, timing_limb, BenchmarkCase, Cap, Limb, Pose, BENCHMARK_TIMES,
};
use shapeblend::correspond::{correspond, CorrespondOptions, Correspondence, Origin};
use shapeblend::{Blend, BlendOptions, Ring};

/// The benchmark cases plus the CLI's demo arm (`shapeblend-cli`'s `demo_arm`, unmirrored)
/// and the timing limb at 230 vertices.
pub fn limb_cases() -> Vec<BenchmarkCase> {
    let mut cases = benchmark_cases();
    cases.push(BenchmarkCase {
        name: "demo-arm",
        limb: Limb {
            cap: Cap::Round(6),
            pieces: 6,
            ..Limb::new(vec![3.0, 2.6], 0.7)
        },
        a: Pose {
            base: 0.0,
            joints: vec![0.0],
        },
        b: Pose {
            base: FRAC_PI_2,
            joints: vec![120f64.to_radians()],
        },
    });
    let (limb, a, b) = timing_limb(230);
    cases.push(BenchmarkCase {
        name: "timing-230",
        limb,
        a,
        b,
    });
    cases
}

/// The measured quality of one correspondence.
#[derive(Clone, Copy, Debug)]
pub struct Quality {
    /// Fraction of A's vertices matched to their true partner (see the module docs).
    pub matched: f64,
    /// Worst blend error with the matched rings.
    pub error: f64,
    /// Worst blend error with the true correspondence.
    pub true_error: f64,
    /// Total work of the correspondence found.
    pub work: f64,
    /// Work of the true correspondence (every vertex pinned to its partner).
    pub true_work: f64,
}

/// Arc position along `ring` (cumulative lengths `cum`) of an output point of origin `o`.
fn arc_of(ring: &[Point], cum: &[f64], o: Origin) -> f64 {
    match o {
        Origin::Vertex(j) => cum[j],
        Origin::OnEdge { from, to, t } => cum[from] + t * ring[from].distance(ring[to]),
    }
}

fn cumulative(ring: &[Point]) -> Vec<f64> {
    let n = ring.len();
    let mut cum = vec![0.0];
    for k in 0..n {
        cum.push(cum[k] + ring[k].distance(ring[(k + 1) % n]));
    }
    cum
}

/// Fraction of A's input vertices whose partner in `c` is within one vertex or 2% of the
/// perimeter of their true partner, when the true partner of A's vertex `i` is input vertex
/// `(i + n − shift) mod n` of `b`.
pub fn matched_fraction(c: &Correspondence, b: &[Point], shift: usize) -> f64 {
    let n = b.len();
    let cum = cumulative(b);
    let per = cum[n];
    let cyc = |d: f64| {
        let d = d.rem_euclid(per);
        d.min(per - d)
    };
    let mut hits = 0;
    let mut total = 0;
    for (oa, ob) in c.origin_a.iter().zip(&c.origin_b) {
        let Origin::Vertex(i) = *oa else { continue };
        total += 1;
        let truth = (i + n - shift % n) % n;
        let s = arc_of(b, &cum, *ob);
        // Within one vertex: inside the arc from vertex truth−1 to truth+1.
        let (prev, next) = (cum[(truth + n - 1) % n], cum[(truth + 1) % n]);
        let ahead = (s - cum[truth]).rem_euclid(per);
        let behind = (cum[truth] - s).rem_euclid(per);
        let near = ahead <= (next - cum[truth]).rem_euclid(per) + 1e-12
            || behind <= (cum[truth] - prev).rem_euclid(per) + 1e-12;
        if near || cyc(s - cum[truth]) <= 0.02 * per {
            hits += 1;
        }
    }
    hits as f64 / total.max(1) as f64
}

/// Worst blend error of the matched rings of `c` against the truth of `case`.
pub fn matched_error(case: &BenchmarkCase, c: &Correspondence, opts: &BlendOptions) -> f64 {
    let (Ok(a), Ok(b)) = (Ring::new(c.a.clone()), Ring::new(c.b.clone())) else {
        return f64::INFINITY;
    };
    let Ok(blend) = Blend::new(&a, &b, opts) else {
        return f64::INFINITY;
    };
    let mut worst: f64 = 0.0;
    for &t in &BENCHMARK_TIMES {
        let Ok(frame) = blend.at(t) else {
            return f64::INFINITY;
        };
        let truth = case.truth(t);
        let (cf, ct) = (area_centroid(&frame.points), area_centroid(&truth));
        for (p, o) in frame.points.iter().zip(&c.origin_a) {
            if let Origin::Vertex(i) = *o {
                worst = worst.max(((*p - cf) - (truth[i] - ct)).hypot());
            }
        }
    }
    worst / case.scale()
}

/// Worst blend error of the true correspondence.
pub fn true_error(case: &BenchmarkCase, opts: &BlendOptions) -> f64 {
    let (Ok(a), Ok(b)) = (Ring::new(case.key_a()), Ring::new(case.key_b())) else {
        return f64::INFINITY;
    };
    let Ok(blend) = Blend::new(&a, &b, opts) else {
        return f64::INFINITY;
    };
    BENCHMARK_TIMES
        .iter()
        .map(|&t| {
            blend
                .at(t)
                .map_or(f64::INFINITY, |f| case.error(&f.points, t))
        })
        .fold(0.0, f64::max)
}

/// Key B of `case` started `shift` vertices later (`shift` taken modulo its count).
pub fn shifted_b(case: &BenchmarkCase, shift: usize) -> Vec<Point> {
    let b = case.key_b();
    let n = b.len();
    (0..n).map(|j| b[(j + shift) % n]).collect()
}

/// Correspondence quality of `case` with B shifted by a third of its vertices.
pub fn measure(case: &BenchmarkCase, opts: &CorrespondOptions) -> Option<Quality> {
    measure_pinned(case, opts, &[])
}

/// As [`measure`], with A's vertices `pinned` pinned to their true partners.
pub fn measure_pinned(
    case: &BenchmarkCase,
    opts: &CorrespondOptions,
    pinned: &[usize],
) -> Option<Quality> {
    let a = case.key_a();
    let shift = a.len() / 3;
    let b = shifted_b(case, shift);
    let n = b.len();
    let with_pins = CorrespondOptions {
        pins: pinned
            .iter()
            .map(|&i| (i, (i + n - shift % n) % n))
            .collect(),
        ..opts.clone()
    };
    let c = correspond(&a, &b, &with_pins).ok()?;
    let pinned = CorrespondOptions {
        pins: (0..a.len()).map(|i| (i, (i + n - shift % n) % n)).collect(),
        ..opts.clone()
    };
    let true_work = correspond(&a, &b, &pinned).map_or(f64::NAN, |t| t.work);
    let blend = BlendOptions::default();
    Some(Quality {
        matched: matched_fraction(&c, &b, shift),
        error: matched_error(case, &c, &blend),
        true_error: true_error(case, &blend),
        work: c.work,
        true_work,
    })
}
