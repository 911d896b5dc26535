//! What feeds a car's motors: an ideal DC bus (the thesis' infinite battery) or the Battery FMU's
//! Tremblay pack (its model unchanged), whose terminal voltage is scaled to the motors'
//! mono-phase equivalent.

use crate::fmi_enum;
use crate::model::{Env, Model, StepError};
use crate::models::battery::BatteryFmu;
use crate::physics::dc_source;
use crate::vehicle::machine::{Bus, PowerWindow};
use serde::{Deserialize, Serialize};

fmi_enum! {
    pub enum DcBus: DC_BUS = "DcBus", "What feeds the motors" {
        Ideal = 1, "ideal", "an ideal DC bus at dcVoltage: the thesis' infinite battery";
        Battery = 2, "battery", "the Battery FMU's Tremblay pack, its terminal voltage scaled by battery.voltageScale";
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DcLink {
    pub kind: DcBus,
    /// Voltage of the ideal bus, mono-phase equivalent.
    pub v_dc: f64,
    pub battery: BatteryFmu,
    /// Mono-phase-equivalent volts per battery terminal volt.
    pub voltage_scale: f64,
}

impl Default for DcLink {
    fn default() -> Self {
        DcLink {
            kind: DcBus::Ideal,
            v_dc: 850.0,
            battery: BatteryFmu::default(),
            // The default pack's nominal 345.6 V (96 x 3.6 V) stands for the thesis' 850 V.
            voltage_scale: 850.0 / 345.6,
        }
    }
}

impl DcLink {
    pub fn initialize(&mut self, ambient: f64, env: &dyn Env) -> Result<(), String> {
        if self.kind == DcBus::Battery {
            self.battery.ambient = ambient;
            self.battery.initialize(env)?;
        }
        Ok(())
    }
}

impl crate::vehicle::machine::Pack for DcLink {
    #[inline]
    fn soc(&self) -> f64 {
        self.battery.soc
    }
    #[inline]
    fn temperature(&self) -> f64 {
        self.battery.temperature
    }
}

impl Bus for DcLink {
    /// What the pack allows now (its cells' ratings and voltages, a share of E^2 / 4R).
    #[inline]
    fn power_window(&self) -> PowerWindow {
        match self.kind {
            DcBus::Ideal => PowerWindow::UNLIMITED,
            DcBus::Battery => PowerWindow { max: self.battery.window.max, min: self.battery.window.min },
        }
    }

    /// The voltage the motors' inverters see now.
    #[inline]
    fn voltage(&self) -> f64 {
        match self.kind {
            DcBus::Ideal => self.v_dc,
            DcBus::Battery => self.voltage_scale * self.battery.voltage.max(0.0),
        }
    }

    /// The pack as its state says now, open-circuit voltage E and resistance R (the model that
    /// `deliver` solves the current with), balanced against what the motors then draw at
    /// voltageScale times its terminal voltage (returned power as far as `regeneration` stores it).
    fn voltage_for(&self, draw: &dyn Fn(f64) -> f64, regeneration: f64) -> f64 {
        let (e, r, s) = (self.battery.ocv, self.battery.pack_resistance, self.voltage_scale);
        if self.kind != DcBus::Battery || !(e > 0.0 && r > 0.0) {
            return self.voltage();
        }
        let stored = |p: f64| if p > 0.0 { p } else { regeneration * p };
        // more than E^2 / 4R asked: `deliver` refuses it with the reason
        dc_source::balance(e, r, |vb| stored(draw(s * vb))).map_or(self.voltage(), |vb| s * vb)
    }

    #[inline]
    fn deliver(
        &mut self,
        energy: f64,
        regeneration: f64,
        ambient: f64,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError> {
        if self.kind == DcBus::Battery {
            let p = if energy > 0.0 { energy / dt } else { regeneration * energy / dt };
            self.battery.current = self.battery.current_for_power(p).map_err(StepError::Error)?;
            self.battery.ambient = ambient;
            self.battery.step(t, dt, env)?;
            self.battery.update_outputs();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Silent;

    #[test]
    fn a_draw_beyond_the_packs_best_power_is_refused_with_the_reason() {
        let mut dc = DcLink { kind: DcBus::Battery, ..DcLink::default() };
        dc.battery.n_series = 1;
        dc.battery.n_parallel = 1;
        dc.initialize(293.15, &Silent).unwrap();
        let (e, r) = (dc.battery.ocv, dc.battery.pack_resistance);
        // a draw that does not give way with the voltage (a map-based motor's) above E^2 / 4R
        let p = 1.5 * e * e / (4.0 * r);
        let v = dc.voltage_for(&|_| p, 1.0);
        assert_eq!(v, dc.voltage(), "no balance: the voltage of now");
        match dc.deliver(p * 0.02, 1.0, 293.15, 0.0, 0.02, &Silent) {
            Err(StepError::Error(m)) => assert!(m.contains("the battery cannot deliver"), "{m}"),
            other => panic!("{other:?}"),
        }
        // one it can give: the balance is where the pack gives it, on the upper root
        let v = dc.voltage_for(&|_| 0.5 * p, 1.0) / dc.voltage_scale;
        assert!((v * (e - v) / r - 0.5 * p).abs() < 1e-6 * p && v > 0.5 * e, "{v}");
    }
}
