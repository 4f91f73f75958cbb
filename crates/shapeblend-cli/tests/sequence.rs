//! `shapeblend blend k0 k1 k2 …`: a motion through three or more keys, as scripts see it.

use serde_json::Value;

mod common;
use common::{run, stderr, write};

/// The corners of an L (its long arm 4 units, no symmetry to confuse the matching).
const L: [(f64, f64); 6] = [(0., 0.), (4., 0.), (4., 1.), (1., 1.), (1., 2.), (0., 2.)];

/// The L turned by `deg` degrees about its first corner, drawn from vertex `start` and with
/// `extra` points on its long side (other vertex counts, other starts, as users draw keys).
fn bar(deg: f64, start: usize, extra: usize) -> String {
    let mut pts = vec![L[0]];
    for k in 1..=extra {
        pts.push((4.0 * k as f64 / (extra + 1) as f64, 0.0));
    }
    pts.extend(&L[1..]);
    let (s, c) = deg.to_radians().sin_cos();
    let n = pts.len();
    let turned: Vec<String> = (0..n)
        .map(|k| {
            let (x, y) = pts[(k + start) % n];
            format!("[{},{}]", c * x - s * y, s * x + c * y)
        })
        .collect();
    format!("[{}]", turned.join(","))
}

fn frames(stdout: &[u8]) -> Vec<Vec<(f64, f64)>> {
    let v: Value = serde_json::from_slice(stdout).unwrap();
    v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            f["contours"][0]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect()
        })
        .collect()
}

/// Three keys of different vertex counts: frames at the key times show each key's outline
/// (every key corner on it), and the L stays rigid in between (it turns, it does not wither).
#[test]
fn three_keys_pass_through_every_key() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", &bar(0.0, 0, 0));
    write(d.path(), "b.json", &bar(60.0, 2, 1));
    write(d.path(), "c.json", &bar(150.0, 1, 2));
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "c.json",
            "--key-times",
            "0,0.25,1",
            "--frames",
            "9",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let f = frames(&o.stdout);
    assert_eq!(f.len(), 9);
    // Frame 2 of 9 is t = 0.25, the second key; frame 8 the third.
    for (k, deg) in [(0, 0.0_f64), (2, 60.0), (8, 150.0)] {
        let (s, c) = deg.to_radians().sin_cos();
        for (x, y) in L {
            let want = (c * x - s * y, s * x + c * y);
            let near = f[k]
                .iter()
                .map(|p| (p.0 - want.0).hypot(p.1 - want.1))
                .fold(f64::INFINITY, f64::min);
            assert!(near < 1e-9, "frame {k}: corner {want:?} is {near:e} away");
        }
    }
    // A rigid L turns: its perimeter (12) is kept in every frame.
    for (k, frame) in f.iter().enumerate() {
        let n = frame.len();
        let per: f64 = (0..n)
            .map(|i| {
                let (p, q) = (frame[i], frame[(i + 1) % n]);
                (q.0 - p.0).hypot(q.1 - p.1)
            })
            .sum();
        assert!((per - 12.0).abs() < 1e-9, "frame {k}: perimeter {per}");
    }
}

#[test]
fn key_times_and_easings_are_checked() {
    let d = tempfile::tempdir().unwrap();
    for (name, deg) in [("a.json", 0.0), ("b.json", 40.0), ("c.json", 90.0)] {
        write(d.path(), name, &bar(deg, 0, 0));
    }
    let keys = ["blend", "a.json", "b.json", "c.json"];
    for (extra, needle) in [
        (
            &["--key-times", "0,1"][..],
            "--key-times gives 2 times for 3 keys",
        ),
        (
            &["--key-times", "0,0.5,0.5"],
            "must be finite and increasing",
        ),
        (&["--key-times", "0,x,1"], "is not a number"),
        (
            &["--ease", "ease,ease-in,linear"],
            "3 keys have 2 segments between them",
        ),
        (&["--pin", "0:1"], "--pin works on two keys"),
        (&["--closure", "wire"], "--closure wire works on two keys"),
    ] {
        let args: Vec<&str> = keys.iter().chain(extra).copied().collect();
        let o = run(d.path(), &args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{extra:?}: {}", stderr(&o));
    }
    // One easing per segment, CSS semantics within each: with `ease-in, linear` the first
    // segment's middle frame lags behind its linear time.
    let args = [
        "blend",
        "a.json",
        "b.json",
        "c.json",
        "--ease",
        "ease-in,linear",
        "--frames",
        "5",
    ];
    let o = run(d.path(), &args);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let ts: Vec<f64> = v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["t"].as_f64().unwrap())
        .collect();
    assert_eq!((ts[0], ts[2], ts[4]), (0.0, 0.5, 1.0));
    // Key times are scaled to run from 0 to 1, negative ones too.
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "c.json",
            "--key-times",
            "-5,0,15",
            "--frames",
            "5",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    // ease-in at 0.5 is 0.3153… (CSS), so t = 0.5·0.3153 in the first half.
    assert!((ts[1] - 0.5 * 0.315_323).abs() < 1e-4, "{ts:?}");
    assert!((ts[3] - 0.75).abs() < 1e-12, "{ts:?}");
}

