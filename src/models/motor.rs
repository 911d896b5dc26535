//! The Motor FMU's model: the analytic PM motor (`pm_motor`) or its map-based variant
//! (`motor_map`), both with the one-node thermal model and the temperature controller.

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::physics::dc_source;
use crate::physics::motor_map::MotorMap;
use crate::physics::pm_motor::{
    self, derating, Armature, Energies, Held, MotorData, PiGains, TMK0175_050, TMK0175_100,
};
use crate::physics::thermal::Decay;
use crate::units::*;
use crate::variables::{Text, Var};
use crate::{enumeration, enumeration_number, fmi_enum, real, string};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::LazyLock;

fmi_enum! {
    /// Which motor the model is.
    pub enum MotorType: MOTOR_TYPE = "MotorType", "Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters" {
        Tmk0175_050 = 1, "TMK0175_050", "ETEL TMK0175-050 (15.9 kW, 80 N.m)";
        Tmk0175_100 = 2, "TMK0175_100", "ETEL TMK0175-100 (30.9 kW, 164 N.m)";
        Custom = 3, "custom", "the custom.* parameters";
    }
}

fmi_enum! {
    pub enum ModelType: MODEL_TYPE = "MotorModel", "Analytic mono-phase model or map-based model" {
        Analytic = 1, "analytic", "mono-phase equivalent with copper, iron and mechanical losses (thesis 2.3)";
        Map = 2, "map", "maximum torque curves and efficiency map (thesis 3.5)";
    }
}

