//! Vertex correspondence by least work (Sederberg & Greenwood 1992).
//!
//! Two key polygons rarely come with matching vertices: icons, glyphs and traced silhouettes have
//! unrelated vertex counts and start points. This module pairs them up so that the intrinsic
//! blend (Sederberg, Gao, Wang & Mu 1993) can interpolate them. It is pure computation on plain
//! closed rings, `&[kurbo::Point]` with the first vertex not repeated.
//!
//! # The model
//!
//! (Notes: `shared/papers/correspondence-sg92.md`.) Key A is a wire bent and stretched into key
//! B. A correspondence pairs every vertex of A with a point of B and vice versa, and costs
//!
//! * the **stretching work** of each edge, `W_s = k_s·|L1 − L0|^e_s / ((1 − c_s)·min + c_s·max)`,
//! * the **bending work** of each corner, `W_b = k_b·(Δθ + m_b·Δθ*)^e_b (+ p_b on a fold)`,
//!
//! with the constants of [`WorkParams`] (defaults `k_s = 1, e_s = 2, c_s = 0.5, k_b = 1,
//! e_b = 2, m_b = 10, p_b = 1000`, lengths in mean-edge units, angles in degrees);
//! [`angle_travel`] explains how `Δθ`, `Δθ*` and folds are computed exactly, and
//! [`BendMeasure`] offers measuring them as the intrinsic blend moves a corner instead.
//! [`WorkModel::Auto`] runs both measures (the second in radians) and keeps, per pair, the
//! matching whose intrinsic in-betweens close best ([`blend_closure_score`]).
//!
//! # The search
//!
//! On the grid of (vertex of A, vertex of B) a correspondence of open polylines is a monotone
//! staircase: a diagonal step maps an edge to an edge, a horizontal or vertical one collapses an
//! edge of one key onto a vertex of the other. Each step pays for the edge it settles and for the
//! corner it leaves, so dynamic programming finds the least-work path. Closed rings also need the
//! starting pair: [`StartSearch::Exhaustive`] tries every start exactly (Maes' divide and conquer,
//! `O(m·n·log n)`), [`StartSearch::Fast`] refines a shape-alignment guess in a band, in
//! `O((m + n)·band)`.
//!
//! # Around it
//!
//! * **Orientation.** If the signed areas of the keys differ in sign, B is reversed before
//!   matching ([`Correspondence::reversed_b`]).
//! * **Rotation.** Bending is measured after turning B onto A by the rotation of the best first
//!   guess (none when the keys are upright), so a rotated copy matches like an unrotated one.
//! * **Pins** `(I, J)` split the rings into independent open pieces (see [`CorrespondOptions::pins`]).
//! * **Simplification** of dense inputs ([`simplify()`]) keeps the pinned vertices.
//! * **Output.** Where the path collapses an edge onto a vertex, the output instead spreads the
//!   unmatched vertices along the other key's edges in proportion to arc length (see
//!   [`Origin`] and the note in `compatible.rs`), giving two rings of equal count where vertex `i`
//!   of [`Correspondence::a`] travels to vertex `i` of [`Correspondence::b`].
//! * **Several contours** are paired by [`pair_contours`]; contours without a partner grow from
//!   or shrink to a point ([`collapsed_partner`]).
//!
//! # Files
//!
//! | file | what |
//! |---|---|
//! | `work.rs` | [`WorkParams`], `W_s`, `W_b` and the exact angle analysis ([`angle_travel`]) |
//! | `costs.rs` | the work of each grid step, precomputed per vertex |
//! | `least_work.rs` | the dynamic programme over a banded region of the grid |
//! | `guess.rs` | first guess of the shift (arc-length Procrustes alignment) |
//! | `auto.rs` | choosing the work model per pair ([`WorkModel`], [`blend_closure_score`]) |
//! | `cyclic.rs` | the start search ([`StartSearch`]): exact (Maes) and fast (band, coarse to fine) |
//! | `pins.rs` | pin validation and order |
//! | `compatible.rs` | from the path to two rings of equal count ([`Origin`]) |
//! | `simplify.rs` | Douglas–Peucker on closed rings ([`simplify()`]) |
//! | `select.rs` | the default choice among candidate matchings ([`Strategy::Auto`]) |
//! | `misfit.rs` | how far a matching bends the outline's pieces ([`local_misfit`]) |
//! | `contours.rs` | pairing several contours ([`pair_contours`], [`collapsed_partner`]) |
//! | `shapes.rs` | pairing and matching whole shapes ([`correspond_contours`]) |
//!
//! # Which call for which keys
//!
//! * Two rings: [`correspond`] with [`CorrespondOptions`] (the default strategy keeps a given
//!   structure, else picks the best candidate; [`Strategy`] names one); rings already in
//!   correspondence: [`correspond_by_index`] (equal counts, else
//!   [`CorrespondError::CountMismatch`]).
//! * Pins: `(I, J)` in [`CorrespondOptions::pins`] sends vertex `I` of the first ring to vertex
//!   `J` of the second (least work only).
//! * Several closed contours: [`correspond_contours`] pairs them ([`PairBy`],
//!   [`pair_contours`]) and matches each [`Pairing::Matched`] pair; a contour without a
//!   partner gets its [`collapsed_partner`], to be blended *linearly* (a ring of zero size
//!   cannot go through the intrinsic blend). Pins per contour: [`correspond_contours_pinned`];
//!   errors about a pair come wrapped in [`CorrespondError::InPair`] (renumber them with
//!   [`CorrespondError::renumber_contours`] if the contours passed were a selection).
//! * Keys as read from files, closed contours and open paths together:
//!   [`correspond_outlines`], which returns the [`ContourPair`](crate::ContourPair)s a
//!   [`ShapeBlend`](crate::ShapeBlend) takes.
//! * Large rings: [`CorrespondOptions::simplify`].
//! * What a matching did: [`Correspondence::a`] and [`Correspondence::b`] are the matched
//!   rings (same count); [`Correspondence::pairs`] the matched points, and
//!   [`Correspondence::origin_a`]/[`origin_b`](Correspondence::origin_b) tell input vertices
//!   from inserted points.
//!
//! # Limits
//!
//! * The fast search is not always the least work: on the test set it agrees with the exhaustive
//!   one on 51 of 56 pairs, and is within a few percent otherwise (`BENCHMARKS.md`).
//! * Near-symmetric shapes have several nearly equal correspondences; which one wins can flip
//!   with small changes of the input. Pin one vertex to decide.
//! * Bending is measured on the linear blend of edge vectors after turning B onto A, as in the
//!   notes; the intrinsic blend of the project interpolates angles instead, so a fold the model
//!   penalises may not occur in the intrinsic blend and vice versa.
//! * **Articulated shapes** (limbs whose parts turn by different amounts) are matched badly by the
//!   notes' bending model: on the limb benchmark the least work found is below the true
//!   correspondence's, so no search can help (`correspond/LIMBS.md` has the figures). Measuring
//!   bending as the intrinsic blend does ([`BendMeasure::TurningAngle`]) in
//!   [`AngleUnit::Radians`] recovers most limbs (the CLI's demo arm exactly), plus one pin for
//!   limbs that are symmetric end to end; it is not the default because the fast search then
//!   agrees less often with the exhaustive one on unrelated shapes. [`WorkModel::Auto`]
//!   matches as well as the better of the two on every limb case and still recovers similar
//!   copies, at about 1.3–1.7 times the time; it is not the default either (on unrelated
//!   shapes it mostly keeps the turning-angle matching, whose fast search is less reliable).
//!   Figures and diagnosis: `correspond/LIMBS.md`.
//!
//! # Example
//!
//! ```
//! use kurbo::Point;
//! use shapeblend::correspond::{correspond, CorrespondOptions};
//! let quad = [(0., 0.), (3., 0.), (3., 2.), (0., 1.)].map(|(x, y)| Point::new(x, y));
//! // The same quadrilateral starting elsewhere, with an extra vertex on one side.
//! let other = [(3., 0.), (3., 1.), (3., 2.), (0., 1.), (0., 0.)].map(|(x, y)| Point::new(x, y));
//! let c = correspond(&quad, &other, &CorrespondOptions::default()).unwrap();
//! assert_eq!(c.a.len(), c.b.len());
//! assert_eq!(c.a.len(), 5);
//! for (p, q) in c.a.iter().zip(&c.b) {
//!     assert!(p.distance(*q) < 1e-9);
//! }
//! ```

