//! SVG in, through [usvg](https://docs.rs/usvg) 0.50.
//!
//! usvg resolves what an SVG file means — every shape element (`path`, `rect`, `circle`,
//! `ellipse`, `line`, `polyline`, `polygon`), nested groups, `use`, CSS and presentation
//! attributes — into a tree of paths with absolute transforms. usvg folds the root `viewBox`
//! into those transforms (mapping it onto `width`×`height`); this reader undoes that mapping, so
//! coordinates are in the root **viewBox's user units** and [`Drawing::view_box`] is the viewBox
//! (the `width`×`height` rectangle when there is none). Writing the frames back as SVG with that
//! viewBox therefore reproduces the input's numbers. Text is not read (usvg's `text` feature is
//! off).
//!
//! Every visible path in document order becomes contours, with its absolute transform applied
//! and its curves flattened with [`kurbo::flatten`] at the tolerance of [`ReadOptions`]:
//!
//! * a path with a fill: every subpath is a closed contour (a fill closes open subpaths);
//! * a path with only a stroke: a subpath with `Z` is a closed contour, one without is an open
//!   polyline (`closed: false`);
//! * a path with neither is skipped;
//! * a filled subpath with fewer than 3 distinct points (no area) is kept as an open polyline if
//!   the path has a stroke (e.g. `<line>`), dropped otherwise.
//!
//! Consecutive duplicate points and the closing repeat are dropped; then, per path, the fill
//! rule decides which closed contours are holes and [`crate::geom::orient_for_fill`] makes outer
//! contours positive and holes negative.
//!
//! `file.svg#id` reads only the element with that id (a group: all its descendants).

use crate::error::IoError;
use crate::geom;
use crate::model::{Color, Contour, Drawing, FillRule, Paint, Shape, Style, Styling};
use crate::output::ReadOptions;
use kurbo::{Affine, BezPath, PathEl, Point, Rect};
use usvg::tiny_skia_path::PathSegment;

/// The default flattening tolerance relative to the view box: `1e-3` × its diagonal
/// (0.034 units for a 24×24 icon, about 1 px on a 1000 px drawing). Small enough that the
/// polygon is indistinguishable from the curve at any size the view box is shown at, and
/// scale-free, so a font in 2048 units and an icon in 24 units get the same relative detail.
pub const DEFAULT_RELATIVE_TOLERANCE: f64 = 1e-3;

/// Reads an SVG file; `id` selects one element (see the module docs). `label` names the file
/// in errors.
pub fn read_svg_file(
    path: &std::path::Path,
    label: &str,
    id: Option<&str>,
    opts: &ReadOptions,
) -> Result<Drawing, IoError> {
    let data = std::fs::read(path).map_err(|source| IoError::Read {
        path: label.to_string(),
        source,
    })?;
    read_svg(&data, label, id, opts)
}

