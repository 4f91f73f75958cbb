//! From a least-work path to two compatible rings.
//!
//! The work model lets an edge of one key collapse onto a vertex of the other. For blending, the
//! rings are instead given points *spread along the other key's edges by arc length*: the vertex
//! pairs that the path leaves by a diagonal step (an edge matched to an edge) and the pinned
//! pairs are kept as **matches**; between two consecutive matches, the unmatched vertices of
//! either key are placed on the other key's polyline between the same matches at the same
//! fraction of arc length. So every original vertex appears exactly once, a resampled copy of a
//! ring maps point for point onto the original, and no two output vertices of a key coincide
//! unless an input has repeated points. The ends of a zero-length edge of one key land on the
//! same point of the other key, possibly on a vertex (`t` = 0 or 1 in [`Origin::OnEdge`]), so
//! the two outputs share a zero-length edge; the same holds for an edge shorter than 1e-12 of
//! the arc between its two matches (the tolerance within which fractions merge), and for an
//! edge that simplification makes between two copies of a point.
//!
//! A match is a cell *left* by a diagonal step: that is where the programme compares the two
//! corners (a run of collapsed edges ends there), so corners matched by the bending work stay
//! matched in the output — unless one of the two vertices is no corner (its outline goes
//! straight on, [`STRAIGHT_SINE`]): such a point, which drawing tools insert anywhere along a
//! side, is spread by arc length instead, so a key with points added on its sides blends as
//! the key without them. The reported work is that of the path (the model of the notes), not
//! of this spreading.

use kurbo::Point;

use super::costs::Step;
use super::ring::cumulative_arc;

/// Where an output vertex of one key comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Origin {
    /// Vertex `k` of the input ring.
    Vertex(usize),
    /// A point inserted on the segment from input vertex `from` to input vertex `to` (the next
    /// vertex kept after simplification, in the traversal order of the output ring), at
    /// parameter `t`: the point is `from + t·(to − from)`. `t` is in `(0, 1)`, except that it
    /// may be 0 or 1 where the other key has a zero-length (or negligibly short) edge, after
    /// simplification if any, both of whose ends then land on this segment's end (see the
    /// note in `compatible.rs`).
    OnEdge {
        /// Input index of the segment's first vertex.
        from: usize,
        /// Input index of the segment's second vertex.
        to: usize,
        /// Parameter along the segment.
        t: f64,
    },
}

/// A closed path on the grid: its first cell (working indices), its steps (returning to the first
/// cell) and the cell positions (number of steps taken) that must be matches (pins).
pub(crate) struct CyclicPath {
    pub(crate) start: (usize, usize),
    pub(crate) steps: Vec<Step>,
    pub(crate) forced: Vec<usize>,
}

/// The compatible rings and the origins of their vertices, with the first output pair's cell.
pub(crate) struct Compatible {
    pub(crate) a: Vec<Point>,
    pub(crate) b: Vec<Point>,
    pub(crate) origin_a: Vec<Origin>,
    pub(crate) origin_b: Vec<Origin>,
}

/// One key's working ring and the input index of each of its vertices.
pub(crate) struct Working<'a> {
    pub(crate) ring: &'a [Point],
    pub(crate) input_index: &'a [usize],
}

impl Working<'_> {
    fn origin_vertex(&self, k: usize) -> Origin {
        Origin::Vertex(self.input_index[k % self.ring.len()])
    }
    fn origin_on(&self, k: usize, t: f64) -> Origin {
        let n = self.ring.len();
        Origin::OnEdge {
            from: self.input_index[k % n],
            to: self.input_index[(k + 1) % n],
            t,
        }
    }
    fn point_on(&self, k: usize, t: f64) -> Point {
        let n = self.ring.len();
        self.ring[k % n].lerp(self.ring[(k + 1) % n], t)
    }
}

/// Arc fractions of vertices `first ..= first + count` along a ring, `0` to `1`.
fn fractions(cum: &[f64], first: usize, count: usize) -> Vec<f64> {
    let n = cum.len() - 1;
    let per = cum[n];
    let arc = |k: usize| (k / n) as f64 * per + cum[k % n];
    let s0 = arc(first);
    let total = arc(first + count) - s0;
    (0..=count)
        .map(|t| {
            if total > 0.0 {
                (arc(first + t) - s0) / total
            } else {
                t as f64 / count.max(1) as f64
            }
        })
        .collect()
}

/// Turns at most this (as the sine of the turning angle) count as going straight on.
pub(crate) const STRAIGHT_SINE: f64 = 1e-9;

