//! The driveline of a car with one rigid shaft (thesis equations 2.2.1 and 2.2.2): the motor
//! shaft, a fixed transmission ratio, the wheels and the car's mass reported to the shaft as
//! J_eq, with the road load at the wheels. A gearbox or a slipping clutch adds shafts beside it.
//!
//! Numerics: explicit over an internal step with the road load at a predicted mid-step speed,
//! the same speed at which the motors are advanced and every energy is booked, so the books
//! close to the predictor's error (second order in the step).

use super::road_load::{Resistances, Slope, Vehicle, G};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Driveline {
    pub car: Vehicle,
    /// tau_T = w_shaft / w_wheel
    pub ratio: f64,
    /// Shaft speed, rad/s.
    pub omega: f64,
    /// Inertia of everything on the shaft, the car's mass included, kg m^2.
    pub j_eq: f64,
    /// The slope last worked out (its sine and cosine cost a few transcendental calls).
    pub slope: Slope,
}

/// What one step did: the speeds at its ends and the road load at its mid-step speed.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    pub w0: f64,
    pub w1: f64,
    pub road: Resistances,
}

impl Driveline {
    pub fn new(car: Vehicle, ratio: f64) -> Self {
        Driveline { car, ratio, omega: 0.0, j_eq: 0.0, slope: Slope::new(0.0) }
    }

    #[inline]
    pub fn radius_over_ratio(&self) -> f64 {
        self.car.radius / self.ratio
    }

    /// J_eq of equation 2.2.2 at the shaft, with the inertia of the machines on it.
    pub fn set_inertia(&mut self, j_machines: f64) {
        let rt = self.radius_over_ratio();
        self.j_eq =
            self.car.mass * rt * rt + 4.0 * self.car.wheel_inertia / (self.ratio * self.ratio) + j_machines;
    }

    #[inline]
    pub fn set_grade(&mut self, percent: f64) {
        if percent != self.slope.percent {
            self.slope = Slope::new(percent);
        }
    }

    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.j_eq * self.omega * self.omega
    }

    /// How the car's speed answers a torque on the shaft now: (m/s^2 per N m, the road load's
    /// deceleration in m/s^2), for a driver that predicts the speed it acts on.
    #[inline]
    pub fn response(&self) -> (f64, f64) {
        let rt = self.radius_over_ratio();
        let road0 = self.car.resistances_on(self.omega * rt, &self.slope);
        (rt / self.j_eq, road0.total() * rt * rt / self.j_eq)
    }

    /// The shaft speed at mid-step if `torque` were held over dt against the road load now. At
    /// rest the tyres hold the car as `advance` has them hold it: it moves only if the torque
    /// beyond the grade's passes the rolling force at rest, and then rolls against it. (Without
    /// the hold a motor's residual torque of 1e-20 N m predicted a speed of 1e-22 rad/s for a
    /// car the step then held at 0, and the motors, told they turned, never stood.)
    #[inline]
    pub fn predict_mid(&self, torque: f64, dt: f64) -> f64 {
        let rt = self.radius_over_ratio();
        let road0 = self.car.resistances_on(self.omega * rt, &self.slope);
        if self.omega == 0.0 {
            let hold = self.car.mass * G * self.slope.cos * self.car.f0 * rt;
            let active = torque - road0.grade * rt;
            return if active > hold { 0.5 * dt * (active - hold) / self.j_eq } else { 0.0 };
        }
        let w_pred = self.omega + dt * (torque - road0.total() * rt) / self.j_eq;
        0.5 * (self.omega + w_pred.max(0.0))
    }

    /// Advances the shaft over dt with the machines' mean torque and the friction brakes'
    /// (<= 0), the road load taken at `w_mid`.
    #[inline]
    pub fn advance(&mut self, t_machines: f64, friction: f64, w_mid: f64, dt: f64) -> Motion {
        let rt = self.radius_over_ratio();
        let road = self.car.resistances_on(w_mid * rt, &self.slope);
        // The machines and the grade drive either way; drag, rolling and the friction brakes
        // (P >= 0) only ever oppose motion: they stop the car, never reverse it, and hold it at rest.
        let active = t_machines - road.grade * rt;
        let passive = (road.drag + road.rolling).abs() * rt - friction;
        let w0 = self.omega;
        let w1 = if w0 > 0.0 {
            (w0 + dt * (active - passive) / self.j_eq).max(0.0)
        } else if w0 < 0.0 {
            (w0 + dt * (active + passive) / self.j_eq).min(0.0)
        } else {
            // At rest the tyres resist up to the full rolling force before the car breaks away,
            // and a car that breaks away rolls against that same force over the step: the road
            // load as the speed leaves 0, not at 0, where its sign makes it none. (Taken at the
            // mid-step speed, a launch step predicted at exactly 0 rolled free while one predicted
            // at 1e-250 rad/s, from a motor's residual torque, did not: 0.12 rad/s apart after the
            // step.)
            let hold = self.car.mass * G * self.slope.cos * self.car.f0 * rt - friction;
            if active > hold {
                dt * (active - hold) / self.j_eq
            } else if active < -hold {
                dt * (active + hold) / self.j_eq
            } else {
                0.0
            }
        };
        self.omega = w1;
        Motion { w0, w1, road }
    }
}

