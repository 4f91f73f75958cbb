//! Line charts of values over the blend parameter `t`, as SVG: the charts of `shapeblend
//! report`, drawn from plain data ([`Chart`], [`Series`], [`Legend`]).
//!
//! Each chart has a value axis with round ticks ([`Axis`]: 1, 2 or 5 times a power of ten,
//! from 3 to 7 steps, labels written from integers so they are exact and distinct) and a `t`
//! axis from 0 to 1; its left margin fits the widest tick label (an upper estimate of the text
//! width, from the advances of DejaVu Sans, the widest of the usual fallback fonts). Each series
//! is one coloured polyline (earlier series wider, later ones dashed, so that lines drawn over
//! each other stay visible) with optional [`Mark`]s on its points (rings, crosses, dashed
//! squares, each with a class and a tooltip). Charts stand side by side; the legend runs in
//! columns under their plot areas, then a key of the marks and an optional note.

use std::fmt::Write as _;

/// The colours of the series, in order (repeating).
pub const COLOURS: [&str; 6] = [
    "#d1495b", "#2e86ab", "#3b9c4b", "#edae49", "#7d4e9e", "#555555",
];

/// Width and height of the plot area of one chart, and the height of its top edge.
const PLOT_W: f64 = 320.0;
const PLOT_H: f64 = 200.0;
const PLOT_TOP: f64 = 30.0;
/// Font size of the tick labels.
const TICK_FONT: f64 = 10.0;
/// Font size of the legend.
const LEGEND_FONT: f64 = 11.0;
/// Space between the right edge of the widest tick label and the plot area (the tick mark
/// and a gap), and between the left edge of the chart and that label.
const LABEL_GAP: f64 = 6.0;
const LABEL_EDGE: f64 = 4.0;
/// Space between the two charts.
const CHART_GAP: f64 = 24.0;
/// Values whose spread is at most this fraction of their magnitude are drawn as a flat series
/// (differences in the last digits of a double are rounding, not change).
const FLAT: f64 = 1e-9;

/// The value axis of a chart: its ends and its ticks.
#[derive(Clone, Debug, PartialEq)]
struct Axis {
    /// The value at the bottom edge of the plot.
    lo: f64,
    /// The value at the top edge.
    hi: f64,
    /// Tick values, ascending, within `lo..=hi`.
    ticks: Vec<f64>,
    /// The label of each tick.
    labels: Vec<String>,
}

/// The axis of values from `lo` to `hi`: ticks at multiples of a round step (1, 2 or 5 times
/// a power of ten, from 3 to 7 steps), the axis widened to the ticks just below `lo` and just
/// above `hi` (unless that overflows, then the ticks are those within `lo..=hi`). A flat
/// range ([`FLAT`]) is widened to ±10 % around its value, or to −1..1 around zero; a range that
/// is not finite becomes 0..1. Labels: fixed point with as many decimals as the step needs,
/// or scientific (`1.5e-9`) when that is at least two characters shorter; distinct ticks get
/// distinct labels.
fn axis(lo: f64, hi: f64) -> Axis {
    let (lo, hi) = if lo.is_finite() && hi.is_finite() {
        (lo.min(hi), lo.max(hi))
    } else {
        (0.0, 1.0)
    };
    let (lo, hi) = if hi - lo <= FLAT * lo.abs().max(hi.abs()) {
        let c = lo / 2.0 + hi / 2.0;
        let half = if c == 0.0 { 1.0 } else { 0.1 * c.abs() };
        ((c - half).max(-f64::MAX), (c + half).min(f64::MAX))
    } else {
        (lo, hi)
    };
    // A fifth of the range, computed so that it cannot overflow.
    let raw = hi / 5.0 - lo / 5.0;
    let exponent = raw.log10().floor() as i32;
    let m = raw / 10f64.powi(exponent);
    let (nice, exponent) = if m <= 1.0 {
        (1.0, exponent)
    } else if m <= 2.0 {
        (2.0, exponent)
    } else if m <= 5.0 {
        (5.0, exponent)
    } else {
        (1.0, exponent + 1)
    };
    let step = nice * 10f64.powi(exponent);
    if !(step > 0.0 && step.is_finite() && lo < hi) {
        // Subnormal ranges: the ends alone, in full.
        return Axis {
            lo,
            hi,
            ticks: vec![lo, hi],
            labels: vec![format!("{lo:e}"), format!("{hi:e}")],
        };
    }
    let (mut first, mut last) = ((lo / step).floor(), (hi / step).ceil());
    let (mut a_lo, mut a_hi) = (first * step, last * step);
    if !(a_lo.is_finite() && a_hi.is_finite()) {
        (first, last) = ((lo / step).ceil(), (hi / step).floor());
        (a_lo, a_hi) = (lo, hi);
    }
    let count = (last - first) as usize + 1;
    let ticks: Vec<f64> = (0..count)
        .map(|k| ((first + k as f64) * step).clamp(a_lo, a_hi) + 0.0)
        .collect();
    // Each tick is n·10^exponent for an integer n (below 10^11: the ticks are fewer than
    // 5/FLAT steps from zero), which the labels write out exactly.
    let units: Vec<i64> = (0..count)
        .map(|k| (first + k as f64) as i64 * nice as i64)
        .collect();
    let labels = tick_labels(&units, exponent);
    Axis {
        lo: a_lo,
        hi: a_hi,
        ticks,
        labels,
    }
}

