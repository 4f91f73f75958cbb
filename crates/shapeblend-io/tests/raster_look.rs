//! Structural checks of rendered pictures: fitted, not upside down, holes empty.

mod common;
use kurbo::Point;
use shapeblend_io::{animation_frame, cell_view, Panel};
use shapeblend_io::{read_input, FrameData, Overlays, ReadOptions};

fn luma(pm: &tiny_skia::Pixmap, p: Point) -> u8 {
    let c = pm
        .pixel(p.x.round() as u32, p.y.round() as u32)
        .expect("pixel in range")
        .demultiply();
    ((u16::from(c.red()) + u16::from(c.green()) + u16::from(c.blue())) / 3) as u8
}

#[test]
fn ring_icon_renders_filled_with_an_empty_hole_and_the_right_way_up() {
    let d = read_input(
        &common::spec("mdi/checkbox-blank-circle-outline.svg"),
        &ReadOptions::default(),
    )
    .expect("read");
    let frames = vec![FrameData {
        t: 0.0,
        contours: d.contours.clone(),
    }];
    let panels = [Panel {
        label: None,
        frames: &frames,
    }];
    let ov = Overlays::default();
    let cell = cell_view(&panels, &ov, 0.05);
    let scene = animation_frame(&panels, 0, &ov, cell);
    let pm =
        shapeblend_io::render_scene(&scene, &d.styling, 200, Some(shapeblend_io::Color::WHITE))
            .expect("render");
    assert_eq!((pm.width(), pm.height()), (200, 200));
    let px = |x, y| shapeblend_io::to_pixels(&scene, 200, Point::new(x, y));
    // Centre of the hole (12, 12) is background; the ring at radius 9 is ink.
    assert!(luma(&pm, px(12.0, 12.0)) > 240, "hole is filled");
    assert!(luma(&pm, px(12.0, 3.0)) < 20, "ring top missing");
    assert!(luma(&pm, px(21.0, 12.0)) < 20, "ring right missing");
    // Corners outside the ring are background.
    assert!(luma(&pm, Point::new(2.0, 2.0)) > 240);
    // Fitted: the ring (2..22) spans most of the picture, margin 5% of 20 units each side.
    let left = px(2.0, 12.0);
    assert!(
        (left.x - 200.0 * 1.0 / 22.0).abs() < 1.5,
        "left edge at {left:?}"
    );
    std::fs::create_dir_all(concat!(env!("CARGO_TARGET_TMPDIR"), "/look")).expect("dir");
    let png = shapeblend_io::encode_png(&pm).expect("png");
    std::fs::write(concat!(env!("CARGO_TARGET_TMPDIR"), "/look/ring.png"), png).expect("write");
}

#[test]
fn walk_icon_has_its_head_at_the_top() {
    let d = read_input(&common::spec("mdi/walk.svg"), &ReadOptions::default()).expect("read");
    let frames = vec![FrameData {
        t: 0.0,
        contours: d.contours.clone(),
    }];
    let panels = [Panel {
        label: None,
        frames: &frames,
    }];
    let ov = Overlays::default();
    let cell = cell_view(&panels, &ov, 0.05);
    let scene = animation_frame(&panels, 0, &ov, cell);
    let pm =
        shapeblend_io::render_scene(&scene, &d.styling, 240, Some(shapeblend_io::Color::WHITE))
            .expect("render");
    let px = |x, y| shapeblend_io::to_pixels(&scene, 240, Point::new(x, y));
    // The head is the circle centred at (14, 2) in SVG units: near the top of the image.
    let head = px(14.0, 2.0);
    assert!(head.y < 40.0, "head at {head:?}");
    assert!(luma(&pm, head) < 20, "head not drawn at the top");
    // The top row, in the margin above the head, is background; the feet are at the bottom.
    assert!(luma(&pm, Point::new(head.x, 1.0)) > 240);
    let foot = px(6.9, 21.9);
    assert!(
        foot.y > 200.0 && luma(&pm, Point::new(foot.x, foot.y - 1.0)) < 60,
        "foot at {foot:?}"
    );
    let png = shapeblend_io::encode_png(&pm).expect("png");
    std::fs::create_dir_all(concat!(env!("CARGO_TARGET_TMPDIR"), "/look")).expect("dir");
    std::fs::write(concat!(env!("CARGO_TARGET_TMPDIR"), "/look/walk.png"), png).expect("write");
}
