//! The catalogue of hostile inputs (`docs/errors.md`): one test per row, named as in the
//! table's first column. Each runs the binary in a fresh temporary folder and checks the exit
//! code, the exact line on standard error, that standard output stays empty on failure, that
//! nothing panicked, and that a failing run leaves the folder as it was.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SQUARE: &str = "[[0,0],[2,0],[2,2],[0,2]]";
const TRIANGLE: &str = "[[0,0],[4,0],[0,3]]";
const SVG_HEAD: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">"#;

fn inter() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shapeblend-io/tests/data/Inter.var.ttf")
}

/// A temporary folder to run in.
struct Dir(tempfile::TempDir);

impl Dir {
    fn new() -> Dir {
        Dir(tempfile::tempdir().expect("a temporary folder"))
    }

    fn path(&self) -> &Path {
        self.0.path()
    }

    fn file(&self, name: &str, contents: impl AsRef<[u8]>) -> &Dir {
        std::fs::write(self.path().join(name), contents).expect("write a test file");
        self
    }

    fn svg(&self, name: &str, body: &str) -> &Dir {
        self.file(name, format!("{SVG_HEAD}{body}</svg>"))
    }

    fn run(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_shapeblend"))
            .current_dir(self.path())
            .env("RUST_BACKTRACE", "1")
            .args(args)
            .output()
            .expect("spawn shapeblend")
    }

    /// Every file under the folder with its contents (to see that nothing changed).
    fn snapshot(&self) -> BTreeMap<PathBuf, Vec<u8>> {
        fn walk(dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
            for e in std::fs::read_dir(dir).expect("list the folder").flatten() {
                let p = e.path();
                if p.is_dir() {
                    out.insert(p.clone(), Vec::new());
                    walk(&p, out);
                } else {
                    out.insert(p.clone(), std::fs::read(&p).unwrap_or_default());
                }
            }
        }
        let mut out = BTreeMap::new();
        walk(self.path(), &mut out);
        out
    }

    /// The run fails with `code` and exactly the line `shapeblend: {line}`, prints nothing on
    /// standard output, and changes no file.
    fn refuses(&self, args: &[&str], code: i32, line: &str) {
        let e = self.refuses_with(args, code);
        assert_eq!(e, format!("shapeblend: {line}\n"), "{args:?}");
    }

    /// As [`Dir::refuses`] for messages that quote the operating system: the one line starts
    /// with `shapeblend: {start}`.
    fn refuses_starting(&self, args: &[&str], code: i32, start: &str) {
        let e = self.refuses_with(args, code);
        assert!(
            e.starts_with(&format!("shapeblend: {start}")),
            "{args:?}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{args:?}: not one line: {e}");
    }

    fn refuses_with(&self, args: &[&str], code: i32) -> String {
        let before = self.snapshot();
        let o = self.run(args);
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(code), "{args:?}: {e}");
        assert!(o.stdout.is_empty(), "{args:?} printed on standard output");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        assert_eq!(self.snapshot(), before, "{args:?} changed the folder");
        e
    }

    /// The run succeeds; returns standard error.
    fn succeeds(&self, args: &[&str]) -> String {
        let o = self.run(args);
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{args:?}: {e}");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        e
    }
}

// ---- files ------------------------------------------------------------------------------

#[test]
fn empty_file() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file("empty.json", "");
    d.refuses(
        &["blend", "a.json", "empty.json"],
        1,
        "empty.json: the file is empty",
    );
}

#[test]
fn truncated_json() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("cut.json", "[[0,0],[2,0],[2,");
    d.refuses(
        &["blend", "a.json", "cut.json"],
        1,
        "cut.json: bad JSON: EOF while parsing a value at line 1 column 16",
    );
}

#[test]
fn truncated_svg() {
    let d = Dir::new();
    d.svg("a.svg", "<rect width='4' height='4'/>")
        .file("cut.svg", format!("{SVG_HEAD}<rect width='4'"));
    d.refuses(
        &["blend", "a.svg", "cut.svg"],
        1,
        "cut.svg: broken SVG: SVG data parsing failed cause the root node was opened but never closed",
    );
}

#[test]
fn truncated_font() {
    let d = Dir::new();
    let font = std::fs::read(inter()).expect("Inter");
    d.file("cut.ttf", &font[..1000]);
    d.refuses(
        &["blend", "cut.ttf#A", "cut.ttf#A"],
        1,
        "cut.ttf#A: not a usable font: it has no character map (cmap table); is the file truncated?",
    );
}

/// Bytes that are no format at all (and not UTF-8).
fn garbage() -> Vec<u8> {
    (0..3000u32).map(|i| (i * 37 % 251) as u8 | 0x80).collect()
}

#[test]
fn binary_garbage_json() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file("junk.json", garbage());
    d.refuses(
        &["blend", "a.json", "junk.json"],
        1,
        "junk.json: cannot read the file: stream did not contain valid UTF-8",
    );
}

#[test]
fn binary_garbage_svg() {
    let d = Dir::new();
    d.svg("a.svg", "<rect width='4' height='4'/>")
        .file("junk.svg", garbage());
    d.refuses(
        &["blend", "a.svg", "junk.svg"],
        1,
        "junk.svg: broken SVG: provided data has not an UTF-8 encoding",
    );
}

#[test]
fn binary_garbage_font() {
    let d = Dir::new();
    d.file("junk.ttf", garbage());
    d.refuses(
        &["blend", "junk.ttf#A", "junk.ttf#A"],
        1,
        "junk.ttf#A: not a usable font: unknown magic",
    );
}

