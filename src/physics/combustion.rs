//! The map-based combustion engine of thesis section 3.4: a torque generator scaled by the
//! throttle from the wide-open-throttle curve, fuel from a BSFC map in brake mean effective
//! pressure (equations 3.4.1 to 3.4.4) or from a Willans line, an over-running resistant torque.

use crate::numerics::table::{Csv, Table1, Table2};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// g/kWh in kg/J.
pub const G_PER_KWH: f64 = 1e-3 / 3.6e6;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EngineMaps {
    /// Wide-open-throttle torque against speed, N m over rad/s.
    pub wot: Table1,
    /// BSFC in kg/J over (speed, pme in Pa).
    pub bsfc: Table2,
}

/// How fuel is found from the operating point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum FuelModel {
    /// BSFC map by bilinear interpolation, clamped at its edges.
    Map,
    /// Willans line: T = e T_fuel - (t0 + t2 w^2), so fuel power = w (T + T_0(w)) / e.
    Willans { e: f64, t0: f64, t2: f64 },
}

/// Brake mean effective pressure, equation 3.4.1: pme = 2 pi i T / V, i = 2 for a 4-stroke.
pub fn pme(torque: f64, displacement: f64, strokes: i32) -> f64 {
    let i = if strokes == 2 { 1.0 } else { 2.0 };
    2.0 * std::f64::consts::PI * i * torque / displacement
}

impl EngineMaps {
    /// Reads the two CSV files (see data/engines/README.md): errors name the file and the line.
    pub fn read(
        bsfc_file: &Path,
        wot_file: &Path,
        displacement: f64,
        strokes: i32,
    ) -> Result<EngineMaps, String> {
        let wot = Csv::read(wot_file)?;
        let bsfc = Csv::read(bsfc_file)?;
        Self::from_csv(&bsfc, &wot, displacement, strokes)
    }

    /// The maps from the two tables already read (what `read` checks, for any source of the text).
    pub fn from_csv(bsfc: &Csv, wot: &Csv, displacement: f64, strokes: i32) -> Result<EngineMaps, String> {
        if wot.header.len() != 2 {
            return Err(format!(
                "{}: expected 2 columns (speed, max torque), found {}",
                wot.path,
                wot.header.len()
            ));
        }
        wot.increasing(0)?;
        for (line, r) in &wot.rows {
            if r[1] <= 0.0 || r[0] < 0.0 {
                return Err(format!(
                    "{}, line {line}: speed and wide-open-throttle torque must be positive",
                    wot.path
                ));
            }
        }
        let b = bsfc;
        let torques: Result<Vec<f64>, String> = b.header[1..]
            .iter()
            .enumerate()
            .map(|(k, h)| {
                h.strip_prefix("torque_")
                    .and_then(|s| s.strip_suffix("_Nm"))
                    .and_then(|s| s.parse::<f64>().ok())
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        format!("{}: header field {} '{h}' is not of the form torque_<N.m>_Nm", b.path, k + 2)
                    })
            })
            .collect();
        let torques = torques?;
        b.increasing(0)?;
        for (line, r) in &b.rows {
            if let Some(k) = r[1..].iter().position(|v| *v <= 0.0) {
                return Err(format!("{}, line {line}: BSFC {} g/kWh is not positive", b.path, r[k + 1]));
            }
        }
        let pmes: Vec<f64> = torques.iter().map(|t| pme(*t, displacement, strokes)).collect();
        let grid = b.rows.iter().map(|(_, r)| r[1..].iter().map(|g| g * G_PER_KWH).collect()).collect();
        Ok(EngineMaps {
            wot: Table1::new(wot.column(0), wot.column(1)).map_err(|e| format!("{}: {e}", wot.path))?,
            bsfc: Table2::new(b.column(0), pmes, grid).map_err(|e| format!("{}: {e}", b.path))?,
        })
    }

    /// The lowest BSFC of the map, kg/J: the engine's best efficiency is 1 / (H_L * this).
    pub fn best_bsfc(&self) -> f64 {
        self.bsfc.z.iter().flatten().copied().fold(f64::INFINITY, f64::min)
    }
}

/// Closed-throttle (motoring) torque of ADVISOR's correlation, N m (negative), V_d in m^3.
pub fn closed_throttle_torque(w: f64, displacement: f64, w_max: f64) -> f64 {
    let litres = displacement * 1e3;
    let x = w / w_max;
    -(4.448 / 3.281) * litres * 61.02 / 24.0 * (9.0 * x * x + 14.0 * x)
}

