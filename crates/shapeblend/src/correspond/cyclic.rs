//! Choosing the starting pair of two closed rings.
//!
//! Every cyclic correspondence passes through row 0 (vertex 0 of A) at some column `s`, so the
//! closed problem is the least, over `s`, of the open problem from `(0, s)` to `(m, s + n)`.
//!
//! * [`StartSearch::Exhaustive`] finds that least over *every* `s` exactly, with Maes'
//!   divide and conquer (M. Maes, "On a cyclic string-to-string correction problem", IPL 1990):
//!   least-work paths of different starts can be chosen not to cross, so once the paths of
//!   starts `lo` and `hi` are known, the path of any start between them lies in the strip between
//!   them. Bisecting the starts costs `O(m·n·log n)` instead of the `O(m·n²)` of trying each start
//!   with a full programme — same answer, checked against the literal loop in the tests. In
//!   floating point "the same" holds up to rounding *at the size of the bounding paths' work*:
//!   a path whose work is `W` cannot tell apart two detours whose works differ by less than
//!   about `1e-16·W`, so it may bound the strip with the one a much better start would need the
//!   other of. With ordinary constants the works of all starts are within a few orders of
//!   magnitude and this is rounding; with extreme ones (the fuzz target found `e_b = 100`,
//!   `m_b = f64::MAX`: works from 6e56 to 8e66 across the starts) the least work can be missed
//!   by about `1e-16` of the largest (here by 1.2e49, 2e-8 of the least).
//! * [`StartSearch::Fast`] (the default) guesses the shift by aligning the rings as curves
//!   ([`super::guess`], up to three candidate shifts), solves each in a band of half-width `w/2`
//!   around the arc-length diagonal of that guess, and then, in a band of half-width `w + r`
//!   around the best path, searches every start within `±r = ±w/2` of its start exactly (Maes
//!   again, on the narrow strip), moving the window while the optimum sits on its edge. `w` is
//!   16 to 64 vertices of the ring with fewer vertices. Time and memory are `O((m + n)·(w + r))`
//!   per programme; diagonal costs are remembered across the programmes. Above 1500 vertices the
//!   first path comes instead from the same search on rings subsampled to about 500 vertices
//!   (coarse to fine), mapped back and widened by `w`.

use kurbo::Point;

use super::costs::StepCosts;
use super::least_work::{least_work_path, DiagonalCache, Path, Region};
use super::ring::{arc_to_position, cumulative_arc};

/// How the starting pair of two closed rings is searched.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StartSearch {
    /// A first guess refined in a band: fast, nearly always the least work (see
    /// `BENCHMARKS.md` for the measured agreement with [`StartSearch::Exhaustive`]).
    #[default]
    Fast,
    /// Every start, each with the full programme (computed exactly, up to rounding at the size
    /// of the largest work among the starts, in `O(m·n·log n)` time and `O(m·n)` memory): for
    /// tests and measurements. Pinned pieces are then also solved on their full grids.
    Exhaustive,
}

/// The exact least-work path over every start (row 0 is vertex 0 of A).
pub(crate) fn exhaustive(costs: &StepCosts) -> Option<Path> {
    let (m, n) = (costs.m(), costs.n());
    let mut cache = if m * n <= DENSE_CACHE_CELLS {
        DiagonalCache::dense(costs)
    } else {
        DiagonalCache::None
    };
    let first = least_work_path(costs, &mut cache, 0, m, 0, n, &Region::full(m, 0, n))?;
    let last = first.shifted(n);
    let mut best = first.clone();
    let (first_spans, last_spans) = (first.spans(m), last.spans(m));
    bisect_starts(
        costs,
        &mut cache,
        (0, &first_spans),
        (n, &last_spans),
        &mut best,
    );
    Some(best)
}

