//! Timing functions with the semantics of CSS (*CSS Easing Functions Level 1*), so that frames
//! can be timed as in the web and motion tools animators already use.
//!
//! An easing maps the fraction `x ∈ [0, 1]` of an animation's time to the fraction `y` of its
//! progress — here the blend parameter `t` of the frame shown at that time:
//!
//! * `linear`: `y = x`;
//! * `cubic-bezier(x1, y1, x2, y2)`: the curve `B(u)` from `(0, 0)` to `(1, 1)` with control
//!   points `(x1, y1)` and `(x2, y2)`, `x1, x2 ∈ [0, 1]` (so `B_x` is monotone and each `x`
//!   has one `u`); `y = B_y(u)` where `B_x(u) = x`, `u` found by Newton's method on `B_x`,
//!   with bisection where Newton's step would leave the bracket, to [`BEZIER_TOLERANCE`] in
//!   `x`. `y` may leave `[0, 1]` (an overshoot, as in CSS). The keywords are Béziers: `ease`
//!   `(0.25, 0.1, 0.25, 1)`, `ease-in` `(0.42, 0, 1, 1)`, `ease-out` `(0, 0, 0.58, 1)`,
//!   `ease-in-out` `(0.42, 0, 0.58, 1)`;
//! * `steps(n[, position])`: `n` equal jumps; the position says where (`jump-end`, the default,
//!   also `end`; `jump-start` or `start`; `jump-none`, `n ≥ 2`; `jump-both`), and
//!   `step-start` / `step-end` are `steps(1, start)` / `steps(1, end)`. With `j` jumps in all
//!   (`n`, `n − 1` for `jump-none`, `n + 1` for `jump-both`), `y = min(⌊n·x⌋ + s, j) / j`
//!   where `s` is 1 when the position jumps at the start, else 0.
//!
//! ```
//! use shapeblend::Easing;
//! let ease = Easing::parse("ease")?;
//! assert!((ease.at(0.5) - 0.8024033876).abs() < 1e-9);
//! assert_eq!(Easing::parse("steps(4)")?.at(0.3), 0.25);
//! # Ok::<(), shapeblend::Error>(())
//! ```

use crate::error::{Error, Result};

/// Where the jumps of [`Easing::Steps`] fall (CSS `<step-position>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepPosition {
    /// The first jump at the start (`jump-start`, `start`).
    JumpStart,
    /// The last jump at the end (`jump-end`, `end`, the default).
    JumpEnd,
    /// No jump at either end (`jump-none`).
    JumpNone,
    /// Jumps at both ends (`jump-both`).
    JumpBoth,
}

/// A timing function (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Easing {
    /// `y = x`.
    Linear,
    /// The cubic Bézier from `(0, 0)` to `(1, 1)` with these control points.
    CubicBezier {
        /// First control point's `x`, in `[0, 1]`.
        x1: f64,
        /// First control point's `y`.
        y1: f64,
        /// Second control point's `x`, in `[0, 1]`.
        x2: f64,
        /// Second control point's `y`.
        y2: f64,
    },
    /// `count` equal jumps at `position`.
    Steps {
        /// Number of steps, at least 1 (2 for [`StepPosition::JumpNone`]).
        count: u32,
        /// Where the jumps fall.
        position: StepPosition,
    },
}

/// How close to `x` the Bézier's `B_x(u)` is brought.
pub const BEZIER_TOLERANCE: f64 = 1e-12;

impl Easing {
    /// CSS `ease`.
    pub const EASE: Easing = Easing::bezier(0.25, 0.1, 0.25, 1.0);
    /// CSS `ease-in`.
    pub const EASE_IN: Easing = Easing::bezier(0.42, 0.0, 1.0, 1.0);
    /// CSS `ease-out`.
    pub const EASE_OUT: Easing = Easing::bezier(0.0, 0.0, 0.58, 1.0);
    /// CSS `ease-in-out`.
    pub const EASE_IN_OUT: Easing = Easing::bezier(0.42, 0.0, 0.58, 1.0);

    const fn bezier(x1: f64, y1: f64, x2: f64, y2: f64) -> Easing {
        Easing::CubicBezier { x1, y1, x2, y2 }
    }