/// Reads SVG (or gzip-compressed SVGZ) from bytes; `label` names the file in errors.
pub fn read_svg(
    data: &[u8],
    label: &str,
    id: Option<&str>,
    opts: &ReadOptions,
) -> Result<Drawing, IoError> {
    let uopts = usvg::Options::default();
    let tree = usvg::Tree::from_data(data, &uopts).map_err(|e| IoError::Svg {
        path: label.to_string(),
        msg: e.to_string(),
    })?;
    let size = tree.size();
    let (w, h) = (f64::from(size.width()), f64::from(size.height()));
    // usvg folds the root viewBox into the transforms; undo that so coordinates stay the file's.
    let (view_box, undo) =
        root_view_box(data, w, h).unwrap_or((Rect::new(0.0, 0.0, w, h), Affine::IDENTITY));
    let tolerance = opts
        .tolerance
        .unwrap_or_else(|| DEFAULT_RELATIVE_TOLERANCE * view_box.width().hypot(view_box.height()));
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(IoError::Invalid {
            path: label.to_string(),
            msg: format!("tolerance {tolerance} must be a positive number"),
        });
    }

    let mut paths: Vec<&usvg::Path> = Vec::new();
    match id {
        Some(id) => {
            let node = tree.node_by_id(id).ok_or_else(|| IoError::NoSuchId {
                path: label.to_string(),
                id: id.to_string(),
            })?;
            collect_node(node, &mut paths);
        }
        None => collect_group(tree.root(), &mut paths),
    }

    let mut contours = Vec::new();
    let mut styling = Styling::default();
    for p in paths {
        let (mut cs, style) = convert_path(p, undo, tolerance);
        if cs.is_empty() {
            continue;
        }
        let rule = if style.fill.is_some() {
            style.fill_rule
        } else {
            FillRule::EvenOdd
        };
        geom::orient_for_fill(&mut cs, rule);
        let shape = styling.shapes.len();
        styling.shapes.push(Shape {
            id: (!p.id().is_empty()).then(|| p.id().to_string()),
            style,
        });
        styling
            .shape_of
            .extend(std::iter::repeat_n(shape, cs.len()));
        contours.extend(cs);
    }
    if contours.is_empty() {
        return Err(IoError::NoShapes {
            path: label.to_string(),
            msg: match id {
                Some(id) => format!("element \"{id}\" has no visible filled or stroked path"),
                None => "no visible filled or stroked path with at least 2 distinct points".into(),
            },
        });
    }
    Ok(Drawing {
        contours,
        styling,
        view_box,
    })
}

/// The root `viewBox` (in the file's user units) and the inverse of the transform usvg applied
/// to fit it into the document size (`preserveAspectRatio` included). `None` without a viewBox.
fn root_view_box(data: &[u8], w: f64, h: f64) -> Option<(Rect, Affine)> {
    let unzipped;
    let bytes = if data.starts_with(&[0x1f, 0x8b]) {
        unzipped = usvg::decompress_svgz(data).ok()?;
        &unzipped[..]
    } else {
        data
    };
    let text = std::str::from_utf8(bytes).ok()?;
    let doc = usvg::roxmltree::Document::parse(text).ok()?;
    let root = doc.root_element();
    let vb: svgtypes::ViewBox = root.attribute("viewBox")?.parse().ok()?;
    if !(vb.w > 0.0 && vb.h > 0.0) {
        return None;
    }
    let aspect: svgtypes::AspectRatio = root
        .attribute("preserveAspectRatio")
        .and_then(|a| a.parse().ok())
        .unwrap_or_default();
    let (mut sx, mut sy) = (w / vb.w, h / vb.h);
    if aspect.align != svgtypes::Align::None {
        let s = if aspect.slice { sx.max(sy) } else { sx.min(sy) };
        (sx, sy) = (s, s);
    }
    let (x, y) = (-vb.x * sx, -vb.y * sy);
    let (rw, rh) = (w - vb.w * sx, h - vb.h * sy);
    use svgtypes::Align as A;
    let tx = match aspect.align {
        A::None | A::XMinYMin | A::XMinYMid | A::XMinYMax => x,
        A::XMidYMin | A::XMidYMid | A::XMidYMax => x + rw / 2.0,
        A::XMaxYMin | A::XMaxYMid | A::XMaxYMax => x + rw,
    };
    let ty = match aspect.align {
        A::None | A::XMinYMin | A::XMidYMin | A::XMaxYMin => y,
        A::XMinYMid | A::XMidYMid | A::XMaxYMid => y + rh / 2.0,
        A::XMinYMax | A::XMidYMax | A::XMaxYMax => y + rh,
    };
    let fit = Affine::new([sx, 0.0, 0.0, sy, tx, ty]);
    Some((
        Rect::new(vb.x, vb.y, vb.x + vb.w, vb.y + vb.h),
        fit.inverse(),
    ))
}

fn collect_node<'a>(node: &'a usvg::Node, out: &mut Vec<&'a usvg::Path>) {
    match node {
        usvg::Node::Group(g) => collect_group(g, out),
        usvg::Node::Path(p) => out.push(p),
        usvg::Node::Image(_) | usvg::Node::Text(_) => {}
    }
}

