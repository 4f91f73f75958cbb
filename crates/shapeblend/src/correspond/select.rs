//! The default matching ([`Strategy::Auto`]): keep a given structure, else the candidate whose
//! in-betweens are best.
//!
//! 1. **Same structure** (`structure.rs`): keys of equal vertex count offer the given labelling
//!    (vertex `i` to vertex `i`) and possibly one cyclic shift of it. The better of them by the
//!    rule below is kept *exactly* unless it trips a guard that the best other candidate does
//!    not, or its score exceeds twice that candidate's plus [`STRUCTURE_SLACK`]: a kept
//!    labelling is worth a somewhat worse closure (an elbow bent by 150° moves its miter
//!    points, and a search would spread the bend over inserted vertices to hide it).
//! 2. Otherwise three **candidates** are built — the turning-angle programme (`turning.rs`),
//!    least work (the rest of this module) and uniform arc length with the best offset
//!    (`arc_length.rs`) — and, when at least half the points of the smaller key stand exactly
//!    where the other key has them too (`shared.rs`: a key made by moving some points of the
//!    other and adding some), two that match those points to each other and the runs between
//!    them by least work of limbs or by arc length. Each is judged by its **intrinsic
//!    in-betweens** at
//!    `t = ¼, ½, ¾` ([`InBetweenQuality`], edge tweak on the paper's interpolation, eq. 3–5,
//!    without the rotation field, which would blend a wrong matching's jumps of direction as
//!    shape and hide them; placed at the area centroid by the mean edge rotation, so the
//!    judgement depends on the matching only):
//!    * the **closure gap** `G`: the largest `|Σ L̄_i·(cos α_i, sin α_i)|` over the mean
//!      perimeter — a right matching of two poses interpolates lengths and angles into
//!      polygons that nearly close by themselves, a wrong one does not;
//!    * the **area deviation** `A`: the largest `|ln(area / ((1 − t)·area_A + t·area_B))|`;
//!    * **folds** `X`: the number of the three frames that cross themselves;
//!    * the **tumble** `R`: how far (radians) the frame at `t = ½` turns outside the keys' own
//!      range of orientation, `[min(0, ω), max(0, ω)]` widened by `TURN_MARGIN` (`guards.rs`),
//!      where `ω` is the least-squares (Procrustes) rotation of the matched A onto the matched B, vertex
//!      to vertex, and the frame's rotation the same of A onto the frame. A wrong cyclic offset
//!      turns the edges by much more than it turns the points, and the in-between placed by
//!      the mean edge rotation then tumbles away from both keys.
//!
//!      A matching found by a search vouches for the rotation `ω` it implies only when its
//!      in-betweens are good: when `G + A / 4 + X / 50` exceeds [`CREDIBLE_SCORE`], the range
//!      is the keys' own, `ω` taken from their uniform arc-length alignment instead (which
//!      aligns without rotation: keys of one character are drawn upright). A given labelling
//!      (step 1) always vouches for its own. A limb that swings by 135° is
//!      matched by a least-work path whose in-betweens close and keep their area, and keeps
//!      its swing; a head-and-shoulders bust matched to a standing figure by a path that
//!      implies a turn of 130° does not close, and its in-betweens must stay upright.
//!
//!      A half turn has no sense of its own: when the matched keys are congruent (an arrow
//!      pointing down and one pointing up) and `ω` is within the margin of ±π, the in-between
//!      may turn either way round (`guards.rs`).
//!    * the **asymmetry** `S`: when both keys are mirror-symmetric (`symmetry.rs`: a person
//!      or an animal seen from the front, a bust, a bell), how far the frame at `t = ½` is
//!      from a mirror symmetry of its own — its mirror error beyond the keys' tolerance, a
//!      fraction of `√|area|`. A matching that pairs the keys' halves keeps the symmetry; one
//!      that slides round the outline by part of a limb raises one arm before the other and
//!      leans, although it may close and keep its area as well.
//!
//!    A candidate **trips a guard** when some frame's area leaves `AREA_GUARD` × the
//!    interpolated area (`guards.rs`) or `R > 0`. The rule:
//!    candidates that trip no guard beat those that trip the area guard only, and those beat
//!    the ones that tumble (the automatic closure keeps a ballooning in-between's area with
//!    the wire; nothing turns a tumbling one back); among equals the least
//!    `score = G + A / 4 + X / 50 + R + S` wins. **Near-ties** — candidates within
//!    [`SCORE_TIE`] of the best score that trip the same guards, as the several matchings of a limb symmetric
//!    end to end that all close — go to the one nearest the uniform arc-length map (its mean
//!    distance from it, [`DEVIATION_TIE`] apart or more; closer than that the score decides).
//!    **Twins** — near-tied candidates with the winner's score to rounding
//!    ([`TWIN_TOLERANCE`]), matchings that differ by a symmetry of the keys such as the two
//!    ends of a uniform limb — are told apart by where the keys are: the one whose rigid part
//!    moves least (the root of a limb, which stays about its joint) wins, the choice the
//!    placement makes between equally long rigid parts. Candidates that are not twins but
//!    score within [`SCORE_EQUAL`] of the winner (and as near the arc-length map) close and
//!    keep their area alike; of those, the one that bends the outline's pieces least
//!    ([`local_misfit`]) wins — the raised arm of two figures matched in step, not with one
//!    side sliding past the other, which the in-betweens would widen into a wedge. Remaining
//!    exact ties go to the earlier candidate in the order turning, least work (the notes'
//!    bending), least work (turning-angle bending), arc length.
//!
//! 3. **In place.** Every matching above is found on the outlines alone, and none knows
//!    where the keys stand. When the winner moves a rigid part (`find_rigid_part`), one more
//!    candidate is built: least work of limbs with one pin, the nearest pair of like corners
//!    of the keys as they stand ([`in_place_pin`]). It replaces the winner when it trips no
//!    guard that the winner does not, scores within [`SCORE_TIE`] of it, and either keeps a
//!    rigid part exactly where both keys have it (displacement at most [`STANDING`] × the
//!    perimeter: keys made by moving some points of one path, with points added, as a
//!    forearm swung while the upper arm stays) or the winner moves the whole ring rigidly
//!    and the pinned matching moves its part less than [`IN_PLACE_GAIN`] times as far (an L
//!    and its mirror image with the root in place: the whole-ring rigid matching swaps root
//!    and tip). Drawings with no rigid part never ask for it, so the nearest corners of two
//!    unrelated outlines decide nothing.
//!
//! Rings of 1 000 vertices or more together build the candidates and judge them on two
//! threads (scoped, joined before the choice; one thread where the platform has none): the
//! matching is the same, bit for bit (tested).
//!
//! Pins name vertices for the least-work programme, so with pins [`Strategy::Auto`] is least
//! work alone; simplification ([`CorrespondOptions::simplify`]) applies to the least-work
//! candidate only (the others resample anyway).

