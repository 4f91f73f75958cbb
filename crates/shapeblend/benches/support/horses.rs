//! The correspondence benchmark's workload, shared by `benches/correspond.rs` and
//! `examples/correspond_timing.rs`: MPEG-7 horse silhouettes resampled by arc length.

use kurbo::Point;

/// Contour 0 of a silhouette file in `tests/data`.
pub fn silhouette(name: &str) -> Vec<Point> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("test data");
    let json: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    json["contours"][0]
        .as_array()
        .expect("contour")
        .iter()
        .map(|p| Point::new(p[0].as_f64().unwrap_or(0.0), p[1].as_f64().unwrap_or(0.0)))
        .collect()
}

/// `n` points along the ring, evenly spaced in arc length but jittered by up to a third of a
/// spacing (so the vertices of the two keys never line up by construction).
pub fn resample(ring: &[Point], n: usize, seed: u64) -> Vec<Point> {
    let m = ring.len();
    let mut cum = vec![0.0];
    for k in 0..m {
        let l = ring[k].distance(ring[(k + 1) % m]);
        cum.push(cum[k] + l);
    }
    let per = cum[m];
    let mut state = seed;
    (0..n)
        .map(|k| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let jitter = ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) / 1.5;
            let s = (k as f64 + jitter) / n as f64 * per;
            let s = s.rem_euclid(per);
            let e = cum.partition_point(|&c| c <= s).clamp(1, m) - 1;
            let t = (s - cum[e]) / (cum[e + 1] - cum[e]).max(f64::MIN_POSITIVE);
            ring[e].lerp(ring[(e + 1) % m], t)
        })
        .collect()
}
