//! Rings shared by the correspondence tests and `examples/auto_work.rs` (which measures the
//! same sets): random star-shaped rings, resampled similar copies, the data folder.

#![allow(dead_code)]

use kurbo::{Affine, BezPath, PathEl, Point};

/// A file of the crate's test data (`tests/data`).
pub fn data_path(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The largest subpath of an MDI icon, flattened.
pub fn icon_outer(name: &str) -> Vec<Point> {
    icon_outer_within(name, 0.02)
}

/// The largest subpath (by area) of an MDI icon, flattened to within `tolerance`.
pub fn icon_outer_within(name: &str, tolerance: f64) -> Vec<Point> {
    icon_contours_within(name, tolerance)
        .into_iter()
        .max_by(|a, b| shoelace(a).abs().total_cmp(&shoelace(b).abs()))
        .expect("a subpath")
}

/// Every subpath of an MDI icon, flattened to within 0.02 of its 24-unit square.
pub fn icon_contours(name: &str) -> Vec<Vec<Point>> {
    icon_contours_within(name, 0.02)
}

/// Every subpath of an MDI icon, flattened to within `tolerance`.
pub fn icon_contours_within(name: &str, tolerance: f64) -> Vec<Vec<Point>> {
    let text = std::fs::read_to_string(data_path(name)).expect("test data file");
    let d = text.split(" d=\"").nth(1).and_then(|s| s.split('"').next());
    let path = BezPath::from_svg(d.expect("a path")).expect("valid path data");
    let mut rings: Vec<Vec<Point>> = Vec::new();
    kurbo::flatten(&path, tolerance, |el| match el {
        PathEl::MoveTo(p) => rings.push(vec![p]),
        PathEl::LineTo(p) => {
            if let Some(r) = rings.last_mut() {
                if r.last() != Some(&p) {
                    r.push(p);
                }
            }
        }
        _ => {}
    });
    for r in &mut rings {
        if r.len() > 1 && r.first() == r.last() {
            r.pop();
        }
    }
    rings
}

/// The signed area of a ring by the shoelace formula.
fn shoelace(p: &[Point]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i].to_vec2().cross(p[(i + 1) % n].to_vec2()))
        .sum::<f64>()
        / 2.0
}

/// The first contour of a silhouette JSON file at `path`.
pub fn silhouette_at(path: &str) -> Vec<Point> {
    let text = std::fs::read_to_string(path).expect("test data file");
    let json: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    json["contours"][0]
        .as_array()
        .expect("a contour")
        .iter()
        .map(|p| Point::new(p[0].as_f64().expect("x"), p[1].as_f64().expect("y")))
        .collect()
}

/// The first contour of the silhouette `name` of the test data.
pub fn silhouette(name: &str) -> Vec<Point> {
    silhouette_at(&data_path(name))
}

/// The perimeter of a closed ring.
pub fn perimeter(ring: &[Point]) -> f64 {
    (0..ring.len())
        .map(|k| ring[k].distance(ring[(k + 1) % ring.len()]))
        .sum()
}

/// A random star-shaped ring: smooth random radius function plus noise, jittered angles.
pub fn random_ring(n: usize, seed: u64) -> Vec<Point> {
    let mut state = seed.wrapping_mul(0x9E3779B97F4A7C15) ^ 0x5DEECE66D;
    let mut rnd = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let harmonics: Vec<(f64, f64)> = (0..5)
        .map(|_| (0.25 * rnd(), std::f64::consts::TAU * rnd()))
        .collect();
    (0..n)
        .map(|k| {
            let t = (k as f64 + 0.5 * rnd()) / n as f64 * std::f64::consts::TAU;
            let mut r = 1.0 + 0.03 * rnd();
            for (h, (amp, phase)) in harmonics.iter().enumerate() {
                r += amp * ((h as f64 + 2.0) * t + phase).sin() / (h as f64 + 1.0);
            }
            Point::new(r * t.cos(), r * t.sin())
        })
        .collect()
}

/// `ring` resampled (an extra point on every third edge, at a varying parameter), cyclically
/// shifted by `shift`, traversed backwards, then moved by `similarity`.
pub fn transformed_copy(ring: &[Point], shift: usize, similarity: Affine) -> Vec<Point> {
    let n = ring.len();
    let mut resampled = Vec::new();
    for k in 0..n {
        resampled.push(ring[k]);
        if k % 3 == 0 {
            let t = 0.3 + 0.4 * ((k * 7) % 10) as f64 / 10.0;
            resampled.push(ring[k].lerp(ring[(k + 1) % n], t));
        }
    }
    let len = resampled.len();
    let mut out: Vec<Point> = (0..len)
        .map(|k| similarity * resampled[(k + shift) % len])
        .collect();
    out.reverse();
    out
}

/// Two rings to be matched.
pub type RingPair = (Vec<Point>, Vec<Point>);

/// The test set of the agreement figure in BENCHMARKS.md: 50 pairs of unrelated random rings of
/// 100–250 vertices (large enough that the fast search really is the banded one), and real pairs.
pub fn agreement_set() -> (Vec<RingPair>, Vec<RingPair>) {
    let random = (0..50u64)
        .map(|k| {
            let m = 100 + (k as usize * 37) % 151;
            let n = 100 + (k as usize * 71 + 13) % 151;
            (random_ring(m, 1000 + k), random_ring(n, 2000 + k))
        })
        .collect();
    let real = [
        ("horse-01.json", "horse-02.json"),
        ("horse-02.json", "horse-03.json"),
        ("horse-03.json", "horse-04.json"),
        ("horse-01.json", "horse-04.json"),
        ("figure-01.json", "figure-02.json"),
        ("figure-03.json", "figure-05.json"),
    ]
    .iter()
    .map(|(x, y)| (silhouette(x), silhouette(y)))
    .collect();
    (random, real)
}
