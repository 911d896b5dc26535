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

#[cfg(test)]
mod tests {
    use super::*;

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
    }
}