use kurbo::{Line, ParamCurveNearest, Point};

use super::arc_length::{best_offset, normalized_samples, OFFSET_SAMPLES};
use super::arc_map::ArcMap;
use super::auto::{largest_gap, SCORE_TIMES};
use super::guards::KeyGuards;
use super::in_place::{in_place_pin, rigid_motion, RigidMotion, IN_PLACE_GAIN, STANDING};
use super::misfit::local_misfit;
use super::ring::{cumulative_arc, perimeter, validate};
use super::shared::shared_candidates;
use super::symmetry::{is_symmetric, mirror_error, SYMMETRIC};
use super::turning::{turning_map, SAMPLES};
use super::working::Keys;
use super::{
    correspond_least_work, structure, CorrespondError, CorrespondOptions, Correspondence, Key,
};
use crate::metrics::self_intersections_capped;
use crate::{Anchor, AngleLine, Blend, BlendOptions, Closure, Ring};

/// How [`correspond`](super::correspond) matches two closed rings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Strategy {
    /// Keep a given structure, else the best of the other three by their in-betweens (the
    /// default; see the module `select.rs`). With pins: least work.
    #[default]
    Auto,
    /// Least stretching and bending work (Sederberg & Greenwood 1992), with
    /// [`CorrespondOptions::work`] and [`CorrespondOptions::model`].
    LeastWork,
    /// Multi-scale turning angles with an arc-length prior (no pins).
    Turning,
    /// Uniform arc length with the best offset (no pins).
    ArcLength,
}

