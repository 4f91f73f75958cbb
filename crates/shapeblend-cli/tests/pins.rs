//! `--pin C:I:J` and `--distance C:I,J` on keys of several contours, through the binary.
//!
//! The keys are real multi-contour shapes: the glyph `B` of Inter (outer contour and two
//! counters) at weights 100 and 900, from the formats crate's test data (licence in
//! `crates/shapeblend-io/tests/data/Inter-COPYRIGHT.txt`). The expected vertices come from
//! reading the same glyphs with the formats crate, independently of the matching.

use std::path::Path;

use serde_json::Value;
use shapeblend_io::{read_input, ReadOptions};

mod common;
use common::{run, stderr, write};

type Pt = (f64, f64);

fn inter() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shapeblend-io/tests/data/Inter.var.ttf")
        .display()
        .to_string()
}

fn light() -> String {
    format!("{}#B@wght=100", inter())
}

fn bold() -> String {
    format!("{}#B@wght=900", inter())
}

/// The contours of a key as the formats crate reads them (the numbering `C` and `I` refer to).
fn contours(spec: &str) -> Vec<Vec<Pt>> {
    read_input(spec, &ReadOptions::default())
        .unwrap_or_else(|e| panic!("{spec}: {e}"))
        .contours
        .iter()
        .map(|c| c.points.iter().map(|p| (p.x, p.y)).collect())
        .collect()
}

/// The frames of a successful `blend` run on standard output: per frame, per contour, points.
fn frames(dir: &Path, args: &[&str]) -> Vec<Vec<Vec<Pt>>> {
    let o = run(dir, args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    // No vertex was dropped as a repeat, so the reader's numbering is the command's.
    assert!(!stderr(&o).contains("dropped"), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            f["contours"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| {
                    c.as_array()
                        .unwrap()
                        .iter()
                        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                        .collect()
                })
                .collect()
        })
        .collect()
}

fn dist(p: Pt, q: Pt) -> f64 {
    (p.0 - q.0).hypot(p.1 - q.1)
}

/// Close enough for a key reproduced by the blend at t = 0 or 1 (glyph units are ~1000).
const EPS: f64 = 1e-6;

/// The output contour that holds every vertex of `key` (a blend at t = 0 or 1 reproduces the
/// key's contours, with inserted points between its vertices).
fn holding(frame: &[Vec<Pt>], key: &[Pt]) -> usize {
    let found: Vec<usize> = (0..frame.len())
        .filter(|&o| {
            key.iter()
                .all(|&v| frame[o].iter().any(|&p| dist(p, v) < EPS))
        })
        .collect();
    assert_eq!(found.len(), 1, "the key contour is in one output contour");
    found[0]
}

/// Where vertex `v` is in output contour `c` (exactly one point there).
fn position(c: &[Pt], v: Pt) -> usize {
    let at: Vec<usize> = (0..c.len()).filter(|&k| dist(c[k], v) < EPS).collect();
    assert_eq!(at.len(), 1, "{v:?} once in the contour");
    at[0]
}

/// For key contour `c` of the first key: the output contour it becomes, and the contour of the
/// second key it travels to (both found from the in-betweens at t = 0 and t = 1).
fn partner(f: &[Vec<Vec<Pt>>], ka: &[Vec<Pt>], kb: &[Vec<Pt>], c: usize) -> (usize, usize) {
    let o = holding(&f[0], &ka[c]);
    let pb: Vec<usize> = (0..kb.len())
        .filter(|&j| {
            kb[j]
                .iter()
                .all(|&v| f[1][o].iter().any(|&p| dist(p, v) < EPS))
        })
        .collect();
    assert_eq!(
        pb.len(),
        1,
        "contour {c} travels to one contour of the second key"
    );
    (o, pb[0])
}

