//! The electric car of thesis chapter 2 without its motors and its energy store: the reference,
//! the PI driver of section 2.4 and its torque split, the friction brakes, the 1-DOF driveline
//! (equations 2.2.1, 2.2.2), the missions and the books. The monolithic ElectricVehicle drives it
//! with Motor FMU models and the Battery FMU's pack inside; the ElectricChassis FMU drives it with
//! ports whose values come from other FMUs. One step, one set of declarations, for both.
//!
//! Numerics: the motors are advanced with the shaft speed held at the predicted mid-step value,
//! the shaft speed with the mean motor torque of the step; every energy is booked at that same
//! mid-step speed, so the books close up to the predictor's error, second order in the step.

use crate::model::{Env, StepError};
use crate::numerics::pieces::{self, Walk, SHORTEST_PIECE};
use crate::physics::driveline::Driveline;
use crate::physics::driver::SpeedPi;
use crate::physics::road_load::{Slope, CITY_CAR};
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::declarations::{BODY, REFERENCE, REFERENCE_INPUT, REFERENCE_PARAMETERS};
use crate::vehicle::ledger::{Account, Balance};
use crate::vehicle::machine::{Bus, Limits, PowerWindow, Surroundings, Traction};
use crate::vehicle::mission::{Mission, MissionResults};
use crate::vehicle::reference::Reference;
use crate::vehicle::torque_split::split;
use crate::{enumeration, enumeration_number, fmi_enum, part, real};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

fmi_enum! {
    pub enum TorqueSplit: STRATEGY = "TorqueSplit", "Torque split between EM1 and EM2 (thesis section 2.4)" {
        Em1First = 1, "em1First", "strategy 1: saturate EM1 first, then EM2";
        Proportional = 2, "proportional", "strategy 2: in proportion to each motor's maximum torque";
    }
}

/// The car's books: each flow an account, plus the bus energy counted three ways (thesis cases
/// a and b, and in between with `regeneration`) and the trace statistics.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Ledger {
    /// Electric energy at the bus, all returned energy counted as stored.
    pub bus: Account,
    /// Only what is drawn (thesis case a), and the net counting returned energy times `regeneration`.
    pub bus_drawn: f64,
    pub bus_accounted: f64,
    /// Work of the motors on the shaft.
    pub shaft: Account,
    pub drag: Account,
    pub rolling: Account,
    pub grade: Account,
    pub friction: Account,
    /// Kinetic energy at the start (a cycle or an input may start above standstill).
    pub kinetic_start: f64,
    pub distance: f64,
    pub error_max: f64,
    pub error_sq_time: f64,
    pub time: f64,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub speed: f64,
    pub reference: f64,
    pub acceleration: f64,
    pub kinetic: f64,
    pub wh_per_km_net: f64,
    pub wh_per_km_drawn: f64,
    pub wh_per_km_full: f64,
    pub efficiency: f64,
    pub error_rms: f64,
    pub mass: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ElectricCar {
    // parameters
    pub strategy: TorqueSplit,
    pub base_mass: f64,
    pub driveline: Driveline,
    pub regeneration: f64,
    pub driver: SpeedPi,
    pub reference: Reference,
    /// `internalStep`: 0 for the automatic step (`automatic_step`).
    pub internal_step: f64,
    pub mission: Mission,
    // inputs
    pub grade: f64,
    pub ambient: f64,
    // from the parameters: N m of total torque per A of the driver's current request
    pub k_request: f64,
    // states
    pub now: f64,
    /// The internal step in use, set at initialization, and the length of the last one taken
    /// (shorter when a communication step is).
    pub step: f64,
    pub last_step: f64,
    /// The experiment's start: the cycle and the missions run from here.
    pub start: f64,
    pub ledger: Ledger,
    pub results: MissionResults,
    // outputs
    pub out: Outputs,
}