/// A matching whose in-betweens score above this (closure gap, area deviation and folds:
/// `G + A / 4 + X / 50`) does not vouch for the rotation it implies; its tumble is measured
/// against the rotation of the keys' uniform arc-length alignment (module docs). The right
/// matchings of the articulated benchmark score 0.03 or less, a bust matched to a standing
/// figure 0.2.
pub const CREDIBLE_SCORE: f64 = 0.1;

/// Most edge pairs tested for self-crossings per frame.
const CROSSING_TESTS: u64 = 2_000_000;

/// How the intrinsic in-betweens of a matching look (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InBetweenQuality {
    /// Largest closure gap over the mean perimeter.
    pub gap: f64,
    /// Largest `|ln(area / interpolated area)|`.
    pub area: f64,
    /// Frames (of three) that cross themselves.
    pub folds: usize,
    /// Radians the middle frame turns outside the keys' range of orientation.
    pub tumble: f64,
    /// How far the middle frame is from the mirror symmetry that both keys have (its mirror
    /// error beyond the tolerance, a fraction of `√|area|`; 0 when a key is not symmetric).
    pub asymmetry: f64,
    /// Whether an area left `AREA_GUARD` (`guards.rs`) or the middle frame tumbled.
    pub guard: bool,
}

impl InBetweenQuality {
    /// The score of the rule (smaller is better).
    pub fn score(&self) -> f64 {
        self.shape_score() + self.tumble + self.asymmetry
    }

    /// The score without the tumble, `G + A / 4 + X / 50`: how well the in-betweens close and
    /// keep their area, whatever their orientation.
    fn shape_score(&self) -> f64 {
        self.gap + 0.25 * self.area + self.folds as f64 / 50.0
    }

    /// Whether `self` beats `other` by the rule (guards first, then the score).
    pub fn beats(&self, other: &InBetweenQuality) -> bool {
        (self.trips(), self.score()) < (other.trips(), other.score())
    }

    /// Which guards the in-betweens trip, worst last: 0 none, 1 the area only, 2 the turn. An
    /// in-between that tumbles is worse than one that balloons: the automatic closure keeps
    /// a ballooning in-between's area with the wire, but nothing turns a tumbling one back.
    fn trips(&self) -> u8 {
        match (self.guard, self.tumble > 0.0) {
            (_, true) => 2,
            (true, false) => 1,
            (false, false) => 0,
        }
    }
}

/// The in-betweens of the compatible rings `a`, `b` judged by the rule; `None` when they
/// cannot be blended.
pub fn in_between_quality(a: &[Point], b: &[Point]) -> Option<InBetweenQuality> {
    judge_in_betweens(a, b, Labelling::Found)
}

/// Where a matching comes from, for the tumble (module docs).
#[derive(Clone, Copy, PartialEq)]
enum Labelling {
    /// Given with the keys (vertex `i` to vertex `i`, or a cyclic shift of it): it vouches for
    /// the rotation it implies, however good its in-betweens.
    Given,
    /// Found by a search: it vouches for its rotation only when its in-betweens score
    /// [`CREDIBLE_SCORE`] or less.
    Found,
}

