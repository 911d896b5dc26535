//! Tremblay's generic battery cell (thesis section 3.3, equations 3.3.1 to 3.3.5), written in
//! the extracted charge x = (1 - SOC0) * Q + integral of i dt, so that
//!   E(x) = E0 - K * Q / (Q - x) + A * exp(-B * x),   V = E - R * i,   SOC = 1 - x / Q.
//! Charge in coulomb, B in 1/C: SI inside, Ah only at the edges.

use crate::numerics::Last;
use crate::physics::pack_power::Ratings;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Battery constant voltage, V.
    pub e0: f64,
    /// Polarization voltage, V.
    pub k: f64,
    /// Maximum capacity, C.
    pub q: f64,
    /// Exponential zone amplitude, V.
    pub a: f64,
    /// Exponential zone time constant inverse, 1/C.
    pub b: f64,
    /// Internal resistance, ohm.
    pub r: f64,
}

/// Points read off a manufacturer's constant-current discharge curve, the input of Tremblay's
/// extraction procedure. Charges in C, voltages are terminal voltages at `current`.
#[derive(Clone, Copy, Debug)]
pub struct Datasheet {
    pub v_full: f64,
    pub q_exp: f64,
    pub v_exp: f64,
    pub q_nom: f64,
    pub v_nom: f64,
    pub q_max: f64,
    pub r: f64,
    pub current: f64,
}

/// The default cell: Panasonic NCR18650B (Li-ion NCA, 18650, 3.2 Ah rated / 3.35 Ah typical,
/// 3.6 V nominal, 4.2 V charge, 2.5 V cut-off). Points of its 0.2 C discharge curve at 25 degC,
/// rounded; the internal resistance is a typical measured DC value (the datasheet gives none).
pub const NCR18650B: Datasheet = Datasheet {
    v_full: 4.18,
    q_exp: 0.28 * 3600.0,
    v_exp: 3.98,
    q_nom: 3.0 * 3600.0,
    v_nom: 3.40,
    q_max: 3.35 * 3600.0,
    r: 0.035,
    current: 0.65,
};

/// A high-power cell for a hybrid's pack: A123 Systems ANR26650M1-B (LiFePO4, 26650, 2.5 Ah
/// rated, 3.3 V nominal, 3.6 V charge, 2.0 V cut-off, 6 mOhm at 1 kHz). Points of its 1 C
/// discharge curve at 25 degC, rounded; the capacity at the cut-off a little above the rated
/// 2.5 Ah, as measured cells give; the resistance a DC value of about 10 mOhm (the datasheet
/// gives the 1 kHz impedance only, which is lower).
pub const ANR26650M1B: Datasheet = Datasheet {
    v_full: 3.45,
    q_exp: 0.25 * 3600.0,
    v_exp: 3.30,
    q_nom: 2.2 * 3600.0,
    v_nom: 3.20,
    q_max: 2.6 * 3600.0,
    r: 0.010,
    current: 2.5,
};

/// The ANR26650M1-B's ratings: 3.6 V charge and 2.0 V cut-off; 120 A, its 10 s pulse discharge
/// (a hybrid's boosts last seconds; its continuous rating is 50 A); 50 A on charge, the
/// regenerative pulses of a hybrid (an assumption: the datasheet gives 10 A for a fast charge,
/// a full charge in minutes, not pulses).
pub const ANR26650M1B_RATINGS: Ratings =
    Ratings { i_discharge: 120.0, i_charge: 50.0, v_max: 3.6, v_min: 2.0 };

/// The NCR18650B's ratings: 4.2 V charge and 2.5 V cut-off; 6.5 A (2 C), the highest rate of
/// its discharge curves; 3.25 A (1 C) on charge: twice its standard charge current of 0.5 C, the
/// short charge pulses of regenerative braking (an assumption: the datasheet gives only the
/// standard charge).
pub const NCR18650B_RATINGS: Ratings = Ratings { i_discharge: 6.5, i_charge: 3.25, v_max: 4.2, v_min: 2.5 };

impl Datasheet {
    /// Tremblay's procedure: B = 3 / Q_exp (the exponential term has decayed to e^-3 at the end of
    /// the exponential zone); then, instead of his approximate closed forms for A, K and E0, the
    /// three conditions V(0) = V_full, V(Q_exp) = V_exp, V(Q_nom) = V_nom, which are linear in
    /// (E0, K, A), are solved exactly, so the model passes through all three datasheet points.
    pub fn identify(&self) -> Result<Cell, String> {
        let ok = 0.0 < self.q_exp && self.q_exp < self.q_nom && self.q_nom < self.q_max;
        if !ok {
            return Err("datasheet charges must satisfy 0 < Q_exp < Q_nom < Q_max".into());
        }
        let b = 3.0 / self.q_exp;
        let q = self.q_max;
        let ri = self.r * self.current;
        // Rows: [coefficient of E0, of K, of A] = V + R*i
        let rows = [
            ([1.0, -1.0, 1.0], self.v_full + ri),
            ([1.0, -q / (q - self.q_exp), (-b * self.q_exp).exp()], self.v_exp + ri),
            ([1.0, -q / (q - self.q_nom), (-b * self.q_nom).exp()], self.v_nom + ri),
        ];
        let [e0, k, a] = solve3(rows).ok_or("datasheet points are degenerate")?;
        let cell = Cell { e0, k, q, a, b, r: self.r };
        // the cell's own rule, which names the parameter (a K or an A of exactly 0 is a cell)
        cell.check().map_err(|e| format!("the datasheet identifies no physical cell: {e}"))?;
        Ok(cell)
    }
}

