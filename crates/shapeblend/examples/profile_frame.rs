//! Profiling driver (not committed).
use shapeblend::articulated::timing_limb;
use shapeblend::{Blend, BlendOptions, Ring, Scratch};
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let (limb, pa, pb) = timing_limb(n);
    let a = Ring::new(limb.outline(&pa)).unwrap();
    let b = Ring::new(limb.outline(&pb)).unwrap();
    let blend = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
    let mut s = Scratch::default();
    let mut p = Vec::new();
    let mut acc = 0.0;
    for k in 0..200 {
        blend.at_with(k as f64 / 199.0, &mut s, &mut p).unwrap();
        acc += p[7].x;
    }
    println!("{acc}");
}
