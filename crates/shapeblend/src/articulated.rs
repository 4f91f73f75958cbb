//! Articulated limbs: shapes whose true in-between is known.
//!
//! A limb is a chain of rigid segments of given lengths and one width, joined at joints. A
//! [`Pose`] gives the direction of the first segment and the bend at each joint. Its outline
//! ([`Limb::outline`]) walks out along the right side of the chain, round the tip cap, and back
//! along the left side and round the base cap (counter-clockwise in a y-up frame); at a joint
//! both sides meet at the miter point. Because the outline's vertex layout does not depend on
//! the pose, two poses are compatible rings with a known correspondence, and the *true*
//! in-between at `t` is the outline of the pose whose angles are interpolated
//! ([`Pose::lerp`]). That is the benchmark the paper's figures argue by: a rotating arm should
//! not wither.

use std::f64::consts::PI;

use kurbo::{Point, Vec2};

/// End caps of a limb.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cap {
    /// Square ends.
    Flat,
    /// Half-discs approximated by this many interior points.
    Round(usize),
}

/// A chain of rigid segments.
#[derive(Clone, Debug, PartialEq)]
pub struct Limb {
    /// Where the first segment starts.
    pub origin: Point,
    /// Segment lengths.
    pub segments: Vec<f64>,
    /// Width of every segment.
    pub width: f64,
    /// End caps.
    pub cap: Cap,
    /// Pieces each side of each segment is divided into (≥ 1).
    pub pieces: usize,
}

/// Angles of a limb.
#[derive(Clone, Debug, PartialEq)]
pub struct Pose {
    /// Direction of the first segment, radians from the x-axis.
    pub base: f64,
    /// Bend at each joint (one fewer than the segments), counter-clockwise positive.
    pub joints: Vec<f64>,
}

impl Pose {
    /// The pose whose angles are interpolated: the true in-between.
    pub fn lerp(&self, other: &Pose, t: f64) -> Pose {
        Pose {
            base: self.base + t * (other.base - self.base),
            joints: self
                .joints
                .iter()
                .zip(&other.joints)
                .map(|(a, b)| a + t * (b - a))
                .collect(),
        }
    }
}

impl Limb {
    /// A limb of `segments` with the given width, flat caps and one piece per side.
    pub fn new(segments: Vec<f64>, width: f64) -> Limb {
        Limb {
            origin: Point::ZERO,
            segments,
            width,
            cap: Cap::Flat,
            pieces: 1,
        }
    }

    /// Joint positions (the chain's skeleton) and segment directions for `pose`.
    pub fn skeleton(&self, pose: &Pose) -> (Vec<Point>, Vec<Vec2>) {
        let mut dirs = Vec::with_capacity(self.segments.len());
        let mut angle = pose.base;
        let mut joints = vec![self.origin];
        for (k, &len) in self.segments.iter().enumerate() {
            if k > 0 {
                angle += pose.joints.get(k - 1).copied().unwrap_or(0.0);
            }
            let d = Vec2::from_angle(angle);
            dirs.push(d);
            let last = joints[joints.len() - 1];
            joints.push(last + len * d);
        }
        (joints, dirs)
    }

    /// Whether the outline of `pose` is a simple ring: every joint bends by at most 150°
    /// and every segment's inner side keeps at least 5 % of its length after the miters at
    /// both ends (`L_k − h·(|tan(β_{k−1}/2)| + |tan(β_k/2)|) ≥ 0.05·L_k`).
    pub fn is_valid(&self, pose: &Pose) -> bool {
        let h = 0.5 * self.width;
        let m = self.segments.len();
        let miter = |j: Option<&f64>| j.map_or(0.0, |b| (0.5 * b).tan().abs());
        let joints_ok = pose.joints.len() + 1 == m
            && pose
                .joints
                .iter()
                .all(|b| b.abs() <= 150f64.to_radians() + 1e-12);
        joints_ok
            && (0..m).all(|k| {
                let before = if k > 0 {
                    miter(pose.joints.get(k - 1))
                } else {
                    0.0
                };
                let after = miter(pose.joints.get(k));
                self.segments[k] - h * (before + after) >= 0.05 * self.segments[k]
            })
    }

