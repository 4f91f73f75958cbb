//! Fuzz vertex correspondence: arbitrary rings, open polylines and sets of contours with
//! arbitrary options must never panic, and every answer must be one the documentation allows:
//!
//! * a successful [`Correspondence`] has equal counts, every input vertex (every kept one,
//!   with simplification) exactly once and in cyclic order (backwards for a reversed second
//!   key), inserted points on the edge to the next kept vertex with `t` in `(0, 1)` (0 or 1 only
//!   against a zero-length edge), the pins as vertex pairs, the documented `start` and
//!   `reversed_b`, finite points and a finite, non-negative work;
//! * the exhaustive search is the least work: no more than the fast search's, and for rings of
//!   up to 24 vertices equal to the least over every start (each pinned at `(0, s)`);
//! * an error is one the input can cause (pin errors only with pins, a parameter error only
//!   for invalid constants, an overflow only for custom constants or lengths in input units),
//!   never [`CorrespondError::NoPath`] ("a bug");
//! * pairings cover every contour once, open matching keeps both ends, simplification keeps
//!   at least three vertices and every valid kept one, and bending analysis is finite.
//!
//! Six header bytes, then the option bytes the header asks for, then the points:
//!
//! * `h[0]` bits 0–2, what is fuzzed: 0–2 a pair of rings through [`correspond`]; 3 several
//!   contours per key through [`pair_contours`] and [`correspond_contours`]; 4 open polylines
//!   through [`correspond_open`]; 5 [`correspond_by_index`]; 6 [`simplify`] of one ring; 7
//!   [`angle_travel`] and [`WorkParams::corner_work`] of two corners (four points as vectors).
//! * `h[0]` bits 3–4, how points are read: 0 raw little-endian `f64` pairs; 1 `i8` pairs (an
//!   integer grid: repeated points, collinear runs, symmetric shapes); 2 `i8` pairs times a raw
//!   `f64` scale read first (the same degeneracies at extreme magnitudes); 3 generated rings
//!   (a wobbly circle from 8 bytes each, up to 510 vertices, for the banded searches that small
//!   inputs never reach; with `h[5]` bit 0 the first ring, or with bit 1 the second, has
//!   1490–1521, around the 1500 above which the fast search goes coarse to fine).
//! * `h[1]`, options: bit 0 [`StartSearch::Exhaustive`], bit 1 no reversal, bit 2
//!   [`BendMeasure::TurningAngle`], bit 3 [`AngleUnit::Radians`], bit 4 [`LengthUnit::Input`],
//!   bit 5 the seven work constants from one byte each (tables that include invalid values),
//!   bit 6 a simplification tolerance from one byte (a table), bit 7 [`PairBy::Order`].
//! * `h[2]`, `h[3]`: the vertex counts of the two keys (times 2 for generated rings). In mode
//!   3 they give the contour counts (1–4 and 0–3) and one count byte per contour follows.
//! * `h[4]` bits 0–2: the number of pins (each two little-endian `u16`, modulo the vertex count
//!   plus one so that out-of-range pins occur; in mode 6 the vertices to keep).
//!
//! Sizes mirror the library's costs: the exhaustive search is `O(m·n·log n)`, so above
//! [`EXHAUSTIVE_CELLS`] cells it is replaced by the fast one (which stays `O((m + n)·band)` up
//! to the 1521 vertices of a large generated ring); contours of mode 3 have at most 31 (or 124
//! generated) vertices. One input runs in well under a second (the largest in about 0.3 s
//! with the sanitizers; most in a few milliseconds).
//!
//! Run an input with `SHAPEBLEND_FUZZ_SHOW=1` set to print what it decodes to.
//!
//! The seeds in `fuzz/seeds/correspond` are written by `fuzz/seeds/correspond.py` (run it
//! after changing the layout; each seed is the header packed with `struct.pack`, then the
//! points): two squares on the `i8` grid, one starting elsewhere with extra vertices (`squares`;
//! `turning` with the exhaustive search, turning-angle bending in radians and the second
//! reversed; `tiny` scaled by 1e-150), a dense square and a kite with two pins and
//! simplification (`pinned`), generated rings of 200 and 300 vertices (`generated-small`), of
//! 1510 and 400 (`generated`) and of 300 and 1505 with a pin (`generated-pin`, a banded pinned
//! piece), two keys of two contours by area (`contours`), raw `f64` polylines (`open`) and
//! quadrilaterals (`index`), a 40-gon with two kept vertices (`simplify`) and two raw corners
//! with custom constants (`corner`).
#![no_main]

