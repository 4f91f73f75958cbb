//! The edge-tweak frame in eight lanes: eq. 3–5, 9–18 and the placement in two or three
//! passes that the compiler runs eight edges at a time.
//!
//! *Why one long file:* the passes below share the layout of the rows (lanes, pads, stored
//! units) and are written against each other; a fifth of the file is the tests that compare
//! them with the reference path.
//!
//! A frame of the edge tweak is a few sums and a walk. The sums of eq. 10–14 can be split
//! any way; the walk `P_{i+1} = P_i + L_i·d_i` (eq. 18) is a prefix sum, one long chain of
//! dependent additions. Both split the same way: deal the `n` edges into [`LANES`] lanes of
//! `m = ⌈n/8⌉` consecutive edges (lane `j` holds edges `j·m … j·m + m − 1`; the last lanes
//! are padded with edges of direction zero, which add nothing) and store them row by row,
//! so that row `k` holds edge `k` of every lane. A row is one SIMD vector (AVX-512) or two
//! (AVX2), and each lane's walk is a chain of its own.
//!
//! 1. **Directions, lengths and sums.** For every edge `α_i = α̃_Ai + t·(ρ_i + σ)`
//!    (eq. 3–4 with eq. 8; `σ` is the frame spin rate of the placement, folded into `ρ_i`),
//!    `d_i = (cos α_i, sin α_i)`: the directions at the nearest of a few reference times
//!    `t_r` (kept with the keys) turned by the sine and cosine of `(t − t_r)·(ρ_i + σ)`,
//!    which needs no range reduction while it is at most `π/4` (for every `t` between the
//!    keys; see [`MAX_REFERENCES`]; rings of up to [`REFERENCE_MAX_EDGES`] edges); else the
//!    branch-free sine and cosine of [`crate::trig`] of `α_i` itself. Then
//!    `L̄_i = L_Ai + t·(L_Bi − L_Ai)` (eq. 5), and per lane the sums
//!    `E_j, F_j, G_j` (eq. 10–12, with the scaled weights of [`EdgeTweak`]) and
//!    `Σ L̄_i·d_i` (half of eq. 13–14), all in the one pass that computes the directions.
//! 2. **Multipliers and lane starts.** The lanes' sums add up to eq. 9, solved by eq. 15–16.
//!    Eq. 17 is linear in the direction, so the closed edges of lane `j` sum to
//!    `Σ L̄_i·d_i − ½·(λ₁E_j + λ₂F_j, λ₁F_j + λ₂G_j)` without another pass: lane `j` starts
//!    where the lanes before it end, lane 0 at the origin.
//! 3. **Walk.** Each lane applies eq. 17 and walks (eq. 18) from its start, writing the
//!    vertices in ring order and summing the area moments `Σ P_i × P_{i+1}` and
//!    `Σ (P_i + P_{i+1})·(P_i × P_{i+1})` (for the area centroid), the largest tweak
//!    and the diagnostics.
//! 4. **Place.** When the angle line turns no vertex (`mean`: its rotation is already in
//!    the spin, section 3) and the anchor is not `P_0`, the anchor follows from the sums,
//!    and a last pass moves the vertices into place. Other angle lines take the vertices
//!    unplaced, and [`crate::placement`] places them as after the plain walk.
//!
//! Nothing a frame computes is kept for the next: a frame is a function of `t` alone, bit
//! for bit, whatever frames came before: the blend keeps only what depends on the keys (the
//! rows and the references' directions), and nothing is cached.
//!
//! **The weights are folded into the data.** With `u_i = √w_i` (the scaled weight of
//! eq. 7), the kernel keeps every direction as `u_i·d_i` and every length as `L/u_i`. Then
//! eq. 10–12 are `Σ (u_i cos α_i)²`, …, eq. 13–14 are `Σ (L̄_i/u_i)·(u_i cos α_i)`, …,
//! eq. 17 over `u_i` is `S_i/u_i = μ·(u_i·d_i)`, whose ratio to `L̄_i/u_i` is that of `S_i`
//! to `L̄_i`, and the edge of eq. 18 is `(L_i/u_i)·(u_i·d_i)`. So step 1 reads no weight
//! and multiplies by none, and the walk reads `u_i` only for `|S_i|` (a diagnostic). Every
//! `u_i ≥ 10⁻⁴` (eq. 7's `L_tol`), so no stored length is magnified beyond `10⁴`.
//!
//! **Folds.** The walk keeps each lane's shortest closed length (one `min` a row) rather
//! than a count; the pads' lengths are positive. Only when the shortest is not positive, or
//! a lane ends at a point that is not finite (a NaN length), a scan with the walk's own
//! arithmetic ([`non_positive_lengths`]) counts the folded edges and finds the first.
//!
//! Lengths are stored divided by a power of two near the keys' perimeter, so that the
//! moments (cubic in the size) neither overflow for huge shapes nor underflow for tiny
//! ones; the last pass multiplies back, exactly. When the translation is known before the
//! walk (the anchor `P_0`, where lane 0 starts, with the `mean` angle line), the walk writes
//! every vertex in real units and in place, skips the moments, and there is no last pass.
//!
//! The passes are compiled for AVX-512, for AVX2 with FMA and for the baseline of the
//! target, and the best the processor has is chosen at run time (the `multiversion`
//! crate). With FMA the products and sums are fused ([`crate::trig::sin_cos_fused`]), so a
//! frame differs from the baseline's in the last bits (tests bound the difference from the
//! plain path at 10⁻¹³ of the size); lanes are summed in a fixed order, so on one machine a
//! frame is reproducible.

use kurbo::{Affine, Point, Vec2};
use multiversion::multiversion;
use multiversion::target::target_cfg_f;

use super::edge_tweak::{EdgeTweak, Multipliers};
use crate::ring::is_flat;
use crate::trig;

/// Edges processed side by side: eight `f64`, one AVX-512 register.
pub(crate) const LANES: usize = 8;

/// The keys' data of a blend dealt into lanes (see the [module docs](self)).
#[derive(Clone, Debug)]
pub(crate) struct LaneTweak {
    n: usize,
    /// Edges per lane.
    m: usize,
    /// The power of two the stored lengths are divided by.
    scale: f64,
    /// `α̃_Ai`, row by row.
    da: Vec<f64>,
    /// `ρ_i + σ = α̃_Bi − α̃_Ai + σ`.
    rot: Vec<f64>,
    /// `L_Ai / (scale·u_i)`.
    la: Vec<f64>,
    /// `(L_Bi − L_Ai) / (scale·u_i)`.
    dl: Vec<f64>,
    /// `u_i = L_ABi / max L_AB`, the square roots of the scaled weights of eq. 7 (see
    /// [`LaneTweak::new`]; pads: 0).
    u: Vec<f64>,
    /// The directions at `K` reference times `(2j + 1)/(2K)`, times `u_i`, for step 1
    /// without range reduction (see [`MAX_REFERENCES`]).
    references: Vec<Reference>,
    /// `max |ρ_i + σ|`, how fast the fastest direction turns with `t` (NaN if some rate is).
    max_rate: f64,
    /// The keys' perimeters `Σ L_A`, `Σ L_B`, stored units.
    perimeter_a: f64,
    perimeter_b: f64,
}

