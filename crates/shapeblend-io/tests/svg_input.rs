//! SVG input: shapes, transforms, groups, `use`, selection, holes by sign, open polylines.

mod common;
use kurbo::Point;
use shapeblend_io::read_svg;
use shapeblend_io::{read_input, FillRule, IoError, ReadOptions};

fn svg(body: &str) -> String {
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" viewBox=\"0 0 100 100\">{body}</svg>")
}

fn read(body: &str) -> shapeblend_io::Drawing {
    read_svg(
        svg(body).as_bytes(),
        "test.svg",
        None,
        &ReadOptions::default(),
    )
    .expect("read")
}

fn near(a: Point, b: Point) -> bool {
    a.distance(b) < 1e-4
}

#[test]
fn mdi_icons_have_their_subpaths_as_contours() {
    // (file, contours, holes)
    for (f, n, holes) in [
        ("walk", 2, 0),
        ("run", 2, 0),
        ("human-handsup", 2, 0),
        ("human-handsdown", 2, 0),
        ("checkbox-blank-circle-outline", 2, 1),
    ] {
        let d = read_input(
            &common::spec(&format!("mdi/{f}.svg")),
            &ReadOptions::default(),
        )
        .expect(f);
        assert_eq!(d.contours.len(), n, "{f}: contours");
        assert_eq!(
            d.contours.iter().filter(|c| c.is_hole()).count(),
            holes,
            "{f}: holes"
        );
        assert!(
            d.contours.iter().all(|c| c.closed),
            "{f}: filled, so closed"
        );
        assert!(d.contours.iter().all(|c| c.points.len() >= 3));
        assert_eq!(d.view_box, kurbo::Rect::new(0.0, 0.0, 24.0, 24.0));
        assert_eq!(d.styling.shape_of.len(), n);
    }
}

#[test]
fn hole_is_inside_its_outer_contour_and_negative() {
    let d = read_input(
        &common::spec("mdi/checkbox-blank-circle-outline.svg"),
        &ReadOptions::default(),
    )
    .expect("read");
    let hole = d.contours.iter().find(|c| c.is_hole()).expect("a hole");
    let outer = d.contours.iter().find(|c| !c.is_hole()).expect("an outer");
    assert!(hole.signed_area() < 0.0 && outer.signed_area() > 0.0);
    // Radius 8 hole, radius 10 outer, both around (12, 12).
    for p in &hole.points {
        assert!((p.distance(Point::new(12.0, 12.0)) - 8.0).abs() < 0.05);
    }
    for p in &outer.points {
        assert!((p.distance(Point::new(12.0, 12.0)) - 10.0).abs() < 0.05);
    }
}

#[test]
fn fill_rule_decides_holes() {
    // Two squares drawn in the same direction.
    let d = "M10,10 L90,10 L90,90 L10,90 Z M30,30 L70,30 L70,70 L30,70 Z";
    let eo = read(&format!("<path fill-rule=\"evenodd\" d=\"{d}\"/>"));
    assert_eq!(eo.styling.shapes[0].style.fill_rule, FillRule::EvenOdd);
    assert_eq!(eo.contours.iter().filter(|c| c.is_hole()).count(), 1);
    assert!(eo.contours[1].is_hole());
    // Under nonzero the inner square is filled too: not a hole.
    let nz = read(&format!("<path d=\"{d}\"/>"));
    assert_eq!(nz.contours.iter().filter(|c| c.is_hole()).count(), 0);
    // Nonzero with the inner square reversed: a hole.
    let rev = read("<path d=\"M10,10 L90,10 L90,90 L10,90 Z M30,30 L30,70 L70,70 L70,30 Z\"/>");
    assert!(rev.contours[1].is_hole() && !rev.contours[0].is_hole());
    // Orientation is normalised but the first vertex is kept.
    assert!(near(rev.contours[1].points[0], Point::new(30.0, 30.0)));
    assert!(near(eo.contours[1].points[0], Point::new(30.0, 30.0)));
}

#[test]
fn outer_contours_are_positive_whatever_the_input_direction() {
    let cw = read("<path d=\"M10,10 L90,10 L90,90 Z\"/>");
    let ccw = read("<path d=\"M10,10 L90,90 L90,10 Z\"/>");
    assert!(cw.contours[0].signed_area() > 0.0);
    assert!(ccw.contours[0].signed_area() > 0.0);
}

#[test]
fn closing_repeat_and_duplicates_are_dropped() {
    let d = read("<path d=\"M0,0 L10,0 L10,0 L10,10 L0,10 L0,0 Z\"/>");
    assert_eq!(d.contours[0].points.len(), 4);
}

