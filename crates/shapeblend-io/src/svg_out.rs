//! SVG out: an animated SVG (SMIL) and static sheets.
//!
//! # Animated SVG
//!
//! One `<path>` per *shape* of the input (all contours of one source element go in one `d`, as
//! subpaths, so that holes stay holes under the element's fill rule), with
//!
//! ```xml
//! <animate attributeName="d" values="M…Z;M…Z;…" dur="2s" repeatCount="indefinite"/>
//! ```
//!
//! one value per frame, every value with the same command structure (`M` then `L` for each
//! further vertex, and `Z` for closed contours), so browsers interpolate between neighbouring
//! frames. `dur` is frames ÷ fps. Fill, fill rule, stroke and opacity come from the input's
//! style; a shape drawn in other styles at other keys ([`crate::Shape::stops`]) has an
//! `<animate>` of one value per frame for each presentation attribute that changes. The coordinates are the input's own (the `viewBox` is the fitted view, see
//! [`crate::fit`]), so re-reading the file gives the frames back within the printed precision.
//!
//! # Precision
//!
//! Coordinates are printed with [`precision_for`] decimals: enough that one step of the last
//! digit is at most 1/10 000 of the larger side of the view (3 decimals for a 24-unit icon,
//! 1 for a 2048-unit glyph), trailing zeros trimmed. A re-read coordinate is within half a step
//! of the original.

use crate::model::{Contour, Paint, Style, Styling};
use crate::scene::{Item, Panel, Scene};
use kurbo::{Rect, Vec2};
use std::fmt::Write;

/// Decimals used for a view: the smallest number such that `10^-d ≤ 1e-4 × max(w, h)`,
/// clamped to 0..=9.
pub fn precision_for(view: Rect) -> usize {
    let side = view.width().max(view.height());
    if !(side.is_finite() && side > 0.0) {
        return 3;
    }
    let d = -(side * 1e-4).log10().floor();
    d.clamp(0.0, 9.0) as usize
}

/// Formats `v` with `decimals` decimals, trailing zeros (and a trailing dot) removed, `-0` → `0`.
pub fn num(v: f64, decimals: usize) -> String {
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".into();
    }
    s
}

/// The path data of `contours` shifted by `offset`: `M x,y L x,y … Z` per contour.
pub fn path_data(contours: &[&Contour], offset: Vec2, decimals: usize) -> String {
    let mut d = String::new();
    for c in contours {
        for (i, p) in c.points.iter().enumerate() {
            if !d.is_empty() {
                d.push(' ');
            }
            d.push(if i == 0 { 'M' } else { 'L' });
            let _ = write!(
                d,
                "{},{}",
                num(p.x + offset.x, decimals),
                num(p.y + offset.y, decimals)
            );
        }
        if c.closed && !c.points.is_empty() {
            d.push_str(" Z");
        }
    }
    d
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn paint_attr(p: Option<Paint>) -> String {
    match p {
        None => "none".into(),
        Some(p) => p.color().to_hex(),
    }
}

/// The presentation attributes of a style at extra opacity `alpha`.
pub fn style_attrs(s: &Style, alpha: f64) -> String {
    let pairs: Vec<String> = style_pairs(s, alpha)
        .into_iter()
        .map(|(name, value)| format!("{name}=\"{value}\""))
        .collect();
    pairs.join(" ")
}

/// The presentation attributes of a style at extra opacity `alpha`, as names and values
/// (opacities of 1 left out).
fn style_pairs(s: &Style, alpha: f64) -> Vec<(&'static str, String)> {
    let mut a = vec![("fill", paint_attr(s.fill))];
    if s.fill.is_some() {
        a.push(("fill-rule", s.fill_rule.as_svg().into()));
        let o = s.fill_opacity * alpha * s.fill.map_or(1.0, |p| f64::from(p.color().a) / 255.0);
        if o < 1.0 {
            a.push(("fill-opacity", num(o, 3)));
        }
    }
    if let Some(st) = s.stroke {
        a.push(("stroke", st.color().to_hex()));
        a.push(("stroke-width", num(s.stroke_width, 4)));
        a.extend(ROUND_JOINS.map(|(name, value)| (name, value.to_string())));
        let o = s.stroke_opacity * alpha * f64::from(st.color().a) / 255.0;
        if o < 1.0 {
            a.push(("stroke-opacity", num(o, 3)));
        }
    }
    a
}

/// The joins and caps every stroke is drawn with.
const ROUND_JOINS: [(&str, &str); 2] = [("stroke-linejoin", "round"), ("stroke-linecap", "round")];

/// The value SVG takes for a presentation attribute that is not written.
fn initial_value(name: &str) -> &'static str {
    match name {
        "fill" => "black",
        "fill-rule" => "nonzero",
        "stroke" => "none",
        "stroke-width" => "1",
        _ => "1", // the opacities
    }
}