/// Maes' recursion: the best path of every start strictly between `lo` and `hi`, whose paths
/// bound the strip; `lo_spans` and `hi_spans` are their [`Path::spans`] (each path's computed
/// once).
fn bisect_starts(
    costs: &StepCosts,
    cache: &mut DiagonalCache,
    (lo, lo_spans): (usize, &Region),
    (hi, hi_spans): (usize, &Region),
    best: &mut Path,
) {
    if hi - lo < 2 {
        return;
    }
    let (m, n) = (costs.m(), costs.n());
    let mid = lo + (hi - lo) / 2;
    let strip = lo_spans.between(hi_spans);
    if let Some(path) = least_work_path(costs, cache, 0, m, mid, mid + n, &strip) {
        drop(strip);
        let spans = path.spans(m);
        if path.work < best.work {
            *best = path;
        }
        bisect_starts(costs, cache, (lo, lo_spans), (mid, &spans), best);
        bisect_starts(costs, cache, (mid, &spans), (hi, hi_spans), best);
    }
}

/// Up to this many cells the exact search caches every diagonal cost (8 bytes each).
const DENSE_CACHE_CELLS: usize = 4_000_000;

/// Up to this many cells the fast search caches every diagonal cost.
const DENSE_IN_FAST_CELLS: usize = 1 << 18;

/// Below this many cell visits (`m·n·log₂n`) the exact search is cheap enough to be the fast one.
const EXACT_BELOW: f64 = 60_000.0;

/// Half-width of the band, in vertices (columns) of B: 16 to 64 vertices of the ring with fewer
/// vertices, so that the band spans the same share of the perimeter in both directions.
fn band_half_width(m: usize, n: usize) -> usize {
    let w = (m.max(n) / 32).clamp(16, 64);
    if n > m {
        (w * n).div_ceil(m)
    } else {
        w
    }
}

/// A band of half-width `w` around the arc-length diagonal from cell `(0, start)` (row 0 is
/// vertex `row0` of A) to `(rows, start + cols)`: row `r` is centred on the column whose arc
/// fraction along B's piece equals vertex `r`'s arc fraction along A's piece.
pub(crate) fn arc_band(
    a: &[Point],
    b: &[Point],
    row0: usize,
    rows: usize,
    start: usize,
    cols: usize,
    w: usize,
) -> Region {
    let (m, n) = (a.len(), b.len());
    let (cum_a, cum_b) = (cumulative_arc(a), cumulative_arc(b));
    let (per_a, per_b) = (cum_a[m], cum_b[n]);
    let arc_a = |k: usize| (k / m) as f64 * per_a + cum_a[k % m];
    let arc_b = |k: usize| (k / n) as f64 * per_b + cum_b[k % n];
    let (a0, a1) = (arc_a(row0), arc_a(row0 + rows));
    let (b0, b1) = (arc_b(start), arc_b(start + cols));
    let column_of = |r: usize| -> f64 {
        let f = if a1 > a0 {
            (arc_a(row0 + r) - a0) / (a1 - a0)
        } else {
            r as f64 / rows.max(1) as f64
        };
        let s = b0 + f * (b1 - b0);
        let laps = (s / per_b).floor();
        let pos = laps * n as f64 + arc_to_position(&cum_b, s - laps * per_b);
        pos.clamp(start as f64, (start + cols) as f64)
    };
    let centres: Vec<f64> = (0..=rows).map(column_of).collect();
    let mut lo = Vec::with_capacity(rows + 1);
    let mut hi = Vec::with_capacity(rows + 1);
    for r in 0..=rows {
        let next = centres[(r + 1).min(rows)];
        lo.push((centres[r].floor() as usize).saturating_sub(w));
        hi.push(next.ceil() as usize + w);
    }
    lo[0] = lo[0].min(start);
    hi[rows] = hi[rows].max(start + cols);
    Region { lo, hi }.normalized(0)
}

/// Above this many vertices the fast search first solves subsampled rings.
const COARSE_ABOVE: usize = 1500;

/// Vertex count of the subsampled rings of the coarse level.
const COARSE_SIZE: usize = 500;