mod arc_length;
mod arc_map;
mod auto;
mod compatible;
mod contours;
mod costs;
mod cyclic;
mod error;
mod guards;
mod guess;
mod in_place;
mod keys;
mod least_work;
mod misfit;
mod open;
mod outlines;
mod pins;
mod ring;
mod select;
mod shapes;
mod shared;
mod simplify;
mod structure;
mod symmetry;
mod turning;
mod work;
mod working;

use kurbo::Point;

pub use auto::{blend_closure_score, WorkModel};
pub use compatible::Origin;
pub use contours::{collapsed_partner, pair_contours, CollapsedPartner, PairBy, Pairing};
pub use cyclic::StartSearch;
pub use error::{CorrespondError, Key};
pub use guards::{FrameGuard, KeyGuards, AREA_GUARD, CONGRUENT_RESIDUAL, TURN_MARGIN};
pub use keys::correspond_keys;
pub use misfit::local_misfit;
pub use open::{correspond_open, correspond_open_keys};
pub use outlines::{correspond_outlines, OutlineMatch};
use ring::signed_area;
pub use select::{
    in_between_quality, InBetweenQuality, Strategy, CREDIBLE_SCORE, DEVIATION_TIE, SCORE_EQUAL,
    SCORE_TIE, STRUCTURE_SLACK,
};
pub use shapes::{correspond_contours, correspond_contours_pinned, ContourMatch};
pub use simplify::simplify;
pub use work::{angle_travel, AngleTravel, AngleUnit, BendMeasure, Corner, LengthUnit, WorkParams};

