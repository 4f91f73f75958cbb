//! The in-place candidate of the default matching (`select.rs`, step 3).
//!
//! Every other candidate is found on the outlines alone and none knows where the keys stand.
//! Two poses of a limb whose root stays put while its bend reverses (an L and its mirror image)
//! are congruent with root and tip swapped: least work finds that rigid swap for free and the
//! normalised arc-length offset takes it too, though the root has not moved. The in-place
//! candidate pins the likeliest fixed point of the motion ([`in_place_pin`]) and lets least
//! work of limbs match the rest; `select.rs` says when it is built and when it replaces the
//! winner ([`STANDING`], [`IN_PLACE_GAIN`]).

use kurbo::Point;

use super::Correspondence;
use crate::metrics::turning_angles;
use crate::Ring;

/// A rigid part whose vertices move by at most this times the keys' perimeter (root mean
/// square) stands where it is: the keys share it ([`in_place_pin`]).
pub(crate) const STANDING: f64 = 1e-9;

/// How a matching's rigid part moves, for the in-place candidate.
#[derive(Clone, Copy)]
pub(super) struct RigidMotion {
    /// Root-mean-square displacement of its vertices.
    pub(super) displacement: f64,
    /// Whether the part is the whole ring.
    pub(super) whole: bool,
}

/// The rigid part of a matching ([`crate::placement::find_rigid_part`]) and how it moves.
pub(super) fn rigid_motion(c: &Correspondence) -> Option<RigidMotion> {
    let (a, b) = (Ring::new(c.a.clone()).ok()?, Ring::new(c.b.clone()).ok()?);
    crate::placement::find_rigid_part(&a, &b).map(|p| RigidMotion {
        displacement: p.displacement,
        whole: p.edges >= a.len(),
    })
}

/// A winner that moves the whole ring rigidly yields to the in-place candidate when that
/// moves its rigid part less than this fraction as far ([`in_place_pin`]).
pub(crate) const IN_PLACE_GAIN: f64 = 0.5;

/// Vertices turning by at least this (radians) are corners for [`in_place_pin`].
pub(crate) const IN_PLACE_CORNER: f64 = 0.5;

/// The pin of the **in-place** candidate: the nearest pair of like corners of the rings `a`,
/// `b` as they stand (vertex indices), or `None` when a ring has no corner.
///
/// The matchings found on the outlines alone ignore where the keys stand. Two poses of a limb
/// whose root stays put while its bend reverses (an L and its mirror image) are congruent
/// with root and tip swapped: least work finds that rigid swap for free and the normalised
/// arc-length offset takes it too, though the root has not moved. A corner that stays where
/// it is — a vertex of A and one of B that turn the same way by [`IN_PLACE_CORNER`] or more
/// and lie nearest each other in the plane — is the likeliest fixed point of the motion: it
/// is pinned, and least work of limbs matches the rest (module docs: when it is asked for and
/// when it replaces the winner).
pub(super) fn in_place_pin(a: &[Point], b: &[Point]) -> Option<(usize, usize)> {
    let (ta, tb) = (turning_angles(a), turning_angles(b));
    let corners = |t: &[f64]| -> Vec<usize> {
        (0..t.len())
            .filter(|&k| t[k].abs() >= IN_PLACE_CORNER)
            .collect()
    };
    let (ca, cb) = (corners(&ta), corners(&tb));
    let mut best: Option<(f64, usize, usize)> = None;
    for &i in &ca {
        for &j in &cb {
            if ta[i].signum() != tb[j].signum() {
                continue;
            }
            let d = a[i].distance_squared(b[j]);
            if best.is_none_or(|(e, _, _)| d < e) {
                best = Some((d, i, j));
            }
        }
    }
    best.map(|(_, i, j)| (i, j))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The in-place pin of an L bent down and the same L bent up about a root that stays at
    /// the origin: the root's corners (the nearest like corners), not the tips.
    #[test]
    fn the_in_place_pin_holds_the_root() {
        let pts = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect();
        // Counter-clockwise, root edge on the y axis from (0, −0.25) to (0, 0.25).
        let down: Vec<Point> = pts(&[
            (0.0, -0.25),
            (2.75, -0.25),
            (2.75, -3.0),
            (3.25, -3.0),
            (3.25, 0.25),
            (0.0, 0.25),
        ]);
        let up: Vec<Point> = down.iter().map(|p| Point::new(p.x, -p.y)).rev().collect();
        let (i, j) = in_place_pin(&down, &up).expect("both have corners");
        assert!(
            down[i].x == 0.0 && down[i].distance(up[j]) < 1e-12,
            "{i} {j}"
        );
    }
}
