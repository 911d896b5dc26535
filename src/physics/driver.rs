//! The longitudinal driver of thesis section 2.4 (equation 2.4.1): a low-bandwidth PI from the
//! speed error to the total current request, I = Kp e + KI int(e dt), Kp = 400 A s/m, KI = 0.25 A/m.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedPi {
    pub kp: f64,
    pub ki: f64,
    /// Integral of the speed error, m.
    pub integral: f64,
}

impl SpeedPi {
    pub const THESIS: SpeedPi = SpeedPi { kp: 400.0, ki: 0.25, integral: 0.0 };

    pub fn request(&self, error: f64) -> f64 {
        self.kp * error + self.ki * self.integral
    }

    /// The stop rule: the reference is 0 and the car below 0.1 m/s.
    #[inline]
    fn stopped(v_ref: f64, v: f64) -> bool {
        v_ref == 0.0 && v.abs() < 0.1
    }

    /// The request for reference `v_ref` at speed `v`. At a stop (reference 0, car below
    /// 0.1 m/s) a driver holds the car on the brakes and lets go of what the integral had
    /// accumulated: without that the integral creeps the car and chatters after a stop.
    #[inline]
    pub fn request_at(&mut self, v_ref: f64, v: f64) -> f64 {
        let error = v_ref - v;
        let stopped = Self::stopped(v_ref, v);
        if stopped {
            self.integral = 0.0;
            self.request(error).min(0.0)
        } else {
            self.request(error)
        }
    }

    /// The request over a step of dt, and the speed error at mid-step it answers: the error is
    /// predicted at mid-step with the request itself (implicit midpoint), for a car whose speed
    /// answers the request at `gain` (m/s^2 per A) against the road load's deceleration `drift`
    /// (m/s^2), towards the reference at mid-step `v_ref_mid`, from speed `v`. Taking the error
    /// at the step's start instead, as `request_at` does, delays the loop by dt: first order in
    /// dt, and unstable once dt nears twice the loop's time constant 1 / (Kp gain), 85 ms for
    /// the thesis' car. This is A-stable and second order; as dt -> 0 it is `request_at`.
    /// The stop rule of `request_at` holds with the mid-step reference.
    #[inline]
    pub fn request_over(&mut self, v_ref_mid: f64, v: f64, drift: f64, gain: f64, dt: f64) -> (f64, f64) {
        let half = 0.5 * dt;
        let stopped = Self::stopped(v_ref_mid, v);
        if stopped {
            self.integral = 0.0;
        }
        // e = v_ref_mid - (v + half (gain (kp e + ki integral) - drift)), solved for e
        let error =
            (v_ref_mid - v + half * (drift - gain * self.ki * self.integral)) / (1.0 + half * gain * self.kp);
        let request = self.request(error);
        (if stopped { request.min(0.0) } else { request }, error)
    }

    /// `request_over` for a powertrain that turns a request F into `delivered(F)`, nondecreasing
    /// in F: a pedal map whose slope is not 1 (a boost above a throttle, which multiplies the
    /// loop's gain there) or that saturates (full throttle). The mid-step error then solves
    /// e = v_ref_mid - (v + dt/2 (gain delivered(Kp e + KI integral) - drift)), whose left side
    /// minus its right rises with e at a slope of at least 1: one root, bracketed by the linear
    /// solution and that solution moved by its residual, found to rounding by the Illinois rule.
    /// Predicting the car with the request alone there, the loop's gain is underestimated by the
    /// map's slope and a step beyond twice the time constant of the faster loop oscillates.
    #[inline]
    pub fn request_over_map(
        &mut self,
        v_ref_mid: f64,
        v: f64,
        drift: f64,
        gain: f64,
        dt: f64,
        delivered: impl Fn(f64) -> f64,
    ) -> (f64, f64) {
        let (request, e0) = self.request_over(v_ref_mid, v, drift, gain, dt);
        let half = 0.5 * dt;
        let (kp, held) = (self.kp, self.ki * self.integral);
        let residual = |e: f64| {
            let f = kp * e + held;
            e - (v_ref_mid - v) + half * (gain * delivered(f) - drift)
        };
        let f0 = kp * e0 + held;
        let excess = delivered(f0) - f0;
        // the linear solution is the root where the map gives the request (to rounding)
        if Self::stopped(v_ref_mid, v) || !(excess.abs() > 1e-12 * (1.0 + f0.abs())) {
            return (request, e0);
        }
        let r0 = residual(e0);
        // h(e0) = dt/2 gain (delivered - request) at e0; h rises with slope >= 1, so the root
        // lies between e0 and e0 - h(e0)
        let (mut a, mut ha, mut b, mut hb) = (e0, r0, e0 - r0, residual(e0 - r0));
        if hb == 0.0 {
            return (self.request(b), b);
        }
        for _ in 0..60 {
            if hb == ha {
                break;
            }
            let c = b - hb * (b - a) / (hb - ha);
            let hc = residual(c);
            if hc * hb < 0.0 {
                (a, ha) = (b, hb);
            } else {
                ha *= 0.5;
            }
            (b, hb) = (c, hc);
            if hc == 0.0 || (b - a).abs() <= 1e-13 * (1.0 + b.abs()) {
                return (self.request(b), b);
            }
        }
        let e = if ha.abs() < hb.abs() { a } else { b };
        (self.request(e), e)
    }

