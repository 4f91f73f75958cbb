//! `shapeblend bench`: in-process timing of one frame, against the linear floor.
//!
//! Linear vertex paths cost one interpolation per vertex: no blend can be cheaper, so it is the
//! floor every method is measured against. For each size the keys are the two poses of
//! [`shapeblend::articulated::timing_limb`] (a three-segment arm with round caps, swinging by
//! 90° while its joints bend), and for each method one frame at `t = 0.37` is computed into
//! reused buffers ([`shapeblend::Blend::at_into_slice`]) over and over (a frame is a pure
//! function of the blend and `t`: nothing is cached between calls). A batch runs at least
//! 2 ms; batches of all methods are run in turn, 32 rounds, and the time reported is the
//! fastest batch of each divided by its frames and by the vertex count (the minimum, because
//! on a shared machine noise only adds time; taking turns puts every method under the same
//! load). The rounds cycle through eight [`PLACEMENTS`] of the output within a memory page,
//! because at some of them a frame runs up to twice as slowly for reasons of address
//! arithmetic alone (most likely 4K aliasing of loads with earlier stores); the fastest placement is the method's time, and the
//! slowest is reported beside it. [`shapeblend::Blend::sequence`] (the same frames, buffers reused) is
//! timed too, per frame of a 101-frame sequence, as `edges_sequence_ns_per_vertex`. Besides
//! the index-free placement (anchor: the area centroid, angle line: the mean rotation), the
//! edge tweak is timed anchored at `P_0`, the paper's own choice (`edges_p0_…`), whose frames
//! need no pass after the walk, and with the default placement (`edges_auto_…`: the most
//! rigid part's vertex and line, whose frames are turned and moved in a pass after the walk).
//!
//! JSON: `{"results": [{"n": …, "placements": 8, "linear_ns_per_vertex": …,
//! "linear_slowest_placement_ns_per_vertex": …, "edges_ns_per_vertex": …, "edges_ratio": …,
//! "edges_slowest_placement_ns_per_vertex": …, "edges_sequence_ns_per_vertex": …, …}, …]}`
//! (wire, `edges_p0` and `edges_p0_sequence` appear the same way).

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use kurbo::Point;
use serde_json::{json, Value};
use shapeblend::articulated::timing_limb;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Closure, Method, Ring, Scratch};

use crate::fail::{from_lib, Failure};
use crate::output;

/// Options of `shapeblend bench`.
#[derive(clap::Args, Debug)]
pub struct BenchCmd {
    /// Vertex counts, comma-separated (each rounded up to the next size the test limb has).
    #[arg(long, value_delimiter = ',', default_value = "230,10000,1000000")]
    sizes: Vec<usize>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// Largest vertex count accepted.
pub const MAX_SIZE: usize = 20_000_000;

/// Methods timed besides the linear floor, with their names: the edge tweak and the wire
/// placed by the area centroid and the mean rotation (the index-free placement, and the
/// fallback of the default automatic one), the edge tweak anchored at `P_0`, the paper's
/// choice, whose translation is known before the walk (one pass fewer), and the edge tweak
/// with the default placement (the most rigid part).
pub fn timed_methods() -> Vec<(&'static str, BlendOptions)> {
    let with = |closure: Closure| BlendOptions {
        method: Method::Intrinsic,
        closure,
        anchor: Anchor::Centroid,
        angle_line: AngleLine::MeanRotation,
        ..BlendOptions::default()
    };
    vec![
        ("edges", with(Closure::EdgeTweak)),
        ("wire", with(Closure::Wire)),
        (
            "edges_p0",
            BlendOptions {
                anchor: Anchor::Vertex(0),
                ..with(Closure::EdgeTweak)
            },
        ),
        (
            "edges_auto",
            BlendOptions {
                closure: Closure::EdgeTweak,
                ..BlendOptions::default()
            },
        ),
    ]
}

/// Methods whose 101-frame sequences are timed too, as `<name>_sequence`.
pub const SEQUENCED: [&str; 2] = ["edges", "edges_p0"];

/// Where, within a 4 KiB page, each timed frame is written: offsets in points (16 bytes).
///
/// A frame's speed depends on where its output sits relative to its inputs: at some offsets
/// the processor appears to mistake loads for reloads of stores 4 KiB away (4K aliasing): it slowed
/// the linear floor from 0.44 to 0.86 ns/vertex at 10⁴ vertices on the benchmark machine.
/// Which offsets are slow depends on where the allocator put the keys, so every method is
/// timed at all of these, spread over the page and over the four positions in a cache line.
pub const PLACEMENTS: [usize; 8] = [0, 33, 66, 99, 132, 165, 198, 231];

/// Points per 4 KiB page.
const PAGE_POINTS: usize = 4096 / std::mem::size_of::<Point>();

/// A buffer from which an output of `n` points can be cut at every offset of [`PLACEMENTS`]
/// (counted from a page boundary).
pub struct PlacedOutput {
    buf: Vec<Point>,
    start: usize,
    n: usize,
}

impl PlacedOutput {
    /// A buffer for outputs of `n` points.
    pub fn new(n: usize) -> PlacedOutput {
        let buf = vec![Point::ZERO; n + 2 * PAGE_POINTS];
        let addr = buf.as_ptr() as usize;
        let start = (4096 - addr % 4096) % 4096 / std::mem::size_of::<Point>();
        PlacedOutput { buf, start, n }
    }

