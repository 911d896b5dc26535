//! The HybridChassis FMU: the parallel hybrid of chapter 3 without its engine, its motor and its
//! battery, for composite cars in which those are other FMUs (ours, or another team's). It is
//! the monolithic HybridVehicle's own car (`vehicle::hybrid_car`: shifting driver, strategies,
//! fuzzy limits, clutch and launch control, belt, gearbox, road, books) with ports in place of
//! the Engine, Motor and Battery models (`vehicle::ports`).

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{join_resources, Env, Model, ModelInfo, ResourceList, StepError};
use crate::part;
use crate::physics::pm_motor::TMK0175_050;
use crate::variables::Var;
use crate::vehicle::dc_link::{DcBus, DcLink};
use crate::vehicle::hybrid_car::*;
use crate::vehicle::ledger::Balance;
use crate::vehicle::machine::Bus;
use crate::vehicle::ports::{BusPort, EnginePort, Held, MotorPort, BUS_PORT, ENGINE_PORT, MOTOR_PORT};
use crate::vehicle::reference::CYCLE_RESOURCES;
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HybridChassis {
    pub engine: EnginePort,
    pub motor: MotorPort,
    pub bus: BusPort,
    pub car: HybridCar,
    /// The decision taken at the last communication point, which the machines were told and
    /// the next step drives with.
    pub decided: Option<Decision>,
}

impl Default for HybridChassis {
    /// The HybridVehicle's defaults: the Engine FMU's engine, a TMK0175-050 on the belt, a pack
    /// whose nominal voltage stands for the motor's 850 V.
    fn default() -> Self {
        let bus = BusPort { voltage_scale: DcLink::default().voltage_scale, ..BusPort::default() };
        HybridChassis {
            engine: EnginePort::default(),
            motor: MotorPort { hold: true, ..MotorPort::new(true, TMK0175_050.j, TMK0175_050.mass) },
            bus,
            car: HybridCar::default(),
            decided: None,
        }
    }
}

impl HybridChassis {
    /// The chassis' books: the machines' shaft work against the belt, the crankshaft, the
    /// clutch, the gearbox, the road and the brakes (the machines' and the pack's own books are
    /// in their FMUs).
    pub fn balance(&self) -> Balance {
        self.car.shaft_balance()
    }

    /// The current that delivers the motor's power at the pack's voltage.
    fn pack_current(&self) -> Result<f64, String> {
        self.bus.current_for(self.motor.electric_power)
    }
}

static VARS: LazyLock<Vec<Var<HybridChassis>>> = LazyLock::new(|| {
    type V = HybridChassis;
    let car = |group: &str| Var::group("", part!(V, car), &HYBRID_CAR, group);
    let engine = |names: &[&str]| Var::children("engine", part!(V, engine), &ENGINE_PORT, names);
    let motor = |names: &[&str]| Var::children("EM", part!(V, motor), &MOTOR_PORT, names);
    let bus = |names: &[&str]| Var::children("", part!(V, bus), &BUS_PORT, names);
    let mut v = car(groups::STRATEGY);
    v.extend(engine(&["J", "idleSpeed"]));
    v.extend(motor(&["J", "mass"]));
    v.extend(car(groups::PARAMETERS));
    v.extend(bus(&["battery.voltageScale"]));
    v.extend(car(groups::SIGNALS));
    v.extend(engine(&["torque", "fullLoadTorque", "overrunTorque", "bestTorque"]));
    v.extend(motor(&["torque", "maxTorque", "minTorque", "electricPower", "temperature"]));
    v.extend(bus(&["battery.voltage", "battery.SOC", "battery.temperature"]));
    v.extend(engine(&["throttle", "engineOn"]));
    v.extend(
        car(groups::ENGINE_SPEED)
            .into_iter()
            .map(|s| s.describe("Crankshaft speed (to the Engine FMU's speed)")),
    );
    v.extend(motor(&["torqueReference"]));
    v.extend(motor(&["speed"]).into_iter().map(|s| {
        s.describe("Motor shaft speed, the crankshaft's over belt.ratio (to the Motor FMU's speed)")
    }));
    v.extend(motor(&["dcVoltage"]).into_iter().map(|s| {
        s.depends_on(&["battery.voltage"])
            .describe("battery.voltage times battery.voltageScale, the pack as the motor's inverter sees it (to the Motor FMU's dcVoltage)")
    }));
    v.extend(bus(&["battery.current"]).into_iter().map(|s| {
        s.depends_on(&["EM.electricPower", "battery.voltage"])
            .describe("Current the pack is to give, positive discharging: the motor's power over battery.voltage (to the Battery FMU's current)")
    }));
    v.extend(car(groups::MACHINE_ENERGIES));
    v.extend(car(groups::ROAD_ENERGIES));
    v.extend(car(groups::SHAFTS));
    v.extend(motor(&["electricEnergy"]));
    v.extend(bus(&["energyBattery"]));
    v.extend(car(groups::RESULTS));
    v.extend(car(groups::DRIVELINE));
    // the pack's power window, through the fuzzy factors, to the motor
    v.extend(bus(&["battery.maxPower", "battery.minPower"]));
    v.extend(motor(&["maxElectricPower", "minElectricPower"]));
    v.extend(car(groups::NUMBERS));
    v
});

