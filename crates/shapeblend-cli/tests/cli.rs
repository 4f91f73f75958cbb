//! The command line as scripts see it: JSON shapes, exit codes, messages, files.

use std::path::Path;

use serde_json::Value;

mod common;
use common::{run, stderr, write};

const SQUARE: &str = "[[0,0],[2,0],[2,2],[0,2]]";
const BAR: &str = "[[0,0],[4,0],[4,1],[0,1]]";

#[test]
fn frames_come_out_as_json() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", SQUARE);
    write(d.path(), "b.json", BAR);
    let o = run(d.path(), &["blend", "a.json", "b.json", "--frames", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 3);
    let ts: Vec<f64> = frames.iter().map(|f| f["t"].as_f64().unwrap()).collect();
    assert_eq!(ts, vec![0.0, 0.5, 1.0]);
    let c0 = frames[0]["contours"][0].as_array().unwrap();
    assert_eq!(c0.len(), 4);
    // t = 0 reproduces the first key (centroid anchor, mean rotation).
    let expect = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    for (p, e) in c0.iter().zip(expect) {
        assert!((p[0].as_f64().unwrap() - e[0]).abs() < 1e-12);
        assert!((p[1].as_f64().unwrap() - e[1]).abs() < 1e-12);
    }
}

/// `--ease` times the frames as CSS does (frame k of N shows t = easing(k/(N−1)); reference
/// values of `ease-in` computed independently, by bisection), and `--duration` with `--fps`
/// gives round(duration × fps) frames.
#[test]
fn ease_and_duration_time_the_frames() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", SQUARE);
    write(d.path(), "b.json", BAR);
    let ts = |args: &[&str]| -> Vec<f64> {
        let mut all = vec!["blend", "a.json", "b.json"];
        all.extend_from_slice(args);
        let o = run(d.path(), &all);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        v["frames"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["t"].as_f64().unwrap())
            .collect()
    };
    let eased = ts(&["--frames", "5", "--ease", "ease-in"]);
    let want = [
        0.0,
        0.093_464_650_718_824_84,
        0.315_356_812_572_539_45,
        0.621_861_869_174_89,
        1.0,
    ];
    for (t, w) in eased.iter().zip(want) {
        assert!((t - w).abs() < 1e-11, "{eased:?}");
    }
    assert_eq!(
        ts(&["--frames", "5", "--ease", "steps(2)"]),
        vec![0.0, 0.0, 0.5, 0.5, 1.0]
    );
    assert_eq!(
        ts(&["--frames", "3"]),
        ts(&["--frames", "3", "--ease", "linear"])
    );
    assert_eq!(ts(&["--duration", "0.5", "--fps", "10"]).len(), 5);
    let cb = ts(&[
        "--duration",
        "1",
        "--fps",
        "4",
        "--ease",
        "cubic-bezier(0.1, 0.7, 1, 0.1)",
    ]);
    assert_eq!(cb.len(), 4);
    // Frame 1 of 4 is at a third of the time: B_x solved by bisection in Python.
    assert!((cb[1] - 0.379_394_146_589_811_4).abs() < 1e-11, "{cb:?}");
}

