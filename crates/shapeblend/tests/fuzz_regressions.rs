//! Inputs found by fuzzing (`fuzz/`), kept as regression tests (numbered in order found).

use kurbo::Point;

/// The `correspond` fuzz target's generated rings (the same file, included by both).
#[path = "common/generated_ring.rs"]
mod generated_ring;
use generated_ring::generated_ring;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Ring};

/// Principal-axis placement at an absurd extrapolation (t = −1.5e30) tripped an internal
/// assertion about the axis side; it must return a frame or an error, never panic.
#[test]
fn fuzzing_test_case_01() {
    let a = Ring::new(vec![
        Point::new(1.8014604878048136e-226, 8.442679926460106e-227),
        Point::new(1.0864618147537e-311, 2261634.5098039214),
        Point::new(2261635.999999998, 2.112894e-317),
    ]);
    let b = Ring::new(vec![
        Point::new(2261634.5107421875, 2269826.5098039214),
        Point::new(2261634.509796143, 2261634.5098039214),
        Point::new(4.24399133e-315, 0.0),
    ]);
    let (Ok(a), Ok(b)) = (a, b) else {
        panic!("the keys are valid rings");
    };
    let options = BlendOptions {
        anchor: Anchor::Centroid,
        angle_line: AngleLine::PrincipalAxis,
        turns: -2,
        ..BlendOptions::default()
    };
    if let Ok(blend) = Blend::new(&a, &b, &options) {
        let _ = blend.at(-1.5211807580521442e30);
        let mid = blend.at(0.5).expect("an ordinary in-between");
        assert!(mid
            .points
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite()));
    }
}

/// Open polylines with subnormal coordinates (edges about 1e-317 long), anchored at vertex 2
/// and oriented by vertices 2 → 0, blended at a subnormal t: the in-between came out all NaN
/// without an error. The edge lengths underflowed to 0 (kurbo's `hypot` squares); such edges
/// are now refused as zero-length when the polyline (or ring) is made.
#[test]
fn fuzzing_test_case_03() {
    use shapeblend::{ContourPair, Outline, Polyline, ShapeBlend};
    let p = Point::new;
    let a = Polyline::new(vec![
        p(2.0722615e-317, 2.0722615e-317),
        p(0.0, 2.0722615e-317),
        p(0.0, 0.0),
    ]);
    let b = Polyline::new(vec![
        p(2.074285e-317, 0.0),
        p(3.4766779039175e-310, -6.827617695772961e-229),
        p(-6.828527034422786e-229, -6.828527034422786e-229),
    ]);
    assert!(
        matches!(
            a,
            Err(shapeblend::Error::ZeroLengthEdge {
                contour: 0,
                vertex: 0,
                next: 1
            })
        ),
        "{a:?}"
    );
    let (Ok(a), Ok(b)) = (a, b) else {
        return;
    };
    let options = BlendOptions {
        anchor: Anchor::Vertex(2),
        angle_line: AngleLine::Vertices(2, 0),
        ..BlendOptions::default()
    };
    let pairs = [ContourPair::Matched(Outline::Open(a), Outline::Open(b))];
    if let Ok(blend) = ShapeBlend::new(&pairs, |_| options.clone()) {
        for t in [2.121995791e-314, 0.0, 0.5, 1.0] {
            if let Ok(f) = blend.at(t) {
                assert!(
                    f.contours[0]
                        .points
                        .iter()
                        .all(|q| q.x.is_finite() && q.y.is_finite()),
                    "t = {t}: {f:?}"
                );
            }
        }
    }
}

