//! How well the least-work correspondence recovers the known correspondence of articulated
//! limbs, as a Markdown table:
//!
//! `cargo run -p shapeblend --release --example limb_correspondence [OPTION...]`
//!
//! Options: `exhaustive` (start search), `radians` (angle unit), `input` (length unit),
//! `turning` ([`BendMeasure::TurningAngle`]), `no-excess` (`m_b = 0`), `no-fold` (`p_b = 0`),
//! `k_s=X`, `e_b=X`, `pin1` / `pin2` (pin A's vertex 0, and `n/2`, to their true partners),
//! `dump=CASE` (print the pairs of one case), `auto` ([`WorkModel::Auto`]: the other options'
//! constants and their turning-angle-in-radians variant, whichever matching closes best).
//! Without options: the defaults.
//!
//! Key B is shifted by a third of its vertices before matching. "matched" is the fraction of
//! A's vertices matched within one vertex or 2% of the perimeter of their true partner; the
//! errors are the worst over the benchmark times of the largest vertex distance from the true
//! in-between (centroids matched) over the skeleton length, blending the matched rings and the
//! true correspondence (`tests/common/limbs.rs`).

#[path = "../tests/common/limbs.rs"]
mod limbs;

use shapeblend::correspond::{
    AngleUnit, BendMeasure, CorrespondOptions, LengthUnit, StartSearch, WorkModel, WorkParams,
};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |s: &str| args.iter().any(|a| a == s);
    let opts = CorrespondOptions {
        search: if has("exhaustive") {
            StartSearch::Exhaustive
        } else {
            StartSearch::Fast
        },
        work: WorkParams {
            angle_unit: if has("radians") {
                AngleUnit::Radians
            } else {
                AngleUnit::Degrees
            },
            length_unit: if has("input") {
                LengthUnit::Input
            } else {
                LengthUnit::MeanEdge
            },
            m_b: if has("no-excess") { 0.0 } else { 10.0 },
            p_b: if has("no-fold") { 0.0 } else { 1000.0 },
            k_s: args
                .iter()
                .find_map(|a| a.strip_prefix("k_s=")?.parse().ok())
                .unwrap_or(1.0),
            e_b: args
                .iter()
                .find_map(|a| a.strip_prefix("e_b=")?.parse().ok())
                .unwrap_or(2.0),
            bend_measure: if has("turning") {
                BendMeasure::TurningAngle
            } else {
                BendMeasure::LinearBlend
            },
            ..WorkParams::default()
        },
        model: if has("auto") {
            WorkModel::Auto
        } else {
            WorkModel::Given
        },
        ..CorrespondOptions::least_work()
    };
    println!("options: {args:?}\n");
    if let Some(name) = args.iter().find_map(|a| a.strip_prefix("dump=")) {
        dump(name, &opts);
        return;
    }
    println!("| case | vertices | matched | error (matched) | error (true) | work | true work |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let (mut sum, mut count, mut worst) = (0.0, 0, f64::INFINITY);
    for case in limbs::limb_cases() {
        let n = case.key_a().len();
        let pins: Vec<usize> = if has("pin2") {
            vec![0, n / 2]
        } else if has("pin1") {
            vec![0]
        } else {
            vec![]
        };
        match limbs::measure_pinned(&case, &opts, &pins) {
            Some(q) => {
                println!(
                    "| {} | {n} | {:.0}% | {:.3} | {:.3} | {:.1} | {:.1} |",
                    case.name,
                    100.0 * q.matched,
                    q.error,
                    q.true_error,
                    q.work,
                    q.true_work
                );
                sum += q.matched;
                count += 1;
                worst = worst.min(q.matched);
            }
            None => println!("| {} | {n} | no correspondence | | | |", case.name),
        }
    }
    println!(
        "\nmean matched {:.1}%, worst {:.0}%",
        100.0 * sum / count.max(1) as f64,
        100.0 * worst
    );
}

/// Prints, for each matched output pair of `name`, A's input vertex and B's (original) partner.
#[allow(dead_code)]
fn dump(name: &str, opts: &CorrespondOptions) {
    use shapeblend::correspond::Origin;
    let Some(case) = limbs::limb_cases().into_iter().find(|c| c.name == name) else {
        return;
    };
    let a = case.key_a();
    let shift = a.len() / 3;
    let b = limbs::shifted_b(&case, shift);
    let n = b.len();
    if let Ok(c) = shapeblend::correspond::correspond(&a, &b, opts) {
        for (oa, ob) in c.origin_a.iter().zip(&c.origin_b) {
            let f = |o: &Origin| match *o {
                Origin::Vertex(i) => format!("{i}"),
                Origin::OnEdge { from, t, .. } => format!("{from}+{t:.2}"),
            };
            let ob2 = match *ob {
                Origin::Vertex(j) => Origin::Vertex((j + shift) % n),
                Origin::OnEdge { from, to, t } => Origin::OnEdge {
                    from: (from + shift) % n,
                    to: (to + shift) % n,
                    t,
                },
            };
            print!("{}→{}  ", f(oa), f(&ob2));
        }
        println!();
    }
}
