//! Evenly spaced in-betweens, one after another.

use super::*;

/// Evenly spaced in-betweens of a [`Blend`], one after another.
///
/// Each frame is [`Blend::at`]'s at its `t`, bit for bit (a frame is a function of the blend
/// and `t` alone, however it is asked for); the sequence reuses its buffers, so
/// [`Sequence::next_into`] and [`Sequence::next_into_slice`] make a whole sequence without
/// allocating.
///
/// ```
/// use shapeblend::{Blend, BlendOptions, Ring};
/// use kurbo::Point;
/// let a = Ring::new(vec![Point::new(0., 0.), Point::new(4., 0.), Point::new(4., 1.), Point::new(0., 1.)])?;
/// let b = Ring::new(vec![Point::new(0., 0.), Point::new(0., 4.), Point::new(-1., 4.), Point::new(-1., 0.)])?;
/// let blend = Blend::new(&a, &b, &BlendOptions::default())?;
/// for frame in blend.sequence(50) {
///     let frame = frame?;
///     assert_eq!(frame.points, blend.at(frame.t)?.points);
/// }
/// # Ok::<(), shapeblend::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Sequence<'a> {
    blend: &'a Blend,
    count: usize,
    next: usize,
    scratch: Scratch,
}

impl<'a> Sequence<'a> {
    pub(super) fn new(blend: &'a Blend, count: usize) -> Sequence<'a> {
        Sequence {
            blend,
            count,
            next: 0,
            scratch: Scratch::default(),
        }
    }

    /// The parameter of frame `k`, as [`frame_times`] gives it.
    fn time(&self, k: usize) -> f64 {
        if self.count <= 1 {
            0.0
        } else if k + 1 == self.count {
            1.0
        } else {
            k as f64 / (self.count - 1) as f64
        }
    }

    /// The next frame written into `points` (resized to the vertex count; cleared on error):
    /// its `t` and diagnostics, or `None` after the last frame. Reusing `points` makes a
    /// whole sequence allocation-free.
    pub fn next_into(
        &mut self,
        points: &mut Vec<Point>,
    ) -> Option<Result<(f64, FrameDiagnostics)>> {
        if self.next >= self.count {
            return None;
        }
        points.resize(self.blend.len(), Point::ZERO);
        let r = self.next_into_slice(points)?;
        if r.is_err() {
            points.clear();
        }
        Some(r)
    }

    /// The next frame written into `out`, which must hold exactly [`Blend::len`] points
    /// ([`Error::OutputLength`] otherwise, and the frame is skipped; on any error the contents
    /// of `out` are unspecified), as [`Blend::at_into_slice`] does; `None` after the last
    /// frame.
    pub fn next_into_slice(
        &mut self,
        out: &mut [Point],
    ) -> Option<Result<(f64, FrameDiagnostics)>> {
        if self.next >= self.count {
            return None;
        }
        let t = self.time(self.next);
        self.next += 1;
        Some(
            self.blend
                .at_into_slice(t, &mut self.scratch, out)
                .map(|d| (t, d)),
        )
    }
}

impl Iterator for Sequence<'_> {
    type Item = Result<Frame>;

    fn next(&mut self) -> Option<Result<Frame>> {
        let mut points = Vec::with_capacity(self.blend.len());
        let r = self.next_into(&mut points)?;
        Some(r.map(|(t, diagnostics)| Frame {
            t,
            points,
            diagnostics,
        }))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.count - self.next.min(self.count);
        (left, Some(left))
    }
}

/// `count` evenly spaced parameters `t = k/(count − 1)`, `k = 0 … count − 1`.
pub fn frame_times(count: usize) -> impl Iterator<Item = f64> {
    (0..count).map(move |k| {
        if count <= 1 {
            0.0
        } else if k + 1 == count {
            1.0
        } else {
            k as f64 / (count - 1) as f64
        }
    })
}