/// Whether the outline of `ring` goes straight on at vertex `k`: both edges there have
/// length, point the same way, and turn by less than [`STRAIGHT_SINE`].
fn straight(ring: &[Point], k: usize) -> bool {
    let n = ring.len();
    let (prev, here, next) = (ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]);
    let (e1, e2) = (here - prev, next - here);
    let size = e1.hypot() * e2.hypot();
    size > 0.0 && e1.dot(e2) > 0.0 && e1.cross(e2).abs() <= STRAIGHT_SINE * size
}

/// Whether the span between corner matches at cells `from` and `to` (a lap further on when
/// `to` is not after `from`) advances by different numbers of vertices on the two keys, whose
/// laps are `lap`: then its straight vertices are spread by arc length. With no corner match
/// at all, every span is the whole lap.
fn spread_span(
    adv: &[(usize, usize)],
    from: Option<usize>,
    to: Option<usize>,
    lap: (usize, usize),
) -> bool {
    let (Some(from), Some(to)) = (from, to) else {
        return lap.0 != lap.1;
    };
    let (fa, fb) = adv[from];
    let (ta, tb) = if to > from {
        adv[to]
    } else {
        (adv[to].0 + lap.0, adv[to].1 + lap.1)
    };
    ta - fa != tb - fb
}