/// Labels of the ticks `n·10^exponent` for each `n` of `units`: fixed point with as many
/// decimals as `exponent` needs, or scientific with the mantissa down to that digit
/// (`1.5e-9`) when that is at least two characters shorter. Written from the integers, so
/// exact, and distinct for distinct `units`.
fn tick_labels(units: &[i64], exponent: i32) -> Vec<String> {
    let fixed = |n: i64| {
        let sign = if n < 0 { "-" } else { "" };
        let digits = n.unsigned_abs().to_string();
        if exponent >= 0 {
            let zeros = if n == 0 { 0 } else { exponent as usize };
            format!("{sign}{digits}{}", "0".repeat(zeros))
        } else {
            let decimals = exponent.unsigned_abs() as usize;
            let padded = format!("{digits:0>width$}", width = decimals + 1);
            let (int, frac) = padded.split_at(padded.len() - decimals);
            format!("{sign}{int}.{frac}")
        }
    };
    let scientific = |n: i64| {
        if n == 0 {
            return "0".to_string();
        }
        let sign = if n < 0 { "-" } else { "" };
        let digits = n.unsigned_abs().to_string();
        let (lead, rest) = digits.split_at(1);
        let e = exponent as i64 + rest.len() as i64;
        if rest.is_empty() {
            format!("{sign}{lead}e{e}")
        } else {
            format!("{sign}{lead}.{rest}e{e}")
        }
    };
    let fixed: Vec<String> = units.iter().map(|&n| fixed(n)).collect();
    let scientific: Vec<String> = units.iter().map(|&n| scientific(n)).collect();
    let longest = |l: &[String]| l.iter().map(|s| s.chars().count()).max().unwrap_or(0);
    if longest(&scientific) + 2 <= longest(&fixed) {
        scientific
    } else {
        fixed
    }
}

/// The width of `text` in a sans-serif font of `size`, an upper estimate from the advances of
/// DejaVu Sans, the widest of the usual fallback fonts (digits 0.64 em; Arial's are 0.56).
fn text_width(text: &str, size: f64) -> f64 {
    text.chars()
        .map(|c| match c {
            '.' | ',' | ' ' | ':' | '(' | ')' => 0.4,
            '-' => 0.42,
            '≥' | 'm' | 'w' | 'M' | 'W' => 0.9,
            _ => 0.66,
        })
        .sum::<f64>()
        * size
}

