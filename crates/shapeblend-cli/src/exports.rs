//! Exports of the *correspond* step: the matched keys, and a picture of the correspondence.

use std::fmt::Write as _;
use std::path::Path;

use kurbo::{Point, Rect};
use shapeblend::{ContourPair, Outline};
use shapeblend_io::{Contour, Styling};

use crate::fail::Failure;

/// The two sides of every pair: (first key, second key), a grown contour's first key collapsed
/// to its point (and a shrunk one's second key), so both have one command structure.
fn sides(pairs: &[ContourPair]) -> (Vec<Contour>, Vec<Contour>) {
    let contour = |o: &Outline| Contour {
        points: o.points().to_vec(),
        closed: matches!(o, Outline::Closed(_)),
    };
    let collapsed = |o: &Outline, p: Point| Contour {
        points: vec![p; o.points().len()],
        closed: matches!(o, Outline::Closed(_)),
    };
    pairs
        .iter()
        .map(|pair| match pair {
            ContourPair::Matched(a, b) => (contour(a), contour(b)),
            ContourPair::Grows { to, from } => (collapsed(to, *from), contour(to)),
            ContourPair::Shrinks { from, to } => (contour(from), collapsed(from, *to)),
        })
        .unzip()
}

fn path_data(contours: &[Contour]) -> String {
    let mut d = String::new();
    for c in contours {
        for (i, p) in c.points.iter().enumerate() {
            let _ = write!(d, "{}{} {} ", if i == 0 { "M" } else { "L" }, p.x, p.y);
        }
        if c.closed {
            d.push_str("Z ");
        }
    }
    d.trim_end().to_string()
}

fn view_of(contours: &[&[Contour]]) -> Rect {
    let mut r: Option<Rect> = None;
    for p in contours
        .iter()
        .flat_map(|cs| cs.iter())
        .flat_map(|c| c.points.iter())
    {
        r = Some(r.map_or(Rect::from_points(*p, *p), |r| r.union_pt(*p)));
    }
    let r = r.unwrap_or(Rect::new(0.0, 0.0, 1.0, 1.0));
    let m = 0.05 * r.width().max(r.height()).max(1e-9);
    r.inflate(m, m)
}

fn svg_doc(view: Rect, body: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\">\n{body}</svg>\n",
        view.x0,
        view.y0,
        view.width(),
        view.height()
    )
}

fn folder_file(dir: &Path, name: &str) -> Result<String, Failure> {
    dir.join(name)
        .to_str()
        .map(str::to_string)
        .ok_or_else(|| Failure::usage(format!("{}: the folder name is not UTF-8", dir.display())))
}

fn put(name: &str, text: &str) -> Result<(), Failure> {
    put_bytes(name, text.as_bytes())
}

/// The keys as read, for `pairs.json`: every contour of each key, in file order.
pub struct KeysAsRead<'a> {
    /// The first key's contours.
    pub a: &'a [Outline],
    /// The second key's contours.
    pub b: &'a [Outline],
}

/// `--export-matched DIR`: `a.json`, `b.json` (`{"contours": …}`, the blend's own input
/// format) and `a.svg`, `b.svg`: one `<path>` per contour, the same `M … L … Z` structure in
/// both files, so CSS, SMIL or Android vector drawables can animate between them; and
/// `pairs.json`, where each output contour comes from:
///
/// ```text
/// {"keys": {"a": [{"points": [[x, y], …], "closed": true}, …], "b": […]},
///  "pairs": [{"from": [0, 1], "closed": true}, …]}
/// ```
///
/// `keys` holds every contour of each key as read (flattened, in file order: the numbering
/// of `--pin C:I:J` and of the messages); `pairs[k].from` names the contours of the first and
/// second key that output contour `k` (contour `k` of `a.json` and `b.json`) comes from,
/// `null` for the missing partner of a contour that grows or shrinks.
pub fn export_matched(
    dir: &Path,
    pairs: &[ContourPair],
    from: &[(Option<usize>, Option<usize>)],
    keys: &KeysAsRead<'_>,
    styling: &Styling,
) -> Result<(), Failure> {
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::input(format!("{}: cannot create the folder: {e}", dir.display())))?;
    let (a, b) = sides(pairs);
    let view = view_of(&[&a, &b]);
    let contours = |outlines: &[Outline]| {
        outlines
            .iter()
            .map(|o| {
                serde_json::json!({
                    "points": o.points().iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
                    "closed": matches!(o, Outline::Closed(_)),
                })
            })
            .collect::<Vec<_>>()
    };
    let listing = serde_json::json!({
        "keys": {"a": contours(keys.a), "b": contours(keys.b)},
        "pairs": from
            .iter()
            .zip(pairs)
            .map(|(&(ca, cb), pair)| serde_json::json!({
                "from": [ca, cb],
                "closed": matches!(pair, ContourPair::Matched(Outline::Closed(_), _)
                    | ContourPair::Grows { to: Outline::Closed(_), .. }
                    | ContourPair::Shrinks { from: Outline::Closed(_), .. }),
            }))
            .collect::<Vec<_>>(),
    });
    put(&folder_file(dir, "pairs.json")?, &format!("{listing}\n"))?;
    for (name, contours) in [("a", &a), ("b", &b)] {
        let key = serde_json::json!({
            "contours": contours
                .iter()
                .map(|c| c.points.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>())
                .collect::<Vec<_>>(),
            "closed": contours.iter().map(|c| c.closed).collect::<Vec<_>>(),
        });
        put(
            &folder_file(dir, &format!("{name}.json"))?,
            &format!("{key}\n"),
        )?;
        let mut body = String::new();
        for (k, c) in contours.iter().enumerate() {
            let fill = match styling.shape_of.get(k).and_then(|&s| styling.shapes.get(s)) {
                Some(shape) if c.closed => shape
                    .style
                    .fill
                    .map(|p| p.color().to_hex())
                    .unwrap_or_else(|| "none".into()),
                _ => "none".into(),
            };
            let stroke = if c.closed { "none" } else { "black" };
            let _ = writeln!(
                body,
                "<path id=\"contour-{k}\" d=\"{}\" fill=\"{fill}\" stroke=\"{stroke}\"/>",
                path_data(std::slice::from_ref(c))
            );
        }
        put(
            &folder_file(dir, &format!("{name}.svg"))?,
            &svg_doc(view, &body),
        )?;
    }
    Ok(())
}

