//! JSON contours in, frames out.

mod common;
use kurbo::Point;
use shapeblend_io::{frames_from_json, frames_to_json, read_json};
use shapeblend_io::{Contour, FrameData, IoError};

fn err(text: &str) -> String {
    match read_json(text, "in.json") {
        Err(e @ IoError::Json { .. }) => e.to_string(),
        other => panic!("expected a JSON error for {text:.60}, got {other:?}"),
    }
}

#[test]
fn one_ring_or_an_object_with_contours() {
    let one = read_json("[[0,0],[10,0],[10,10]]", "a.json").expect("ring");
    assert_eq!(one.contours.len(), 1);
    assert_eq!(one.contours[0].points.len(), 3);
    assert!(one.contours[0].closed);
    let obj = read_json(
        r#"{"source": "x", "units": "pixels, y down",
            "contours": [[[0,0],[100,0],[100,100],[0,100]], [[20,20],[80,20],[80,80],[20,80]]]}"#,
        "b.json",
    )
    .expect("object");
    assert_eq!(obj.contours.len(), 2);
    // Taken as given: both run the same way, so neither is a hole; a reversed inner ring is.
    assert!(!obj.contours[0].is_hole() && !obj.contours[1].is_hole());
    let holed = read_json(
        r#"{"contours": [[[0,0],[100,0],[100,100],[0,100]], [[20,20],[20,80],[80,80],[80,20]]]}"#,
        "h.json",
    )
    .expect("object");
    assert!(!holed.contours[0].is_hole() && holed.contours[1].is_hole());
    assert_eq!(holed.contours[1].points[1], Point::new(20.0, 80.0));
    assert_eq!(obj.view_box, kurbo::Rect::new(0.0, 0.0, 100.0, 100.0));
    let open = read_json(
        r#"{"contours": [[[0,0],[1,1],[2,0]]], "closed": [false]}"#,
        "c.json",
    )
    .expect("open");
    assert!(!open.contours[0].closed);
}

#[test]
fn json_points_are_kept_exactly() {
    // No repair here: the command line reports repeated vertices and drops them.
    let d = read_json("[[0,0],[10,0],[10,10],[0,0]]", "a.json").expect("ring");
    assert_eq!(d.contours[0].points.len(), 4);
    assert_eq!(d.contours[0].points[3], Point::new(0.0, 0.0));
}

#[test]
fn errors_name_the_problem() {
    assert!(err(r#"[[0,0],["1",2],[3,3]]"#).contains("contour 0, vertex 1: x is a string"));
    assert!(err(r#"{"contours": [[[0,0],[1,2,3]]]}"#).contains("vertex 1 has 3 numbers"));
    assert!(err(r#"{"contours": [[0,0]]}"#).contains("contour 0, vertex 0 is a number"));
    assert!(err(r#"{"shapes": []}"#).contains("no \"contours\" key"));
    assert!(err(r#""hello""#).contains("top level is a string"));
    assert!(err("[[0,0],[1,1e999]]").contains("in.json"));
    assert!(err("[[0,0],[1,").contains("EOF"));
    assert!(err(r#"{"contours": [[[0,0]]], "closed": [1]}"#).contains("\"closed\"[0]"));
    // Deep nesting stops at serde_json's recursion limit instead of overflowing the stack.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    assert!(err(&deep).contains("recursion limit"));
    assert!(matches!(
        read_json("[]", "e.json"),
        Err(IoError::NoShapes { .. })
    ));
    // One line each.
    assert!(!err(r#"[[0,0],["1",2]]"#).contains('\n'));
}

#[test]
fn frames_round_trip_at_full_precision() {
    let frames = vec![
        FrameData {
            t: 0.0,
            contours: vec![
                Contour::closed(vec![
                    Point::new(0.1, 0.2),
                    Point::new(1.0 / 3.0, std::f64::consts::PI),
                    Point::new(-1e-300, 12345.678901234567),
                ]),
                Contour::open(vec![Point::new(5.0, 5.0), Point::new(6.0, 7.0)]),
            ],
        },
        FrameData {
            t: 1.0 / 7.0,
            contours: vec![
                Contour::closed(vec![Point::new(2.0, 2.0); 3]),
                Contour::open(vec![Point::new(f64::MAX, f64::MIN_POSITIVE); 2]),
            ],
        },
    ];
    let text = frames_to_json(&frames);
    assert!(text.contains("\"frames\""));
    let back = frames_from_json(&text, "f.json").expect("re-read");
    assert_eq!(back, frames);
}
