//! The parallel hybrid of thesis chapter 3 (Figure 3.1.1): the Engine FMU's model on the
//! crankshaft, the Motor FMU's model on a belt beside it, the Battery FMU's pack, and the car
//! around them (`vehicle::hybrid_car`: a clutch, a five-speed gearbox and final drive, the 1-DOF
//! car, the shifting PI driver of section 3.6.1, the fuzzy motor limits and the five torque-split
//! strategies of section 3.6.2), with every energy of sections 3.6.3 to 3.6.11 booked.
//!
//! Numerics: one internal step holds the machines' torques at the mid-step crankshaft and car
//! speeds predicted from the torques asked for; the engine's integrals are exact for its held
//! point, the motor's current loop and thermal node are exact over the step, the battery's
//! charge and thermal node too; the driveline (`physics::clutch_driveline`) updates the speeds so
//! that kinetic energy changes by exactly the work booked, so the books close to rounding.

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{join_resources, Env, Model, ModelInfo, ResourceList, StepError};
use crate::models::battery::BatteryFmu;
use crate::models::engine::EngineFmu;
use crate::models::motor::{MotorFmu, NO_POWER_LIMIT};
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::dc_link::{DcBus, DcLink};
use crate::vehicle::hybrid_car::*;
use crate::vehicle::ledger::Balance;
use crate::vehicle::machine::Bus;
use crate::vehicle::machine::Surroundings;
use crate::vehicle::motors::{MotorChoice, Slot};
use crate::vehicle::reference::CYCLE_RESOURCES;
use crate::{boolean, enumeration, part, real};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

/// The engine's fuel mass corrected to an unchanged battery: plus the net chemical energy drawn
/// from the pack (`chemical`, J) at the run's mean engine efficiency, so that strategies that end
/// with different charges compare.
pub fn charge_corrected_fuel(e: &EngineFmu, chemical: f64) -> f64 {
    if e.fuel_energy > 0.0 && e.positive_energy > 0.0 {
        e.fuel_mass + chemical / (e.positive_energy / e.fuel_energy * e.lhv)
    } else {
        e.fuel_mass
    }
}

/// What only the whole powertrain can book: the fuel, the battery, equation 3.6.10.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub fuel_energy: f64,
    pub fuel_per_distance: f64,
    pub corrected_fuel: f64,
    pub corrected_fuel_per_distance: f64,
    pub soc_change: f64,
    pub engine_loss: f64,
    pub engine_efficiency: f64,
    pub powertrain_dissipated: f64,
    pub powertrain_efficiency: f64,
    pub balance: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HybridVehicle {
    pub engine: EngineFmu,
    pub motor: Slot,
    pub dc: DcLink,
    pub theta0: f64,
    pub car: HybridCar,
    pub out: Outputs,
}

impl Default for HybridVehicle {
    fn default() -> Self {
        let dc = DcLink {
            kind: DcBus::Battery,
            battery: hybrid_pack(),
            voltage_scale: HYBRID_VOLTAGE_SCALE,
            ..DcLink::default()
        };
        let mut v = HybridVehicle {
            engine: EngineFmu::default(),
            motor: Slot::new(MotorChoice::Tmk0175_050),
            dc,
            theta0: ZERO_CELSIUS + 20.0,
            car: HybridCar::default(),
            out: Outputs::default(),
        };
        // EM = custom starts from the installed motor's data, so that a study can vary one of them.
        v.motor.motor.custom = crate::physics::pm_motor::TMK0175_050;
        v.car.out.mass = v.car.base_mass + v.motor.motor.data.mass;
        v
    }
}

/// The hybrid's pack (the HybridVehicle page gives the argument): 60 high-power LiFePO4 cells in
/// series, one string, 198 V nominal and 0.5 kWh, sized to the belt motor's power (the pack
/// gives 14.8 kW at SOC 0.8, the motor's peak is 15.9 kW) rather than to an energy; it starts in
/// the upper part of the fuzzy limits' window, at the ambient's temperature.
pub fn hybrid_pack() -> BatteryFmu {
    use crate::physics::tremblay::{ANR26650M1B, ANR26650M1B_RATINGS};
    BatteryFmu {
        cell: ANR26650M1B.identify().expect("the cell's datasheet identifies (unit-tested)"),
        ratings: ANR26650M1B_RATINGS,
        cell_name: "A123 Systems ANR26650M1-B".into(),
        n_series: 60,
        n_parallel: 1,
        soc0: 0.8,
        t0: ZERO_CELSIUS + 20.0,
        ..BatteryFmu::default()
    }
    .started()
}

/// The pack's nominal 198 V (60 x 3.3 V) stands for the motor's 850 V, as in the electric car.
pub const HYBRID_VOLTAGE_SCALE: f64 = 850.0 / 198.0;

impl HybridVehicle {
    fn motor(&self) -> &MotorFmu {
        &self.motor.motor
    }

    fn battery(&self) -> &BatteryFmu {
        &self.dc.battery
    }

    /// The belt motor is the engine's starter: a pack that cannot give what the motor draws to
    /// hold the engine at its idle speed against its over-running torque would leave the car
    /// cranking for ever.
    fn check_pack_cranks_engine(&mut self) -> Result<(), String> {
        use crate::vehicle::machine::Crank;
        let idle = self.engine.idle_speed();
        let crank = -self.engine.overrun(idle).min(0.0);
        let belt = self.car.belt;
        // what the motor draws, not what the pack's window lets it draw
        let free = MotorFmu { p_max: NO_POWER_LIMIT, p_min: -NO_POWER_LIMIT, ..self.motor.motor.clone() };
        let need = free.settled_power(belt.to_motor(crank), idle / belt.ratio, self.dc.voltage());
        let can = self.dc.power_window().max;
        if can < need {
            return Err(format!(
                "the pack cannot crank the engine: the motor draws {need:.0} W to hold it at its idle speed ({:.0} rpm, over-running torque {crank:.1} N m), the pack gives at most {can:.0} W now (battery.maxPower). Use more cells or a cell with a higher current",
                idle / crate::units::RPM
            ));
        }
        Ok(())
    }

