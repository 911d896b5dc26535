//! What feeds a car's motors: an ideal DC bus (the thesis' infinite battery) or the Battery FMU's
//! Tremblay pack (its model unchanged), whose terminal voltage is scaled to the motors'
//! mono-phase equivalent.

use crate::fmi_enum;
use crate::model::{Env, Model, StepError};
use crate::models::battery::BatteryFmu;
use crate::vehicle::electric_car::Bus;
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

impl Bus for DcLink {
    /// The voltage the motors' inverters see now.
    #[inline]
    fn voltage(&self) -> f64 {
        match self.kind {
            DcBus::Ideal => self.v_dc,
            DcBus::Battery => self.voltage_scale * self.battery.voltage.max(0.0),
        }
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
