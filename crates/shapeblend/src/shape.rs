//! Shapes of several contours, each blended on its own.

use crate::blend::{frame_times, Blend, BlendOptions, Frame};
use crate::error::{Error, Result};
use crate::ring::Ring;

/// The blend of two shapes whose contours are paired by order: contour `k` of the first key
/// travels to contour `k` of the second, each with its own anchor and angle line.
#[derive(Clone, Debug)]
pub struct ShapeBlend {
    contours: Vec<Blend>,
}

/// One in-between of a [`ShapeBlend`].
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeFrame {
    /// Blend parameter.
    pub t: f64,
    /// One frame per contour.
    pub contours: Vec<Frame>,
}

impl ShapeBlend {
    /// Pair contours by order and precompute each blend.
    pub fn new(a: &[Ring], b: &[Ring], options: &BlendOptions) -> Result<ShapeBlend> {
        if a.len() != b.len() {
            return Err(Error::ContourCountMismatch {
                a: a.len(),
                b: b.len(),
            });
        }
        let contours = a
            .iter()
            .zip(b)
            .enumerate()
            .map(|(k, (ra, rb))| Blend::for_contour(ra, rb, options, k))
            .collect::<Result<_>>()?;
        Ok(ShapeBlend { contours })
    }

    /// The per-contour blends.
    pub fn contours(&self) -> &[Blend] {
        &self.contours
    }

    /// The in-between at `t`.
    pub fn at(&self, t: f64) -> Result<ShapeFrame> {
        let contours = self
            .contours
            .iter()
            .map(|b| b.at(t))
            .collect::<Result<_>>()?;
        Ok(ShapeFrame { t, contours })
    }

    /// `count` evenly spaced in-betweens (see [`frame_times`]).
    pub fn frames(&self, count: usize) -> impl Iterator<Item = Result<ShapeFrame>> + '_ {
        frame_times(count).map(move |t| self.at(t))
    }
}