/// Builds the compatible rings along `path`.
pub(crate) fn build(path: &CyclicPath, a: &Working<'_>, b: &Working<'_>) -> Compatible {
    let len = path.steps.len();
    // Cumulative advances on each key at each cell.
    let mut adv = Vec::with_capacity(len + 1);
    let (mut da, mut db) = (0usize, 0usize);
    adv.push((0, 0));
    for step in &path.steps {
        let (x, y) = step.delta();
        da += x;
        db += y;
        adv.push((da, db));
    }
    let mut forced = vec![false; len];
    for &k in &path.forced {
        forced[k % len] = true;
    }
    let left_by_diagonal = |k: usize| path.steps[k] == Step::Diagonal;
    // A vertex where its key's outline goes straight on is no corner: its place along a side
    // is the drawing's accident (tools insert such points), so where the two keys have
    // different numbers of vertices between the same two corner matches, a match with such a
    // vertex anchors nothing and its vertices are spread by arc length like unmatched ones.
    // (With equal numbers, the points of one drawing moved into another pose, the path's
    // matches stand.)
    let (na, nb) = (a.ring.len(), b.ring.len());
    let straight_at = |k: usize| {
        straight(a.ring, (path.start.0 + adv[k].0) % na)
            || straight(b.ring, (path.start.1 + adv[k].1) % nb)
    };
    let anchors: Vec<usize> = (0..len)
        .filter(|&k| forced[k] || (left_by_diagonal(k) && !straight_at(k)))
        .collect();
    let spread = |k: usize| -> bool {
        // The corner matches before and after cell k (cyclically, a lap further on); the
        // anchors are in cell order, so a binary search finds them.
        let after = anchors.partition_point(|&c| c <= k);
        let before = after.checked_sub(1).or(anchors.len().checked_sub(1));
        let next = if after < anchors.len() { after } else { 0 };
        spread_span(
            &adv,
            before.map(|i| anchors[i]),
            anchors.get(next).copied(),
            (da, db),
        )
    };
    // Candidate matches, then drop the diagonal ones that share a vertex with a pin.
    let mut matches: Vec<usize> = Vec::new();
    for k in 0..len {
        let keep = forced[k] || (left_by_diagonal(k) && !(straight_at(k) && spread(k)));
        if !keep {
            continue;
        }
        if let Some(&top) = matches.last() {
            let shares = adv[k].0 == adv[top].0 || adv[k].1 == adv[top].1;
            if shares {
                if forced[k] && !forced[top] {
                    matches.pop();
                } else {
                    continue;
                }
            }
        }
        matches.push(k);
    }
    // The wrap-around pair (last → first + one lap).
    while matches.len() > 1 {
        let (first, last) = (matches[0], matches[matches.len() - 1]);
        let shares = adv[last].0 == adv[first].0 + da || adv[last].1 == adv[first].1 + db;
        if !shares {
            break;
        }
        if forced[last] {
            matches.remove(0);
        } else {
            matches.pop();
        }
    }
    if matches.is_empty() {
        matches.push(0);
    }

    let (cum_a, cum_b) = (cumulative_arc(a.ring), cumulative_arc(b.ring));
    let mut out = Compatible {
        a: Vec::new(),
        b: Vec::new(),
        origin_a: Vec::new(),
        origin_b: Vec::new(),
    };
    for (idx, &k1) in matches.iter().enumerate() {
        let (ia, ib) = (path.start.0 + adv[k1].0, path.start.1 + adv[k1].1);
        let (dna, dnb) = if idx + 1 < matches.len() {
            let k2 = matches[idx + 1];
            (adv[k2].0 - adv[k1].0, adv[k2].1 - adv[k1].1)
        } else {
            let k2 = matches[0];
            (adv[k2].0 + da - adv[k1].0, adv[k2].1 + db - adv[k1].1)
        };
        let mut push = |pa: Point, oa: Origin, pb: Point, ob: Origin| {
            out.a.push(pa);
            out.origin_a.push(oa);
            out.b.push(pb);
            out.origin_b.push(ob);
        };
        push(
            a.ring[ia % a.ring.len()],
            a.origin_vertex(ia),
            b.ring[ib % b.ring.len()],
            b.origin_vertex(ib),
        );
        if dna == 0 || dnb == 0 {
            // Cannot happen (consecutive matches advance on both keys); never index past the end.
            continue;
        }
        let fa = fractions(&cum_a, ia, dna);
        let fb = fractions(&cum_b, ib, dnb);
        // Fractions within 1e-12 merge, so a vertex after a merge may lie a little before the
        // other key's last vertex (when its edge is shorter than the tolerance): the parameters
        // are clamped onto the edge (`t` = 0, that vertex's point).
        let (mut p, mut q) = (1, 1);
        while p < dna || q < dnb {
            let x = if p < dna { fa[p] } else { f64::INFINITY };
            let y = if q < dnb { fb[q] } else { f64::INFINITY };
            if (x - y).abs() <= 1e-12 {
                push(
                    a.ring[(ia + p) % a.ring.len()],
                    a.origin_vertex(ia + p),
                    b.ring[(ib + q) % b.ring.len()],
                    b.origin_vertex(ib + q),
                );
                p += 1;
                q += 1;
            } else if x < y {
                // A's vertex p lands on B's edge q−1 → q of this piece.
                let span = fb[q] - fb[q - 1];
                let t = if span > 0.0 {
                    ((x - fb[q - 1]) / span).clamp(0.0, 1.0)
                } else {
                    0.5
                };
                push(
                    a.ring[(ia + p) % a.ring.len()],
                    a.origin_vertex(ia + p),
                    b.point_on(ib + q - 1, t),
                    b.origin_on(ib + q - 1, t),
                );
                p += 1;
            } else {
                let span = fa[p] - fa[p - 1];
                let t = if span > 0.0 {
                    ((y - fa[p - 1]) / span).clamp(0.0, 1.0)
                } else {
                    0.5
                };
                push(
                    a.point_on(ia + p - 1, t),
                    a.origin_on(ia + p - 1, t),
                    b.ring[(ib + q) % b.ring.len()],
                    b.origin_vertex(ib + q),
                );
                q += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn unmatched_vertices_spread_by_arc_length() {
        // A: a square. B: the same square with one extra vertex a quarter along its first side
        // and another at three quarters. Path: A's edge 0 maps to B's edges 0..3 (one diagonal,
        // two collapses), the other edges diagonally.
        let a = pts(&[(0., 0.), (4., 0.), (4., 4.), (0., 4.)]);
        let b = pts(&[(0., 0.), (1., 0.), (3., 0.), (4., 0.), (4., 4.), (0., 4.)]);
        let steps = vec![
            Step::Diagonal,
            Step::AlongB,
            Step::AlongB,
            Step::Diagonal,
            Step::Diagonal,
            Step::Diagonal,
        ];
        let path = CyclicPath {
            start: (0, 0),
            steps,
            forced: Vec::new(),
        };
        let (ia, ib) = ([0, 1, 2, 3], [0, 1, 2, 3, 4, 5]);
        let out = build(
            &path,
            &Working {
                ring: &a,
                input_index: &ia,
            },
            &Working {
                ring: &b,
                input_index: &ib,
            },
        );
        // Matches are the cells left diagonally: (0,0), (1,3), (2,4), (3,5).
        assert_eq!(out.a.len(), 6);
        assert_eq!(
            out.a,
            pts(&[(0., 0.), (1., 0.), (3., 0.), (4., 0.), (4., 4.), (0., 4.)])
        );
        assert_eq!(out.b, b);
        assert_eq!(
            out.origin_a[1],
            Origin::OnEdge {
                from: 0,
                to: 1,
                t: 0.25
            }
        );
        assert_eq!(
            out.origin_a[2],
            Origin::OnEdge {
                from: 0,
                to: 1,
                t: 0.75
            }
        );
        assert_eq!(out.origin_b[3], Origin::Vertex(3));
    }
}