/// `--show-correspondence FILE.svg` or `FILE.png`: the first key in blue, the second in
/// orange, and a thin grey line from every point of the first to its partner in the second.
/// A `.png` is drawn `size` pixels on its larger side on `background`.
pub fn show_correspondence(
    file: &str,
    pairs: &[ContourPair],
    size: u32,
    background: Option<shapeblend_io::Color>,
) -> Result<(), Failure> {
    let (a, b) = sides(pairs);
    let view = view_of(&[&a, &b]);
    let w = 0.004 * view.width().max(view.height());
    let lines: Vec<(Point, Point)> = a
        .iter()
        .zip(&b)
        .flat_map(|(ca, cb)| ca.points.iter().copied().zip(cb.points.iter().copied()))
        .collect();
    check_correspondence_file(file)?;
    if extension(file).as_deref() == Some("png") {
        let png = correspondence_png(view, w, &lines, [&a, &b], size, background)?;
        return put_bytes(file, &png);
    }
    let mut body = String::new();
    for (p, q) in &lines {
        let _ = writeln!(
            body,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
            p.x,
            p.y,
            q.x,
            q.y,
            LINK_COLOUR.to_hex(),
            0.5 * w
        );
    }
    for (contours, colour) in [(&a, KEY_COLOURS[0]), (&b, KEY_COLOURS[1])] {
        let colour = colour.to_hex();
        let _ = writeln!(
            body,
            "<path d=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{w}\"/>",
            path_data(contours)
        );
        for c in contours.iter() {
            for p in &c.points {
                let _ = writeln!(
                    body,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{colour}\"/>",
                    p.x, p.y, w
                );
            }
        }
    }
    put(file, &svg_doc(view, &body))
}

/// The colours of the first and the second key in the pictures of [`show_correspondence`].
const KEY_COLOURS: [shapeblend_io::Color; 2] = [
    shapeblend_io::Color::rgb(0x1f, 0x77, 0xb4),
    shapeblend_io::Color::rgb(0xff, 0x7f, 0x0e),
];

/// The colour of the lines between matched points in those pictures.
const LINK_COLOUR: shapeblend_io::Color = shapeblend_io::Color::rgb(0x99, 0x99, 0x99);

/// Refuse a `--show-correspondence` file that is neither `.svg` nor `.png` (a usage error,
/// before any work).
pub fn check_correspondence_file(file: &str) -> Result<(), Failure> {
    match extension(file).as_deref() {
        Some("svg" | "png") => Ok(()),
        _ => Err(Failure::usage(format!(
            "--show-correspondence writes .svg or .png, not {file}"
        ))),
    }
}

/// The lower-case extension of `file`, if any.
fn extension(file: &str) -> Option<String> {
    Path::new(file)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
}

/// The picture of [`show_correspondence`] as PNG bytes: the same lines, outlines and points,
/// drawn by the raster writer (a point is a round-capped stroke of no length).
fn correspondence_png(
    view: Rect,
    w: f64,
    lines: &[(Point, Point)],
    keys: [&[Contour]; 2],
    size: u32,
    background: Option<shapeblend_io::Color>,
) -> Result<Vec<u8>, Failure> {
    use shapeblend_io::{Color, Item, Scene, Styling};
    let line = |lines: Vec<Vec<Point>>, width: f64, color: Color| Item::Lines {
        offset: kurbo::Vec2::ZERO,
        lines,
        width,
        color,
    };
    let mut items = vec![line(
        lines.iter().map(|(p, q)| vec![*p, *q]).collect(),
        0.5 * w,
        LINK_COLOUR,
    )];
    for (contours, colour) in keys.into_iter().zip(KEY_COLOURS) {
        let outlines = contours
            .iter()
            .map(|c| {
                let mut p = c.points.clone();
                if c.closed {
                    p.extend(c.points.first().copied());
                }
                p
            })
            .collect();
        items.push(line(outlines, w, colour));
        let dots = contours
            .iter()
            .flat_map(|c| c.points.iter().map(|p| vec![*p, *p]))
            .collect();
        items.push(line(dots, 2.0 * w, colour));
    }
    let scene = Scene { view, items };
    let pm = shapeblend_io::render_scene(&scene, &Styling::default(), size, background)
        .ok_or_else(|| Failure::usage(format!("--size {size} is too large to draw")))?;
    shapeblend_io::encode_png(&pm).map_err(Failure::input)
}

fn put_bytes(name: &str, bytes: &[u8]) -> Result<(), Failure> {
    shapeblend_io::write_atomic(Path::new(name), bytes).map_err(|e| Failure::input(e.to_string()))
}
