//! The parallel hybrid of thesis chapter 3 (Figure 3.1.1): the Engine FMU's model on the
//! crankshaft, the Motor FMU's model on a belt beside it, the Battery FMU's pack, a clutch, a
//! five-speed gearbox and final drive, the 1-DOF car, the shifting PI driver of section 3.6.1,
//! the fuzzy motor limits and the five torque-split strategies of section 3.6.2, and every
//! energy of sections 3.6.3 to 3.6.11 booked.
//!
//! Numerics: one internal step holds the machines' torques at the mid-step crankshaft and car
//! speeds predicted from the torques asked for; the engine's integrals are exact for its held
//! point, the motor's current loop and thermal node are exact over the step, the battery's
//! charge and thermal node too; the driveline (`physics::clutch_driveline`) updates the speeds so
//! that kinetic energy changes by exactly the work booked, so the books close to rounding.

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::models::battery::BatteryFmu;
use crate::models::engine::EngineFmu;
use crate::models::motor::MotorFmu;
use crate::physics::clutch_driveline::{Clutch, ClutchDriveline, Compliance, Loads};
use crate::physics::driver::SpeedPi;
use crate::physics::fuzzy::MachineLimits;
use crate::physics::gearbox::{EfficiencyMaps, Gearbox};
use crate::physics::road_load::CITY_CAR;
use crate::physics::thermal::ThermalNode;
use crate::units::*;
use crate::variables::Text;
use crate::variables::Var;
use crate::vehicle::dc_link::{DcBus, DcLink};
use crate::vehicle::declarations::{BODY, BODY_NAMES, REFERENCE, REFERENCE_PARAMETERS};
use crate::vehicle::electric_car::Bus;
use crate::vehicle::gear_shift::{Shift, ShiftSchedule};
use crate::vehicle::hybrid_strategy::{split, HybridStrategy, Situation, SplitParameters};
use crate::vehicle::machine::{ShaftMachine, Surroundings};
use crate::vehicle::motors::{MotorChoice, Slot};
use crate::vehicle::reference::{Reference, CYCLE_RESOURCES};
use crate::{boolean, enumeration, fmi_enum, integer, real};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::sync::LazyLock;

const RPM: f64 = std::f64::consts::PI / 30.0;

fmi_enum! {
    pub enum ClutchState: CLUTCH_STATE = "ClutchState", "What the clutch does" {
        Open = 0, "open", "passes no torque (a gear change, the engine idling at a stop, cranking)";
        Slipping = 1, "slipping", "passes the torque its controller sets (a launch, the end of a gear change)";
        Locked = 2, "locked", "crankshaft and gearbox turn as one";
    }
}

impl From<Clutch> for ClutchState {
    fn from(c: Clutch) -> Self {
        match c {
            Clutch::Open => ClutchState::Open,
            Clutch::Slipping => ClutchState::Slipping,
            Clutch::Locked => ClutchState::Locked,
        }
    }
}

