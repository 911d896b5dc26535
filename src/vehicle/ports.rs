//! The car's motors and battery when they are other FMUs: ports that hold what those FMUs said at
//! the last communication point and what the car tells them next. Only physical quantities cross
//! a port (shaft torque and speed, DC voltage, current and power), in SI units and this project's
//! signs (torque positive driving, current positive discharging, power positive drawn), so that
//! another team's motor or battery FMU can take our models' place.

use crate::model::{Env, StepError};
use crate::physics::pm_motor::TMK0175_100;
use crate::physics::torque_split::Limits;
use crate::vehicle::dc_link::DcBus;
use crate::vehicle::electric_car::{Bus, Traction};
use crate::vehicle::machine::{ShaftMachine, Surroundings};
use serde::{Deserialize, Serialize};

/// A motor place whose motor is an FMU outside the car.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MotorPort {
    // parameters: whether a motor is connected, and what it adds to the car
    pub connected: bool,
    pub inertia: f64,
    pub mass: f64,
    // inputs, from the motor FMU
    pub torque: f64,
    pub max_torque: f64,
    pub min_torque: f64,
    pub electric_power: f64,
    // outputs, to the motor FMU
    pub torque_reference: f64,
    pub speed: f64,
    pub dc_voltage: f64,
    pub dc_resistance: f64,
    // states
    pub electric_energy: f64,
}

impl MotorPort {
    /// A place with a motor of the given inertia and mass connected, or an empty one.
    pub fn new(connected: bool, inertia: f64, mass: f64) -> Self {
        MotorPort {
            connected,
            inertia,
            mass,
            torque: 0.0,
            max_torque: 0.0,
            min_torque: 0.0,
            electric_power: 0.0,
            torque_reference: 0.0,
            speed: 0.0,
            dc_voltage: 0.0,
            dc_resistance: 0.0,
            electric_energy: 0.0,
        }
    }
}

impl Default for MotorPort {
    /// The TMK0175-100 of configuration 1.
    fn default() -> Self {
        MotorPort::new(true, TMK0175_100.j, TMK0175_100.mass)
    }
}

impl ShaftMachine for MotorPort {
    fn limits(&self) -> Limits {
        if self.connected {
            (self.max_torque, self.min_torque)
        } else {
            (0.0, 0.0)
        }
    }

    fn inertia(&self) -> f64 {
        if self.connected {
            self.inertia
        } else {
            0.0
        }
    }

    /// The motor FMU runs on its own; over the car's step it gives the torque and draws the
    /// power it reported at the communication point.
    fn drive(&mut self, _: f64, _: Surroundings, _: f64, dt: f64, _: &dyn Env) -> Result<f64, StepError> {
        if !self.connected {
            return Ok(0.0);
        }
        self.electric_energy += self.electric_power * dt;
        Ok(self.torque * dt)
    }
}

impl Traction for MotorPort {
    fn present(&self) -> bool {
        self.connected
    }
    fn torque(&self) -> f64 {
        self.torque
    }
    fn electric_energy(&self) -> f64 {
        self.electric_energy
    }
    /// What the motor FMU reported: the chassis cannot ask it at another voltage (and its bus,
    /// another FMU's pack, keeps the voltage it reported).
    fn settled_power(&self, _: f64, _: f64, _: f64) -> f64 {
        if self.connected {
            self.electric_power
        } else {
            0.0
        }
    }
}

/// The DC link to a battery FMU outside the car: it gives the motors the pack's voltage scaled
/// to their mono-phase equivalent (as the monolithic car's `battery.voltageScale`), and the pack
/// the current that delivers the motors' power at the pack's voltage.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct BusPort {
    // parameters
    pub kind: DcBus,
    pub ideal_voltage: f64,
    pub voltage_scale: f64,
    /// The pack's internal resistance, for the motors' balance against it (0: none).
    pub resistance: f64,
    // inputs, from the battery FMU
    pub battery_voltage: f64,
    pub battery_ocv: f64,
    // output, to the battery FMU
    pub current: f64,
    // states: the energy the pack was asked for (current times voltage at the communication
    // points), against the motors' draw booked in the car's ledger
    pub energy_requested: f64,
}

impl Default for BusPort {
    fn default() -> Self {
        BusPort {
            kind: DcBus::Battery,
            ideal_voltage: 850.0,
            // as the monolithic car: the default pack's nominal 345.6 V stands for 850 V
            voltage_scale: 850.0 / 345.6,
            resistance: 0.0,
            battery_voltage: 345.6,
            battery_ocv: 0.0,
            current: 0.0,
            energy_requested: 0.0,
        }
    }
}

impl BusPort {
    /// The current that delivers `power` (W, positive drawn) at the pack's voltage now.
    pub fn current_for(&self, power: f64) -> Result<f64, String> {
        // An ideal bus, or nothing asked (an importer's first step may show 0 V before the
        // pack's voltage has arrived)
        if self.kind == DcBus::Ideal || power == 0.0 {
            return Ok(0.0);
        }
        if !(self.battery_voltage > 0.0) {
            return Err(format!(
                "battery.voltage = {} V: the pack gives no voltage, so no current can deliver the motors' {:.0} W",
                self.battery_voltage, power
            ));
        }
        Ok(power / self.battery_voltage)
    }
}

impl BusPort {
    /// The source each of `motors` connected motors sees, open-circuit voltage and resistance in
    /// its mono-phase equivalent, when the pack's resistance and open-circuit voltage are known:
    /// the pack's open-circuit voltage, and its resistance as if each motor had a pack of its
    /// own, `motors` times R, so that a motor that takes `dcResistance` balances its own draw
    /// against the pack. Where the motors draw alike (the same motors at one voltage limit) that
    /// is the pack exactly; where they differ, the one whose draw follows the voltage is the one
    /// drawing more, and it sees the pack a little weaker than it is. (Given the other motor's
    /// drop instead, each would see the other's draw a step late, and two motors at their
    /// voltage limit chatter through it.) Otherwise the pack's voltage now, as a stiff bus.
    pub fn source_for(&self, motors: usize) -> (f64, f64) {
        let s = self.voltage_scale;
        if self.kind == DcBus::Battery && self.resistance > 0.0 && self.battery_ocv > 0.0 {
            (s * self.battery_ocv, s * s * self.resistance * motors as f64)
        } else {
            (self.voltage(), 0.0)
        }
    }
}

impl Bus for BusPort {
    fn voltage(&self) -> f64 {
        match self.kind {
            DcBus::Ideal => self.ideal_voltage,
            DcBus::Battery => self.voltage_scale * self.battery_voltage.max(0.0),
        }
    }

    /// The pack is another FMU: it was given the current at the communication point; this
    /// books what that current delivers over the step at the pack's voltage.
    fn deliver(&mut self, _: f64, _: f64, _: f64, _: f64, dt: f64, _: &dyn Env) -> Result<(), StepError> {
        if self.kind == DcBus::Battery {
            self.energy_requested += self.current * self.battery_voltage * dt;
        }
        Ok(())
    }
}
