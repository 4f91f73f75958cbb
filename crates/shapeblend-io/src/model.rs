//! The plain data this crate reads and writes.

use kurbo::{Point, Rect};

/// One contour: a closed ring or an open polyline.
///
/// For a closed contour the first point is **not** repeated at the end; the edge from the last
/// point back to the first is implied. Consecutive duplicate points are removed by the readers.
#[derive(Debug, Clone, PartialEq)]
pub struct Contour {
    /// The vertices, in user units (y down).
    pub points: Vec<Point>,
    /// `true` for a ring (`Z` in SVG), `false` for an open polyline (a stroke without `Z`).
    pub closed: bool,
}

impl Contour {
    /// A closed ring.
    pub fn closed(points: Vec<Point>) -> Self {
        Contour {
            points,
            closed: true,
        }
    }

    /// An open polyline.
    pub fn open(points: Vec<Point>) -> Self {
        Contour {
            points,
            closed: false,
        }
    }

    /// Signed area with the math formula on the raw coordinates (0 for open polylines):
    /// positive for outer boundaries, negative for holes after reading.
    pub fn signed_area(&self) -> f64 {
        if self.closed {
            crate::geom::signed_area(&self.points)
        } else {
            0.0
        }
    }

    /// `true` if every vertex is at the same place: a contour at the start of its growth from
    /// a point or at the end of its shrinking to one, which pictures leave out (it covers
    /// nothing, but a stroke's round caps would draw a dot).
    pub fn is_point(&self) -> bool {
        self.points.iter().all(|p| Some(p) == self.points.first())
    }

    /// `true` if this closed contour is a hole (negative signed area).
    pub fn is_hole(&self) -> bool {
        self.closed && self.signed_area() < 0.0
    }
}

/// An sRGB colour with 8 bits per channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha (255 is opaque).
    pub a: u8,
}

impl Color {
    /// Opaque black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    /// Opaque white.
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Color { r, g, b, a: 255 }
    }

    /// Parses a CSS colour: `#rgb`, `#rrggbb`, `#rrggbbaa`, `rgb(…)`, a name like `white`,
    /// or `none` / `transparent` (both give `None`). Returns an error message otherwise.
    pub fn parse_css(text: &str) -> Result<Option<Color>, String> {
        let t = text.trim();
        if t.eq_ignore_ascii_case("none") || t.eq_ignore_ascii_case("transparent") {
            return Ok(None);
        }
        let c: svgtypes::Color = t
            .parse()
            .map_err(|_| format!("\"{text}\" is not a colour (try #ffffff, white or none)"))?;
        Ok(Some(Color {
            r: c.red,
            g: c.green,
            b: c.blue,
            a: c.alpha,
        }))
    }

    /// `#rrggbb` (the alpha is written separately as an opacity).
    pub fn to_hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

/// How a fill decides what is inside when contours nest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FillRule {
    /// SVG `nonzero` (the default, and what fonts use).
    #[default]
    NonZero,
    /// SVG `evenodd`.
    EvenOdd,
}

impl FillRule {
    /// The SVG attribute value.
    pub fn as_svg(self) -> &'static str {
        match self {
            FillRule::NonZero => "nonzero",
            FillRule::EvenOdd => "evenodd",
        }
    }
}

/// A paint: only flat colours are kept. Gradients and patterns in the input become
/// [`Paint::Other`], drawn as mid grey on output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paint {
    /// A flat colour.
    Color(Color),
    /// A gradient or pattern (not reproduced).
    Other,
}

impl Paint {
    /// The colour to draw with (mid grey for [`Paint::Other`]).
    pub fn color(self) -> Color {
        match self {
            Paint::Color(c) => c,
            Paint::Other => Color::rgb(128, 128, 128),
        }
    }
}

/// What the input said about how a shape looks, reused on output.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
    /// Fill paint, `None` for `fill="none"`.
    pub fill: Option<Paint>,
    /// Fill rule.
    pub fill_rule: FillRule,
    /// Fill opacity, 0–1.
    pub fill_opacity: f64,
    /// Stroke paint, `None` for no stroke.
    pub stroke: Option<Paint>,
    /// Stroke width in user units (after the element's transform, approximately: the width
    /// is scaled by the square root of the transform's determinant).
    pub stroke_width: f64,
    /// Stroke opacity, 0–1.
    pub stroke_opacity: f64,
}

