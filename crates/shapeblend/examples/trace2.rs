use shapeblend::articulated::benchmark_cases;
use shapeblend::{Blend, BlendOptions, Closure, Ring};
fn main() {
    let name = std::env::args().nth(1).unwrap();
    let t: f64 = std::env::args().nth(2).unwrap().parse().unwrap();
    let case = benchmark_cases()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap();
    let a = Ring::new(case.key_a()).unwrap();
    let b = Ring::new(case.key_b()).unwrap();
    let n = a.len();
    let dist = std::env::args().nth(3).is_some();
    let pairs = if dist {
        vec![(0, n / 2), (n / 3, (2 * n) / 3 + 1), (n - 1, n / 4)]
    } else {
        vec![]
    };
    let blend = Blend::new(
        &a,
        &b,
        &BlendOptions {
            closure: Closure::Wire,
            keep_area: true,
            distances: pairs,
            ..Default::default()
        },
    )
    .unwrap();
    println!("{:?}", blend.at(t).map(|f| f.diagnostics));
}