#[test]
fn missing_file() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "nowhere.json"],
        1,
        "nowhere.json: no such file",
    );
}

#[test]
fn folder_as_input() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    std::fs::create_dir(d.path().join("keys.json")).expect("mkdir");
    d.refuses(
        &["blend", "a.json", "keys.json"],
        1,
        "keys.json: is a folder, not a file",
    );
}

fn running_as_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .map(|s| {
            s.lines()
                .any(|l| l.starts_with("Uid:") && l.split_whitespace().nth(2) == Some("0"))
        })
        .unwrap_or(false)
}

#[cfg(unix)]
#[test]
fn unreadable_file() {
    use std::os::unix::fs::PermissionsExt;
    let d = Dir::new();
    d.file("a.json", SQUARE).file("locked.json", SQUARE);
    let locked = d.path().join("locked.json");
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o000)).expect("chmod");
    if running_as_root() {
        // Permissions do not bind root: the file reads. Say so, and check that it does.
        eprintln!("unreadable_file: running as root, so mode 000 does not stop reading; checking that the run succeeds instead");
        d.succeeds(&["blend", "a.json", "locked.json", "--t", "0.5"]);
    } else {
        d.refuses_starting(
            &["blend", "a.json", "locked.json"],
            1,
            "locked.json: cannot read the file: Permission denied",
        );
    }
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o644)).expect("chmod");
}

#[test]
fn unknown_input_format() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file("b.txt", SQUARE);
    d.refuses(
        &["blend", "a.json", "b.txt"],
        1,
        "b.txt: unknown format: \"txt\" is not a known input; use .svg, .svgz, .ttf, .otf, .ttc or .json",
    );
}

// ---- geometry ---------------------------------------------------------------------------

#[test]
fn too_few_vertices() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file("two.json", "[[0,0],[1,0]]");
    d.refuses(
        &["blend", "a.json", "two.json"],
        1,
        "two.json: contour 0 has 2 vertices; a ring needs at least 3",
    );
}

#[test]
fn non_finite_number() {
    let d = Dir::new();
    d.file("a.json", TRIANGLE)
        .file("inf.json", "[[0,0],[1e999,0],[0,3]]");
    d.refuses(
        &["blend", "a.json", "inf.json"],
        1,
        "inf.json: bad JSON: number out of range at line 1 column 13",
    );
}

#[test]
fn overflowing_coordinates() {
    let d = Dir::new();
    d.file("a.json", TRIANGLE)
        .file("huge.json", "[[0,0],[1e300,0],[0,1e300]]");
    d.refuses(
        &["blend", "a.json", "huge.json"],
        1,
        "huge.json: contour 0, vertex 0: coordinates are too large (lengths overflow); scale the shape down",
    );
}

#[test]
fn underflowing_coordinates() {
    let d = Dir::new();
    d.file("a.json", TRIANGLE)
        .file("tiny.json", "[[0,0],[4e-320,0],[0,3e-320]]");
    d.refuses(
        &["blend", "a.json", "tiny.json"],
        1,
        "tiny.json: contour 0: edge from vertex 0 to vertex 1 has zero length",
    );
}

#[test]
fn all_points_equal() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("dot.json", "[[1,1],[1,1],[1,1],[1,1]]");
    d.refuses(
        &["blend", "a.json", "dot.json"],
        1,
        "dot.json: contour 0: all 4 vertices are the same point; a ring needs at least 3 distinct vertices",
    );
}

#[test]
fn too_few_distinct_vertices() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("pair.json", "[[0,0],[0,0],[1,1],[1,1]]");
    d.refuses(
        &["blend", "a.json", "pair.json"],
        1,
        "pair.json: contour 0 has 2 distinct vertices (2 repeated); a ring needs at least 3",
    );
}

#[test]
fn repeated_vertices_dropped() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("dup.json", "[[0,0],[2,0],[2,0],[2,2],[0,2],[0,0]]");
    let e = d.succeeds(&["blend", "a.json", "dup.json", "--t", "1"]);
    assert_eq!(
        e,
        "shapeblend: warning: dup.json: contour 0: dropped 2 repeated vertex(es)\n"
    );
}

#[test]
fn collinear_ring() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("line.json", "[[0,0],[1,1],[2,2],[3,3]]");
    d.refuses(
        &["blend", "a.json", "line.json"],
        1,
        "line.json: contour 0: all vertices are collinear; a ring must enclose an area",
    );
}

/// A real icon with one zero-width sliver (the kind drawing tools leave, `… l0 .6z`) is read
/// without it, with one warning naming it; JSON, taken exactly as given, still refuses a flat
/// ring (`collinear_ring`).
#[test]
fn sliver_subpath_in_an_svg() {
    let d = Dir::new();
    d.svg("a.svg", "<path d=\"M10 10h60v60h-60z\"/>").svg(
        "b.svg",
        "<path id=\"icon\" d=\"M20 20h60v60h-60z M51.2 7.23c0-.1 0-.2 0-.3l0 .6z\"/>",
    );
    let e = d.succeeds(&["blend", "a.svg", "b.svg", "--t", "1", "-o", "out.json"]);
    assert_eq!(
        e,
        "shapeblend: warning: b.svg: left out 1 filled subpath with no area, which draw nothing: \
         path \"icon\" subpath 2 at (51.2, 7.23)\n"
    );
    let out = std::fs::read_to_string(d.path().join("out.json")).expect("the frames");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["frames"][0]["contours"].as_array().map(Vec::len), Some(1));
}