/// The cycles and the example gearbox table.
const CHASSIS_RESOURCES: ResourceList =
    &join_resources::<{ CYCLE_RESOURCES.len() + GEARBOX_RESOURCES.len() }>(&[
        CYCLE_RESOURCES,
        GEARBOX_RESOURCES,
    ]);

impl Model for HybridChassis {
    const INFO: ModelInfo = ModelInfo {
        name: "HybridChassis",
        identifier: "HybridChassis",
        description: "The HybridVehicle without its engine, motor and battery, for composite cars: shifting driver, torque-split strategies, fuzzy limits, clutch, belt, gearbox and 1-DOF car, wired to Engine, Motor and Battery FMUs (ours or another team's) by physical connectors",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 1180.0,
        default_step: 0.01,
        log_categories: &[],
        documentation: include_str!("hybrid_chassis.html"),
        resources: CHASSIS_RESOURCES,
    };

    /// The chassis alone, its machines played by inputs: an engine that gives 60 N m of its
    /// 100 N m for 20 s, then nothing, the motor helping with 10 N m, then braking with 5 N m, on
    /// a pack at 350 V and SOC 0.7. Inputs that answer no command: the chassis' predictions of
    /// the machines' torques are paid back to what the inputs say, a step late.
    const CASES: &'static [Case] = &[Case {
        name: "torque-steps",
        description: "HybridChassis on its own: the engine's and the motor's connectors as inputs (60 N m and 10 N m drawing 2 kW for 20 s, then 0 N m and -5 N m returning 1 kW), the pack at 350 V, the NEDC as reference; the chassis gives the crankshaft what the machines would give for its commands and pays back, a step later, what they report otherwise (here: inputs that answer no command)",
        start: 0.0,
        stop: 40.0,
        step: 0.1,
        parameters: &[],
        inputs: &[
            Signal { name: "engine.torque", shape: Steps, points: &[(0.0, 60.0), (20.0, 0.0)] },
            Signal { name: "engine.fullLoadTorque", shape: Steps, points: &[(0.0, 100.0)] },
            Signal { name: "engine.overrunTorque", shape: Steps, points: &[(0.0, -10.0)] },
            Signal { name: "engine.bestTorque", shape: Steps, points: &[(0.0, 70.0)] },
            Signal { name: "EM.torque", shape: Steps, points: &[(0.0, 10.0), (20.0, -5.0)] },
            Signal { name: "EM.maxTorque", shape: Steps, points: &[(0.0, 41.0)] },
            Signal { name: "EM.minTorque", shape: Steps, points: &[(0.0, -41.0)] },
            Signal { name: "EM.electricPower", shape: Steps, points: &[(0.0, 2000.0), (20.0, -1000.0)] },
            Signal { name: "battery.voltage", shape: Steps, points: &[(0.0, 350.0)] },
            Signal { name: "battery.SOC", shape: Steps, points: &[(0.0, 0.7)] },
        ],
        outputs: &[
            "speed", "clutchTorque", "engine.speed", "EM.speed", "engine.throttle", "EM.torqueReference", "battery.current",
            "energyEngineShaft", "energyMotorShaft", "energyClutchSlip",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        self.bus.kind = DcBus::Battery;
        self.car.prepare(env)?;
        self.car.step = self.car.transient_step();
        (self.decided, self.engine.held, self.motor.held) = (None, Held::default(), Held::default());
        let mass = self.motor.mass;
        (self.motor.electric_energy, self.motor.losses, self.bus.energy_requested) = (0.0, 0.0, 0.0);
        self.car.finish_start(&mut self.engine, &self.motor, mass);
        self.update_outputs();
        Ok(())
    }

