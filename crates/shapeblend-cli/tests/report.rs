//! `shapeblend report` and `shapeblend bench` as scripts see them.

use std::path::Path;

use serde_json::Value;
use shapeblend::articulated::{Cap, Limb, Pose};

mod common;
use common::{run, stderr};

fn ring_json(points: &[kurbo::Point]) -> String {
    let v: Vec<[f64; 2]> = points.iter().map(|p| [p.x, p.y]).collect();
    serde_json::to_string(&v).unwrap()
}

/// The keys of `shapeblend demo` (`demo.rs::demo_arm`): an upper arm and forearm with round
/// caps that swing up by 90° while the elbow bends by 120°.
fn write_arm(dir: &Path) {
    let arm = Limb {
        cap: Cap::Round(6),
        pieces: 6,
        ..Limb::new(vec![3.0, 2.6], 0.7)
    };
    let a = arm.outline(&Pose {
        base: 0.0,
        joints: vec![0.0],
    });
    let b = arm.outline(&Pose {
        base: std::f64::consts::FRAC_PI_2,
        joints: vec![120f64.to_radians()],
    });
    std::fs::write(dir.join("a.json"), ring_json(&a)).unwrap();
    std::fs::write(dir.join("b.json"), ring_json(&b)).unwrap();
}

fn frames(v: &Value, method: &str) -> Vec<Value> {
    v["methods"][method]["frames"]
        .as_array()
        .unwrap_or_else(|| panic!("no frames for {method}"))
        .clone()
}

