//! The ElectricChassis FMU: the electric car of chapter 2 without its motors and its battery,
//! for composite cars in which those are other FMUs (ours, or another team's). It is the
//! monolithic ElectricVehicle's own car (`vehicle::electric_car`: reference, driver, torque
//! split, friction brakes, 1-DOF road load, missions, books) with ports in place of the motor
//! places and the DC link (`vehicle::ports`).

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::physics::pm_motor::TMK0175_100;
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::electric_car::*;
use crate::vehicle::ledger::Balance;
use crate::vehicle::machine::ShaftMachine;
use crate::vehicle::ports::{BusPort, MotorPort, BUS_PORT, MOTOR_PORT};
use crate::vehicle::reference::CYCLE_RESOURCES;
use crate::{part, real};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ElectricChassis {
    pub motors: [MotorPort; 2],
    pub bus: BusPort,
    pub car: ElectricCar,
}

impl Default for ElectricChassis {
    /// Configuration 1: one TMK0175-100 (EM1), on the Battery FMU's default pack.
    fn default() -> Self {
        let car = ElectricCar { k_request: TMK0175_100.k_m, ..ElectricCar::default() };
        ElectricChassis {
            motors: [MotorPort::default(), MotorPort::new(false, TMK0175_100.j, TMK0175_100.mass)],
            bus: BusPort::default(),
            car,
        }
    }
}

impl ElectricChassis {
    /// The motors' power now, as the pack is to deliver it: returned power only as far as
    /// `regeneration` says.
    fn pack_power(&self) -> f64 {
        let p: f64 = self.motors.iter().filter(|m| m.connected).map(|m| m.electric_power).sum();
        if p > 0.0 {
            p
        } else {
            self.car.regeneration * p
        }
    }

    /// The chassis' books: the motors' shaft work against the road, the brakes and the kinetic
    /// energy (the motors' and the pack's own books are in their FMUs).
    pub fn balance(&self) -> Balance {
        self.car.body_balance()
    }
}

const PORT_PARAMETERS: &[&str] = &["connected", "J", "mass"];
const PORT_INPUTS: &[&str] = &["torque", "maxTorque", "minTorque", "electricPower"];

static VARS: LazyLock<Vec<Var<ElectricChassis>>> = LazyLock::new(|| {
    type V = ElectricChassis;
    let car = |group: &str| Var::group("", part!(V, car), &CAR, group);
    let bus = |names: &[&str]| Var::children("", part!(V, bus), &BUS_PORT, names);
    let parts = [("EM1", part!(V, motors[0]: MotorPort)), ("EM2", part!(V, motors[1]: MotorPort))];
    let port = |names: &[&str]| -> Vec<Var<V>> {
        parts.iter().flat_map(|(prefix, p)| Var::children(prefix, *p, &MOTOR_PORT, names)).collect()
    };
    let port_output = |k: usize, name: &str, depends: &'static [&'static str]| {
        let (prefix, p) = parts[k];
        Var::child(prefix, p, &MOTOR_PORT, name).depends_on(depends)
    };
    const SPLIT_INPUTS: &[&str] =
        &["EM1.maxTorque", "EM1.minTorque", "EM2.maxTorque", "EM2.minTorque", "speedReference"];
    let mut v = port(PORT_PARAMETERS);
    v.push(
        real!(V, "driver.torquePerAmpere", car.k_request)
            .parameter()
            .unit(&N_M_PER_A)
            .range(0.01, 100.0)
            .describe("N m of total torque per A of the driver's current request: the monolithic car takes EM1's Km (TMK0175-100: 2.02 N m/A)"),
    );
    v.extend(car(groups::PARAMETERS));
    v.extend(bus(&["dcVoltage"]));
    v.extend(car(groups::DRIVER));
    v.extend(bus(&["dcBus", "battery.voltageScale"]));
    v.extend(car(groups::MISSION_AND_INPUTS));
    v.extend(port(PORT_INPUTS));
    v.extend(bus(&["battery.voltage"]));
    v.extend([
        port_output(0, "torqueReference", SPLIT_INPUTS),
        port_output(1, "torqueReference", SPLIT_INPUTS),
        port_output(0, "speed", &[]),
        port_output(1, "speed", &[]),
        port_output(0, "dcVoltage", &["battery.voltage", "battery.openCircuitVoltage"]),
        port_output(1, "dcVoltage", &["battery.voltage", "battery.openCircuitVoltage"]),
    ]);
    v.extend(bus(&["battery.current"]));
    v.extend(car(groups::OUTPUTS));
    v.extend(car(groups::SHAFT));
    v.extend(port(&["electricEnergy"]));
    v.extend(bus(&["energyBattery"]));
    v.extend(car(groups::CALCULATED));
    v.extend(bus(&["battery.resistance", "battery.openCircuitVoltage"]));
    v.extend([
        port_output(0, "dcResistance", &["battery.voltage", "battery.openCircuitVoltage"]),
        port_output(1, "dcResistance", &["battery.voltage", "battery.openCircuitVoltage"]),
    ]);
    v.extend(car(groups::STEP));
    // the pack's power window, shared between the motors
    v.extend(bus(&["battery.maxPower", "battery.minPower"]));
    v.extend([
        port_output(0, "maxElectricPower", &[]),
        port_output(0, "minElectricPower", &[]),
        port_output(1, "maxElectricPower", &[]),
        port_output(1, "minElectricPower", &[]),
    ]);
    v.extend(car(groups::NUMBERS));
    v
});