use kurbo::{Point, Vec2};
use libfuzzer_sys::fuzz_target;

/// The generated rings, shared with the regression tests that replay this target's finds.
#[path = "../../crates/shapeblend/tests/common/generated_ring.rs"]
mod generated_ring;
use generated_ring::generated_ring;
use shapeblend::correspond::{
    angle_travel, correspond, correspond_by_index, correspond_contours, correspond_open,
    pair_contours, simplify, AngleUnit, BendMeasure, ContourMatch, Corner, CorrespondError,
    CorrespondOptions, Correspondence, LengthUnit, Origin, PairBy, Pairing, StartSearch, Strategy,
    WorkModel, WorkParams,
};
use shapeblend::signed_area;

/// Above this many cells (`m·n`) the exhaustive search is replaced by the fast one.
const EXHAUSTIVE_CELLS: usize = 40_000;

/// A generated ring has up to 255 times this many vertices.
const GENERATED_STEP: usize = 2;

/// With `h[5]` bit 0, one generated ring (the first, or with bit 1 the second) has this many
/// vertices plus its count byte modulo 32: just above the 1500 where the fast search goes
/// coarse to fine. The other stays at most 510, which halves the time of such an input (still
/// 0.1–0.3 s under the sanitizers).
const LARGE: usize = 1490;

struct Bytes<'a>(&'a [u8]);

impl<'a> Bytes<'a> {
    fn take(&mut self, k: usize) -> Option<&'a [u8]> {
        if self.0.len() < k {
            return None;
        }
        let (head, tail) = self.0.split_at(k);
        self.0 = tail;
        Some(head)
    }
    fn u8(&mut self) -> Option<u8> {
        self.take(1).map(|b| b[0])
    }
    fn u16(&mut self) -> Option<u16> {
        self.take(2).map(|b| u16::from_le_bytes([b[0], b[1]]))
    }
    fn f64(&mut self) -> Option<f64> {
        let mut b = [0u8; 8];
        b.copy_from_slice(self.take(8)?);
        Some(f64::from_le_bytes(b))
    }
}

#[derive(Clone, Copy)]
enum Coords {
    Raw,
    Grid(f64),
    /// Generated rings.
    Generated,
}

impl Coords {
    /// The vertex count named by a count byte (of a large generated ring with `large`).
    fn count(self, byte: u8, large: bool) -> usize {
        match self {
            Coords::Generated if large => LARGE + byte as usize % 32,
            Coords::Generated => byte as usize * GENERATED_STEP,
            _ => byte as usize,
        }
    }
}

fn points(data: &mut Bytes, coords: Coords, count: usize) -> Option<Vec<Point>> {
    match coords {
        Coords::Raw => (0..count)
            .map(|_| Some(Point::new(data.f64()?, data.f64()?)))
            .collect(),
        Coords::Grid(scale) => {
            let b = data.take(2 * count)?;
            Some(
                b.chunks_exact(2)
                    .map(|c| Point::new(c[0] as i8 as f64 * scale, c[1] as i8 as f64 * scale))
                    .collect(),
            )
        }
        Coords::Generated => Some(generated_ring(data.take(8)?, count)),
    }
}

