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
