//! Random search for limbs where the edge tweak over-stretches.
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
    for j in &p.joints {
        if j.abs() > 2.7 {
            return false;
        }
    }
    true
}

fn main() {
    let bws: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut found = 0;
    let mode = std::env::var("MODE").unwrap_or_default();
    for trial in 0..200000 {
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
        if !valid(&limb, &pa) || !valid(&limb, &pb) || !valid(&limb, &pa.lerp(&pb, 0.5)) {
            continue;
        }
        let case = BenchmarkCase {
            name: "rand",
            limb: limb.clone(),
            a: pa.clone(),
            b: pb.clone(),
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
            for &t in &BENCHMARK_TIMES {
                let f = blend.at(t).ok()?;
                e = e.max(case.error(&f.points, t));
                tw = tw.max(f.diagnostics.max_relative_tweak);
            }
            Some((e, tw))
        };
        let Some((ee, tw)) = run(Closure::EdgeTweak, 1.0) else {
            continue;
        };
        if mode == "fold" {
            if tw < 0.9 {
                continue;
            }
        } else if tw < 0.3 {
            continue;
        }
        found += 1;
        let mut line = format!(
            "#{trial} m={m} w={width:.2} cap={cap:?} p={pieces} tweak={tw:.2} edges={ee:.3e}"
        );
        for &bw in &bws {
            match run(Closure::Wire, bw) {
                Some((we, _)) => line += &format!(" w{bw}={we:.3e}"),
                None => line += &format!(" w{bw}=FAIL"),
            }
        }
        println!("{line}\n   segs={:?} a={:?} b={:?}", limb.segments, pa, pb);
        if found > 20 {
            break;
        }
    }
}