/// `<animate>` elements for the presentation attributes of a shape whose style changes
/// between the keys: one value per frame for every attribute that is not the same in all
/// frames (the first frame's are on the `<path>` itself), `fill-rule` as discrete steps. The
/// joins and caps of a stroke that appears on the way are the `<path>`'s
/// ([`ROUND_JOINS`]), not animated.
fn style_animations(styles: &[Style], dur: &str) -> String {
    let per_frame: Vec<Vec<(&'static str, String)>> =
        styles.iter().map(|s| style_pairs(s, 1.0)).collect();
    let mut names: Vec<&'static str> = Vec::new();
    for (name, _) in per_frame.iter().flatten() {
        if !names.contains(name) && !ROUND_JOINS.iter().any(|(n, _)| n == name) {
            names.push(name);
        }
    }
    let mut out = String::new();
    for name in names {
        let values: Vec<&str> = per_frame
            .iter()
            .map(|attrs| {
                attrs
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map_or(initial_value(name), |(_, v)| v.as_str())
            })
            .collect();
        if values.iter().all(|v| *v == values[0]) {
            continue;
        }
        let discrete = if name == "fill-rule" {
            " calcMode=\"discrete\""
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "    <animate attributeName=\"{name}\" dur=\"{dur}s\" repeatCount=\"indefinite\"{discrete} values=\"{}\"/>",
            values.join(";")
        );
    }
    out
}

fn header(out: &mut String, view: Rect, decimals: usize, background: Option<crate::Color>) {
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\">",
        num(view.x0, decimals),
        num(view.y0, decimals),
        num(view.width(), decimals),
        num(view.height(), decimals)
    );
    if let Some(bg) = background {
        let _ = write!(
            out,
            "  <rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"",
            num(view.x0, decimals),
            num(view.y0, decimals),
            num(view.width(), decimals),
            num(view.height(), decimals),
            bg.to_hex()
        );
        if bg.a < 255 {
            let _ = write!(out, " fill-opacity=\"{}\"", num(f64::from(bg.a) / 255.0, 3));
        }
        out.push_str("/>\n");
    }
}

fn shapes_of<'a>(styling: &Styling, contours: &'a [Contour]) -> Vec<(usize, Vec<&'a Contour>)> {
    styling
        .groups()
        .into_iter()
        .enumerate()
        .filter(|(_, g)| !g.is_empty())
        .map(|(s, g)| (s, g.iter().filter_map(|&i| contours.get(i)).collect()))
        .collect()
}

fn write_item(out: &mut String, item: &Item, styling: &Styling, decimals: usize) {
    match item {
        Item::Shapes {
            offset,
            contours,
            alpha,
            t,
        } => {
            let st = styling.for_contours(contours).at(*t);
            for (s, mut cs) in shapes_of(&st, contours) {
                // A contour collapsed to a point draws nothing (see Contour::is_point).
                cs.retain(|c| !c.is_point());
                if cs.is_empty() {
                    continue;
                }
                let _ = writeln!(
                    out,
                    "  <path {} d=\"{}\"/>",
                    style_attrs(&st.shapes[s].style, *alpha),
                    path_data(&cs, *offset, decimals)
                );
            }
        }
        Item::Lines {
            offset,
            lines,
            width,
            color,
        } => {
            let _ = writeln!(
                out,
                "  <g fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-opacity=\"0.8\" stroke-linejoin=\"round\">",
                color.to_hex(),
                num(*width, decimals + 1)
            );
            for l in lines {
                let c = Contour::open(l.clone());
                let _ = writeln!(
                    out,
                    "    <path d=\"{}\"/>",
                    path_data(&[&c], *offset, decimals)
                );
            }
            out.push_str("  </g>\n");
        }
        Item::Label { at, text, size } => {
            let _ = writeln!(
                out,
                "  <text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" fill=\"#444\">{}</text>",
                num(at.x, decimals),
                num(at.y, decimals),
                num(*size, decimals),
                esc(text)
            );
        }
    }
}