#[cfg(test)]
mod tests {
    use super::super::road_load::CITY_CAR;
    use super::*;

    #[test]
    fn the_shaft_inertia_is_the_equivalent_mass_reported_through_the_ratio() {
        // equation 2.2.2 at the shaft, J = m_eq (r / tau)^2, against the road load's m_eq at the
        // wheel: two formulas a few roundings apart
        let mut d = Driveline::new(CITY_CAR, 4.5);
        assert_eq!(d.radius_over_ratio(), 0.33 / 4.5);
        d.set_inertia(0.05);
        let rt = 0.33 / 4.5;
        let j = CITY_CAR.equivalent_mass(0.05, 4.5) * rt * rt;
        assert!((d.j_eq - j).abs() < 1e-14 * j, "{} against {j}", d.j_eq);
    }

    #[test]
    fn forward_backward_and_at_rest_the_step_is_newtons_law_with_the_losses_against_the_motion() {
        let c = CITY_CAR;
        let rt = c.radius / 4.5;
        // magnitudes at speed v on a grade of tan a = p / 100, from the vehicle's data
        let against = |v: f64, p: f64| {
            let a = (p / 100.0).atan();
            0.5 * c.rho * c.cx * c.area * v * v + c.mass * G * a.cos() * (c.f0 + c.k * v * v)
        };
        let grade = |p: f64| c.mass * G * (p / 100.0).atan().sin();
        let step = |w0: f64, p: f64, t_m: f64, brake: f64| {
            let mut d = Driveline::new(c, 4.5);
            d.set_inertia(0.05);
            d.set_grade(p);
            d.omega = w0;
            (d.advance(t_m, brake, w0, 1e-3).w1, d.j_eq)
        };
        // J (w1 - w0) / dt = sum of torques; one step of 1 ms: exact to rounding (1e-12)
        let close = |got: f64, want: f64| {
            assert!((got - want).abs() < 1e-12 * want.abs().max(1.0), "{got} vs {want}")
        };
        // forward on a 2 % climb, driving 20 N m, braking 30 N m
        let (w1, j) = step(100.0, 2.0, 20.0, -30.0);
        close(w1, 100.0 + 1e-3 * (20.0 - 30.0 - (against(100.0 * rt, 2.0) + grade(2.0)) * rt) / j);
        // backward down a 10 % climb, braking 10 N m: drag, rolling and brake push forward
        let (w1, j) = step(-20.0, 10.0, 0.0, -10.0);
        close(w1, -20.0 + 1e-3 * (10.0 + (against(20.0 * rt, 10.0) - grade(10.0)) * rt) / j);
        // at rest on the flat the tyres hold 1 N m (rolling gives 8.7) and let 12 N m go,
        // less the rolling force they then roll against (at a mid-step speed of exactly 0, where
        // the road load's sign gives none, and at one just above it alike)
        let rolling = c.mass * G * c.f0 * rt;
        assert_eq!(step(0.0, 0.0, 1.0, 0.0).0, 0.0);
        let (w1, j) = step(0.0, 0.0, 12.0, 0.0);
        close(w1, 1e-3 * (12.0 - rolling) / j);
        let mut d = Driveline::new(c, 4.5);
        d.set_inertia(0.05);
        assert_eq!(d.advance(12.0, 0.0, 1e-250, 1e-3).w1, w1);
        assert!(rolling > 1.0 && rolling < 12.0);
        // at rest on a 10 % climb the tyres and a 5 N m brake hold the car until the torque
        // beyond the grade's passes them (a millionth either side), then it goes, less both;
        // with no torque it rolls back as the grade beyond them pulls
        let hold = c.mass * G * (0.1f64).atan().cos() * c.f0 * rt + 5.0;
        let uphill = grade(10.0) * rt;
        assert_eq!(step(0.0, 10.0, uphill + hold * (1.0 - 1e-6), -5.0).0, 0.0);
        let t_m = uphill + hold * (1.0 + 1e-6);
        let (w1, j) = step(0.0, 10.0, t_m, -5.0);
        close(w1, 1e-3 * (t_m - uphill - hold) / j);
        let (w1, j) = step(0.0, 10.0, 0.0, -5.0);
        close(w1, 1e-3 * (-uphill + hold) / j);
        assert!(uphill > hold);
    }

