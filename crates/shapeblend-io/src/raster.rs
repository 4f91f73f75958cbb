//! Rasterising with [tiny-skia](https://docs.rs/tiny-skia): a [`Scene`] into RGBA pixels.
//!
//! The scene's view is fitted into the image with [`Fit`] (uniform scale, centred, y down like
//! the user units, so nothing is flipped). Shapes are filled with their style's colour, opacity
//! and fill rule, all contours of one shape in one path so holes stay holes; strokes use the
//! style's width scaled to pixels (at least half a pixel). Everything is anti-aliased.
//! Captions are filled from glyph outlines ([`crate::caption`]; tiny-skia has no text), in the
//! same grey as the SVG writer's `<text>`.

use crate::fit::Fit;
use crate::model::{Color, Contour, Paint, Styling};
use crate::scene::{Item, Scene};
use kurbo::{Affine, Point};
use tiny_skia::{FillRule, LineCap, LineJoin, PathBuilder, Pixmap, Stroke, Transform};

/// Renders `scene` into a new image whose larger side is `size` pixels on `background`
/// (`None`: transparent). Returns `None` only if the size is absurd (tiny-skia refuses it).
pub fn render_scene(
    scene: &Scene,
    styling: &Styling,
    size: u32,
    background: Option<Color>,
) -> Option<Pixmap> {
    let fit = Fit::new(scene.view, size);
    let mut pm = Pixmap::new(fit.width, fit.height)?;
    if let Some(bg) = background {
        pm.fill(tiny_skia::Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));
    }
    let a = fit.affine();
    for item in &scene.items {
        draw_item(&mut pm, item, styling, a, fit.scale);
    }
    Some(pm)
}

/// The colour of captions (`#444`, as the SVG writer's).
const CAPTION: Color = Color::rgb(0x44, 0x44, 0x44);

fn ts_paint(c: Color, opacity: f64) -> tiny_skia::Paint<'static> {
    let mut p = tiny_skia::Paint::default();
    let alpha = (f64::from(c.a) * opacity.clamp(0.0, 1.0)).round() as u8;
    p.set_color_rgba8(c.r, c.g, c.b, alpha);
    p.anti_alias = true;
    p
}

fn build(contours: &[&Contour], a: Affine) -> Option<tiny_skia::Path> {
    let mut pb = PathBuilder::new();
    for c in contours.iter().filter(|c| !c.is_point()) {
        let mut pts = c.points.iter().map(|&p| a * p);
        let Some(first) = pts.next() else { continue };
        pb.move_to(first.x as f32, first.y as f32);
        for p in pts {
            pb.line_to(p.x as f32, p.y as f32);
        }
        if c.closed {
            pb.close();
        }
    }
    pb.finish()
}

fn draw_item(pm: &mut Pixmap, item: &Item, styling: &Styling, base: Affine, scale: f64) {
    match item {
        Item::Shapes {
            offset,
            contours,
            alpha,
            t,
        } => {
            let a = base * Affine::translate(*offset);
            let st = styling.for_contours(contours).at(*t);
            for (s, idx) in st.groups().into_iter().enumerate() {
                let cs: Vec<&Contour> = idx.iter().filter_map(|&i| contours.get(i)).collect();
                let Some(path) = build(&cs, a) else { continue };
                let style = &st.shapes[s].style;
                if let Some(f) = style.fill {
                    let rule = match style.fill_rule {
                        crate::FillRule::NonZero => FillRule::Winding,
                        crate::FillRule::EvenOdd => FillRule::EvenOdd,
                    };
                    pm.fill_path(
                        &path,
                        &ts_paint(f.color(), style.fill_opacity * alpha),
                        rule,
                        Transform::identity(),
                        None,
                    );
                }
                if let Some(sp) = style.stroke {
                    let stroke = Stroke {
                        width: ((style.stroke_width * scale) as f32).max(0.5),
                        line_cap: LineCap::Round,
                        line_join: LineJoin::Round,
                        ..Stroke::default()
                    };
                    pm.stroke_path(
                        &path,
                        &ts_paint(sp.color(), style.stroke_opacity * alpha),
                        &stroke,
                        Transform::identity(),
                        None,
                    );
                }
            }
        }
        Item::Lines {
            offset,
            lines,
            width,
            color,
        } => {
            let a = base * Affine::translate(*offset);
            let cs: Vec<Contour> = lines.iter().map(|l| Contour::open(l.clone())).collect();
            let refs: Vec<&Contour> = cs.iter().collect();
            if let Some(path) = build(&refs, a) {
                let stroke = Stroke {
                    width: ((width * scale) as f32).max(1.0),
                    line_join: LineJoin::Round,
                    line_cap: LineCap::Round,
                    ..Stroke::default()
                };
                pm.stroke_path(
                    &path,
                    &ts_paint(Paint::Color(*color).color(), 0.8),
                    &stroke,
                    Transform::identity(),
                    None,
                );
            }
        }
        Item::Label { at, text, size } => {
            let cs = crate::caption::caption_outline(text, *at, *size);
            let refs: Vec<&Contour> = cs.iter().collect();
            if let Some(path) = build(&refs, base) {
                pm.fill_path(
                    &path,
                    &ts_paint(CAPTION, 1.0),
                    FillRule::Winding,
                    Transform::identity(),
                    None,
                );
            }
        }
    }
}

/// The image as straight (not premultiplied) RGBA bytes, row by row, for the encoders.
pub fn rgba(pm: &Pixmap) -> Vec<u8> {
    let mut out = Vec::with_capacity(pm.data().len());
    for p in pm.pixels() {
        let c = p.demultiply();
        out.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    out
}

/// Encodes one image as a plain PNG.
pub fn encode_png(pm: &Pixmap) -> Result<Vec<u8>, String> {
    let mut buf = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut buf, pm.width(), pm.height());
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(&rgba(pm)).map_err(|e| e.to_string())?;
        w.finish().map_err(|e| e.to_string())?;
    }
    Ok(buf)
}

/// The point `p` (user units) in pixels of an image fitted to `scene` at `size` — for tests and
/// for callers that annotate.
pub fn to_pixels(scene: &Scene, size: u32, p: Point) -> Point {
    Fit::new(scene.view, size).affine() * p
}
