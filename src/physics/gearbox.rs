//! The gearbox and final drive of the hybrid (thesis section 3.2): a ratio per engaged gear and
//! an efficiency, constant per gear. Power flows either way: driving, the wheels get eta of what
//! enters; braking (the wheels drive the crankshaft), the crankshaft gets eta of what the wheels give.

use crate::numerics::table::{Csv, Table3};
use serde::{Deserialize, Serialize};
use std::path::Path;

pub const MAX_GEARS: usize = 5;

/// The gearbox's efficiency per gear over (temperature, input torque, input speed), trilinear
/// between the points of a CSV (thesis Figure 3.2.5), clamped at its edges; the torque is taken
/// by its magnitude, the same efficiency serving either direction of the power.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EfficiencyMaps {
    pub gears: Vec<Table3>,
}

impl EfficiencyMaps {
    pub const HEADER: [&'static str; 5] = ["gear", "temperature_K", "torque_Nm", "speed_rad_s", "efficiency"];

    pub fn read(path: &Path) -> Result<EfficiencyMaps, String> {
        Self::from_csv(&Csv::read(path)?)
    }

    /// One row per grid point: gear (1, 2, ...), temperature, input torque, input speed,
    /// efficiency; each gear a full grid. Errors name the file and the line.
    pub fn from_csv(csv: &Csv) -> Result<EfficiencyMaps, String> {
        if csv.header != Self::HEADER {
            return Err(format!("{}: the header must be {}", csv.path, Self::HEADER.join(",")));
        }
        let mut gears = Vec::new();
        for g in 1.. {
            let rows: Vec<&(usize, Vec<f64>)> = csv.rows.iter().filter(|(_, r)| r[0] == g as f64).collect();
            if rows.is_empty() {
                break;
            }
            let axis = |k: usize| {
                let mut a: Vec<f64> = rows.iter().map(|(_, r)| r[k]).collect();
                a.sort_by(f64::total_cmp);
                a.dedup();
                a
            };
            let (x, y, z) = (axis(1), axis(2), axis(3));
            let mut v = vec![f64::NAN; x.len() * y.len() * z.len()];
            for (line, r) in &rows {
                if !(r[4] > 0.0 && r[4] <= 1.0) {
                    return Err(format!("{}, line {line}: efficiency {} must be in (0, 1]", csv.path, r[4]));
                }
                let at = |a: &[f64], u: f64| a.iter().position(|b| *b == u).expect("on its own axis");
                let cell = (at(&x, r[1]) * y.len() + at(&y, r[2])) * z.len() + at(&z, r[3]);
                if !v[cell].is_nan() {
                    return Err(format!("{}, line {line}: gear {g} has this point twice", csv.path));
                }
                v[cell] = r[4];
            }
            if v.iter().any(|e| e.is_nan()) {
                return Err(format!(
                    "{}: gear {g} is not a full grid of {} temperatures x {} torques x {} speeds",
                    csv.path,
                    x.len(),
                    y.len(),
                    z.len()
                ));
            }
            gears.push(Table3::new(x, y, z, v).map_err(|e| format!("{}: gear {g}: {e}", csv.path))?);
        }
        if let Some((line, r)) =
            csv.rows.iter().find(|(_, r)| r[0].fract() != 0.0 || r[0] < 1.0 || r[0] as usize > gears.len())
        {
            return Err(format!(
                "{}, line {line}: gear {} is not one of 1 to {} in order",
                csv.path,
                r[0],
                gears.len()
            ));
        }
        Ok(EfficiencyMaps { gears })
    }

    /// The efficiency of `gear` at temperature `theta`, input torque `t` and input speed `w`.
    #[inline]
    pub fn efficiency(&self, gear: i32, theta: f64, t: f64, w: f64) -> f64 {
        let g = (gear.max(1) as usize).min(self.gears.len()) - 1;
        self.gears[g].eval(theta, t.abs(), w.abs())
    }
}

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

    /// Two gears on a full 2 x 2 x 2 grid, linear in every axis.
    fn grid_text() -> String {
        let mut text = String::from("gear,temperature_K,torque_Nm,speed_rad_s,efficiency\n");
        for g in 1..=2 {
            for (th, t, w) in [
                (293.0, 10.0, 100.0),
                (293.0, 10.0, 300.0),
                (293.0, 50.0, 100.0),
                (293.0, 50.0, 300.0),
                (353.0, 10.0, 100.0),
                (353.0, 10.0, 300.0),
                (353.0, 50.0, 100.0),
                (353.0, 50.0, 300.0),
            ] {
                let eta = 0.9 + 0.01 * g as f64 + 0.0005 * (th - 293.0) + 0.0004 * t - 0.0001 * w;
                text += &format!("{g},{th},{t},{w},{eta}\n");
            }
        }
        text
    }

    #[test]
    fn efficiency_maps_read_per_gear_and_refuse_holes() {
        let dir = crate::test_support::ScratchDir::new("gearbox_maps");
        let text = grid_text();
        let m = EfficiencyMaps::read(&dir.file("ok.csv", &text)).unwrap();
        assert_eq!(m.gears.len(), 2);
        let exact = 0.9 + 0.02 + 0.0005 * 30.0 + 0.0004 * 30.0 - 0.0001 * 200.0;
        assert!((m.efficiency(2, 323.0, -30.0, 200.0) - exact).abs() < 1e-12);
        let holed: String =
            text.lines().filter(|l| !l.starts_with("2,353,50,300")).map(|l| format!("{l}\n")).collect();
        assert!(EfficiencyMaps::read(&dir.file("holed.csv", &holed))
            .unwrap_err()
            .contains("gear 2 is not a full grid"));
    }

    #[test]
    fn efficiency_maps_refuse_efficiencies_outside_0_1_and_stray_gears() {
        let text = grid_text();
        let parse = |t: &str| EfficiencyMaps::from_csv(&Csv::parse(t, "g.csv").unwrap());
        // the first data row is line 2: gear 1 at 293 K, 10 N m, 100 rad/s
        let first = text.lines().nth(1).unwrap().to_string();
        let with = |row: &str| text.replacen(&first, row, 1);
        assert!(parse(&with("1,293,10,100,1")).is_ok(), "a lossless point is a point");
        for eta in ["1.5", "0", "-0.2"] {
            let e = parse(&with(&format!("1,293,10,100,{eta}"))).unwrap_err();
            assert!(e.contains(&format!("line 2: efficiency {eta} must be in (0, 1]")), "{e}");
        }
        // a gear that is not a whole number from 1, or beyond the gears found in order
        for gear in ["1.5", "0", "4"] {
            let e = parse(&format!("{text}{gear},293,10,100,0.9\n")).unwrap_err();
            assert!(e.contains(&format!("line 18: gear {gear} is not one of 1 to 2")), "{e}");
        }
    }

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
        // zero is not positive: a top gear of ratio 0 is below the fourth but still refused
        let mut bad = g;
        bad.ratios[4] = 0.0;
        assert!(bad.check().unwrap_err().contains("gearbox.ratio5 = 0 must be positive"));
        let mut bad = g;
        bad.efficiency[1] = 0.0;
        assert!(bad.check().unwrap_err().contains("gearbox.efficiency2 = 0 must be in (0, 1]"));
        let mut bad = g;
        bad.final_drive = 0.0;
        assert!(bad.check().unwrap_err().contains("gearbox.finalDrive = 0 must be positive"));
    }
}
