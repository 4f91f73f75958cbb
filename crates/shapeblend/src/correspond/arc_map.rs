//! Correspondences given as a map between arc-length fractions.
//!
//! The least-work programme matches vertices to vertices; the other matchings of this module
//! ([`super::Strategy::ArcLength`], [`super::Strategy::Turning`]) are found on *samples*
//! spaced evenly in arc length and say where each point of A goes along B. Such a matching is
//! a monotone map between arc fractions, `v = f(u)`: `u ∈ [0, 1)` the arc length from vertex 0
//! of A over A's perimeter, `v` the same on B. [`ArcMap`] holds it as knots `(u_k, v_k)`,
//! strictly increasing in both coordinates within one lap, joined by straight segments and
//! repeated with period `(1, 1)`; one knot is the uniform map `f(u) = u + v_0 − u_0`.
//!
//! [`from_map`] turns the map into two compatible rings *keeping every input vertex of both
//! keys*: each vertex of A at its fraction `u_i` is paired with the point of B at `f(u_i)`,
//! each vertex of B at `v_j` with the point of A at `f⁻¹(v_j)`; the pairs are put in order of
//! `u`, and a vertex of A and one of B that the map sends onto each other (within
//! [`MERGE_TOLERANCE`] of a lap in both fractions) become one pair of vertices. So a
//! resampled copy of a ring maps point for point onto the original, as least work's output
//! does (`compatible.rs`).

use kurbo::Point;

use super::compatible::{Compatible, Origin, Working};
use super::ring::{arc_to_edge, cumulative_arc};

/// Fractions of a lap (in both `u` and `v`) within which a vertex of A and a vertex of B that
/// the map sends onto each other are merged into one pair of vertices.
pub(crate) const MERGE_TOLERANCE: f64 = 1e-9;

/// A monotone map between the arc fractions of two closed rings, periodic with period
/// `(1, 1)` (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ArcMap {
    /// `(u, v)`, `u` in `[0, 1)` increasing, `v` increasing with `v_last < v_0 + 1`.
    knots: Vec<(f64, f64)>,
}

impl ArcMap {
    /// The uniform map `f(u) = u + offset`: A's vertex 0 goes to B's fraction `offset`.
    pub(crate) fn uniform(offset: f64) -> ArcMap {
        ArcMap {
            knots: vec![(0.0, offset.rem_euclid(1.0))],
        }
    }

    /// The map through `knots` (any order of laps is not allowed: `u` must increase within
    /// `[0, 1)`). Knots that do not increase strictly in both coordinates by more than
    /// [`MERGE_TOLERANCE`] over the last one kept are dropped; `None` when none is left.
    pub(crate) fn through(knots: &[(f64, f64)]) -> Option<ArcMap> {
        let mut kept: Vec<(f64, f64)> = Vec::with_capacity(knots.len());
        for &(u, v) in knots {
            if !(u.is_finite() && v.is_finite() && (0.0..1.0).contains(&u)) {
                continue;
            }
            match kept.last() {
                Some(&(pu, pv)) if !(u > pu + MERGE_TOLERANCE && v > pv + MERGE_TOLERANCE) => {}
                _ => kept.push((u, v)),
            }
        }
        // The lap must close: the last knot stays below the first plus one lap.
        while kept.len() > 1 {
            let (u0, v0) = kept[0];
            let &(ul, vl) = kept.last()?;
            if ul < u0 + 1.0 - MERGE_TOLERANCE && vl < v0 + 1.0 - MERGE_TOLERANCE {
                break;
            }
            kept.pop();
        }
        (!kept.is_empty()).then_some(ArcMap { knots: kept })
    }

    /// The knot `k` of the periodic extension (any integer `k`).
    fn knot(&self, k: isize) -> (f64, f64) {
        let n = self.knots.len() as isize;
        let lap = k.div_euclid(n);
        let (u, v) = self.knots[k.rem_euclid(n) as usize];
        (u + lap as f64, v + lap as f64)
    }

