//! File formats for shapeblend: shapes in, blended frames out.
//!
//! This crate does all the reading and writing so that the core crate stays pure computation.
//! It works on plain data built from [`kurbo`] types:
//!
//! * [`Drawing`] — what an input file said: its contours (closed rings or open polylines),
//!   the style of each shape they came from, and the view box;
//! * [`FrameData`] — one blended frame: a parameter `t` and the contours at that `t`, in the same
//!   order and with the same vertex counts as the keys.
//!
//! # Coordinates and orientation
//!
//! All coordinates are in the input's *user units, y down* (as in SVG; font glyphs are flipped on
//! reading so they are y down too, see [`read_glyph`]). Outputs that write SVG keep these coordinates
//! as they are, so a round trip is exact up to the printed precision; raster outputs map them
//! into the image with [`Fit`] (y down in the picture too, so nothing is upside down).
//!
//! The orientation of a closed contour is the sign of its signed area computed with the usual
//! math formula `A = ½ Σ (xᵢ yᵢ₊₁ − xᵢ₊₁ yᵢ)` on the raw coordinates. Readers normalise every
//! closed contour so that **outer boundaries have positive area and holes negative area**
//! (by the sign of the area, and for holes by their nesting); on screen (y down) a positive contour therefore runs
//! clockwise. Open polylines keep the direction they were drawn in.
//!
//! # Reading
//!
//! [`read_input`] dispatches on the file extension (`.svg`/`.svgz`, `.ttf`/`.otf`/`.ttc`,
//! `.json`) and understands a `#fragment` selector: `icon.svg#id`, `font.ttf#A`,
//! `font.ttf#U+0041@wght=900`.
//!
//! # Writing
//!
//! [`write_output`] dispatches on the output name (`.svg`, `.gif`, `.png`, `.json`, `.lottie.json`, a folder
//! ending in `/`, or a `frame-%03d.png` pattern). Every file goes through
//! [`atomic::write_atomic`], so a failure never leaves a partial file.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod apng_out;
mod atomic;
mod caption;
mod chart;
mod error;
mod fill;
mod fit;
mod font_in;
mod geom;
mod gif_out;
mod json_io;
mod lottie_out;
mod model;
mod output;
mod raster;
mod scene;
mod style_blend;
mod svg_in;
mod svg_out;

pub use apng_out::encode_apng;
pub use atomic::write_atomic;
pub use caption::{caption_outline, caption_width};
pub use chart::{charts_svg, Chart, Legend, Mark, MarkKind, Series, COLOURS};
pub use error::IoError;
pub use fill::{filled_region, resolve_shapes};
pub use fit::{Fit, DEFAULT_MARGIN};
pub use font_in::{parse_glyph_selector, read_glyph, read_glyph_file, GlyphSelector};
pub use geom::bounds;
pub use gif_out::encode_gif;
pub use json_io::{frames_from_json, frames_to_json, read_json, read_json_file};
pub use lottie_out::frames_to_lottie;
pub use model::{
    Color, Contour, Drawing, FillRule, FrameData, NoArea, Overlays, Paint, Shape, Style, Styling,
};
pub use output::{
    read_input, split_selector, write_output, OutputKind, OutputOptions, ReadOptions,
    MAX_PATTERN_WIDTH,
};
pub use raster::{encode_png, render_scene, rgba, to_pixels};
pub use scene::{animation_frame, cell_view, Item, Panel, Scene, SheetLayout};
pub use svg_in::{
    read_svg, read_svg_file, DEFAULT_RELATIVE_TOLERANCE, MAX_ARC_PIECES, MAX_FLATTENED_POINTS,
    MAX_PIECES_PER_ARC,
};
pub use svg_out::{animated_svg, precision_for, scene_to_svg};
