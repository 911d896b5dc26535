//! Longitudinal dynamics of a vehicle with one degree of freedom (thesis section 2.2, equations
//! 2.2.1 and 2.2.2): inertia, aerodynamic drag, rolling resistance (constant and speed-squared
//! parts) and grade, written at the wheels.

use serde::{Deserialize, Serialize};

pub const G: f64 = 9.81;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Whole vehicle mass, kg.
    pub mass: f64,
    /// Inertia of one wheel, kg m^2 (four wheels).
    pub wheel_inertia: f64,
    /// Loaded rolling radius, m.
    pub radius: f64,
    /// Frontal area, m^2, and drag coefficient.
    pub area: f64,
    pub cx: f64,
    /// Rolling coefficient f0 and its speed-squared coefficient K, s^2/m^2.
    pub f0: f64,
    pub k: f64,
    /// Air density, kg/m^3.
    pub rho: f64,
}

/// Thesis Table 2.2.1: the small urban car, 901 kg without motors (925 kg with one TMK0175-100).
pub const CITY_CAR: Vehicle = Vehicle {
    mass: 925.0,
    wheel_inertia: 0.31,
    radius: 0.33,
    area: 2.0,
    cx: 0.35,
    f0: 0.013,
    k: 6e-6,
    rho: 1.2,
};

/// A grade given in percent (25 % = tan a of 0.25), with its sine and cosine worked out once.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Slope {
    pub percent: f64,
    pub sin: f64,
    pub cos: f64,
}

impl Slope {
    pub fn new(percent: f64) -> Slope {
        let (sin, cos) = (percent / 100.0).atan().sin_cos();
        Slope { percent, sin, cos }
    }
}

/// The forces opposing motion at speed v on a slope, N.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Resistances {
    pub drag: f64,
    pub rolling: f64,
    pub grade: f64,
}

impl Resistances {
    pub fn total(&self) -> f64 {
        self.drag + self.rolling + self.grade
    }
}

impl Vehicle {
    /// Mass equivalent to everything that turns with the wheels, kg: the vehicle, four wheels
    /// and the rotor inertia `j_shaft` behind a ratio `ratio` (equation 2.2.2 divided by (r/tau)^2).
    pub fn equivalent_mass(&self, j_shaft: f64, ratio: f64) -> f64 {
        let r = self.radius;
        self.mass + 4.0 * self.wheel_inertia / (r * r) + j_shaft * ratio * ratio / (r * r)
    }

    /// Equation 2.2.1's resistances: drag and the speed-squared rolling part grow with v^2; the
    /// rolling terms act only while the car moves (or is pushed by the grade), always against
    /// the motion.
    pub fn resistances(&self, v: f64, grade_percent: f64) -> Resistances {
        self.resistances_on(v, &Slope::new(grade_percent))
    }

    pub fn resistances_on(&self, v: f64, slope: &Slope) -> Resistances {
        let (s, c) = (slope.sin, slope.cos);
        let sign = if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        };
        Resistances {
            drag: sign * 0.5 * self.rho * self.cx * self.area * v * v,
            rolling: sign * self.mass * G * c * (self.f0 + self.k * v * v),
            grade: self.mass * G * s,
        }
    }

    /// Speed after coasting for t on a flat road from v0 > 0 with no traction, the closed form of
    /// M_eq dv/dt = -(a + b v^2), a = M g f0, b = rho Cx S / 2 + K M g:
    /// v(t) = sqrt(a/b) tan(atan(v0 sqrt(b/a)) - sqrt(a b) t / M_eq), until it stops.
    pub fn coast_down(&self, v0: f64, t: f64, m_eq: f64) -> f64 {
        let a = self.mass * G * self.f0;
        let b = 0.5 * self.rho * self.cx * self.area + self.k * self.mass * G;
        let phase = (v0 * (b / a).sqrt()).atan() - (a * b).sqrt() * t / m_eq;
        if phase <= 0.0 {
            0.0
        } else {
            (a / b).sqrt() * phase.tan()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equivalent_mass_of_the_city_car() {
        // 925 kg + 4 * 0.31 / 0.33^2 + 1.4e-2 * 4.5^2 / 0.33^2 = 925 + 11.39 + 2.60
        let m = CITY_CAR.equivalent_mass(1.4e-2, 4.5);
        assert!((m - (925.0 + 4.0 * 0.31 / 0.1089 + 1.4e-2 * 20.25 / 0.1089)).abs() < 1e-9);
    }

    #[test]
    fn resistances_at_50_kmh_and_on_a_25_percent_slope() {
        let v = 50.0 / 3.6;
        let r = CITY_CAR.resistances(v, 0.0);
        assert!((r.drag - 0.5 * 1.2 * 0.35 * 2.0 * v * v).abs() < 1e-9);
        assert!((r.rolling - 925.0 * G * (0.013 + 6e-6 * v * v)).abs() < 1e-9);
        let hill = CITY_CAR.resistances(0.0, 25.0);
        assert!((hill.grade - 925.0 * G * 0.25 / (1.0f64 + 0.0625).sqrt()).abs() < 1e-9);
        assert_eq!(hill.rolling, 0.0, "no rolling resistance at standstill");
        // moving up the slope the tyres roll on its cosine; backwards drag and rolling turn round
        // (exact: the same products with the sign flipped; 1e-9 N on some 300 N)
        let up = CITY_CAR.resistances(v, 25.0);
        assert!((up.rolling - 925.0 * G / (1.0f64 + 0.0625).sqrt() * (0.013 + 6e-6 * v * v)).abs() < 1e-9);
        let back = CITY_CAR.resistances(-v, 25.0);
        assert_eq!((back.drag, back.rolling, back.grade), (-up.drag, -up.rolling, up.grade));
        assert!(up.drag > 0.0 && up.rolling > 0.0);
    }

    #[test]
    fn coast_down_closed_form_matches_integration() {
        let m_eq = CITY_CAR.equivalent_mass(1.4e-2, 4.5);
        let (mut v, dt) = (50.0 / 3.6, 1e-4);
        for k in 0..600_000 {
            let t = (k + 1) as f64 * dt;
            // RK2 (midpoint) with the resistances
            let f = |v: f64| -CITY_CAR.resistances(v, 0.0).total() / m_eq;
            let mid = v + 0.5 * dt * f(v);
            v = (v + dt * f(mid)).max(0.0);
            if k % 50_000 == 0 {
                let exact = CITY_CAR.coast_down(50.0 / 3.6, t, m_eq);
                assert!((v - exact).abs() < 1e-6, "t = {t}: {v} vs {exact}");
            }
        }
    }
}
