//! JSON contours in, JSON frames out (serde_json).
//!
//! # Input
//!
//! Either one ring, `[[x, y], …]`, or an object with a `contours` key holding a list of rings,
//! `{"contours": [[[x, y], …], …]}` (other keys such as `source` or `licence` are ignored).
//! An optional `"closed": [true, false, …]` key marks open polylines (default: all closed).
//! Points are in user units, y down (like the shared silhouette files). Contours are taken
//! exactly as given — no reorientation and no de-duplication — because JSON keys are exact
//! data whose vertex `i` may be matched by index; the command line reports and repairs
//! repeated vertices, and the core refuses what it cannot blend. Vertex counts are *not* checked here
//! (that is the core's job); only the JSON's shape: a string where a number belongs, a point
//! with three numbers, wrong nesting — each gives a one-line error naming the place. serde_json's
//! recursion limit (128 levels) stays on, so absurdly deep nesting is an error, not a crash.
//!
//! # Output
//!
//! `{"frames": [{"t": 0.5, "contours": [[[x, y], …], …], "closed": [true, …]}, …]}` with every
//! number at full `f64` precision (serde_json prints the shortest representation that reads
//! back to the same `f64`).

use crate::error::IoError;
use crate::geom;
use crate::model::{Contour, Drawing, FrameData, Style, Styling};
use kurbo::{Point, Rect};
use serde_json::Value;

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

fn point(v: &Value, where_: &str) -> Result<Point, String> {
    let arr = v
        .as_array()
        .ok_or_else(|| format!("{where_} is {}, expected [x, y]", kind(v)))?;
    if arr.len() != 2 {
        return Err(format!(
            "{where_} has {} numbers, expected 2 ([x, y])",
            arr.len()
        ));
    }
    let num = |i: usize, name: &str| -> Result<f64, String> {
        let x = &arr[i];
        let f = x
            .as_f64()
            .ok_or_else(|| format!("{where_}: {name} is {}, expected a number", kind(x)))?;
        if f.is_finite() {
            Ok(f)
        } else {
            Err(format!("{where_}: {name} is not finite"))
        }
    };
    Ok(Point::new(num(0, "x")?, num(1, "y")?))
}

fn ring(v: &Value, where_: &str) -> Result<Vec<Point>, String> {
    let arr = v
        .as_array()
        .ok_or_else(|| format!("{where_} is {}, expected a list of [x, y]", kind(v)))?;
    arr.iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("{where_}, vertex {i}")))
        .collect()
}

/// Parses JSON contours from text; `label` names the file in errors.
pub fn read_json(text: &str, label: &str) -> Result<Drawing, IoError> {
    let err = |msg: String| IoError::Json {
        path: label.to_string(),
        msg,
    };
    let v: Value = serde_json::from_str(text).map_err(|e| err(e.to_string()))?;
    let mut closed_flags: Option<Vec<bool>> = None;
    let rings: Vec<Vec<Point>> = match &v {
        Value::Array(_) => vec![ring(&v, "contour 0").map_err(err)?],
        Value::Object(map) => {
            let cs = map
                .get("contours")
                .ok_or_else(|| err("no \"contours\" key (expected {\"contours\": [[[x, y], …], …]} or [[x, y], …])".into()))?;
            let list = cs.as_array().ok_or_else(|| {
                err(format!(
                    "\"contours\" is {}, expected a list of rings",
                    kind(cs)
                ))
            })?;
            if let Some(c) = map.get("closed") {
                let flags = c
                    .as_array()
                    .ok_or_else(|| {
                        err(format!(
                            "\"closed\" is {}, expected a list of booleans",
                            kind(c)
                        ))
                    })?
                    .iter()
                    .enumerate()
                    .map(|(i, b)| {
                        b.as_bool().ok_or_else(|| {
                            err(format!(
                                "\"closed\"[{i}] is {}, expected true or false",
                                kind(b)
                            ))
                        })
                    })
                    .collect::<Result<Vec<bool>, IoError>>()?;
                if flags.len() != list.len() {
                    return Err(err(format!(
                        "\"closed\" has {} entries for {} contours",
                        flags.len(),
                        list.len()
                    )));
                }
                closed_flags = Some(flags);
            }
            list.iter()
                .enumerate()
                .map(|(i, r)| ring(r, &format!("contour {i}")))
                .collect::<Result<_, _>>()
                .map_err(err)?
        }
        other => {
            return Err(err(format!(
                "the top level is {}, expected a list of [x, y] or an object with \"contours\"",
                kind(other)
            )))
        }
    };
    let contours: Vec<Contour> = rings
        .into_iter()
        .enumerate()
        .map(|(i, pts)| {
            // Taken as given: no de-duplication and no reorientation. JSON keys are exact data
            // (vertex i may be matched by index), so repairs are the caller's, and reported.
            let closed = closed_flags.as_ref().is_none_or(|f| f[i]);
            Contour {
                points: pts,
                closed,
            }
        })
        .collect();
    if contours.iter().all(|c| c.points.is_empty()) {
        return Err(IoError::NoShapes {
            path: label.to_string(),
            msg: "the JSON holds no points".into(),
        });
    }
    let view_box = geom::bounds(contours.iter()).unwrap_or(Rect::ZERO);
    let styling = Styling::single(contours.len(), Style::default());
    Ok(Drawing {
        contours,
        styling,
        view_box,
        dropped: Vec::new(),
    })
}

