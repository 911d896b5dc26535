//! The missions of thesis section 2.5: a slope and a reference of their own, and what each
//! measures (maximum and steady speed, time held at the target, the 0-60 km/h time).

use crate::fmi_enum;
use serde::{Deserialize, Serialize};

fmi_enum! {
    pub enum Mission: MISSION = "Mission", "A mission of thesis section 2.5, or none (follow speedSource on the grade input)" {
        None = 0, "none", "follow speedSource on the grade input";
        HillStart = 1, "hillStart", "25 % slope, ramp of 1 km/h/s to 30 km/h, then hold";
        HillTravel = 2, "hillTravel", "15 % slope, ramp of 1 km/h/s to 50 km/h, then hold";
        MaxSpeed = 3, "maxSpeed", "flat road, full request";
        Acceleration = 4, "acceleration", "flat road, full request from standstill: the 0-60 km/h time";
    }
}

/// What a mission sets: the slope, the target speed, and whether the driver asks for everything.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    pub grade_percent: f64,
    /// m/s
    pub target: f64,
    pub full_request: bool,
}

impl Mission {
    #[inline]
    pub fn profile(self) -> Option<Profile> {
        let p = |grade_percent, target, full_request| Some(Profile { grade_percent, target, full_request });
        match self {
            Mission::None => None,
            Mission::HillStart => p(25.0, 30.0 / 3.6, false),
            Mission::HillTravel => p(15.0, 50.0 / 3.6, false),
            Mission::MaxSpeed => p(0.0, f64::INFINITY, true),
            Mission::Acceleration => p(0.0, 60.0 / 3.6, true),
        }
    }
}

impl Profile {
    /// The mission's reference at time t: a ramp of 1 km/h per second to the target, or, for a
    /// full request, a speed the car cannot reach, which keeps the driver's request saturated.
    #[inline]
    pub fn reference(&self, t: f64) -> f64 {
        if self.full_request {
            1e3
        } else {
            (t / 3.6).min(self.target)
        }
    }
}

/// What a mission measures.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct MissionResults {
    pub max_speed: f64,
    pub steady_speed: f64,
    /// Time with |acceleration| below 0.005 m/s^2 without a break.
    pub calm: f64,
    /// Longest time without a break within 1 km/h of the target speed, and the current run.
    pub held: f64,
    pub holding: f64,
    /// When 60 km/h was first reached (acceleration mission), 0 before.
    pub t60: f64,
}

impl MissionResults {
    /// Books the end of an internal step: speed `v1` at time `t1` after a mean `acceleration`.
    #[inline]
    pub fn record(&mut self, mission: Mission, t1: f64, dt: f64, v1: f64, acceleration: f64) {
        self.max_speed = self.max_speed.max(v1);
        self.calm = if acceleration.abs() < 0.005 { self.calm + dt } else { 0.0 };
        if self.calm >= 10.0 {
            self.steady_speed = v1;
        }
        if let Some(p) = mission.profile() {
            // Within 1 km/h: the thesis' driver lags up to 0.7 km/h on a 25 % slope while its small
            // integral gain (0.25 A/m) catches up.
            self.holding =
                if p.target.is_finite() && v1 >= p.target - 1.0 / 3.6 { self.holding + dt } else { 0.0 };
            self.held = self.held.max(self.holding);
            if mission == Mission::Acceleration && self.t60 == 0.0 && v1 >= p.target {
                // the crossing inside the step, the speed taken as linear over it (the step's
                // mean acceleration): with steps of up to 0.1 s, the step's end would be late
                // by up to a step
                self.t60 = if acceleration > 0.0 { t1 - (v1 - p.target) / acceleration } else { t1 };
            }
        }
    }
}