#[test]
fn self_intersecting_key() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("bow.json", "[[0,0],[2,2],[2,0],[0,2]]");
    let o = d.run(&["blend", "a.json", "bow.json", "--frames", "3"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    let mut lines = e.lines();
    assert_eq!(
        lines.next(),
        Some("shapeblend: warning: bow.json: contour 0 crosses itself (edge 0–1 meets edge 2–3; 1 such pair(s)); blending anyway, but the in-betweens may cross too; --resolve-crossings splits it as its fill rule fills it")
    );
    // A key of zero area: the in-between's guards may speak too, once each, about contour 0.
    for l in lines {
        assert!(
            l.starts_with("shapeblend: warning: contour 0: the in-between at t = 0.500 "),
            "{l}"
        );
    }
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON frames");
    assert_eq!(v["frames"].as_array().map(Vec::len), Some(3));
}

/// The bow tie with `--resolve-crossings`: its two triangles, as the nonzero rule fills it, one
/// note, and the square blends into both (the second grows from a point).
#[test]
fn self_intersecting_key_resolved() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("bow.json", "[[0,0],[2,2],[2,0],[0,2]]");
    let e = d.succeeds(&[
        "blend",
        "a.json",
        "bow.json",
        "--t",
        "1",
        "-o",
        "out.json",
        "--resolve-crossings",
    ]);
    assert!(
        e.starts_with("shapeblend: note: bow.json: contour 0 crossed itself; resolved by the fill rule, as a renderer fills it: 1 contour(s) of 1 shape(s) became 2 simple contour(s) (--keep-crossings blends them as drawn)\n"),
        "{e}"
    );
    let out = std::fs::read_to_string(d.path().join("out.json")).expect("the frames");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["frames"][0]["contours"].as_array().map(Vec::len), Some(2));
}

/// `--ease` times frames; explicit `--t` values are the blend parameters themselves.
#[test]
fn ease_with_explicit_t() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--t", "0.5", "--ease", "ease"],
        2,
        "--ease times --frames or --duration; --t gives the blend parameters themselves",
    );
}

/// Two keys have one segment between them: one easing.
#[test]
fn ease_list_longer_than_the_segments() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &[
            "blend",
            "a.json",
            "a.json",
            "--ease",
            "ease, cubic-bezier(0, 0, 1, 1)",
        ],
        2,
        "--ease gives 2 easings, but two keys have one segment between them",
    );
}

/// A Bézier whose x would run backwards is not a timing function (CSS refuses it too).
#[test]
fn easing_out_of_its_domain() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &[
            "blend",
            "a.json",
            "a.json",
            "--ease",
            "cubic-bezier(1.5, 0, 0, 1)",
        ],
        2,
        "--ease: easing \"cubic-bezier(1.5, 0, 0, 1)\": x1 and x2 must be between 0 and 1",
    );
}

/// `--duration` fixes the frame count as `--frames` does: not both.
#[test]
fn duration_and_frames() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &[
            "blend",
            "a.json",
            "a.json",
            "--frames",
            "3",
            "--duration",
            "1",
        ],
        2,
        "give either --frames or --duration, not both",
    );
}

/// `--resolve-crossings` at the ends of the f64 range: bow ties of size 1e±150 are split
/// (the overlay runs on a unit-sized copy); at 1e300, whose lengths overflow, and 1e-300,
/// whose lengths underflow, the key is refused as without the option (before, the overlay
/// panicked or never returned).
#[test]
fn resolve_crossings_at_extreme_scales() {
    let d = Dir::new();
    for (name, s) in [("big", "1e150"), ("small", "1e-150")] {
        d.file(
            &format!("{name}.json"),
            format!("[[0,0],[{s},{s}],[{s},0],[0,{s}]]"),
        );
        d.succeeds(&[
            "blend",
            &format!("{name}.json"),
            &format!("{name}.json"),
            "--t",
            "0.5",
            "-o",
            &format!("{name}-out.json"),
            "--resolve-crossings",
        ]);
        let out = std::fs::read_to_string(d.path().join(format!("{name}-out.json"))).unwrap();
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(
            v["frames"][0]["contours"].as_array().map(Vec::len),
            Some(2),
            "{name}"
        );
    }
    d.file("huge.json", "[[0,0],[1e300,1e300],[1e300,0],[0,1e300]]")
        .file("tiny.json", "[[0,0],[1e-300,1e-300],[1e-300,0],[0,1e-300]]");
    d.refuses(
        &["blend", "huge.json", "huge.json", "--resolve-crossings"],
        1,
        "huge.json: contour 0, vertex 0: coordinates are too large (lengths overflow); scale the shape down",
    );
    d.refuses(
        &["blend", "tiny.json", "tiny.json", "--resolve-crossings"],
        1,
        "tiny.json: contour 0: edge from vertex 0 to vertex 1 has zero length",
    );
}

#[test]
fn opposite_orientation() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("cw.json", "[[0,0],[0,2],[2,2],[2,0]]");
    d.refuses(
        &["blend", "a.json", "cw.json", "--correspond", "index"],
        1,
        "a.json, cw.json: contour 0: the keys have opposite orientation (signed areas 4.000000e0 and -4.000000e0); reverse one of them",
    );
}

#[test]
fn vertex_count_mismatch() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("five.json", "[[0,0],[2,0],[3,1],[2,2],[0,2]]");
    d.refuses(
        &["blend", "a.json", "five.json", "--correspond", "index"],
        1,
        "a.json, five.json: contour 0: the keys have 4 and 5 vertices; --correspond index needs equal counts",
    );
}

#[test]
fn contour_count_mismatch() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file(
        "two.json",
        format!("{{\"contours\": [{SQUARE}, [[5,5],[6,5],[6,6]]]}}"),
    );
    d.refuses(
        &["blend", "a.json", "two.json", "--correspond", "index"],
        1,
        "a.json, two.json: the keys have 1 and 2 contours; --correspond index needs equal counts",
    );
}