impl Default for Style {
    /// Black fill, nonzero, no stroke — how SVG draws a path with no style.
    fn default() -> Self {
        Style {
            fill: Some(Paint::Color(Color::BLACK)),
            fill_rule: FillRule::NonZero,
            fill_opacity: 1.0,
            stroke: None,
            stroke_width: 1.0,
            stroke_opacity: 1.0,
        }
    }
}

impl Style {
    /// The style given to open polylines that had no stroke of their own: a black line
    /// `width` wide, no fill.
    pub fn line(width: f64) -> Self {
        Style {
            fill: None,
            stroke: Some(Paint::Color(Color::BLACK)),
            stroke_width: width,
            ..Style::default()
        }
    }
}

/// One shape of the input: a source element whose contours are drawn together (one SVG
/// `<path>` with several subpaths), so that holes stay holes.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// The element's `id`, if it had one.
    pub id: Option<String>,
    /// How it looks (in every frame when [`stops`](Self::stops) is empty).
    pub style: Style,
    /// How it looks at the keys, when they draw it differently: `(t, style)` at each key's
    /// time `t`, ascending. A frame between two stops is drawn in the blend of their styles
    /// ([`Style::blend`] at the fraction of the way from one to the next), one before the
    /// first or after the last in that stop's style ([`Shape::style_at`]). Empty: `style` in
    /// every frame.
    pub stops: Vec<(f64, Style)>,
}

impl Shape {
    /// A shape drawn in `style` in every frame.
    pub fn new(id: Option<String>, style: Style) -> Self {
        Shape {
            id,
            style,
            stops: Vec::new(),
        }
    }

    /// The shape with the styles `stops` at the keys' times (see [`Shape::stops`]); none
    /// kept when every stop is the shape's own `style`.
    ///
    /// ```
    /// use shapeblend_io::{Color, Paint, Shape, Style};
    /// let red = Style { fill: Some(Paint::Color(Color::rgb(255, 0, 0))), ..Style::default() };
    /// let blue = Style { fill: Some(Paint::Color(Color::rgb(0, 0, 255))), ..Style::default() };
    /// let shape = Shape::new(None, red.clone()).with_stops(vec![(0.0, red.clone()), (1.0, blue)]);
    /// assert_eq!(shape.style_at(0.0), red);
    /// assert_eq!(shape.style_at(0.5).fill, Some(Paint::Color(Color::rgb(128, 0, 128))));
    /// ```
    pub fn with_stops(mut self, stops: Vec<(f64, Style)>) -> Self {
        let changes = stops.iter().any(|(_, s)| *s != self.style);
        self.stops = if changes { stops } else { Vec::new() };
        self
    }

    /// The style of a frame at `t` (see [`Shape::stops`]).
    pub fn style_at(&self, t: f64) -> Style {
        let Some(((t0, first), (t1, last))) = self.stops.first().zip(self.stops.last()) else {
            return self.style.clone();
        };
        if t <= *t0 || t.is_nan() {
            return first.clone();
        }
        if t >= *t1 {
            return last.clone();
        }
        // The stops on either side of t.
        let k = self.stops.partition_point(|(tk, _)| *tk <= t).max(1);
        let ((ta, a), (tb, b)) = (&self.stops[k - 1], &self.stops[k]);
        let span = tb - ta;
        let u = if span > 0.0 { (t - ta) / span } else { 1.0 };
        a.blend(b, u)
    }
}

/// How contours are grouped into shapes and styled.
///
/// `shape_of[i]` is the index into `shapes` of contour `i`. Frames produced by blending keep the
/// contour order of their keys, so the same `Styling` applies to every frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Styling {
    /// The shapes.
    pub shapes: Vec<Shape>,
    /// For each contour, its shape.
    pub shape_of: Vec<usize>,
}

