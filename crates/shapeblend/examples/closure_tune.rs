//! Tune threshold and bend weight on random valid limbs (exploration tool).
use shapeblend::articulated::{BenchmarkCase, Cap, Limb, Pose, BENCHMARK_TIMES};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn valid(limb: &Limb, p: &Pose) -> bool {
    let h = 0.5 * limb.width;
    let m = limb.segments.len();
    for k in 0..m {
        let l = if k > 0 {
            (p.joints[k - 1] / 2.0).tan().abs()
        } else {
            0.0
        };
        let r = if k + 1 < m {
            (p.joints[k] / 2.0).tan().abs()
        } else {
            0.0
        };
        if limb.segments[k] - h * (l + r) < 0.05 * limb.segments[k] {
            return false;
        }
    }
    p.joints.iter().all(|j| j.abs() <= 2.7)
}

fn main() {
    let mut rng = Rng(0x2545f4914f6cdd1d);
    let bws = [0.3, 0.5, 1.0, 2.0, 3.0];
    let mut rows = Vec::new();
    for _ in 0..60000 {
        let m = 2 + (rng.f() * 5.0) as usize;
        let segs: Vec<f64> = (0..m).map(|_| 0.3 + 2.0 * rng.f()).collect();
        let width = 0.1 + 1.5 * rng.f();
        let cap = if rng.f() < 0.5 {
            Cap::Flat
        } else {
            Cap::Round(1 + (rng.f() * 5.0) as usize)
        };
        let pieces = 1 + (rng.f() * 3.0) as usize;
        let limb = Limb {
            origin: kurbo::Point::ZERO,
            segments: segs,
            width,
            cap,
            pieces,
        };
        let pa = Pose {
            base: 0.0,
            joints: (0..m - 1).map(|_| (rng.f() - 0.5) * 4.0).collect(),
        };
        let pb = Pose {
            base: (rng.f() - 0.5) * 3.0,
            joints: (0..m - 1).map(|_| (rng.f() - 0.5) * 4.0).collect(),
        };
        if ![0.0, 0.25, 0.5, 0.75, 1.0]
            .iter()
            .all(|&t| valid(&limb, &pa.lerp(&pb, t)))
        {
            continue;
        }
        let case = BenchmarkCase {
            name: "rand",
            limb,
            a: pa,
            b: pb,
        };
        let (Ok(a), Ok(b)) = (Ring::new(case.key_a()), Ring::new(case.key_b())) else {
            continue;
        };
        let run = |closure: Closure, bw: f64| -> Option<(f64, f64)> {
            let blend = Blend::new(
                &a,
                &b,
                &BlendOptions {
                    closure,
                    bend_weight: bw,
                    ..Default::default()
                },
            )
            .ok()?;
            let (mut e, mut tw): (f64, f64) = (0.0, 0.0);
            let n = a.len();
            let len = |p: &[kurbo::Point], i: usize| (p[(i + 1) % n] - p[i]).hypot();
            for &t in &BENCHMARK_TIMES {
                let f = blend.at(t).ok()?;
                e = e.max(case.error(&f.points, t));
                for i in 0..n {
                    let (la, lb, l) = (len(a.points(), i), len(b.points(), i), len(&f.points, i));
                    let lbar = la + t * (lb - la);
                    let over = (l - la.max(lb)).max(la.min(lb) - l).max(0.0) / lbar;
                    tw = tw.max(over);
                }
                if f.diagnostics.non_positive_edges > 0 {
                    tw = tw.max(9.0);
                }
            }
            Some((e, tw))
        };
        let Some((ee, tw)) = run(Closure::EdgeTweak, 1.0) else {
            continue;
        };
        if ee > 0.3 || tw < 0.001 {
            continue;
        } // skip branch failures and easy cases
        let w: Vec<f64> = bws
            .iter()
            .map(|&bw| run(Closure::Wire, bw).map_or(f64::INFINITY, |r| r.0))
            .collect();
        if tw > 0.1 {
            println!(
                "tw={tw:.3} edges={ee:.3e} wire={:?}\n  {:?}",
                w.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>(),
                case
            );
        }
        rows.push((tw, ee, w));
    }
    println!("{} candidate cases with tweak >= 0.25", rows.len());
    for th in [0.001, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3] {
        for (k, bw) in bws.iter().enumerate() {
            let sw: Vec<_> = rows.iter().filter(|r| r.0 > th).collect();
            let lose = sw.iter().filter(|r| r.2[k] > r.1 * 1.0001).count();
            let worst = sw.iter().map(|r| r.2[k] / r.1).fold(0.0, f64::max);
            let win = sw.iter().filter(|r| r.2[k] < r.1 * 0.9).count();
            let gm = (sw.iter().map(|r| (r.2[k] / r.1).ln()).sum::<f64>() / sw.len().max(1) as f64)
                .exp();
            println!("th={th:<5} bw={bw:<4} switched={:<4} lose={lose:<4} win10%={win:<4} worst_ratio={worst:.3e} geomean={gm:.3}", sw.len());
        }
    }
}