    /// The outline of the limb in `pose` (counter-clockwise, y-up).
    pub fn outline(&self, pose: &Pose) -> Vec<Point> {
        let (joints, dirs) = self.skeleton(pose);
        let h = 0.5 * self.width;
        let m = dirs.len();
        let normal = |d: Vec2| Vec2::new(-d.y, d.x);
        // Offset of the left side at joint j (0 = base, m = tip), miter at inner joints.
        let offset = |j: usize| -> Vec2 {
            if j == 0 {
                h * normal(dirs[0])
            } else if j == m {
                h * normal(dirs[m - 1])
            } else {
                let (a, b) = (normal(dirs[j - 1]), normal(dirs[j]));
                h * (a + b) / (1.0 + a.dot(b))
            }
        };
        let pieces = self.pieces.max(1);
        let mut out = Vec::new();
        // Right side, base to tip.
        for j in 0..m {
            let (p, q) = (joints[j] - offset(j), joints[j + 1] - offset(j + 1));
            for s in 0..pieces {
                out.push(p.lerp(q, s as f64 / pieces as f64));
            }
        }
        self.cap_points(&mut out, joints[m], dirs[m - 1], h, false);
        // Left side, tip to base.
        for j in (1..=m).rev() {
            let (p, q) = (joints[j] + offset(j), joints[j - 1] + offset(j - 1));
            for s in 0..pieces {
                out.push(p.lerp(q, s as f64 / pieces as f64));
            }
        }
        self.cap_points(&mut out, joints[0], dirs[0], h, true);
        out
    }

    /// Points of a cap at `centre`, after the corner already pushed; `base` caps face −d.
    fn cap_points(&self, out: &mut Vec<Point>, centre: Point, d: Vec2, h: f64, base: bool) {
        let start = d.angle() + if base { PI / 2.0 } else { -PI / 2.0 };
        let corner = centre + h * Vec2::from_angle(start);
        out.push(corner);
        if let Cap::Round(k) = self.cap {
            for i in 1..=k {
                let a = start + PI * i as f64 / (k + 1) as f64;
                out.push(centre + h * Vec2::from_angle(a));
            }
        }
    }
}

/// A pair of poses of one limb with about `n` vertices (at least 20), for timing: three
/// segments of lengths 3, 2.5 and 2, width 0.6, round caps of 6 points, each side divided into
/// as many pieces as make up `n`; the limb swings by 90° while its joints bend by 60° and
/// 100°. Returns the limb and the two poses; the outline has `6·pieces + 14` vertices
/// (two sides of three segments, two caps of a corner and 6 points each).
pub fn timing_limb(n: usize) -> (Limb, Pose, Pose) {
    let pieces = n.saturating_sub(14).div_ceil(6).max(1);
    let limb = Limb {
        cap: Cap::Round(6),
        pieces,
        ..Limb::new(vec![3.0, 2.5, 2.0], 0.6)
    };
    let a = Pose {
        base: 0.0,
        joints: vec![0.0, 0.0],
    };
    let b = Pose {
        base: std::f64::consts::FRAC_PI_2,
        joints: vec![60f64.to_radians(), 100f64.to_radians()],
    };
    (limb, a, b)
}

/// One case of the articulated benchmark: a limb in two poses.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchmarkCase {
    /// Short name, e.g. `arm2-flat`.
    pub name: &'static str,
    /// The limb.
    pub limb: Limb,
    /// First key pose.
    pub a: Pose,
    /// Second key pose.
    pub b: Pose,
}

/// Blend parameters at which the benchmark measures the error.
pub const BENCHMARK_TIMES: [f64; 5] = [0.1, 0.25, 0.5, 0.75, 0.9];

impl BenchmarkCase {
    /// Outline of the first key.
    pub fn key_a(&self) -> Vec<Point> {
        self.limb.outline(&self.a)
    }

    /// Outline of the second key.
    pub fn key_b(&self) -> Vec<Point> {
        self.limb.outline(&self.b)
    }

    /// The second key as users give it: [`resampled`] (points added on its sides, its start
    /// moved), so that no vertex correspondence is given.
    pub fn key_b_resampled(&self) -> Vec<Point> {
        resampled(&self.key_b())
    }

