//! Parsing of the blend options shared by the subcommands.

use clap::{Args, ValueEnum};
use shapeblend::{Anchor, AngleLine, BlendOptions, Closure, Method};

/// How vertices travel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Interpolate edge lengths and turning angles (the paper's method).
    Intrinsic,
    /// Straight-line vertex paths (the baseline).
    Linear,
}

/// How the intrinsic polygon is closed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ClosureArg {
    /// Change edge lengths only (section 2.1).
    Edges,
    /// Stretch and bend like a wire (section 2.2).
    Wire,
    /// The edge tweak, or the wire where the tweak changes lengths too much, or the wire keeping the interpolated area where the tweak balloons it (the default).
    Auto,
}

/// How vertices of the two keys are matched.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CorrespondArg {
    /// Keep a given structure (equal counts, vertex i is vertex i), else the best of turning,
    /// least-work and arc-length by their in-betweens (the default).
    Auto,
    /// Least stretching and bending work (Sederberg & Greenwood 1992).
    LeastWork,
    /// Vertex i travels to vertex i (equal counts needed).
    Index,
    /// Multi-scale turning angles with an arc-length prior.
    Turning,
    /// Uniform arc length with the best offset.
    ArcLength,
}

/// Which work model the least-work correspondence uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WorkArg {
    /// The notes' model: bending measured along a linear blend of the corner's edges, in
    /// degrees (the default; best on general shapes).
    Shapes,
    /// Bending measured as the change of turning angle, in radians: for articulated limbs
    /// whose parts turn by different amounts (see `correspond/LIMBS.md`).
    Limbs,
    /// Both models, keeping per contour pair the matching whose in-betweens close best
    /// (about 1.3–1.7 times the time of `shapes`; see `correspond/LIMBS.md`).
    Auto,
}

/// How contours of the two keys are paired.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PairByArg {
    /// By area and position (holes with holes).
    Area,
    /// Contour k with contour k.
    Order,
}

/// Options of a blend, as flags.
#[derive(Args, Debug, Clone)]
pub struct BlendArgs {
    /// Vertex paths.
    #[arg(long, value_enum, default_value = "intrinsic")]
    pub method: MethodArg,
    /// Closure of intrinsic in-betweens.
    #[arg(long, value_enum, default_value = "auto")]
    pub closure: ClosureArg,
    /// The wire's bending weight (larger: angles stiffer) [default: 1].
    #[arg(long = "bend-weight")]
    pub bend_weight: Option<f64>,
    /// Window of the rotation field, either side of each edge, in mean perimeters: the part
    /// of an edge's turn that its neighbourhood does not share is blended like a straight
    /// path (two drawings whose corners do not match); 0 interpolates every edge's direction
    /// (the paper's eq. 3-4) [default: 0.06].
    #[arg(long = "rotation-window")]
    pub rotation_window: Option<f64>,
    /// Keep each in-between's area at the interpolated area of the keys (uses the wire).
    #[arg(long = "keep-area")]
    pub keep_area: bool,
    /// Keep the distance between vertices I and J interpolated (repeatable; uses the wire):
    /// C:I,J for contour C of the first key only, I,J for every matched closed contour. I and J
    /// number the vertices of the matched contour (as --export-matched writes it).
    #[arg(long = "distance", value_parser = parse_distance)]
    pub distances: Vec<DistanceArg>,
    /// Anchor point: auto (a vertex of the most rigid part, moving on the arc of its
    /// rotation; the area centroid when no part is rigid, or the vertex mean where an in-between
    /// folds so that its centroid would lie off its vertices), vertex:K, centroid or mean
    /// [default: auto; for open paths auto is the vertex mean, and the first point through
    /// three or more keys].
    #[arg(long, value_parser = parse_anchor)]
    pub anchor: Option<Anchor>,
    /// Angle line: auto (the line through two far-apart vertices of the most rigid part; fit
    /// when no part is rigid), edge:K, vertices:I,J, principal, mean (the mean edge rotation)
    /// or fit (the least-squares rotation of the vertices) [default: auto; for open paths
    /// auto is the fit, and strokes whose in-betweens unroll or tangle move on straight
    /// lines].
    #[arg(long = "angle-line", value_parser = parse_angle_line)]
    pub angle_line: Option<AngleLine>,
    /// Whole extra turns of the angle line from the first key to the second; with more keys,
    /// one count per segment between keys (comma-separated, e.g. 1,0) or one for all.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0",
        allow_hyphen_values = true
    )]
    pub turns: Vec<i32>,
    /// The anchor's path: auto (the chord, or the arc of the rigid part's rotation),
    /// gravity:G, the parabola of free fall with acceleration G user units per (animation)²,
    /// down the screen for G > 0 (SVG's y points down), or a route drawn in a file
    /// (route.svg, route.svg#id, route.json: its first contour, traversed at constant speed and
    /// bent to start and end at the keys' anchors) [default: auto].
    #[arg(long = "anchor-path", value_parser = parse_anchor_path, allow_hyphen_values = true)]
    pub anchor_path: Option<AnchorPathArg>,
    /// Vertex correspondence.
    #[arg(long, value_enum, default_value = "auto")]
    pub correspond: CorrespondArg,
    /// Pin vertex I of the first key to vertex J of the second (repeatable): I:J for keys of
    /// one contour each, C:I:J for vertex I of contour C of the first key and vertex J of the
    /// contour it is paired with. Contours count from 0 in the order of the first key's file,
    /// open paths included, as in the messages.
    #[arg(long = "pin", value_parser = parse_pin)]
    pub pins: Vec<PinArg>,
    /// How contours are paired.
    #[arg(long = "pair-by", value_enum, default_value = "area")]
    pub pair_by: PairByArg,
    /// Work model of the least-work correspondence.
    #[arg(long = "work", value_enum, default_value = "shapes")]
    pub work: WorkArg,
    /// Simplify both keys with this tolerance (input units) before matching.
    #[arg(long)]
    pub simplify: Option<f64>,
}

