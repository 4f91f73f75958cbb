//! Integration tests of `shapeblend::correspond` on synthetic and real rings.

mod common;

use shapeblend::signed_area;
use std::time::{Duration, Instant};

use common::rings::{
    agreement_set, icon_contours, icon_outer, perimeter, random_ring, silhouette, transformed_copy,
    RingPair,
};
use kurbo::{Affine, Point, Vec2};
use proptest::prelude::*;
use shapeblend::correspond::{
    correspond, correspond_by_index, CorrespondError, CorrespondOptions, Correspondence, Key,
    Origin, StartSearch, WorkModel,
};

// ---------- data ----------

fn check_compatible(c: &Correspondence) {
    assert_eq!(c.a.len(), c.b.len());
    assert_eq!(c.a.len(), c.origin_a.len());
    assert_eq!(c.b.len(), c.origin_b.len());
    assert!(c.work.is_finite() && c.work >= 0.0);
    for (p, q) in c.pairs() {
        assert!(p.x.is_finite() && p.y.is_finite() && q.x.is_finite() && q.y.is_finite());
    }
}

/// Each input vertex of a key appears exactly once among the origins.
fn check_every_vertex_once(origins: &[Origin], count: usize) {
    let mut seen = vec![0; count];
    for o in origins {
        if let Origin::Vertex(k) = o {
            seen[*k] += 1;
        }
    }
    assert!(seen.iter().all(|&s| s == 1), "{seen:?}");
}

// ---------- a ring against a transformed copy of itself ----------

fn assert_recovers_similarity(ring: &[Point], shift: usize, search: StartSearch) {
    assert_recovers_similarity_with(
        ring,
        shift,
        &CorrespondOptions {
            search,
            ..CorrespondOptions::least_work()
        },
    );
}

fn assert_recovers_similarity_with(ring: &[Point], shift: usize, opts: &CorrespondOptions) {
    let similarity =
        Affine::translate(Vec2::new(40.0, -7.0)) * Affine::rotate(2.2) * Affine::scale(3.5);
    let copy = transformed_copy(ring, shift, similarity);
    let c = correspond(ring, &copy, opts).expect("valid rings");
    check_compatible(&c);
    assert!(c.reversed_b, "the copy runs the other way round");
    check_every_vertex_once(&c.origin_a, ring.len());
    check_every_vertex_once(&c.origin_b, copy.len());
    let undo = similarity.inverse();
    let tol = 0.005 * perimeter(ring);
    for (k, (p, q)) in c.pairs().enumerate() {
        let d = p.distance(undo * q);
        assert!(d <= tol, "pair {k}: {p:?} vs {:?} ({d} > {tol})", undo * q);
    }
}

#[test]
fn resampled_shifted_reversed_similar_copy_maps_onto_the_original() {
    for (seed, n) in [(1, 12), (2, 30), (3, 80), (4, 200)] {
        let ring = random_ring(n, seed);
        assert_recovers_similarity(&ring, n / 3, StartSearch::Fast);
    }
    assert_recovers_similarity(&random_ring(40, 9), 17, StartSearch::Exhaustive);
}

#[test]
fn real_silhouettes_map_onto_their_transformed_copies() {
    assert_recovers_similarity(&silhouette("figure-01.json"), 20, StartSearch::Fast);
    assert_recovers_similarity(&silhouette("horse-01.json"), 101, StartSearch::Fast);
    assert_recovers_similarity(&icon_outer("walk.svg"), 5, StartSearch::Fast);
}

#[test]
fn auto_work_model_recovers_the_same_copies() {
    // The turning-angle model alone fails most of these (corners land up to 4% of the perimeter
    // away, `correspond/LIMBS.md`); the automatic choice keeps the linear-blend matching.
    let auto = |search| CorrespondOptions {
        search,
        model: WorkModel::Auto,
        ..CorrespondOptions::least_work()
    };
    for (seed, n) in [(1, 12), (2, 30), (3, 80), (4, 200)] {
        assert_recovers_similarity_with(&random_ring(n, seed), n / 3, &auto(StartSearch::Fast));
    }
    assert_recovers_similarity_with(&random_ring(40, 9), 17, &auto(StartSearch::Exhaustive));
    let fast = auto(StartSearch::Fast);
    assert_recovers_similarity_with(&silhouette("figure-01.json"), 20, &fast);
    assert_recovers_similarity_with(&silhouette("horse-01.json"), 101, &fast);
    assert_recovers_similarity_with(&icon_outer("walk.svg"), 5, &fast);
}

