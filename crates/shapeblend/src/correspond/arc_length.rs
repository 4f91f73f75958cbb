//! Uniform arc-length matching with the best offset ([`super::Strategy::ArcLength`]).
//!
//! The simplest matching of two outlines sends the point at a fraction `u` of A's perimeter
//! to the point at `u + δ` of B's. Only the offset `δ` is searched: both rings are sampled
//! at [`OFFSET_SAMPLES`] points evenly in arc length, *normalised* (area centroid to the
//! origin, scaled by `1/√|area|`, so position and size do not count), and `δ` minimises the
//! sum of squared distances `Σ_k |a_k − b_(k+s)|²` over the shifts `s`, refined between
//! samples by a parabola through the best shift and its neighbours. Rotation is *not* free:
//! keys of one character are drawn upright, and a free rotation would let the offset flip
//! head and feet of a figure whose outline is nearly symmetric.
//!
//! Any matching that follows the proportion of arc length with the right offset already lands
//! near the best peers on real poses; it is also the prior of the turning-angle programme
//! (`turning.rs`), whose starts are searched around it.

use kurbo::{Point, Vec2};

use super::ring::{arc_samples, perimeter};

/// Samples per ring of the offset search.
pub(crate) const OFFSET_SAMPLES: usize = 256;

/// `count` points evenly spaced in arc length from vertex 0, normalised: area centroid at the
/// origin, scaled by `1/√|area|` (by `1/perimeter` if the area is zero).
pub(crate) fn normalized_samples(ring: &[Point], count: usize) -> Vec<Vec2> {
    let per = perimeter(ring);
    let c = crate::ring::area_centroid(ring).to_vec2();
    let area = crate::ring::signed_area(ring).abs();
    let scale = if area > 0.0 && area.is_finite() {
        1.0 / area.sqrt()
    } else if per > 0.0 {
        1.0 / per
    } else {
        1.0
    };
    arc_samples(ring, count)
        .into_iter()
        .map(|p| (p.to_vec2() - c) * scale)
        .collect()
}

/// The best offset `δ` in `[0, 1)` (fraction of B's perimeter that A's vertex 0 goes to) of
/// the normalised samples `a`, `b` (same count), and its misfit per sample.
pub(crate) fn best_offset(a: &[Vec2], b: &[Vec2]) -> (f64, f64) {
    let n = a.len();
    if n == 0 || b.len() != n {
        return (0.0, f64::INFINITY);
    }
    let misfit = |s: usize| -> f64 {
        (0..n)
            .map(|k| (a[k] - b[(k + s) % n]).hypot2())
            .sum::<f64>()
            / n as f64
    };
    let costs: Vec<f64> = (0..n).map(misfit).collect();
    let best = (0..n)
        .min_by(|&x, &y| costs[x].total_cmp(&costs[y]))
        .unwrap_or(0);
    // Parabola through the neighbours: the vertex lies within half a sample of `best`.
    let (l, c, r) = (
        costs[(best + n - 1) % n],
        costs[best],
        costs[(best + 1) % n],
    );
    let den = l - 2.0 * c + r;
    let frac = if den > 0.0 {
        (0.5 * (l - r) / den).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    (
        ((best as f64 + frac) / n as f64).rem_euclid(1.0),
        costs[best],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::correspond::ring::cumulative_arc;

    fn offset_of_rings(a: &[Point], b: &[Point]) -> f64 {
        let (sa, sb) = (
            normalized_samples(a, OFFSET_SAMPLES),
            normalized_samples(b, OFFSET_SAMPLES),
        );
        best_offset(&sa, &sb).0
    }

    fn blob(n: usize, start: f64) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = start + k as f64 / n as f64 * std::f64::consts::TAU;
                let r = 1.0 + 0.4 * (2.0 * t).cos() + 0.2 * (3.0 * t).sin();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    #[test]
    fn the_offset_of_a_restarted_copy_is_found_between_samples() {
        let a = blob(300, 0.0);
        // The same curve, sampled from a quarter turn of its parameter on.
        let b = blob(300, std::f64::consts::FRAC_PI_2);
        let d = offset_of_rings(&a, &b);
        // A's start lies at B's parameter −π/2, i.e. three quarters of B's parameter range;
        // arc fractions differ from parameter fractions a little.
        let cum = cumulative_arc(&b);
        let per = cum[b.len()];
        let expected = cum[225] / per;
        assert!((d - expected).abs() < 0.01, "{d} vs {expected}");
    }

    #[test]
    fn size_and_position_do_not_change_the_offset() {
        let a = blob(200, 0.3);
        let b = blob(170, 1.1);
        let moved: Vec<Point> = b
            .iter()
            .map(|p| Point::new(3.0 * p.x + 40.0, 3.0 * p.y - 7.0))
            .collect();
        assert!((offset_of_rings(&a, &b) - offset_of_rings(&a, &moved)).abs() < 1e-9);
    }
}