#[test]
fn pinned_vertices_of_two_contours_travel_to_their_partners() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (light(), bold());
    let (ka, kb) = (contours(&a), contours(&b));
    assert_eq!(
        (ka.len(), kb.len()),
        (3, 3),
        "B has an outer contour and two counters"
    );
    let plain = frames(d.path(), &["blend", &a, &b, "--t", "0", "--t", "1"]);
    // For each counter: a vertex, and a vertex of its partner that it does not travel to
    // without a pin (five vertices on from where it goes).
    let mut pins = Vec::new();
    for c in [1, 2] {
        let (o, j) = partner(&plain, &ka, &kb, c);
        let i = 3;
        let k = position(&plain[0][o], ka[c][i]);
        let natural = (0..kb[j].len())
            .find(|&v| dist(plain[1][o][k], kb[j][v]) < EPS)
            .unwrap_or(0);
        let target = (natural + 5) % kb[j].len();
        assert!(dist(plain[1][o][k], kb[j][target]) > 1.0);
        pins.push((c, i, j, target));
    }
    let specs: Vec<String> = pins
        .iter()
        .map(|(c, i, _, t)| format!("{c}:{i}:{t}"))
        .collect();
    let mut args = vec!["blend", a.as_str(), b.as_str(), "--t", "0", "--t", "1"];
    for s in &specs {
        args.extend(["--pin", s.as_str()]);
    }
    let pinned = frames(d.path(), &args);
    for &(c, i, j, target) in &pins {
        let (o, pj) = partner(&pinned, &ka, &kb, c);
        assert_eq!(pj, j, "the pin does not change the pairing");
        let k = position(&pinned[0][o], ka[c][i]);
        assert!(
            dist(pinned[1][o][k], kb[j][target]) < EPS,
            "vertex {i} of contour {c} travels to vertex {target} of its partner"
        );
    }
}

#[test]
fn pins_on_several_contours_refuse_what_cannot_be() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (light(), bold());
    let far = format!("1:0:{}", contours(&b)[1].len() + contours(&b)[2].len());
    for (pin, code, needles) in [
        (
            "3:5",
            2,
            vec!["--pin 3:5", "--pin C:3:5", "3 and 3 contours"],
        ),
        (
            "7:0:0",
            1,
            vec!["--pin 7:0:0", "contour 7 does not exist", "3 contour(s)"],
        ),
        (
            far.as_str(),
            1,
            vec!["contour 1 of the first key / contour ", "out of range"],
        ),
    ] {
        let o = run(d.path(), &["blend", &a, &b, "--pin", pin]);
        assert_eq!(o.status.code(), Some(code), "{pin}: {}", stderr(&o));
        let e = stderr(&o);
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
        assert!(o.stdout.is_empty());
        for n in needles {
            assert!(e.contains(n), "{pin}: {n:?} not in {e}");
        }
    }
}

/// Two squares against one: the small square has no partner.
const TWO: &str = "{\"contours\": [[[0,0],[4,0],[4,4],[0,4]], [[10,0],[11,0],[11,1],[10,1]]]}";
const ONE: &str = "{\"contours\": [[[0,0],[4,0],[4,4],[0,4]]]}";
/// The squares of `TWO` in the other order: the small one is contour 1 here.
const TWO_SWAPPED: &str =
    "{\"contours\": [[[10,0],[11,0],[11,1],[10,1]], [[0,0],[4,0],[4,4],[0,4]]]}";