impl Default for ElectricCar {
    fn default() -> Self {
        let mut c = ElectricCar {
            strategy: TorqueSplit::Em1First,
            base_mass: 901.0,
            driveline: Driveline::new(CITY_CAR, 4.5),
            regeneration: 1.0,
            driver: SpeedPi::THESIS,
            reference: Reference::default(),
            internal_step: 0.0,
            mission: Mission::None,
            grade: 0.0,
            ambient: ZERO_CELSIUS + 20.0,
            k_request: 2.02,
            now: 0.0,
            step: 0.02,
            last_step: 0.02,
            start: 0.0,
            ledger: Ledger::default(),
            results: MissionResults::default(),
            out: Outputs::default(),
        };
        c.out.mass = c.base_mass + 24.0;
        c
    }
}

impl ElectricCar {
    /// The reference at t (from the experiment's start): the mission's, or the speed source's.
    pub fn reference_at(&self, t: f64) -> f64 {
        match self.mission.profile() {
            Some(p) => p.reference(t),
            None => self.reference.at(t),
        }
    }

    /// First half of initialization, before the motors: the reference, the clock and the
    /// initial speed (missions start from standstill; a cycle or an input from its first
    /// reference speed). Returns the shaft speed the motors start at.
    pub fn start_run(&mut self, env: &dyn Env) -> Result<f64, String> {
        if self.internal_step > 0.0 && self.internal_step < 1e-4 {
            return Err(format!(
                "internalStep = {} s: 0 (the automatic step) or at least 1e-4 s",
                self.internal_step
            ));
        }
        self.reference.load(env)?;
        self.start = env.start_time();
        self.now = self.start;
        let rt = self.driveline.radius_over_ratio();
        self.driveline.omega =
            if self.mission.profile().is_some() { 0.0 } else { self.reference.at(0.0) / rt };
        Ok(self.driveline.omega)
    }

    /// Second half, once the motors are known: their inertia on the shaft, their mass, and the
    /// stiffness of their torque against the shaft speed at the voltage limit (sum of Km^2 / Ra,
    /// N m s/rad; 0 when unknown), which bounds the automatic step.
    pub fn finish_start(&mut self, j_motors: f64, motor_mass: f64, stiffness: f64) {
        self.driveline.car.mass = self.base_mass + motor_mass;
        self.out.mass = self.driveline.car.mass;
        self.driveline.set_inertia(j_motors);
        self.step =
            if self.internal_step > 0.0 { self.internal_step } else { self.automatic_step(stiffness) };
        self.last_step = self.step;
        self.driver.integral = 0.0;
        self.driveline.slope = Slope::new(100.0 * self.grade);
        self.ledger = Ledger { kinetic_start: self.driveline.kinetic_energy(), ..Ledger::default() };
        self.results = MissionResults::default();
    }

    /// The internal step when `internalStep` is 0. The driver's loop is implicit (A-stable), but
    /// the motors run at a shaft speed predicted with the last step's torque: explicit in the
    /// speed. At their voltage limit a motor's torque falls with the speed as a DC machine's on
    /// a fixed voltage, dT/dw = -Km^2 / Ra, so the shaft relaxes with tau_v = J_eq / sum(Km^2 /
    /// Ra) and the prediction oscillates beyond dt = 2 tau_v (measured: tau_T = 7 with two
    /// TMK0175-100, tau_v = 107 ms, diverges from 0.2 s on). A quarter of that bound, tau_v / 2,
    /// and no more than 0.1 s, rounded down to a whole number of steps a second so that the
    /// cycles' points fall on step boundaries (a kink inside a step makes the mid-step reference
    /// first order): every cycle's consumption then stays within 2.7e-4 of a 1 ms run for the
    /// six configurations of section 2.6 at tau_T from 2.5 to 7 (`examples/ev_step_error.rs`),
    /// 3.1e-4 at 10; at 14 and 20 up to 1.0e-3 and 2.3e-3 with a TMK0175-050, where the 0.5, 1
    /// and 2 ms runs part by up to 6e-4 themselves. Motors of unknown data: 20 ms.
    pub fn automatic_step(&self, stiffness: f64) -> f64 {
        if stiffness > 0.0 {
            let bound = (0.5 * self.driveline.j_eq / stiffness).min(0.1);
            // a whole number of steps a second: the cycles' points fall on step boundaries
            1.0 / (1.0 / bound).ceil()
        } else {
            0.02
        }
    }