// What a byte of the work constants or the tolerance picks (`byte % 16`): ordinary values,
// extremes and invalid ones.
#[rustfmt::skip]
const FACTORS: [f64; 16] = [
    0.0, 1e-300, 0.5, 1.0, 2.0, 10.0, 1000.0, 1e300, f64::MAX, -1.0, f64::NAN, f64::INFINITY,
    3.7, 1e-3, 100.0, 0.1,
];
#[rustfmt::skip]
const EXPONENTS: [f64; 16] = [
    1.0, 1.5, 2.0, 3.0, 0.5, 10.0, 100.0, 1000.0, 1e300, f64::NAN, 2.5, 1.0000001, 4.0, 7.0,
    50.0, f64::INFINITY,
];
#[rustfmt::skip]
const PENALTIES: [f64; 16] = [
    0.5, 1.0, 1e-300, 0.1, 0.9, 0.0, 1.5, f64::NAN, 1e-9, 0.25, 0.75, 0.01, 0.99, 0.999_999_9,
    -0.5, 0.3,
];
#[rustfmt::skip]
const TOLERANCES: [f64; 16] = [
    0.0, 1e-12, 1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 1e3, 1e300, f64::MAX, -1.0, -0.0, f64::NAN,
    f64::INFINITY,
];

/// With `SHAPEBLEND_FUZZ_SHOW` set, prints the decoded input (to write a regression test).
fn show(what: std::fmt::Arguments) {
    static SHOW: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    if *SHOW.get_or_init(|| std::env::var_os("SHAPEBLEND_FUZZ_SHOW").is_some()) {
        eprintln!("{what}");
    }
}

fn finite(points: &[Point]) -> bool {
    points.iter().all(|p| p.x.is_finite() && p.y.is_finite())
}

