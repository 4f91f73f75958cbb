//! Real files through the whole command line: SVG icons, font glyphs and open strokes in;
//! GIF, animated PNG and JSON out.

use std::path::{Path, PathBuf};
use std::process::Output;

use serde_json::Value;

fn here(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

mod common;
use common::{bin, stderr, write};

fn run(dir: &Path, args: &[&str]) -> Output {
    let o = bin().current_dir(dir).args(args).output().expect("spawn");
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn walk() -> String {
    here("assets/mdi/walk.svg").display().to_string()
}

fn run_icon() -> String {
    here("assets/mdi/run.svg").display().to_string()
}

fn inter() -> String {
    here("../shapeblend-io/tests/data/Inter.var.ttf")
        .display()
        .to_string()
}

fn frames(o: &Output) -> Vec<Value> {
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON frames");
    v["frames"].as_array().expect("frames").clone()
}

fn contour_points(c: &Value) -> Vec<(f64, f64)> {
    c.as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect()
}

/// The signed area (shoelace) of a contour of the JSON frames.
fn contour_area(c: &Value) -> f64 {
    let p = contour_points(c);
    let n = p.len();
    0.5 * (0..n)
        .map(|i| p[i].0 * p[(i + 1) % n].1 - p[(i + 1) % n].0 * p[i].1)
        .sum::<f64>()
}

#[test]
fn walk_to_run_gif_has_every_frame_and_loops() {
    let d = tempfile::tempdir().unwrap();
    run(
        d.path(),
        &[
            "blend",
            &walk(),
            &run_icon(),
            "--frames",
            "24",
            "-o",
            "walk.gif",
        ],
    );
    let file = std::fs::File::open(d.path().join("walk.gif")).unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(file).unwrap();
    let mut n = 0;
    while dec.read_next_frame().unwrap().is_some() {
        n += 1;
    }
    assert_eq!(n, 24);
    assert_eq!(dec.repeat(), gif::Repeat::Infinite);
}

#[test]
fn multi_contour_icons_blend_every_contour() {
    let d = tempfile::tempdir().unwrap();
    let o = run(d.path(), &["blend", &walk(), &run_icon(), "--frames", "5"]);
    let fs = frames(&o);
    assert_eq!(fs.len(), 5);
    // walk and run have two contours each (head and body): both blend.
    let read = |p: &str| shapeblend_io::read_input(p, &Default::default()).unwrap();
    let (a, b) = (read(&walk()), read(&run_icon()));
    assert_eq!((a.contours.len(), b.contours.len()), (2, 2));
    for f in &fs {
        let cs = f["contours"].as_array().unwrap();
        assert_eq!(cs.len(), 2);
        for c in cs {
            assert!(contour_points(c)
                .iter()
                .all(|(x, y)| x.is_finite() && y.is_finite()));
        }
    }
    // t = 1 is the second key: every vertex of the run icon is a vertex of some frame contour.
    let last: Vec<(f64, f64)> = fs[4]["contours"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(contour_points)
        .collect();
    for p in b.contours.iter().flat_map(|c| c.points.iter()) {
        let near = last
            .iter()
            .map(|q| (q.0 - p.x).hypot(q.1 - p.y))
            .fold(f64::INFINITY, f64::min);
        assert!(
            near < 1e-9,
            "vertex {p:?} of run.svg is {near} from the last frame"
        );
    }
}

#[test]
fn inter_glyph_weights_blend_with_exact_correspondence() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (
        format!("{}#g@wght=100", inter()),
        format!("{}#g@wght=900", inter()),
    );
    let o = run(
        d.path(),
        &["blend", &a, &b, "--frames", "3", "--correspond", "index"],
    );
    let fs = frames(&o);
    let read = |p: &str| shapeblend_io::read_input(p, &Default::default()).unwrap();
    let (ka, kb) = (read(&a), read(&b));
    assert_eq!(ka.contours.len(), kb.contours.len());
    for (f, key) in [(&fs[0], &ka), (&fs[2], &kb)] {
        let cs = f["contours"].as_array().unwrap();
        assert_eq!(cs.len(), key.contours.len());
        for (c, k) in cs.iter().zip(&key.contours) {
            let pts = contour_points(c);
            assert_eq!(pts.len(), k.points.len());
            let size = 1000.0; // the em square
            for (p, q) in pts.iter().zip(&k.points) {
                assert!((p.0 - q.x).hypot(p.1 - q.y) < 1e-9 * size, "{p:?} vs {q:?}");
            }
        }
    }
    // The least-work default also blends the glyphs.
    run(d.path(), &["blend", &a, &b, "--frames", "3", "-o", "g.svg"]);
    let svg = std::fs::read_to_string(d.path().join("g.svg")).unwrap();
    assert!(svg.contains("<animate") && svg.contains("indefinite"));
}

#[test]
fn animated_png_has_every_frame_and_loops() {
    let d = tempfile::tempdir().unwrap();
    run(
        d.path(),
        &[
            "blend",
            &walk(),
            &run_icon(),
            "--frames",
            "7",
            "--size",
            "96",
            "-o",
            "w.png",
        ],
    );
    let dec = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(d.path().join("w.png")).unwrap(),
    ));
    let reader = dec.read_info().unwrap();
    let ac = reader.info().animation_control.expect("an animated PNG");
    assert_eq!(ac.num_frames, 7);
    assert_eq!(ac.num_plays, 0, "loops forever");
}

