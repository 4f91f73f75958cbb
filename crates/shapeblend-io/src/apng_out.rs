//! Animated PNG (APNG) out, with the [png](https://docs.rs/png) crate's animation API.
//!
//! The file has an `acTL` chunk with the frame count and `num_plays = 0` (loop forever) and one
//! `fcTL` per frame with delay `round(1000 / fps)`/1000 s. Every frame is a full RGBA image that
//! replaces the previous one (`BlendOp::Source`, `DisposeOp::None`), so transparency works.
//! The first frame is the default image, so viewers without APNG support show frame 0.

use tiny_skia::Pixmap;

/// Encodes images (all the same size) as a looping APNG. `progress(done, total)` is called after
/// each frame.
pub fn encode_apng(
    images: impl ExactSizeIterator<Item = Pixmap>,
    fps: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<u8>, String> {
    let total = images.len();
    let n = u32::try_from(total).map_err(|_| "too many frames".to_string())?;
    if n == 0 {
        return Err("no frames to write".into());
    }
    let mut images = images.peekable();
    let (w, h) = match images.peek() {
        Some(p) => (p.width(), p.height()),
        None => return Err("no frames to write".into()),
    };
    let ms = (1000.0 / fps).round();
    let ms = if ms.is_finite() {
        ms.clamp(1.0, 65535.0) as u16
    } else {
        100
    };
    let mut buf = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut buf, w, h);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_animated(n, 0).map_err(|e| e.to_string())?;
        enc.set_frame_delay(ms, 1000).map_err(|e| e.to_string())?;
        enc.set_blend_op(png::BlendOp::Source)
            .map_err(|e| e.to_string())?;
        enc.set_dispose_op(png::DisposeOp::None)
            .map_err(|e| e.to_string())?;
        let mut wr = enc.write_header().map_err(|e| e.to_string())?;
        for (i, pm) in images.enumerate() {
            if pm.width() != w || pm.height() != h {
                return Err(format!("frame {i} has a different size"));
            }
            wr.write_image_data(&crate::raster::rgba(&pm))
                .map_err(|e| e.to_string())?;
            progress(i + 1, total);
        }
        wr.finish().map_err(|e| e.to_string())?;
    }
    Ok(buf)
}
