//! How far a matching bends the pieces of an outline: the local rigid misfit.
//!
//! A part that moves as a piece between two poses — an arm that swings up, a head — is
//! matched well when each short stretch of it in the first key goes to a stretch of the
//! second key that is the same piece turned and moved. When the two sides of the arm are
//! matched *out of step*, one side's stretch ends where the other's begins, and a stretch
//! of the first key is sent onto a sheared one. The in-betweens then widen the arm into a
//! wedge, even when they close and keep their area as well as the matching in step does.
//!
//! The misfit measures this with no reference to the blend. The matched rings are sampled at
//! `K` points evenly spaced along the first key's arc length (the second key's points at the
//! same places of the matching: matched edges correspond linearly), and every window of
//! `2H + 1` consecutive samples (about ±4 % of the perimeter) is fitted by a rigid motion, the
//! least-squares rotation of its centred points `a′` onto `b′` (Procrustes). The residual of
//! that fit over the window's own spread,
//!
//! ```text
//! r = (Σ|a′|² + Σ|b′|² − 2·√((Σ a′·b′)² + (Σ a′×b′)²)) / (Σ|a′|² + Σ|b′|²)
//! ```
//!
//! is 0 for a window that moves rigidly and at most 1. The misfit is the mean of `r` over the
//! windows. It is invariant to moving, turning and scaling both keys together, and it does not
//! depend on where the ring starts.

use kurbo::Point;

use super::ring::cumulative_arc;
use crate::ring::rigid_fit_of;

/// Samples along the first key.
const SAMPLES: usize = 200;

/// Samples on either side of a window's centre: windows of 17 samples, 8.5 % of the perimeter.
const HALF_WINDOW: usize = 8;

/// The mean relative residual of rigid fits of short windows of the matched ring `a` onto the
/// same windows of `b` (vertex `i` matched to vertex `i`; module docs). The value is in
/// `[0, 1]`, and infinite when the rings cannot be compared (fewer than three vertices,
/// different counts, no perimeter).
///
/// ```
/// use kurbo::Point;
/// # use shapeblend::correspond::local_misfit;
/// let square = [(0., 0.), (2., 0.), (2., 2.), (0., 2.)].map(|(x, y)| Point::new(x, y));
/// let turned: Vec<Point> = square.iter().map(|p| Point::new(5.0 - p.y, p.x)).collect();
/// assert!(local_misfit(&square, &turned) < 1e-12);
/// ```
pub fn local_misfit(a: &[Point], b: &[Point]) -> f64 {
    let n = a.len();
    if n < 3 || b.len() != n {
        return f64::INFINITY;
    }
    let cum = cumulative_arc(a);
    let total = cum[n];
    if !(total.is_finite() && total > 0.0) {
        return f64::INFINITY;
    }
    // The samples: at arc length u on A's edge e (fraction f), the same fraction of B's edge e.
    let (mut pa, mut pb) = (Vec::with_capacity(SAMPLES), Vec::with_capacity(SAMPLES));
    let mut e = 0;
    for j in 0..SAMPLES {
        let u = total * j as f64 / SAMPLES as f64;
        while e + 1 < n && cum[e + 1] < u {
            e += 1;
        }
        let len = cum[e + 1] - cum[e];
        let f = if len > 0.0 { (u - cum[e]) / len } else { 0.0 };
        pa.push(a[e].lerp(a[(e + 1) % n], f));
        pb.push(b[e].lerp(b[(e + 1) % n], f));
    }
    let mut sum = 0.0;
    for j in 0..SAMPLES {
        let window = (0..=2 * HALF_WINDOW).map(|d| (j + SAMPLES + d - HALF_WINDOW) % SAMPLES);
        let fit = rigid_fit_of(window.map(|i| (pa[i], pb[i])));
        if fit.spread > 0.0 {
            sum += fit.residual / fit.spread;
        }
    }
    sum / SAMPLES as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn star(n: usize) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let th = std::f64::consts::TAU * k as f64 / n as f64;
                let r = 1.0 + 0.3 * (5.0 * th).cos();
                Point::new(r * th.cos(), r * th.sin())
            })
            .collect()
    }

    /// A rigid motion of the whole ring fits every window exactly, and scaling both keys
    /// together changes nothing; a matching shifted along the ring (each piece sent a
    /// little further on) bends the pieces.
    #[test]
    fn rigid_copies_fit_and_shifted_matchings_do_not() {
        let a = star(60);
        let m = kurbo::Affine::translate((3.0, -1.0)) * kurbo::Affine::rotate(2.0);
        let b: Vec<Point> = a.iter().map(|p| m * *p).collect();
        assert!(local_misfit(&a, &b) < 1e-12);
        let (a10, b10): (Vec<Point>, Vec<Point>) = a
            .iter()
            .zip(&b)
            .map(|(p, q)| {
                (
                    (p.to_vec2() * 10.0).to_point(),
                    (q.to_vec2() * 10.0).to_point(),
                )
            })
            .unzip();
        assert!(local_misfit(&a10, &b10) < 1e-12);
        let shifted: Vec<Point> = (0..60).map(|i| b[(i + 3) % 60]).collect();
        let bent = local_misfit(&a, &shifted);
        assert!(bent > 1e-3 && bent <= 1.0, "{bent}");
        // Where the ring starts does not matter.
        let (ra, rb): (Vec<Point>, Vec<Point>) = (0..60)
            .map(|i| (a[(i + 17) % 60], shifted[(i + 17) % 60]))
            .unzip();
        assert!((local_misfit(&ra, &rb) - bent).abs() < 0.05 * bent);
        assert_eq!(local_misfit(&a[..2], &b[..2]), f64::INFINITY);
    }
}