#[test]
fn open_strokes_stay_open_and_reproduce_both_keys() {
    let d = tempfile::tempdir().unwrap();
    let svg = |pts: &str| {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\"><path d=\"M{pts}\" fill=\"none\" stroke=\"black\"/></svg>"
        )
    };
    std::fs::write(d.path().join("a.svg"), svg("10 10 L50 10 L50 50")).unwrap();
    std::fs::write(d.path().join("b.svg"), svg("10 10 L40 40 L10 70 L20 90")).unwrap();
    let o = run(d.path(), &["blend", "a.svg", "b.svg", "--frames", "3"]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let fs = v["frames"].as_array().unwrap();
    for f in fs {
        assert_eq!(f["closed"][0], Value::Bool(false));
    }
    let first = contour_points(&fs[0]["contours"][0]);
    let last = contour_points(&fs[2]["contours"][0]);
    assert_eq!(first.len(), last.len());
    // Both keys' own vertices are on the matched polylines at t = 0 and t = 1.
    for (pts, key) in [
        (&first, vec![(10., 10.), (50., 10.), (50., 50.)]),
        (&last, vec![(10., 10.), (40., 40.), (10., 70.), (20., 90.)]),
    ] {
        for k in key {
            let near = pts
                .iter()
                .map(|p| (p.0 - k.0).hypot(p.1 - k.1))
                .fold(f64::INFINITY, f64::min);
            assert!(near < 1e-9, "{k:?}: {near}");
        }
        assert!((pts[0].0 - 10.0).abs() < 1e-9 && (pts[0].1 - 10.0).abs() < 1e-9);
    }
}

/// The README's three poses: from the greeting to hands up the raised arm swings by about
/// 150°. Least work (the notes' model), least work with the limbs' bending and the turning
/// programme all close and keep their area alike (scores within 0.005); the notes' model
/// slides one side of the arm past the other, and its in-betweens widen the arm into a wedge
/// (checked by eye in `docs/three-keys.png`, frames 6–8). The default takes the matching that
/// bends the outline's pieces least, here the limbs' least work, whose arm keeps its width.
#[test]
fn the_raised_arm_is_matched_in_step() {
    let d = tempfile::tempdir().unwrap();
    let key = |name: &str| {
        here(&format!("assets/mdi/{name}.svg"))
            .display()
            .to_string()
    };
    let (a, b) = (key("human-greeting"), key("human-handsup"));
    // The body (output contour 1; contour 0 is the head) of both matched keys.
    let matched = |dir: &str, extra: &[&str]| {
        let mut args = vec![
            "blend",
            a.as_str(),
            b.as_str(),
            "--t",
            "0.5",
            "--export-matched",
            dir,
            "-o",
            "x.json",
        ];
        args.extend_from_slice(extra);
        run(d.path(), &args);
        ["a.json", "b.json"].map(|f| {
            let text = std::fs::read_to_string(d.path().join(dir).join(f)).unwrap();
            let v: Value = serde_json::from_str(&text).unwrap();
            contour_points(&v["contours"][1])
        })
    };
    let default = matched("default", &[]);
    assert!(default[0].len() > 30, "the body: {}", default[0].len());
    assert_eq!(
        default,
        matched("limbs", &["--correspond", "least-work", "--work", "limbs"])
    );
    assert_ne!(default, matched("notes", &["--correspond", "least-work"]));
}

