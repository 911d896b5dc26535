//! The tyre's longitudinal force (thesis section 3.2, option (c) of Figure 3.2.1): the force
//! coefficient against the longitudinal slip, either its first linear part, mu = B C D sigma
//! (equation 3.2.8), or the whole pure-longitudinal Magic Formula (3.2.5, without the vertical
//! shift S_Vx: a tyre that pushes at zero slip would drive the car at rest).
//!
//! The slip is not the kinematic one of 3.2.6, which is undefined at a standstill; it is the
//! tyre's deflection over a relaxation length a (the thesis' half contact length), so that the
//! force comes from a spring k_p = F_z B C D / a in series with the slip damper c_p = F_z B C D / V
//! (equations 3.2.9 and 3.2.10 divided by r_L^2):
//!
//!   a du/dt = (w_W r_L - V) - |V| u,    F_x = F_z mu(u).
//!
//! In steady rolling u is the slip of 3.2.6 (u = w_W r_L / V - 1); at rest it is the tread's
//! deflection over a, and the force a spring's. Power into the tyre, F_x (w_W r_L - V), is the
//! deflection's energy change, F_z a d/dt int_0^u mu, plus the slip's dissipation F_z |V| u mu(u),
//! which is never negative for these laws.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TyreLaw {
    /// mu = B C D u (3.2.8).
    Linear,
    /// mu = D sin(C atan(B u - E (B u - atan(B u)))) (3.2.5).
    MagicFormula,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tyre {
    pub law: TyreLaw,
    pub b: f64,
    pub c: f64,
    /// Peak force coefficient (F_x0 / F_z at the top of the curve).
    pub d: f64,
    pub e: f64,
    /// a, m: half the contact length, the slip's relaxation length.
    pub relaxation: f64,
}

impl Tyre {
    /// The Magic Formula's coefficients for dry tarmac listed by MathWorks for Simscape
    /// Driveline's "Tire-Road Interaction (Magic Formula)" (B 10, C 1.9, D 1, E 0.97), with a half
    /// contact length worked out for the thesis' car: a quarter of 925 kg on a 155-wide tyre at
    /// 2.2 bar is a patch of 0.0103 m2, 66 mm long, a = 33 mm.
    pub const DRY_TARMAC: Tyre =
        Tyre { law: TyreLaw::Linear, b: 10.0, c: 1.9, d: 1.0, e: 0.97, relaxation: 0.033 };

    /// d mu / d u at zero slip: B C D for both laws.
    #[inline]
    pub fn slip_stiffness(&self) -> f64 {
        self.b * self.c * self.d
    }

    /// The force coefficient mu at slip u.
    #[inline]
    pub fn mu(&self, u: f64) -> f64 {
        match self.law {
            TyreLaw::Linear => self.slip_stiffness() * u,
            TyreLaw::MagicFormula => {
                let bu = self.b * u;
                self.d * (self.c * (bu - self.e * (bu - bu.atan())).atan()).sin()
            }
        }
    }

    /// Energy held in the tread's deflection per newton of normal load, a int_0^u mu, J/N.
    /// (Exact for the linear law; Simpson's rule on 64 panels for the Magic Formula: it is only
    /// read for the books, not in the time step.)
    pub fn deflection_energy(&self, u: f64) -> f64 {
        match self.law {
            TyreLaw::Linear => 0.5 * self.relaxation * self.slip_stiffness() * u * u,
            TyreLaw::MagicFormula => {
                let n = 64;
                let h = u / n as f64;
                let sum: f64 = (0..=n)
                    .map(|k| {
                        let w = if k == 0 || k == n {
                            1.0
                        } else if k % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        w * self.mu(k as f64 * h)
                    })
                    .sum();
                self.relaxation * sum * h / 3.0
            }
        }
    }