/// `-o x.lottie.json`, or `-o x.json --format lottie`, writes a Lottie animation: one keyframe
/// per frame of every contour's path, at the frame rate asked for (`scripts/lottie-check.py`
/// renders it with a Lottie player's code and compares the frames).
#[test]
fn lottie_out_by_name_or_format() {
    let d = tempfile::tempdir().unwrap();
    for (name, deg) in [("a.json", 0.0), ("b.json", 40.0), ("c.json", 90.0)] {
        write(d.path(), name, &bar(deg, 0, 0));
    }
    for out in [
        &["-o", "anim.lottie.json"][..],
        &["-o", "anim.json", "--format", "lottie"],
    ] {
        let mut args = vec![
            "blend", "a.json", "b.json", "c.json", "--frames", "7", "--fps", "12",
        ];
        args.extend(out);
        let o = run(d.path(), &args);
        assert!(o.status.success(), "{out:?}: {}", stderr(&o));
        let text = std::fs::read_to_string(d.path().join(out[1])).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(
            (v["fr"].as_f64(), v["op"].as_u64()),
            (Some(12.0), Some(7)),
            "{out:?}"
        );
        let path = &v["layers"][0]["shapes"][0]["it"][0];
        assert_eq!(path["ty"], "sh");
        assert_eq!(path["ks"]["k"].as_array().map(Vec::len), Some(7));
    }
    let o = run(
        d.path(),
        &[
            "blend", "a.json", "b.json", "-o", "x.gif", "--format", "lottie",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--format lottie writes JSON"),
        "{}",
        stderr(&o)
    );
}

/// `--anchor-path route.svg`: the anchor follows the drawn route at constant speed, bent to
/// start and end at the keys' anchors (section 3 of the paper leaves the path to the
/// animator).
#[test]
fn the_anchor_follows_a_drawn_route() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", "[[0,0],[2,0],[2,2],[0,2]]");
    write(d.path(), "b.json", "[[10,0],[12,0],[12,2],[10,2]]");
    // A hop: up to (5, 5) and down again, drawn from (0, 0) to (10, 0).
    write(
        d.path(),
        "hop.svg",
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 12 6"><path d="M0 0 L5 5 L10 0" fill="none" stroke="black"/></svg>"#,
    );
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "--anchor",
            "centroid",
            "--anchor-path",
            "hop.svg",
            "--t",
            "0.25",
            "--t",
            "0.5",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let f = frames(&o.stdout);
    let centroid = |p: &[(f64, f64)]| {
        let n = p.len() as f64;
        (
            p.iter().map(|q| q.0).sum::<f64>() / n,
            p.iter().map(|q| q.1).sum::<f64>() / n,
        )
    };
    // The route moved by the anchor's offset (1, 1) from its start: (3.5, 3.5) at a quarter,
    // (6, 6) halfway (the square translates, so its vertex mean is its centroid).
    for (frame, want) in f.iter().zip([(3.5, 3.5), (6.0, 6.0)]) {
        let c = centroid(frame);
        assert!(
            (c.0 - want.0).abs() < 1e-9 && (c.1 - want.1).abs() < 1e-9,
            "{c:?} vs {want:?}"
        );
    }
    let bad = run(
        d.path(),
        &["blend", "a.json", "b.json", "--anchor-path", "hop.txt"],
    );
    assert_eq!(bad.status.code(), Some(2), "{}", stderr(&bad));
}

