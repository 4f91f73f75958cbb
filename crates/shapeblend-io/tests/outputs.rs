//! Writers: animated SVG round trip, GIF and APNG frame counts and looping, PNG frames, JSON,
//! sheets, atomic writes.

mod common;
use kurbo::{BezPath, PathEl, Point};
use shapeblend_io::{
    read_input, write_output, Contour, FrameData, IoError, OutputOptions, Overlays, Panel,
    ReadOptions, SheetLayout, Styling,
};
use std::io::Cursor;

fn icon(name: &str) -> shapeblend_io::Drawing {
    read_input(
        &common::spec(&format!("mdi/{name}.svg")),
        &ReadOptions::default(),
    )
    .expect(name)
}

fn write(
    path: &std::path::Path,
    frames: &[FrameData],
    styling: &Styling,
    opts: &OutputOptions,
) -> Vec<std::path::PathBuf> {
    let panels = [Panel {
        label: None,
        frames,
    }];
    write_output(
        &path.display().to_string(),
        &panels,
        styling,
        opts,
        &mut |_, _| {},
    )
    .expect("write")
}

/// The `values` of every `<animate>` in an SVG, split into frames.
fn animate_values(svg: &str) -> Vec<Vec<String>> {
    svg.split("values=\"")
        .skip(1)
        .map(|rest| {
            let end = rest.find('"').expect("closing quote");
            rest[..end].split(';').map(str::to_string).collect()
        })
        .collect()
}

/// Subpaths of path data, as (points, closed).
fn subpaths(d: &str) -> Vec<(Vec<Point>, bool)> {
    let bez = BezPath::from_svg(d).expect("path data parses");
    let mut out: Vec<(Vec<Point>, bool)> = Vec::new();
    for el in bez.elements() {
        match *el {
            PathEl::MoveTo(p) => out.push((vec![p], false)),
            PathEl::LineTo(p) => out.last_mut().expect("after M").0.push(p),
            PathEl::ClosePath => out.last_mut().expect("after M").1 = true,
            _ => panic!("only M, L and Z expected"),
        }
    }
    out
}

fn commands(d: &str) -> String {
    d.chars().filter(|c| c.is_ascii_alphabetic()).collect()
}

#[test]
fn animated_svg_round_trip_within_the_printed_precision() {
    let a = icon("checkbox-blank-circle-outline");
    let frames = common::moving_frames(&a, 9);
    let tmp = common::tmp();
    let out = tmp.path().join("blend.svg");
    let opts = OutputOptions::default();
    write(&out, &frames, &a.styling, &opts);
    let svg = std::fs::read_to_string(&out).expect("read back");
    assert!(svg.contains("repeatCount=\"indefinite\""));
    assert!(svg.contains("attributeName=\"d\""));
    assert!(svg.contains("fill-rule=\"nonzero\""));
    let anims = animate_values(&svg);
    assert_eq!(anims.len(), 1, "one shape: one path with both contours");
    let values = &anims[0];
    assert_eq!(values.len(), frames.len());
    // The same command structure in every value.
    let structure = commands(&values[0]);
    assert!(values.iter().all(|v| commands(v) == structure));
    // Precision: 24-unit icon → 3 decimals → within 0.0005.
    let view = shapeblend_io::cell_view(
        &[Panel {
            label: None,
            frames: &frames,
        }],
        &Overlays::default(),
        opts.margin,
    );
    let decimals = shapeblend_io::precision_for(view);
    assert_eq!(decimals, 3);
    let half_step = 0.5 * 10f64.powi(-(decimals as i32)) + 1e-12;
    for (f, v) in frames.iter().zip(values) {
        let subs = subpaths(v);
        assert_eq!(subs.len(), f.contours.len());
        for (c, (pts, closed)) in f.contours.iter().zip(&subs) {
            assert_eq!(c.closed, *closed);
            assert_eq!(c.points.len(), pts.len());
            for (p, q) in c.points.iter().zip(pts) {
                assert!((p.x - q.x).abs() <= half_step && (p.y - q.y).abs() <= half_step);
            }
        }
    }
    // usvg reads the file (the static d is frame 0) with the same contours and hole.
    let back = read_input(&out.display().to_string(), &ReadOptions::default()).expect("usvg");
    assert_eq!(back.contours.len(), 2);
    assert_eq!(back.contours.iter().filter(|c| c.is_hole()).count(), 1);
    for (c, d) in frames[0].contours.iter().zip(&back.contours) {
        assert_eq!(c.points.len(), d.points.len());
        for (p, q) in c.points.iter().zip(&d.points) {
            // usvg stores f32: allow that on top of the printed precision.
            assert!(p.distance(*q) < 2.0 * half_step + 1e-4, "{p:?} vs {q:?}");
        }
    }
}

