//! The torque-split strategies of thesis section 3.6.2 for the parallel hybrid: from the
//! driver's throttle or brake and the machines' limits now, the engine's torque, the belt
//! motor's, the friction brakes' force, and whether the engine runs. Torques here are at the
//! crankshaft (the motor's through the belt); the caller converts the motor's to its own shaft.

use crate::fmi_enum;
use crate::physics::fuzzy::Ramp;
use serde::{Deserialize, Serialize};

fmi_enum! {
    pub enum HybridStrategy: HYBRID_STRATEGY = "HybridStrategy", "Torque-split strategy of thesis section 3.6.2.2" {
        PureIce = 1, "pureIce", "1: the engine alone, always running (the reference)";
        StartStop = 2, "startStop", "2: the engine alone, stopped while the car stands";
        FullHybrid = 3, "fullHybrid", "3: engine at its best efficiency within the motor's reach, regenerative braking, start&stop, full-electric mode";
        SimpleHybrid = 4, "simpleHybrid", "4: start&stop, regenerative braking, full-electric start";
        FullHybridNoRegeneration = 5, "fullHybridNoRegeneration", "5: as 3 without regenerative braking";
    }
}

impl HybridStrategy {
    pub fn regenerates(self) -> bool {
        matches!(self, HybridStrategy::FullHybrid | HybridStrategy::SimpleHybrid)
    }
    pub fn stops_engine(self) -> bool {
        self != HybridStrategy::PureIce
    }
    pub fn uses_motor(self) -> bool {
        !matches!(self, HybridStrategy::PureIce | HybridStrategy::StartStop)
    }
}

/// The strategy's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SplitParameters {
    pub strategy: HybridStrategy,
    /// alpha_boost of equation 3.6.23, as a fraction.
    pub alpha_boost: f64,
    /// Delta T_linear of equation 3.6.22, N m.
    pub delta_linear: f64,
    /// Figure 3.6.8: the share of T_EMmax allowed in full-electric mode against SOC and speed.
    pub electric_soc: Ramp,
    pub electric_speed: Ramp,
}

impl Default for SplitParameters {
    fn default() -> Self {
        SplitParameters {
            strategy: HybridStrategy::SimpleHybrid,
            alpha_boost: 0.9,
            delta_linear: 3.0,
            // This project's reading of Figure 3.6.8 (its breakpoints are not given): full-electric
            // driving only on charge above the motor's own driving band (60 % to 50 %), fully from
            // 65 %; and up to a highest speed, 50 km/h by default, fading over the last 5 km/h.
            electric_soc: Ramp::new(0.65, 0.60),
            electric_speed: Ramp::new(45.0 / 3.6, 50.0 / 3.6),
        }
    }
}

/// What the strategy sees now.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Situation {
    /// The driver's throttle, 0 to 1 (0 while braking).
    pub throttle: f64,
    /// The driver's braking request at the wheels, N (>= 0).
    pub brake_force: f64,
    pub speed: f64,
    pub soc: f64,
    /// The engine's wide-open-throttle torque at the crankshaft speed.
    pub engine_max: f64,
    /// The engine's over-running torque there (<= 0).
    pub engine_overrun: f64,
    /// The motor's fuzzy-limited driving (>= 0) and braking (<= 0) torques at the crankshaft.
    pub motor_max: f64,
    pub motor_min: f64,
    /// The crankshaft drives the wheels (clutch locked), through this ratio and the gearbox
    /// efficiency when braking.
    pub coupled: bool,
    pub ratio_over_radius: f64,
    pub gear_efficiency: f64,
    /// The engine has started since the car last stood (the simple hybrid starts electric only).
    pub started_since_stop: bool,
}

/// What the strategy asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Split {
    pub engine_on: bool,
    /// The engine's torque (> 0 drives; 0 closes the throttle: idle or over-running).
    pub engine: f64,
    /// The motor's torque at the crankshaft.
    pub motor: f64,
    /// The friction brakes' force at the wheels, N.
    pub brakes: f64,
    /// T_req of equation 3.6.23.
    pub requested: f64,
    /// T_PEmax of Figure 3.6.8 (0 for the strategies without full-electric mode).
    pub electric_limit: f64,
}

