//! Styles between the keys: a frame at `t` is drawn in a style between its first key's and
//! its second key's.
//!
//! A contour pair whose keys are drawn in different styles (a red square that becomes a blue
//! circle with a green outline) is drawn at `t` in the blend of the two, so that the frame at
//! `t = 0` looks like the first key and the one at `t = 1` like the second, as SVG's and CSS's
//! own animations of these properties do:
//!
//! * **colours** by their sRGB channels and alpha, `c(t) = c_A + t·(c_B − c_A)`, rounded to
//!   8 bits (how browsers animate `fill` and `stroke`);
//! * **opacities** and the **stroke width** linearly;
//! * a paint that one key has and the other has not (a stroke only the second key draws)
//!   keeps its colour and fades: its opacity goes from 0 (or to 0) linearly, and its width is
//!   its key's;
//! * the **fill rule**, which has no in-between, is the nearer key's (the first key's for
//!   `t < ½`), and so is a gradient or pattern ([`Paint::Other`]).
//!
//! `t = 0` gives the first style and `t = 1` the second exactly; `t` outside `[0, 1]`
//! (overshooting easings) is clamped for the style.

use crate::model::{Color, Paint, Style};

/// Linear interpolation of `a` and `b`.
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + t * (b - a)
}

/// The sRGB channels and alpha of `a` and `b` interpolated and rounded.
fn blend_color(a: Color, b: Color, t: f64) -> Color {
    let ch = |x: u8, y: u8| {
        lerp(f64::from(x), f64::from(y), t)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Color {
        r: ch(a.r, b.r),
        g: ch(a.g, b.g),
        b: ch(a.b, b.b),
        a: ch(a.a, b.a),
    }
}

/// A paint (fill or stroke) at `t`: its paint and opacity, from each key's paint and opacity.
fn blend_paint(
    (pa, oa): (Option<Paint>, f64),
    (pb, ob): (Option<Paint>, f64),
    t: f64,
) -> (Option<Paint>, f64) {
    match (pa, pb) {
        (None, None) => (None, lerp(oa, ob, t)),
        // Only one key paints: its paint fades in or out.
        (Some(p), None) => (Some(p), lerp(oa, 0.0, t)),
        (None, Some(p)) => (Some(p), lerp(0.0, ob, t)),
        (Some(Paint::Color(x)), Some(Paint::Color(y))) => {
            (Some(Paint::Color(blend_color(x, y, t))), lerp(oa, ob, t))
        }
        // A gradient or pattern has no in-between: the nearer key's.
        (Some(x), Some(y)) => (Some(if t < 0.5 { x } else { y }), lerp(oa, ob, t)),
    }
}

impl Style {
    /// The style a frame at `t` between a key drawn in `self` (`t = 0`) and one drawn in
    /// `end` (`t = 1`) is drawn in (see the [module docs](self)).
    ///
    /// ```
    /// use shapeblend_io::{Color, Paint, Style};
    /// let red = Style { fill: Some(Paint::Color(Color::rgb(255, 0, 0))), ..Style::default() };
    /// let blue = Style { fill: Some(Paint::Color(Color::rgb(0, 0, 255))), ..Style::default() };
    /// assert_eq!(red.blend(&blue, 0.0), red);
    /// assert_eq!(red.blend(&blue, 1.0), blue);
    /// assert_eq!(red.blend(&blue, 0.5).fill, Some(Paint::Color(Color::rgb(128, 0, 128))));
    /// ```
    pub fn blend(&self, end: &Style, t: f64) -> Style {
        if t <= 0.0 || t.is_nan() {
            return self.clone();
        }
        if t >= 1.0 {
            return end.clone();
        }
        let (fill, fill_opacity) = blend_paint(
            (self.fill, self.fill_opacity),
            (end.fill, end.fill_opacity),
            t,
        );
        let (stroke, stroke_opacity) = blend_paint(
            (self.stroke, self.stroke_opacity),
            (end.stroke, end.stroke_opacity),
            t,
        );
        // A stroke only one key draws keeps that key's width while it fades.
        let stroke_width = match (self.stroke, end.stroke) {
            (Some(_), None) => self.stroke_width,
            (None, Some(_)) => end.stroke_width,
            _ => lerp(self.stroke_width, end.stroke_width, t),
        };
        Style {
            fill,
            fill_rule: if t < 0.5 {
                self.fill_rule
            } else {
                end.fill_rule
            },
            fill_opacity,
            stroke,
            stroke_width,
            stroke_opacity,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::FillRule;
    use proptest::prelude::*;

    /// Any style: a colour or no paint for fill and stroke, any rule, opacities, width.
    fn style() -> impl Strategy<Value = Style> {
        let paint = prop_oneof![
            Just(None),
            Just(Some(Paint::Other)),
            any::<[u8; 4]>().prop_map(|[r, g, b, a]| Some(Paint::Color(Color { r, g, b, a }))),
        ];
        (
            paint.clone(),
            any::<bool>(),
            0.0..=1.0f64,
            paint,
            0.0..10.0f64,
            0.0..=1.0f64,
        )
            .prop_map(
                |(fill, even_odd, fill_opacity, stroke, stroke_width, stroke_opacity)| Style {
                    fill,
                    fill_rule: if even_odd {
                        FillRule::EvenOdd
                    } else {
                        FillRule::NonZero
                    },
                    fill_opacity,
                    stroke,
                    stroke_width,
                    stroke_opacity,
                },
            )
    }

    proptest! {
        #[test]
        fn the_keys_are_reproduced_and_colours_stay_between(a in style(), b in style(), t in 0.0..=1.0f64) {
            prop_assert_eq!(&a.blend(&b, 0.0), &a);
            prop_assert_eq!(&a.blend(&b, 1.0), &b);
            let s = a.blend(&b, t);
            if let (Some(Paint::Color(x)), Some(Paint::Color(y)), Some(Paint::Color(z))) = (a.fill, b.fill, s.fill) {
                for (p, q, r) in [(x.r, y.r, z.r), (x.g, y.g, z.g), (x.b, y.b, z.b), (x.a, y.a, z.a)] {
                    prop_assert!(p.min(q) <= r && r <= p.max(q));
                }
            }
            let (lo, hi) = (a.fill_opacity.min(b.fill_opacity), a.fill_opacity.max(b.fill_opacity));
            if a.fill.is_some() && b.fill.is_some() {
                prop_assert!(lo - 1e-12 <= s.fill_opacity && s.fill_opacity <= hi + 1e-12);
            }
            prop_assert!((0.0..=1.0 + 1e-12).contains(&s.stroke_opacity));
        }
    }

    fn color(r: u8, g: u8, b: u8, a: u8) -> Option<Paint> {
        Some(Paint::Color(Color { r, g, b, a }))
    }

    #[test]
    fn the_ends_are_the_keys_styles_exactly() {
        let a = Style {
            fill: color(10, 20, 30, 255),
            fill_rule: FillRule::EvenOdd,
            fill_opacity: 0.25,
            stroke: None,
            stroke_width: 3.0,
            stroke_opacity: 0.5,
        };
        let b = Style {
            fill: None,
            stroke: color(200, 100, 0, 128),
            stroke_width: 7.0,
            ..Style::default()
        };
        assert_eq!(a.blend(&b, 0.0), a);
        assert_eq!(a.blend(&b, 1.0), b);
        assert_eq!(a.blend(&b, -0.3), a);
        assert_eq!(a.blend(&b, 1.2), b);
    }

    #[test]
    fn a_paint_one_key_lacks_fades_in_its_own_colour_and_width() {
        let a = Style::default(); // black fill, no stroke
        let b = Style {
            fill: None,
            stroke: color(0, 255, 0, 255),
            stroke_width: 6.0,
            stroke_opacity: 0.8,
            ..Style::default()
        };
        let mid = a.blend(&b, 0.25);
        assert_eq!(mid.fill, color(0, 0, 0, 255));
        assert!((mid.fill_opacity - 0.75).abs() < 1e-12);
        assert_eq!(mid.stroke, color(0, 255, 0, 255));
        assert!((mid.stroke_opacity - 0.2).abs() < 1e-12);
        assert_eq!(mid.stroke_width, 6.0);
    }

    #[test]
    fn colours_blend_by_channel_and_the_fill_rule_is_the_nearer_keys() {
        let a = Style {
            fill: color(0, 100, 200, 255),
            fill_rule: FillRule::NonZero,
            stroke: color(0, 0, 0, 255),
            stroke_width: 2.0,
            ..Style::default()
        };
        let b = Style {
            fill: color(100, 100, 0, 55),
            fill_rule: FillRule::EvenOdd,
            stroke: color(255, 255, 255, 255),
            stroke_width: 4.0,
            ..Style::default()
        };
        let s = a.blend(&b, 0.25);
        assert_eq!(s.fill, color(25, 100, 150, 205));
        assert_eq!(s.fill_rule, FillRule::NonZero);
        assert_eq!(s.stroke, color(64, 64, 64, 255)); // 63.75 rounds up
        assert!((s.stroke_width - 2.5).abs() < 1e-12);
        assert_eq!(a.blend(&b, 0.5).fill_rule, FillRule::EvenOdd);
    }
}