/// `--show-correspondence` draws the matching as SVG or as PNG by the file's extension, and
/// refuses other names before any work (nothing is written).
#[test]
fn correspondence_is_drawn_as_svg_or_png() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.json", "[[0,0],[4,0],[4,4],[0,4]]");
    write(d.path(), "b.json", "[[1,0],[5,1],[4,5],[2,6],[0,3]]");
    let args = |file: &str| {
        vec![
            "blend",
            "a.json",
            "b.json",
            "--t",
            "0.5",
            "--size",
            "120",
            "--show-correspondence",
            file,
            "-o",
            "out.json",
        ]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>()
    };
    let go = |file: &str| {
        let a = args(file);
        let refs: Vec<&str> = a.iter().map(String::as_str).collect();
        bin()
            .current_dir(d.path())
            .args(&refs)
            .output()
            .expect("spawn")
    };
    let o = go("c.svg");
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(d.path().join("c.svg")).unwrap();
    // One grey line per matched point pair, at least one per vertex of the larger key.
    assert!(svg.matches("<line").count() >= 5, "{svg}");
    let o = go("c.png");
    assert!(o.status.success(), "{}", stderr(&o));
    let file = std::fs::File::open(d.path().join("c.png")).unwrap();
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap();
    let info = reader.info();
    assert_eq!(info.width.max(info.height), 120);
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut pixels).unwrap();
    // Both keys' colours are drawn: the first key's blue, the second's orange (lines are
    // drawn at 80 % opacity, so the hue, not the exact colour).
    let count = |f: &dyn Fn(i32, i32) -> bool| {
        pixels
            .chunks(4)
            .filter(|p| f(i32::from(p[0]), i32::from(p[2])))
            .count()
    };
    let (blue, orange) = (count(&|r, b| b > r + 80), count(&|r, b| r > b + 80));
    assert!(blue > 50 && orange > 50, "blue {blue}, orange {orange}");
    std::fs::remove_file(d.path().join("out.json")).unwrap();
    let o = go("c.gif");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--show-correspondence writes .svg or .png, not c.gif"),
        "{}",
        stderr(&o)
    );
    assert!(!d.path().join("c.gif").exists() && !d.path().join("out.json").exists());
}

/// Strokes of two different builds, as two drawings give them: a short tick matched to a loop
/// would unroll into something far larger than either key. With no options the pair moves
/// on straight lines instead, and a note says so once; a stroke that turns rigidly keeps
/// its length and turns about the motion's fixed point.
#[test]
fn strokes_of_different_build_stay_in_place() {
    let d = tempfile::tempdir().unwrap();
    let svg = |paths: &[String]| {
        let body: String = paths
            .iter()
            .map(|p| format!("<path d=\"M{p}\" fill=\"none\" stroke=\"black\"/>"))
            .collect();
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">{body}</svg>")
    };
    let pts = |p: &[(f64, f64)]| {
        p.iter()
            .map(|(x, y)| format!("{x} {y}"))
            .collect::<Vec<_>>()
            .join(" L")
    };
    let (tick, circle) = common::tick_and_loop();
    // An L-shaped stroke, and the same turned by 90° about (20, 80).
    let ell = [(20.0, 80.0), (30.0, 80.0), (30.0, 74.0)];
    let turned: Vec<(f64, f64)> = ell
        .iter()
        .map(|&(x, y)| (20.0 + (80.0 - y), 80.0 + (x - 20.0)))
        .collect();
    write(d.path(), "a.svg", &svg(&[pts(&tick), pts(&ell)]));
    write(d.path(), "b.svg", &svg(&[pts(&circle), pts(&turned)]));
    let o = run(
        d.path(),
        &[
            "blend",
            "a.svg",
            "b.svg",
            "--t",
            "0.5",
            "--correspond",
            "index",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert_eq!(
        err.matches("move on straight lines").count()
            + err.matches("moves on straight lines").count(),
        1,
        "{err}"
    );
    assert!(err.contains("1 open contour of the first key (0)"), "{err}");
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let mid = contour_points(&v["frames"][0]["contours"][0]);
    for ((p, a), b) in mid.iter().zip(&tick).zip(&circle) {
        let want = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        assert!(
            (p.0 - want.0).hypot(p.1 - want.1) < 1e-4,
            "{p:?} vs {want:?}"
        );
    }
    // The L turns by 45° about (20, 80): every vertex on its circle about that point.
    let mid = contour_points(&v["frames"][0]["contours"][1]);
    let (s, c) = std::f64::consts::FRAC_PI_4.sin_cos();
    for (p, q) in mid.iter().zip(&ell) {
        let (x, y) = (q.0 - 20.0, q.1 - 80.0);
        let want = (20.0 + c * x - s * y, 80.0 + s * x + c * y);
        assert!(
            (p.0 - want.0).hypot(p.1 - want.1) < 1e-4,
            "{p:?} vs {want:?}"
        );
    }
}

/// The demo arm (upper arm swings 90°, elbow bends 120°) with its second key's start shifted:
/// `--work limbs` recovers the true correspondence, so the area stays that of the rigid limb;
/// the default model (tuned for general shapes) does not (see `correspond/LIMBS.md`).
#[test]
fn limbs_work_model_recovers_an_articulated_arm() {
    arm_keeps_its_area_with("limbs");
}

/// `--work auto` picks the turning-angle model's matching for the demo arm (its in-betweens
/// close, the default model's do not), so it recovers the arm as `--work limbs` does.
#[test]
fn auto_work_model_recovers_an_articulated_arm() {
    arm_keeps_its_area_with("auto");
}

fn arm_keeps_its_area_with(work: &str) {
    use shapeblend::articulated::{Cap, Limb, Pose};
    let arm = Limb {
        cap: Cap::Round(6),
        pieces: 6,
        ..Limb::new(vec![3.0, 2.6], 0.7)
    };
    let a = arm.outline(&Pose {
        base: 0.0,
        joints: vec![0.0],
    });
    let mut b = arm.outline(&Pose {
        base: std::f64::consts::FRAC_PI_2,
        joints: vec![120f64.to_radians()],
    });
    let shift = b.len() / 3;
    b.rotate_left(shift);
    let json = |p: &[kurbo::Point]| {
        serde_json::to_string(&p.iter().map(|q| [q.x, q.y]).collect::<Vec<_>>()).unwrap()
    };
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("a.json"), json(&a)).unwrap();
    std::fs::write(d.path().join("b.json"), json(&b)).unwrap();
    let key_area = contour_area(
        &serde_json::to_value(a.iter().map(|q| [q.x, q.y]).collect::<Vec<_>>()).unwrap(),
    );
    let o = run(
        d.path(),
        &["blend", "a.json", "b.json", "--frames", "5", "--work", work],
    );
    for f in frames(&o) {
        let c = &f["contours"][0];
        assert_eq!(c.as_array().unwrap().len(), a.len());
        assert!(
            (contour_area(c) - key_area).abs() < 1e-6 * key_area.abs(),
            "--work {work}, t={}: {} vs {key_area}",
            f["t"],
            contour_area(c)
        );
    }
}

