//! The small urban full-electric car of thesis chapter 2: one degree of freedom (equations
//! 2.2.1, 2.2.2), one or two analytic motors on one shaft (the Motor FMU's model, unchanged),
//! a transmission ratio, the PI driver of section 2.4 and its torque split, friction brakes,
//! an ideal DC bus, and every energy booked.
//!
//! Numerics: the motors are advanced with the shaft speed held at the predicted mid-step value
//! (their armature and current loop are exact over any step), the shaft speed with the mean
//! motor torque of the step; every energy is booked at that same mid-step speed, so the energy
//! balance closes up to the predictor's error, second order in the internal step.

use super::battery::BatteryFmu;
use crate::physics::drive_cycle::{DriveCycle, CYCLES};
use crate::physics::driver::SpeedPi;
use super::motor::MotorFmu;
use crate::physics::pm_motor::{MotorData, TMK0175_100};
use crate::physics::road_load::{Slope, Vehicle, CITY_CAR, G};
use crate::physics::torque_split::{split, Strategy};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::units::*;
use crate::variables::{EnumType, Text, Var};
use crate::{enumeration, integer, real, string};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::LazyLock;

pub static MOTOR_CHOICE: EnumType = EnumType {
    name: "MotorChoice",
    description: "A motor of thesis Table 2.6.1, or none",
    items: &[
        (0, "none", "no motor"),
        (1, "TMK0175_050", "ETEL TMK0175-050"),
        (2, "TMK0175_100", "ETEL TMK0175-100"),
        (3, "custom", "the EMk.custom.* parameters"),
    ],
};

pub static STRATEGY: EnumType = EnumType {
    name: "TorqueSplit",
    description: "Torque split between EM1 and EM2 (thesis section 2.4)",
    items: &[(1, "em1First", "strategy 1: saturate EM1 first, then EM2"), (2, "proportional", "strategy 2: in proportion to each motor's maximum torque")],
};

pub static SPEED_SOURCE: EnumType = EnumType {
    name: "SpeedSource",
    description: "Where the reference speed comes from",
    items: &[
        (1, "cycle", "the standard cycle named by 'cycle', repeated 'repetitions' times"),
        (2, "file", "the CSV named by cycleFile (time_s,speed_kmh)"),
        (3, "input", "the speedReference input, from another team's driver or route model"),
    ],
};

pub static CYCLE: EnumType = EnumType {
    name: "Cycle",
    description: "Standard driving cycles shipped in resources/",
    items: &[
        (1, "NEDC", "New European Driving Cycle, 1180 s"),
        (2, "ECE15", "ECE-15 urban cycle, 195 s"),
        (3, "EUDC", "extra-urban cycle, 400 s"),
        (4, "NYCC", "New York City Cycle, 598 s"),
        (5, "FTP75", "EPA FTP-75, 1874 s"),
        (6, "JPN15", "Japanese 15-mode, 231 s"),
        (7, "UDDS", "EPA UDDS, 1369 s"),
        (8, "HWFET", "EPA highway cycle, 765 s"),
        (9, "US06", "EPA US06, 600 s"),
        (10, "WLTC3b", "WLTC class 3b, 1800 s"),
        (11, "JPN1015", "Japanese 10-15 mode, 660 s"),
    ],
};

pub static MISSION: EnumType = EnumType {
    name: "Mission",
    description: "A mission of thesis section 2.5, or none (follow speedSource on the grade input)",
    items: &[
        (0, "none", "follow speedSource on the grade input"),
        (1, "hillStart", "25 % slope, ramp of 1 km/h/s to 30 km/h, then hold"),
        (2, "hillTravel", "15 % slope, ramp of 1 km/h/s to 50 km/h, then hold"),
        (3, "maxSpeed", "flat road, full request"),
        (4, "acceleration", "flat road, full request from standstill: the 0-60 km/h time"),
    ],
};

/// A mission's slope (percent), target speed (m/s), and whether it is a full-request mission.
fn mission_profile(mission: i32) -> Option<(f64, f64, bool)> {
    match mission {
        1 => Some((25.0, 30.0 / 3.6, false)),
        2 => Some((15.0, 50.0 / 3.6, false)),
        3 => Some((0.0, f64::INFINITY, true)),
        4 => Some((0.0, 60.0 / 3.6, true)),
        _ => None,
    }
}

/// What a mission measures.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct MissionResults {
    pub max_speed: f64,
    pub steady_speed: f64,
    /// Time with |acceleration| below 0.005 m/s^2 without a break.
    pub calm: f64,
    /// Longest time without a break within 1 km/h of the target speed, and the current run.
    pub held: f64,
    pub holding: f64,
    /// When 60 km/h was first reached (acceleration mission), 0 before.
    pub t60: f64,
}

pub static DC_BUS: EnumType = EnumType {
    name: "DcBus",
    description: "What feeds the motors",
    items: &[
        (1, "ideal", "an ideal DC bus at dcVoltage: the thesis' infinite battery"),
        (2, "battery", "the Battery FMU's Tremblay pack, its terminal voltage scaled by battery.voltageScale"),
    ],
};

/// One motor place on the shaft.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Slot {
    pub choice: i32,
    /// The motor used when `choice` is custom.
    pub custom: MotorData,
    pub motor: Option<MotorFmu>,
    pub peak_temperature: f64,
}