    /// The true in-between at `t`: the outline of the interpolated pose.
    pub fn truth(&self, t: f64) -> Vec<Point> {
        self.limb.outline(&self.a.lerp(&self.b, t))
    }

    /// Total length of the limb's skeleton, the scale of [`Self::error`].
    pub fn scale(&self) -> f64 {
        self.limb.segments.iter().sum()
    }

    /// The error of an in-between `points` at `t`: the largest distance between a vertex and
    /// its true position after moving both outlines' area centroids to the origin (no
    /// rotation is removed: orientation is part of the blend), divided by [`Self::scale`].
    pub fn error(&self, points: &[Point], t: f64) -> f64 {
        let truth = self.truth(t);
        shape_error(points, &truth) / self.scale()
    }
}

/// `ring` with a point added in the middle of every third edge and two (at a third and two
/// thirds) on every fifth, its start moved by a third of the new vertex count: the same
/// outline as drawing tools would key it, with no vertex correspondence to the original.
pub fn resampled(ring: &[Point]) -> Vec<Point> {
    let n = ring.len();
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        out.push(p);
        if i % 5 == 4 {
            out.push(p.lerp(q, 1.0 / 3.0));
            out.push(p.lerp(q, 2.0 / 3.0));
        } else if i % 3 == 1 {
            out.push(p.lerp(q, 0.5));
        }
    }
    let shift = out.len() / 3;
    out.rotate_left(shift);
    out
}

/// Largest vertex distance between two outlines with the same vertex count after moving both
/// area centroids to the origin.
pub fn shape_error(points: &[Point], truth: &[Point]) -> f64 {
    let c = crate::ring::area_centroid(points);
    let ct = crate::ring::area_centroid(truth);
    points
        .iter()
        .zip(truth)
        .map(|(p, q)| ((*p - c) - (*q - ct)).hypot())
        .fold(0.0, f64::max)
}

