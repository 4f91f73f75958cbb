//! The two entry points the CLI calls: [`read_input`] and [`write_output`], choosing the format
//! from the file name.

use crate::error::IoError;
use crate::model::{Color, Drawing, Overlays, Styling};
use crate::scene::{Panel, SheetLayout};
use kurbo::Rect;
use std::path::{Path, PathBuf};

/// Options for reading.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// Flattening tolerance in the file's units (`--tolerance`). `None`: 1/1000 of the view-box
    /// diagonal for SVG, of the em-square diagonal for fonts (see
    /// [`crate::svg_in::DEFAULT_RELATIVE_TOLERANCE`]). JSON is not flattened.
    pub tolerance: Option<f64>,
}

/// Splits `spec` into a file and a `#fragment`. The whole string is taken as the file name if
/// such a file exists; otherwise it is split at the first `#` whose left part is an existing
/// file, or else at the first `#`.
pub fn split_selector(spec: &str) -> (&str, Option<&str>) {
    if Path::new(spec).exists() {
        return (spec, None);
    }
    let hashes: Vec<usize> = spec.match_indices('#').map(|(i, _)| i).collect();
    for &i in &hashes {
        if Path::new(&spec[..i]).is_file() {
            return (&spec[..i], Some(&spec[i + 1..]));
        }
    }
    match hashes.first() {
        Some(&i) => (&spec[..i], Some(&spec[i + 1..])),
        None => (spec, None),
    }
}

fn ext_of(path: &str) -> String {
    Path::new(path)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default()
}

/// Reads a drawing from `spec`: `file.svg`, `file.svg#id`, `font.ttf#A`, `font.ttf#U+0041`,
/// `font.ttf#g@wght=900`, or `file.json`. The format comes from the extension
/// (`svg`/`svgz`; `ttf`/`otf`/`ttc`; `json`).
pub fn read_input(spec: &str, opts: &ReadOptions) -> Result<Drawing, IoError> {
    let (file, frag) = split_selector(spec);
    let path = Path::new(file);
    match ext_of(file).as_str() {
        "svg" | "svgz" => {
            let id = frag.filter(|f| !f.is_empty());
            crate::svg_in::read_svg_file(path, spec, id, opts)
        }
        "ttf" | "otf" | "ttc" => {
            let frag = frag.ok_or_else(|| IoError::Selector {
                path: spec.to_string(),
                msg: "say which glyph: font.ttf#A, font.ttf#U+0041 or font.ttf#A@wght=700".into(),
            })?;
            let sel =
                crate::font_in::parse_glyph_selector(frag).map_err(|msg| IoError::Selector {
                    path: spec.to_string(),
                    msg,
                })?;
            crate::font_in::read_glyph_file(path, spec, &sel, opts)
        }
        "json" => {
            if let Some(f) = frag {
                return Err(IoError::Selector {
                    path: spec.to_string(),
                    msg: format!("JSON input takes no selector (got #{f})"),
                });
            }
            crate::json_io::read_json_file(path, spec)
        }
        other => Err(IoError::Format {
            path: spec.to_string(),
            msg: format!(
                "\"{other}\" is not a known input; use .svg, .svgz, .ttf, .otf, .ttc or .json"
            ),
        }),
    }
}

/// The widest zero padding a frame pattern may ask for (`%020d`).
pub const MAX_PATTERN_WIDTH: usize = 20;

/// What an output name asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum OutputKind {
    /// `x.svg`: animated SVG (or a static sheet with [`OutputOptions::sheet`]).
    Svg,
    /// `x.gif`: animated looping GIF.
    Gif,
    /// `x.png`: animated looping PNG (a plain PNG for a single frame, or a static sheet with
    /// [`OutputOptions::sheet`]).
    Apng,
    /// `x.json`: frames as JSON.
    Json,
    /// `x.lottie.json` (or `x.json` with [`OutputOptions::lottie`]): a Lottie animation.
    Lottie,
    /// `dir/` (or an existing folder): `dir/frame-000.png`, …
    Folder(PathBuf),
    /// `frame-%03d.png`: one PNG per frame, the number formatted like C's `%d` / `%0Nd`.
    Pattern {
        /// Text before the `%`.
        prefix: String,
        /// Zero-padding width (0: none).
        width: usize,
        /// Text after the `d`.
        suffix: String,
    },
}

