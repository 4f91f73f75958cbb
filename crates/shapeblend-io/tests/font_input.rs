//! Font glyphs in: Inter variable at several weights keeps exact vertex correspondence.
//!
//! The font is `tests/data/Inter.var.ttf` (SIL OFL 1.1, `tests/data/Inter-COPYRIGHT.txt`).

mod common;
use shapeblend_io::{parse_glyph_selector, GlyphSelector};
use shapeblend_io::{read_input, IoError, ReadOptions};

fn font() -> Option<String> {
    let p = common::data("Inter.var.ttf");
    if p.is_file() {
        Some(p.display().to_string())
    } else {
        eprintln!("skipping: {} is missing", p.display());
        None
    }
}

fn glyph(sel: &str) -> Result<shapeblend_io::Drawing, IoError> {
    let f = font().unwrap_or_default();
    read_input(&format!("{f}#{sel}"), &ReadOptions::default())
}

#[test]
fn same_glyph_at_two_weights_has_the_same_structure() {
    if font().is_none() {
        return;
    }
    for g in ["A", "g", "B", "8", "a", "S", "&", "U+00E9"] {
        let thin = glyph(&format!("{g}@wght=100")).expect(g);
        let bold = glyph(&format!("{g}@wght=900")).expect(g);
        assert!(!thin.contours.is_empty(), "{g}");
        assert_eq!(thin.contours.len(), bold.contours.len(), "{g}: contours");
        for (a, b) in thin.contours.iter().zip(&bold.contours) {
            assert_eq!(a.points.len(), b.points.len(), "{g}: points");
            assert_eq!(a.is_hole(), b.is_hole(), "{g}: hole sign");
        }
        // And the outlines really differ (the axis was applied).
        let moved = thin
            .contours
            .iter()
            .zip(&bold.contours)
            .flat_map(|(a, b)| a.points.iter().zip(&b.points))
            .any(|(p, q)| p.distance(*q) > 10.0);
        assert!(moved, "{g}: weight made no difference");
    }
}

#[test]
fn default_instance_and_weight_900_differ_but_match_in_structure() {
    if font().is_none() {
        return;
    }
    let d = glyph("o").expect("o");
    let b = glyph("o@wght=900").expect("o bold");
    assert_eq!(d.contours.len(), 2);
    assert_eq!(d.contours.iter().filter(|c| c.is_hole()).count(), 1);
    assert_eq!(
        d.contours
            .iter()
            .map(|c| c.points.len())
            .collect::<Vec<_>>(),
        b.contours
            .iter()
            .map(|c| c.points.len())
            .collect::<Vec<_>>()
    );
    // Bolder means a smaller counter.
    let hole = |d: &shapeblend_io::Drawing| {
        d.contours
            .iter()
            .find(|c| c.is_hole())
            .map(|c| -c.signed_area())
            .unwrap_or(0.0)
    };
    assert!(hole(&b) < hole(&d));
}

#[test]
fn holes_by_sign() {
    if font().is_none() {
        return;
    }
    let b = glyph("B").expect("B");
    assert_eq!(b.contours.iter().filter(|c| c.is_hole()).count(), 2);
    assert_eq!(b.contours.iter().filter(|c| !c.is_hole()).count(), 1);
}

#[test]
fn code_point_and_character_name_the_same_glyph() {
    if font().is_none() {
        return;
    }
    assert_eq!(glyph("A").expect("A"), glyph("U+0041").expect("U+0041"));
    assert_eq!(
        glyph("A@wght=700").expect("A"),
        glyph("u+41@wght=700").expect("u+41")
    );
}

#[test]
fn glyphs_are_y_down_like_svg() {
    if font().is_none() {
        return;
    }
    // The apex of 'A' is its topmost point: smallest y, near the middle of the advance.
    let a = glyph("A").expect("A");
    let top = a
        .contours
        .iter()
        .flat_map(|c| c.points.iter())
        .min_by(|p, q| p.y.total_cmp(&q.y))
        .copied()
        .expect("points");
    let bottom = a
        .contours
        .iter()
        .flat_map(|c| c.points.iter())
        .map(|p| p.y)
        .fold(f64::MIN, f64::max);
    let mid = a.view_box.center().x;
    assert!(
        (top.x - mid).abs() < a.view_box.width() * 0.2,
        "apex {top:?}"
    );
    assert!(top.y < bottom);
    // The baseline is below the cap height and inside the view box.
    assert!(bottom <= a.view_box.y1 && top.y >= a.view_box.y0);
    // 'g' descends below the baseline of 'A'.
    let g = glyph("g").expect("g");
    let gb = g
        .contours
        .iter()
        .flat_map(|c| c.points.iter())
        .map(|p| p.y)
        .fold(f64::MIN, f64::max);
    assert!(gb > bottom + 100.0);
}

#[test]
fn glyph_errors() {
    if font().is_none() {
        return;
    }
    match glyph("A@wdth=100") {
        Err(e @ IoError::NoAxis { .. }) => {
            let m = e.to_string();
            assert!(
                m.contains("wdth") && m.contains("wght") && m.contains("Inter"),
                "{m}"
            );
        }
        other => panic!("expected NoAxis, got {other:?}"),
    }
    assert!(matches!(
        glyph("A@wght=2000"),
        Err(IoError::AxisRange { .. })
    ));
    match glyph("U+10FFFD") {
        Err(e @ IoError::GlyphMissing { .. }) => assert!(e.to_string().contains("U+10FFFD")),
        other => panic!("expected GlyphMissing, got {other:?}"),
    }
    assert!(matches!(glyph(" "), Err(IoError::NoShapes { .. })));
    assert!(matches!(glyph("AB"), Err(IoError::Selector { .. })));
    assert!(matches!(glyph("A@wght"), Err(IoError::Selector { .. })));
    assert!(matches!(
        glyph("A@wght=bold"),
        Err(IoError::Selector { .. })
    ));
    let f = font().unwrap_or_default();
    assert!(matches!(
        read_input(&f, &ReadOptions::default()),
        Err(IoError::Selector { .. })
    ));
    // Not a font.
    let tmp = common::tmp();
    let p = tmp.path().join("fake.ttf");
    std::fs::write(&p, b"this is not a font").expect("write");
    assert!(matches!(
        read_input(&format!("{}#A", p.display()), &ReadOptions::default()),
        Err(IoError::Font { .. })
    ));
    assert!(matches!(
        read_input(
            &format!("{}#A", tmp.path().join("absent.ttf").display()),
            &ReadOptions::default()
        ),
        Err(IoError::Read { .. })
    ));
}

#[test]
fn selector_parsing() {
    assert_eq!(
        parse_glyph_selector("g@wght=900,opsz=32").expect("sel"),
        GlyphSelector {
            ch: 'g',
            variations: vec![("wght".into(), 900.0), ("opsz".into(), 32.0)]
        }
    );
    assert_eq!(parse_glyph_selector("@").expect("at").ch, '@');
    assert_eq!(parse_glyph_selector("U+20AC").expect("euro").ch, '€');
    assert!(parse_glyph_selector("").is_err());
    assert!(parse_glyph_selector("U+D800").is_err());
    assert!(parse_glyph_selector("A@wght=inf").is_err());
}