#[test]
fn closed_open_mismatch() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file(
        "open.json",
        format!("{{\"contours\": [{SQUARE}], \"closed\": [false]}}"),
    );
    d.refuses(
        &["blend", "a.json", "open.json", "--correspond", "index"],
        1,
        "a.json, open.json: contour 0 is closed in one key and open in the other",
    );
}

// ---- JSON structure ---------------------------------------------------------------------

#[test]
fn string_for_number() {
    let d = Dir::new();
    d.file("a.json", TRIANGLE)
        .file("s.json", "[[0,0],[4,0],[0,\"3\"]]");
    d.refuses(
        &["blend", "a.json", "s.json"],
        1,
        "s.json: bad JSON: contour 0, vertex 2: y is a string, expected a number",
    );
}

#[test]
fn deeply_nested_json() {
    let d = Dir::new();
    d.file("a.json", SQUARE).file(
        "deep.json",
        format!("{}{}", "[".repeat(100_000), "]".repeat(100_000)),
    );
    d.refuses(
        &["blend", "a.json", "deep.json"],
        1,
        "deep.json: bad JSON: recursion limit exceeded at line 1 column 128",
    );
}

#[test]
fn wrong_json_shape() {
    let d = Dir::new();
    d.file("a.json", SQUARE)
        .file("p3.json", "[[0,0],[4,0,1],[0,3]]");
    d.refuses(
        &["blend", "a.json", "p3.json"],
        1,
        "p3.json: bad JSON: contour 0, vertex 1 has 3 numbers, expected 2 ([x, y])",
    );
}

// ---- SVG --------------------------------------------------------------------------------

#[test]
fn svg_without_shapes() {
    let d = Dir::new();
    d.svg("a.svg", "<rect width='4' height='4'/>")
        .svg("none.svg", "<g><text>hi</text></g>");
    d.refuses(
        &["blend", "a.svg", "none.svg"],
        1,
        "none.svg: no shapes: no visible filled or stroked path with at least 2 distinct points",
    );
}

#[test]
fn svg_malformed_xml() {
    let d = Dir::new();
    d.svg("a.svg", "<rect width='4' height='4'/>")
        .svg("bad.svg", "<g><rect width='4' height='4'/></path>");
    d.refuses_starting(
        &["blend", "a.svg", "bad.svg"],
        1,
        "bad.svg: broken SVG: SVG data parsing failed cause ",
    );
}

#[test]
fn svg_entity_bomb() {
    let mut entities =
        String::from("<!ENTITY a \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\">\n");
    for (prev, next) in "abcdefghi".chars().zip("bcdefghij".chars()) {
        let refs = format!("&{prev};").repeat(10);
        entities.push_str(&format!("<!ENTITY {next} \"{refs}\">\n"));
    }
    let bomb = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n{entities}]>\n{SVG_HEAD}<title>&j;</title><rect width=\"4\" height=\"4\"/></svg>"
    );
    let d = Dir::new();
    d.svg("a.svg", "<rect width='4' height='4'/>")
        .file("bomb.svg", bomb);
    let start = std::time::Instant::now();
    d.refuses_starting(
        &["blend", "a.svg", "bomb.svg"],
        1,
        "bomb.svg: broken SVG: SVG data parsing failed cause a possible entity reference loop is detected",
    );
    assert!(start.elapsed().as_secs() < 20, "{:?}", start.elapsed());
}

#[test]
fn svg_garbage_path_data() {
    let d = Dir::new();
    d.svg("a.svg", "<path d='M1 1 L5 1 L5 4 Z'/>")
        .svg("junk.svg", "<path d='zz M L 1 x 7'/>")
        .svg("tail.svg", "<path d='M1 1 L6 1 L6 5 Z L x y q'/>");
    d.refuses(
        &["blend", "a.svg", "junk.svg"],
        1,
        "junk.svg: no shapes: no visible filled or stroked path with at least 2 distinct points",
    );
    // Path data is read up to its first error, as SVG says: the triangle before it stays.
    d.succeeds(&["blend", "a.svg", "tail.svg", "--t", "0.5"]);
}

#[test]
fn svg_absurd_scale() {
    let d = Dir::new();
    d.svg("a.svg", "<path d='M1 1 L5 1 L5 4 Z'/>").svg(
        "big.svg",
        "<path d='M1 1 L5 1 L5 4 Z' transform='scale(1e300)'/>",
    );
    d.refuses(
        &["blend", "a.svg", "big.svg"],
        1,
        "big.svg: no shapes: no visible filled or stroked path with at least 2 distinct points",
    );
}

