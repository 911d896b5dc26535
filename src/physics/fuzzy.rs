//! The fuzzy-logic limits of thesis section 3.6.2.1 (Figures 3.6.3 and 3.6.8): membership
//! functions between 0 and 1 that multiply a machine's nominal torque, 1 where no limit is near,
//! 0 where the limit is reached, linear across the band between.

use serde::{Deserialize, Serialize};

/// A membership function that is 1 at and beyond `one`, 0 at and beyond `zero`, linear between;
/// either may be the larger, so one type serves a lower limit (SOC when driving) and an upper one
/// (SOC when braking, temperatures).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    pub one: f64,
    pub zero: f64,
}

impl Ramp {
    pub const fn new(one: f64, zero: f64) -> Ramp {
        Ramp { one, zero }
    }

    #[inline]
    pub fn at(&self, x: f64) -> f64 {
        let s = (x - self.one) / (self.zero - self.one);
        (1.0 - s).clamp(0.0, 1.0)
    }

    pub fn check(&self, what: &str) -> Result<(), String> {
        if self.one.is_finite() && self.zero.is_finite() && self.one != self.zero {
            Ok(())
        } else {
            Err(format!("{what}: the band from {} to {} is empty", self.one, self.zero))
        }
    }
}

/// The four limits of Figure 3.6.3 on the electric machine of a hybrid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MachineLimits {
    /// (a): on the driving torque, falling as the battery empties (60 % to 50 %).
    pub soc_drive: Ramp,
    /// (b): on the braking torque, falling as the battery fills (80 % to 90 %).
    pub soc_brake: Ramp,
    /// (c): on both, falling as the machine heats (110 degC to 130 degC).
    pub machine_temperature: Ramp,
    /// (d): on both, falling as the battery heats (50 degC to 60 degC).
    pub battery_temperature: Ramp,
}

/// The factors on the driving and on the braking torque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Factors {
    pub drive: f64,
    pub brake: f64,
}

impl MachineLimits {
    pub const THESIS: MachineLimits = MachineLimits {
        soc_drive: Ramp::new(0.60, 0.50),
        soc_brake: Ramp::new(0.80, 0.90),
        machine_temperature: Ramp::new(273.15 + 110.0, 273.15 + 130.0),
        battery_temperature: Ramp::new(273.15 + 50.0, 273.15 + 60.0),
    };

    #[inline]
    pub fn factors(&self, soc: f64, machine_temperature: f64, battery_temperature: f64) -> Factors {
        let both = self.machine_temperature.at(machine_temperature)
            * self.battery_temperature.at(battery_temperature);
        Factors { drive: self.soc_drive.at(soc) * both, brake: self.soc_brake.at(soc) * both }
    }

    pub fn check(&self) -> Result<(), String> {
        self.soc_drive.check("limits.socDrive")?;
        self.soc_brake.check("limits.socBrake")?;
        self.machine_temperature.check("limits.machineTemperature")?;
        self.battery_temperature.check("limits.batteryTemperature")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramps_fall_linearly_across_their_band_either_way() {
        let low = Ramp::new(0.6, 0.5);
        assert_eq!((low.at(0.7), low.at(0.6), low.at(0.5), low.at(0.4)), (1.0, 1.0, 0.0, 0.0));
        assert!((low.at(0.575) - 0.75).abs() < 1e-12);
        let high = Ramp::new(0.8, 0.9);
        assert_eq!((high.at(0.7), high.at(0.9), high.at(0.95)), (1.0, 0.0, 0.0));
        assert!((high.at(0.825) - 0.75).abs() < 1e-12);
        assert!(Ramp::new(1.0, 1.0).check("x").is_err());
    }

    #[test]
    fn the_thesis_limits_multiply() {
        let l = MachineLimits::THESIS;
        let c = 273.15;
        assert_eq!(l.factors(0.7, c + 20.0, c + 20.0), Factors { drive: 1.0, brake: 1.0 });
        // a full battery: no braking, full driving
        assert_eq!(l.factors(0.9, c + 20.0, c + 20.0), Factors { drive: 1.0, brake: 0.0 });
        // a hot machine halfway through its band halves both, a warm battery halves again
        let f = l.factors(0.7, c + 120.0, c + 55.0);
        assert!((f.drive - 0.25).abs() < 1e-12 && (f.brake - 0.25).abs() < 1e-12, "{f:?}");
        assert_eq!(l.factors(0.55, c + 131.0, c + 20.0), Factors { drive: 0.0, brake: 0.0 });
    }

    #[test]
    fn limits_with_an_empty_band_are_refused_by_name() {
        assert!(MachineLimits::THESIS.check().is_ok());
        let empty = Ramp::new(0.5, 0.5);
        let mut each = [MachineLimits::THESIS; 4];
        each[0].soc_drive = empty;
        each[1].soc_brake = empty;
        each[2].machine_temperature = empty;
        each[3].battery_temperature = Ramp::new(f64::NAN, 300.0);
        let names = ["socDrive", "socBrake", "machineTemperature", "batteryTemperature"];
        for (limits, name) in each.iter().zip(names) {
            let e = limits.check().unwrap_err();
            assert!(e.contains(&format!("limits.{name}")), "{e}");
        }
    }
}
