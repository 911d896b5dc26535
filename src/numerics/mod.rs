//! Numerical building blocks shared by the physics: lookup tables with checked CSV reading, and
//! exact solutions of two-state linear systems.

pub mod linear2;
pub mod table;

/// Whether two step lengths are one length for a cache of what depends on it (a decay factor,
/// the current loop's exponentials): equal to 1e-9 of their size. A host's steps of one length
/// reach a model as differences of times that grow (t1 - t0), which differ by ulps of the time
/// from step to step (at t = 1000 s, 20 ms steps by 6e-12 of their length), so a cache keyed on
/// the exact length misses at every step. A factor e^{-h/tau} kept for a length 1e-9 off is off
/// by 1e-9 h / tau of itself: 1e-14 for a thermal node, and for the current loop (h / tau near
/// 12 at 20 ms) 1e-8 of a transient that has decayed to e^-12 by the step's end.
#[inline]
pub fn same_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs()
}