/// The checks of a correspondence's output that the `correspond` fuzz target makes: equal
/// counts, every input vertex once (in cyclic order), inserted points on their edge with
/// `t` in [0, 1], finite points and work.
fn assert_well_formed(a: &[Point], b: &[Point], c: &shapeblend::correspond::Correspondence) {
    use shapeblend::correspond::Origin;
    assert_eq!(c.a.len(), c.b.len());
    assert!(c.work.is_finite() && c.work >= 0.0, "{c:?}");
    for (input, out, origin) in [(a, &c.a, &c.origin_a), (b, &c.b, &c.origin_b)] {
        assert_eq!(out.len(), origin.len());
        let mut seen = vec![false; input.len()];
        for (p, o) in out.iter().zip(origin.iter()) {
            assert!(p.x.is_finite() && p.y.is_finite());
            match *o {
                Origin::Vertex(k) => {
                    assert!(!seen[k], "vertex {k} twice: {c:?}");
                    seen[k] = true;
                    assert_eq!(*p, input[k]);
                }
                Origin::OnEdge { from, to, t } => {
                    assert!((0.0..=1.0).contains(&t), "{o:?}: {c:?}");
                    assert_eq!(*p, input[from].lerp(input[to], t));
                }
            }
        }
        assert!(seen.iter().all(|&s| s), "{c:?}");
    }
}

/// The second key repeats a vertex ((10, 0) twice). Pinned at (0, 0), the zero-length edge
/// falls at the end of a piece where the first key has one edge, so both of its ends land on
/// that edge's end: an inserted point at `t = 1.0`, on a vertex, against `Origin::OnEdge`'s
/// documented `(0, 1)`. That is the right spreading (the outputs share a zero-length edge, as
/// the inputs have one); the documentation now says so. A later run found the same through
/// simplification, which can join two copies of a point that are not consecutive in the input
/// (the second part).
#[test]
fn fuzzing_test_case_10() {
    use shapeblend::correspond::{
        correspond, AngleUnit, CorrespondOptions, LengthUnit, Origin, StartSearch, WorkParams,
    };
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    let a = p(&[(0., 0.), (63., 10.), (0., 10.), (10., 0.)]);
    let b = p(&[
        (10., 10.),
        (0., 10.),
        (3., 10.),
        (7., 10.),
        (10., 0.),
        (10., 0.),
    ]);
    let opts = CorrespondOptions {
        pins: vec![(0, 0)],
        search: StartSearch::Exhaustive,
        ..CorrespondOptions::least_work()
    };
    let c = correspond(&a, &b, &opts).expect("valid rings");
    assert_well_formed(&a, &b, &c);
    let at = c
        .origin_a
        .iter()
        .position(|o| matches!(o, Origin::OnEdge { t, .. } if *t == 1.0))
        .expect("the repeated vertex lands on a vertex of the first key");
    // It pairs with the first copy of the repeated vertex; the next pair is the second copy
    // with that vertex itself.
    assert_eq!(c.origin_b[at], Origin::Vertex(4));
    assert_eq!(c.origin_a[at + 1], Origin::Vertex(3));
    assert_eq!(c.origin_b[at + 1], Origin::Vertex(5));
    assert_eq!(c.a[at], c.a[at + 1]);

    // Collinear keys that simplification (tolerance 0) cuts down to three vertices each: the
    // first key keeps (0, −128), (0, 0), (0, −128), an edge of length zero.
    let a = p(&[(0., -128.), (0., 0.), (0., -128.), (0., 0.)]);
    let b = p(&[
        (0., 0.),
        (0., 0.),
        (0., 0.),
        (0., 0.),
        (10., 0.),
        (122., 0.),
    ]);
    let opts = CorrespondOptions {
        work: WorkParams {
            length_unit: LengthUnit::Input,
            angle_unit: AngleUnit::Radians,
            ..WorkParams::default()
        },
        simplify: Some(0.0),
        search: StartSearch::Exhaustive,
        allow_reverse: false,
        ..CorrespondOptions::least_work()
    };
    let c = correspond(&a, &b, &opts).expect("valid rings");
    assert_eq!(c.a.len(), c.b.len());
    assert!(c.work.is_finite());
    let kept = |o: &[Origin]| o.iter().filter(|o| matches!(o, Origin::Vertex(_))).count();
    assert_eq!((kept(&c.origin_a), kept(&c.origin_b)), (3, 3));
    for (out, origin, input) in [(&c.a, &c.origin_a, &a), (&c.b, &c.origin_b, &b)] {
        for (q, o) in out.iter().zip(origin.iter()) {
            if let Origin::OnEdge { from, to, t } = *o {
                assert!((0.0..=1.0).contains(&t), "{o:?}");
                assert_eq!(*q, input[from].lerp(input[to], t));
            }
        }
    }
}

