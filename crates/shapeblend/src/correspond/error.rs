//! The errors of vertex correspondence.

pub use crate::error::Key;

/// Why a correspondence could not be computed.
///
/// Messages are one lower-case line naming the key, vertex or pin concerned; errors about one
/// contour of a multi-contour shape are wrapped in [`CorrespondError::InContour`].
///
/// New variants are added as new problems are named, so the enum is `#[non_exhaustive]`: a
/// `match` outside this crate needs a wildcard arm.
///
/// ```compile_fail,E0004
/// use shapeblend::correspond::CorrespondError as E;
/// fn exit_code(e: &E) -> u8 {
///     match e {
///         E::TooFewVertices { .. }
///         | E::NonFinite { .. }
///         | E::ZeroPerimeter { .. }
///         | E::PerimeterOverflow { .. }
///         | E::PinOutOfRange { .. }
///         | E::PinsShareVertex { .. }
///         | E::PinsOutOfOrder { .. }
///         | E::InvalidParameter { .. }
///         | E::InvalidTolerance(_)
///         | E::CountMismatch { .. }
///         | E::KindMismatch { .. }
///         | E::WorkOverflow
///         | E::NoPath
///         | E::InContour { .. }
///         | E::InPair { .. }
///         | E::PinContourOutOfRange { .. }
///         | E::PinnedContourUnpaired { .. }
///         | E::PinOnOpenPath { .. }
///         | E::Unblendable(_) => 1,
///         // Without `_ => …` this does not compile, even with every variant listed.
///     }
/// }
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CorrespondError {
    /// A ring has fewer than three vertices.
    #[error("{key} has {count} vertices; a ring needs at least 3")]
    TooFewVertices {
        /// The key concerned.
        key: Key,
        /// Its vertex count.
        count: usize,
    },
    /// A vertex has a NaN or infinite coordinate.
    #[error("{key}: vertex {vertex} has a non-finite coordinate")]
    NonFinite {
        /// The key concerned.
        key: Key,
        /// The vertex index in the input.
        vertex: usize,
    },
    /// All vertices of a ring coincide.
    #[error("{key} has zero perimeter (all its vertices coincide)")]
    ZeroPerimeter {
        /// The key concerned.
        key: Key,
    },
    /// The perimeter of a ring is too large for an `f64`: its coordinates are finite, but an
    /// edge length `√(dx² + dy²)` overflows (from coordinate differences of about 1.34e154) or
    /// the sum of the lengths does.
    #[error(
        "{key} has a perimeter too large for an f64 (coordinates too large); scale the shape down"
    )]
    PerimeterOverflow {
        /// The key concerned.
        key: Key,
    },
    /// A pin names a vertex that does not exist.
    #[error("pin {}:{} is out of range ({key} has {count} vertices)", pin.0, pin.1)]
    PinOutOfRange {
        /// The pin as given, `(vertex of a, vertex of b)`.
        pin: (usize, usize),
        /// The key whose index is out of range.
        key: Key,
        /// That key's vertex count.
        count: usize,
    },
    /// Two pins name the same vertex of one key.
    #[error("pins {}:{} and {}:{} share vertex {vertex} of {key}", first.0, first.1, second.0, second.1)]
    PinsShareVertex {
        /// One pin.
        first: (usize, usize),
        /// The other pin.
        second: (usize, usize),
        /// The key in which they collide.
        key: Key,
        /// The shared vertex index.
        vertex: usize,
    },
    /// The pins are not in the same cyclic order around both keys.
    #[error(
        "pins {}:{} and {}:{} are not in the same cyclic order around both keys{}",
        first.0, first.1, second.0, second.1,
        if *reversed { " (the second key was reversed to match orientations)" } else { "" }
    )]
    PinsOutOfOrder {
        /// The earlier pin in the order of the first key.
        first: (usize, usize),
        /// The pin that follows it around the first key but not around the second.
        second: (usize, usize),
        /// Whether the second key had been reversed (which reverses its order).
        reversed: bool,
    },
    /// A work parameter is outside its domain.
    #[error("work parameter {name} must be {expected}, got {value}")]
    InvalidParameter {
        /// The parameter's name in the notes (`k_s`, `c_s`, ...).
        name: &'static str,
        /// Its allowed range, in words.
        expected: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The simplification tolerance is negative or not finite.
    #[error("simplification tolerance must be finite and non-negative, got {0}")]
    InvalidTolerance(f64),
    /// Index correspondence needs equal vertex counts.
    #[error(
        "index correspondence needs equal vertex counts (the first key has {a}, the second {b})"
    )]
    CountMismatch {
        /// Vertex count of the first key.
        a: usize,
        /// Vertex count of the second key.
        b: usize,
    },
    /// Contours paired by order have different kinds (an outer contour against a hole).
    #[error("contour {a} of the first key / contour {b} of the second key: an outer contour cannot pair with a hole (pairing by order)")]
    KindMismatch {
        /// The contour index in the first key.
        a: usize,
        /// The contour index in the second key (the same as `a` until renumbered).
        b: usize,
    },
    /// The least work is too large for an `f64` (huge work constants or exponents, or large
    /// lengths measured in [`LengthUnit::Input`](super::LengthUnit::Input)).
    #[error("the work of the correspondence overflows (it is more than 1.8e308): lower the work constants or exponents, or measure lengths in mean-edge units")]
    WorkOverflow,
    /// The programme found no path; this cannot happen on validated input and would be a bug.
    #[error("no correspondence path was found (a bug in shapeblend; please report it)")]
    NoPath,
    /// An error about one contour of a multi-contour shape.
    #[error("contour {contour}: {source}")]
    InContour {
        /// The contour index (in the first key, or of the pair).
        contour: usize,
        /// What went wrong with it.
        source: Box<CorrespondError>,
    },
    /// An error about one matched pair of contours: contour `a` of the first key and contour
    /// `b` of the second ([`correspond_contours`](super::correspond_contours) wraps every error
    /// of a pair in this). Inside it, "the first key" and "the second key" mean those contours.
    #[error("contour {a} of the first key / contour {b} of the second key: {source}")]
    InPair {
        /// The contour index in the first key.
        a: usize,
        /// The contour index in the second key.
        b: usize,
        /// What went wrong with the pair.
        source: Box<CorrespondError>,
    },
    /// A contour pin `C:I:J` names a contour the first key does not have.
    #[error("pin {}:{}:{} names contour {}, but the first key has {count} contours", pin.0, pin.1, pin.2, pin.0)]
    PinContourOutOfRange {
        /// The pin as given, `(contour of a, vertex of that contour, vertex of its partner)`.
        pin: (usize, usize, usize),
        /// The first key's contour count.
        count: usize,
    },
    /// A contour pin `C:I:J` names a contour of the first key that the pairing left without a
    /// partner (it shrinks to a point), so there is no vertex `J` to pin it to.
    #[error("pin {}:{}:{}: contour {} of the first key has no partner in the second key (it shrinks to a point)", pin.0, pin.1, pin.2, pin.0)]
    PinnedContourUnpaired {
        /// The pin as given, `(contour of a, vertex of that contour, vertex of its partner)`.
        pin: (usize, usize, usize),
    },
    /// A contour pin `C:I:J` names an open path of the first key
    /// ([`correspond_outlines`](super::correspond_outlines)): pins apply to closed contours, open
    /// paths are matched by arc length.
    #[error("pin {}:{}:{}: contour {} of the first key is an open path; pins apply to closed contours (open paths are matched by arc length)", pin.0, pin.1, pin.2, pin.0)]
    PinOnOpenPath {
        /// The pin as given.
        pin: (usize, usize, usize),
    },
    /// A matched contour does not make a valid outline (a zero-length edge, say).
    #[error("the matched contours cannot be blended: {0}")]
    Unblendable(Box<crate::Error>),
}

