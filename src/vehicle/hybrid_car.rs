//! The parallel hybrid of thesis chapter 3 without its engine, its motor and its battery: the
//! shifting PI driver of section 3.6.1, the fuzzy motor limits and the torque-split strategies
//! of 3.6.2, the clutch and launch control, the belt, the gearbox and final drive, the 1-DOF car
//! and the books of the car's side. The monolithic HybridVehicle drives it with the Engine, Motor
//! and Battery FMUs' models inside; the HybridChassis FMU with ports whose values other FMUs
//! supply. One step, one set of declarations, for both.
//!
//! Numerics: one internal step holds the machines' torques at the mid-step crankshaft and car
//! speeds predicted from the torques asked for; the driveline (`physics::clutch_driveline`)
//! updates the speeds so that kinetic energy changes by exactly the work booked.

use crate::model::{Env, StepError};
use crate::numerics::pieces::{self, Walk, SHORTEST_PIECE};
use crate::physics::clutch_driveline::{Clutch, ClutchDriveline, Compliance, Energies, Loads, Mid};
use crate::physics::driver::SpeedPi;
use crate::physics::fuzzy::{Factors, MachineLimits};
use crate::physics::gearbox::{EfficiencyMaps, Gearbox};
use crate::physics::road_load::CITY_CAR;
use crate::physics::thermal::{Decay, ThermalNode};
use crate::physics::tyre::{Tyre, TyreLaw};
use crate::units::*;
use crate::variables::{Text, Var};
use crate::vehicle::clutch_mode::{self, Asked, ClutchInputs, ClutchMode, Commands, Context};
use crate::vehicle::declarations::{BODY, REFERENCE, REFERENCE_INPUT, REFERENCE_PARAMETERS};
use crate::vehicle::gear_shift::{Shift, ShiftSchedule};
use crate::vehicle::hybrid_strategy::{
    requested_torque, split, HybridStrategy, Situation, Split, SplitParameters,
};
use crate::vehicle::ledger::Balance;
use crate::vehicle::machine::{BeltMotor, Crank, Limits, Pack, PowerWindow, Surroundings};
use crate::vehicle::reference::Reference;
use crate::{boolean, enumeration, enumeration_number, fmi_enum, integer, part, real};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::sync::LazyLock;

/// The example gearbox table (gearbox.efficiencyModel = table with no file of one's own).
pub const GEARBOX_RESOURCES: crate::model::ResourceList = &[
    ("gearbox_efficiency_example.csv", "data/gearbox/efficiency_example.csv"),
    ("gearbox.md", "data/gearbox/README.md"),
];

// The driveline's own clutch state is the "clutch" output (no mirrored enum).
fmi_enum! {
    impl Clutch: CLUTCH_STATE = "ClutchState", "What the clutch does" {
        Open = 0, "open", "passes no torque (a gear change, the engine idling at a stop, cranking)";
        Slipping = 1, "slipping", "passes the torque its controller sets (a launch, the end of a gear change)";
        Locked = 2, "locked", "crankshaft and gearbox turn as one";
    }
}

fmi_enum! {
    pub enum DrivelineModel: DRIVELINE_MODEL = "DrivelineModel", "The degrees of freedom of the driveline (thesis Figure 3.2.1)" {
        Rigid = 1, "rigid", "(a) one shaft while the clutch is locked, all inertias at the crankshaft";
        ClutchCompliance = 2, "clutchCompliance", "(b) the clutch's torsional stiffness and damping between the crankshaft and the gearbox";
        TyreLinear = 3, "tyreLinear", "(c) the wheels on their own, on tyres of linear slip stiffness B C D (3.2.8 to 3.2.10)";
        TyreMagicFormula = 4, "tyreMagicFormula", "(c) the wheels on their own, on tyres of the longitudinal Magic Formula (3.2.5)";
    }
}

fmi_enum! {
    pub enum GearboxEfficiency: GEARBOX_EFFICIENCY = "GearboxEfficiency", "How the gearbox's efficiency is found" {
        Constant = 1, "constant", "gearbox.efficiency1 to 5, one per gear";
        Table = 2, "table", "per gear over temperature, input torque and speed, from gearbox.efficiencyFile (empty: the shipped example)";
    }
}

/// The belt between the crankshaft and the motor (equation 3.2.4 and its losses, 3.6.4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Belt {
    /// tau_belt = w_ICE / w_EM
    pub ratio: f64,
    pub efficiency: f64,
}

impl Belt {
    /// The crankshaft torque of motor torque `t`: eta / tau driving, 1 / (eta tau) braking, so the
    /// loss is (1 - eta) P driving and (1 - eta) / eta |P| braking, as in 3.6.4.
    #[inline]
    pub fn to_crank(&self, t: f64) -> f64 {
        if t >= 0.0 {
            t * self.efficiency / self.ratio
        } else {
            t / (self.efficiency * self.ratio)
        }
    }
    /// The motor torque that gives crankshaft torque `t`.
    #[inline]
    pub fn to_motor(&self, t: f64) -> f64 {
        if t >= 0.0 {
            t * self.ratio / self.efficiency
        } else {
            t * self.ratio * self.efficiency
        }
    }
}

/// The launch and idle control of the clutch and the engine, this project's design where the
/// thesis leaves the launch open.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Launch {
    /// Engine speed held while the clutch slips from standstill, rad/s.
    pub speed: f64,
    /// In first gear with the engine running and the throttle closed the clutch opens below this
    /// crankshaft speed, rad/s (with the throttle open, below idle).
    pub declutch: f64,
    /// Time constant of the engine-speed governor (idle and launch), s.
    pub governor: f64,
    /// Time in which a slipping clutch closes onto a moving gearbox outside a gear change, s.
    pub engage: f64,
    /// Once started, the engine runs at least this long unless the car stops, s: without it the
    /// strategies' on/off threshold (T_req = T_PEmax - Delta T_linear) is crossed back and forth
    /// by the driver's small corrections, a restart every few steps.
    pub min_run: f64,
}

/// The books of sections 3.6.3 to 3.6.11, J.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Books {
    pub motor_drive_loss: f64,
    pub motor_brake_loss: f64,
    pub belt_drive_loss: f64,
    pub belt_brake_loss: f64,
    /// Kinetic energy of the crankshaft lost when the engine is switched off declutched.
    pub engine_stop_loss: f64,
    pub clutch_positive: f64,
    pub clutch_negative: f64,
    pub clutch_slip: f64,
    pub gearbox: f64,
    pub drag: f64,
    pub rolling: f64,
    pub grade: f64,
    pub brakes: f64,
    /// Work into the tyres (option (c)).
    pub tyre_work: f64,
    pub bus: f64,
    /// Work of the engine and of the motor on their shafts (the motor's before the belt).
    pub engine_work: f64,
    pub motor_work: f64,
    pub distance: f64,
    pub error_max: f64,
    pub error_sq_time: f64,
    pub time: f64,
    /// Kinetic energy of the crankshaft at the start.
    pub kinetic0: f64,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub reference: f64,
    pub throttle: f64,
    pub brake_request: f64,
    pub requested: f64,
    pub electric_limit: f64,
    pub motor_max: f64,
    pub motor_min: f64,
    pub factor_drive: f64,
    pub factor_brake: f64,
    pub clutch_torque: f64,
    pub kinetic_vehicle: f64,
    pub vehicle_balance: f64,
    pub shaft_balance: f64,
    pub error_rms: f64,
    pub mass: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HybridCar {
    // parameters
    pub split: SplitParameters,
    pub limits: MachineLimits,
    pub belt: Belt,
    pub driveline: ClutchDriveline,
    pub driveline_model: DrivelineModel,
    pub gearbox_efficiency: GearboxEfficiency,
    pub gearbox_file: Text,
    /// The gearbox's one thermal node (as equation 2.3.9), its temperature for the table.
    pub gearbox_thermal: ThermalNode,
    #[serde(skip)]
    pub gearbox_decay: Decay,
    pub gearbox_maps: Option<Arc<EfficiencyMaps>>,
    pub gearbox_temperature: f64,
    /// k_c and c_c of option (b), used when driveline_model says so.
    pub clutch_compliance: Compliance,
    /// The tyres of option (c); their law from driveline_model.
    pub tyre: Tyre,
    pub base_mass: f64,
    pub driver: SpeedPi,
    pub schedule: ShiftSchedule,
    pub launch: Launch,
    pub reference: Reference,
    pub internal_step: f64,
    /// The internal step in use (`step_length`), set at initialization.
    pub step: f64,
    // inputs
    pub grade: f64,
    pub ambient: f64,
    // states
    pub now: f64,
    pub start: f64,
    pub shift: Shift,
    pub cranking: bool,
    pub started_since_stop: bool,
    /// When the engine last started.
    pub engine_started: f64,
    pub last_thresholds: LastThresholds,
    pub ledger: Books,
    // outputs
    pub out: Outputs,
}

impl Default for HybridCar {
    fn default() -> Self {
        let mut c = HybridCar {
            split: SplitParameters::default(),
            limits: MachineLimits::THESIS,
            // The engine turns to 5700 rpm, the TMK0175-050 to 5170 rpm: 1.2 keeps the motor
            // within its speed at every engine speed (thesis: ratio and efficiency, 0.95).
            belt: Belt { ratio: 1.2, efficiency: 0.95 },
            driveline: ClutchDriveline::new(CITY_CAR, Gearbox::ADVISOR_5SPD_SI),
            driveline_model: DrivelineModel::Rigid,
            gearbox_efficiency: GearboxEfficiency::Constant,
            gearbox_file: "".into(),
            // Assumed (the thesis gives none): 0.1 K/W and 20 minutes, a few kilograms of oil
            // and casing, 30 K above the ambient at 300 W.
            gearbox_thermal: ThermalNode { r_th: 0.1, tau: 1200.0 },
            gearbox_decay: Decay::default(),
            gearbox_maps: None,
            gearbox_temperature: ZERO_CELSIUS + 20.0,
            // The thesis gives no values: a clutch damper of 1000 N m/rad (17 N m per degree) and
            // 5 N m s/rad, a damping ratio near 0.25 in first gear.
            clutch_compliance: Compliance { stiffness: 1000.0, damping: 5.0 },
            tyre: Tyre::DRY_TARMAC,
            base_mass: 901.0,
            // The chapter-2 driver's bandwidth for the same car: its 400 A s/m and 0.25 A/m times
            // configuration 1's force per ampere, K_m tau_T / r_L = 2.02 * 4.5 / 0.33 = 27.55 N/A.
            driver: SpeedPi { kp: 400.0 * 2.02 * 4.5 / 0.33, ki: 0.25 * 2.02 * 4.5 / 0.33, integral: 0.0 },
            schedule: ShiftSchedule::default(),
            launch: Launch {
                speed: 1200.0 * RPM,
                declutch: 900.0 * RPM,
                governor: 0.1,
                engage: 0.25,
                min_run: 2.0,
            },
            reference: Reference::default(),
            // 0: chosen by the strategy (`step_length`).
            internal_step: 0.0,
            step: 0.0,
            grade: 0.0,
            ambient: ZERO_CELSIUS + 20.0,
            now: 0.0,
            start: 0.0,
            shift: Shift::default(),
            cranking: false,
            started_since_stop: false,
            engine_started: 0.0,
            last_thresholds: LastThresholds::default(),
            ledger: Books::default(),
            out: Outputs::default(),
        };
        c.split.strategy = HybridStrategy::SimpleHybrid;
        c.out.mass = c.base_mass + crate::physics::pm_motor::TMK0175_050.mass;
        c
    }
}