/// The sizes `|1 − t|·Σ L_A + |t|·Σ L_B` of a frame, in stored units, that the lane kernel
/// takes: their cubes (the area moments) stay within `2^±900`, far from overflow and
/// underflow. Frames outside take the plain path.
const STORED_SIZE_RANGE: (f64, f64) = (4.909_093_465_297_727e-91, 2.037_035_976_334_486e90); // 2^∓300

/// The most reference times a [`LaneTweak`] keeps every direction at.
///
/// A frame at `t` turns the directions of the nearest reference `t_r` by
/// `(t − t_r)·(ρ_i + σ)`, which the sine and cosine take without range reduction when no
/// edge turns more than `π/4`. `K` references at `(2j + 1)/(2K)` are at most `1/(2K)` from
/// any `t` of `[0, 1]`, so `K = ⌈2·max |ρ_i + σ|/π⌉` of them serve every frame between the
/// keys; 4 (16 bytes an edge each) serve rings whose edges turn up to `2π` between the keys,
/// and frames beyond the reach of the references reduce the angles instead.
const MAX_REFERENCES: usize = 4;

/// The most edges for which a [`LaneTweak`] keeps reference directions.
///
/// Turning a reference reads 8 bytes an edge more than reducing the angles (a cosine and a
/// sine instead of an angle), and saves a quarter of the arithmetic. While a frame's arrays
/// stay in the L2 cache the arithmetic is what costs; beyond, the bytes are (the crossing
/// point, measured with `shapeblend bench`: `BENCHMARKS.md`, *Speed: notes by date*). Larger
/// rings reduce the angles, and keep no references (which also saves their memory).
const REFERENCE_MAX_EDGES: usize = 24_576;

/// Every direction at one reference time, row by row, and the sums of step 1 near it.
#[derive(Clone, Debug)]
struct Reference {
    at: f64,
    c: Vec<f64>,
    s: Vec<f64>,
}

/// Working buffers of [`LaneTweak::frame`]: directions, row by row, and the vertices of
/// lanes with pads.
#[derive(Clone, Debug, Default)]
pub(crate) struct LaneScratch {
    c: Vec<f64>,
    s: Vec<f64>,
    /// The vertices of the lanes that hold pads (the last ones), `m` per lane.
    tail: Vec<Point>,
}

/// What the walk of a frame summed, and the unplaced vertices, for the placement.
#[derive(Clone, Copy, Debug)]
pub(crate) struct WalkSums<'a> {
    /// `Σ P_i × P_{i+1}` (twice the signed area), stored units.
    area2: f64,
    /// `Σ (P_i + P_{i+1})·(P_i × P_{i+1})`, both coordinates (6·area·centroid), stored units.
    moment: Vec2,
    /// An upper bound on the perimeter `Σ |L_i|`, stored units:
    /// `|1 − t|·Σ L_A + |t|·Σ L_B + n·max |S_i|` (eq. 5 and the triangle inequality).
    perimeter_bound: f64,
    /// The vertices, stored units, `P_0` at the origin.
    unplaced: &'a [Point],
    /// The stored units' size in real units.
    scale: f64,
}

impl WalkSums<'_> {
    /// Vertex `k` (which must exist).
    pub(crate) fn vertex(&self, k: usize) -> Point {
        (self.unplaced[k].to_vec2() * self.scale).to_point()
    }

    /// The mean of the vertices (a pass over them, summed in order).
    pub(crate) fn vertex_mean(&self) -> Point {
        let sum = self
            .unplaced
            .iter()
            .fold(Vec2::ZERO, |s, p| s + p.to_vec2());
        (sum * (self.scale / self.unplaced.len().max(1) as f64)).to_point()
    }

    /// The area centroid, or `None` for a flat polygon (`|A| ≤ 10⁻¹⁴·perimeter²`, the rule
    /// of [`crate::ring::DEGENERATE_AREA`], with the perimeter of the vertices as
    /// [`crate::placement`] measures it; decided by the walk's bound on it when that
    /// suffices, as it does for any polygon that is not nearly flat).
    pub(crate) fn centroid(&self) -> Option<Point> {
        let area = 0.5 * self.area2;
        let n = self.unplaced.len();
        if n < 3 || area.is_nan() {
            return None;
        }
        let flat = is_flat(area, self.perimeter_bound, || {
            let p = self.unplaced;
            let mut per = (p[0] - p[n - 1]).hypot();
            for w in p.windows(2) {
                per += (w[1] - w[0]).hypot();
            }
            per
        });
        (!flat).then(|| (self.moment / (3.0 * self.area2) * self.scale).to_point())
    }
}

/// The outcome of [`LaneTweak::frame`]'s walk, before writing.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LaneReport {
    /// `Σ L̄_i·d_i`, real units.
    pub(crate) gap: Vec2,
    /// `max |S_i| / |L̄_i|`.
    pub(crate) max_relative: f64,
    /// `max |S_i|`, real units.
    pub(crate) max_change: f64,
    /// Edges whose closed length is not positive (or not a number).
    pub(crate) non_positive: usize,
    /// The first of them.
    pub(crate) first_non_positive: Option<usize>,
    /// Whether the vertices were placed (else they start at the origin, in stored units).
    pub(crate) placed: bool,
    /// The stored units' size in real units (for vertices left unplaced).
    pub(crate) scale: f64,
}

/// How [`LaneTweak::frame`] ended.
pub(crate) enum LaneOutcome {
    /// Some direction is beyond the range of the fast sine and cosine, or the frame's size
    /// beyond the range of the stored units (see [`STORED_SIZE_RANGE`]): use the plain path.
    OutOfRange,
    /// Eq. 9 is singular.
    Singular,
    /// The frame is written.
    Done(LaneReport),
}

/// How [`LaneTweak::frame`] puts the vertices in place.
pub(crate) enum Placing<F> {
    /// By this translation, known before the walk (the anchor is `P_0`, where the walk
    /// starts): the walk writes every vertex in place, and no pass follows.
    Known(Vec2),
    /// By the translation that `F` reads off the walk's sums (`None`: leave the vertices
    /// unplaced, `P_0` at the origin).
    FromSums(F),
    /// By a placement that reads the vertices (an angle line through some of them): the
    /// vertices are left unplaced, and the walk sums no area moments.
    Later,
}