    /// A pack whose voltage is below the motor's back-EMF at the speeds the run needs cannot
    /// hold the motor: its inverter would pass the current the back-EMF drives (a PM machine
    /// without field weakening, as the thesis' is), charging the pack past every limit. Checked
    /// at the lowest charge the fuzzy limits let the motor drive to.
    fn check_bus_holds_motor(&self) -> Result<(), String> {
        let Some(w_crank) = self.car.highest_crank_speed() else { return Ok(()) };
        let (m, b) = (&self.motor.motor.data, &self.dc.battery);
        let w = w_crank / self.car.belt.ratio;
        let emf = m.k_m * w * (1.0 + m.r_a(self.theta0) / m.r_f);
        let soc = self.car.limits.soc_drive.zero;
        let e = b.n_series as f64 * b.cell.ocv((1.0 - soc) * b.cell.q);
        let bus = self.dc.voltage_scale * e;
        if bus < emf {
            return Err(format!(
                "the pack cannot hold the motor: at {:.0} rpm of the engine (the highest this reference needs) the motor's back-EMF is {emf:.0} V, above the {bus:.0} V the pack gives at SOC {:.0} % (battery.voltageScale {} times its open-circuit voltage {e:.1} V with {} cells in series); the motor would charge the pack with no control. Raise battery.pack.nSeries or battery.voltageScale",
                w_crank / crate::units::RPM,
                soc * 100.0,
                self.dc.voltage_scale,
                b.n_series
            ));
        }
        Ok(())
    }

    /// The books of section 3.6 over the run: equation 3.6.10 with the stored energies that the
    /// thesis assumes unchanged (the battery's charge, the crankshaft's speed, the motor's field).
    pub fn balance(&self) -> Balance {
        let (l, e, m, b) = (&self.car.ledger, &self.engine, self.motor(), self.battery());
        let mut balance = Balance::default();
        balance
            .supplied("fuel", e.fuel_energy)
            .supplied("battery (chemical)", b.energy_chemical)
            .supplied("clutch, negative", l.clutch_negative)
            .spent("clutch, positive", l.clutch_positive)
            .spent("engine, driving", e.fuel_energy - e.positive_energy)
            .spent("engine, over-running", e.overrun_energy + l.engine_stop_loss)
            .spent("motor", l.motor_drive_loss + l.motor_brake_loss)
            .spent("belt", l.belt_drive_loss + l.belt_brake_loss)
            .spent("battery", b.energy_loss)
            .spent("motor magnetic", m.out.e_magnetic)
            .spent("crankshaft kinetic", self.car.driveline.kinetic_crank() - l.kinetic0)
            .supplied("bus against pack", b.energy_terminal - l.bus);
        balance
    }

    /// The car side: what crossed the clutch against the road, the brakes and the kinetic energy.
    pub fn vehicle_balance(&self) -> Balance {
        self.car.vehicle_balance()
    }
}

static VARS: LazyLock<Vec<Var<HybridVehicle>>> = LazyLock::new(|| {
    type V = HybridVehicle;
    let car = |group: &str| Var::group("", part!(V, car), &HYBRID_CAR, group);
    let engine = |names: &[&str]| Var::children("engine", part!(V, engine), EngineFmu::variables(), names);
    let motor = |names: &[&str]| Var::children("EM", part!(V, motor.motor), MotorFmu::variables(), names);
    let battery =
        |names: &[&str]| Var::children("battery", part!(V, dc.battery), BatteryFmu::variables(), names);
    let wh = |var: Var<V>, what: &'static str| var.output().display(&JOULE, "Wh").describe(what);
    let mut v = car(groups::STRATEGY);
    v.push(enumeration!(V, "EM", motor.choice).parameter().describe("The motor/alternator on the belt"));
    v.extend(car(groups::PARAMETERS));
    v.extend(vec![
        real!(V, "theta0", theta0)
            .parameter()
            .display(&KELVIN, "degC")
            .range(173.15, 473.15)
            .describe("Initial temperature of the motor"),
        real!(V, "battery.voltageScale", dc.voltage_scale)
            .parameter()
            .unit(&ONE)
            .range(0.01, 100.0)
            .describe("Mono-phase-equivalent volts at the motor per battery terminal volt"),
    ]);
    v.extend(engine(&[
        "overrun.model",
        "overrun.fraction",
        "idle.fuelOn",
        "idle.fuelRate",
        "idle.speed",
        "fuel.perRestart",
        "fuelModel",
        "inertia",
        "map.bsfcFile",
        "map.torqueFile",
    ]));
    v.extend(motor(&["modelType", "map.torqueFile", "map.efficiencyFile"]));
    v.extend(Var::group("EM", part!(V, motor.motor), MotorFmu::variables(), crate::models::motor::CUSTOM));
    v.extend(battery(&["SOC0", "pack.nSeries", "pack.nParallel", "thermal.enabled"]));
    v.extend(car(groups::SIGNALS));
    v.push(
        boolean!(V, "engine.on", engine.on)
            .output()
            .describe("The engine runs (false: stopped, or turned by the car or the motor)"),
    );
    v.extend(car(groups::ENGINE_SPEED));
    v.extend(engine(&[
        "torque",
        "maxTorque",
        "power",
        "fuelMassFlow",
        "BSFC",
        "efficiency",
        "fuelMass",
        "fuelVolume",
        "fuelEnergy",
        "positiveEnergy",
        "overrunEnergy",
        "restarts",
    ]));
    v.extend(motor(crate::vehicle::motors::MOTOR_OUTPUTS));
    v.push(
        real!(V, "EM.maxTemperature", motor.peak_temperature)
            .output()
            .display(&KELVIN, "degC")
            .describe("Highest temperature of the motor so far"),
    );
    v.extend(battery(&["SOC", "voltage", "temperature", "energyLoss", "energyChemical"]));
    v.extend([
        real!(V, "battery.current", dc.battery.current).output().unit(&AMPERE)
            .describe("Battery current over the last internal step, positive discharging"),
        real!(V, "fuelConsumption", out.fuel_per_distance).output().display(&M3_PER_M, "l/100km").describe("Fuel volume per distance"),
        real!(V, "fuelCorrected", out.corrected_fuel).output().display(&KILOGRAM, "g")
            .describe("Fuel mass corrected to an unchanged battery: plus the net chemical energy drawn from it at the run's mean engine efficiency"),
        real!(V, "fuelConsumptionCorrected", out.corrected_fuel_per_distance).output().display(&M3_PER_M, "l/100km")
            .describe("fuelCorrected as volume per distance"),
        real!(V, "socChange", out.soc_change).output().display(&ONE, "%").describe("SOC now minus SOC at the start"),
        wh(real!(V, "energyFuel", out.fuel_energy), "E_fuel, equation 3.6.9 (restarts included)"),
        wh(real!(V, "energyEngineDriving", out.engine_loss), "E_diss ICE, drive: fuel energy less positive brake work (3.6.7)"),
        wh(real!(V, "energyEngineOverrunning", engine.overrun_energy), "E_diss ICE, brake: work absorbed over-running (3.6.7)"),
    ]);
    v.extend(car(groups::MACHINE_ENERGIES));
    v.extend([
        wh(real!(V, "energyBattery", dc.battery.energy_loss), "E_diss batt, equation 3.6.3"),
        wh(real!(V, "energyPowertrain", out.powertrain_dissipated), "E_diss pwt, equation 3.6.8"),
    ]);
    v.extend(car(groups::ROAD_ENERGIES));
    v.extend([
        real!(V, "engineMeanEfficiency", out.engine_efficiency).output().display(&ONE, "%")
            .describe("Positive brake work over fuel energy so far"),
        real!(V, "powertrainEfficiency", out.powertrain_efficiency).output().display(&ONE, "%")
            .describe("eta_hyb pwt, equation 3.6.11: E_clutch pos over E_fuel"),
        real!(V, "balanceResidual", out.balance).output().unit(&JOULE)
            .describe("Residual of equation 3.6.10 with the battery, crankshaft and field energies it assumes unchanged"),
    ]);
    v.extend(car(groups::RESULTS));
    v.extend(car(groups::DRIVELINE));
    // the pack's cell, its ratings and the power window they give it, its initial temperature
    v.extend(battery(&[
        "cell.E0",
        "cell.K",
        "cell.Q",
        "cell.A",
        "cell.B",
        "cell.R",
        "cell.Ecutoff",
        "cellName",
        "cell.iMaxDischarge",
        "cell.iMaxCharge",
        "cell.Vmax",
        "cell.Vmin",
        "thermal.T0",
        "thermal.Rth",
        "thermal.tau",
        "maxPower",
        "minPower",
        "pack.capacity",
        "pack.resistance",
    ]));
    v.extend(engine(&["map.engine"]));
    v
});