#[test]
fn transforms_groups_and_use_are_applied() {
    let d = read(
        "<defs><rect id=\"r\" width=\"10\" height=\"10\"/></defs>\
         <g transform=\"translate(50,0)\"><g transform=\"scale(2)\"><rect x=\"1\" y=\"1\" width=\"5\" height=\"5\"/></g></g>\
         <use xlink:href=\"#r\" x=\"20\" y=\"30\"/>",
    );
    assert_eq!(d.contours.len(), 2);
    let b0 = shapeblend_io::bounds(d.contours[..1].iter()).expect("bounds");
    assert!(
        (b0.x0 - 52.0).abs() < 1e-4 && (b0.x1 - 62.0).abs() < 1e-4,
        "{b0:?}"
    );
    assert!(
        (b0.y0 - 2.0).abs() < 1e-4 && (b0.y1 - 12.0).abs() < 1e-4,
        "{b0:?}"
    );
    let b1 = shapeblend_io::bounds(d.contours[1..].iter()).expect("bounds");
    assert!(
        (b1.x0 - 20.0).abs() < 1e-4 && (b1.y0 - 30.0).abs() < 1e-4,
        "{b1:?}"
    );
}

#[test]
fn every_basic_shape_element_is_read() {
    let d = read(
        "<rect x=\"1\" y=\"1\" width=\"5\" height=\"5\"/>\
         <circle cx=\"20\" cy=\"20\" r=\"5\"/>\
         <ellipse cx=\"40\" cy=\"40\" rx=\"5\" ry=\"3\"/>\
         <polygon points=\"60,60 70,60 65,70\"/>\
         <polyline points=\"0,90 10,95 20,90\" fill=\"none\" stroke=\"red\"/>\
         <line x1=\"0\" y1=\"99\" x2=\"50\" y2=\"99\" stroke=\"blue\"/>",
    );
    assert_eq!(d.contours.len(), 6);
    assert_eq!(
        d.contours.iter().map(|c| c.closed).collect::<Vec<_>>(),
        [true, true, true, true, false, false]
    );
    // The circle is flattened finely: every vertex on the circle.
    for p in &d.contours[1].points {
        assert!((p.distance(Point::new(20.0, 20.0)) - 5.0).abs() < 0.01);
    }
    assert!(d.contours[1].points.len() >= 12);
}

#[test]
fn stroked_open_subpaths_stay_open_and_closed_ones_closed() {
    let d = read(
        "<path d=\"M10,10 L50,10 L50,50 M60,60 L80,60 L80,80 Z\" fill=\"none\" stroke=\"#336699\" stroke-width=\"2\"/>",
    );
    assert_eq!(d.contours.len(), 2);
    assert!(!d.contours[0].closed);
    assert_eq!(d.contours[0].points.len(), 3);
    assert!(d.contours[1].closed);
    let st = &d.styling.shapes[0].style;
    assert!(st.fill.is_none());
    assert_eq!(
        st.stroke,
        Some(shapeblend_io::Paint::Color(shapeblend_io::Color::rgb(
            0x33, 0x66, 0x99
        )))
    );
    assert!((st.stroke_width - 2.0).abs() < 1e-6);
    // A fill closes open subpaths.
    let f = read("<path d=\"M10,10 L50,10 L50,50\"/>");
    assert!(f.contours[0].closed);
}

#[test]
fn id_selects_an_element_or_a_group() {
    let body = "<path id=\"a\" d=\"M0,0 L10,0 L10,10 Z\"/>\
                <g id=\"g\"><path d=\"M20,0 L30,0 L30,10 Z\"/><path d=\"M40,0 L50,0 L50,10 Z\"/></g>";
    let one = read_svg(
        svg(body).as_bytes(),
        "t.svg",
        Some("a"),
        &ReadOptions::default(),
    )
    .expect("a");
    assert_eq!(one.contours.len(), 1);
    assert_eq!(one.styling.shapes[0].id.as_deref(), Some("a"));
    let grp = read_svg(
        svg(body).as_bytes(),
        "t.svg",
        Some("g"),
        &ReadOptions::default(),
    )
    .expect("g");
    assert_eq!(grp.contours.len(), 2);
    assert!(grp.contours[0].points.iter().all(|p| p.x >= 20.0));
    let all = read(body);
    assert_eq!(all.contours.len(), 3);
    match read_svg(
        svg(body).as_bytes(),
        "t.svg",
        Some("nope"),
        &ReadOptions::default(),
    ) {
        Err(IoError::NoSuchId { id, .. }) => assert_eq!(id, "nope"),
        other => panic!("expected NoSuchId, got {other:?}"),
    }
    // Through read_input with a #fragment.
    let tmp = common::tmp();
    let p = tmp.path().join("doc.svg");
    std::fs::write(&p, svg(body)).expect("write");
    let d = read_input(&format!("{}#g", p.display()), &ReadOptions::default()).expect("frag");
    assert_eq!(d.contours.len(), 2);
}

