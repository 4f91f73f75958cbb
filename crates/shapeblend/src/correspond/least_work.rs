//! The least-work dynamic programme over a region of the correspondence grid.
//!
//! *Why one long file:* the programme's recurrence, its banded and full grids and the path
//! read-back share the cell layout; a third of the file is its tests.
//!
//! Rows are the vertices of key A (relative to a first row `row0`, so row `r` is vertex
//! `(row0 + r) mod m`), columns are the vertices of key B *unrolled*: column `c` is vertex
//! `c mod n`, so a closed ring's path from `(0, s)` to `(m, s + n)` is an ordinary monotone
//! staircase. A [`Region`] restricts each row to an interval of columns (a band around a guess,
//! or the strip between two known paths); the programme visits only those cells, so time and
//! memory are proportional to the region's area.

use super::costs::{Step, StepCosts};

/// For each row `r` of a grid, the admissible columns `lo[r] ..= hi[r]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Region {
    pub(crate) lo: Vec<usize>,
    pub(crate) hi: Vec<usize>,
}

impl Region {
    /// Every column `lo ..= hi` in each of `rows + 1` rows.
    pub(crate) fn full(rows: usize, lo: usize, hi: usize) -> Region {
        Region {
            lo: vec![lo; rows + 1],
            hi: vec![hi; rows + 1],
        }
    }

    /// Makes the bounds monotone (non-decreasing) so that the region contains every cell that a
    /// monotone path between its admissible cells could use, and widens each row by `pad`.
    pub(crate) fn normalized(mut self, pad: usize) -> Region {
        let rows = self.lo.len();
        for r in (0..rows.saturating_sub(1)).rev() {
            self.lo[r] = self.lo[r].min(self.lo[r + 1]);
        }
        for r in 1..rows {
            self.hi[r] = self.hi[r].max(self.hi[r - 1]);
        }
        for r in 0..rows {
            self.lo[r] = self.lo[r].saturating_sub(pad);
            self.hi[r] += pad;
        }
        self
    }
}

/// A least-work path: its first cell's column, its steps, and its total work.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Path {
    /// Column of the first cell (its row is 0).
    pub(crate) start: usize,
    /// The steps in order.
    pub(crate) steps: Vec<Step>,
    /// Total work along the path.
    pub(crate) work: f64,
}

impl Path {
    /// The columns the path occupies in each of `rows + 1` rows, as a region.
    pub(crate) fn spans(&self, rows: usize) -> Region {
        let mut lo = vec![usize::MAX; rows + 1];
        let mut hi = vec![0; rows + 1];
        let (mut r, mut c) = (0, self.start);
        lo[0] = c;
        hi[0] = c;
        for step in &self.steps {
            let (dr, dc) = step.delta();
            r += dr;
            c += dc;
            lo[r] = lo[r].min(c);
            hi[r] = hi[r].max(c);
        }
        Region { lo, hi }
    }

    /// The same path moved right by `by` columns.
    pub(crate) fn shifted(&self, by: usize) -> Path {
        Path {
            start: self.start + by,
            ..self.clone()
        }
    }
}

impl Region {
    /// The region between two paths of the same grid given by their [`Path::spans`]: in each
    /// row, from the leftmost to the rightmost column either path uses.
    pub(crate) fn between(&self, other: &Region) -> Region {
        Region {
            lo: self
                .lo
                .iter()
                .zip(&other.lo)
                .map(|(a, b)| *a.min(b))
                .collect(),
            hi: self
                .hi
                .iter()
                .zip(&other.hi)
                .map(|(a, b)| *a.max(b))
                .collect(),
        }
    }
}

/// Diagonal-step costs remembered across the many programmes of one start search: each is
/// computed on first use (`NaN` marks "not yet").
pub(crate) enum DiagonalCache {
    /// Nothing cached: compute every step.
    None,
    /// Every pair `(i, j)` of vertices, row-major.
    Dense { n: usize, values: Vec<f64> },
    /// The cells of a region of a grid whose row 0 is vertex 0 of A (unrolled columns).
    Band {
        region: Region,
        offsets: Vec<usize>,
        values: Vec<f64>,
    },
}

