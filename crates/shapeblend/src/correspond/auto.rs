//! Choosing the work model per pair ([`WorkModel::Auto`]).
//!
//! The two models are good on different inputs (`correspond/LIMBS.md`): the notes' linear-blend
//! bending in degrees pins corners to corners on ordinary shapes, the turning-angle bending in
//! radians recovers articulated limbs. Their works are not comparable (different units and
//! measures), so the choice is made on what both are for: the intrinsic in-betweens of the
//! matched rings. A correct correspondence of two poses of a rigid-part limb, or of a similar
//! copy, interpolates lengths and turning angles into polygons that (nearly) close by
//! themselves; a wrong one leaves a closure gap that the closure must then hide by distorting
//! the in-between. The result with the smaller largest gap wins; ties keep the given model.

use kurbo::Point;

use super::ring::perimeter;
use super::{correspond_given, CorrespondError, CorrespondOptions, Correspondence};
use crate::{Blend, BlendOptions, Closure, Ring};

/// How [`correspond`](super::correspond) uses [`CorrespondOptions::work`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum WorkModel {
    /// The work constants as given (the default).
    #[default]
    Given,
    /// Run the search twice, with the given constants and with their articulated variant
    /// ([`WorkParams::limbs_variant`](super::WorkParams::limbs_variant)),
    /// and keep the result whose intrinsic in-betweens close best ([`blend_closure_score`]);
    /// ties keep the given constants. About twice the time of one search. The reported
    /// [`Correspondence::work`] is that of the model kept, so works of different pairs may be
    /// in different models.
    Auto,
}

/// The times at which [`blend_closure_score`] looks at the in-betweens.
pub(super) const SCORE_TIMES: [f64; 3] = [0.25, 0.5, 0.75];

/// How badly the intrinsic in-betweens of two compatible rings fail to close by themselves:
/// the largest closure gap `|Σ L̄_i·(cos α_i, sin α_i)|` at t = 1/4, 1/2 and 3/4, over the mean
/// perimeter of the two rings (0 for a similar copy matched vertex to vertex). Infinite when
/// the rings cannot be blended (fewer than three vertices, a zero-length edge, different counts).
pub fn blend_closure_score(a: &[Point], b: &[Point]) -> f64 {
    let (Ok(ra), Ok(rb)) = (Ring::new(a.to_vec()), Ring::new(b.to_vec())) else {
        return f64::INFINITY;
    };
    // The closure gap of the paper's interpolation (eq. 3–5) is the signal: the rotation
    // field would blend a wrong matching's jumps of direction as shape and hide them.
    let opts = BlendOptions {
        closure: Closure::EdgeTweak,
        rotation_window: 0.0,
        ..BlendOptions::default()
    };
    let Ok(blend) = Blend::new(&ra, &rb, &opts) else {
        return f64::INFINITY;
    };
    let per = 0.5 * (perimeter(a) + perimeter(b));
    if !(per.is_finite() && per > 0.0) {
        return f64::INFINITY;
    }
    let worst = largest_gap(&blend, per);
    if worst.is_finite() {
        worst
    } else {
        f64::INFINITY
    }
}

/// The largest closure gap `|Σ L̄_i·(cos α_i, sin α_i)|` of `blend` at [`SCORE_TIMES`], over
/// `per`.
pub(super) fn largest_gap(blend: &Blend, per: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for t in SCORE_TIMES {
        let (l, d) = (
            blend.interpolated_lengths(t),
            blend.interpolated_directions(t),
        );
        let (x, y) = l.iter().zip(&d).fold((0.0, 0.0), |(x, y), (l, d)| {
            (x + l * d.cos(), y + l * d.sin())
        });
        worst = worst.max(x.hypot(y) / per);
    }
    worst
}

/// [`WorkModel::Auto`].
pub(super) fn correspond_auto(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    let given = correspond_given(a, b, opts)?;
    let variant = opts.work.limbs_variant();
    if variant == opts.work {
        return Ok(given);
    }
    let other = CorrespondOptions {
        work: variant,
        ..opts.clone()
    };
    let Ok(limbs) = correspond_given(a, b, &other) else {
        return Ok(given);
    };
    let (s, l) = (
        blend_closure_score(&given.a, &given.b),
        blend_closure_score(&limbs.a, &limbs.b),
    );
    Ok(if prefers(l, s) { limbs } else { given })
}

/// Whether a score `l` beats `s` by more than rounding.
fn prefers(l: f64, s: f64) -> bool {
    l < s - 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::correspond::correspond;

    fn ring(n: usize) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = (k as f64 + 0.4 * (k as f64).sin()) / n as f64 * std::f64::consts::TAU;
                let r = 1.0 + 0.3 * (3.0 * t).sin() + 0.2 * (2.0 * t + 0.4).cos();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    #[test]
    fn a_similar_copy_matched_vertex_to_vertex_closes_exactly() {
        let a = ring(40);
        let m = kurbo::Affine::rotate(0.7) * kurbo::Affine::scale(2.5);
        let b: Vec<Point> = a.iter().map(|p| m * *p).collect();
        assert!(blend_closure_score(&a, &b) < 1e-12);
        // Shifted by a few vertices the lengths and angles no longer agree: the polygon of
        // interpolated edges opens.
        let shifted: Vec<Point> = (0..40).map(|k| b[(k + 5) % 40]).collect();
        let score = blend_closure_score(&a, &shifted);
        assert!(score > 1e-3, "{score}");
    }

    #[test]
    fn rings_that_cannot_be_blended_score_infinity() {
        let a = ring(10);
        let mut b = ring(10);
        b[3] = b[2];
        assert_eq!(blend_closure_score(&a, &b), f64::INFINITY);
        assert_eq!(blend_closure_score(&a, &ring(11)), f64::INFINITY);
    }

    #[test]
    fn auto_with_the_articulated_constants_is_one_run_of_them() {
        let (a, b) = (ring(30), ring(37));
        let limbs = CorrespondOptions {
            work: crate::correspond::WorkParams::default().limbs_variant(),
            ..CorrespondOptions::least_work()
        };
        let auto = CorrespondOptions {
            model: WorkModel::Auto,
            ..limbs.clone()
        };
        assert_eq!(correspond(&a, &b, &auto), correspond(&a, &b, &limbs));
    }

    #[test]
    fn prefers_needs_a_real_improvement() {
        assert!(!prefers(0.0, 0.0));
        assert!(!prefers(1e-13, 1e-12));
        assert!(prefers(0.01, 0.02));
        assert!(!prefers(f64::INFINITY, f64::INFINITY));
        assert!(!prefers(f64::NAN, 0.1));
        assert!(prefers(0.1, f64::INFINITY));
    }
}