fn collect_group<'a>(g: &'a usvg::Group, out: &mut Vec<&'a usvg::Path>) {
    for child in g.children() {
        collect_node(child, out);
    }
}

fn to_affine(t: usvg::Transform) -> Affine {
    Affine::new([
        f64::from(t.sx),
        f64::from(t.ky),
        f64::from(t.kx),
        f64::from(t.sy),
        f64::from(t.tx),
        f64::from(t.ty),
    ])
}

fn pt(p: usvg::tiny_skia_path::Point) -> Point {
    Point::new(f64::from(p.x), f64::from(p.y))
}

fn paint(p: &usvg::Paint) -> Paint {
    match p {
        usvg::Paint::Color(c) => Paint::Color(Color::rgb(c.red, c.green, c.blue)),
        _ => Paint::Other,
    }
}

/// Converts one usvg path to contours (in absolute coordinates) and its style.
fn convert_path(p: &usvg::Path, undo: Affine, tolerance: f64) -> (Vec<Contour>, Style) {
    let mut style = Style {
        fill: None,
        ..Style::default()
    };
    if !p.is_visible() || (p.fill().is_none() && p.stroke().is_none()) {
        return (Vec::new(), style);
    }
    let affine = undo * to_affine(p.abs_transform());
    if let Some(f) = p.fill() {
        style.fill = Some(paint(f.paint()));
        style.fill_opacity = f64::from(f.opacity().get());
        style.fill_rule = match f.rule() {
            usvg::FillRule::NonZero => FillRule::NonZero,
            usvg::FillRule::EvenOdd => FillRule::EvenOdd,
        };
    }
    if let Some(s) = p.stroke() {
        style.stroke = Some(paint(s.paint()));
        style.stroke_opacity = f64::from(s.opacity().get());
        style.stroke_width = f64::from(s.width().get()) * affine.determinant().abs().sqrt();
    }
    let filled = p.fill().is_some();
    let stroked = p.stroke().is_some();

    let mut bez = BezPath::new();
    for seg in p.data().segments() {
        match seg {
            PathSegment::MoveTo(a) => bez.move_to(pt(a)),
            PathSegment::LineTo(a) => bez.line_to(pt(a)),
            PathSegment::QuadTo(a, b) => bez.quad_to(pt(a), pt(b)),
            PathSegment::CubicTo(a, b, c) => bez.curve_to(pt(a), pt(b), pt(c)),
            PathSegment::Close => bez.close_path(),
        }
    }
    bez.apply_affine(affine);

    let mut contours = Vec::new();
    let mut current: Vec<Point> = Vec::new();
    let eps = tolerance * 1e-3;
    let finish = |points: &mut Vec<Point>, closed: bool, out: &mut Vec<Contour>| {
        let mut pts = std::mem::take(points);
        let mut closed = closed || filled;
        geom::dedup(&mut pts, closed, eps);
        if closed && pts.len() < 3 && stroked {
            // A filled line (e.g. `<line>`) has no area; its stroke is an open polyline.
            closed = false;
        }
        let min = if closed { 3 } else { 2 };
        if pts.len() >= min {
            out.push(Contour {
                points: pts,
                closed,
            });
        }
    };
    kurbo::flatten(bez, tolerance, |el| match el {
        PathEl::MoveTo(a) => {
            if !current.is_empty() {
                finish(&mut current, false, &mut contours);
            }
            current.push(a);
        }
        PathEl::LineTo(a) => current.push(a),
        PathEl::ClosePath => finish(&mut current, true, &mut contours),
        // flatten only emits the three above.
        PathEl::QuadTo(_, a) | PathEl::CurveTo(_, _, a) => current.push(a),
    });
    if !current.is_empty() {
        finish(&mut current, false, &mut contours);
    }
    (contours, style)
}
