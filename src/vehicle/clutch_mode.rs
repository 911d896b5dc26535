//! What the hybrid's clutch does over one internal step, and the torques it then asks of the
//! machines: a gear change, cranking the engine, rolling electric below idle speed, the launch,
//! closing onto a moving gearbox, or locked as the strategy split it. Two pure functions, so that
//! every branch can be tested from a constructed state: `decide` reads the car's state before the
//! step, `commands` turns the strategy's split into what the machines and the clutch are asked.

use crate::physics::clutch_driveline::Clutch;
use crate::vehicle::hybrid_car::Launch;
use serde::{Deserialize, Serialize};

/// What the clutch does over one internal step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClutchMode {
    /// A gear change: declutched in its first half, slipping onto the new gear in its second.
    Shifting { open: bool },
    /// The belt motor cranks the stopped engine to idle speed, declutched (a starter).
    Cranking,
    /// The engine is wanted but the crankshaft turns below idle speed with the clutch locked: the
    /// motor alone until the crankshaft gets there.
    ElectricBelowIdle,
    /// Moving off in first gear: the clutch slips while the governor holds the launch speed.
    Launch,
    /// In first gear below the launch speed with no throttle: declutched, the brakes as asked.
    LaunchIdle,
    /// At a stop with the engine off and the clutch not locked: the crankshaft stops, the clutch closes.
    StopAndLock,
    /// A slipping clutch closing onto a moving gearbox outside a gear change.
    Engaging,
    /// Locked (or about to be): the strategy's split as it is.
    AsSplit,
}

/// The car's state before the step, as the clutch's decision reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClutchInputs {
    /// A gear change is under way, and whether it is in its declutched half.
    pub shifting: bool,
    pub shift_open_phase: bool,
    /// The engine is wanted on this step (the strategy's decision, held for its minimum run).
    pub engine_wanted: bool,
    pub engine_running: bool,
    /// Crankshaft speed and the engine's idle speed, rad/s.
    pub crank_speed: f64,
    pub idle: f64,
    /// The car's speed, m/s.
    pub car_speed: f64,
    pub clutch: Clutch,
    pub gear: i32,
    /// The crankshaft speed the gearbox's input would give at the car's speed, rad/s.
    pub gear_speed: f64,
    pub throttle: f64,
}

/// The clutch's mode for the step from the car's state (the order of the tests is the order of
/// precedence: a gear change, then starting the engine, then the launch, then closing the clutch).
pub fn decide(s: &ClutchInputs, launch: &Launch) -> ClutchMode {
    let locked = s.clutch == Clutch::Locked;
    if s.shifting {
        ClutchMode::Shifting { open: s.shift_open_phase }
    } else if s.engine_wanted && !s.engine_running && s.crank_speed < s.idle {
        if s.car_speed <= 0.0 || !locked {
            ClutchMode::Cranking
        } else {
            ClutchMode::ElectricBelowIdle
        }
    } else if s.engine_wanted
        && s.gear == 1
        && ((!locked && s.gear_speed < launch.speed)
            || (locked && s.crank_speed < if s.throttle > 0.0 { s.idle } else { launch.declutch }))
    {
        // Locked, the clutch opens where the engine could not hold the crankshaft: below the
        // declutch speed with the throttle closed (its over-run would drag it to a stall), below
        // idle with it open. A launch that locked between the two drives on locked: opening it
        // there would run the crankshaft up, lock again as the car caught it, and chatter.
        if s.throttle > 0.0 {
            ClutchMode::Launch
        } else {
            ClutchMode::LaunchIdle
        }
    } else if !locked {
        if !s.engine_wanted && s.car_speed <= 0.0 {
            ClutchMode::StopAndLock
        } else {
            ClutchMode::Engaging
        }
    } else {
        ClutchMode::AsSplit
    }
}

/// What the strategy asked for the step: the engine on or off and the torques at the crankshaft.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Asked {
    pub engine_on: bool,
    pub engine: f64,
    pub motor: f64,
    /// Friction-brake force at the wheels, N.
    pub brakes: f64,
    /// T_req of equation 3.6.23.
    pub requested: f64,
}

/// What the commands of a mode need beyond the split: the driver's brake request, the machines'
/// limits at the crankshaft, and the crankshaft's inertia and slip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context {
    pub brake_request: f64,
    pub engine_running: bool,
    /// The motor's positive limit at the crankshaft after the fuzzy factors, and without them
    /// (a starter has no fuzzy limit).
    pub motor_max: f64,
    pub starter_max: f64,
    /// Crankshaft inertia (engine and motor through the belt), kg m^2.
    pub j_p: f64,
    /// Crankshaft speed less the gearbox's input speed, rad/s.
    pub slip: f64,
    pub crank_speed: f64,
    /// Time left of the gear change under way, s.
    pub shift_remaining: f64,
}

