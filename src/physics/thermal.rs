//! One-node thermal model, thesis equation 2.3.9: tau * dT/dt + T - T_amb = R_th * P.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThermalNode {
    /// Thermal resistance to the ambient, K/W.
    pub r_th: f64,
    /// Thermal time constant, s.
    pub tau: f64,
}

impl ThermalNode {
    /// Temperature reached with this power and ambient held forever.
    pub fn steady(&self, ambient: f64, power: f64) -> f64 {
        ambient + self.r_th * power
    }

    /// Exact solution over `h` with power and ambient constant: the node is linear, so any step
    /// length is exact and no internal step is needed.
    pub fn step(&self, temperature: f64, ambient: f64, power: f64, h: f64) -> f64 {
        let target = self.steady(ambient, power);
        target + (temperature - target) * (-h / self.tau).exp()
    }

    /// `step` with the decay e^{-h/tau} kept by `decay` from the last step of the same length:
    /// a car's internal step is the same every time, and the exponential was a tenth of a step's
    /// cost across its three nodes. The same value as `step`, bit for bit.
    #[inline]
    pub fn step_cached(&self, decay: &mut Decay, temperature: f64, ambient: f64, power: f64, h: f64) -> f64 {
        let target = self.steady(ambient, power);
        target + (temperature - target) * decay.of(h, self.tau)
    }

    pub fn check(&self) -> Result<(), String> {
        if !(self.r_th > 0.0 && self.r_th.is_finite()) {
            return Err(format!("thermal resistance {} K/W must be positive", self.r_th));
        }
        if !(self.tau > 0.0 && self.tau.is_finite()) {
            return Err(format!("thermal time constant {} s must be positive", self.tau));
        }
        Ok(())
    }
}

/// e^{-h/tau} for the last (h, tau) asked, h rounded (`numerics::rounded_length`): a cache, not a
/// state (an FMU state does not carry it; the factor is the same computed anew).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Decay {
    h: f64,
    tau: f64,
    factor: f64,
}

impl Decay {
    #[inline]
    pub fn of(&mut self, h: f64, tau: f64) -> f64 {
        let h = crate::numerics::rounded_length(h);
        if h != self.h || tau != self.tau {
            *self = Decay { h, tau, factor: (-h / tau).exp() };
        }
        self.factor
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_decay_is_kept_across_a_hosts_equal_steps_and_taken_anew_for_another_length() {
        // 20 ms steps as differences of growing times: equal to their last bits only
        let (t0, t1, t2) = (1000.04f64, 1000.06f64, 1000.08f64);
        let (h1, h2) = (t1 - t0, t2 - t1);
        assert_ne!(h1, h2);
        // a time constant short enough that the two lengths' own factors differ
        let tau = 0.002;
        assert_ne!((-h1 / tau).exp(), (-h2 / tau).exp());
        let mut d = Decay::default();
        let f = d.of(h1, tau);
        assert_eq!(d.of(h2, tau), f);
        assert!((f / (-h2 / tau).exp() - 1.0).abs() < 1e-9);
        // and the same factor computed anew, as after a restored state
        assert_eq!(Decay::default().of(h2, tau), f);
        assert_ne!(d.of(0.021, tau), f);
        assert_ne!(d.of(0.021, 1400.0), d.of(0.021, tau));
    }

    #[test]
    fn step_matches_closed_form_for_any_split() {
        let n = ThermalNode { r_th: 0.0352, tau: 1500.0 };
        let (t0, amb, p) = (293.15, 293.15, 3125.0);
        let one = n.step(t0, amb, p, 3000.0);
        let mut many = t0;
        for _ in 0..3000 {
            many = n.step(many, amb, p, 1.0);
        }
        let exact = amb + n.r_th * p * (1.0 - (-3000.0f64 / n.tau).exp());
        assert!((one - exact).abs() < 1e-9 && (many - exact).abs() < 1e-9, "{one} {many} {exact}");
        // the cached decay gives step's value, bit for bit, and follows a change of h or tau
        let (mut decay, mut cached, mut plain) = (Decay::default(), t0, t0);
        // h alone changes at 40, tau alone at 70
        for k in 0..100 {
            let h = if k < 40 { 1.0 } else { 0.5 };
            let node = if k < 70 { n } else { ThermalNode { tau: 900.0, ..n } };
            cached = node.step_cached(&mut decay, cached, amb, p, h);
            plain = node.step(plain, amb, p, h);
            assert_eq!(cached.to_bits(), plain.to_bits());
        }
    }

    #[test]
    fn a_node_needs_a_positive_finite_resistance_and_time_constant() {
        let n = ThermalNode { r_th: 0.0352, tau: 1500.0 };
        assert!(n.check().is_ok());
        for bad in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            let e = ThermalNode { r_th: bad, ..n }.check().unwrap_err();
            assert!(e.contains(&format!("thermal resistance {bad} K/W")), "{e}");
            let e = ThermalNode { tau: bad, ..n }.check().unwrap_err();
            assert!(e.contains(&format!("thermal time constant {bad} s")), "{e}");
        }
    }
}
