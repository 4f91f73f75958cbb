//! The last frame of each picture given (PNG, animated PNG, GIF; an SVG is read and drawn by
//! this crate's own reader and rasteriser), side by side in one PNG, so that frames written in
//! different formats can be compared by eye.
//!
//! `cargo run -p shapeblend-io --example side_by_side -- out.png a.png b.gif c.svg …` (prints,
//! for each picture of the first's size, how many pixels differ from the first).

use shapeblend_io::{Item, Scene};

/// Width, height and RGBA pixels of the last frame of `path`.
fn last_frame(path: &str, height: u32) -> Result<(u32, u32, Vec<u8>), Box<dyn std::error::Error>> {
    if path.ends_with(".gif") {
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut dec = opts.read_info(std::fs::File::open(path)?)?;
        let (w, h) = (u32::from(dec.width()), u32::from(dec.height()));
        let mut last = None;
        while let Some(f) = dec.read_next_frame()? {
            last = Some(f.buffer.to_vec());
        }
        return Ok((w, h, last.ok_or("no frame")?));
    }
    if path.ends_with(".svg") {
        let d = shapeblend_io::read_input(path, &Default::default())?;
        let scene = Scene {
            view: d.view_box,
            items: vec![Item::Shapes {
                offset: kurbo::Vec2::ZERO,
                contours: &d.contours,
                alpha: 1.0,
                t: 0.0,
            }],
        };
        let pm = shapeblend_io::render_scene(
            &scene,
            &d.styling,
            height,
            Some(shapeblend_io::Color::WHITE),
        )
        .ok_or("cannot render")?;
        return Ok((pm.width(), pm.height(), shapeblend_io::rgba(&pm)));
    }
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path)?));
    let mut reader = dec.read_info()?;
    let mut last = None;
    loop {
        let mut buf = vec![0; reader.output_buffer_size().ok_or("size")?];
        let Ok(info) = reader.next_frame(&mut buf) else {
            break;
        };
        let ch = info.color_type.samples();
        buf.truncate(info.buffer_size());
        let rgba: Vec<u8> = buf
            .chunks(ch)
            .flat_map(|p| match ch {
                4 => [p[0], p[1], p[2], p[3]],
                3 => [p[0], p[1], p[2], 255],
                _ => [p[0], p[0], p[0], 255],
            })
            .collect();
        last = Some((info.width, info.height, rgba));
        if reader.info().animation_control.is_none() {
            break;
        }
    }
    Ok(last.ok_or("no frame")?)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (out, inputs) = args
        .split_first()
        .ok_or("usage: side_by_side out.png inputs…")?;
    let first = last_frame(&inputs[0], 200)?;
    let frames: Vec<(u32, u32, Vec<u8>)> = std::iter::once(Ok(first.clone()))
        .chain(inputs[1..].iter().map(|p| last_frame(p, first.1)))
        .collect::<Result<_, _>>()?;
    // How far each differs from the first (same size only): pixels whose grey differs by more
    // than a quarter of the range.
    for (k, f) in frames.iter().enumerate().skip(1) {
        if (f.0, f.1) == (frames[0].0, frames[0].1) {
            let differ =
                f.2.chunks(4)
                    .zip(frames[0].2.chunks(4))
                    .filter(|(a, b)| a[0].abs_diff(b[0]) > 64 || a[3].abs_diff(b[3]) > 64)
                    .count();
            println!("{}: {differ} pixels differ from {}", inputs[k], inputs[0]);
        } else {
            println!("{}: {}×{} (not the first's size)", inputs[k], f.0, f.1);
        }
    }
    let gap = 8;
    let w: u32 = frames.iter().map(|f| f.0 + gap).sum();
    let h = frames.iter().map(|f| f.1).max().unwrap_or(1);
    let mut img = vec![255u8; (w * h * 4) as usize];
    let mut x0 = 0;
    for (fw, fh, px) in &frames {
        for y in 0..*fh {
            for x in 0..*fw {
                let s = ((y * fw + x) * 4) as usize;
                let d = ((y * w + x0 + x) * 4) as usize;
                // Over white.
                let a = u16::from(px[s + 3]);
                for c in 0..3 {
                    img[d + c] = ((u16::from(px[s + c]) * a + 255 * (255 - a)) / 255) as u8;
                }
            }
        }
        x0 += fw + gap;
    }
    let file = std::io::BufWriter::new(std::fs::File::create(out)?);
    let mut enc = png::Encoder::new(file, w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.write_header()?.write_image_data(&img)?;
    Ok(())
}