fmi_enum! {
    pub enum ReferenceType: REFERENCE_TYPE = "ReferenceType", "What the controller follows" {
        Torque = 1, "torque", "torqueReference, shaft torque";
        Current = 2, "current", "currentReference, torque-producing current";
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MotorFmu {
    // parameters
    pub motor_type: MotorType,
    pub model_type: ModelType,
    pub reference_type: ReferenceType,
    pub custom: MotorData,
    pub bandwidth: f64,
    pub theta_max: f64,
    pub delta_theta: f64,
    pub theta0: f64,
    pub internal_step: f64,
    pub torque_file: Text,
    pub efficiency_file: Text,
    // inputs
    pub torque_ref: f64,
    pub current_ref: f64,
    pub omega: f64,
    pub v_dc: f64,
    pub ambient: f64,
    /// Resistance of the source behind v_dc (0: a stiff bus).
    pub r_source: f64,
    /// The electric power the source allows now: drawn at most `p_max`, returned at most
    /// `-p_min` (a battery-management system's limits); NO_POWER_LIMIT when none is given.
    pub p_max: f64,
    pub p_min: f64,
    // from the parameters, at initialization
    pub data: MotorData,
    pub gains: PiGains,
    pub map: Option<Arc<MotorMap>>,
    // states
    /// The voltage the inverter works with: v_dc, less the source's drop when it has a resistance.
    pub v_bus: f64,
    pub arm: Armature,
    pub theta: f64,
    /// The temperature the armature's resistance is taken at: the copper's, moved only once it
    /// has left a band of `COPPER_BAND` around it, so that the current loop's rates, and their
    /// exponentials (`rates`), stay the same from step to step.
    pub theta_copper: f64,
    /// How long the resistance has been held, s, and the copper's temperature when it was taken.
    pub copper_held: f64,
    pub copper_from: f64,
    #[serde(skip)]
    pub rates: pm_motor::Rates,
    #[serde(skip)]
    pub decay: Decay,
    pub total: Energies,
    pub derating_on: bool,
    /// Whether a step has been taken since initialization (until then the armature is at rest
    /// at the speed the motor is given: `at_rest`).
    pub stepped: bool,
    // outputs
    pub out: Outputs,
}

/// What the controllers give and allow now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    pub torque: f64,
    pub max_torque: f64,
    pub min_torque: f64,
    pub limit: f64,
    pub derate: f64,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub torque: f64,
    pub current: f64,
    pub torque_current: f64,
    pub voltage: f64,
    pub p_elec: f64,
    pub p_mech: f64,
    pub p_copper: f64,
    pub p_iron: f64,
    pub p_mech_loss: f64,
    pub p_loss: f64,
    pub efficiency: f64,
    pub current_limit: f64,
    pub derating: f64,
    pub max_torque: f64,
    pub min_torque: f64,
    pub e_magnetic: f64,
    pub peak_torque: f64,
}

impl Default for MotorFmu {
    fn default() -> Self {
        let mut m = MotorFmu {
            motor_type: MotorType::Tmk0175_100,
            model_type: ModelType::Analytic,
            reference_type: ReferenceType::Torque,
            custom: TMK0175_100,
            bandwidth: 100.0,
            theta_max: ZERO_CELSIUS + 130.0,
            delta_theta: 10.0,
            theta0: ZERO_CELSIUS + 20.0,
            internal_step: 1e-3,
            torque_file: "".into(),
            efficiency_file: "".into(),
            torque_ref: 0.0,
            current_ref: 0.0,
            omega: 0.0,
            v_dc: 850.0,
            ambient: ZERO_CELSIUS + 20.0,
            r_source: 0.0,
            p_max: NO_POWER_LIMIT,
            p_min: -NO_POWER_LIMIT,
            v_bus: 850.0,
            data: TMK0175_100,
            gains: PiGains { kp: 0.0, ki: 0.0 },
            map: None,
            arm: Armature::default(),
            theta: ZERO_CELSIUS + 20.0,
            theta_copper: ZERO_CELSIUS + 20.0,
            copper_held: 0.0,
            copper_from: ZERO_CELSIUS + 20.0,
            rates: pm_motor::Rates::default(),
            decay: Decay::default(),
            total: Energies::default(),
            derating_on: false,
            stepped: false,
            out: Outputs::default(),
        };
        m.data = m.selected();
        m.gains = PiGains::for_bandwidth(&m.data, m.bandwidth);
        m.theta = m.theta0;
        m.update_outputs();
        m
    }
}

fn check_motor(d: &MotorData) -> Result<(), String> {
    let positive = [
        ("Km", d.k_m),
        ("Ra0", d.r_a0),
        ("La", d.l_a),
        ("Rf", d.r_f),
        ("Lf", d.l_f),
        ("iPeak", d.i_peak),
        ("J", d.j),
        ("omegaMax", d.omega_max),
    ];
    for (n, v) in positive {
        if !(v > 0.0) {
            return Err(format!("custom.{n} = {v} must be positive"));
        }
    }
    if d.t0 < 0.0 || d.t2 < 0.0 || d.mass < 0.0 {
        return Err("custom.T0, custom.T2 and custom.mass must not be negative".into());
    }
    d.thermal.check()
}

/// The power limit an unconnected maxElectricPower input holds, 1 GW: none for any motor here.
/// How far the copper's temperature moves before its resistance is taken anew, K: with the
/// copper's 0.392 %/K, a relative error in the armature resistance of at most 1e-4, so in the
/// copper losses (most of a loss that is itself a few per cent of the motor's energy) and in the
/// loop's rates; across it the motor's energy moves well below 1e-5.
pub const COPPER_BAND: f64 = 0.025;
/// ... and at least this often, s, so that a motor that settles takes its resistance at the
/// temperature it settled at (its steady state is then the one of the resistance it has).
pub const COPPER_HOLD: f64 = 1.0;

pub const NO_POWER_LIMIT: f64 = 1e9;

/// The armature current below which a motor at rest with nothing asked counts as standing, A.
/// Its current loop decays towards zero by a factor of about 1e-4 each 0.1 s but reaches it only
/// by underflow, seven seconds into a stop; at a nanoampere the current's copper loss and its
/// field's energy are below 1e-18 W and 1e-20 J, so a standing step sets the loop to its rest
/// and books nothing but the cooling (`MotorFmu::standing`).
pub const REST_CURRENT: f64 = 1e-9;

impl MotorFmu {
    /// The start: a running motor at zero current, its integrator holding the back-EMF of the
    /// speed it is given at the start time, whether the importer gives that speed in
    /// initialization mode or only before the first step (fmucontainer, and many masters that
    /// set inputs after initialization): both start alike.
    fn at_rest(&mut self) {
        if self.gains.ki > 0.0 {
            self.arm = Armature { i1: 0.0, z: self.data.k_m * self.omega / self.gains.ki };
        }
    }
    /// The temperature the step takes the armature's resistance at (`theta_copper`): held while
    /// the copper stays within `COPPER_BAND` of it, for at most `COPPER_HOLD`; taken anew at a
    /// step's start, so that the limits reported after a step are the ones it ran with.
    fn hold_copper(&mut self, h: f64) {
        // (the hold's end to a millionth: a host's steps that add up to it in floating point
        // may fall an ulp short)
        if (self.theta - self.theta_copper).abs() > COPPER_BAND
            || self.copper_held >= COPPER_HOLD * (1.0 - 1e-6)
        {
            // Half the last hold's rise ahead (within a band): over the next hold the resistance
            // is then as often above the copper's as below it, not always behind.
            let rise = (self.theta - self.copper_from).clamp(-COPPER_BAND, COPPER_BAND);
            self.copper_from = self.theta;
            self.theta_copper = self.theta + 0.5 * rise;
            self.copper_held = 0.0;
        }
        self.copper_held += h;
    }

    fn selected(&self) -> MotorData {
        match self.motor_type {
            MotorType::Tmk0175_050 => TMK0175_050,
            MotorType::Tmk0175_100 => TMK0175_100,
            MotorType::Custom => self.custom,
        }
    }

    fn preset_name(&self) -> &'static str {
        match self.motor_type {
            MotorType::Tmk0175_050 => "TMK0175-050",
            _ => "TMK0175-100",
        }
    }

    fn current_limit(&self) -> (f64, f64) {
        let d = derating(self.theta, self.theta_max, self.delta_theta);
        (self.data.i_peak * d, d)
    }

    /// The reference of the torque-producing current, limited by the temperature controller.
    fn current_reference(&self, limit: f64) -> f64 {
        let raw = match self.reference_type {
            ReferenceType::Current => self.current_ref,
            ReferenceType::Torque => (self.torque_ref + self.data.loss_torque(self.omega)) / self.data.k_m,
        };
        let raw = raw.clamp(-limit, limit);
        if !self.power_limited() {
            return raw;
        }
        let (hi, lo) = self.data.power_range(self.omega, self.theta_copper, self.p_max, self.p_min);
        raw.clamp(lo, hi)
    }

    /// The reference held so that the step's electric energy stays within the window: the
    /// steady bound, with the energy the armature's inductance takes or gives as the current
    /// moves from i1 to its new value over h, L (i^2 - i1^2) / 2: that is the steady bound for a
    /// resistance R + L / 2h and a power P + L i1^2 / 2h, so the same closed form holds.
    fn within_power_over(&self, i_ref: f64, h: f64) -> f64 {
        if !self.power_limited() {
            return i_ref;
        }
        let d = &self.data;
        let (i1, stored) = (self.arm.i1, d.l_a / (2.0 * h));
        // a step so short that the current cannot move in it: the steady bound (already on i_ref)
        if !(stored < 1e12) {
            return i_ref;
        }
        let offset = stored * i1 * i1;
        let r = d.r_a(self.theta_copper) + stored;
        let (hi, lo) = pm_motor::power_current_piece(
            r,
            d.k_m * self.omega,
            self.p_max + offset,
            self.p_min + offset,
            i1,
        );
        let i2 = d.iron_current(self.omega);
        i_ref.clamp(lo - i2, hi - i2)
    }

    /// One exact step of the current loop whose electric energy stays within the window: the
    /// reference's closed-form bound is steady, and the loop's current lags a back-EMF that
    /// moves from step to step (the PI's ramp error, Km (dw/dt) / Ki) and the energy its
    /// inductance gives back as the current falls; a step that still leaves the window is taken
    /// again with a reference between this one and the present current's that meets its edge.
    fn advance_within_window(&mut self, held: Held, h: f64) -> Energies {
        let (limited, top, bottom) = (self.power_limited(), self.p_max * h, self.p_min * h);
        // the reference that holds the present current
        let hold = self.arm.i1 - self.data.iron_current(self.omega);
        // (the closure borrows the rates' table in place: copied out and back, it cost a copy of
        // 14 numbers each way a step)
        let (data, gains, arm0, rates) = (&self.data, self.gains, self.arm, &mut self.rates);
        let mut run = |i_ref: f64| {
            let mut arm = arm0;
            let e = data.advance_cached(gains, Held { i_ref, ..held }, &mut arm, h, rates);
            (e, arm)
        };
        let (mut e, mut arm) = run(held.i_ref);
        let goal = if !limited {
            None
        } else if e.electric > top {
            Some(top)
        } else if e.electric < bottom {
            Some(bottom)
        } else {
            None
        };
        if let Some(goal) = goal {
            // Holding the present current keeps the step at its steady power, inside the window
            // when the last step was: the edge lies between that reference and this one (the
            // energy need not be monotonic between them, the inductance's share falling as the
            // copper's rises, but it is continuous): bisection, to 1e-3 of the edge.
            let inside = |e: &Energies| e.electric <= top && e.electric >= bottom;
            let (held_e, held_arm) = run(hold);
            if inside(&held_e) {
                let (mut good, mut bad) = (hold, held.i_ref);
                (e, arm) = (held_e, held_arm);
                for _ in 0..24 {
                    let mid = 0.5 * (good + bad);
                    let (m, m_arm) = run(mid);
                    if inside(&m) {
                        (good, e, arm) = (mid, m, m_arm);
                        if (m.electric - goal).abs() <= 1e-3 * goal.abs() {
                            break;
                        }
                    } else {
                        bad = mid;
                    }
                }
            }
        }
        self.arm = arm;
        e
    }

    /// The driving torque its current limit allows at the speed of now, before the voltage's
    /// reach and the source's window: what it is asked for as a starter.
    pub fn starter_torque(&self) -> f64 {
        self.data.k_m * self.current_limit().0 - self.data.loss_torque(self.omega)
    }

    /// Whether the source has said what it allows.
    #[inline]
    fn power_limited(&self) -> bool {
        self.p_max < NO_POWER_LIMIT || self.p_min > -NO_POWER_LIMIT
    }

    /// The analytic model's range of the torque-producing current at speed w and bus voltage
    /// v_dc: the current limit, the voltage's reach and the power window. (driving, braking)
    fn window(&self, w: f64, v_dc: f64, limit: f64) -> (f64, f64) {
        let (hi, lo) = self.data.current_range(w, self.theta_copper, v_dc, limit);
        if !self.power_limited() {
            return (hi, lo);
        }
        let (p_hi, p_lo) = self.data.power_range(w, self.theta_copper, self.p_max, self.p_min);
        (hi.min(p_hi), lo.max(p_lo))
    }

    /// The map model's torque range at speed w within the power window: where the
    /// map's electric power, T w + losses(T, w), meets its bounds (increasing in |T|: bisection).
    fn map_range(&self, map: &MotorMap, w: f64, derate: f64) -> (f64, f64) {
        let (hi, lo) = map.limits(w);
        let (hi, lo) = (hi * derate, lo * derate);
        if !self.power_limited() {
            return (hi, lo);
        }
        let power = |t: f64| t * w + map.losses(t, w);
        let meet = |end: f64, p: f64| {
            let (mut a, mut b) = (0.0, end);
            for _ in 0..50 {
                let mid = 0.5 * (a + b);
                if (power(mid) - p) * (power(end) - p) > 0.0 {
                    b = mid
                } else {
                    a = mid
                }
            }
            a
        };
        let hi = if power(hi) > self.p_max { meet(hi, self.p_max) } else { hi };
        let lo = if power(lo) < self.p_min { meet(lo, self.p_min) } else { lo };
        (hi, lo)
    }

    /// At rest, asked for nothing, its current loop within a nanoampere's command of its rest
    /// (`REST_CURRENT`; the integral's share of the inverter voltage no more than the
    /// proportional part's at that current): the exact step would leave the loop there and book
    /// energies of 1e-18 J. A standing car's motors spend most of a stop so; the loop's step,
    /// most of a motor's cost, is then not run. (The map model books its map's losses at rest.)
    pub fn standing(&self) -> bool {
        self.idle()
            && self.arm.i1.abs() <= REST_CURRENT
            && (self.gains.ki * self.arm.z).abs() <= self.gains.kp * REST_CURRENT
            && self.map.is_none()
    }

    /// At rest and asked for nothing (its loop perhaps still settling).
    fn idle(&self) -> bool {
        let asked = match self.reference_type {
            ReferenceType::Current => self.current_ref,
            ReferenceType::Torque => self.torque_ref,
        };
        self.omega == 0.0 && asked == 0.0
    }

    fn held(&self, limit: f64) -> Held {
        Held {
            omega: self.omega,
            v_dc: self.v_bus,
            i_ref: self.current_reference(limit),
            theta: self.theta_copper,
        }
    }

    /// The map variant's torque now: the reference within the derated curves.
    fn map_torque(&self, map: &MotorMap, derate: f64) -> f64 {
        let wanted = match self.reference_type {
            ReferenceType::Current => self.data.k_m * self.current_ref,
            ReferenceType::Torque => self.torque_ref,
        };
        let (hi, lo) = self.map_range(map, self.omega, derate);
        wanted.clamp(lo, hi)
    }

    /// The electric power the motor settles to at shaft-torque reference `torque`, speed `omega`
    /// and DC-bus voltage `v_dc`, with its temperature and current limit of now: the steady point
    /// of its current loop, where the armature takes v = Ra(theta) i1 + Km w and the inverter gives
    /// v i1. A car whose pack sags with the current balances the pack against this (the bus
    /// voltage is then a function of what the motors draw, and the motors' draw of the voltage).
    pub fn settled_power(&self, torque: f64, omega: f64, v_dc: f64) -> f64 {
        let d = &self.data;
        if let Some(map) = &self.map {
            // the map model has no voltage: its power is the map's at the torque it gives
            let (hi, lo) = self.map_range(map, omega, self.current_limit().1);
            let t = torque.clamp(lo, hi);
            return t * omega + map.losses(t, omega);
        }
        let (limit, _) = self.current_limit();
        let wanted = (torque + d.loss_torque(omega)) / d.k_m;
        let (hi, lo) = self.window(omega, v_dc, limit);
        // above the bus voltage's reach both bounds cross: the inverter then gives what it can
        let i_t = if hi >= lo { wanted.clamp(lo, hi) } else { 0.5 * (hi + lo) };
        let i1 = i_t + d.iron_current(omega);
        (d.r_a(self.theta_copper) * i1 + d.k_m * omega) * i1
    }

    /// The inverter's voltage for the inputs of now: dcVoltage, or, behind a source resistance,
    /// the terminal voltage at which the source gives what the motor then draws (its settled
    /// power; the exact step then runs at it). Without it a motor at its voltage limit, whose
    /// draw follows the voltage, and a sagging source exchanged from step to step chatter.
    fn settle_bus(&mut self) {
        self.v_bus = if self.r_source > 0.0 && self.v_dc > 0.0 {
            let torque = match self.reference_type {
                ReferenceType::Torque => self.torque_ref,
                ReferenceType::Current => {
                    self.data.k_m * self.current_ref - self.data.loss_torque(self.omega)
                }
            };
            // beyond the source's best power it sits at its maximum-power point
            dc_source::balance(self.v_dc, self.r_source, |v| self.settled_power(torque, self.omega, v))
                .unwrap_or(0.5 * self.v_dc)
        } else {
            self.v_dc
        };
    }

    /// The shaft torque now and what the controllers allow: what a driveline needs every
    /// internal step (the other outputs wait for `update_outputs`).
    pub fn drive(&self) -> Drive {
        let (limit, derate) = self.current_limit();
        let d = &self.data;
        if let Some(map) = &self.map {
            let (hi, lo) = self.map_range(map, self.omega, derate);
            let torque = self.map_torque(map, derate);
            return Drive { torque, max_torque: hi, min_torque: lo, limit, derate };
        }
        let t_loss = d.loss_torque(self.omega);
        let (hi, lo) = self.window(self.omega, self.v_bus, limit);
        Drive {
            torque: d.k_m * (self.arm.i1 - d.iron_current(self.omega)) - t_loss,
            max_torque: d.k_m * hi - t_loss,
            min_torque: d.k_m * lo - t_loss,
            limit,
            derate,
        }
    }

    /// `drive()` into the outputs it feeds.
    pub fn update_drive(&mut self) {
        let drive = self.drive();
        self.out.torque = drive.torque;
        self.out.max_torque = drive.max_torque;
        self.out.min_torque = drive.min_torque;
    }

    fn load_map(&self, env: &dyn Env) -> Result<MotorMap, String> {
        let resource = |kind: &str| -> Result<PathBuf, String> {
            if self.motor_type == MotorType::Custom {
                return Err(format!(
                    "the map-based model of a custom motor needs map.{kind}File: there is no default map for it"
                ));
            }
            let dir = env.resource_dir().ok_or(
                "the map-based model reads its default maps from the FMU's resources, but no fmuResourceLocation was given",
            )?;
            Ok(dir.join(format!("{}_{}.csv", self.preset_name(), kind)))
        };
        let torque =
            if self.torque_file.is_empty() { resource("torque")? } else { PathBuf::from(&*self.torque_file) };
        let eff = if self.efficiency_file.is_empty() {
            resource("efficiency")?
        } else {
            PathBuf::from(&*self.efficiency_file)
        };
        MotorMap::from_csv(&*env.table(&torque)?, &*env.table(&eff)?)
    }
}