#[test]
fn tolerance_controls_the_flattening() {
    let body = "<circle cx=\"50\" cy=\"50\" r=\"40\"/>";
    let coarse = read_svg(
        svg(body).as_bytes(),
        "t.svg",
        None,
        &ReadOptions {
            tolerance: Some(1.0),
        },
    )
    .expect("coarse");
    let fine = read_svg(
        svg(body).as_bytes(),
        "t.svg",
        None,
        &ReadOptions {
            tolerance: Some(0.01),
        },
    )
    .expect("fine");
    assert!(fine.contours[0].points.len() > 3 * coarse.contours[0].points.len());
    // Chord midpoints stay within the tolerance of the circle (plus the Bézier circle error).
    let pts = &coarse.contours[0].points;
    for i in 0..pts.len() {
        let m = pts[i].midpoint(pts[(i + 1) % pts.len()]);
        assert!(40.0 - m.distance(Point::new(50.0, 50.0)) <= 1.0 + 0.02);
    }
}

#[test]
fn styles_are_kept() {
    let d = read("<path d=\"M0,0 L10,0 L10,10 Z\" fill=\"#ff8000\" fill-opacity=\"0.5\" stroke=\"black\" stroke-width=\"3\"/>");
    let st = &d.styling.shapes[0].style;
    assert_eq!(
        st.fill,
        Some(shapeblend_io::Paint::Color(shapeblend_io::Color::rgb(
            255, 128, 0
        )))
    );
    assert!((st.fill_opacity - 0.5).abs() < 1e-6);
    assert!((st.stroke_width - 3.0).abs() < 1e-6);
}

fn svg_err(text: &str) -> IoError {
    match read_svg(text.as_bytes(), "bad.svg", None, &ReadOptions::default()) {
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("bad.svg: "), "{m}");
            assert!(!m.contains('\n'), "one line: {m}");
            e
        }
        Ok(d) => panic!(
            "expected an error for {text:.60}, got {} contours",
            d.contours.len()
        ),
    }
}

#[test]
fn bad_svg_inputs_give_the_right_error() {
    assert!(matches!(
        svg_err("<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0,0 L1,1\"</svg>"),
        IoError::Svg { .. }
    ));
    assert!(matches!(svg_err("not xml at all"), IoError::Svg { .. }));
    assert!(matches!(svg_err(""), IoError::Svg { .. }));
    assert!(matches!(svg_err(&svg("")), IoError::NoShapes { .. }));
    assert!(matches!(
        svg_err(&svg("<text x=\"1\" y=\"1\">only text</text>")),
        IoError::NoShapes { .. }
    ));
    // Garbage path data: usvg keeps what parses before the error (per the SVG spec), which here
    // is nothing drawable.
    assert!(matches!(
        svg_err(&svg("<path d=\"M 10 garbage L 20 20 Z\"/>")),
        IoError::NoShapes { .. }
    ));
    assert!(matches!(
        svg_err(&svg("<path d=\"@#$%\"/>")),
        IoError::NoShapes { .. }
    ));
    // Invisible and unpainted shapes do not count.
    assert!(matches!(
        svg_err(&svg("<path d=\"M0,0 L10,0 L10,10 Z\" fill=\"none\"/>")),
        IoError::NoShapes { .. }
    ));
    assert!(matches!(
        svg_err(&svg(
            "<path d=\"M0,0 L10,0 L10,10 Z\" visibility=\"hidden\"/>"
        )),
        IoError::NoShapes { .. }
    ));
    // A bad tolerance is refused, not looped on.
    assert!(matches!(
        read_svg(
            svg("<circle r=\"5\"/>").as_bytes(),
            "bad.svg",
            None,
            &ReadOptions {
                tolerance: Some(0.0)
            }
        ),
        Err(IoError::Invalid { .. })
    ));
    // Files: missing, and an unknown extension.
    let tmp = common::tmp();
    let missing = tmp.path().join("missing.svg");
    match read_input(&missing.display().to_string(), &ReadOptions::default()) {
        Err(e @ IoError::Read { .. }) => assert!(e.to_string().contains("missing.svg")),
        other => panic!("expected Read, got {other:?}"),
    }
    assert!(matches!(
        read_input("shape.bmp", &ReadOptions::default()),
        Err(IoError::Format { .. })
    ));
}

