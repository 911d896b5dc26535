//! The car's motors and battery when they are other FMUs: ports that hold what those FMUs said at
//! the last communication point and what the car tells them next. Only physical quantities cross
//! a port (shaft torque and speed, DC voltage, current and power), in SI units and this project's
//! signs (torque positive driving, current positive discharging, power positive drawn), so that
//! another team's motor or battery FMU can take our models' place.

use crate::model::{Env, StepError};
use crate::physics::pm_motor::TMK0175_100;
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::dc_link::DcBus;
use crate::vehicle::machine::{BeltMotor, Crank, Pack};
use crate::vehicle::machine::{Bus, Traction};
use crate::vehicle::machine::{Limits, PowerWindow, ShaftMachine, Surroundings};
use crate::{boolean, enumeration, real};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

/// A machine's torque on the shaft when the machine is another FMU, which holds the command it
/// was given at a communication point over the whole step that follows and reports what it gave
/// a step later. Over a step the shaft gets the torque the machine gives for the command it
/// holds, predicted from what it reported (its limits, its full load), plus the payback of the
/// last step's difference: what the machine reported it gave over that step less what was
/// predicted for it. So the chassis drives with the machine's response to its command without waiting a
/// step for it, and over a run the shaft gets the machine's own impulse: only the last step's
/// difference is left unpaid.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Held {
    /// Impulse of the predicted torque since the communication point, N m s, and over how long, s.
    given: f64,
    time: f64,
    /// The same at the last communication point, for the step the machine reports next.
    closed: Option<(f64, f64)>,
    /// The payback of the last difference, as a torque, and the time it still runs.
    payback: f64,
    remaining: f64,
}

impl Held {
    /// At a communication point: the step just ended is the one the machine reports next.
    pub fn close(&mut self) {
        self.closed = Some((self.given, self.time));
        (self.given, self.time) = (0.0, 0.0);
    }