impl Styling {
    /// Every contour in one shape with `style` (e.g. for JSON input, which has no style).
    pub fn single(n_contours: usize, style: Style) -> Self {
        Styling {
            shapes: vec![Shape::new(None, style)],
            shape_of: vec![0; n_contours],
        }
    }

    /// The styling to use for `contours`: `self` if it covers exactly that many contours,
    /// else a plain black fill (lines for open contours), so a writer never indexes out of range.
    pub fn for_contours(&self, contours: &[Contour]) -> Styling {
        if self.shape_of.len() == contours.len()
            && self.shape_of.iter().all(|&s| s < self.shapes.len())
        {
            return self.clone();
        }
        let mut st = Styling {
            shapes: vec![
                Shape::new(None, Style::default()),
                Shape::new(None, Style::line(1.0)),
            ],
            shape_of: Vec::with_capacity(contours.len()),
        };
        for c in contours {
            st.shape_of.push(if c.closed { 0 } else { 1 });
        }
        st
    }

    /// The styling of a frame at `t`: every shape in its style at `t` ([`Shape::style_at`]),
    /// with no [`stops`](Shape::stops) left.
    pub fn at(&self, t: f64) -> Styling {
        Styling {
            shapes: self
                .shapes
                .iter()
                .map(|s| Shape::new(s.id.clone(), s.style_at(t)))
                .collect(),
            shape_of: self.shape_of.clone(),
        }
    }

    /// The contour indices of each shape, in order (shapes with no contours give empty lists).
    pub fn groups(&self) -> Vec<Vec<usize>> {
        let mut g = vec![Vec::new(); self.shapes.len()];
        for (i, &s) in self.shape_of.iter().enumerate() {
            if let Some(list) = g.get_mut(s) {
                list.push(i);
            }
        }
        g
    }
}

/// What an input file said.
#[derive(Debug, Clone, PartialEq)]
pub struct Drawing {
    /// The contours, in document order (for SVG), outline order (for fonts) or file order (JSON).
    pub contours: Vec<Contour>,
    /// Shapes and styles; `styling.shape_of.len() == contours.len()`.
    pub styling: Styling,
    /// The area the input meant to show, in user units: the SVG's root `viewBox` (or its
    /// `width`×`height` without one), the glyph's advance × (ascender − descender) for fonts,
    /// the bounding box for JSON.
    pub view_box: Rect,
    /// Filled contours the reader left out because they enclose no area (see [`NoArea`]);
    /// always empty for JSON, which is taken exactly as given.
    pub dropped: Vec<NoArea>,
}

/// A filled contour with no area, left out by the SVG and font readers: fewer than 3 distinct
/// points, or every point within the reader's merge distance of one line (the zero-width
/// slivers drawing tools leave behind, which a browser draws as nothing).
#[derive(Debug, Clone, PartialEq)]
pub struct NoArea {
    /// Where it was: `path "id" subpath 2` (SVG; an element without an id is named by its
    /// number in document order) or `contour 3` (fonts), counting from 1.
    pub place: String,
    /// Its first point, in the drawing's user units.
    pub at: kurbo::Point,
}

impl std::fmt::Display for NoArea {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} at ({}, {})",
            self.place,
            round(self.at.x),
            round(self.at.y)
        )
    }
}

/// A coordinate as a message shows it: at most 3 decimals, no trailing zeros.
fn round(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

impl Drawing {
    /// The bounding box of all points (`None` if there are none).
    pub fn bounds(&self) -> Option<Rect> {
        crate::geom::bounds(self.contours.iter())
    }
}

/// One blended frame.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameData {
    /// The blend parameter, 0 at the first key and 1 at the second.
    pub t: f64,
    /// The contours at `t`, in key order.
    pub contours: Vec<Contour>,
}

/// Extra things drawn with the frames (SVG, GIF, APNG, PNG frames and sheets alike).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overlays {
    /// Ghost these contours (typically the two keys) faintly under every frame.
    pub keys: Vec<Vec<Contour>>,
    /// Draw each vertex's trajectory over all frames as a thin polyline; `Some(k)` draws every
    /// k-th vertex of each contour (`Some(1)` all of them). Contours whose vertex count changes
    /// between frames are skipped.
    pub paths_every: Option<usize>,
}
