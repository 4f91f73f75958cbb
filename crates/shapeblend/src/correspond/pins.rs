//! Pins: user-given vertex pairs that the correspondence must honour.
//!
//! A pin `I:J` sends input vertex `I` of the first key to input vertex `J` of the second. Pins
//! in the same cyclic order around both keys split the two closed rings into as many open pieces
//! (from one pin to the next), each matched independently by the open programme; the pinned
//! vertices become matches and so vertices of both compatible rings. Pins out of order would make
//! the correspondence fold over itself and are refused.

use super::error::{CorrespondError, Key};

/// A pin in input indices and in working indices (after reversal and simplification).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Pin {
    /// As the user gave it.
    pub(crate) input: (usize, usize),
    /// Vertex of the working ring of A.
    pub(crate) a: usize,
    /// Vertex of the working ring of B.
    pub(crate) b: usize,
}

/// Checks that every pin names existing vertices (`m`, `n`: input vertex counts).
pub(crate) fn check_range(
    pins: &[(usize, usize)],
    m: usize,
    n: usize,
) -> Result<(), CorrespondError> {
    for &pin in pins {
        if pin.0 >= m {
            return Err(CorrespondError::PinOutOfRange {
                pin,
                key: Key::First,
                count: m,
            });
        }
        if pin.1 >= n {
            return Err(CorrespondError::PinOutOfRange {
                pin,
                key: Key::Second,
                count: n,
            });
        }
    }
    Ok(())
}

/// Sorts the pins around A (from its working vertex 0), drops exact repeats, and checks that they
/// name distinct vertices in the same cyclic order around B (`n`: working vertex count of B).
pub(crate) fn order(
    mut pins: Vec<Pin>,
    n: usize,
    reversed: bool,
) -> Result<Vec<Pin>, CorrespondError> {
    pins.sort_by_key(|p| (p.a, p.b));
    pins.dedup();
    for w in pins.windows(2) {
        if w[0].a == w[1].a {
            return Err(CorrespondError::PinsShareVertex {
                first: w[0].input,
                second: w[1].input,
                key: Key::First,
                vertex: w[0].input.0,
            });
        }
    }
    for (x, p) in pins.iter().enumerate() {
        if let Some(q) = pins[x + 1..].iter().find(|q| q.b == p.b) {
            return Err(CorrespondError::PinsShareVertex {
                first: p.input,
                second: q.input,
                key: Key::Second,
                vertex: p.input.1,
            });
        }
    }
    if let Some(first) = pins.first() {
        let base = first.b;
        let along = |p: &Pin| (p.b + n - base) % n;
        for w in pins.windows(2) {
            if along(&w[1]) <= along(&w[0]) {
                return Err(CorrespondError::PinsOutOfOrder {
                    first: w[0].input,
                    second: w[1].input,
                    reversed,
                });
            }
        }
    }
    Ok(pins)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pin(a: usize, b: usize) -> Pin {
        Pin {
            input: (a, b),
            a,
            b,
        }
    }

    #[test]
    fn cyclic_order_is_accepted_across_the_seam() {
        let ordered = order(vec![pin(5, 1), pin(1, 7), pin(3, 9)], 10, false);
        assert_eq!(ordered, Ok(vec![pin(1, 7), pin(3, 9), pin(5, 1)]));
    }

    #[test]
    fn crossing_pins_are_refused() {
        // Around B from 7: 7, 4, 2 is 0, 7, 5 steps along — 2 comes back before 4.
        let err = order(vec![pin(1, 7), pin(3, 4), pin(5, 2)], 10, false).unwrap_err();
        assert_eq!(
            err.to_string(),
            "pins 3:4 and 5:2 are not in the same cyclic order around both keys"
        );
        // 7, 2, 4 is 0, 5, 7 steps along: in order across B's seam.
        assert!(order(vec![pin(1, 7), pin(3, 2), pin(5, 4)], 10, false).is_ok());
        let err = order(vec![pin(0, 0), pin(2, 5), pin(4, 3)], 10, true).unwrap_err();
        assert!(matches!(
            err,
            CorrespondError::PinsOutOfOrder {
                first: (2, 5),
                second: (4, 3),
                reversed: true
            }
        ));
    }

    #[test]
    fn shared_vertices_are_refused() {
        let err = order(vec![pin(1, 2), pin(1, 3)], 10, false).unwrap_err();
        assert!(matches!(
            err,
            CorrespondError::PinsShareVertex {
                key: Key::First,
                vertex: 1,
                ..
            }
        ));
        let err = order(vec![pin(1, 2), pin(4, 2)], 10, false).unwrap_err();
        assert!(matches!(
            err,
            CorrespondError::PinsShareVertex {
                key: Key::Second,
                vertex: 2,
                ..
            }
        ));
    }

    #[test]
    fn out_of_range_names_the_key() {
        let err = check_range(&[(3, 7)], 10, 5).unwrap_err();
        assert_eq!(
            err.to_string(),
            "pin 3:7 is out of range (the second key has 5 vertices)"
        );
    }
}