impl DiagonalCache {
    /// Room for every diagonal step of the grid.
    pub(crate) fn dense(costs: &StepCosts) -> DiagonalCache {
        let (m, n) = (costs.m(), costs.n());
        DiagonalCache::Dense {
            n,
            values: vec![f64::NAN; m * n],
        }
    }

    /// Room for the diagonal steps leaving the cells of `region` (row 0 = vertex 0 of A).
    pub(crate) fn band(region: Region) -> DiagonalCache {
        let mut offsets = Vec::with_capacity(region.lo.len());
        let mut total = 0;
        for r in 0..region.lo.len() {
            offsets.push(total);
            total += region.hi[r] + 1 - region.lo[r];
        }
        DiagonalCache::Band {
            region,
            offsets,
            values: vec![f64::NAN; total],
        }
    }

    /// Takes over the costs `other` has computed for cells that this cache also covers (both
    /// band caches of grids whose row 0 is vertex 0 of A, columns counted alike). A cached
    /// cost is the cost computed again, so this changes no result, only how often
    /// [`StepCosts::step`] runs.
    pub(crate) fn absorb(&mut self, other: &DiagonalCache) {
        let (
            DiagonalCache::Band {
                region,
                offsets,
                values,
            },
            DiagonalCache::Band {
                region: o_region,
                offsets: o_offsets,
                values: o_values,
            },
        ) = (self, other)
        else {
            return;
        };
        let rows = region.lo.len().min(o_region.lo.len());
        for r in 0..rows {
            let lo = region.lo[r].max(o_region.lo[r]);
            let hi = region.hi[r].min(o_region.hi[r]);
            if lo > hi {
                continue;
            }
            let to = offsets[r] + lo - region.lo[r];
            let from = o_offsets[r] + lo - o_region.lo[r];
            let len = hi + 1 - lo;
            if let (Some(dst), Some(src)) =
                (values.get_mut(to..to + len), o_values.get(from..from + len))
            {
                for (d, s) in dst.iter_mut().zip(src) {
                    if !s.is_nan() {
                        *d = *s;
                    }
                }
            }
        }
    }

    /// The cached diagonal costs of row `r` of the grid, vertex `i` of A: what
    /// [`least_work_path`] looks up along one row.
    #[inline]
    fn row(&mut self, r: usize, i: usize) -> RowCache<'_> {
        match self {
            DiagonalCache::None => RowCache::None,
            DiagonalCache::Dense { n, values } => {
                let n = *n;
                match values.get_mut(i * n..(i + 1) * n) {
                    Some(row) => RowCache::Vertices(row),
                    None => RowCache::None,
                }
            }
            DiagonalCache::Band {
                region,
                offsets,
                values,
            } => match (region.lo.get(r), region.hi.get(r), offsets.get(r)) {
                (Some(&lo), Some(&hi), Some(&at)) => match values.get_mut(at..at + (hi + 1 - lo)) {
                    Some(row) => RowCache::Columns { lo, values: row },
                    None => RowCache::None,
                },
                _ => RowCache::None,
            },
        }
    }

    /// The diagonal cost leaving cell `(r, c)` of vertices `(i, j)` (the reference programme's
    /// lookup, cell by cell).
    #[cfg(test)]
    fn get(&mut self, costs: &StepCosts, r: usize, c: usize, i: usize, j: usize) -> f64 {
        let slot = match self {
            DiagonalCache::None => None,
            DiagonalCache::Dense { n, values } => values.get_mut(i * *n + j),
            DiagonalCache::Band {
                region,
                offsets,
                values,
            } => match region.lo.get(r) {
                Some(&lo) if c >= lo && c <= region.hi[r] => values.get_mut(offsets[r] + c - lo),
                _ => None,
            },
        };
        match slot {
            Some(v) if !v.is_nan() => *v,
            Some(v) => {
                *v = costs.step(Step::Diagonal, i, j);
                *v
            }
            None => costs.step(Step::Diagonal, i, j),
        }
    }
}