// ---------- pins ----------

#[test]
fn pins_are_honoured() {
    let a = silhouette("horse-01.json");
    let b = silhouette("horse-02.json");
    let opts = CorrespondOptions::least_work();
    let free = correspond(&a, &b, &opts).expect("valid rings");
    // Pin three vertices away from where the free correspondence sends them.
    let n = b.len();
    let pins = vec![(0, 7), (80, n / 3 + 11), (170, 2 * n / 3 - 5)];
    let pinned = correspond(
        &a,
        &b,
        &CorrespondOptions {
            pins: pins.clone(),
            ..opts.clone()
        },
    )
    .expect("consistent pins");
    check_compatible(&pinned);
    check_every_vertex_once(&pinned.origin_a, a.len());
    check_every_vertex_once(&pinned.origin_b, b.len());
    let pairs = pinned.vertex_pairs();
    for pin in &pins {
        assert!(pairs.contains(pin), "pin {pin:?} missing");
    }
    assert!(pinned.work >= free.work - 1e-9 * free.work);
    assert_eq!(pinned.start, pins[0]);
}

#[test]
fn a_single_pin_fixes_the_start() {
    let a = random_ring(30, 5);
    let b = random_ring(36, 6);
    let c = correspond(
        &a,
        &b,
        &CorrespondOptions {
            pins: vec![(4, 20)],
            ..CorrespondOptions::least_work()
        },
    )
    .expect("valid");
    assert!(c.vertex_pairs().contains(&(4, 20)));
    check_every_vertex_once(&c.origin_a, 30);
}

#[test]
fn pins_survive_simplification() {
    let a = silhouette("horse-02.json");
    let b = silhouette("horse-03.json");
    let opts = CorrespondOptions {
        pins: vec![(3, 9), (250, 100)],
        simplify: Some(2.0),
        ..CorrespondOptions::least_work()
    };
    let c = correspond(&a, &b, &opts).expect("valid");
    check_compatible(&c);
    assert!(c.a.len() < a.len());
    let pairs = c.vertex_pairs();
    assert!(
        pairs.contains(&(3, 9)) && pairs.contains(&(250, 100)),
        "{pairs:?}"
    );
}

#[test]
fn inconsistent_and_out_of_range_pins_are_errors() {
    let a = random_ring(20, 1);
    let b = random_ring(25, 2);
    let with = |pins: Vec<(usize, usize)>| {
        correspond(
            &a,
            &b,
            &CorrespondOptions {
                pins,
                ..CorrespondOptions::least_work()
            },
        )
    };
    assert!(matches!(
        with(vec![(1, 3), (5, 12), (9, 8)]),
        Err(CorrespondError::PinsOutOfOrder {
            first: (5, 12),
            second: (9, 8),
            ..
        })
    ));
    assert_eq!(
        with(vec![(3, 25)]).unwrap_err().to_string(),
        "pin 3:25 is out of range (the second key has 25 vertices)"
    );
    assert_eq!(
        with(vec![(20, 0)]).unwrap_err().to_string(),
        "pin 20:0 is out of range (the first key has 20 vertices)"
    );
    assert!(matches!(
        with(vec![(1, 3), (1, 4)]),
        Err(CorrespondError::PinsShareVertex { .. })
    ));
}

// ---------- real pairs ----------

fn run_real(a: &[Point], b: &[Point]) -> (Correspondence, Duration) {
    let t = Instant::now();
    let c = correspond(a, b, &CorrespondOptions::least_work()).expect("valid rings");
    let took = t.elapsed();
    check_compatible(&c);
    check_every_vertex_once(&c.origin_a, a.len());
    check_every_vertex_once(&c.origin_b, b.len());
    (c, took)
}