/// The custom motor's data (`custom.*`): the group a car passes on to each of its motor places.
pub const CUSTOM: &str = "custom";
/// What follows it: the controller, the run's settings, the inputs and the outputs.
const CONTROL: &str = "control";

static VARS: LazyLock<Vec<Var<MotorFmu>>> = LazyLock::new(|| {
    type M = MotorFmu;
    const INPUTS: &[&str] = &[
        "torqueReference",
        "currentReference",
        "speed",
        "dcVoltage",
        "dcResistance",
        "maxElectricPower",
        "minElectricPower",
    ];
    vec![
        enumeration!(M, "motorType", motor_type).parameter()
            .describe("Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters"),
        enumeration!(M, "modelType", model_type).parameter()
            .describe("Analytic model (thesis 2.3) or map-based model (thesis 3.5)"),
        enumeration!(M, "referenceType", reference_type).parameter()
            .describe("Follow torqueReference (shaft torque) or currentReference (torque-producing current)"),
        real!(M, "custom.Km", custom.k_m).parameter().unit(&N_M_PER_A).min(0.0).begins(CUSTOM)
            .describe("Torque and back-EMF constant of the mono-phase equivalent (custom motor)"),
        real!(M, "custom.Ra0", custom.r_a0).parameter().unit(&OHM).min(0.0)
            .describe("Armature resistance at 20 degC (custom motor)"),
        real!(M, "custom.La", custom.l_a).parameter().display(&HENRY, "mH").min(0.0)
            .describe("Armature inductance (custom motor)"),
        real!(M, "custom.Rf", custom.r_f).parameter().unit(&OHM).min(0.0)
            .describe("Iron-loss equivalent resistance (custom motor)"),
        real!(M, "custom.Lf", custom.l_f).parameter().display(&HENRY, "uH").min(0.0)
            .describe("Iron-loss equivalent inductance (custom motor); its branch is quasi-static"),
        real!(M, "custom.T0", custom.t0).parameter().unit(&NEWTON_METRE).min(0.0)
            .describe("Dry-friction torque (custom motor)"),
        real!(M, "custom.T2", custom.t2).parameter().unit(&N_M_S2).min(0.0)
            .describe("Windage coefficient: loss torque T0 + T2 w^2 (custom motor)"),
        real!(M, "custom.Rth", custom.thermal.r_th).parameter().unit(&KELVIN_PER_WATT).min(0.0)
            .describe("Thermal resistance to the ambient (custom motor)"),
        real!(M, "custom.tauTh", custom.thermal.tau).parameter().unit(&SECOND).min(0.0)
            .describe("Thermal time constant (custom motor)"),
        real!(M, "custom.iPeak", custom.i_peak).parameter().unit(&AMPERE).min(0.0)
            .describe("Peak current of the mono-phase equivalent (custom motor)"),
        real!(M, "custom.J", custom.j).parameter().unit(&KG_M2).min(0.0)
            .describe("Rotor inertia (custom motor)"),
        real!(M, "custom.mass", custom.mass).parameter().unit(&KILOGRAM).min(0.0)
            .describe("Mass (custom motor)"),
        real!(M, "custom.omegaMax", custom.omega_max).parameter().display(&RAD_PER_SECOND, "rpm").min(0.0)
            .describe("Maximum speed (custom motor)"),
        real!(M, "control.bandwidth", bandwidth).begins(CONTROL).parameter().unit(&HERTZ).range(0.1, 10000.0)
            .describe("Bandwidth of the current loop: Kp = La 2 pi f, Ki = Kp Ra0 / La"),
        real!(M, "control.thetaMax", theta_max).parameter().display(&KELVIN, "degC").range(273.15, 573.15)
            .describe("Temperature above which the current limit is zero (thesis: 130 degC)"),
        real!(M, "control.deltaTheta", delta_theta).parameter().unit(&KELVIN).range(0.01, 200.0)
            .describe("Width of the linear derating band below thetaMax"),
        real!(M, "theta0", theta0).parameter().display(&KELVIN, "degC").range(173.15, 573.15)
            .describe("Initial motor temperature"),
        real!(M, "internalStep", internal_step).parameter().unit(&SECOND).range(1e-6, 0.1)
            .describe("Longest internal step of the analytic model (its solution is exact within a regime)"),
        string!(M, "map.torqueFile", torque_file).parameter()
            .describe("CSV of the maximum torque curves for the map-based model; empty: the preset's file in resources/"),
        string!(M, "map.efficiencyFile", efficiency_file).parameter()
            .describe("CSV of the efficiency map for the map-based model; empty: the preset's file in resources/"),
        real!(M, "torqueReference", torque_ref).input().unit(&NEWTON_METRE).range(-10000.0, 10000.0)
            .describe("Shaft torque requested (referenceType = torque), positive driving forward"),
        real!(M, "currentReference", current_ref).input().unit(&AMPERE).range(-10000.0, 10000.0)
            .describe("Torque-producing current requested (referenceType = current)"),
        real!(M, "speed", omega).input().display(&RAD_PER_SECOND, "rpm").range(-2000.0, 2000.0)
            .describe("Shaft speed, from the driveline"),
        real!(M, "dcVoltage", v_dc).input().unit(&VOLT).range(0.0, 10000.0)
            .describe("DC-bus voltage that limits the inverter output (mono-phase equivalent)"),
        real!(M, "ambientTemperature", ambient).input().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Ambient temperature"),
        real!(M, "torque", out.torque).output().unit(&NEWTON_METRE).depends_on(INPUTS)
            .describe("Shaft torque, positive driving forward"),
        real!(M, "current", out.current).output().unit(&AMPERE).depends_on(INPUTS)
            .describe("Armature current i1 (map model: torque / Km)"),
        real!(M, "torqueCurrent", out.torque_current).output().unit(&AMPERE).depends_on(INPUTS)
            .describe("Torque-producing current i3 = i1 - i2"),
        real!(M, "voltage", out.voltage).output().unit(&VOLT).depends_on(INPUTS)
            .describe("Inverter output voltage of the mono-phase equivalent (map model: 0, not modelled)"),
        real!(M, "electricPower", out.p_elec).output().display(&WATT, "kW").depends_on(INPUTS)
            .describe("Electric power drawn, positive when motoring"),
        real!(M, "mechanicalPower", out.p_mech).output().display(&WATT, "kW").depends_on(INPUTS)
            .describe("Mechanical power at the shaft, torque * speed"),
        real!(M, "copperLoss", out.p_copper).output().unit(&WATT).depends_on(INPUTS)
            .describe("Copper loss Ra i1^2 (map model: 0, see lossPower)"),
        real!(M, "ironLoss", out.p_iron).output().unit(&WATT).depends_on(INPUTS)
            .describe("Iron loss Rf i2^2 (map model: 0, see lossPower)"),
        real!(M, "mechanicalLoss", out.p_mech_loss).output().unit(&WATT).depends_on(INPUTS)
            .describe("Friction and windage loss w (T0 + T2 w^2) (map model: 0, see lossPower)"),
        real!(M, "lossPower", out.p_loss).output().unit(&WATT).depends_on(INPUTS)
            .describe("All losses, the power heating the thermal node"),
        real!(M, "temperature", theta).output().display(&KELVIN, "degC")
            .describe("Motor temperature (thermal node, equation 2.3.9)"),
        real!(M, "efficiency", out.efficiency).output().display(&ONE, "%").depends_on(INPUTS)
            .describe("Mechanical / electric power motoring, electric / mechanical braking, 0 otherwise"),
        real!(M, "currentLimit", out.current_limit).output().unit(&AMPERE)
            .describe("Current limit in force: iPeak times the derating factor"),
        real!(M, "derating", out.derating).output().display(&ONE, "%")
            .describe("Temperature controller factor: 1 below thetaMax - deltaTheta, 0 above thetaMax"),
        real!(M, "maxTorque", out.max_torque).output().unit(&NEWTON_METRE).depends_on(INPUTS)
            .describe("Largest driving torque available now, at this speed, temperature and DC voltage"),
        real!(M, "minTorque", out.min_torque).output().unit(&NEWTON_METRE).depends_on(INPUTS)
            .describe("Largest braking torque available now (negative)"),
        real!(M, "energyElectric", total.electric).output().display(&JOULE, "Wh")
            .describe("Integral of the electric power"),
        real!(M, "energyMechanical", total.mechanical).output().display(&JOULE, "Wh")
            .describe("Integral of the mechanical power"),
        real!(M, "energyCopper", total.copper).output().display(&JOULE, "Wh")
            .describe("Integral of the copper loss"),
        real!(M, "energyIron", total.iron).output().display(&JOULE, "Wh")
            .describe("Integral of the iron loss"),
        real!(M, "energyMechanicalLoss", total.mech_loss).output().display(&JOULE, "Wh")
            .describe("Integral of friction and windage (map model: all losses are in energyCopper)"),
        real!(M, "energyMagnetic", out.e_magnetic).output().unit(&JOULE)
            .describe("Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance"),
        real!(M, "Km", data.k_m).calculated_parameter().unit(&N_M_PER_A)
            .describe("Torque constant in use"),
        real!(M, "iPeak", data.i_peak).calculated_parameter().unit(&AMPERE)
            .describe("Peak current in use"),
        real!(M, "peakTorque", out.peak_torque).calculated_parameter().unit(&NEWTON_METRE)
            .describe("Km * iPeak: the torque at the peak current, before losses"),
        real!(M, "J", data.j).calculated_parameter().unit(&KG_M2)
            .describe("Rotor inertia in use, for the driveline"),
        real!(M, "mass", data.mass).calculated_parameter().unit(&KILOGRAM)
            .describe("Motor mass in use, for the vehicle"),
        real!(M, "dcResistance", r_source).input().unit(&OHM).range(0.0, 1000.0)
            .describe("Resistance of the DC source behind dcVoltage, mono-phase equivalent: 0 for a stiff bus; above 0 dcVoltage is the source's open-circuit voltage and the inverter works at the voltage where the source gives what the motor draws"),
        real!(M, "busVoltage", v_bus).output().unit(&VOLT).depends_on(INPUTS)
            .describe("Voltage the inverter works with: dcVoltage less the source's drop (dcVoltage for a stiff bus)"),
        real!(M, "maxElectricPower", p_max).input().display(&WATT, "kW").range(0.0, NO_POWER_LIMIT)
            .describe("Electric power the source allows the motor to draw now (a pack's maxPower); the current is held where the steady power meets it. 1 GW: no limit"),
        real!(M, "minElectricPower", p_min).input().display(&WATT, "kW").range(-NO_POWER_LIMIT, 0.0)
            .describe("Electric power the source allows the motor to return now, negative (a pack's minPower). -1 GW: no limit"),
        enumeration_number!(M, "motorTypeNumber", motor_type).parameter()
            .describe("motorType as its item's number (1 TMK0175_050, 2 TMK0175_100, 3 custom), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both"),
    ]
});