/// `--anchor-path gravity:G` moves the anchor on the parabola of free fall, G down the
/// screen (SVG's y points down): at t = ½ the centroid is G/8 above the chord's midpoint.
#[test]
fn gravity_moves_the_anchor_on_a_parabola() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", SQUARE);
    write(d.path(), "b.json", "[[10,0],[12,0],[12,2],[10,2]]");
    let centroid_at_half = |extra: &[&str]| {
        let mut args = vec![
            "blend", "a.json", "b.json", "--t", "0.5", "--anchor", "centroid",
        ];
        args.extend_from_slice(extra);
        let o = run(d.path(), &args);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        let p: Vec<(f64, f64)> = v["frames"][0]["contours"][0]
            .as_array()
            .unwrap()
            .iter()
            .map(|q| (q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
            .collect();
        let n = p.len() as f64;
        // A square: the vertex mean is the area centroid.
        (
            p.iter().map(|q| q.0).sum::<f64>() / n,
            p.iter().map(|q| q.1).sum::<f64>() / n,
        )
    };
    let (x, y) = centroid_at_half(&["--anchor-path", "gravity:16"]);
    assert!(
        (x - 6.0).abs() < 1e-9 && (y - (1.0 - 2.0)).abs() < 1e-9,
        "({x}, {y})"
    );
    let (x, y) = centroid_at_half(&[]);
    assert!(
        (x - 6.0).abs() < 1e-9 && (y - 1.0).abs() < 1e-9,
        "({x}, {y})"
    );
}

#[test]
fn explicit_t_and_output_file() {
    let d = tempfile::tempdir().unwrap();
    write(
        d.path(),
        "a.json",
        &format!("{{\"contours\": [{SQUARE}], \"name\": \"x\"}}"),
    );
    write(d.path(), "b.json", &format!("{{\"contours\": [{BAR}]}}"));
    let o = run(
        d.path(),
        &[
            "blend", "a.json", "b.json", "--t", "0.25", "--t", "0.75", "--method", "linear", "-o",
            "out.json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let v: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("out.json")).unwrap()).unwrap();
    let p = &v["frames"][0]["contours"][0][1];
    // Linear: (2,0) → (4,0) at t = 1/4 is (2.5, 0).
    assert_eq!(p[0].as_f64(), Some(2.5));
    assert_eq!(v["frames"][1]["t"].as_f64(), Some(0.75));
    // No temporary files are left behind.
    let names: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 3, "{names:?}");
}

#[test]
fn every_placement_flag_is_accepted() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", "[[0,0],[3,0],[3,1],[0,1.5]]");
    write(d.path(), "b.json", "[[0,0],[2,-2],[3,-1],[1,1]]");
    for anchor in ["vertex:2", "centroid", "mean"] {
        for line in ["edge:1", "vertices:0,2", "principal", "mean", "fit"] {
            let o = run(
                d.path(),
                &[
                    "blend",
                    "a.json",
                    "b.json",
                    "--t",
                    "0.5",
                    "--anchor",
                    anchor,
                    "--angle-line",
                    line,
                    "--turns",
                    "-1",
                    "--closure",
                    "edges",
                    "--correspond",
                    "index",
                ],
            );
            assert!(o.status.success(), "{anchor} {line}: {}", stderr(&o));
        }
    }
}

fn assert_fails(dir: &Path, args: &[&str], code: i32, needle: &str) {
    let o = run(dir, args);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
    assert!(o.stdout.is_empty(), "{args:?} printed on stdout");
    let e = stderr(&o);
    assert!(e.contains(needle), "{args:?}: {e}");
    assert_eq!(
        e.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {e}"
    );
    assert!(!e.contains("panicked"), "{e}");
}

#[test]
fn bad_input_exits_1_with_one_line() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    write(p, "a.json", SQUARE);
    write(p, "two.json", "[[0,0],[1,0]]");
    write(p, "nan.json", "[[0,0],[1,0],[1,\"x\"]]");
    write(p, "dup.json", "[[0,0],[1,0],[1,0],[0,1]]");
    write(p, "line.json", "[[0,0],[1,1],[2,2],[3,3]]");
    write(p, "cw.json", "[[0,0],[0,2],[2,2],[2,0]]");
    write(p, "five.json", "[[0,0],[2,0],[3,1],[2,2],[0,2]]");
    write(p, "garbage.json", "\u{1}\u{2}not json");
    write(p, "empty.json", "");
    write(
        p,
        "pair.json",
        &format!("{{\"contours\": [{SQUARE}, {BAR}]}}"),
    );
    assert_fails(
        p,
        &["blend", "a.json", "two.json"],
        1,
        "two.json: contour 0 has 2 vertices; a ring needs at least 3",
    );
    assert_fails(
        p,
        &["blend", "a.json", "nan.json"],
        1,
        "nan.json: bad JSON: contour 0, vertex 2: y is a string",
    );
    assert_fails(p, &["blend", "a.json", "line.json"], 1, "collinear");
    assert_fails(
        p,
        &["blend", "a.json", "cw.json", "--correspond", "index"],
        1,
        "opposite orientation",
    );
    assert_fails(
        p,
        &["blend", "a.json", "five.json", "--correspond", "index"],
        1,
        "contour 0: the keys have 4 and 5 vertices; --correspond index needs equal counts",
    );
    assert_fails(
        p,
        &["blend", "a.json", "pair.json", "--correspond", "index"],
        1,
        "1 and 2 contours",
    );
    assert_fails(
        p,
        &["blend", "a.json", "garbage.json"],
        1,
        "garbage.json: bad JSON",
    );
    assert_fails(
        p,
        &["blend", "a.json", "empty.json"],
        1,
        "empty.json: the file is empty",
    );
    assert_fails(
        p,
        &["blend", "a.json", "missing.json"],
        1,
        "missing.json: no such file",
    );
    assert_fails(p, &["blend", "a.json", "."], 1, "is a folder");
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--angle-line", "principal"],
        1,
        "principal axis",
    );
}