/// A contour that only the middle key has (a mark that appears and leaves): it grows in the
/// first segment and shrinks in the second; every frame has the same two contours.
#[test]
fn contours_that_only_some_keys_have_grow_and_shrink() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", "[[0,0],[10,0],[10,10],[0,10]]");
    write(
        d.path(),
        "b.json",
        r#"{"contours": [[[1,0],[11,0],[11,10],[1,10]], [[20,0],[22,0],[22,2],[20,2]]]}"#,
    );
    write(d.path(), "c.json", "[[2,0],[12,0],[12,10],[2,10]]");
    let o = run(
        d.path(),
        &["blend", "a.json", "b.json", "c.json", "--frames", "5"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("grows from"), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let area = |c: &Value| {
        let p: Vec<(f64, f64)> = c
            .as_array()
            .unwrap()
            .iter()
            .map(|q| (q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
            .collect();
        let n = p.len();
        0.5 * (0..n)
            .map(|i| p[i].0 * p[(i + 1) % n].1 - p[(i + 1) % n].0 * p[i].1)
            .sum::<f64>()
            .abs()
    };
    let frames = v["frames"].as_array().unwrap();
    let mark: Vec<f64> = frames
        .iter()
        .map(|f| {
            assert_eq!(f["contours"].as_array().unwrap().len(), 2);
            area(&f["contours"][1])
        })
        .collect();
    // Absent at the first and last keys, whole (2 × 2) at the middle one, a quarter of it at
    // half its growth.
    assert!(mark[0] < 1e-12 && mark[4] < 1e-12, "{mark:?}");
    assert!((mark[2] - 4.0).abs() < 1e-9, "{mark:?}");
    assert!(
        (mark[1] - 1.0).abs() < 1e-9 && (mark[3] - 1.0).abs() < 1e-9,
        "{mark:?}"
    );
}

#[test]
fn turns_are_one_count_or_one_per_segment() {
    let d = tempfile::tempdir().unwrap();
    for (name, deg) in [("a.json", 0.0), ("b.json", 40.0), ("c.json", 90.0)] {
        write(d.path(), name, &bar(deg, 0, 0));
    }
    let ok = run(
        d.path(),
        &[
            "blend", "a.json", "b.json", "c.json", "--turns", "1,0", "--frames", "5",
        ],
    );
    assert!(ok.status.success(), "{}", stderr(&ok));
    for (args, needle) in [
        (
            &["blend", "a.json", "b.json", "c.json", "--turns", "1,0,2"][..],
            "3 keys have 2 segments",
        ),
        (
            &["blend", "a.json", "b.json", "--turns", "1,2"],
            "two keys have one segment",
        ),
    ] {
        let o = run(d.path(), args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
}

/// `--compare linear` through three keys: a sheet with both panels, captioned.
#[test]
fn three_keys_compare_with_straight_paths() {
    let d = tempfile::tempdir().unwrap();
    for (name, deg) in [("a.json", 0.0), ("b.json", 40.0), ("c.json", 90.0)] {
        write(d.path(), name, &bar(deg, 0, 0));
    }
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "c.json",
            "--frames",
            "5",
            "--sheet",
            "--compare",
            "linear",
            "-o",
            "sheet.svg",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(d.path().join("sheet.svg")).unwrap();
    assert!(
        svg.contains(">intrinsic<") && svg.contains(">linear<"),
        "{svg}"
    );
    // Ten cells: five frames in each panel.
    assert_eq!(svg.matches("<path").count(), 10, "{svg}");
}

/// Strokes (open paths) through three keys: matched by arc length, anchored at their first
/// point as two-key blends anchor them; each key's stroke at its time, and the stroke keeps its
/// length in between when the keys only turn it.
#[test]
fn strokes_pass_through_three_keys() {
    let d = tempfile::tempdir().unwrap();
    let svg = |deg: f64| {
        let (s, c) = deg.to_radians().sin_cos();
        let p = |x: f64, y: f64| format!("{} {}", c * x - s * y, s * x + c * y);
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="-10 -10 20 20"><path d="M{} L{} L{}" fill="none" stroke="black"/></svg>"#,
            p(0.0, 0.0),
            p(4.0, 0.0),
            p(4.0, 2.0)
        )
    };
    for (name, deg) in [("a.svg", 0.0), ("b.svg", 50.0), ("c.svg", 120.0)] {
        write(d.path(), name, &svg(deg));
    }
    let o = run(
        d.path(),
        &["blend", "a.svg", "b.svg", "c.svg", "--frames", "9"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let f = frames(&o.stdout);
    for (k, frame) in f.iter().enumerate() {
        let len: f64 = frame
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .sum();
        // SVG coordinates are read in single precision: lengths to 10⁻⁶.
        assert!((len - 6.0).abs() < 1e-6, "frame {k}: length {len}");
        // Anchored at the first point, which stays at the origin in every key.
        assert!(
            frame[0].0.abs() < 1e-6 && frame[0].1.abs() < 1e-6,
            "frame {k}"
        );
    }
    let last = &f[8];
    let (s, c) = 120f64.to_radians().sin_cos();
    let end = last[last.len() - 1];
    assert!(
        (end.0 - (c * 4.0 - s * 2.0)).abs() < 1e-5 && (end.1 - (s * 4.0 + c * 2.0)).abs() < 1e-5
    );
}

/// `--keyframe-tolerance`: a slide at constant speed through three keys needs two keyframes
/// per path; the option is refused for outputs that are not Lottie.
#[test]
fn lottie_keyframes_thin_at_a_tolerance() {
    let d = tempfile::tempdir().unwrap();
    for (name, x) in [("a.json", 0), ("b.json", 5), ("c.json", 10)] {
        write(
            d.path(),
            name,
            &format!("[[{x},0],[{},0],[{},2],[{x},2]]", x + 2, x + 2),
        );
    }
    let keys = ["blend", "a.json", "b.json", "c.json", "--frames", "11"];
    let count = |extra: &[&str]| {
        let args: Vec<&str> = keys.iter().chain(extra).copied().collect();
        let o = run(d.path(), &args);
        assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
        let v: Value =
            serde_json::from_str(&std::fs::read_to_string(d.path().join("x.lottie.json")).unwrap())
                .unwrap();
        v["layers"][0]["shapes"][0]["it"][0]["ks"]["k"]
            .as_array()
            .map(Vec::len)
    };
    assert_eq!(count(&["-o", "x.lottie.json"]), Some(11));
    assert_eq!(
        count(&["-o", "x.lottie.json", "--keyframe-tolerance", "0.01"]),
        Some(2)
    );
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "-o",
            "x.gif",
            "--keyframe-tolerance",
            "1",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// A tick, a loop and the tick again, as strokes through three keys: the intrinsic path would
/// unroll the loop far beyond every key, so the stroke moves on straight lines through the
/// keys, and a note says so once, naming the option that keeps it intrinsic.
#[test]
fn a_stroke_that_would_unroll_moves_on_straight_lines() {
    let d = tempfile::tempdir().unwrap();
    let svg = |points: &[(f64, f64)]| {
        let d: Vec<String> = points.iter().map(|(x, y)| format!("{x} {y}")).collect();
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path d="M{}" fill="none" stroke="black"/></svg>"#,
            d.join(" L")
        )
    };
    let (tick, lap) = common::tick_and_loop();
    write(d.path(), "a.svg", &svg(&tick));
    write(d.path(), "b.svg", &svg(&lap));
    write(d.path(), "c.svg", &svg(&tick));
    let o = run(
        d.path(),
        &["blend", "a.svg", "b.svg", "c.svg", "--t", "0.25"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert_eq!(err.matches("moves on straight lines").count(), 1, "{err}");
    assert!(
        err.contains("--angle-line mean (for every contour) keeps it intrinsic"),
        "{err}"
    );
    // Straight lines from points of the tick (inside the loop) to points of the loop stay in
    // the loop's disc; the unrolled loop would reach far out of it.
    let inside = |f: &[(f64, f64)]| {
        f.iter()
            .all(|p| (p.0 - 50.0).hypot(p.1 - 50.0) <= 20.0 + 1e-6)
    };
    assert!(inside(&frames(&o.stdout)[0]));
    let o = run(
        d.path(),
        &[
            "blend",
            "a.svg",
            "b.svg",
            "c.svg",
            "--t",
            "0.25",
            "--angle-line",
            "mean",
        ],
    );
    assert!(
        o.status.success() && !stderr(&o).contains("straight lines"),
        "{}",
        stderr(&o)
    );
    assert!(!inside(&frames(&o.stdout)[0]));
}

#[test]
fn colours_pass_through_every_key() {
    // Three keys of one square, red, blue and green: before, every frame was red.
    let d = tempfile::tempdir().unwrap();
    for (name, colour) in [("r", "#ff0000"), ("b", "#0000ff"), ("g", "#00ff00")] {
        write(
            d.path(),
            &format!("{name}.svg"),
            &format!(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 50 50\"><path d=\"M10 10H40V40H10Z\" fill=\"{colour}\"/></svg>"
            ),
        );
    }
    let o = run(
        d.path(),
        &[
            "blend",
            "r.svg",
            "b.svg",
            "g.svg",
            "--key-times",
            "0,0.25,1",
            "--frames",
            "5",
            "-o",
            "a.svg",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(d.path().join("a.svg")).unwrap();
    // t = 0, ¼ (the blue key), ½, ¾, 1: a third and two thirds of the way from blue to green.
    assert!(
        svg.contains("attributeName=\"fill\" dur=\"0.2083s\" repeatCount=\"indefinite\" values=\"#ff0000;#0000ff;#0055aa;#00aa55;#00ff00\""),
        "{svg}"
    );
}
