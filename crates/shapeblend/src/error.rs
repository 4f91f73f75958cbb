//! The one error type of the library.

use thiserror::Error;

/// Which of the two keys a message is about (of a blend, or of a correspondence).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Key {
    /// The first key, `a`: the shape the blend starts from (t = 0).
    First,
    /// The second key, `b`: the shape the blend ends at (t = 1).
    Second,
}

impl std::fmt::Display for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Key::First => f.write_str("the first key"),
            Key::Second => f.write_str("the second key"),
        }
    }
}

/// Everything that can go wrong in the library.
///
/// Messages are one line, lower case, and name the contour (and vertex) they are about, so a
/// command line can print `file.json: <message>` and a user knows where to look.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A ring needs at least three vertices.
    #[error("contour {contour} has {count} vertices; a ring needs at least 3")]
    TooFewVertices {
        /// Contour index.
        contour: usize,
        /// How many vertices it has.
        count: usize,
    },
    /// An open polyline needs at least two points.
    #[error("contour {contour} is an open polyline with {count} point(s); it needs at least 2")]
    TooFewPoints {
        /// Contour index.
        contour: usize,
        /// How many points it has.
        count: usize,
    },
    /// One key's contour is closed and the other's open.
    #[error("contour {contour} is closed in one key and open in the other")]
    ClosedOpenMismatch {
        /// Contour index.
        contour: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("contour {contour}, vertex {vertex}: coordinate is not a finite number")]
    NonFinite {
        /// Contour index.
        contour: usize,
        /// Vertex index.
        vertex: usize,
    },
    /// Coordinates so large that an edge length or the area overflows `f64`.
    #[error("contour {contour}, vertex {vertex}: coordinates are too large (lengths overflow); scale the shape down")]
    Overflow {
        /// Contour index.
        contour: usize,
        /// Vertex index.
        vertex: usize,
    },
    /// Two consecutive vertices coincide, so an edge has no direction.
    #[error("contour {contour}: edge from vertex {vertex} to vertex {next} has zero length")]
    ZeroLengthEdge {
        /// Contour index.
        contour: usize,
        /// Index of the edge's first vertex.
        vertex: usize,
        /// Index of the edge's second vertex.
        next: usize,
    },
    /// All vertices lie on one line (or coincide).
    #[error("contour {contour}: all vertices are collinear; a ring must enclose an area")]
    Collinear {
        /// Contour index.
        contour: usize,
    },
    /// The two keys of a contour have different vertex counts.
    #[error("contour {contour}: the keys have {a} and {b} vertices; vertex correspondence by index needs equal counts")]
    VertexCountMismatch {
        /// Contour index.
        contour: usize,
        /// Count in the first key.
        a: usize,
        /// Count in the second key.
        b: usize,
    },
    /// The keys wind in opposite directions (one clockwise, one counter-clockwise).
    #[error("contour {contour}: the keys have opposite orientation (signed areas {area_a:.6e} and {area_b:.6e}); reverse one of them")]
    OppositeOrientation {
        /// Contour index.
        contour: usize,
        /// Signed area of the first key.
        area_a: f64,
        /// Signed area of the second key.
        area_b: f64,
    },
    /// A vertex or edge index named in the options does not exist.
    #[error("contour {contour}: {what} {index} does not exist (the ring has {len} vertices)")]
    IndexOutOfRange {
        /// Contour index.
        contour: usize,
        /// What the index is for (`anchor vertex`, `angle-line edge`, ...).
        what: &'static str,
        /// The index asked for.
        index: usize,
        /// Number of vertices.
        len: usize,
    },
    /// An option is outside its domain.
    #[error("{0}")]
    InvalidOption(String),
    /// The principal axes of a shape are not defined (its second moment is isotropic).
    #[error("contour {contour}: the principal axis of {key} is not well defined (the shape is too round or symmetric); choose another angle line")]
    UndefinedAxis {
        /// Contour index.
        contour: usize,
        /// Which key.
        key: Key,
    },
    /// The principal axis of an in-between is not defined.
    #[error("contour {contour}: the principal axis of the in-between at t = {t} is not well defined; choose another angle line")]
    UndefinedAxisAt {
        /// Contour index.
        contour: usize,
        /// Blend parameter.
        t: f64,
    },
    /// The angle line's two vertices coincide in an in-between.
    #[error("contour {contour}: angle-line vertices {i} and {j} coincide at t = {t}")]
    DegenerateAngleLine {
        /// Contour index.
        contour: usize,
        /// First vertex.
        i: usize,
        /// Second vertex.
        j: usize,
        /// Blend parameter.
        t: f64,
    },
    /// The closure system of eq. 9 is singular (all edge directions parallel).
    #[error("contour {contour}: the in-between at t = {t} cannot be closed by changing edge lengths (all edges are parallel)")]
    ClosureSingular {
        /// Contour index.
        contour: usize,
        /// Blend parameter.
        t: f64,
    },
    /// The wire closure (section 2.2) did not converge in the allowed number of steps.
    #[error("contour {contour}: the wire closure at t = {t} did not converge in {iterations} steps: {unmet} (residual {residual:.1e} × tolerance); a larger bend weight, or fewer constraints, may let it converge")]
    WireNotConverged {
        /// Contour index.
        contour: usize,
        /// Blend parameter.
        t: f64,
        /// Newton steps taken.
        iterations: usize,
        /// Largest residual divided by its tolerance.
        residual: f64,
        /// What is left unmet, and by how much.
        unmet: crate::closure::Unmet,
    },
    /// The wire's constraint system is singular: its constraints are dependent or cannot be
    /// met by the compliant edges and vertices.
    #[error("contour {contour}: the wire closure at t = {t} has a singular constraint system (dependent or unreachable constraints)")]
    WireSingular {
        /// Contour index.
        contour: usize,
        /// Blend parameter.
        t: f64,
    },
    /// The blend parameter is not a finite number.
    #[error("t = {0} is not a finite number")]
    NonFiniteT(f64),
    /// A frame was asked into a buffer of the wrong length.
    #[error("frame buffer holds {found} points, the blend has {expected} vertices")]
    OutputLength {
        /// The blend's vertex count.
        expected: usize,
        /// The buffer's length.
        found: usize,
    },
    /// Pairing or matching the keys of a sequence failed ([`crate::ShapeSequence`]): `what`
    /// names the keys or the contour.
    #[error("{what}: {source}")]
    Correspondence {
        /// The keys (`keys 1 and 2`) or the contour (`contour 3`) concerned.
        what: String,
        /// What went wrong.
        source: Box<crate::correspond::CorrespondError>,
    },
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