/// A disc, and the same disc with a hole (a ring): the hole is a contour only the second key
/// has, so it grows from a point.
fn disc_and_ring(dir: &Path) {
    let svg = |d: &str| {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 24 24\"><path d=\"{d}\"/></svg>")
    };
    let outer = "M12,2A10,10 0 1,0 12,22A10,10 0 1,0 12,2Z";
    std::fs::write(dir.join("disc.svg"), svg(outer)).unwrap();
    let ring = format!("{outer}M12,4A8,8 0 1,1 12,20A8,8 0 1,1 12,4Z");
    std::fs::write(dir.join("ring.svg"), svg(&ring)).unwrap();
}

/// The frames of a PNG or animated PNG: width, height, 8-bit samples and channels.
fn png_frames(path: &Path) -> Vec<(u32, u32, Vec<u8>, usize)> {
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = dec.read_info().unwrap();
    let mut out = Vec::new();
    loop {
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let Ok(info) = reader.next_frame(&mut buf) else {
            break;
        };
        let channels = info.color_type.samples();
        buf.truncate(info.buffer_size());
        out.push((info.width, info.height, buf, channels));
        if reader.info().animation_control.is_none() {
            break;
        }
    }
    out
}

fn centre(frame: &(u32, u32, Vec<u8>, usize)) -> u8 {
    let (w, h, px, ch) = frame;
    px[((h / 2) * w + w / 2) as usize * ch]
}

