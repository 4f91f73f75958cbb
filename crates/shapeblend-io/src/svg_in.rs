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
//! and its curves flattened at uniform parameter steps, as many as the chord-error bound needs
//! for the tolerance of [`ReadOptions`] (the same bounds as the font reader; the count is known
//! before any point is made, so a hostile file cannot ask for billions, see
//! [`MAX_FLATTENED_POINTS`]):
//!
//! * a path with a fill: every subpath is a closed contour (a fill closes open subpaths);
//! * a path with only a stroke: a subpath with `Z` is a closed contour, one without is an open
//!   polyline (`closed: false`);
//! * a path with neither is skipped;
//! * a filled subpath with no area — fewer than 3 distinct points, or every point within the
//!   merge distance (`tolerance × 10⁻³`) of one line ([`geom::has_no_area`]) — is kept as an
//!   open polyline if the path has a stroke (e.g. `<line>`); otherwise it draws nothing in a
//!   browser and is left out, listed in [`Drawing::dropped`] (the zero-width slivers that
//!   drawing tools leave behind would otherwise make the whole icon unusable).
//!
//! Consecutive duplicate points and the closing repeat are dropped; then, per path, the fill
//! rule decides which closed contours are holes and [`crate::geom::orient_for_fill`] makes outer
//! contours positive and holes negative.
//!
//! `file.svg#id` reads only the element with that id (a group: all its descendants).

use crate::error::IoError;
use crate::geom;
use crate::model::{Color, Contour, Drawing, FillRule, NoArea, Paint, Shape, Style, Styling};
use crate::output::ReadOptions;
use kurbo::{Affine, BezPath, ParamCurve, PathEl, Point, Rect};
use usvg::tiny_skia_path::PathSegment;

/// The default flattening tolerance relative to the view box: `1e-3` × its diagonal
/// (0.034 units for a 24×24 icon, about 1 px on a 1000 px drawing). Small enough that the
/// polygon is indistinguishable from the curve at any size the view box is shown at, and
/// scale-free, so a font in 2048 units and an icon in 24 units get the same relative detail.
pub const DEFAULT_RELATIVE_TOLERANCE: f64 = 1e-3;

/// Most points one SVG file may flatten to (all paths together). A curve whose coordinates are
/// huge compared with the tolerance (`1e22` in a 24-unit icon) would otherwise flatten to
/// billions of points and exhaust memory; the reader counts the points before making them and
/// refuses.
pub const MAX_FLATTENED_POINTS: usize = 4_000_000;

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
    check_arcs(data).map_err(|msg| IoError::Invalid {
        path: label.to_string(),
        msg,
    })?;
    // Outlines come from paths only (images and text are skipped below), so an `<image>` is
    // never resolved: no other file is read, whatever its `href` names (the studio serves
    // uploaded SVGs and must not touch the file system for them).
    let uopts = usvg::Options {
        image_href_resolver: usvg::ImageHrefResolver {
            resolve_data: Box::new(|_, _, _| None),
            resolve_string: Box::new(|_, _| None),
        },
        ..usvg::Options::default()
    };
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
    let mut budget = MAX_FLATTENED_POINTS as f64;
    let mut dropped = Vec::new();
    for (k, p) in paths.into_iter().enumerate() {
        let name = if p.id().is_empty() {
            format!("#{k} (in document order)")
        } else {
            format!("\"{}\"", p.id())
        };
        let (mut cs, style, flat) =
            convert_path(p, undo, tolerance, &mut budget).map_err(|why| IoError::Invalid {
                path: label.to_string(),
                msg: format!("path {name}: {why}"),
            })?;
        dropped.extend(flat.into_iter().map(|(subpath, at)| NoArea {
            place: format!("path {name} subpath {}", subpath + 1),
            at,
        }));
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
        styling.shapes.push(Shape::new(
            (!p.id().is_empty()).then(|| p.id().to_string()),
            style,
        ));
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
        dropped,
    })
}

/// Most cubic pieces the arcs (`A`/`a`) of one file's path data may become (each `<use>` may
/// convert them again, so the count is multiplied by one plus the number of `<use>` elements).
pub const MAX_ARC_PIECES: f64 = 1_000_000.0;

/// Most cubic pieces one arc may become. svgtypes hands an arc's cubics out of a buffer from
/// its front, which costs time quadratic in their number (85 000 pieces took over 10 s), so
/// one arc is held to far fewer; that still allows radii up to about 4e20 units.
pub const MAX_PIECES_PER_ARC: f64 = 4096.0;

