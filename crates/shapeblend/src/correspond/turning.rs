//! Matching by multi-scale turning angles ([`super::Strategy::Turning`]).
//!
//! Two drawings of one character in different poses rarely agree point by point, but their
//! outlines turn alike where they show the same part: a head is a half circle, a hand a
//! narrow cap, an armpit a sharp inward corner. This matching compares *how the outline
//! turns* at several scales and stays close to the proportion of arc length elsewhere.
//!
//! 1. Both rings (same winding) are normalised (area centroid to 0, scale `1/√|area|`) and
//!    resampled to `M` = [`SAMPLES`] points `p_i` evenly spaced in arc length.
//! 2. At each sample and scale `h ∈ {1, 2, 4, 8, 16}`, the descriptor
//!    `τ_h(i) = ∠(p_i − p_(i−h), p_(i+h) − p_i)` is the signed turn of the outline over `h`
//!    samples either side (indices cyclic).
//! 3. The cost of pairing sample `i` of A with sample `k` of B is
//!    `c(i, k) = Σ_h (τA_h(i) − τB_h(k))²`.
//! 4. A dynamic programme over the `(M + 1) × (M + 1)` grid from a start pair back to it,
//!    `D(i, j) = min(D(i−1, j−1) + (h_A + h_B)·c, D(i−1, j) + h_A·c + λ, D(i, j−1) + h_B·c + λ)`,
//!    with `h_A`, `h_B` the normalised sample spacings and `λ` = [`STEP_PENALTY`]: a step on
//!    one key alone costs `λ`, so the path leaves the arc-length diagonal only where the
//!    turning angles ask for it (the *arc-length prior*).
//! 5. The start is searched around the best uniform arc-length offset (`arc_length.rs`),
//!    ± [`START_WINDOW`] samples.
//!
//! The path's diagonal cells become the knots of an [`ArcMap`], which `arc_map.rs` turns into
//! compatible rings that keep every original vertex of both keys. Point-to-point distance
//! takes no part in the cost: a limb that moved would slide or fan onto one point.
//! The cost is `O(M²·(2·START_WINDOW + 1))`, independent of the vertex counts beyond
//! resampling (about a million cells).

use kurbo::Vec2;

use super::arc_map::ArcMap;

/// Samples per ring.
pub(crate) const SAMPLES: usize = 160;

/// Scales of the turning-angle descriptor, in samples.
const SCALES: [usize; 5] = [1, 2, 4, 8, 16];

/// `λ`: the cost of a step on one key alone (normalised units).
pub(crate) const STEP_PENALTY: f64 = 1.0;

/// Starts are searched within this many samples either side of the arc-length offset.
pub(crate) const START_WINDOW: usize = 16;

/// `τ_h(i)` for every sample and scale.
fn descriptors(p: &[Vec2]) -> Vec<[f64; SCALES.len()]> {
    let m = p.len();
    (0..m)
        .map(|i| {
            let mut d = [0.0; SCALES.len()];
            for (slot, &h) in d.iter_mut().zip(&SCALES) {
                let h = h % m.max(1);
                let back = p[i] - p[(i + m - h) % m];
                let ahead = p[(i + h) % m] - p[i];
                *slot = back.cross(ahead).atan2(back.dot(ahead));
            }
            d
        })
        .collect()
}

/// Which step entered a cell.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Came {
    Start,
    Diagonal,
    OnA,
    OnB,
}