#[test]
fn a_hole_only_the_second_key_has_is_cut_out_at_t_1_in_every_format() {
    // Before the fix the growing hole was its own filled path (SVG) or layer (rasters), black
    // on black: the last frame was a disc, not the ring.
    let d = tempfile::tempdir().unwrap();
    disc_and_ring(d.path());
    let blend = |b: &str, out: &str| {
        run(
            d.path(),
            &[
                "blend", "disc.svg", b, "--frames", "2", "--size", "64", "-o", out,
            ],
        );
    };
    // PNG frames: the t = 1 frame is pixel for pixel the ring's own (same extent, same code).
    blend("ring.svg", "ab/");
    run(
        d.path(),
        &[
            "blend", "ring.svg", "ring.svg", "--frames", "2", "--size", "64", "-o", "bb/",
        ],
    );
    let last = png_frames(&d.path().join("ab/frame-001.png"));
    let own = png_frames(&d.path().join("bb/frame-000.png"));
    assert!(last[0] == own[0], "the t = 1 frame is not the ring");
    assert!(centre(&last[0]) > 200, "the hole is filled");
    let first = png_frames(&d.path().join("ab/frame-000.png"));
    assert!(centre(&first[0]) < 50, "t = 0 is the disc");
    // Animated PNG: the last frame shows the hole.
    blend("ring.svg", "a.png");
    let frames = png_frames(&d.path().join("a.png"));
    assert_eq!(frames.len(), 2);
    assert!(centre(&frames[1]) > 200, "APNG: the hole is filled");
    assert!(centre(&frames[0]) < 50);
    // GIF: the same.
    blend("ring.svg", "a.gif");
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts
        .read_info(std::fs::File::open(d.path().join("a.gif")).unwrap())
        .unwrap();
    let mut centres = Vec::new();
    while let Some(f) = dec.read_next_frame().unwrap() {
        let (w, h) = (f.width as usize, f.height as usize);
        centres.push(f.buffer[((h / 2) * w + w / 2) * 4]);
    }
    assert_eq!(centres.len(), 2);
    assert!(centres[1] > 200, "GIF: the hole is filled");
    assert!(centres[0] < 50);
    // The other way round, a hole only the first key has: t = 0 is the ring's own raster.
    run(
        d.path(),
        &[
            "blend", "ring.svg", "disc.svg", "--frames", "2", "--size", "64", "-o", "ba/",
        ],
    );
    let first = png_frames(&d.path().join("ba/frame-000.png"));
    assert!(first[0] == own[0], "the t = 0 frame is not the ring");
    // Animated SVG: one path per frame, the hole inside it.
    blend("ring.svg", "a.svg");
    let svg = std::fs::read_to_string(d.path().join("a.svg")).unwrap();
    let filled = svg.matches("<path fill=").count();
    assert_eq!(filled, 1, "one filled path, not one per contour: {svg}");
}

/// How many dark, opaque pixels the top `rows` rows of an RGBA frame hold.
fn dark_in_top_rows(w: usize, px: &[u8], channels: usize, rows: usize) -> usize {
    px.chunks(channels)
        .take(w * rows)
        .filter(|p| p[0] < 128 && (channels < 4 || p[3] > 128))
        .count()
}

/// Captions only where there is something to compare, and then in every format: before, every
/// animated SVG said `intrinsic` even alone, and the rasters had no captions at all.
#[test]
fn captions_only_with_compare_in_every_format() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (walk(), run_icon());
    let blend = |extra: &[&str]| {
        let mut args = vec!["blend", &a, &b, "--frames", "3"];
        args.extend_from_slice(extra);
        if !extra.contains(&"--size") {
            args.extend_from_slice(&["--size", "200"]);
        }
        run(d.path(), &args);
    };
    // SVG: no <text> alone; one caption per panel with --compare (animation and sheet).
    blend(&["-o", "alone.svg"]);
    blend(&["-o", "sheet-alone.svg", "--sheet"]);
    blend(&["-o", "both.svg", "--compare", "linear"]);
    let text = |f: &str| std::fs::read_to_string(d.path().join(f)).unwrap();
    assert!(
        !text("alone.svg").contains("<text"),
        "{}",
        text("alone.svg")
    );
    assert!(!text("sheet-alone.svg").contains("<text"));
    for label in [">intrinsic</text>", ">linear</text>"] {
        assert_eq!(text("both.svg").matches(label).count(), 1, "{label}");
    }
    // Rasters: the caption band above the panels is drawn (glyph outlines); alone there is
    // none, and the top rows are as empty as the icon's own margin.
    blend(&["-o", "both.gif", "--compare", "linear"]);
    blend(&["-o", "alone.gif"]);
    let gif_first = |f: &str| {
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut dec = opts
            .read_info(std::fs::File::open(d.path().join(f)).unwrap())
            .unwrap();
        let fr = dec.read_next_frame().unwrap().unwrap();
        (fr.width as usize, fr.height as usize, fr.buffer.to_vec())
    };
    let (w, h, px) = gif_first("both.gif");
    let band = h / 12;
    let left = |px: &[u8], w: usize, from: usize, to: usize| {
        (0..band)
            .flat_map(|r| (from..to).map(move |c| (r, c)))
            .filter(|&(r, c)| px[(r * w + c) * 4] < 128 && px[(r * w + c) * 4 + 3] > 128)
            .count()
    };
    assert!(
        left(&px, w, 0, w / 2) > 20,
        "GIF: no caption over the first panel"
    );
    assert!(
        left(&px, w, w / 2, w) > 20,
        "GIF: no caption over the second panel"
    );
    let (w1, h1, px1) = gif_first("alone.gif");
    assert_eq!(
        dark_in_top_rows(w1, &px1, 4, h1 / 40),
        0,
        "GIF alone: a caption"
    );
    // Animated PNG and a PNG sheet: the same band.
    blend(&["-o", "both.png", "--compare", "linear"]);
    blend(&[
        "-o",
        "sheet.png",
        "--sheet",
        "--compare",
        "linear",
        "--size",
        "800",
    ]);
    for f in ["both.png", "sheet.png"] {
        let frames = png_frames(&d.path().join(f));
        let (w, h, px, ch) = &frames[0];
        let n = dark_in_top_rows(*w as usize, px, *ch, *h as usize / 12);
        assert!(n > 40, "{f}: no captions ({n} dark pixels on top)");
    }
}

