//! Lottie (Bodymovin) animations out: the format motion designers ship to the web, iOS and
//! Android.
//!
//! One shape layer per shape of the styling (the shapes the keys' contours were drawn in,
//! topmost first, as Lottie draws its first layer on top), each a group of one path per
//! contour, its fill (colour, opacity, and the fill rule: 1 nonzero, 2 even-odd) and its stroke.
//! A shape drawn in other styles at other keys ([`crate::Shape::stops`]) has its colours,
//! opacities and stroke width keyed at every frame like its paths (the fill rule, which Lottie
//! cannot animate, is the first key's).
//! Every contour's path is animated by one keyframe per frame, at frame numbers `0, 1, …`, the
//! vertices as they are (straight edges: in and out tangents zero), linear between keyframes;
//! the frame rate is the output's, and the canvas is the view box moved to the origin and
//! scaled so that its larger side is the output's size in pixels (`--size`). A player at that
//! rate shows exactly the frames; at a higher rate it interpolates the vertices on straight
//! lines between consecutive frames.
//!
//! **Fewer keyframes.** With a tolerance `ε > 0` (pixels of the canvas), a contour's keyframe is
//! left out when the straight-line interpolation between the keyframes kept around it puts
//! every vertex of every frame in between within `ε` of its computed place ([`kept_frames`]:
//! greedy, from the first frame, each run as long as it stays within `ε`). A motion that is
//! nearly linear in vertex positions (a slide, a slow turn) then takes a few keyframes; `ε = 0`
//! keeps them all.

use kurbo::{Point, Rect};
use serde_json::{json, Value};

use crate::model::{Contour, FillRule, FrameData, Style, Styling};

/// The Bodymovin version the file declares.
const VERSION: &str = "5.7.4";

/// A colour as Lottie writes it: red, green, blue and alpha in 0–1.
fn rgba(c: crate::model::Color) -> Value {
    json!([
        f64::from(c.r) / 255.0,
        f64::from(c.g) / 255.0,
        f64::from(c.b) / 255.0,
        1.0
    ])
}

/// A static property.
fn fixed(v: Value) -> Value {
    json!({ "a": 0, "k": v })
}

/// Keyframe `k` with value `s`: linear to the next keyframe, or the last (`last`), which
/// needs no easing.
fn keyframe(k: usize, s: Value, last: bool) -> Value {
    if last {
        json!({ "t": k, "s": s })
    } else {
        json!({ "t": k, "s": s, "i": { "x": [1], "y": [1] }, "o": { "x": [0], "y": [0] } })
    }
}

/// A property with one value per frame (frame numbers `0, 1, …`, linear between them), or
/// static when every frame has the same.
fn keyed(values: Vec<Value>) -> Value {
    match values.first() {
        Some(v) if values.iter().all(|x| x == v) => fixed(v.clone()),
        None => fixed(Value::Null),
        Some(_) => {
            let n = values.len();
            let keys: Vec<Value> = values
                .into_iter()
                .enumerate()
                .map(|(k, v)| {
                    // Lottie keyframes of scalars hold arrays.
                    let s = if v.is_array() { v } else { json!([v]) };
                    keyframe(k, s, k + 1 == n)
                })
                .collect();
            json!({ "a": 1, "k": keys })
        }
    }
}

/// A path of `contour`, moved by `-origin` and scaled by `scale` (y down, as in SVG).
fn path(contour: &Contour, origin: Point, scale: f64) -> Value {
    let v: Vec<[f64; 2]> = contour
        .points
        .iter()
        .map(|p| [(p.x - origin.x) * scale, (p.y - origin.y) * scale])
        .collect();
    let zero = vec![[0.0, 0.0]; v.len()];
    json!({ "c": contour.closed, "v": v, "i": zero, "o": zero })
}