/// One row of a [`DiagonalCache`].
enum RowCache<'a> {
    /// Nothing cached.
    None,
    /// Indexed by the vertex of B.
    Vertices(&'a mut [f64]),
    /// Indexed by the column minus `lo`.
    Columns { lo: usize, values: &'a mut [f64] },
}

impl RowCache<'_> {
    /// The diagonal cost leaving the cell of column `c`, vertices `(i, j)`, computed on first
    /// use; the same value as `costs.step(Step::Diagonal, i, j)`.
    #[inline]
    fn get(&mut self, costs: &StepCosts, c: usize, i: usize, j: usize) -> f64 {
        let slot = match self {
            RowCache::None => None,
            RowCache::Vertices(row) => row.get_mut(j),
            RowCache::Columns { lo, values } => c.checked_sub(*lo).and_then(|k| values.get_mut(k)),
        };
        match slot {
            Some(v) if !v.is_nan() => *v,
            Some(v) => {
                *v = costs.step(Step::Diagonal, i, j);
                *v
            }
            None => costs.step(Step::Diagonal, i, j),
        }
    }
}

const FROM_START: u8 = 0;
const FROM_DIAGONAL: u8 = 1;
const FROM_ALONG_A: u8 = 2;
const FROM_ALONG_B: u8 = 3;
const UNREACHED: u8 = 4;

/// The least-work path from `(0, start)` to `(rows, end)` inside `region`, where row `r` is
/// vertex `(row0 + r) mod m` of A. `None` if the region does not connect the two cells.
///
/// Ties prefer the diagonal step, then [`Step::AlongA`], so results are deterministic. `cache`
/// must have been built for the same `row0` (or be [`DiagonalCache::None`]).
///
/// Row by row: the costs that do not change along a row (collapsing A's edge, the row's
/// cached diagonal costs) are looked up once per row, the cell to the left is carried in a
/// register. The same sums and comparisons in the same order as the reference programme
/// (`least_work_path_reference` in the tests), so the same path to the last bit.
pub(crate) fn least_work_path(
    costs: &StepCosts,
    cache: &mut DiagonalCache,
    row0: usize,
    rows: usize,
    start: usize,
    end: usize,
    region: &Region,
) -> Option<Path> {
    let (m, n) = (costs.m(), costs.n());
    if region.lo.len() <= rows
        || region.hi.len() <= rows
        || region.lo[0] > start
        || region.hi[0] < start
        || region.lo[rows] > end
        || region.hi[rows] < end
    {
        return None;
    }
    let mut offsets = Vec::with_capacity(rows + 2);
    let mut total = 0;
    let mut widest = 0;
    for r in 0..=rows {
        offsets.push(total);
        let width = region.hi[r] + 1 - region.lo[r];
        total += width;
        widest = widest.max(width);
    }
    let mut back = vec![UNREACHED; total];
    // Two rows of works; every cell of a row is written before it is read.
    let mut prev_row = vec![f64::INFINITY; widest];
    let mut cur_row = vec![f64::INFINITY; widest];
    // Vertex of A of the previous row and of this one.
    let (mut a_prev, mut a_here) = (0, row0 % m);
    for r in 0..=rows {
        let (lo, hi) = (region.lo[r], region.hi[r]);
        let cur = &mut cur_row[..hi + 1 - lo];
        let prev = &prev_row[..];
        let row_back = &mut back[offsets[r]..offsets[r] + (hi + 1 - lo)];
        // B vertex of column `c - 1`, for `c` from `lo` on (columns run over a few laps).
        let mut b_prev = lo + n - 1;
        while b_prev >= n {
            b_prev -= n;
        }
        // The cell to the left; infinite before the first one, so that no step along B
        // enters column `lo` (`left < best` never holds for an infinite `left`).
        let mut left = f64::INFINITY;
        if r == 0 {
            // Only the start cell and steps along B.
            for (k, (out, from)) in cur.iter_mut().zip(row_back.iter_mut()).enumerate() {
                let mut best = f64::INFINITY;
                let mut how = UNREACHED;
                if lo + k == start {
                    best = 0.0;
                    how = FROM_START;
                }
                relax(&mut best, &mut how, left, FROM_ALONG_B, || {
                    costs.step(Step::AlongB, a_here, b_prev)
                });
                *out = best;
                *from = how;
                left = best;
                b_prev = if b_prev + 1 == n { 0 } else { b_prev + 1 };
            }
        } else {
            let (plo, phi) = (region.lo[r - 1], region.hi[r - 1]);
            let along_a = costs.step(Step::AlongA, a_prev, 0);
            let mut diagonal = cache.row(r - 1, a_prev);
            // Columns `mid_lo ..= mid_hi` have both cells above (`c − 1` and `c`) in the
            // previous row; those before and after have one or none.
            let mid_lo = lo.max(plo + 1);
            let mid_hi = hi.min(phi);
            let above = Above {
                prev: &prev[..phi + 1 - plo],
                plo,
                phi,
                a_prev,
                along_a,
            };
            let mut c = lo;
            while c <= hi && c < mid_lo {
                let (best, how) = above.cell(costs, &mut diagonal, c, (a_here, b_prev), left);
                (cur[c - lo], row_back[c - lo], left) = (best, how, best);
                b_prev = if b_prev + 1 == n { 0 } else { b_prev + 1 };
                c += 1;
            }
            if mid_lo <= mid_hi {
                // The same three relaxations without the bounds tests.
                let len = mid_hi + 1 - mid_lo;
                let above = &prev[mid_lo - 1 - plo..mid_hi + 1 - plo];
                let k0 = mid_lo - lo;
                let cells = above
                    .windows(2)
                    .zip(&mut cur[k0..k0 + len])
                    .zip(&mut row_back[k0..k0 + len]);
                for (i, ((up, out), from)) in cells.enumerate() {
                    let mut best = f64::INFINITY;
                    let mut how = UNREACHED;
                    relax(&mut best, &mut how, up[0], FROM_DIAGONAL, || {
                        diagonal.get(costs, mid_lo + i - 1, a_prev, b_prev)
                    });
                    relax(&mut best, &mut how, up[1], FROM_ALONG_A, || along_a);
                    relax(&mut best, &mut how, left, FROM_ALONG_B, || {
                        costs.step(Step::AlongB, a_here, b_prev)
                    });
                    *out = best;
                    *from = how;
                    left = best;
                    b_prev = if b_prev + 1 == n { 0 } else { b_prev + 1 };
                }
                c = mid_hi + 1;
            }
            while c <= hi {
                let (best, how) = above.cell(costs, &mut diagonal, c, (a_here, b_prev), left);
                (cur[c - lo], row_back[c - lo], left) = (best, how, best);
                b_prev = if b_prev + 1 == n { 0 } else { b_prev + 1 };
                c += 1;
            }
        }
        std::mem::swap(&mut prev_row, &mut cur_row);
        a_prev = a_here;
        a_here = if a_here + 1 == m { 0 } else { a_here + 1 };
    }
    let work = prev_row[end - region.lo[rows]];
    if !work.is_finite() {
        return None;
    }
    trace_back(&back, &offsets, region, rows, start, end, work)
}