#[test]
fn svg_nan_matrix() {
    let d = Dir::new();
    d.svg("a.svg", "<path d='M1 1 L5 1 L5 4 Z'/>").svg(
        "nan.svg",
        "<path d='M1 1 L5 1 L5 4 Z' transform='matrix(NaN 0 0 1 0 0)'/>",
    );
    // An unparsable transform is ignored (SVG's rule for a bad attribute): the path as is.
    let o = d.run(&["blend", "a.svg", "nan.svg", "--t", "1"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON frames");
    assert_eq!(
        v["frames"][0]["contours"][0].as_array().map(Vec::len),
        Some(3)
    );
}

#[test]
fn svg_huge_coordinates() {
    let d = Dir::new();
    d.svg("a.svg", "<path d='M1 1 L5 1 L5 4 Z'/>")
        .svg("far.svg", "<path d='M1 1 C 1e22 0 5 5 5 1 L5 4 Z'/>");
    d.refuses(
        &["blend", "a.svg", "far.svg"],
        1,
        "far.svg: path #0 (in document order): it would flatten to more than 4000000 points at tolerance 1.414e-2; its coordinates are huge for the view box (or raise --tolerance)",
    );
}

#[test]
fn svg_absurd_arc() {
    let d = Dir::new();
    d.svg("a.svg", "<path d='M1 1 L5 1 L5 4 Z'/>")
        .svg("arc.svg", "<path d='M1 1 A 2 2 0 1 0 4e30 5 Z'/>");
    d.refuses(
        &["blend", "a.svg", "arc.svg"],
        1,
        "arc.svg: an arc in the path data would become more than 4096 curve pieces (an arc radius or end point of absurd size?)",
    );
}

#[test]
fn svg_missing_id() {
    let d = Dir::new();
    d.svg("a.svg", "<path id='p' d='M1 1 L5 1 L5 4 Z'/>");
    d.refuses(
        &["blend", "a.svg#p", "a.svg#q"],
        1,
        "a.svg#q: no element with id \"q\"",
    );
}

// ---- size caps --------------------------------------------------------------------------

#[test]
fn file_too_large() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    let f = std::fs::File::create(d.path().join("big.json")).expect("create");
    // Sparse: 65 MiB on paper, nothing on disk.
    f.set_len(65 << 20).expect("set_len");
    drop(f);
    d.refuses(
        &["blend", "a.json", "big.json"],
        1,
        "big.json: the file is larger than 64 MiB",
    );
}

#[test]
fn too_many_vertices() {
    let d = Dir::new();
    d.svg("c.svg", "<circle cx='5' cy='5' r='4'/>");
    // A circle of radius 4 at tolerance 2.5e-12 flattens to about 3 million points.
    d.refuses(
        &["blend", "c.svg", "c.svg", "--tolerance", "2.5e-12"],
        1,
        "c.svg: 2971112 vertices is more than the limit of 2000000; simplify the input or raise --tolerance",
    );
}

#[test]
fn too_many_vertices_to_match() {
    let d = Dir::new();
    let ring: Vec<String> = (0..100_001)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 100_001.0;
            format!("[{},{}]", 100.0 * a.cos(), 100.0 * a.sin())
        })
        .collect();
    d.file("big.json", format!("[{}]", ring.join(",")));
    d.refuses(
        &["blend", "big.json", "big.json", "--t", "0.5"],
        2,
        "big.json: contour 0 has 100001 vertices, more than least-work matching takes (100000); add --simplify TOL or use --correspond index",
    );
}

#[test]
fn too_many_output_pixels() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--frames", "100", "--size", "16384", "-o", "x.gif"],
        2,
        "100 frame(s) of 16384×16384 pixels is more than the limit of 4e9 pixels; ask for fewer frames or a smaller --size",
    );
}

#[test]
fn too_many_output_points() {
    let d = Dir::new();
    d.svg("c.svg", "<circle cx='5' cy='5' r='4'/>");
    let e = d.refuses_with(
        &[
            "blend",
            "c.svg",
            "c.svg",
            "--frames",
            "100000",
            "--tolerance",
            "0.001",
        ],
        2,
    );
    assert!(
        e.starts_with("shapeblend: 100000 frame(s) of ")
            && e.ends_with("points, more than the limit of 4000000; ask for fewer frames\n"),
        "{e}"
    );
}

// ---- options ----------------------------------------------------------------------------

#[test]
fn t_outside_unit_interval() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--t", "1.5"],
        2,
        "--t 1.5 is outside [0, 1]; add --extrapolate to allow it",
    );
    d.succeeds(&["blend", "a.json", "a.json", "--t", "1.5", "--extrapolate"]);
}

#[test]
fn t_too_far_extrapolated() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--t", "1e9", "--extrapolate"],
        2,
        "--t 1000000000 is too far outside [0, 1] (at most 100 beyond)",
    );
}

#[test]
fn t_not_finite() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--t", "NaN"],
        2,
        "--t NaN is not a finite number",
    );
}

#[test]
fn zero_frames() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--frames", "0"],
        2,
        "--frames must be between 1 and 100000, got 0",
    );
}

#[test]
fn too_many_frames() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--frames", "100001"],
        2,
        "--frames must be between 1 and 100000, got 100001",
    );
}

#[test]
fn anchor_vertex_missing() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--anchor", "vertex:9"],
        2,
        "a.json, a.json: contour 0: anchor vertex 9 does not exist (the ring has 4 vertices)",
    );
}

#[test]
fn angle_line_edge_missing() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--angle-line", "edge:4"],
        2,
        "a.json, a.json: contour 0: angle-line edge 4 does not exist (the ring has 4 vertices)",
    );
}

#[test]
fn size_zero() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--size", "0", "-o", "a.png"],
        2,
        "--size must be between 1 and 16384 pixels",
    );
}

#[test]
fn fps_negative() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--fps", "-1", "-o", "a.gif"],
        2,
        "--fps must be a number in (0, 1000]",
    );
}

#[test]
fn bad_background() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &[
            "blend",
            "a.json",
            "a.json",
            "--background",
            "plaid",
            "-o",
            "a.svg",
        ],
        2,
        "--background: \"plaid\" is not a colour (try #ffffff, white or none)",
    );
}

#[test]
fn bad_tolerance() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "--tolerance", "-1"],
        2,
        "--tolerance must be a positive number",
    );
}