/// The Lottie animation of `frames` (every frame with the same contours, in the same order,
/// as [`crate::write_output`] checks) in `view`, at `fps` frames per second, on a canvas whose
/// larger side is `size` pixels, each contour's keyframes thinned at `tolerance` pixels (0:
/// every frame a keyframe; see the module docs).
pub fn frames_to_lottie(
    frames: &[FrameData],
    styling: &Styling,
    view: Rect,
    (fps, size): (f64, u32),
    tolerance: f64,
) -> String {
    let count = frames.len();
    let contours = frames.first().map_or(0, |f| f.contours.len());
    let styling = match frames.first() {
        Some(f) => styling.for_contours(&f.contours),
        None => styling.clone(),
    };
    let origin = Point::new(view.x0, view.y0);
    let longer = view.width().max(view.height());
    let scale = if longer > 0.0 && longer.is_finite() {
        f64::from(size.max(1)) / longer
    } else {
        1.0
    };
    let animated = |c: usize| -> Value {
        if count == 1 {
            return fixed(path(&frames[0].contours[c], origin, scale));
        }
        let kept = kept_frames(frames, c, tolerance / scale);
        let keys: Vec<Value> = kept
            .iter()
            .map(|&k| {
                let s = json!([path(&frames[k].contours[c], origin, scale)]);
                keyframe(k, s, k + 1 == count)
            })
            .collect();
        json!({ "a": 1, "k": keys })
    };
    let transform = json!({
        "ty": "tr",
        "p": fixed(json!([0, 0])),
        "a": fixed(json!([0, 0])),
        "s": fixed(json!([100, 100])),
        "r": fixed(json!(0)),
        "o": fixed(json!(100)),
    });
    let mut layers = Vec::new();
    for (s, shape) in styling.shapes.iter().enumerate() {
        let members: Vec<usize> = (0..contours)
            .filter(|&c| styling.shape_of.get(c) == Some(&s))
            .collect();
        if members.is_empty() {
            continue;
        }
        let mut items: Vec<Value> = members
            .iter()
            .map(|&c| json!({ "ty": "sh", "nm": format!("contour {c}"), "ks": animated(c) }))
            .collect();
        // The style of every frame (one when it does not change between the keys).
        let styles: Vec<Style> = if shape.stops.is_empty() || count < 2 {
            vec![shape.style_at(frames.first().map_or(0.0, |f| f.t))]
        } else {
            frames.iter().map(|f| shape.style_at(f.t)).collect()
        };
        // A paint drawn in some frame: its colour and opacity in each (0 where it is not).
        let paint_in = |s: &Style, fill: bool| {
            let (paint, opacity) = if fill {
                (s.fill, s.fill_opacity)
            } else {
                (s.stroke, s.stroke_opacity)
            };
            paint.map(|p| {
                let c = p.color();
                (rgba(c), json!(100.0 * opacity * f64::from(c.a) / 255.0))
            })
        };
        for fill in [true, false] {
            let Some((first_colour, _)) = styles.iter().find_map(|s| paint_in(s, fill)) else {
                continue;
            };
            let (mut colours, mut opacities) = (Vec::new(), Vec::new());
            for s in &styles {
                let (c, o) = paint_in(s, fill).unwrap_or((first_colour.clone(), json!(0.0)));
                colours.push(c);
                opacities.push(o);
            }
            let mut item = json!({
                "ty": if fill { "fl" } else { "st" },
                "c": keyed(colours),
                "o": keyed(opacities),
            });
            if fill {
                let rule = |s: &Style| match s.fill_rule {
                    FillRule::NonZero => 1,
                    FillRule::EvenOdd => 2,
                };
                // Lottie's fill rule cannot change: the first key's, whose contours the
                // shape was oriented for.
                item["r"] = json!(styles.first().map_or(1, rule));
            } else {
                // Frames without the stroke (it fades in or out) keep the width it is drawn with.
                let drawn = styles
                    .iter()
                    .find(|s| s.stroke.is_some())
                    .map_or(1.0, |s| s.stroke_width);
                let width = |s: &Style| {
                    if s.stroke.is_some() {
                        s.stroke_width
                    } else {
                        drawn
                    }
                };
                item["w"] = keyed(styles.iter().map(|s| json!(width(s) * scale)).collect());
                item["lc"] = json!(2);
                item["lj"] = json!(2);
            }
            items.push(item);
        }
        items.push(transform.clone());
        let name = shape.id.clone().unwrap_or_else(|| format!("shape {s}"));
        layers.push(json!({
            "ddd": 0,
            "ind": s + 1,
            "ty": 4,
            "nm": name,
            "sr": 1,
            "ks": {
                "o": fixed(json!(100)),
                "r": fixed(json!(0)),
                "p": fixed(json!([0, 0, 0])),
                "a": fixed(json!([0, 0, 0])),
                "s": fixed(json!([100, 100, 100])),
            },
            "ao": 0,
            "shapes": [{ "ty": "gr", "nm": "contours", "it": items }],
            "ip": 0,
            "op": count,
            "st": 0,
            "bm": 0,
        }));
    }
    // Lottie draws its first layer on top; SVG draws the last shape on top.
    layers.reverse();
    let doc = json!({
        "v": VERSION,
        "nm": "shapeblend",
        "fr": fps,
        "ip": 0,
        "op": count,
        "w": (view.width() * scale).round().max(1.0),
        "h": (view.height() * scale).round().max(1.0),
        "ddd": 0,
        "assets": [],
        "layers": layers,
    });
    doc.to_string()
}