/// The 3x3 system of the identification, by LU decomposition with partial pivoting.
fn solve3(rows: [([f64; 3], f64); 3]) -> Option<[f64; 3]> {
    let a = Matrix3::from_fn(|i, j| rows[i].0[j]);
    let b = Vector3::from_fn(|i, _| rows[i].1);
    let x = a.lu().solve(&b)?;
    x.iter().all(|v| v.is_finite()).then(|| [x[0], x[1], x[2]])
}

/// The exponential zone's last e^(-B x), kept by the pack that asks: its open-circuit voltage at
/// the end of one step and its energy over the next need it at the same charge, a car's pack
/// twice in every piece. Keyed on the argument -B x itself, so a changed cell cannot be answered
/// from it (`numerics::Last`).
#[derive(Clone, Debug, Default)]
pub struct LastExp(Last);

impl LastExp {
    /// e^arg, the same bits as `arg.exp()`.
    #[inline]
    pub fn exp(&self, arg: f64) -> f64 {
        self.0.get(arg, f64::exp)
    }
}

impl Cell {
    /// Open-circuit voltage at extracted charge x (equation 3.3.4).
    pub fn ocv(&self, x: f64) -> f64 {
        self.ocv_kept(x, &LastExp::default())
    }

    /// `ocv`, with the exponential zone's term through `last`.
    #[inline]
    pub fn ocv_kept(&self, x: f64, last: &LastExp) -> f64 {
        self.e0 - self.k * self.q / (self.q - x) + self.a * last.exp(-self.b * x)
    }

    /// ocv(0), the voltage of a full cell, without its exponential (e^0 = 1: the same bits).
    pub fn ocv_full(&self) -> f64 {
        self.e0 - self.k * self.q / self.q + self.a
    }

    pub fn soc(&self, x: f64) -> f64 {
        1.0 - x / self.q
    }

    /// Integral of E dx from x0 to x0 + dx: the energy E delivers while the charge dx leaves,
    /// in a form that keeps full relative precision when dx is small against x0.
    pub fn ocv_energy(&self, x0: f64, dx: f64) -> f64 {
        self.ocv_energy_kept(x0, dx, &LastExp::default())
    }

    /// `ocv_energy`, with the exponential zone's term at x0 through `last`.
    #[inline]
    pub fn ocv_energy_kept(&self, x0: f64, dx: f64, last: &LastExp) -> f64 {
        let x1 = x0 + dx;
        self.e0 * dx
            - self.k * self.q * (dx / (self.q - x1)).ln_1p()
            - self.a / self.b * last.exp(-self.b * x0) * (-self.b * dx).exp_m1()
    }