#[test]
fn open_polylines_stay_open_through_read_and_write() {
    let tmp = common::tmp();
    let src = tmp.path().join("stroke.svg");
    std::fs::write(
        &src,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\
         <path d=\"M10,80 L30,20 L50,80 L70,20\" fill=\"none\" stroke=\"#c00\" stroke-width=\"4\"/></svg>",
    )
    .expect("write src");
    let d = read_input(&src.display().to_string(), &ReadOptions::default()).expect("read");
    assert_eq!(d.contours.len(), 1);
    assert!(!d.contours[0].closed);
    let frames = common::moving_frames(&d, 5);
    let out = tmp.path().join("out.svg");
    write(&out, &frames, &d.styling, &OutputOptions::default());
    let svg = std::fs::read_to_string(&out).expect("svg");
    assert!(svg.contains("fill=\"none\"") && svg.contains("stroke=\"#cc0000\""));
    for v in &animate_values(&svg)[0] {
        assert!(!v.contains('Z'), "open polyline got closed: {v}");
        assert_eq!(subpaths(v)[0].0.len(), 4);
    }
    let back = read_input(&out.display().to_string(), &ReadOptions::default()).expect("re-read");
    assert_eq!(back.contours.len(), 1);
    assert!(!back.contours[0].closed);
    assert_eq!(back.contours[0].points.len(), 4);
    // Both keys come back: first and last frame of the JSON output.
    let json = tmp.path().join("out.json");
    write(&json, &frames, &d.styling, &OutputOptions::default());
    let fr =
        shapeblend_io::frames_from_json(&std::fs::read_to_string(&json).expect("json"), "out.json")
            .expect("frames");
    assert_eq!(fr, frames);
    assert!(!fr[0].contours[0].closed && !fr[4].contours[0].closed);
}

#[test]
fn gif_has_every_frame_and_loops() {
    let a = icon("walk");
    let frames = common::moving_frames(&a, 7);
    let tmp = common::tmp();
    let out = tmp.path().join("walk.gif");
    let opts = OutputOptions {
        size: 96,
        fps: 10.0,
        ..OutputOptions::default()
    };
    let panels = [Panel {
        label: None,
        frames: &frames,
    }];
    let mut calls = Vec::new();
    write_output(
        &out.display().to_string(),
        &panels,
        &a.styling,
        &opts,
        &mut |done, total| calls.push((done, total)),
    )
    .expect("gif");
    assert_eq!(calls.last(), Some(&(7, 7)));
    assert_eq!(calls.len(), 7);
    let bytes = std::fs::read(&out).expect("read");
    let mut dopts = gif::DecodeOptions::new();
    dopts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = dopts.read_info(Cursor::new(bytes)).expect("decode");
    let mut n = 0;
    let mut sizes = Vec::new();
    while let Some(f) = dec.read_next_frame().expect("frame") {
        n += 1;
        assert_eq!(f.delay, 10);
        sizes.push((f.width, f.height));
    }
    assert_eq!(n, 7);
    assert_eq!(dec.repeat(), gif::Repeat::Infinite);
    assert!(sizes.iter().all(|&(w, h)| w.max(h) == 96));
}

#[test]
fn apng_has_every_frame_and_loops() {
    let a = icon("run");
    let frames = common::moving_frames(&a, 6);
    let tmp = common::tmp();
    let out = tmp.path().join("run.png");
    let opts = OutputOptions {
        size: 64,
        fps: 20.0,
        background: None,
        ..OutputOptions::default()
    };
    write(&out, &frames, &a.styling, &opts);
    let dec = png::Decoder::new(Cursor::new(std::fs::read(&out).expect("read")));
    let mut reader = dec.read_info().expect("png");
    let ac = reader.info().animation_control.expect("acTL");
    assert_eq!(ac.num_frames, 6);
    assert_eq!(ac.num_plays, 0);
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let mut n = 0;
    let mut transparent_corner = true;
    while reader.next_frame(&mut buf).is_ok() {
        n += 1;
        let fc = reader.info().frame_control.expect("fcTL");
        assert_eq!((fc.delay_num, fc.delay_den), (50, 1000));
        transparent_corner &= buf[3] == 0;
    }
    assert_eq!(n, 6);
    assert!(transparent_corner, "background None is transparent");
}

#[test]
fn one_frame_png_is_a_plain_png() {
    let a = icon("walk");
    let frames = common::moving_frames(&a, 1);
    let tmp = common::tmp();
    let out = tmp.path().join("still.png");
    write(&out, &frames, &a.styling, &OutputOptions::default());
    let dec = png::Decoder::new(Cursor::new(std::fs::read(&out).expect("read")));
    let r = dec.read_info().expect("png");
    assert!(r.info().animation_control.is_none());
    assert_eq!(r.info().height, 480);
}