/// Inter's `e` is one contour whose bar crosses its bowl. By default (and with
/// `--resolve-crossings`) the key becomes the outline and the counter that the nonzero rule
/// fills — the same picture as the glyph itself, now two simple contours; the note names
/// `--keep-crossings`, which blends the contour as drawn, and its warning names
/// `--resolve-crossings`.
#[test]
fn resolve_crossings_splits_a_self_crossing_glyph_by_its_fill_rule() {
    let d = tempfile::tempdir().unwrap();
    let e = format!("{}#e", inter());
    let o = run(
        d.path(),
        &[
            "blend",
            &e,
            &e,
            "--t",
            "0",
            "-o",
            "plain.json",
            "--keep-crossings",
        ],
    );
    let warning = String::from_utf8_lossy(&o.stderr);
    assert!(warning.contains("crosses itself"), "{warning}");
    assert!(warning.contains("--resolve-crossings"), "{warning}");
    for (out, extra) in [
        ("resolved.json", None),
        ("forced.json", Some("--resolve-crossings")),
    ] {
        let mut args = vec!["blend", &e, &e, "--t", "0", "-o", out];
        args.extend(extra);
        let o = run(d.path(), &args);
        let note = String::from_utf8_lossy(&o.stderr);
        assert!(note.contains("became 2 simple contour(s)"), "{note}");
        assert!(note.contains("--keep-crossings"), "{note}");
        assert!(!note.contains("crosses itself"), "{note}");
    }
    let frames = |f: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(d.path().join(f)).unwrap()).unwrap()
    };
    let contours = |v: &Value| v["frames"][0]["contours"].as_array().unwrap().len();
    assert_eq!(contours(&frames("plain.json")), 1);
    assert_eq!(contours(&frames("resolved.json")), 2);
    assert_eq!(frames("resolved.json"), frames("forced.json"));
    // The same picture: the raster of the resolved key against the glyph's own.
    for (out, extra) in [("plain/", Some("--keep-crossings")), ("resolved/", None)] {
        let mut args = vec!["blend", &e, &e, "--frames", "2", "--size", "128", "-o", out];
        args.extend(extra);
        run(d.path(), &args);
    }
    let a = png_frames(&d.path().join("plain/frame-000.png"));
    let b = png_frames(&d.path().join("resolved/frame-000.png"));
    let (w, h, pa, ch) = &a[0];
    assert_eq!((w, h), (&b[0].0, &b[0].1));
    let differ = pa
        .chunks(*ch)
        .zip(b[0].2.chunks(*ch))
        .filter(|(x, y)| x[0].abs_diff(y[0]) > 64)
        .count();
    let dark = pa.chunks(*ch).filter(|x| x[0] < 128).count();
    assert!(dark > 1000, "the glyph is drawn");
    assert!(differ * 200 < dark, "{differ} of {dark} pixels differ");
}

/// `--keep-area` on two different letters: the wire meets the area at every frame. These
/// pairs did not converge before (`the wire closure … did not converge`); see
/// `scripts/wire-glyphs.sh` for the sweep over 1 260 pairs.
#[test]
fn keep_area_converges_on_glyph_pairs() {
    let d = tempfile::tempdir().unwrap();
    for (x, y) in [
        ("k", "h"),
        ("h", "b"),
        ("v", "y"),
        ("l", "r"),
        ("m", "n"),
        ("c", "x"),
        ("x", "c"),
        ("j", "y"),
    ] {
        let (a, b) = (format!("{}#{x}", inter()), format!("{}#{y}", inter()));
        let o = run(
            d.path(),
            &["blend", &a, &b, "--keep-area", "--frames", "11"],
        );
        let fs = frames(&o);
        assert_eq!(fs.len(), 11);
        // Single-contour glyphs: the frame's area against the keys' (t = 0 and 1), linearly.
        let (a0, a1) = (
            contour_area(&fs[0]["contours"][0]),
            contour_area(&fs[10]["contours"][0]),
        );
        for f in &fs {
            let t = f["t"].as_f64().unwrap();
            let want = (1.0 - t) * a0 + t * a1;
            let got = contour_area(&f["contours"][0]);
            assert!(
                (got - want).abs() <= 1e-6 * want.abs(),
                "{x} → {y}, t = {t}: area {got} vs {want}"
            );
        }
    }
}

