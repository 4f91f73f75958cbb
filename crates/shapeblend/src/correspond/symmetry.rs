//! Mirror symmetry of keys and of their in-betweens, for the judge of the default matching
//! (`select.rs`).
//!
//! Designed drawings are often mirror-symmetric: a person or an animal seen from the front, a
//! bust, a heart, an arrow. When both keys are, a matching that pairs the halves of A with the
//! halves of B gives in-betweens with the same symmetry (uniform arc length does, with the
//! offset that pairs the points on the axes), while one that slides round the outline by part
//! of a limb gives a lopsided in-between that leans, although it may close as well and keep
//! its area as well. So the judge also asks of the in-between at `t = ½` that it keeps a
//! symmetry that both keys have.
//!
//! **Measure.** The mirror error of a ring about a line through its area centroid is the
//! largest distance from the mirror image of a sample of the ring ([`MIRROR_SAMPLES`] points,
//! evenly spaced in arc length) to the ring, over `√|area|`. A shape's mirror axis is one of its
//! two principal axes of area (reflection in the axis leaves the second moments unchanged), so
//! [`mirror_error`] is the smaller of the errors about the two. A shape whose principal axes
//! are not defined (anisotropy below [`AXIS_ANISOTROPY`]: a circle, a square, a star, with
//! mirror axes in several directions) is left out: its in-betweens' symmetry is not asked.

use kurbo::{Line, ParamCurveNearest, Point, Vec2};

use super::ring::arc_samples;

/// Samples of a ring reflected to measure its mirror error.
pub(crate) const MIRROR_SAMPLES: usize = 128;

/// A ring with a mirror error at most this (a fraction of `√|area|`) is mirror-symmetric.
pub(crate) const SYMMETRIC: f64 = 0.01;

/// Rings whose principal axes have a smaller anisotropy, `(λ₁ − λ₂)/(λ₁ + λ₂)`, have no
/// defined mirror axis for [`mirror_error`].
pub(crate) const AXIS_ANISOTROPY: f64 = 0.02;

/// The mirror error of `ring` about the better of its principal axes of area (module docs), or
/// `None` when the ring is flat or has no defined principal axes.
pub(crate) fn mirror_error(ring: &[Point]) -> Option<f64> {
    mirror_error_within(ring, f64::INFINITY)
}

/// Whether `ring` is mirror-symmetric: its [`mirror_error`] is at most [`SYMMETRIC`]. (The
/// error about an axis stops being measured at the first sample beyond the tolerance, so an
/// outline that is not symmetric costs a few samples.)
pub(crate) fn is_symmetric(ring: &[Point]) -> bool {
    mirror_error_within(ring, SYMMETRIC).is_some_and(|e| e <= SYMMETRIC)
}

/// [`mirror_error`], measured about each axis only until a sample exceeds `limit` (the error
/// returned is then above `limit`, not the largest).
fn mirror_error_within(ring: &[Point], limit: f64) -> Option<f64> {
    let m = crate::ring::area_moments(ring)?;
    let (angle, anisotropy) = m.principal_axis();
    if anisotropy < AXIS_ANISOTROPY {
        return None;
    }
    let scale = m.area.abs().sqrt();
    let samples = arc_samples(ring, MIRROR_SAMPLES);
    let about = |direction: Vec2| -> f64 {
        let mut worst = 0.0_f64;
        for &p in &samples {
            worst = worst.max(distance_to(ring, reflect(p, m.centroid, direction)) / scale);
            if worst > limit {
                break;
            }
        }
        worst
    };
    let major = Vec2::from_angle(angle);
    Some(about(major).min(about(major.turn_90())))
}

/// The mirror image of `p` in the line through `centre` with unit `direction`.
fn reflect(p: Point, centre: Point, direction: Vec2) -> Point {
    let v = p - centre;
    let along = direction * v.dot(direction);
    centre + (along * 2.0 - v)
}

/// Distance from `p` to the closed polyline `ring`.
fn distance_to(ring: &[Point], p: Point) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| {
            Line::new(ring[k], ring[(k + 1) % n])
                .nearest(p, 0.0)
                .distance_sq
        })
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn a_mirror_symmetric_outline_has_no_mirror_error() {
        // A house: symmetric about the vertical through its ridge, turned by 0.3 rad.
        let house = pts(&[(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (2.0, 5.0), (0.0, 3.0)]);
        let turn = kurbo::Affine::rotate(0.3);
        let turned: Vec<Point> = house.iter().map(|p| turn * *p).collect();
        for ring in [&house, &turned] {
            let e = mirror_error(ring).expect("a principal axis");
            assert!(e < 1e-9, "{e}");
            assert!(is_symmetric(ring));
        }
    }

    #[test]
    fn a_lopsided_outline_has_a_mirror_error() {
        // The house with its ridge moved a quarter of the way to one side.
        let lopsided = pts(&[(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (3.0, 5.0), (0.0, 3.0)]);
        let e = mirror_error(&lopsided).expect("a principal axis");
        assert!(e > 0.1, "{e}");
        assert!(!is_symmetric(&lopsided));
    }

    #[test]
    fn a_square_has_no_defined_axis() {
        let square = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert_eq!(mirror_error(&square), None);
    }
}