    /// Integrates the error held over dt, except while the powertrain is saturated in the
    /// direction the error asks for (conditional integration: no wind-up on a hill the car
    /// cannot climb).
    pub fn integrate(&mut self, error: f64, dt: f64, saturated_up: bool, saturated_down: bool) {
        if (error > 0.0 && saturated_up) || (error < 0.0 && saturated_down) {
            return;
        }
        self.integral += error * dt;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn over_a_vanishing_step_the_request_is_the_continuous_pi() {
        let mut a = SpeedPi { integral: 3.0, ..SpeedPi::THESIS };
        let mut b = a;
        let (request, error) = a.request_over(10.0, 9.0, 0.3, 0.05, 0.0);
        assert_eq!((request, error), (b.request_at(10.0, 9.0), 1.0));
        // the stop rule: reference 0, car nearly at rest
        let (request, _) = a.request_over(0.0, 0.05, 0.0, 0.05, 0.02);
        assert!(request <= 0.0 && a.integral == 0.0);
    }

    #[test]
    fn the_error_answered_is_the_one_the_request_predicts_at_mid_step() {
        // The defining relation, integral term included: e = v_ref_mid - (v + dt/2 (gain I -
        // drift)) with I = Kp e + KI integral, exact to rounding (1e-12 of the terms).
        for (integral, dt) in [(40.0, 0.1), (-25.0, 0.05), (0.0, 0.02)] {
            let mut pi = SpeedPi { integral, ki: 20.0, ..SpeedPi::THESIS };
            let (v_ref, v, drift, gain) = (12.0, 11.0, 0.4, 0.02);
            let (request, error) = pi.request_over(v_ref, v, drift, gain, dt);
            assert_eq!(request, pi.kp * error + pi.ki * integral);
            let predicted = v + 0.5 * dt * (gain * request - drift);
            assert!((error - (v_ref - predicted)).abs() < 1e-12 * v_ref, "{error} vs {}", v_ref - predicted);
        }
    }

    #[test]
    fn through_a_pedal_map_the_error_answered_is_the_one_the_delivered_force_predicts() {
        // a map of slope 1 up to 400 N, 10 above it (a boost), saturating at 1500 N
        let map = |f: f64| if f <= 400.0 { f } else { (400.0 + 10.0 * (f - 400.0)).min(1500.0) };
        let (drift, gain, dt) = (0.3, 1e-3, 0.03);
        for (v_ref, integral) in [(10.02, 0.0), (10.2, 5.0), (12.0, 30.0), (9.99, -2.0)] {
            let mut pi = SpeedPi { kp: 11000.0, ki: 7.0, integral };
            let (request, error) = pi.request_over_map(v_ref, 10.0, drift, gain, dt, map);
            assert_eq!(request, pi.kp * error + pi.ki * integral);
            let predicted = 10.0 + 0.5 * dt * (gain * map(request) - drift);
            assert!(
                (error - (v_ref - predicted)).abs() < 1e-12 * v_ref,
                "{v_ref}: {error} vs {}",
                v_ref - predicted
            );
            // where the map gives the request itself, the linear answer
            let mut linear = pi;
            if map(request) == request {
                assert_eq!((request, error), linear.request_over(v_ref, 10.0, drift, gain, dt));
            }
        }
        let mut pi = SpeedPi { kp: 11000.0, ki: 7.0, integral: 1.0 };
        let mut same = pi;
        assert_eq!(
            pi.request_over_map(10.01, 10.0, drift, gain, dt, |f| f),
            same.request_over(10.01, 10.0, drift, gain, dt)
        );
    }

    #[test]
    fn on_a_linear_car_the_loop_decays_as_the_implicit_midpoint_rule_says() {
        // dv/dt = gain I - drift with I = Kp e (no integral gain): each step multiplies the
        // error by (1 - x) / (1 + x), x = Kp gain dt / 2, for any dt (A-stable); the explicit
        // request of `request_at` multiplies it by 1 - 2 x, which diverges beyond x = 1.
        let (gain, drift, v_ref) = (0.03, 0.2, 15.0);
        for dt in [0.01, 0.1, 0.5, 2.0] {
            let mut pi = SpeedPi { ki: 0.0, ..SpeedPi::THESIS };
            let (mut v, x) = (5.0, 0.5 * pi.kp * gain * dt);
            // the error of a loop whose steady state needs the drift's request
            let settled = drift / (pi.kp * gain);
            for _ in 0..3 {
                let e0 = v_ref - v - settled;
                let (request, _) = pi.request_over(v_ref, v, drift, gain, dt);
                v += dt * (gain * request - drift);
                let e1 = v_ref - v - settled;
                let expected = e0 * (1.0 - x) / (1.0 + x);
                assert!((e1 - expected).abs() < 1e-12 * e0.abs().max(1.0), "dt {dt}: {e1} vs {expected}");
            }
        }
    }

    #[test]
    fn the_integral_holds_only_while_saturated_the_way_the_error_asks() {
        let run = |error: f64, up: bool, down: bool| {
            let mut d = SpeedPi { integral: 1.0, ..SpeedPi::THESIS };
            d.integrate(error, 0.5, up, down);
            d.integral
        };
        assert_eq!((run(2.0, false, false), run(-2.0, false, false)), (2.0, 0.0));
        // saturated the way the error asks: held; the other way: integrated
        assert_eq!((run(2.0, true, false), run(-2.0, false, true)), (1.0, 1.0));
        assert_eq!((run(-2.0, true, false), run(2.0, false, true)), (0.0, 2.0));
    }
}