impl OutputKind {
    /// Decides from the name. Errors name the output and the formats understood.
    pub fn from_name(name: &str) -> Result<OutputKind, IoError> {
        if let Some(i) = name.find('%') {
            let rest = &name[i + 1..];
            let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
            if let Some(suffix) = rest[digits.len()..].strip_prefix('d') {
                if !suffix.contains('%') && suffix.to_ascii_lowercase().ends_with(".png") {
                    // A width beyond a few digits is a typo (and beyond u16 would not format).
                    let width = match digits.parse::<usize>() {
                        Ok(w) if w <= MAX_PATTERN_WIDTH => w,
                        Err(_) if digits.is_empty() => 0,
                        _ => {
                            return Err(IoError::Format {
                                path: name.to_string(),
                                msg: format!(
                                    "the frame number's width %{digits}d is more than {MAX_PATTERN_WIDTH} digits"
                                ),
                            })
                        }
                    };
                    return Ok(OutputKind::Pattern {
                        prefix: name[..i].to_string(),
                        width,
                        suffix: suffix.to_string(),
                    });
                }
            }
            return Err(IoError::Format {
                path: name.to_string(),
                msg: "a frame pattern looks like frame-%03d.png".into(),
            });
        }
        if name.ends_with('/')
            || name.ends_with(std::path::MAIN_SEPARATOR)
            || Path::new(name).is_dir()
        {
            return Ok(OutputKind::Folder(PathBuf::from(name)));
        }
        if name.to_ascii_lowercase().ends_with(".lottie.json") {
            return Ok(OutputKind::Lottie);
        }
        match ext_of(name).as_str() {
            "svg" => Ok(OutputKind::Svg),
            "gif" => Ok(OutputKind::Gif),
            "png" | "apng" => Ok(OutputKind::Apng),
            "json" => Ok(OutputKind::Json),
            "" => Err(IoError::Format {
                path: name.to_string(),
                msg: "no extension: name the format with .svg, .gif, .png (or .apng), .json, a folder/ or frame-%03d.png".into(),
            }),
            other => Err(IoError::Format {
                path: name.to_string(),
                msg: format!(
                    "cannot write \"{other}\"; use .svg, .gif, .png (or .apng), .json, a folder/ or frame-%03d.png"
                ),
            }),
        }
    }

    /// The file name of frame `k` for folder and pattern outputs (`None` for the others).
    pub fn frame_path(&self, k: usize) -> Option<PathBuf> {
        match self {
            OutputKind::Folder(dir) => Some(dir.join(format!("frame-{k:03}.png"))),
            OutputKind::Pattern {
                prefix,
                width,
                suffix,
            } => Some(PathBuf::from(format!("{prefix}{k:0width$}{suffix}"))),
            _ => None,
        }
    }
}

/// Options for writing. `Default` gives the defaults listed on each field.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputOptions {
    /// Larger side of raster images in pixels (`--size`; default 480).
    pub size: u32,
    /// Frames per second (`--fps`; default 24): GIF/APNG delays and the SVG `dur`.
    pub fps: f64,
    /// Background (`--background`; default white; parse with [`Color::parse_css`]). `None` is
    /// transparent. SVG output leaves a white background out (see
    /// [`OutputOptions::svg_background`]).
    pub background: Option<Color>,
    /// Draw a static sheet instead of an animation (`--sheet`), for `.svg` and `.png`.
    pub sheet: Option<SheetLayout>,
    /// Margin around the frames as a fraction of their larger side (default
    /// [`crate::fit::DEFAULT_MARGIN`]).
    pub margin: f64,
    /// Decimals in SVG output (`None`: [`crate::svg_out::precision_for`] the view).
    pub precision: Option<usize>,
    /// Use this view (one cell, user units) instead of the fitted one.
    pub view: Option<Rect>,
    /// Ghosted keys and trajectories (`--show-keys`, `--paths`).
    pub overlays: Overlays,
    /// Let a write replace an existing file (default `true`; the replacement is atomic).
    pub overwrite: bool,
    /// Write a `.json` output as a Lottie animation rather than as frames (`--format lottie`).
    pub lottie: bool,
    /// Lottie keyframes: leave out those that straight-line interpolation reproduces within
    /// this many pixels (`--keyframe-tolerance`; 0, the default, keeps every frame).
    pub keyframe_tolerance: f64,
}