#[test]
fn least_work_matches_different_counts_and_orientations() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", SQUARE);
    write(d.path(), "cw.json", "[[0,0],[0,2],[1,2.5],[2,2],[2,0]]");
    let o = run(d.path(), &["blend", "a.json", "cw.json", "--frames", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("note: contour 0 of cw.json runs the other way; it was reversed"),
        "{}",
        stderr(&o)
    );
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let n0 = v["frames"][0]["contours"][0].as_array().unwrap().len();
    let n2 = v["frames"][2]["contours"][0].as_array().unwrap().len();
    assert!(n0 >= 5 && n0 == n2, "{n0} {n2}");
    // A pin is honoured: vertex 0 of the square goes to vertex 3 of the other key (2, 2).
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "cw.json",
            "--t",
            "1",
            "--pin",
            "0:3",
            "--export-matched",
            "m",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let a: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("m/a.json")).unwrap()).unwrap();
    let b: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("m/b.json")).unwrap()).unwrap();
    let (ca, cb) = (
        a["contours"][0].as_array().unwrap(),
        b["contours"][0].as_array().unwrap(),
    );
    assert_eq!(ca.len(), cb.len());
    let k = ca.iter().position(|p| p[0] == 0.0 && p[1] == 0.0).unwrap();
    assert_eq!(
        (cb[k][0].as_f64(), cb[k][1].as_f64()),
        (Some(2.0), Some(2.0))
    );
    let svg = std::fs::read_to_string(d.path().join("m/a.svg")).unwrap();
    let svg_b = std::fs::read_to_string(d.path().join("m/b.svg")).unwrap();
    let commands = |s: &str| s.chars().filter(|c| "MLZ".contains(*c)).count();
    assert_eq!(commands(&svg), commands(&svg_b));
    // pairs.json: the keys as read (file order, the pins' numbering) and where each output
    // contour comes from.
    let listing: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("m/pairs.json")).unwrap()).unwrap();
    assert_eq!(
        listing["pairs"],
        serde_json::json!([{"from": [0, 0], "closed": true}])
    );
    assert_eq!(
        listing["keys"]["a"],
        serde_json::json!([{"points": [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], "closed": true}])
    );
    let b_read = listing["keys"]["b"][0]["points"].as_array().unwrap();
    assert_eq!(b_read.len(), 5, "the second key as read, not as matched");
    assert_eq!(
        b_read[3],
        serde_json::json!([2.0, 2.0]),
        "vertex 3, the pin's"
    );
    assert_fails(
        d.path(),
        &["blend", "a.json", "cw.json", "--pin", "0:9"],
        1,
        "pin",
    );
}

#[test]
fn repeated_vertices_are_dropped_with_a_warning() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", SQUARE);
    write(
        d.path(),
        "dup.json",
        "[[0,0],[2,0],[2,0],[2,2],[0,2],[0,0]]",
    );
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "dup.json",
            "--t",
            "1",
            "--correspond",
            "index",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("dup.json: contour 0: dropped 2 repeated vertex(es)"),
        "{}",
        stderr(&o)
    );
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["frames"][0]["contours"][0].as_array().unwrap().len(), 4);
}

