//! Decodes frame K of a GIF into a PNG, to look at what the GIF writer produced.
//!
//! ```text
//! cargo run -p shapeblend-io --example gif_frame -- IN.gif K OUT.png
//! ```
//! Prints the frame count and the loop setting.

use std::io::Cursor;

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, k, out] = args.as_slice() else {
        return Err("usage: gif_frame IN.gif K OUT.png".into());
    };
    let k: usize = k.parse()?;
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(Cursor::new(std::fs::read(input)?))?;
    let (w, h) = (u32::from(dec.width()), u32::from(dec.height()));
    let mut n = 0;
    let mut picked = None;
    while let Some(f) = dec.read_next_frame()? {
        if n == k {
            picked = Some((f.width, f.height, f.left, f.top, f.buffer.to_vec()));
        }
        n += 1;
    }
    println!("{input}: {w}x{h}, {n} frames, repeat {:?}", dec.repeat());
    let (fw, fh, _, _, buf) = picked.ok_or("no such frame")?;
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, u32::from(fw), u32::from(fh));
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc.write_header()?;
        wr.write_image_data(&buf)?;
        wr.finish()?;
    }
    shapeblend_io::write_atomic(std::path::Path::new(out), &bytes)?;
    Ok(())
}