/// A static SVG of a scene (used for sheets).
pub fn scene_to_svg(
    scene: &Scene,
    styling: &Styling,
    background: Option<crate::Color>,
    precision: Option<usize>,
) -> String {
    let decimals = precision.unwrap_or_else(|| precision_for(scene.view));
    let mut out = String::new();
    header(&mut out, scene.view, decimals, background);
    for item in &scene.items {
        write_item(&mut out, item, styling, decimals);
    }
    out.push_str("</svg>\n");
    out
}

/// An animated SVG of the panels side by side (see the module docs). Frames in one panel must
/// have the same number of contours; `fps` sets `dur`.
pub fn animated_svg(
    panels: &[Panel],
    styling: &Styling,
    overlays: &crate::Overlays,
    opts: &crate::OutputOptions,
) -> String {
    let cell = opts
        .view
        .unwrap_or_else(|| crate::scene::cell_view(panels, overlays, opts.margin));
    let (view, offsets, label) = crate::scene::animation_layout(panels, cell);
    let decimals = opts.precision.unwrap_or_else(|| precision_for(view));
    let mut out = String::new();
    header(&mut out, view, decimals, opts.background);
    for item in crate::scene::label_items(panels, &offsets, cell, label) {
        write_item(&mut out, &item, styling, decimals);
    }
    let nframes = panels.iter().map(|p| p.frames.len()).max().unwrap_or(0);
    let dur = nframes as f64 / opts.fps;
    for (p, &o) in panels.iter().zip(&offsets) {
        for item in crate::scene::overlay_items(o, p.frames, overlays, cell) {
            write_item(&mut out, &item, styling, decimals);
        }
        let Some(first) = p.frames.first() else {
            continue;
        };
        let st = styling.for_contours(&first.contours);
        for (s, idx) in st.groups().into_iter().enumerate() {
            if idx.is_empty() {
                continue;
            }
            let d_of = |f: &crate::FrameData| {
                let cs: Vec<&Contour> = idx.iter().filter_map(|&i| f.contours.get(i)).collect();
                path_data(&cs, o, decimals)
            };
            let id = st.shapes[s]
                .id
                .as_deref()
                .map(|i| format!(" id=\"{}\"", esc(i)))
                .unwrap_or_default();
            let shape = &st.shapes[s];
            let style = shape.style_at(first.t);
            // A stroke that only later frames draw: its joins and caps, set once.
            let later = shape.stops.iter().any(|(_, s)| s.stroke.is_some());
            let joins: String = if style.stroke.is_none() && later {
                ROUND_JOINS
                    .iter()
                    .map(|(name, value)| format!(" {name}=\"{value}\""))
                    .collect()
            } else {
                String::new()
            };
            let _ = writeln!(
                out,
                "  <path{id} {}{joins} d=\"{}\">",
                style_attrs(&style, 1.0),
                d_of(first)
            );
            if p.frames.len() > 1 {
                let values: Vec<String> = p.frames.iter().map(d_of).collect();
                let _ = writeln!(
                    out,
                    "    <animate attributeName=\"d\" dur=\"{}s\" repeatCount=\"indefinite\" values=\"{}\"/>",
                    num(dur, 4),
                    values.join(";")
                );
                if !shape.stops.is_empty() {
                    let styles: Vec<Style> = p.frames.iter().map(|f| shape.style_at(f.t)).collect();
                    out.push_str(&style_animations(&styles, &num(dur, 4)));
                }
            }
            out.push_str("  </path>\n");
        }
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_trimmed() {
        assert_eq!(num(1.5, 3), "1.5");
        assert_eq!(num(2.0, 3), "2");
        assert_eq!(num(-0.0001, 3), "0");
        assert_eq!(num(-1.23456, 2), "-1.23");
        assert_eq!(num(120.0, 0), "120");
    }

    #[test]
    fn precision_follows_the_view_size() {
        assert_eq!(precision_for(Rect::new(0.0, 0.0, 24.0, 24.0)), 3);
        assert_eq!(precision_for(Rect::new(0.0, 0.0, 2048.0, 3408.0)), 1);
        assert_eq!(precision_for(Rect::new(0.0, 0.0, 1.0, 0.5)), 4);
        assert_eq!(precision_for(Rect::new(0.0, 0.0, 1e7, 1.0)), 0);
        assert_eq!(precision_for(Rect::new(0.0, 0.0, f64::NAN, f64::NAN)), 3);
    }
}
