//! Reading keys: JSON rings and shapes.
//!
//! A key file holds either one ring, `[[x, y], …]`, or a shape,
//! `{"contours": [[[x, y], …], …]}` (other keys are ignored). The first vertex is not repeated
//! at the end.

use std::path::Path;

use kurbo::Point;
use serde_json::Value;
use shapeblend::Ring;

use crate::fail::{from_lib, Failure};

/// A key as read from a file: its name for messages and its validated contours.
pub struct KeyShape {
    /// What messages call it (the path as given).
    pub name: String,
    /// Validated rings.
    pub contours: Vec<Ring>,
}

/// Largest key file accepted, in bytes.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Read and validate a key file.
pub fn read_key(path: &Path) -> Result<KeyShape, Failure> {
    let name = path.display().to_string();
    let meta = std::fs::metadata(path)
        .map_err(|e| Failure::input(format!("{name}: {}", io_reason(&e))))?;
    if meta.is_dir() {
        return Err(Failure::input(format!("{name}: is a folder, not a file")));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(Failure::input(format!(
            "{name}: file is larger than {} MiB",
            MAX_FILE_BYTES / (1024 * 1024)
        )));
    }
    let bytes =
        std::fs::read(path).map_err(|e| Failure::input(format!("{name}: {}", io_reason(&e))))?;
    let contours = parse_key(&bytes).map_err(|m| Failure::input(format!("{name}: {m}")))?;
    let rings = contours
        .into_iter()
        .enumerate()
        .map(|(k, pts)| Ring::with_contour(pts, k))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| from_lib(&name, e))?;
    Ok(KeyShape {
        name,
        contours: rings,
    })
}

/// A short reason for an I/O error.
pub fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    }
}

/// Parse the JSON of a key into raw contours (not yet validated as rings).
pub fn parse_key(bytes: &[u8]) -> Result<Vec<Vec<Point>>, String> {
    let text = std::str::from_utf8(bytes)
        .map_err(|_| "not UTF-8 text (is it a JSON file?)".to_string())?;
    if text.trim().is_empty() {
        return Err("the file is empty".to_string());
    }
    let value: Value = serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    match &value {
        Value::Array(_) => Ok(vec![ring_of(&value, 0)?]),
        Value::Object(map) => {
            let contours = map
                .get("contours")
                .ok_or("expected a list of points or an object with \"contours\"")?;
            let list = contours
                .as_array()
                .ok_or("\"contours\" must be a list of contours")?;
            if list.is_empty() {
                return Err("\"contours\" is empty".to_string());
            }
            list.iter()
                .enumerate()
                .map(|(k, c)| ring_of(c, k))
                .collect()
        }
        _ => Err("expected a list of points or an object with \"contours\"".to_string()),
    }
}

fn ring_of(value: &Value, contour: usize) -> Result<Vec<Point>, String> {
    let list = value
        .as_array()
        .ok_or_else(|| format!("contour {contour} must be a list of [x, y] points"))?;
    list.iter()
        .enumerate()
        .map(|(i, p)| point_of(p, contour, i))
        .collect()
}

fn point_of(value: &Value, contour: usize, vertex: usize) -> Result<Point, String> {
    let bad =
        || format!("contour {contour}, vertex {vertex}: expected a point [x, y] of two numbers");
    let pair = value.as_array().ok_or_else(bad)?;
    if pair.len() != 2 {
        return Err(bad());
    }
    let x = pair[0].as_f64().ok_or_else(bad)?;
    let y = pair[1].as_f64().ok_or_else(bad)?;
    Ok(Point::new(x, y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_shapes_parse() {
        let one = parse_key(b"[[0,0],[1,0],[0,1]]").unwrap();
        assert_eq!(one.len(), 1);
        let two = parse_key(br#"{"contours": [[[0,0],[1,0],[0,1]], [[5,5],[6,5],[5,6]]], "x": 1}"#)
            .unwrap();
        assert_eq!(two.len(), 2);
        assert_eq!(two[1][2], Point::new(5.0, 6.0));
    }

    #[test]
    fn errors_name_the_place() {
        let e = parse_key(br#"[[0,0],[1,"a"],[0,1]]"#).unwrap_err();
        assert_eq!(
            e,
            "contour 0, vertex 1: expected a point [x, y] of two numbers"
        );
        assert!(parse_key(b"").unwrap_err().contains("empty"));
        assert!(parse_key(b"[[0,0],[1e999,0]]")
            .unwrap_err()
            .contains("invalid JSON"));
        let deep = "[".repeat(100_000);
        assert!(parse_key(deep.as_bytes())
            .unwrap_err()
            .contains("invalid JSON"));
        assert!(parse_key(&[0xff, 0xfe, 0x00])
            .unwrap_err()
            .contains("UTF-8"));
    }
}