    /// What the driver asks of the motors over the next internal step and what goes to the
    /// friction brakes (<= 0), for the motors' limits now. Reads the state only: the step asks
    /// the same question, for a step as long as the last one (a host's communication steps
    /// are usually equal; the internal step's half could put the mid-step on a cycle's point,
    /// where the stop rule's reference of exactly 0 turns on the host's rounding of time).
    pub fn demand(&self, limits: [Limits; 2]) -> ([f64; 2], f64) {
        let mut driver = self.driver;
        let dt = self.last_step;
        let v_ref_mid = self.reference_at(self.now - self.start + 0.5 * dt);
        let (request, _) = Self::request(&self.driveline, self.k_request, &mut driver, v_ref_mid, dt);
        split(request, limits, self.strategy)
    }

    /// The driver's total torque request over a step of dt towards the reference at mid-step,
    /// and the speed error at mid-step it answers (see `SpeedPi::request_over`); a function of
    /// the fields it reads, so that the step can pass its own driver while the state is borrowed.
    #[inline]
    fn request(
        driveline: &Driveline,
        k_request: f64,
        driver: &mut SpeedPi,
        v_ref_mid: f64,
        dt: f64,
    ) -> (f64, f64) {
        let v0 = driveline.omega * driveline.radius_over_ratio();
        let (per_torque, drift) = driveline.response();
        let (amperes, error) = driver.request_over(v_ref_mid, v0, drift, per_torque * k_request, dt);
        (amperes * k_request, error)
    }

    /// The host's internal step: `internalStep`, or with the automatic step the whole
    /// communication step, which the car cuts itself (`drive_over`).
    pub fn host_step(&self) -> f64 {
        pieces::host_step(self.internal_step)
    }