/// The previous row of the programme as a cell of the next row sees it: its works from column
/// `plo` to `phi`, its vertex of A and the cost of collapsing that vertex's edge.
struct Above<'a> {
    prev: &'a [f64],
    plo: usize,
    phi: usize,
    a_prev: usize,
    along_a: f64,
}

impl Above<'_> {
    /// The work and the entering step of the cell of column `c` (vertex `b_prev` of B before
    /// it, vertex `a_here` of A) with `left` the work of the cell to its left: the steps whose
    /// cells exist, in the order diagonal, along A, along B.
    #[inline(always)]
    fn cell(
        &self,
        costs: &StepCosts,
        diagonal: &mut RowCache,
        c: usize,
        (a_here, b_prev): (usize, usize),
        left: f64,
    ) -> (f64, u8) {
        let (plo, phi) = (self.plo, self.phi);
        let mut best = f64::INFINITY;
        let mut how = UNREACHED;
        if c > plo && c - 1 <= phi {
            relax(
                &mut best,
                &mut how,
                self.prev[c - 1 - plo],
                FROM_DIAGONAL,
                || diagonal.get(costs, c - 1, self.a_prev, b_prev),
            );
        }
        if c >= plo && c <= phi {
            relax(
                &mut best,
                &mut how,
                self.prev[c - plo],
                FROM_ALONG_A,
                || self.along_a,
            );
        }
        relax(&mut best, &mut how, left, FROM_ALONG_B, || {
            costs.step(Step::AlongB, a_here, b_prev)
        });
        (best, how)
    }
}