impl Model for ElectricChassis {
    const INFO: ModelInfo = ModelInfo {
        name: "ElectricChassis",
        identifier: "ElectricChassis",
        description: "The ElectricVehicle without its motors and its battery, for composite cars: driver, torque split, friction brakes, 1-DOF car and DC link, wired to Motor and Battery FMUs (ours or another team's) by physical connectors",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 1180.0,
        default_step: 0.01,
        log_categories: &[],
        documentation: include_str!("electric_chassis.html"),
        resources: CYCLE_RESOURCES,
    };

    /// The chassis alone, its motor played by inputs: 60 N m for 10 s on a 2 % slope, then a
    /// motor that brakes with 30 N m and returns 5 kW.
    const CASES: &'static [Case] = &[Case {
        name: "torque-steps",
        description: "ElectricChassis on its own: the motor's connectors as inputs (60 N m drawing 20 kW for 10 s, then -30 N m returning 5 kW), a 2 % slope, the NEDC as reference",
        start: 0.0,
        stop: 30.0,
        step: 0.1,
        parameters: &[],
        inputs: &[
            Signal { name: "EM1.torque", shape: Steps, points: &[(0.0, 60.0), (10.0, -30.0)] },
            Signal { name: "EM1.maxTorque", shape: Steps, points: &[(0.0, 164.0)] },
            Signal { name: "EM1.minTorque", shape: Steps, points: &[(0.0, -164.0)] },
            Signal { name: "EM1.electricPower", shape: Steps, points: &[(0.0, 20000.0), (10.0, -5000.0)] },
            Signal { name: "battery.voltage", shape: Ramps, points: &[(0.0, 350.0), (30.0, 340.0)] },
            Signal { name: "grade", shape: Steps, points: &[(0.0, 0.02)] },
        ],
        outputs: &[
            "speed", "distance", "EM1.torqueReference", "EM1.speed", "EM1.dcVoltage", "battery.current",
            "energyBus", "energyBattery", "energyGrade", "kineticEnergy",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if !self.motors.iter().any(|m| m.connected) {
            return Err("EM1.connected and EM2.connected are both false: the car needs a motor".into());
        }
        self.car.start_run(env)?;
        let j: f64 = self.motors.iter().map(|m| m.inertia()).sum();
        let mass: f64 = self.motors.iter().filter(|m| m.connected).map(|m| m.mass).sum();
        for m in &mut self.motors {
            m.electric_energy = 0.0;
        }
        self.bus.energy_requested = 0.0;
        self.car.finish_start(j, mass, 0.0);
        self.update_outputs();
        Ok(())
    }

    /// What the motors and the pack are told for the next step: the split the step will make
    /// with the limits and powers the other FMUs reported.
    fn update_outputs(&mut self) {
        self.car.update_outputs();
        let limits = [self.motors[0].limits(), self.motors[1].limits()];
        let (torques, _) = self.car.demand(limits);
        let omega = self.car.driveline.omega;
        let (v_dc, r_dc) = self.bus.source_for(self.motors.iter().filter(|m| m.connected).count());
        for (m, torque) in self.motors.iter_mut().zip(torques) {
            m.torque_reference = torque;
            m.speed = omega;
            (m.dc_voltage, m.dc_resistance) = (v_dc, r_dc);
        }
        // A pack at 0 V fails the next step with the reason; until then the current reads 0.
        self.bus.current = self.bus.current_for(self.pack_power()).unwrap_or(0.0);
    }