    /// A host's step from t over dt in the car's own pieces: with `internalStep` given, all of
    /// it (the host's layer has cut it already); standing, up to where the reference next moves;
    /// else to the next point of the step's grid, laid from the run's start, so that the pieces
    /// are those of a host stepping at the automatic step, whatever the host's steps.
    pub fn drive_over<M: Traction, B: Bus>(
        &mut self,
        motors: &mut [M; 2],
        bus: &mut B,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError> {
        let mut walk = Walk::new(t, dt);
        while let Some((t0, rest)) = walk.rest() {
            let length = if self.internal_step > 0.0 {
                rest
            } else {
                match self.standing(motors, t0) {
                    Some(still) if still >= SHORTEST_PIECE => still,
                    _ => pieces::on_grid(t0 - self.start, self.step, rest),
                }
            };
            let (t0, length) = walk.take(length);
            self.advance(motors, bus, t0, length, env)?;
        }
        Ok(())
    }

    /// How long the car may stand in one piece from t0: at rest on a level road (where the
    /// driver then asks for nothing and its integral stays 0), its motors standing, for as long
    /// as the reference stays at rest. Only the motors' and the pack's temperatures move then,
    /// by exact decays, so any length is exact. None when it does not stand.
    fn standing<M: Traction>(&mut self, motors: &[M; 2], t0: f64) -> Option<f64> {
        if self.driveline.omega != 0.0
            || self.grade != 0.0
            || self.mission.profile().is_some()
            || !motors.iter().all(|m| m.standing())
        {
            return None;
        }
        let since = t0 - self.start;
        self.reference.at_rest_until(since).map(|until| until - since)
    }

    /// One internal step of length dt from t: the thesis' block diagram, reference to road.
    pub fn advance<M: Traction, B: Bus>(
        &mut self,
        motors: &mut [M; 2],
        bus: &mut B,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError> {
        let rt = self.driveline.radius_over_ratio();
        let profile = self.mission.profile();
        // the cycle's and the mission's own clock, from the experiment's start
        let since = t - self.start;
        let (v_ref, v_ref_mid) = match profile {
            Some(p) => (p.reference(since), p.reference(since + 0.5 * dt)),
            None => (self.reference.stepping(since), self.reference.stepping(since + 0.5 * dt)),
        };
        let v0 = self.driveline.omega * rt;
        self.driveline.set_grade(profile.map_or(100.0 * self.grade, |p| p.grade_percent));

        // Driver and torque split: the motors first, the friction brakes for what they cannot brake.
        let (request, error_mid) =
            Self::request(&self.driveline, self.k_request, &mut self.driver, v_ref_mid, dt);
        let limits = [motors[0].limits(), motors[1].limits()];
        let (torques, friction_request) = split(request, limits, self.strategy);
        let up = request > limits[0].drive.max(0.0) + limits[1].drive.max(0.0);
        self.driver.integrate(error_mid, dt, up, false);

        // The motors run at the mid-step speed predicted with last step's torque.
        let t_prev: f64 = motors.iter().filter(|m| m.present()).map(|m| m.torque()).sum();
        let w_mid = self.driveline.predict_mid(t_prev + friction_request, dt);
        let draw = |v: f64| -> f64 {
            motors
                .iter()
                .zip(torques)
                .filter(|(m, _)| m.present())
                .map(|(m, t)| m.settled_power(t, w_mid, v))
                .sum()
        };
        let v_dc = bus.voltage_for(&draw, self.regeneration);
        let asks = [0, 1].map(|k| {
            if motors[k].present() {
                motors[k].settled_power(torques[k], w_mid, v_dc)
            } else {
                0.0
            }
        });
        let windows = share_window(bus.power_window(), self.regeneration, asks);
        let before = electric_energy(motors);
        let mut impulse = 0.0;
        for ((m, torque), power) in motors.iter_mut().zip(torques).zip(windows) {
            let at = Surroundings { omega: w_mid, v_dc, power, ambient: self.ambient };
            impulse += m.drive(torque, at, t, dt, env)?;
        }
        let motion = self.driveline.advance(impulse / dt, friction_request, w_mid, dt);
        let friction = if w_mid.abs() > 0.0 { friction_request } else { 0.0 };
        let e_bus = electric_energy(motors) - before;
        bus.deliver(e_bus, self.regeneration, self.ambient, t, dt, env)?;

        // The books, all at the mid-step speed.
        let v_mid = w_mid * rt;
        let (road, w0, w1) = (motion.road, motion.w0, motion.w1);
        let l = &mut self.ledger;
        l.bus.book_energy(e_bus, dt);
        l.bus_drawn += e_bus.max(0.0);
        l.bus_accounted += if e_bus > 0.0 { e_bus } else { self.regeneration * e_bus };
        l.shaft.book_energy(impulse * w_mid, dt);
        l.drag.book_power(road.drag * v_mid, dt);
        l.rolling.book_power(road.rolling * v_mid, dt);
        l.grade.book_power(road.grade * v_mid, dt);
        l.friction.book_power(-friction * w_mid.abs(), dt);
        l.distance += 0.5 * (w0 + w1) * rt * dt;
        let e = if profile.is_some_and(|p| p.full_request) { 0.0 } else { v0 - v_ref };
        l.error_max = l.error_max.max(e.abs());
        l.error_sq_time += e * e * dt;
        l.time += dt;
        self.out.acceleration = (w1 - w0) * rt / dt;
        self.results.record(self.mission, since + dt, dt, w1 * rt, self.out.acceleration);
        self.now = t + dt;
        self.last_step = dt;
        Ok(())
    }

    pub fn update_outputs(&mut self) {
        let rt = self.driveline.radius_over_ratio();
        let reference = self.reference_at(self.now - self.start);
        let o = &mut self.out;
        o.speed = self.driveline.omega * rt;
        o.reference = reference;
        o.kinetic = self.driveline.kinetic_energy();
        let l = &self.ledger;
        let km = l.distance;
        o.wh_per_km_net = if km > 0.0 { l.bus_accounted / km } else { 0.0 };
        o.wh_per_km_drawn = if km > 0.0 { l.bus_drawn / km } else { 0.0 };
        o.wh_per_km_full = if km > 0.0 { l.bus.energy / km } else { 0.0 };
        o.error_rms = if l.time > 0.0 { (l.error_sq_time / l.time).sqrt() } else { 0.0 };
        let useful = l.drag.energy + l.rolling.energy + l.grade.energy + l.friction.energy + o.kinetic;
        o.efficiency = if l.bus.energy > 0.0 { (useful / l.bus.energy).clamp(0.0, 1.0) } else { 0.0 };
    }

    /// Where the motors' work on the shaft went: road load, brakes, and the kinetic energy.
    pub fn body_balance(&self) -> Balance {
        let mut b = Balance::default();
        self.road_terms(b.supplied("motors' shaft work", self.ledger.shaft.energy));
        b
    }

    /// `b` with the car's own terms: the kinetic energy it started and ended with, the road load
    /// and the friction brakes.
    pub fn road_terms(&self, b: &mut Balance) {
        let l = &self.ledger;
        b.supplied("kinetic at start", l.kinetic_start)
            .spent("drag", l.drag.energy)
            .spent("rolling", l.rolling.energy)
            .spent("grade", l.grade.energy)
            .spent("friction brakes", l.friction.energy)
            .spent("kinetic", self.out.kinetic);
    }
}

/// The pack's window shared between the two motors from what each asks this step (its settled
/// power at the torque the split gives it): when the asks fit, each may use what the other
/// leaves; when they do not, each gets the window in proportion to its ask, so that together
/// they stay within it. The pack keeps `regeneration` of what is returned, so the motors may
/// return the pack's limit over it. An unlimited bus gives unlimited windows.
pub fn share_window(pack: PowerWindow, regeneration: f64, asks: [f64; 2]) -> [PowerWindow; 2] {
    if pack == PowerWindow::UNLIMITED {
        return [PowerWindow::UNLIMITED; 2];
    }
    let unlimited = PowerWindow::UNLIMITED.min;
    let returned = if regeneration > 0.0 { (pack.min / regeneration).max(unlimited) } else { unlimited };
    let share = |limit: f64, parts: [f64; 2], k: usize| {
        let total = parts[0] + parts[1];
        if total.abs() > limit.abs() {
            limit * parts[k] / total
        } else {
            limit - (total - parts[k])
        }
    };
    let drawn = asks.map(|a| a.max(0.0));
    let given = asks.map(|a| a.min(0.0));
    [0, 1].map(|k| PowerWindow { max: share(pack.max, drawn, k), min: share(returned, given, k) })
}

fn electric_energy<M: Traction>(motors: &[M; 2]) -> f64 {
    motors.iter().filter(|m| m.present()).map(|m| m.electric_energy()).sum()
}

/// The car's variables, taken by both electric cars with `Var::children("", ...)`.
pub static CAR: LazyLock<Vec<Var<ElectricCar>>> = LazyLock::new(|| {
    type V = ElectricCar;
    let mut v = vec![
        enumeration!(V, "strategy", strategy)
            .parameter()
            .describe("Torque split between EM1 and EM2")
            .begins(groups::PARAMETERS),
        real!(V, "transmissionRatio", driveline.ratio)
            .parameter()
            .unit(&ONE)
            .range(0.5, 30.0)
            .describe("Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)"),
        real!(V, "vehicle.massWithoutMotors", base_mass)
            .parameter()
            .unit(&KILOGRAM)
            .range(100.0, 10000.0)
            .describe("Vehicle mass with three passengers, without the motors (thesis: 901 kg)"),
    ];
    v.extend(Var::all("vehicle", part!(V, driveline.car), &BODY));
    v.extend(vec![
        real!(V, "regeneration", regeneration)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe(
                "Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)",
            )
            .begins(groups::DRIVER),
        real!(V, "driver.Kp", driver.kp)
            .parameter()
            .unit(&AMPERE_SECOND_PER_METRE)
            .min(0.0)
            .describe("Driver PI proportional gain (thesis: 400 A s/m)"),
        real!(V, "driver.KI", driver.ki)
            .parameter()
            .unit(&AMPERE_PER_METRE)
            .min(0.0)
            .describe("Driver PI integral gain (thesis: 0.25 A/m)"),
    ]);
    v.extend(Var::group("", part!(V, reference), &REFERENCE, REFERENCE_PARAMETERS));
    v.extend(vec![
        real!(V, "internalStep", internal_step).parameter().unit(&SECOND).range(0.0, 0.1)
            .describe("Internal step of the vehicle, its driver and its motors; 0: chosen from the dynamics (see the documentation), else at least 1e-4 s"),
        enumeration!(V, "mission", mission).parameter()
            .describe("A mission of section 2.5 (it sets the slope and the reference), or none").begins(groups::MISSION_AND_INPUTS),
        real!(V, "grade", grade).input().display(&ONE, "%").range(-1.0, 1.0)
            .describe("Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %); ignored by the missions, which set their own"),
    ]);
    v.extend(Var::group("", part!(V, reference), &REFERENCE, REFERENCE_INPUT));
    v.extend(vec![
        real!(V, "ambientTemperature", ambient)
            .input()
            .display(&KELVIN, "degC")
            .range(173.15, 473.15)
            .describe("Ambient temperature of the motors"),
        real!(V, "speed", out.speed)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .describe("Vehicle speed")
            .begins(groups::OUTPUTS),
        real!(V, "referenceSpeed", out.reference)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .depends_on(&["speedReference"])
            .describe("Reference speed now"),
        real!(V, "distance", ledger.distance).output().unit(&METRE).describe("Distance travelled"),
        real!(V, "acceleration", out.acceleration)
            .output()
            .unit(&METRE_PER_SECOND2)
            .describe("Mean acceleration of the last internal step"),
        real!(V, "frictionBrakePower", ledger.friction.power)
            .output()
            .unit(&WATT)
            .describe("Power dissipated in the friction brakes"),
        real!(V, "busPower", ledger.bus.power)
            .output()
            .display(&WATT, "kW")
            .describe("Mean electric power at the DC bus over the last internal step, positive drawn"),
        real!(V, "energyBus", ledger.bus_accounted)
            .output()
            .display(&JOULE, "Wh")
            .describe("Energy from the bus, counting returned energy times 'regeneration'"),
        real!(V, "energyDrawn", ledger.bus_drawn)
            .output()
            .display(&JOULE, "Wh")
            .describe("Energy drawn from the bus, no regeneration (thesis case a)"),
        real!(V, "energyNet", ledger.bus.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Net bus energy with all returned energy stored (thesis case b)"),
        real!(V, "consumption", out.wh_per_km_net)
            .output()
            .display(&J_PER_M, "Wh/km")
            .describe("energyBus per distance"),
        real!(V, "consumptionNoRegeneration", out.wh_per_km_drawn)
            .output()
            .display(&J_PER_M, "Wh/km")
            .describe("energyDrawn per distance (thesis case a)"),
        real!(V, "consumptionFullRegeneration", out.wh_per_km_full)
            .output()
            .display(&J_PER_M, "Wh/km")
            .describe("energyNet per distance (thesis case b)"),
        real!(V, "energyFrictionBrakes", ledger.friction.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Energy dissipated in the friction brakes"),
        real!(V, "energyDrag", ledger.drag.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Work against aerodynamic drag"),
        real!(V, "energyRolling", ledger.rolling.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Work against rolling resistance"),
        real!(V, "energyGrade", ledger.grade.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Work against the grade (potential energy gained)"),
        real!(V, "kineticEnergy", out.kinetic)
            .output()
            .display(&JOULE, "Wh")
            .describe("Kinetic energy, translating and rotating, J_eq w^2 / 2"),
        real!(V, "powertrainEfficiency", out.efficiency)
            .output()
            .display(&ONE, "%")
            .describe("Road-load and brake work plus kinetic and potential energy gained, over energyNet"),
        real!(V, "traceErrorMax", ledger.error_max)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .describe("Largest |v - v_ref| so far"),
        real!(V, "traceErrorRms", out.error_rms)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .describe("Root mean square of v - v_ref so far"),
        real!(V, "mission.maxSpeed", results.max_speed)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .describe("Highest speed reached"),
        real!(V, "mission.steadySpeed", results.steady_speed)
            .output()
            .display(&METRE_PER_SECOND, "km/h")
            .describe("Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)"),
        real!(V, "mission.timeAtTarget", results.held)
            .output()
            .unit(&SECOND)
            .describe("Longest time held without a break within 1 km/h of the mission's target speed"),
        real!(V, "mission.time0to60", results.t60)
            .output()
            .unit(&SECOND)
            .describe("Time at which 60 km/h was first reached in the acceleration mission (0 before)"),
        real!(V, "energyShaft", ledger.shaft.energy)
            .output()
            .display(&JOULE, "Wh")
            .describe("Work of the motors on the shaft (at the mid-step speed of each internal step)")
            .begins(groups::SHAFT),
        real!(V, "internalStepInUse", step)
            .calculated_parameter()
            .unit(&SECOND)
            .describe(
                "The internal step in use: internalStep, or the one chosen from the dynamics when it is 0",
            )
            .begins(groups::STEP),
        real!(V, "mass", out.mass)
            .calculated_parameter()
            .unit(&KILOGRAM)
            .describe("Vehicle mass with its motors")
            .begins(groups::CALCULATED),
        real!(V, "equivalentInertia", driveline.j_eq)
            .calculated_parameter()
            .unit(&KG_M2)
            .describe("J_eq of equation 2.2.2 at the motor shaft"),
        enumeration_number!(V, "strategyNumber", strategy)
            .parameter()
            .describe("strategy as its item's number (1 em1First, 2 proportional), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both")
            .begins(groups::NUMBERS),
    ]);
    v
});

/// The groups of `CAR`, each begun by its first declaration there (`Var::begins`): the electric
/// FMUs take them whole (`Var::group`), in the order their value references need.
pub mod groups {
    /// The split, the ratio and the body: the declarations before the energy store's.
    pub const PARAMETERS: &str = "car parameters";
    /// The driver's and the reference's parameters.
    pub const DRIVER: &str = "driver parameters";
    pub const MISSION_AND_INPUTS: &str = "mission and inputs";
    pub const OUTPUTS: &str = "car outputs";
    pub const SHAFT: &str = "shaft work";
    pub const STEP: &str = "internal step in use";
    /// Calculated from the parameters.
    pub const CALCULATED: &str = "calculated";
    /// The enumeration parameters' Integer twins (the composite's; after its other variables).
    pub const NUMBERS: &str = "enumeration numbers";
}

#[cfg(test)]
mod tests {
    use super::*;

    const PACK: PowerWindow = PowerWindow { max: 30e3, min: -10e3 };

    #[test]
    fn asks_that_fit_leave_each_motor_what_the_other_does_not_use() {
        let [a, b] = share_window(PACK, 1.0, [12e3, 8e3]);
        assert_eq!((a.max, b.max), (22e3, 18e3));
        assert_eq!((a.min, b.min), (-10e3, -10e3));
        // one motor braking, one driving: each side shares its own limit
        let [a, b] = share_window(PACK, 1.0, [12e3, -4e3]);
        assert_eq!((a.max, b.max, a.min, b.min), (30e3, 18e3, -6e3, -10e3));
    }

    #[test]
    fn asks_beyond_the_window_share_it_in_proportion_and_sum_to_it() {
        let [a, b] = share_window(PACK, 1.0, [30e3, 10e3]);
        assert_eq!((a.max, b.max), (22.5e3, 7.5e3));
        assert_eq!(a.max + b.max, PACK.max);
        // returned power: the pack keeps 0.8 of it, so the motors may return 12.5 kW together
        let [a, b] = share_window(PACK, 0.8, [-15e3, -5e3]);
        assert_eq!((a.min, b.min), (-12.5e3 * 0.75, -12.5e3 * 0.25));
        // a motor that asks nothing of an exhausted side gets nothing of it
        let [a, b] = share_window(PACK, 1.0, [40e3, 0.0]);
        assert_eq!((a.max, b.max), (30e3, 0.0));
    }

    #[test]
    fn an_unlimited_bus_or_no_regeneration_gives_no_limit() {
        assert_eq!(share_window(PowerWindow::UNLIMITED, 1.0, [5e3, 1e3]), [PowerWindow::UNLIMITED; 2]);
        let [a, _] = share_window(PACK, 0.0, [-20e3, 0.0]);
        assert_eq!(a.min, PowerWindow::UNLIMITED.min);
    }
}