impl LaneTweak {
    /// Deal the keys' lengths `la`, `lb`, unwrapped directions `da`, `db`, the weights of
    /// `tweak` and the frame spin rate `spin_rate` (the frame at `t` is turned by
    /// `t·spin_rate`) into lanes; `None` for an empty ring, lengths that are not finite or
    /// a weight that is not positive (eq. 7 gives none).
    ///
    /// Lengths are stored over `u_i = √w_i` and directions (the references', and those
    /// every pass computes) times `u_i`, so that no pass reads the weights (see the
    /// [module docs](self)).
    pub(crate) fn new(
        la: &[f64],
        lb: &[f64],
        (da, db): (&[f64], &[f64]),
        tweak: &EdgeTweak,
        spin_rate: f64,
    ) -> Option<LaneTweak> {
        let n = la.len();
        let perimeter = 0.5 * la.iter().chain(lb).map(|l| l.abs()).sum::<f64>();
        if n == 0 || !(perimeter > 0.0 && perimeter.is_finite()) {
            return None;
        }
        let m = n.div_ceil(LANES);
        let e = perimeter.log2().round().clamp(-1000.0, 1000.0) as i32;
        let (scale, inv) = (2f64.powi(e), 2f64.powi(-e));
        let mut plan = LaneTweak {
            n,
            m,
            scale,
            da: vec![0.0; m * LANES],
            rot: vec![0.0; m * LANES],
            la: vec![0.0; m * LANES],
            dl: vec![0.0; m * LANES],
            u: vec![0.0; m * LANES],
            references: Vec::new(),
            max_rate: 0.0,
            perimeter_a: la.iter().map(|l| l.abs() * inv).sum(),
            perimeter_b: lb.iter().map(|l| l.abs() * inv).sum(),
        };
        for (i, w) in tweak.scaled_weights().enumerate().take(n) {
            let r = (i % m) * LANES + i / m;
            // Eq. 7 gives every edge a weight of at least L_tol² / max L_AB² = 10⁻⁸ (see
            // `EdgeTweak`); a ring without one takes the plain path.
            let u = w.sqrt();
            if !(u > 0.0 && u.is_finite()) {
                return None;
            }
            plan.da[r] = da[i];
            plan.rot[r] = (db[i] - da[i]) + spin_rate;
            plan.la[r] = la[i] * inv / u;
            plan.dl[r] = (lb[i] - la[i]) * inv / u;
            plan.u[r] = u;
        }
        // Pads: direction 0 and a positive length, so that a pad's edge is 0 and its length
        // never looks like a fold (the walk tracks the shortest length).
        for i in n..m * LANES {
            plan.la[(i % m) * LANES + i / m] = 1.0;
        }
        // NaN stays NaN (then no frame uses the references).
        plan.max_rate = plan.rot.iter().fold(0.0, |max: f64, r| {
            if r.abs() > max || r.is_nan() {
                r.abs()
            } else {
                max
            }
        });
        // As many references as serve every frame between the keys, within the most kept (a
        // NaN rate gives one, which no frame uses); none for large rings.
        let wanted = (2.0 * plan.max_rate / std::f64::consts::PI).ceil();
        let k = if n > REFERENCE_MAX_EDGES {
            0
        } else if wanted >= MAX_REFERENCES as f64 {
            MAX_REFERENCES
        } else {
            (wanted as usize).max(1)
        };
        plan.references = (0..k)
            .map(|j| {
                let at = (2 * j + 1) as f64 / (2 * k) as f64;
                let (mut c, mut s) = (vec![0.0; m * LANES], vec![0.0; m * LANES]);
                // Eq. 3–4 with eq. 8 at t_r, times u_i (pads: 0), by step 1 of a frame, or
                // by the library when some angle is beyond its range.
                let rows = (&plan.da[..], &plan.rot[..], &plan.u[..]);
                let (la, dl) = (&plan.la, &plan.dl);
                if directions_and_sums(rows, la, dl, (at, 0.0), &mut c, &mut s).far {
                    let (da, rot, u) = rows;
                    for ((c, s), ((da, rot), u)) in c
                        .iter_mut()
                        .zip(s.iter_mut())
                        .zip(da.iter().zip(rot).zip(u))
                    {
                        let (sin, cos) = (at * rot + da).sin_cos();
                        (*c, *s) = (u * cos, u * sin);
                    }
                }
                Reference { at, c, s }
            })
            .collect();
        Some(plan)
    }

    /// The size `|1 − t|·Σ L_A + |t|·Σ L_B` of the frame at `t`, stored units (a bound on its
    /// perimeter before the tweak).
    fn frame_size(&self, t: f64) -> f64 {
        (1.0 - t).abs() * self.perimeter_a + t.abs() * self.perimeter_b
    }

    /// `scratch` with room for this plan's directions.
    fn size_scratch(&self, scratch: &mut LaneScratch) {
        let len = self.m * LANES;
        scratch.c.resize(len, 0.0);
        scratch.s.resize(len, 0.0);
    }

    /// The reference to start a frame at `t` from: the nearest, when it is near enough that
    /// no direction turns more than `π/4` from it (`None`: reduce the angles instead).
    fn reference_for(&self, t: f64) -> Option<&Reference> {
        let k = self.references.len();
        // (t·K) rounded down and clamped names the nearest (casts saturate; NaN gives 0).
        let r = self
            .references
            .get(((t * k as f64) as usize).min(k.checked_sub(1)?))?;
        ((t - r.at).abs() * self.max_rate <= std::f64::consts::FRAC_PI_4).then_some(r)
    }

    /// The edge-tweak in-between at `t`, written into `points` (which must hold exactly the
    /// vertex count; not reached otherwise), placed as `placing` says: the vertices are then
    /// `P_i + translation`, or unplaced, starting at the origin.
    pub(crate) fn frame(
        &self,
        t: f64,
        scratch: &mut LaneScratch,
        points: &mut [Point],
        placing: &Placing<impl Fn(&WalkSums) -> Option<Vec2>>,
    ) -> LaneOutcome {
        self.size_scratch(scratch);
        // Step 1: from the nearest reference when it is near enough, else from α̃_A.
        let (c, s) = (&mut scratch.c, &mut scratch.s);
        let sums = match self.reference_for(t) {
            Some(r) => {
                let rows = (&r.c[..], &r.s[..], &self.rot[..]);
                reference_directions_and_sums(rows, &self.la, &self.dl, (t, t - r.at), c, s)
            }
            None => {
                let rows = (&self.da[..], &self.rot[..], &self.u[..]);
                directions_and_sums(rows, &self.la, &self.dl, (t, 0.0), c, s)
            }
        };
        if sums.far {
            return LaneOutcome::OutOfRange;
        }
        self.finish(t, &sums, scratch, points, placing)
    }