#[test]
fn unparsable_option() {
    // The argument parser's own errors (clap): a few lines of usage, exit 2, nothing run.
    let d = Dir::new();
    d.file("a.json", SQUARE);
    let e = d.refuses_with(&["blend", "a.json", "a.json", "--anchor", "elbow"], 2);
    assert!(
        e.starts_with("error: invalid value 'elbow' for '--anchor <ANCHOR>': unknown anchor 'elbow'; use auto, vertex:K, centroid or mean"),
        "{e}"
    );
}

// ---- pins and distances on contours -------------------------------------------------------

/// A square of side 4 and, apart from it, a small square: two contours.
const TWO_SQUARES: &str =
    r#"{"contours": [[[0,0],[4,0],[4,4],[0,4]], [[10,0],[11,0],[11,1],[10,1]]]}"#;
/// The squares of [`TWO_SQUARES`] the other way round: the small one is contour 0 here.
const TWO_SQUARES_SWAPPED: &str =
    r#"{"contours": [[[10,0],[11,0],[11,1],[10,1]], [[0,0],[4,0],[4,4],[0,4]]]}"#;
/// The big square of [`TWO_SQUARES`] alone.
const BIG_SQUARE: &str = "[[0,0],[4,0],[4,4],[0,4]]";
/// An open path (contour 0) and a closed square (contour 1).
const PATH_AND_SQUARE: &str =
    r#"{"contours": [[[0,0],[1,1]], [[0,0],[4,0],[4,4],[0,4]]], "closed": [false, true]}"#;

/// A folder with `two.json` ([`TWO_SQUARES`]), `swapped.json` ([`TWO_SQUARES_SWAPPED`]),
/// `one.json` ([`BIG_SQUARE`]) and `path.json` ([`PATH_AND_SQUARE`]).
fn contour_dir() -> Dir {
    let d = Dir::new();
    d.file("two.json", TWO_SQUARES)
        .file("swapped.json", TWO_SQUARES_SWAPPED)
        .file("one.json", BIG_SQUARE)
        .file("path.json", PATH_AND_SQUARE);
    d
}

#[test]
fn pin_contour_missing() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--pin", "5:0:0", "-o", "out.svg"],
        1,
        "two.json, one.json: --pin 5:0:0: contour 5 does not exist (two.json has 2 contour(s), 0 to 1)",
    );
}

#[test]
fn pin_on_open_path() {
    let d = contour_dir();
    d.refuses(
        &["blend", "path.json", "path.json", "--pin", "0:0:0", "-o", "out.svg"],
        1,
        "path.json, path.json: --pin 0:0:0: contour 0 of path.json is an open path; pins apply to closed contours (open paths are matched by arc length)",
    );
}

#[test]
fn pin_on_lone_open_path() {
    let d = Dir::new();
    d.file(
        "open.json",
        format!("{{\"contours\": [{SQUARE}], \"closed\": [false]}}"),
    );
    // Silently ignored before; refused since `C:I:J` came.
    d.refuses(
        &["blend", "open.json", "open.json", "--pin", "0:0", "-o", "out.svg"],
        1,
        "open.json, open.json: --pin 0:0: contour 0 of open.json is an open path; pins apply to closed contours (open paths are matched by arc length)",
    );
}

#[test]
fn pinned_contour_unpaired() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--pin", "1:0:0", "-o", "out.svg"],
        1,
        "two.json, one.json: pin 1:0:0: contour 1 of the first key has no partner in the second key (it shrinks to a point)",
    );
}

#[test]
fn pin_vertex_out_of_range_in_pair() {
    let d = contour_dir();
    // The small square is contour 1 of the first key and contour 0 of the second; both named.
    d.refuses(
        &["blend", "two.json", "swapped.json", "--pin", "1:0:9", "-o", "out.svg"],
        1,
        "two.json, swapped.json: contour 1 of the first key / contour 0 of the second key: pin 0:9 is out of range (the second key has 4 vertices)",
    );
}

#[test]
fn pin_without_contour_on_several() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--pin", "3:5", "-o", "out.svg"],
        2,
        "--pin 3:5: the keys have 2 and 1 contours; say which contour of the first key with --pin C:3:5 (C counts its contours from 0 in file order, open paths included)",
    );
}

#[test]
fn pins_share_vertex_in_pair() {
    let d = contour_dir();
    d.refuses(
        &[
            "blend",
            "two.json",
            "swapped.json",
            "--pin",
            "1:0:0",
            "--pin",
            "1:0:1",
            "-o",
            "out.svg",
        ],
        1,
        "two.json, swapped.json: contour 1 of the first key / contour 0 of the second key: pins 0:0 and 0:1 share vertex 0 of the first key",
    );
}

#[test]
fn pins_out_of_order_in_pair() {
    let d = contour_dir();
    d.refuses(
        &[
            "blend",
            "two.json",
            "swapped.json",
            "--pin",
            "1:0:0",
            "--pin",
            "1:1:3",
            "--pin",
            "1:2:1",
            "-o",
            "out.svg",
        ],
        1,
        "two.json, swapped.json: contour 1 of the first key / contour 0 of the second key: pins 1:3 and 2:1 are not in the same cyclic order around both keys",
    );
}

#[test]
fn pair_by_order_kind_mismatch() {
    let d = Dir::new();
    // An open path, a square and a hole in it, against the hole and the square: paired by
    // order, closed contour 1 of the first key (outer) meets contour 0 of the second (a hole).
    d.file(
        "holed.json",
        r#"{"contours": [[[0,0],[1,1]], [[0,0],[4,0],[4,4],[0,4]], [[1,1],[1,2],[2,2],[2,1]]], "closed": [false, true, true]}"#,
    )
    .file(
        "turned.json",
        r#"{"contours": [[[1,1],[1,2],[2,2],[2,1]], [[0,0],[4,0],[4,4],[0,4]]]}"#,
    );
    d.refuses(
        &["blend", "holed.json", "turned.json", "--pair-by", "order", "-o", "out.svg"],
        1,
        "holed.json, turned.json: contour 1 of the first key / contour 0 of the second key: an outer contour cannot pair with a hole (pairing by order)",
    );
}