#[test]
fn real_pairs_run_quickly() {
    let pairs = [
        ("horse-01.json", "horse-02.json"),
        ("horse-03.json", "horse-04.json"),
        ("figure-01.json", "figure-02.json"),
        ("figure-03.json", "figure-05.json"),
    ];
    for (x, y) in pairs {
        let (a, b) = (silhouette(x), silhouette(y));
        let (c, took) = run_real(&a, &b);
        println!(
            "{x} ({}) vs {y} ({}): {} pairs, work {:.3}, {took:?}",
            a.len(),
            b.len(),
            c.a.len(),
            c.work
        );
        // Debug build on a shared 2-core machine: generous, but far below a second in practice.
        assert!(took < Duration::from_secs(2), "{x} vs {y} took {took:?}");
    }
    let (walk, run) = (icon_outer("walk.svg"), icon_outer("run.svg"));
    let (c, took) = run_real(&walk, &run);
    println!(
        "walk ({}) vs run ({}): {} pairs, work {:.3}, {took:?}",
        walk.len(),
        run.len(),
        c.a.len(),
        c.work
    );
    assert!(took < Duration::from_secs(2));
}

// ---------- bad input ----------

#[test]
fn bad_input_is_a_clear_error() {
    let tri = vec![Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
    let opts = CorrespondOptions::least_work();
    let msg = |a: &[Point], b: &[Point], o: &CorrespondOptions| {
        correspond(a, b, o).unwrap_err().to_string()
    };
    assert_eq!(
        msg(&[], &tri, &opts),
        "the first key has 0 vertices; a ring needs at least 3"
    );
    assert_eq!(
        msg(&tri, &tri[..2], &opts),
        "the second key has 2 vertices; a ring needs at least 3"
    );
    let mut nan = tri.clone();
    nan[1].x = f64::NAN;
    assert_eq!(
        msg(&nan, &tri, &opts),
        "the first key: vertex 1 has a non-finite coordinate"
    );
    let mut inf = tri.clone();
    inf[2].y = f64::INFINITY;
    assert_eq!(
        msg(&tri, &inf, &opts),
        "the second key: vertex 2 has a non-finite coordinate"
    );
    let dot = vec![Point::new(3., 3.); 4];
    assert_eq!(
        msg(&tri, &dot, &opts),
        "the second key has zero perimeter (all its vertices coincide)"
    );
    // Finite coordinates, but the edge from x = -1e308 to x = 1e308 is longer than f64::MAX.
    let huge = vec![
        Point::new(-1e308, 0.),
        Point::new(1e308, 0.),
        Point::new(0., 1e308),
    ];
    assert_eq!(
        msg(&huge, &tri, &opts),
        "the first key has a perimeter too large for an f64 (coordinates too large); scale the shape down"
    );
    assert!(matches!(
        correspond_by_index(&tri, &huge, &opts.work),
        Err(CorrespondError::PerimeterOverflow { key: Key::Second })
    ));
    let bad_tol = CorrespondOptions {
        simplify: Some(-1.0),
        ..opts.clone()
    };
    assert_eq!(
        msg(&tri, &tri, &bad_tol),
        "simplification tolerance must be finite and non-negative, got -1"
    );
    let mut bad_work = opts.clone();
    bad_work.work.e_b = 0.5;
    assert_eq!(
        msg(&tri, &tri, &bad_work),
        "work parameter e_b must be finite and ≥ 1, got 0.5"
    );
}

#[test]
fn degenerate_but_valid_rings_do_not_panic() {
    // Repeated points, collinear rings, a spike.
    let repeated = vec![
        Point::new(0., 0.),
        Point::new(0., 0.),
        Point::new(1., 0.),
        Point::new(1., 1.),
        Point::new(1., 1.),
    ];
    let line = vec![Point::new(0., 0.), Point::new(1., 0.), Point::new(2., 0.)];
    let spike = vec![
        Point::new(0., 0.),
        Point::new(5., 0.),
        Point::new(0., 0.1),
        Point::new(0., 1.),
    ];
    for a in [&repeated, &line, &spike] {
        for b in [&repeated, &line, &spike] {
            for search in [StartSearch::Fast, StartSearch::Exhaustive] {
                let c = correspond(
                    a,
                    b,
                    &CorrespondOptions {
                        search,
                        ..CorrespondOptions::least_work()
                    },
                )
                .expect("valid");
                check_compatible(&c);
            }
        }
    }
}

fn arb_point() -> impl Strategy<Value = Point> {
    let coord = prop_oneof![
        8 => -100.0..100.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.0),
    ];
    (coord.clone(), coord).prop_map(|(x, y)| Point::new(x, y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn arbitrary_input_never_panics(
        a in prop::collection::vec(arb_point(), 0..12),
        b in prop::collection::vec(arb_point(), 0..12),
        pins in prop::collection::vec((0usize..14, 0usize..14), 0..4),
        tol in prop::option::of(-1.0..5.0f64),
    ) {
        let opts = CorrespondOptions { pins, simplify: tol, ..CorrespondOptions::least_work() };
        if let Ok(c) = correspond(&a, &b, &opts) {
            check_compatible(&c);
        }
    }

    #[test]
    fn auto_work_model_never_panics(
        a in prop::collection::vec(arb_point(), 0..12),
        b in prop::collection::vec(arb_point(), 0..12),
        pins in prop::collection::vec((0usize..14, 0usize..14), 0..4),
        tol in prop::option::of(-1.0..5.0f64),
    ) {
        let opts = CorrespondOptions {
            pins,
            simplify: tol,
            model: WorkModel::Auto,
            ..CorrespondOptions::least_work()
        };
        let given = correspond(&a, &b, &CorrespondOptions { model: WorkModel::Given, ..opts.clone() });
        match correspond(&a, &b, &opts) {
            Ok(c) => check_compatible(&c),
            // Auto fails exactly when the given model does (its errors are about the input).
            Err(e) => prop_assert_eq!(Err(e), given),
        }
    }

    #[test]
    fn tangled_large_rings_never_panic(
        a in prop::collection::vec((-50.0..50.0f64, -50.0..50.0f64), 90..400),
        b in prop::collection::vec((-50.0..50.0f64, -50.0..50.0f64), 90..400),
        repeat in 0usize..90,
    ) {
        // Random point clouds (self-intersecting rings), with a run of repeated points.
        let mut a: Vec<Point> = a.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        let b: Vec<Point> = b.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        let p = a[repeat];
        a.splice(repeat..repeat, [p, p, p]);
        let c = correspond(&a, &b, &CorrespondOptions::least_work()).expect("valid");
        check_compatible(&c);
        check_every_vertex_once(&c.origin_a, a.len());
        check_every_vertex_once(&c.origin_b, b.len());
    }

    #[test]
    fn consistent_pins_are_always_honoured(
        seed in 0u64..1_000_000,
        m in 4usize..70,
        n in 4usize..70,
        picks in prop::collection::vec((0usize..1000, 0usize..1000), 1..5),
        offset in 0usize..1000,
    ) {
        let a = random_ring(m, seed);
        let b = random_ring(n, seed + 1);
        // Distinct, sorted indices on each key, paired in order with a cyclic offset on b.
        let mut ia: Vec<usize> = picks.iter().map(|p| p.0 % m).collect();
        let mut ib: Vec<usize> = picks.iter().map(|p| p.1 % n).collect();
        ia.sort_unstable();
        ia.dedup();
        ib.sort_unstable();
        ib.dedup();
        let k = ia.len().min(ib.len());
        let pins: Vec<(usize, usize)> = (0..k).map(|x| (ia[x], ib[(x + offset) % k])).collect();
        let opts = CorrespondOptions { pins: pins.clone(), ..CorrespondOptions::least_work() };
        let c = correspond(&a, &b, &opts).expect("consistent pins");
        check_compatible(&c);
        check_every_vertex_once(&c.origin_a, m);
        check_every_vertex_once(&c.origin_b, n);
        let pairs = c.vertex_pairs();
        for pin in &pins {
            prop_assert!(pairs.contains(pin), "pin {:?} missing", pin);
        }
    }

    #[test]
    fn shifted_copies_recover_the_shift(seed in 0u64..1_000_000, n in 3usize..160, shift in 0usize..1000) {
        let a = random_ring(n, seed);
        let s = shift % n;
        let b: Vec<Point> = (0..n).map(|k| a[(k + s) % n]).collect();
        let c = correspond(&a, &b, &CorrespondOptions::least_work()).expect("valid");
        prop_assert_eq!(c.a.len(), n);
        prop_assert!(!c.reversed_b);
        prop_assert!(c.work.abs() < 1e-9, "work {}", c.work);
        let mut pairs = c.vertex_pairs();
        pairs.sort_unstable();
        let expect: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + n - s) % n)).collect();
        prop_assert_eq!(pairs, expect);
    }
}

