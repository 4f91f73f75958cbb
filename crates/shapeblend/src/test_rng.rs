//! A small deterministic generator for the unit tests (a 64-bit LCG, top 53 bits), so that
//! they need no crate and every test draws the same numbers on every machine.

/// The generator's state; [`Lcg::next`] gives the next number in [0, 1).
pub(crate) struct Lcg(pub(crate) u64);

impl Lcg {
    /// The next number in [0, 1).
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The numbers of [`Lcg`] from `seed`, as a closure.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut lcg = Lcg(seed);
    move || lcg.next()
}
