//! The map-based motor of thesis section 3.5: steady-state maximum driving and braking torque
//! against speed, and an efficiency map over torque and speed (bilinear, clamped at the edges).
//! Data are for forward rotation; reverse rotation mirrors them, (T, -w) behaving as (-T, w).
//!
//! Files (CSV, '#' comments allowed):
//!   torque curves: header `speed_rad_s,max_torque_Nm,min_torque_Nm`, speeds increasing from 0;
//!   efficiency:    header `torque_Nm\speed_rad_s,w1,w2,...`, then one row per torque (increasing):
//!                  the torque and the efficiency (0..1) at each speed.

use crate::numerics::table::{Csv, Table1, Table2};
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorMap {
    pub max_torque: Table1,
    pub min_torque: Table1,
    /// Efficiency over (torque, speed).
    pub efficiency: Table2,
}

impl MotorMap {
    pub fn read(torque_file: &Path, efficiency_file: &Path) -> Result<MotorMap, String> {
        Self::from_csv(&Csv::read(torque_file)?, &Csv::read(efficiency_file)?)
    }

    /// The map from the two tables already read (what `read` checks, for any source of the text).
    pub fn from_csv(curves: &Csv, efficiency: &Csv) -> Result<MotorMap, String> {
        if curves.header.len() != 3 {
            return Err(format!(
                "{}: expected 3 columns (speed, max torque, min torque), found {}",
                curves.path,
                curves.header.len()
            ));
        }
        curves.increasing(0)?;
        if curves.rows[0].1[0] != 0.0 {
            return Err(format!(
                "{}, line {}: the speed axis must start at 0 rad/s",
                curves.path, curves.rows[0].0
            ));
        }
        for (line, r) in &curves.rows {
            if r[1] < 0.0 || r[2] > 0.0 {
                return Err(format!(
                    "{}, line {line}: max torque must be >= 0 and min torque <= 0",
                    curves.path
                ));
            }
        }
        let eff = efficiency;
        let speeds: Result<Vec<f64>, String> = eff.header[1..]
            .iter()
            .enumerate()
            .map(|(k, s)| {
                s.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| format!("{}: header field {} '{s}' is not a speed", eff.path, k + 2))
            })
            .collect();
        let speeds = speeds?;
        eff.increasing(0)?;
        for (line, r) in &eff.rows {
            if let Some(k) = r[1..].iter().position(|e| !(0.0..=1.0).contains(e)) {
                return Err(format!("{}, line {line}: efficiency {} is outside 0..1", eff.path, r[k + 1]));
            }
        }
        let torques = eff.column(0);
        let grid = eff.rows.iter().map(|(_, r)| r[1..].to_vec()).collect();
        let at = |e: String| format!("{}: {e}", eff.path);
        Ok(MotorMap {
            max_torque: Table1::new(curves.column(0), curves.column(1))
                .map_err(|e| format!("{}: {e}", curves.path))?,
            min_torque: Table1::new(curves.column(0), curves.column(2))
                .map_err(|e| format!("{}: {e}", curves.path))?,
            efficiency: Table2::new(torques, speeds, grid).map_err(at)?,
        })
    }

    /// (max, min) torque at speed w.
    pub fn limits(&self, w: f64) -> (f64, f64) {
        let (hi, lo) = (self.max_torque.eval(w.abs()), self.min_torque.eval(w.abs()));
        if w >= 0.0 {
            (hi, lo)
        } else {
            (-lo, -hi)
        }
    }

    pub fn efficiency(&self, torque: f64, w: f64) -> f64 {
        if w >= 0.0 {
            self.efficiency.eval(torque, w)
        } else {
            self.efficiency.eval(-torque, -w)
        }
    }

    /// Loss power at a point: |P|(1/eta - 1) driving, |P|(1 - eta) braking. A map has no losses
    /// where it has no mechanical power (standstill, zero torque): a limit of the approach.
    pub fn losses(&self, torque: f64, w: f64) -> f64 {
        let p = torque * w;
        let eta = self.efficiency(torque, w).max(0.01);
        if p > 0.0 {
            p * (1.0 / eta - 1.0)
        } else {
            -p * (1.0 - eta)
        }
    }

    pub fn write_torque_csv(speeds: &[f64], max: &[f64], min: &[f64]) -> String {
        let mut s = String::from("speed_rad_s,max_torque_Nm,min_torque_Nm\n");
        for ((w, a), b) in speeds.iter().zip(max).zip(min) {
            s.push_str(&format!("{w:.6},{a:.6},{b:.6}\n"));
        }
        s
    }

    pub fn write_efficiency_csv(torques: &[f64], speeds: &[f64], eta: &[Vec<f64>]) -> String {
        let mut s = String::from("torque_Nm\\speed_rad_s");
        for w in speeds {
            s.push_str(&format!(",{w:.6}"));
        }
        s.push('\n');
        for (t, row) in torques.iter().zip(eta) {
            s.push_str(&format!("{t:.6}"));
            for e in row {
                s.push_str(&format!(",{e:.8}"));
            }
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::ScratchDir;

    fn files(dir: &ScratchDir, torque: &str, eff: &str) -> (std::path::PathBuf, std::path::PathBuf) {
        (dir.file("t.csv", torque), dir.file("e.csv", eff))
    }

    #[test]
    fn reads_mirrors_and_reports_bad_files() {
        let dir = ScratchDir::new("motor_map");
        let good_t = "speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n100,100,-100\n200,50,-60\n";
        let good_e = "torque_Nm\\speed_rad_s,0,100,200\n-100,0,0.8,0.85\n0,0,0,0\n100,0,0.9,0.92\n";
        let (a, b) = files(&dir, good_t, good_e);
        // a curve that reaches zero torque at its top speed is a curve
        let zero_t = "speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n100,100,-100\n200,0,0\n";
        MotorMap::read(&dir.file("zero.csv", zero_t), &b).unwrap();
        let m = MotorMap::read(&a, &b).unwrap();
        assert_eq!(m.limits(150.0), (75.0, -80.0));
        assert_eq!(m.limits(-150.0), (80.0, -75.0));
        assert_eq!(m.efficiency(100.0, 100.0), 0.9);
        assert_eq!(m.efficiency(-100.0, -100.0), 0.9);
        assert!((m.losses(100.0, 100.0) - 10000.0 * (1.0 / 0.9 - 1.0)).abs() < 1e-9);

        let bad = [
            ("speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n0,90,-90\n", good_e, "line 3"),
            ("speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n100,nan,-90\n", good_e, "line 3"),
            (good_t, "torque_Nm\\speed_rad_s,0,100,200\n-100,0,0.8\n", "line 2"),
            (good_t, "torque_Nm\\speed_rad_s,0,100,200\n-100,0,0.8,1.5\n", "outside 0..1"),
            (good_t, "torque_Nm\\speed_rad_s,0,x,200\n-100,0,0.8,0.9\n", "header field 3"),
            (
                "speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n100,-1,-90\n",
                good_e,
                "line 3: max torque",
            ),
            ("speed_rad_s,max_torque_Nm,min_torque_Nm\n0,100,-100\n100,90,2\n", good_e, "line 3: max torque"),
        ];
        for (t, e, want) in bad {
            let (a, b) = files(&dir, t, e);
            let err = MotorMap::read(&a, &b).unwrap_err();
            assert!(err.contains(want) && err.contains(".csv"), "{err}");
        }
        let missing = MotorMap::read(&dir.path().join("none.csv"), &b).unwrap_err();
        assert!(missing.contains("none.csv") && missing.contains("cannot be read"), "{missing}");
    }
}