    fn max_internal_step(&self) -> f64 {
        self.car.step
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.bus.current = self.bus.current_for(self.pack_power()).map_err(StepError::Error)?;
        self.car.advance(&mut self.motors, &mut self.bus, t, h, env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Resources;
    use crate::test_support::repository_root;
    use crate::vehicle::reference::SpeedSource;

    fn env() -> Resources {
        Resources(repository_root().join("data/cycles"))
    }

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<ElectricChassis>().unwrap();
    }

    #[test]
    fn a_held_motor_torque_accelerates_the_car_as_the_closed_form_says() {
        // 60 N m on a flat road from 30 km/h, the driver's gains 0 (no friction brakes): m_eq dv/dt =
        // T tau / r - F_road(v), integrated exactly enough by RK4 at 1 ms.
        let mut c: ElectricChassis = crate::model::initialized(&env(), |c: &mut ElectricChassis| {
            c.car.reference.source = SpeedSource::Input;
            c.car.reference.input = 30.0 / 3.6;
            (c.car.driver.kp, c.car.driver.ki) = (0.0, 0.0);
        })
        .unwrap();
        c.motors[0].torque = 60.0;
        c.motors[0].electric_power = 10_000.0;
        let dt = c.car.step;
        for k in 0..(10.0 / dt) as usize {
            c.step(k as f64 * dt, dt, &env()).unwrap();
        }
        c.update_outputs();
        let dl = &c.car.driveline;
        let rt = dl.radius_over_ratio();
        let m_eq = dl.j_eq / (rt * rt);
        let a = |v: f64| (60.0 / rt - dl.car.resistances(v, 0.0).total()) / m_eq;
        let (mut v, h) = (30.0 / 3.6, 1e-3);
        for _ in 0..10_000 {
            let (k1, k2) = (a(v), a(v + 0.5 * h * a(v)));
            let k3 = a(v + 0.5 * h * k2);
            let k4 = a(v + h * k3);
            v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        // The chassis books the road load at a mid-step speed predicted with the held torque:
        // second order in its 20 ms step, 1e-5 of the speed here.
        assert!((c.car.out.speed - v).abs() < 1e-5 * v, "{} against {v}", c.car.out.speed);
        // The motor's power held over 10 s, and the pack asked for it at its voltage.
        assert!((c.motors[0].electric_energy - 100_000.0).abs() < 1e-6);
        assert!((c.bus.energy_requested - 100_000.0).abs() < 1e-6, "{}", c.bus.energy_requested);
        assert!((c.bus.current - 10_000.0 / 345.6).abs() < 1e-12);
        // The body's books close to the predictor's error.
        let b = c.balance();
        assert!(b.relative_residual().abs() < 1e-6, "{b}");
    }

    #[test]
    fn the_split_is_the_monolithic_cars_and_returned_power_counts_with_regeneration() {
        let mut c: ElectricChassis = crate::model::initialized(&env(), |c: &mut ElectricChassis| {
            c.motors[1].connected = true;
            c.car.strategy = TorqueSplit::Proportional;
            c.car.regeneration = 0.5;
            c.car.reference.source = SpeedSource::Input;
        })
        .unwrap();
        // The car starts at its first reference speed, 0; then it is asked for 10 m/s.
        c.car.reference.input = 10.0;
        for m in &mut c.motors {
            (m.max_torque, m.min_torque, m.electric_power) = (100.0, -100.0, -4000.0);
        }
        c.motors[1].max_torque = 50.0;
        c.update_outputs();
        // Kp 400 A s/m x 10 m/s x 2.02 N m/A = 8080 N m asked, 150 N m available: in proportion.
        assert_eq!([c.motors[0].torque_reference, c.motors[1].torque_reference], [100.0, 50.0]);
        // Both motors return 4 kW; half of it is stored.
        assert!((c.bus.current + 4000.0 / 345.6).abs() < 1e-12, "{}", c.bus.current);
        c.bus.battery_voltage = 0.0;
        match c.step(0.0, 0.02, &env()) {
            Err(StepError::Error(e)) => assert!(e.contains("battery.voltage = 0 V"), "{e}"),
            other => panic!("a pack at 0 V must fail the step, got {other:?}"),
        }
    }
}
