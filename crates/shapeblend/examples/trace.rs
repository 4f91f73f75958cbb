use shapeblend::articulated::benchmark_cases;
use shapeblend::{Blend, BlendOptions, Closure, Ring};
fn main() {
    let name = std::env::args().nth(1).unwrap_or("stretch3-a".into());
    let case = benchmark_cases()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap();
    let a = Ring::new(case.key_a()).unwrap();
    let b = Ring::new(case.key_b()).unwrap();
    let blend = Blend::new(
        &a,
        &b,
        &BlendOptions {
            closure: Closure::Wire,
            ..Default::default()
        },
    )
    .unwrap();
    let f = blend.at(0.5).unwrap();
    println!("{:?}", f.diagnostics);
}