use compatible::{CyclicPath, Working};
use costs::{Step, StepCosts};
use least_work::{least_work_path, DiagonalCache, Region};
use pins::Pin;

/// Options of [`correspond`].
#[derive(Clone, Debug, PartialEq)]
pub struct CorrespondOptions {
    /// The constants of the work model.
    pub work: WorkParams,
    /// Pins `(I, J)`: input vertex `I` of the first key goes to input vertex `J` of the second.
    /// They must name distinct vertices in the same cyclic order around both keys (after B is
    /// reversed, if it is); they split the rings into independent open pieces and the pinned
    /// vertices are vertices of both outputs.
    pub pins: Vec<(usize, usize)>,
    /// Simplify both rings with this tolerance (input units) before matching, keeping the pinned
    /// vertices; the outputs then contain only the kept vertices (and inserted points).
    pub simplify: Option<f64>,
    /// How the starting pair of the closed rings is searched (when there are no pins).
    pub search: StartSearch,
    /// Reverse the second key when the orientations (signs of the signed areas) differ.
    /// Default `true`.
    pub allow_reverse: bool,
    /// Whether [`work`](Self::work) is used as given or chosen per pair between it and its
    /// articulated variant ([`WorkModel::Auto`]). Default [`WorkModel::Given`].
    pub model: WorkModel,
    /// How the rings are matched: [`Strategy::Auto`] (the default) keeps a given structure or
    /// the best of turning angles, least work and arc length by their in-betweens;
    /// [`work`](Self::work), [`model`](Self::model) and [`search`](Self::search) are those of
    /// the least-work programme.
    pub strategy: Strategy,
}

impl Default for CorrespondOptions {
    fn default() -> Self {
        CorrespondOptions {
            work: WorkParams::default(),
            pins: Vec::new(),
            simplify: None,
            search: StartSearch::Fast,
            allow_reverse: true,
            model: WorkModel::Given,
            strategy: Strategy::Auto,
        }
    }
}

impl CorrespondOptions {
    /// The default options with [`Strategy::LeastWork`]: the least-work programme alone.
    pub fn least_work() -> CorrespondOptions {
        CorrespondOptions {
            strategy: Strategy::LeastWork,
            ..CorrespondOptions::default()
        }
    }
}