/// Work constants so large that every path's work overflows (here `k_s = f64::MAX`, found on
/// generated rings of 400 vertices): the programme saw only infinite sums, reached no cell
/// and reported `NoPath`, "a bug in shapeblend". Step costs are now capped inside the search
/// (no sum overflows) and the reported work is the true one: too large for an `f64`, so the
/// error is `WorkOverflow`. With the cap, a correspondence whose least work is finite is found
/// even where some starts overflow everywhere (the second half; before, `NoPath` as well).
#[test]
fn fuzzing_test_case_11() {
    use shapeblend::correspond::{
        correspond, correspond_by_index, BendMeasure, CorrespondError, CorrespondOptions,
        LengthUnit, StartSearch, WorkParams,
    };
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    let square = p(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
    let oblong = p(&[(0., 0.), (2., 0.), (2., 1.), (0., 1.)]);
    let work = WorkParams {
        k_s: f64::MAX,
        e_s: 1.0,
        k_b: 0.0,
        e_b: 1.0,
        m_b: 0.0,
        p_b: 0.0,
        bend_measure: BendMeasure::TurningAngle,
        ..WorkParams::default()
    };
    for search in [StartSearch::Fast, StartSearch::Exhaustive] {
        let opts = CorrespondOptions {
            work,
            search,
            allow_reverse: false,
            ..CorrespondOptions::least_work()
        };
        assert_eq!(
            correspond(&square, &oblong, &opts),
            Err(CorrespondError::WorkOverflow)
        );
    }
    assert_eq!(
        correspond_by_index(&square, &oblong, &work),
        Err(CorrespondError::WorkOverflow)
    );
    let msg = CorrespondError::WorkOverflow.to_string();
    assert!(
        msg.starts_with("the work of the correspondence overflows"),
        "{msg}"
    );

    // Edges of 1e150 and 2e150 in input units, cubed: only the start that pairs the huge edges
    // of the same length has a finite path, and the programme of start 0 (where the exact
    // search begins) has none.
    let l = 1e150;
    let a = p(&[(0., 0.), (1., 0.), (1., l), (2., l), (2., -l), (3., -l)]);
    let b: Vec<Point> = (0..6).map(|k| a[(k + 3) % 6]).collect();
    let work = WorkParams {
        e_s: 3.0,
        length_unit: LengthUnit::Input,
        ..WorkParams::default()
    };
    for search in [StartSearch::Fast, StartSearch::Exhaustive] {
        let opts = CorrespondOptions {
            work,
            search,
            ..CorrespondOptions::least_work()
        };
        let c = correspond(&a, &b, &opts).expect("a finite least work");
        assert_well_formed(&a, &b, &c);
        assert_eq!(c.start, (0, 3));
        assert_eq!(c.work, 0.0);
    }
}

/// Fractions of arc length within 1e-12 merge into one pair; when the second key's next vertex
/// came after such a merge but (its edge being of zero length) before the merged fraction of
/// the first key, the point it got on the first key's edge had `t = −1.1e-16`: off the edge,
/// and out of order. Parameters are now clamped onto the edge.
#[test]
fn fuzzing_test_case_12() {
    use shapeblend::correspond::{correspond, CorrespondOptions, StartSearch};
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    let a = p(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (1.0, 0.0)]);
    let b = p(&[
        (0.0, 1.0),
        (1.0, 0.0),
        (0.0, 0.0),
        (0.0, 0.0),
        (0.0, -1.0),
        (1.0, 36.0),
    ]);
    let c = correspond(&a, &b, &CorrespondOptions::least_work()).expect("valid rings");
    assert_well_formed(&a, &b, &c);
    for s in 0..b.len() {
        let opts = CorrespondOptions {
            pins: vec![(0, s)],
            search: StartSearch::Exhaustive,
            ..CorrespondOptions::least_work()
        };
        let c = correspond(&a, &b, &opts).expect("valid rings and pin");
        assert_well_formed(&a, &b, &c);
    }
}