    /// Piecewise-linear interpolation of the periodic curve, by the first coordinate
    /// (`inverse` false) or the second.
    fn eval(&self, x: f64, inverse: bool) -> f64 {
        let pick = |p: (f64, f64)| if inverse { (p.1, p.0) } else { p };
        let (x0, _) = pick(self.knots[0]);
        let lap = (x - x0).div_euclid(1.0);
        let r = x - lap;
        // The segment [knot k, knot k + 1] of the first lap that contains r.
        let k = self.knots.partition_point(|&p| pick(p).0 <= r).max(1) - 1;
        let (xa, ya) = pick(self.knot(k as isize));
        let (xb, yb) = pick(self.knot(k as isize + 1));
        let y = if xb > xa {
            ya + (r - xa) / (xb - xa) * (yb - ya)
        } else {
            ya
        };
        y + lap
    }

    /// `f(u)`, unwrapped (any real `u`).
    pub(crate) fn forward(&self, u: f64) -> f64 {
        self.eval(u, false)
    }

    /// `f⁻¹(v)`, unwrapped (any real `v`).
    pub(crate) fn inverse(&self, v: f64) -> f64 {
        self.eval(v, true)
    }
}

/// One output pair: its fraction along A, and where each side comes from.
struct Event {
    u: f64,
    v: f64,
    vertex_a: Option<usize>,
    vertex_b: Option<usize>,
}

/// The point at fraction `s` (in `[0, 1)`) of a working ring, and its origin.
fn locate(w: &Working<'_>, cum: &[f64], s: f64) -> (Point, Origin) {
    let n = w.ring.len();
    let (k, t) = arc_to_edge(cum, s.rem_euclid(1.0) * cum[n]);
    let p = w.ring[k].lerp(w.ring[(k + 1) % n], t);
    let origin = Origin::OnEdge {
        from: w.input_index[k],
        to: w.input_index[(k + 1) % n],
        t,
    };
    (p, origin)
}

