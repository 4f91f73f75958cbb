//! Fuzz the blend: arbitrary rings and options must never panic, and a successful frame must
//! be finite.
//!
//! Bits 4–5 of the first byte choose the closure (edge tweak, wire, auto). With its top bit
//! clear, one pair of rings goes through [`Blend`]; with it set, a [`ShapeBlend`] of three
//! contour pairs — a matched pair of rings or of open polylines, a contour that grows, and one
//! that shrinks — goes through the command line's path ([`ShapeBlend::new`], open polylines with their own options).
#![no_main]

use kurbo::Point;
use libfuzzer_sys::fuzz_target;
use shapeblend::{
    Anchor, AngleLine, Blend, BlendOptions, Closure, ContourPair, Method, Outline, Polyline, Ring,
    ShapeBlend,
};

fn f64s(data: &[u8]) -> impl Iterator<Item = f64> + '_ {
    data.chunks_exact(8).map(|c| {
        let mut b = [0u8; 8];
        b.copy_from_slice(c);
        f64::from_le_bytes(b)
    })
}

fn finite(points: &[Point]) -> bool {
    points.iter().all(|p| p.x.is_finite() && p.y.is_finite())
}

fn size(points: &[Point]) -> f64 {
    points
        .iter()
        .map(|p| p.x.abs().max(p.y.abs()))
        .fold(0.0, f64::max)
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 4 {
        return;
    }
    let (head, rest) = data.split_at(4);
    let n = (head[0] as usize % 12) + 1;
    let options = BlendOptions {
        method: if head[1] & 1 == 0 {
            Method::Intrinsic
        } else {
            Method::Linear
        },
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
        closure: match head[0] >> 4 & 3 {
            0 => Closure::EdgeTweak,
            1 => Closure::Wire,
            _ => Closure::Auto,
        },
        ..BlendOptions::default()
    };
    let values: Vec<f64> = f64s(rest).collect();
    if values.len() < 4 * n + 1 {
        return;
    }
    let pts = |s: &[f64]| {
        s.chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect::<Vec<_>>()
    };
    let t = values[4 * n];
    if head[0] & 0x80 != 0 {
        shape(
            &options,
            head[1] & 0x20 != 0,
            pts(&values[..2 * n]),
            pts(&values[2 * n..4 * n]),
            t,
        );
        return;
    }
    let (Ok(a), Ok(b)) = (
        Ring::new(pts(&values[..2 * n])),
        Ring::new(pts(&values[2 * n..4 * n])),
    ) else {
        return;
    };
    let Ok(blend) = Blend::new(&a, &b, &options) else {
        return;
    };
    let size = size(a.points()).max(size(b.points()));
    if let Ok(frame) = blend.at(t) {
        // A successful in-between is finite unless the inputs are near overflow; the blend
        // must say so by an error rather than return non-finite points for moderate inputs.
        if size < 1e100 && t.abs() <= 1e3 {
            assert!(finite(&frame.points), "{frame:?}");
        }
    }
    // A sequence (turned directions, walks that prepare the next frame, re-syncs), written
    // into a slice: no panic, and finite frames for moderate inputs.
    let count = 2 + (head[3] as usize % 40);
    let mut out = vec![Point::ZERO; blend.len()];
    let mut seq = blend.sequence(count);
    while let Some(r) = seq.next_into_slice(&mut out) {
        if r.is_ok() && size < 1e100 {
            assert!(finite(&out), "{count} frames: {out:?}");
        }
    }
});

/// The multi-contour blend: the matched pair (open or closed), plus the first key's contour
/// growing from the origin and the second's shrinking to (1, 1).
fn shape(options: &BlendOptions, open: bool, a: Vec<Point>, b: Vec<Point>, t: f64) {
    let outline = |p: Vec<Point>| -> Option<Outline> {
        if open {
            Polyline::new(p).ok().map(Outline::Open)
        } else {
            Ring::new(p).ok().map(Outline::Closed)
        }
    };
    let (Some(oa), Some(ob)) = (outline(a.clone()), outline(b.clone())) else {
        return;
    };
    let pairs = vec![
        ContourPair::Matched(oa.clone(), ob.clone()),
        ContourPair::Grows {
            to: oa,
            from: Point::ZERO,
        },
        ContourPair::Shrinks {
            from: ob,
            to: Point::new(1.0, 1.0),
        },
    ];
    let open_options = BlendOptions {
        anchor: match options.anchor {
            Anchor::Centroid => Anchor::Vertex(0),
            other => other,
        },
        angle_line: match options.angle_line {
            AngleLine::PrincipalAxis => AngleLine::Edge(0),
            other => other,
        },
        ..options.clone()
    };
    let Ok(blend) = ShapeBlend::new(&pairs, |k| {
        if pairs[k].is_open() {
            open_options.clone()
        } else {
            options.clone()
        }
    }) else {
        return;
    };
    if let Ok(frame) = blend.at(t) {
        assert_eq!(frame.contours.len(), 3);
        let size = size(&a).max(size(&b));
        if size < 1e100 && t.abs() <= 1e3 {
            for c in &frame.contours {
                assert!(finite(&c.points), "{frame:?}");
            }
        }
    }
}