    /// The extracted charge at which E falls to `e_cut` (0 V is the model's own limit). E is
    /// strictly decreasing in x and tends to -inf at Q, so bisection on [0, Q) converges; the
    /// result is the last charge at which E is still above `e_cut`. None if E(0) is not above it.
    pub fn charge_at_ocv(&self, e_cut: f64) -> Option<f64> {
        let (mut lo, mut hi) = (0.0, self.q);
        if self.ocv(lo) <= e_cut {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.ocv(mid) > e_cut {
                lo = mid
            } else {
                hi = mid
            }
        }
        Some(lo)
    }

    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [("E0", self.e0), ("Q", self.q), ("B", self.b)] {
            if !(v > 0.0) {
                return Err(format!("cell parameter {name} = {v} must be positive"));
            }
        }
        for (name, v) in [("K", self.k), ("A", self.a), ("R", self.r)] {
            if v < 0.0 {
                return Err(format!("cell parameter {name} = {v} must not be negative"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sheet() -> Datasheet {
        NCR18650B
    }

    #[test]
    fn identified_cell_passes_through_the_datasheet_points() {
        let s = sheet();
        let c = s.identify().unwrap();
        let v = |x: f64| c.ocv(x) - c.r * s.current;
        assert!((v(0.0) - s.v_full).abs() < 1e-12);
        assert!((v(s.q_exp) - s.v_exp).abs() < 1e-12);
        assert!((v(s.q_nom) - s.v_nom).abs() < 1e-12);
        assert!((c.b * s.q_exp - 3.0).abs() < 1e-15);
        assert_eq!(c.ocv_full().to_bits(), c.ocv(0.0).to_bits());
    }

    #[test]
    fn the_hybrids_high_power_cell_identifies_through_its_points() {
        let s = ANR26650M1B;
        let c = s.identify().unwrap();
        let v = |x: f64| c.ocv(x) - c.r * s.current;
        for (x, want) in [(0.0, s.v_full), (s.q_exp, s.v_exp), (s.q_nom, s.v_nom)] {
            assert!((v(x) - want).abs() < 1e-12, "{x}: {} against {want}", v(x));
        }
        // a flat LiFePO4 plateau: E within 0.1 V of 3.3 V from 20 % to 80 % SOC
        for soc in [0.2, 0.5, 0.8] {
            assert!((c.ocv((1.0 - soc) * c.q) - 3.3).abs() < 0.1, "{soc}: {}", c.ocv((1.0 - soc) * c.q));
        }
        assert!(ANR26650M1B_RATINGS.check().is_ok() && NCR18650B_RATINGS.check().is_ok());
    }

    #[test]
    fn the_kept_exponential_gives_exp_s_own_bits_and_follows_a_changed_argument() {
        let last = LastExp::default();
        for arg in [-0.5, -0.5, -0.0, 0.0, -1e-300, -745.2, 3.0, f64::NEG_INFINITY, f64::NAN, f64::NAN, -0.5]
        {
            let (kept, own) = (last.exp(arg), arg.exp());
            assert!(
                kept.to_bits() == own.to_bits() || (kept.is_nan() && own.is_nan()),
                "at {arg}: {kept} against {own}"
            );
        }
        // a cell whose B changed is asked a different argument at the same charge
        let c = sheet().identify().unwrap();
        let d = Cell { b: 2.0 * c.b, ..c };
        let x = 0.3 * c.q;
        assert_eq!(c.ocv_kept(x, &last).to_bits(), c.ocv(x).to_bits());
        assert_eq!(d.ocv_kept(x, &last).to_bits(), d.ocv(x).to_bits());
        assert_eq!(c.ocv_energy_kept(x, 5.0, &last).to_bits(), c.ocv_energy(x, 5.0).to_bits());
    }

    #[test]
    fn ocv_energy_matches_quadrature() {
        let c = sheet().identify().unwrap();
        for (x0, dx) in [(0.0, 5000.0), (3000.0, 1.0), (9000.0, 2500.0), (6000.0, -4000.0), (100.0, 1e-3)] {
            let n = 20000;
            let h = dx / n as f64;
            // composite Simpson
            let mut s = c.ocv(x0) + c.ocv(x0 + dx);
            for i in 1..n {
                s += c.ocv(x0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let quad = s * h / 3.0;
            let exact = c.ocv_energy(x0, dx);
            assert!(((exact - quad) / quad).abs() < 1e-10, "x0 {x0} dx {dx}: {exact} vs {quad}");
        }
    }

    #[test]
    fn charge_at_ocv_is_where_e_crosses() {
        let c = sheet().identify().unwrap();
        for cut in [0.0, 2.5, 3.6] {
            let x = c.charge_at_ocv(cut).unwrap();
            assert!(x < c.q && x > 0.5 * c.q);
            assert!(c.ocv(x) > cut && c.ocv(x) - cut < 1e-9, "{cut}: {}", c.ocv(x));
        }
        assert!(c.charge_at_ocv(5.0).is_none());
    }

    #[test]
    fn a_datasheet_out_of_order_or_giving_unphysical_parameters_is_refused() {
        let s = sheet();
        let order = "0 < Q_exp < Q_nom < Q_max";
        for bad in [
            Datasheet { q_exp: 0.0, ..s },
            Datasheet { q_exp: s.q_nom, ..s },
            Datasheet { q_nom: s.q_max, ..s },
        ] {
            assert!(bad.identify().unwrap_err().contains(order), "{bad:?}");
        }
        // a curve that rises through its exponential zone has no positive A
        let rising = Datasheet { v_exp: 4.30, ..s };
        let e = rising.identify().unwrap_err();
        assert!(
            e.contains("no physical cell") && e.contains("A = -") && e.contains("must not be negative"),
            "{e}"
        );
    }

    #[test]
    fn a_cell_needs_positive_e0_q_b_and_no_negative_k_a_r() {
        let c = sheet().identify().unwrap();
        assert!(c.check().is_ok());
        assert!(Cell { k: 0.0, a: 0.0, r: 0.0, ..c }.check().is_ok(), "an ideal cell is a cell");
        for (name, cell) in
            [("E0", Cell { e0: 0.0, ..c }), ("Q", Cell { q: 0.0, ..c }), ("B", Cell { b: f64::NAN, ..c })]
        {
            assert!(cell.check().unwrap_err().contains(&format!("cell parameter {name} = ")), "{name}");
        }
        for (name, cell) in
            [("K", Cell { k: -1e-9, ..c }), ("A", Cell { a: -1e-9, ..c }), ("R", Cell { r: -1e-9, ..c })]
        {
            assert!(
                cell.check().unwrap_err().contains(&format!("cell parameter {name} = -0.000000001 must not")),
                "{name}"
            );
        }
    }
}