/// usvg turns every arc of path data into cubics while parsing, as many as the arc's radius
/// asks for at a fixed tolerance of 0.1 (kurbo's `Arc::append_iter`): an arc to a point at
/// 1e56 becomes billions of cubics before this reader sees anything. So count them first,
/// the same way, and refuse absurd path data. Documents that do not parse are left to usvg
/// (which gives the error).
fn check_arcs(data: &[u8]) -> Result<(), String> {
    use svgtypes::PathSegment as S;
    let unzipped;
    let bytes = if data.starts_with(&[0x1f, 0x8b]) {
        match usvg::decompress_svgz(data) {
            Ok(u) => {
                unzipped = u;
                &unzipped[..]
            }
            Err(_) => return Ok(()),
        }
    } else {
        data
    };
    let Ok(text) = std::str::from_utf8(bytes) else {
        return Ok(());
    };
    let Ok(doc) = usvg::roxmltree::Document::parse(text) else {
        return Ok(());
    };
    let uses = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "use")
        .count() as f64;
    let mut pieces = 0.0;
    for d in doc.descendants().filter_map(|n| n.attribute("d")) {
        let (mut cur, mut start) = (Point::ZERO, Point::ZERO);
        for seg in svgtypes::PathParser::from(d) {
            let Ok(seg) = seg else { break };
            let at = |abs: bool, x: f64, y: f64| {
                if abs {
                    Point::new(x, y)
                } else {
                    Point::new(cur.x + x, cur.y + y)
                }
            };
            let next = match seg {
                S::MoveTo { abs, x, y } => {
                    start = at(abs, x, y);
                    start
                }
                S::LineTo { abs, x, y }
                | S::CurveTo { abs, x, y, .. }
                | S::SmoothCurveTo { abs, x, y, .. }
                | S::Quadratic { abs, x, y, .. }
                | S::SmoothQuadratic { abs, x, y } => at(abs, x, y),
                S::HorizontalLineTo { abs, x } => {
                    Point::new(if abs { x } else { cur.x + x }, cur.y)
                }
                S::VerticalLineTo { abs, y } => Point::new(cur.x, if abs { y } else { cur.y + y }),
                S::ClosePath { .. } => start,
                S::EllipticalArc {
                    abs,
                    rx,
                    ry,
                    x_axis_rotation,
                    large_arc,
                    sweep,
                    x,
                    y,
                } => {
                    let to = at(abs, x, y);
                    let arc = kurbo::Arc::from_svg_arc(&kurbo::SvgArc {
                        from: cur,
                        to,
                        radii: kurbo::Vec2::new(rx, ry),
                        x_rotation: x_axis_rotation.to_radians(),
                        large_arc,
                        sweep,
                    });
                    match arc {
                        Some(arc) => {
                            let scaled = arc.radii.x.max(arc.radii.y) / 0.1;
                            let per_turn = (1.1163 * scaled).powf(1.0 / 6.0).max(4.0);
                            let n =
                                (per_turn * arc.sweep_angle.abs() / std::f64::consts::TAU).ceil();
                            if n.is_nan() || n > MAX_PIECES_PER_ARC {
                                return Err(format!(
                                    "an arc in the path data would become more than {MAX_PIECES_PER_ARC} curve pieces (an arc radius or end point of absurd size?)"
                                ));
                            }
                            pieces += n;
                            // svgtypes continues from where the last cubic ends (which, for
                            // absurd arcs, is not `to`), or stays put when there is none.
                            if n >= 1.0 {
                                let a = arc.start_angle + arc.sweep_angle;
                                let (u, v) = (arc.radii.x * a.cos(), arc.radii.y * a.sin());
                                let (s, c) = arc.x_rotation.sin_cos();
                                arc.center + kurbo::Vec2::new(u * c - v * s, u * s + v * c)
                            } else {
                                cur
                            }
                        }
                        // An arc that is no arc is drawn as a line.
                        None => to,
                    }
                }
            };
            cur = next;
            let total = pieces * (1.0 + uses);
            if total.is_nan() || total > MAX_ARC_PIECES {
                return Err(format!(
                    "path data with arcs that would become more than {MAX_ARC_PIECES} curve pieces (an arc radius or end point of absurd size?)"
                ));
            }
        }
    }
    Ok(())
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

/// Number of uniform parameter steps after which the chord error of a curve from `p0` is at
/// most `tolerance` (the bounds the font reader uses too): a quadratic needs
/// `√(|p0 − 2p1 + p2| / 4 tol)` pieces, a cubic `√(0.75 max |Δ²| / tol)`. Infinite or NaN when
/// a coordinate is not finite.
fn steps(p0: Point, el: PathEl, tolerance: f64) -> f64 {
    let n = match el {
        PathEl::QuadTo(p1, p2) => {
            let dd = (p0.to_vec2() - 2.0 * p1.to_vec2() + p2.to_vec2()).hypot();
            (dd / (4.0 * tolerance)).sqrt()
        }
        PathEl::CurveTo(p1, p2, p3) => {
            let d1 = (p0.to_vec2() - 2.0 * p1.to_vec2() + p2.to_vec2()).hypot();
            let d2 = (p1.to_vec2() - 2.0 * p2.to_vec2() + p3.to_vec2()).hypot();
            (0.75 * d1.max(d2) / tolerance).sqrt()
        }
        _ => 1.0,
    };
    n.ceil().max(1.0)
}