/// [`in_between_quality`] of a matching from `source`.
fn judge_in_betweens(a: &[Point], b: &[Point], source: Labelling) -> Option<InBetweenQuality> {
    let guards = KeyGuards::new(a, b);
    let (ra, rb) = (Ring::new(a.to_vec()).ok()?, Ring::new(b.to_vec()).ok()?);
    let opts = BlendOptions {
        closure: Closure::EdgeTweak,
        anchor: Anchor::Centroid,
        angle_line: AngleLine::MeanRotation,
        rotation_window: 0.0,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&ra, &rb, &opts).ok()?;
    let per = 0.5 * (perimeter(a) + perimeter(b));
    let mut middle = None;
    let mut q = InBetweenQuality {
        gap: largest_gap(&blend, per),
        area: 0.0,
        folds: 0,
        tumble: 0.0,
        asymmetry: 0.0,
        guard: false,
    };
    for t in SCORE_TIMES {
        let frame = blend.at(t).ok()?;
        let g = guards.check(&frame.points, t);
        if g.area_ratio > 0.0 && g.area_ratio.is_finite() {
            q.area = q.area.max(g.area_ratio.ln().abs());
        } else {
            q.area = f64::INFINITY;
        }
        q.guard |= g.area_tripped();
        if self_intersections_capped(&frame.points, CROSSING_TESTS).count > 0 {
            q.folds += 1;
        }
        if t == 0.5 {
            q.tumble = g.turn_excess;
            middle = Some(frame.points);
        }
    }
    if source == Labelling::Found && q.shape_score() > CREDIBLE_SCORE {
        if let Some(frame) = &middle {
            let own = guards.with_rotation(alignment_rotation(a, b));
            q.tumble = own.check(frame, 0.5).turn_excess;
        }
    }
    // A mirror symmetry of both keys is kept by a matching that pairs their halves.
    if let Some(frame) = middle
        .as_deref()
        .filter(|_| is_symmetric(a) && is_symmetric(b))
    {
        q.asymmetry = mirror_error(frame).map_or(0.0, |e| (e - SYMMETRIC).max(0.0));
    }
    q.guard |= q.tumble > 0.0;
    (q.gap.is_finite()).then_some(q)
}

/// The keys' own rotation, whatever their matching: the least-squares rotation of A's uniform
/// arc-length samples onto B's at the best offset (`arc_length.rs`, which aligns them without
/// rotation).
fn alignment_rotation(a: &[Point], b: &[Point]) -> f64 {
    let (sa, sb) = (
        normalized_samples(a, OFFSET_SAMPLES),
        normalized_samples(b, OFFSET_SAMPLES),
    );
    let n = sa.len();
    if n == 0 || sb.len() != n {
        return 0.0;
    }
    let shift = (best_offset(&sa, &sb).0 * n as f64)
        .round()
        .rem_euclid(n as f64) as usize;
    crate::ring::procrustes_rotation_of(
        (0..n).map(|k| (sa[k].to_point(), sb[(k + shift) % n].to_point())),
    )
}

/// The offset of the uniform arc-length matching of the working rings.
fn offset_of(keys: &Keys) -> f64 {
    let (sa, sb) = (
        normalized_samples(&keys.a, OFFSET_SAMPLES),
        normalized_samples(&keys.b, OFFSET_SAMPLES),
    );
    best_offset(&sa, &sb).0
}

fn turning_candidate(keys: &Keys, prior: f64, opts: &CorrespondOptions) -> Option<Correspondence> {
    let (sa, sb) = (
        normalized_samples(&keys.a, SAMPLES),
        normalized_samples(&keys.b, SAMPLES),
    );
    let spacing = |s: &[kurbo::Vec2]| {
        let m = s.len();
        (0..m).map(|k| (s[(k + 1) % m] - s[k]).hypot()).sum::<f64>() / m as f64
    };
    let map = turning_map(&sa, &sb, (spacing(&sa), spacing(&sb)), prior)?;
    Some(keys.along(&map, opts))
}

