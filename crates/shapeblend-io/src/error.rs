//! The error type of every reader and writer in this crate.
//!
//! Each message is one line that names the file and the problem, ready for the CLI to print
//! after `error: ` and exit 1.

/// Everything that can go wrong reading or writing a file.
///
/// The `path` fields hold the file name as the user gave it (including any `#selector`).
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file could not be read from disk.
    #[error("{path}: cannot read the file: {source}")]
    Read {
        /// The file.
        path: String,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// An output could not be written (or renamed into place).
    #[error("{path}: cannot write: {source}")]
    Write {
        /// The file.
        path: String,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The SVG could not be parsed (malformed XML, no size, …).
    #[error("{path}: broken SVG: {msg}")]
    Svg {
        /// The file.
        path: String,
        /// What usvg said.
        msg: String,
    },
    /// The input parsed but holds nothing that could become a contour.
    #[error("{path}: no shapes: {msg}")]
    NoShapes {
        /// The file.
        path: String,
        /// Why (e.g. "no filled or stroked path with at least 2 points").
        msg: String,
    },
    /// `file.svg#id` named an id that the document does not have.
    #[error("{path}: no element with id \"{id}\"")]
    NoSuchId {
        /// The file.
        path: String,
        /// The id asked for.
        id: String,
    },
    /// The file is not a font ttf-parser can read.
    #[error("{path}: not a usable font: {msg}")]
    Font {
        /// The file.
        path: String,
        /// What ttf-parser said.
        msg: String,
    },
    /// The font has no glyph for the character asked for (or the glyph is empty).
    #[error("{path}: glyph {glyph} is missing from the font")]
    GlyphMissing {
        /// The file.
        path: String,
        /// The character, e.g. `'A' (U+0041)`.
        glyph: String,
    },
    /// A variation axis was asked for that the font does not have.
    #[error("{path}: the font has no '{axis}' axis (axes: {available})")]
    NoAxis {
        /// The file.
        path: String,
        /// The tag asked for.
        axis: String,
        /// The tags the font has, comma separated, or "none".
        available: String,
    },
    /// An axis value outside the font's range.
    #[error("{path}: {axis}={value} is outside the axis range {min}..{max}")]
    AxisRange {
        /// The file.
        path: String,
        /// The tag.
        axis: String,
        /// The value asked for.
        value: f64,
        /// The axis minimum.
        min: f64,
        /// The axis maximum.
        max: f64,
    },
    /// The `#selector` after the file name could not be understood.
    #[error("{path}: bad selector: {msg}")]
    Selector {
        /// The file.
        path: String,
        /// What is wrong.
        msg: String,
    },
    /// The JSON could not be parsed or has the wrong shape.
    #[error("{path}: bad JSON: {msg}")]
    Json {
        /// The file.
        path: String,
        /// What is wrong, e.g. "contour 0, vertex 3: x is a string, expected a number".
        msg: String,
    },
    /// The extension does not name a format this crate reads or writes.
    #[error("{path}: unknown format: {msg}")]
    Format {
        /// The file.
        path: String,
        /// What was expected.
        msg: String,
    },
    /// The frames or options given to a writer cannot be written (no frames, size 0, …).
    #[error("{path}: {msg}")]
    Invalid {
        /// The output file.
        path: String,
        /// What is wrong.
        msg: String,
    },
    /// An encoder (gif, png) failed.
    #[error("{path}: cannot encode: {msg}")]
    Encode {
        /// The output file.
        path: String,
        /// What the encoder said.
        msg: String,
    },
}