// ---------- fast vs exhaustive start search ----------

/// Runs both searches and returns `(same, total)`: how many pairs the fast search gives the same
/// least work as the exhaustive one (within 1e-9 relative).
fn agreement(pairs: &[RingPair]) -> (usize, usize) {
    let mut same = 0;
    for (k, (a, b)) in pairs.iter().enumerate() {
        let fast = correspond(a, b, &CorrespondOptions::least_work()).expect("valid");
        let exact = correspond(
            a,
            b,
            &CorrespondOptions {
                search: StartSearch::Exhaustive,
                ..CorrespondOptions::least_work()
            },
        )
        .expect("valid");
        assert!(
            fast.work >= exact.work * (1.0 - 1e-9),
            "pair {k}: the exhaustive search must be optimal ({} < {})",
            fast.work,
            exact.work
        );
        if fast.work <= exact.work * (1.0 + 1e-9) {
            same += 1;
        } else {
            println!(
                "pair {k} ({}×{}): fast {} vs exhaustive {} (+{:.3}%)",
                a.len(),
                b.len(),
                fast.work,
                exact.work,
                100.0 * (fast.work / exact.work - 1.0)
            );
        }
    }
    (same, pairs.len())
}

#[test]
fn fast_search_agrees_with_exhaustive_search() {
    let (random, real) = agreement_set();
    let (same_random, n_random) = agreement(&random);
    let (same_real, n_real) = agreement(&real);
    println!("agreement: random {same_random}/{n_random}, real {same_real}/{n_real}");
    // Floors below the figures measured for BENCHMARKS.md.
    assert!(same_random >= FLOOR_RANDOM, "{same_random}/{n_random}");
    assert!(same_real >= FLOOR_REAL, "{same_real}/{n_real}");
}

