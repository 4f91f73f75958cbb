//! A plain SVG sheet of frames: one row per method, one cell per frame.

use kurbo::{Point, Rect};
use shapeblend::ShapeFrame;

/// One labelled row of frames.
pub struct SheetRow<'a> {
    /// Row label.
    pub label: &'a str,
    /// The frames of the row.
    pub frames: &'a [ShapeFrame],
}

fn bounds(rows: &[SheetRow]) -> Rect {
    let mut r: Option<Rect> = None;
    for p in rows
        .iter()
        .flat_map(|row| row.frames.iter())
        .flat_map(|f| f.contours.iter())
        .flat_map(|c| c.points.iter())
    {
        r = Some(match r {
            None => Rect::from_points(*p, *p),
            Some(r) => r.union_pt(*p),
        });
    }
    r.unwrap_or(Rect::new(0.0, 0.0, 1.0, 1.0))
}

/// An SVG document with each row's frames side by side, y pointing up as in the data.
pub fn sheet_svg(rows: &[SheetRow]) -> String {
    let b = bounds(rows);
    let size = b.width().max(b.height()).max(1e-9);
    let cell = 120.0;
    let scale = 0.85 * cell / size;
    let label_w = 90.0;
    let cols = rows.iter().map(|r| r.frames.len()).max().unwrap_or(0);
    let (w, h) = (label_w + cell * cols as f64, cell * rows.len() as f64);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    for (r, row) in rows.iter().enumerate() {
        let y0 = cell * r as f64;
        s.push_str(&format!(
            "<text x=\"8\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"14\">{}</text>\n",
            y0 + cell / 2.0,
            row.label
        ));
        for (c, frame) in row.frames.iter().enumerate() {
            let x0 = label_w + cell * c as f64;
            let map = |p: &Point| {
                (
                    x0 + cell / 2.0 + (p.x - b.center().x) * scale,
                    y0 + cell / 2.0 - (p.y - b.center().y) * scale,
                )
            };
            let mut d = String::new();
            for contour in &frame.contours {
                for (i, p) in contour.points.iter().enumerate() {
                    let (x, y) = map(p);
                    d.push_str(&format!("{}{x:.2},{y:.2} ", if i == 0 { "M" } else { "L" }));
                }
                d.push_str("Z ");
            }
            s.push_str(&format!(
                "<path d=\"{}\" fill=\"#4a7bd1\" fill-opacity=\"0.35\" stroke=\"#1d3f7a\" stroke-width=\"1\" fill-rule=\"evenodd\"/>\n",
                d.trim_end()
            ));
            s.push_str(&format!(
                "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#666\">t={:.2}</text>\n",
                x0 + 4.0,
                y0 + cell - 6.0,
                frame.t
            ));
        }
    }
    s.push_str("</svg>\n");
    s
}
