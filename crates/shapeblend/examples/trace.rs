use shapeblend::articulated::benchmark_cases;
use shapeblend::{Blend, BlendOptions, Closure, Ring};
fn main() {
    for case in benchmark_cases() {
        let a = Ring::new(case.key_a()).unwrap();
        let b = Ring::new(case.key_b()).unwrap();
        let n = a.len();
        let three = vec![(0, n / 2), (n / 3, (2 * n) / 3 + 1), (n - 1, n / 4)];
        for (label, keep_area, pairs) in [
            ("area", true, vec![]),
            ("d1", false, vec![(0, n / 2)]),
            ("d3", false, three.clone()),
            ("area+d1", true, vec![(0, n / 2)]),
            ("area+d3", true, three.clone()),
        ] {
            for bw in [1.0] {
                let blend = Blend::new(
                    &a,
                    &b,
                    &BlendOptions {
                        closure: Closure::Wire,
                        distances: pairs.clone(),
                        keep_area,
                        bend_weight: bw,
                        ..Default::default()
                    },
                )
                .unwrap();
                let mut line = format!("{:<14} {label:<8}", case.name);
                for t in [0.1, 0.3, 0.5, 0.6, 0.9] {
                    match blend.at(t) {
                        Ok(f) => line += &format!(" {:>3}", f.diagnostics.iterations),
                        Err(e) => {
                            line += &format!(
                                " ERR({})",
                                match e {
                                    shapeblend::Error::WireNotConverged {
                                        iterations,
                                        residual,
                                        ..
                                    } => format!("{iterations},{residual:.1e}"),
                                    _ => "sing".into(),
                                }
                            )
                        }
                    }
                }
                println!("{line}");
            }
        }
    }
}
