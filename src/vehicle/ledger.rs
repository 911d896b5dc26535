//! Energy accounting: every flow of a car is an `Account`, its power over the last internal step
//! paired with its energy so far (as FASTSim pairs each `pwr_*` with an `energy_*`), and one
//! balance check over named terms says how well the books close.

use serde::{Deserialize, Serialize};

/// One flow of energy: the mean power of the last internal step and the energy since the start.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Account {
    pub power: f64,
    pub energy: f64,
}

impl Account {
    /// A power held over dt.
    #[inline]
    pub fn book_power(&mut self, power: f64, dt: f64) {
        self.power = power;
        self.energy += power * dt;
    }
    /// An energy that flowed during dt (from an exact integral, such as a motor's).
    #[inline]
    pub fn book_energy(&mut self, energy: f64, dt: f64) {
        self.power = energy / dt;
        self.energy += energy;
    }
}

/// The most terms a balance holds.
pub const MAX_TERMS: usize = 16;

/// The terms of an energy balance: what came in, what went out or was dissipated, and what is
/// stored at the end (kinetic, potential, magnetic). Each named, so a failed check says which.
/// Held inline, not on the heap: a car computes its balance residual as an output at every step,
/// and the C API's hot calls must not allocate.
#[derive(Debug, Default)]
pub struct Balance {
    terms: [(&'static str, f64); MAX_TERMS],
    len: usize,
}

// The terms are written in place (`&mut self`): a balance moved by value through each term
// copied its whole array every time, most of what a car's outputs cost.
impl Balance {
    fn push(&mut self, name: &'static str, energy: f64) -> &mut Self {
        assert!(self.len < MAX_TERMS, "a balance holds at most {MAX_TERMS} terms");
        self.terms[self.len] = (name, energy);
        self.len += 1;
        self
    }
    pub fn supplied(&mut self, name: &'static str, energy: f64) -> &mut Self {
        self.push(name, energy)
    }
    pub fn spent(&mut self, name: &'static str, energy: f64) -> &mut Self {
        self.push(name, -energy)
    }
    pub fn terms(&self) -> &[(&'static str, f64)] {
        &self.terms[..self.len]
    }
    /// Supplied minus spent and stored, J: zero for books that close.
    pub fn residual(&self) -> f64 {
        self.terms().iter().map(|t| t.1).sum()
    }
    /// The residual relative to the largest term.
    pub fn relative_residual(&self) -> f64 {
        let scale = self.terms().iter().map(|t| t.1.abs()).fold(0.0, f64::max);
        if scale > 0.0 {
            self.residual() / scale
        } else {
            0.0
        }
    }
}

impl std::fmt::Display for Balance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (name, e) in self.terms() {
            write!(f, "{name} {:+.1} Wh, ", e / 3600.0)?;
        }
        write!(f, "residual {:.3e} J ({:.2e} of the largest term)", self.residual(), self.relative_residual())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accounts_pair_power_and_energy_and_the_balance_names_its_terms() {
        let mut a = Account::default();
        a.book_power(100.0, 0.5);
        a.book_energy(30.0, 0.5);
        assert_eq!((a.power, a.energy), (60.0, 80.0));
        let mut b = Balance::default();
        b.supplied("in", 80.0).spent("heat", 50.0).spent("kinetic", 29.0);
        assert_eq!(b.residual(), 1.0);
        assert_eq!(b.relative_residual(), 1.0 / 80.0);
        assert!(b.to_string().contains("heat -0.0 Wh"), "{b}");
    }
}