/// Flattens `bez` to move-to, line-to and close elements, evaluating each curve at uniform
/// parameter steps ([`steps`]). Unlike [`kurbo::flatten`] (whose adaptive subdivision can ask
/// for unbounded work when coordinates are huge compared with the tolerance) the work is known
/// before it is done: `Err(())` if the points would exceed `budget`, which is reduced otherwise.
fn flatten_bounded(bez: &BezPath, tolerance: f64, budget: &mut f64) -> Result<Vec<PathEl>, ()> {
    let mut out = Vec::with_capacity(bez.elements().len());
    let (mut start, mut last) = (Point::ZERO, Point::ZERO);
    for &el in bez.elements() {
        let n = steps(last, el, tolerance);
        if n.is_nan() || n > *budget {
            return Err(());
        }
        *budget -= n;
        match el {
            PathEl::MoveTo(p) => {
                (start, last) = (p, p);
                out.push(el);
            }
            PathEl::LineTo(p) => {
                last = p;
                out.push(el);
            }
            PathEl::QuadTo(p1, p2) => {
                let q = kurbo::QuadBez::new(last, p1, p2);
                let k = n as usize;
                out.extend((1..k).map(|i| PathEl::LineTo(q.eval(i as f64 / n))));
                out.push(PathEl::LineTo(p2));
                last = p2;
            }
            PathEl::CurveTo(p1, p2, p3) => {
                let c = kurbo::CubicBez::new(last, p1, p2, p3);
                let k = n as usize;
                out.extend((1..k).map(|i| PathEl::LineTo(c.eval(i as f64 / n))));
                out.push(PathEl::LineTo(p3));
                last = p3;
            }
            PathEl::ClosePath => {
                last = start;
                out.push(el);
            }
        }
    }
    Ok(out)
}

/// Converts one usvg path to contours (in absolute coordinates) and its style. `Err` (why)
/// when its transformed coordinates are not finite, or when it would flatten to more points
/// than are left in `budget` (which is reduced by the estimate otherwise).
/// One path's contours, its style, and its filled subpaths with no area that no stroke draws
/// (their number in the path, from 0, and their first point).
type ConvertedPath = (Vec<Contour>, Style, Vec<(usize, Point)>);

fn convert_path(
    p: &usvg::Path,
    undo: Affine,
    tolerance: f64,
    budget: &mut f64,
) -> Result<ConvertedPath, String> {
    let mut style = Style {
        fill: None,
        ..Style::default()
    };
    if !p.is_visible() || (p.fill().is_none() && p.stroke().is_none()) {
        return Ok((Vec::new(), style, Vec::new()));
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
    if !(bez.is_finite() && affine.is_finite()) {
        return Err(
            "its coordinates are not finite after its transforms (an absurd transform?)".into(),
        );
    }
    let flat = flatten_bounded(&bez, tolerance, budget).map_err(|()| {
        format!(
            "it would flatten to more than {MAX_FLATTENED_POINTS} points at tolerance {tolerance:.3e}; its coordinates are huge for the view box (or raise --tolerance)"
        )
    })?;

    let mut contours = Vec::new();
    // Filled subpaths with no area that no stroke draws: (subpath number, first point).
    let mut no_area = Vec::new();
    let mut subpath = 0;
    let mut current: Vec<Point> = Vec::new();
    let eps = tolerance * 1e-3;
    let mut finish = |points: &mut Vec<Point>, closed: bool, out: &mut Vec<Contour>| {
        let mut pts = std::mem::take(points);
        let first = pts.first().copied();
        let mut closed = closed || filled;
        geom::dedup(&mut pts, closed, eps);
        if closed && geom::has_no_area(&pts, eps) {
            if stroked {
                // A filled line (e.g. `<line>`) has no area; its stroke is an open polyline.
                closed = false;
            } else if let Some(at) = first {
                no_area.push((subpath, at));
                pts.clear();
            }
        }
        subpath += 1;
        let min = if closed { 3 } else { 2 };
        if pts.len() >= min {
            out.push(Contour {
                points: pts,
                closed,
            });
        }
    };
    for el in flat {
        match el {
            PathEl::MoveTo(a) => {
                if !current.is_empty() {
                    finish(&mut current, false, &mut contours);
                }
                current.push(a);
            }
            PathEl::LineTo(a) => current.push(a),
            PathEl::ClosePath => finish(&mut current, true, &mut contours),
            // flatten_bounded only emits the three above.
            PathEl::QuadTo(_, a) | PathEl::CurveTo(_, _, a) => current.push(a),
        }
    }
    if !current.is_empty() {
        finish(&mut current, false, &mut contours);
    }
    Ok((contours, style, no_area))
}