/// Two corners whose edge vectors differ by 380 orders of magnitude (1e-284 and 1.7e98): the
/// bending analysis multiplies up to fourth powers of the coordinates, which overflowed, and
/// the angle's travel came out NaN. Vectors beyond 1e±60 are now divided by their largest
/// coordinate first (a common scale changes no angle), coordinate by coordinate: the next run
/// found that kurbo's `Vec2 / f64` multiplies by the reciprocal, infinite for the subnormal
/// vectors (1e-311) of the second pair here.
#[test]
fn fuzzing_test_case_13() {
    use kurbo::Vec2;
    use shapeblend::correspond::{angle_travel, AngleTravel, Corner, WorkParams};
    let a = Corner::new(
        Vec2::new(1.3456296814798322e-284, 1.345302982130562e-284),
        Vec2::new(1.3906502773916e-309, 1.7765832576872084e-307),
    );
    let b = Corner::new(
        Vec2::new(1.35807730622e-312, 1.7369343990923662e98),
        Vec2::new(1.7369343990923917e98, 1.7369343990923917e98),
    );
    let c = Corner::new(
        Vec2::new(0.0, 2.2901634393497e-311),
        Vec2::new(0.0, 5.51743773295e-312),
    );
    let d = Corner::new(
        Vec2::new(3.39519326554e-313, 3.2383e-319),
        Vec2::new(4.3458473819206e-311, 0.0),
    );
    // Both edges of c point up; d turns right by the tiny angle of its first edge.
    assert_eq!(c.angle, 0.0);
    assert!((d.angle + (3.2383e-319f64).atan2(3.39519326554e-313)).abs() < 1e-15);
    for (x, y) in [(&a, &b), (&c, &d)] {
        let t = angle_travel(x, y);
        assert!(t.net.is_finite() && t.excess.is_finite(), "{t:?}");
        let w = WorkParams::default().corner_work(x, y);
        assert!(w.is_finite() && w >= 0.0, "{w}");
    }
    // The angles are those of the vectors brought to a moderate scale, and so is the travel
    // of corners scaled up or down by 1e200.
    let unit = |c: &Corner| {
        let s =
            c.u.x
                .abs()
                .max(c.u.y.abs())
                .max(c.v.x.abs())
                .max(c.v.y.abs());
        Corner::new(c.u / s, c.v / s)
    };
    for c in [&a, &b] {
        assert_eq!(unit(c).angle, c.angle);
    }
    let scaled = |c: &Corner, s: f64| Corner::new(c.u * s, c.v * s);
    let same = |p: AngleTravel, q: AngleTravel| {
        (p.net - q.net).abs() < 1e-9 && (p.excess - q.excess).abs() < 1e-9 && p.folds == q.folds
    };
    let c = Corner::new(Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.2));
    let d = Corner::new(Vec2::new(-0.2, 3.0), Vec2::new(1.0, 0.1));
    let moderate = angle_travel(&c, &d);
    assert!(moderate.net > 1.0, "{moderate:?}");
    for s in [1e200, 1e-200] {
        assert!(same(moderate, angle_travel(&scaled(&c, s), &scaled(&d, s))));
    }
}