/// What the machines can give at the start of a step.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct Available {
    soc: f64,
    factors: Factors,
    /// The motor's torque as a starter, before the pack's window, the fuzzy factors and the
    /// belt, N m.
    motor_peak: f64,
    /// The motor's limits at the crankshaft after the fuzzy factors, N m.
    motor_max: f64,
    motor_min: f64,
    idle: f64,
    /// The speed at which the engine's full load and best torque are read: max(crankshaft, idle).
    w_eval: f64,
    wot: f64,
    overrun: f64,
}

/// The driver's request as pedals, and the gear's ratio over the wheel radius and efficiency.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct Pedal {
    throttle: f64,
    /// What the driver's force asks of the engine's full load, before the throttle's stop at 1.
    demand: f64,
    brake_force: f64,
    ratio_over_radius: f64,
    gear_efficiency: f64,
}

/// What the car decided at a step's start: what the machines could give, the pedals, the
/// strategy's request and the commands (the clutch already set as they say, the engine started
/// or stopped). The monolithic car decides and drives at once; a chassis decides at the
/// communication point, so that the machines, other FMUs, are told then what it drives with
/// over the step that follows.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Decision {
    available: Available,
    pedal: Pedal,
    requested: f64,
    electric_limit: f64,
    commands: Commands,
    /// The driver's speed error at the decision, and the one its request answers at mid-step.
    error: f64,
    error_mid: f64,
    /// How far the car is from each threshold a decision turns on (`Thresholds`).
    thresholds: Thresholds,
}

impl Decision {
    /// The engine's torque and the motor's at the crankshaft, as commanded.
    pub fn machine_torques(&self) -> (f64, f64) {
        (self.commands.engine, self.commands.motor)
    }
    pub fn factors(&self) -> &Factors {
        &self.available.factors
    }
}

/// What the machines did over a step.
struct Driven {
    mid: Mid,
    energies: Energies,
    /// The engine's impulse (N m s) and the motor's mean torque at its shaft (N m).
    engine_impulse: f64,
    motor_torque: f64,
    /// The motor's losses over the step, and the electric energy it drew from the pack, J.
    motor_loss: f64,
    bus_energy: f64,
}

/// One step for the books: the driveline's energies (with a lock at the end of a gear change),
/// what the machines did, the driver's speed error and the step's length.
struct StepRecord<'a> {
    energies: Energies,
    driven: &'a Driven,
    error: f64,
    dt: f64,
}

/// The signed distances of the car's state from the thresholds at which the decisions change
/// (a sign change between two steps is a decision taken): the up- and down-shift speeds, the
/// throttle's stop, drive against brake, the full-electric limit and its transition band, and
/// the crankshaft's idle, launch and declutch speeds, and a slipping clutch's slip (where it locks).
/// NaN where a threshold does not apply now.
pub type Thresholds = [f64; 10];

/// The thresholds of the last piece of a step, and how long that piece was: their rates, for the
/// prediction of the next crossing.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct LastThresholds {
    pub at: Thresholds,
    pub dt: f64,
}

impl Default for LastThresholds {
    fn default() -> Self {
        LastThresholds { at: [f64::NAN; 10], dt: 0.0 }
    }
}

/// The throttle's demand for a driving force at the wheels (equation 3.6.2 read backwards): the
/// share of the engine's full load `wot` it takes in a gear of ratio over radius `k` and
/// efficiency `eta`; above 1 beyond full throttle.
fn demand(force: f64, k: f64, eta: f64, wot: f64) -> f64 {
    force / (k * eta) / wot.max(1e-9)
}

/// The driver's force, N, of a throttle just open: the engine gives (nearly) no torque and does
/// not over-run.
const JUST_OPEN: f64 = 1e-6;

/// The torque, N m, asked of an engine held running past the strategy's wish: its throttle just
/// open, fired but giving (nearly) nothing.
const HELD_TORQUE: f64 = 1e-9;

/// The lowest gear the car cruises in at its longest step (`HybridCar::cruising`).
const CRUISING_GEAR: i32 = 3;

/// How far, N m, a request with the engine off must be below the transition band's low edge
/// (where the engine starts) for the car to take its pulling step in the lower gears: about
/// seven bands at the default Delta T_linear of 3 N m (`HybridCar::pulling`).
const START_CLEARANCE: f64 = 20.0;

/// When, within dt, a decision's threshold is next crossed if each distance keeps its rate of
/// the last piece (linear prediction), or when a timed phase ends: the gear change's open
/// phase and its end, and the engine's least running time; dt when none is.
pub fn next_crossing(
    now: &Thresholds,
    last: &LastThresholds,
    timed: impl IntoIterator<Item = f64>,
    dt: f64,
) -> f64 {
    let mut first = dt;
    if last.dt > 0.0 {
        for (&g, &g0) in now.iter().zip(&last.at) {
            // moving towards 0 (NaN on either side compares false: that threshold is skipped);
            // the rate only then, the crossing at g / rate = dt_last g / (g0 - g)
            let change = g - g0;
            if g != 0.0 && change * g < 0.0 && g.abs() * last.dt < first * change.abs() {
                first = first.min(-g * last.dt / change);
            }
        }
    }
    for t in timed {
        if t > 0.0 {
            first = first.min(t);
        }
    }
    first
}

impl HybridCar {
    /// The internal step the strategy takes when `internalStep` is 0 and the car cruises
    /// (`cruising`): the longest at which its fuel and charge-corrected fuel stay within 1e-3 of
    /// a 1 ms run on the NEDC, FTP-75, NYCC and US06 and its engine starts within the test's
    /// count (`examples/hybrid_step_error.rs`). Elsewhere, in the first two gears, during a gear
    /// change, a crank or a slipping clutch, it takes `transient_step`.
    ///
    /// The pure ICE and start&stop cars 30 ms everywhere (7.9e-4 at worst, the NYCC's launches,
    /// where the governor runs the engine up over a few steps; 1.2e-3 at 40 ms). The simple and
    /// the full hybrid 40 ms cruising, 20 ms transient (7.3e-4 and 6.5e-4 at worst, the full
    /// hybrid's NYCC aside); the full hybrid without regeneration 30 and 15 ms and 25 ms in the
    /// first two gears while its engine's start or stop is out of reach (`pulling`,
    /// `automatic_pulling_step`; 9.2e-4 on the FTP-75; 1.0e-3 to 1.3e-3 there with 36 / 18,
    /// 40 / 20 or 45 / 15 ms and 15 ms pulling).
    pub fn automatic_step(strategy: HybridStrategy) -> f64 {
        match strategy {
            HybridStrategy::FullHybrid | HybridStrategy::SimpleHybrid => 0.04,
            HybridStrategy::FullHybridNoRegeneration => 0.03,
            HybridStrategy::PureIce | HybridStrategy::StartStop => 0.03,
        }
    }

    /// The internal step in the first two gears and in the transients (`automatic_step`). The
    /// hybrids' electric launches and starts there are decisions at a knife's edge: the
    /// throttle sits at alpha_boost, where the request's slope jumps tenfold, or the request
    /// grazes the full-electric limit, or the car launches from standstill by cranking the
    /// engine or electrically depending on whether it has moved before the request crosses the
    /// limit. A step that moves one by a step changes the fuel by more than 1e-3 on the NYCC
    /// (the simple hybrid at 15 and 25 ms, a start fewer or more) or the FTP-75 (the full
    /// hybrid without regeneration at 20 ms, 1.2e-3): 20 ms for the simple and the full
    /// hybrid (the simple hybrid 1.45e-3 on the NYCC when its second gear cruises at 40 ms
    /// too), 15 ms without regeneration. On the NYCC the full hybrid's fine runs themselves part
    /// by up to 2e-3 (0.5, 2 and 5 ms within 2e-4 of each other, 1 ms 1.8e-3 below them, 45 to
    /// 47 starts from 0.5 to 10 ms): its pack's charge sits in the ramp of the full-electric
    /// limit, a start moves with the charge and the charge with it.
    pub fn automatic_transient_step(strategy: HybridStrategy) -> f64 {
        match strategy {
            HybridStrategy::FullHybrid | HybridStrategy::SimpleHybrid => 0.02,
            HybridStrategy::FullHybridNoRegeneration => 0.015,
            HybridStrategy::PureIce | HybridStrategy::StartStop => 0.03,
        }
    }

    /// The internal step in the first two gears while the engine's start or stop is out of
    /// reach (`pulling`): no gear change under way, and the engine running on the locked clutch
    /// with the request above the full-electric limit (its stop a whole transition band away),
    /// or off with the request not driving or `START_CLEARANCE` below the band. No decision sits
    /// at a knife's edge there, but the driver's loop is stiffer than in the upper gears by the
    /// ratio. The full hybrid without regeneration 25 ms (9.2e-4 at worst, its FTP-75, 9.2e-4 at
    /// its 15 ms transient step; pulling at 30 ms gave 37 starts on the NEDC against the 1 ms
    /// run's 35, and braking with the engine off at 30 ms 76 against 73 on the NEDC with the
    /// FC_INSIGHT engine at 22 % over-running torque; without the request's condition on a
    /// running engine 20 ms moved that NEDC by 2.9e-3, a start fewer; with the engine off and
    /// the request within 10 N m of the band 37 NEDC starts). The others their transient step: on the
    /// NYCC the simple hybrid pulling at its 40 ms cruising step is 1.7e-3 off (at 30 ms
    /// within 9e-4, but its grids divide a second and 30 ms would not), the full hybrid 1.7e-3
    /// and 2.3e-3 at 40 and 30 ms.
    pub fn automatic_pulling_step(strategy: HybridStrategy) -> f64 {
        match strategy {
            HybridStrategy::FullHybridNoRegeneration => 0.025,
            _ => Self::automatic_transient_step(strategy),
        }
    }

    /// The transient step in use: `internalStep` (one step everywhere), or the strategy's.
    pub fn transient_step(&self) -> f64 {
        if self.internal_step > 0.0 {
            self.internal_step
        } else {
            Self::automatic_transient_step(self.split.strategy)
        }
    }