impl Model for HybridVehicle {
    const INFO: ModelInfo = ModelInfo {
        name: "HybridVehicle",
        identifier: "HybridVehicle",
        description: "The parallel hybrid city car of the thesis' chapter 3: engine and belt motor/alternator on the crankshaft, clutch, five-speed gearbox, shifting PI driver, fuzzy motor limits, five torque-split strategies, every energy booked",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 1180.0,
        default_step: 1.0,
        log_categories: &[],
        documentation: include_str!("hybrid_vehicle.html"),
        resources: HYBRID_RESOURCES,
    };

    const CASES: &'static [Case] = &[Case {
        name: "nedc-hill",
        description: "HybridVehicle (simple hybrid): the NEDC with a 3 % hill from 300 s to 500 s and the ambient falling from 20 to 0 degC",
        start: 0.0,
        stop: 1180.0,
        step: 1.0,
        parameters: &[],
        inputs: &[
            Signal { name: "grade", shape: Ramps, points: &[(300.0, 0.0), (350.0, 0.03), (450.0, 0.03), (500.0, 0.0)] },
            Signal { name: "ambientTemperature", shape: Ramps, points: &[(0.0, 293.15), (1180.0, 273.15)] },
        ],
        outputs: &[
            "speed", "engine.speed", "engine.torque", "EM.torque", "battery.SOC", "battery.temperature", "engine.fuelMass",
            "energyClutchPositive", "traceErrorMax",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if self.motor.choice == MotorChoice::None {
            return Err("EM = none: the hybrid needs its belt motor".into());
        }
        self.car.prepare(env)?;
        let ambient = self.car.ambient;
        self.engine.initialize(env).map_err(|e| format!("engine: {e}"))?;
        self.dc.kind = DcBus::Battery;
        self.dc.initialize(ambient, env).map_err(|e| format!("battery: {e}"))?;
        let at = Surroundings { omega: 0.0, v_dc: self.dc.voltage(), power: self.dc.power_window(), ambient };
        let step = self.car.step_length();
        self.motor.initialize(self.theta0, step, at, env).map_err(|e| format!("EM: {e}"))?;
        self.check_bus_holds_motor()?;
        self.check_pack_cranks_engine()?;
        let mass = self.motor.motor.data.mass;
        self.car.finish_start(&mut self.engine, &self.motor, mass);
        let w0 = self.car.driveline.omega;
        if w0 != 0.0 {
            // an engine idling from the start (pure ICE, a cycle that starts moving): the motor's
            // current loop starts holding the back-EMF of the speed it turns at
            let at = Surroundings { omega: w0 / self.car.belt.ratio, ..at };
            self.motor.initialize(self.theta0, step, at, env).map_err(|e| format!("EM: {e}"))?;
        }
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.engine.update_outputs();
        self.motor.motor.update_outputs();
        self.car.update_outputs();
        let (e, b) = (&self.engine, &self.dc.battery);
        let l = &self.car.ledger;
        let o = &mut self.out;
        o.fuel_energy = e.fuel_energy;
        o.engine_loss = e.fuel_energy - e.positive_energy;
        o.engine_efficiency = if e.fuel_energy > 0.0 { e.positive_energy / e.fuel_energy } else { 0.0 };
        let km = l.distance;
        o.fuel_per_distance = if km > 0.0 { e.fuel_mass / e.density / km } else { 0.0 };
        o.soc_change = b.soc - b.soc0;
        o.corrected_fuel = charge_corrected_fuel(e, b.energy_chemical);
        o.corrected_fuel_per_distance = if km > 0.0 { o.corrected_fuel / e.density / km } else { 0.0 };
        o.powertrain_dissipated = o.engine_loss
            + e.overrun_energy
            + l.engine_stop_loss
            + l.motor_drive_loss
            + l.motor_brake_loss
            + l.belt_drive_loss
            + l.belt_brake_loss
            + b.energy_loss;
        o.powertrain_efficiency = if e.fuel_energy > 0.0 { l.clutch_positive / e.fuel_energy } else { 0.0 };
        self.out.balance = self.balance().residual();
    }