/// Reads a JSON contour file.
pub fn read_json_file(path: &std::path::Path, label: &str) -> Result<Drawing, IoError> {
    let text = std::fs::read_to_string(path).map_err(|source| IoError::Read {
        path: label.to_string(),
        source,
    })?;
    read_json(&text, label)
}

fn contours_value(cs: &[Contour]) -> Value {
    Value::Array(
        cs.iter()
            .map(|c| {
                Value::Array(
                    c.points
                        .iter()
                        .map(|p| serde_json::json!([p.x, p.y]))
                        .collect(),
                )
            })
            .collect(),
    )
}

/// Serialises frames as `{"frames": [{"t", "contours", "closed"}, …]}` (pretty printed).
/// Non-finite coordinates (which JSON cannot hold) become `null`.
pub fn frames_to_json(frames: &[FrameData]) -> String {
    let frames: Vec<Value> = frames
        .iter()
        .map(|f| {
            serde_json::json!({
                "t": f.t,
                "contours": contours_value(&f.contours),
                "closed": f.contours.iter().map(|c| c.closed).collect::<Vec<_>>(),
            })
        })
        .collect();
    let mut s = serde_json::to_string_pretty(&serde_json::json!({ "frames": frames }))
        .unwrap_or_else(|_| String::from("{\"frames\": []}"));
    s.push('\n');
    s
}

/// Parses a frames file written by [`frames_to_json`] (used by tests and by tools that want to
/// re-read a blend).
pub fn frames_from_json(text: &str, label: &str) -> Result<Vec<FrameData>, IoError> {
    let err = |msg: String| IoError::Json {
        path: label.to_string(),
        msg,
    };
    let v: Value = serde_json::from_str(text).map_err(|e| err(e.to_string()))?;
    let frames = v
        .get("frames")
        .and_then(Value::as_array)
        .ok_or_else(|| err("expected {\"frames\": [...]}".into()))?;
    frames
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let t = f
                .get("t")
                .and_then(Value::as_f64)
                .ok_or_else(|| err(format!("frame {k}: no number \"t\"")))?;
            let list = f
                .get("contours")
                .and_then(Value::as_array)
                .ok_or_else(|| err(format!("frame {k}: no list \"contours\"")))?;
            let closed = f.get("closed").and_then(Value::as_array);
            let contours = list
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let points = ring(r, &format!("frame {k}, contour {i}")).map_err(err)?;
                    let closed = closed
                        .and_then(|c| c.get(i))
                        .and_then(Value::as_bool)
                        .unwrap_or(true);
                    Ok(Contour { points, closed })
                })
                .collect::<Result<Vec<_>, IoError>>()?;
            Ok(FrameData { t, contours })
        })
        .collect()
}