    /// The output at placement `p` (an index into [`PLACEMENTS`]).
    pub fn at(&mut self, p: usize) -> &mut [Point] {
        let from = self.start + PLACEMENTS[p % PLACEMENTS.len()];
        &mut self.buf[from..from + self.n]
    }
}

/// Seconds per call of each of `fs` at each placement (`f(p)` writes its output at
/// placement `p`): batches of each (sized to run at least [`BATCH_MS`]) are run in turn,
/// [`ROUNDS`] rounds that cycle through the placements, and the fastest batch of each
/// method at each placement counts. Interleaving puts every method under the same machine
/// load, which matters for the ratios on a shared machine.
pub fn time_per_call(fs: &mut [&mut dyn FnMut(usize)]) -> Vec<[f64; PLACEMENTS.len()]> {
    let reps: Vec<usize> = fs
        .iter_mut()
        .map(|f| {
            f(0);
            let mut reps = 1usize;
            loop {
                let start = Instant::now();
                for _ in 0..reps {
                    f(0);
                }
                if start.elapsed() >= Duration::from_millis(BATCH_MS) {
                    return reps;
                }
                reps *= 2;
            }
        })
        .collect();
    let mut best = vec![[f64::INFINITY; PLACEMENTS.len()]; fs.len()];
    for round in 0..ROUNDS {
        let p = round % PLACEMENTS.len();
        for ((f, &r), b) in fs.iter_mut().zip(&reps).zip(best.iter_mut()) {
            let start = Instant::now();
            for _ in 0..r {
                f(p);
            }
            b[p] = b[p].min(start.elapsed().as_secs_f64() / r as f64);
        }
    }
    best
}

/// A closure computing one frame of `blend` at `t = 0.37` into reused buffers, at the
/// placement it is given.
fn frame_fn(blend: &Blend) -> impl FnMut(usize) + '_ {
    let mut scratch = Scratch::default();
    let mut out = PlacedOutput::new(blend.len());
    move |p| {
        let _ = black_box(blend.at_into_slice(black_box(0.37), &mut scratch, out.at(p)));
    }
}

/// A closure computing a whole 101-frame [`Blend::sequence`], every frame at the placement
/// it is given.
fn sequence_fn(blend: &Blend) -> impl FnMut(usize) + '_ {
    let mut out = PlacedOutput::new(blend.len());
    move |p| {
        let out = out.at(p);
        let mut seq = blend.sequence(SEQUENCE_FRAMES);
        while let Some(r) = seq.next_into_slice(out) {
            let _ = black_box(r);
            black_box(&*out);
        }
    }
}

/// Shortest batch, in milliseconds: short enough that some batches run without being
/// preempted on a loaded machine (a scheduler slice is a few milliseconds).
const BATCH_MS: u64 = 2;

/// Rounds of batches, cycling through the [`PLACEMENTS`]; the fastest batch of each method
/// at each placement counts.
const ROUNDS: usize = 4 * PLACEMENTS.len();

/// Frames of the timed sequence.
const SEQUENCE_FRAMES: usize = 101;