impl Model for MotorFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Motor",
        identifier: "Motor",
        description: "Permanent-magnet motor: analytic mono-phase model with copper, iron and mechanical losses, thermal node, current PI and temperature derating, or a map-based variant",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 600.0,
        default_step: 0.01,
        log_categories: &[],
        documentation: include_str!("motor.html"),
        resources: &[
            ("TMK0175-050_torque.csv", "data/motors/TMK0175-050_torque.csv"),
            ("TMK0175-050_efficiency.csv", "data/motors/TMK0175-050_efficiency.csv"),
            ("TMK0175-100_torque.csv", "data/motors/TMK0175-100_torque.csv"),
            ("TMK0175-100_efficiency.csv", "data/motors/TMK0175-100_efficiency.csv"),
        ],
    };

    /// Torque steps both ways over a speed ramp that runs into the voltage limit (with a dip of
    /// the DC bus), long enough at peak current for the temperature controller to derate.
    const CASES: &'static [Case] = &[Case {
        name: "steps-ramp-derating",
        description: "Motor (TMK0175-100, analytic): torque steps of both signs, a speed ramp to 400 rad/s into the voltage limit, a DC-bus dip, and peak current until the temperature controller derates",
        start: 0.0,
        stop: 200.0,
        step: 0.1,
        parameters: &[],
        inputs: &[
            Signal {
                name: "torqueReference",
                shape: Steps,
                points: &[(0.0, 0.0), (2.0, 150.0), (20.0, -80.0), (30.0, 164.0), (120.0, 40.0), (150.0, -120.0), (170.0, 0.0)],
            },
            // Up to 400 rad/s, where the back-EMF (808 V) leaves the 850 V bus little for R i: the
            // voltage limit, never the uncontrolled rectifier of a back-EMF above the bus.
            Signal { name: "speed", shape: Ramps, points: &[(0.0, 0.0), (60.0, 300.0), (100.0, 400.0), (140.0, 400.0), (200.0, 100.0)] },
            Signal { name: "dcVoltage", shape: Steps, points: &[(0.0, 850.0), (110.0, 825.0), (130.0, 850.0)] },
        ],
        outputs: &[
            "torque", "current", "voltage", "electricPower", "lossPower", "temperature", "derating", "maxTorque",
            "energyElectric", "energyCopper",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        self.data = self.selected();
        if self.motor_type == MotorType::Custom {
            check_motor(&self.data)?;
        }
        self.gains = PiGains::for_bandwidth(&self.data, self.bandwidth);
        self.map = if self.model_type == ModelType::Map { Some(Arc::new(self.load_map(env)?)) } else { None };
        self.theta = self.theta0;
        self.theta_copper = self.theta0;
        self.copper_held = 0.0;
        self.copper_from = self.theta0;
        self.total = Energies::default();
        self.at_rest();
        self.stepped = false;
        self.derating_on = false;
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        if !self.stepped {
            self.at_rest();
        }
        self.settle_bus();
        let drive = self.drive();
        let d = &self.data;
        let mut o = Outputs {
            torque: drive.torque,
            max_torque: drive.max_torque,
            min_torque: drive.min_torque,
            current_limit: drive.limit,
            derating: drive.derate,
            peak_torque: d.k_m * d.i_peak,
            ..Outputs::default()
        };
        if let Some(map) = &self.map {
            o.current = o.torque / d.k_m;
            o.torque_current = o.current;
            o.p_mech = o.torque * self.omega;
            o.p_loss = map.losses(o.torque, self.omega);
            o.p_elec = o.p_mech + o.p_loss;
        } else {
            let held = self.held(drive.limit);
            let i1 = self.arm.i1;
            let i2 = d.iron_current(self.omega);
            o.current = i1;
            o.torque_current = i1 - i2;
            o.voltage = d.inverter_voltage(self.gains, held, &self.arm);
            o.p_elec = o.voltage * i1;
            o.p_mech = o.torque * self.omega;
            o.p_copper = d.r_a(self.theta_copper) * i1 * i1;
            o.p_iron = d.r_f * i2 * i2;
            o.p_mech_loss = self.omega * d.loss_torque(self.omega);
            o.p_loss = o.p_copper + o.p_iron + o.p_mech_loss;
            o.e_magnetic = 0.5 * d.l_a * i1 * i1;
        }
        o.efficiency = pm_motor::efficiency(o.p_elec, o.p_mech);
        self.out = o;
    }

    fn max_internal_step(&self) -> f64 {
        // The map model has no fast dynamics: with held inputs its step is exact at any length.
        if self.map.is_some() {
            f64::INFINITY
        } else {
            self.internal_step
        }
    }

    fn step(&mut self, _t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        if !self.stepped {
            self.at_rest();
            self.stepped = true;
        }
        self.hold_copper(h);
        self.settle_bus();
        let (limit, derate) = self.current_limit();
        let on = derate < 1.0;
        if on != self.derating_on {
            self.derating_on = on;
            env.event(&if on {
                format!("temperature {:.2} degC: the current limit is derated", self.theta - ZERO_CELSIUS)
            } else {
                format!("temperature {:.2} degC: full current available again", self.theta - ZERO_CELSIUS)
            });
        }
        let idle = self.idle();
        let e = if self.standing() {
            self.arm = Armature::default();
            Energies::default()
        } else if let Some(map) = &self.map {
            let torque = self.map_torque(map, derate);
            let p_mech = torque * self.omega;
            let p_loss = map.losses(torque, self.omega);
            Energies {
                electric: (p_mech + p_loss) * h,
                copper: p_loss * h,
                iron: 0.0,
                mech_loss: 0.0,
                mechanical: p_mech * h,
                impulse: torque * h,
            }
        } else {
            let mut held = self.held(limit);
            held.i_ref = self.within_power_over(held.i_ref, h);
            self.advance_within_window(held, h)
        };
        self.theta =
            self.data.thermal.step_cached(&mut self.decay, self.theta, self.ambient, e.losses() / h, h);
        if idle {
            // At rest and asked for nothing the loop only decays towards the same rest, whatever
            // the resistance; the next step takes the copper's resistance anew at its temperature
            // then (no rise ahead), so a stop hands the launch the same resistance however a
            // host's steps cut it.
            self.copper_from = self.theta;
            self.copper_held = COPPER_HOLD;
        }
        self.total.add(&e);
        Ok(())
    }
}