/// A `--pin`: `I:J`, or `C:I:J` for a contour of a multi-contour key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PinArg {
    /// The contour of the first key (`C` of `C:I:J`), counted from 0 in the order of the key's
    /// file with open paths included; `None` for `I:J`.
    pub contour: Option<usize>,
    /// Vertex `I` of that contour of the first key (input numbering).
    pub a: usize,
    /// Vertex `J` of its partner in the second key (input numbering).
    pub b: usize,
}

impl std::fmt::Display for PinArg {
    /// As the user wrote it: `I:J` or `C:I:J`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.contour {
            Some(c) => write!(f, "{c}:{}:{}", self.a, self.b),
            None => write!(f, "{}:{}", self.a, self.b),
        }
    }
}

/// A `--distance`: `I,J` (every matched closed contour) or `C:I,J` (contour `C` only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DistanceArg {
    /// The contour of the first key (`C` of `C:I,J`), numbered as for [`PinArg::contour`];
    /// `None` for `I,J`.
    pub contour: Option<usize>,
    /// The two vertices, numbered along the matched contour.
    pub vertices: (usize, usize),
}

impl std::fmt::Display for DistanceArg {
    /// As the user wrote it: `I,J` or `C:I,J`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (i, j) = self.vertices;
        match self.contour {
            Some(c) => write!(f, "{c}:{i},{j}"),
            None => write!(f, "{i},{j}"),
        }
    }
}

/// `I,J`.
pub fn parse_pair(s: &str) -> Result<(usize, usize), String> {
    let (i, j) = s
        .split_once(',')
        .ok_or_else(|| format!("'{s}': use I,J (two vertex indices)"))?;
    Ok((index(i, "a vertex")?, index(j, "a vertex")?))
}

/// `I,J` or `C:I,J`.
pub fn parse_distance(s: &str) -> Result<DistanceArg, String> {
    let usage = || format!("'{s}': a distance is I,J (two vertex indices) or C:I,J (on contour C)");
    match s.split_once(':') {
        None => Ok(DistanceArg {
            contour: None,
            vertices: parse_pair(s).map_err(|_| usage())?,
        }),
        Some((c, ij)) => {
            let contour = contour_index(c, "a distance's contour")?;
            let (i, j) = ij.split_once(',').ok_or_else(usage)?;
            Ok(DistanceArg {
                contour: Some(contour),
                vertices: (index(i, "a vertex")?, index(j, "a vertex")?),
            })
        }
    }
}

/// `I:J` or `C:I:J`.
pub fn parse_pin(s: &str) -> Result<PinArg, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let (contour, i, j) = match parts[..] {
        [i, j] => (None, i, j),
        [c, i, j] => (Some(contour_index(c, "a pin's contour")?), i, j),
        _ => {
            return Err(format!(
                "'{s}': a pin is I:J (vertex I of the first key to vertex J of the second) or C:I:J (vertex I of contour C of the first key)"
            ))
        }
    };
    Ok(PinArg {
        contour,
        a: index(i, "a pin's first vertex")?,
        b: index(j, "a pin's second vertex")?,
    })
}