/// One relaxation of the programme: a step from a cell of work `from` that costs `cost()`,
/// tried only when `from` alone beats `best` (so a step out of an unreached cell costs
/// nothing to evaluate), kept when the sum does.
#[inline(always)]
fn relax(best: &mut f64, how: &mut u8, from: f64, code: u8, cost: impl FnOnce() -> f64) {
    if from < *best {
        let w = from + cost();
        if w < *best {
            *best = w;
            *how = code;
        }
    }
}

/// The path into cell `(rows, end)` of work `work`, followed back through `back` (the step
/// that entered each cell of `region`, rows at `offsets`).
fn trace_back(
    back: &[u8],
    offsets: &[usize],
    region: &Region,
    rows: usize,
    start: usize,
    end: usize,
    work: f64,
) -> Option<Path> {
    let mut steps = Vec::with_capacity(rows + end - start);
    let (mut r, mut c) = (rows, end);
    loop {
        match back.get(offsets[r] + c - region.lo[r]) {
            Some(&FROM_START) => break,
            Some(&FROM_DIAGONAL) => {
                steps.push(Step::Diagonal);
                r -= 1;
                c -= 1;
            }
            Some(&FROM_ALONG_A) => {
                steps.push(Step::AlongA);
                r -= 1;
            }
            Some(&FROM_ALONG_B) => {
                steps.push(Step::AlongB);
                c -= 1;
            }
            _ => return None,
        }
    }
    steps.reverse();
    Some(Path { start, steps, work })
}

/// The total work of `steps` from cell `(row0, start)` (both taken modulo the vertex counts),
/// with the uncapped step costs: infinite (or NaN) if it overflows.
pub(crate) fn path_work(costs: &StepCosts, row0: usize, start: usize, steps: &[Step]) -> f64 {
    let (m, n) = (costs.m(), costs.n());
    let (mut i, mut j) = (row0 % m, start % n);
    let mut work = 0.0;
    for &step in steps {
        work += costs.exact(step, i, j);
        let (di, dj) = step.delta();
        i = (i + di) % m;
        j = (j + dj) % n;
    }
    work
}

#[cfg(test)]
mod tests {
    use super::super::work::WorkParams;
    use super::*;
    use crate::test_rng::uniform;
    use kurbo::Point;

