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
