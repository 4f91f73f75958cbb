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
//! reading so they are y down too, see [`font_in`]). Outputs that write SVG keep these coordinates
//! as they are, so a round trip is exact up to the printed precision; raster outputs map them
//! into the image with [`fit`] (y down in the picture too, so nothing is upside down).
//!
//! The orientation of a closed contour is the sign of its signed area computed with the usual
//! math formula `A = ½ Σ (xᵢ yᵢ₊₁ − xᵢ₊₁ yᵢ)` on the raw coordinates. Readers normalise every
//! closed contour so that **outer boundaries have positive area and holes negative area**
//! (see [`geom::orient_for_fill`]); on screen (y down) a positive contour therefore runs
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
//! [`write_output`] dispatches on the output name (`.svg`, `.gif`, `.png`, `.json`, a folder
//! ending in `/`, or a `frame-%03d.png` pattern). Every file goes through
//! [`atomic::write_atomic`], so a failure never leaves a partial file.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod apng_out;
pub mod atomic;
pub mod caption;
pub mod chart;
pub mod error;
pub mod fill;
pub mod fit;
pub mod font_in;
pub mod geom;
pub mod gif_out;
pub mod json_io;
pub mod model;
pub mod output;
pub mod raster;
pub mod scene;
pub mod svg_in;
pub mod svg_out;

pub use atomic::write_atomic;
pub use error::IoError;
pub use model::{
    Color, Contour, Drawing, FillRule, FrameData, NoArea, Overlays, Paint, Shape, Style, Styling,
};
pub use output::{read_input, write_output, OutputKind, OutputOptions, ReadOptions};
pub use scene::{Panel, SheetLayout};
