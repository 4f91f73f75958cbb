//! Experiment: choosing per pair between the two work models ("shapes": linear-blend bending in
//! degrees, the default; "limbs": turning-angle bending in radians) by a criterion both can be
//! judged on. Prints Markdown tables:
//!
//! `cargo run -p shapeblend --release --example auto_work [limbs] [copies] [agreement] [real]
//! [pin1]` (`pin1`: the limb table with A's vertex 0 pinned to its true partner)
//!
//! Criteria, each computed on the matched rings of both models (smaller wins, ties go to
//! "shapes"): `gap` the largest closure gap of the intrinsic in-betweens at t = 1/4, 1/2, 3/4
//! over the mean perimeter; `tweak` the largest relative edge tweak `max |S_i|/L̄_i` there;
//! `cross` the work of each result re-evaluated under the other model, relative to that model's
//! own result (`W_S(limbs)/W_S(shapes)` against `W_L(shapes)/W_L(limbs)`); `lib` the library's
//! `WorkModel::Auto`.

#[path = "../tests/common/limbs.rs"]
mod limbs;
#[path = "../tests/common/rings.rs"]
mod rings;

use std::time::Instant;

use kurbo::{Affine, Point, Vec2};
use shapeblend::correspond::{
    correspond, correspond_by_index, CorrespondOptions, Correspondence, Origin, StartSearch,
    WorkModel, WorkParams,
};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

use rings::{perimeter, random_ring, silhouette, silhouette_at, transformed_copy};

fn shapes_opts(search: StartSearch) -> CorrespondOptions {
    CorrespondOptions {
        search,
        ..CorrespondOptions::least_work()
    }
}

fn limbs_work() -> WorkParams {
    WorkParams::default().limbs_variant()
}

fn limbs_opts(search: StartSearch) -> CorrespondOptions {
    CorrespondOptions {
        search,
        work: limbs_work(),
        ..CorrespondOptions::least_work()
    }
}

fn auto_opts(search: StartSearch) -> CorrespondOptions {
    CorrespondOptions {
        search,
        model: WorkModel::Auto,
        ..CorrespondOptions::least_work()
    }
}

/// Blend measures of a correspondence: (largest gap / mean perimeter, largest relative tweak,
/// folded edges summed over the three in-betweens).
#[derive(Clone, Copy, Debug)]
struct BlendScore {
    gap: f64,
    tweak: f64,
    folds: usize,
}

fn blend_score(c: &Correspondence) -> BlendScore {
    let bad = BlendScore {
        gap: f64::INFINITY,
        tweak: f64::INFINITY,
        folds: usize::MAX,
    };
    let (Ok(a), Ok(b)) = (Ring::new(c.a.clone()), Ring::new(c.b.clone())) else {
        return bad;
    };
    let opts = BlendOptions {
        closure: Closure::EdgeTweak,
        ..BlendOptions::default()
    };
    let Ok(blend) = Blend::new(&a, &b, &opts) else {
        return bad;
    };
    let per = 0.5 * (perimeter(&c.a) + perimeter(&c.b));
    let mut s = BlendScore {
        gap: 0.0,
        tweak: 0.0,
        folds: 0,
    };
    for t in [0.25, 0.5, 0.75] {
        let Ok(f) = blend.at(t) else { return bad };
        s.gap = s.gap.max(f.diagnostics.closure_gap / per);
        s.tweak = s.tweak.max(f.diagnostics.max_relative_tweak);
        s.folds += f.diagnostics.non_positive_edges;
    }
    s
}

/// Work of the matched rings of `c` (index by index) under `work`.
fn work_under(c: &Correspondence, work: &WorkParams) -> f64 {
    correspond_by_index(&c.a, &c.b, work).map_or(f64::INFINITY, |x| x.work)
}

/// Which model each criterion picks: `true` for limbs.
struct Picks {
    gap: bool,
    tweak: bool,
    cross: bool,
    s: BlendScore,
    l: BlendScore,
    r_s: f64,
    r_l: f64,
}

