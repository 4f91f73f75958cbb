//! Fuzz the blend: arbitrary rings and options must never panic, and a successful frame must
//! be finite.
#![no_main]

use kurbo::Point;
use libfuzzer_sys::fuzz_target;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Method, Ring};

fn f64s(data: &[u8]) -> impl Iterator<Item = f64> + '_ {
    data.chunks_exact(8).map(|c| {
        let mut b = [0u8; 8];
        b.copy_from_slice(c);
        f64::from_le_bytes(b)
    })
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 4 {
        return;
    }
    let (head, rest) = data.split_at(4);
    let n = (head[0] as usize % 12) + 1;
    let options = BlendOptions {
        method: if head[1] & 1 == 0 { Method::Intrinsic } else { Method::Linear },
        anchor: match head[1] >> 1 & 3 {
            0 => Anchor::Centroid,
            1 => Anchor::VertexMean,
            _ => Anchor::Vertex(head[2] as usize % (n + 1)),
        },
        angle_line: match head[1] >> 3 & 3 {
            0 => AngleLine::MeanRotation,
            1 => AngleLine::PrincipalAxis,
            2 => AngleLine::Edge(head[2] as usize % (n + 1)),
            _ => AngleLine::Vertices(head[2] as usize % (n + 1), head[3] as usize % (n + 1)),
        },
        turns: (head[3] as i32 % 5) - 2,
        ..BlendOptions::default()
    };
    let values: Vec<f64> = f64s(rest).collect();
    if values.len() < 4 * n + 1 {
        return;
    }
    let pts = |s: &[f64]| s.chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect::<Vec<_>>();
    let (Ok(a), Ok(b)) = (Ring::new(pts(&values[..2 * n])), Ring::new(pts(&values[2 * n..4 * n]))) else {
        return;
    };
    let Ok(blend) = Blend::new(&a, &b, &options) else {
        return;
    };
    let t = values[4 * n];
    if let Ok(frame) = blend.at(t) {
        // A successful in-between is finite unless the inputs are near overflow; the blend
        // must say so by an error rather than return non-finite points for moderate inputs.
        let size = a.points().iter().chain(b.points()).map(|p| p.x.abs().max(p.y.abs())).fold(0.0, f64::max);
        if size < 1e100 && t.abs() <= 1e3 {
            assert!(frame.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()), "{frame:?}");
        }
    }
});