/// The frames kept as keyframes of contour `c`: the first, the last, and the fewest between
/// them (greedy) such that linear interpolation between consecutive kept frames puts every
/// vertex of every frame within `tolerance` (user units) of its place.
pub(crate) fn kept_frames(frames: &[FrameData], c: usize, tolerance: f64) -> Vec<usize> {
    let n = frames.len();
    if n <= 2 || tolerance.is_nan() || tolerance <= 0.0 {
        return (0..n).collect();
    }
    let points = |k: usize| &frames[k].contours[c].points;
    // Whether every frame strictly between i and j lies within the tolerance of the line.
    let fits = |i: usize, j: usize| {
        (i + 1..j).all(|k| {
            let u = (k - i) as f64 / (j - i) as f64;
            points(i)
                .iter()
                .zip(points(j))
                .zip(points(k))
                .all(|((a, b), p)| a.lerp(*b, u).distance(*p) <= tolerance)
        })
    };
    let mut kept = vec![0];
    let mut i = 0;
    while i + 1 < n {
        let mut j = i + 1;
        while j + 1 < n && fits(i, j + 1) {
            j += 1;
        }
        kept.push(j);
        i = j;
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Shape, Style};

    fn frame(t: f64, s: f64) -> FrameData {
        let square = |x: f64, size: f64| {
            Contour::closed(vec![
                Point::new(x, 0.0),
                Point::new(x + size, 0.0),
                Point::new(x + size, size),
                Point::new(x, size),
            ])
        };
        FrameData {
            t,
            contours: vec![square(0.0, s), square(10.0, 2.0)],
        }
    }

    #[test]
    fn one_layer_per_shape_one_keyframe_per_frame() {
        let frames: Vec<FrameData> = (0..5)
            .map(|k| frame(k as f64 / 4.0, 1.0 + k as f64))
            .collect();
        let styling = Styling {
            shapes: vec![
                Shape::new(Some("big".into()), Style::default()),
                Shape::new(
                    None,
                    Style {
                        fill_rule: FillRule::EvenOdd,
                        ..Style::default()
                    },
                ),
            ],
            shape_of: vec![0, 1],
        };
        let view = Rect::new(-1.0, -2.0, 13.0, 6.0);
        let text = frames_to_lottie(&frames, &styling, view, (30.0, 28), 0.0);
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!((v["fr"].as_f64(), v["op"].as_u64()), (Some(30.0), Some(5)));
        // The view (14 × 8) scaled by 2 to a larger side of 28 pixels.
        assert_eq!((v["w"].as_f64(), v["h"].as_f64()), (Some(28.0), Some(16.0)));
        let layers = v["layers"].as_array().unwrap();
        assert_eq!(layers.len(), 2);
        // The last shape on top: first layer.
        assert_eq!(layers[1]["nm"], "big");
        let items = layers[0]["shapes"][0]["it"].as_array().unwrap();
        assert_eq!(items[1]["ty"], "fl");
        assert_eq!(items[1]["r"], 2);
        let big = layers[1]["shapes"][0]["it"][0]["ks"]["k"]
            .as_array()
            .unwrap();
        assert_eq!(big.len(), 5);
        // Frame 3's square of side 4, moved by the view's corner (1, 2) and scaled by 2.
        let v3 = &big[3]["s"][0]["v"];
        assert_eq!(v3[2], json!([10.0, 12.0]));
        assert_eq!(big[3]["t"], 3);
    }

    /// A square that slides at constant speed, then stops: two runs of keyframes, whatever the
    /// number of frames, at a tolerance; all of them at 0.
    #[test]
    fn linear_runs_take_two_keyframes() {
        let frames: Vec<FrameData> = (0..9)
            .map(|k| {
                let x = (k.min(5)) as f64;
                let mut f = frame(k as f64 / 8.0, 1.0);
                for p in &mut f.contours[0].points {
                    p.x += x;
                }
                f
            })
            .collect();
        assert_eq!(kept_frames(&frames, 0, 1e-9), vec![0, 5, 8]);
        assert_eq!(kept_frames(&frames, 0, 0.0), (0..9).collect::<Vec<_>>());
        // The second contour does not move: its first and last frames.
        assert_eq!(kept_frames(&frames, 1, 1e-9), vec![0, 8]);
    }
}