fmi_enum! {
    pub enum DrivelineModel: DRIVELINE_MODEL = "DrivelineModel", "The degrees of freedom of the driveline (thesis Figure 3.2.1)" {
        Rigid = 1, "rigid", "(a) one shaft while the clutch is locked, all inertias at the crankshaft";
        ClutchCompliance = 2, "clutchCompliance", "(b) the clutch's torsional stiffness and damping between the crankshaft and the gearbox";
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
    /// In first gear with the engine running the clutch opens below this crankshaft speed, rad/s.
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
pub struct Ledger {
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
    pub bus: f64,
    pub distance: f64,
    pub error_max: f64,
    pub error_sq_time: f64,
    pub time: f64,
    /// Kinetic energy of the crankshaft and of the car at the start.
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
    pub shifting: bool,
    pub fuel_energy: f64,
    pub fuel_per_distance: f64,
    pub corrected_fuel: f64,
    pub corrected_fuel_per_distance: f64,
    pub soc_change: f64,
    pub battery_drawn: f64,
    pub engine_loss: f64,
    pub engine_efficiency: f64,
    pub powertrain_dissipated: f64,
    pub powertrain_efficiency: f64,
    pub kinetic_crank: f64,
    pub kinetic_vehicle: f64,
    pub balance: f64,
    pub vehicle_balance: f64,
    pub error_rms: f64,
    pub mass: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HybridVehicle {
    // parameters
    pub split: SplitParameters,
    pub limits: MachineLimits,
    pub engine: EngineFmu,
    pub motor: Slot,
    pub belt: Belt,
    pub driveline: ClutchDriveline,
    pub driveline_model: DrivelineModel,
    pub gearbox_efficiency: GearboxEfficiency,
    pub gearbox_file: Text,
    /// The gearbox's one thermal node (as equation 2.3.9), its temperature for the table.
    pub gearbox_thermal: ThermalNode,
    pub gearbox_maps: Option<Arc<EfficiencyMaps>>,
    pub gearbox_temperature: f64,
    /// k_c and c_c of option (b), used when driveline_model says so.
    pub clutch_compliance: Compliance,
    pub base_mass: f64,
    pub dc: DcLink,
    pub driver: SpeedPi,
    pub schedule: ShiftSchedule,
    pub launch: Launch,
    pub reference: Reference,
    pub internal_step: f64,
    pub theta0: f64,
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
    pub ledger: Ledger,
    // outputs
    pub out: Outputs,
}

impl Default for HybridVehicle {
    fn default() -> Self {
        let mut dc = DcLink { kind: DcBus::Battery, ..DcLink::default() };
        // A hybrid's pack: 96 cells in series (345.6 V nominal, standing for the motors' 850 V
        // as in the electric car) and 4 in parallel, 4.6 kWh; half way up its SOC window.
        dc.battery.n_parallel = 4;
        dc.battery.soc0 = 0.7;
        let mut v = HybridVehicle {
            split: SplitParameters::default(),
            limits: MachineLimits::THESIS,
            engine: EngineFmu::default(),
            motor: Slot::new(MotorChoice::Tmk0175_050),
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
            gearbox_maps: None,
            gearbox_temperature: ZERO_CELSIUS + 20.0,
            // The thesis gives no values: a clutch damper of 1000 N m/rad (17 N m per degree) and
            // 5 N m s/rad, a damping ratio near 0.25 in first gear.
            clutch_compliance: Compliance { stiffness: 1000.0, damping: 5.0 },
            base_mass: 901.0,
            dc,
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
            // The full hybrid's fuel is within 5e-4 of a 1 ms run at 5 ms, 2e-3 at 10 ms (its engine
            // starts are decisions at thresholds, and a coarser step moves some of them).
            internal_step: 0.005,
            theta0: ZERO_CELSIUS + 20.0,
            grade: 0.0,
            ambient: ZERO_CELSIUS + 20.0,
            now: 0.0,
            start: 0.0,
            shift: Shift::default(),
            cranking: false,
            started_since_stop: false,
            engine_started: 0.0,
            ledger: Ledger::default(),
            out: Outputs::default(),
        };
        v.split.strategy = HybridStrategy::SimpleHybrid;
        // EM = custom starts from the installed motor's data, so that a study can vary one of them.
        v.motor.motor.custom = crate::physics::pm_motor::TMK0175_050;
        v.out.mass = v.base_mass + v.motor.motor.data.mass;
        v
    }
}

impl HybridVehicle {
    fn motor(&self) -> &MotorFmu {
        &self.motor.motor
    }

    fn battery(&self) -> &BatteryFmu {
        &self.dc.battery
    }

    /// The books of section 3.6 over the run: equation 3.6.10 with the stored energies that the
    /// thesis assumes unchanged (the battery's charge, the crankshaft's speed, the motor's field).
    pub fn balance(&self) -> crate::vehicle::ledger::Balance {
        let (l, e, m, b) = (&self.ledger, &self.engine, self.motor(), self.battery());
        crate::vehicle::ledger::Balance::default()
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
            .spent("crankshaft kinetic", self.driveline.kinetic_crank() - self.ledger.kinetic0)
            .supplied("bus against pack", b.energy_terminal - l.bus)
    }

    /// The car side: what crossed the clutch against the road, the brakes and the kinetic energy.
    pub fn vehicle_balance(&self) -> crate::vehicle::ledger::Balance {
        let l = &self.ledger;
        crate::vehicle::ledger::Balance::default()
            .supplied("clutch, net", l.clutch_positive - l.clutch_negative)
            .spent("clutch slip", l.clutch_slip)
            .spent("gearbox", l.gearbox)
            .spent("drag", l.drag)
            .spent("rolling", l.rolling)
            .spent("grade", l.grade)
            .spent("friction brakes", l.brakes)
            .spent("car kinetic", self.driveline.kinetic_vehicle())
            .spent("clutch spring", self.driveline.spring_energy())
    }

    /// One internal step from t: the driver, the strategy, the clutch and gear control, the
    /// machines, the driveline, the battery, the books.
    fn advance(&mut self, t: f64, dt: f64, env: &dyn Env) -> Result<(), StepError> {
        let since = t - self.start;
        let v_ref = self.reference.stepping(since);
        let (v0, w0) = (self.driveline.v, self.driveline.omega);
        let error = v_ref - v0;
        let force = self.driver.request_at(v_ref, v0);
        if v0 <= 0.0 && v_ref <= 0.0 {
            self.started_since_stop = false;
        }

        // What the machines can give now: the motor's limits through the fuzzy factors and the belt.
        let (soc, theta_batt) = (self.battery().soc, self.battery().temperature);
        let f = self.limits.factors(soc, self.motor().theta, theta_batt);
        let (m_max, m_min) = self.motor.limits();
        let motor_max = self.belt.to_crank(m_max.max(0.0) * f.drive);
        let motor_min = self.belt.to_crank(m_min.min(0.0) * f.brake);
        let idle = self.engine.idle_speed;
        let w_eval = w0.max(idle);
        self.engine.omega = w0;
        let wot = self.engine.wot_at(w_eval);
        let overrun = self.engine.overrun_now();

        // The driver's force as a throttle (equation 3.6.2 read backwards) or a braking request.
        let gear = if self.shift.active { self.shift.to } else { self.driveline.gear };
        let k = self.driveline.gearbox.ratio(gear) / self.driveline.car.radius;
        let eta = self.driveline.gearbox.efficiency(gear);
        let (throttle, brake_force) =
            if force > 0.0 { ((force / (k * eta) / wot.max(1e-9)).min(1.0), 0.0) } else { (0.0, -force) };
        self.driver.integrate(error, dt, throttle >= 1.0, false);
        let situation = Situation {
            throttle,
            brake_force,
            speed: v0,
            soc,
            engine_max: wot,
            engine_overrun: overrun,
            motor_max,
            motor_min,
            coupled: self.driveline.clutch == Clutch::Locked,
            ratio_over_radius: k,
            gear_efficiency: eta,
            started_since_stop: self.started_since_stop,
        };
        let engine = &self.engine;
        let s = split(&self.split, &situation, |lo, hi| engine.best_torque(w_eval, lo, hi));

        // The clutch and the engine's state, then the torques asked of the machines.
        let jp = self.driveline.j_p;
        let (mut engine_on, mut t_engine, mut t_motor, mut brakes) =
            (s.engine_on, s.engine, s.motor, s.brakes);
        if !engine_on && self.engine.on && v0 > 0.0 && t - self.engine_started < self.launch.min_run {
            engine_on = true;
        }
        let mut t_clutch = 0.0;
        let d = &mut self.driveline;
        let slip = w0 - d.omega_gear(v0);
        // A slipping clutch closing in `left` seconds onto the gearbox: the torque that brings the
        // crankshaft to the gearbox's speed then, signed as the slip (it can only oppose it).
        let engage = |t_machines: f64, left: f64| {
            let t = t_machines + jp * slip / left.max(1e-3);
            if slip >= 0.0 {
                t.max(0.0)
            } else {
                t.min(0.0)
            }
        };
        self.cranking = false;
        if self.shift.active {
            engine_on = self.engine.on;
            t_motor = 0.0;
            brakes = brake_force;
            if self.shift.open_phase(&self.schedule) {
                d.clutch = Clutch::Open;
                t_engine = 0.0;
            } else {
                d.clutch = Clutch::Slipping;
                t_clutch = engage(t_engine, self.shift.remaining(&self.schedule));
            }
        } else if engine_on && !self.engine.on && w0 < idle {
            engine_on = false;
            if v0 <= 0.0 || d.clutch != Clutch::Locked {
                // The belt motor cranks the engine to idle speed, declutched (a starter: no fuzzy limit).
                self.cranking = true;
                d.clutch = Clutch::Open;
                t_motor = self.belt.to_crank(m_max.max(0.0));
                t_engine = 0.0;
            } else {
                // Rolling electric below idle speed: the motor alone until the crankshaft gets there.
                t_motor = s.requested.min(motor_max);
                t_engine = 0.0;
            }
        } else if engine_on
            && d.gear == 1
            && ((d.clutch != Clutch::Locked && d.omega_gear(v0) < self.launch.speed)
                || (d.clutch == Clutch::Locked && w0 < self.launch.declutch))
        {
            t_motor = 0.0;
            if throttle > 0.0 {
                // Launch: the clutch passes the request, the governor holds the launch speed.
                d.clutch = Clutch::Slipping;
                t_clutch = s.requested.min(0.9 * self.engine.wot_at(w0.max(idle)));
                let hold = jp * (self.launch.speed - w0) / self.launch.governor;
                t_engine = (t_clutch + hold).clamp(0.0, self.engine.wot_at(w0.max(idle)));
            } else {
                d.clutch = Clutch::Open;
                t_engine = 0.0;
                brakes = brake_force;
            }
        } else if d.clutch != Clutch::Locked {
            if !engine_on && v0 <= 0.0 {
                // At a stop with the engine switched off: the crankshaft stops, the clutch closes.
                self.ledger.engine_stop_loss += d.kinetic_crank();
                d.omega = 0.0;
                d.lock();
            } else {
                d.clutch = Clutch::Slipping;
                t_clutch = engage(t_engine + t_motor, self.launch.engage);
            }
        }

        if let Some(maps) = &self.gearbox_maps {
            // The table's efficiency at the last step's clutch torque, held over this one.
            let g = d.gear;
            d.gearbox.efficiency[(g - 1) as usize] =
                maps.efficiency(g, self.gearbox_temperature, self.out.clutch_torque, d.omega_gear(v0));
        }

        // The machines run at the mid-step speeds predicted with the torques asked for.
        let predicted = if engine_on && t_engine > 0.0 { t_engine } else { overrun };
        let loads = Loads { crank: predicted + t_motor, clutch: t_clutch, brake: brakes };
        d.set_grade(100.0 * self.grade);
        let mid = d.predict_mid(&loads, dt);
        if engine_on && !self.engine.on {
            self.engine_started = t;
        }
        self.engine.on = engine_on;
        if engine_on {
            self.started_since_stop = true;
        }
        let at = Surroundings { omega: mid.omega, v_dc: 0.0, ambient: self.ambient };
        let engine_impulse = self.engine.drive(t_engine, at, t, dt, env)?;
        let tau_b = self.belt.ratio;
        let motor_at =
            Surroundings { omega: mid.omega / tau_b, v_dc: self.dc.voltage(), ambient: self.ambient };
        let (e0, l0) = (self.motor().total.electric, self.motor().total.losses());
        let motor_impulse = self.motor.drive(self.belt.to_motor(t_motor), motor_at, t, dt, env)?;
        let t_em = motor_impulse / dt;
        let loads = Loads { crank: engine_impulse / dt + self.belt.to_crank(t_em), ..loads };
        let e = self.driveline.advance(&loads, mid, dt);
        let e_bus = self.motor().total.electric - e0;
        self.dc.deliver(e_bus, 1.0, self.ambient, t, dt, env)?;

        self.gearbox_temperature =
            self.gearbox_thermal.step(self.gearbox_temperature, self.ambient, e.gearbox / dt, dt);

        // The gear change under way, or the next one.
        let d = &mut self.driveline;
        let mut e = e;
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
                self.shift.begin(d.gear, g);
                d.gear = g;
                d.clutch = Clutch::Open;
            }
        }

        // The books.
        let l = &mut self.ledger;
        let p_em = t_em * mid.omega / tau_b * dt;
        let eta_b = self.belt.efficiency;
        let motor_loss = self.motor.motor.total.losses() - l0;
        if p_em >= 0.0 {
            l.belt_drive_loss += (1.0 - eta_b) * p_em;
            l.motor_drive_loss += motor_loss;
        } else {
            l.belt_brake_loss += (1.0 - eta_b) / eta_b * -p_em;
            l.motor_brake_loss += motor_loss;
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
        l.bus += e_bus;
        l.distance += mid.v * dt;
        l.error_max = l.error_max.max(error.abs());
        l.error_sq_time += error * error * dt;
        l.time += dt;
        let o = &mut self.out;
        (o.throttle, o.brake_request, o.requested, o.electric_limit) =
            (throttle, brake_force, s.requested, s.electric_limit);
        (o.motor_max, o.motor_min, o.factor_drive, o.factor_brake) = (motor_max, motor_min, f.drive, f.brake);
        o.clutch_torque = if self.driveline.clutch == Clutch::Locked {
            e.clutch / (mid.omega * dt).max(1e-12)
        } else {
            t_clutch
        };
        self.now = t + dt;
        Ok(())
    }
}

static VARS: LazyLock<Vec<Var<HybridVehicle>>> = LazyLock::new(|| {
    type V = HybridVehicle;
    let engine = |names: &[&str]| {
        Var::children("engine", |v: &V| &v.engine, |v| &mut v.engine, EngineFmu::variables(), names)
    };
    let motor = |names: &[&str]| {
        Var::children("EM", |v: &V| &v.motor.motor, |v| &mut v.motor.motor, MotorFmu::variables(), names)
    };
    let battery = |names: &[&str]| {
        Var::children("battery", |v: &V| &v.dc.battery, |v| &mut v.dc.battery, BatteryFmu::variables(), names)
    };
    let wh = |var: Var<V>, what: &'static str| var.output().display(&JOULE, "Wh").describe(what);
    let mut v = vec![
        enumeration!(V, "strategy", split.strategy)
            .parameter()
            .describe("Torque-split strategy of section 3.6.2.2"),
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
        enumeration!(V, "EM", motor.choice).parameter().describe("The motor/alternator on the belt"),
        real!(V, "belt.ratio", belt.ratio)
            .parameter()
            .unit(&ONE)
            .range(0.1, 10.0)
            .describe("tau_belt = w_ICE / w_EM (equation 3.2.4)"),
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
    fn gear(k: usize) -> [Var<V>; 2] {
        type Part = (fn(&V) -> f64, fn(&mut V, f64), fn(&V) -> f64, fn(&mut V, f64));
        let (r, rs, e, es): Part = match k {
            0 => (
                |v| v.driveline.gearbox.ratios[0],
                |v, x| v.driveline.gearbox.ratios[0] = x,
                |v| v.driveline.gearbox.efficiency[0],
                |v, x| v.driveline.gearbox.efficiency[0] = x,
            ),
            1 => (
                |v| v.driveline.gearbox.ratios[1],
                |v, x| v.driveline.gearbox.ratios[1] = x,
                |v| v.driveline.gearbox.efficiency[1],
                |v, x| v.driveline.gearbox.efficiency[1] = x,
            ),
            2 => (
                |v| v.driveline.gearbox.ratios[2],
                |v, x| v.driveline.gearbox.ratios[2] = x,
                |v| v.driveline.gearbox.efficiency[2],
                |v, x| v.driveline.gearbox.efficiency[2] = x,
            ),
            3 => (
                |v| v.driveline.gearbox.ratios[3],
                |v, x| v.driveline.gearbox.ratios[3] = x,
                |v| v.driveline.gearbox.efficiency[3],
                |v, x| v.driveline.gearbox.efficiency[3] = x,
            ),
            _ => (
                |v| v.driveline.gearbox.ratios[4],
                |v, x| v.driveline.gearbox.ratios[4] = x,
                |v| v.driveline.gearbox.efficiency[4],
                |v, x| v.driveline.gearbox.efficiency[4] = x,
            ),
        };
        let names = ["1", "2", "3", "4", "5"];
        let (rn, en): (&'static str, &'static str) = (
            ["gearbox.ratio1", "gearbox.ratio2", "gearbox.ratio3", "gearbox.ratio4", "gearbox.ratio5"][k],
            [
                "gearbox.efficiency1",
                "gearbox.efficiency2",
                "gearbox.efficiency3",
                "gearbox.efficiency4",
                "gearbox.efficiency5",
            ][k],
        );
        let _ = names;
        [
            Var::<V>::real(rn, r, rs)
                .parameter()
                .unit(&ONE)
                .range(0.1, 20.0)
                .describe("Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)"),
            Var::<V>::real(en, e, es)
                .parameter()
                .display(&ONE, "%")
                .range(0.01, 1.0)
                .describe("Gearbox efficiency in this gear, either way of the power (assumed 95 %)"),
        ]
    }
    for k in 0..5 {
        v.extend(gear(k));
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
            .describe("In first gear with the engine running, the clutch opens below this engine speed"),
        real!(V, "launch.governorTime", launch.governor).parameter().unit(&SECOND).range(0.001, 10.0)
            .describe("Time constant of the engine-speed governor at idle and launch"),
        real!(V, "launch.engageTime", launch.engage).parameter().unit(&SECOND).range(0.001, 10.0)
            .describe("Time in which a slipping clutch closes onto a moving gearbox outside a gear change"),
        real!(V, "strategy.minEngineRunTime", launch.min_run).parameter().unit(&SECOND).range(0.0, 100.0)
            .describe("Once started, the engine runs at least this long unless the car stops"),
        real!(V, "vehicle.massWithoutMotor", base_mass).parameter().unit(&KILOGRAM).range(100.0, 10000.0)
            .describe("Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)"),
    ]);
    v.extend(Var::children("vehicle", |v: &V| &v.driveline.car, |v| &mut v.driveline.car, &BODY, BODY_NAMES));
    v.extend(vec![
        real!(V, "driver.Kp", driver.kp).parameter().unit(&N_S_PER_M).min(0.0)
            .describe("Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver's 400 A s/m times 27.55 N/A)"),
        real!(V, "driver.KI", driver.ki).parameter().unit(&N_PER_M).min(0.0)
            .describe("Driver PI integral gain (the chapter-2 driver's 0.25 A/m times 27.55 N/A)"),
    ]);
    v.extend(Var::children("", |v: &V| &v.reference, |v| &mut v.reference, &REFERENCE, REFERENCE_PARAMETERS));
    v.extend(vec![
        real!(V, "internalStep", internal_step)
            .parameter()
            .unit(&SECOND)
            .range(1e-4, 0.05)
            .describe("Internal step of the car, its driver, strategy and machines"),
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
    v.extend(motor(crate::vehicle::motors::MOTOR_PARAMETERS));
    v.extend(battery(&["SOC0", "pack.nSeries", "pack.nParallel", "thermal.enabled"]));
    v.extend([real!(V, "grade", grade)
        .input()
        .display(&ONE, "%")
        .range(-1.0, 1.0)
        .describe("Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)")]);
    v.push(Var::child("", |v: &V| &v.reference, |v| &mut v.reference, &REFERENCE, "speedReference"));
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
        Var::<V>::enumeration("clutch", |v| ClutchState::from(v.driveline.clutch), |_, _| {})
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
        boolean!(V, "engine.on", engine.on)
            .output()
            .describe("The engine runs (false: stopped, or turned by the car or the motor)"),
        real!(V, "engine.speed", driveline.omega)
            .output()
            .display(&RAD_PER_SECOND, "rpm")
            .describe("Crankshaft speed"),
    ]);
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
        wh(real!(V, "energyMotorDriving", ledger.motor_drive_loss), "E_diss EM, drive (3.6.6)"),
        wh(real!(V, "energyMotorBraking", ledger.motor_brake_loss), "E_diss EM, brake (3.6.6)"),
        wh(real!(V, "energyBeltDriving", ledger.belt_drive_loss), "E_diss belt, EM drive (3.6.4)"),
        wh(real!(V, "energyBeltBraking", ledger.belt_brake_loss), "E_diss belt, EM brake (3.6.4)"),
        wh(real!(V, "energyBattery", dc.battery.energy_loss), "E_diss batt, equation 3.6.3"),
        wh(real!(V, "energyPowertrain", out.powertrain_dissipated), "E_diss pwt, equation 3.6.8"),
        wh(real!(V, "energyClutchPositive", ledger.clutch_positive), "E_clutch pos: work given to the clutch while driving"),
        wh(real!(V, "energyClutchNegative", ledger.clutch_negative), "|E_clutch neg|: work taken from the clutch while braking"),
        wh(real!(V, "energyClutchSlip", ledger.clutch_slip), "Dissipated in the slipping clutch (launches, gear changes)"),
        wh(real!(V, "energyGearbox", ledger.gearbox), "Dissipated in the gearbox and final drive"),
        wh(real!(V, "energyFrictionBrakes", ledger.brakes), "Dissipated in the friction brakes"),
        wh(real!(V, "energyDrag", ledger.drag), "Work against aerodynamic drag"),
        wh(real!(V, "energyRolling", ledger.rolling), "Work against rolling resistance"),
        wh(real!(V, "energyGrade", ledger.grade), "Work against the grade"),
        wh(real!(V, "kineticEnergy", out.kinetic_vehicle), "Kinetic energy of the car and its wheels"),
        real!(V, "engineMeanEfficiency", out.engine_efficiency).output().display(&ONE, "%")
            .describe("Positive brake work over fuel energy so far"),
        real!(V, "powertrainEfficiency", out.powertrain_efficiency).output().display(&ONE, "%")
            .describe("eta_hyb pwt, equation 3.6.11: E_clutch pos over E_fuel"),
        real!(V, "balanceResidual", out.balance).output().unit(&JOULE)
            .describe("Residual of equation 3.6.10 with the battery, crankshaft and field energies it assumes unchanged"),
        real!(V, "vehicleBalanceResidual", out.vehicle_balance).output().unit(&JOULE)
            .describe("Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy"),
        real!(V, "traceErrorMax", ledger.error_max).output().display(&METRE_PER_SECOND, "km/h").describe("Largest |v - v_ref| so far"),
        real!(V, "traceErrorRms", out.error_rms).output().display(&METRE_PER_SECOND, "km/h").describe("Root mean square of v - v_ref so far"),
        real!(V, "mass", out.mass).calculated_parameter().unit(&KILOGRAM).describe("Vehicle mass with the belt motor"),
    ]);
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
                let maps = EfficiencyMaps::read(&path)?;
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
        self.now = self.start;
        self.engine.initialize(env).map_err(|e| format!("engine: {e}"))?;
        self.dc.kind = DcBus::Battery;
        self.dc.initialize(self.ambient, env).map_err(|e| format!("battery: {e}"))?;
        let d = &mut self.driveline;
        d.compliance =
            (self.driveline_model == DrivelineModel::ClutchCompliance).then_some(self.clutch_compliance);
        d.twist = 0.0;
        d.gear = 1;
        d.v = self.reference.at(0.0);
        let at = Surroundings { omega: 0.0, v_dc: self.dc.voltage(), ambient: self.ambient };
        self.motor.initialize(self.theta0, self.internal_step, at, env).map_err(|e| format!("EM: {e}"))?;
        d.car.mass = self.base_mass + self.motor.motor.data.mass;
        self.out.mass = d.car.mass;
        d.j_p = self.engine.inertia + self.motor.inertia() / (self.belt.ratio * self.belt.ratio);
        // Every strategy but the first starts with the engine off at a standstill; the first idles.
        let pure = self.split.strategy == HybridStrategy::PureIce;
        self.engine.on = pure;
        self.engine.was_on = pure;
        d.omega = if pure { self.engine.idle_speed } else { 0.0 };
        d.clutch = if pure { Clutch::Open } else { Clutch::Locked };
        if d.v > 0.0 {
            // A cycle that starts moving: in gear, clutch locked, engine running.
            d.clutch = Clutch::Locked;
            d.omega = d.omega_gear(d.v);
            self.engine.on = true;
            self.engine.was_on = true;
        }
        d.slope = crate::physics::road_load::Slope::new(100.0 * self.grade);
        self.driver.integral = 0.0;
        self.shift = Shift::default();
        self.cranking = false;
        self.started_since_stop = self.engine.on;
        self.engine_started = self.start;
        self.ledger = Ledger::default();
        self.ledger.kinetic0 = d.kinetic_crank();
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.engine.update_outputs();
        self.motor.motor.update_outputs();
        let reference = self.reference.at(self.now - self.start);
        let (e, b) = (&self.engine, &self.dc.battery);
        let l = &self.ledger;
        let o = &mut self.out;
        o.reference = reference;
        o.shifting = self.shift.active;
        o.fuel_energy = e.fuel_energy;
        o.engine_loss = e.fuel_energy - e.positive_energy;
        o.engine_efficiency = if e.fuel_energy > 0.0 { e.positive_energy / e.fuel_energy } else { 0.0 };
        let km = l.distance;
        o.fuel_per_distance = if km > 0.0 { e.fuel_mass / e.density / km } else { 0.0 };
        o.soc_change = b.soc - b.soc0;
        o.battery_drawn = b.energy_chemical;
        o.corrected_fuel = if o.engine_efficiency > 0.0 {
            e.fuel_mass + b.energy_chemical / (o.engine_efficiency * e.lhv)
        } else {
            e.fuel_mass
        };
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
        o.kinetic_crank = self.driveline.kinetic_crank();
        o.kinetic_vehicle = self.driveline.kinetic_vehicle();
        o.error_rms = if l.time > 0.0 { (l.error_sq_time / l.time).sqrt() } else { 0.0 };
        self.out.balance = self.balance().residual();
        self.out.vehicle_balance = self.vehicle_balance().residual();
    }

    fn max_internal_step(&self) -> f64 {
        self.internal_step
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.advance(t, h, env)
    }
}