/// Two generated rings of 96 vertices with bending to the 100th power and `m_b = f64::MAX`:
/// the works of the starts range from 6e56 to 8e66, and Maes' divide and conquer (the
/// exhaustive search) missed the least work of the right start by 1.2e49 (2e-8 of it), below
/// the rounding of the 8e66 path that bounded its strip. That is the precision of a floating
/// point Maes recursion (about 1e-16 of the largest work among the starts), now documented in
/// `correspond/cyclic.rs`; the fuzz target checks the exhaustive search to that precision.
#[test]
fn fuzzing_test_case_14() {
    use shapeblend::correspond::{
        correspond, AngleUnit, BendMeasure, CorrespondOptions, LengthUnit, StartSearch, WorkParams,
    };
    let a = generated_ring(&[0x32, 0xff, 0xff, 0x27, 0x00, 0x0a, 0x03, 0x00], 96);
    let b = generated_ring(&[0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x09, 0x00], 96);
    let work = WorkParams {
        k_s: 0.0,
        e_s: 3.0,
        c_s: 0.25,
        k_b: 0.5,
        e_b: 100.0,
        m_b: f64::MAX,
        p_b: 0.0,
        length_unit: LengthUnit::Input,
        angle_unit: AngleUnit::Degrees,
        bend_measure: BendMeasure::LinearBlend,
    };
    let opts = |search| CorrespondOptions {
        work,
        search,
        ..CorrespondOptions::least_work()
    };
    let fast = correspond(&a, &b, &opts(StartSearch::Fast)).expect("a finite work");
    let exhaustive = correspond(&a, &b, &opts(StartSearch::Exhaustive)).expect("a finite work");
    assert_well_formed(&a, &b, &fast);
    assert_well_formed(&a, &b, &exhaustive);
    let every = (0..b.len())
        .map(|s| {
            let pinned = CorrespondOptions {
                pins: vec![(0, s)],
                ..opts(StartSearch::Exhaustive)
            };
            correspond(&a, &b, &pinned).expect("a start pinned").work
        })
        .fold(f64::INFINITY, f64::min);
    assert_eq!(exhaustive.start, fast.start);
    assert!((fast.work - every).abs() <= 1e-12 * every);
    // The exhaustive search's miss: within 1e-7 of the least, far below 1e-16 of 8e66.
    assert!(exhaustive.work >= every && exhaustive.work <= every * (1.0 + 1e-7));
}

/// Keys of sizes 10⁻¹³⁰ and 10⁴⁷, closed by the edge tweak, placed at the area centroid, at
/// t ≈ 10⁻¹³⁰: the lane kernel stores lengths in units of the keys' mean perimeter, so the
/// frame measured about 10⁻¹⁷⁸ of them, its area moments underflowed, and the in-between came
/// out all NaN without an error (found by the CI's fuzz smoke). Such frames now take the
/// plain path; the frame is finite, and at t = 0 it is the first key.
#[test]
fn fuzzing_test_case_15() {
    use shapeblend::Closure;
    let p = Point::new;
    let (Ok(a), Ok(b)) = (
        Ring::new(vec![
            p(8.2890456e-317, 3.2126e-319),
            p(0.0, 9.532824124368179e-130),
            p(9.53256860323261e-130, 3.078974284e-315),
            p(9.532823126223572e-130, 2.0178365873717e-310),
        ]),
        Ring::new(vec![
            p(9.532824124368238e-130, 9.532824124368238e-130),
            p(5.009993751374489e-306, 9.532824124368238e-130),
            p(-2.9444959414220596e+47, -2.9444959457990247e+47),
            p(-2.9444959457990247e+47, -2.9444959457990247e+47),
        ]),
    ) else {
        panic!("the keys are valid rings");
    };
    let options = BlendOptions {
        closure: Closure::EdgeTweak,
        turns: 2,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&a, &b, &options).expect("a blend");
    for t in [0.0, 9.5328241243685e-130, 1e-100, 0.5, 1.0] {
        let f = blend.at(t).expect("a frame");
        let finite = f.points.iter().all(|q| q.x.is_finite() && q.y.is_finite());
        assert!(finite, "t = {t:e}: {:?}", f.points);
    }
    // At t = 0 the key itself, to its own scale.
    let first = blend.at(0.0).expect("a frame");
    for (q, k) in first.points.iter().zip(a.points()) {
        assert!((*q - *k).hypot() <= 1e-12 * 9.5e-130, "{q:?} vs {k:?}");
    }
    // A sequence through the small end, frame by frame.
    let mut seq = blend.sequence(5);
    let mut out = vec![Point::ZERO; blend.len()];
    while let Some(r) = seq.next_into_slice(&mut out) {
        r.expect("a frame");
        assert!(out.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
    }
}