    /// [`least_work_path`] cell by cell, as first written: the reference it is compared with.
    fn least_work_path_reference(
        costs: &StepCosts,
        cache: &mut DiagonalCache,
        row0: usize,
        rows: usize,
        start: usize,
        end: usize,
        region: &Region,
    ) -> Option<Path> {
        let (m, n) = (costs.m(), costs.n());
        if region.lo[0] > start
            || region.hi[0] < start
            || region.lo[rows] > end
            || region.hi[rows] < end
        {
            return None;
        }
        let mut offsets = Vec::with_capacity(rows + 2);
        let mut total = 0;
        for r in 0..=rows {
            offsets.push(total);
            total += region.hi[r] + 1 - region.lo[r];
        }
        let mut back = vec![UNREACHED; total];
        let mut prev: Vec<f64> = Vec::new();
        let mut cur: Vec<f64> = Vec::new();
        for r in 0..=rows {
            let (lo, hi) = (region.lo[r], region.hi[r]);
            cur.clear();
            cur.resize(hi + 1 - lo, f64::INFINITY);
            let row_back = &mut back[offsets[r]..offsets[r] + (hi + 1 - lo)];
            let prev_range = if r > 0 {
                Some((region.lo[r - 1], region.hi[r - 1], (row0 + r - 1) % m))
            } else {
                None
            };
            let a_here = (row0 + r) % m;
            let mut b_col = lo % n; // B vertex of column `c`
            for c in lo..=hi {
                let k = c - lo;
                let mut best = f64::INFINITY;
                let mut from = UNREACHED;
                if r == 0 && c == start {
                    best = 0.0;
                    from = FROM_START;
                }
                if let Some((plo, phi, a_prev)) = prev_range {
                    let b_prev = if b_col == 0 { n - 1 } else { b_col - 1 };
                    if c > plo && c - 1 <= phi {
                        let w = prev[c - 1 - plo];
                        if w < best {
                            let w = w + cache.get(costs, r - 1, c - 1, a_prev, b_prev);
                            if w < best {
                                best = w;
                                from = FROM_DIAGONAL;
                            }
                        }
                    }
                    if c >= plo && c <= phi {
                        let w = prev[c - plo];
                        if w < best {
                            let w = w + costs.step(Step::AlongA, a_prev, b_col);
                            if w < best {
                                best = w;
                                from = FROM_ALONG_A;
                            }
                        }
                    }
                }
                if k > 0 {
                    let w = cur[k - 1];
                    if w < best {
                        let b_prev = if b_col == 0 { n - 1 } else { b_col - 1 };
                        let w = w + costs.step(Step::AlongB, a_here, b_prev);
                        if w < best {
                            best = w;
                            from = FROM_ALONG_B;
                        }
                    }
                }
                cur[k] = best;
                row_back[k] = from;
                b_col += 1;
                if b_col == n {
                    b_col = 0;
                }
            }
            std::mem::swap(&mut prev, &mut cur);
        }
        let work = prev[end - region.lo[rows]];
        if !work.is_finite() {
            return None;
        }
        // Trace back from the end cell.
        let mut steps = Vec::with_capacity(rows + end - start);
        let (mut r, mut c) = (rows, end);
        loop {
            match back[offsets[r] + c - region.lo[r]] {
                FROM_START => break,
                FROM_DIAGONAL => {
                    steps.push(Step::Diagonal);
                    r -= 1;
                    c -= 1;
                }
                FROM_ALONG_A => {
                    steps.push(Step::AlongA);
                    r -= 1;
                }
                FROM_ALONG_B => {
                    steps.push(Step::AlongB);
                    c -= 1;
                }
                _ => return None,
            }
        }
        steps.reverse();
        Some(Path { start, steps, work })
    }

    fn ring(n: usize, wobble: f64) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = k as f64 / n as f64 * std::f64::consts::TAU;
                let r = 1.0 + wobble * (3.0 * t).sin() + 0.1 * (7.0 * t).cos();
                Point::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    #[test]
    fn the_row_programme_equals_the_reference() {
        let mut rnd = uniform(3);
        let mut found = [0, 0];
        for seed in 0..40 {
            let (m, n) = (5 + seed % 13, 4 + (seed * 7) % 17);
            let (a, b) = (ring(m, 0.1 + 0.3 * rnd()), ring(n, 0.4 * rnd()));
            // Ties: a ring against itself, and whole-number constants.
            let b = if seed % 5 == 0 { a.clone() } else { b };
            let n = b.len();
            let params = if seed % 2 == 0 {
                WorkParams::default()
            } else {
                WorkParams::default().limbs_variant()
            };
            let costs = StepCosts::new(&a, &b, rnd() - 0.5, &params);
            let row0 = seed % m;
            let start = (seed * 3) % n + n;
            let rows = m;
            // Regions: full, a band, ragged (not monotone) rows, some cut off.
            let full = Region::full(rows, start, start + n);
            let band = Region {
                lo: (0..=rows)
                    .map(|r| (start + r * n / rows).saturating_sub(2 + seed % 3))
                    .collect(),
                hi: (0..=rows).map(|r| start + r * n / rows + 2).collect(),
            }
            .normalized(0);
            let ragged = Region {
                lo: (0..=rows)
                    .map(|r| start - (rnd() * 3.0) as usize + r * n / rows / 2)
                    .collect(),
                hi: (0..=rows)
                    .map(|r| start + r * n / rows + (rnd() * 4.0) as usize)
                    .collect(),
            };
            let mut ends = ragged.clone();
            ends.lo[rows] = start + n;
            ends.hi[rows] = start + n;
            for region in [&full, &band, &ragged, &ends] {
                let end = start + n;
                let reference = least_work_path_reference(
                    &costs,
                    &mut DiagonalCache::None,
                    row0,
                    rows,
                    start,
                    end,
                    region,
                );
                found[usize::from(reference.is_some())] += 1;
                let mut caches = vec![DiagonalCache::None];
                if row0 == 0 {
                    caches.push(DiagonalCache::dense(&costs));
                    caches.push(DiagonalCache::band(band.clone()));
                }
                for mut cache in caches {
                    // Twice: filling the cache, then reading it.
                    for _ in 0..2 {
                        let fast =
                            least_work_path(&costs, &mut cache, row0, rows, start, end, region);
                        assert_eq!(fast, reference, "seed {seed}");
                        if let (Some(f), Some(r)) = (&fast, &reference) {
                            assert_eq!(f.work.to_bits(), r.work.to_bits());
                        }
                    }
                }
            }
        }
        // Connected regions and cut-off ones both occur.
        assert!(found[0] > 0 && found[1] > 40, "{found:?}");
    }

