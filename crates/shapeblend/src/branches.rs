//! Reconciling the turning-angle branches of two keys.
//!
//! Each turning angle is wrapped into (−π, π], so a vertex that turns by almost π on one key
//! may be read as turning by almost −π on the other — a cusp or a fold, not a real change.
//! When that happens the two keys get different turning numbers, `Σ θ_Ai ≠ Σ θ_Bi`, and the
//! interpolated polygon (eq. 4) would wind a wrong number of times. We move the fewest
//! vertices' angles of the second key by ±2π so that the sums agree, choosing the vertices
//! whose difference `|θ_Ai − θ_Bi|` shrinks most. Moving an angle by 2π does not change the key
//! itself (directions are unchanged modulo 2π), only how its angles are interpolated.

use std::f64::consts::TAU;

/// Move `k = w_A − w_B` angles of `theta_b` by `2π·sign(k)` so that both sums agree.
/// Returns the number of vertices moved.
pub(crate) fn reconcile(theta_a: &[f64], theta_b: &mut [f64], w_a: i32, w_b: i32) -> usize {
    let k = w_a - w_b;
    if k == 0 {
        return 0;
    }
    let step = TAU * f64::from(k.signum());
    // Gain of moving vertex j: |d_j| − |d_j − step| with d_j = θ_Aj − θ_Bj.
    let mut order: Vec<(f64, usize)> = theta_a
        .iter()
        .zip(theta_b.iter())
        .enumerate()
        .map(|(j, (a, b))| {
            let d = a - b;
            (d.abs() - (d - step).abs(), j)
        })
        .collect();
    order.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
    let moves = k.unsigned_abs() as usize;
    for &(_, j) in order.iter().take(moves) {
        theta_b[j] += step;
    }
    moves.min(order.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn moves_the_vertex_read_on_the_other_branch() {
        // Vertex 2 turns by +0.99π on A but is read as −0.99π on B.
        let a = [0.5 * PI, 0.51 * PI, 0.99 * PI];
        let mut b = [0.5 * PI, 0.51 * PI, -0.99 * PI];
        let moved = reconcile(&a, &mut b, 1, 0);
        assert_eq!(moved, 1);
        assert!((b[2] - 1.01 * PI).abs() < 1e-12);
        assert_eq!(b[0], 0.5 * PI);
    }
}