#[test]
fn a_partly_broken_path_keeps_what_parses() {
    let d = read("<path d=\"M0,0 L10,0 L10,10 L0,10 Z M 5 oops\"/>");
    assert_eq!(d.contours.len(), 1);
    assert_eq!(d.contours[0].points.len(), 4);
}

#[test]
fn viewbox_units_are_kept_even_with_a_size() {
    let d = read_svg(
        b"<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"240\" height=\"120\" viewBox=\"-10 5 24 12\">\
          <path d=\"M-10,5 L14,5 L14,17 Z\"/></svg>",
        "t.svg",
        None,
        &ReadOptions::default(),
    )
    .expect("read");
    assert_eq!(d.view_box, kurbo::Rect::new(-10.0, 5.0, 14.0, 17.0));
    let pts = &d.contours[0].points;
    assert!(near(pts[0], Point::new(-10.0, 5.0)), "{pts:?}");
    assert!(near(pts[2], Point::new(14.0, 17.0)), "{pts:?}");
}

#[test]
fn svgz_is_read() {
    use std::io::Write;
    let mut gz = Vec::new();
    {
        // A stored (uncompressed) deflate stream inside gzip, written by hand to avoid a
        // dependency: header, one final stored block, CRC-32 and size.
        let body = svg("<path d=\"M0,0 L10,0 L10,10 Z\"/>").into_bytes();
        gz.write_all(&[0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 255])
            .expect("w");
        let len = body.len() as u16;
        gz.push(1);
        gz.extend_from_slice(&len.to_le_bytes());
        gz.extend_from_slice(&(!len).to_le_bytes());
        gz.extend_from_slice(&body);
        gz.extend_from_slice(&crc32(&body).to_le_bytes());
        gz.extend_from_slice(&(body.len() as u32).to_le_bytes());
    }
    let d = read_svg(&gz, "t.svgz", None, &ReadOptions::default()).expect("svgz");
    assert_eq!(d.contours.len(), 1);
    assert_eq!(d.view_box, kurbo::Rect::new(0.0, 0.0, 100.0, 100.0));
}

fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xffff_ffffu32;
    for &b in data {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// A zero-width sliver of the kind drawing tools leave behind (`c0-.1 … l0 .6z`: every point
/// on one vertical line) fills nothing in a browser: it is left out and listed, the rest of
/// the path is read as usual.
#[test]
fn filled_subpaths_with_no_area_are_left_out_and_listed() {
    let d = read(
        "<path id=\"icon\" d=\"M10 10h60v60h-60z M51.2 7.23c0-.1 0-.2 0-.3l0 .6z M80 80h5v5h-5z\"/>\
         <path d=\"M20 90h0.5z\"/>",
    );
    assert_eq!(d.contours.len(), 2, "the square and the small square stay");
    assert_eq!(d.styling.shape_of, vec![0, 0]);
    let places: Vec<String> = d.dropped.iter().map(|x| x.to_string()).collect();
    assert_eq!(
        places,
        vec![
            "path \"icon\" subpath 2 at (51.2, 7.23)".to_string(),
            "path #1 (in document order) subpath 1 at (20, 90)".to_string(),
        ]
    );
}

/// A figure eight whose signed area cancels still fills two lobes: it is kept. So is a
/// stroked line (an open polyline), and nothing is listed.
#[test]
fn figure_eights_and_stroked_lines_are_not_dropped() {
    let d = read(
        "<path d=\"M10 10L30 30L30 10L10 30z\"/>\
         <line x1=\"0\" y1=\"50\" x2=\"40\" y2=\"50\" stroke=\"black\" fill=\"black\"/>",
    );
    assert_eq!(d.contours.len(), 2);
    assert!(d.contours[0].closed);
    assert!(!d.contours[1].closed);
    assert!(d.dropped.is_empty());
}

#[cfg(unix)]
#[test]
fn an_image_never_reads_another_file() {
    // A named pipe blocks whoever opens it for reading until a writer comes: a reader that
    // resolved the `<image>` would hang on it. The read runs on a thread and must finish.
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.svg");
    match std::process::Command::new("mkfifo").arg(&fifo).status() {
        Ok(s) if s.success() => {}
        _ => {
            println!("skipped: mkfifo is not available");
            return;
        }
    }
    let body = format!(
        "<image href=\"{0}\" width=\"4\" height=\"4\"/><image href=\"file://{0}\" width=\"4\" height=\"4\"/><path d=\"M0 0H4V4H0Z\"/>",
        fifo.display()
    );
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(read(&body).contours.len());
    });
    let contours = rx
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("the reader opened the file an <image> names");
    assert_eq!(contours, 1);
}