// These tests gather the FMU's resources (or characterize a motor) with the build tools.
#[cfg(all(test, feature = "tools"))]
mod tests {
    use super::*;
    use crate::model::Silent;
    use crate::test_support::repository_root;
    use crate::tools::characterize;

    const C: f64 = ZERO_CELSIUS;

    fn motor(f: impl FnOnce(&mut MotorFmu)) -> MotorFmu {
        crate::model::initialized(&Silent, f).unwrap()
    }

    fn run(m: &mut MotorFmu, from: f64, to: f64, h: f64, mut inputs: impl FnMut(&mut MotorFmu, f64)) {
        let n = ((to - from) / h).round() as usize;
        for k in 0..n {
            let t = from + k as f64 * h;
            inputs(m, t);
            m.step(t, h, &Silent).unwrap();
        }
        m.update_outputs();
    }

    /// A braking motor asked for more than the pack takes settles at the window's edge at any
    /// internal step: with a short step the inductance's share splits the allowed braking currents
    /// in two pieces, and a bound taken from the piece that holds zero left the motor short of
    /// its torque the shorter the step (at 0.25 ms it returned 3.5 kW of the 6.2 kW allowed).
    #[test]
    fn at_the_packs_edge_a_braking_motor_returns_what_it_allows_at_any_step() {
        for h in [1e-3, 2.5e-4, 1e-4] {
            let mut m = motor(|m| {
                m.motor_type = MotorType::Tmk0175_050;
                m.internal_step = h;
                m.omega = 132.6;
            });
            m.p_min = -6167.0;
            m.p_max = 14831.0;
            m.torque_ref = -67.0;
            run(&mut m, 0.0, 0.2, h, |_, _| {});
            let p = m.out.p_elec;
            assert!(
                (p - m.p_min).abs() < 1e-3 * -m.p_min,
                "h = {h}: {p} W against the window's {} W",
                m.p_min
            );
        }
    }