#[test]
fn png_frames_into_a_folder_or_a_pattern() {
    let a = icon("human-handsup");
    let frames = common::moving_frames(&a, 4);
    let tmp = common::tmp();
    let opts = OutputOptions {
        size: 32,
        ..OutputOptions::default()
    };
    let dir = tmp.path().join("frames");
    let written = write(&tmp.path().join("frames/"), &frames, &a.styling, &opts);
    assert_eq!(written.len(), 4);
    assert!(dir.join("frame-000.png").is_file() && dir.join("frame-003.png").is_file());
    let pattern = tmp.path().join("f-%02d.png");
    let written = write(&pattern, &frames, &a.styling, &opts);
    assert_eq!(written.len(), 4);
    for k in 0..4 {
        let p = tmp.path().join(format!("f-{k:02}.png"));
        let dec = png::Decoder::new(Cursor::new(std::fs::read(&p).expect("frame")));
        let r = dec.read_info().expect("png");
        assert!(r.info().animation_control.is_none());
        assert_eq!(r.info().width.max(r.info().height), 32);
    }
    // No temporary files left behind.
    let names: Vec<String> = std::fs::read_dir(tmp.path())
        .expect("ls")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 5, "{names:?}");
}

#[test]
fn sheets_grid_onion_and_comparison() {
    let a = icon("walk");
    let b = icon("run");
    let fa = common::moving_frames(&a, 6);
    let fb = common::moving_frames(&b, 6);
    let tmp = common::tmp();
    let grid = tmp.path().join("grid.svg");
    let opts = OutputOptions {
        sheet: Some(SheetLayout::Grid { columns: None }),
        ..OutputOptions::default()
    };
    write(&grid, &fa, &a.styling, &opts);
    let svg = std::fs::read_to_string(&grid).expect("grid");
    assert!(!svg.contains("<animate"));
    // One <path> per shape per frame (walk is one element with two subpaths).
    assert_eq!(svg.matches("<path").count(), 6);
    assert_eq!(svg.matches(" Z").count(), 6 * 2);
    // Two rows with labels, overlays (keys and paths).
    let cmp = tmp.path().join("compare.svg");
    let panels = [
        Panel {
            label: Some("intrinsic"),
            frames: &fa,
        },
        Panel {
            label: Some("linear"),
            frames: &fb,
        },
    ];
    let opts = OutputOptions {
        sheet: Some(SheetLayout::Grid { columns: None }),
        overlays: Overlays {
            keys: vec![fa[0].contours.clone(), fa[5].contours.clone()],
            paths_every: Some(5),
        },
        ..OutputOptions::default()
    };
    write_output(
        &cmp.display().to_string(),
        &panels,
        &a.styling,
        &opts,
        &mut |_, _| {},
    )
    .expect("compare");
    let svg = std::fs::read_to_string(&cmp).expect("compare");
    assert!(svg.contains(">intrinsic</text>") && svg.contains(">linear</text>"));
    assert!(svg.contains("stroke=\"#d62728\""), "trajectories drawn");
    assert!(svg.contains("fill-opacity=\"0.18\""), "keys ghosted");
    // The same sheet as a PNG.
    let png_out = tmp.path().join("compare.png");
    write_output(
        &png_out.display().to_string(),
        &panels,
        &a.styling,
        &opts,
        &mut |_, _| {},
    )
    .expect("png sheet");
    let dec = png::Decoder::new(Cursor::new(std::fs::read(&png_out).expect("png")));
    let r = dec.read_info().expect("png");
    assert!(r.info().animation_control.is_none());
    assert!(
        r.info().width > r.info().height,
        "two rows of six tall cells"
    );
    std::fs::create_dir_all(concat!(env!("CARGO_TARGET_TMPDIR"), "/look")).expect("dir");
    std::fs::copy(
        &png_out,
        concat!(env!("CARGO_TARGET_TMPDIR"), "/look/compare.png"),
    )
    .expect("copy");
    // Onion skin: one cell with all frames.
    let onion = tmp.path().join("onion.svg");
    let opts = OutputOptions {
        sheet: Some(SheetLayout::Onion),
        ..OutputOptions::default()
    };
    write(&onion, &fa, &a.styling, &opts);
    let svg = std::fs::read_to_string(&onion).expect("onion");
    assert_eq!(svg.matches("<path").count(), 6);
    assert!(svg.contains("fill-opacity=\"0.15\""));
}