/// Coarse to fine: the fast search on every `k`-th vertex of both rings, then the least-work
/// path of the full rings in a band of half-width `w` around the coarse path mapped back, with
/// the diagonal costs it computed (row 0 is vertex 0 of A).
fn coarse_guess(
    costs: &StepCosts,
    a: &[Point],
    b: &[Point],
    guesses: &[super::guess::Alignment],
    w: usize,
) -> Option<(Path, DiagonalCache)> {
    let (m, n) = (a.len(), b.len());
    let (ka, kb) = (m.div_ceil(COARSE_SIZE), n.div_ceil(COARSE_SIZE));
    let sub_a: Vec<Point> = a.iter().step_by(ka).copied().collect();
    let sub_b: Vec<Point> = b.iter().step_by(kb).copied().collect();
    let (mc, nc) = (sub_a.len(), sub_b.len());
    let coarse = fast(&costs.for_rings(&sub_a, &sub_b), &sub_a, &sub_b, guesses)?;
    // Coarse row r is fine row r·ka (row mc is m); coarse column c is fine vertex
    // (c mod nc)·kb on lap c div nc.
    let fine_row = |r: usize| if r >= mc { m } else { r * ka };
    let fine_col = |c: usize| (c / nc) * n + (c % nc) * kb;
    let mut lo = vec![usize::MAX; m + 1];
    let mut hi = vec![0; m + 1];
    let (mut r, mut c) = (0, coarse.start);
    let start = fine_col(coarse.start) + n;
    let mut mark = |r1: usize, c1: usize, r2: usize, c2: usize| {
        for row in fine_row(r1)..=fine_row(r2) {
            lo[row] = lo[row].min(fine_col(c1) + n);
            hi[row] = hi[row].max(fine_col(c2) + n);
        }
    };
    mark(0, c, 0, c);
    for step in &coarse.steps {
        let (dr, dc) = step.delta();
        mark(r, c, r + dr, c + dc);
        r += dr;
        c += dc;
    }
    let band = Region { lo, hi }.normalized(w);
    let mut cache = DiagonalCache::band(band.clone());
    let path = least_work_path(costs, &mut cache, 0, m, start, start + n, &band)?;
    Some((path, cache))
}

/// The fast start search (see the module docs).
pub(crate) fn fast(
    costs: &StepCosts,
    a: &[Point],
    b: &[Point],
    guesses: &[super::guess::Alignment],
) -> Option<Path> {
    let (m, n) = (costs.m(), costs.n());
    let w = band_half_width(m, n);
    if (m * n) as f64 * ((n as f64).log2() + 1.0) <= EXACT_BELOW || 2 * w >= n {
        return exhaustive(costs);
    }
    // The diagonal costs the first paths computed, in bands (memory O((m + n)·band)).
    let mut first_costs: Vec<DiagonalCache> = Vec::new();
    let (mut best, candidates) = if m.max(n) > COARSE_ABOVE {
        let coarse = coarse_guess(costs, a, b, guesses, w).map(|(path, cache)| {
            first_costs.push(cache);
            path
        });
        (coarse, &[][..])
    } else {
        (None, guesses)
    };
    // Small grids remember every diagonal cost from the start (at most 2 MB); larger ones
    // those of each guess's band, then those of the band around the first path.
    let dense = m * n <= DENSE_IN_FAST_CELLS;
    let mut cache = if dense {
        DiagonalCache::dense(costs)
    } else {
        DiagonalCache::None
    };
    let cum_b = cumulative_arc(b);
    for guess in candidates {
        // Start columns live in [n, 2n) so that windows reaching left stay non-negative.
        let start = (arc_to_position(&cum_b, guess.shift * cum_b[n]).round() as usize) % n + n;
        let band = arc_band(a, b, 0, m, start, n, w / 2);
        let path = if dense {
            least_work_path(costs, &mut cache, 0, m, start, start + n, &band)
        } else {
            let mut own = DiagonalCache::band(band.clone());
            let path = least_work_path(costs, &mut own, 0, m, start, start + n, &band);
            first_costs.push(own);
            path
        };
        if let Some(path) = path {
            if best.as_ref().is_none_or(|b| path.work < b.work) {
                best = Some(path);
            }
        }
    }
    let mut best = best?;
    let r = w / 2;
    // Every later programme stays near this path: remember its diagonal costs, starting with
    // those the first paths computed.
    if !dense {
        cache = DiagonalCache::band(best.spans(m).normalized(w + r));
        for first in &first_costs {
            cache.absorb(first);
        }
        drop(first_costs);
    }
    // Every start within ±r of the best one, exactly within the band; move while on the edge.
    for _ in 0..4 {
        let s = best.start;
        if s < r {
            best = best.shifted(n);
            continue;
        }
        let band = best.spans(m).normalized(w + r);
        let lo_path = least_work_path(costs, &mut cache, 0, m, s - r, s - r + n, &band)?;
        let hi_path = least_work_path(costs, &mut cache, 0, m, s + r, s + r + n, &band)?;
        for p in [&lo_path, &hi_path] {
            if p.work < best.work {
                best = p.clone();
            }
        }
        let (lo_spans, hi_spans) = (lo_path.spans(m), hi_path.spans(m));
        bisect_starts(
            costs,
            &mut cache,
            (s - r, &lo_spans),
            (s + r, &hi_spans),
            &mut best,
        );
        if best.start != s - r && best.start != s + r {
            break;
        }
    }
    Some(best)
}

