//! Self-intersection of a key's rings: which non-adjacent edges cross or touch.
//!
//! A ring that crosses itself can still be blended (the intrinsic form does not care), but the
//! result is rarely what was meant, so the command line warns. The check is a sweep over the
//! edges sorted by their leftmost x: each edge is tested only against the edges whose x-range
//! overlaps its own, which is near-linear for ordinary outlines. Pathological rings (thousands
//! of edges all spanning the same x-range) are cut off after [`MAX_PAIR_TESTS`] tests, and the
//! count is then a lower bound.
//!
//! The core's `shapeblend::metrics::self_intersections` (written at the same time, for
//! in-betweens) decides pairs exactly, but its grid of mean-edge-length cells has no bound on
//! the work: a key with thousands of tiny edges in one cell and one long edge gives a quadratic
//! candidate list. Keys come from untrusted files, so the command line keeps this capped sweep;
//! both find the same pairs on ordinary rings (see the tests).

use kurbo::Point;

/// Most edge-pair tests one ring may cost.
pub const MAX_PAIR_TESTS: u64 = 20_000_000;

/// What the check found in one ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Crossings {
    /// Pairs of non-adjacent edges that cross or touch.
    pub count: usize,
    /// The first such pair found (edge `i` runs from vertex `i` to vertex `i + 1`).
    pub first: Option<(usize, usize)>,
    /// `false` when the check stopped at [`MAX_PAIR_TESTS`] (so `count` is a lower bound).
    pub complete: bool,
}

fn orient(a: Point, b: Point, c: Point) -> f64 {
    (b - a).cross(c - a)
}

fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// Whether segments `p1 p2` and `q1 q2` share a point (crossing, touching or overlapping).
pub fn segments_meet(p1: Point, p2: Point, q1: Point, q2: Point) -> bool {
    let d1 = sign(orient(q1, q2, p1));
    let d2 = sign(orient(q1, q2, p2));
    let d3 = sign(orient(p1, p2, q1));
    let d4 = sign(orient(p1, p2, q2));
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    let within = |a: Point, b: Point, c: Point| {
        c.x >= a.x.min(b.x) && c.x <= a.x.max(b.x) && c.y >= a.y.min(b.y) && c.y <= a.y.max(b.y)
    };
    (d1 == 0 && within(q1, q2, p1))
        || (d2 == 0 && within(q1, q2, p2))
        || (d3 == 0 && within(p1, p2, q1))
        || (d4 == 0 && within(p1, p2, q2))
}

/// The crossings of a closed ring's non-adjacent edges.
pub fn ring_crossings(points: &[Point]) -> Crossings {
    let n = points.len();
    let mut found = Crossings {
        complete: true,
        ..Crossings::default()
    };
    if n < 4 {
        return found;
    }
    let edge = |i: usize| (points[i], points[(i + 1) % n]);
    let mut order: Vec<usize> = (0..n).collect();
    let min_x = |i: usize| {
        let (a, b) = edge(i);
        a.x.min(b.x)
    };
    order.sort_by(|&i, &j| min_x(i).total_cmp(&min_x(j)));
    let mut active: Vec<usize> = Vec::new();
    let mut tests: u64 = 0;
    for &i in &order {
        let (a, b) = edge(i);
        let x0 = a.x.min(b.x);
        active.retain(|&j| {
            let (c, d) = edge(j);
            c.x.max(d.x) >= x0
        });
        let (y0, y1) = (a.y.min(b.y), a.y.max(b.y));
        for &j in &active {
            let adjacent = (i + 1) % n == j || (j + 1) % n == i;
            if adjacent {
                continue;
            }
            tests += 1;
            if tests > MAX_PAIR_TESTS {
                found.complete = false;
                return found;
            }
            let (c, d) = edge(j);
            if c.y.max(d.y) < y0 || c.y.min(d.y) > y1 {
                continue;
            }
            if segments_meet(a, b, c, d) {
                found.count += 1;
                let pair = (i.min(j), i.max(j));
                if found.first.is_none_or(|f| pair < f) {
                    found.first = Some(pair);
                }
            }
        }
        active.push(i);
    }
    found
}

/// The warning for a key's contour, if it crosses itself.
pub fn warning(name: &str, contour: usize, points: &[Point]) -> Option<String> {
    let c = ring_crossings(points);
    let (i, j) = c.first?;
    let n = points.len();
    Some(format!(
        "{name}: contour {contour} crosses itself (edge {i}–{} meets edge {j}–{}; {}{} such pair(s)); blending anyway, but the in-betweens may cross too",
        (i + 1) % n,
        (j + 1) % n,
        if c.complete { "" } else { "at least " },
        c.count
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn a_bow_tie_crosses_once_and_a_square_not_at_all() {
        let bow = [p(0., 0.), p(2., 2.), p(2., 0.), p(0., 2.)];
        let c = ring_crossings(&bow);
        assert_eq!((c.count, c.first, c.complete), (1, Some((0, 2)), true));
        let square = [p(0., 0.), p(2., 0.), p(2., 2.), p(0., 2.)];
        assert_eq!(ring_crossings(&square).count, 0);
        assert!(warning("sq", 0, &square).is_none());
        let w = warning("bow.json", 0, &bow).unwrap_or_default();
        assert!(
            w.contains("contour 0 crosses itself (edge 0–1 meets edge 2–3"),
            "{w}"
        );
    }

    #[test]
    fn touching_counts_and_a_star_polygon_crosses_five_times() {
        // A vertex lying on a non-adjacent edge.
        let touch = [p(0., 0.), p(4., 0.), p(4., 4.), p(2., 0.), p(0., 4.)];
        assert!(ring_crossings(&touch).count >= 1);
        // The pentagram {5/2}: every edge crosses the two edges it is not adjacent to.
        let star: Vec<Point> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                p(a.cos(), a.sin())
            })
            .collect();
        assert_eq!(ring_crossings(&star).count, 5);
        // A fine convex ring: nothing.
        let circle: Vec<Point> = (0..1000)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 1000.0;
                p(a.cos(), a.sin())
            })
            .collect();
        assert_eq!(
            ring_crossings(&circle),
            Crossings {
                complete: true,
                ..Default::default()
            }
        );
    }

    /// The sweep finds exactly the pairs an all-pairs check finds, on random polygons (a
    /// fixed linear congruential generator: the same cases every run).
    #[test]
    fn the_sweep_agrees_with_all_pairs() {
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64) / ((1u64 << 53) as f64)
        };
        for case in 0..300 {
            let n = 4 + case % 20;
            // Integer grid coordinates make touching and collinear overlaps common.
            let pts: Vec<Point> = (0..n)
                .map(|_| p((next() * 8.0).floor(), (next() * 8.0).floor()))
                .collect();
            let mut brute = 0;
            for i in 0..n {
                for j in i + 1..n {
                    if (i + 1) % n == j || (j + 1) % n == i {
                        continue;
                    }
                    let (a, b) = (pts[i], pts[(i + 1) % n]);
                    let (c, d) = (pts[j], pts[(j + 1) % n]);
                    if segments_meet(a, b, c, d) {
                        brute += 1;
                    }
                }
            }
            let ours = ring_crossings(&pts);
            assert_eq!(ours.count, brute, "case {case}: {pts:?}");
            // And with the core's exact metric.
            let core = shapeblend::metrics::self_intersections(&pts);
            assert_eq!(
                (ours.count, ours.first),
                (core.count, core.first),
                "case {case}"
            );
        }
    }
}
