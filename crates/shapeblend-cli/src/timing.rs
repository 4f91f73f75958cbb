//! When the frames of `shapeblend blend` are: the key times of `--key-times`, and the frame
//! times of `--t`, `--frames` or `--duration` with `--fps`, eased per segment between keys by
//! `--ease` (CSS timing functions).

use shapeblend::{frame_times, Easing};

use crate::blend_cmd::{BlendCmd, MAX_EXTRAPOLATION, MAX_FRAMES};
use crate::fail::Failure;

/// The easings of `--ease`, one per segment between keys: split at the commas outside
/// parentheses.
fn easings(text: &str) -> Result<Vec<Easing>, Failure> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0usize, 0);
    for (i, ch) in text.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                parts.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts
        .into_iter()
        .map(|p| Easing::parse(p).map_err(|e| Failure::usage(format!("--ease: {e}"))))
        .collect()
}

/// The key times of `--key-times` (or evenly spaced), scaled to run from 0 to 1.
pub fn key_times(cmd: &BlendCmd) -> Result<Vec<f64>, Failure> {
    let count = 2 + cmd.more.len();
    let Some(text) = &cmd.key_times else {
        return Ok((0..count).map(|k| k as f64 / (count - 1) as f64).collect());
    };
    let given: Vec<f64> = text
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| Failure::usage(format!("--key-times: {x:?} is not a number")))
        })
        .collect::<Result<_, _>>()?;
    if given.len() != count {
        return Err(Failure::usage(format!(
            "--key-times gives {} times for {count} keys",
            given.len()
        )));
    }
    if given.iter().any(|t| !t.is_finite()) || given.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Failure::usage(format!(
            "--key-times must be finite and increasing, got {text}"
        )));
    }
    let (lo, hi) = (given[0], given[count - 1]);
    let mut scaled: Vec<f64> = given.iter().map(|t| (t - lo) / (hi - lo)).collect();
    // Exactly 0 and 1 at the ends, whatever the rounding.
    scaled[0] = 0.0;
    scaled[count - 1] = 1.0;
    Ok(scaled)
}

/// The time of frame position `x` (0 … 1, evenly spaced frames) with each segment between
/// the keys (`keys`, from 0 to 1) eased by its own easing.
fn eased(x: f64, keys: &[f64], ease: &[Easing]) -> f64 {
    let k = keys[1..keys.len() - 1].partition_point(|&t| t <= x);
    let (t0, t1) = (keys[k], keys[k + 1]);
    let e = ease
        .get(k)
        .or(ease.first())
        .copied()
        .unwrap_or(Easing::Linear);
    t0 + e.at((x - t0) / (t1 - t0)) * (t1 - t0)
}

/// The frame times of `--t`, `--frames` or `--duration` (with `--fps`), `--frames` and
/// `--duration` eased per segment between the keys at `keys`.
pub fn times(cmd: &BlendCmd, keys: &[f64]) -> Result<Vec<f64>, Failure> {
    let given: Vec<&str> = [
        (!cmd.t.is_empty(), "--t"),
        (cmd.frames.is_some(), "--frames"),
        (cmd.duration.is_some(), "--duration"),
    ]
    .into_iter()
    .filter_map(|(g, name)| g.then_some(name))
    .collect();
    match given[..] {
        [x, y] => return Err(Failure::usage(format!("give either {x} or {y}, not both"))),
        [_, _, _] => {
            return Err(Failure::usage(
                "give one of --t, --frames and --duration, not all three",
            ))
        }
        _ => {}
    }
    let ease = easings(&cmd.ease)?;
    let segments = keys.len() - 1;
    if ease.len() != 1 && ease.len() != segments {
        return Err(Failure::usage(if segments == 1 {
            format!(
                "--ease gives {} easings, but two keys have one segment between them",
                ease.len()
            )
        } else {
            format!(
                "--ease gives {} easings, but {} keys have {segments} segments between them (give one, or one per segment)",
                ease.len(),
                keys.len()
            )
        }));
    }
    if !cmd.t.is_empty() && ease.iter().any(|e| *e != Easing::Linear) {
        return Err(Failure::usage(
            "--ease times --frames or --duration; --t gives the blend parameters themselves",
        ));
    }
    let count = match (cmd.frames, cmd.duration) {
        (Some(n), _) => Some(n),
        (None, Some(d)) => {
            if !(d.is_finite() && d > 0.0) {
                return Err(Failure::usage(format!(
                    "--duration must be a positive number of seconds, got {d}"
                )));
            }
            let n = (d * cmd.io.fps).round();
            if n > MAX_FRAMES as f64 {
                return Err(Failure::usage(format!(
                    "--duration {d} at --fps {} is {n} frames, more than {MAX_FRAMES}",
                    cmd.io.fps
                )));
            }
            Some((n as usize).max(2))
        }
        (None, None) if cmd.t.is_empty() => Some(11),
        (None, None) => None,
    };
    if let Some(n) = count {
        if n == 0 || n > MAX_FRAMES {
            return Err(Failure::usage(format!(
                "--frames must be between 1 and {MAX_FRAMES}, got {n}"
            )));
        }
        return Ok(frame_times(n).map(|x| eased(x, keys, &ease)).collect());
    }
    for &t in &cmd.t {
        if !t.is_finite() {
            return Err(Failure::usage(format!("--t {t} is not a finite number")));
        }
        if !cmd.extrapolate && !(0.0..=1.0).contains(&t) {
            return Err(Failure::usage(format!(
                "--t {t} is outside [0, 1]; add --extrapolate to allow it"
            )));
        }
        if !(-MAX_EXTRAPOLATION..=1.0 + MAX_EXTRAPOLATION).contains(&t) {
            return Err(Failure::usage(format!(
                "--t {t} is too far outside [0, 1] (at most {MAX_EXTRAPOLATION} beyond)"
            )));
        }
    }
    if cmd.t.len() > MAX_FRAMES {
        return Err(Failure::usage(format!("at most {MAX_FRAMES} frames")));
    }
    Ok(cmd.t.clone())
}