    pub fn check(&self) -> Result<(), String> {
        if !(self.relaxation > 0.0 && self.slip_stiffness() > 0.0) {
            return Err(format!(
                "the tyre needs a relaxation length above 0 and B C D above 0 (a = {} m, B C D = {})",
                self.relaxation,
                self.slip_stiffness()
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_two_laws_share_their_slope_and_the_formula_peaks_at_d() {
        let lin = Tyre::DRY_TARMAC;
        let mf = Tyre { law: TyreLaw::MagicFormula, ..lin };
        // d mu/du at 0 of the Magic Formula is D C B (chain rule through sin, atan and the E term)
        let du = 1e-7;
        assert!(((mf.mu(du) - mf.mu(-du)) / (2.0 * du) - 19.0).abs() < 1e-6);
        assert!((lin.mu(0.01) - 0.19).abs() < 1e-15);
        // the peak: C atan(...) = pi/2, mu = D
        let peak = (1..2000).map(|k| mf.mu(k as f64 * 1e-4)).fold(0.0, f64::max);
        assert!((peak - 1.0).abs() < 1e-6, "{peak}");
        assert_eq!(mf.mu(-0.05), -mf.mu(0.05));
    }

    #[test]
    fn the_slope_is_b_c_d_and_the_peak_sits_where_the_formula_puts_it() {
        // D away from 1, so a slope B C / D would show
        let t = Tyre { law: TyreLaw::MagicFormula, b: 12.0, c: 1.65, d: 0.8, e: -0.5, relaxation: 0.05 };
        assert!((t.slip_stiffness() - 12.0 * 1.65 * 0.8).abs() < 1e-12);
        let du = 1e-7;
        assert!(((t.mu(du) - t.mu(-du)) / (2.0 * du) - t.slip_stiffness()).abs() < 1e-5);
        // The peak: C atan(x - E (x - atan x)) = pi / 2 at x = B u, x found by bisection on the
        // monotone left side; the curve's own maximum must sit there.
        let target = (std::f64::consts::PI / (2.0 * t.c)).tan();
        let (mut lo, mut hi) = (0.0f64, 10.0f64);
        for _ in 0..100 {
            let x = 0.5 * (lo + hi);
            if x - t.e * (x - x.atan()) < target {
                lo = x
            } else {
                hi = x
            }
        }
        let u_peak = lo / t.b;
        let found =
            (1..20_000).map(|k| k as f64 * 1e-5).max_by(|a, b| t.mu(*a).total_cmp(&t.mu(*b))).unwrap();
        assert!((found - u_peak).abs() < 2e-5, "{found} vs {u_peak}");
        assert!((t.mu(u_peak) - 0.8).abs() < 1e-12);
    }

    #[test]
    fn a_tyre_without_relaxation_or_slope_is_refused() {
        assert!(Tyre::DRY_TARMAC.check().is_ok());
        for bad in [
            Tyre { relaxation: 0.0, ..Tyre::DRY_TARMAC },
            Tyre { relaxation: -0.01, ..Tyre::DRY_TARMAC },
            Tyre { b: 0.0, ..Tyre::DRY_TARMAC },
            Tyre { d: -1.0, ..Tyre::DRY_TARMAC },
            Tyre { relaxation: f64::NAN, ..Tyre::DRY_TARMAC },
        ] {
            let e = bad.check().unwrap_err();
            assert!(e.contains("relaxation length") && e.contains("B C D"), "{e}");
        }
    }

    #[test]
    fn deflection_energy_is_the_integral_of_the_force() {
        for law in [TyreLaw::Linear, TyreLaw::MagicFormula] {
            let t = Tyre { law, ..Tyre::DRY_TARMAC };
            // d/du of the stored energy is a mu(u), by central differences (Simpson's error is
            // h^4 f'''' / 180 of the panel width h = u/64: far below the 1e-6 asked here)
            for u in [-0.3, -0.02, 0.01, 0.08] {
                let d = 1e-6;
                let slope = (t.deflection_energy(u + d) - t.deflection_energy(u - d)) / (2.0 * d);
                assert!((slope - t.relaxation * t.mu(u)).abs() < 1e-6 * t.relaxation, "{law:?} {u}");
            }
        }
    }
}