impl BlendArgs {
    /// The library options for closed rings and for open polylines between two keys:
    /// automatic placement unless the flags say otherwise (on a polyline `auto` is its vertex
    /// mean and the vertex fit, with the size guard of `shapeblend::open`).
    pub fn options(&self) -> BlendOptions {
        self.options_with(Anchor::Auto, AngleLine::Auto)
    }

    /// `--turns` against the `segments` between the keys: one count, or one per segment (a
    /// usage error otherwise).
    pub fn check_turns(&self, segments: usize) -> Result<(), crate::fail::Failure> {
        let n = self.turns.len();
        if n <= 1 || n == segments {
            return Ok(());
        }
        Err(crate::fail::Failure::usage(if segments == 1 {
            format!("--turns gives {n} counts, but two keys have one segment between them")
        } else {
            format!(
                "--turns gives {n} counts, but {} keys have {segments} segments between them (give one, or one per segment)",
                segments + 1
            )
        }))
    }

    /// The library options for open polylines through three or more keys: anchored at the
    /// first point unless the flags say otherwise (the anchor splines have no arc), turned by
    /// the vertex fit with the size guard like two keys (`auto`).
    pub fn sequence_open_options(&self) -> BlendOptions {
        let mut options = self.options();
        if options.anchor == Anchor::Auto {
            options.anchor = Anchor::Vertex(0);
        }
        options
    }

    fn options_with(&self, anchor: Anchor, angle_line: AngleLine) -> BlendOptions {
        BlendOptions {
            method: match self.method {
                MethodArg::Intrinsic => Method::Intrinsic,
                MethodArg::Linear => Method::Linear,
            },
            closure: match self.closure {
                ClosureArg::Edges => Closure::EdgeTweak,
                ClosureArg::Wire => Closure::Wire,
                ClosureArg::Auto => Closure::Auto,
            },
            bend_weight: self
                .bend_weight
                .unwrap_or(shapeblend::closure::DEFAULT_BEND_WEIGHT),
            rotation_window: self
                .rotation_window
                .unwrap_or(shapeblend::rotation_field::DEFAULT_ROTATION_WINDOW),
            keep_area: self.keep_area,
            distances: self
                .distances
                .iter()
                .filter(|d| d.contour.is_none())
                .map(|d| d.vertices)
                .collect(),
            anchor: self.anchor.unwrap_or(anchor),
            angle_line: self.angle_line.unwrap_or(angle_line),
            turns: self.turns.first().copied().unwrap_or(0),
            anchor_gravity: match self.anchor_path {
                Some(AnchorPathArg::Gravity(g)) => Some(kurbo::Vec2::new(0.0, g)),
                Some(AnchorPathArg::Auto | AnchorPathArg::Route(_)) | None => None,
            },
            ..BlendOptions::default()
        }
    }
}

/// `s` as an index of a `kind` (vertex, contour); `what` names it in the message.
fn index_of(s: &str, what: &str, kind: &str) -> Result<usize, String> {
    s.trim()
        .parse::<usize>()
        .map_err(|_| format!("{what} must be a {kind} index (0, 1, 2, …), got '{s}'"))
}

fn contour_index(s: &str, what: &str) -> Result<usize, String> {
    index_of(s, what, "contour")
}

fn index(s: &str, what: &str) -> Result<usize, String> {
    index_of(s, what, "vertex")
}

/// What `--anchor-path` asks for.
#[derive(Clone, Debug, PartialEq)]
pub enum AnchorPathArg {
    /// The chord, or the arc of the rigid part's rotation.
    Auto,
    /// Free fall with this acceleration along y.
    Gravity(f64),
    /// A drawn route: the first contour of this file (`route.svg`, `route.svg#id`, `route.json`).
    Route(String),
}

/// Parses `--anchor-path`: `auto`, `gravity:G` or a file (`route.svg#id`, `route.json`).
pub fn parse_anchor_path(s: &str) -> Result<AnchorPathArg, String> {
    if s == "auto" {
        return Ok(AnchorPathArg::Auto);
    }
    let Some(g) = s.strip_prefix("gravity:") else {
        let (file, _) = shapeblend_io::split_selector(s);
        let ext = std::path::Path::new(file)
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        if matches!(ext.as_deref(), Some("svg" | "svgz" | "json")) {
            return Ok(AnchorPathArg::Route(s.to_string()));
        }
        return Err(format!(
            "'{s}' is not an anchor path; use auto, gravity:G (G in user units per animation squared) or a route drawn in a file (route.svg, route.svg#id, route.json)"
        ));
    };
    match g.trim().parse::<f64>() {
        Ok(g) if g.is_finite() => Ok(AnchorPathArg::Gravity(g)),
        _ => Err(format!("gravity:{g}: G must be a finite number")),
    }
}