    /// What the machines and the pack are told for the next step: the engine's throttle and
    /// state and the motor's torque and power window as the car decides them now, at the
    /// communication point, from what the machines and the pack last said (once per point: the
    /// next step drives with that decision); the speeds now, and the current that delivers the
    /// motor's power.
    fn update_outputs(&mut self) {
        self.car.update_outputs();
        if self.decided.is_none() {
            // for a step as long as the internal one (the host's step, not known yet, is split so)
            let (t, dt) = (to_the_nanosecond(self.car.now), self.car.transient_step());
            let d = self.car.decide(&mut self.engine, &self.motor, &self.bus, t, dt, None);
            let (engine, motor) = d.machine_torques();
            self.engine.command(engine);
            let window = self.car.motor_window(self.bus.power_window(), d.factors());
            self.motor.command(self.car.belt.to_motor(motor), window);
            self.engine.held.close();
            self.motor.held.close();
            self.decided = Some(d);
        }
        let omega = self.car.driveline.omega;
        self.engine.speed = omega;
        self.motor.speed = omega / self.car.belt.ratio;
        self.motor.dc_voltage = self.bus.voltage();
        // A pack at 0 V fails the next step with the reason; until then the current reads 0.
        self.bus.current = self.pack_current().unwrap_or(0.0);
    }

    // The transient step everywhere: the chassis decides once per communication point, for a
    // step it cannot lengthen where the car cruises (the machines are other FMUs).
    fn max_internal_step(&self) -> f64 {
        self.car.transient_step()
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.bus.current = self.pack_current().map_err(StepError::Error)?;
        let (engine, motor, bus) = (&mut self.engine, &mut self.motor, &mut self.bus);
        match self.decided.take() {
            Some(d) => self.car.drive(&d, engine, motor, bus, t, h, env),
            None => self.car.advance(engine, motor, bus, t, h, env),
        }
    }
}

/// A communication point's time to the nanosecond, as libcosim counts it: a master that adds its
/// steps in floating point reaches a cycle's corner an ulp early or late (11.000000000000002 s for
/// the NEDC's first start in fmucontainer), and a decision taken there would move by a step from
/// one master to the other.
fn to_the_nanosecond(t: f64) -> f64 {
    (t * 1e9).round() / 1e9
}

// These tests gather the FMU's resources (or characterize a motor) with the build tools.
#[cfg(all(test, feature = "tools"))]
mod tests {
    use super::*;
    use crate::model::{step_over, Resources};
    use crate::models::battery::BatteryFmu;
    use crate::models::engine::EngineFmu;
    use crate::models::hybrid_vehicle::HybridVehicle;
    use crate::models::motor::{MotorFmu, MotorType};
    use crate::vehicle::hybrid_strategy::HybridStrategy;

    fn env() -> Resources {
        Resources(crate::tools::packaging::spec("HybridVehicle").unwrap().resource_dir().unwrap())
    }