    #[test]
    fn an_absorbed_cache_gives_the_same_paths() {
        let (a, b) = (ring(23, 0.2), ring(31, 0.35));
        let costs = StepCosts::new(&a, &b, 0.0, &WorkParams::default());
        let (start, end) = (31 + 5, 31 + 36);
        let full = Region::full(23, start, end);
        let plain = least_work_path(&costs, &mut DiagonalCache::None, 0, 23, start, end, &full);
        // Fill one band, absorb it into another that overlaps it in part.
        let first = Region {
            lo: (0..=23).map(|r| start + r).collect(),
            hi: (0..=23).map(|r| start + r + 9).collect(),
        };
        let mut filled = DiagonalCache::band(first.clone());
        let p = least_work_path(&costs, &mut filled, 0, 23, start, end, &first);
        let second = Region::full(23, start + 3, end + 4);
        let mut cache = DiagonalCache::band(second);
        cache.absorb(&filled);
        if let DiagonalCache::Band { values, .. } = &cache {
            assert!(values.iter().any(|v| !v.is_nan()));
        }
        assert_eq!(
            least_work_path(&costs, &mut cache, 0, 23, start, end, &full),
            plain
        );
        assert!(p.is_some());
    }

    #[test]
    fn cached_and_uncached_programmes_agree() {
        let (a, b) = (ring(23, 0.2), ring(31, 0.35));
        let costs = StepCosts::new(&a, &b, 0.0, &WorkParams::default());
        let full = Region::full(23, 5, 5 + 31);
        let plain = least_work_path(&costs, &mut DiagonalCache::None, 0, 23, 5, 36, &full);
        let mut dense = DiagonalCache::dense(&costs);
        let cached = least_work_path(&costs, &mut dense, 0, 23, 5, 36, &full);
        let mut band = DiagonalCache::band(Region::full(23, 0, 40));
        let banded = least_work_path(&costs, &mut band, 0, 23, 5, 36, &full);
        assert!(plain.is_some());
        assert_eq!(plain, cached);
        assert_eq!(plain, banded);
        // And the reported work is the sum of the step costs.
        let p = plain.unwrap_or_else(|| unreachable!());
        assert!((path_work(&costs, 0, 5, &p.steps) - p.work).abs() < 1e-9 * p.work);
    }

    #[test]
    fn identical_rings_take_the_diagonal_for_free() {
        let a = ring(17, 0.3);
        let costs = StepCosts::new(&a, &a, 0.0, &WorkParams::default());
        let p = least_work_path(
            &costs,
            &mut DiagonalCache::None,
            0,
            17,
            0,
            17,
            &Region::full(17, 0, 17),
        );
        let p = p.unwrap_or_else(|| unreachable!());
        assert_eq!(p.work, 0.0);
        assert!(p.steps.iter().all(|s| *s == Step::Diagonal));
    }

    #[test]
    fn a_disconnected_region_has_no_path() {
        let a = ring(5, 0.1);
        let costs = StepCosts::new(&a, &a, 0.0, &WorkParams::default());
        let region = Region {
            lo: vec![0, 0, 4, 4, 4, 4],
            hi: vec![1, 1, 5, 5, 5, 5],
        };
        assert!(least_work_path(&costs, &mut DiagonalCache::None, 0, 5, 0, 5, &region).is_none());
    }
}