/// Two compatible rings along `map`, every vertex of both working rings kept (see the module
/// docs). The output starts at the pair of A's working vertex 0.
pub(crate) fn from_map(map: &ArcMap, a: &Working<'_>, b: &Working<'_>) -> Compatible {
    let (cum_a, cum_b) = (cumulative_arc(a.ring), cumulative_arc(b.ring));
    let (per_a, per_b) = (cum_a[a.ring.len()], cum_b[b.ring.len()]);
    let frac = |cum: &[f64], per: f64, k: usize| if per > 0.0 { cum[k] / per } else { 0.0 };
    let mut events: Vec<Event> = Vec::with_capacity(a.ring.len() + b.ring.len());
    for i in 0..a.ring.len() {
        let u = frac(&cum_a, per_a, i);
        events.push(Event {
            u,
            v: map.forward(u).rem_euclid(1.0),
            vertex_a: Some(i),
            vertex_b: None,
        });
    }
    for j in 0..b.ring.len() {
        let v = frac(&cum_b, per_b, j);
        events.push(Event {
            u: map.inverse(v).rem_euclid(1.0),
            v,
            vertex_a: None,
            vertex_b: Some(j),
        });
    }
    // In order along A (ties: A's vertex first, so merging sees the pair side by side).
    events.sort_by(|x, y| {
        x.u.total_cmp(&y.u)
            .then(x.vertex_a.is_none().cmp(&y.vertex_a.is_none()))
    });
    // Merge a vertex of A and a vertex of B that land on each other.
    let close = |x: f64, y: f64| {
        let d = (x - y).rem_euclid(1.0);
        d.min(1.0 - d) < MERGE_TOLERANCE
    };
    let mut merged: Vec<Event> = Vec::with_capacity(events.len());
    for e in events {
        if let Some(last) = merged.last_mut() {
            let pair = (last.vertex_a.is_some() && last.vertex_b.is_none() && e.vertex_b.is_some())
                || (last.vertex_b.is_some() && last.vertex_a.is_none() && e.vertex_a.is_some());
            if pair && close(last.u, e.u) && close(last.v, e.v) {
                last.vertex_a = last.vertex_a.or(e.vertex_a);
                last.vertex_b = last.vertex_b.or(e.vertex_b);
                continue;
            }
        }
        merged.push(e);
    }
    if merged.len() > 1 {
        let (first, last) = (&merged[0], &merged[merged.len() - 1]);
        let pair = (first.vertex_a.is_some() != last.vertex_a.is_some())
            && (first.vertex_b.is_some() != last.vertex_b.is_some());
        if pair && close(first.u, last.u) && close(first.v, last.v) {
            if let Some(last) = merged.pop() {
                merged[0].vertex_a = merged[0].vertex_a.or(last.vertex_a);
                merged[0].vertex_b = merged[0].vertex_b.or(last.vertex_b);
            }
        }
    }
    let mut out = Compatible {
        a: Vec::with_capacity(merged.len()),
        b: Vec::with_capacity(merged.len()),
        origin_a: Vec::with_capacity(merged.len()),
        origin_b: Vec::with_capacity(merged.len()),
    };
    for e in &merged {
        let (pa, oa) = match e.vertex_a {
            Some(i) => (a.ring[i], Origin::Vertex(a.input_index[i])),
            None => locate(a, &cum_a, e.u),
        };
        let (pb, ob) = match e.vertex_b {
            Some(j) => (b.ring[j], Origin::Vertex(b.input_index[j])),
            None => locate(b, &cum_b, e.v),
        };
        out.a.push(pa);
        out.origin_a.push(oa);
        out.b.push(pb);
        out.origin_b.push(ob);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn working(ring: &[Point]) -> (Vec<Point>, Vec<usize>) {
        (ring.to_vec(), (0..ring.len()).collect())
    }

    #[test]
    fn uniform_map_is_a_shift_and_its_inverse() {
        let m = ArcMap::uniform(0.25);
        assert!((m.forward(0.5) - 0.75).abs() < 1e-15);
        assert!((m.forward(0.9) - 1.15).abs() < 1e-15);
        assert!((m.inverse(0.75) - 0.5).abs() < 1e-15);
        assert!((m.forward(-0.5) - (-0.25)).abs() < 1e-15);
    }

    #[test]
    fn knots_interpolate_and_repeat_by_laps() {
        let m = ArcMap::through(&[(0.0, 0.1), (0.5, 0.3)]).unwrap();
        assert!((m.forward(0.25) - 0.2).abs() < 1e-15);
        // From (0.5, 0.3) to (1.0, 1.1).
        assert!((m.forward(0.75) - 0.7).abs() < 1e-15);
        assert!((m.forward(1.25) - 1.2).abs() < 1e-15);
        for u in [0.0, 0.1, 0.37, 0.5, 0.93] {
            assert!((m.inverse(m.forward(u)) - u).abs() < 1e-12, "{u}");
        }
        // Knots that do not increase are dropped.
        let m = ArcMap::through(&[(0.0, 0.1), (0.2, 0.05), (0.5, 0.3), (0.9, 1.2)]).unwrap();
        assert_eq!(m.knots, vec![(0.0, 0.1), (0.5, 0.3)]);
    }

    #[test]
    fn a_resampled_square_keeps_every_vertex_and_merges_the_shared_ones() {
        let sq = [(0., 0.), (2., 0.), (2., 2.), (0., 2.)].map(|(x, y)| Point::new(x, y));
        // The same square starting at (2, 0), with a midpoint on its first edge.
        let other =
            [(2., 0.), (2., 1.), (2., 2.), (0., 2.), (0., 0.)].map(|(x, y)| Point::new(x, y));
        let (ra, ia) = working(&sq);
        let (rb, ib) = working(&other);
        let wa = Working {
            ring: &ra,
            input_index: &ia,
        };
        let wb = Working {
            ring: &rb,
            input_index: &ib,
        };
        let out = from_map(&ArcMap::uniform(0.75), &wa, &wb);
        assert_eq!(out.a.len(), 5);
        for (p, q) in out.a.iter().zip(&out.b) {
            assert!(p.distance(*q) < 1e-12, "{p:?} {q:?}");
        }
        let vertices = out
            .origin_b
            .iter()
            .filter(|o| matches!(o, Origin::Vertex(_)))
            .count();
        assert_eq!(vertices, 5);
    }
}