#[cfg(test)]
mod tests {
    use super::super::work::WorkParams;
    use super::*;

    fn wobbly(n: usize, seed: u64, phase: f64) -> Vec<Point> {
        let mut rnd = crate::test_rng::uniform(seed);
        let amps: Vec<f64> = (0..4).map(|_| 0.3 * rnd()).collect();
        (0..n)
            .map(|k| {
                let t = (k as f64 + 0.6 * rnd()) / n as f64 * std::f64::consts::TAU + phase;
                let r = 1.0
                    + amps
                        .iter()
                        .enumerate()
                        .map(|(h, a)| a * ((h as f64 + 2.0) * t).sin())
                        .sum::<f64>();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    /// The literal O(m·n²) loop: every start with the full programme.
    fn every_start(costs: &StepCosts) -> f64 {
        let (m, n) = (costs.m(), costs.n());
        (0..n)
            .filter_map(|s| {
                let full = Region::full(m, s, s + n);
                least_work_path(costs, &mut DiagonalCache::None, 0, m, s, s + n, &full)
            })
            .map(|p| p.work)
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn divide_and_conquer_equals_every_start() {
        for seed in 0..12 {
            let a = wobbly(9 + seed as usize % 7, seed, 0.0);
            let b = wobbly(12 + seed as usize % 5, seed + 100, 0.4);
            let costs = StepCosts::new(&a, &b, 0.0, &WorkParams::default());
            let exact = exhaustive(&costs).map(|p| p.work);
            let literal = every_start(&costs);
            let exact = exact.unwrap_or(f64::NAN);
            assert!(
                (exact - literal).abs() <= 1e-9 * literal.max(1.0),
                "seed {seed}: {exact} vs {literal}"
            );
        }
    }

    #[test]
    fn band_contains_its_ends_and_is_monotone() {
        let a = wobbly(50, 1, 0.0);
        let b = wobbly(80, 2, 0.0);
        let band = arc_band(&a, &b, 3, 50, 90, 80, 5);
        assert!(band.lo[0] <= 90 && band.hi[50] >= 170);
        for r in 1..=50 {
            assert!(band.lo[r] >= band.lo[r - 1] && band.hi[r] >= band.hi[r - 1]);
            assert!(band.lo[r] <= band.hi[r - 1] + 1);
        }
    }
}