#[test]
fn report_catches_the_folding_linear_arm() {
    let d = tempfile::tempdir().unwrap();
    write_arm(d.path());
    let o = run(
        d.path(),
        &[
            "report",
            "a.json",
            "b.json",
            "--frames",
            "21",
            "--format",
            "json",
            "--correspond",
            "index",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let linear = frames(&v, "linear");
    let edges = frames(&v, "edges");
    assert_eq!(linear.len(), 21);
    assert_eq!(edges.len(), 21);
    let crossings = |f: &Value| f["self_intersections"].as_u64().unwrap();
    // Linear paths fold the arm somewhere in the middle; the edge tweak never does.
    let folded: Vec<f64> = linear
        .iter()
        .filter(|f| crossings(f) > 0)
        .map(|f| f["t"].as_f64().unwrap())
        .collect();
    assert!(!folded.is_empty(), "linear in-betweens should fold");
    assert!(folded.iter().all(|&t| t > 0.0 && t < 1.0), "{folded:?}");
    let first = linear.iter().find(|f| crossings(f) > 0).unwrap();
    assert_eq!(first["first_crossing"]["contour"].as_u64(), Some(0));
    assert_eq!(
        first["first_crossing"]["edges"].as_array().unwrap().len(),
        2
    );
    assert!(edges.iter().all(|f| crossings(f) == 0));
    // The wire closure (section 2.2) and the automatic choice keep the arm unfolded too.
    for m in ["wire", "auto"] {
        let f = frames(&v, m);
        assert_eq!(f.len(), 21);
        assert!(f.iter().all(|f| crossings(f) == 0), "{m} folds");
    }
    // A few dozen vertices are far below the cap: every count is complete, and says so.
    for m in ["linear", "edges", "wire", "auto"] {
        assert!(frames(&v, m)
            .iter()
            .all(|f| f["self_intersections_complete"] == true));
        assert_eq!(
            v["methods"][m]["frames_with_incomplete_self_intersections"],
            0
        );
    }
    // The keys: no fold at t = 0 and t = 1 for either.
    assert_eq!(crossings(&linear[0]), 0);
    assert_eq!(crossings(&linear[20]), 0);
    // The arm is rigid, so its area is that of its two segments and two half-disc caps (as
    // polygons): linear paths shrink it (the withering arm), the edge tweak keeps it.
    let area0 = edges[0]["area"].as_f64().unwrap();
    let arm_area = 0.7 * (3.0 + 2.6); // the segments; the caps add a little more
    assert!(area0 > arm_area && area0 < arm_area + std::f64::consts::PI * 0.35 * 0.35);
    for f in &edges {
        let area = f["area"].as_f64().unwrap();
        assert!((area - area0).abs() < 1e-6 * area0, "{area} vs {area0}");
    }
    let mid = linear[10]["area"].as_f64().unwrap();
    assert!(mid < 0.5 * area0, "linear mid-frame area {mid} vs {area0}");
    // Angles: intrinsic angles change linearly in t, so none is non-monotonic.
    assert_eq!(
        v["methods"]["edges"]["non_monotonic_angles"].as_u64(),
        Some(0)
    );
    assert!(
        v["methods"]["linear"]["non_monotonic_angles"]
            .as_u64()
            .unwrap()
            > 0
    );
    // Length change: zero at the keys; the tweak changes lengths by a few per cent at most.
    for f in &edges {
        assert!(f["max_length_change"].as_f64().unwrap() < 0.1);
    }
    assert!(linear[10]["max_length_change"].as_f64().unwrap() > 0.3);
}

#[test]
fn report_matches_different_vertex_counts_by_least_work() {
    // The default correspondence (least work) makes keys of different counts compatible.
    let d = tempfile::tempdir().unwrap();
    write_arm(d.path());
    std::fs::write(
        d.path().join("sq.json"),
        "[[0,0],[4,0],[4,1],[2,1.2],[0,1]]",
    )
    .unwrap();
    let o = run(
        d.path(),
        &[
            "report", "a.json", "sq.json", "--frames", "5", "--format", "json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    for m in ["linear", "edges"] {
        let f = frames(&v, m);
        assert_eq!(f.len(), 5);
        assert!(f.iter().all(|x| x["area"].as_f64().is_some()));
    }
}

#[test]
fn report_text_and_svg_are_written() {
    let d = tempfile::tempdir().unwrap();
    write_arm(d.path());
    let o = run(d.path(), &["report", "a.json", "b.json", "--frames", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("linear: "));
    assert!(text.contains("\nedges: 0 frame(s) with self-intersections"));
    let o = run(
        d.path(),
        &[
            "report", "a.json", "b.json", "--format", "svg", "-o", "r.svg",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(d.path().join("r.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(
        svg.matches("<polyline").count(),
        8,
        "two charts, four methods"
    );
}

#[test]
fn report_failures_are_one_line() {
    let d = tempfile::tempdir().unwrap();
    write_arm(d.path());
    let o = run(d.path(), &["report", "a.json", "missing.json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
    assert!(stderr(&o).contains("missing.json"));
    let o = run(d.path(), &["report", "a.json", "b.json", "--frames", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o).lines().count(), 1);
    std::fs::write(d.path().join("tri.json"), "[[0,0],[1,0],[0,1]]").unwrap();
    let o = run(
        d.path(),
        &["report", "a.json", "tri.json", "--correspond", "index"],
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
    assert!(stderr(&o).contains("vertices"), "{}", stderr(&o));
    let o = run(d.path(), &["bench", "--sizes", "0"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn bench_reports_ratios_to_linear() {
    let d = tempfile::tempdir().unwrap();
    let o = run(d.path(), &["bench", "--sizes", "230,501", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["results"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // The timing limb has 6·pieces + 14 vertices: 230 is one, 501 rounds up to 506.
    assert_eq!(rows[0]["n"].as_u64(), Some(230));
    assert_eq!(rows[1]["n"].as_u64(), Some(506));
    for r in rows {
        let lin = r["linear_ns_per_vertex"].as_f64().unwrap();
        let edges = r["edges_ns_per_vertex"].as_f64().unwrap();
        assert!(lin > 0.0 && edges > 0.0);
        assert!((r["edges_ratio"].as_f64().unwrap() - edges / lin).abs() < 1e-9 * edges / lin);
        // Every method at eight placements: the fastest is reported, the slowest beside it;
        // sequences for the edge tweak with both anchors; the default placement too.
        assert_eq!(r["placements"].as_u64(), Some(8));
        for m in [
            "linear",
            "edges",
            "wire",
            "edges_p0",
            "edges_auto",
            "edges_sequence",
            "edges_p0_sequence",
        ] {
            let fastest = r[format!("{m}_ns_per_vertex")].as_f64().unwrap();
            let slowest = r[format!("{m}_slowest_placement_ns_per_vertex")]
                .as_f64()
                .unwrap();
            assert!(
                fastest > 0.0 && slowest >= fastest,
                "{m}: {fastest} {slowest}"
            );
        }
    }
}

#[test]
fn report_counts_crossings_between_contours() {
    // A big square and a small one that moves from outside it to inside: on the way it cuts
    // through the big square's right edge, while neither contour ever crosses itself.
    let d = tempfile::tempdir().unwrap();
    let square = |x: f64, y: f64, s: f64| {
        format!(
            "[[{x},{y}],[{},{y}],[{},{}],[{x},{}]]",
            x + s,
            x + s,
            y + s,
            y + s
        )
    };
    let key = |small_x: f64| {
        format!(
            "{{\"contours\": [{}, {}]}}",
            square(0.0, 0.0, 10.0),
            square(small_x, 4.0, 2.0)
        )
    };
    std::fs::write(d.path().join("out.json"), key(20.0)).unwrap();
    std::fs::write(d.path().join("in.json"), key(4.0)).unwrap();
    let o = run(
        d.path(),
        &[
            "report", "out.json", "in.json", "--frames", "21", "--format", "json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    for m in ["linear", "edges", "wire", "auto"] {
        let f = frames(&v, m);
        let cut: Vec<&Value> = f
            .iter()
            .filter(|f| f["contour_crossings"].as_u64().unwrap() > 0)
            .collect();
        assert!(
            !cut.is_empty(),
            "{m}: the small square should cut the big one"
        );
        // Not at the keys, and never a self-intersection.
        assert_eq!(f[0]["contour_crossings"].as_u64(), Some(0), "{m}");
        assert_eq!(f[20]["contour_crossings"].as_u64(), Some(0), "{m}");
        assert!(f
            .iter()
            .all(|f| f["self_intersections"].as_u64() == Some(0)));
        assert!(f.iter().all(|f| f["first_crossing"].is_null()));
        // A square's edge cuts through a straight edge: two of its edges meet it.
        let first = &cut[0]["first_contour_crossing"];
        assert_eq!(first["contours"], serde_json::json!([0, 1]), "{m}");
        assert_eq!(first["edges"].as_array().map(Vec::len), Some(2));
        assert_eq!(
            v["methods"][m]["frames_with_contour_crossings"].as_u64(),
            Some(cut.len() as u64)
        );
        // Two squares are far below the cap: every count is complete.
        assert!(f.iter().all(|f| f["contour_crossings_complete"] == true));
        assert_eq!(
            v["methods"][m]["frames_with_incomplete_contour_crossings"].as_u64(),
            Some(0)
        );
    }
    // Frames with no crossing name none.
    assert!(frames(&v, "linear")[0]["first_contour_crossing"].is_null());
    let o = run(
        d.path(),
        &["report", "out.json", "in.json", "--frames", "21"],
    );
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with(
            "linear: 0 frame(s) with self-intersections, 3 with contours crossing each other"
        ),
        "{text}"
    );
}
