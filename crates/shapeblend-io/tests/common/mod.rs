//! Helpers shared by the integration tests.
#![allow(dead_code)]

use kurbo::Point;
use shapeblend_io::{Contour, Drawing, FrameData};
use std::path::PathBuf;

/// `tests/data/<rel>`.
pub fn data(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel)
}

/// `tests/data/<rel>` as a string spec.
pub fn spec(rel: &str) -> String {
    data(rel).display().to_string()
}

/// Linear blend of two drawings with the same vertex counts — a stand-in for the core.
pub fn linear_frames(a: &Drawing, b: &Drawing, n: usize) -> Vec<FrameData> {
    (0..n)
        .map(|k| {
            let t = if n > 1 {
                k as f64 / (n - 1) as f64
            } else {
                0.0
            };
            let contours = a
                .contours
                .iter()
                .zip(&b.contours)
                .map(|(ca, cb)| Contour {
                    points: ca
                        .points
                        .iter()
                        .zip(&cb.points)
                        .map(|(p, q)| p.lerp(*q, t))
                        .collect(),
                    closed: ca.closed,
                })
                .collect();
            FrameData { t, contours }
        })
        .collect()
}

/// Frames that move `d`'s contours to the right and shrink them a little.
pub fn moving_frames(d: &Drawing, n: usize) -> Vec<FrameData> {
    (0..n)
        .map(|k| {
            let t = if n > 1 {
                k as f64 / (n - 1) as f64
            } else {
                0.0
            };
            let contours = d
                .contours
                .iter()
                .map(|c| Contour {
                    points: c
                        .points
                        .iter()
                        .map(|p| Point::new(p.x * (1.0 - 0.3 * t) + 4.0 * t, p.y))
                        .collect(),
                    closed: c.closed,
                })
                .collect();
            FrameData { t, contours }
        })
        .collect()
}

/// A fresh temporary folder.
pub fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}