const FLOOR_RANDOM: usize = 46;
const FLOOR_REAL: usize = 5;

// ---------- the work itself ----------

#[test]
fn work_of_a_split_edge_follows_the_formulas() {
    // A square of side 2 against the same square with its first side split in half. The least
    // work maps every corner to its copy: edge 0 of A (length L) to the first half (L/2),
    // the second half collapsing onto A's vertex 1; no corner changes.
    let a: Vec<Point> = [(0., 0.), (2., 0.), (2., 2.), (0., 2.)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    let b: Vec<Point> = [(0., 0.), (1., 0.), (2., 0.), (2., 2.), (0., 2.)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    // Mean-edge units: both perimeters 8 become (4 + 5) / 2 = 4.5, so L = 2 · 4.5 / 8.
    let l = 2.0 * 4.5 / 8.0;
    let stretch = |l0: f64, l1: f64| (l1 - l0).powi(2) / (0.5 * l0.min(l1) + 0.5 * l0.max(l1));
    let expected = stretch(l, l / 2.0) + stretch(l / 2.0, 0.0);
    for search in [StartSearch::Fast, StartSearch::Exhaustive] {
        let c = correspond(
            &a,
            &b,
            &CorrespondOptions {
                search,
                ..CorrespondOptions::least_work()
            },
        )
        .expect("valid");
        assert!((c.work - expected).abs() < 1e-9, "{} vs {expected}", c.work);
        assert_eq!(c.a.len(), 5);
    }
}

#[test]
fn large_pinned_pieces_are_solved_in_a_band() {
    // One pin on rings of 700 vertices: a single 700 × 700 piece, above the full-grid limit.
    let a = random_ring(700, 77);
    let b: Vec<Point> = (0..700).map(|k| a[(k + 250) % 700]).collect();
    let c = correspond(
        &a,
        &b,
        &CorrespondOptions {
            pins: vec![(10, 460)],
            ..CorrespondOptions::least_work()
        },
    )
    .expect("valid");
    assert!(c.work.abs() < 1e-9, "work {}", c.work);
    let mut pairs = c.vertex_pairs();
    pairs.sort_unstable();
    let expect: Vec<(usize, usize)> = (0..700).map(|i| (i, (i + 450) % 700)).collect();
    assert_eq!(pairs, expect);
}

#[test]
fn index_correspondence_needs_equal_counts() {
    use shapeblend::correspond::{correspond_by_index, WorkParams};
    let a = random_ring(10, 3);
    let b = random_ring(11, 4);
    assert_eq!(
        correspond_by_index(&a, &b, &WorkParams::default())
            .unwrap_err()
            .to_string(),
        "index correspondence needs equal vertex counts (the first key has 10, the second 11)"
    );
    let c = correspond_by_index(&a, &a, &WorkParams::default()).expect("equal counts");
    assert_eq!(c.work, 0.0);
    assert_eq!(
        c.vertex_pairs(),
        (0..10).map(|i| (i, i)).collect::<Vec<_>>()
    );
}

#[test]
fn whole_icons_pair_head_with_head_and_body_with_body() {
    use shapeblend::correspond::{correspond_contours, ContourMatch, PairBy};
    // walk: body then head; run: head then body.
    let walk = icon_contours("walk.svg");
    let run = icon_contours("run.svg");
    assert_eq!((walk.len(), run.len()), (2, 2));
    let area = |c: &[Point]| signed_area(c).abs();
    let (walk_head, run_head) = (
        if area(&walk[0]) < area(&walk[1]) {
            0
        } else {
            1
        },
        if area(&run[0]) < area(&run[1]) { 0 } else { 1 },
    );
    let matches = correspond_contours(
        &walk,
        &run,
        PairBy::AreaAndPosition,
        &CorrespondOptions::least_work(),
    )
    .expect("valid icons");
    assert_eq!(matches.len(), 2);
    for m in &matches {
        match m {
            ContourMatch::Matched {
                a,
                b,
                correspondence,
            } => {
                assert_eq!(*a == walk_head, *b == run_head, "head pairs with head");
                check_compatible(correspondence);
            }
            other => panic!("unexpected {other:?}"),
        }
    }
}

#[test]
fn pins_and_simplification_on_a_reversed_key() {
    let a = random_ring(60, 21);
    let similarity = Affine::rotate(-0.7) * Affine::scale(0.5);
    let copy = transformed_copy(&a, 7, similarity);
    let image = |k: usize| {
        let target = similarity * a[k];
        (0..copy.len())
            .min_by(|&x, &y| {
                copy[x]
                    .distance(target)
                    .total_cmp(&copy[y].distance(target))
            })
            .expect("non-empty")
    };
    let pins = vec![(0, image(0)), (30, image(30))];
    let opts = CorrespondOptions {
        pins: pins.clone(),
        // Tiny tolerance: drops exactly the collinear points the resampling inserted.
        simplify: Some(1e-9),
        ..CorrespondOptions::least_work()
    };
    let c = correspond(&a, &copy, &opts).expect("consistent pins");
    assert!(c.reversed_b);
    assert_eq!(c.a.len(), 60);
    let pairs = c.vertex_pairs();
    assert!(pins.iter().all(|p| pairs.contains(p)), "{pairs:?}");
    let undo = similarity.inverse();
    for (p, q) in c.pairs() {
        assert!(p.distance(undo * q) < 1e-6);
    }
    // The same pins in the other cyclic order around the reversed key are refused.
    let crossed = CorrespondOptions {
        pins: vec![(0, image(0)), (20, image(40)), (40, image(20))],
        ..CorrespondOptions::least_work()
    };
    assert!(matches!(
        correspond(&a, &copy, &crossed),
        Err(CorrespondError::PinsOutOfOrder { reversed: true, .. })
    ));
}
