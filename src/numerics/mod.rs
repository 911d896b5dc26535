//! Numerical building blocks shared by the physics: lookup tables with checked CSV reading,
//! exact solutions of two-state linear systems, and the pieces a car cuts a host's step into.

pub mod linear2;
pub mod pieces;
pub mod table;

/// The last value of a function of one number, kept by the one who asks (a model's instance):
/// the same argument again costs a comparison and gives the function's own bits, so results do
/// not change, and a copy (or a state restored without it) is as good as a new one. NaN at first,
/// which equals nothing. (-0.0 equals 0.0: for a function that tells them apart, key otherwise.)
#[derive(Clone, Debug)]
pub struct Last(std::cell::Cell<(f64, f64)>);

impl Default for Last {
    fn default() -> Self {
        Last(std::cell::Cell::new((f64::NAN, f64::NAN)))
    }
}

impl Last {
    /// `f(x)`; `f` must be the function the earlier calls asked (`forget` when it changes).
    #[inline]
    pub fn get(&self, x: f64, f: impl FnOnce(f64) -> f64) -> f64 {
        let (at, value) = self.0.get();
        if at == x {
            return value;
        }
        let value = f(x);
        self.0.set((x, value));
        value
    }

    pub fn forget(&self) {
        self.0.set((f64::NAN, f64::NAN));
    }
}

/// A step length rounded to 32 significant bits (2.3e-10 of itself), the length the caches of
/// what depends on it (a decay factor, the current loop's exponentials) compute with. A host's
/// steps of one length reach a model as differences of growing times (t1 - t0), which differ by
/// ulps of the time from step to step (at t = 1000 s, 20 ms steps by 6e-12 of their length): a
/// cache keyed on the exact length misses at every step, while the rounded lengths are equal
/// (but where the ulps straddle a rounding boundary). The value is a function of the rounded
/// length alone, cached or not, so a model restored from a serialized state without its caches
/// steps to the same bits. A factor e^{-h/tau} of a length 2.3e-10 off is off by 2.3e-10 h / tau
/// of itself: 1e-15 for a thermal node, and for the current loop (h / tau near 12 at 20 ms)
/// 3e-9 of a transient that has decayed to e^-12 by the step's end.
#[inline]
pub fn rounded_length(h: f64) -> f64 {
    // round half up on the magnitude's bits (a carry moves into the exponent, as it should); 0
    // stays 0, and a step is finite
    const LOW: u64 = 20;
    f64::from_bits((h.to_bits() + (1 << (LOW - 1))) & !((1 << LOW) - 1))
}

#[cfg(test)]
mod tests {
    use super::rounded_length;

    #[test]
    fn a_hosts_equal_steps_round_to_one_length_within_its_resolution() {
        let (h1, h2) = (1000.06f64 - 1000.04, 1000.08f64 - 1000.06);
        assert_ne!(h1, h2);
        assert_eq!(rounded_length(h1), rounded_length(h2));
        for h in [0.02, 1e-3, 0.1, 1.0, 3.7e-5] {
            assert!((rounded_length(h) / h - 1.0).abs() <= 2f64.powi(-32), "{h}");
        }
        assert_ne!(rounded_length(0.02), rounded_length(0.020001));
        assert_eq!(rounded_length(0.0), 0.0);
    }
}