impl CorrespondOptions {
    /// The options [`correspond_contours`] matches each pair of contours with, for shapes of
    /// `contours_a` and `contours_b` contours: these options, without the pins unless both
    /// shapes have a single contour (pins name vertices of single contours; pins of one contour
    /// of a multi-contour shape go to [`correspond_contours_pinned`]).
    ///
    /// ```
    /// use shapeblend::correspond::CorrespondOptions;
    /// let o = CorrespondOptions { pins: vec![(0, 2)], ..CorrespondOptions::default() };
    /// assert_eq!(o.per_contour_pair(1, 1), o);
    /// assert!(o.per_contour_pair(2, 1).pins.is_empty());
    /// ```
    pub fn per_contour_pair(&self, contours_a: usize, contours_b: usize) -> CorrespondOptions {
        let single = contours_a == 1 && contours_b == 1;
        CorrespondOptions {
            pins: if single {
                self.pins.clone()
            } else {
                Vec::new()
            },
            ..self.clone()
        }
    }
}

/// Two compatible rings and how they were obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct Correspondence {
    /// The first key, with inserted points: vertex `i` travels to `b[i]`.
    pub a: Vec<Point>,
    /// The second key (reversed if [`reversed_b`](Self::reversed_b)), with inserted points.
    pub b: Vec<Point>,
    /// Where each vertex of [`a`](Self::a) comes from, in input indices of the first key.
    pub origin_a: Vec<Origin>,
    /// Where each vertex of [`b`](Self::b) comes from, in input indices of the second key.
    pub origin_b: Vec<Origin>,
    /// Whether the second key was traversed backwards because the orientations differ.
    pub reversed_b: bool,
    /// Total stretching and bending work of the least-work path.
    pub work: f64,
    /// The first output pair, as input vertex indices `(of a, of b)`; for a pinned
    /// correspondence, the first pin in the order of the first key.
    pub start: (usize, usize),
}

impl Correspondence {
    /// The matched pairs `(a[i], b[i])`.
    pub fn pairs(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        self.a.iter().copied().zip(self.b.iter().copied())
    }

    /// The pairs where both points are input vertices, as input indices `(of a, of b)`.
    pub fn vertex_pairs(&self) -> Vec<(usize, usize)> {
        self.origin_a
            .iter()
            .zip(&self.origin_b)
            .filter_map(|pair| match pair {
                (Origin::Vertex(i), Origin::Vertex(j)) => Some((*i, *j)),
                _ => None,
            })
            .collect()
    }
}

/// The correspondence of the closed rings `a` and `b` by [`CorrespondOptions::strategy`]:
/// by default ([`Strategy::Auto`]) a given structure kept, else the best of the turning-angle
/// programme, least work and uniform arc length by their in-betweens (see [`Strategy`]).
/// For matchings other than least work, [`Correspondence::work`] is the work of the output
/// rings matched vertex to vertex.
///
/// Errors name the problem: fewer than three vertices, a non-finite coordinate, a perimeter
/// that is zero or too large for an `f64` ([`CorrespondError::PerimeterOverflow`]), a pin out
/// of range, sharing a vertex or out of cyclic order, an invalid constant or tolerance, or a
/// least work too large for an `f64` ([`CorrespondError::WorkOverflow`]). The function never
/// panics on any input.
pub fn correspond(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    match opts.strategy {
        Strategy::Auto => select::correspond_auto(a, b, opts),
        Strategy::LeastWork => correspond_least_work(a, b, opts),
        Strategy::Turning => select::correspond_turning(a, b, opts),
        Strategy::ArcLength => select::correspond_arc_length(a, b, opts),
    }
}

/// The least-work correspondence, with the work model of [`CorrespondOptions::model`].
fn correspond_least_work(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    match opts.model {
        WorkModel::Given => correspond_given(a, b, opts),
        WorkModel::Auto => auto::correspond_auto(a, b, opts),
    }
}