fn picks(cs: &Correspondence, cl: &Correspondence) -> Picks {
    let (s, l) = (blend_score(cs), blend_score(cl));
    let eps = 1e-9;
    let shapes = WorkParams::default();
    let r_s = (work_under(cl, &shapes) + eps) / (work_under(cs, &shapes) + eps);
    let r_l = (work_under(cs, &limbs_work()) + eps) / (work_under(cl, &limbs_work()) + eps);
    Picks {
        gap: l.gap < s.gap * (1.0 - 1e-6),
        tweak: l.tweak < s.tweak * (1.0 - 1e-6),
        cross: r_s < r_l,
        s,
        l,
        r_s,
        r_l,
    }
}

/// The matchings every table compares: shapes, limbs, the four rules' picks `p` between them,
/// and the library's `WorkModel::Auto`.
fn candidates<'a>(
    cs: &'a Correspondence,
    cl: &'a Correspondence,
    ca: &'a Correspondence,
    p: &Picks,
) -> [&'a Correspondence; 7] {
    [
        cs,
        cl,
        pick(p.gap, cs, cl),
        pick(p.tweak, cs, cl),
        pick(p.cross, cs, cl),
        pick(p.gap || p.cross, cs, cl),
        ca,
    ]
}

fn pick<'a>(limbs: bool, s: &'a Correspondence, l: &'a Correspondence) -> &'a Correspondence {
    if limbs {
        l
    } else {
        s
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let all = args.is_empty();
    let has = |s: &str| all || args.iter().any(|a| a == s);
    if has("limbs") {
        limb_table(args.iter().any(|a| a == "pin1"));
    }
    if has("copies") {
        copy_table();
    }
    if has("agreement") {
        agreement_table();
    }
    if has("real") {
        real_table();
    }
}

fn limb_table(pin1: bool) {
    let pinned = if pin1 { " (A's vertex 0 pinned)" } else { "" };
    println!("## Limbs (matched){pinned}\n");
    println!(
        "| case | shapes | limbs | gap | tweak | cross | gap or cross | lib | gap S/L | tweak S/L | r_S / r_L |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut sums = [0.0; 7];
    let mut errs = [0.0; 7];
    let mut full = [0; 7];
    let cases = limbs::limb_cases();
    let blend = BlendOptions::default();
    for case in &cases {
        let a = case.key_a();
        let shift = a.len() / 3;
        let b = limbs::shifted_b(case, shift);
        let n = b.len();
        let pins = if pin1 {
            vec![(0, (n - shift % n) % n)]
        } else {
            Vec::new()
        };
        let with_pins = |o: CorrespondOptions| CorrespondOptions {
            pins: pins.clone(),
            ..o
        };
        let cs = correspond(&a, &b, &with_pins(shapes_opts(StartSearch::Fast))).expect("valid");
        let cl = correspond(&a, &b, &with_pins(limbs_opts(StartSearch::Fast))).expect("valid");
        let ca = correspond(&a, &b, &with_pins(auto_opts(StartSearch::Fast))).expect("valid");
        let p = picks(&cs, &cl);
        let chosen = candidates(&cs, &cl, &ca, &p);
        let m: Vec<f64> = chosen
            .iter()
            .map(|c| limbs::matched_fraction(c, &b, shift))
            .collect();
        for k in 0..7 {
            sums[k] += m[k];
            errs[k] += limbs::matched_error(case, chosen[k], &blend);
            if m[k] == 1.0 {
                full[k] += 1;
            }
        }
        println!(
            "| {} | {:.0}% | {:.0}% | {:.0}% | {:.0}% | {:.0}% | {:.0}% | {:.0}% | {:.4} / {:.4} | {:.3} / {:.3} | {:.2} / {:.2} |",
            case.name,
            100.0 * m[0],
            100.0 * m[1],
            100.0 * m[2],
            100.0 * m[3],
            100.0 * m[4],
            100.0 * m[5],
            100.0 * m[6],
            p.s.gap,
            p.l.gap,
            p.s.tweak,
            p.l.tweak,
            p.r_s,
            p.r_l
        );
    }
    let n = cases.len() as f64;
    print!("| **mean** |");
    for s in sums {
        print!(" {:.1}% |", 100.0 * s / n);
    }
    println!(" | | |");
    print!("| cases 100% |");
    for f in full {
        print!(" {f} |");
    }
    println!(" | | |");
    print!("| mean error |");
    for e in errs {
        print!(" {:.3} |", e / n);
    }
    println!(" | | |\n");
}

// ---------- the copy tests of tests/correspond.rs ----------

/// Largest distance of a pair from the copy's undone partner, over the perimeter.
fn copy_error(ring: &[Point], c: &Correspondence, undo: Affine) -> f64 {
    let per = perimeter(ring);
    c.pairs()
        .map(|(p, q)| p.distance(undo * q) / per)
        .fold(0.0, f64::max)
}

fn copy_table() {
    println!("## Copies (largest pair error / perimeter; the test asks ≤ 0.005)\n");
    println!("| ring | shapes | limbs | gap | tweak | cross | gap or cross | lib |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    let similarity =
        Affine::translate(Vec2::new(40.0, -7.0)) * Affine::rotate(2.2) * Affine::scale(3.5);
    let mut rings: Vec<(String, Vec<Point>, usize, StartSearch)> =
        [(1, 12), (2, 30), (3, 80), (4, 200)]
            .iter()
            .map(|&(seed, n)| {
                (
                    format!("random {n}"),
                    random_ring(n, seed),
                    n / 3,
                    StartSearch::Fast,
                )
            })
            .collect();
    rings.push((
        "random 40 (exhaustive)".into(),
        random_ring(40, 9),
        17,
        StartSearch::Exhaustive,
    ));
    rings.push((
        "figure-01".into(),
        silhouette("figure-01.json"),
        20,
        StartSearch::Fast,
    ));
    rings.push((
        "horse-01".into(),
        silhouette("horse-01.json"),
        101,
        StartSearch::Fast,
    ));
    let mut pass = [0; 7];
    for (name, ring, shift, search) in &rings {
        let copy = transformed_copy(ring, *shift, similarity);
        let cs = correspond(ring, &copy, &shapes_opts(*search)).expect("valid");
        let cl = correspond(ring, &copy, &limbs_opts(*search)).expect("valid");
        let ca = correspond(ring, &copy, &auto_opts(*search)).expect("valid");
        let p = picks(&cs, &cl);
        let chosen = candidates(&cs, &cl, &ca, &p);
        print!("| {name} |");
        for (k, c) in chosen.iter().enumerate() {
            let e = copy_error(ring, c, similarity.inverse());
            if e <= 0.005 {
                pass[k] += 1;
            }
            print!(" {e:.4} |");
        }
        println!();
    }
    print!("| **pass** |");
    for p in pass {
        print!(" {p}/{} |", rings.len());
    }
    println!("\n");
}

// ---------- fast vs exhaustive ----------

fn agreement_table() {
    println!("## Fast vs exhaustive (50 random pairs + 6 real)\n");
    let (random, real) = rings::agreement_set();
    println!("| set | shapes agree | limbs agree | auto agrees (same model, same work) | auto picks limbs (fast) | fast and exhaustive auto pick the same model |");
    println!("|---|---:|---:|---:|---:|---:|");
    for (name, set) in [("random", &random), ("real", &real)] {
        let (mut s, mut l, mut a, mut picks_l, mut same_s) = (0, 0, 0, 0, 0);
        for (x, y) in set.iter() {
            let sf = correspond(x, y, &shapes_opts(StartSearch::Fast)).expect("valid");
            let se = correspond(x, y, &shapes_opts(StartSearch::Exhaustive)).expect("valid");
            let lf = correspond(x, y, &limbs_opts(StartSearch::Fast)).expect("valid");
            let le = correspond(x, y, &limbs_opts(StartSearch::Exhaustive)).expect("valid");
            let af = correspond(x, y, &auto_opts(StartSearch::Fast)).expect("valid");
            let ae = correspond(x, y, &auto_opts(StartSearch::Exhaustive)).expect("valid");
            let same =
                |p: &Correspondence, q: &Correspondence| p.work <= q.work * (1.0 + 1e-9) + 1e-12;
            let is_limbs = |c: &Correspondence, l: &Correspondence, s: &Correspondence| {
                c.a == l.a && c.b == l.b && !(c.a == s.a && c.b == s.b)
            };
            s += same(&sf, &se) as usize;
            l += same(&lf, &le) as usize;
            let (fl, el) = (is_limbs(&af, &lf, &sf), is_limbs(&ae, &le, &se));
            a += (fl == el && same(&af, &ae)) as usize;
            picks_l += fl as usize;
            same_s += (fl == el) as usize;
        }
        let n = set.len();
        println!("| {name} | {s}/{n} | {l}/{n} | {a}/{n} | {picks_l}/{n} | {same_s}/{n} |");
    }
    println!();
}

// ---------- real pairs ----------

fn shared(class: &str, k: usize) -> Option<Vec<Point>> {
    let base = "/work/shared/data/silhouettes";
    let path = if class == "figure" {
        format!("{base}/kimia99/figure/figure-{k:02}.json")
    } else {
        format!("{base}/mpeg7/{class}/{class}-{k:02}.json")
    };
    std::path::Path::new(&path)
        .exists()
        .then(|| silhouette_at(&path))
}

/// Fraction of A's input vertices whose partners in `p` and `q` are within 2% of B's perimeter.
fn overlap(p: &Correspondence, q: &Correspondence, b: &[Point]) -> f64 {
    let n = b.len();
    let mut cum = vec![0.0];
    for k in 0..n {
        cum.push(cum[k] + b[k].distance(b[(k + 1) % n]));
    }
    let per = cum[n];
    let arc = |o: Origin| match o {
        Origin::Vertex(j) => cum[j],
        Origin::OnEdge { from, to, t } => cum[from] + t * b[from].distance(b[to]),
    };
    let partner = |c: &Correspondence| {
        let mut v = vec![f64::NAN; c.origin_a.len()];
        for (oa, ob) in c.origin_a.iter().zip(&c.origin_b) {
            if let Origin::Vertex(i) = *oa {
                if i < v.len() {
                    v[i] = arc(*ob);
                }
            }
        }
        v
    };
    let (u, v) = (partner(p), partner(q));
    let mut hits = 0;
    let mut total = 0;
    for (x, y) in u.iter().zip(&v) {
        if x.is_nan() || y.is_nan() {
            continue;
        }
        total += 1;
        let d = (x - y).rem_euclid(per);
        if d.min(per - d) <= 0.02 * per {
            hits += 1;
        }
    }
    hits as f64 / total.max(1) as f64
}

/// Whether segments `p0p1` and `q0q1` cross properly.
fn cross(p0: Point, p1: Point, q0: Point, q1: Point) -> bool {
    let o = |a: Point, b: Point, c: Point| (b - a).cross(c - a);
    let (d1, d2) = (o(q0, q1, p0), o(q0, q1, p1));
    let (d3, d4) = (o(p0, p1, q0), o(p0, p1, q1));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

fn self_intersects(r: &[Point]) -> bool {
    let n = r.len();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if cross(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]) {
                return true;
            }
        }
    }
    false
}

/// How many of the in-betweens at t = 0.1, …, 0.9 (default blend options) self-intersect.
fn tangled_frames(c: &Correspondence) -> usize {
    let (Ok(a), Ok(b)) = (Ring::new(c.a.clone()), Ring::new(c.b.clone())) else {
        return 99;
    };
    let Ok(blend) = Blend::new(&a, &b, &BlendOptions::default()) else {
        return 99;
    };
    (1..10)
        .filter(|&k| {
            blend
                .at(k as f64 / 10.0)
                .map_or(true, |f| self_intersects(&f.points))
        })
        .count()
}

fn real_table() {
    println!("## Real pairs (fast search)\n");
    println!("| pair | m×n | S-L overlap | gap S / L | tweak S / L | folds S / L | r_S / r_L | tangled frames S / L | lib picks | time S / L / auto (ms) |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut pairs: Vec<(String, Vec<Point>, Vec<Point>)> = Vec::new();
    for k in 1..11 {
        if let (Some(a), Some(b)) = (shared("figure", k), shared("figure", k + 1)) {
            pairs.push((format!("figure {k:02}-{:02}", k + 1), a, b));
        }
    }
    for (x, y) in [(1, 2), (2, 3), (3, 4), (1, 4)] {
        if let (Some(a), Some(b)) = (shared("horse", x), shared("horse", y)) {
            pairs.push((format!("horse {x:02}-{y:02}"), a, b));
        }
    }
    for class in [
        "deer", "camel", "elephant", "lizzard", "octopus", "children",
    ] {
        for (x, y) in [(1, 2), (3, 4)] {
            if let (Some(a), Some(b)) = (shared(class, x), shared(class, y)) {
                pairs.push((format!("{class} {x:02}-{y:02}"), a, b));
            }
        }
    }
    let (mut n_gap, mut n_lib, mut n_cross, mut n_union) = (0, 0, 0, 0);
    let mut tangled = [0; 3];
    let (mut ts, mut tl, mut ta) = (0.0, 0.0, 0.0);
    for (name, a, b) in &pairs {
        let t0 = Instant::now();
        let cs = correspond(a, b, &shapes_opts(StartSearch::Fast)).expect("valid");
        let t1 = Instant::now();
        let cl = correspond(a, b, &limbs_opts(StartSearch::Fast)).expect("valid");
        let t2 = Instant::now();
        let ca = correspond(a, b, &auto_opts(StartSearch::Fast)).expect("valid");
        let t3 = Instant::now();
        let ms = |x: Instant, y: Instant| 1000.0 * (y - x).as_secs_f64();
        ts += ms(t0, t1);
        tl += ms(t1, t2);
        ta += ms(t2, t3);
        let p = picks(&cs, &cl);
        let lib_l = ca.a == cl.a && ca.b == cl.b && ca.a != cs.a;
        n_gap += p.gap as usize;
        n_cross += p.cross as usize;
        n_union += (p.gap || p.cross) as usize;
        n_lib += lib_l as usize;
        let (ts_, tl_) = (tangled_frames(&cs), tangled_frames(&cl));
        tangled[0] += ts_;
        tangled[1] += tl_;
        tangled[2] += if lib_l { tl_ } else { ts_ };
        println!(
            "| {name} | {}×{} | {:.0}% | {:.4} / {:.4} | {:.3} / {:.3} | {} / {} | {:.2} / {:.2} | {} / {} | {} | {:.1} / {:.1} / {:.1} |",
            a.len(),
            b.len(),
            100.0 * overlap(&cs, &cl, b),
            p.s.gap,
            p.l.gap,
            p.s.tweak,
            p.l.tweak,
            p.s.folds,
            p.l.folds,
            p.r_s,
            p.r_l,
            ts_,
            tl_,
            if lib_l { "limbs" } else { "shapes" },
            ms(t0, t1),
            ms(t1, t2),
            ms(t2, t3)
        );
    }
    println!(
        "\n{} pairs; gap picks limbs on {n_gap}, cross on {n_cross}, gap or cross on {n_union}, lib on {n_lib}; total time shapes {ts:.0} ms, limbs {tl:.0} ms, auto {ta:.0} ms; tangled frames (of 9 per pair) shapes {}, limbs {}, auto {}\n",
        pairs.len(),
        tangled[0],
        tangled[1],
        tangled[2]
    );
}
