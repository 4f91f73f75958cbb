//! The command line's failures: what the user sees, and the exit code.

use std::fmt;

/// A failure of a command: one line for standard error and an exit code.
#[derive(Debug)]
pub struct Failure {
    /// The line printed after `shapeblend: `.
    pub message: String,
    /// 1 for bad input, 2 for bad usage.
    pub code: u8,
}

impl Failure {
    /// Bad input (a file that cannot be read or used): exit 1.
    pub fn input(message: impl Into<String>) -> Failure {
        Failure {
            message: message.into(),
            code: 1,
        }
    }

    /// Bad usage (options that do not make sense): exit 2.
    pub fn usage(message: impl Into<String>) -> Failure {
        Failure {
            message: message.into(),
            code: 2,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Map a library error to a failure, prefixed with what it is about (usually a file name).
pub fn from_lib(context: &str, e: shapeblend::Error) -> Failure {
    use shapeblend::Error as E;
    let line = if context.is_empty() {
        e.to_string()
    } else {
        format!("{context}: {e}")
    };
    match e {
        E::IndexOutOfRange { .. } | E::InvalidOption(_) | E::NonFiniteT(_) => Failure::usage(line),
        _ => Failure::input(line),
    }
}

/// Map an error of vertex correspondence to a failure, prefixed with the keys' names.
///
/// Every correspondence error is about the keys (too few vertices, a perimeter that is zero
/// or too large for an `f64`, pins that do not fit them, a work too large to compute), so all
/// are bad input, exit 1; the options that could make one (`--simplify`, the work constants)
/// are checked before matching.
pub fn from_correspond(context: &str, e: shapeblend::correspond::CorrespondError) -> Failure {
    Failure::input(format!("{context}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use shapeblend::correspond::{CorrespondError, Key};

    #[test]
    fn an_overflowing_perimeter_is_bad_input() {
        let f = from_correspond(
            "a.json, b.json",
            CorrespondError::PerimeterOverflow { key: Key::Second },
        );
        assert_eq!(f.code, 1);
        assert_eq!(
            f.message,
            "a.json, b.json: the second key has a perimeter too large for an f64 (coordinates too large); scale the shape down"
        );
    }
}