/// The keys checked, their working rings, and the offset of their uniform arc-length map.
fn prepared(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<(Keys, f64), CorrespondError> {
    validate(a, Key::First)?;
    validate(b, Key::Second)?;
    let keys = Keys::new(a, b, opts);
    let offset = offset_of(&keys);
    Ok((keys, offset))
}

/// [`Strategy::ArcLength`].
pub(super) fn correspond_arc_length(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    let (keys, offset) = prepared(a, b, opts)?;
    Ok(keys.along(&ArcMap::uniform(offset), opts))
}

/// [`Strategy::Turning`].
pub(super) fn correspond_turning(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    let (keys, offset) = prepared(a, b, opts)?;
    turning_candidate(&keys, offset, opts).ok_or(CorrespondError::NoPath)
}

/// [`Strategy::Auto`].
pub(super) fn correspond_auto(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    auto_on_threads(a, b, opts, a.len() + b.len() >= PARALLEL_VERTICES)
}

/// [`correspond_auto`], its candidates computed and judged on two threads when `parallel`.
fn auto_on_threads(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
    parallel: bool,
) -> Result<Correspondence, CorrespondError> {
    if !opts.pins.is_empty() {
        return correspond_least_work(a, b, opts);
    }
    let (keys, offset) = prepared(a, b, opts)?;
    let near = ((offset * keys.b.len() as f64).round() as usize) % keys.b.len();
    let structural: Vec<Correspondence> = structure::structural_shifts(&keys.a, &keys.b, near)
        .into_iter()
        .map(|s| keys.shifted(s, opts))
        .collect();
    let arc = keys.along(&ArcMap::uniform(offset), opts);
    // Least work with bending as change of turning angle: articulated limbs.
    let limbs_opts = CorrespondOptions {
        work: opts.work.limbs_variant(),
        model: super::WorkModel::Given,
        ..opts.clone()
    };
    // The candidates are independent: on large rings the notes' least work (the costliest)
    // runs on a second thread beside the others. The result is the same either way.
    let (least, (turning, limbs)) = beside(
        parallel,
        || correspond_least_work(a, b, opts).ok(),
        || {
            let turning = turning_candidate(&keys, offset, opts);
            let limbs = (limbs_opts.work != opts.work)
                .then(|| correspond_least_work(a, b, &limbs_opts).ok())
                .flatten();
            (turning, limbs)
        },
    );
    let mut others: Vec<Correspondence> = Vec::with_capacity(5);
    others.extend(turning);
    let least = least.map(|c| {
        others.push(c);
        others.len() - 1
    });
    others.extend(limbs);
    others.push(arc);
    others.extend(shared_candidates((a, b), &keys, &limbs_opts, opts));
    let judge = |list: &[Correspondence]| -> Option<(InBetweenQuality, usize)> {
        let judged: Vec<(InBetweenQuality, usize)> =
            judged_in_parallel(list, parallel, |c| in_between_quality(&c.a, &c.b))
                .into_iter()
                .enumerate()
                .filter_map(|(k, q)| q.map(|q| (q, k)))
                .collect();
        let mut best: Option<(InBetweenQuality, usize)> = None;
        for (q, k) in &judged {
            if best.as_ref().is_none_or(|(b, _)| q.beats(b)) {
                best = Some((*q, *k));
            }
        }
        // Near-ties (a limb symmetric end to end has several matchings that all close): the
        // one nearest the uniform arc-length map; deviations within DEVIATION_TIE of the
        // nearest count as equal, and the score decides.
        let (top, _) = best?;
        let tied: Vec<(InBetweenQuality, usize, f64)> = judged
            .iter()
            .filter(|(q, _)| q.trips() == top.trips() && q.score() <= top.score() + SCORE_TIE)
            .map(|&(q, k)| (q, k, arc_deviation(&list[k], &keys, offset)))
            .collect();
        let nearest = tied.iter().map(|x| x.2).fold(f64::INFINITY, f64::min);
        let near: Vec<&(InBetweenQuality, usize, f64)> = tied
            .iter()
            .filter(|x| x.2 <= nearest + DEVIATION_TIE)
            .collect();
        let &&(q, k, _) = near
            .iter()
            .min_by(|x, y| x.0.score().total_cmp(&y.0.score()))?;
        // The least of `among` by `key` (the first of equals).
        let least = |among: Vec<(InBetweenQuality, usize)>, key: &dyn Fn(usize) -> f64| {
            among
                .into_iter()
                .map(|(q, k)| (q, k, key(k)))
                .min_by(|x, y| x.2.total_cmp(&y.2))
                .map(|x| (x.0, x.1))
        };
        // Twins (the same score to rounding: matchings that differ by a symmetry of the
        // keys, as the two ends of a uniform limb) are told apart by where the keys are,
        // not by the arc-length map, which is as ambiguous as they are.
        let twins: Vec<(InBetweenQuality, usize)> = tied
            .iter()
            .filter(|x| is_twin(&x.0, &q))
            .map(|x| (x.0, x.1))
            .collect();
        if twins.len() >= 2 {
            return least(twins, &|k| rigid_displacement(&list[k]));
        }
        // Scores equal to SCORE_EQUAL (the in-betweens close and keep their area alike):
        // the matching that bends the outline's pieces least (`misfit.rs`).
        let equal: Vec<(InBetweenQuality, usize)> = near
            .iter()
            .filter(|x| x.0.score() <= q.score() + SCORE_EQUAL)
            .map(|x| (x.0, x.1))
            .collect();
        if equal.len() < 2 {
            return Some((q, k));
        }
        least(equal, &|k| local_misfit(&list[k].a, &list[k].b))
    };
    // The given labelling first: kept against everything else, the shifted one included.
    let quality: Vec<Option<InBetweenQuality>> = judged_in_parallel(&structural, parallel, |c| {
        judge_in_betweens(&c.a, &c.b, Labelling::Given)
    });
    let mut best_other = judge(&others);
    // The in-place candidate (`in_place_pin`), asked for when the winner moves its rigid part.
    let size = perimeter(&keys.a).max(perimeter(&keys.b));
    if let Some((q, k)) = best_other {
        let moves = |m: &RigidMotion| m.displacement > STANDING * size;
        if let Some(winner) = rigid_motion(&others[k]).filter(moves) {
            let pin =
                in_place_pin(&keys.a, &keys.b).map(|(i, j)| (keys.index_a[i], keys.index_b[j]));
            let pinned = pin.and_then(|pin| {
                let o = CorrespondOptions {
                    pins: vec![pin],
                    ..limbs_opts.clone()
                };
                correspond_least_work(a, b, &o).ok()
            });
            let replaces = pinned.and_then(|c| {
                let m = rigid_motion(&c)?;
                let stands = m.displacement <= STANDING * size;
                let unswaps = winner.whole && m.displacement < IN_PLACE_GAIN * winner.displacement;
                if !(stands || unswaps) {
                    return None;
                }
                let p = in_between_quality(&c.a, &c.b)?;
                (p.trips() <= q.trips() && p.score() <= q.score() + SCORE_TIE).then_some((p, c))
            });
            if let Some((p, c)) = replaces {
                others.push(c);
                best_other = Some((p, others.len() - 1));
            }
        }
    }
    let kept = (0..structural.len()).find(|&k| {
        quality[k].as_ref().is_some_and(|q| {
            quality[k + 1..]
                .iter()
                .flatten()
                .chain(best_other.as_ref().map(|(o, _)| o))
                .all(|o| keeps_structure(q, o))
        })
    });
    if let Some(c) = kept.and_then(|k| structural.into_iter().nth(k)) {
        return Ok(c);
    }
    // No candidate can be blended (degenerate keys): least work's answer, else arc length's.
    match best_other.map(|(_, k)| k).or(least) {
        Some(k) => Ok(others.swap_remove(k)),
        None => others.pop().ok_or(CorrespondError::NoPath),
    }
}

/// Rings with at least this many vertices together compute their candidates on two threads.
const PARALLEL_VERTICES: usize = 1_000;

/// `judge` of every candidate, in order; the first half on a second thread when `parallel`.
fn judged_in_parallel(
    list: &[Correspondence],
    parallel: bool,
    judge: impl Fn(&Correspondence) -> Option<InBetweenQuality> + Sync,
) -> Vec<Option<InBetweenQuality>> {
    let (front, back) = list.split_at(list.len() / 2);
    let each = |part: &[Correspondence]| part.iter().map(&judge).collect::<Vec<_>>();
    let (mut front, back) = beside(parallel && !front.is_empty(), || each(front), || each(back));
    front.extend(back);
    front
}

/// `(first(), second())`, `first` on a scoped thread of its own when `parallel` (and the
/// platform can start one), else one after the other. A panic in `first` is passed on.
fn beside<A: Send, B>(
    parallel: bool,
    first: impl FnOnce() -> A + Send,
    second: impl FnOnce() -> B,
) -> (A, B) {
    if !parallel {
        return (first(), second());
    }
    // Whichever thread takes `first` out of the cell runs it: the spawned one, or this one
    // on a platform that cannot start threads.
    let cell = std::sync::Mutex::new(Some(first));
    let take = || cell.lock().ok().and_then(|mut f| f.take());
    std::thread::scope(|scope| {
        let spawned = std::thread::Builder::new().spawn_scoped(scope, || take().map(|f| f()));
        let b = second();
        let a = match spawned.map(|h| h.join()) {
            Ok(Ok(a)) => a,
            Ok(Err(panic)) => std::panic::resume_unwind(panic),
            Err(_) => None,
        };
        match a.or_else(|| take().map(|f| f())) {
            Some(a) => (a, b),
            None => unreachable!("`first` is taken once and run"),
        }
    })
}

/// Whether a structural candidate of quality `q` is kept against the best other `o`: unless
/// it trips a guard that `o` does not, or its score exceeds `2·score(o) +`
/// [`STRUCTURE_SLACK`].
fn keeps_structure(q: &InBetweenQuality, o: &InBetweenQuality) -> bool {
    q.trips() <= o.trips() && q.score() <= 2.0 * o.score() + STRUCTURE_SLACK
}

/// Candidates whose scores are within this of the best (and that trip the same guards) are
/// near-ties, decided by their distance from the uniform arc-length map (the mean distance from it in fractions of a lap).
pub const SCORE_TIE: f64 = 0.02;

/// Near-tied candidates (not twins) whose scores are within this of the winner's score count
/// as equal, and the local misfit ([`local_misfit`]) decides between them (module docs).
pub const SCORE_EQUAL: f64 = 0.002;

/// Arc deviations (the mean distance from the uniform arc-length map, in fractions of a lap) within this of the nearest count as
/// equal among near-ties.
pub const DEVIATION_TIE: f64 = 0.02;

/// The mean distance, in fractions of a lap weighted by A's arc length, of a matching from the
/// uniform arc-length map with offset `offset`: `|wrap(v_i − u_i − offset)|` over the output
/// pairs, `u_i` the fraction of pair `i` along A and `v_i` along the working B.
fn arc_deviation(c: &Correspondence, keys: &Keys, offset: f64) -> f64 {
    let fractions = |ring: &[Point]| -> Vec<f64> {
        let cum = cumulative_arc(ring);
        let per = cum[ring.len()];
        cum[..ring.len()]
            .iter()
            .map(|x| if per > 0.0 { x / per } else { 0.0 })
            .collect()
    };
    let (u, v) = (fractions(&c.a), fractions(&c.b));
    let n = c.a.len();
    if n == 0 || c.b.len() != n {
        return f64::INFINITY;
    }
    // Where the output's first pair sits on each key: its first points' fractions along the
    // input rings.
    let u0 = position_on(&keys.a, c.a[0]);
    let v0 = position_on(&keys.b, c.b[0]);
    let mut total = 0.0;
    let mut weight = 0.0;
    for i in 0..n {
        let w = c.a[i].distance(c.a[(i + 1) % n]);
        let d = (v0 + v[i] - u0 - u[i] - offset).rem_euclid(1.0);
        total += w * d.min(1.0 - d);
        weight += w;
    }
    if weight > 0.0 {
        total / weight
    } else {
        f64::INFINITY
    }
}

/// The fraction of arc length along `ring` (from its vertex 0) of its point nearest `p`.
fn position_on(ring: &[Point], p: Point) -> f64 {
    let n = ring.len();
    let mut s = 0.0;
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..n {
        let edge = Line::new(ring[k], ring[(k + 1) % n]);
        let near = edge.nearest(p, 0.0);
        if near.distance_sq < best.0 {
            best = (near.distance_sq, s + near.t * edge.length());
        }
        s += edge.length();
    }
    if s > 0.0 {
        best.1 / s
    } else {
        0.0
    }
}

/// Whether two qualities are the same to rounding ([`TWIN_TOLERANCE`]): twins.
fn is_twin(q: &InBetweenQuality, o: &InBetweenQuality) -> bool {
    q.trips() == o.trips()
        && q.folds == o.folds
        && (q.score() - o.score()).abs() <= TWIN_TOLERANCE * q.score().abs().max(o.score().abs())
}

/// Scores within this relative difference are the same to rounding: [`Strategy::Auto`] then
/// keeps the twin whose rigid part moves least ([`rigid_displacement`]).
pub const TWIN_TOLERANCE: f64 = 1e-9;

/// The root-mean-square displacement of the rigid part of a matching
/// ([`find_rigid_part`](crate::placement::find_rigid_part)), from the first key to the second;
/// infinite when the matching has none. Of two matchings that are equally good by their
/// in-betweens, the one that leaves some part in place (the root of a limb about its fixed
/// joint) is the one the keys' positions tell: the placement makes the same choice between
/// equally long rigid parts.
fn rigid_displacement(c: &Correspondence) -> f64 {
    rigid_motion(c).map_or(f64::INFINITY, |m| m.displacement)
}

/// The absolute slack of the rule that keeps a structural candidate: kept unless its score exceeds
/// twice the best other's plus this.
pub const STRUCTURE_SLACK: f64 = 0.1;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::articulated::benchmark_cases;

    #[test]
    fn procrustes_finds_a_rotation() {
        let a = [(0., 0.), (2., 0.), (2., 1.), (0., 1.)].map(|(x, y)| Point::new(x, y));
        let m = kurbo::Affine::translate((5.0, 1.0)) * kurbo::Affine::rotate(0.8);
        let b: Vec<Point> = a.iter().map(|p| m * *p).collect();
        assert!((crate::ring::procrustes_rotation(&a, &b) - 0.8).abs() < 1e-12);
    }

    /// Two threads or one, the same matching, bit for bit; `beside` keeps the order of its
    /// results and passes a panic on.
    #[test]
    fn threads_do_not_change_the_matching() {
        let ring = |n: usize, phase: f64, wobble: f64| -> Vec<Point> {
            (0..n)
                .map(|k| {
                    let th = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = 1.0 + wobble * (3.0 * th + phase).sin() + 0.05 * (17.0 * th).cos();
                    Point::new(r * th.cos(), r * th.sin())
                })
                .collect()
        };
        let (a, b) = (ring(420, 0.0, 0.3), ring(610, 0.9, 0.2));
        let opts = CorrespondOptions::default();
        let one = auto_on_threads(&a, &b, &opts, false).unwrap();
        let two = auto_on_threads(&a, &b, &opts, true).unwrap();
        assert_eq!((one.a, one.b, one.start), (two.a, two.b, two.start));
        assert_eq!(one.work.to_bits(), two.work.to_bits());
        assert_eq!(beside(true, || 1, || 2), (1, 2));
        assert_eq!(beside(false, || "a", || "b"), ("a", "b"));
        let caught = std::panic::catch_unwind(|| beside(true, || panic!("first"), || 2));
        assert!(caught.is_err());
    }

    #[test]
    fn limb_poses_keep_their_labelling() {
        for case in benchmark_cases() {
            let (a, b) = (case.key_a(), case.key_b());
            let c = correspond_auto(&a, &b, &CorrespondOptions::default()).unwrap();
            assert_eq!(c.a, a, "{}", case.name);
            assert_eq!(c.b, b, "{}", case.name);
        }
    }

    #[test]
    fn quality_prefers_guards_then_score() {
        let q = |gap: f64, guard: bool| InBetweenQuality {
            gap,
            area: 0.0,
            folds: 0,
            tumble: 0.0,
            asymmetry: 0.0,
            guard,
        };
        assert!(q(0.5, false).beats(&q(0.01, true)));
        assert!(q(0.01, false).beats(&q(0.02, false)));
        assert!(!q(0.02, false).beats(&q(0.02, false)));
        // A tumble is worse than a balloon, whatever the scores.
        let tumbles = InBetweenQuality {
            tumble: 0.01,
            ..q(0.0, true)
        };
        assert!(q(0.5, true).beats(&tumbles));
        assert!(!tumbles.beats(&q(0.5, true)));
    }
}