fuzz_target!(|data: &[u8]| {
    let mut data = Bytes(data);
    let Some(h) = data.take(6) else {
        return;
    };
    let mut work = WorkParams {
        bend_measure: if h[1] & 4 != 0 {
            BendMeasure::TurningAngle
        } else {
            BendMeasure::LinearBlend
        },
        angle_unit: if h[1] & 8 != 0 {
            AngleUnit::Radians
        } else {
            AngleUnit::Degrees
        },
        length_unit: if h[1] & 16 != 0 {
            LengthUnit::Input
        } else {
            LengthUnit::MeanEdge
        },
        ..WorkParams::default()
    };
    if h[1] & 32 != 0 {
        let Some(c) = data.take(7) else {
            return;
        };
        let at = |table: &[f64; 16], b: u8| table[b as usize % 16];
        work.k_s = at(&FACTORS, c[0]);
        work.e_s = at(&EXPONENTS, c[1]);
        work.c_s = at(&PENALTIES, c[2]);
        work.k_b = at(&FACTORS, c[3]);
        work.e_b = at(&EXPONENTS, c[4]);
        work.m_b = at(&FACTORS, c[5]);
        work.p_b = at(&FACTORS, c[6]);
    }
    let simplify_tol = if h[1] & 64 != 0 {
        let Some(b) = data.u8() else {
            return;
        };
        Some(TOLERANCES[b as usize % 16])
    } else {
        None
    };
    let coords = match h[0] >> 3 & 3 {
        0 => Coords::Raw,
        1 => Coords::Grid(1.0),
        2 => {
            let Some(s) = data.f64() else {
                return;
            };
            Coords::Grid(s)
        }
        _ => Coords::Generated,
    };
    let mut opts = CorrespondOptions {
        work,
        pins: Vec::new(),
        simplify: simplify_tol,
        search: if h[1] & 1 != 0 {
            StartSearch::Exhaustive
        } else {
            StartSearch::Fast
        },
        allow_reverse: h[1] & 2 == 0,
        model: WorkModel::Given,
        // The properties below are those of the least-work programme.
        strategy: Strategy::LeastWork,
    };
    let by = if h[1] & 128 != 0 {
        PairBy::Order
    } else {
        PairBy::AreaAndPosition
    };
    let n_pins = (h[4] & 7) as usize;
    let what = h[0] & 7;
    let (m, n) = if what == 3 {
        // Pins are used when both keys have one contour.
        let most = match coords {
            Coords::Generated => 124,
            _ => 31,
        };
        (most, most)
    } else {
        let large = h[5] & 1 != 0;
        let second = h[5] & 2 != 0;
        (
            coords.count(h[2], large && !second),
            coords.count(h[3], large && second),
        )
    };
    let mut pins = Vec::with_capacity(n_pins);
    for _ in 0..n_pins {
        let (Some(i), Some(j)) = (data.u16(), data.u16()) else {
            return;
        };
        pins.push((i as usize % (m + 1), j as usize % (n + 1)));
    }
    if what == 3 {
        opts.pins = pins;
        contours(&mut data, coords, h, by, &opts);
        return;
    }
    let Some(a) = points(&mut data, coords, m) else {
        return;
    };
    match what {
        6 => {
            let keep: Vec<usize> = pins.iter().map(|p| p.0).collect();
            check_simplify(&a, simplify_tol.unwrap_or(1.0), &keep);
            return;
        }
        7 => {
            corners(&a, &work);
            return;
        }
        _ => {}
    }
    let Some(b) = points(&mut data, coords, n) else {
        return;
    };
    match what {
        4 => check_open(&a, &b),
        5 => {
            show(format_args!("correspond_by_index({a:?}, {b:?}, {work:?})"));
            match correspond_by_index(&a, &b, &work) {
                Ok(c) => {
                    assert_eq!((&c.a, &c.b), (&a, &b));
                    assert!(!c.reversed_b && c.start == (0, 0));
                    for (k, (oa, ob)) in c.origin_a.iter().zip(&c.origin_b).enumerate() {
                        assert_eq!((*oa, *ob), (Origin::Vertex(k), Origin::Vertex(k)));
                    }
                    assert!(c.work.is_finite() && c.work >= 0.0, "{c:?}");
                }
                Err(CorrespondError::CountMismatch { .. }) => assert_ne!(a.len(), b.len()),
                Err(e) => check_error(&e, &opts),
            }
        }
        _ => {
            if opts.search == StartSearch::Exhaustive && m * n > EXHAUSTIVE_CELLS {
                opts.search = StartSearch::Fast;
            }
            opts.pins = pins;
            show(format_args!("correspond({a:?}, {b:?}, {opts:?})"));
            let given = correspond(&a, &b, &opts);
            match &given {
                Ok(c) => {
                    check(&a, &b, &opts, c);
                    if m * n <= EXHAUSTIVE_CELLS {
                        least(&a, &b, &opts, c);
                    }
                }
                Err(e) => check_error(e, &opts),
            }
            if h[1] & 64 != 0 && m * n <= EXHAUSTIVE_CELLS {
                // The automatic model returns a valid correspondence exactly when the given
                // model does (it runs it, and keeps it unless the other closes better).
                let auto = CorrespondOptions {
                    model: WorkModel::Auto,
                    ..opts.clone()
                };
                show(format_args!("correspond({a:?}, {b:?}, {auto:?})"));
                match correspond(&a, &b, &auto) {
                    Ok(c) => {
                        assert!(given.is_ok(), "auto succeeded where the given model failed");
                        assert_eq!(c.a.len(), c.b.len());
                        assert!(c.work.is_finite() && c.work >= 0.0, "{c:?}");
                    }
                    Err(e) => {
                        assert!(
                            given.is_err(),
                            "auto failed where the given model did not: {e}"
                        );
                        check_error(&e, &auto);
                    }
                }
            }
        }
    }
});