    fn max_internal_step(&self) -> f64 {
        self.car.host_step()
    }

    fn nominal_step(&self) -> f64 {
        self.car.step_length()
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.car.advance(&mut self.engine, &mut self.motor, &mut self.dc, t, h, env)
    }
}

/// The engine's maps and their source.
const ENGINE_RESOURCES: ResourceList = &[
    ("fc_si41_bsfc.csv", "data/engines/fc_si41_bsfc.csv"),
    ("fc_si41_max_torque.csv", "data/engines/fc_si41_max_torque.csv"),
    ("fc_insight_bsfc.csv", "data/engines/fc_insight_bsfc.csv"),
    ("fc_insight_max_torque.csv", "data/engines/fc_insight_max_torque.csv"),
    ("README.md", "data/engines/README.md"),
];

/// The cycles, the engine's maps, the example gearbox table and the motor's maps (for
/// EM.modelType = map).
const HYBRID_RESOURCES: ResourceList =
    &join_resources::<
        { CYCLE_RESOURCES.len() + ENGINE_RESOURCES.len() + GEARBOX_RESOURCES.len() + MOTOR_RESOURCES.len() },
    >(&[CYCLE_RESOURCES, ENGINE_RESOURCES, GEARBOX_RESOURCES, MOTOR_RESOURCES]);

const MOTOR_RESOURCES: ResourceList = <MotorFmu as Model>::INFO.resources;

// These tests gather the FMU's resources (or characterize a motor) with the build tools.
#[cfg(all(test, feature = "tools"))]
mod tests_support {
    use super::*;
    use crate::model::Resources;
    use crate::vehicle::hybrid_strategy::HybridStrategy;

    /// The cycles and the engine maps, gathered as the FMU's resources/ holds them.
    pub struct Both;
    impl Both {
        pub fn env() -> Resources {
            Resources(crate::tools::packaging::spec("HybridVehicle").unwrap().resource_dir().unwrap())
        }
    }

    pub fn car(f: impl FnOnce(&mut HybridVehicle)) -> HybridVehicle {
        crate::model::initialized(&Both::env(), f).unwrap()
    }

    pub const EVERY_STRATEGY: [HybridStrategy; 5] = [
        HybridStrategy::PureIce,
        HybridStrategy::StartStop,
        HybridStrategy::FullHybrid,
        HybridStrategy::SimpleHybrid,
        HybridStrategy::FullHybridNoRegeneration,
    ];

    /// The bound on the books, 1e-6 of the fuel energy: 3.6.10 and the car side.
    pub fn assert_books_close(v: &HybridVehicle, what: &str) {
        assert!((v.out.balance / v.engine.fuel_energy).abs() < 1e-6, "{what}: {}", v.balance());
        let car = v.car.out.vehicle_balance / v.engine.fuel_energy;
        assert!(car.abs() < 1e-6, "{what}: {}", v.vehicle_balance());
    }
}

// The pack in the motor's limits, packs of every size, the thesis' text with the default pack.
#[cfg(all(test, feature = "tools"))]
#[path = "hybrid_pack_tests.rs"]
mod pack_tests;