/// The least cost of the closed path from `(0, start)` and, if asked, the cells its diagonal
/// steps enter, as `(i, j)` with `j` counted from `start`.
///
/// The reference for [`programme_total`], which the start search uses.
fn programme(
    cost: &dyn Fn(usize, usize) -> f64,
    m: usize,
    h: (f64, f64),
    trace: bool,
) -> (f64, Vec<(usize, usize)>) {
    let w = m + 1;
    let mut d = vec![f64::INFINITY; w * w];
    let mut came = if trace {
        vec![Came::Start; w * w]
    } else {
        Vec::new()
    };
    d[0] = 0.0;
    for i in 0..=m {
        for j in 0..=m {
            if i == 0 && j == 0 {
                continue;
            }
            let c = cost(i % m, j % m);
            let mut best = f64::INFINITY;
            let mut how = Came::Start;
            if i > 0 && j > 0 {
                let x = d[(i - 1) * w + j - 1] + (h.0 + h.1) * c;
                if x < best {
                    best = x;
                    how = Came::Diagonal;
                }
            }
            if i > 0 {
                let x = d[(i - 1) * w + j] + h.0 * c + STEP_PENALTY;
                if x < best {
                    best = x;
                    how = Came::OnA;
                }
            }
            if j > 0 {
                let x = d[i * w + j - 1] + h.1 * c + STEP_PENALTY;
                if x < best {
                    best = x;
                    how = Came::OnB;
                }
            }
            d[i * w + j] = best;
            if trace {
                came[i * w + j] = how;
            }
        }
    }
    let total = d[m * w + m];
    let mut cells = Vec::new();
    if trace {
        let (mut i, mut j) = (m, m);
        while i > 0 || j > 0 {
            match came[i * w + j] {
                Came::Diagonal => {
                    cells.push((i, j));
                    i -= 1;
                    j -= 1;
                }
                Came::OnA => i -= 1,
                Came::OnB => j -= 1,
                Came::Start => break,
            }
        }
        cells.push((0, 0));
        cells.reverse();
    }
    (total, cells)
}

/// The rows of the `m × m` cost table each written twice (`2m` values per row), so that the
/// costs of row `i` from a start column on are one slice.
fn doubled_rows(table: &[f64], m: usize) -> Vec<f64> {
    table
        .chunks(m.max(1))
        .flat_map(|row| row.iter().chain(row))
        .copied()
        .collect()
}

/// The total of [`programme`] (equal to the last bit: the same sums in the same order) for the
/// cost `c(i, j) = table[(i mod m)·m + (start + j mod m) mod m]`, given as [`doubled_rows`] of
/// the table (`start < m`), in two reused rows of `m + 1` cells instead of the whole grid.
fn programme_total(
    doubled: &[f64],
    m: usize,
    start: usize,
    h: (f64, f64),
    rows: &mut (Vec<f64>, Vec<f64>),
) -> f64 {
    let (prev, cur) = rows;
    prev.clear();
    prev.resize(m + 1, f64::INFINITY);
    cur.clear();
    cur.resize(m + 1, f64::INFINITY);
    let diagonal = h.0 + h.1;
    for i in 0..=m {
        // c(i, j) for j = 0 ..= m: column j is B's sample (start + j) mod m, and j = m is
        // j = 0 again.
        let row = i % m;
        let costs = &doubled[2 * m * row + start..2 * m * row + start + m + 1];
        let mut left = if i == 0 {
            0.0
        } else {
            // Only the step on A enters column 0.
            let x = prev[0] + h.0 * costs[0] + STEP_PENALTY;
            if x < f64::INFINITY {
                x
            } else {
                f64::INFINITY
            }
        };
        cur[0] = left;
        let cells = costs[1..].iter().zip(prev.windows(2)).zip(&mut cur[1..]);
        for ((&c, up), out) in cells {
            let mut best = f64::INFINITY;
            if i > 0 {
                let x = up[0] + diagonal * c;
                if x < best {
                    best = x;
                }
                let x = up[1] + h.0 * c + STEP_PENALTY;
                if x < best {
                    best = x;
                }
            }
            let x = left + h.1 * c + STEP_PENALTY;
            if x < best {
                best = x;
            }
            *out = best;
            left = best;
        }
        std::mem::swap(prev, cur);
    }
    prev[m]
}