/// The left margin of a chart whose value axis has `labels`: room for the widest label, the
/// tick marks and a little space on both sides.
fn label_margin(labels: &[String]) -> f64 {
    let widest = labels
        .iter()
        .map(|l| text_width(l, TICK_FONT))
        .fold(0.0, f64::max);
    (widest + LABEL_GAP + LABEL_EDGE).ceil()
}

/// The stroke of the line of series `k` of `n`: its width and dash pattern (`None`: solid).
/// The first line is the widest and solid, later ones narrower, the third and fourth dashed
/// (the patterns repeat every four series), so that lines drawn over each other (series that
/// agree) stay visible: the earlier ones
/// show at the edges and in the gaps of the later ones.
fn line_style(k: usize, n: usize) -> (f64, Option<&'static str>) {
    const DASHES: [Option<&str>; 4] = [None, None, Some("9 5"), Some("3 4")];
    let width = 2.0 + 0.8 * n.saturating_sub(k + 1).min(3) as f64;
    (width, DASHES[k % DASHES.len()])
}

/// The stroke attributes of [`line_style`].
fn stroke_attributes(k: usize, n: usize) -> String {
    let (width, dashes) = line_style(k, n);
    match dashes {
        Some(d) => format!("stroke-width=\"{width:.1}\" stroke-dasharray=\"{d}\""),
        None => format!("stroke-width=\"{width:.1}\""),
    }
}

/// A ring (class `self-intersection` on the chart; the key's sample has none): a frame that
/// crosses itself.
fn ring(s: &mut String, class: &str, x: f64, y: f64, colour: &str, tooltip: &str) {
    let _ = write!(
        s,
        "<circle{class} cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"4\" fill=\"white\" stroke=\"{colour}\" stroke-width=\"1.5\">{tooltip}</circle>"
    );
}

/// A cross with a white halo.
fn cross(s: &mut String, class: &str, x: f64, y: f64, colour: &str, tooltip: &str) {
    let d = format!(
        "M{:.2},{:.2}L{:.2},{:.2}M{:.2},{:.2}L{:.2},{:.2}",
        x - 4.0,
        y - 4.0,
        x + 4.0,
        y + 4.0,
        x - 4.0,
        y + 4.0,
        x + 4.0,
        y - 4.0
    );
    let _ = write!(
        s,
        "<g{class}>{tooltip}<path d=\"{d}\" stroke=\"white\" stroke-width=\"4.5\"/><path d=\"{d}\" stroke=\"{colour}\" stroke-width=\"2\"/></g>"
    );
}

/// A dashed hollow square.
fn square(s: &mut String, class: &str, x: f64, y: f64, colour: &str, tooltip: &str) {
    let _ = write!(
        s,
        "<rect{class} x=\"{:.2}\" y=\"{:.2}\" width=\"11\" height=\"11\" fill=\"none\" stroke=\"{colour}\" stroke-dasharray=\"2 1.5\">{tooltip}</rect>",
        x - 5.5,
        y - 5.5
    );
}

/// The kind of a [`Mark`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkKind {
    /// A hollow ring.
    Ring,
    /// A cross with a white halo.
    Cross,
    /// A dashed hollow square.
    Square,
}

impl MarkKind {
    fn draw(self, s: &mut String, class: &str, x: f64, y: f64, colour: &str, tooltip: &str) {
        match self {
            MarkKind::Ring => ring(s, class, x, y, colour, tooltip),
            MarkKind::Cross => cross(s, class, x, y, colour, tooltip),
            MarkKind::Square => square(s, class, x, y, colour, tooltip),
        }
    }
}

/// A mark on one point of a [`Series`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mark {
    /// Index of the point in [`Series::points`].
    pub point: usize,
    /// Its shape.
    pub kind: MarkKind,
    /// The SVG class of the mark (empty: none).
    pub class: String,
    /// The tooltip (an SVG `<title>` text; empty: none).
    pub tooltip: String,
}