    /// The speed given after initialization, before the first step (fmucontainer does so), starts
    /// the motor as the same speed given in initialization mode: the same bits over 20 ms, a
    /// spinning motor at its no-load draw. Settled at rest and then spun, it would brake with
    /// 30 N m and return 2 kW in the first step (the TMK0175-050 at 667 rpm and 854 V).
    #[test]
    fn a_speed_given_after_initialization_starts_the_motor_as_in_it() {
        let spin = |m: &mut MotorFmu| {
            (m.motor_type, m.internal_step) = (MotorType::Tmk0175_050, 0.005);
            (m.omega, m.v_dc, m.torque_ref) = (69.813, 853.9, 0.0);
        };
        let mut in_init = motor(spin);
        let mut after = motor(|m| {
            spin(m);
            m.omega = 0.0;
        });
        spin(&mut after);
        for k in 0..4 {
            in_init.step(k as f64 * 0.005, 0.005, &Silent).unwrap();
            after.step(k as f64 * 0.005, 0.005, &Silent).unwrap();
            in_init.update_outputs();
            after.update_outputs();
            assert_eq!(in_init.out.p_elec.to_bits(), after.out.p_elec.to_bits(), "step {k}");
            assert_eq!(in_init.out.torque.to_bits(), after.out.torque.to_bits(), "step {k}");
            assert!(after.out.p_elec > 0.0 && after.out.p_elec < 100.0, "{}", after.out.p_elec);
        }
    }

    /// A test cycle: accelerate, cruise, brake, with the speed following the torque roughly.
    fn cycle(m: &mut MotorFmu, t: f64) {
        let phase = (t / 7.0) as usize % 4;
        m.torque_ref = [140.0, 40.0, -100.0, 0.0][phase];
        m.omega = 30.0 + 350.0 * (0.5 - 0.5 * (t * std::f64::consts::TAU / 28.0).cos());
    }

    #[test]
    fn the_settled_power_is_where_the_current_loop_settles_below_and_at_the_voltage_limit() {
        // 60 N m at 200 rad/s is well inside the limits; 160 N m at 430 rad/s on 850 V is above
        // what the voltage allows (Km w = 869 V): there the power follows the bus voltage.
        for (torque, omega) in [(60.0, 200.0), (160.0, 430.0), (-120.0, 300.0)] {
            let mut m = motor(|m| {
                m.torque_ref = torque;
                m.omega = omega;
            });
            // 0.2 s is 23 armature time constants (La / Ra = 8.6 ms); the copper warms by less
            // than 0.1 K, which settled_power takes from the motor's state as the step does, and
            // the loop's integrator trails the warming copper by 2e-6 of the power (measured); at
            // the voltage limit the armature current is still 5e-5 from its steady value
            // (measured), with no loop to speed it up
            run(&mut m, 0.0, 0.2, 1e-3, |_, _| {});
            let settled = m.settled_power(torque, omega, m.v_dc);
            let p = m.out.p_elec;
            assert!((p - settled).abs() < 1e-4 * p.abs(), "{torque} N m: {p} vs {settled}");
        }
        // At the voltage limit the draw rises with the voltage; below it, it does not.
        let m = motor(|_| {});
        let (at, below) = (m.settled_power(160.0, 430.0, 900.0), m.settled_power(160.0, 430.0, 880.0));
        assert!(at > below + 1000.0, "{at} {below}");
        assert_eq!(m.settled_power(60.0, 200.0, 900.0), m.settled_power(60.0, 200.0, 880.0));
    }

    #[test]
    fn behind_a_source_resistance_the_inverter_works_where_the_source_gives_what_the_motor_draws() {
        // 160 N m asked at 430 rad/s from a 900 V source of 2 ohm (a pack of 0.33 ohm seen
        // through a voltage scale of 2.46): at the voltage limit the draw follows the voltage.
        let mut m = motor(|m| {
            (m.torque_ref, m.omega, m.v_dc, m.r_source) = (160.0, 430.0, 900.0, 2.0);
        });
        run(&mut m, 0.0, 0.2, 1e-3, |_, _| {});
        let given = m.v_bus * (m.v_dc - m.v_bus) / m.r_source;
        println!("bus {:.2} V, source gives {given:.1} W, motor draws {:.1} W", m.v_bus, m.out.p_elec);
        assert!(m.v_bus < m.v_dc && m.v_bus > 0.5 * m.v_dc);
        // the motor's settled draw (to 1e-4 of it, as above) is what the source gives there
        assert!((given - m.out.p_elec).abs() < 1e-4 * m.out.p_elec, "{given} vs {}", m.out.p_elec);
        // and less than at a stiff 900 V
        let stiff = m.settled_power(160.0, 430.0, 900.0);
        assert!(m.out.p_elec < stiff - 1000.0, "{} vs {stiff}", m.out.p_elec);
    }