/// The cycles and the engine's maps.
const HYBRID_RESOURCES: &[(&str, &str)] = &{
    let mut all = [("", ""); CYCLE_RESOURCES.len() + 5 + <MotorFmu as Model>::INFO.resources.len()];
    let mut k = 0;
    while k < CYCLE_RESOURCES.len() {
        all[k] = CYCLE_RESOURCES[k];
        k += 1;
    }
    all[k] = ("fc_si41_bsfc.csv", "data/engines/fc_si41_bsfc.csv");
    all[k + 1] = ("fc_si41_max_torque.csv", "data/engines/fc_si41_max_torque.csv");
    all[k + 2] = ("README.md", "data/engines/README.md");
    all[k + 3] = ("gearbox_efficiency_example.csv", "data/gearbox/efficiency_example.csv");
    all[k + 4] = ("gearbox.md", "data/gearbox/README.md");
    // The motor's maps, for EM.modelType = map.
    let motor = <MotorFmu as Model>::INFO.resources;
    let mut m = 0;
    while m < motor.len() {
        all[k + 5 + m] = motor[m];
        m += 1;
    }
    all
};

#[cfg(test)]
mod tests_support {
    use super::*;
    use crate::model::Resources;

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
}

#[cfg(test)]
mod tests {
    use super::tests_support::*;
    use super::*;
    use crate::vehicle::reference::Cycle;

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<HybridVehicle>().unwrap();
    }

    const ALL: [HybridStrategy; 5] = [
        HybridStrategy::PureIce,
        HybridStrategy::StartStop,
        HybridStrategy::FullHybrid,
        HybridStrategy::SimpleHybrid,
        HybridStrategy::FullHybridNoRegeneration,
    ];

    /// Steps the car over a cycle, calling `each` after every internal step.
    fn run(
        f: impl FnOnce(&mut HybridVehicle),
        until: f64,
        mut each: impl FnMut(&HybridVehicle),
    ) -> HybridVehicle {
        let mut v = car(f);
        let (dt, env) = (v.internal_step, Both::env());
        for k in 0..(until / dt).round() as usize {
            v.step(k as f64 * dt, dt, &env).unwrap_or_else(|e| panic!("at {} s: {e:?}", k as f64 * dt));
            each(&v);
        }
        v.update_outputs();
        v
    }

    #[test]
    fn the_books_of_3_6_10_close_on_the_nedc_for_every_strategy() {
        for st in ALL {
            let v = run(|v| v.split.strategy = st, 1180.0, |_| {});
            let (o, e, m, b) = (&v.out, &v.engine, v.motor(), v.battery());
            println!(
                "{st:?}: fuel {:.1} g, {:.2} l/100 km (charge-corrected {:.2}), SOC {:+.4}, restarts {}, shifts {}, eta_pwt {:.3}, eta_ICE {:.3}, residuals {:.1e} / {:.1e} of the fuel energy",
                e.fuel_mass * 1e3,
                o.fuel_per_distance * 1e8,
                o.corrected_fuel_per_distance * 1e8,
                o.soc_change,
                e.restarts,
                v.shift.count,
                o.powertrain_efficiency,
                o.engine_efficiency,
                o.balance / e.fuel_energy,
                o.vehicle_balance / e.fuel_energy,
            );
            println!("    {}\n    {}", v.balance(), v.vehicle_balance());
            // Issue 9 asks for 1e-6 of the fuel energy; the update is energy-consistent by
            // construction and closes to 5e-8 (the battery current, solved at the step's start).
            assert!((o.balance / e.fuel_energy).abs() < 1e-6, "{st:?}: {}", v.balance());
            assert!((o.vehicle_balance / e.fuel_energy).abs() < 1e-6, "{st:?}: {}", v.vehicle_balance());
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
                + v.ledger.engine_stop_loss
                + v.ledger.motor_drive_loss
                + v.ledger.motor_brake_loss
                + v.ledger.belt_drive_loss
                + v.ledger.belt_brake_loss
                + b.energy_loss;
            assert!((o.powertrain_dissipated - dissipated).abs() < 1e-9 * e.fuel_energy);
            assert!((o.powertrain_efficiency - v.ledger.clutch_positive / e.fuel_energy).abs() < 1e-15);
            // The belt's losses are (1 - eta) of the motor's positive and (1 - eta) / eta of its
            // negative mechanical work (3.6.4): with the motor's own books, they bound each other.
            assert!(v.ledger.belt_drive_loss >= 0.0 && v.ledger.belt_brake_loss >= 0.0);
            if !st.uses_motor() {
                assert!(v.ledger.belt_drive_loss + v.ledger.belt_brake_loss < 1e-3 * e.fuel_energy);
            }
        }
    }

    #[test]
    fn hybrids_use_less_fuel_than_the_pure_engine_car_and_start_stop_saves_idling() {
        let fuel = |st| run(|v| v.split.strategy = st, 1180.0, |_| {}).out.corrected_fuel;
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
        for st in ALL {
            let (mut standing, mut checked, mut wrong) = (0.0, 0, 0);
            let v = run(
                |v| v.split.strategy = st,
                1180.0,
                |v| {
                    standing = if v.driveline.v == 0.0 && v.out.reference == 0.0 {
                        standing + v.internal_step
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
            assert!(checked > 100_000 / 5, "{st:?}: {checked} samples at a stop");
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
                |v| v.split.strategy = st,
                1180.0,
                |v| {
                    t += v.internal_step;
                    if v.shift.active && !was {
                        // decided at the end of this step, on the speed it ended with
                        began = Some(t);
                        starts.push((v.shift.from, v.shift.to, v.driveline.omega));
                    }
                    if !v.shift.active && was {
                        durations.push(t - began.unwrap());
                    }
                    was = v.shift.active;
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
        for st in ALL {
            let (mut worst, mut checked, mut total, mut settle) = (0.0f64, 0, 0, 0.0);
            let mut t = 0.0;
            let v = run(
                |v| v.split.strategy = st,
                1180.0,
                |v| {
                    t += v.internal_step;
                    total += 1;
                    // Not where the throttle is wide open (the powertrain is at its limit), nor during
                    // a gear change (the torque is interrupted) and the second after it.
                    settle = if v.shift.active || v.out.throttle >= 1.0 {
                        1.0
                    } else {
                        (settle - v.internal_step).max(0.0)
                    };
                    if settle == 0.0 {
                        let reference = v.reference.at(t);
                        worst = worst.max((v.driveline.v - reference).abs());
                        checked += 1;
                    }
                },
            );
            println!(
                "{st:?}: {:.2} km/h at worst over {checked} of {total} samples, rms {:.2} km/h",
                worst * 3.6,
                v.out.error_rms * 3.6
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
                        v.split.strategy = st;
                        v.reference.cycle_choice = cycle;
                        v.reference.repetitions = 2;
                        if what == "hill" {
                            v.reference.source = SpeedSource::Input;
                            v.reference.input = 50.0 / 3.6;
                            v.grade = 0.10;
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
                assert!(soc.0 >= 0.5 && soc.1 <= 0.9, "{what} {st:?}: SOC {soc:?}");
                assert!(em <= c + 130.0 && batt <= c + 60.0, "{what} {st:?}: {em} K, {batt} K");
            }
        }
    }

    #[test]
    fn with_the_clutch_compliance_the_books_close_and_a_stiff_clutch_gives_the_rigid_answer() {
        let stiff = Compliance { stiffness: 1e6, damping: 2.0 * 0.3 * (1e6f64 * 0.1).sqrt() };
        for st in ALL {
            let rigid = run(|v| v.split.strategy = st, 1180.0, |_| {});
            let mut worst = 0.0f64;
            let (mut t, mut settle) = (0.0, 0.0);
            let soft = run(
                |v| {
                    v.split.strategy = st;
                    v.driveline_model = DrivelineModel::ClutchCompliance;
                },
                1180.0,
                |v| {
                    t += v.internal_step;
                    settle = if v.shift.active || v.out.throttle >= 1.0 {
                        1.0
                    } else {
                        (settle - v.internal_step).max(0.0)
                    };
                    if settle == 0.0 {
                        worst = worst.max((v.driveline.v - v.reference.at(t)).abs());
                    }
                },
            );
            let hard = run(
                |v| {
                    v.split.strategy = st;
                    v.driveline_model = DrivelineModel::ClutchCompliance;
                    v.clutch_compliance = stiff;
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
                soft.out.vehicle_balance / soft.engine.fuel_energy,
                worst * 3.6
            );
            for v in [&soft, &hard] {
                assert!((v.out.balance / v.engine.fuel_energy).abs() < 1e-6, "{st:?}: {}", v.balance());
                assert!(
                    (v.out.vehicle_balance / v.engine.fuel_energy).abs() < 1e-6,
                    "{st:?}: {}",
                    v.vehicle_balance()
                );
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
    fn the_gearbox_table_and_its_thermal_node() {
        // A table holding 95 % everywhere is the constant gearbox, bit for bit.
        let dir = crate::tools::scratch::ScratchDir::new("hybrid_gearbox");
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
                v.gearbox_efficiency = GearboxEfficiency::Table;
                v.gearbox_file = path.to_string_lossy().as_ref().into();
            },
            600.0,
            |_| {},
        );
        assert_eq!(constant.engine.fuel_mass.to_bits(), table.engine.fuel_mass.to_bits());
        // The shipped example: the efficiency moves with the load and the oil warms; every joule
        // is still booked, and the thermal node follows its closed form for the mean loss.
        let (mut lo, mut hi) = (1.0f64, 0.0f64);
        let ex = run(
            |v| v.gearbox_efficiency = GearboxEfficiency::Table,
            1180.0,
            |v| {
                let e = v.driveline.gearbox.efficiency(v.driveline.gear);
                (lo, hi) = (lo.min(e), hi.max(e));
            },
        );
        println!(
            "example table: efficiency {lo:.3} to {hi:.3}, gearbox {:.1} degC, fuel {:.1} g against {:.1} g at 95 %",
            ex.gearbox_temperature - ZERO_CELSIUS,
            ex.engine.fuel_mass * 1e3,
            run(|_| {}, 1180.0, |_| {}).engine.fuel_mass * 1e3
        );
        assert!(lo >= 0.3 && hi < 1.0 && hi - lo > 0.1);
        assert!((ex.out.balance / ex.engine.fuel_energy).abs() < 1e-6);
        assert!((ex.out.vehicle_balance / ex.engine.fuel_energy).abs() < 1e-6);
        let mean_loss = ex.ledger.gearbox / 1180.0;
        let th = &ex.gearbox_thermal;
        let bound = th.r_th * mean_loss * 2.0;
        let rise = ex.gearbox_temperature - ex.ambient;
        assert!(rise > 0.0 && rise < bound, "{rise} K for {mean_loss} W");
        // A table that is not a grid is refused with its file and the gear.
        let holed: String =
            flat.lines().filter(|l| !l.starts_with("3,400,200,700")).map(|l| format!("{l}\n")).collect();
        let bad = dir.file("holed.csv", &holed);
        let mut v = HybridVehicle {
            gearbox_efficiency: GearboxEfficiency::Table,
            gearbox_file: bad.to_string_lossy().as_ref().into(),
            ..HybridVehicle::default()
        };
        let e = v.initialize(&Both::env()).unwrap_err();
        assert!(e.contains("holed.csv") && e.contains("gear 3"), "{e}");
    }

    #[test]
    fn a_custom_belt_motor_starts_from_the_installed_one() {
        let preset = run(|v| v.split.strategy = HybridStrategy::FullHybrid, 300.0, |_| {});
        let custom = run(
            |v| {
                v.split.strategy = HybridStrategy::FullHybrid;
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
        let analytic = run(|v| v.split.strategy = HybridStrategy::FullHybrid, 1180.0, |_| {});
        let map = run(
            |v| {
                v.split.strategy = HybridStrategy::FullHybrid;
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
    fn fuel_converges_with_the_internal_step() {
        // Against 1 ms: within issue 9's 0.1 % at the default 5 ms for every strategy.
        for st in [HybridStrategy::PureIce, HybridStrategy::FullHybrid, HybridStrategy::SimpleHybrid] {
            let fuel = |dt: f64| {
                run(
                    |v| {
                        v.split.strategy = st;
                        v.internal_step = dt;
                    },
                    1180.0,
                    |_| {},
                )
                .engine
                .fuel_mass
            };
            let (fine, default) = (fuel(0.001), fuel(0.005));
            println!("{st:?}: {:.3e} relative at 5 ms", (default - fine) / fine);
            assert!(((default - fine) / fine).abs() < 1e-3, "{st:?}: {default} vs {fine}");
        }
    }
}