/// One line of a chart: values over `t`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// `(t, value)`, `t` in 0..=1 (clamped); a value that is not finite is drawn at the top.
    pub points: Vec<(f64, f64)>,
    /// Marks on its points, drawn over every line.
    pub marks: Vec<Mark>,
}

/// One chart: a title and a line per series (series `k` in [`COLOURS`]`[k]`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Chart {
    /// The title over the plot.
    pub title: String,
    /// The lines.
    pub series: Vec<Series>,
}

/// What goes under the charts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Legend {
    /// One text per series, in its colour and stroke.
    pub series: Vec<String>,
    /// The key of the marks: each kind drawn in grey beside its text.
    pub marks: Vec<(MarkKind, String)>,
    /// A line of text under the key.
    pub note: Option<String>,
}

/// The value axis of a chart of `series` (finite values only).
fn chart_axis(series: &[Series]) -> Axis {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    axis(lo, hi)
}

/// One chart drawn `x0` units from the left, its plot area right of a margin that fits the
/// tick labels ([`label_margin`]). Returns the left margin and the width of the chart (the
/// margin and the plot).
fn draw_chart(s: &mut String, x0: f64, chart: &Chart) -> (f64, f64) {
    let axis = chart_axis(&chart.series);
    let (pad, w, h, top) = (label_margin(&axis.labels), PLOT_W, PLOT_H, PLOT_TOP);
    let bottom = top + h;
    // Halves, so that a range near the largest double does not overflow.
    let y_of = |v: f64| bottom - h * (v / 2.0 - axis.lo / 2.0) / (axis.hi / 2.0 - axis.lo / 2.0);
    let _ = writeln!(
        s,
        "<g transform=\"translate({x0},0)\"><text x=\"{pad}\" y=\"20\" font-size=\"13\">{}</text>",
        chart.title
    );
    for (v, label) in axis.ticks.iter().zip(&axis.labels) {
        let y = y_of(*v);
        let _ = writeln!(
            s,
            "<line x1=\"{pad}\" x2=\"{}\" y1=\"{y:.2}\" y2=\"{y:.2}\" stroke=\"#e6e6e6\"/><line x1=\"{}\" x2=\"{pad}\" y1=\"{y:.2}\" y2=\"{y:.2}\" stroke=\"#999\"/><text class=\"tick\" x=\"{}\" y=\"{:.2}\" font-size=\"{TICK_FONT}\" text-anchor=\"end\">{label}</text>",
            pad + w,
            pad - 3.0,
            pad - LABEL_GAP,
            y + 3.5,
        );
    }
    for (t, label, anchor) in [
        (0.0, "t = 0", "start"),
        (0.25, "0.25", "middle"),
        (0.5, "0.5", "middle"),
        (0.75, "0.75", "middle"),
        (1.0, "t = 1", "end"),
    ] {
        let x = pad + w * t;
        let _ = writeln!(
            s,
            "<line x1=\"{x}\" x2=\"{x}\" y1=\"{top}\" y2=\"{bottom}\" stroke=\"#e6e6e6\"/><line x1=\"{x}\" x2=\"{x}\" y1=\"{bottom}\" y2=\"{}\" stroke=\"#999\"/><text x=\"{x}\" y=\"{}\" font-size=\"10\" text-anchor=\"{anchor}\">{label}</text>",
            bottom + 3.0,
            bottom + 14.0
        );
    }
    let _ = writeln!(
        s,
        "<rect x=\"{pad}\" y=\"{top}\" width=\"{w}\" height=\"{h}\" fill=\"none\" stroke=\"#999\"/>"
    );
    let mut marks = String::new();
    let n = chart.series.len();
    for (k, series) in chart.series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let pts: Vec<(f64, f64)> = series
            .points
            .iter()
            .map(|&(t, v)| {
                let v = if v.is_finite() { v } else { axis.hi };
                (pad + w * t.clamp(0.0, 1.0), y_of(v))
            })
            .collect();
        let line: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.2},{y:.2}")).collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" {} stroke-linejoin=\"round\"/>",
            line.join(" "),
            stroke_attributes(k, n),
        );
        if series.marks.is_empty() {
            continue;
        }
        // Marks go over all lines, so that a later line does not hide them.
        for mark in &series.marks {
            let Some(&(x, y)) = pts.get(mark.point) else {
                continue;
            };
            let class = if mark.class.is_empty() {
                String::new()
            } else {
                format!(" class=\"{}\"", mark.class)
            };
            let tooltip = if mark.tooltip.is_empty() {
                String::new()
            } else {
                format!("<title>{}</title>", mark.tooltip)
            };
            mark.kind.draw(&mut marks, &class, x, y, colour, &tooltip);
        }
        marks.push('\n');
    }
    s.push_str(&marks);
    s.push_str("</g>\n");
    (pad, pad + w)
}