    /// Parses a CSS easing function: `linear`, `ease`, `ease-in`, `ease-out`, `ease-in-out`,
    /// `cubic-bezier(x1, y1, x2, y2)`, `steps(n)`, `steps(n, position)`, `step-start`,
    /// `step-end`. [`Error::InvalidOption`] names what is wrong.
    pub fn parse(text: &str) -> Result<Easing> {
        let s = text.trim();
        let bad = |why: &str| Error::InvalidOption(format!("easing \"{text}\": {why}"));
        let args = |name: &str| -> Option<Vec<&str>> {
            let inner = s.strip_prefix(name)?.trim_start().strip_prefix('(')?;
            let inner = inner.strip_suffix(')')?;
            Some(inner.split(',').map(str::trim).collect())
        };
        match s {
            "linear" => return Ok(Easing::Linear),
            "ease" => return Ok(Easing::EASE),
            "ease-in" => return Ok(Easing::EASE_IN),
            "ease-out" => return Ok(Easing::EASE_OUT),
            "ease-in-out" => return Ok(Easing::EASE_IN_OUT),
            "step-start" => {
                return Ok(Easing::Steps {
                    count: 1,
                    position: StepPosition::JumpStart,
                })
            }
            "step-end" => {
                return Ok(Easing::Steps {
                    count: 1,
                    position: StepPosition::JumpEnd,
                })
            }
            _ => {}
        }
        if let Some(v) = args("cubic-bezier") {
            let nums: Vec<f64> = v
                .iter()
                .map(|x| x.parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|_| bad("cubic-bezier takes four numbers"))?;
            let [x1, y1, x2, y2] = nums[..] else {
                return Err(bad("cubic-bezier takes four numbers"));
            };
            if !nums.iter().all(|x| x.is_finite()) {
                return Err(bad("the numbers must be finite"));
            }
            if !(0.0..=1.0).contains(&x1) || !(0.0..=1.0).contains(&x2) {
                return Err(bad("x1 and x2 must be between 0 and 1"));
            }
            return Ok(Easing::bezier(x1, y1, x2, y2));
        }
        if let Some(v) = args("steps") {
            let count: u32 = v
                .first()
                .and_then(|n| n.parse().ok())
                .filter(|&n| n >= 1)
                .ok_or_else(|| bad("steps takes a whole number of steps, at least 1"))?;
            let position = match v.get(1).copied() {
                None | Some("jump-end") | Some("end") => StepPosition::JumpEnd,
                Some("jump-start") | Some("start") => StepPosition::JumpStart,
                Some("jump-none") => StepPosition::JumpNone,
                Some("jump-both") => StepPosition::JumpBoth,
                Some(other) => {
                    return Err(bad(&format!(
                        "unknown step position \"{other}\"; use jump-start, jump-end, jump-none, jump-both, start or end"
                    )))
                }
            };
            if v.len() > 2 {
                return Err(bad("steps takes a count and a position"));
            }
            if position == StepPosition::JumpNone && count < 2 {
                return Err(bad("steps with jump-none needs at least 2 steps"));
            }
            return Ok(Easing::Steps { count, position });
        }
        Err(bad(
            "use linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(x1, y1, x2, y2), steps(n[, position]), step-start or step-end",
        ))
    }