#[test]
fn a_pinned_contour_without_a_partner_is_refused() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "two.json", TWO);
    write(d.path(), "one.json", ONE);
    let o = run(
        d.path(),
        &["blend", "two.json", "one.json", "--pin", "1:0:0"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("pin 1:0:0: contour 1 of the first key has no partner"),
        "{e}"
    );
    // The contour that has one can be pinned.
    let o = run(
        d.path(),
        &["blend", "two.json", "one.json", "--pin", "0:0:2"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn pair_errors_name_each_keys_contour() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "two.json", TWO);
    write(d.path(), "swapped.json", TWO_SWAPPED);
    // The small square is contour 1 of the first key and contour 0 of the second.
    let o = run(
        d.path(),
        &["blend", "two.json", "swapped.json", "--pin", "1:0:9"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains(
            "contour 1 of the first key / contour 0 of the second key: pin 0:9 is out of range (the second key has 4 vertices)"
        ),
        "{e}"
    );
}

#[test]
fn a_distance_on_one_contour_holds_there_and_nowhere_else() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (light(), bold());
    let (ka, kb) = (contours(&a), contours(&b));
    let ts = ["--t", "0", "--t", "1", "--t", "0.5"];
    let mut args = vec!["blend", a.as_str(), b.as_str()];
    args.extend(ts);
    let plain = frames(d.path(), &args);
    let (o, _) = partner(&plain, &ka, &kb, 1);
    let (i, j) = (0, plain[0][o].len() / 2);
    let flag = format!("1:{i},{j}");
    args.extend(["--distance", flag.as_str()]);
    let kept = frames(d.path(), &args);
    let (p0, p1, mid) = (&kept[0][o], &kept[1][o], &kept[2][o]);
    let want = 0.5 * dist(p0[i], p0[j]) + 0.5 * dist(p1[i], p1[j]);
    assert!(
        (dist(mid[i], mid[j]) - want).abs() < 1e-6 * want,
        "{} against {want}",
        dist(mid[i], mid[j])
    );
    // Without the flag the distance is not the interpolated one, so the flag did something.
    let free = &plain[2][o];
    assert!((dist(free[i], free[j]) - want).abs() > 1e-6 * want);
    // The other contours are blended exactly as without it.
    for k in (0..kept[2].len()).filter(|&k| k != o) {
        assert_eq!(kept[2][k], plain[2][k], "contour {k}");
    }
}

#[test]
fn distances_on_several_contours_refuse_what_cannot_be() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "two.json", TWO);
    write(d.path(), "one.json", ONE);
    for (flag, needle) in [
        ("5:0,1", "--distance 5:0,1: contour 5 does not exist"),
        (
            "0:0,9",
            "vertex 9 does not exist: contour 0 of two.json has 4 vertices",
        ),
        ("1:0,2", "contour 1 of two.json has no partner in one.json"),
        ("0:2,2", "two different vertices"),
        ("0,9", "I,J applies to every matched closed contour"),
    ] {
        let o = run(
            d.path(),
            &["blend", "two.json", "one.json", "--distance", flag],
        );
        assert_eq!(o.status.code(), Some(2), "{flag}: {}", stderr(&o));
        let e = stderr(&o);
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
        assert!(e.contains(needle), "{flag}: {e}");
    }
    // `I,J` keeps its meaning: every matched closed contour (here the one pair).
    let o = run(
        d.path(),
        &[
            "blend",
            "two.json",
            "one.json",
            "--distance",
            "0,2",
            "--t",
            "0.5",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    // `report` refuses them alike.
    let o = run(
        d.path(),
        &["report", "two.json", "one.json", "--distance", "5:0,1"],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("contour 5 does not exist"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn report_measures_a_distance_on_one_contour() {
    // The wire and auto keep the distance on that contour (their measures change), the edge
    // tweak alone does not take it (its measures stay), as `report` documents.
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (light(), bold());
    let ts = ["--t", "0", "--t", "1"];
    let plain = frames(
        d.path(),
        &[&["blend", a.as_str(), b.as_str()][..], &ts].concat(),
    );
    let (ka, kb) = (contours(&a), contours(&b));
    let (o, _) = partner(&plain, &ka, &kb, 1);
    let flag = format!("1:0,{}", plain[0][o].len() / 2);
    let report = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "report",
            a.as_str(),
            b.as_str(),
            "--format",
            "json",
            "--frames",
            "5",
        ];
        args.extend(extra);
        let out = run(d.path(), &args);
        assert!(out.status.success(), "{}", stderr(&out));
        serde_json::from_slice(&out.stdout).expect("JSON")
    };
    let (without, with) = (report(&[]), report(&["--distance", flag.as_str()]));
    let frames_of = |r: &serde_json::Value, m: &str| r["methods"][m]["frames"].clone();
    assert_eq!(frames_of(&without, "edges"), frames_of(&with, "edges"));
    assert_ne!(frames_of(&without, "wire"), frames_of(&with, "wire"));
}