#[test]
fn animated_comparison_puts_panels_side_by_side() {
    let a = icon("walk");
    let fa = common::moving_frames(&a, 4);
    let tmp = common::tmp();
    let out = tmp.path().join("cmp.svg");
    let panels = [
        Panel {
            label: Some("intrinsic"),
            frames: &fa,
        },
        Panel {
            label: Some("linear"),
            frames: &fa,
        },
    ];
    write_output(
        &out.display().to_string(),
        &panels,
        &a.styling,
        &OutputOptions::default(),
        &mut |_, _| {},
    )
    .expect("write");
    let svg = std::fs::read_to_string(&out).expect("svg");
    let anims = animate_values(&svg);
    assert_eq!(anims.len(), 2);
    // The second panel is the first shifted right.
    let p0 = subpaths(&anims[0][0])[0].0[0];
    let p1 = subpaths(&anims[1][0])[0].0[0];
    assert!(
        p1.x > p0.x + 10.0 && (p1.y - p0.y).abs() < 1e-9,
        "{p0:?} {p1:?}"
    );
}

#[test]
fn failures_leave_no_partial_file_and_never_clobber() {
    let a = icon("walk");
    let tmp = common::tmp();
    let out = tmp.path().join("keep.gif");
    std::fs::write(&out, b"precious").expect("write");
    let empty: Vec<FrameData> = Vec::new();
    let panels = [Panel {
        label: None,
        frames: &empty,
    }];
    let r = write_output(
        &out.display().to_string(),
        &panels,
        &a.styling,
        &OutputOptions::default(),
        &mut |_, _| {},
    );
    assert!(matches!(r, Err(IoError::Invalid { .. })));
    assert_eq!(std::fs::read(&out).expect("still there"), b"precious");
    // Mismatched frames are refused before anything is written.
    let frames = vec![
        FrameData {
            t: 0.0,
            contours: a.contours.clone(),
        },
        FrameData {
            t: 1.0,
            contours: vec![Contour::closed(vec![Point::ZERO; 3])],
        },
    ];
    let panels = [Panel {
        label: None,
        frames: &frames,
    }];
    let r = write_output(
        &out.display().to_string(),
        &panels,
        &a.styling,
        &OutputOptions::default(),
        &mut |_, _| {},
    );
    match r {
        Err(e @ IoError::Invalid { .. }) => {
            assert!(e.to_string().contains("frame 1 has 1 contours"))
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
    assert_eq!(std::fs::read(&out).expect("still there"), b"precious");
    // A folder that does not exist: error naming the file, nothing created.
    let missing = tmp.path().join("no/such/dir/x.svg");
    let ok_frames = common::moving_frames(&a, 2);
    let panels = [Panel {
        label: None,
        frames: &ok_frames,
    }];
    let r = write_output(
        &missing.display().to_string(),
        &panels,
        &a.styling,
        &OutputOptions::default(),
        &mut |_, _| {},
    );
    match r {
        Err(e @ IoError::Write { .. }) => assert!(e.to_string().contains("x.svg")),
        other => panic!("expected Write, got {other:?}"),
    }
    // overwrite: false refuses to replace.
    let r = write_output(
        &out.display().to_string(),
        &panels,
        &a.styling,
        &OutputOptions {
            overwrite: false,
            ..OutputOptions::default()
        },
        &mut |_, _| {},
    );
    assert!(matches!(r, Err(IoError::Invalid { .. })));
    assert_eq!(std::fs::read(&out).expect("still there"), b"precious");
    // Only the file we made is in the folder: no temporaries.
    assert_eq!(std::fs::read_dir(tmp.path()).expect("ls").count(), 1);
    // An unknown extension.
    assert!(matches!(
        shapeblend_io::OutputKind::from_name("x.bmp"),
        Err(IoError::Format { .. })
    ));
}

#[cfg(unix)]
#[test]
fn written_files_get_ordinary_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let tmp = common::tmp();
    let p = tmp.path().join("a.json");
    shapeblend_io::write_atomic(&p, b"{}").expect("write");
    let mode = std::fs::metadata(&p).expect("meta").permissions().mode() & 0o777;
    // The same as a plain File::create under the current umask, not the temp file's 0600.
    let reference = tmp.path().join("reference");
    std::fs::File::create(&reference).expect("create");
    let want = std::fs::metadata(&reference)
        .expect("meta")
        .permissions()
        .mode()
        & 0o777;
    assert_eq!(mode, want, "mode {mode:o}, File::create gives {want:o}");
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o640)).expect("chmod");
    shapeblend_io::write_atomic(&p, b"[]").expect("rewrite");
    let mode = std::fs::metadata(&p).expect("meta").permissions().mode() & 0o777;
    assert_eq!(mode, 0o640, "replacing keeps the mode");
    assert_eq!(std::fs::read(&p).expect("read"), b"[]");
}