// These tests gather the FMU's resources (or characterize a motor) with the build tools.
#[cfg(all(test, feature = "tools"))]
mod tests {
    use super::tests_support::*;
    use super::*;
    use crate::physics::clutch_driveline::Compliance;
    use crate::vehicle::hybrid_strategy::HybridStrategy;
    use crate::vehicle::reference::Cycle;

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<HybridVehicle>().unwrap();
    }

    /// Steps the car over a cycle, calling `each` after every internal step.
    fn run(
        f: impl FnOnce(&mut HybridVehicle),
        until: f64,
        mut each: impl FnMut(&HybridVehicle),
    ) -> HybridVehicle {
        let mut v = car(f);
        let (dt, env) = (v.car.step_length(), Both::env());
        for k in 0..(until / dt).round() as usize {
            v.step(k as f64 * dt, dt, &env).unwrap_or_else(|e| panic!("at {} s: {e:?}", k as f64 * dt));
            each(&v);
        }
        v.update_outputs();
        v
    }

    /// The worst |v - v_ref| where the car should follow: not where the throttle is wide open
    /// (the powertrain is at its limit), nor during a gear change (the torque is interrupted) and
    /// the second after either. `see` is called after each internal step.
    #[derive(Default)]
    struct SettledTrace {
        t: f64,
        settle: f64,
        worst: f64,
        checked: usize,
        total: usize,
    }

    impl SettledTrace {
        fn see(&mut self, v: &HybridVehicle) {
            self.t += v.car.step_length();
            self.total += 1;
            self.settle = if v.car.shift.active || v.car.out.throttle >= 1.0 {
                1.0
            } else {
                (self.settle - v.car.step_length()).max(0.0)
            };
            if self.settle == 0.0 {
                self.worst = self.worst.max((v.car.driveline.v - v.car.reference.at(self.t)).abs());
                self.checked += 1;
            }
        }
    }

    #[test]
    fn the_books_of_3_6_10_close_on_the_nedc_for_every_strategy() {
        for st in EVERY_STRATEGY {
            let v = run(|v| v.car.split.strategy = st, 1180.0, |_| {});
            let (o, e, m, b) = (&v.out, &v.engine, v.motor(), v.battery());
            println!(
                "{st:?}: fuel {:.1} g, {:.2} l/100 km (charge-corrected {:.2}), SOC {:+.4}, restarts {}, shifts {}, eta_pwt {:.3}, eta_ICE {:.3}, residuals {:.1e} / {:.1e} of the fuel energy",
                e.fuel_mass * 1e3,
                o.fuel_per_distance * 1e8,
                o.corrected_fuel_per_distance * 1e8,
                o.soc_change,
                e.restarts,
                v.car.shift.count,
                o.powertrain_efficiency,
                o.engine_efficiency,
                o.balance / e.fuel_energy,
                v.car.out.vehicle_balance / e.fuel_energy,
            );
            println!("    {}\n    {}", v.balance(), v.vehicle_balance());
            // Issue 9 asks for 1e-6 of the fuel energy; the update is energy-consistent by
            // construction and closes to 5e-8 (the battery current, solved at the step's start).
            assert!((o.balance / e.fuel_energy).abs() < 1e-6, "{st:?}: {}", v.balance());
            assert!(
                (v.car.out.vehicle_balance / e.fuel_energy).abs() < 1e-6,
                "{st:?}: {}",
                v.vehicle_balance()
            );
            // Each component's own books.
            let motor = m.total.mechanical + m.total.losses() + m.out.e_magnetic;
            assert!(
                (m.total.electric - motor).abs() < 1e-6 * m.total.electric.abs().max(1.0),
                "{st:?} motor"
            );
            assert!(
                (b.energy_chemical - b.energy_terminal - b.energy_loss).abs() < 1e-9 * e.fuel_energy,
                "{st:?} battery"
            );
            let dissipated = o.engine_loss
                + e.overrun_energy
                + v.car.ledger.engine_stop_loss
                + v.car.ledger.motor_drive_loss
                + v.car.ledger.motor_brake_loss
                + v.car.ledger.belt_drive_loss
                + v.car.ledger.belt_brake_loss
                + b.energy_loss;
            assert!((o.powertrain_dissipated - dissipated).abs() < 1e-9 * e.fuel_energy);
            assert!((o.powertrain_efficiency - v.car.ledger.clutch_positive / e.fuel_energy).abs() < 1e-15);
            // The belt's losses are (1 - eta) of the motor's positive and (1 - eta) / eta of its
            // negative mechanical work (3.6.4): with the motor's own books, they bound each other.
            assert!(v.car.ledger.belt_drive_loss >= 0.0 && v.car.ledger.belt_brake_loss >= 0.0);
            if !st.uses_motor() {
                assert!(v.car.ledger.belt_drive_loss + v.car.ledger.belt_brake_loss < 1e-3 * e.fuel_energy);
            }
        }
    }

    #[test]
    fn hybrids_use_less_fuel_than_the_pure_engine_car_and_start_stop_saves_idling() {
        let fuel = |st| run(|v| v.car.split.strategy = st, 1180.0, |_| {}).out.corrected_fuel;
        let pure = fuel(HybridStrategy::PureIce);
        let stop = fuel(HybridStrategy::StartStop);
        // Start&stop saves the idle fuel of the NEDC's stops (about 280 s at 0.049 g/s, 14 g).
        assert!(pure - stop > 0.005 && pure - stop < 0.03, "{} g", (pure - stop) * 1e3);
        for st in [HybridStrategy::FullHybrid, HybridStrategy::SimpleHybrid] {
            assert!(fuel(st) < stop, "{st:?}");
        }
    }

    #[test]
    fn start_stop_stops_the_engine_at_every_stop_with_strategies_2_to_5_and_never_with_1() {
        for st in EVERY_STRATEGY {
            let (mut standing, mut checked, mut wrong) = (0.0, 0, 0);
            let v = run(
                |v| v.car.split.strategy = st,
                1180.0,
                |v| {
                    standing = if v.car.driveline.v == 0.0 && v.car.out.reference == 0.0 {
                        standing + v.car.step_length()
                    } else {
                        0.0
                    };
                    // a second into a stop, whatever the stop began with
                    if standing > 1.0 {
                        checked += 1;
                        if v.engine.on == st.stops_engine() {
                            wrong += 1;
                        }
                    }
                },
            );
            // more than 200 s of the NEDC's stops checked, at any step
            let seconds = checked as f64 * v.car.step_length();
            assert!(seconds > 200.0, "{st:?}: {checked} samples, {seconds} s at a stop");
            assert_eq!(
                wrong,
                0,
                "{st:?}: the engine was {} at {wrong} of {checked} samples standing",
                if st.stops_engine() { "on" } else { "off" }
            );
            if st.stops_engine() {
                assert!(v.engine.restarts >= 9, "{st:?}: {} restarts", v.engine.restarts);
            } else {
                assert_eq!(v.engine.restarts, 0);
            }
        }
    }

    #[test]
    fn gear_changes_at_the_thesis_thresholds_and_last_half_a_second() {
        for st in [HybridStrategy::PureIce, HybridStrategy::FullHybrid] {
            let (mut began, mut durations, mut starts) = (None::<f64>, vec![], vec![]);
            let (mut t, mut was) = (0.0, false);
            run(
                |v| {
                    v.car.split.strategy = st;
                    // a step that divides the change's 0.5 s, so that counting steps measures it
                    v.car.internal_step = 0.02;
                },
                1180.0,
                |v| {
                    t += v.car.step_length();
                    if v.car.shift.active && !was {
                        // decided within this step (where a piece of it ended), on that speed
                        began = Some(t);
                        starts.push((v.car.shift.from, v.car.shift.to, v.car.shift.speed));
                    }
                    if !v.car.shift.active && was {
                        durations.push(t - began.unwrap());
                    }
                    was = v.car.shift.active;
                },
            );
            assert!(starts.len() >= 20, "{st:?}: {} changes", starts.len());
            for (from, to, w) in &starts {
                let rpm = w * 30.0 / std::f64::consts::PI;
                if to > from {
                    assert!(rpm > 2500.0, "{st:?}: up {from} to {to} at {rpm} rpm");
                } else {
                    assert!(rpm < 1000.0, "{st:?}: down {from} to {to} at {rpm} rpm");
                }
            }
            for d in &durations {
                assert!((d - 0.5).abs() < 1e-9, "{st:?}: a change lasted {d} s");
            }
        }
    }

    #[test]
    fn the_trace_stays_within_2_kmh_of_the_nedc_where_the_powertrain_can_follow_it() {
        for st in EVERY_STRATEGY {
            let mut trace = SettledTrace::default();
            let v = run(|v| v.car.split.strategy = st, 1180.0, |v| trace.see(v));
            let SettledTrace { worst, checked, total, .. } = trace;
            println!(
                "{st:?}: {:.2} km/h at worst over {checked} of {total} samples, rms {:.2} km/h",
                worst * 3.6,
                v.car.out.error_rms * 3.6
            );
            assert!(worst * 3.6 < 2.0, "{st:?}: {} km/h", worst * 3.6);
            assert!(checked as f64 > 0.8 * total as f64, "{st:?}: only {checked} of {total} samples");
        }
    }

    #[test]
    fn the_fuzzy_limits_hold_on_four_cycles_and_a_hill() {
        use crate::vehicle::reference::SpeedSource;
        let c = ZERO_CELSIUS;
        for (what, cycle) in
            [("NEDC", Cycle::Nedc), ("FTP-75", Cycle::Ftp75), ("NYCC", Cycle::Nycc), ("hill", Cycle::Nedc)]
        {
            for st in [
                HybridStrategy::FullHybrid,
                HybridStrategy::SimpleHybrid,
                HybridStrategy::FullHybridNoRegeneration,
            ] {
                let (mut soc, mut em, mut batt) = ((1.0f64, 0.0f64), 0.0f64, 0.0f64);
                let until = if what == "hill" { 900.0 } else { 1874.0 };
                run(
                    |v| {
                        v.car.split.strategy = st;
                        v.car.reference.cycle_choice = cycle;
                        v.car.reference.repetitions = 2;
                        if what == "hill" {
                            v.car.reference.source = SpeedSource::Input;
                            v.car.reference.input = 50.0 / 3.6;
                            v.car.grade = 0.10;
                        }
                    },
                    until,
                    |v| {
                        let b = v.battery();
                        soc = (soc.0.min(b.soc), soc.1.max(b.soc));
                        em = em.max(v.motor().theta);
                        batt = batt.max(b.temperature);
                    },
                );
                println!(
                    "{what} {st:?}: SOC {:.3} to {:.3}, motor up to {:.1} degC, battery up to {:.1} degC",
                    soc.0,
                    soc.1,
                    em - c,
                    batt - c
                );
                // the starter is not held by the fuzzy limits: an engine start below 50 % takes
                // a few joules more
                assert!(soc.0 >= 0.5 - 1e-4 && soc.1 <= 0.9, "{what} {st:?}: SOC {soc:?}");
                assert!(em <= c + 130.0 && batt <= c + 60.0, "{what} {st:?}: {em} K, {batt} K");
            }
        }
    }

    #[test]
    fn with_the_clutch_compliance_the_books_close_and_a_stiff_clutch_gives_the_rigid_answer() {
        let stiff = Compliance { stiffness: 1e6, damping: 2.0 * 0.3 * (1e6f64 * 0.1).sqrt() };
        for st in EVERY_STRATEGY {
            let rigid = run(|v| v.car.split.strategy = st, 1180.0, |_| {});
            let mut trace = SettledTrace::default();
            let soft = run(
                |v| {
                    v.car.split.strategy = st;
                    v.car.driveline_model = DrivelineModel::ClutchCompliance;
                },
                1180.0,
                |v| trace.see(v),
            );
            let worst = trace.worst;
            let hard = run(
                |v| {
                    v.car.split.strategy = st;
                    v.car.driveline_model = DrivelineModel::ClutchCompliance;
                    v.car.clutch_compliance = stiff;
                },
                1180.0,
                |_| {},
            );
            let fuel = |v: &HybridVehicle| v.engine.fuel_mass;
            println!(
                "{st:?}: fuel rigid {:.2} g, compliant {:.2} g (corrected {:.2} vs {:.2}, restarts {} vs {}), near-rigid {:.2} g; residuals {:.1e} {:.1e}; trace {:.2} km/h",
                fuel(&rigid) * 1e3,
                fuel(&soft) * 1e3,
                soft.out.corrected_fuel * 1e3,
                rigid.out.corrected_fuel * 1e3,
                soft.engine.restarts,
                rigid.engine.restarts,
                fuel(&hard) * 1e3,
                soft.out.balance / soft.engine.fuel_energy,
                soft.car.out.vehicle_balance / soft.engine.fuel_energy,
                worst * 3.6
            );
            for v in [&soft, &hard] {
                assert_books_close(v, &format!("{st:?}"));
            }
            // A near-rigid clutch drives as the rigid one, to the thresholds' decisions (1e-3, as
            // for the communication step). The default compliance stays stable and on the trace;
            // its ringing after each engagement moves some of the full hybrids' engine starts,
            // which changes their charge-corrected fuel by up to 1.4 % (2 % allowed).
            assert!(((fuel(&hard) - fuel(&rigid)) / fuel(&rigid)).abs() < 1e-3, "{st:?}");
            let corrected = |v: &HybridVehicle| v.out.corrected_fuel;
            assert!(((corrected(&soft) - corrected(&rigid)) / corrected(&rigid)).abs() < 2e-2, "{st:?}");
            assert!(worst * 3.6 < 2.0, "{st:?}: {} km/h", worst * 3.6);
        }
    }

    #[test]
    fn on_tyres_the_books_close_the_trace_holds_and_stiff_tyres_give_the_rigid_answer() {
        use crate::physics::tyre::Tyre;
        let on = |model: DrivelineModel, st: HybridStrategy, tyre: Tyre| {
            move |v: &mut HybridVehicle| {
                v.car.split.strategy = st;
                v.car.driveline_model = model;
                v.car.tyre = tyre;
            }
        };
        // B C D ten times the default on a tenth of its relaxation length: a hundredth of the slip
        let stiff = Tyre { b: 100.0, relaxation: 0.0033, ..Tyre::DRY_TARMAC };
        for st in EVERY_STRATEGY {
            let rigid = run(|v| v.car.split.strategy = st, 1180.0, |_| {});
            let fuel = |v: &HybridVehicle| v.engine.fuel_mass;
            for model in [DrivelineModel::TyreLinear, DrivelineModel::TyreMagicFormula] {
                let (mut trace, mut slip) = (SettledTrace::default(), 0.0f64);
                let soft = run(on(model, st, Tyre::DRY_TARMAC), 1180.0, |v| {
                    trace.see(v);
                    slip = slip.max(v.car.driveline.tyre_slip.abs());
                });
                let worst = trace.worst;
                let lost = soft.car.ledger.tyre_work - soft.car.driveline.tyre_energy();
                println!(
                    "{st:?} {model:?}: fuel rigid {:.2} g, on tyres {:.2} g (corrected {:.2} vs {:.2}); slip loss {:.1} kJ, largest slip {:.4}; residuals {:.1e} {:.1e}; trace {:.2} km/h",
                    fuel(&rigid) * 1e3,
                    fuel(&soft) * 1e3,
                    soft.out.corrected_fuel * 1e3,
                    rigid.out.corrected_fuel * 1e3,
                    lost * 1e-3,
                    slip,
                    soft.out.balance / soft.engine.fuel_energy,
                    soft.car.out.vehicle_balance / soft.engine.fuel_energy,
                    worst * 3.6
                );
                assert_books_close(&soft, &format!("{st:?} {model:?}"));
                assert!(lost > 0.0 && worst * 3.6 < 2.0, "{st:?} {model:?}: {lost} J, {} km/h", worst * 3.6);
                // A city car on a cycle stays below the curve's peak (near 0.1 here): the largest
                // slip, 0.02 to 0.04 when driving, is the impact of the clutch's lock at the end of
                // a gear change onto the wheels' inertia (the full hybrids' downshift into first
                // while braking at the EUDC's end: 0.056), which moves with where that lock falls.
                assert!(slip < 0.08, "{st:?} {model:?}: slip {slip}");
                let corrected = |v: &HybridVehicle| v.out.corrected_fuel;
                assert!(((corrected(&soft) - corrected(&rigid)) / corrected(&rigid)).abs() < 2e-2, "{st:?}");
            }
            if matches!(st, HybridStrategy::PureIce | HybridStrategy::SimpleHybrid) {
                let hard = run(on(DrivelineModel::TyreLinear, st, stiff), 1180.0, |_| {});
                println!(
                    "{st:?}: near-rigid tyres {:.3} g against {:.3} g",
                    fuel(&hard) * 1e3,
                    fuel(&rigid) * 1e3
                );
                assert!(((fuel(&hard) - fuel(&rigid)) / fuel(&rigid)).abs() < 1e-3, "{st:?}");
            }
        }
    }

    #[test]
    fn the_gearbox_table_and_its_thermal_node() {
        // A table holding 95 % everywhere is the constant gearbox, bit for bit.
        let dir = crate::test_support::ScratchDir::new("hybrid_gearbox");
        let mut flat = String::from("gear,temperature_K,torque_Nm,speed_rad_s,efficiency\n");
        for g in 1..=5 {
            for (th, t, w) in
                [(250.0, 1.0, 0.0), (250.0, 1.0, 700.0), (250.0, 200.0, 0.0), (250.0, 200.0, 700.0)]
            {
                for th in [th, th + 150.0] {
                    flat += &format!("{g},{th},{t},{w},0.95\n");
                }
            }
        }
        let path = dir.file("flat.csv", &flat);
        let constant = run(|_| {}, 600.0, |_| {});
        let table = run(
            |v| {
                v.car.gearbox_efficiency = GearboxEfficiency::Table;
                v.car.gearbox_file = path.to_string_lossy().as_ref().into();
            },
            600.0,
            |_| {},
        );
        assert_eq!(constant.engine.fuel_mass.to_bits(), table.engine.fuel_mass.to_bits());
        // The shipped example: the efficiency moves with the load and the oil warms; every joule
        // is still booked, and the thermal node follows its closed form for the mean loss.
        let (mut lo, mut hi) = (1.0f64, 0.0f64);
        let ex = run(
            |v| v.car.gearbox_efficiency = GearboxEfficiency::Table,
            1180.0,
            |v| {
                let e = v.car.driveline.gearbox.efficiency(v.car.driveline.gear);
                (lo, hi) = (lo.min(e), hi.max(e));
            },
        );
        println!(
            "example table: efficiency {lo:.3} to {hi:.3}, gearbox {:.1} degC, fuel {:.1} g against {:.1} g at 95 %",
            ex.car.gearbox_temperature - ZERO_CELSIUS,
            ex.engine.fuel_mass * 1e3,
            run(|_| {}, 1180.0, |_| {}).engine.fuel_mass * 1e3
        );
        assert!(lo >= 0.3 && hi < 1.0 && hi - lo > 0.1);
        assert!((ex.out.balance / ex.engine.fuel_energy).abs() < 1e-6);
        assert!((ex.car.out.vehicle_balance / ex.engine.fuel_energy).abs() < 1e-6);
        let mean_loss = ex.car.ledger.gearbox / 1180.0;
        let th = &ex.car.gearbox_thermal;
        let bound = th.r_th * mean_loss * 2.0;
        let rise = ex.car.gearbox_temperature - ex.car.ambient;
        assert!(rise > 0.0 && rise < bound, "{rise} K for {mean_loss} W");
        // A table that is not a grid is refused with its file and the gear.
        let holed: String =
            flat.lines().filter(|l| !l.starts_with("3,400,200,700")).map(|l| format!("{l}\n")).collect();
        let bad = dir.file("holed.csv", &holed);
        let mut v = HybridVehicle::default();
        v.car.gearbox_efficiency = GearboxEfficiency::Table;
        v.car.gearbox_file = bad.to_string_lossy().as_ref().into();
        let e = v.initialize(&Both::env()).unwrap_err();
        assert!(e.contains("holed.csv") && e.contains("gear 3"), "{e}");
    }

    #[test]
    fn a_custom_belt_motor_starts_from_the_installed_one() {
        let preset = run(|v| v.car.split.strategy = HybridStrategy::FullHybrid, 300.0, |_| {});
        let custom = run(
            |v| {
                v.car.split.strategy = HybridStrategy::FullHybrid;
                v.motor.choice = MotorChoice::Custom;
            },
            300.0,
            |_| {},
        );
        assert_eq!(preset.engine.fuel_mass.to_bits(), custom.engine.fuel_mass.to_bits());
        assert_eq!(preset.motor().theta.to_bits(), custom.motor().theta.to_bits());
    }

    #[test]
    fn the_map_based_belt_motor_drives_the_car_close_to_the_analytic_one() {
        use crate::models::motor::ModelType;
        let analytic = run(|v| v.car.split.strategy = HybridStrategy::FullHybrid, 1180.0, |_| {});
        let map = run(
            |v| {
                v.car.split.strategy = HybridStrategy::FullHybrid;
                v.motor.motor.model_type = ModelType::Map;
            },
            1180.0,
            |_| {},
        );
        let (a, m) = (analytic.out.corrected_fuel, map.out.corrected_fuel);
        println!("corrected fuel: analytic motor {:.2} g, map {:.2} g", a * 1e3, m * 1e3);
        // The maps are the analytic motor's own steady state (characterize_motor): on a cycle
        // they differ by its transients and its temperature, which the map does not follow.
        assert!(((m - a) / a).abs() < 2e-2, "{m} vs {a}");
        assert!((map.out.balance / map.engine.fuel_energy).abs() < 1e-6, "{}", map.balance());
    }

    #[test]
    fn the_insight_engine_drives_every_strategy_on_less_fuel_and_the_books_close() {
        use crate::models::engine::EngineMap;
        for st in EVERY_STRATEGY {
            let geo = run(|v| v.car.split.strategy = st, 1180.0, |_| {});
            let insight = run(
                |v| {
                    v.car.split.strategy = st;
                    v.engine.map_choice = EngineMap::Insight;
                },
                1180.0,
                |_| {},
            );
            assert_books_close(&insight, &format!("{st:?} FC_INSIGHT"));
            let (a, b) = (geo.out.corrected_fuel, insight.out.corrected_fuel);
            println!(
                "{st:?}: corrected fuel {:.1} g (FC_SI41) against {:.1} g (FC_INSIGHT)",
                a * 1e3,
                b * 1e3
            );
            assert!(b < 0.95 * a, "{st:?}: {b} against {a}");
        }
    }

    /// The car lays its pieces on a grid from the run's start: a host whose communication points
    /// are on that grid (a second is 25 of the full and simple hybrids' 40 ms) gets the same
    /// pieces in one doStep or in one a second, and the same fuel to rounding (before, an equal
    /// split of each host step into internal steps made the pieces follow the host's steps).
    #[test]
    fn the_pieces_do_not_follow_the_hosts_communication_steps_on_the_grid() {
        for st in [HybridStrategy::FullHybrid, HybridStrategy::SimpleHybrid] {
            let fuel = |h: f64| {
                let mut v = car(|v| v.car.split.strategy = st);
                for k in 0..(1180.0 / h).round() as usize {
                    crate::model::step_over(&mut v, k as f64 * h, h, &Both::env()).unwrap();
                }
                (v.engine.fuel_mass, v.engine.restarts)
            };
            let ((one, n1), (per_second, n2)) = (fuel(1180.0), fuel(1.0));
            assert!(((per_second - one) / one).abs() < 1e-9, "{st:?}: {per_second} against {one}");
            assert_eq!(n1, n2, "{st:?}");
        }
    }

    #[test]
    fn the_internal_step_in_use_is_the_one_given_or_the_strategys_own() {
        for st in EVERY_STRATEGY {
            let v = car(|v| v.car.split.strategy = st);
            assert_eq!(v.car.step, HybridCar::automatic_step(st), "{st:?}");
            let given = car(|v| {
                v.car.split.strategy = st;
                v.car.internal_step = 0.002;
            });
            assert_eq!(given.car.step, 0.002);
        }
    }

    /// Every strategy at its default steps against a 1 ms run, on the NEDC, FTP-75, NYCC and
    /// US06: fuel and charge-corrected fuel within 1e-3, engine starts within one, the trace
    /// within 0.1 km/h of the fine run's (measured at 30, 30, 40 / 20, 40 / 20 and 30 / 15 ms,
    /// 25 ms pulling: 2e-6 to 9.2e-4). But the full hybrids on the NYCC, held to 3e-3 and their starts to
    /// within one of the nearest of 0.5, 1 and 2 ms runs: there the fine runs themselves part by
    /// up to 2e-3 (0.5, 2 and 5 ms against 1 ms; 2.2e-3 at the defaults) and by a start (45, 45,
    /// 46 and 45 starts at 0.5, 1, 2 and 5 ms, 47 at 10 ms and at the defaults): the pack's
    /// charge sits in the ramp of the full-electric limit, the engine's starts move with the
    /// charge and the charge with the starts. And the full hybrids' starts are held to 2 % of the count
    /// (FTP-75: 170 against 167, the fuel 6e-5 apart): a start where the request grazes the
    /// transition band's low edge runs the engine at almost no torque for its least running
    /// time, and costs little more than its restart.
    #[test]
    fn at_its_default_step_each_strategy_gives_a_1_ms_runs_fuel_on_four_cycles() {
        let cycles =
            [(Cycle::Nedc, 1180.0), (Cycle::Ftp75, 1874.0), (Cycle::Nycc, 598.0), (Cycle::Us06, 600.0)];
        for st in EVERY_STRATEGY {
            let full = matches!(st, HybridStrategy::FullHybrid | HybridStrategy::FullHybridNoRegeneration);
            for (cycle, duration) in cycles {
                let bound = if full && cycle == Cycle::Nycc { 3e-3 } else { 1e-3 };
                // in one doStep, as a host would step it (the car cuts it into its own pieces)
                let at = |dt: f64| {
                    let mut v = car(|v| {
                        v.car.split.strategy = st;
                        v.car.reference.cycle_choice = cycle;
                        v.car.internal_step = dt;
                    });
                    crate::model::step_over(&mut v, 0.0, duration, &Both::env()).unwrap();
                    v
                };
                let (fine, default) = (at(0.001), at(0.0));
                let rel = |f: fn(&HybridVehicle) -> f64| (f(&default) - f(&fine)) / f(&fine);
                let (fuel, corrected) = (rel(|v| v.engine.fuel_mass), rel(|v| v.out.corrected_fuel));
                let (n, n_fine) = (default.engine.restarts, fine.engine.restarts);
                let spread = if full && cycle == Cycle::Nycc { vec![at(0.0005), at(0.002)] } else { vec![] };
                let nearest =
                    spread.iter().map(|v| v.engine.restarts.abs_diff(n)).fold(n.abs_diff(n_fine), u32::min);
                let (rms, rms_fine) = (default.car.out.error_rms * 3.6, fine.car.out.error_rms * 3.6);
                let what = format!(
                    "{st:?} {cycle:?} at {} s: fuel {fuel:+.1e}, corrected {corrected:+.1e}, starts {n} against {n_fine}, trace rms {rms:.3} against {rms_fine:.3} km/h",
                    default.car.step_length()
                );
                println!("{what}");
                assert!(fuel.abs() < bound && corrected.abs() < bound, "{what}");
                let starts = if full { 1.max((0.02 * n_fine as f64) as u32) } else { 1 };
                assert!(nearest <= starts, "{what}");
                assert!(rms <= rms_fine + 0.1, "{what}");
            }
        }
    }
}