impl Default for OutputOptions {
    fn default() -> Self {
        OutputOptions {
            size: 480,
            fps: 24.0,
            background: Some(Color::WHITE),
            sheet: None,
            margin: crate::fit::DEFAULT_MARGIN,
            precision: None,
            view: None,
            overlays: Overlays::default(),
            overwrite: true,
            lottie: false,
            keyframe_tolerance: 0.0,
        }
    }
}

impl OutputOptions {
    /// The background SVG output draws: none when the background is white (a page is white
    /// already and a transparent SVG composes better), else the colour.
    pub fn svg_background(&self) -> Option<Color> {
        self.background.filter(|&c| c != Color::WHITE)
    }
}

fn check_path(path: &Path, label: &str, opts: &OutputOptions) -> Result<(), IoError> {
    if !opts.overwrite && path.exists() {
        return Err(IoError::Invalid {
            path: label.to_string(),
            msg: "exists already (not overwriting)".into(),
        });
    }
    Ok(())
}

fn put(path: &Path, label: &str, bytes: &[u8], opts: &OutputOptions) -> Result<(), IoError> {
    check_path(path, label, opts)?;
    crate::atomic::write_atomic(path, bytes)
}

/// Writes `panels` (usually one: the blend; two with `--compare`) to `name`, the format chosen by
/// [`OutputKind::from_name`]. `styling` (from the first key) styles every frame.
/// `progress(done, total)` is called as raster frames are rendered and encoded.
///
/// Returns the files written. Every file is written with [`crate::write_atomic`]; for folder
/// and pattern outputs *each file* is atomic (a failure midway leaves the frames already
/// written, each complete, and no partial file). The folder is created if missing.
pub fn write_output(
    name: &str,
    panels: &[Panel],
    styling: &Styling,
    opts: &OutputOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<PathBuf>, IoError> {
    let kind = match OutputKind::from_name(name)? {
        OutputKind::Json if opts.lottie => OutputKind::Lottie,
        kind => kind,
    };
    let invalid = |msg: &str| IoError::Invalid {
        path: name.to_string(),
        msg: msg.to_string(),
    };
    if panels.is_empty() || panels.iter().all(|p| p.frames.is_empty()) {
        return Err(invalid("no frames to write"));
    }
    if !(opts.fps.is_finite() && opts.fps > 0.0) {
        return Err(invalid("fps must be a positive number"));
    }
    if opts.size == 0 || opts.size > 16384 {
        return Err(invalid("size must be between 1 and 16384 pixels"));
    }
    for p in panels {
        if let Some(first) = p.frames.first() {
            if let Some((k, f)) = p
                .frames
                .iter()
                .enumerate()
                .find(|(_, f)| f.contours.len() != first.contours.len())
            {
                return Err(invalid(&format!(
                    "frame {k} has {} contours but frame 0 has {}",
                    f.contours.len(),
                    first.contours.len()
                )));
            }
        }
    }
    let path = PathBuf::from(name);
    let encode = |e: String| IoError::Encode {
        path: name.to_string(),
        msg: e,
    };
    let ov = &opts.overlays;
    let cell = opts
        .view
        .unwrap_or_else(|| crate::scene::cell_view(panels, ov, opts.margin));
    let nframes = panels.iter().map(|p| p.frames.len()).max().unwrap_or(0);
    let render = |k: usize| {
        let scene = crate::scene::animation_frame(panels, k, ov, cell);
        crate::raster::render_scene(&scene, styling, opts.size, opts.background)
            .ok_or_else(|| invalid("cannot make an image that size"))
    };
    match (&kind, opts.sheet) {
        (OutputKind::Svg, Some(layout)) => {
            let scene = crate::scene::sheet(panels, layout, ov, opts.margin);
            let svg = crate::svg_out::scene_to_svg(
                &scene,
                styling,
                opts.svg_background(),
                opts.precision,
            );
            put(&path, name, svg.as_bytes(), opts)?;
        }
        (OutputKind::Svg, None) => {
            let mut o = opts.clone();
            o.view = Some(cell);
            o.background = opts.svg_background();
            let svg = crate::svg_out::animated_svg(panels, styling, ov, &o);
            put(&path, name, svg.as_bytes(), opts)?;
        }
        (OutputKind::Json, _) => {
            if panels.len() > 1 {
                return Err(invalid(
                    "JSON holds one sequence of frames; write each panel on its own",
                ));
            }
            let text = crate::json_io::frames_to_json(panels[0].frames);
            put(&path, name, text.as_bytes(), opts)?;
        }
        (OutputKind::Lottie, _) => {
            if panels.len() > 1 {
                return Err(invalid(
                    "a Lottie file holds one sequence of frames; write each panel on its own",
                ));
            }
            let text = crate::lottie_out::frames_to_lottie(
                panels[0].frames,
                styling,
                cell,
                (opts.fps, opts.size),
                opts.keyframe_tolerance,
            );
            put(&path, name, text.as_bytes(), opts)?;
        }
        (OutputKind::Apng, Some(layout)) => {
            let scene = crate::scene::sheet(panels, layout, ov, opts.margin);
            let pm = crate::raster::render_scene(&scene, styling, opts.size, opts.background)
                .ok_or_else(|| invalid("cannot make an image that size"))?;
            let bytes = crate::raster::encode_png(&pm).map_err(encode)?;
            progress(1, 1);
            put(&path, name, &bytes, opts)?;
        }
        (OutputKind::Gif, _) => {
            check_path(&path, name, opts)?;
            let mut frame = |k: usize| render(k).map_err(|e| e.to_string());
            let bytes = crate::gif_out::encode_gif(
                nframes,
                &mut frame,
                opts.fps,
                opts.background,
                progress,
            )
            .map_err(encode)?;
            put(&path, name, &bytes, opts)?;
        }
        (OutputKind::Apng, None) if nframes == 1 => {
            // One frame: a plain PNG (an APNG of one frame is valid, but pointless).
            let bytes = crate::raster::encode_png(&render(0)?).map_err(encode)?;
            progress(1, 1);
            put(&path, name, &bytes, opts)?;
        }
        (OutputKind::Apng, None) => {
            check_path(&path, name, opts)?;
            let mut frame = |k: usize| render(k).map_err(|e| e.to_string());
            let bytes = crate::apng_out::encode_apng(nframes, &mut frame, opts.fps, progress)
                .map_err(encode)?;
            put(&path, name, &bytes, opts)?;
        }
        (OutputKind::Folder(_) | OutputKind::Pattern { .. }, _) => {
            if let OutputKind::Folder(dir) = &kind {
                std::fs::create_dir_all(dir).map_err(|source| IoError::Write {
                    path: name.to_string(),
                    source,
                })?;
            }
            let mut written = Vec::with_capacity(nframes);
            for k in 0..nframes {
                let p = kind.frame_path(k).unwrap_or_default();
                let label = p.display().to_string();
                let bytes = crate::raster::encode_png(&render(k)?).map_err(encode)?;
                put(&p, &label, &bytes, opts)?;
                written.push(p);
                progress(k + 1, nframes);
            }
            return Ok(written);
        }
    }
    Ok(vec![path])
}