    #[test]
    fn at_rest_the_mid_step_prediction_holds_the_car_as_the_step_does() {
        // a residual torque far below the hold, or one just below it: the car is held, and the
        // prediction says so; beyond it the car goes, and the prediction is the step's mean speed
        let mut d = Driveline::new(CITY_CAR, 4.5);
        d.set_inertia(0.05);
        let rolling = CITY_CAR.mass * G * CITY_CAR.f0 * d.radius_over_ratio();
        for torque in [1e-20, rolling * (1.0 - 1e-9), -3.0] {
            assert_eq!(d.predict_mid(torque, 0.1), 0.0, "{torque} N m");
            assert_eq!(d.clone().advance(torque, 0.0, 0.0, 0.1).w1, 0.0, "{torque} N m");
        }
        let w1 = d.clone().advance(12.0, 0.0, 0.0, 0.1).w1;
        assert!(w1 > 0.0 && (d.predict_mid(12.0, 0.1) - 0.5 * w1).abs() < 1e-15, "{w1}");
    }

    #[test]
    fn the_response_is_what_a_short_step_does_to_the_speed() {
        // On a 4 % climb at 50 km/h, d v / d t = gain T - drift: over 1 us the road load moves by
        // 1e-9 of itself, so the finite difference matches to 1e-6.
        let mut d = Driveline::new(CITY_CAR, 4.5);
        d.set_inertia(0.05);
        d.set_grade(4.0);
        let rt = d.radius_over_ratio();
        d.omega = 50.0 / 3.6 / rt;
        let (gain, drift) = d.response();
        for torque in [0.0, 80.0, -40.0] {
            let mut c = d.clone();
            let dt = 1e-6;
            let m = c.advance(torque, 0.0, c.omega, dt);
            let dvdt = (m.w1 - m.w0) * rt / dt;
            let expected = gain * torque - drift;
            assert!(
                (dvdt - expected).abs() < 1e-6 * expected.abs().max(drift),
                "{torque} N m: {dvdt} vs {expected}"
            );
        }
    }
}