/// The exhaustive search is the least work over every start: no more than what the fast
/// search finds, and (for small rings) the least of the correspondences pinned at `(0, s)` for
/// every `s`, which are the programmes of each start solved one by one. "The least" up to
/// rounding at the size of the works that bound its strips (see `correspond/cyclic.rs`), of
/// which [`collapse_work`] is a bound.
fn least(a: &[Point], b: &[Point], opts: &CorrespondOptions, c: &Correspondence) {
    let bound = collapse_work(c, &opts.work);
    let (m, n) = (c.origin_a.len(), c.origin_b.len());
    let rounding = 8.0 * ((n as f64).log2() + 2.0) * (m + n) as f64 * f64::EPSILON * bound;
    let close = |x: f64, y: f64| x <= y + 1e-9 * y.abs() + rounding;
    let exhaustive = CorrespondOptions {
        search: StartSearch::Exhaustive,
        ..opts.clone()
    };
    let best = if opts.search == StartSearch::Fast {
        let e = match correspond(a, b, &exhaustive) {
            Ok(e) => e,
            // Only if the fast search's work is near the cap of the step costs (`costs.rs`).
            Err(CorrespondError::WorkOverflow) if c.work > 1e300 => return,
            Err(e) => panic!("the fast search succeeded, the exhaustive one: {e}"),
        };
        check(a, b, &exhaustive, &e);
        assert!(
            close(e.work, c.work),
            "exhaustive {} > fast {} (bound {bound})",
            e.work,
            c.work
        );
        e.work
    } else {
        c.work
    };
    if !opts.pins.is_empty() || opts.simplify.is_some() || a.len() > 24 || b.len() > 24 {
        return;
    }
    let mut every = f64::INFINITY;
    for s in 0..b.len() {
        let pinned = CorrespondOptions {
            pins: vec![(0, s)],
            ..exhaustive.clone()
        };
        match correspond(a, b, &pinned) {
            Ok(p) => {
                check(a, b, &pinned, &p);
                every = every.min(p.work);
            }
            Err(CorrespondError::WorkOverflow) => {}
            Err(e) => panic!("start {s}: {e}"),
        }
    }
    assert!(
        close(best, every) && close(every, best),
        "exhaustive {best} vs every start {every} (bound {bound})"
    );
}

/// An upper bound of every start's least work: collapsing every edge of the first key and then
/// every edge of the second costs the same from any start (computed on the kept vertices, in
/// the work's length unit).
fn collapse_work(c: &Correspondence, work: &WorkParams) -> f64 {
    let kept = |out: &[Point], origin: &[Origin]| -> Vec<Point> {
        out.iter()
            .zip(origin)
            .filter(|(_, o)| matches!(o, Origin::Vertex(_)))
            .map(|(p, _)| *p)
            .collect()
    };
    let rings = [kept(&c.a, &c.origin_a), kept(&c.b, &c.origin_b)];
    let target = 0.5 * (rings[0].len() + rings[1].len()) as f64;
    rings
        .iter()
        .map(|ring| {
            let n = ring.len();
            let edges: Vec<Vec2> = (0..n).map(|k| ring[(k + 1) % n] - ring[k]).collect();
            let perimeter: f64 = edges.iter().map(|e| e.hypot()).sum();
            let scale = match work.length_unit {
                LengthUnit::Input => 1.0,
                LengthUnit::MeanEdge => target / perimeter,
            };
            (0..n)
                .map(|k| {
                    let corner = Corner::new(edges[(k + n - 1) % n] * scale, edges[k] * scale);
                    work.stretch_work(edges[k].hypot() * scale, 0.0)
                        + work.straighten_work(corner.angle)
                })
                .sum::<f64>()
        })
        .sum()
}

/// An error of [`correspond`] must be one that these inputs can cause.
fn check_error(e: &CorrespondError, opts: &CorrespondOptions) {
    let _ = e.to_string();
    match e {
        CorrespondError::TooFewVertices { .. }
        | CorrespondError::NonFinite { .. }
        | CorrespondError::ZeroPerimeter { .. }
        | CorrespondError::PerimeterOverflow { .. } => {}
        CorrespondError::PinOutOfRange { .. }
        | CorrespondError::PinsShareVertex { .. }
        | CorrespondError::PinsOutOfOrder { .. } => assert!(!opts.pins.is_empty(), "{e}"),
        CorrespondError::InvalidParameter { .. } => assert!(opts.work.validate().is_err(), "{e}"),
        CorrespondError::InvalidTolerance(_) => {
            assert!(
                opts.simplify.is_some_and(|t| !(t.is_finite() && t >= 0.0)),
                "{e}"
            )
        }
        CorrespondError::WorkOverflow => {
            // Mean-edge lengths and the default constants keep every step's work moderate.
            let (w, d) = (&opts.work, WorkParams::default());
            let constants = |p: &WorkParams| (p.k_s, p.e_s, p.c_s, p.k_b, p.e_b, p.m_b, p.p_b);
            assert!(
                w.length_unit == LengthUnit::Input || constants(w) != constants(&d),
                "{e}"
            );
        }
        _ => panic!("{e:?}"),
    }
}