/// Key A: one red path of two squares; key B: the same squares as two paths, a blue one and a
/// green, half-transparent one. The same outlines, so every frame and both keys' own pictures
/// share their extent, and the colours are all that changes.
fn two_colourings(dir: &Path) {
    let svg = |body: &str| {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">{body}</svg>")
    };
    let a = "<path d=\"M10 10H40V40H10Z M60 10H90V40H60Z\" fill=\"#ff0000\"/>";
    let b = "<path d=\"M10 10H40V40H10Z\" fill=\"#0000ff\"/>\
             <path d=\"M60 10H90V40H60Z\" fill=\"#00ff00\" fill-opacity=\"0.5\"/>";
    std::fs::write(dir.join("red.svg"), svg(a)).unwrap();
    std::fs::write(dir.join("blue-green.svg"), svg(b)).unwrap();
}

/// The RGB of an RGBA frame at (x, y), fractions of its size.
fn rgb_at(frame: &(u32, u32, Vec<u8>, usize), x: f64, y: f64) -> [u8; 3] {
    let (w, h, px, ch) = frame;
    let (i, j) = ((x * f64::from(*w)) as usize, (y * f64::from(*h)) as usize);
    let k = (j * *w as usize + i) * ch;
    [px[k], px[k + 1], px[k + 2]]
}

#[test]
fn colours_travel_from_the_first_keys_to_the_second_keys() {
    // Before, every frame was drawn in the first key's style: the t = 1 frame was two red
    // squares instead of a blue one and a pale green one.
    let d = tempfile::tempdir().unwrap();
    two_colourings(d.path());
    let frames_of = |a: &str, b: &str, out: &str| {
        run(
            d.path(),
            &[
                "blend",
                a,
                b,
                "--frames",
                "3",
                "--size",
                "100",
                "--background",
                "white",
                "-o",
                out,
            ],
        );
        (0..3)
            .map(|k| png_frames(&d.path().join(format!("{out}frame-{k:03}.png"))).remove(0))
            .collect::<Vec<_>>()
    };
    let ab = frames_of("red.svg", "blue-green.svg", "ab/");
    let aa = frames_of("red.svg", "red.svg", "aa/");
    let bb = frames_of("blue-green.svg", "blue-green.svg", "bb/");
    assert!(
        ab[0] == aa[0],
        "the t = 0 frame is not the red key as drawn"
    );
    assert!(
        ab[2] == bb[0],
        "the t = 1 frame is not the blue and green key as drawn"
    );
    // Half way: the left shape purple (red to blue by channel), the right one between red
    // and the pale green (green at half opacity over white: (128, 255, 128)).
    let left = rgb_at(&ab[1], 0.25, 0.5);
    assert!(
        (110..=145).contains(&left[0]) && left[1] < 20 && (110..=145).contains(&left[2]),
        "left at t = ½: {left:?}"
    );
    let right = rgb_at(&ab[1], 0.75, 0.5);
    assert!(
        right[0] > 150 && (100..=220).contains(&right[1]) && right[2] < 120,
        "right at t = ½: {right:?}"
    );
    for out in ["a.svg", "a.lottie.json"] {
        run(
            d.path(),
            &[
                "blend",
                "red.svg",
                "blue-green.svg",
                "--frames",
                "3",
                "-o",
                out,
            ],
        );
    }
    // Animated SVG: each shape's fill animated to its own partner's colour.
    let svg = std::fs::read_to_string(d.path().join("a.svg")).unwrap();
    assert!(
        svg.contains("attributeName=\"fill\" dur=\"0.125s\" repeatCount=\"indefinite\" values=\"#ff0000;#800080;#0000ff\""),
        "{svg}"
    );
    assert!(svg.contains("values=\"#ff0000;#808000;#00ff00\""), "{svg}");
    assert!(
        svg.contains("attributeName=\"fill-opacity\"") && svg.contains("values=\"1;0.75;0.5\""),
        "{svg}"
    );
    // Lottie: the fills' colours keyed at every frame, ending in the second key's.
    let lottie: Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("a.lottie.json")).unwrap())
            .unwrap();
    let mut ends = Vec::new();
    for layer in lottie["layers"].as_array().unwrap() {
        for item in layer["shapes"][0]["it"].as_array().unwrap() {
            if item["ty"] == "fl" {
                assert_eq!(item["c"]["a"], 1, "{item}");
                let keys = item["c"]["k"].as_array().unwrap();
                assert_eq!(keys.len(), 3);
                assert_eq!(keys[0]["s"], serde_json::json!([1.0, 0.0, 0.0, 1.0]));
                ends.push(keys[2]["s"].clone());
            }
        }
    }
    ends.sort_by_key(|v| v.to_string());
    assert_eq!(
        ends,
        vec![
            serde_json::json!([0.0, 0.0, 1.0, 1.0]),
            serde_json::json!([0.0, 1.0, 0.0, 1.0])
        ]
    );
}