    /// The progress at the fraction `x` of the time (clamped to `[0, 1]`).
    pub fn at(&self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        match *self {
            Easing::Linear => x,
            Easing::CubicBezier { x1, y1, x2, y2 } => {
                // B(u) = 3(1 − u)²u·p1 + 3(1 − u)u²·p2 + u³ for each coordinate.
                let b = |p1: f64, p2: f64, u: f64| {
                    let v = 1.0 - u;
                    3.0 * v * v * u * p1 + 3.0 * v * u * u * p2 + u * u * u
                };
                let db = |p1: f64, p2: f64, u: f64| {
                    let v = 1.0 - u;
                    3.0 * v * v * p1 + 6.0 * v * u * (p2 - p1) + 3.0 * u * u * (1.0 - p2)
                };
                let (mut lo, mut hi, mut u) = (0.0_f64, 1.0_f64, x);
                for _ in 0..64 {
                    let err = b(x1, x2, u) - x;
                    if err.abs() <= BEZIER_TOLERANCE {
                        break;
                    }
                    if err > 0.0 {
                        hi = u;
                    } else {
                        lo = u;
                    }
                    let slope = db(x1, x2, u);
                    let next = u - err / slope;
                    u = if slope > 0.0 && next > lo && next < hi {
                        next
                    } else {
                        0.5 * (lo + hi)
                    };
                }
                b(y1, y2, u)
            }
            Easing::Steps { count, position } => {
                let n = f64::from(count);
                let mut step = (x * n).floor();
                if matches!(position, StepPosition::JumpStart | StepPosition::JumpBoth) {
                    step += 1.0;
                }
                let jumps = match position {
                    StepPosition::JumpStart | StepPosition::JumpEnd => n,
                    StepPosition::JumpNone => n - 1.0,
                    StepPosition::JumpBoth => n + 1.0,
                };
                step.min(jumps) / jumps
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The CSS keywords against values computed independently, by 200 bisections of `B_x` in
    /// Python (`ease` at ½ is the 0.8024033877 that browsers give).
    #[test]
    fn keywords_match_reference_curves() {
        let reference = [
            (
                "ease",
                [
                    0.408_510_591_355_395_86,
                    0.802_403_387_584_857,
                    0.960_458_978_348_974_1,
                ],
            ),
            (
                "ease-in",
                [
                    0.093_464_650_718_824_84,
                    0.315_356_812_572_539_45,
                    0.621_861_869_174_89,
                ],
            ),
            (
                "ease-out",
                [
                    0.378_138_130_825_109_66,
                    0.684_643_187_427_460_6,
                    0.906_535_349_281_175_2,
                ],
            ),
            (
                "ease-in-out",
                [0.129_161_931_047_319_8, 0.5, 0.870_838_068_952_680_2],
            ),
            (
                "cubic-bezier(0.1, 0.7, 1, 0.1)",
                [
                    0.350_421_120_776_172_93,
                    0.417_276_783_052_457_97,
                    0.489_875_997_897_282_64,
                ],
            ),
        ];
        for (name, ys) in reference {
            let e = Easing::parse(name).unwrap();
            for (x, y) in [0.25, 0.5, 0.75].into_iter().zip(ys) {
                assert!(
                    (e.at(x) - y).abs() < 1e-11,
                    "{name} at {x}: {} vs {y}",
                    e.at(x)
                );
            }
            assert_eq!((e.at(0.0), e.at(1.0)), (0.0, 1.0), "{name}");
        }
        assert_eq!(Easing::parse("linear").unwrap().at(0.3), 0.3);
    }

    #[test]
    fn steps_jump_where_css_says() {
        let at = |s: &str, x: f64| Easing::parse(s).unwrap().at(x);
        for (s, xs, ys) in [
            (
                "steps(4)",
                [0.0, 0.24, 0.25, 0.99, 1.0],
                [0.0, 0.0, 0.25, 0.75, 1.0],
            ),
            (
                "steps(4, start)",
                [0.0, 0.24, 0.25, 0.99, 1.0],
                [0.25, 0.25, 0.5, 1.0, 1.0],
            ),
            (
                "steps(4, jump-none)",
                [0.0, 0.24, 0.25, 0.99, 1.0],
                [0.0, 0.0, 1.0 / 3.0, 1.0, 1.0],
            ),
            (
                "steps(4, jump-both)",
                [0.0, 0.24, 0.25, 0.99, 1.0],
                [0.2, 0.2, 0.4, 0.8, 1.0],
            ),
            (
                "step-start",
                [0.0, 0.5, 1.0, 1.0, 1.0],
                [1.0, 1.0, 1.0, 1.0, 1.0],
            ),
            (
                "step-end",
                [0.0, 0.5, 0.99, 1.0, 1.0],
                [0.0, 0.0, 0.0, 1.0, 1.0],
            ),
        ] {
            for (x, y) in xs.into_iter().zip(ys) {
                assert!(
                    (at(s, x) - y).abs() < 1e-15,
                    "{s} at {x}: {} vs {y}",
                    at(s, x)
                );
            }
        }
    }

    #[test]
    fn beziers_are_monotone_in_time_and_bad_text_is_refused() {
        let e = Easing::parse("cubic-bezier(0.9, -0.5, 0.1, 1.5)").unwrap();
        // The progress overshoots (y outside [0, 1]) but B_x is solved everywhere.
        let ys: Vec<f64> = (0..=100).map(|k| e.at(k as f64 / 100.0)).collect();
        assert!(ys.iter().any(|&y| y < 0.0) && ys.iter().any(|&y| y > 1.0));
        for bad in [
            "cubic-bezier(1.5, 0, 0, 1)",
            "cubic-bezier(0, 0, 1)",
            "cubic-bezier(a, 0, 1, 1)",
            "steps(0)",
            "steps(1, jump-none)",
            "steps(2, middle)",
            "bounce",
        ] {
            let err = Easing::parse(bad).unwrap_err().to_string();
            assert!(err.contains(bad), "{bad}: {err}");
        }
    }
}
