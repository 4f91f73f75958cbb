//! The working rings of the matchings found on samples or by shifts (`select.rs`,
//! `shared.rs`): A as given, B in A's winding, with the input index of each vertex, and the
//! correspondences made from a map between arc fractions or a cyclic shift.

use kurbo::Point;

use super::arc_map::{from_map, ArcMap};
use super::compatible::{Origin, Working};
use super::{correspond_by_index, working_order, CorrespondOptions, Correspondence};

/// The working rings of a map-based matching: A as given, B reversed when the orientations
/// differ (and [`CorrespondOptions::allow_reverse`]), with the input index of each vertex.
pub(super) struct Keys {
    pub(super) a: Vec<Point>,
    pub(super) index_a: Vec<usize>,
    pub(super) b: Vec<Point>,
    pub(super) index_b: Vec<usize>,
    pub(super) reversed: bool,
}

impl Keys {
    pub(super) fn new(a: &[Point], b: &[Point], opts: &CorrespondOptions) -> Keys {
        let (reversed, index_b) = working_order(a, b, opts.allow_reverse);
        Keys {
            a: a.to_vec(),
            index_a: (0..a.len()).collect(),
            b: index_b.iter().map(|&k| b[k]).collect(),
            index_b,
            reversed,
        }
    }

    /// The correspondence along `map`, its work measured vertex to vertex on the output.
    pub(super) fn along(&self, map: &ArcMap, opts: &CorrespondOptions) -> Correspondence {
        let out = from_map(
            map,
            &Working {
                ring: &self.a,
                input_index: &self.index_a,
            },
            &Working {
                ring: &self.b,
                input_index: &self.index_b,
            },
        );
        let work =
            correspond_by_index(&out.a, &out.b, &opts.work).map_or(f64::INFINITY, |c| c.work);
        let start = match (out.origin_a.first(), out.origin_b.first()) {
            (Some(Origin::Vertex(i)), Some(Origin::Vertex(j))) => (*i, *j),
            _ => (0, self.index_b[0]),
        };
        Correspondence {
            a: out.a,
            b: out.b,
            origin_a: out.origin_a,
            origin_b: out.origin_b,
            reversed_b: self.reversed,
            work,
            start,
        }
    }

    /// Vertex `i` of A to vertex `i + s` of the working B.
    pub(super) fn shifted(&self, s: usize, opts: &CorrespondOptions) -> Correspondence {
        let n = self.b.len();
        let b: Vec<Point> = (0..n).map(|i| self.b[(i + s) % n]).collect();
        let origin_b: Vec<Origin> = (0..n)
            .map(|i| Origin::Vertex(self.index_b[(i + s) % n]))
            .collect();
        let work = correspond_by_index(&self.a, &b, &opts.work).map_or(f64::INFINITY, |c| c.work);
        Correspondence {
            a: self.a.clone(),
            b,
            origin_a: (0..self.a.len()).map(Origin::Vertex).collect(),
            origin_b,
            reversed_b: self.reversed,
            work,
            start: (0, self.index_b[s % n]),
        }
    }
}
