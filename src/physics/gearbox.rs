//! The gearbox and final drive of the hybrid (thesis section 3.2): a ratio per engaged gear and
//! an efficiency, constant per gear. Power flows either way: driving, the wheels get eta of what
//! enters; braking (the wheels drive the crankshaft), the crankshaft gets eta of what the wheels give.

use serde::{Deserialize, Serialize};

pub const MAX_GEARS: usize = 5;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gearbox {
    /// Gearbox ratios, input over output speed, first gear first.
    pub ratios: [f64; MAX_GEARS],
    /// How many of them the gearbox has.
    pub gears: i32,
    pub final_drive: f64,
    pub efficiency: [f64; MAX_GEARS],
}

impl Gearbox {
    /// ADVISOR's TX_5SPD_SI (a '92 Saturn 1.9 l manual): 3.25, 1.81, 1.21, 0.86, 0.64, final 4.06.
    /// The efficiency is this project's assumption (the thesis gives none): 0.95 in every gear.
    pub const ADVISOR_5SPD_SI: Gearbox = Gearbox {
        ratios: [3.25, 1.81, 1.21, 0.86, 0.64],
        gears: 5,
        final_drive: 4.06,
        efficiency: [0.95; MAX_GEARS],
    };

    /// tau_gear tau_final of the engaged gear (1-based): crankshaft over wheel speed.
    #[inline]
    pub fn ratio(&self, gear: i32) -> f64 {
        self.ratios[(gear.clamp(1, self.gears) - 1) as usize] * self.final_drive
    }

    #[inline]
    pub fn efficiency(&self, gear: i32) -> f64 {
        self.efficiency[(gear.clamp(1, self.gears) - 1) as usize]
    }

    /// The efficiency in the direction the torque `t_in` at the input sends power (the input
    /// turning forwards): eta driving, 1 / eta braking, so that the output power is the input
    /// power times the factor and the loss, the input power times (1 - factor), is never negative.
    #[inline]
    pub fn factor(&self, gear: i32, t_in: f64) -> f64 {
        let eta = self.efficiency(gear);
        if t_in >= 0.0 {
            eta
        } else {
            1.0 / eta
        }
    }

    pub fn check(&self) -> Result<(), String> {
        if !(1..=MAX_GEARS as i32).contains(&self.gears) {
            return Err(format!("gearbox.gears = {} must be 1 to {MAX_GEARS}", self.gears));
        }
        let n = self.gears as usize;
        for k in 0..n {
            if !(self.ratios[k] > 0.0) {
                return Err(format!("gearbox.ratio{} = {} must be positive", k + 1, self.ratios[k]));
            }
            if k > 0 && self.ratios[k] >= self.ratios[k - 1] {
                return Err(format!(
                    "gearbox.ratio{} = {} must be below gearbox.ratio{} = {}: gears go from low to high",
                    k + 1,
                    self.ratios[k],
                    k,
                    self.ratios[k - 1]
                ));
            }
            if !(self.efficiency[k] > 0.0 && self.efficiency[k] <= 1.0) {
                return Err(format!(
                    "gearbox.efficiency{} = {} must be in (0, 1]",
                    k + 1,
                    self.efficiency[k]
                ));
            }
        }
        if !(self.final_drive > 0.0) {
            return Err(format!("gearbox.finalDrive = {} must be positive", self.final_drive));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_efficiencies_and_checks() {
        let g = Gearbox::ADVISOR_5SPD_SI;
        g.check().unwrap();
        assert!((g.ratio(1) - 13.195).abs() < 1e-12 && (g.ratio(5) - 2.5984).abs() < 1e-12);
        // out-of-range gears read as the nearest gear
        assert_eq!(g.ratio(0), g.ratio(1));
        assert_eq!(g.ratio(9), g.ratio(5));
        assert_eq!(g.factor(1, 10.0), 0.95);
        assert_eq!(g.factor(1, -10.0), 1.0 / 0.95);
        let mut bad = g;
        bad.ratios[2] = 2.0;
        assert!(bad.check().unwrap_err().contains("gearbox.ratio3"));
        let mut bad = g;
        bad.gears = 0;
        assert!(bad.check().is_err());
    }
}
