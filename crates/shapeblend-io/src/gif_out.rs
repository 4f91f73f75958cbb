//! Animated GIF out, with the [gif](https://docs.rs/gif) crate.
//!
//! Each frame is rasterised (see [`crate::raster`]) and quantised to its own 256-colour palette
//! by the gif crate's NeuQuant (`Frame::from_rgba_speed`). The file loops forever
//! (`Repeat::Infinite`). Frame delays are in hundredths of a second: `round(100 / fps)`, at least
//! 2 (browsers slow down shorter delays). With a transparent background every frame replaces
//! the previous one (disposal `Background`); GIF transparency is one bit, so edges are not
//! smoothed against the page — a background colour looks better.

use crate::model::Color;
use tiny_skia::Pixmap;

/// The GIF delay for a frame rate, in 1/100 s.
pub fn delay_centis(fps: f64) -> u16 {
    let d = (100.0 / fps).round();
    if d.is_finite() {
        d.clamp(2.0, 65535.0) as u16
    } else {
        10
    }
}

/// Encodes `total` images as a looping GIF, asking `frame(k)` for image `k` only when it is
/// needed (so one image is in memory at a time). All images must have the size of the first.
/// `progress(done, total)` is called after each frame is rendered and encoded.
pub fn encode_gif(
    total: usize,
    frame: &mut dyn FnMut(usize) -> Result<Pixmap, String>,
    fps: f64,
    background: Option<Color>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<u8>, String> {
    let mut enc: Option<gif::Encoder<Vec<u8>>> = None;
    let delay = delay_centis(fps);
    let mut size = (0, 0);
    for i in 0..total {
        let pm = frame(i)?;
        let (w, h) = (pm.width(), pm.height());
        let (w16, h16) = (
            u16::try_from(w).map_err(|_| "image wider than 65535 pixels".to_string())?,
            u16::try_from(h).map_err(|_| "image taller than 65535 pixels".to_string())?,
        );
        if enc.is_none() {
            let mut e = gif::Encoder::new(Vec::new(), w16, h16, &[]).map_err(|e| e.to_string())?;
            e.set_repeat(gif::Repeat::Infinite)
                .map_err(|e| e.to_string())?;
            enc = Some(e);
            size = (w, h);
        } else if size != (w, h) {
            return Err(format!("frame {i} has a different size"));
        }
        let mut px = crate::raster::rgba(&pm);
        let mut f = gif::Frame::from_rgba_speed(w16, h16, &mut px, 10);
        f.delay = delay;
        f.dispose = if background.is_some_and(|b| b.a == 255) {
            gif::DisposalMethod::Keep
        } else {
            gif::DisposalMethod::Background
        };
        if let Some(e) = enc.as_mut() {
            e.write_frame(&f).map_err(|e| e.to_string())?;
        }
        progress(i + 1, total);
    }
    match enc {
        Some(e) => e.into_inner().map_err(|e| e.to_string()),
        None => Err("no frames to write".into()),
    }
}
