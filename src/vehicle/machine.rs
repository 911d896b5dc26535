//! What the cars need of their machines and stores, every trait in one place: `ShaftMachine`,
//! any machine on a shaft, after FASTSim's `Powertrain` trait (first it says what it can give
//! now, then it runs one internal step at the torque asked of it and reports what it gave; the
//! driveline integrates the shaft with the impulses, the books take the energies); `Traction`, an
//! electric car's motor place, and `Bus`, what feeds the motors; for the hybrid, `Crank` (the
//! engine as its controllers see it), `BeltMotor` and `Pack`. The Motor, Engine and Battery FMU
//! models implement them inside a car, the chassis' ports (`vehicle::ports`) outside it.

use crate::model::{Env, StepError};

/// What a machine can give now: its largest driving torque and its largest braking torque
/// (negative); above its voltage limit a motor can only brake, and its `drive` is negative too.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    pub drive: f64,
    pub brake: f64,
}

impl Limits {
    pub const fn new(drive: f64, brake: f64) -> Limits {
        Limits { drive, brake }
    }
}

/// The electric power a bus allows a machine now: drawn at most `max`, returned at most `-min`
/// (a battery-management system's limits, shared out among the machines on the bus).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerWindow {
    pub max: f64,
    pub min: f64,
}

impl PowerWindow {
    /// What the Motor model holds when nobody says otherwise.
    pub const UNLIMITED: PowerWindow =
        PowerWindow { max: crate::models::motor::NO_POWER_LIMIT, min: -crate::models::motor::NO_POWER_LIMIT };
}

/// What a machine runs in over a step, held: the shaft speed, the bus voltage and the power the
/// bus allows it (for an electric machine), the air around it.
#[derive(Clone, Copy, Debug)]
pub struct Surroundings {
    pub omega: f64,
    pub v_dc: f64,
    pub power: PowerWindow,
    pub ambient: f64,
}

pub trait ShaftMachine {
    /// The largest driving and braking (negative) torques available now.
    fn limits(&self) -> Limits;
    /// The inertia it adds to the shaft, kg m^2 (0 for an empty place).
    fn inertia(&self) -> f64;
    /// Runs one internal step at torque reference `torque`; returns the torque impulse (N m s)
    /// the machine gave the shaft.
    fn drive(
        &mut self,
        torque: f64,
        at: Surroundings,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<f64, StepError>;
}

/// A traction machine of the car: a Motor FMU model inside the car, or a port to a motor FMU
/// outside it.
pub trait Traction: ShaftMachine {
    /// Whether the place holds a motor.
    fn present(&self) -> bool;
    /// The torque it gave at the end of its last step, N m (the predictor's guess for the next).
    fn torque(&self) -> f64;
    /// Electric energy it drew so far, J (negative: returned).
    fn electric_energy(&self) -> f64;
    /// The electric power it settles to at torque reference `torque`, shaft speed `omega` and
    /// bus voltage `v_dc` (for a bus whose voltage depends on the draw).
    fn settled_power(&self, torque: f64, omega: f64, v_dc: f64) -> f64;
    /// Whether it stands: at rest, asked for nothing, nothing left to settle, so that a step of
    /// any length only cools it (a machine that cannot tell, another team's FMU: false).
    fn standing(&self) -> bool {
        false
    }
}

/// What feeds the motors: a voltage for their inverters, and a store that takes the energy they
/// drew or returned over a step.
pub trait Bus {
    fn voltage(&self) -> f64;
    /// The electric power the bus can give the motors and take from them now (returned power
    /// as the store sees it, before `regeneration`). An ideal bus: unlimited.
    fn power_window(&self) -> PowerWindow {
        PowerWindow::UNLIMITED
    }
    /// The voltage the motors see over the next step when they draw `draw(v)` at bus voltage v.
    /// A bus whose voltage sags with the current returns the balance of the two, so that the
    /// inverters are not held at a voltage the pack will not have: at a motor's voltage limit its
    /// draw follows the voltage (4 N m per volt for the TMK0175-100), the pack's resistance seen
    /// by its armature is several times its own, and passing the voltage from one step to the
    /// next makes the two chatter. An ideal bus keeps its voltage.
    fn voltage_for(&self, draw: &dyn Fn(f64) -> f64, regeneration: f64) -> f64 {
        let _ = (draw, regeneration);
        self.voltage()
    }
    /// The motors drew `energy` over dt (negative: returned); the store takes what is returned
    /// only as far as `regeneration` says.
    fn deliver(
        &mut self,
        energy: f64,
        regeneration: f64,
        ambient: f64,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<(), StepError>;
}

/// The engine on the crankshaft as the car's controllers see it: the Engine FMU's model inside
/// the car, or a port to an engine FMU outside it.
pub trait Crank: ShaftMachine {
    fn idle_speed(&self) -> f64;
    /// Its wide-open-throttle torque at speed w, running or not (whether to start it depends on it).
    fn full_load(&self, w: f64) -> f64;
    /// The torque (<= 0) with which it resists being turned at w, throttle closed or switched off.
    fn overrun(&mut self, w: f64) -> f64;
    /// Its torque of best efficiency within [lo, hi] (0 < lo <= hi) at speed w (equation 3.6.14).
    fn best_torque_within(&self, w: f64, lo: f64, hi: f64) -> f64;
    fn running(&self) -> bool;
    /// Switched on or off for the next step (start&stop).
    fn set_running(&mut self, on: bool);
    /// Running or not at the start of a run (no restart counted).
    fn start_running(&mut self, on: bool);
}

/// The motor/alternator on the belt: what the fuzzy limits and the books need beyond a traction
/// machine's.
pub trait BeltMotor: Traction {
    fn temperature(&self) -> f64;
    /// The torque it can give as the engine's starter: its own limit, before the pack's window
    /// (which then holds its current) and the fuzzy factors (a start is not held by them).
    fn starter_torque(&self) -> f64;
    /// Energy it dissipated so far, J.
    fn losses(&self) -> f64;
}

/// The battery behind the motor: its voltage and books (a bus), and what the fuzzy limits read.
pub trait Pack: Bus {
    fn soc(&self) -> f64;
    fn temperature(&self) -> f64;
}