    /// Steps 2–4 after step 1 left the directions in `scratch` and their sums in `sums`.
    fn finish(
        &self,
        t: f64,
        sums: &DirectionSums,
        scratch: &mut LaneScratch,
        points: &mut [Point],
        placing: &Placing<impl Fn(&WalkSums) -> Option<Vec2>>,
    ) -> LaneOutcome {
        // The walk's moments are cubic in the frame's size in stored units, which is about 1
        // for frames between keys of like sizes, but not for keys of sizes far apart near the
        // smaller key's end (keys of 10⁻¹³⁰ and 10⁴⁷, t = 10⁻¹³⁰: the moments underflowed).
        let size = self.frame_size(t);
        if !(STORED_SIZE_RANGE.0..=STORED_SIZE_RANGE.1).contains(&size) {
            return LaneOutcome::OutOfRange;
        }
        // Step 2: eq. 9–16 from the lanes' sums, added in lane order.
        let total = |a: &[f64; LANES]| a.iter().sum::<f64>();
        let gap = Vec2::new(total(&sums.gx), total(&sums.gy));
        let Some(multipliers) =
            Multipliers::solve(total(&sums.e), total(&sums.f), total(&sums.g), gap)
        else {
            return LaneOutcome::Singular;
        };
        // Eq. 17 is S_i = w_i·(μ₁ cos α_i + μ₂ sin α_i) with μ = −λ/2.
        let (l1, l2) = multipliers.lambdas();
        let mu = (-0.5 * l1, -0.5 * l2);
        let (mut sx, mut sy) = ([0.0; LANES], [0.0; LANES]);
        for j in 1..LANES {
            // Eq. 17 summed over lane j − 1.
            let (e, f, g) = (sums.e[j - 1], sums.f[j - 1], sums.g[j - 1]);
            sx[j] = sx[j - 1] + sums.gx[j - 1] + (mu.0 * e + mu.1 * f);
            sy[j] = sy[j - 1] + sums.gy[j - 1] + (mu.0 * f + mu.1 * g);
        }
        // Step 3, into `points` for the lanes without pads, into `tail` for the others
        // (every entry of both is overwritten).
        let m = self.m;
        let full = self.n / m;
        assert_eq!(points.len(), self.n, "the callers size the output");
        scratch.tail.resize((LANES - full) * m, Point::ZERO);
        let mut lanes_out = points[..full * m]
            .chunks_exact_mut(m)
            .chain(scratch.tail.chunks_exact_mut(m));
        let out: [&mut [Point]; LANES] =
            std::array::from_fn(|_| lanes_out.next().unwrap_or_default());
        // The vertices are written in place when the translation is known; otherwise in
        // stored units (`place` unused), for step 4.
        // The walk sums the area moments only when the placement reads them.
        let (walk_rows, place) = match placing {
            Placing::Known(shift) => (walk_placed as WalkFn, (self.scale, *shift)),
            Placing::FromSums(_) => (walk as WalkFn, (1.0, Vec2::ZERO)),
            Placing::Later => (walk_unplaced as WalkFn, (1.0, Vec2::ZERO)),
        };
        let lanes = walk_rows(
            &self.la,
            &self.dl,
            &self.u,
            &scratch.c,
            &scratch.s,
            t,
            mu,
            (sx, sy),
            place,
            out,
        );
        let valid = self.n - full * m;
        points[full * m..].copy_from_slice(&scratch.tail[..valid]);
        let mut max_relative = 0.0_f64;
        for j in 0..LANES {
            let r = lanes.rel_num[j] / lanes.rel_den[j];
            if r > max_relative {
                max_relative = r;
            }
        }
        // A length that is not positive makes the shortest so (or, NaN, the lane's end NaN):
        // only then are the edges counted, by a scan of the same arithmetic.
        let shortest = lanes.shortest.iter().copied().fold(f64::INFINITY, f64::min);
        let ends = lanes.end.0.iter().chain(&lanes.end.1);
        let (non_positive, first_non_positive) =
            if shortest > 0.0 && ends.into_iter().all(|x| x.is_finite()) {
                (0, None)
            } else {
                let rows = (&self.la[..], &self.dl[..], &scratch.c[..], &scratch.s[..]);
                non_positive_lengths(rows, (t, mu), self.n)
            };
        // Step 4.
        let scale = self.scale;
        let max_change = lanes.max_change.iter().copied().fold(0.0, f64::max);
        let sums = WalkSums {
            area2: total(&lanes.area2),
            moment: Vec2::new(total(&lanes.moment_x), total(&lanes.moment_y)),
            perimeter_bound: size + self.n as f64 * max_change,
            unplaced: points,
            scale,
        };
        // Placed here when the translation is known; else left in stored units for the
        // placement, which takes the scale into its own pass.
        let placed = match placing {
            Placing::Known(_) => true,
            Placing::Later => false,
            Placing::FromSums(translate) => match translate(&sums) {
                Some(shift) => {
                    scale_and_shift(points, scale, shift);
                    true
                }
                None => false,
            },
        };
        LaneOutcome::Done(LaneReport {
            gap: gap * scale,
            max_relative,
            max_change: max_change * scale,
            non_positive,
            first_non_positive,
            placed,
            scale,
        })
    }
}

/// `a·b + c`, fused when the target has FMA.
#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// The direction `(c, s)` turned by the unit rotation `(p, q)`: `(c + i·s)·(p + i·q)`, as
/// `(sine, cosine)`.
#[inline(always)]
fn turn<const FMA: bool>(c: f64, s: f64, p: f64, q: f64) -> (f64, f64) {
    (madd::<FMA>(c, q, s * p), madd::<FMA>(c, p, -(s * q)))
}

/// Per-lane sums of step 1.
#[derive(Clone, Debug)]
struct DirectionSums {
    e: [f64; LANES],
    f: [f64; LANES],
    g: [f64; LANES],
    gx: [f64; LANES],
    gy: [f64; LANES],
    far: bool,
}

impl DirectionSums {
    fn new() -> DirectionSums {
        let zero = [0.0; LANES];
        DirectionSums {
            e: zero,
            f: zero,
            g: zero,
            gx: zero,
            gy: zero,
            far: false,
        }
    }

    /// Add edge `j` of a row: interpolated length `lbar = L̄_i/u_i`, direction
    /// `(c, s) = u_i·d_i` (see [`LaneTweak::new`]).
    #[inline(always)]
    fn add<const FMA: bool>(&mut self, j: usize, lbar: f64, c: f64, s: f64) {
        self.e[j] = madd::<FMA>(c, c, self.e[j]); // eq. 10: w_i cos² α_i = (u_i cos α_i)²
        self.f[j] = madd::<FMA>(c, s, self.f[j]); // eq. 11
        self.g[j] = madd::<FMA>(s, s, self.g[j]); // eq. 12
        self.gx[j] = madd::<FMA>(lbar, c, self.gx[j]); // eq. 13–14, halved: L̄_i cos α_i
        self.gy[j] = madd::<FMA>(lbar, s, self.gy[j]);
    }
}

/// A pass of the kernel as a function of its own, compiled for AVX-512, for AVX2 + FMA, for
/// NEON and for the baseline, the best chosen at run time: it calls `body::<FMA, …>` with
/// its arguments, `FMA` saying whether the target fuses multiply-adds.
macro_rules! lane_kernel {
    (
        $(#[doc = $doc:literal])*
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?
            = $body:ident::<FMA $(, $gen:tt)*>;
    ) => {
        $(#[doc = $doc])*
        #[multiversion(targets(
            "x86_64+avx512f+avx512vl+avx512dq+avx2+fma+avx",
            "x86_64+avx2+fma+avx",
            "aarch64+neon"
        ))]
        #[allow(clippy::too_many_arguments)] // separate slices: the compiler knows they do not alias
        fn $name($($arg: $ty),*) $(-> $ret)? {
            const FMA: bool = target_cfg_f!(any(target_feature = "fma", target_arch = "aarch64"));
            $body::<FMA $(, $gen)*>($($arg),*)
        }
    };
}