/// The turning-angle matching of the normalised, resampled rings `a` and `b` (same count
/// [`SAMPLES`], same winding, spacings `h`), searched around the arc-length offset `prior`
/// (fraction of B's perimeter that A's sample 0 goes to).
pub(crate) fn turning_map(a: &[Vec2], b: &[Vec2], h: (f64, f64), prior: f64) -> Option<ArcMap> {
    let m = a.len();
    if m < 4 || b.len() != m {
        return None;
    }
    let (da, db) = (descriptors(a), descriptors(b));
    let table: Vec<f64> = (0..m * m)
        .map(|x| {
            let (i, k) = (x / m, x % m);
            da[i]
                .iter()
                .zip(&db[k])
                .map(|(p, q)| (p - q) * (p - q))
                .sum()
        })
        .collect();
    let centre = (prior * m as f64).round() as isize;
    let window = START_WINDOW.min(m / 2) as isize;
    let mut best: Option<(f64, usize)> = None;
    let doubled = doubled_rows(&table, m);
    let mut rows = (Vec::new(), Vec::new());
    for s in centre - window..=centre + window {
        let start = s.rem_euclid(m as isize) as usize;
        let total = programme_total(&doubled, m, start, h, &mut rows);
        if total.is_finite() && best.is_none_or(|(b, _)| total < b) {
            best = Some((total, start));
        }
    }
    let (_, start) = best?;
    let cost = |i: usize, j: usize| table[i * m + (start + j) % m];
    let (_, cells) = programme(&cost, m, h, true);
    let knots: Vec<(f64, f64)> = cells
        .iter()
        .filter(|&&(i, _)| i < m)
        .map(|&(i, j)| (i as f64 / m as f64, (start + j) as f64 / m as f64))
        .collect();
    ArcMap::through(&knots)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::correspond::arc_length::normalized_samples;
    use kurbo::Point;

    fn star(n: usize, phase: f64) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = phase + k as f64 / n as f64 * std::f64::consts::TAU;
                let r = 1.0 + 0.3 * (5.0 * t).cos();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    #[test]
    fn descriptors_of_a_circle_are_equal_turns() {
        let m = 64;
        let p: Vec<Vec2> = (0..m)
            .map(|k| {
                let t = k as f64 / m as f64 * std::f64::consts::TAU;
                Vec2::new(t.cos(), t.sin())
            })
            .collect();
        for d in descriptors(&p) {
            for (h, x) in SCALES.iter().zip(d) {
                let expected = std::f64::consts::TAU * *h as f64 / m as f64;
                assert!((x - expected).abs() < 1e-9, "{h}: {x}");
            }
        }
    }

    #[test]
    fn the_two_row_programme_equals_the_reference() {
        let mut rnd = crate::test_rng::uniform(7);
        let mut rows = (Vec::new(), Vec::new());
        for m in [4, 5, 17, 40] {
            for _ in 0..5 {
                // Costs with ties (few distinct values) and without.
                let levels = if rnd() < 0.5 { 3.0 } else { 1e9 };
                let table: Vec<f64> = (0..m * m).map(|_| (rnd() * levels).floor()).collect();
                let h = (rnd(), rnd());
                let doubled = doubled_rows(&table, m);
                for start in 0..m {
                    let cost = |i: usize, j: usize| table[i * m + (start + j) % m];
                    let (reference, _) = programme(&cost, m, h, false);
                    let (traced, _) = programme(&cost, m, h, true);
                    let fast = programme_total(&doubled, m, start, h, &mut rows);
                    assert_eq!(fast.to_bits(), reference.to_bits(), "{m} {start}");
                    assert_eq!(traced.to_bits(), reference.to_bits());
                }
            }
        }
    }

    #[test]
    fn a_restarted_copy_is_matched_along_the_diagonal() {
        let a = normalized_samples(&star(400, 0.0), SAMPLES);
        // Start B 20 samples later: A's sample 0 is B's sample SAMPLES − 20.
        let b: Vec<Vec2> = (0..SAMPLES).map(|k| a[(k + 20) % SAMPLES]).collect();
        let h = (0.05, 0.05);
        let map = turning_map(&a, &b, h, (SAMPLES - 24) as f64 / SAMPLES as f64).unwrap();
        for k in 0..SAMPLES {
            let u = k as f64 / SAMPLES as f64;
            let v = map.forward(u).rem_euclid(1.0);
            let expected = ((k + SAMPLES - 20) % SAMPLES) as f64 / SAMPLES as f64;
            let d = (v - expected).rem_euclid(1.0);
            assert!(d.min(1.0 - d) < 1e-9, "{k}: {v} vs {expected}");
        }
    }
}
