//! The warning for a key ring that crosses itself.
//!
//! A ring that crosses itself can still be blended (the intrinsic form does not care), but the
//! result is rarely what was meant, so the command line warns. The pairs of non-adjacent edges
//! that cross or touch are counted by the core's
//! [`shapeblend::metrics::self_intersections_capped`] (a grid of mean-edge-length cells, exact
//! predicates). Keys come from untrusted files and a pathological ring (thousands of tiny edges
//! crowded into one cell) would make the count quadratic, so it stops after
//! [`MAX_PAIR_TESTS`] candidate pairs; the warning then says "at least N", or, if no crossing
//! was found before the cap, that the ring was not fully checked.

use kurbo::Point;
use shapeblend::metrics::self_intersections_capped;

/// The end of the warning that names the way out.
pub const SPLIT_HINT: &str = "; --resolve-crossings splits it as its fill rule fills it";

/// The end of the warning instead of [`SPLIT_HINT`] for a contour that already is what its
/// shape's fill rule fills (the split's outlines may touch themselves at a point).
pub const SPLIT_TOUCHES: &str = " (it is the split by its fill rule, which touches itself there)";

/// Most candidate edge pairs the check of one ring may test.
pub const MAX_PAIR_TESTS: u64 = 20_000_000;

/// The warning for a key's contour, if it crosses itself or could not be fully checked;
/// `hint` ends a crossing's warning ([`SPLIT_HINT`], or [`SPLIT_TOUCHES`] for a contour that
/// is already the split by its fill rule).
pub fn warning(name: &str, contour: usize, points: &[Point], hint: &str) -> Option<String> {
    capped_warning(name, contour, points, MAX_PAIR_TESTS, hint)
}

/// Whether the ring `points` crosses itself (some pair found within [`MAX_PAIR_TESTS`]).
pub fn crosses(points: &[Point]) -> bool {
    self_intersections_capped(points, MAX_PAIR_TESTS).count > 0
}

/// [`warning`] with the cap as a parameter. A check cut short before any pair was found says
/// so (the points are those of a validated ring, all finite, so an incomplete count means the
/// cap was reached).
fn capped_warning(
    name: &str,
    contour: usize,
    points: &[Point],
    max_pair_tests: u64,
    hint: &str,
) -> Option<String> {
    let c = self_intersections_capped(points, max_pair_tests);
    let Some((i, j)) = c.first else {
        return (!c.complete).then(|| {
            format!(
                "{name}: contour {contour}: self-intersection check stopped after {max_pair_tests} pair tests; not fully checked"
            )
        });
    };
    let n = points.len();
    Some(format!(
        "{name}: contour {contour} crosses itself (edge {i}–{} meets edge {j}–{}; {}{} such pair(s)); blending anyway, but the in-betweens may cross too{hint}",
        (i + 1) % n,
        (j + 1) % n,
        if c.complete { "" } else { "at least " },
        c.count
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use shapeblend::metrics::self_intersections;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn a_bow_tie_warns_and_a_square_does_not() {
        let bow = [p(0., 0.), p(2., 2.), p(2., 0.), p(0., 2.)];
        let square = [p(0., 0.), p(2., 0.), p(2., 2.), p(0., 2.)];
        assert!(warning("sq", 0, &square, SPLIT_HINT).is_none());
        assert_eq!(
            warning("bow.json", 0, &bow, SPLIT_HINT).as_deref(),
            Some(
                "bow.json: contour 0 crosses itself (edge 0–1 meets edge 2–3; 1 such pair(s)); blending anyway, but the in-betweens may cross too; --resolve-crossings splits it as its fill rule fills it"
            )
        );
        // The last edge wraps round to vertex 0.
        let touch = [p(0., 0.), p(4., 0.), p(4., 4.), p(2., 0.), p(0., 4.)];
        let w = warning("t", 2, &touch, SPLIT_HINT).unwrap_or_default();
        assert!(
            w.contains("contour 2 crosses itself (edge 0–1 meets edge 2–3; 2 such pair(s))"),
            "{w}"
        );
    }

    /// A cap reached before any crossing was found is said, not passed over in silence.
    #[test]
    fn a_check_cut_short_without_a_crossing_says_so() {
        // A regular 100-gon is simple. Adjacent edges share a vertex, hence a grid cell, and each
        // such pair costs a test before it is skipped as adjacent: at least 100 tests, so a cap
        // of 10 stops the check with nothing found.
        let gon: Vec<Point> = (0..100)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 100.0;
                p(a.cos(), a.sin())
            })
            .collect();
        assert!(warning("gon.json", 0, &gon, SPLIT_HINT).is_none());
        assert_eq!(
            capped_warning("gon.json", 1, &gon, 10, SPLIT_HINT).as_deref(),
            Some(
                "gon.json: contour 1: self-intersection check stopped after 10 pair tests; not fully checked"
            )
        );
    }

    /// The warning names the core's first pair and count, on random polygons with touching
    /// and collinear overlaps (a fixed linear congruential generator: the same cases every
    /// run); a cap that bites turns the count into "at least N".
    #[test]
    fn the_warning_reports_the_core_count() {
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64) / ((1u64 << 53) as f64)
        };
        let mut capped = 0;
        for case in 0..300 {
            let n = 4 + case % 20;
            // Integer grid coordinates make touching and collinear overlaps common.
            let pts: Vec<Point> = (0..n)
                .map(|_| p((next() * 8.0).floor(), (next() * 8.0).floor()))
                .collect();
            let core = self_intersections(&pts);
            let w = warning("k", 0, &pts, SPLIT_HINT);
            match core.first {
                None => assert!(w.is_none(), "case {case}"),
                Some((i, j)) => {
                    let w = w.unwrap_or_default();
                    let want = format!(
                        "(edge {i}–{} meets edge {j}–{}; {} such pair(s))",
                        (i + 1) % n,
                        (j + 1) % n,
                        core.count
                    );
                    assert!(w.contains(&want), "case {case}: {w} lacks {want}");
                }
            }
            if let Some(w) = capped_warning("k", 0, &pts, 3, SPLIT_HINT) {
                if w.contains("at least ") {
                    capped += 1;
                }
            }
        }
        assert!(capped > 50, "the small cap should bite often ({capped})");
    }
}