#[test]
fn distance_contour_missing() {
    let d = contour_dir();
    d.refuses(
        &[
            "blend",
            "two.json",
            "one.json",
            "--distance",
            "5:0,1",
            "-o",
            "out.svg",
        ],
        2,
        "--distance 5:0,1: contour 5 does not exist (two.json has 2 contour(s), 0 to 1)",
    );
}

#[test]
fn distance_vertex_missing() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--distance", "0:0,9", "-o", "out.svg"],
        2,
        "--distance 0:0,9: vertex 9 does not exist: contour 0 of two.json has 4 vertices after matching (0 to 3)",
    );
}

#[test]
fn distance_vertex_missing_on_every_contour() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--distance", "0,9", "-o", "out.svg"],
        2,
        "--distance 0,9: vertex 9 does not exist: contour 0 of two.json has 4 vertices after matching (0 to 3); I,J applies to every matched closed contour, C:I,J to contour C only",
    );
}

#[test]
fn distance_on_open_path() {
    let d = contour_dir();
    d.refuses(
        &["blend", "path.json", "path.json", "--distance", "0:0,1", "-o", "out.svg"],
        2,
        "--distance 0:0,1: contour 0 of path.json is an open path; distances are kept on closed contours (by the wire)",
    );
}

#[test]
fn distance_without_closed_contour() {
    let d = Dir::new();
    d.file(
        "open.json",
        format!("{{\"contours\": [{SQUARE}], \"closed\": [false]}}"),
    );
    // Silently ignored before.
    d.refuses(
        &["blend", "open.json", "open.json", "--distance", "0,1", "-o", "out.svg"],
        2,
        "--distance 0,1: open.json and open.json have no matched closed contour to keep it on (distances are kept on closed contours, by the wire)",
    );
}

#[test]
fn distance_contour_unpaired() {
    let d = contour_dir();
    d.refuses(
        &["blend", "two.json", "one.json", "--distance", "1:0,2", "-o", "out.svg"],
        2,
        "--distance 1:0,2: contour 1 of two.json has no partner in one.json (it shrinks to a point); distances are kept on matched contours",
    );
}

#[test]
fn distance_same_vertex() {
    let d = contour_dir();
    d.refuses(
        &[
            "blend",
            "two.json",
            "one.json",
            "--distance",
            "0:2,2",
            "-o",
            "out.svg",
        ],
        2,
        "--distance 0:2,2: a distance needs two different vertices",
    );
}

#[test]
fn report_distance_contour_missing() {
    let d = contour_dir();
    d.refuses(
        &[
            "report",
            "two.json",
            "one.json",
            "--distance",
            "5:0,1",
            "--format",
            "json",
            "-o",
            "report.json",
        ],
        2,
        "--distance 5:0,1: contour 5 does not exist (two.json has 2 contour(s), 0 to 1)",
    );
}

// ---- fonts ------------------------------------------------------------------------------

fn font_dir() -> Dir {
    let d = Dir::new();
    std::fs::copy(inter(), d.path().join("inter.ttf")).expect("copy Inter");
    d
}

#[test]
fn glyph_missing() {
    font_dir().refuses(
        &["blend", "inter.ttf#A", "inter.ttf#中"],
        1,
        "inter.ttf#中: glyph '中' (U+4E2D) is missing from the font",
    );
}

#[test]
fn font_axis_missing() {
    font_dir().refuses(
        &["blend", "inter.ttf#A", "inter.ttf#A@wdth=75"],
        1,
        "inter.ttf#A@wdth=75: the font has no 'wdth' axis (axes: wght, slnt)",
    );
}

#[test]
fn font_axis_out_of_range() {
    font_dir().refuses(
        &["blend", "inter.ttf#A", "inter.ttf#A@wght=2000"],
        1,
        "inter.ttf#A@wght=2000: wght=2000 is outside the axis range 100..900",
    );
}

#[test]
fn font_without_glyph() {
    font_dir().refuses(
        &["blend", "inter.ttf#A", "inter.ttf"],
        1,
        "inter.ttf: bad selector: say which glyph: font.ttf#A, font.ttf#U+0041 or font.ttf#A@wght=700",
    );
}

#[test]
fn glyph_without_outline() {
    font_dir().refuses(
        &["blend", "inter.ttf#A", "inter.ttf#U+0020"],
        1,
        "inter.ttf#U+0020: no shapes: glyph U+0020 has no outline",
    );
}

// ---- outputs ----------------------------------------------------------------------------

/// A failing run (a bad second key) with output `out`: an existing output keeps its bytes,
/// and no other file appears (`refuses` compares the whole folder).
fn failed_run_keeps(out: &str) {
    let d = Dir::new();
    d.file("a.json", SQUARE).file("bad.json", "[[0,0]]");
    if out.ends_with('/') {
        std::fs::create_dir(d.path().join(out)).expect("mkdir");
        d.file(&format!("{out}frame-000.png"), "precious");
    } else {
        d.file(out, "precious");
    }
    d.refuses(
        &["blend", "a.json", "bad.json", "-o", out],
        1,
        "bad.json: contour 0 has 1 vertices; a ring needs at least 3",
    );
    // And with no file there before, none after.
    let e = Dir::new();
    e.file("a.json", SQUARE).file("bad.json", "[[0,0]]");
    e.refuses(
        &["blend", "a.json", "bad.json", "-o", out],
        1,
        "bad.json: contour 0 has 1 vertices; a ring needs at least 3",
    );
}