/// `auto`, `vertex:K`, `centroid` or `mean`.
pub fn parse_anchor(s: &str) -> Result<Anchor, String> {
    match s {
        "auto" => Ok(Anchor::Auto),
        "centroid" => Ok(Anchor::Centroid),
        "mean" => Ok(Anchor::VertexMean),
        _ => match s.strip_prefix("vertex:") {
            Some(k) => Ok(Anchor::Vertex(index(k, "the anchor vertex")?)),
            None => Err(format!(
                "unknown anchor '{s}'; use auto, vertex:K, centroid or mean"
            )),
        },
    }
}

/// `auto`, `edge:K`, `vertices:I,J`, `principal`, `mean` or `fit`.
pub fn parse_angle_line(s: &str) -> Result<AngleLine, String> {
    match s {
        "auto" => Ok(AngleLine::Auto),
        "principal" => Ok(AngleLine::PrincipalAxis),
        "mean" => Ok(AngleLine::MeanRotation),
        "fit" => Ok(AngleLine::VertexFit),
        _ => {
            if let Some(k) = s.strip_prefix("edge:") {
                Ok(AngleLine::Edge(index(k, "the angle-line edge")?))
            } else if let Some(ij) = s.strip_prefix("vertices:") {
                let (i, j) = ij
                    .split_once(',')
                    .ok_or_else(|| format!("'{s}': use vertices:I,J"))?;
                Ok(AngleLine::Vertices(
                    index(i, "an angle-line vertex")?,
                    index(j, "an angle-line vertex")?,
                ))
            } else {
                Err(format!(
                    "unknown angle line '{s}'; use auto, edge:K, vertices:I,J, principal, mean or fit"
                ))
            }
        }
    }
}

/// Formats that an output name does not tell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// A Lottie (Bodymovin) animation, for `-o anim.json` (`.lottie.json` needs no flag).
    Lottie,
}

/// Static sheet layouts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SheetArg {
    /// Frames side by side in a grid.
    Grid,
    /// Frames drawn over each other, faint to strong.
    Onion,
}

/// What to draw beside the blend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CompareArg {
    /// Straight-line vertex paths.
    Linear,
}

/// Reading and writing options.
#[derive(Args, Debug, Clone)]
pub struct IoArgs {
    /// Output format where the name does not tell it: `lottie` writes `-o anim.json` as a
    /// Lottie animation.
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Lottie output: leave out the keyframes that straight-line interpolation between the
    /// ones kept reproduces within this many pixels (default 0: a keyframe per frame).
    #[arg(long = "keyframe-tolerance")]
    pub keyframe_tolerance: Option<f64>,
    /// Curve flattening tolerance in the input's units [default: 1/1000 of the view-box
    /// diagonal].
    #[arg(long, allow_hyphen_values = true)]
    pub tolerance: Option<f64>,
    /// Split a key contour that crosses itself into simple contours by its fill rule, as a
    /// renderer fills it (Inter's `e` is one such contour), in every key: JSON keys too (SVG
    /// and font keys are split by default).
    #[arg(long = "resolve-crossings", conflicts_with = "keep_crossings")]
    pub resolve_crossings: bool,
    /// Blend a key contour that crosses itself as it is drawn instead of splitting it by its
    /// fill rule (the default for JSON keys only).
    #[arg(long = "keep-crossings")]
    pub keep_crossings: bool,
    /// Write a static sheet of all frames instead of an animation (.svg, .png).
    #[arg(long, value_enum, num_args = 0..=1, default_missing_value = "grid")]
    pub sheet: Option<SheetArg>,
    /// Columns of a grid sheet [default: about square].
    #[arg(long)]
    pub columns: Option<usize>,
    /// Larger side of raster output in pixels.
    #[arg(long, default_value_t = 480)]
    pub size: u32,
    /// Frames per second of animations.
    #[arg(long, default_value_t = 24.0, allow_hyphen_values = true)]
    pub fps: f64,
    /// Background colour (CSS colour, or `none` for transparent).
    #[arg(long, default_value = "white")]
    pub background: String,
    /// Draw another method's blend beside this one.
    #[arg(long, value_enum)]
    pub compare: Option<CompareArg>,
    /// Draw vertex trajectories; with a value, every K-th vertex [default when given: about 60
    /// paths per contour].
    #[arg(long, num_args = 0..=1, default_missing_value = "0")]
    pub paths: Option<usize>,
    /// Ghost the two keys under every frame.
    #[arg(long = "show-keys")]
    pub show_keys: bool,
}