    #[test]
    fn energy_balances_over_a_profile() {
        let mut m = motor(|_| {});
        run(&mut m, 0.0, 120.0, 1e-3, cycle);
        let e = &m.total;
        let rhs = e.mechanical + e.losses() + m.out.e_magnetic;
        let scale = e.electric.abs().max(e.mechanical.abs());
        assert!((e.electric - rhs).abs() < 1e-6 * scale, "{} vs {rhs}", e.electric);
        assert!(e.copper > 0.0 && e.iron > 0.0 && e.mech_loss > 0.0);
    }

    #[test]
    fn halving_the_internal_step_changes_the_energy_by_less_than_a_thousandth() {
        let energy = |dt: f64| {
            let mut m = motor(|m| m.internal_step = dt);
            run(&mut m, 0.0, 120.0, 1e-3f64.max(dt), cycle);
            (m.total.electric, m.theta)
        };
        let (a, ta) = energy(2e-3);
        let (b, tb) = energy(1e-3);
        let (c, tc) = energy(5e-4);
        assert!(((a - b) / b).abs() < 1e-3 && ((b - c) / c).abs() < 1e-3, "{a} {b} {c}");
        assert!((ta - tb).abs() < 0.01 && (tb - tc).abs() < 0.01, "{ta} {tb} {tc}");
        // The loop is solved exactly, so much longer internal steps stay close: what a vehicle
        // study that only needs the cycle's energy can use. Inputs held over 50 ms for both.
        let held_50ms = |dt: f64| {
            let mut m = motor(|m| m.internal_step = dt);
            let sub = (0.05 / dt).round() as usize;
            for k in 0..2400 {
                let t = k as f64 * 0.05;
                cycle(&mut m, t);
                for s in 0..sub {
                    m.step(t + s as f64 * dt, dt, &Silent).unwrap();
                }
            }
            m.total.electric
        };
        let (fine, coarse) = (held_50ms(1e-3), held_50ms(5e-2));
        assert!(((coarse - fine) / fine).abs() < 2e-4, "50 ms: {coarse} vs 1 ms: {fine}");
    }

    #[test]
    fn derating_follows_the_ramp_and_cuts_the_current_above_theta_max() {
        // Initialized at speed, so the integrator already holds the back-EMF.
        let mut m = motor(|m| {
            m.theta0 = C + 100.0;
            m.omega = 100.0;
        });
        for (theta, factor) in
            [(C + 100.0, 1.0), (C + 122.5, 0.75), (C + 127.0, 0.3), (C + 130.0, 0.0), (C + 140.0, 0.0)]
        {
            m.theta = theta;
            m.torque_ref = 164.0;
            m.omega = 100.0;
            // 30 ms: the current loop settles (1.6 ms) while the motor warms by less than 0.1 K.
            run(&mut m, 0.0, 0.03, 1e-3, |_, _| {});
            assert!((m.out.derating - factor).abs() < 0.01, "{}", m.out.derating);
            assert_eq!(m.out.derating, derating(m.theta, m.theta_max, m.delta_theta));
            let i3 = m.out.torque_current;
            let limit = m.data.i_peak * factor;
            assert!((i3 - limit).abs() < 0.01 * m.data.i_peak, "at {} degC: {i3} vs {limit}", theta - C);
        }
    }

    #[test]
    fn a_motor_held_at_full_torque_settles_at_the_temperature_limit() {
        // Full request at low speed: the temperature rises until the derating holds it inside
        // the band, never above thetaMax.
        let mut m = motor(|_| {});
        let mut peak = 0.0f64;
        run(&mut m, 0.0, 900.0, 1e-3, |m, _| {
            m.torque_ref = 164.0;
            m.omega = 500.0 * RPM;
            peak = peak.max(m.theta);
        });
        assert!(peak <= m.theta_max + 1e-6, "{}", peak - C);
        assert!(
            m.theta > m.theta_max - m.delta_theta && m.out.torque < 164.0 * 0.9,
            "{} {}",
            m.theta - C,
            m.out.torque
        );
    }

    #[test]
    fn no_torque_beyond_the_back_emf_limit() {
        // Above 4018 rpm, Km w > 850 V: no positive torque, whatever the request.
        let mut m = motor(|_| {});
        run(&mut m, 0.0, 0.5, 1e-3, |m, _| {
            m.torque_ref = 164.0;
            m.omega = 4200.0 * RPM;
        });
        assert!(m.out.torque < 0.0 && m.out.max_torque < 0.0, "{} {}", m.out.torque, m.out.max_torque);
        assert!((m.out.voltage - 850.0).abs() < 1e-9);
        // Just below, the torque is what the voltage allows, not what was asked.
        run(&mut m, 0.5, 1.0, 1e-3, |m, _| m.omega = 3950.0 * RPM);
        let allowed = m.out.max_torque;
        assert!(
            m.out.torque < 164.0 * 0.5 && (m.out.torque - allowed).abs() < 0.01 * allowed,
            "{} {allowed}",
            m.out.torque
        );
    }

    /// The dynamic model at the thesis' points A, B and C (FIGURE_2_3_4_POINTS) settles on the
    /// closed-form steady state. The copper loss grows with the temperature, which stretches the
    /// node's time constant to tau / (1 - Rth R0 alpha i1^2) (146 s at A): after 1500 s it is
    /// within that exponential of its rise, and the current loop exactly on it. Point A asks for slightly
    /// more than the peak current gives (164 N m plus the loss torque): the controller delivers
    /// Km iPeak - T_loss.
    #[test]
    fn points_a_b_c_through_the_dynamic_model() {
        let d = TMK0175_100;
        for (t, rpm, _, _) in pm_motor::FIGURE_2_3_4_POINTS {
            let last =
                *characterize::transient(MotorType::Tmk0175_100, t, rpm * RPM, 1500.0, 5.0).last().unwrap();
            let delivered = t.min(d.k_m * d.i_peak - d.loss_torque(rpm * RPM));
            let steady = d.steady(delivered, rpm * RPM, C + 20.0).unwrap();
            let gain = d.thermal.r_th * d.r_a0 * pm_motor::ALPHA_COPPER * steady.i1 * steady.i1;
            let left = (steady.theta - C - 20.0) * (-1500.0 * (1.0 - gain) / d.thermal.tau).exp();
            let what = format!("{t} N m at {rpm} rpm: {} vs {} K, {left:.1e} K left", last.1, steady.theta);
            assert!((last.1 - steady.theta).abs() <= 1.01 * left + 1e-9, "{what}");
            // the efficiency moves with the copper's resistance: 1e-3 per K is more than enough
            assert!((last.2 - steady.efficiency()).abs() <= 1e-3 * left + 1e-9, "{what}: {}", last.2);
        }
    }