impl CorrespondError {
    /// Wraps this error with the index of the contour it concerns.
    pub fn in_contour(self, contour: usize) -> CorrespondError {
        CorrespondError::InContour {
            contour,
            source: Box::new(self),
        }
    }

    /// Wraps this error with the contour pair it concerns: contour `a` of the first key and
    /// contour `b` of the second ([`CorrespondError::InPair`]).
    pub fn in_pair(self, a: usize, b: usize) -> CorrespondError {
        CorrespondError::InPair {
            a,
            b,
            source: Box::new(self),
        }
    }

    /// The same error with its contour indices renumbered: `first(k)` for a contour of the first
    /// key, `second(k)` for one of the second. For a caller that passed only some of a drawing's
    /// contours (the closed ones, say) and wants messages in the drawing's own numbering.
    ///
    /// Renumbered: both indices of [`InPair`](Self::InPair), the contour of
    /// [`PinnedContourUnpaired`](Self::PinnedContourUnpaired), and that of
    /// [`InContour`](Self::InContour) by the key its inner error names (the first key when it
    /// names none), and both of [`KindMismatch`](Self::KindMismatch).
    /// [`PinContourOutOfRange`](Self::PinContourOutOfRange) is kept as it is.
    ///
    /// ```
    /// use shapeblend::correspond::{CorrespondError, Key};
    /// let e = CorrespondError::ZeroPerimeter { key: Key::Second }.in_pair(0, 1);
    /// let e = e.renumber_contours(&|k| k + 2, &|k| k * 10);
    /// assert_eq!(
    ///     e.to_string(),
    ///     "contour 2 of the first key / contour 10 of the second key: \
    ///      the second key has zero perimeter (all its vertices coincide)"
    /// );
    /// ```
    pub fn renumber_contours(
        self,
        first: &dyn Fn(usize) -> usize,
        second: &dyn Fn(usize) -> usize,
    ) -> CorrespondError {
        match self {
            CorrespondError::InPair { a, b, source } => CorrespondError::InPair {
                a: first(a),
                b: second(b),
                source,
            },
            CorrespondError::KindMismatch { a, b } => CorrespondError::KindMismatch {
                a: first(a),
                b: second(b),
            },
            CorrespondError::PinnedContourUnpaired { pin } => {
                CorrespondError::PinnedContourUnpaired {
                    pin: (first(pin.0), pin.1, pin.2),
                }
            }
            CorrespondError::InContour { contour, source } => {
                let contour = match source.key() {
                    Some(Key::Second) => second(contour),
                    _ => first(contour),
                };
                CorrespondError::InContour { contour, source }
            }
            e => e,
        }
    }