/// The commands of one step: the engine on or off and its torque, the motor's torque at the
/// crankshaft, the brakes, the torque a slipping clutch passes, and what the clutch becomes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Commands {
    pub engine_on: bool,
    pub engine: f64,
    pub motor: f64,
    pub brakes: f64,
    pub clutch_torque: f64,
    /// The clutch's state for the step (None: as it is).
    pub clutch: Option<Clutch>,
    /// The share of the step with the throttle closed, the rest at `engine` (`HybridCar`'s
    /// coasting share); 0: all of it at `engine`.
    #[serde(default)]
    pub closed_share: f64,
}

/// The commands of `mode` from the strategy's split; `full_load` is the engine's full-load torque
/// at max(crankshaft speed, idle), asked for only by a launch.
pub fn commands(
    mode: ClutchMode,
    asked: &Asked,
    c: &Context,
    launch: &Launch,
    full_load: impl Fn() -> f64,
) -> Commands {
    let mut out = Commands {
        engine_on: asked.engine_on,
        engine: asked.engine,
        motor: asked.motor,
        brakes: asked.brakes,
        clutch_torque: 0.0,
        clutch: None,
        closed_share: 0.0,
    };
    // A slipping clutch closing in `left` seconds onto the gearbox: the torque that brings the
    // crankshaft to the gearbox's speed then, signed as the slip (it can only oppose it).
    let engage = |t_machines: f64, left: f64| {
        let t = t_machines + c.j_p * c.slip / left.max(1e-3);
        if c.slip >= 0.0 {
            t.max(0.0)
        } else {
            t.min(0.0)
        }
    };
    match mode {
        ClutchMode::Shifting { open } => {
            out.engine_on = c.engine_running;
            out.motor = 0.0;
            out.brakes = c.brake_request;
            if open {
                out.clutch = Some(Clutch::Open);
                out.engine = 0.0;
            } else {
                out.clutch = Some(Clutch::Slipping);
                out.clutch_torque = engage(out.engine, c.shift_remaining);
            }
        }
        ClutchMode::Cranking => {
            out.engine_on = false;
            out.clutch = Some(Clutch::Open);
            out.motor = c.starter_max;
            out.engine = 0.0;
        }
        ClutchMode::ElectricBelowIdle => {
            out.engine_on = false;
            out.motor = asked.requested.min(c.motor_max);
            out.engine = 0.0;
        }
        ClutchMode::Launch => {
            // The clutch passes the request, the governor holds the launch speed. A crankshaft
            // not yet above the gearbox's speed (the clutch declutched or locked below the
            // declutch speed) is run up with the clutch open first: a slipping clutch passes
            // torque only the way it slips, and touching it now would lock it at once.
            let full = full_load();
            out.motor = 0.0;
            let above = c.slip > 0.0;
            out.clutch = Some(if above { Clutch::Slipping } else { Clutch::Open });
            out.clutch_torque = if above { asked.requested.min(0.9 * full) } else { 0.0 };
            let hold = c.j_p * (launch.speed - c.crank_speed) / launch.governor;
            out.engine = (out.clutch_torque + hold).clamp(0.0, full);
        }
        ClutchMode::LaunchIdle => {
            out.motor = 0.0;
            out.clutch = Some(Clutch::Open);
            out.engine = 0.0;
            out.brakes = c.brake_request;
        }
        ClutchMode::StopAndLock => out.clutch = Some(Clutch::Locked),
        ClutchMode::Engaging => {
            out.clutch = Some(Clutch::Slipping);
            out.clutch_torque = engage(out.engine + out.motor, launch.engage);
        }
        ClutchMode::AsSplit => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::RPM;

    const LAUNCH: Launch =
        Launch { speed: 1200.0 * RPM, declutch: 900.0 * RPM, governor: 0.1, engage: 0.25, min_run: 2.0 };

    /// A car cruising in third gear, clutch locked, engine running at 2000 rpm.
    fn cruising() -> ClutchInputs {
        ClutchInputs {
            shifting: false,
            shift_open_phase: false,
            engine_wanted: true,
            engine_running: true,
            crank_speed: 2000.0 * RPM,
            idle: 800.0 * RPM,
            car_speed: 12.0,
            clutch: Clutch::Locked,
            gear: 3,
            gear_speed: 2000.0 * RPM,
            throttle: 0.3,
        }
    }

    #[test]
    fn a_gear_change_comes_first_whatever_else_holds() {
        for open in [true, false] {
            let s = ClutchInputs {
                shifting: true,
                shift_open_phase: open,
                engine_running: false,
                crank_speed: 0.0,
                ..cruising()
            };
            assert_eq!(decide(&s, &LAUNCH), ClutchMode::Shifting { open });
        }
    }

    #[test]
    fn a_wanted_engine_below_idle_is_cranked_at_a_stop_or_declutched_and_waited_for_when_rolling_locked() {
        let below = ClutchInputs { engine_running: false, crank_speed: 500.0 * RPM, ..cruising() };
        assert_eq!(decide(&below, &LAUNCH), ClutchMode::ElectricBelowIdle);
        assert_eq!(decide(&ClutchInputs { car_speed: 0.0, ..below }, &LAUNCH), ClutchMode::Cranking);
        assert_eq!(decide(&ClutchInputs { clutch: Clutch::Open, ..below }, &LAUNCH), ClutchMode::Cranking);
        // at idle speed exactly it is no longer below idle: the launch or the split decide
        assert_eq!(decide(&ClutchInputs { crank_speed: below.idle, ..below }, &LAUNCH), ClutchMode::AsSplit);
    }

    #[test]
    fn first_gear_below_the_launch_speed_launches_with_throttle_and_declutches_without() {
        let moving_off =
            ClutchInputs { gear: 1, clutch: Clutch::Slipping, gear_speed: 600.0 * RPM, ..cruising() };
        assert_eq!(decide(&moving_off, &LAUNCH), ClutchMode::Launch);
        assert_eq!(decide(&ClutchInputs { throttle: 0.0, ..moving_off }, &LAUNCH), ClutchMode::LaunchIdle);
        // locked in first, the crankshaft below the declutch speed with the throttle closed, or
        // below idle with it open
        let slowing = ClutchInputs {
            gear: 1,
            crank_speed: 850.0 * RPM,
            gear_speed: 850.0 * RPM,
            throttle: 0.0,
            ..cruising()
        };
        assert_eq!(decide(&slowing, &LAUNCH), ClutchMode::LaunchIdle);
        let below_idle = ClutchInputs { crank_speed: 780.0 * RPM, gear_speed: 780.0 * RPM, ..cruising() };
        let below_idle = ClutchInputs { gear: 1, ..below_idle };
        assert_eq!(decide(&below_idle, &LAUNCH), ClutchMode::Launch);
        // locked in first above the declutch speed, above idle with the throttle open (a launch
        // that locked there), or slipping at the launch speed: no launch
        assert_eq!(
            decide(&ClutchInputs { crank_speed: 950.0 * RPM, ..slowing }, &LAUNCH),
            ClutchMode::AsSplit
        );
        assert_eq!(decide(&ClutchInputs { throttle: 0.3, ..slowing }, &LAUNCH), ClutchMode::AsSplit);
        let at_launch_speed = ClutchInputs { gear_speed: LAUNCH.speed, ..moving_off };
        assert_eq!(decide(&at_launch_speed, &LAUNCH), ClutchMode::Engaging);
        // in second gear there is no launch
        assert_eq!(decide(&ClutchInputs { gear: 2, ..moving_off }, &LAUNCH), ClutchMode::Engaging);
    }

    #[test]
    fn an_unlocked_clutch_closes_at_a_stop_with_the_engine_off_and_engages_otherwise() {
        let open = ClutchInputs { clutch: Clutch::Open, ..cruising() };
        assert_eq!(decide(&open, &LAUNCH), ClutchMode::Engaging);
        let stopped = ClutchInputs { engine_wanted: false, car_speed: 0.0, ..open };
        assert_eq!(decide(&stopped, &LAUNCH), ClutchMode::StopAndLock);
        // rolling with the engine off: the clutch still closes onto the moving gearbox
        assert_eq!(decide(&ClutchInputs { car_speed: 3.0, ..stopped }, &LAUNCH), ClutchMode::Engaging);
        // at a stop in second gear with the engine wanted (no launch there): it engages, the
        // crankshaft is not stopped
        let waiting = ClutchInputs { car_speed: 0.0, gear: 2, gear_speed: 0.0, ..open };
        assert_eq!(decide(&waiting, &LAUNCH), ClutchMode::Engaging);
        assert_eq!(decide(&cruising(), &LAUNCH), ClutchMode::AsSplit);
    }

    fn context() -> Context {
        Context {
            brake_request: 300.0,
            engine_running: true,
            motor_max: 40.0,
            starter_max: 60.0,
            j_p: 0.2,
            slip: 10.0,
            crank_speed: 1000.0 * RPM,
            shift_remaining: 0.2,
        }
    }

    const ASKED: Asked = Asked { engine_on: true, engine: 50.0, motor: 10.0, brakes: 0.0, requested: 70.0 };

    #[test]
    fn a_gear_change_cuts_the_motor_and_passes_the_brake_request() {
        let c = context();
        let open = commands(ClutchMode::Shifting { open: true }, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!(
            open,
            Commands {
                engine_on: true,
                engine: 0.0,
                motor: 0.0,
                brakes: 300.0,
                clutch_torque: 0.0,
                clutch: Some(Clutch::Open),
                closed_share: 0.0,
            }
        );
        let closing = commands(ClutchMode::Shifting { open: false }, &ASKED, &c, &LAUNCH, || unreachable!());
        // the engine's torque plus the torque that closes the slip in the 0.2 s left
        assert_eq!(closing.clutch_torque, 50.0 + 0.2 * 10.0 / 0.2);
        assert_eq!((closing.engine, closing.clutch), (50.0, Some(Clutch::Slipping)));
        // the engine stays as it is through a change
        let off = commands(
            ClutchMode::Shifting { open: true },
            &ASKED,
            &Context { engine_running: false, ..c },
            &LAUNCH,
            || 0.0,
        );
        assert!(!off.engine_on);
    }

    #[test]
    fn cranking_uses_the_starter_torque_and_rolling_below_idle_the_motor_within_its_fuzzy_limit() {
        let c = context();
        let crank = commands(ClutchMode::Cranking, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!(
            (crank.engine_on, crank.engine, crank.motor, crank.clutch),
            (false, 0.0, 60.0, Some(Clutch::Open))
        );
        let rolling = commands(ClutchMode::ElectricBelowIdle, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!(
            (rolling.engine_on, rolling.engine, rolling.motor, rolling.clutch),
            (false, 0.0, 40.0, None)
        );
        let small = Asked { requested: 15.0, ..ASKED };
        assert_eq!(commands(ClutchMode::ElectricBelowIdle, &small, &c, &LAUNCH, || 0.0).motor, 15.0);
    }

    #[test]
    fn a_launch_passes_the_request_within_nine_tenths_of_full_load_and_governs_the_launch_speed() {
        let c = context();
        let l = commands(ClutchMode::Launch, &ASKED, &c, &LAUNCH, || 90.0);
        assert_eq!(l.clutch_torque, 70.0);
        let hold = 0.2 * (LAUNCH.speed - c.crank_speed) / LAUNCH.governor;
        assert_eq!(l.engine, (70.0 + hold).clamp(0.0, 90.0));
        assert_eq!((l.motor, l.clutch), (0.0, Some(Clutch::Slipping)));
        // a request above 0.9 of the full load is cut there; the engine within its full load
        let weak = commands(ClutchMode::Launch, &ASKED, &c, &LAUNCH, || 60.0);
        assert_eq!((weak.clutch_torque, weak.engine), (54.0, 60.0));
        let idle = commands(ClutchMode::LaunchIdle, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!(
            (idle.engine, idle.motor, idle.brakes, idle.clutch),
            (0.0, 0.0, 300.0, Some(Clutch::Open))
        );
    }

    #[test]
    fn engaging_closes_the_slip_in_the_engage_time_and_only_ever_opposes_it() {
        let c = context();
        let e = commands(ClutchMode::Engaging, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!(e.clutch_torque, 60.0 + 0.2 * 10.0 / LAUNCH.engage);
        // a crankshaft slower than the gearbox: a negative torque, never a positive one
        let lagging = Context { slip: -10.0, ..c };
        let none = Asked { engine: 0.0, motor: 0.0, ..ASKED };
        assert_eq!(
            commands(ClutchMode::Engaging, &none, &lagging, &LAUNCH, || 0.0).clutch_torque,
            0.2 * -10.0 / 0.25
        );
        // a crankshaft faster than the gearbox with the motor braking hard: no negative torque
        let braking = Asked { engine: 0.0, motor: -50.0, ..ASKED };
        assert_eq!(commands(ClutchMode::Engaging, &braking, &c, &LAUNCH, || 0.0).clutch_torque, 0.0);
        let pulling = Asked { engine: 50.0, motor: 0.0, ..ASKED };
        assert_eq!(commands(ClutchMode::Engaging, &pulling, &lagging, &LAUNCH, || 0.0).clutch_torque, 0.0);
        let stop = commands(ClutchMode::StopAndLock, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!((stop.clutch, stop.clutch_torque, stop.engine), (Some(Clutch::Locked), 0.0, 50.0));
        let split = commands(ClutchMode::AsSplit, &ASKED, &c, &LAUNCH, || unreachable!());
        assert_eq!((split.engine, split.motor, split.brakes, split.clutch), (50.0, 10.0, 0.0, None));
    }
}
