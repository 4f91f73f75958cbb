//! Animated PNG (APNG) out, with the [png](https://docs.rs/png) crate's animation API.
//!
//! The file has an `acTL` chunk with the frame count and `num_plays = 0` (loop forever) and one
//! `fcTL` per frame with delay `round(1000 / fps)`/1000 s. Every frame is a full RGBA image that
//! replaces the previous one (`BlendOp::Source`, `DisposeOp::None`), so transparency works.
//! The first frame is the default image, so viewers without APNG support show frame 0.

use tiny_skia::Pixmap;

/// Encodes `total` images as a looping APNG, asking `frame(k)` for image `k` only when it is
/// needed. All images must have the size of the first. `progress(done, total)` is called after
/// each frame is rendered and encoded.
pub fn encode_apng(
    total: usize,
    frame: &mut dyn FnMut(usize) -> Result<Pixmap, String>,
    fps: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<u8>, String> {
    let n = u32::try_from(total).map_err(|_| "too many frames".to_string())?;
    if n == 0 {
        return Err("no frames to write".into());
    }
    let first = frame(0)?;
    let (w, h) = (first.width(), first.height());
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
        let mut pending = Some(first);
        for i in 0..total {
            let pm = match pending.take() {
                Some(p) => p,
                None => frame(i)?,
            };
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