/// A successful correspondence is well formed: equal counts, every kept input vertex once and
/// in (cyclic) order, inserted points on the edges between consecutive kept vertices, the pins
/// matched, finite points and a finite, non-negative work.
fn check(a: &[Point], b: &[Point], opts: &CorrespondOptions, c: &Correspondence) {
    let len = c.a.len();
    assert!(len >= 3, "{c:?}");
    assert_eq!(c.b.len(), len);
    assert_eq!(c.origin_a.len(), len);
    assert_eq!(c.origin_b.len(), len);
    let reversed = opts.allow_reverse && signed_area(a) * signed_area(b) < 0.0;
    assert_eq!(c.reversed_b, reversed);
    let all = opts.simplify.is_none();
    let (short_a, short_b) = (short_edge(&c.a, &c.origin_a), short_edge(&c.b, &c.origin_b));
    let kept_a = check_key(a, &c.a, &c.origin_a, false, all, short_b);
    let kept_b = check_key(b, &c.b, &c.origin_b, reversed, all, short_a);
    assert!(len >= kept_a.max(kept_b) && len <= kept_a + kept_b, "{c:?}");
    let pairs = c.vertex_pairs();
    for pin in &opts.pins {
        assert!(pairs.contains(pin), "pin {pin:?}: {c:?}");
    }
    if let Some(first) = opts.pins.iter().min() {
        assert_eq!(c.start, *first);
    } else if let (Origin::Vertex(i), Origin::Vertex(j)) = (c.origin_a[0], c.origin_b[0]) {
        assert_eq!(c.start, (i, j));
    }
    assert!(c.start.0 < a.len() && c.start.1 < b.len());
    assert!(c.work.is_finite() && c.work >= 0.0, "{c:?}");
}

/// Whether the ring of the input vertices that an output keeps (all of them, or those that
/// survive simplification) has an edge that is zero or negligibly short against its perimeter.
fn short_edge(out: &[Point], origin: &[Origin]) -> bool {
    let ring: Vec<Point> = out
        .iter()
        .zip(origin)
        .filter(|(_, o)| matches!(o, Origin::Vertex(_)))
        .map(|(p, _)| *p)
        .collect();
    let n = ring.len();
    let lengths: Vec<f64> = (0..n)
        .map(|k| ring[k].distance(ring[(k + 1) % n]))
        .collect();
    let perimeter: f64 = lengths.iter().sum();
    lengths.iter().any(|&l| l <= 1e-9 * perimeter)
}

/// Checks one key's output ring against its input; returns how many input vertices it keeps.
/// An inserted point may sit on a vertex (`t` = 0 or 1) only where the other key has a
/// (nearly) zero-length edge.
fn check_key(
    input: &[Point],
    out: &[Point],
    origin: &[Origin],
    reversed: bool,
    all: bool,
    other_short: bool,
) -> usize {
    let n = input.len();
    let len = out.len();
    // Position of an input vertex along the traversal (B backwards when reversed).
    let pos = |k: usize| if reversed { (n - k) % n } else { k };
    let kept: Vec<usize> = origin
        .iter()
        .filter_map(|o| match o {
            Origin::Vertex(k) => Some(*k),
            Origin::OnEdge { .. } => None,
        })
        .collect();
    let mut next = vec![usize::MAX; n];
    for (x, &k) in kept.iter().enumerate() {
        assert!(
            k < n && next[k] == usize::MAX,
            "vertex {k} twice: {origin:?}"
        );
        next[k] = kept[(x + 1) % kept.len()];
    }
    if all {
        assert_eq!(kept.len(), n, "{origin:?}");
    } else {
        assert!(kept.len() >= 3, "{origin:?}");
    }
    let mut keys = Vec::with_capacity(len);
    for (p, o) in out.iter().zip(origin) {
        match *o {
            Origin::Vertex(k) => {
                assert_eq!(*p, input[k]);
                keys.push((pos(k), 0.0));
            }
            Origin::OnEdge { from, to, t } => {
                assert!(from < n && to < n && next[from] == to, "{o:?}: {origin:?}");
                assert!(
                    (t > 0.0 && t < 1.0) || (other_short && (t == 0.0 || t == 1.0)),
                    "{o:?}"
                );
                assert_eq!(*p, input[from].lerp(input[to], t));
                keys.push((pos(from), t));
            }
        }
    }
    assert!(finite(out));
    // Cyclically non-decreasing along the traversal: exactly one step goes back (the wrap).
    let back = (0..len).filter(|&x| keys[(x + 1) % len] < keys[x]).count();
    assert_eq!(back, 1, "{origin:?}");
    kept.len()
}

