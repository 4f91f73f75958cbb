//! The rings of the `correspond` fuzz target's generated mode, shared by
//! `fuzz/fuzz_targets/correspond.rs` and `tests/fuzz_regressions.rs` (which replays its finds).

use kurbo::{Point, Vec2};

/// A wobbly circle of `count` vertices from the first 8 bytes of `g`: centre, size, rotation,
/// two harmonics, jitter of the vertex spacing and the orientation.
pub fn generated_ring(g: &[u8], count: usize) -> Vec<Point> {
    let centre = Vec2::new(g[0] as i8 as f64, g[1] as i8 as f64);
    let size = ((g[2] as f64 - 128.0) / 8.0).exp2();
    let rot = g[3] as f64 / 256.0 * std::f64::consts::TAU;
    let (a2, a3) = (g[4] as i8 as f64 / 300.0, g[5] as i8 as f64 / 300.0);
    let jitter = (g[6] >> 1) as f64 / 128.0;
    let mut state = (g[7] as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) + 1;
    let mut points: Vec<Point> = (0..count)
        .map(|k| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let t = (k as f64 + jitter * u) / count as f64 * std::f64::consts::TAU;
            let r = size * (1.0 + a2 * (2.0 * t).sin() + a3 * (3.0 * t + rot).cos());
            (centre + Vec2::from_angle(t + rot) * r).to_point()
        })
        .collect();
    if g[6] & 1 != 0 {
        points.reverse();
    }
    points
}