#[test]
fn failed_run_keeps_json_output() {
    failed_run_keeps("out.json");
}

#[test]
fn failed_run_keeps_svg_output() {
    failed_run_keeps("out.svg");
}

#[test]
fn failed_run_keeps_gif_output() {
    failed_run_keeps("out.gif");
}

#[test]
fn failed_run_keeps_png_output() {
    failed_run_keeps("out.png");
}

#[test]
fn failed_run_keeps_folder_output() {
    failed_run_keeps("frames/");
}

#[test]
fn output_in_missing_folder() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "-o", "no/such/out.svg"],
        1,
        "no/such/out.svg: the folder no/such does not exist",
    );
}

#[test]
fn output_folder_created() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.succeeds(&[
        "blend",
        "a.json",
        "a.json",
        "--frames",
        "2",
        "-o",
        "new/frames/",
    ]);
    for k in 0..2 {
        let png =
            std::fs::read(d.path().join(format!("new/frames/frame-00{k}.png"))).expect("a frame");
        assert!(png.starts_with(b"\x89PNG"));
    }
}

#[test]
fn unknown_output_format() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "-o", "out.txt"],
        2,
        "out.txt: unknown format: cannot write \"txt\"; use .svg, .gif, .png (or .apng), .json, a folder/ or frame-%03d.png",
    );
}

#[test]
fn correspondence_picture_format() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &[
            "blend",
            "a.json",
            "a.json",
            "--show-correspondence",
            "c.gif",
        ],
        2,
        "--show-correspondence writes .svg or .png, not c.gif",
    );
}

#[test]
fn output_without_extension() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "-o", "out"],
        2,
        "out: unknown format: no extension: name the format with .svg, .gif, .png (or .apng), .json, a folder/ or frame-%03d.png",
    );
}

#[test]
fn output_under_a_file() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.file("some.gif", "not a folder");
    d.refuses(
        &["blend", "a.json", "a.json", "-o", "some.gif/x.gif"],
        1,
        "some.gif/x.gif: some.gif is a file, not a folder",
    );
}

#[test]
fn sheet_into_a_gif() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses_starting(
        &["blend", "a.json", "a.json", "--sheet", "-o", "x.gif"],
        2,
        "--sheet draws one static picture, into .svg or .png; -o x.gif cannot hold it",
    );
}

#[test]
fn drawing_options_with_json() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    for flag in ["--sheet", "--paths", "--show-keys"] {
        d.refuses_starting(
            &["blend", "a.json", "a.json", flag, "-o", "x.json"],
            2,
            &format!(
                "{flag} draws on a picture, but -o x.json writes JSON frames; write .svg, .png, .gif or a folder/"
            ),
        );
    }
    d.refuses_starting(
        &["blend", "a.json", "a.json", "--paths"],
        2,
        "--paths draws on a picture, but JSON on standard output writes JSON frames",
    );
}

#[test]
fn compare_with_json() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses_starting(
        &["blend", "a.json", "a.json", "--compare", "linear", "-o", "x.json"],
        2,
        "--compare draws a second blend beside this one, but -o x.json holds one sequence of frames",
    );
}

#[test]
fn columns_without_a_sheet() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses_starting(
        &["blend", "a.json", "a.json", "--columns", "3", "-o", "x.png"],
        2,
        "--columns lays out a grid sheet; add --sheet (or --sheet grid)",
    );
}

#[test]
fn keep_area_with_edge_closure() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses_starting(
        &[
            "blend",
            "a.json",
            "a.json",
            "--keep-area",
            "--closure",
            "edges",
        ],
        2,
        "--keep-area is kept by the wire closure, but --closure edges changes edge lengths only",
    );
}

#[test]
fn output_pattern_too_wide() {
    let d = Dir::new();
    d.file("a.json", SQUARE);
    d.refuses(
        &["blend", "a.json", "a.json", "-o", "f%5000000000d.png"],
        2,
        "f%5000000000d.png: unknown format: the frame number's width %5000000000d is more than 20 digits",
    );
}

// ---- the catalogue itself ---------------------------------------------------------------

/// Every row of the table in `docs/errors.md` names a test of this file, and every test of
/// this file has a row.
#[test]
fn catalogue_rows_name_tests() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/errors.md"))
            .expect("docs/errors.md");
    let source = include_str!("hostile.rs");
    // The rows of the table under "## The catalogue" (up to the next section).
    let section = doc
        .split("\n## ")
        .find(|s| s.starts_with("The catalogue"))
        .expect("a section \"## The catalogue\"");
    let rows: Vec<&str> = section
        .lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split('`').next())
        .collect();
    assert!(rows.len() >= 40, "only {} rows", rows.len());
    for name in &rows {
        assert!(
            source.contains(&format!("fn {name}()")),
            "docs/errors.md names `{name}`, which is not a test in hostile.rs"
        );
    }
    for line in source.lines() {
        if let Some(rest) = line.strip_prefix("fn ") {
            let name = rest.split('(').next().unwrap_or_default();
            let is_test = source.contains(&format!("#[test]\nfn {name}("))
                || source.contains(&format!("#[test]\r\nfn {name}("));
            if is_test && name != "catalogue_rows_name_tests" {
                assert!(
                    rows.contains(&name),
                    "test `{name}` has no row in docs/errors.md"
                );
            }
        }
    }
}