    /// The committed map against the physics worked out here, not by the generator: at grid
    /// points inside the envelope, the thermal steady state by fixed-point iteration on
    /// theta = 20 degC + Rth (R(theta) i1^2 + Rf i2^2 + w T_loss) (a contraction: Rth R0 alpha
    /// i1^2 < 1), then the efficiency of equation 2.3.8. The CSV holds 8 decimals: 5e-9.
    #[test]
    fn the_shipped_map_is_the_steady_state_of_the_analytic_motor() {
        let csv = std::fs::read_to_string(repository_root().join("data/motors/TMK0175-100_efficiency.csv"))
            .unwrap();
        let mut lines = csv.lines();
        let speeds: Vec<f64> = lines.next().unwrap().split(',').skip(1).map(|x| x.parse().unwrap()).collect();
        let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
        let d = TMK0175_100;
        let mut checked = 0;
        for (i, j) in [(5, 3), (12, 10), (20, 5), (25, 8), (30, 12), (35, 6), (38, 15)] {
            // the grid: speeds 0 .. omegaMax, torques -Km iPeak .. Km iPeak, evenly (the CSV
            // rounds them to 6 decimals)
            let w = d.omega_max * j as f64 / (speeds.len() - 1) as f64;
            let peak = d.k_m * d.i_peak;
            let t = -peak + 2.0 * peak * i as f64 / (rows.len() - 1) as f64;
            assert!((w - speeds[j]).abs() < 5e-7 && (t - rows[i][0]).abs() < 5e-7, "grid {t} N m, {w} rad/s");
            let eta = rows[i][j + 1];
            let top = d.envelope(w, t.signum(), C + 20.0, 850.0).torque.abs();
            if t.abs() >= top || t == 0.0 || w == 0.0 {
                continue; // clipped to the envelope or without mechanical power
            }
            let t_loss = d.t0 + d.t2 * w * w;
            let i2 = d.k_m * w / d.r_f;
            let i1 = (t + t_loss) / d.k_m + i2;
            let mut theta = C + 20.0;
            for _ in 0..500 {
                let r = d.r_a0 * (1.0 + 0.00392 * (theta - C - 20.0));
                theta = C + 20.0 + d.thermal.r_th * (r * i1 * i1 + d.r_f * i2 * i2 + w * t_loss);
            }
            let r = d.r_a0 * (1.0 + 0.00392 * (theta - C - 20.0));
            let (p_mech, losses) = (t * w, r * i1 * i1 + d.r_f * i2 * i2 + w * t_loss);
            let p_elec = p_mech + losses;
            let expected = if p_mech > 0.0 { p_mech / p_elec } else { p_elec / p_mech };
            assert!(
                (eta - expected).abs() <= 5e-9 + 1e-15,
                "{t} N m, {w} rad/s: map {eta}, physics {expected}"
            );
            checked += 1;
        }
        assert!(checked >= 5, "{checked} points checked");
    }

    #[test]
    fn the_map_model_reproduces_the_analytic_model_at_the_grid_points() {
        let dir = repository_root().join("data/motors");
        let map =
            MotorMap::read(&dir.join("TMK0175-100_torque.csv"), &dir.join("TMK0175-100_efficiency.csv"))
                .unwrap();
        let grid_t = &map.efficiency.x;
        let grid_w = &map.efficiency.y;
        let mut checked = 0;
        for &(i, j) in &[(25usize, 8usize), (30, 12), (22, 20), (28, 4), (12, 10), (15, 16), (35, 6)] {
            let (t, w) = (grid_t[i], grid_w[j]);
            let (hi, lo) = map.limits(w);
            if t > hi || t < lo || t == 0.0 {
                continue;
            }
            let set = |m: &mut MotorFmu, _: f64| {
                m.torque_ref = t;
                m.omega = w;
            };
            let mut analytic = motor(|_| {});
            let mut mapped = MotorFmu { map: Some(Arc::new(map.clone())), ..motor(|_| {}) };
            run(&mut analytic, 0.0, 1500.0, 1e-2, set);
            run(&mut mapped, 0.0, 1500.0, 1e-2, set);
            let (a, b) = (&analytic.out, &mapped.out);
            // The map holds the closed-form steady state to 8 decimals (5e-9 in efficiency, so
            // 1e-8 relative above 50 %); after 1500 s the thermal node is within e^{-1500/tau}
            // (1e-8) of its steady state. So: efficiency to 1e-7, losses (P (1/eta - 1), which
            // multiplies the efficiency's error by 1/(1 - eta), up to 20) to 1e-6, and the
            // temperature, Rth times the losses' error, to 1e-3 K.
            let rel = |x: f64, y: f64| ((x - y) / x).abs();
            assert!(
                rel(a.efficiency, b.efficiency) < 1e-7,
                "{t} N m, {w} rad/s: {} vs {}",
                a.efficiency,
                b.efficiency
            );
            assert!(rel(a.p_loss, b.p_loss) < 1e-6, "{t} N m, {w} rad/s: {} vs {}", a.p_loss, b.p_loss);
            assert!((analytic.theta - mapped.theta).abs() < 1e-3, "{} vs {}", analytic.theta, mapped.theta);
            checked += 1;
        }
        assert!(checked >= 5, "{checked} points inside the envelope");
    }

    #[test]
    fn committed_default_maps_are_what_the_characterization_makes() {
        let dir = repository_root().join("data/motors");
        for (name, m) in [("TMK0175-050", TMK0175_050), ("TMK0175-100", TMK0175_100)] {
            let c = characterize::characterize(&m);
            let read = |k: &str| std::fs::read_to_string(dir.join(format!("{name}_{k}.csv"))).unwrap();
            assert!(read("torque") == c.torque_csv(), "{name}_torque.csv is stale: run `cargo run --release --bin characterize_motor -- --write-defaults`");
            assert!(
                read("efficiency") == c.efficiency_csv(),
                "{name}_efficiency.csv is stale: run `cargo run --release --bin characterize_motor -- --write-defaults`"
            );
        }
    }

    #[test]
    fn a_motor_at_rest_asked_nothing_stands_as_its_full_step_would_leave_it() {
        // Hot, at rest, asked for nothing: one motor's loop 0.5 nA from rest (it stands at once:
        // the loop set to rest, nothing booked), the other's 5 nA (a full step, which takes it
        // below a nanoampere; it stands from then on). Both cool alike, and what the full step
        // booked is below 1e-18 J.
        let hot = |i1: f64| {
            let mut m = motor(|m| m.theta0 = C + 100.0);
            // as after its first step (which would set the loop to its rest itself)
            m.stepped = true;
            m.arm = Armature { i1, z: 0.0 };
            m
        };
        let (mut standing, mut stepped) = (hot(0.5e-9), hot(5e-9));
        assert!(standing.standing() && !stepped.standing());
        standing.step(0.0, 0.1, &Silent).unwrap();
        stepped.step(0.0, 0.1, &Silent).unwrap();
        assert_eq!((standing.arm.i1, standing.arm.z, standing.total.electric), (0.0, 0.0, 0.0));
        assert!(stepped.arm.i1 != 0.0 && stepped.arm.i1.abs() < REST_CURRENT, "{} A", stepped.arm.i1);
        assert!(stepped.total.electric.abs() < 1e-18, "{:?}", stepped.total);
        assert!(stepped.standing());
        for k in 1..50 {
            standing.step(k as f64 * 0.1, 0.1, &Silent).unwrap();
            stepped.step(k as f64 * 0.1, 0.1, &Silent).unwrap();
        }
        assert!(standing.theta < C + 100.0 - 0.1, "{} K", standing.theta);
        assert!(
            (standing.theta - stepped.theta).abs() < 1e-12 * standing.theta,
            "{} against {} K",
            standing.theta,
            stepped.theta
        );
        // asked for a torque, or turning, it does not stand
        let mut asked = hot(0.0);
        asked.torque_ref = 10.0;
        let mut turning = hot(0.0);
        turning.omega = 1e-6;
        assert!(!asked.standing() && !turning.standing());
        asked.step(0.0, 0.1, &Silent).unwrap();
        assert!(asked.arm.i1 > 1.0, "{} A", asked.arm.i1);
    }

    #[test]
    fn current_reference_mode_and_braking() {
        let mut m = motor(|m| {
            m.reference_type = ReferenceType::Current;
            m.omega = 300.0;
        });
        run(&mut m, 0.0, 0.2, 1e-3, |m, _| m.current_ref = -40.0);
        // The resistance rises with the temperature, a ramp the PI follows with a small lag.
        assert!((m.out.torque_current + 40.0).abs() < 1e-3, "{}", m.out.torque_current);
        assert!(m.out.torque < 0.0 && m.out.p_elec < 0.0, "braking returns power");
        assert!(m.out.efficiency > 0.8 && m.out.efficiency < 1.0);
    }
}