#[test]
fn a_stroke_that_shrinks_away_leaves_no_dot() {
    // A stroke only the first key has shrinks to its first point; at t = 1 its round caps drew
    // a dot there, so the last frame was not the second key.
    let d = tempfile::tempdir().unwrap();
    let svg = |body: &str| {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 50 50\">{body}</svg>")
    };
    let square = "<path d=\"M10 10H40V40H10Z\" fill=\"#ff0000\"/>";
    let line = "<path d=\"M20 20L30 30\" fill=\"none\" stroke=\"#0000ff\" stroke-width=\"4\"/>";
    std::fs::write(d.path().join("a.svg"), svg(&format!("{square}{line}"))).unwrap();
    std::fs::write(d.path().join("b.svg"), svg(square)).unwrap();
    for (a, b, out) in [("a.svg", "b.svg", "ab/"), ("b.svg", "b.svg", "bb/")] {
        run(
            d.path(),
            &["blend", a, b, "--frames", "2", "--size", "50", "-o", out],
        );
    }
    let last = png_frames(&d.path().join("ab/frame-001.png"));
    let own = png_frames(&d.path().join("bb/frame-000.png"));
    assert!(last[0] == own[0], "the t = 1 frame is not the square alone");
    assert_eq!(rgb_at(&last[0], 0.4, 0.4), [255, 0, 0]);
}

#[test]
fn a_shape_only_the_second_key_has_is_stacked_where_that_key_draws_it() {
    // The second key draws a small black square under a blue one (the first key's red
    // square's partner). The black one grows from a point; it was drawn on top of every
    // shape, so the t = 1 frame showed it, which the second key hides.
    let d = tempfile::tempdir().unwrap();
    let svg = |body: &str| {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 50 50\">{body}</svg>")
    };
    let square = |c: &str| format!("<path d=\"M10 10H40V40H10Z\" fill=\"{c}\"/>");
    let under = "<path d=\"M20 20H30V30H20Z\" fill=\"#000000\"/>";
    std::fs::write(d.path().join("a.svg"), svg(&square("#ff0000"))).unwrap();
    std::fs::write(
        d.path().join("b.svg"),
        svg(&format!("{under}{}", square("#0000ff"))),
    )
    .unwrap();
    for (a, b, out) in [("a.svg", "b.svg", "ab/"), ("b.svg", "b.svg", "bb/")] {
        run(
            d.path(),
            &["blend", a, b, "--frames", "2", "--size", "50", "-o", out],
        );
    }
    let last = png_frames(&d.path().join("ab/frame-001.png"));
    let own = png_frames(&d.path().join("bb/frame-000.png"));
    assert_eq!(
        rgb_at(&last[0], 0.5, 0.5),
        [0, 0, 255],
        "the black square shows"
    );
    assert!(last[0] == own[0], "the t = 1 frame is not the second key");
}

/// Even-odd: whether `p` is inside the ring `ring`.
fn inside(p: (f64, f64), ring: &[(f64, f64)]) -> bool {
    let mut c = false;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        if (a.1 <= p.1) != (b.1 <= p.1) && p.0 < a.0 + (p.1 - a.1) * (b.0 - a.0) / (b.1 - a.1) {
            c = !c;
        }
    }
    c
}

#[test]
fn a_six_turned_into_a_nine_turns_with_its_counter() {
    // Inter's 9 is its 6 turned by a half turn: outline and counter each turn by ±π, and
    // each took its own sign, so half way the counter lay outside the outline.
    let d = tempfile::tempdir().unwrap();
    let (six, nine) = (format!("{}#6", inter()), format!("{}#9", inter()));
    let o = run(
        d.path(),
        &[
            "blend", &six, &nine, "--t", "0.25", "--t", "0.5", "--t", "0.75",
        ],
    );
    assert!(
        !stderr(&o).contains("range of orientation"),
        "{}",
        stderr(&o)
    );
    for f in frames(&o) {
        let cs = f["contours"].as_array().unwrap();
        assert_eq!(cs.len(), 2);
        let (outer, counter) = (contour_points(&cs[0]), contour_points(&cs[1]));
        let (outer, counter) = if contour_area(&cs[0]).abs() >= contour_area(&cs[1]).abs() {
            (outer, counter)
        } else {
            (counter, outer)
        };
        let out = counter.iter().filter(|p| !inside(**p, &outer)).count();
        assert_eq!(
            out, 0,
            "t = {}: {out} points of the counter outside",
            f["t"]
        );
    }
}
