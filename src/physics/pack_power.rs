//! What a pack can deliver and accept now, as a battery-management system tells the inverter:
//! a window of terminal power (drawn positive) from the pack's open-circuit voltage E and
//! resistance R (the model `E - R i` the battery is solved with) and its cells' ratings.

use serde::{Deserialize, Serialize};

/// A cell's datasheet ratings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ratings {
    /// Largest discharge current, A.
    pub i_discharge: f64,
    /// Largest charge current (a magnitude), A.
    pub i_charge: f64,
    /// Terminal voltage the cell must not exceed on charge (its charge voltage), V.
    pub v_max: f64,
    /// Terminal voltage it must not fall below on discharge (its cut-off), V.
    pub v_min: f64,
}

impl Ratings {
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [("cell.iMaxDischarge", self.i_discharge), ("cell.iMaxCharge", self.i_charge)] {
            if !(v >= 0.0) {
                return Err(format!("{name} = {v} A must not be negative"));
            }
        }
        if !(self.v_min >= 0.0 && self.v_max > self.v_min) {
            return Err(format!(
                "cell.Vmin = {} V and cell.Vmax = {} V must satisfy 0 <= Vmin < Vmax",
                self.v_min, self.v_max
            ));
        }
        Ok(())
    }
}

/// The share of the best power E^2 / 4R that a pack is asked for at most. At the best power the
/// terminal voltage is E / 2 and any more current gives less power: a draw there within a step
/// whose E falls cannot be met at all. At 0.9 the voltage stays at 0.66 E, on the stable side.
pub const BEST_POWER_SHARE: f64 = 0.9;

/// The shortest time in which the window lets a held current take out the charge left or fill
/// the room left: near either end the current tapers, so that a step shorter than this (a car's
/// internal step, a co-simulation's communication step) never crosses an end, where the model
/// stops.
pub const END_HORIZON: f64 = 2.0;

/// The terminal powers and currents a pack allows now: drawn positive, so `min` and `i_min`
/// are at most 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Window {
    pub max: f64,
    pub min: f64,
    pub i_max: f64,
    pub i_min: f64,
}