impl Default for Slot {
    fn default() -> Self {
        Slot { choice: 0, custom: TMK0175_100, motor: None, peak_temperature: 0.0 }
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Ledger {
    /// Electric energy at the bus: all of it, only what is drawn, and the net with `regeneration`.
    pub bus_net: f64,
    pub bus_drawn: f64,
    pub bus_accounted: f64,
    pub drag: f64,
    pub rolling: f64,
    pub grade: f64,
    pub friction: f64,
    pub distance: f64,
    pub error_max: f64,
    pub error_sq_time: f64,
    pub time: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ElectricVehicle {
    // parameters
    pub slots: [Slot; 2],
    pub strategy: i32,
    pub ratio: f64,
    pub base_mass: f64,
    pub car: Vehicle,
    pub v_dc: f64,
    pub regeneration: f64,
    pub driver: SpeedPi,
    pub source: i32,
    pub cycle_choice: i32,
    pub cycle_file: Text,
    pub repetitions: i32,
    pub internal_step: f64,
    pub theta0: f64,
    pub mission: i32,
    pub bus: i32,
    pub battery: BatteryFmu,
    /// Mono-phase-equivalent volts per battery terminal volt.
    pub voltage_scale: f64,
    // inputs
    pub grade: f64,
    pub speed_input: f64,
    pub ambient: f64,
    // from the parameters
    pub cycle: Option<DriveCycle>,
    pub j_eq: f64,
    pub k_request: f64,
    // states
    pub omega: f64,
    pub now: f64,
    /// Where the last reference lookup was in the cycle, and the slope last worked out.
    pub cursor: usize,
    pub slope: Slope,
    pub ledger: Ledger,
    pub results: MissionResults,
    // outputs
    pub out: Outputs,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub speed: f64,
    pub reference: f64,
    pub acceleration: f64,
    pub friction_power: f64,
    pub bus_power: f64,
    pub kinetic: f64,
    pub wh_per_km_net: f64,
    pub wh_per_km_drawn: f64,
    pub wh_per_km_full: f64,
    pub efficiency: f64,
    pub error_rms: f64,
    pub mass: f64,
}

impl Default for ElectricVehicle {
    fn default() -> Self {
        let mut v = ElectricVehicle {
            slots: [Slot { choice: 2, ..Slot::default() }, Slot::default()],
            strategy: 1,
            ratio: 4.5,
            base_mass: 901.0,
            car: CITY_CAR,
            v_dc: 850.0,
            regeneration: 1.0,
            driver: SpeedPi::THESIS,
            source: 1,
            cycle_choice: 1,
            cycle_file: "".into(),
            repetitions: 1,
            // The driver's loop has a time constant near 85 ms (M_eq r / (Kp Km tau_T)): 20 ms
            // samples it finely; energies change by 5e-5 from 10 ms (see the documentation).
            internal_step: 0.02,
            theta0: ZERO_CELSIUS + 20.0,
            mission: 0,
            bus: 1,
            battery: BatteryFmu::default(),
            // The default pack's nominal 345.6 V (96 x 3.6 V) stands for the thesis' 850 V.
            voltage_scale: 850.0 / 345.6,
            grade: 0.0,
            speed_input: 0.0,
            ambient: ZERO_CELSIUS + 20.0,
            cycle: None,
            j_eq: 0.0,
            k_request: 2.02,
            omega: 0.0,
            now: 0.0,
            cursor: 1,
            slope: Slope::new(0.0),
            ledger: Ledger::default(),
            results: MissionResults::default(),
            out: Outputs::default(),
        };
        v.out.mass = v.base_mass + 24.0;
        v
    }
}

impl ElectricVehicle {
    fn radius_over_ratio(&self) -> f64 {
        self.car.radius / self.ratio
    }

    /// The reference at t in a step (moving forward: the cursor makes the lookup cheap).
    fn reference_stepping(&mut self, t: f64) -> f64 {
        if mission_profile(self.mission).is_none() && self.source != 3 {
            if let Some(c) = &self.cycle {
                return c.speed_near(t, &mut self.cursor);
            }
        }
        self.reference(t)
    }

    fn reference(&self, t: f64) -> f64 {
        if let Some((_, target, full)) = mission_profile(self.mission) {
            // Full request: a reference the car cannot reach keeps the driver's request saturated.
            return if full { 1e3 } else { (t / 3.6).min(target) };
        }
        match (&self.cycle, self.source) {
            (_, 3) => self.speed_input,
            (Some(c), _) => c.speed_at(t),
            (None, _) => 0.0,
        }
    }

    fn motors(&self) -> impl Iterator<Item = &MotorFmu> {
        self.slots.iter().filter_map(|s| s.motor.as_ref())
    }

    fn limits(&self) -> [(f64, f64); 2] {
        let l = |s: &Slot| s.motor.as_ref().map_or((0.0, 0.0), |m| (m.out.max_torque, m.out.min_torque));
        [l(&self.slots[0]), l(&self.slots[1])]
    }

    fn electric_energy(&self) -> f64 {
        self.motors().map(|m| m.total.electric).sum()
    }

    fn load_cycle(&self, env: &dyn Env) -> Result<Option<DriveCycle>, String> {
        let reps = self.repetitions.max(1) as u32;
        match self.source {
            1 => {
                let file = CYCLES[(self.cycle_choice - 1) as usize].1;
                let dir = env.resource_dir().ok_or(
                    "the standard cycles are read from the FMU's resources, but no fmuResourceLocation was given",
                )?;
                Ok(Some(DriveCycle::read(&dir.join(file), reps)?))
            }
            2 => {
                if self.cycle_file.is_empty() {
                    return Err("speedSource = file needs cycleFile".into());
                }
                Ok(Some(DriveCycle::read(&PathBuf::from(&*self.cycle_file), reps)?))
            }
            _ => Ok(None),
        }
    }

    /// One internal step of length dt from t.
    fn advance(&mut self, t: f64, dt: f64, env: &dyn Env) -> Result<(), StepError> {
        let rt = self.radius_over_ratio();
        let v_ref = self.reference_stepping(t);
        let v0 = self.omega * rt;
        let error = v_ref - v0;
        // At a stop (reference 0, car below 0.1 m/s) a driver holds the car on the brakes and
        // lets go of what the integral had accumulated.
        let stopped = v_ref == 0.0 && v0.abs() < 0.1;
        if stopped {
            self.driver.integral = 0.0;
        }
        let request = if stopped { self.driver.request(error).min(0.0) } else { self.driver.request(error) } * self.k_request;
        let limits = self.limits();
        let strategy = if self.strategy == 2 { Strategy::Proportional } else { Strategy::Em1First };
        let (torques, friction_request) = split(request, limits, strategy);
        let up = request > limits[0].0.max(0.0) + limits[1].0.max(0.0);
        let down = false; // the friction brakes take whatever braking the motors cannot
        self.driver.integrate(error, dt, up, down);

        // Predict the mid-step speed with last step's motor torque.
        let t_prev: f64 = self.motors().map(|m| m.out.torque).sum();
        let grade = mission_profile(self.mission).map_or(self.grade, |m| m.0);
        if grade != self.slope.percent {
            self.slope = Slope::new(grade);
        }
        let slope = self.slope;
        let road0 = self.car.resistances_on(v0, &slope);
        let w_pred = self.omega + dt * (t_prev + friction_request - road0.total() * rt) / self.j_eq;
        let w_mid = 0.5 * (self.omega + w_pred.max(0.0));

        let v_dc = if self.bus == 2 { self.voltage_scale * self.battery.voltage.max(0.0) } else { self.v_dc };
        let before = self.electric_energy();
        let mut impulse = 0.0;
        for (slot, torque) in self.slots.iter_mut().zip(torques) {
            if let Some(m) = slot.motor.as_mut() {
                m.torque_ref = torque;
                m.omega = w_mid;
                m.v_dc = v_dc;
                m.ambient = self.ambient;
                let i0 = m.total.impulse;
                m.step(t, dt, env)?;
                m.update_drive();
                impulse += m.total.impulse - i0;
                slot.peak_temperature = slot.peak_temperature.max(m.theta);
            }
        }
        let t_motor = impulse / dt;
        let v_mid = w_mid * rt;
        let road = self.car.resistances_on(v_mid, &slope);
        // The motors and the grade drive either way; drag, rolling and the friction brakes (P >= 0)
        // only ever oppose motion: they stop the car, never reverse it, and hold it at rest.
        let active = t_motor - road.grade * rt;
        let passive = (road.drag + road.rolling).abs() * rt - friction_request;
        let w0 = self.omega;
        let w1 = if w0 > 0.0 {
            (w0 + dt * (active - passive) / self.j_eq).max(0.0)
        } else if w0 < 0.0 {
            (w0 + dt * (active + passive) / self.j_eq).min(0.0)
        } else {
            // At rest the tyres resist up to the full rolling force before the car breaks away.
            let hold = self.car.mass * G * slope.cos * self.car.f0 * rt - friction_request;
            if active > hold {
                dt * (active - passive) / self.j_eq
            } else if active < -hold {
                dt * (active + passive) / self.j_eq
            } else {
                0.0
            }
        };
        let moving = w_mid.abs() > 0.0;
        let friction = if moving { friction_request } else { 0.0 };
        let e_bus = self.electric_energy() - before;
        if self.bus == 2 {
            // The pack delivers the bus power (returned power only as far as it is stored):
            // P = (E - R i) i, solved for the current that flows over the step.
            let p = if e_bus > 0.0 { e_bus / dt } else { self.regeneration * e_bus / dt };
            let (e, r) = (self.battery.ocv, self.battery.pack_resistance);
            let disc = e * e - 4.0 * r * p;
            if disc < 0.0 {
                return Err(StepError::Error(format!(
                    "the battery cannot deliver {p:.0} W (at most E^2 / 4R = {:.0} W now)",
                    e * e / (4.0 * r)
                )));
            }
            self.battery.current = 2.0 * p / (e + disc.sqrt());
            self.battery.ambient = self.ambient;
            self.battery.step(t, dt, env)?;
            self.battery.update_outputs();
        }
        let l = &mut self.ledger;
        l.bus_net += e_bus;
        l.bus_drawn += e_bus.max(0.0);
        l.bus_accounted += if e_bus > 0.0 { e_bus } else { self.regeneration * e_bus };
        l.drag += road.drag * v_mid * dt;
        l.rolling += road.rolling * v_mid * dt;
        l.grade += road.grade * v_mid * dt;
        l.friction += -friction * w_mid.abs() * dt;
        l.distance += 0.5 * (self.omega + w1) * rt * dt;
        let e = if mission_profile(self.mission).is_some_and(|m| m.2) { 0.0 } else { v0 - v_ref };
        l.error_max = l.error_max.max(e.abs());
        l.error_sq_time += e * e * dt;
        l.time += dt;
        self.out.acceleration = (w1 - self.omega) * rt / dt;
        let v1 = w1 * rt;
        let r = &mut self.results;
        r.max_speed = r.max_speed.max(v1);
        r.calm = if self.out.acceleration.abs() < 0.005 { r.calm + dt } else { 0.0 };
        if r.calm >= 10.0 {
            r.steady_speed = v1;
        }
        if let Some((_, target, _)) = mission_profile(self.mission) {
            // Within 1 km/h: the thesis' driver lags up to 0.7 km/h on a 25 % slope while its small
            // integral gain (0.25 A/m) catches up.
            r.holding = if target.is_finite() && v1 >= target - 1.0 / 3.6 { r.holding + dt } else { 0.0 };
            r.held = r.held.max(r.holding);
            if self.mission == 4 && r.t60 == 0.0 && v1 >= target {
                r.t60 = t + dt;
            }
        }
        self.out.friction_power = -friction * w_mid.abs();
        self.now = t + dt;
        self.out.bus_power = e_bus / dt;
        self.omega = w1;
        Ok(())
    }
}

/// The outputs of one motor place, K = 0 for EM1, 1 for EM2.
fn motor_block<const K: usize>(names: [&'static str; 9]) -> Vec<Var<ElectricVehicle>> {
    type V = ElectricVehicle;
    fn m<const K: usize>(v: &V) -> Option<&MotorFmu> {
        v.slots[K].motor.as_ref()
    }
    let none = |_: &mut V, _: f64| {};
    vec![
        Var::<V>::real(names[0], |v| m::<K>(v).map_or(0.0, |m| m.out.torque), none).output().unit(&NEWTON_METRE)
            .describe("Shaft torque of the motor"),
        Var::<V>::real(names[1], |v| m::<K>(v).map_or(0.0, |m| m.out.current), none).output().unit(&AMPERE)
            .describe("Armature current of the motor"),
        Var::<V>::real(names[2], |v| m::<K>(v).map_or(0.0, |m| m.theta), none).output().display(&KELVIN, "degC")
            .describe("Temperature of the motor (the ambient when there is none)"),
        Var::<V>::real(names[3], |v| m::<K>(v).map_or(0.0, |m| m.out.p_loss), none).output().unit(&WATT)
            .describe("Loss power of the motor"),
        Var::<V>::real(names[4], |v| m::<K>(v).map_or(0.0, |m| m.total.copper), none).output().display(&JOULE, "Wh")
            .describe("Energy dissipated in the copper of the motor"),
        Var::<V>::real(names[5], |v| m::<K>(v).map_or(0.0, |m| m.total.iron), none).output().display(&JOULE, "Wh")
            .describe("Energy dissipated in the iron of the motor"),
        Var::<V>::real(names[6], |v| m::<K>(v).map_or(0.0, |m| m.total.mech_loss), none).output().display(&JOULE, "Wh")
            .describe("Energy dissipated by friction and windage of the motor"),
        Var::<V>::real(names[7], |v| v.slots[K].peak_temperature, none).output().display(&KELVIN, "degC")
            .describe("Highest temperature of the motor so far"),
        Var::<V>::real(names[8], |v| m::<K>(v).map_or(0.0, |m| 0.5 * m.data.l_a * m.arm.i1 * m.arm.i1), none)
            .output().unit(&JOULE).describe("Energy stored in the armature inductance of the motor"),
    ]
}

/// The custom-motor parameters of one motor place, K = 0 for EM1, 1 for EM2 (used when EMk is
/// custom; see the Motor FMU for their meaning).
fn custom_block<const K: usize>(names: [&'static str; 13]) -> Vec<Var<ElectricVehicle>> {
    type V = ElectricVehicle;
    vec![
        Var::<V>::real(names[0], |v| v.slots[K].custom.k_m, |v, x| v.slots[K].custom.k_m = x).parameter()
            .unit(&N_M_PER_A).min(0.0).describe("Custom motor: torque and back-EMF constant"),
        Var::<V>::real(names[1], |v| v.slots[K].custom.r_a0, |v, x| v.slots[K].custom.r_a0 = x).parameter()
            .unit(&OHM).min(0.0).describe("Custom motor: armature resistance at 20 degC"),
        Var::<V>::real(names[2], |v| v.slots[K].custom.l_a, |v, x| v.slots[K].custom.l_a = x).parameter()
            .display(&HENRY, "mH").min(0.0).describe("Custom motor: armature inductance"),
        Var::<V>::real(names[3], |v| v.slots[K].custom.r_f, |v, x| v.slots[K].custom.r_f = x).parameter()
            .unit(&OHM).min(0.0).describe("Custom motor: iron-loss equivalent resistance"),
        Var::<V>::real(names[4], |v| v.slots[K].custom.l_f, |v, x| v.slots[K].custom.l_f = x).parameter()
            .display(&HENRY, "uH").min(0.0).describe("Custom motor: iron-loss equivalent inductance"),
        Var::<V>::real(names[5], |v| v.slots[K].custom.t0, |v, x| v.slots[K].custom.t0 = x).parameter()
            .unit(&NEWTON_METRE).min(0.0).describe("Custom motor: dry-friction torque"),
        Var::<V>::real(names[6], |v| v.slots[K].custom.t2, |v, x| v.slots[K].custom.t2 = x).parameter()
            .unit(&N_M_S2).min(0.0).describe("Custom motor: windage coefficient"),
        Var::<V>::real(names[7], |v| v.slots[K].custom.thermal.r_th, |v, x| v.slots[K].custom.thermal.r_th = x)
            .parameter().unit(&KELVIN_PER_WATT).min(0.0).describe("Custom motor: thermal resistance"),
        Var::<V>::real(names[8], |v| v.slots[K].custom.thermal.tau, |v, x| v.slots[K].custom.thermal.tau = x)
            .parameter().unit(&SECOND).min(0.0).describe("Custom motor: thermal time constant"),
        Var::<V>::real(names[9], |v| v.slots[K].custom.i_peak, |v, x| v.slots[K].custom.i_peak = x).parameter()
            .unit(&AMPERE).min(0.0).describe("Custom motor: peak current of the mono-phase equivalent"),
        Var::<V>::real(names[10], |v| v.slots[K].custom.j, |v, x| v.slots[K].custom.j = x).parameter()
            .unit(&KG_M2).min(0.0).describe("Custom motor: rotor inertia"),
        Var::<V>::real(names[11], |v| v.slots[K].custom.mass, |v, x| v.slots[K].custom.mass = x).parameter()
            .unit(&KILOGRAM).min(0.0).describe("Custom motor: mass, added to the vehicle's"),
        Var::<V>::real(names[12], |v| v.slots[K].custom.omega_max, |v, x| v.slots[K].custom.omega_max = x)
            .parameter().display(&RAD_PER_SECOND, "rpm").min(0.0).describe("Custom motor: maximum speed"),
    ]
}

static VARS: LazyLock<Vec<Var<ElectricVehicle>>> = LazyLock::new(|| {
    type V = ElectricVehicle;
    let mut v = vec![
        enumeration!(V, "EM1", &MOTOR_CHOICE, slots[0].choice).parameter().describe("Motor EM1"),
        enumeration!(V, "EM2", &MOTOR_CHOICE, slots[1].choice).parameter().describe("Motor EM2, on the same shaft"),
        enumeration!(V, "strategy", &STRATEGY, strategy).parameter().describe("Torque split between EM1 and EM2"),
        real!(V, "transmissionRatio", ratio).parameter().unit(&ONE).range(0.5, 30.0)
            .describe("Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)"),
        real!(V, "vehicle.massWithoutMotors", base_mass).parameter().unit(&KILOGRAM).range(100.0, 10000.0)
            .describe("Vehicle mass with three passengers, without the motors (thesis: 901 kg)"),
        real!(V, "vehicle.wheelInertia", car.wheel_inertia).parameter().unit(&KG_M2).min(0.0)
            .describe("Inertia of one of the four wheels"),
        real!(V, "vehicle.radius", car.radius).parameter().unit(&METRE).range(0.05, 2.0)
            .describe("Loaded rolling radius r_L"),
        real!(V, "vehicle.frontalArea", car.area).parameter().unit(&SQUARE_METRE).min(0.0)
            .describe("Frontal area S"),
        real!(V, "vehicle.cx", car.cx).parameter().unit(&ONE).min(0.0).describe("Drag coefficient C_x"),
        real!(V, "vehicle.f0", car.f0).parameter().unit(&ONE).min(0.0).describe("Rolling coefficient f_0"),
        real!(V, "vehicle.K", car.k).parameter().unit(&S2_PER_M2).min(0.0)
            .describe("Speed-squared rolling coefficient K"),
        real!(V, "vehicle.airDensity", car.rho).parameter().unit(&KG_PER_CUBIC_METRE).range(0.5, 2.0)
            .describe("Air density"),
        real!(V, "dcVoltage", v_dc).parameter().unit(&VOLT).range(1.0, 10000.0)
            .describe("Voltage of the ideal DC bus (the thesis' infinite battery), mono-phase equivalent"),
        real!(V, "regeneration", regeneration).parameter().display(&ONE, "%").range(0.0, 1.0)
            .describe("Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)"),
        real!(V, "driver.Kp", driver.kp).parameter().unit(&AMPERE_SECOND_PER_METRE).min(0.0)
            .describe("Driver PI proportional gain (thesis: 400 A s/m)"),
        real!(V, "driver.KI", driver.ki).parameter().unit(&AMPERE_PER_METRE).min(0.0)
            .describe("Driver PI integral gain (thesis: 0.25 A/m)"),
        enumeration!(V, "speedSource", &SPEED_SOURCE, source).parameter().describe("Where the reference speed comes from"),
        enumeration!(V, "cycle", &CYCLE, cycle_choice).parameter().describe("Standard driving cycle"),
        string!(V, "cycleFile", cycle_file).parameter()
            .describe("A user's cycle, CSV time_s,speed_kmh (speedSource = file)"),
        integer!(V, "repetitions", repetitions).parameter().range(1.0, 1000.0)
            .describe("Passes of the cycle back to back (the thesis drives three NEDCs)"),
        real!(V, "internalStep", internal_step).parameter().unit(&SECOND).range(1e-4, 0.1)
            .describe("Internal step of the vehicle, its driver and its motors"),
        real!(V, "theta0", theta0).parameter().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Initial temperature of the motors"),
        enumeration!(V, "dcBus", &DC_BUS, bus).parameter()
            .describe("Ideal DC bus at dcVoltage, or the Tremblay battery"),
        real!(V, "battery.SOC0", battery.soc0).parameter().display(&ONE, "%").range(0.0, 1.0)
            .describe("Initial state of charge of the battery (dcBus = battery)"),
        integer!(V, "battery.nSeries", battery.n_series).parameter().range(1.0, 10000.0)
            .describe("Cells in series in the battery (Panasonic NCR18650B cells, as the Battery FMU)"),
        integer!(V, "battery.nParallel", battery.n_parallel).parameter().range(1.0, 10000.0)
            .describe("Cells in parallel in the battery"),
        real!(V, "battery.voltageScale", voltage_scale).parameter().unit(&ONE).range(0.01, 100.0)
            .describe("Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)"),
        enumeration!(V, "mission", &MISSION, mission).parameter()
            .describe("A mission of section 2.5 (it sets the slope and the reference), or none"),
        real!(V, "grade", grade).input().display(&ONE, "%").range(-100.0, 100.0)
            .describe("Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %)"),
        real!(V, "speedReference", speed_input).input().display(&METRE_PER_SECOND, "km/h").range(0.0, 100.0)
            .describe("Reference speed from outside (speedSource = input)"),
        real!(V, "ambientTemperature", ambient).input().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Ambient temperature of the motors"),
        real!(V, "speed", out.speed).output().display(&METRE_PER_SECOND, "km/h").describe("Vehicle speed"),
        real!(V, "referenceSpeed", out.reference).output().display(&METRE_PER_SECOND, "km/h")
            .depends_on(&["speedReference"]).describe("Reference speed now"),
        real!(V, "distance", ledger.distance).output().unit(&METRE).describe("Distance travelled"),
        real!(V, "acceleration", out.acceleration).output().unit(&METRE_PER_SECOND2).describe("Mean acceleration of the last internal step"),
        real!(V, "frictionBrakePower", out.friction_power).output().unit(&WATT).describe("Power dissipated in the friction brakes"),
        real!(V, "busPower", out.bus_power).output().display(&WATT, "kW").describe("Mean electric power at the DC bus over the last internal step, positive drawn"),
        real!(V, "energyBus", ledger.bus_accounted).output().display(&JOULE, "Wh")
            .describe("Energy from the bus, counting returned energy times 'regeneration'"),
        real!(V, "energyDrawn", ledger.bus_drawn).output().display(&JOULE, "Wh")
            .describe("Energy drawn from the bus, no regeneration (thesis case a)"),
        real!(V, "energyNet", ledger.bus_net).output().display(&JOULE, "Wh")
            .describe("Net bus energy with all returned energy stored (thesis case b)"),
        real!(V, "consumption", out.wh_per_km_net).output().display(&J_PER_M, "Wh/km")
            .describe("energyBus per distance"),
        real!(V, "consumptionNoRegeneration", out.wh_per_km_drawn).output().display(&J_PER_M, "Wh/km")
            .describe("energyDrawn per distance (thesis case a)"),
        real!(V, "consumptionFullRegeneration", out.wh_per_km_full).output().display(&J_PER_M, "Wh/km")
            .describe("energyNet per distance (thesis case b)"),
        real!(V, "energyFrictionBrakes", ledger.friction).output().display(&JOULE, "Wh").describe("Energy dissipated in the friction brakes"),
        real!(V, "energyDrag", ledger.drag).output().display(&JOULE, "Wh").describe("Work against aerodynamic drag"),
        real!(V, "energyRolling", ledger.rolling).output().display(&JOULE, "Wh").describe("Work against rolling resistance"),
        real!(V, "energyGrade", ledger.grade).output().display(&JOULE, "Wh").describe("Work against the grade (potential energy gained)"),
        real!(V, "kineticEnergy", out.kinetic).output().display(&JOULE, "Wh")
            .describe("Kinetic energy, translating and rotating, J_eq w^2 / 2"),
        real!(V, "powertrainEfficiency", out.efficiency).output().display(&ONE, "%")
            .describe("Road-load and brake work plus kinetic and potential energy gained, over energyNet"),
        real!(V, "traceErrorMax", ledger.error_max).output().display(&METRE_PER_SECOND, "km/h")
            .describe("Largest |v - v_ref| so far"),
        real!(V, "traceErrorRms", out.error_rms).output().display(&METRE_PER_SECOND, "km/h")
            .describe("Root mean square of v - v_ref so far"),
        real!(V, "mission.maxSpeed", results.max_speed).output().display(&METRE_PER_SECOND, "km/h")
            .describe("Highest speed reached"),
        real!(V, "mission.steadySpeed", results.steady_speed).output().display(&METRE_PER_SECOND, "km/h")
            .describe("Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)"),
        real!(V, "mission.timeAtTarget", results.held).output().unit(&SECOND)
            .describe("Longest time held without a break within 1 km/h of the mission's target speed"),
        real!(V, "mission.time0to60", results.t60).output().unit(&SECOND)
            .describe("Time at which 60 km/h was first reached in the acceleration mission (0 before)"),
        real!(V, "battery.SOC", battery.soc).output().display(&ONE, "%").describe("Battery state of charge"),
        real!(V, "battery.voltage", battery.voltage).output().unit(&VOLT).describe("Battery terminal voltage"),
        real!(V, "battery.current", battery.current).output().unit(&AMPERE)
            .describe("Battery current over the last internal step, positive discharging"),
        real!(V, "battery.temperature", battery.temperature).output().display(&KELVIN, "degC")
            .describe("Battery temperature"),
        real!(V, "battery.energyLoss", battery.energy_loss).output().display(&JOULE, "Wh")
            .describe("Energy dissipated in the battery's internal resistance"),
        real!(V, "mass", out.mass).calculated_parameter().unit(&KILOGRAM)
            .describe("Vehicle mass with its motors"),
        real!(V, "equivalentInertia", j_eq).calculated_parameter().unit(&KG_M2)
            .describe("J_eq of equation 2.2.2 at the motor shaft"),
    ];
    v.extend(custom_block::<0>([
        "EM1.custom.Km", "EM1.custom.Ra0", "EM1.custom.La", "EM1.custom.Rf", "EM1.custom.Lf", "EM1.custom.T0",
        "EM1.custom.T2", "EM1.custom.Rth", "EM1.custom.tauTh", "EM1.custom.iPeak", "EM1.custom.J",
        "EM1.custom.mass", "EM1.custom.omegaMax",
    ]));
    v.extend(custom_block::<1>([
        "EM2.custom.Km", "EM2.custom.Ra0", "EM2.custom.La", "EM2.custom.Rf", "EM2.custom.Lf", "EM2.custom.T0",
        "EM2.custom.T2", "EM2.custom.Rth", "EM2.custom.tauTh", "EM2.custom.iPeak", "EM2.custom.J",
        "EM2.custom.mass", "EM2.custom.omegaMax",
    ]));
    v.extend(motor_block::<0>([
        "EM1.torque", "EM1.current", "EM1.temperature", "EM1.lossPower", "EM1.energyCopper", "EM1.energyIron",
        "EM1.energyMechanicalLoss", "EM1.maxTemperature", "EM1.energyMagnetic",
    ]));
    v.extend(motor_block::<1>([
        "EM2.torque", "EM2.current", "EM2.temperature", "EM2.lossPower", "EM2.energyCopper", "EM2.energyIron",
        "EM2.energyMechanicalLoss", "EM2.maxTemperature", "EM2.energyMagnetic",
    ]));
    v
});

impl Model for ElectricVehicle {
    const INFO: ModelInfo = ModelInfo {
        name: "ElectricVehicle",
        identifier: "ElectricVehicle",
        description: "The small urban full-electric car of the thesis' chapter 2: one or two PM motors on one shaft, a transmission ratio, a PI driver following a cycle, torque split and friction brakes, every energy booked",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 1180.0,
        default_step: 1.0,
        log_categories: &[],
        enum_types: &[&MOTOR_CHOICE, &STRATEGY, &SPEED_SOURCE, &CYCLE, &MISSION, &DC_BUS],
        documentation: include_str!("electric_vehicle.html"),
        resources: &[
            ("nedc.csv", "data/cycles/nedc.csv"),
            ("ece15.csv", "data/cycles/ece15.csv"),
            ("eudc.csv", "data/cycles/eudc.csv"),
            ("nycc.csv", "data/cycles/nycc.csv"),
            ("ftp75.csv", "data/cycles/ftp75.csv"),
            ("jpn15.csv", "data/cycles/jpn15.csv"),
            ("udds.csv", "data/cycles/udds.csv"),
            ("hwfet.csv", "data/cycles/hwfet.csv"),
            ("us06.csv", "data/cycles/us06.csv"),
            ("wltc3b.csv", "data/cycles/wltc3b.csv"),
            ("jpn1015.csv", "data/cycles/jpn1015.csv"),
            ("cycles.md", "data/cycles/README.md"),
        ],
    };

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if self.slots.iter().all(|s| s.choice == 0) {
            return Err("EM1 and EM2 are both 'none': the car needs a motor".into());
        }
        self.cycle = self.load_cycle(env)?;
        let rt = self.radius_over_ratio();
        self.now = 0.0;
        // Missions start from standstill; a cycle or an input from its first reference speed.
        self.omega = if mission_profile(self.mission).is_some() { 0.0 } else { self.reference(0.0) / rt };
        let mut j_motors = 0.0;
        let mut motor_mass = 0.0;
        self.k_request = 0.0;
        for (k, s) in self.slots.iter_mut().enumerate() {
            s.motor = if s.choice == 0 {
                None
            } else {
                let mut m = MotorFmu {
                    motor_type: s.choice,
                    custom: s.custom,
                    theta0: self.theta0,
                    internal_step: self.internal_step,
                    ..MotorFmu::default()
                };
                m.ambient = self.ambient;
                m.v_dc = self.v_dc;
                m.omega = self.omega; // its current loop starts holding the back-EMF
                m.initialize(env).map_err(|e| format!("EM{}: {e}", k + 1))?;
                j_motors += m.data.j;
                motor_mass += m.data.mass;
                if self.k_request == 0.0 {
                    self.k_request = m.data.k_m;
                }
                s.peak_temperature = m.theta;
                Some(m)
            };
        }
        if self.bus == 2 {
            self.battery.ambient = self.ambient;
            self.battery.initialize(env)?;
        }
        self.car.mass = self.base_mass + motor_mass;
        self.out.mass = self.car.mass;
        self.j_eq = self.car.mass * rt * rt + 4.0 * self.car.wheel_inertia / (self.ratio * self.ratio) + j_motors;
        self.driver.integral = 0.0;
        self.cursor = 1;
        self.slope = Slope::new(self.grade);
        self.ledger = Ledger::default();
        self.results = MissionResults::default();
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        for m in self.slots.iter_mut().filter_map(|s| s.motor.as_mut()) {
            m.update_outputs();
        }
        let rt = self.radius_over_ratio();
        let reference = self.reference(self.now);
        let o = &mut self.out;
        o.speed = self.omega * rt;
        o.reference = reference;
        o.kinetic = 0.5 * self.j_eq * self.omega * self.omega;
        let l = &self.ledger;
        let km = l.distance;
        o.wh_per_km_net = if km > 0.0 { l.bus_accounted / km } else { 0.0 };
        o.wh_per_km_drawn = if km > 0.0 { l.bus_drawn / km } else { 0.0 };
        o.wh_per_km_full = if km > 0.0 { l.bus_net / km } else { 0.0 };
        o.error_rms = if l.time > 0.0 { (l.error_sq_time / l.time).sqrt() } else { 0.0 };
        let useful = l.drag + l.rolling + l.grade + l.friction + o.kinetic;
        o.efficiency = if l.bus_net > 0.0 { (useful / l.bus_net).clamp(0.0, 1.0) } else { 0.0 };
    }

    fn max_internal_step(&self) -> f64 {
        self.internal_step
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.advance(t, h, env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Resources;
    use crate::physics::pm_motor::PiGains;
    use crate::tools::packaging::repository_root;

    fn env() -> Resources {
        Resources(repository_root().join("data/cycles"))
    }

    fn car(f: impl FnOnce(&mut ElectricVehicle)) -> ElectricVehicle {
        crate::model::initialized(&env(), f).unwrap()
    }

    /// Drives on from the model's own clock to `until`.
    fn drive(v: &mut ElectricVehicle, until: f64) {
        let (dt, t0) = (v.internal_step, v.now);
        let n = ((until - t0) / dt).round() as usize;
        for k in 0..n {
            v.step(t0 + k as f64 * dt, dt, &env()).unwrap();
        }
        v.update_outputs();
    }

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<ElectricVehicle>().unwrap();
    }

    #[test]
    fn energy_balance_over_the_nedc() {
        let mut v = car(|_| {});
        drive(&mut v, 1180.0);
        let l = &v.ledger;
        let motors: f64 = v.motors().map(|m| m.total.losses()).sum();
        let magnetic: f64 = v.motors().map(|m| 0.5 * m.data.l_a * m.arm.i1 * m.arm.i1).sum();
        let rhs = l.drag + l.rolling + l.grade + l.friction + motors + v.out.kinetic + magnetic;
        let scale = l.bus_drawn;
        println!("bus {} drawn {} rhs {} residual {:.3e}", l.bus_net, l.bus_drawn, rhs, (l.bus_net - rhs) / scale);
        assert!(((l.bus_net - rhs) / scale).abs() < 1e-4, "{} vs {rhs}", l.bus_net);
        // The thesis' low-gain driver lags the cycle a little: about 0.6 % short of its 11.013 km.
        assert!((l.distance / 1000.0 - 11.013).abs() < 0.01 * 11.013, "{}", l.distance);
    }

    #[test]
    fn configuration_1_follows_the_nedc_within_2_kmh_where_the_motor_is_not_at_a_limit() {
        let mut v = car(|v| v.ratio = 4.5);
        let dt = v.internal_step;
        let mut worst = 0.0f64;
        for k in 0..(1180.0 / dt) as usize {
            let t = k as f64 * dt;
            let m = v.slots[0].motor.as_ref().unwrap();
            let at_limit = m.out.torque >= m.out.max_torque - 1e-6 || m.out.torque <= m.out.min_torque + 1e-6;
            let err = (v.omega * v.radius_over_ratio() - v.reference(t)).abs();
            if !at_limit {
                worst = worst.max(err);
            }
            v.step(t, dt, &env()).unwrap();
        }
        println!("worst trace error off the limits: {:.3} km/h", worst * 3.6);
        assert!(worst * 3.6 < 2.0, "{} km/h", worst * 3.6);
    }

    #[test]
    fn missions_of_section_2_5_with_configuration_1() {
        let run_at = |mission: i32, until: f64, ratio: f64| {
            let mut v = car(|v| {
                v.mission = mission;
                v.ratio = ratio;
            });
            drive(&mut v, until);
            v
        };
        let run = |mission: i32, until: f64| run_at(mission, until, 4.5);
        let accel = run(4, 30.0);
        println!("0-60 km/h {:.2} s", accel.results.t60);
        assert!(accel.results.t60 > 2.0 && accel.results.t60 < 8.0, "{}", accel.results.t60);
        let top = run(3, 300.0);
        println!("max speed {:.1} km/h, steady {:.1} km/h", top.results.max_speed * 3.6, top.results.steady_speed * 3.6);
        assert!(top.results.max_speed * 3.6 > 100.0 && top.results.steady_speed > 0.9 * top.results.max_speed);
        // At tau = 4.5 the motor's 164 N m give 2236 N at the wheels, less than the 2316 N of a
        // 25 % slope: no hill start. At tau = 6 (2982 N) it starts and holds 30 km/h.
        let weak = run_at(1, 200.0, 4.5);
        assert!(weak.results.held == 0.0 && weak.results.max_speed < 1.0 / 3.6, "{}", weak.results.max_speed);
        let start = run_at(1, 200.0, 6.0);
        println!("hill start at tau 6: held {:.0} s", start.results.held);
        assert!(start.results.held >= 60.0, "{}", start.results.held);
    }

    #[test]
    fn a_climb_the_powertrain_cannot_hold_ends_at_theta_max_with_the_speed_falling() {
        // Thesis Figure 2.6.1a: the small motor alone on the 15 % hill at 50 km/h. At tau = 8 it
        // climbs with 60 of its 80 N m, but 20 kW is above its 15.9 kW thermal rating.
        let mut v = car(|v| {
            v.mission = 2;
            v.slots[0].choice = 1;
            v.ratio = 8.0;
        });
        drive(&mut v, 55.0);
        let early = v.out.speed;
        drive(&mut v, 1500.0);
        let m = v.slots[0].motor.as_ref().unwrap();
        println!("50 km/h at 15 %: {:.1} km/h after 55 s, {:.1} km/h after 1500 s, {:.1} degC", early * 3.6, v.out.speed * 3.6, m.theta - ZERO_CELSIUS);
        assert!(early > 0.97 * 50.0 / 3.6, "it reaches 50 km/h cold: {}", early * 3.6);
        // The temperature ends in the derating band below thetaMax, never above it ...
        assert!(m.theta >= m.theta_max - m.delta_theta && m.theta <= m.theta_max + 1e-6, "{}", m.theta - ZERO_CELSIUS);
        assert!(v.slots[0].peak_temperature <= m.theta_max + 1e-6);
        // ... and the speed has fallen to what the derated motor can hold.
        assert!(v.out.speed < 0.6 * early && v.out.speed > 0.0, "{} then {}", early * 3.6, v.out.speed * 3.6);
    }

    #[test]
    fn on_the_battery_the_bus_energy_is_what_the_pack_delivers() {
        let mut v = car(|v| v.bus = 2);
        drive(&mut v, 1180.0);
        let b = &v.battery;
        // What the pack delivered at its terminals is the bus energy, returned energy counted
        // with 'regeneration' (1 by default); the current is solved with the open-circuit voltage
        // at each step's start, which drifts by about 1e-7 of itself over a step.
        assert!(((b.energy_terminal - v.ledger.bus_accounted) / v.ledger.bus_drawn).abs() < 1e-6,
            "{} vs {}", b.energy_terminal, v.ledger.bus_accounted);
        let drawn_soc = 0.9 - b.soc;
        assert!(drawn_soc > 0.0 && (drawn_soc - b.charge_drawn / b.pack_capacity).abs() < 1e-12);
        assert!(b.voltage > 300.0 && b.voltage < 420.0);
        // The trip is about 11 km: the 11.6 kWh pack spends about a tenth of its charge.
        assert!(drawn_soc > 0.05 && drawn_soc < 0.15, "{drawn_soc}");
    }

    #[test]
    fn a_custom_motor_with_the_presets_data_drives_exactly_like_the_preset() {
        let preset = {
            let mut v = car(|_| {});
            drive(&mut v, 300.0);
            v
        };
        let custom = {
            let mut v = car(|v| v.slots[0].choice = 3);
            drive(&mut v, 300.0);
            v
        };
        assert_eq!(preset.ledger.bus_net.to_bits(), custom.ledger.bus_net.to_bits());
        assert_eq!(preset.omega.to_bits(), custom.omega.to_bits());
        let mut bad = ElectricVehicle::default();
        bad.slots[1].choice = 3;
        bad.slots[1].custom.k_m = 0.0;
        let e = bad.initialize(&env()).unwrap_err();
        assert!(e.starts_with("EM2:") && e.contains("Km"), "{e}");
    }

    #[test]
    fn flat_coast_down_from_50_kmh_matches_the_closed_form() {
        let mut v = car(|v| {
            v.source = 3;
            v.speed_input = 50.0 / 3.6;
            v.driver.kp = 0.0;
            v.driver.ki = 0.0;
        });
        let m_eq = v.j_eq / (v.radius_over_ratio() * v.radius_over_ratio());
        // With the thesis' 100 Hz current loop and no torque requested, the loop lags the falling
        // back-EMF by about 0.01 A: a residual 0.02 N m that makes the coast 0.5 % longer at 60 s.
        // This test is about the vehicle, so the motor's loop is made near-ideal (2 kHz; its
        // exact solution takes any step).
        let m = v.slots[0].motor.as_mut().unwrap();
        m.gains = PiGains::for_bandwidth(&m.data, 2000.0);
        for until in [10.0, 30.0, 60.0, 90.0] {
            drive(&mut v, until);
            let exact = v.car.coast_down(50.0 / 3.6, until, m_eq);
            let tolerance = 1e-3 * 50.0 / 3.6; // 0.1 % of the initial speed
            assert!((v.out.speed - exact).abs() < tolerance, "t = {until}: {} vs {exact}", v.out.speed);
        }
    }
}