    /// The host's internal step: `internalStep`, or with the strategy's own steps the whole
    /// communication step, which the car cuts itself (`piece_limit`).
    pub fn host_step(&self) -> f64 {
        pieces::host_step(self.internal_step)
    }

    /// How much of the `rest` of a host's internal step from t0 the next piece may take: with
    /// `internalStep` given all of it (one step everywhere); standing, up to where the reference
    /// next moves; else up to the next point of the cruising or the transient step's grid, laid
    /// from the run's start (the transient step divides the cruising one), so that where the
    /// car cruises its pieces are those of a host stepping at the cruising step, whatever the
    /// host's communication steps.
    fn piece_limit<E: Crank>(&mut self, engine: &E, t0: f64, rest: f64) -> f64 {
        if self.internal_step > 0.0 {
            return rest;
        }
        if let Some(still) = self.standing(engine, t0) {
            if still >= SHORTEST_PIECE {
                return rest.min(still);
            }
        }
        let grid = if !self.settled(engine) {
            self.transient_step()
        } else if self.driveline.gear >= CRUISING_GEAR {
            self.step_length()
        } else if self.pulling(engine) {
            // (with `internalStep` given the piece was the whole rest above)
            Self::automatic_pulling_step(self.split.strategy)
        } else {
            self.transient_step()
        };
        pieces::on_grid(t0 - self.start, grid, rest)
    }

    /// Settled below the cruising gears with the engine's start or stop clear of the request:
    /// the engine running with the request above the full-electric limit (its stop a whole
    /// transition band away), or the engine off with the request not driving or more than
    /// `START_CLEARANCE` below the band's low edge, where the engine would start.
    fn pulling<E: Crank>(&self, engine: &E) -> bool {
        let (requested, limit) = (self.out.requested, self.out.electric_limit);
        if engine.running() {
            requested > limit
        } else {
            requested <= 0.0 || requested < limit - self.split.delta_linear.max(0.0) - START_CLEARANCE
        }
    }

    /// No gear change under way, no crank, the clutch locked or open with the engine off: in
    /// third gear or above the car cruises, where no decision sits at a knife's edge
    /// (`automatic_transient_step`) and the thresholds are located within the step (`piece`);
    /// below, it pulls where the engine's start or stop is out of reach (`pulling`).
    fn settled<E: Crank>(&self, engine: &E) -> bool {
        let clutch = match self.driveline.clutch {
            Clutch::Locked => true,
            Clutch::Open => !engine.running(),
            Clutch::Slipping => false,
        };
        clutch && !self.shift.active && !self.cranking
    }

    /// How long the car may stand in one piece from t0: at rest with its engine off, for as long
    /// as the reference stays at rest. Only the pack's and the machines' temperatures move then,
    /// by exact decays, so any length is exact. None when it does not stand.
    fn standing<E: Crank>(&mut self, engine: &E, t0: f64) -> Option<f64> {
        if engine.running() || self.driveline.v > 0.0 {
            return None;
        }
        let since = t0 - self.start;
        self.reference.at_rest_until(since).map(|until| until - since)
    }

    /// The highest crankshaft speed the run needs: the up-shift speed in the lower gears, and in
    /// top gear the speed at the reference's highest (None when the reference is an input).
    pub fn highest_crank_speed(&self) -> Option<f64> {
        let cycle = self.reference.cycle.as_ref()?;
        let v_max = cycle.speed.iter().fold(0.0f64, |m, &v| m.max(v));
        let d = &self.driveline;
        let top = d.gearbox.ratio(d.gearbox.gears) / d.car.radius * v_max;
        Some(top.max(self.schedule.up))
    }

    /// The internal step in use: `internalStep`, or the strategy's when it is 0.
    pub fn step_length(&self) -> f64 {
        if self.internal_step > 0.0 {
            self.internal_step
        } else {
            Self::automatic_step(self.split.strategy)
        }
    }

    /// First half of initialization, before the machines: the parameters checked, the
    /// reference and the gearbox table read, the clock started.
    pub fn prepare(&mut self, env: &dyn Env) -> Result<(), String> {
        if self.internal_step > 0.0 && self.internal_step < 1e-4 {
            return Err(format!(
                "internalStep = {} s: 0 (the strategy's own) or at least 1e-4 s",
                self.internal_step
            ));
        }
        self.driveline.gearbox.check()?;
        self.schedule.check()?;
        self.limits.check()?;
        self.split.electric_soc.check("electricMode.socFull/socNone")?;
        // A highest speed of 0 turns full-electric mode off; otherwise the fade needs a band.
        let (full, max) = (self.split.electric_speed.one, self.split.electric_speed.zero);
        if max > 0.0 && full >= max {
            return Err(format!(
                "electricMode.fullSpeed ({} m/s) must be below electricMode.maxSpeed ({} m/s), or maxSpeed 0 (no full-electric mode)",
                self.split.electric_speed.one, self.split.electric_speed.zero
            ));
        }
        if self.launch.declutch >= self.launch.speed {
            return Err(format!(
                "launch.declutchSpeed ({} rad/s) must be below launch.speed ({} rad/s)",
                self.launch.declutch, self.launch.speed
            ));
        }
        self.reference.load(env)?;
        self.gearbox_thermal.check().map_err(|e| format!("gearbox thermal node: {e}"))?;
        self.gearbox_maps = match self.gearbox_efficiency {
            GearboxEfficiency::Constant => None,
            GearboxEfficiency::Table => {
                let path = if self.gearbox_file.is_empty() {
                    env.resource_dir()
                        .ok_or("the example gearbox table is read from the FMU's resources, but no fmuResourceLocation was given")?
                        .join("gearbox_efficiency_example.csv")
                } else {
                    std::path::PathBuf::from(&*self.gearbox_file)
                };
                let maps = EfficiencyMaps::from_csv(&*env.table(&path)?)?;
                if maps.gears.len() < self.driveline.gearbox.gears as usize {
                    return Err(format!(
                        "{}: {} gears in the table, gearbox.gears = {}",
                        path.display(),
                        maps.gears.len(),
                        self.driveline.gearbox.gears
                    ));
                }
                Some(Arc::new(maps))
            }
        };
        self.gearbox_temperature = self.ambient;
        self.start = env.start_time();
        self.step = self.step_length();
        self.now = self.start;
        let d = &mut self.driveline;
        d.compliance =
            (self.driveline_model == DrivelineModel::ClutchCompliance).then_some(self.clutch_compliance);
        d.tyre = match self.driveline_model {
            DrivelineModel::TyreLinear => Some(Tyre { law: TyreLaw::Linear, ..self.tyre }),
            DrivelineModel::TyreMagicFormula => Some(Tyre { law: TyreLaw::MagicFormula, ..self.tyre }),
            _ => None,
        };
        if let Some(t) = d.tyre {
            t.check()?;
        }
        d.twist = 0.0;
        d.tyre_slip = 0.0;
        d.gear = 1;
        d.v = self.reference.at(0.0);
        d.wheel_v = d.v;
        Ok(())
    }

    /// Second half, once the machines are known: their inertias on the crankshaft (the motor's
    /// through the belt), the motor's mass, and the engine's state at the start.
    pub fn finish_start<E: Crank, M: BeltMotor>(&mut self, engine: &mut E, motor: &M, motor_mass: f64) {
        let d = &mut self.driveline;
        d.car.mass = self.base_mass + motor_mass;
        self.out.mass = d.car.mass;
        d.j_p = engine.inertia() + motor.inertia() / (self.belt.ratio * self.belt.ratio);
        // Every strategy but the first starts with the engine off at a standstill; the first idles.
        let pure = self.split.strategy == HybridStrategy::PureIce;
        let mut on = pure;
        d.omega = if pure { engine.idle_speed() } else { 0.0 };
        d.clutch = if pure { Clutch::Open } else { Clutch::Locked };
        if d.v > 0.0 {
            // A cycle that starts moving: in gear, clutch locked, engine running.
            d.clutch = Clutch::Locked;
            d.omega = d.omega_gear(d.v);
            on = true;
        }
        engine.start_running(on);
        d.slope = crate::physics::road_load::Slope::new(100.0 * self.grade);
        self.driver.integral = 0.0;
        self.shift = Shift::default();
        self.cranking = false;
        self.started_since_stop = on;
        self.engine_started = self.start;
        self.last_thresholds = LastThresholds::default();
        self.ledger = Books::default();
        self.ledger.kinetic0 = d.kinetic_crank();
    }

