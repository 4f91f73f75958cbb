//! The readers never panic, whatever they are given, and what they return is finite
//! (bounded proptest runs; the fuzz targets in `fuzz/` go much further).
//! `PROPTEST_CASES` raises the number of cases.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use shapeblend_io::read_json;
use shapeblend_io::read_svg;
use shapeblend_io::{Drawing, ReadOptions};

fn config() -> Config {
    let env = Config::default();
    Config {
        cases: if std::env::var_os("PROPTEST_CASES").is_some() {
            env.cases
        } else {
            256
        },
        rng_seed: RngSeed::Fixed(0x0bad_f11e),
        failure_persistence: None,
        ..env
    }
}

fn check<S: Strategy>(strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S::Value: std::fmt::Debug,
{
    if let Err(e) = TestRunner::new(config()).run(&strategy, test) {
        panic!("{e}");
    }
}

fn finite(d: &Drawing) -> bool {
    d.contours
        .iter()
        .all(|c| c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()))
}

/// Text made of JSON's own pieces, so that most cases get past the first byte.
fn jsonish() -> impl Strategy<Value = String> {
    let piece = prop_oneof![
        Just("[".to_string()),
        Just("]".to_string()),
        Just(",".to_string()),
        Just("{\"contours\":".to_string()),
        Just("\"closed\":".to_string()),
        Just("}".to_string()),
        Just("true".to_string()),
        Just("null".to_string()),
        Just("\"x\"".to_string()),
        Just("1e999".to_string()),
        Just("-0".to_string()),
        (-1e6f64..1e6).prop_map(|x| x.to_string()),
        any::<f64>().prop_map(|x| format!("{x:e}")),
    ];
    proptest::collection::vec(piece, 0..60).prop_map(|v| v.concat())
}

#[test]
fn json_reader_never_panics() {
    check(prop_oneof![any::<String>(), jsonish()], |text| {
        if let Ok(d) = read_json(&text, "p.json") {
            prop_assert!(finite(&d), "{d:?}");
        }
        Ok(())
    });
}

/// Path data made of commands and numbers, some absurd.
fn path_data() -> impl Strategy<Value = String> {
    let piece = prop_oneof![
        "[MmLlHhVvCcSsQqTtAaZz]".prop_map(|s| s),
        (-100.0f64..100.0).prop_map(|x| format!("{x} ")),
        Just("1e30 ".to_string()),
        Just("1e300 ".to_string()),
        Just("NaN ".to_string()),
        Just("0 1 ".to_string()),
        Just(",".to_string()),
    ];
    proptest::collection::vec(piece, 0..40).prop_map(|v| v.concat())
}

fn transform() -> impl Strategy<Value = String> {
    prop_oneof![
        Just(String::new()),
        (-1e3f64..1e3).prop_map(|s| format!("scale({s})")),
        Just("scale(1e38)".to_string()),
        Just("rotate(1e20)".to_string()),
        Just("matrix(0 0 0 0 0 0)".to_string()),
        Just("skewX(89.9999)".to_string()),
    ]
}

#[test]
fn svg_reader_never_panics_on_path_data() {
    check(
        (path_data(), transform(), prop::option::of(1e-6f64..10.0)),
        |(d, transform, tolerance)| {
            let svg = format!(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\"><path d=\"{d}\" transform=\"{transform}\" stroke=\"black\"/></svg>"
            );
            if let Ok(drawing) = read_svg(svg.as_bytes(), "p.svg", None, &ReadOptions { tolerance })
            {
                prop_assert!(finite(&drawing), "{drawing:?}");
                for c in &drawing.contours {
                    let least = if c.closed { 3 } else { 2 };
                    prop_assert!(c.points.len() >= least, "{c:?}");
                }
            }
            Ok(())
        },
    );
}