/// Step 1 as a `lane_kernel!` (see [`direction_pass_body`] for the arguments), for one
/// choice of `FROM`.
macro_rules! step_one_variant {
    ($(#[doc = $doc:literal])* $name:ident, from: $from:path) => {
        lane_kernel! {
            $(#[doc = $doc])*
            fn $name(
                rows: (&[f64], &[f64], &[f64]),
                la: &[f64],
                dl: &[f64],
                t: (f64, f64),
                c: &mut [f64],
                s: &mut [f64],
            ) -> DirectionSums = direction_pass_body::<FMA, { $from }>;
        }
    };
}

step_one_variant!(
    /// Step 1 over all rows: directions into `c`, `s` from the angles,
    /// `rows = (α̃_A, ρ + σ, u)` at `t.0`; per-lane sums of eq. 10–14.
    directions_and_sums, from: from::ANGLES
);
step_one_variant!(
    /// Step 1 near a reference: every direction of `rows = (c_r, s_r, ρ + σ)` turned by
    /// `dt·(ρ_i + σ)`, `|dt·(ρ_i + σ)| ≤ π/4`, into `c`, `s`; then the sums of
    /// [`directions_and_sums`] at `t`, where `(t, dt) = t`.
    reference_directions_and_sums, from: from::REFERENCE
);

/// Where step 1 takes the directions from (the `FROM` of [`direction_pass_body`]).
mod from {
    /// The sine and cosine of `α = α̃_A + t·(ρ + σ)`, reduced.
    pub(super) const ANGLES: u8 = 0;
    /// A reference's directions turned by `dt·(ρ + σ)`.
    pub(super) const REFERENCE: u8 = 2;
}

/// The body of step 1, with or without fused multiply-adds: directions (times `u_i`, as
/// everywhere in the kernel: see [`LaneTweak::new`]) into `c`, `s` from
///
/// * `FROM = from::ANGLES` ([`directions_and_sums`]): `(p, q, r) = (α̃_A, ρ + σ, u)`, the sine
///   and cosine of `t·q + p` times `r` (eq. 3–4 with eq. 8; `far` when some angle is beyond
///   their range);
/// * `from::REFERENCE` ([`reference_directions_and_sums`]): `(p, q)` a reference's
///   directions and `r` the rates `ρ + σ`, turned by the sine and cosine of `dt·r`
///   (`|dt·r| ≤ π/4`: no range reduction, quadrant or range check, 14 of 39 vector
///   operations a row, for a complex multiplication, 4);
///
/// then the sums of eq. 10–14 at `t`. `dt` is unused but for `from::REFERENCE`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn direction_pass_body<const FMA: bool, const FROM: u8>(
    (p, q, r): (&[f64], &[f64], &[f64]),
    la: &[f64],
    dl: &[f64],
    (t, dt): (f64, f64),
    c: &mut [f64],
    s: &mut [f64],
) -> DirectionSums {
    let (p, _) = p.as_chunks::<LANES>();
    let (q, _) = q.as_chunks::<LANES>();
    let (r, _) = r.as_chunks::<LANES>();
    let (la, _) = la.as_chunks::<LANES>();
    let (dl, _) = dl.as_chunks::<LANES>();
    let (c, _) = c.as_chunks_mut::<LANES>();
    let (s, _) = s.as_chunks_mut::<LANES>();
    let mut sums = DirectionSums::new();
    let mut far = [0.0_f64; LANES];
    let rows = p.iter().zip(q).zip(r).zip(la).zip(dl);
    for (((((p, q), r), la), dl), (c, s)) in rows.zip(c.iter_mut().zip(s.iter_mut())) {
        for j in 0..LANES {
            let (sn, cs) = match FROM {
                from::REFERENCE => {
                    // Eq. 3–4 with eq. 8: α_i(t) = α_i(t_r) + dt·(ρ_i + σ).
                    let x = dt * r[j];
                    let (sin, cos) = if FMA {
                        trig::sin_cos_quarter_fused(x)
                    } else {
                        trig::sin_cos_quarter(x)
                    };
                    turn::<FMA>(p[j], q[j], cos, sin)
                }
                _ => {
                    // Eq. 3–4 with eq. 8.
                    let x = madd::<FMA>(t, q[j], p[j]);
                    far[j] = if trig::in_fast_range(x) { far[j] } else { 1.0 };
                    let (sin, cos) = if FMA {
                        trig::sin_cos_fused(x)
                    } else {
                        trig::sin_cos_reduced(x)
                    };
                    (r[j] * sin, r[j] * cos)
                }
            };
            let lbar = madd::<FMA>(t, dl[j], la[j]); // eq. 5, over u_i
            c[j] = cs;
            s[j] = sn;
            sums.add::<FMA>(j, lbar, cs, sn);
        }
    }
    sums.far = far.iter().any(|&f| f != 0.0);
    sums
}

/// Per-lane sums of step 3.
struct LaneWalk {
    area2: [f64; LANES],
    moment_x: [f64; LANES],
    moment_y: [f64; LANES],
    /// The largest `|S_i| / |L̄_i|` as a fraction, so that no edge divides.
    rel_num: [f64; LANES],
    rel_den: [f64; LANES],
    /// The largest `|S_i|`.
    max_change: [f64; LANES],
    /// The shortest closed length over `u_i` (the pads' are positive).
    shortest: [f64; LANES],
    /// Where the lanes end (not finite once a length is not).
    end: ([f64; LANES], [f64; LANES]),
}

/// The walk of step 3 as a `lane_kernel!` (see [`walk_body`] for the arguments), for one
/// choice of `PLACED`.
macro_rules! walk_variant {
    (
        $(#[doc = $doc:literal])* $name:ident,
        placed: $placed:literal, moments: $moments:literal
    ) => {
        lane_kernel! {
            $(#[doc = $doc])*
            fn $name(
                la: &[f64],
                dl: &[f64],
                u: &[f64],
                c: &[f64],
                s: &[f64],
                t: f64,
                mu: (f64, f64),
                start: ([f64; LANES], [f64; LANES]),
                place: (f64, Vec2),
                out: [&mut [Point]; LANES],
            ) -> LaneWalk = walk_body::<FMA, $placed, $moments>;
        }
    };
}

/// The signature of the walks.
type WalkFn = fn(
    &[f64],
    &[f64],
    &[f64],
    &[f64],
    &[f64],
    f64,
    (f64, f64),
    ([f64; LANES], [f64; LANES]),
    (f64, Vec2),
    [&mut [Point]; LANES],
) -> LaneWalk;

walk_variant!(
    /// Step 3 over all rows: eq. 17 and 18 per lane from its start, vertices into `out` in
    /// stored units, with the area moments.
    walk, placed: false, moments: true
);
walk_variant!(
    /// [`walk`] for frames placed before the walk: the vertices written as
    /// `P·scale + shift` (`place`), no area moments.
    walk_placed, placed: true, moments: false
);
walk_variant!(
    /// [`walk`] for frames placed after it by their own vertices: no area moments.
    walk_unplaced, placed: false, moments: false
);

/// The body of the walks: the edges' rows `la`, `dl` and directions `c`, `s` (all over or
/// times `u_i`: see [`LaneTweak::new`]), the frame at `t` with multipliers `mu`, the lanes'
/// starts; the vertices written into `out` as they are, with the area moments, or with
/// `PLACED` as `P·scale + shift` (`place`), without; with or without fused multiply-adds.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn walk_body<const FMA: bool, const PLACED: bool, const MOMENTS: bool>(
    la: &[f64],
    dl: &[f64],
    u: &[f64],
    c: &[f64],
    s: &[f64],
    t: f64,
    mu: (f64, f64),
    start: ([f64; LANES], [f64; LANES]),
    (scale, shift): (f64, Vec2),
    out: [&mut [Point]; LANES],
) -> LaneWalk {
    let (la, _) = la.as_chunks::<LANES>();
    let (dl, _) = dl.as_chunks::<LANES>();
    let (u, _) = u.as_chunks::<LANES>();
    let (c, _) = c.as_chunks::<LANES>();
    let (s, _) = s.as_chunks::<LANES>();
    let m = la.len();
    // One entry per row in every buffer (checked once here, so that the loop below needs no
    // bounds checks; not reached otherwise).
    let [o0, o1, o2, o3, o4, o5, o6, o7] = out;
    for len in [dl.len(), u.len(), c.len(), s.len()] {
        assert_eq!(len, m);
    }
    assert!(o0.len() == m && o1.len() == m && o2.len() == m && o3.len() == m);
    assert!(o4.len() == m && o5.len() == m && o6.len() == m && o7.len() == m);
    let (mu1, mu2) = mu;
    let (mut px, mut py) = start;
    // Plain local arrays (not fields of the result), which the compiler keeps in registers.
    let zero = [0.0; LANES];
    let (mut area2, mut moment_x, mut moment_y) = (zero, zero, zero);
    let (mut rel_num, mut rel_den) = (zero, [1.0; LANES]);
    let (mut max_change, mut shortest) = (zero, [f64::INFINITY; LANES]);
    // The vertices as written: real units, and in place when the translation is known
    // (computed in the walk's loop below, which the compiler keeps in vectors).
    let (mut qx, mut qy) = (px, py);
    if PLACED {
        for j in 0..LANES {
            qx[j] = madd::<FMA>(px[j], scale, shift.x);
            qy[j] = madd::<FMA>(py[j], scale, shift.y);
        }
    }
    for k in 0..m {
        let (la, dl, u, c, s) = (&la[k], &dl[k], &u[k], &c[k], &s[k]);
        for (o, j) in [
            &mut *o0, &mut *o1, &mut *o2, &mut *o3, &mut *o4, &mut *o5, &mut *o6, &mut *o7,
        ]
        .into_iter()
        .zip(0..LANES)
        {
            o[k] = Point::new(qx[j], qy[j]);
        }
        for j in 0..LANES {
            // u_i·d_i, L̄_i/u_i (eq. 5), S_i/u_i = u_i·(μ₁ cos α_i + μ₂ sin α_i) (eq. 17)
            // and L_i/u_i: the ratio of S_i to L̄_i and the sign of L_i are as they are.
            let (cj, sj) = (c[j], s[j]);
            let lbar = madd::<FMA>(t, dl[j], la[j]);
            let tweak = madd::<FMA>(mu1, cj, mu2 * sj);
            let length = lbar + tweak;
            let (x, y) = (px[j], py[j]);
            // Eq. 18: L_i·d_i = (L_i/u_i)·(u_i·d_i).
            let (nx, ny) = (madd::<FMA>(length, cj, x), madd::<FMA>(length, sj, y));
            if MOMENTS {
                let cross = x * ny - y * nx;
                area2[j] += cross;
                moment_x[j] = madd::<FMA>(x + nx, cross, moment_x[j]);
                moment_y[j] = madd::<FMA>(y + ny, cross, moment_y[j]);
            }
            let (a, l) = (tweak.abs(), lbar.abs());
            let larger = a * rel_den[j] > rel_num[j] * l;
            let (num, den) = if larger {
                (a, l)
            } else {
                (rel_num[j], rel_den[j])
            };
            rel_num[j] = num;
            rel_den[j] = den;
            let change = a * u[j]; // |S_i|
            max_change[j] = if change > max_change[j] {
                change
            } else {
                max_change[j]
            };
            shortest[j] = if length < shortest[j] {
                length
            } else {
                shortest[j]
            };
            px[j] = nx;
            py[j] = ny;
            (qx[j], qy[j]) = if PLACED {
                (
                    madd::<FMA>(nx, scale, shift.x),
                    madd::<FMA>(ny, scale, shift.y),
                )
            } else {
                (nx, ny)
            };
        }
    }
    LaneWalk {
        area2,
        moment_x,
        moment_y,
        rel_num,
        rel_den,
        max_change,
        shortest,
        end: (px, py),
    }
}

/// Step 4: `p ← p·scale + shift` for every vertex.
fn scale_and_shift(points: &mut [Point], scale: f64, shift: Vec2) {
    transform(points, Affine::translate(shift) * Affine::scale(scale));
}

/// Step 4 for every placement: `p ← map·p` for every vertex (the placement's map, with
/// fused multiply-adds where the processor has them).
pub(crate) fn transform(points: &mut [Point], map: Affine) {
    transform_pass(points, map.as_coeffs());
}

lane_kernel! {
    /// [`transform`] with the map's coefficients `[a, b, c, d, e, f]`.
    fn transform_pass(points: &mut [Point], m: [f64; 6]) = transform_body::<FMA>;
}

/// The body of [`transform_pass`]: `(a·x + (c·y + e), b·x + (d·y + f))`, with or without fused
/// multiply-adds (a scale and shift, `c = b = 0`, is `a·x + e` exactly: `0·y + e = e`).
#[inline(always)]
fn transform_body<const FMA: bool>(points: &mut [Point], m: [f64; 6]) {
    let [a, b, c, d, e, f] = m;
    for p in points {
        let (x, y) = (p.x, p.y);
        *p = Point::new(
            madd::<FMA>(a, x, madd::<FMA>(c, y, e)),
            madd::<FMA>(b, x, madd::<FMA>(d, y, f)),
        );
    }
}

lane_kernel! {
    /// The edges of the `n` whose closed length at `t` with multipliers `mu` is not positive
    /// (or not a number), counted, and the first in ring order: a scan of the rows
    /// `(la, dl, c, s)` with the walk's arithmetic (rare: frames that fold).
    fn non_positive_lengths(
        rows: (&[f64], &[f64], &[f64], &[f64]),
        at: (f64, (f64, f64)),
        n: usize,
    ) -> (usize, Option<usize>) = non_positive_body::<FMA>;
}

/// The body of [`non_positive_lengths`], with or without fused multiply-adds.
#[inline(always)]
fn non_positive_body<const FMA: bool>(
    (la, dl, c, s): (&[f64], &[f64], &[f64], &[f64]),
    (t, (mu1, mu2)): (f64, (f64, f64)),
    n: usize,
) -> (usize, Option<usize>) {
    let m = la.len() / LANES;
    let (mut count, mut first) = (0, None);
    // Ring order: lane by lane, row by row.
    for i in 0..n {
        let r = (i % m) * LANES + i / m;
        // L̄_i/u_i + S_i/u_i, as the walk computes it: its sign is that of L_i.
        let lbar = madd::<FMA>(t, dl[r], la[r]);
        let length = lbar + madd::<FMA>(mu1, c[r], mu2 * s[r]);
        if length.is_nan() || length <= 0.0 {
            count += 1;
            first.get_or_insert(i);
        }
    }
    (count, first)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ring::DEGENERATE_AREA;

    /// The timing limb's keys at about `n` vertices, dealt into lanes.
    fn plan(n: usize) -> LaneTweak {
        let (limb, pa, pb) = crate::articulated::timing_limb(n);
        let a = crate::Ring::new(limb.outline(&pa)).unwrap();
        let b = crate::Ring::new(limb.outline(&pb)).unwrap();
        let (fa, fb) = (crate::IntrinsicForm::new(&a), crate::IntrinsicForm::new(&b));
        let tweak = EdgeTweak::new(fa.lengths(), fb.lengths());
        let dirs = (fa.directions(), fb.directions());
        LaneTweak::new(fa.lengths(), fb.lengths(), dirs, &tweak, 0.3).unwrap()
    }

    fn worst(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn fused_and_plain_arithmetic_agree() {
        // The dispatcher runs one instantiation on a given machine; here both run (the fused
        // one through the library's correctly rounded `mul_add` where the target has no FMA).
        let p = plan(1000);
        let len = p.m * LANES;
        let mut dirs = [
            vec![0.0; len],
            vec![0.0; len],
            vec![0.0; len],
            vec![0.0; len],
        ];
        let [c0, s0, c1, s1] = &mut dirs;
        let angles = (&p.da[..], &p.rot[..], &p.u[..]);
        let (la, dl) = (&p.la, &p.dl);
        let plain =
            direction_pass_body::<false, { from::ANGLES }>(angles, la, dl, (0.37, 0.0), c0, s0);
        let fused =
            direction_pass_body::<true, { from::ANGLES }>(angles, la, dl, (0.37, 0.0), c1, s1);
        assert!(worst(c0, c1) <= 1e-15 && worst(s0, s1) <= 1e-15);
        for (x, y) in [
            (plain.e, fused.e),
            (plain.gx, fused.gx),
            (plain.gy, fused.gy),
        ] {
            assert!(worst(&x, &y) <= 1e-12, "{x:?} vs {y:?}");
        }
        // The walk, each lane from the origin.
        let mut vertices = [vec![Point::ZERO; len], vec![Point::ZERO; len]];
        let [v0, v1] = &mut vertices;
        fn lanes(v: &mut [Point], m: usize) -> [&mut [Point]; LANES] {
            let mut it = v.chunks_exact_mut(m);
            std::array::from_fn(|_| it.next().unwrap())
        }
        let start = ([0.0; LANES], [0.0; LANES]);
        let mu = (0.01, -0.02);
        let (lw, ld, lu) = (&p.la, &p.dl, &p.u);
        let (t, out0, out1) = (0.37, lanes(v0, p.m), lanes(v1, p.m));
        let unused = (1.0, Vec2::ZERO);
        let plain = walk_body::<false, false, true>(lw, ld, lu, c0, s0, t, mu, start, unused, out0);
        let fused = walk_body::<true, false, true>(lw, ld, lu, c0, s0, t, mu, start, unused, out1);
        let far = v0.iter().zip(v1.iter()).map(|(a, b)| (*a - *b).hypot());
        assert!(far.fold(0.0, f64::max) <= 1e-13);
        assert!(worst(&plain.area2, &fused.area2) <= 1e-13);
        assert!(worst(&plain.max_change, &fused.max_change) <= 1e-13);
        assert!(worst(&plain.shortest, &fused.shortest) <= 1e-13);
        // The last pass, and the walk that places as it writes: the same numbers.
        let place = (4.0, Vec2::new(1.0, -2.0));
        let mut placed = [vec![Point::ZERO; len], vec![Point::ZERO; len]];
        let [w0, w1] = &mut placed;
        let (out0, out1) = (lanes(w0, p.m), lanes(w1, p.m));
        walk_body::<false, true, false>(lw, ld, lu, c0, s0, t, mu, start, place, out0);
        walk_body::<true, true, false>(lw, ld, lu, c0, s0, t, mu, start, place, out1);
        transform_body::<false>(
            v0,
            (Affine::translate(place.1) * Affine::scale(place.0)).as_coeffs(),
        );
        transform_body::<true>(
            v1,
            (Affine::translate(place.1) * Affine::scale(place.0)).as_coeffs(),
        );
        assert_eq!((&v0, &v1), (&w0, &w1));
        // Lane 0 starts at P_0 = the shift.
        assert_eq!(w0[0], Point::new(1.0, -2.0));
    }

    #[test]
    fn the_flatness_rule_is_decided_on_the_vertices_perimeter() {
        // A 1 × h rectangle: perimeter ≈ 2, area h. The rule calls it flat when
        // h ≤ 10⁻¹⁴·perimeter²; a loose bound on the perimeter must not change the verdict.
        let sums = |h: f64, bound: f64, points: &[Point]| {
            let area2 = 2.0 * h;
            // The moment of the rectangle with its centroid at (0.5, h/2): 6·A·centroid.
            let moment = Vec2::new(6.0 * h * 0.5, 6.0 * h * h * 0.5);
            WalkSums {
                area2,
                moment,
                perimeter_bound: bound,
                unplaced: points,
                scale: 1.0,
            }
            .centroid()
        };
        let rect = |h: f64| {
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(1.0, h),
                Point::new(0.0, h),
            ]
        };
        let per = |h: f64| 2.0 + 2.0 * h;
        // Clearly not flat, tight or loose bound: the centroid.
        let c = sums(0.5, per(0.5), &rect(0.5)).unwrap();
        assert!((c - Point::new(0.5, 0.25)).hypot() < 1e-15);
        assert!(sums(0.5, 10.0 * per(0.5), &rect(0.5)).is_some());
        // 2·10⁻¹⁴·perimeter²: not flat by the rule, though a bound 2× too large says flat.
        let h = 2.0 * DEGENERATE_AREA * 4.0;
        assert!(sums(h, 2.0 * per(h), &rect(h)).is_some());
        // 0.5·10⁻¹⁴·perimeter²: flat, whatever the bound.
        let h = 0.5 * DEGENERATE_AREA * 4.0;
        assert!(sums(h, per(h), &rect(h)).is_none());
        assert!(sums(h, 3.0 * per(h), &rect(h)).is_none());
        assert!(sums(f64::NAN, 1.0, &rect(1.0)).is_none());
    }

    #[test]
    fn directions_from_a_reference_match_the_reduced_ones() {
        let p = plan(1000);
        let len = p.m * LANES;
        // The timing limb's fastest edge turns by 4.66 between the keys (with the test's
        // spin): three references, 1/6, 1/2 and 5/6, serve every frame between the keys.
        assert!((p.max_rate - 4.66).abs() < 0.01, "{}", p.max_rate);
        let at: Vec<f64> = p.references.iter().map(|r| r.at).collect();
        assert_eq!(at, [1.0 / 6.0, 0.5, 5.0 / 6.0]);
        let (la, dl) = (&p.la, &p.dl);
        let span = p.da.iter().fold(p.max_rate, |m, a| m.max(a.abs()));
        for t in [0.0, 0.1, 0.25, 0.37, 0.5, 0.6, 0.9, 1.0] {
            let r = p.reference_for(t).expect("near a reference");
            assert!((t - r.at).abs() <= 1.0 / 6.0 + 1e-15);
            let [mut c0, mut s0, mut c1, mut s1] = [0; 4].map(|_| vec![0.0; len]);
            let angles = (&p.da[..], &p.rot[..], &p.u[..]);
            let reduced = direction_pass_body::<false, { from::ANGLES }>(
                angles,
                la,
                dl,
                (t, 0.0),
                &mut c0,
                &mut s0,
            );
            let rows = (&r.c[..], &r.s[..], &p.rot[..]);
            let dt = (t, t - r.at);
            for fma in [false, true] {
                let (c1, s1) = (&mut c1, &mut s1);
                let turned = if fma {
                    direction_pass_body::<true, { from::REFERENCE }>(rows, la, dl, dt, c1, s1)
                } else {
                    direction_pass_body::<false, { from::REFERENCE }>(rows, la, dl, dt, c1, s1)
                };
                // Both round the angle α̃_A + t·(ρ + σ) (at t or at t_r) to double: a few
                // units in the last place of the largest angle apart.
                let bound = 8.0 * span * f64::EPSILON;
                let (dc, ds) = (worst(&c0, c1), worst(&s0, s1));
                assert!(
                    dc <= bound && ds <= bound,
                    "t = {t}: {dc:e}, {ds:e} > {bound:e}"
                );
                for (x, y) in [
                    (reduced.e, turned.e),
                    (reduced.f, turned.f),
                    (reduced.g, turned.g),
                    (reduced.gx, turned.gx),
                    (reduced.gy, turned.gy),
                ] {
                    assert!(worst(&x, &y) <= 1e-12, "t = {t}: {x:?} vs {y:?}");
                }
                assert!(!turned.far);
            }
        }
    }

    #[test]
    fn references_beyond_the_fast_range_come_from_the_library() {
        // Directions wound two million radians up (whole turns, so the same ring): the
        // references cannot come from the fast sine and cosine.
        let (limb, pa, pb) = crate::articulated::timing_limb(100);
        let a = crate::Ring::new(limb.outline(&pa)).unwrap();
        let b = crate::Ring::new(limb.outline(&pb)).unwrap();
        let (fa, fb) = (crate::IntrinsicForm::new(&a), crate::IntrinsicForm::new(&b));
        let tweak = EdgeTweak::new(fa.lengths(), fb.lengths());
        let turns = 2.0 * std::f64::consts::TAU * 159_155.0;
        let wound = |d: &[f64]| d.iter().map(|x| x + turns).collect::<Vec<f64>>();
        let (da, db) = (wound(fa.directions()), wound(fb.directions()));
        let p = LaneTweak::new(fa.lengths(), fb.lengths(), (&da, &db), &tweak, 0.0).unwrap();
        assert!(p.da.iter().any(|x| !trig::in_fast_range(*x)));
        for r in &p.references {
            for i in 0..p.n {
                let k = (i % p.m) * LANES + i / p.m;
                let (s, c) = (r.at * p.rot[k] + p.da[k]).sin_cos();
                assert_eq!((r.c[k], r.s[k]), (p.u[k] * c, p.u[k] * s));
            }
        }
    }

    #[test]
    fn frames_far_from_the_references_reduce_the_angles() {
        let mut p = plan(200);
        // Beyond π/4 of turning from the nearest reference (t = 3 is 13/6 from 5/6), and
        // the nearest within reach.
        assert!(p.reference_for(3.0).is_none());
        assert!(p.reference_for(-2.0).is_none());
        assert!(p.reference_for(f64::NAN).is_none());
        assert_eq!(p.reference_for(0.8).map(|r| r.at), Some(5.0 / 6.0));
        assert_eq!(p.reference_for(0.34).map(|r| r.at), Some(0.5));
        assert_eq!(p.reference_for(0.0).map(|r| r.at), Some(1.0 / 6.0));
        assert!(p.reference_for(-0.1).is_none());
        // A NaN rate rules the references out; a ring that does not turn always uses one.
        p.max_rate = f64::NAN;
        assert!(p.reference_for(0.25).is_none());
        p.max_rate = 0.0;
        assert!(p.reference_for(40.0).is_some());
        // Rings beyond REFERENCE_MAX_EDGES keep none.
        let big = plan(REFERENCE_MAX_EDGES + 100);
        assert!(big.n > REFERENCE_MAX_EDGES && big.references.is_empty());
        assert!(big.reference_for(0.5).is_none());
        // The frame far away equals the plain path (the reduced kernel ran).
        let p = plan(200);
        let mut scratch = LaneScratch::default();
        let mut out = vec![Point::ZERO; p.n];
        let none = Placing::FromSums(|_: &WalkSums| None);
        assert!(matches!(
            p.frame(3.0, &mut scratch, &mut out, &none),
            LaneOutcome::Done(_)
        ));
        let len = p.m * LANES;
        let (mut c, mut s) = (vec![0.0; len], vec![0.0; len]);
        let angles = (&p.da[..], &p.rot[..], &p.u[..]);
        directions_and_sums(angles, &p.la, &p.dl, (3.0, 0.0), &mut c, &mut s);
        assert_eq!((&*scratch.c, &*scratch.s), (&c[..], &s[..]));
    }

    #[test]
    fn dispatched_kernels_match_their_bodies() {
        // Whatever the processor, the dispatched pass computes what one of the two
        // instantiations computes (to the last bit: same operations, same order).
        let p = plan(500);
        let len = p.m * LANES;
        let (mut c, mut s) = (vec![0.0; len], vec![0.0; len]);
        let angles = (&p.da[..], &p.rot[..], &p.u[..]);
        let d = directions_and_sums(angles, &p.la, &p.dl, (0.6, 0.0), &mut c, &mut s);
        let matches = [false, true].map(|fma| {
            let (mut c2, mut s2) = (vec![0.0; len], vec![0.0; len]);
            let (la, dl, t) = (&p.la, &p.dl, (0.6, 0.0));
            let b = if fma {
                direction_pass_body::<true, { from::ANGLES }>(angles, la, dl, t, &mut c2, &mut s2)
            } else {
                direction_pass_body::<false, { from::ANGLES }>(angles, la, dl, t, &mut c2, &mut s2)
            };
            c == c2 && s == s2 && d.e == b.e && d.gx == b.gx
        });
        assert!(matches.iter().any(|&m| m), "{matches:?}");
    }
}
