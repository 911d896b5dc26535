//! The Engine FMU's model (unchanged) as a machine on the hybrid's crankshaft: the torque asked
//! of it becomes a throttle on its wide-open-throttle curve, and the best-efficiency torque of
//! thesis equation 3.6.14 is found on its own fuel model.

use crate::model::{Env, Model, StepError};
use crate::models::engine::EngineFmu;
use crate::physics::combustion::{pme, FuelModel};
use crate::physics::torque_split::Limits;
use crate::vehicle::hybrid_car::Crank;
use crate::vehicle::machine::{ShaftMachine, Surroundings};

impl EngineFmu {
    /// Wide-open-throttle torque at speed w (0 before the maps are read).
    #[inline]
    pub fn wot_at(&self, w: f64) -> f64 {
        self.maps.as_ref().map_or(0.0, |m| m.wot.eval(w))
    }

    /// The resistant torque (<= 0) of the engine turned at its present speed with the throttle
    /// closed or switched off.
    #[inline]
    pub fn overrun_now(&self) -> f64 {
        self.maps.as_ref().map_or(0.0, |m| self.overrun_torque(m))
    }

    /// The brake torque of best efficiency within [lo, hi] (0 < lo <= hi) at speed w. On the BSFC
    /// map the efficiency at a fixed speed is 1 / (H_L bsfc), and the bilinear map is linear in
    /// pme between its pme breakpoints: the best point is an end of [lo, hi] or a breakpoint
    /// inside, so trying those finds it exactly. The Willans line's efficiency only rises with
    /// torque: hi.
    pub fn best_torque(&self, w: f64, lo: f64, hi: f64) -> f64 {
        let Some(maps) = &self.maps else {
            return hi;
        };
        match self.fuel_model() {
            FuelModel::Willans { .. } => hi,
            FuelModel::Map => {
                let per_torque = pme(1.0, self.displacement, self.strokes);
                let bsfc = |t: f64| maps.bsfc.eval(w, t * per_torque);
                let (mut best, mut best_bsfc) = (hi, bsfc(hi));
                let inside = maps.bsfc.y.iter().map(|p| p / per_torque).filter(|t| *t > lo && *t < hi);
                for t in std::iter::once(lo).chain(inside) {
                    let b = bsfc(t);
                    if b < best_bsfc {
                        (best, best_bsfc) = (t, b);
                    }
                }
                best
            }
        }
    }
}

impl EngineFmu {
    /// The controller's view of the engine now (the Engine FMU's outputs fullLoadTorque,
    /// overrunTorque, bestTorque).
    pub fn reach(&self) -> crate::models::engine::Reach {
        let w = self.omega.max(self.idle_speed);
        let full_load = self.wot_at(w);
        let best = if full_load > 0.0 { self.best_torque(w, 1e-3 * full_load, full_load) } else { 0.0 };
        crate::models::engine::Reach { full_load, overrun: self.overrun_now(), best }
    }
}

impl ShaftMachine for EngineFmu {
    fn limits(&self) -> Limits {
        if self.on {
            (self.wot_at(self.omega), self.overrun_now())
        } else {
            (0.0, self.overrun_now())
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
    fn running(&self) -> bool {
        self.on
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
    use crate::tools::packaging::repository_root;

    fn engine() -> EngineFmu {
        crate::model::initialized(&Resources(repository_root().join("data/engines")), |_| {}).unwrap()
    }

    #[test]
    fn the_best_torque_is_the_best_of_a_fine_search() {
        let e = engine();
        let maps = e.maps.clone().unwrap();
        for w in [120.0, 200.0, 300.0, 450.0] {
            let wot = e.wot_at(w);
            for (lo, hi) in [(5.0, wot), (10.0, 30.0), (20.0, 0.7 * wot), (0.5 * wot, wot)] {
                let best = e.best_torque(w, lo, hi);
                let bsfc = |t: f64| maps.bsfc.eval(w, pme(t, e.displacement, e.strokes));
                let fine = (0..=10_000)
                    .map(|k| lo + (hi - lo) * k as f64 / 10_000.0)
                    .map(bsfc)
                    .fold(f64::INFINITY, f64::min);
                assert!(best >= lo && best <= hi);
                assert!(
                    bsfc(best) <= fine * (1.0 + 1e-12),
                    "{w} rad/s [{lo}, {hi}]: {} > {fine}",
                    bsfc(best)
                );
            }
        }
    }

    #[test]
    fn on_the_shipped_map_the_unbounded_best_held_within_bounds_costs_little() {
        // An engine FMU outside the car reports its best point at a speed (bestTorque), not the
        // best within the strategy's bounds: held within them, it is the bounded best where the
        // efficiency at that speed has one peak over torque. On the shipped map that holds up to
        // about 4800 rpm; above, where a second peak appears, the held point costs at most 0.7 %
        // of BSFC (measured on this grid), and the NEDC's shifting at 2500 rpm never goes there.
        let mut e = engine();
        let maps = e.maps.clone().unwrap();
        let (mut checked, mut low, mut high) = (0, 0.0f64, 0.0f64);
        for k in 0..=40 {
            e.omega = 80.0 + 12.0 * k as f64;
            let r = e.reach();
            let w = e.omega.max(e.idle_speed);
            assert_eq!(r.full_load, e.wot_at(w));
            let bsfc = |t: f64| maps.bsfc.eval(w, pme(t, e.displacement, e.strokes));
            for a in 0..20 {
                for b in (a + 1)..=20 {
                    let lo = (r.full_load * a as f64 / 20.0).max(1e-3 * r.full_load);
                    let hi = r.full_load * b as f64 / 20.0;
                    let excess = bsfc(r.best.clamp(lo, hi)) / bsfc(e.best_torque(w, lo, hi)) - 1.0;
                    assert!(excess >= -1e-12, "the bounded search is the best within bounds");
                    if w < 500.0 {
                        low = low.max(excess);
                    } else {
                        high = high.max(excess);
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked > 8000);
        assert!(low < 1e-12, "below 500 rad/s: {low}");
        assert!(high < 1e-2, "above: {high}");
    }

    #[test]
    fn driving_the_engine_sets_the_throttle_for_the_torque() {
        let mut e = engine();
        let at = Surroundings { omega: 300.0, v_dc: 0.0, ambient: 293.15 };
        let impulse = e.drive(40.0, at, 0.0, 0.1, &Silent).unwrap();
        assert!((impulse / 0.1 - 40.0).abs() < 1e-12, "{impulse}");
        // a negative torque closes the throttle: over-running at 10 % of WOT
        let impulse = e.drive(-5.0, at, 0.1, 0.1, &Silent).unwrap();
        assert!((impulse / 0.1 + 0.1 * e.wot_at(300.0)).abs() < 1e-12);
        assert_eq!(e.limits().1, e.overrun_now());
    }
}