/// [`correspond`] with [`CorrespondOptions::work`] as given.
fn correspond_given(
    a: &[Point],
    b: &[Point],
    opts: &CorrespondOptions,
) -> Result<Correspondence, CorrespondError> {
    ring::validate(a, Key::First)?;
    ring::validate(b, Key::Second)?;
    opts.work.validate()?;
    if let Some(tol) = opts.simplify {
        if !(tol.is_finite() && tol >= 0.0) {
            return Err(CorrespondError::InvalidTolerance(tol));
        }
    }
    pins::check_range(&opts.pins, a.len(), b.len())?;
    let (m0, n0) = (a.len(), b.len());
    let (reversed, order_b) = working_order(a, b, opts.allow_reverse);
    let b_ordered: Vec<Point> = order_b.iter().map(|&k| b[k]).collect();
    let pin_b_ordered = |j: usize| if reversed { (n0 - j) % n0 } else { j };
    let (index_a, index_b): (Vec<usize>, Vec<usize>) = match opts.simplify {
        Some(tol) => {
            let keep_a: Vec<usize> = opts.pins.iter().map(|p| p.0).collect();
            let keep_b: Vec<usize> = opts.pins.iter().map(|p| pin_b_ordered(p.1)).collect();
            let ka = simplify(a, tol, &keep_a)?;
            let kb = simplify(&b_ordered, tol, &keep_b)?;
            (ka, kb.iter().map(|&k| order_b[k]).collect())
        }
        None => ((0..m0).collect(), order_b.clone()),
    };
    let ring_a: Vec<Point> = index_a.iter().map(|&k| a[k]).collect();
    let ring_b: Vec<Point> = index_b.iter().map(|&k| b[k]).collect();
    // Working position of an input vertex (the pinned ones are always kept).
    let working = |index: &[usize], k: usize, key_order: &dyn Fn(usize) -> usize| {
        index
            .binary_search_by_key(&key_order(k), |&x| key_order(x))
            .unwrap_or(0)
    };
    let pins: Vec<Pin> = opts
        .pins
        .iter()
        .map(|&(i, j)| Pin {
            input: (i, j),
            a: working(&index_a, i, &|k| k),
            b: working(&index_b, j, &pin_b_ordered),
        })
        .collect();
    let pins = pins::order(pins, ring_b.len(), reversed)?;

    let guesses = guess::candidate_shifts(&ring_a, &ring_b, 3);
    // B is turned onto A by the best alignment's rotation before bending is measured.
    let rotation = guesses.first().map_or(0.0, |g| -g.rotation);
    let costs = StepCosts::new(&ring_a, &ring_b, rotation, &opts.work);
    let path = if pins.is_empty() {
        let best = match opts.search {
            StartSearch::Exhaustive => cyclic::exhaustive(&costs),
            StartSearch::Fast => cyclic::fast(&costs, &ring_a, &ring_b, &guesses)
                .or_else(|| cyclic::exhaustive(&costs)),
        };
        let best = best.ok_or(CorrespondError::NoPath)?;
        CyclicPath {
            start: (0, best.start % ring_b.len()),
            steps: best.steps,
            forced: Vec::new(),
        }
    } else {
        pinned_path(&costs, &ring_a, &ring_b, &pins, opts.search)?
    };
    // The programmes add capped step costs (see `StepCosts`); the work reported is the sum of
    // the true ones, which equals the programme's unless a step was capped.
    let work = least_work::path_work(&costs, path.start.0, path.start.1, &path.steps);
    if !work.is_finite() {
        return Err(CorrespondError::WorkOverflow);
    }
    let out = compatible::build(
        &path,
        &Working {
            ring: &ring_a,
            input_index: &index_a,
        },
        &Working {
            ring: &ring_b,
            input_index: &index_b,
        },
    );
    let start = match (out.origin_a.first(), out.origin_b.first()) {
        (Some(Origin::Vertex(i)), Some(Origin::Vertex(j))) => (*i, *j),
        _ => (index_a[path.start.0], index_b[path.start.1]),
    };
    Ok(Correspondence {
        a: out.a,
        b: out.b,
        origin_a: out.origin_a,
        origin_b: out.origin_b,
        reversed_b: reversed,
        work,
        start,
    })
}