impl IoArgs {
    /// What becomes of a key contour that crosses itself (`--resolve-crossings`,
    /// `--keep-crossings`, else the default).
    pub fn crossings(&self) -> crate::keys::Crossings {
        use crate::keys::Crossings;
        match (self.resolve_crossings, self.keep_crossings) {
            (true, _) => Crossings::Resolve,
            (_, true) => Crossings::Keep,
            _ => Crossings::Auto,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_placements() {
        assert_eq!(parse_anchor("vertex:3"), Ok(Anchor::Vertex(3)));
        assert_eq!(parse_anchor("auto"), Ok(Anchor::Auto));
        assert_eq!(parse_angle_line("auto"), Ok(AngleLine::Auto));
        assert_eq!(parse_anchor("mean"), Ok(Anchor::VertexMean));
        assert!(parse_anchor("vertex:-1").is_err());
        assert_eq!(
            parse_angle_line("vertices:1,4"),
            Ok(AngleLine::Vertices(1, 4))
        );
        assert_eq!(parse_angle_line("edge:0"), Ok(AngleLine::Edge(0)));
        assert_eq!(parse_angle_line("fit"), Ok(AngleLine::VertexFit));
        assert!(parse_angle_line("vertices:1").is_err());
        assert!(parse_angle_line("axis").is_err());
    }

    #[test]
    fn parses_pins_with_and_without_a_contour() {
        assert_eq!(
            parse_pin("3:7"),
            Ok(PinArg {
                contour: None,
                a: 3,
                b: 7
            })
        );
        assert_eq!(
            parse_pin("2:3:7"),
            Ok(PinArg {
                contour: Some(2),
                a: 3,
                b: 7
            })
        );
        for s in ["3:7", "2:3:7", "0:0:0"] {
            assert_eq!(parse_pin(s).map(|p| p.to_string()).as_deref(), Ok(s));
        }
        for bad in ["3", "1:2:3:4", "a:1:2", "1:-2", "1::2", ""] {
            assert!(parse_pin(bad).is_err(), "{bad}");
        }
        assert!(parse_pin("x:1:2").unwrap_err().contains("contour index"));
        assert!(parse_pin("1:2:y").unwrap_err().contains("second vertex"));
        assert!(parse_pin("1;2").unwrap_err().contains("C:I:J"));
    }

    #[test]
    fn parses_distances_with_and_without_a_contour() {
        assert_eq!(
            parse_distance("3,7"),
            Ok(DistanceArg {
                contour: None,
                vertices: (3, 7)
            })
        );
        assert_eq!(
            parse_distance("1:3,7"),
            Ok(DistanceArg {
                contour: Some(1),
                vertices: (3, 7)
            })
        );
        for s in ["3,7", "1:3,7"] {
            assert_eq!(parse_distance(s).map(|d| d.to_string()).as_deref(), Ok(s));
        }
        for bad in ["3", "1:3", "1:2:3,4", "a:1,2", "1,2,3", "1:,2", ""] {
            assert!(parse_distance(bad).is_err(), "{bad}");
        }
        assert!(parse_distance("7").unwrap_err().contains("C:I,J"));
        assert!(parse_distance("q:1,2")
            .unwrap_err()
            .contains("contour index"));
    }

    #[test]
    fn only_every_contour_distances_reach_the_blend_options() {
        let args = BlendArgs {
            method: MethodArg::Intrinsic,
            closure: ClosureArg::Auto,
            bend_weight: None,
            rotation_window: None,
            keep_area: false,
            distances: ["0,5", "1:2,3", "4,6"]
                .iter()
                .map(|s| parse_distance(s).unwrap())
                .collect(),
            anchor: None,
            angle_line: None,
            turns: vec![0],
            anchor_path: None,
            correspond: CorrespondArg::Auto,
            pins: Vec::new(),
            pair_by: PairByArg::Area,
            work: WorkArg::Shapes,
            simplify: None,
        };
        assert_eq!(args.options().distances, vec![(0, 5), (4, 6)]);
    }
}
