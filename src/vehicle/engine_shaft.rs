//! The Engine FMU's model (unchanged) as a machine on the hybrid's crankshaft: the torque asked
//! of it becomes a throttle on its wide-open-throttle curve; what the car's controllers read of
//! it (full load, over-running torque, the best-efficiency torque of thesis equation 3.6.14) is
//! the Engine FMU's own (`models::engine`), so an engine FMU outside the car reports the same.

use crate::model::{Env, Model, StepError};
use crate::models::engine::EngineFmu;
use crate::vehicle::machine::Crank;
use crate::vehicle::machine::{Limits, ShaftMachine, Surroundings};

impl ShaftMachine for EngineFmu {
    fn limits(&self) -> Limits {
        if self.on {
            Limits::new(self.wot_at(self.omega), self.overrun_now())
        } else {
            Limits::new(0.0, self.overrun_now())
        }
    }

    fn inertia(&self) -> f64 {
        self.inertia
    }

    /// Runs the engine over dt: on, a positive torque is the throttle that gives it on the WOT
    /// curve at the held speed, anything else closes the throttle (idle or over-running); off, it
    /// only resists. Returns the torque impulse.
    fn drive(
        &mut self,
        torque: f64,
        at: Surroundings,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<f64, StepError> {
        self.omega = at.omega;
        let wot = self.wot_at(at.omega);
        self.throttle = if torque > 0.0 && wot > 0.0 { (torque / wot).min(1.0) } else { 0.0 };
        self.step(t, dt, env)?;
        Ok(self.out.torque * dt)
    }
}

impl Crank for EngineFmu {
    fn idle_speed(&self) -> f64 {
        self.idle_speed
    }
    fn full_load(&self, w: f64) -> f64 {
        self.wot_at(w)
    }
    fn overrun(&mut self, w: f64) -> f64 {
        self.omega = w;
        self.overrun_now()
    }
    fn best_torque_within(&self, w: f64, lo: f64, hi: f64) -> f64 {
        self.best_torque(w, lo, hi)
    }
    /// Switched on and turning: an engine that stalled (its crankshaft fell below the stall
    /// speed) is not running, and needs the starter again.
    fn running(&self) -> bool {
        self.on && !self.stalled
    }
    fn set_running(&mut self, on: bool) {
        self.on = on;
    }
    fn start_running(&mut self, on: bool) {
        self.on = on;
        self.was_on = on;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Resources, Silent};
    use crate::test_support::repository_root;
    use crate::vehicle::machine::PowerWindow;

    fn engine() -> EngineFmu {
        crate::model::initialized(&Resources(repository_root().join("data/engines")), |_| {}).unwrap()
    }

    #[test]
    fn driving_the_engine_sets_the_throttle_for_the_torque() {
        let mut e = engine();
        let at = Surroundings { omega: 300.0, v_dc: 0.0, power: PowerWindow::UNLIMITED, ambient: 293.15 };
        let impulse = e.drive(40.0, at, 0.0, 0.1, &Silent).unwrap();
        assert!((impulse / 0.1 - 40.0).abs() < 1e-12, "{impulse}");
        // a negative torque closes the throttle: over-running at 10 % of WOT
        let impulse = e.drive(-5.0, at, 0.1, 0.1, &Silent).unwrap();
        assert!((impulse / 0.1 + 0.1 * e.wot_at(300.0)).abs() < 1e-12);
        assert_eq!(e.limits().brake, e.overrun_now());
    }
}