/// Time every method at `n` vertices; returns the JSON row.
fn bench_size(n: usize) -> Result<Value, Failure> {
    let (limb, pa, pb) = timing_limb(n);
    let ctx = "timing limb";
    let a = Ring::new(limb.outline(&pa)).map_err(|e| from_lib(ctx, e))?;
    let b = Ring::new(limb.outline(&pb)).map_err(|e| from_lib(ctx, e))?;
    let linear_opts = BlendOptions {
        method: Method::Linear,
        ..BlendOptions::default()
    };
    let linear = Blend::new(&a, &b, &linear_opts).map_err(|e| from_lib(ctx, e))?;
    let methods = timed_methods()
        .into_iter()
        .map(|(name, options)| {
            let blend = Blend::new(&a, &b, &options).map_err(|e| from_lib(ctx, e))?;
            // A frame that fails would be timed as its error path: check one first.
            blend.at(0.37).map_err(|e| from_lib(ctx, e))?;
            Ok((name, blend))
        })
        .collect::<Result<Vec<_>, Failure>>()?;
    let sequenced: Vec<_> = methods
        .iter()
        .filter(|(name, _)| SEQUENCED.contains(name))
        .collect();
    for (_, blend) in &sequenced {
        for r in blend.sequence(SEQUENCE_FRAMES) {
            r.map_err(|e| from_lib(ctx, e))?;
        }
    }
    let mut fns: Vec<Box<dyn FnMut(usize) + '_>> = vec![Box::new(frame_fn(&linear))];
    for (_, blend) in &methods {
        fns.push(Box::new(frame_fn(blend)));
    }
    for (_, blend) in &sequenced {
        fns.push(Box::new(sequence_fn(blend)));
    }
    let mut refs: Vec<&mut dyn FnMut(usize)> = fns.iter_mut().map(|f| f.as_mut() as _).collect();
    let secs = time_per_call(&mut refs);
    // The fastest and the slowest placement, ns per vertex (per frame for the sequence).
    let per_vertex = |s: &[f64; PLACEMENTS.len()], frames: usize| {
        let scale = 1e9 / (a.len() * frames) as f64;
        let fastest = s.iter().copied().fold(f64::INFINITY, f64::min);
        let slowest = s.iter().copied().fold(0.0, f64::max);
        (fastest * scale, slowest * scale)
    };
    let (floor, floor_slowest) = per_vertex(&secs[0], 1);
    let mut row = serde_json::Map::new();
    row.insert("n".into(), json!(a.len()));
    row.insert("placements".into(), json!(PLACEMENTS.len()));
    row.insert("linear_ns_per_vertex".into(), json!(floor));
    row.insert(
        "linear_slowest_placement_ns_per_vertex".into(),
        json!(floor_slowest),
    );
    let mut insert = |name: &str, (ns, slowest): (f64, f64)| {
        row.insert(format!("{name}_ns_per_vertex"), json!(ns));
        row.insert(format!("{name}_ratio"), json!(ns / floor));
        row.insert(
            format!("{name}_slowest_placement_ns_per_vertex"),
            json!(slowest),
        );
    };
    for (k, (name, _)) in methods.iter().enumerate() {
        insert(name, per_vertex(&secs[k + 1], 1));
    }
    for (k, (name, _)) in sequenced.iter().enumerate() {
        insert(
            &format!("{name}_sequence"),
            per_vertex(&secs[methods.len() + 1 + k], SEQUENCE_FRAMES),
        );
    }
    Ok(Value::Object(row))
}

/// Run the benchmark.
pub fn run(cmd: &BenchCmd) -> Result<(), Failure> {
    if cmd.sizes.is_empty() {
        return Err(Failure::usage("--sizes needs at least one vertex count"));
    }
    if let Some(&bad) = cmd.sizes.iter().find(|&&n| n == 0 || n > MAX_SIZE) {
        return Err(Failure::usage(format!(
            "--sizes: each count must be between 1 and {MAX_SIZE}, got {bad}"
        )));
    }
    let rows = cmd
        .sizes
        .iter()
        .map(|&n| bench_size(n))
        .collect::<Result<Vec<_>, _>>()?;
    let text = if cmd.json {
        let mut s = json!({ "results": rows }).to_string();
        s.push('\n');
        s
    } else {
        to_text(&rows)
    };
    output::write_stdout(text.as_bytes())
}

fn to_text(rows: &[Value]) -> String {
    let names: Vec<&str> = timed_methods().iter().map(|(n, _)| *n).collect();
    let mut s = String::new();
    let _ = write!(s, "{:>10}  {:>12}", "vertices", "linear ns/v");
    for n in &names {
        let _ = write!(s, "  {:>12}  {:>7}", format!("{n} ns/v"), "ratio");
    }
    for n in SEQUENCED {
        let _ = write!(s, "  {:>18}  {:>7}", format!("{n} seq. ns/v"), "ratio");
    }
    s.push('\n');
    let num = |r: &Value, k: &str| r.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN);
    for r in rows {
        let _ = write!(
            s,
            "{:>10}  {:>12.3}",
            r.get("n").and_then(Value::as_u64).unwrap_or(0),
            num(r, "linear_ns_per_vertex")
        );
        for n in &names {
            let _ = write!(
                s,
                "  {:>12.3}  {:>7.2}",
                num(r, &format!("{n}_ns_per_vertex")),
                num(r, &format!("{n}_ratio"))
            );
        }
        for n in SEQUENCED {
            let _ = write!(
                s,
                "  {:>18.3}  {:>7.2}",
                num(r, &format!("{n}_sequence_ns_per_vertex")),
                num(r, &format!("{n}_sequence_ratio"))
            );
        }
        s.push('\n');
    }
    s
}
