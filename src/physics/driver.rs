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

    /// The request for reference `v_ref` at speed `v`. At a stop (reference 0, car below
    /// 0.1 m/s) a driver holds the car on the brakes and lets go of what the integral had
    /// accumulated: without that the integral creeps the car and chatters after a stop.
    #[inline]
    pub fn request_at(&mut self, v_ref: f64, v: f64) -> f64 {
        let error = v_ref - v;
        let stopped = v_ref == 0.0 && v.abs() < 0.1;
        if stopped {
            self.integral = 0.0;
            self.request(error).min(0.0)
        } else {
            self.request(error)
        }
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