    /// One internal step from t: reference -> driver -> the machines' limits -> split -> clutch
    /// mode (`decide`), then machines -> driveline -> gear change -> books (`drive`); cut into
    /// pieces where a decision's threshold is predicted to be crossed within it (`piece`), so that
    /// the decisions are taken where their thresholds are, not where the steps happen to end,
    /// and into equal pieces of the transient step unless the car cruises or stands
    /// (`piece_limit`).
    pub fn advance<E: Crank, M: BeltMotor, B: Pack>(
        &mut self,
        engine: &mut E,
        motor: &mut M,
        bus: &mut B,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError> {
        let mut walk = Walk::new(t, dt);
        while let Some((t0, rest)) = walk.rest() {
            let left = self.piece_limit(engine, t0, rest);
            let mut d = self.decide(engine, motor, bus, t0, left, None);
            // (the decision is amended in place: moved whole into a tuple, it was copied a piece)
            let length = match self.coasting_share(&d, engine) {
                // The piece shared between the closed throttle and the throttle just open, as the
                // driver's force would alternate between them (`coasting_share`): the engine
                // closed for its share and open for the rest, the motor at its mean (it could not
                // follow the alternation, nor can the crankshaft).
                Some(closed) => {
                    let open = self.decide(engine, motor, bus, t0, left, Some(JUST_OPEN));
                    let c = &mut d.commands;
                    c.engine = open.commands.engine;
                    c.motor = (1.0 - closed) * open.commands.motor + closed * c.motor;
                    c.closed_share = closed;
                    left
                }
                None => self.piece(&d, engine, t0, left),
            };
            let (t0, length) = walk.take(length);
            self.drive(&d, engine, motor, bus, t0, length, env)?;
            self.last_thresholds = LastThresholds { at: d.thresholds, dt: length };
        }
        Ok(())
    }

    /// The decision at t from the car's state and what the machines and the pack say they can
    /// give: the reference and the driver's force, the pedals, the strategy's split, the clutch's
    /// mode and the commands; the clutch set and the engine started or stopped as they say. The
    /// driver's force is the one that meets the reference at mid-step of a step of dt, the car's
    /// answer to it predicted in the gear engaged (`SpeedPi::request_over`: implicit, second
    /// order, where the force from the error at t alone lags the car by a step); with `forced`,
    /// that force instead of the driver's (the coasting share's piece with the throttle just open).
    pub fn decide<E: Crank, M: BeltMotor, B: Pack>(
        &mut self,
        engine: &mut E,
        motor: &M,
        bus: &B,
        t: f64,
        dt: f64,
        forced: Option<f64>,
    ) -> Decision {
        let since = t - self.start;
        let v_ref = self.reference.stepping(since);
        let v_ref_mid = self.reference.stepping(since + 0.5 * dt);
        let v0 = self.driveline.v;
        let error = v_ref - v0;
        let gear = if self.shift.active { self.shift.to } else { self.driveline.gear };
        let (gain, drift) = self.driveline.response(gear);
        let a = self.available(engine, motor, bus);
        let delivered = self.delivered_force(&a, gear);
        let (force, error_mid) = self.driver.request_over_map(v_ref_mid, v0, drift, gain, dt, delivered);
        let force = forced.unwrap_or(force);
        if v0 <= 0.0 && v_ref <= 0.0 {
            self.started_since_stop = false;
        }
        let pedal = self.pedal(force, a.wot);
        let situation = Situation {
            throttle: pedal.throttle,
            brake_force: pedal.brake_force,
            speed: v0,
            soc: a.soc,
            engine_max: a.wot,
            engine_overrun: a.overrun,
            motor_max: a.motor_max,
            motor_min: a.motor_min,
            coupled: self.driveline.clutch == Clutch::Locked,
            ratio_over_radius: pedal.ratio_over_radius,
            gear_efficiency: pedal.gear_efficiency,
            started_since_stop: self.started_since_stop,
        };
        let w_eval = a.w_eval;
        let s = split(&self.split, &situation, |lo, hi| engine.best_torque_within(w_eval, lo, hi));
        let c = self.clutch_commands(engine, &a, &pedal, &s, t);
        if c.engine_on && !engine.running() {
            self.engine_started = t;
        }
        engine.set_running(c.engine_on);
        if c.engine_on {
            self.started_since_stop = true;
        }
        Decision {
            available: a,
            pedal,
            requested: s.requested,
            electric_limit: s.electric_limit,
            commands: c,
            error,
            error_mid,
            thresholds: self.thresholds(force, &pedal, &a, &s),
        }
    }

    /// The step from t with decision `d`: the driver's integral, the machines, the driveline,
    /// the gear change, the books.
    #[allow(clippy::too_many_arguments)]
    pub fn drive<E: Crank, M: BeltMotor, B: Pack>(
        &mut self,
        d: &Decision,
        engine: &mut E,
        motor: &mut M,
        bus: &mut B,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError> {
        let (a, pedal, c) = (&d.available, &d.pedal, &d.commands);
        self.driver.integrate(d.error_mid, dt, pedal.throttle >= 1.0, false);
        self.update_gearbox_table();
        let driven = self.drive_machines(engine, motor, bus, c, a, t, dt, env)?;
        let mut e = driven.energies;
        self.shift_gears(&mut e, dt);
        self.book(&StepRecord { energies: e, driven: &driven, error: d.error, dt });
        let o = &mut self.out;
        (o.throttle, o.brake_request, o.requested, o.electric_limit) =
            (pedal.throttle, pedal.brake_force, d.requested, d.electric_limit);
        (o.motor_max, o.motor_min, o.factor_drive, o.factor_brake) =
            (a.motor_max, a.motor_min, a.factors.drive, a.factors.brake);
        o.clutch_torque = if self.driveline.clutch == Clutch::Locked {
            e.clutch / (driven.mid.omega * dt).max(1e-12)
        } else {
            c.clutch_torque
        };
        self.now = t + dt;
        Ok(())
    }

    /// What the machines can give now: the motor's limits through the fuzzy factors and the belt,
    /// the engine's full load and over-running torque.
    fn available<E: Crank, M: BeltMotor, B: Pack>(&self, engine: &mut E, motor: &M, bus: &B) -> Available {
        let w0 = self.driveline.omega;
        let (soc, theta_batt) = (bus.soc(), bus.temperature());
        let factors = self.limits.factors(soc, motor.temperature(), theta_batt);
        let Limits { drive: m_max, brake: m_min } = motor.limits();
        let idle = engine.idle_speed();
        let w_eval = w0.max(idle);
        Available {
            soc,
            factors,
            motor_peak: motor.starter_torque(),
            motor_max: self.belt.to_crank(m_max.max(0.0) * factors.drive),
            motor_min: self.belt.to_crank(m_min.min(0.0) * factors.brake),
            idle,
            w_eval,
            wot: engine.full_load(w_eval),
            overrun: engine.overrun(w0),
        }
    }

    /// The force at the wheels the powertrain gives for the driver's force, in the gear engaged
    /// (or being engaged): the force itself below alpha_boost's throttle and when braking, the
    /// request of equation 3.6.23 above it (the motor's boost, a slope up to ten times steeper),
    /// that of full throttle beyond it. What the driver's implicit step predicts the car with.
    fn delivered_force(&self, a: &Available, gear: i32) -> impl Fn(f64) -> f64 {
        let (k, eta) = self.gear_factors(gear);
        let motor_max = if self.split.strategy.uses_motor() { a.motor_max.max(0.0) } else { 0.0 };
        let (wot, alpha) = (a.wot, self.split.alpha_boost);
        move |force: f64| {
            if force <= 0.0 {
                force
            } else {
                k * eta * requested_torque(demand(force, k, eta, wot), wot, motor_max, alpha)
            }
        }
    }

    /// The gear's ratio over the wheel's radius (crankshaft torque to wheel force) and its
    /// efficiency.
    fn gear_factors(&self, gear: i32) -> (f64, f64) {
        let d = &self.driveline;
        (d.gearbox.ratio(gear) / d.car.radius, d.gearbox.efficiency(gear))
    }

    /// The driver's force as a throttle (equation 3.6.2 read backwards) or a braking request, in
    /// the gear engaged (or being engaged).
    fn pedal(&self, force: f64, wot: f64) -> Pedal {
        let gear = if self.shift.active { self.shift.to } else { self.driveline.gear };
        let (k, eta) = self.gear_factors(gear);
        let demand = if force > 0.0 { demand(force, k, eta, wot) } else { 0.0 };
        let (throttle, brake_force) = if force > 0.0 { (demand.min(1.0), 0.0) } else { (0.0, -force) };
        Pedal { throttle, demand, brake_force, ratio_over_radius: k, gear_efficiency: eta }
    }

    /// The share of the step to drive with the throttle closed when the driver asks for less
    /// braking than the over-running engine gives by itself (the friction brakes and the motor
    /// idle, the clutch locked): the engine's torque jumps there from its over-running torque
    /// (throttle closed) to 0 (throttle just open), so the driver's force would chatter about 0
    /// at any step, with a share of closed throttle, and of fuel, that moves with the step. The
    /// continuous solution (Filippov's) shares the time between the two so that the mean
    /// torque is the one asked for: closed for wanted / overrun of it, just open for the rest.
    fn coasting_share<E: Crank>(&self, d: &Decision, engine: &E) -> Option<f64> {
        let (p, c) = (&d.pedal, &d.commands);
        let coupled = self.driveline.clutch == Clutch::Locked && !self.shift.active && !self.cranking;
        if !(coupled
            && engine.running()
            && c.engine_on
            && p.brake_force > 0.0
            && c.brakes <= 0.0
            && c.motor == 0.0)
        {
            return None;
        }
        let overrun = d.available.overrun;
        let wanted = -p.brake_force * p.gear_efficiency / p.ratio_over_radius;
        let share = wanted / overrun;
        (overrun < 0.0 && share > 0.0 && share < 1.0).then_some(share)
    }

    /// The distances from the decisions' thresholds now (`Thresholds`).
    fn thresholds(&self, force: f64, pedal: &Pedal, a: &Available, s: &Split) -> Thresholds {
        let d = &self.driveline;
        let (w, nan) = (d.omega, f64::NAN);
        let shifts = !self.shift.active && d.clutch == Clutch::Locked;
        let up = if shifts && d.gear < d.gearbox.gears { w - self.schedule.up } else { nan };
        let down = if shifts && d.gear > 1 { w - self.schedule.down } else { nan };
        let wot = if force > 0.0 { pedal.demand - 1.0 } else { nan };
        let electric = self.split.strategy.uses_motor() && s.electric_limit > 0.0;
        let (full, band) = if electric {
            (s.requested - (s.electric_limit - self.split.delta_linear), s.requested - s.electric_limit)
        } else {
            (nan, nan)
        };
        let slip = if !self.shift.active && d.clutch == Clutch::Slipping { w - d.gear_speed() } else { nan };
        [up, down, wot, force, full, band, w - a.idle, w - self.launch.speed, w - self.launch.declutch, slip]
    }

    /// When within dt the step is cut: the first predicted crossing of a threshold, or the end
    /// of a timed phase; not into a piece shorter than `SHORTEST_PIECE`, nor leaving one.
    fn piece<E: Crank>(&self, d: &Decision, engine: &E, t: f64, dt: f64) -> f64 {
        if dt <= 2.0 * SHORTEST_PIECE {
            return dt;
        }
        let sh = &self.shift;
        let timed = [
            if sh.active { 0.5 * self.schedule.duration - sh.elapsed } else { 0.0 },
            if sh.active { self.schedule.duration - sh.elapsed } else { 0.0 },
            if engine.running() { self.engine_started + self.launch.min_run - t } else { 0.0 },
        ];
        let cut = next_crossing(&d.thresholds, &self.last_thresholds, timed, dt);
        if cut >= dt - SHORTEST_PIECE {
            dt
        } else {
            cut.max(SHORTEST_PIECE)
        }
    }

    /// The clutch's mode from the car's state and the commands it gives the machines, applied to
    /// the clutch (`clutch_mode`).
    fn clutch_commands<E: Crank>(
        &mut self,
        engine: &E,
        a: &Available,
        pedal: &Pedal,
        s: &Split,
        t: f64,
    ) -> Commands {
        let (v0, w0) = (self.driveline.v, self.driveline.omega);
        // An engine started less than its least running time ago runs on when the strategy would
        // stop it; driving, it is held fired at no torque (the motor drives, as the split says)
        // rather than with its throttle closed, over-running: closed, it would brake the car,
        // the driver would press on, the split's request would climb back to the full-electric
        // limit and sit there, the engine chattering between its throttle closed and just open.
        let mut engine_wanted = s.engine_on;
        let mut held = false;
        if !engine_wanted && engine.running() && v0 > 0.0 && t - self.engine_started < self.launch.min_run {
            engine_wanted = true;
            held = pedal.brake_force <= 0.0;
        }
        let d = &self.driveline;
        let gear_speed = d.gear_speed();
        let inputs = ClutchInputs {
            shifting: self.shift.active,
            shift_open_phase: self.shift.open_phase(&self.schedule),
            engine_wanted,
            engine_running: engine.running(),
            crank_speed: w0,
            idle: a.idle,
            car_speed: v0,
            clutch: d.clutch,
            gear: d.gear,
            gear_speed,
            throttle: pedal.throttle,
        };
        let mode = clutch_mode::decide(&inputs, &self.launch);
        let asked = Asked {
            engine_on: engine_wanted,
            engine: if held { HELD_TORQUE } else { s.engine },
            motor: s.motor,
            brakes: s.brakes,
            requested: s.requested,
        };
        let context = Context {
            brake_request: pedal.brake_force,
            engine_running: engine.running(),
            motor_max: a.motor_max,
            starter_max: self.belt.to_crank(a.motor_peak.max(0.0)),
            j_p: d.j_p,
            slip: w0 - gear_speed,
            crank_speed: w0,
            shift_remaining: self.shift.remaining(&self.schedule),
        };
        let c =
            clutch_mode::commands(mode, &asked, &context, &self.launch, || engine.full_load(w0.max(a.idle)));
        self.cranking = mode == ClutchMode::Cranking;
        let d = &mut self.driveline;
        if mode == ClutchMode::StopAndLock {
            // The crankshaft's kinetic energy is lost as the engine stops declutched.
            self.ledger.engine_stop_loss += d.kinetic_crank();
            d.omega = 0.0;
            d.lock();
        } else if let Some(clutch) = c.clutch {
            d.clutch = clutch;
        }
        c
    }

    /// What the pack lets the motor draw and return, through the fuzzy factors that limit its
    /// torques, except while it cranks the engine: where a factor is 0 the motor draws or returns
    /// nothing, so that at the SOC limits it does not drain or fill the pack with its no-load
    /// losses (it takes them from the crankshaft instead).
    pub fn motor_window(&self, pack: PowerWindow, f: &Factors) -> PowerWindow {
        if self.cranking {
            pack
        } else {
            PowerWindow { max: pack.max * f.drive, min: pack.min * f.brake }
        }
    }

    /// The gearbox table's efficiency at the last step's clutch torque, held over this one.
    #[inline]
    fn update_gearbox_table(&mut self) {
        if let Some(maps) = &self.gearbox_maps {
            let d = &mut self.driveline;
            let g = d.gear;
            d.gearbox.efficiency[(g - 1) as usize] =
                maps.efficiency(g, self.gearbox_temperature, self.out.clutch_torque, d.gear_speed());
        }
    }

    /// The machines driven at the mid-step speeds predicted with the torques asked for, the
    /// driveline advanced with what they gave, the pack paid, the gearbox's node heated.
    #[allow(clippy::too_many_arguments)]
    fn drive_machines<E: Crank, M: BeltMotor, B: Pack>(
        &mut self,
        engine: &mut E,
        motor: &mut M,
        bus: &mut B,
        c: &Commands,
        a: &Available,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<Driven, StepError> {
        let open = if c.engine_on && c.engine > 0.0 { c.engine } else { a.overrun };
        let sigma = c.closed_share;
        let predicted = sigma * a.overrun + (1.0 - sigma) * open;
        let loads = Loads { crank: predicted + c.motor, clutch: c.clutch_torque, brake: c.brakes };
        let d = &mut self.driveline;
        d.set_grade(100.0 * self.grade);
        let mid = d.predict_mid(&loads, dt);
        let at = Surroundings {
            omega: mid.omega,
            v_dc: 0.0,
            power: PowerWindow::UNLIMITED,
            ambient: self.ambient,
        };
        let engine_impulse = if sigma > 0.0 {
            let closed = sigma * dt;
            engine.drive(0.0, at, t, closed, env)?
                + engine.drive(c.engine, at, t + closed, dt - closed, env)?
        } else {
            engine.drive(c.engine, at, t, dt, env)?
        };
        let motor_at = Surroundings {
            omega: mid.omega / self.belt.ratio,
            v_dc: bus.voltage(),
            power: self.motor_window(bus.power_window(), &a.factors),
            ambient: self.ambient,
        };
        let (e0, l0) = (motor.electric_energy(), motor.losses());
        let motor_impulse = motor.drive(self.belt.to_motor(c.motor), motor_at, t, dt, env)?;
        let t_em = motor_impulse / dt;
        let loads = Loads { crank: engine_impulse / dt + self.belt.to_crank(t_em), ..loads };
        let energies = self.driveline.advance(&loads, mid, dt);
        let bus_energy = motor.electric_energy() - e0;
        bus.deliver(bus_energy, 1.0, self.ambient, t, dt, env)?;
        self.gearbox_temperature = self.gearbox_thermal.step_cached(
            &mut self.gearbox_decay,
            self.gearbox_temperature,
            self.ambient,
            energies.gearbox / dt,
            dt,
        );
        Ok(Driven {
            mid,
            energies,
            engine_impulse,
            motor_torque: t_em,
            motor_loss: motor.losses() - l0,
            bus_energy,
        })
    }

    /// The gear change under way, or the next one (a change that ends locks the clutch, and
    /// what that lock passes and dissipates joins the step's energies).
    fn shift_gears(&mut self, e: &mut Energies, dt: f64) {
        let d = &mut self.driveline;
        if self.shift.active {
            self.shift.elapsed += dt;
            if self.shift.elapsed >= self.schedule.duration - 1e-9 {
                if d.clutch != Clutch::Locked {
                    let lock = d.lock();
                    e.clutch += lock.clutch;
                    e.slip += lock.slip;
                }
                self.shift.active = false;
            }
        } else if d.clutch == Clutch::Locked && !self.cranking {
            if let Some(g) = self.schedule.next_gear(&d.gearbox, d.gear, d.omega) {
                self.shift.begin(d.gear, g, d.omega);
                d.gear = g;
                d.clutch = Clutch::Open;
            }
        }
    }

    /// The step's energies into the books of sections 3.6.3 to 3.6.11: the motor's and the
    /// belt's losses on the side the power flowed, the clutch's work by its sign, the road's.
    fn book(&mut self, step: &StepRecord) {
        let (e, m, dt) = (&step.energies, step.driven, step.dt);
        let l = &mut self.ledger;
        let p_em = m.motor_torque * m.mid.omega / self.belt.ratio * dt;
        let eta_b = self.belt.efficiency;
        if p_em >= 0.0 {
            l.belt_drive_loss += (1.0 - eta_b) * p_em;
            l.motor_drive_loss += m.motor_loss;
        } else {
            l.belt_brake_loss += (1.0 - eta_b) / eta_b * -p_em;
            l.motor_brake_loss += m.motor_loss;
        }
        if e.clutch >= 0.0 {
            l.clutch_positive += e.clutch;
        } else {
            l.clutch_negative -= e.clutch;
        }
        l.clutch_slip += e.slip;
        l.gearbox += e.gearbox;
        l.drag += e.drag;
        l.rolling += e.rolling;
        l.grade += e.grade;
        l.brakes += e.brakes;
        l.tyre_work += e.tyre;
        l.bus += m.bus_energy;
        l.engine_work += m.engine_impulse * m.mid.omega;
        l.motor_work += p_em;
        l.distance += m.mid.v * dt;
        l.error_max = l.error_max.max(step.error.abs());
        l.error_sq_time += step.error * step.error * dt;
        l.time += dt;
    }

    /// The car side: what crossed the clutch against the road, the brakes and the kinetic energy.
    pub fn vehicle_balance(&self) -> Balance {
        let l = &self.ledger;
        let mut b = Balance::default();
        self.road_terms(b.supplied("clutch, net", l.clutch_positive - l.clutch_negative));
        b
    }

    /// The shafts' side: the engine's and the motor's work on their shafts against the belt,
    /// the crankshaft's kinetic energy and everything after the clutch. What the chassis can
    /// book with the machines outside it.
    pub fn shaft_balance(&self) -> Balance {
        let l = &self.ledger;
        let mut b = Balance::default();
        b.supplied("engine's shaft work", l.engine_work)
            .supplied("motor's shaft work", l.motor_work)
            .spent("belt", l.belt_drive_loss + l.belt_brake_loss)
            .spent("crankshaft stopped declutched", l.engine_stop_loss)
            .spent("crankshaft kinetic", self.driveline.kinetic_crank() - l.kinetic0);
        self.road_terms(&mut b);
        b
    }

    /// `b` with what happens after the clutch: its slip, the gearbox, the road, the brakes, the
    /// car's kinetic energy and the clutch spring's.
    fn road_terms(&self, b: &mut Balance) {
        let l = &self.ledger;
        b.spent("clutch slip", l.clutch_slip)
            .spent("gearbox", l.gearbox)
            .spent("drag", l.drag)
            .spent("rolling", l.rolling)
            .spent("grade", l.grade)
            .spent("friction brakes", l.brakes)
            .spent("tyres' slip", l.tyre_work - self.driveline.tyre_energy())
            .spent("tyres' deflection", self.driveline.tyre_energy())
            .spent("car kinetic", self.driveline.kinetic_vehicle())
            .spent("clutch spring", self.driveline.spring_energy());
    }

    pub fn update_outputs(&mut self) {
        let reference = self.reference.at(self.now - self.start);
        let l = &self.ledger;
        let o = &mut self.out;
        o.reference = reference;
        o.kinetic_vehicle = self.driveline.kinetic_vehicle();
        o.error_rms = if l.time > 0.0 { (l.error_sq_time / l.time).sqrt() } else { 0.0 };
        self.out.vehicle_balance = self.vehicle_balance().residual();
        self.out.shaft_balance = self.shaft_balance().residual();
    }
}

/// The car's variables, taken by both hybrids with `Var::children("", ...)`.
pub static HYBRID_CAR: LazyLock<Vec<Var<HybridCar>>> = LazyLock::new(|| {
    type V = HybridCar;
    let wh = |var: Var<V>, what: &'static str| var.output().display(&JOULE, "Wh").describe(what);
    let mut v = vec![
        enumeration!(V, "strategy", split.strategy)
            .parameter()
            .describe("Torque-split strategy of section 3.6.2.2").begins(groups::STRATEGY),
        real!(V, "strategy.alphaBoost", split.alpha_boost)
            .parameter()
            .display(&ONE, "%")
            .range(0.01, 1.0)
            .describe("Throttle above which the motor boosts, alpha_boost of equation 3.6.23"),
        real!(V, "strategy.deltaTLinear", split.delta_linear)
            .parameter()
            .unit(&NEWTON_METRE)
            .min(0.0)
            .describe("Width of the linear transition out of full-electric mode, Delta T_linear of 3.6.22"),
        real!(V, "electricMode.maxSpeed", split.electric_speed.zero)
            .parameter()
            .display(&METRE_PER_SECOND, "km/h")
            .range(0.0, 100.0)
            .describe(
                "Highest speed of full-electric mode (Figure 3.6.8; the thesis sweeps it up to 120 km/h)",
            ),
        real!(V, "electricMode.fullSpeed", split.electric_speed.one)
            .parameter()
            .display(&METRE_PER_SECOND, "km/h")
            .range(0.0, 100.0)
            .describe(
                "Speed up to which full-electric mode may use all of T_EMmax (below electricMode.maxSpeed)",
            ),
        real!(V, "electricMode.socFull", split.electric_soc.one)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("SOC from which full-electric mode may use all of T_EMmax (Figure 3.6.8)"),
        real!(V, "electricMode.socNone", split.electric_soc.zero)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("SOC at and below which full-electric mode is not allowed"),
        real!(V, "limits.socDriveFull", limits.soc_drive.one)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Figure 3.6.3a: SOC above which the motor may drive with all its torque"),
        real!(V, "limits.socDriveNone", limits.soc_drive.zero)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Figure 3.6.3a: SOC at which the motor may no longer drive"),
        real!(V, "limits.socBrakeFull", limits.soc_brake.one)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Figure 3.6.3b: SOC below which the motor may brake with all its torque"),
        real!(V, "limits.socBrakeNone", limits.soc_brake.zero)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Figure 3.6.3b: SOC at which the motor may no longer brake (charge)"),
        real!(V, "limits.motorTemperatureFull", limits.machine_temperature.one)
            .parameter()
            .display(&KELVIN, "degC")
            .range(173.15, 573.15)
            .describe("Figure 3.6.3c: motor temperature up to which it may use all its torque"),
        real!(V, "limits.motorTemperatureNone", limits.machine_temperature.zero)
            .parameter()
            .display(&KELVIN, "degC")
            .range(173.15, 573.15)
            .describe("Figure 3.6.3c: motor temperature at which it may no longer be used"),
        real!(V, "limits.batteryTemperatureFull", limits.battery_temperature.one)
            .parameter()
            .display(&KELVIN, "degC")
            .range(173.15, 573.15)
            .describe("Figure 3.6.3d: battery temperature up to which the motor may use all its torque"),
        real!(V, "limits.batteryTemperatureNone", limits.battery_temperature.zero)
            .parameter()
            .display(&KELVIN, "degC")
            .range(173.15, 573.15)
            .describe("Figure 3.6.3d: battery temperature at which the motor may no longer be used"),
        real!(V, "belt.ratio", belt.ratio)
            .parameter()
            .unit(&ONE)
            .range(0.1, 10.0)
            .describe("tau_belt = w_ICE / w_EM (equation 3.2.4)").begins(groups::PARAMETERS),
        real!(V, "belt.efficiency", belt.efficiency)
            .parameter()
            .display(&ONE, "%")
            .range(0.5, 1.0)
            .describe("eta_belt (thesis: 95 %)"),
        enumeration!(V, "gearbox.efficiencyModel", gearbox_efficiency).parameter()
            .describe("The gearbox's efficiency: constant per gear, or a table over temperature, torque and speed"),
        crate::string!(V, "gearbox.efficiencyFile", gearbox_file).parameter()
            .describe("CSV gear,temperature_K,torque_Nm,speed_rad_s,efficiency (empty: resources/gearbox_efficiency_example.csv, not measured)"),
        real!(V, "gearbox.Rth", gearbox_thermal.r_th).parameter().unit(&KELVIN_PER_WATT).min(1e-6)
            .describe("Thermal resistance of the gearbox to the ambient (assumed 0.1 K/W)"),
        real!(V, "gearbox.tauTh", gearbox_thermal.tau).parameter().unit(&SECOND).min(1e-3)
            .describe("Thermal time constant of the gearbox (assumed 1200 s)"),
        integer!(V, "gearbox.gears", driveline.gearbox.gears)
            .parameter()
            .range(1.0, 5.0)
            .describe("Number of gears used (of gearbox.ratio1 to gearbox.ratio5)"),
    ];
    const RATIOS: [&str; 5] =
        ["gearbox.ratio1", "gearbox.ratio2", "gearbox.ratio3", "gearbox.ratio4", "gearbox.ratio5"];
    const EFFICIENCIES: [&str; 5] = [
        "gearbox.efficiency1",
        "gearbox.efficiency2",
        "gearbox.efficiency3",
        "gearbox.efficiency4",
        "gearbox.efficiency5",
    ];
    for k in 0..5 {
        v.push(
            Var::real_at(
                RATIOS[k],
                k,
                |v: &V, k| v.driveline.gearbox.ratios[k],
                |v, k, x| v.driveline.gearbox.ratios[k] = x,
            )
            .parameter()
            .unit(&ONE)
            .range(0.1, 20.0)
            .describe("Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)"),
        );
        v.push(
            Var::real_at(
                EFFICIENCIES[k],
                k,
                |v: &V, k| v.driveline.gearbox.efficiency[k],
                |v, k, x| v.driveline.gearbox.efficiency[k] = x,
            )
            .parameter()
            .display(&ONE, "%")
            .range(0.01, 1.0)
            .describe("Gearbox efficiency in this gear, either way of the power (assumed 95 %)"),
        );
    }
    v.extend([
        real!(V, "gearbox.finalDrive", driveline.gearbox.final_drive).parameter().unit(&ONE).range(0.5, 20.0)
            .describe("Final-drive ratio tau_final (ADVISOR TX_5SPD_SI: 4.06)"),
        real!(V, "shift.upshiftSpeed", schedule.up).parameter().display(&RAD_PER_SECOND, "rpm").min(1.0)
            .describe("Engine speed above which the driver shifts up (thesis: 2500 rpm)"),
        real!(V, "shift.downshiftSpeed", schedule.down).parameter().display(&RAD_PER_SECOND, "rpm").min(1.0)
            .describe("Engine speed below which the driver shifts down (thesis: 1000 rpm)"),
        real!(V, "shift.duration", schedule.duration).parameter().unit(&SECOND).range(0.02, 5.0)
            .describe("Duration of a gear change: clutch open for the first half, slipping shut in the second (thesis: 0.5 s)"),
        real!(V, "launch.speed", launch.speed).parameter().display(&RAD_PER_SECOND, "rpm").min(1.0)
            .describe("Engine speed held while the clutch slips from standstill"),
        real!(V, "launch.declutchSpeed", launch.declutch).parameter().display(&RAD_PER_SECOND, "rpm").min(1.0)
            .describe("In first gear with the engine running and the throttle closed, the clutch opens below this engine speed (open: below idle)"),
        real!(V, "launch.governorTime", launch.governor).parameter().unit(&SECOND).range(0.001, 10.0)
            .describe("Time constant of the engine-speed governor at idle and launch"),
        real!(V, "launch.engageTime", launch.engage).parameter().unit(&SECOND).range(0.001, 10.0)
            .describe("Time in which a slipping clutch closes onto a moving gearbox outside a gear change"),
        real!(V, "strategy.minEngineRunTime", launch.min_run).parameter().unit(&SECOND).range(0.0, 100.0)
            .describe("Once started, the engine runs at least this long unless the car stops"),
        real!(V, "vehicle.massWithoutMotor", base_mass).parameter().unit(&KILOGRAM).range(100.0, 10000.0)
            .describe("Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)"),
    ]);
    v.extend(Var::all("vehicle", part!(V, driveline.car), &BODY));
    v.extend(vec![
        real!(V, "driver.Kp", driver.kp).parameter().unit(&N_S_PER_M).min(0.0)
            .describe("Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver's 400 A s/m times 27.55 N/A)"),
        real!(V, "driver.KI", driver.ki).parameter().unit(&N_PER_M).min(0.0)
            .describe("Driver PI integral gain (the chapter-2 driver's 0.25 A/m times 27.55 N/A)"),
    ]);
    v.extend(Var::group("", part!(V, reference), &REFERENCE, REFERENCE_PARAMETERS));
    v.extend(vec![real!(V, "internalStep", internal_step)
        .parameter()
        .unit(&SECOND)
        .range(0.0, 0.05)
        .describe("Internal step of the car, its driver, strategy and machines, used everywhere; 0: the strategy's own, cruising (third gear and up) / elsewhere: 30 / 30 ms for the pure ICE and start&stop cars, 40 / 20 ms for the simple and the full hybrid, 30 / 15 ms for the full hybrid without regeneration (25 ms in the first two gears while its engine pulls, or is off and clear of its start) (a HybridChassis takes the second everywhere)"),
        real!(V, "internalStepInUse", step)
            .calculated_parameter()
            .unit(&SECOND)
            .describe("The longest internal step in use: internalStep, or the strategy's cruising step when it is 0")]);
    v.extend([real!(V, "grade", grade)
        .input()
        .display(&ONE, "%")
        .range(-1.0, 1.0)
        .describe("Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)")
        .begins(groups::SIGNALS)]);
    v.extend(Var::group("", part!(V, reference), &REFERENCE, REFERENCE_INPUT));
    v.extend(vec![
        real!(V, "ambientTemperature", ambient)
            .input()
            .display(&KELVIN, "degC")
            .range(173.15, 473.15)
            .describe("Ambient temperature of the motor and the battery"),
        real!(V, "speed", driveline.v).output().display(&METRE_PER_SECOND, "km/h").describe("Vehicle speed"),
        real!(V, "referenceSpeed", out.reference)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .depends_on(&["speedReference"])
            .describe("Reference speed now"),
        real!(V, "distance", ledger.distance).output().unit(&METRE).describe("Distance travelled"),
        integer!(V, "gear", driveline.gear).output().describe("Engaged gear (during a change: the new one)"),
        boolean!(V, "shifting", shift.active)
            .output()
            .describe("A gear change is under way (the strategy's gear-shift signal)"),
        integer!(V, "shifts", shift.count).output().describe("Gear changes begun so far"),
        Var::<V>::enumeration("clutch", |v| v.driveline.clutch, |_, _| {})
            .output()
            .describe("What the clutch does"),
        real!(V, "clutchTorque", out.clutch_torque)
            .output()
            .unit(&NEWTON_METRE)
            .describe("Torque through the clutch over the last internal step"),
        real!(V, "throttle", out.throttle)
            .output()
            .display(&ONE, "%")
            .describe("The driver's throttle alpha_driver"),
        real!(V, "brakeRequest", out.brake_request)
            .output()
            .unit(&NEWTON)
            .describe("The driver's braking request at the wheels"),
        real!(V, "requestedTorque", out.requested)
            .output()
            .unit(&NEWTON_METRE)
            .describe("T_req at the crankshaft, equation 3.6.23"),
        real!(V, "electricLimit", out.electric_limit)
            .output()
            .unit(&NEWTON_METRE)
            .describe("T_PEmax: full-electric mode while requestedTorque is below it (Figure 3.6.8)"),
        real!(V, "motorMaxTorque", out.motor_max)
            .output()
            .unit(&NEWTON_METRE)
            .describe("T_EMmax at the crankshaft after the fuzzy limits"),
        real!(V, "motorMinTorque", out.motor_min)
            .output()
            .unit(&NEWTON_METRE)
            .describe("T_EMmin at the crankshaft after the fuzzy limits"),
        real!(V, "limits.driveFactor", out.factor_drive)
            .output()
            .unit(&ONE)
            .describe("Product of the fuzzy factors on the motor's driving torque"),
        real!(V, "limits.brakeFactor", out.factor_brake)
            .output()
            .unit(&ONE)
            .describe("Product of the fuzzy factors on the motor's braking torque"),
        real!(V, "gearbox.temperature", gearbox_temperature)
            .output()
            .display(&KELVIN, "degC")
            .describe("Temperature of the gearbox's thermal node"),
        Var::<V>::real("gearbox.efficiency", |v| v.driveline.gearbox.efficiency(v.driveline.gear), |_, _| {})
            .output()
            .unit(&ONE)
            .describe("Efficiency of the engaged gear over the last internal step"),
        real!(V, "engine.speed", driveline.omega)
            .output()
            .display(&RAD_PER_SECOND, "rpm")
            .describe("Crankshaft speed")
            .begins(groups::ENGINE_SPEED),
    ]);
    v.extend([
        wh(real!(V, "energyMotorDriving", ledger.motor_drive_loss), "E_diss EM, drive (3.6.6)").begins(groups::MACHINE_ENERGIES),
        wh(real!(V, "energyMotorBraking", ledger.motor_brake_loss), "E_diss EM, brake (3.6.6)"),
        wh(real!(V, "energyBeltDriving", ledger.belt_drive_loss), "E_diss belt, EM drive (3.6.4)"),
        wh(real!(V, "energyBeltBraking", ledger.belt_brake_loss), "E_diss belt, EM brake (3.6.4)"),
        wh(real!(V, "energyClutchPositive", ledger.clutch_positive), "E_clutch pos: work given to the clutch while driving").begins(groups::ROAD_ENERGIES),
        wh(real!(V, "energyClutchNegative", ledger.clutch_negative), "|E_clutch neg|: work taken from the clutch while braking"),
        wh(real!(V, "energyClutchSlip", ledger.clutch_slip), "Dissipated in the slipping clutch (launches, gear changes)"),
        wh(real!(V, "energyGearbox", ledger.gearbox), "Dissipated in the gearbox and final drive"),
        wh(real!(V, "energyFrictionBrakes", ledger.brakes), "Dissipated in the friction brakes"),
        wh(real!(V, "energyDrag", ledger.drag), "Work against aerodynamic drag"),
        wh(real!(V, "energyRolling", ledger.rolling), "Work against rolling resistance"),
        wh(real!(V, "energyGrade", ledger.grade), "Work against the grade"),
        wh(real!(V, "kineticEnergy", out.kinetic_vehicle), "Kinetic energy of the car and its wheels"),
        real!(V, "vehicleBalanceResidual", out.vehicle_balance).output().unit(&JOULE)
            .describe("Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy").begins(groups::RESULTS),
        real!(V, "traceErrorMax", ledger.error_max).output().display(&METRE_PER_SECOND, "km/h").describe("Largest |v - v_ref| so far"),
        real!(V, "traceErrorRms", out.error_rms).output().display(&METRE_PER_SECOND, "km/h").describe("Root mean square of v - v_ref so far"),
        real!(V, "mass", out.mass).calculated_parameter().unit(&KILOGRAM).describe("Vehicle mass with the belt motor"),
    ]);
    v.extend([
        wh(real!(V, "energyEngineShaft", ledger.engine_work), "Work of the engine on the crankshaft (at the mid-step speed of each internal step)").begins(groups::SHAFTS),
        wh(real!(V, "energyMotorShaft", ledger.motor_work), "Work of the motor on its shaft, before the belt (at the mid-step speed of each internal step)"),
        real!(V, "shaftBalanceResidual", out.shaft_balance).output().unit(&JOULE)
            .describe("Residual of the shafts' side: the engine's and the motor's shaft work against the belt, the crankshaft's kinetic energy and everything after the clutch"),
    ]);
    v.extend([
        enumeration!(V, "driveline", driveline_model).parameter()
            .describe("The driveline's degrees of freedom (thesis Figure 3.2.1)").begins(groups::DRIVELINE),
        real!(V, "clutch.stiffness", clutch_compliance.stiffness).parameter().unit(&N_M_PER_RAD).range(1.0, 1e9)
            .describe("k_c: torsional stiffness of the locked clutch (driveline = clutchCompliance; assumed, the thesis gives none)"),
        real!(V, "clutch.damping", clutch_compliance.damping).parameter().unit(&N_M_S_PER_RAD).range(0.0, 1e6)
            .describe("c_c: torsional damping of the locked clutch (driveline = clutchCompliance)"),
        real!(V, "tyre.B", tyre.b).parameter().unit(&ONE).range(0.01, 1e5)
            .describe("B_x of the longitudinal Magic Formula, 3.2.5 (dry tarmac, after MathWorks' table)"),
        real!(V, "tyre.C", tyre.c).parameter().unit(&ONE).range(0.01, 10.0).describe("C_x of 3.2.5"),
        real!(V, "tyre.D", tyre.d).parameter().unit(&ONE).range(0.01, 10.0)
            .describe("D_x of 3.2.5: the peak force coefficient F_x / F_z"),
        real!(V, "tyre.E", tyre.e).parameter().unit(&ONE).range(-10.0, 1.0).describe("E_x of 3.2.5"),
        real!(V, "tyre.relaxationLength", tyre.relaxation).parameter().unit(&METRE).range(1e-5, 1.0)
            .describe("a of 3.2.10: half the contact length, the slip's relaxation length (derived for the car's tyres)"),
        Var::<V>::real("wheelSpeed", |v| v.driveline.gear_v(), |_, _| {}).output()
            .display(&METRE_PER_SECOND, "km/h").describe("Speed of the wheels' rim, w_W r_L (the car's speed unless driveline is tyre*)"),
        real!(V, "tyre.slip", driveline.tyre_slip).output().display(&ONE, "%")
            .describe("The tyres' transient longitudinal slip (in steady rolling w_W r_L / V - 1, 3.2.6)"),
        Var::<V>::real("tyre.force", |v| v.driveline.tyre_force(), |_, _| {}).output().unit(&NEWTON)
            .describe("The tyres' longitudinal force on the car"),
        Var::<V>::real("energyTyreSlip", |v| v.ledger.tyre_work - v.driveline.tyre_energy(), |_, _| {})
            .output().display(&JOULE, "Wh").describe("Dissipated in the tyres' slip"),
        enumeration_number!(V, "strategyNumber", split.strategy)
            .parameter()
            .describe("strategy as its item's number (1 to 5 as in section 3.6.2.2), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both")
            .begins(groups::NUMBERS),
    ]);
    v
});

/// The groups of `HYBRID_CAR`, each begun by its first declaration there (`Var::begins`): a
/// hybrid FMU takes them whole (`Var::group`), in the order its value references need.
pub mod groups {
    /// The strategies' parameters.
    pub const STRATEGY: &str = "strategy parameters";
    /// The belt's, gearbox's, driver's, launch's and body's parameters and the reference.
    pub const PARAMETERS: &str = "car parameters";
    /// The inputs and the driver's, the strategy's and the driveline's outputs.
    pub const SIGNALS: &str = "signals";
    pub const ENGINE_SPEED: &str = "engine speed";
    /// The losses of the motor and the belt as the car books them.
    pub const MACHINE_ENERGIES: &str = "machine energies";
    /// What happens after the clutch.
    pub const ROAD_ENERGIES: &str = "road energies";
    /// The car side's residual, the trace and the mass.
    pub const RESULTS: &str = "results";
    /// The machines' shaft work and the shafts' residual.
    pub const SHAFTS: &str = "shafts";
    /// The driveline option and its parameters, and what the wheels' own degree of freedom
    /// shows; last in both hybrids (added after their other variables: no value reference moved).
    pub const DRIVELINE: &str = "driveline";
    /// The enumeration parameters' Integer twins (the composite's; after its other variables).
    pub const NUMBERS: &str = "enumeration numbers";
}

// These tests gather the FMU's resources (or characterize a motor) with the build tools.
#[cfg(all(test, feature = "tools"))]
mod tests {
    use super::*;
    use crate::model::{Resources, Silent};
    use crate::vehicle::machine::{Bus, ShaftMachine, Traction};

    /// An engine of round numbers: 100 N m at full load at any speed, -5 N m over-running, idle
    /// at 80 rad/s; it gives what it is asked within them.
    #[derive(Default)]
    struct Engine {
        on: bool,
        impulses: f64,
    }

    impl ShaftMachine for Engine {
        fn limits(&self) -> Limits {
            Limits::new(if self.on { 100.0 } else { 0.0 }, -5.0)
        }
        fn inertia(&self) -> f64 {
            0.1
        }
        fn drive(
            &mut self,
            torque: f64,
            _: Surroundings,
            _: f64,
            dt: f64,
            _: &dyn Env,
        ) -> Result<f64, StepError> {
            let t = if self.on && torque > 0.0 { torque.min(100.0) } else { -5.0 };
            self.impulses += t * dt;
            Ok(t * dt)
        }
    }

    impl Crank for Engine {
        fn idle_speed(&self) -> f64 {
            80.0
        }
        fn full_load(&self, _: f64) -> f64 {
            100.0
        }
        fn overrun(&mut self, _: f64) -> f64 {
            -5.0
        }
        fn best_torque_within(&self, _: f64, _: f64, hi: f64) -> f64 {
            hi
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

    /// A motor of 90 % efficiency both ways within +-50 N m, 1 % of its electric energy lost.
    #[derive(Default)]
    struct Motor {
        torque: f64,
        electric: f64,
        losses: f64,
    }

    impl ShaftMachine for Motor {
        fn limits(&self) -> Limits {
            Limits::new(50.0, -50.0)
        }
        fn inertia(&self) -> f64 {
            0.02
        }
        fn drive(
            &mut self,
            torque: f64,
            at: Surroundings,
            _: f64,
            dt: f64,
            _: &dyn Env,
        ) -> Result<f64, StepError> {
            self.torque = torque.clamp(-50.0, 50.0);
            let p = self.torque * at.omega;
            let drawn = if p >= 0.0 { p / 0.9 } else { p * 0.9 } * dt;
            self.losses += (drawn - p * dt).abs();
            self.electric += drawn;
            Ok(self.torque * dt)
        }
    }

    impl Traction for Motor {
        fn present(&self) -> bool {
            true
        }
        fn torque(&self) -> f64 {
            self.torque
        }
        fn electric_energy(&self) -> f64 {
            self.electric
        }
        fn settled_power(&self, torque: f64, omega: f64, _: f64) -> f64 {
            torque * omega
        }
    }

    impl BeltMotor for Motor {
        fn temperature(&self) -> f64 {
            ZERO_CELSIUS + 40.0
        }
        fn starter_torque(&self) -> f64 {
            self.limits().drive
        }
        fn losses(&self) -> f64 {
            self.losses
        }
    }

    /// A pack that records what it was paid.
    #[derive(Default)]
    struct Pack {
        paid: f64,
    }

    impl Bus for Pack {
        fn voltage(&self) -> f64 {
            350.0
        }
        fn deliver(
            &mut self,
            energy: f64,
            _: f64,
            _: f64,
            _: f64,
            _: f64,
            _: &dyn Env,
        ) -> Result<(), StepError> {
            self.paid += energy;
            Ok(())
        }
    }

    impl super::Pack for Pack {
        fn soc(&self) -> f64 {
            0.6
        }
        fn temperature(&self) -> f64 {
            ZERO_CELSIUS + 25.0
        }
    }

    fn env() -> Resources {
        Resources(crate::tools::packaging::spec("HybridVehicle").unwrap().resource_dir().unwrap())
    }

    /// The car with the fake machines, started on the NEDC.
    fn car(strategy: HybridStrategy) -> (HybridCar, Engine, Motor, Pack) {
        let mut car = HybridCar::default();
        car.split.strategy = strategy;
        car.prepare(&env()).unwrap();
        let (mut engine, motor) = (Engine::default(), Motor::default());
        car.finish_start(&mut engine, &motor, 30.0);
        (car, engine, motor, Pack::default())
    }

    /// The full hybrid without regeneration pulls on its own grid only where its engine's stop
    /// or start is out of reach: in the first two gears, no gear change, the engine running on
    /// the locked clutch with the request above the full-electric limit, or off with the
    /// request not driving or `START_CLEARANCE` below the band where it would start; anywhere
    /// else below third gear it takes its transient step, from third gear up its cruising step.
    #[test]
    fn the_pulling_step_is_taken_only_while_the_engines_start_and_stop_are_out_of_reach() {
        let (mut car, mut engine, _, _) = car(HybridStrategy::FullHybridNoRegeneration);
        let (pulling, transient, cruising) = (0.025, 0.015, 0.03);
        assert_eq!(HybridCar::automatic_pulling_step(car.split.strategy), pulling);
        let t0 = car.start;
        let piece = |car: &mut HybridCar, engine: &Engine| car.piece_limit(engine, t0, 1.0);
        engine.on = true;
        car.driveline.v = 5.0;
        car.driveline.gear = 2;
        car.driveline.clutch = Clutch::Locked;
        (car.out.requested, car.out.electric_limit) = (40.0, 20.0);
        assert_eq!(piece(&mut car, &engine), pulling);
        car.driveline.gear = 1;
        assert_eq!(piece(&mut car, &engine), pulling);
        // the stop within reach: the request in (or below) the transition band
        car.out.requested = 19.0;
        assert_eq!(piece(&mut car, &engine), transient);
        car.out.requested = 40.0;
        // a slipping clutch, a gear change, the engine off
        car.driveline.clutch = Clutch::Slipping;
        assert_eq!(piece(&mut car, &engine), transient);
        car.driveline.clutch = Clutch::Locked;
        car.shift.active = true;
        assert_eq!(piece(&mut car, &engine), transient);
        car.shift.active = false;
        engine.on = false;
        assert_eq!(piece(&mut car, &engine), transient);
        // the engine off: braking or coasting, or driving electrically clear of the start
        car.driveline.clutch = Clutch::Open;
        (car.out.requested, car.out.electric_limit) = (-30.0, 40.0);
        assert_eq!(piece(&mut car, &engine), pulling);
        car.out.requested = 0.0;
        assert_eq!(piece(&mut car, &engine), pulling);
        let start = 40.0 - car.split.delta_linear;
        car.out.requested = start - START_CLEARANCE - 0.5;
        assert_eq!(piece(&mut car, &engine), pulling);
        car.out.requested = start - START_CLEARANCE + 0.5;
        assert_eq!(piece(&mut car, &engine), transient);
        // no full-electric mode (a low charge): braking still pulls, driving starts the engine
        (car.out.requested, car.out.electric_limit) = (-10.0, 0.0);
        assert_eq!(piece(&mut car, &engine), pulling);
        car.out.requested = 5.0;
        assert_eq!(piece(&mut car, &engine), transient);
        car.out.requested = 40.0;
        car.driveline.clutch = Clutch::Locked;
        engine.on = true;
        car.driveline.gear = 3;
        assert_eq!(piece(&mut car, &engine), cruising);
        // the other strategies keep their transient step there
        for st in [HybridStrategy::FullHybrid, HybridStrategy::SimpleHybrid, HybridStrategy::PureIce] {
            assert_eq!(HybridCar::automatic_pulling_step(st), HybridCar::automatic_transient_step(st));
        }
    }

    #[test]
    fn any_engine_motor_and_pack_behind_the_traits_drive_the_car_and_the_books_close() {
        for strategy in [HybridStrategy::PureIce, HybridStrategy::FullHybrid, HybridStrategy::SimpleHybrid] {
            let (mut car, mut engine, mut motor, mut pack) = car(strategy);
            let dt = car.step_length();
            // the NEDC's first hill: launch, 15 km/h, braking to a stop
            for k in 0..(30.0 / dt) as usize {
                car.advance(&mut engine, &mut motor, &mut pack, k as f64 * dt, dt, &Silent).unwrap();
            }
            car.update_outputs();
            let l = &car.ledger;
            assert!(l.distance > 20.0, "{strategy:?}: the car moved off ({} m)", l.distance);
            // the pack was paid exactly what the motor drew, and the books say so
            assert_eq!(pack.paid, motor.electric, "{strategy:?}");
            assert_eq!(l.bus, motor.electric, "{strategy:?}");
            // the motor's own losses, split between driving and braking
            assert!(
                (l.motor_drive_loss + l.motor_brake_loss - motor.losses).abs() < 1e-9 * motor.losses.max(1.0)
            );
            let scale = l.engine_work.abs() + l.motor_work.abs();
            assert!(car.out.shaft_balance.abs() < 1e-9 * scale, "{strategy:?}: {}", car.shaft_balance());
            assert!(car.out.vehicle_balance.abs() < 1e-9 * scale, "{strategy:?}: {}", car.vehicle_balance());
        }
    }

    /// Down a slope at the NEDC's 15 km/h, in second gear with the engine running: the driver
    /// asks for less braking than the engine's over-run gives. The step is one piece, the engine
    /// closed for the share that makes the crankshaft's mean torque the one asked and just open
    /// for the rest (the full hybrid's then at its best efficiency, the motor absorbing it), the
    /// motor at its mean over the two.
    #[test]
    fn coasting_on_less_braking_than_the_overrun_shares_the_step_so_the_mean_torque_is_the_one_asked() {
        for strategy in [HybridStrategy::PureIce, HybridStrategy::FullHybrid] {
            let (mut car, mut engine, mut motor, mut pack) = car(strategy);
            car.grade = -0.02;
            let d = &mut car.driveline;
            (d.gear, d.v) = (2, 15.0 / 3.6);
            d.omega = d.gear_speed();
            d.lock();
            engine.on = true;
            car.engine_started = -10.0;
            let dt = 0.01;
            let mut shared = 0;
            for k in 0..200 {
                let t = 15.0 + k as f64 * dt;
                let impulse = engine.impulses;
                let mut probe = car.clone();
                let (mut e, m, b) =
                    (Engine { on: engine.on, impulses: 0.0 }, Motor::default(), Pack::default());
                let closed = probe.decide(&mut e, &m, &b, t, dt, None);
                car.advance(&mut engine, &mut motor, &mut pack, t, dt, &Silent).unwrap();
                let Some(share) = probe.coasting_share(&closed, &e) else { continue };
                shared += 1;
                let wanted =
                    -closed.pedal.brake_force * closed.pedal.gear_efficiency / closed.pedal.ratio_over_radius;
                let crank = (engine.impulses - impulse) / dt + car.belt.to_crank(motor.torque);
                assert!(
                    (crank - wanted).abs() < 1e-6,
                    "{strategy:?} at {t}: {crank} N m against {wanted} asked"
                );
                assert!(share > 0.0 && share < 1.0 && wanted < 0.0 && wanted > -5.0);
            }
            assert!(shared > 100, "{strategy:?}: {shared} shared steps");
            let v = car.driveline.v * 3.6;
            assert!((v - 15.0).abs() < 0.05, "{strategy:?}: {v} km/h");
        }
    }

    #[test]
    fn the_books_take_each_energy_on_the_side_its_power_flowed() {
        let (mut car, ..) = car(HybridStrategy::SimpleHybrid);
        let mid = Mid { omega: 200.0, v: 10.0 };
        let energies = Energies {
            clutch: 300.0,
            slip: 2.0,
            gearbox: 3.0,
            drag: 4.0,
            rolling: 5.0,
            brakes: 6.0,
            ..Default::default()
        };
        // the motor driving at 12 N m on its shaft (200 / 1.2 rad/s) for 0.01 s
        let driving = Driven {
            mid,
            energies,
            engine_impulse: 0.5,
            motor_torque: 12.0,
            motor_loss: 1.5,
            bus_energy: 21.0,
        };
        car.book(&StepRecord { energies, driven: &driving, error: -0.2, dt: 0.01 });
        let p_em = 12.0 * 200.0 / 1.2 * 0.01;
        let l = car.ledger.clone();
        assert_eq!((l.motor_work, l.motor_drive_loss, l.motor_brake_loss), (p_em, 1.5, 0.0));
        assert_eq!((l.belt_drive_loss, l.belt_brake_loss), ((1.0 - 0.95) * p_em, 0.0));
        assert_eq!((l.clutch_positive, l.clutch_negative, l.clutch_slip, l.gearbox), (300.0, 0.0, 2.0, 3.0));
        assert_eq!((l.drag, l.rolling, l.brakes, l.bus, l.engine_work), (4.0, 5.0, 6.0, 21.0, 0.5 * 200.0));
        assert_eq!((l.distance, l.error_max, l.time), (10.0 * 0.01, 0.2, 0.01));
        assert!((l.error_sq_time - 0.04 * 0.01).abs() < 1e-18);
        // braking: the motor's loss on the braking side, the belt's as (1 - eta) / eta of its
        // power, the clutch's energy as taken from it
        let braking_energies = Energies { clutch: -100.0, ..Default::default() };
        let braking = Driven { motor_torque: -12.0, energies: braking_energies, ..driving };
        car.book(&StepRecord { energies: braking_energies, driven: &braking, error: 0.1, dt: 0.01 });
        let l = &car.ledger;
        assert_eq!((l.motor_drive_loss, l.motor_brake_loss), (1.5, 1.5));
        assert_eq!(l.belt_brake_loss, (1.0 - 0.95) / 0.95 * p_em);
        assert_eq!((l.clutch_positive, l.clutch_negative), (300.0, 100.0));
        assert_eq!((l.motor_work, l.error_max), (0.0, 0.2));
    }
}