    #[test]
    fn the_chassis_steps_at_the_strategys_transient_step_everywhere_and_says_so() {
        use crate::vehicle::hybrid_car::HybridCar;
        for st in
            [HybridStrategy::PureIce, HybridStrategy::FullHybrid, HybridStrategy::FullHybridNoRegeneration]
        {
            let c =
                crate::model::initialized(&env(), |c: &mut HybridChassis| c.car.split.strategy = st).unwrap();
            assert_eq!(c.car.step, HybridCar::automatic_transient_step(st), "{st:?}");
            assert_eq!(c.max_internal_step(), c.car.step, "{st:?}");
        }
    }

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<HybridChassis>().unwrap();
    }

    /// The composite in one process: the chassis and the Engine, Motor and Battery models, each
    /// stepped over `h` from the others' values at the step's start (Jacobi, as libcosim and
    /// fmpy run the system files), wired as the SSP file wires them.
    struct Composite {
        chassis: HybridChassis,
        engine: EngineFmu,
        motor: MotorFmu,
        battery: BatteryFmu,
    }

    impl Composite {
        fn new(strategy: HybridStrategy) -> Composite {
            let mono = HybridVehicle::default();
            let env = env();
            let chassis = crate::model::initialized(&env, |c: &mut HybridChassis| {
                c.car.split.strategy = strategy;
                c.bus.voltage_scale = mono.dc.voltage_scale;
            })
            .unwrap();
            let engine = crate::model::initialized(&env, |e: &mut EngineFmu| {
                e.on = chassis.engine.on;
                e.omega = chassis.engine.speed;
            })
            .unwrap();
            let motor = crate::model::initialized(&env, |m: &mut MotorFmu| {
                m.motor_type = MotorType::Tmk0175_050;
                m.internal_step = mono.car.step_length();
            })
            .unwrap();
            let battery = crate::model::initialized(&env, |b: &mut BatteryFmu| {
                *b = mono.dc.battery.clone();
            })
            .unwrap();
            Composite { chassis, engine, motor, battery }
        }

        /// Each FMU's outputs, as its last step left them, to the others' inputs.
        fn exchange(&mut self) {
            let (c, e, m, b) = (&mut self.chassis, &mut self.engine, &mut self.motor, &mut self.battery);
            (e.throttle, e.omega, e.on) = (c.engine.throttle, c.engine.speed, c.engine.on);
            (m.torque_ref, m.omega, m.v_dc) = (c.motor.torque_reference, c.motor.speed, c.motor.dc_voltage);
            (m.p_max, m.p_min) = (c.motor.max_electric_power, c.motor.min_electric_power);
            b.current = c.bus.current;
            let p = &mut c.engine;
            (p.torque, p.full_load_torque, p.overrun_torque, p.best_torque) =
                (e.out.torque, e.reach.full_load, e.reach.overrun, e.reach.best);
            let q = &mut c.motor;
            (q.torque, q.max_torque, q.min_torque, q.electric_power, q.temperature) =
                (m.out.torque, m.out.max_torque, m.out.min_torque, m.out.p_elec, m.theta);
            (c.bus.battery_voltage, c.bus.battery_soc, c.bus.battery_temperature) =
                (b.voltage, b.soc, b.temperature);
            (c.bus.battery_max_power, c.bus.battery_min_power) = (b.window.max, b.window.min);
        }

        fn run(&mut self, until: f64, h: f64) {
            let env = env();
            // At the start, as an importer's initialization: each FMU's outputs for the others'
            // start values.
            self.exchange();
            self.engine.update_outputs();
            self.motor.update_outputs();
            self.battery.update_outputs();
            self.exchange();
            self.chassis.update_outputs();
            self.exchange();
            for k in 0..(until / h).round() as usize {
                let t = k as f64 * h;
                step_over(&mut self.chassis, t, h, &env).unwrap();
                step_over(&mut self.engine, t, h, &env).unwrap();
                step_over(&mut self.motor, t, h, &env).unwrap();
                step_over(&mut self.battery, t, h, &env).unwrap();
                self.exchange();
            }
        }
    }

    /// The composite against the monolithic car at the composite's communication step as its
    /// internal step, so that the difference is what the co-simulation adds (measured on the
    /// NEDC; the Engine, the Motor and the pack as the SSP files have them):
    ///
    /// | strategy | step | fuel | charge-corrected fuel | SOC at the end | engine starts |
    /// |---|---|---|---|---|---|
    /// | simple hybrid | 10 ms | -0.02 % | -0.01 % | 0.5842 against 0.5843 | 9 / 9 |
    /// | | 5 ms | -0.00 % | +0.00 % | 0.5842 against 0.5844 | 9 / 9 |
    /// | | 20 ms (not tested) | -0.05 % | -0.04 % | 0.5841 against 0.5843 | 9 / 9 |
    /// | full hybrid | 10 ms | -0.08 % | -0.05 % | 0.6016 against 0.6023 | 30 / 31 |
    /// | | 5 ms | -0.07 % | -0.05 % | 0.6018 against 0.6023 | 30 / 31 |
    /// | | 20 ms (not tested) | -0.09 % | -0.05 % | 0.6014 against 0.6022 | 30 / 31 |
    ///
    /// The full hybrid's composite misses one start of the 31 (a request that grazes the
    /// transition band's edge for a moment, which the machines' values held over a
    /// communication step do not reach): 5e-4 of charge-corrected fuel, held to 1e-3 at 5 ms.
    /// (docs/composites.md has 20 ms, and the same runs in fmpy, libcosim and Ecos.)
    ///
    /// The chassis decides at each communication point (what the machines are told is what it
    /// drives with next) and gives the crankshaft the torques the machines give for what they
    /// hold (`ports::Held`); before, with the commands of its last internal step going out and
    /// the machines' torques of the step before coming in, the same runs were -0.59 % and +0.63 %
    /// of fuel at 10 ms, the full hybrid with 47 engine starts (breaking either half brings
    /// that back: the test fails). Below the car's own step the composite runs a shorter one
    /// than the monolithic car and parts from it as the car itself does (at 1 ms: +0.3 % of
    /// charge-corrected fuel).
    #[test]
    fn the_composite_gives_the_monolithic_hybrids_fuel_and_its_books_close() {
        use crate::models::hybrid_vehicle::charge_corrected_fuel;
        let env = env();
        for st in [HybridStrategy::SimpleHybrid, HybridStrategy::FullHybrid] {
            // at 10 ms the bounds (1 % of fuel, 0.5 % charge-corrected); at 5 ms a tenth
            for (h, fuel_tolerance, corrected_tolerance) in [(0.005, 1e-3, 1e-3), (0.01, 1e-2, 5e-3)] {
                // the monolithic car at the composite's step: what the co-simulation adds alone
                let mut mono = crate::model::initialized(&env, |v: &mut HybridVehicle| {
                    v.car.split.strategy = st;
                    v.car.internal_step = h;
                })
                .unwrap();
                for k in 0..(1180.0 / h).round() as usize {
                    mono.step(k as f64 * h, h, &env).unwrap();
                }
                mono.update_outputs();
                let (fuel_mono, corrected_mono, soc_mono) =
                    (mono.engine.fuel_mass, mono.out.corrected_fuel, mono.dc.battery.soc);
                let mut c = Composite::new(st);
                c.run(1180.0, h);
                let fuel = c.engine.fuel_mass;
                let corrected = charge_corrected_fuel(&c.engine, c.battery.energy_chemical);
                let soc = c.battery.soc;
                println!(
                    "{st:?} at {h} s: fuel {:+.2} %, charge-corrected {:+.2} %, SOC {soc:.4} against {soc_mono:.4}, starts {} / {}",
                    (fuel / fuel_mono - 1.0) * 100.0,
                    (corrected / corrected_mono - 1.0) * 100.0,
                    c.engine.restarts,
                    mono.engine.restarts
                );
                println!("    {}", c.chassis.balance());
                assert!(
                    (corrected / corrected_mono - 1.0).abs() < corrected_tolerance,
                    "{st:?} {h}: {corrected} kg"
                );
                assert!((fuel / fuel_mono - 1.0).abs() < fuel_tolerance, "{st:?} {h}: {fuel} kg");
                assert!((soc - soc_mono).abs() < 2e-3, "{st:?} {h}");
                // the engine started as often as in the monolithic car, within one; the full
                // hybrid's count is not a converged number (the monolithic car: 31 at 1 to 5 ms,
                // 34 at 0.5 ms): within a tenth of it
                let starts = if st == HybridStrategy::FullHybrid { 3 } else { 1 };
                assert!(c.engine.restarts.abs_diff(mono.engine.restarts) <= starts, "{st:?} {h}: starts");
                // The chassis' books close to rounding, as the monolithic car's.
                let b = c.chassis.balance();
                assert!(b.residual().abs() < 1e-9 * c.engine.fuel_energy, "{st:?} {h}: {b}");
                assert!(c.chassis.car.ledger.error_max < 3.0, "{st:?} {h}: trace");
            }
        }
    }
}
