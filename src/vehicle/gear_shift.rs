//! The shifting driver of thesis section 3.6.1: up-shift above 2500 rpm, down-shift below
//! 1000 rpm, each change lasting 0.5 s. A change opens the clutch for its first half (the torque
//! is interrupted, the new gear is selected), then closes it by slipping so that the crankshaft
//! reaches the new gear's speed at the end, when the clutch locks. The thesis gives the
//! thresholds and the duration; the two halves are this project's design.

use crate::physics::gearbox::Gearbox;
use crate::units::RPM;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShiftSchedule {
    /// Crankshaft speeds of the up-shift and the down-shift, rad/s.
    pub up: f64,
    pub down: f64,
    /// Duration of a change, s.
    pub duration: f64,
}

impl Default for ShiftSchedule {
    fn default() -> Self {
        ShiftSchedule { up: 2500.0 * RPM, down: 1000.0 * RPM, duration: 0.5 }
    }
}

/// A change under way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Shift {
    pub active: bool,
    pub elapsed: f64,
    pub from: i32,
    pub to: i32,
    /// Changes begun so far.
    pub count: i32,
    /// The crankshaft's speed the change began at, rad/s.
    pub speed: f64,
}

impl ShiftSchedule {
    pub fn check(&self) -> Result<(), String> {
        if !(self.down > 0.0 && self.up > self.down && self.duration > 0.0) {
            return Err(format!(
                "shift.downshiftSpeed ({} rad/s) must be positive and below shift.upshiftSpeed ({} rad/s), and shift.duration ({} s) positive",
                self.down, self.up, self.duration
            ));
        }
        Ok(())
    }

    /// The gear to change to at crankshaft speed w in `gear`, if any: up above `up`, down below
    /// `down`, and only to a gear whose speed would stay inside the band.
    pub fn next_gear(&self, gearbox: &Gearbox, gear: i32, w: f64) -> Option<i32> {
        let at = |g: i32| w * gearbox.ratio(g) / gearbox.ratio(gear);
        if w > self.up && gear < gearbox.gears && at(gear + 1) > self.down {
            Some(gear + 1)
        } else if w < self.down && gear > 1 && at(gear - 1) < self.up {
            Some(gear - 1)
        } else {
            None
        }
    }
}

impl Shift {
    pub fn begin(&mut self, from: i32, to: i32, speed: f64) {
        *self = Shift { active: true, elapsed: 0.0, from, to, count: self.count + 1, speed };
    }

    /// In the first half the clutch is open.
    pub fn open_phase(&self, schedule: &ShiftSchedule) -> bool {
        self.active && self.elapsed < 0.5 * schedule.duration
    }

    /// Time left until the change ends, s.
    pub fn remaining(&self, schedule: &ShiftSchedule) -> f64 {
        (schedule.duration - self.elapsed).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shifts_at_the_thesis_thresholds_within_the_band() {
        let s = ShiftSchedule::default();
        let g = Gearbox::ADVISOR_5SPD_SI;
        assert_eq!(s.next_gear(&g, 1, 2400.0 * RPM), None);
        assert_eq!(s.next_gear(&g, 1, 2501.0 * RPM), Some(2));
        assert_eq!(s.next_gear(&g, 5, 3000.0 * RPM), None);
        assert_eq!(s.next_gear(&g, 3, 999.0 * RPM), Some(2));
        assert_eq!(s.next_gear(&g, 1, 900.0 * RPM), None);
        // 1000 rpm in 2nd is 1796 rpm in 1st: inside the band, so it goes down
        assert_eq!(s.next_gear(&g, 2, 999.0 * RPM), Some(1));
        let mut shift = Shift::default();
        shift.begin(1, 2, 270.0);
        assert!(shift.open_phase(&s));
        shift.elapsed = 0.3;
        assert!(!shift.open_phase(&s) && (shift.remaining(&s) - 0.2).abs() < 1e-12);
        assert_eq!(shift.count, 1);
    }
}