/// The window of a pack of `n_series` x `n_parallel` cells with open-circuit voltage `e` and
/// resistance `r` (the pack's): on discharge the current is held to the cells' rating, to where
/// the terminal voltage reaches the cut-off, and to BEST_POWER_SHARE of E^2 / 4R; on charge to
/// the rating and to where the terminal voltage reaches the charge voltage; both to END_HORIZON
/// of the charge left to the empty end (`left`, C, of the pack) or to full (`room`, C).
#[allow(clippy::too_many_arguments)]
pub fn window(e: f64, r: f64, n_series: f64, n_parallel: f64, c: &Ratings, left: f64, room: f64) -> Window {
    // the current at which (E - R i) i is the share s of E^2 / 4R, on the upper-voltage root
    let best = 0.5 * (1.0 - (1.0 - BEST_POWER_SHARE).sqrt());
    let (to_cutoff, to_charge_voltage, to_best) = if r > 0.0 {
        ((e - n_series * c.v_min) / r, (n_series * c.v_max - e) / r, best * e / r)
    } else {
        let open = |ok: bool| if ok { f64::INFINITY } else { 0.0 };
        (open(e > n_series * c.v_min), open(e < n_series * c.v_max), f64::INFINITY)
    };
    let i_max = (n_parallel * c.i_discharge).min(to_cutoff).min(to_best).min(left / END_HORIZON).max(0.0);
    let i_min = -(n_parallel * c.i_charge).min(to_charge_voltage).min(room / END_HORIZON).max(0.0);
    let power = |i: f64| (e - r * i) * i;
    Window { max: power(i_max), min: power(i_min), i_max, i_min }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Charge far from either end.
    const F: f64 = 1e9;
    const LFP: Ratings = Ratings { i_discharge: 120.0, i_charge: 50.0, v_max: 3.6, v_min: 2.0 };

    #[test]
    fn each_bound_holds_where_it_is_the_tightest() {
        // 60 cells of 10 mOhm: R = 0.6 ohm, E = 198 V (3.3 V a cell)
        let (e, r) = (198.0, 0.6);
        // discharge: the rating 120 A, the cut-off (198 - 120) / 0.6 = 130 A, the best power's
        // share 0.5 (1 - sqrt(0.1)) 198 / 0.6 = 112.82 A: the last binds
        let w = window(e, r, 60.0, 1.0, &LFP, F, F);
        let best = 0.5 * (1.0 - 0.1f64.sqrt()) * e / r;
        assert!((w.i_max - best).abs() < 1e-9, "{w:?}");
        assert!((w.max - 0.9 * e * e / (4.0 * r)).abs() < 1e-6 * w.max, "{w:?}");
        // charge: 50 A, and (60 * 3.6 - 198) / 0.6 = 30 A: the charge voltage binds
        assert!((w.i_min + 30.0).abs() < 1e-9, "{w:?}");
        assert!((w.min - (198.0 + 0.6 * 30.0) * -30.0).abs() < 1e-9, "{w:?}");
        // two in parallel: R = 0.3; the best-power bound doubles to 225.6 A, the rating is
        // 240 A, the cut-off (198 - 120) / 0.3 = 260 A: still the best power
        let w2 = window(e, 0.3, 60.0, 2.0, &LFP, F, F);
        assert!((w2.max - 0.9 * e * e / 1.2).abs() < 1e-6 * w2.max);
        // a weak pack in a cold state: the cut-off binds, (3.0 - 2.6) * 10 / 0.1 = 40 A
        let w3 = window(30.0, 0.1, 10.0, 1.0, &Ratings { v_min: 2.6, ..LFP }, F, F);
        assert!((w3.i_max - 40.0).abs() < 1e-9 && (w3.max - (30.0 - 4.0) * 40.0).abs() < 1e-9, "{w3:?}");
        // a low rating binds
        let w4 = window(e, r, 60.0, 1.0, &Ratings { i_discharge: 5.0, i_charge: 2.0, ..LFP }, F, F);
        assert_eq!((w4.i_max, w4.i_min), (5.0, -2.0));
        assert!((w4.max - (198.0 - 3.0) * 5.0).abs() < 1e-9 && (w4.min + (198.0 + 1.2) * 2.0).abs() < 1e-9);
    }

    #[test]
    fn a_pack_above_its_charge_voltage_or_full_takes_nothing_and_one_below_cutoff_gives_nothing() {
        let w = window(220.0, 0.6, 60.0, 1.0, &LFP, F, F);
        assert_eq!(w.i_min, 0.0);
        assert_eq!(w.min, 0.0);
        assert_eq!(window(198.0, 0.6, 60.0, 1.0, &LFP, F, 0.0).min, 0.0);
        let w = window(100.0, 0.6, 60.0, 1.0, &LFP, F, F);
        assert_eq!((w.i_max, w.max), (0.0, 0.0));
        // near the empty end, the current that takes out what is left in END_HORIZON
        let w = window(198.0, 0.6, 60.0, 1.0, &LFP, 100.0, F);
        assert_eq!(w.i_max, 100.0 / END_HORIZON);
        // an ideal pack (R = 0): only the ratings
        let w = window(198.0, 0.0, 60.0, 1.0, &LFP, F, F);
        assert_eq!((w.i_max, w.max, w.i_min, w.min), (120.0, 198.0 * 120.0, -50.0, -198.0 * 50.0));
    }

    #[test]
    fn ratings_are_checked_by_name() {
        assert!(LFP.check().is_ok());
        let e = Ratings { i_charge: -1.0, ..LFP }.check().unwrap_err();
        assert!(e.contains("cell.iMaxCharge = -1"), "{e}");
        let e = Ratings { v_min: 3.7, ..LFP }.check().unwrap_err();
        assert!(e.contains("cell.Vmin = 3.7"), "{e}");
    }
}