/// Several contours per key: the pairing covers every contour once, and matched pairs are well
/// formed correspondences.
fn contours(data: &mut Bytes, coords: Coords, h: &[u8], by: PairBy, opts: &CorrespondOptions) {
    let (ka, kb) = (h[2] as usize % 4 + 1, h[3] as usize % 4);
    let Some(counts) = data.take(ka + kb) else {
        return;
    };
    let mut keys: [Vec<Vec<Point>>; 2] = [Vec::new(), Vec::new()];
    for (x, &count) in counts.iter().enumerate() {
        let count = match coords {
            Coords::Generated => (count as usize % 32) * 4,
            _ => count as usize % 32,
        };
        let Some(p) = points(data, coords, count) else {
            return;
        };
        keys[usize::from(x >= ka)].push(p);
    }
    let [a, b] = keys;
    show(format_args!("contours {a:?}, {b:?}, {by:?}, {opts:?}"));
    let pairs = match pair_contours(&a, &b, by) {
        Ok(pairs) => pairs,
        Err(e) => {
            let _ = e.to_string();
            assert!(correspond_contours(&a, &b, by, opts).is_err());
            return;
        }
    };
    let (mut seen_a, mut seen_b) = (vec![0; a.len()], vec![0; b.len()]);
    let mut last_matched = None;
    let mut stage = 0;
    for pair in &pairs {
        match *pair {
            Pairing::Matched { a: i, b: j } => {
                assert!(stage == 0 && last_matched < Some(i), "{pairs:?}");
                last_matched = Some(i);
                seen_a[i] += 1;
                seen_b[j] += 1;
            }
            Pairing::ShrinksTo { a: i, near, point } => {
                assert!(stage <= 1, "{pairs:?}");
                stage = 1;
                seen_a[i] += 1;
                assert_eq!(near.is_none(), b.is_empty());
                assert!(near.is_none_or(|k| k < b.len()));
                assert!(finite(&[point]));
            }
            Pairing::GrowsFrom { b: j, near, point } => {
                stage = 2;
                seen_b[j] += 1;
                assert!(near.is_some_and(|k| k < a.len()));
                assert!(finite(&[point]));
            }
        }
    }
    assert!(seen_a.iter().chain(&seen_b).all(|&s| s == 1), "{pairs:?}");
    let per_pair = opts.per_contour_pair(a.len(), b.len());
    match correspond_contours(&a, &b, by, opts) {
        Ok(matches) => {
            assert_eq!(matches.len(), pairs.len());
            for (m, p) in matches.iter().zip(&pairs) {
                match (m, *p) {
                    (
                        ContourMatch::Matched {
                            a: i,
                            b: j,
                            correspondence,
                        },
                        Pairing::Matched { a: pi, b: pj },
                    ) => {
                        assert_eq!((*i, *j), (pi, pj));
                        check(&a[pi], &b[pj], &per_pair, correspondence);
                    }
                    (
                        ContourMatch::ShrinksTo { a: i, pair, .. },
                        Pairing::ShrinksTo { a: pi, point, .. },
                    ) => {
                        assert_eq!(*i, pi);
                        assert_eq!(pair.ring, a[pi]);
                        assert!(
                            pair.collapsed.len() == a[pi].len()
                                && pair.collapsed.iter().all(|q| *q == point)
                        );
                    }
                    (
                        ContourMatch::GrowsFrom { b: j, pair, .. },
                        Pairing::GrowsFrom { b: pj, point, .. },
                    ) => {
                        assert_eq!(*j, pj);
                        assert_eq!(pair.ring, b[pj]);
                        assert!(
                            pair.collapsed.len() == b[pj].len()
                                && pair.collapsed.iter().all(|q| *q == point)
                        );
                    }
                    _ => panic!("{matches:?} vs {pairs:?}"),
                }
            }
        }
        Err(CorrespondError::InPair {
            a: ea,
            b: eb,
            source,
        }) => {
            assert!(pairs
                .iter()
                .any(|p| matches!(p, Pairing::Matched { a: i, b: j } if (*i, *j) == (ea, eb))));
            check_error(&source, &per_pair);
        }
        Err(e) => panic!("{e:?}"),
    }
}