impl FuelModel {
    /// Fuel mass flow for a positive brake power, kg/s, and the BSFC used, kg/J.
    pub fn fuel(&self, maps: &EngineMaps, torque: f64, w: f64, pme: f64, lhv: f64) -> (f64, f64) {
        let power = torque * w;
        match *self {
            FuelModel::Map => {
                let bsfc = maps.bsfc.eval(w, pme);
                (power * bsfc, bsfc)
            }
            FuelModel::Willans { e, t0, t2 } => {
                let flow = w * (torque + t0 + t2 * w * w) / (e * lhv);
                (flow, flow / power)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::repository_root;

    fn maps() -> EngineMaps {
        let d = repository_root().join("data/engines");
        EngineMaps::read(&d.join("fc_si41_bsfc.csv"), &d.join("fc_si41_max_torque.csv"), 1.0e-3, 4).unwrap()
    }

    #[test]
    fn reads_the_shipped_maps() {
        let m = maps();
        assert_eq!(m.bsfc.x.len(), 9);
        assert_eq!(m.bsfc.y.len(), 12);
        assert!((m.best_bsfc() / G_PER_KWH - 247.9).abs() < 1e-9);
        assert!((m.wot.eval(364.1) - 80.9).abs() < 1e-12);
        // pme of 54.2 N m in a 1.0 l 4-stroke: 4 pi T / V = 6.81 bar
        assert!((pme(54.2, 1e-3, 4) - 4.0 * std::f64::consts::PI * 54.2 / 1e-3).abs() < 1e-6);
        // ADVISOR's closed-throttle formula in its own units: lbf ft per in^3 of displacement
        let x: f64 = 3477.0 * std::f64::consts::PI / 30.0 / 596.9;
        let expected = -(4.448 / 3.281) * 61.02 / 24.0 * (9.0 * x * x + 14.0 * x);
        let t = closed_throttle_torque(3477.0 * std::f64::consts::PI / 30.0, 1e-3, 596.9);
        assert!((t - expected).abs() < 1e-12 * expected.abs(), "{t} vs {expected}");
        assert!((t + 41.0).abs() < 0.05, "the thesis' -41 N m at 3477 rpm: {t}");
        // proportional to the displacement (exact to rounding: one product)
        let t15 = closed_throttle_torque(3477.0 * std::f64::consts::PI / 30.0, 1.5e-3, 596.9);
        assert!((t15 - 1.5 * t).abs() < 1e-12 * t.abs(), "{t15} vs 1.5 x {t}");
    }

    #[test]
    fn a_full_load_curve_needs_positive_torque_and_no_negative_speed() {
        let bsfc = Csv::parse("speed_rad_s,torque_10_Nm,torque_20_Nm\n0,300,250\n200,300,250\n", "bsfc.csv")
            .unwrap();
        let wot = |text: &str| Csv::parse(text, "wot.csv").unwrap();
        let head = "speed_rad_s,max_torque_Nm\n";
        // a curve that starts at standstill is a curve
        assert!(EngineMaps::from_csv(&bsfc, &wot(&format!("{head}0,60\n200,70\n")), 1e-3, 4).is_ok());
        for (rows, line) in
            [("100,0\n200,70\n", "line 2"), ("-10,60\n200,70\n", "line 2"), ("100,60\n200,-1\n", "line 3")]
        {
            let e = EngineMaps::from_csv(&bsfc, &wot(&format!("{head}{rows}")), 1e-3, 4).unwrap_err();
            assert!(e.contains("wot.csv") && e.contains(line) && e.contains("positive"), "{rows}: {e}");
        }
    }

    #[test]
    fn malformed_files_name_the_file_and_line() {
        let dir = crate::test_support::ScratchDir::new("engine_maps");
        let wot = dir.file("wot.csv", "speed_rad_s,max_torque_Nm\n100,60\n200,70\n");
        let cases = [
            ("speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,250\n200,300\n", "line 3"),
            ("speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,250\n90,300,250\n", "line 3"),
            ("speed_rad_s,torque_10_Nm,torque_x_Nm\n100,300,250\n", "header field 3"),
            ("speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,-5\n", "line 2"),
            ("speed_rad_s,torque_10_Nm,torque_20_Nm\n100,300,NaN\n", "line 2"),
        ];
        for (text, want) in cases {
            let f = dir.file("bsfc.csv", text);
            let e = EngineMaps::read(&f, &wot, 1e-3, 4).unwrap_err();
            assert!(e.contains("bsfc.csv") && e.contains(want), "{e}");
        }
    }
}
