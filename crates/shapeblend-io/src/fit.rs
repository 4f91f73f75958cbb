//! Fit to view: where frames are drawn.
//!
//! Every output draws its frames in one *view*: the union bounding box of all frames (and of the
//! ghosted keys), grown by a margin, so nothing moves out of the picture during the animation.
//! SVG outputs use the view as their `viewBox` and keep the coordinates as they are; raster
//! outputs scale the view uniformly into the image, centred. User units are y down and so are
//! pixels, so the mapping is a scale and a translation with no flip.

use crate::model::{Contour, FrameData};
use kurbo::{Affine, Rect, Vec2};

/// The default margin around the frames, as a fraction of the larger side of their bounds.
pub const DEFAULT_MARGIN: f64 = 0.05;

/// The union bounding box of the points of all `frames` and of `extra` contours.
pub fn frames_bounds<'a>(
    frames: impl IntoIterator<Item = &'a FrameData>,
    extra: impl IntoIterator<Item = &'a Contour>,
) -> Option<Rect> {
    let mut r: Option<Rect> = None;
    let mut add = |b: Option<Rect>| {
        if let Some(b) = b {
            r = Some(r.map_or(b, |r| r.union(b)));
        }
    };
    for f in frames {
        add(crate::geom::bounds(f.contours.iter()));
    }
    add(crate::geom::bounds(extra.into_iter()));
    r
}

/// `r` grown on every side by `margin` × its larger side (at least a tiny amount, so a point or
/// a line still gives a view with an area).
pub fn padded(r: Rect, margin: f64) -> Rect {
    let side = r.width().max(r.height());
    let m = if side > 0.0 {
        side * margin.max(0.0)
    } else {
        1.0
    };
    let mut out = r.inflate(m, m);
    if out.width() <= 0.0 || out.height() <= 0.0 {
        out = out.inflate(0.5, 0.5);
    }
    out
}

/// A uniform scale and translation from user units into an image of `width`×`height` pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// Pixels per user unit.
    pub scale: f64,
    /// Added after scaling.
    pub offset: Vec2,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Fit {
    /// Fits `view` into an image whose larger side is `size` pixels (the other side follows the
    /// view's aspect ratio, at least 1 pixel).
    pub fn new(view: Rect, size: u32) -> Fit {
        let size = size.max(1);
        let (w, h) = (view.width().max(1e-12), view.height().max(1e-12));
        let scale = f64::from(size) / w.max(h);
        let width = ((w * scale).round() as u32).clamp(1, size);
        let height = ((h * scale).round() as u32).clamp(1, size);
        let offset = Vec2::new(
            (f64::from(width) - w * scale) / 2.0 - view.x0 * scale,
            (f64::from(height) - h * scale) / 2.0 - view.y0 * scale,
        );
        Fit {
            scale,
            offset,
            width,
            height,
        }
    }

    /// The mapping as an affine transform.
    pub fn affine(&self) -> Affine {
        Affine::translate(self.offset) * Affine::scale(self.scale)
    }
}