/// Open polylines: both outputs have the same count, start and end where the inputs do, and the
/// function declines exactly the polylines of fewer than two points or no finite length.
fn check_open(a: &[Point], b: &[Point]) {
    let length = |p: &[Point]| p.windows(2).map(|w| (w[1] - w[0]).hypot()).sum::<f64>();
    let valid = |p: &[Point]| p.len() >= 2 && length(p) > 0.0 && length(p).is_finite();
    show(format_args!("correspond_open({a:?}, {b:?})"));
    let out = correspond_open(a, b);
    assert_eq!(out.is_some(), valid(a) && valid(b));
    let Some((pa, pb)) = out else {
        return;
    };
    assert_eq!(pa.len(), pb.len());
    assert!(pa.len() >= 2 && pa.len() <= a.len() + b.len());
    assert!(finite(&pa) && finite(&pb));
    for (input, out) in [(a, &pa), (b, &pb)] {
        let size = input
            .iter()
            .map(|p| p.x.abs().max(p.y.abs()))
            .fold(0.0, f64::max);
        let close = |p: Point, q: Point| (p - q).hypot() <= 1e-9 * size;
        assert!(close(out[0], input[0]), "{out:?}");
        assert!(close(out[out.len() - 1], input[input.len() - 1]), "{out:?}");
    }
}

/// Simplification keeps at least three vertices (all of a ring of at most three), ascending,
/// including every valid kept index.
fn check_simplify(ring: &[Point], tolerance: f64, keep: &[usize]) {
    show(format_args!("simplify({ring:?}, {tolerance:?}, {keep:?})"));
    match simplify(ring, tolerance, keep) {
        Ok(kept) => {
            assert!(kept.windows(2).all(|w| w[0] < w[1]), "{kept:?}");
            assert!(kept.last().is_none_or(|&k| k < ring.len()));
            if ring.len() <= 3 {
                assert_eq!(kept.len(), ring.len());
            } else {
                assert!(kept.len() >= 3, "{kept:?}");
            }
            for &k in keep.iter().filter(|&&k| k < ring.len()) {
                assert!(kept.binary_search(&k).is_ok(), "{k} of {kept:?}");
            }
        }
        Err(e) => {
            assert!(matches!(e, CorrespondError::InvalidTolerance(_)), "{e}");
            assert!(!(tolerance.is_finite() && tolerance >= 0.0));
        }
    }
}

/// The bending analysis of two corners (from four points as edge vectors): finite and
/// non-negative for finite vectors, and the work of valid constants is never NaN.
fn corners(p: &[Point], work: &WorkParams) {
    if p.len() < 4 {
        return;
    }
    let v: Vec<Vec2> = p.iter().map(|q| q.to_vec2()).collect();
    let (a, b) = (Corner::new(v[0], v[1]), Corner::new(v[2], v[3]));
    show(format_args!("corners {a:?}, {b:?}, {work:?}"));
    let t = angle_travel(&a, &b);
    let moderate = finite(p);
    if moderate {
        assert!(t.net.is_finite() && t.net >= 0.0, "{t:?}");
        assert!(t.excess.is_finite() && t.excess >= 0.0, "{t:?}");
    }
    if moderate && work.validate().is_ok() {
        let w = work.corner_work(&a, &b);
        assert!(!w.is_nan() && w >= 0.0, "{w} from {t:?}");
        let (l0, l1) = (v[0].hypot(), v[2].hypot());
        if l0.is_finite() && l1.is_finite() {
            let s = work.stretch_work(l0, l1);
            assert!(!s.is_nan() && s >= 0.0, "{s}");
        }
    }
}