/// The charts side by side with the legend under them, as an SVG document. The legend's
/// series texts run in as many columns as there are charts, each under a plot area; the key of
/// the marks follows in grey, then the note.
pub fn charts_svg(charts: &[Chart], legend: &Legend) -> String {
    let mut body = String::new();
    let mut columns = Vec::with_capacity(charts.len());
    let mut x0 = 0.0;
    let mut right = 0.0;
    for (k, chart) in charts.iter().enumerate() {
        if k > 0 {
            x0 = right + CHART_GAP;
        }
        let (left, width) = draw_chart(&mut body, x0, chart);
        columns.push(x0 + left);
        right = x0 + width;
    }
    let width = (right + 16.0).ceil();
    let first = columns.first().copied().unwrap_or(0.0);
    let per_row = columns.len().max(1);
    let mut y = PLOT_TOP + PLOT_H + 32.0;
    let n = legend.series.len();
    for (k, text) in legend.series.iter().enumerate() {
        let x = columns.get(k % per_row).copied().unwrap_or(first);
        let _ = writeln!(
            body,
            "<line x1=\"{x}\" x2=\"{}\" y1=\"{y}\" y2=\"{y}\" stroke=\"{}\" {}/><text x=\"{}\" y=\"{}\" font-size=\"{LEGEND_FONT}\">{text}</text>",
            x + 18.0,
            COLOURS[k % COLOURS.len()],
            stroke_attributes(k, n),
            x + 24.0,
            y + 4.0,
        );
        if k % per_row == per_row - 1 || k + 1 == n {
            y += 18.0;
        }
    }
    // The key of the marks, in grey.
    let grey = "#444";
    let mut x = first + 4.0;
    for (kind, text) in &legend.marks {
        kind.draw(&mut body, "", x, y, grey, "");
        let _ = write!(
            body,
            "<text x=\"{}\" y=\"{}\" font-size=\"{LEGEND_FONT}\">{text}</text>",
            x + 10.0,
            y + 4.0
        );
        x += 10.0 + text_width(text, LEGEND_FONT) + 14.0;
    }
    body.push('\n');
    if let Some(note) = &legend.note {
        y += 18.0;
        let _ = writeln!(
            body,
            "<text x=\"{first}\" y=\"{}\" font-size=\"10\">{note}</text>",
            y + 4.0
        );
    }
    let height = (y + 16.0).ceil();
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    s.push_str(&body);
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The advance of a character in DejaVu Sans, the widest of the usual sans-serif fallbacks
    /// (units per em 2048: digits 1303, '.' 651, '-' 739, 'e' 1260): an independent reference
    /// for the width that tick labels need.
    fn dejavu_em(c: char) -> f64 {
        match c {
            '0'..='9' => 1303.0 / 2048.0,
            '.' => 651.0 / 2048.0,
            '-' => 739.0 / 2048.0,
            'e' => 1260.0 / 2048.0,
            _ => panic!("unexpected character {c:?} in a tick label"),
        }
    }

    fn dejavu_width(label: &str, size: f64) -> f64 {
        label.chars().map(dejavu_em).sum::<f64>() * size
    }

    /// Checks the properties every axis must have for data from `lo` to `hi`.
    fn check(lo: f64, hi: f64) -> Axis {
        let a = axis(lo, hi);
        let ctx = format!("{lo:e}..{hi:e}: {a:?}");
        assert!(a.lo.is_finite() && a.hi.is_finite() && a.lo < a.hi, "{ctx}");
        // The axis covers the data.
        assert!(a.lo <= lo.min(hi) && lo.max(hi) <= a.hi, "{ctx}");
        // Enough ticks to read, not so many that the labels crowd (200 units high).
        assert!((3..=9).contains(&a.ticks.len()), "{ctx}");
        assert_eq!(a.ticks.len(), a.labels.len(), "{ctx}");
        assert!(a.ticks.iter().all(|v| (a.lo..=a.hi).contains(v)), "{ctx}");
        // Evenly spaced by a round step: 1, 2 or 5 times a power of ten.
        let step = a.ticks[1] - a.ticks[0];
        assert!(step > 0.0, "{ctx}");
        for w in a.ticks.windows(2) {
            assert!(((w[1] - w[0]) - step).abs() <= 1e-6 * step, "{ctx}");
        }
        let mantissa = step / 10f64.powf(step.log10().floor());
        assert!(
            [1.0, 2.0, 5.0, 10.0]
                .iter()
                .any(|m| (mantissa - m).abs() < 1e-6),
            "step {step:e} is not round: {ctx}"
        );
        // Labels: distinct, and each reads back as its tick's value.
        let mut distinct = a.labels.clone();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), a.labels.len(), "{ctx}");
        for (v, label) in a.ticks.iter().zip(&a.labels) {
            let read: f64 = label.parse().unwrap_or_else(|_| panic!("{label}: {ctx}"));
            assert!((read - v).abs() <= 1e-6 * step, "{label} vs {v:e}: {ctx}");
        }
        // Every label fits the margin, in the widest common font, with the tick mark beside.
        let margin = label_margin(&a.labels);
        for label in &a.labels {
            assert!(
                dejavu_width(label, TICK_FONT) + LABEL_GAP <= margin,
                "{label} in {margin}: {ctx}"
            );
        }
        a
    }

    #[test]
    fn ticks_are_round_distinct_and_fit() {
        for (lo, hi) in [
            (2.5, 2.6),
            (-4.2921, -0.6257),
            (0.0, 0.7412),
            (1e-9, 3e-9),
            (-3e-9, -1e-9),
            (-2.6, -2.5),
            (-1.0, 1e-3),
            (0.0, 8.9e-16),
            (1e5, 3e5),
            (1e15, 1.000_000_1e15),
            (-3e300, -1e300),
            (1e300, 3e300),
            (-f64::MAX, f64::MAX),
            (f64::MAX / 2.0, f64::MAX),
            (1e-300, 3e-300),
        ] {
            check(lo, hi);
        }
    }

    #[test]
    fn a_narrow_range_gets_ticks_that_differ() {
        // 2.5..2.6: two decimals, not four identical ones.
        let a = check(2.5, 2.6);
        assert!(a.hi - a.lo < 0.5, "{a:?}");
        // Nanometres: the labels stay within the data's order of magnitude.
        let a = check(1e-9, 3e-9);
        assert!(a.ticks.iter().all(|v| v.abs() <= 4e-9), "{a:?}");
        assert!(a.labels.iter().all(|l| l.len() <= 8), "{a:?}");
        // Huge values are not written out in full.
        let a = check(1e300, 3e300);
        assert!(a.labels.iter().all(|l| l.len() <= 8), "{a:?}");
    }

    #[test]
    fn flat_series_get_a_sensible_axis() {
        for v in [0.0f64, 104.0, -4.2921, 1e-9, -1e300, 2.5581] {
            // Exactly flat, and flat up to rounding in the last digits.
            for hi in [v, v + v.abs() * 1e-13] {
                let a = check(v, hi);
                // The value lies well inside, not on an edge of the plot.
                let at = (v - a.lo) / (a.hi - a.lo);
                assert!((0.2..=0.8).contains(&at), "{v:e}: {a:?}");
                // The axis spans a readable multiple of the value, not rounding noise.
                assert!(a.hi - a.lo >= 0.1 * v.abs(), "{v:e}: {a:?}");
            }
        }
        // No values at all (the fold over none, or every one non-finite) still gives an axis.
        for (lo, hi) in [(f64::INFINITY, f64::NEG_INFINITY), (f64::NAN, f64::NAN)] {
            let a = axis(lo, hi);
            assert!(
                a.lo.is_finite() && a.lo < a.hi && a.ticks.len() >= 2,
                "{a:?}"
            );
        }
    }

    /// Two charts whose values need labels of different widths (long decimals, huge and tiny
    /// magnitudes): every label fits its chart's margin and overlaps neither plot.
    #[test]
    fn tick_labels_fit_their_charts() {
        for (a, b) in [
            ((2.5, 2.6), (0.0, 0.7412)),
            ((-4.2921, -0.6257), (1e-9, 3e-9)),
            ((1e300, 3e300), (-3e-9, -1e-9)),
            ((0.0, 0.0), (1e15, 1.000_000_1e15)),
        ] {
            let line = |(lo, hi): (f64, f64)| Series {
                points: vec![(0.0, lo), (0.5, f64::NAN), (1.0, hi)],
                marks: vec![Mark {
                    point: 2,
                    kind: MarkKind::Ring,
                    class: "end".into(),
                    tooltip: "the end".into(),
                }],
            };
            let charts = [
                Chart {
                    title: "first".into(),
                    series: vec![line(a), line(b)],
                },
                Chart {
                    title: "second".into(),
                    series: vec![line(b)],
                },
            ];
            let legend = Legend {
                series: vec!["one".into(), "two".into()],
                marks: vec![(MarkKind::Ring, "a ring".into())],
                note: Some("a note".into()),
            };
            let svg = charts_svg(&charts, &legend);
            assert_tick_labels_fit(&svg);
            assert_eq!(svg.matches("class=\"end\"").count(), 3, "{svg}");
            assert!(svg.contains("<title>the end</title>") && svg.contains(">a note</text>"));
        }
    }

    /// Every tick label of every chart lies right of the chart's left edge and left of its
    /// plot area, in the widest common font, and right of the plot of the chart before.
    fn assert_tick_labels_fit(svg: &str) {
        let mut previous_right = 0.0;
        let mut charts = 0;
        for group in svg.split("<g transform=\"translate(").skip(1) {
            let number = |s: &str, key: &str| -> f64 {
                let at = s.find(key).unwrap_or_else(|| panic!("{key} in {s}")) + key.len();
                let end = s[at..].find(['"', ',']).unwrap();
                s[at..at + end].parse().unwrap()
            };
            let x0 = number(group, "");
            let plot = &group[group.find("<rect x=").expect("plot area")..];
            let (left, width) = (number(plot, "<rect x=\""), number(plot, "width=\""));
            let mut labels = 0;
            for tick in group.split("<text class=\"tick\" ").skip(1) {
                let x = number(tick, "x=\"");
                let label = &tick[tick.find('>').unwrap() + 1..tick.find("</text>").unwrap()];
                let w = dejavu_width(label, TICK_FONT);
                assert!(x - w >= 0.0, "{label} at {x} overflows the left edge");
                assert!(x < left, "{label} at {x} reaches into the plot at {left}");
                assert!(
                    x0 + x - w > previous_right,
                    "{label} overlaps the chart before"
                );
                labels += 1;
            }
            assert!(labels >= 3, "{group}");
            previous_right = x0 + left + width;
            charts += 1;
        }
        assert_eq!(charts, 2, "{svg}");
    }
}