/// T_req of equation 3.6.23: the throttle's share of the engine's maximum, plus the motor's
/// boost above alpha_boost.
pub fn requested_torque(throttle: f64, engine_max: f64, motor_max: f64, alpha_boost: f64) -> f64 {
    let a = throttle.clamp(0.0, 1.0);
    if a <= alpha_boost {
        engine_max * a
    } else {
        (engine_max + motor_max * (a - alpha_boost) / (1.0 - alpha_boost)) * a
    }
}

/// The split for strategy `p.strategy`; `best_engine(lo, hi)` gives the engine torque of best
/// efficiency within [lo, hi] at the present speed (3.6.14).
pub fn split(p: &SplitParameters, s: &Situation, best_engine: impl Fn(f64, f64) -> f64) -> Split {
    let st = p.strategy;
    let motor_max = if st.uses_motor() { s.motor_max.max(0.0) } else { 0.0 };
    let motor_min = if st.uses_motor() { s.motor_min.min(0.0) } else { 0.0 };
    let t_req = requested_torque(s.throttle, s.engine_max, motor_max, p.alpha_boost);
    let standing = s.speed <= 0.0 && t_req <= 0.0 && s.throttle <= 0.0;
    let electric_allowed = p.electric_speed.zero > 0.0;
    let electric_limit = match st {
        _ if !electric_allowed => 0.0,
        HybridStrategy::FullHybrid | HybridStrategy::FullHybridNoRegeneration => {
            motor_max * p.electric_soc.at(s.soc) * p.electric_speed.at(s.speed)
        }
        HybridStrategy::SimpleHybrid if !s.started_since_stop => {
            motor_max * p.electric_soc.at(s.soc) * p.electric_speed.at(s.speed)
        }
        _ => 0.0,
    };
    let mut out = Split { requested: t_req, electric_limit, ..Split::default() };

    // The engine's torque when it runs: the full hybrids' best efficiency within the segment AB
    // of Figure 3.6.6 (the motor taking the rest), or all of the request.
    let engine_torque = |t_req: f64| -> f64 {
        match st {
            HybridStrategy::FullHybrid | HybridStrategy::FullHybridNoRegeneration => {
                let lo = (t_req - motor_max).max(0.0);
                let hi = (t_req - motor_min).min(s.engine_max);
                if hi > lo {
                    best_engine(lo, hi)
                } else {
                    t_req.min(s.engine_max)
                }
            }
            _ => t_req.min(s.engine_max),
        }
    };

    // Whether a request of zero is driven full-electric: the limit holds it below the band of
    // equation 3.6.22, where the engine already takes a share.
    let electric_at_zero =
        electric_limit > 0.0 && (p.delta_linear <= 0.0 || electric_limit >= p.delta_linear);
    if s.brake_force > 0.0 {
        // Braking: the engine's throttle closed; a coupled crankshaft brakes with its
        // over-running torque, the motor regenerates what it can of the rest, the friction brakes
        // take what is left. The engine runs as it would at a request of zero, so that it neither
        // stops nor starts where the driver's force changes sign.
        out.engine_on = match st {
            HybridStrategy::PureIce => true,
            HybridStrategy::StartStop => s.speed > 0.0,
            _ => s.speed > 0.0 && !electric_at_zero,
        };
        let k = s.ratio_over_radius / s.gear_efficiency;
        let wanted = -s.brake_force / k; // at the crankshaft
        let overrun = if s.coupled { s.engine_overrun.min(0.0) } else { 0.0 };
        out.motor =
            if st.regenerates() && s.coupled { (wanted - overrun).clamp(motor_min, 0.0) } else { 0.0 };
        out.brakes = (s.brake_force + (overrun + out.motor) * k).max(0.0);
        return out;
    }
    if standing && st.stops_engine() {
        return out; // start&stop: the engine is off while the car stands
    }
    if electric_limit > 0.0 && t_req <= electric_limit {
        // Full-electric mode, and the linear transition of equation 3.6.22 near its limit.
        let dl = p.delta_linear;
        if t_req <= electric_limit - dl || dl <= 0.0 {
            out.motor = t_req.min(motor_max);
        } else {
            out.engine_on = true;
            out.engine = engine_torque(t_req) * (1.0 - (electric_limit - t_req) / dl);
            out.motor = (t_req - out.engine).clamp(motor_min, motor_max);
        }
        return out;
    }
    out.engine_on = true;
    out.engine = engine_torque(t_req);
    // 3.6.13, and the boost of 3.6.23 beyond what the engine has.
    out.motor = (t_req - out.engine).clamp(motor_min, motor_max);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn situation() -> Situation {
        Situation {
            throttle: 0.5,
            brake_force: 0.0,
            speed: 10.0,
            soc: 0.7,
            engine_max: 80.0,
            engine_overrun: -8.0,
            motor_max: 60.0,
            motor_min: -60.0,
            coupled: true,
            ratio_over_radius: 20.0,
            gear_efficiency: 0.95,
            started_since_stop: true,
        }
    }

    fn with(strategy: HybridStrategy) -> SplitParameters {
        SplitParameters { strategy, ..SplitParameters::default() }
    }

    /// A stand-in for the engine map: best efficiency at 70 N m.
    fn best(lo: f64, hi: f64) -> f64 {
        70.0f64.clamp(lo, hi)
    }

    #[test]
    fn requested_torque_follows_3_6_2_and_the_boost_of_3_6_23() {
        assert_eq!(requested_torque(0.5, 80.0, 60.0, 0.9), 40.0);
        assert_eq!(requested_torque(0.9, 80.0, 60.0, 0.9), 72.0);
        assert_eq!(requested_torque(1.0, 80.0, 60.0, 0.9), 140.0);
        assert!((requested_torque(0.95, 80.0, 60.0, 0.9) - (80.0 + 30.0) * 0.95).abs() < 1e-12);
    }

    #[test]
    fn pure_ice_and_start_stop_use_the_engine_alone() {
        for st in [HybridStrategy::PureIce, HybridStrategy::StartStop] {
            let s = split(&with(st), &situation(), best);
            assert_eq!((s.engine_on, s.engine, s.motor), (true, 40.0, 0.0));
            // braking: no regeneration; the over-running engine brakes, the friction brakes the rest
            let b = split(&with(st), &Situation { throttle: 0.0, brake_force: 1000.0, ..situation() }, best);
            assert_eq!(b.motor, 0.0);
            assert!((b.brakes - (1000.0 - 8.0 * 20.0 / 0.95)).abs() < 1e-9, "{b:?}");
        }
        let stand = Situation { throttle: 0.0, speed: 0.0, ..situation() };
        assert!(split(&with(HybridStrategy::PureIce), &stand, best).engine_on);
        assert!(!split(&with(HybridStrategy::StartStop), &stand, best).engine_on);
    }

    #[test]
    fn braking_the_full_hybrid_runs_its_engine_as_a_request_of_zero_would() {
        let p = with(HybridStrategy::FullHybrid);
        let braking = |soc: f64| {
            let s = Situation { throttle: 0.0, brake_force: 100.0, soc, ..situation() };
            let driving = Situation { throttle: 1e-9, brake_force: 0.0, ..s };
            (split(&p, &s, best), split(&p, &driving, best))
        };
        // SOC 0.603: T_PEmax = 60 N m x 0.06 = 3.6 N m, above the transition band's width: a
        // request of zero is electric, and so is braking
        let (b, d) = braking(0.603);
        assert!((b.electric_limit - 3.6).abs() < 1e-9, "{}", b.electric_limit);
        assert!(!b.engine_on && !d.engine_on);
        // a little less charge: a request of zero is in the band, the engine takes a share, and
        // braking it runs on, so that it neither stops nor starts where the force changes sign
        let (b, d) = braking(0.602);
        assert!(b.electric_limit > 0.0 && b.electric_limit < p.delta_linear);
        assert!(b.engine_on && d.engine_on && d.engine > 0.0);
    }

    #[test]
    fn the_full_hybrid_moves_the_engine_to_its_best_point_within_ab() {
        // T_req 40 with 70 N m at best efficiency: the engine gives 70, the motor brakes 30 (charging).
        let s = split(&with(HybridStrategy::FullHybrid), &Situation { soc: 0.6, ..situation() }, best);
        assert!(s.engine_on && s.electric_limit == 0.0);
        assert_eq!((s.engine, s.motor), (70.0, -30.0));
        // a motor that may brake only 10 N m bounds the segment at B = T_req + 10
        let s = split(
            &with(HybridStrategy::FullHybrid),
            &Situation { soc: 0.6, motor_min: -10.0, ..situation() },
            best,
        );
        assert_eq!((s.engine, s.motor), (50.0, -10.0));
    }

    #[test]
    fn full_electric_below_t_pe_max_with_the_linear_transition() {
        let p = with(HybridStrategy::FullHybrid);
        // SOC 0.7 and 36 km/h: T_PEmax = 60 N m
        let low = split(&p, &Situation { throttle: 0.5, ..situation() }, best);
        assert_eq!(low.electric_limit, 60.0);
        assert!(!low.engine_on && low.motor == 40.0 && low.engine == 0.0);
        // 1 N m into the 3 N m transition: the engine at 2/3 of its best point
        let t = split(&p, &Situation { throttle: 59.0 / 80.0, ..situation() }, best);
        assert!((t.requested - 59.0).abs() < 1e-12);
        // AB is [0, 80] (the motor can give or take 60 N m): the best point, 70 N m, times 2/3
        let engine = 70.0 * (1.0 - 1.0 / 3.0);
        assert!(t.engine_on && (t.engine - engine).abs() < 1e-9, "{t:?}");
        assert!((t.engine + t.motor - 59.0).abs() < 1e-9);
        // above 50 km/h no electric mode
        let fast = split(&p, &Situation { speed: 60.0 / 3.6, ..situation() }, best);
        assert!(fast.engine_on && fast.electric_limit == 0.0);
        // a highest speed of 0: no full-electric mode at all
        let off = SplitParameters { electric_speed: Ramp::new(0.0, 0.0), ..p };
        let none = split(&off, &Situation { throttle: 0.2, ..situation() }, best);
        assert!(none.engine_on && none.electric_limit == 0.0);
    }

    #[test]
    fn regeneration_first_then_the_friction_brakes() {
        let b = Situation { throttle: 0.0, brake_force: 3000.0, ..situation() };
        let r = split(&with(HybridStrategy::FullHybrid), &b, best);
        // at the crankshaft: 3000 N * 0.95 / 20 = 142.5 N m wanted; the engine is off (electric
        // mode) but turning: -8 N m; the motor -60; the rest at the wheels.
        assert_eq!(r.motor, -60.0);
        assert!(!r.engine_on);
        assert!((r.brakes - (3000.0 - 68.0 * 20.0 / 0.95)).abs() < 1e-9, "{r:?}");
        let n = split(&with(HybridStrategy::FullHybridNoRegeneration), &b, best);
        assert_eq!(n.motor, 0.0);
        assert!((n.brakes - (3000.0 - 8.0 * 20.0 / 0.95)).abs() < 1e-9);
    }

    #[test]
    fn the_simple_hybrid_starts_electric_then_runs_the_engine_alone() {
        let p = with(HybridStrategy::SimpleHybrid);
        let start = split(&p, &Situation { started_since_stop: false, ..situation() }, best);
        assert!(!start.engine_on && start.motor == 40.0);
        let later = split(&p, &situation(), best);
        assert!(later.engine_on && later.engine == 40.0 && later.motor == 0.0);
    }
}