    /// The torque over the next `dt`: `predicted` for the command held, plus the payback of the
    /// difference between `reported` (the machine's torque over the last step) and what the
    /// shaft got over it, spread over a step as long.
    pub fn torque(&mut self, predicted: f64, reported: f64, dt: f64) -> f64 {
        if let Some((given, time)) = self.closed.take() {
            if time > 0.0 {
                (self.payback, self.remaining) = ((reported * time - given) / time, time);
            }
        }
        let mut torque = predicted;
        if self.remaining > 0.0 {
            let share = dt.min(self.remaining);
            torque += self.payback * share / dt;
            self.remaining -= share;
        }
        // the prediction's impulse alone: the payback already answers for the step before
        self.given += predicted * dt;
        self.time += dt;
        torque
    }
}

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
    pub temperature: f64,
    // outputs, to the motor FMU
    pub torque_reference: f64,
    pub speed: f64,
    pub dc_voltage: f64,
    pub dc_resistance: f64,
    /// What the pack lets this motor draw and return (to the Motor FMU's max/minElectricPower).
    pub max_electric_power: f64,
    pub min_electric_power: f64,
    // states
    pub electric_energy: f64,
    /// What the motor dissipated: its electric power less its shaft power, held over each step.
    pub losses: f64,
    /// Whether the port holds its command from one communication point to the next and gives
    /// the torque the motor will give for it (`Held`), as the hybrid's chassis does; otherwise
    /// the torque the motor reported, and the car's last command goes out.
    pub hold: bool,
    pub held: Held,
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
            temperature: crate::units::ZERO_CELSIUS + 20.0,
            torque_reference: 0.0,
            speed: 0.0,
            dc_voltage: 0.0,
            dc_resistance: 0.0,
            max_electric_power: PowerWindow::UNLIMITED.max,
            min_electric_power: PowerWindow::UNLIMITED.min,
            electric_energy: 0.0,
            losses: 0.0,
            hold: false,
            held: Held::default(),
        }
    }

    /// The command the motor is told at a communication point: its torque reference and the
    /// power the pack lets it draw and return.
    pub fn command(&mut self, torque: f64, window: PowerWindow) {
        if self.connected {
            self.torque_reference = torque;
            (self.max_electric_power, self.min_electric_power) = (window.max, window.min);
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
            Limits::new(self.max_torque, self.min_torque)
        } else {
            Limits::default()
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
    /// power it reported at the communication point. The torque asked is what the motor is told
    /// next.
    fn drive(
        &mut self,
        torque: f64,
        at: Surroundings,
        _: f64,
        dt: f64,
        _: &dyn Env,
    ) -> Result<f64, StepError> {
        if !self.connected {
            return Ok(0.0);
        }
        self.electric_energy += self.electric_power * dt;
        self.losses += (self.electric_power - self.torque * at.omega) * dt;
        if self.hold {
            // the reference it holds, within the limits it reported
            let predicted = self.torque_reference.clamp(self.min_torque.min(0.0), self.max_torque.max(0.0));
            return Ok(self.held.torque(predicted, self.torque, dt) * dt);
        }
        self.command(torque, at.power);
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

impl BeltMotor for MotorPort {
    /// What the motor FMU reported it can give (its maxTorque, within the window it was told).
    fn starter_torque(&self) -> f64 {
        if self.connected {
            self.max_torque
        } else {
            0.0
        }
    }
    fn temperature(&self) -> f64 {
        self.temperature
    }
    fn losses(&self) -> f64 {
        self.losses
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
    pub battery_soc: f64,
    pub battery_temperature: f64,
    /// What the pack allows now (from the Battery FMU's maxPower and minPower; unlimited when
    /// not connected).
    pub battery_max_power: f64,
    pub battery_min_power: f64,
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
            battery_soc: 0.7,
            battery_temperature: crate::units::ZERO_CELSIUS + 20.0,
            battery_max_power: PowerWindow::UNLIMITED.max,
            battery_min_power: PowerWindow::UNLIMITED.min,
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
    fn power_window(&self) -> PowerWindow {
        match self.kind {
            DcBus::Ideal => PowerWindow::UNLIMITED,
            DcBus::Battery => PowerWindow { max: self.battery_max_power, min: self.battery_min_power },
        }
    }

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

impl Pack for BusPort {
    fn soc(&self) -> f64 {
        self.battery_soc
    }
    fn temperature(&self) -> f64 {
        self.battery_temperature
    }
}

/// The hybrid's engine when it is an FMU outside the car: what it reported at the last
/// communication point (its torque, and what the strategy needs to decide the next: its full
/// load, its over-running torque and its torque of best efficiency), and what the car tells it
/// (throttle, speed, on or off).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EnginePort {
    // parameters: what it adds to the crankshaft, and below which speed it cannot run
    pub inertia: f64,
    pub idle_speed: f64,
    // inputs, from the engine FMU
    pub torque: f64,
    pub full_load_torque: f64,
    pub overrun_torque: f64,
    pub best_torque: f64,
    // outputs, to the engine FMU
    pub throttle: f64,
    pub speed: f64,
    pub on: bool,
    // state: the torque on the crankshaft against the engine's (`Held`)
    pub held: Held,
}

impl Default for EnginePort {
    /// The Engine FMU's default engine.
    fn default() -> Self {
        let e = crate::models::engine::EngineFmu::default();
        EnginePort {
            inertia: e.inertia,
            idle_speed: e.idle_speed,
            torque: 0.0,
            full_load_torque: 0.0,
            overrun_torque: 0.0,
            best_torque: 0.0,
            throttle: 0.0,
            speed: 0.0,
            on: false,
            held: Held::default(),
        }
    }
}

impl EnginePort {
    /// The throttle that asks `torque` of the full load the engine reported, told at a
    /// communication point (its on/off state is told as the car starts or stops it).
    pub fn command(&mut self, torque: f64) {
        let full = self.full_load_torque;
        self.throttle = if torque > 0.0 && full > 0.0 { (torque / full).min(1.0) } else { 0.0 };
    }

    /// What the Engine FMU gives for the throttle and state it holds, from what it reported:
    /// the throttle's share of its full load; closed, its over-running torque above idle and
    /// nothing at or below; off, its over-running torque.
    fn predicted(&self) -> f64 {
        if !self.on {
            self.overrun_torque
        } else if self.throttle > 0.0 {
            self.throttle * self.full_load_torque
        } else if self.speed > self.idle_speed {
            self.overrun_torque
        } else {
            0.0
        }
    }
}

impl ShaftMachine for EnginePort {
    fn limits(&self) -> Limits {
        Limits::new(if self.on { self.full_load_torque } else { 0.0 }, self.overrun_torque)
    }

    fn inertia(&self) -> f64 {
        self.inertia
    }

    /// The engine FMU runs on its own with the throttle it was told at the communication point
    /// (`command`): over the car's step it gives what it gives for that throttle (`Held`); a
    /// torque asked between communication points changes nothing it is told.
    fn drive(&mut self, _: f64, _: Surroundings, _: f64, dt: f64, _: &dyn Env) -> Result<f64, StepError> {
        Ok(self.held.torque(self.predicted(), self.torque, dt) * dt)
    }
}

impl Crank for EnginePort {
    fn idle_speed(&self) -> f64 {
        self.idle_speed
    }
    /// At the speed of the last communication point: the engine FMU was asked there.
    fn full_load(&self, _: f64) -> f64 {
        self.full_load_torque
    }
    fn overrun(&mut self, _: f64) -> f64 {
        self.overrun_torque
    }
    /// The engine's unbounded best point held within [lo, hi]: the bounded best where the
    /// efficiency at a fixed speed has one peak over torque, as on the shipped map up to about
    /// 4800 rpm (above, 0.7 % of BSFC at most; the monolithic car searches within [lo, hi]).
    fn best_torque_within(&self, _: f64, lo: f64, hi: f64) -> f64 {
        self.best_torque.max(lo).min(hi)
    }
    fn running(&self) -> bool {
        self.on
    }
    fn set_running(&mut self, on: bool) {
        self.on = on;
    }
    fn start_running(&mut self, on: bool) {
        self.on = on;
    }
}

/// A motor port's variables, `<place>.<name>` in a chassis: the names of the Motor FMU's
/// connectors they are wired to.
pub static MOTOR_PORT: LazyLock<Vec<Var<MotorPort>>> = LazyLock::new(|| {
    type P = MotorPort;
    vec![
            boolean!(P, "connected", connected)
                .parameter()
                .describe("Whether a motor is connected at this place"),
            real!(P, "J", inertia)
                .parameter()
                .unit(&KG_M2)
                .range(0.0, 10.0)
                .describe("Inertia of the connected motor's rotor, on the shaft"),
            real!(P, "mass", mass)
                .parameter()
                .unit(&KILOGRAM)
                .range(0.0, 1000.0)
                .describe("Mass of the connected motor"),
            real!(P, "torque", torque)
                .input()
                .unit(&NEWTON_METRE)
                .range(-10000.0, 10000.0)
                .describe("Torque the motor gives the shaft, positive driving (from the Motor FMU's torque)"),
            real!(P, "maxTorque", max_torque)
                .input()
                .unit(&NEWTON_METRE)
                .range(-10000.0, 10000.0)
                .describe("Largest driving torque the motor can give now (from the Motor FMU's maxTorque)"),
            real!(P, "minTorque", min_torque)
                .input()
                .unit(&NEWTON_METRE)
                .range(-10000.0, 10000.0)
                .describe("Largest braking torque, negative (from the Motor FMU's minTorque)"),
            real!(P, "electricPower", electric_power).input().display(&WATT, "kW").range(-1e6, 1e6).describe(
                "Electric power the motor draws, positive drawn (from the Motor FMU's electricPower)",
            ),
            real!(P, "torqueReference", torque_reference)
                .output()
                .unit(&NEWTON_METRE)
                .describe("Torque the driver's split asks of the motor (to the Motor FMU's torqueReference)"),
            real!(P, "speed", speed)
                .output()
                .display(&RAD_PER_SECOND, "rpm")
                .describe("Shaft speed (to the Motor FMU's speed)"),
            real!(P, "dcVoltage", dc_voltage).output().unit(&VOLT).describe(
                "Voltage at the motor's inverter, mono-phase equivalent (to the Motor FMU's dcVoltage)",
            ),
            real!(P, "dcResistance", dc_resistance)
            .output()
            .unit(&OHM)
            .describe("Resistance of the source behind dcVoltage, mono-phase equivalent (to the Motor FMU's dcResistance): voltageScale^2 battery.resistance times the number of connected motors, and dcVoltage is then voltageScale times the pack's open-circuit voltage; 0 and the pack's voltage when battery.resistance is 0 or battery.openCircuitVoltage is not connected"),
        real!(P, "electricEnergy", electric_energy)
                .output()
                .display(&JOULE, "Wh")
                .describe("Electric energy the motor drew, its electricPower held over each step"),
        real!(P, "temperature", temperature)
            .input()
            .display(&KELVIN, "degC")
            .range(0.0, 673.15)
            .describe("Temperature of the motor (from the Motor FMU's temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)"),
        real!(P, "maxElectricPower", max_electric_power)
            .output()
            .display(&WATT, "kW")
            .describe("Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU's maxElectricPower)"),
        real!(P, "minElectricPower", min_electric_power)
            .output()
            .display(&WATT, "kW")
            .describe("Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU's minElectricPower)"),
        ]
});

/// The DC link's variables, named as in a chassis (the battery's connectors as
/// `battery.<Battery FMU name>`).
pub static BUS_PORT: LazyLock<Vec<Var<BusPort>>> = LazyLock::new(|| {
    type B = BusPort;
    vec![
        real!(B, "dcVoltage", ideal_voltage)
            .parameter()
            .unit(&VOLT)
            .range(1.0, 10000.0)
            .describe("Voltage of the ideal DC bus (dcBus = ideal), mono-phase equivalent"),
        enumeration!(B, "dcBus", kind).parameter()
            .describe("The battery FMU at battery.voltage, or an ideal bus at dcVoltage (battery.current then stays 0)"),
        real!(B, "battery.voltageScale", voltage_scale).parameter().unit(&ONE).range(0.01, 100.0)
            .describe("Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)"),
        real!(B, "battery.voltage", battery_voltage)
            .input()
            .unit(&VOLT)
            .range(0.0, 10000.0)
            .describe("Terminal voltage of the pack (from the Battery FMU's voltage)"),
        real!(B, "battery.current", current)
            .output()
            .unit(&AMPERE)
            .depends_on(&["EM1.electricPower", "EM2.electricPower", "battery.voltage"])
            .describe("Current the pack is to give, positive discharging: the motors' power (returned power times 'regeneration') over battery.voltage (to the Battery FMU's current)"),
        real!(B, "energyBattery", energy_requested)
            .output()
            .display(&JOULE, "Wh")
            .describe("Energy asked of the pack: battery.current times battery.voltage over each step"),
        real!(B, "battery.resistance", resistance)
            .parameter()
            .unit(&OHM)
            .range(0.0, 100.0)
            .describe("Internal resistance of the pack, with which the motors balance their draw against it (the SSP files set the Battery FMU's pack.resistance); 0: the motors see the pack's voltage of the last communication point"),
        real!(B, "battery.openCircuitVoltage", battery_ocv)
            .input()
            .unit(&VOLT)
            .range(0.0, 10000.0)
            .describe("Open-circuit voltage of the pack (from the Battery FMU's openCircuitVoltage); 0 when not connected"),
        real!(B, "battery.SOC", battery_soc)
            .input()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("State of charge of the pack (from the Battery FMU's SOC), for the limits that depend on it"),
        real!(B, "battery.temperature", battery_temperature)
            .input()
            .display(&KELVIN, "degC")
            .range(0.0, 673.15)
            .describe("Temperature of the pack (from the Battery FMU's temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)"),
        real!(B, "battery.maxPower", battery_max_power)
            .input()
            .display(&WATT, "kW")
            .range(0.0, PowerWindow::UNLIMITED.max)
            .describe("Largest power the pack can give now (from the Battery FMU's maxPower); 1 GW, no limit, when not connected"),
        real!(B, "battery.minPower", battery_min_power)
            .input()
            .display(&WATT, "kW")
            .range(PowerWindow::UNLIMITED.min, 0.0)
            .describe("Largest power it can take now, negative (from the Battery FMU's minPower); -1 GW, no limit, when not connected"),
    ]
});

/// An engine port's variables, `engine.<name>` in a chassis: the names of the Engine FMU's
/// connectors they are wired to.
pub static ENGINE_PORT: LazyLock<Vec<Var<EnginePort>>> = LazyLock::new(|| {
    type E = EnginePort;
    vec![
        real!(E, "J", inertia)
            .parameter()
            .unit(&KG_M2)
            .range(0.0, 10.0)
            .describe("Inertia of the connected engine, on the crankshaft (the Engine FMU's inertia)"),
        real!(E, "idleSpeed", idle_speed)
            .parameter()
            .display(&RAD_PER_SECOND, "rpm")
            .range(1.0, 1000.0)
            .describe("Idle speed of the connected engine (the Engine FMU's idle.speed): below it the engine is cranked, declutched"),
        real!(E, "torque", torque)
            .input()
            .unit(&NEWTON_METRE)
            .range(-10000.0, 10000.0)
            .describe("Brake torque the engine gives the crankshaft, negative over-running (from the Engine FMU's torque)"),
        real!(E, "fullLoadTorque", full_load_torque)
            .input()
            .unit(&NEWTON_METRE)
            .range(0.0, 10000.0)
            .describe("Wide-open-throttle torque, running or not (from the Engine FMU's fullLoadTorque)"),
        real!(E, "overrunTorque", overrun_torque)
            .input()
            .unit(&NEWTON_METRE)
            .range(-10000.0, 0.0)
            .describe("Torque with which the engine resists being turned, throttle closed or off (from the Engine FMU's overrunTorque)"),
        real!(E, "bestTorque", best_torque)
            .input()
            .unit(&NEWTON_METRE)
            .range(0.0, 10000.0)
            .describe("Torque of best efficiency at this speed (from the Engine FMU's bestTorque); the full hybrids hold it within what the motor can balance"),
        real!(E, "throttle", throttle)
            .output()
            .display(&ONE, "%")
            .describe("Throttle the strategy asks of the engine: its torque over fullLoadTorque (to the Engine FMU's throttle)"),
        real!(E, "speed", speed)
            .output()
            .display(&RAD_PER_SECOND, "rpm")
            .describe("Crankshaft speed (to the Engine FMU's speed)"),
        boolean!(E, "engineOn", on)
            .output()
            .describe("Whether the strategy runs the engine (to the Engine FMU's engineOn): false when start&stop switches it off"),
    ]
});