#[test]
fn bad_usage_exits_2() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    write(p, "a.json", SQUARE);
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--t", "1.5"],
        2,
        "outside [0, 1]",
    );
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--frames", "0"],
        2,
        "--frames",
    );
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--anchor", "vertex:9"],
        2,
        "anchor vertex 9 does not exist",
    );
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--angle-line", "edge:4"],
        2,
        "angle-line edge 4",
    );
    assert_fails(
        p,
        &["blend", "a.json", "a.json", "--t", "0.5", "--frames", "3"],
        2,
        "not both",
    );
    for w in [
        "--rotation-window=0.7",
        "--rotation-window=-0.1",
        "--rotation-window=nan",
    ] {
        assert_fails(p, &["blend", "a.json", "a.json", w], 2, "rotation window");
    }
    let o = run(p, &["blend", "a.json", "a.json", "--anchor", "elbow"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let o = run(p, &["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    // Extrapolation when asked.
    let o = run(
        p,
        &["blend", "a.json", "a.json", "--t", "1.5", "--extrapolate"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_failed_run_leaves_the_old_output_untouched() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    write(p, "a.json", SQUARE);
    write(p, "bad.json", "[[0,0]]");
    write(p, "out.json", "precious");
    let o = run(p, &["blend", "a.json", "bad.json", "-o", "out.json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        std::fs::read_to_string(p.join("out.json")).unwrap(),
        "precious"
    );
    let o = run(
        p,
        &["blend", "a.json", "a.json", "-o", "no/such/dir/out.json"],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not exist"));
    let names: Vec<_> = std::fs::read_dir(p)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 3, "{names:?}");
}

#[test]
fn demo_writes_json_and_a_sheet() {
    let d = tempfile::tempdir().unwrap();
    let o = run(d.path(), &["demo", "-o", "out"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("arm-sheet.svg"), "{text}");
    let v: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("out/arm.json")).unwrap()).unwrap();
    assert_eq!(v["frames"].as_array().unwrap().len(), 24);
    let svg = std::fs::read_to_string(d.path().join("out/arm.svg")).unwrap();
    assert!(svg.contains("<animate") && svg.contains("repeatCount=\"indefinite\""));
    let gif = std::fs::read(d.path().join("out/arm-compare.gif")).unwrap();
    assert!(gif.starts_with(b"GIF89a"));
    for name in ["walk-run.gif", "walk-run.svg", "walk-run-compare.svg"] {
        assert!(text.contains(name), "{text}");
        assert!(
            std::fs::metadata(d.path().join("out").join(name))
                .unwrap()
                .len()
                > 1000
        );
    }
    let sheet = std::fs::read_to_string(d.path().join("out/arm-sheet.svg")).unwrap();
    assert!(sheet.contains("<svg"));
}

/// Keys are read with full `f64` precision: a linear frame at t = 0 gives back every input
/// coordinate bit for bit (serde_json's default float parser can be off by one unit in the
/// last place; the workspace enables its `float_roundtrip` feature).
#[test]
fn json_coordinates_round_trip_exactly() {
    let d = tempfile::tempdir().unwrap();
    let pts: [[f64; 2]; 4] = [
        [13.841956752798708, 9.531445877296578],
        [-0.0012345678901234567, 9.072709398911623],
        [98765.43210987654, -7.000000000000001e-5],
        [3.3e-7, 123456789.12345679],
    ];
    let text = serde_json::to_string(&pts.to_vec()).unwrap();
    write(d.path(), "a.json", &text);
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "a.json",
            "--t",
            "0",
            "--method",
            "linear",
            "--correspond",
            "index",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let got = v["frames"][0]["contours"][0].as_array().unwrap();
    for (p, q) in got.iter().zip(&pts) {
        assert_eq!(
            p[0].as_f64().unwrap().to_bits(),
            q[0].to_bits(),
            "{p:?} vs {q:?}"
        );
        assert_eq!(
            p[1].as_f64().unwrap().to_bits(),
            q[1].to_bits(),
            "{p:?} vs {q:?}"
        );
    }
}

#[test]
fn verbose_says_how_far_the_frame_turned() {
    // The README's library example: a 4 × 1 rectangle stood up by 90°. Halfway it has turned
    // by 45° from the first key, whatever turn the placement step itself applied.
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", "[[0,0],[4,0],[4,1],[0,1]]");
    write(d.path(), "b.json", "[[0,0],[0,4],[-1,4],[-1,0]]");
    let o = run(
        d.path(),
        &[
            "blend",
            "a.json",
            "b.json",
            "--t",
            "0.5",
            "--verbose",
            "-o",
            "f.json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("turned 0.785398 rad from the first key"), "{e}");
}