/// The articulated benchmark: limbs with 1 to 8 joints, thin and wide, flat and round caps,
/// one or several pieces per side, small and large bends (up to 150°), bends that reverse,
/// and the over-stretch cases where the edge tweak changes lengths by more than half.
///
/// Every case's outline is a simple counter-clockwise ring in both poses (the inner side of
/// every joint keeps a positive length), so the true in-between is well defined.
pub fn benchmark_cases() -> Vec<BenchmarkCase> {
    use std::f64::consts::FRAC_PI_2;
    let deg = |d: f64| d.to_radians();
    let limb = |segments: Vec<f64>, width: f64, cap: Cap, pieces: usize| Limb {
        origin: Point::ZERO,
        segments,
        width,
        cap,
        pieces,
    };
    let pose = |base: f64, joints: Vec<f64>| Pose { base, joints };
    vec![
        BenchmarkCase {
            name: "arm2-flat",
            limb: limb(vec![3.0, 2.5], 0.6, Cap::Flat, 1),
            a: pose(0.0, vec![0.0]),
            b: pose(FRAC_PI_2, vec![deg(120.0)]),
        },
        BenchmarkCase {
            name: "arm2-round",
            limb: limb(vec![3.0, 2.5], 0.6, Cap::Round(6), 4),
            a: pose(0.0, vec![deg(10.0)]),
            b: pose(deg(60.0), vec![deg(110.0)]),
        },
        BenchmarkCase {
            name: "arm2-wide-150",
            limb: limb(vec![2.0, 2.0], 0.8, Cap::Round(4), 2),
            a: pose(0.0, vec![0.0]),
            b: pose(deg(30.0), vec![deg(150.0)]),
        },
        BenchmarkCase {
            name: "arm2-reverse",
            limb: limb(vec![3.0, 3.0], 0.5, Cap::Flat, 3),
            a: pose(0.0, vec![deg(-100.0)]),
            b: pose(deg(-20.0), vec![deg(100.0)]),
        },
        BenchmarkCase {
            name: "leg3",
            limb: limb(vec![2.0, 2.0, 0.8], 0.5, Cap::Round(3), 2),
            a: pose(deg(-90.0), vec![deg(10.0), deg(-10.0)]),
            b: pose(deg(-60.0), vec![deg(80.0), deg(-70.0)]),
        },
        BenchmarkCase {
            name: "finger4-curl",
            limb: limb(vec![1.2, 1.0, 0.8, 0.6], 0.4, Cap::Round(5), 2),
            a: pose(0.0, vec![0.0, 0.0, 0.0]),
            b: pose(0.0, vec![deg(70.0), deg(80.0), deg(60.0)]),
        },
        BenchmarkCase {
            name: "snake6-wave",
            limb: limb(vec![1.0; 6], 0.3, Cap::Round(4), 2),
            a: pose(
                0.0,
                vec![deg(35.0), deg(-35.0), deg(35.0), deg(-35.0), deg(35.0)],
            ),
            b: pose(
                0.0,
                vec![deg(-35.0), deg(35.0), deg(-35.0), deg(35.0), deg(-35.0)],
            ),
        },
        BenchmarkCase {
            name: "coil9",
            limb: limb(vec![1.0; 9], 0.25, Cap::Flat, 1),
            a: pose(0.0, vec![0.0; 8]),
            b: pose(0.0, vec![deg(40.0); 8]),
        },
        BenchmarkCase {
            name: "zigzag3-wide",
            limb: limb(vec![2.0, 1.5, 2.0], 1.0, Cap::Flat, 1),
            a: pose(0.0, vec![0.0, 0.0]),
            b: pose(0.0, vec![deg(100.0), deg(-100.0)]),
        },
        // Over-stretch cases, found by a random search over limbs (rounded): the edge tweak
        // pushes some length well outside the range of its key lengths.
        BenchmarkCase {
            name: "stretch3-a",
            limb: limb(vec![0.596, 2.122, 1.757], 0.731, Cap::Round(1), 2),
            a: pose(0.0, vec![-1.699, -1.337]),
            b: pose(-1.244, vec![-0.710, -1.978]),
        },
        BenchmarkCase {
            name: "stretch3-b",
            limb: limb(vec![1.912, 1.772, 1.438], 1.492, Cap::Flat, 1),
            a: pose(0.0, vec![-1.782, -1.069]),
            b: pose(0.969, vec![-0.835, -1.971]),
        },
        BenchmarkCase {
            name: "stretch4-c",
            limb: limb(vec![2.254, 1.112, 1.545, 1.166], 1.129, Cap::Round(3), 1),
            a: pose(0.0, vec![0.599, -1.908, -0.570]),
            b: pose(-0.184, vec![-0.601, -0.968, -1.808]),
        },
        BenchmarkCase {
            name: "stretch6-d",
            limb: limb(
                vec![2.223, 1.213, 2.126, 2.280, 0.771, 1.198],
                0.799,
                Cap::Round(2),
                2,
            ),
            a: pose(0.0, vec![0.461, 1.649, 0.168, 1.433, 0.741]),
            b: pose(0.345, vec![-1.061, 0.019, 1.719, -0.282, 0.911]),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ring::Ring;

    #[test]
    fn timing_limb_has_the_stated_vertex_count() {
        for n in [0, 20, 230, 10_000, 1_000_000] {
            let (limb, a, _) = timing_limb(n);
            let count = limb.outline(&a).len();
            assert_eq!(count, 6 * limb.pieces + 14);
            assert!(count >= n && count < n.max(20) + 6, "{n}: {count}");
        }
    }

    #[test]
    fn outline_is_a_valid_counter_clockwise_ring() {
        let limb = Limb {
            cap: Cap::Round(4),
            pieces: 3,
            ..Limb::new(vec![3.0, 2.0], 0.5)
        };
        let pose = Pose {
            base: 0.3,
            joints: vec![1.2],
        };
        let ring = Ring::new(limb.outline(&pose)).unwrap();
        assert!(ring.signed_area() > 0.0);
        // Straight limb with flat caps: a 5 × 0.5 rectangle.
        let straight = Limb::new(vec![3.0, 2.0], 0.5).outline(&Pose {
            base: 0.0,
            joints: vec![0.0],
        });
        let r = Ring::new(straight).unwrap();
        assert!((r.signed_area() - 2.5).abs() < 1e-12);
    }
}