    /// The key this error names, if it names one.
    fn key(&self) -> Option<Key> {
        match self {
            CorrespondError::TooFewVertices { key, .. }
            | CorrespondError::NonFinite { key, .. }
            | CorrespondError::ZeroPerimeter { key }
            | CorrespondError::PerimeterOverflow { key }
            | CorrespondError::PinOutOfRange { key, .. }
            | CorrespondError::PinsShareVertex { key, .. } => Some(*key),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One error of each variant. The `match` has no wildcard, so a new variant does not compile
    /// until it is added here (and to the `compile_fail` example of [`CorrespondError`]).
    fn one_of_each() -> Vec<CorrespondError> {
        let all = vec![
            CorrespondError::TooFewVertices {
                key: Key::First,
                count: 2,
            },
            CorrespondError::NonFinite {
                key: Key::Second,
                vertex: 1,
            },
            CorrespondError::ZeroPerimeter { key: Key::First },
            CorrespondError::PerimeterOverflow { key: Key::Second },
            CorrespondError::PinOutOfRange {
                pin: (0, 9),
                key: Key::Second,
                count: 4,
            },
            CorrespondError::PinsShareVertex {
                first: (0, 1),
                second: (2, 1),
                key: Key::Second,
                vertex: 1,
            },
            CorrespondError::PinsOutOfOrder {
                first: (0, 2),
                second: (1, 1),
                reversed: true,
            },
            CorrespondError::InvalidParameter {
                name: "e_b",
                expected: "finite and ≥ 1",
                value: 0.5,
            },
            CorrespondError::InvalidTolerance(-1.0),
            CorrespondError::CountMismatch { a: 3, b: 4 },
            CorrespondError::KindMismatch { a: 1, b: 1 },
            CorrespondError::WorkOverflow,
            CorrespondError::NoPath,
            CorrespondError::ZeroPerimeter { key: Key::Second }.in_contour(2),
            CorrespondError::ZeroPerimeter { key: Key::Second }.in_pair(2, 0),
            CorrespondError::PinContourOutOfRange {
                pin: (3, 0, 1),
                count: 2,
            },
            CorrespondError::PinnedContourUnpaired { pin: (1, 0, 1) },
            CorrespondError::PinOnOpenPath { pin: (0, 1, 2) },
            CorrespondError::Unblendable(Box::new(crate::Error::NonFiniteT(f64::NAN))),
        ];
        for e in &all {
            match e {
                CorrespondError::TooFewVertices { .. }
                | CorrespondError::NonFinite { .. }
                | CorrespondError::ZeroPerimeter { .. }
                | CorrespondError::PerimeterOverflow { .. }
                | CorrespondError::PinOutOfRange { .. }
                | CorrespondError::PinsShareVertex { .. }
                | CorrespondError::PinsOutOfOrder { .. }
                | CorrespondError::InvalidParameter { .. }
                | CorrespondError::InvalidTolerance(_)
                | CorrespondError::CountMismatch { .. }
                | CorrespondError::KindMismatch { .. }
                | CorrespondError::WorkOverflow
                | CorrespondError::NoPath
                | CorrespondError::InContour { .. }
                | CorrespondError::InPair { .. }
                | CorrespondError::PinContourOutOfRange { .. }
                | CorrespondError::PinnedContourUnpaired { .. }
                | CorrespondError::PinOnOpenPath { .. }
                | CorrespondError::Unblendable(_) => {}
            }
        }
        all
    }

    #[test]
    fn messages_are_one_lower_case_line() {
        let all = one_of_each();
        assert_eq!(all.len(), 19);
        for e in all {
            let m = e.to_string();
            assert!(!m.contains('\n'), "{m}");
            let first = m.chars().next().unwrap_or('?');
            assert!(first.is_lowercase(), "{m}");
        }
    }

    #[test]
    fn renumbering_maps_each_key_by_its_own_numbering() {
        let first = |k: usize| k + 100;
        let second = |k: usize| k + 200;
        let pair = CorrespondError::NoPath.in_pair(1, 2);
        assert!(matches!(
            pair.renumber_contours(&first, &second),
            CorrespondError::InPair { a: 101, b: 202, .. }
        ));
        let inside = CorrespondError::TooFewVertices {
            key: Key::Second,
            count: 2,
        }
        .in_contour(3);
        assert!(matches!(
            inside.renumber_contours(&first, &second),
            CorrespondError::InContour { contour: 203, .. }
        ));
        let unpaired = CorrespondError::PinnedContourUnpaired { pin: (4, 5, 6) };
        assert_eq!(
            unpaired.renumber_contours(&first, &second),
            CorrespondError::PinnedContourUnpaired { pin: (104, 5, 6) }
        );
        let kind = CorrespondError::KindMismatch { a: 1, b: 1 };
        assert_eq!(
            kind.renumber_contours(&first, &second),
            CorrespondError::KindMismatch { a: 101, b: 201 }
        );
    }
}