/// Whether B is traversed backwards (the signed areas differ in sign and reversing is
/// allowed), and the working order of B: the input index of each working vertex (vertex 0
/// stays first).
fn working_order(a: &[Point], b: &[Point], allow_reverse: bool) -> (bool, Vec<usize>) {
    let n = b.len();
    let reversed = allow_reverse && signed_area(a) * signed_area(b) < 0.0;
    let order = if reversed {
        (0..n).map(|k| (n - k) % n).collect()
    } else {
        (0..n).collect()
    };
    (reversed, order)
}

/// Above this many cells a pinned piece is solved in a band (with [`StartSearch::Fast`]).
const FULL_PIECE_CELLS: usize = 250_000;

/// The path through every pin: one open programme per piece between consecutive pins.
fn pinned_path(
    costs: &StepCosts,
    ring_a: &[Point],
    ring_b: &[Point],
    pins: &[Pin],
    search: StartSearch,
) -> Result<CyclicPath, CorrespondError> {
    let (m, n) = (ring_a.len(), ring_b.len());
    let mut steps = Vec::new();
    let mut forced = Vec::new();
    for (x, pin) in pins.iter().enumerate() {
        let next = pins[(x + 1) % pins.len()];
        // A single pin makes one piece all the way round.
        let rows = match (next.a + m - pin.a) % m {
            0 => m,
            d => d,
        };
        let cols = match (next.b + n - pin.b) % n {
            0 => n,
            d => d,
        };
        let (start, end) = (pin.b, pin.b + cols);
        let full = (rows + 1) * (cols + 1) <= FULL_PIECE_CELLS || search == StartSearch::Exhaustive;
        let piece = if full {
            let region = Region::full(rows, start, end);
            least_work_path(
                costs,
                &mut DiagonalCache::None,
                pin.a,
                rows,
                start,
                end,
                &region,
            )
        } else {
            let w = (rows.max(cols) / 32).clamp(8, 64);
            let band = cyclic::arc_band(ring_a, ring_b, pin.a, rows, start, cols, w);
            let mut cache = DiagonalCache::None;
            let mut best = least_work_path(costs, &mut cache, pin.a, rows, start, end, &band);
            for _ in 0..2 {
                let Some(prev) = &best else { break };
                let band = prev.spans(rows).normalized(w);
                match least_work_path(costs, &mut cache, pin.a, rows, start, end, &band) {
                    Some(p) if p.work < prev.work => best = Some(p),
                    _ => break,
                }
            }
            best
        };
        let piece = piece.ok_or(CorrespondError::NoPath)?;
        forced.push(steps.len());
        steps.extend(piece.steps);
    }
    let first = pins[0];
    Ok(CyclicPath {
        start: (first.a, first.b),
        steps,
        forced,
    })
}

/// The correspondence of two rings of equal vertex count taken index by index: no search, no reversal; the work is that of the all-diagonal path
/// ([`CorrespondError::WorkOverflow`] if it is too large for an `f64`).
pub fn correspond_by_index(
    a: &[Point],
    b: &[Point],
    work: &WorkParams,
) -> Result<Correspondence, CorrespondError> {
    ring::validate(a, Key::First)?;
    ring::validate(b, Key::Second)?;
    work.validate()?;
    if a.len() != b.len() {
        return Err(CorrespondError::CountMismatch {
            a: a.len(),
            b: b.len(),
        });
    }
    let rotation = -guess::rotation_at_zero_shift(a, b);
    let costs = StepCosts::new(a, b, rotation, work);
    let steps = vec![Step::Diagonal; a.len()];
    let work = least_work::path_work(&costs, 0, 0, &steps);
    if !work.is_finite() {
        return Err(CorrespondError::WorkOverflow);
    }
    Ok(Correspondence {
        a: a.to_vec(),
        b: b.to_vec(),
        origin_a: (0..a.len()).map(Origin::Vertex).collect(),
        origin_b: (0..b.len()).map(Origin::Vertex).collect(),
        reversed_b: false,
        work,
        start: (0, 0),
    })
}
