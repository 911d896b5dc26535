//! The small urban full-electric car of thesis chapter 2: one degree of freedom (equations
//! 2.2.1, 2.2.2), one or two analytic motors on one shaft (the Motor FMU's model, unchanged),
//! a transmission ratio, the PI driver of section 2.4 and its torque split, friction brakes,
//! an ideal DC bus or the Battery FMU's pack, and every energy booked.
//!
//! The car itself (reference, driver, split, brakes, road, books) is `vehicle::electric_car`,
//! shared with the ElectricChassis FMU of the composite car; its numerics are stated there.

use crate::cases::{Case, Shape::*, Signal, Value};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::models::battery::BatteryFmu;
use crate::models::motor::MotorFmu;
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::dc_link::DcLink;
use crate::vehicle::electric_car::*;
use crate::vehicle::ledger::Balance;
use crate::vehicle::machine::{PowerWindow, ShaftMachine, Surroundings};
use crate::vehicle::mission::Mission;
use crate::vehicle::motors::{MotorChoice, Slot, MOTOR_OUTPUTS};
use crate::vehicle::reference::CYCLE_RESOURCES;
use crate::{enumeration, part, real};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

pub use crate::vehicle::electric_car::TorqueSplit;

/// The car: the shared electric car (`vehicle::electric_car`) with Motor FMU models in its two
/// motor places and an ideal bus or the Battery FMU's pack behind them.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ElectricVehicle {
    pub motors: [Slot; 2],
    pub dc: DcLink,
    /// Initial temperature of the motors.
    pub theta0: f64,
    pub car: ElectricCar,
}

impl Default for ElectricVehicle {
    fn default() -> Self {
        ElectricVehicle {
            motors: [Slot::new(MotorChoice::Tmk0175_100), Slot::new(MotorChoice::None)],
            dc: DcLink::default(),
            theta0: ZERO_CELSIUS + 20.0,
            car: ElectricCar::default(),
        }
    }
}

impl ElectricVehicle {
    fn active_motors(&self) -> impl Iterator<Item = &MotorFmu> {
        self.motors.iter().filter_map(Slot::active)
    }

    /// The books over the run so far: what the bus gave against where it went.
    pub fn balance(&self) -> Balance {
        let mut b = Balance::default();
        self.car.road_terms(b.supplied("bus", self.car.ledger.bus.energy));
        for m in self.active_motors() {
            b.spent("motor losses", m.total.losses()).spent("motor magnetic", m.out.e_magnetic);
        }
        b
    }
}

static VARS: LazyLock<Vec<Var<ElectricVehicle>>> = LazyLock::new(|| {
    type V = ElectricVehicle;
    // The car's battery.* variables are the Battery FMU's own (the pack of dcBus = battery).
    let battery = |name| Var::child("battery", part!(V, dc.battery), BatteryFmu::variables(), name);
    // EMk.* are the Motor FMU's variables of motor place k.
    fn place(k: usize) -> crate::variables::Part<V, MotorFmu> {
        if k == 0 {
            part!(V, motors[0]: Slot => motor)
        } else {
            part!(V, motors[1]: Slot => motor)
        }
    }
    fn motor(k: usize, prefix: &str, names: &[&str]) -> Vec<Var<V>> {
        Var::children(prefix, place(k), MotorFmu::variables(), names)
    }
    fn peak_temperature(k: usize) -> Var<V> {
        let var = if k == 0 {
            Var::<V>::real("EM1.maxTemperature", |v| v.motors[0].peak_temperature, |_, _| {})
        } else {
            Var::<V>::real("EM2.maxTemperature", |v| v.motors[1].peak_temperature, |_, _| {})
        };
        var.output().display(&KELVIN, "degC").describe("Highest temperature of the motor so far")
    }
    let car = |group: &str| Var::group("", part!(V, car), &CAR, group);
    let mut v = vec![
        enumeration!(V, "EM1", motors[0].choice).parameter().describe("Motor EM1"),
        enumeration!(V, "EM2", motors[1].choice).parameter().describe("Motor EM2, on the same shaft"),
    ];
    v.extend(car(groups::PARAMETERS));
    v.push(
        real!(V, "dcVoltage", dc.v_dc)
            .parameter()
            .unit(&VOLT)
            .range(1.0, 10000.0)
            .describe("Voltage of the ideal DC bus (the thesis' infinite battery), mono-phase equivalent"),
    );
    v.extend(car(groups::DRIVER));
    v.extend(vec![
        real!(V, "theta0", theta0).parameter().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Initial temperature of the motors"),
        enumeration!(V, "dcBus", dc.kind).parameter()
            .describe("Ideal DC bus at dcVoltage, or the Tremblay battery"),
        battery("SOC0"),
        battery("pack.nSeries"),
        battery("pack.nParallel"),
        real!(V, "battery.voltageScale", dc.voltage_scale).parameter().unit(&ONE).range(0.01, 100.0)
            .describe("Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)"),
    ]);
    v.extend(car(groups::MISSION_AND_INPUTS));
    v.extend(car(groups::OUTPUTS));
    v.extend(vec![
        battery("SOC"),
        battery("voltage"),
        real!(V, "battery.current", dc.battery.current)
            .output()
            .unit(&AMPERE)
            .describe("Battery current over the last internal step, positive discharging"),
        battery("temperature"),
        battery("energyLoss"),
    ]);
    v.extend(car(groups::CALCULATED));
    for (k, prefix) in [(0, "EM1"), (1, "EM2")] {
        v.extend(Var::group(prefix, place(k), MotorFmu::variables(), crate::models::motor::CUSTOM));
    }
    for (k, prefix) in [(0, "EM1"), (1, "EM2")] {
        v.extend(motor(k, prefix, &MOTOR_OUTPUTS[..7]));
        v.push(peak_temperature(k));
        v.extend(motor(k, prefix, &MOTOR_OUTPUTS[7..]));
    }
    v.extend(car(groups::SHAFT));
    v.extend(car(groups::STEP));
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
        documentation: include_str!("electric_vehicle.html"),
        resources: CYCLE_RESOURCES,
    };

    /// The default NEDC over a hill and a cold spell, then the 0-60 km/h mission of section 2.5.
    const CASES: &'static [Case] = &[
        Case {
            name: "nedc-hill",
            description: "ElectricVehicle (configuration 1): the NEDC with a 3 % hill from 300 s to 500 s and the ambient falling from 20 to 0 degC",
            start: 0.0,
            stop: 1180.0,
            step: 1.0,
            parameters: &[],
            inputs: &[
                Signal { name: "grade", shape: Ramps, points: &[(300.0, 0.0), (350.0, 0.03), (450.0, 0.03), (500.0, 0.0)] },
                Signal { name: "ambientTemperature", shape: Ramps, points: &[(0.0, 293.15), (1180.0, 273.15)] },
            ],
            outputs: &[
                "speed", "distance", "EM1.torque", "EM1.temperature", "busPower", "energyBus", "energyDrag",
                "kineticEnergy", "traceErrorMax", "consumption",
            ],
        },
        Case {
            name: "acceleration",
            description: "ElectricVehicle (configuration 1): mission 'acceleration', full request from standstill on a flat road",
            start: 0.0,
            stop: 20.0,
            step: 0.05,
            parameters: &[("mission", Value::Integer(Mission::Acceleration as i32))],
            inputs: &[],
            outputs: &[
                "speed", "acceleration", "EM1.torque", "EM1.current", "EM1.temperature", "busPower", "energyBus",
                "mission.time0to60",
            ],
        },
    ];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if self.motors.iter().all(|s| s.choice == MotorChoice::None) {
            return Err("EM1 and EM2 are both 'none': the car needs a motor".into());
        }
        let omega = self.car.start_run(env)?;
        let (mut j_motors, mut motor_mass) = (0.0, 0.0);
        self.car.k_request = 0.0;
        // Each current loop starts holding the back-EMF of the initial speed.
        let at = Surroundings {
            omega,
            v_dc: self.dc.v_dc,
            power: PowerWindow::UNLIMITED,
            ambient: self.car.ambient,
        };
        for (k, s) in self.motors.iter_mut().enumerate() {
            s.initialize(self.theta0, self.car.internal_step, at, env)
                .map_err(|e| format!("EM{}: {e}", k + 1))?;
            j_motors += s.inertia();
            if let Some(m) = s.active() {
                motor_mass += m.data.mass;
                // The driver's current request is in amperes of the first motor.
                if self.car.k_request == 0.0 {
                    self.car.k_request = m.data.k_m;
                }
            }
        }
        self.dc.initialize(self.car.ambient, env)?;
        let stiffness = self.active_motors().map(|m| m.data.k_m * m.data.k_m / m.data.r_a0).sum();
        self.car.finish_start(j_motors, motor_mass, stiffness);
        for s in self.motors.iter_mut() {
            s.motor.internal_step = self.car.step;
        }
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        for s in self.motors.iter_mut().filter(|s| s.choice != MotorChoice::None) {
            s.motor.update_outputs();
        }
        self.car.update_outputs();
    }

    fn max_internal_step(&self) -> f64 {
        self.car.host_step()
    }

    fn nominal_step(&self) -> f64 {
        self.car.step
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        self.car.drive_over(&mut self.motors, &mut self.dc, t, h, env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Resources;
    use crate::physics::pm_motor::PiGains;
    use crate::test_support::repository_root;
    use crate::vehicle::dc_link::DcBus;
    use crate::vehicle::machine::Bus;
    use crate::vehicle::reference::{Cycle, SpeedSource};

    fn env() -> Resources {
        Resources(repository_root().join("data/cycles"))
    }

    fn car(f: impl FnOnce(&mut ElectricVehicle)) -> ElectricVehicle {
        crate::model::initialized(&env(), f).unwrap()
    }

    /// Drives on from the model's own clock to `until`.
    fn drive(v: &mut ElectricVehicle, until: f64) {
        let (dt, t0) = (v.car.step, v.car.now);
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
    fn a_car_at_rest_holds_no_current_and_draws_nothing_at_every_step() {
        // The NYCC stands from 90 s to 95 s after a stop. With the motor's dry friction as a bare
        // sign(w) T_0, every other step there held T_0 / K_m = 0.05 A against a mid-step speed of
        // 1e-11 rad/s (a cycle of two steps); with it continuous through rest, the current decays
        // and stays gone.
        let mut v = car(|v| v.car.reference.cycle_choice = Cycle::Nycc);
        drive(&mut v, 91.0);
        let e0 = v.car.ledger.bus.energy;
        while v.car.now < 95.0 - 1e-9 {
            let t = v.car.now;
            v.step(t, v.car.step, &env()).unwrap();
            let m = v.active_motors().next().unwrap();
            assert_eq!(v.car.driveline.omega, 0.0, "at {t} s");
            assert!(m.arm.i1.abs() < 1e-6, "at {t} s: {} A", m.arm.i1);
        }
        let drawn = v.car.ledger.bus.energy - e0;
        assert!(drawn.abs() < 1e-6, "{drawn} J drawn standing");
    }

    #[test]
    fn energy_balance_over_the_nedc() {
        let mut v = car(|_| {});
        drive(&mut v, 1180.0);
        let l = &v.car.ledger;
        let motors: f64 = v.active_motors().map(|m| m.total.losses()).sum();
        let magnetic: f64 = v.active_motors().map(|m| 0.5 * m.data.l_a * m.arm.i1 * m.arm.i1).sum();
        let rhs = l.drag.energy
            + l.rolling.energy
            + l.grade.energy
            + l.friction.energy
            + motors
            + v.car.out.kinetic
            + magnetic;
        let scale = l.bus_drawn;
        println!(
            "bus {} drawn {} rhs {} residual {:.3e}",
            l.bus.energy,
            l.bus_drawn,
            rhs,
            (l.bus.energy - rhs) / scale
        );
        assert!(((l.bus.energy - rhs) / scale).abs() < 1e-4, "{} vs {rhs}", l.bus.energy);
        // The model's own books say the same.
        let books = v.balance();
        assert!((books.residual() - (l.bus.energy - rhs)).abs() < 1e-9 * scale, "{books}");
        // The thesis' low-gain driver lags the cycle a little: short of its 11.013 km by no more
        // than the trace error allows, int |v - v_ref| dt <= T rms(v - v_ref) (Cauchy-Schwarz).
        let rms = (l.error_sq_time / l.time).sqrt();
        let short = 11_013.0 - l.distance;
        println!("distance {:.1} m, {short:.1} m short, bound {:.1} m", l.distance, l.time * rms);
        assert!(short > 0.0 && short <= l.time * rms, "{} m", l.distance);
    }

    #[test]
    fn at_the_automatic_step_every_configuration_and_ratio_is_within_5e_4_of_a_1_ms_run() {
        // The six configurations of section 2.6 at tau_T 2.5, 4.5 and 7, on the FTP-75 and the
        // NYCC: the automatic step (0.1 s for configuration 1 at tau_T 4.5, 1/16 s for two
        // TMK0175-100 at tau_T 7, tau_v / 2 = 54 ms) keeps the consumption within 5e-4 of a 1 ms
        // run (measured over these and the NEDC and JPN 15 at tau_T 2.5 to 7: 2.7e-4 at worst,
        // examples/ev_step_error.rs; beyond the study, 1e-3 at 14 and 2.3e-3 at 20, where the fine
        // runs themselves part by 6e-4). With the driver acting on the error at the step's start
        // (first order) these errors were 1e-3 to 3e-2.
        use MotorChoice::{None as No, Tmk0175_050 as A, Tmk0175_100 as B};
        use TorqueSplit::{Em1First as S1, Proportional as S2};
        let configurations = [(B, No, S1), (A, B, S1), (B, A, S1), (B, B, S1), (B, A, S2), (B, B, S2)];
        for (em1, em2, split) in configurations {
            for ratio in [2.5, 4.5, 7.0] {
                for (cycle, duration) in [(Cycle::Ftp75, 1874.0), (Cycle::Nycc, 598.0)] {
                    let run = |h: f64| {
                        let mut v = car(|v| {
                            v.motors[0].choice = em1;
                            v.motors[1].choice = em2;
                            v.car.strategy = split;
                            v.car.driveline.ratio = ratio;
                            v.car.reference.cycle_choice = cycle;
                            v.car.internal_step = h;
                        });
                        let step = v.car.step;
                        crate::model::step_over(&mut v, 0.0, duration, &env()).unwrap();
                        v.update_outputs();
                        (step, v.car.out.wh_per_km_net, v.car.out.wh_per_km_drawn)
                    };
                    let (step, net, drawn) = run(0.0);
                    let (_, net_ref, drawn_ref) = run(1e-3);
                    let error =
                        ((net - net_ref) / net_ref).abs().max(((drawn - drawn_ref) / drawn_ref).abs());
                    let what = format!("{em1:?} + {em2:?} {split:?}, tau_T {ratio}, {cycle:?}: step {step} s, {error:.1e} from 1 ms");
                    println!("{what}");
                    if (em2, ratio) == (No, 4.5) {
                        assert_eq!(step, 0.1, "{what}");
                    }
                    if (em1, em2, ratio) == (B, B, 7.0) {
                        assert_eq!(step, 0.0625, "{what}");
                    }
                    assert!(error < 5e-4, "{what}");
                }
            }
        }
    }

    #[test]
    fn configuration_1_follows_the_nedc_within_2_kmh_where_the_motor_is_not_at_a_limit() {
        let mut v = car(|v| v.car.driveline.ratio = 4.5);
        let dt = v.car.step;
        let (mut worst, mut checked) = (0.0f64, 0);
        let n = (1180.0 / dt) as usize;
        for k in 0..n {
            let t = k as f64 * dt;
            let m = &v.motors[0].motor;
            // at a limit to a hundredth of a newton metre: at the voltage limit the current follows
            // a bound that moves with the copper's resistance from step to step (a few mN m behind)
            let at_limit = m.out.torque >= m.out.max_torque - 1e-2 || m.out.torque <= m.out.min_torque + 1e-2;
            let err =
                (v.car.driveline.omega * v.car.driveline.radius_over_ratio() - v.car.reference_at(t)).abs();
            if !at_limit {
                worst = worst.max(err);
                checked += 1;
            }
            v.step(t, dt, &env()).unwrap();
        }
        println!("worst trace error off the limits: {:.3} km/h, {checked} of {n} samples", worst * 3.6);
        assert!(worst * 3.6 < 2.0, "{} km/h", worst * 3.6);
        // the limits are the exception (hard accelerations and brakings): most samples are checked
        assert!(checked as f64 > 0.9 * n as f64, "only {checked} of {n} samples off the limits");
    }

    #[test]
    fn missions_of_section_2_5_with_configuration_1() {
        let run_at = |mission: Mission, until: f64, ratio: f64| {
            let mut v = car(|v| {
                v.car.mission = mission;
                v.car.driveline.ratio = ratio;
            });
            drive(&mut v, until);
            v
        };
        let run = |mission: Mission, until: f64| run_at(mission, until, 4.5);
        let accel = run(Mission::Acceleration, 30.0);
        // Up to 60 km/h the motor is current-limited (the back-EMF at 227 rad/s leaves the 850 V
        // bus far above R i), so the car follows dv/dt = ((Km (iPeak - i2) - T_loss) tau / r -
        // F_road) / m_eq, integrated here with RK4 at 1 ms (exact to 1e-9 s). The FMU's time, the
        // crossing found inside its step on a linear speed, converges with its step to 3 ms
        // below this envelope (measured: 7.5920 s at 1 ms, 7.5864 s at its automatic 0.1 s, the
        // envelope 7.5950 s): within 0.01 s of it.
        let envelope = {
            let (d, dl) = (&accel.motors[0].motor.data, &accel.car.driveline);
            let rt = dl.radius_over_ratio();
            let m_eq = dl.j_eq / (rt * rt);
            let a = |v: f64| {
                let w = v / rt;
                let t = d.k_m * (d.i_peak - d.iron_current(w)) - d.loss_torque(w);
                (t / rt - dl.car.resistances(v, 0.0).total()) / m_eq
            };
            let (mut v, mut t, h) = (0.0, 0.0, 1e-3);
            while v < 60.0 / 3.6 {
                let (k1, k2) = (a(v), a(v + 0.5 * h * a(v)));
                let (k3, k4) = (a(v + 0.5 * h * k2), a(v + h * a(v + 0.5 * h * k2)));
                let v1 = v + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                if v1 >= 60.0 / 3.6 {
                    t += h * (60.0 / 3.6 - v) / (v1 - v);
                }
                (v, t) = (v1, if v1 >= 60.0 / 3.6 { t } else { t + h });
            }
            t
        };
        let late = accel.car.results.t60 - envelope;
        println!("0-60 km/h {:.3} s, envelope {envelope:.3} s", accel.car.results.t60);
        assert!(late.abs() < 0.01, "{} s against the envelope's {envelope} s", accel.car.results.t60);
        let top = run(Mission::MaxSpeed, 300.0);
        println!(
            "max speed {:.1} km/h, steady {:.1} km/h",
            top.car.results.max_speed * 3.6,
            top.car.results.steady_speed * 3.6
        );
        assert!(
            top.car.results.max_speed * 3.6 > 100.0
                && top.car.results.steady_speed > 0.9 * top.car.results.max_speed
        );
        // At tau = 4.5 the motor's 164 N m give 2236 N at the wheels, less than the 2316 N of a
        // 25 % slope: no hill start. At tau = 6 (2982 N) it starts and holds 30 km/h.
        let weak = run_at(Mission::HillStart, 200.0, 4.5);
        assert!(
            weak.car.results.held == 0.0 && weak.car.results.max_speed < 1.0 / 3.6,
            "{}",
            weak.car.results.max_speed
        );
        let start = run_at(Mission::HillStart, 200.0, 6.0);
        println!("hill start at tau 6: held {:.0} s", start.car.results.held);
        assert!(start.car.results.held >= 60.0, "{}", start.car.results.held);
    }

    #[test]
    fn a_climb_the_powertrain_cannot_hold_ends_at_theta_max_with_the_speed_falling() {
        // Thesis Figure 2.6.1a: the small motor alone on the 15 % hill at 50 km/h. At tau = 8 it
        // climbs with 60 of its 80 N m, but 20 kW is above its 15.9 kW thermal rating.
        let mut v = car(|v| {
            v.car.mission = Mission::HillTravel;
            v.motors[0].choice = MotorChoice::Tmk0175_050;
            v.car.driveline.ratio = 8.0;
        });
        drive(&mut v, 55.0);
        let early = v.car.out.speed;
        drive(&mut v, 1500.0);
        let m = &v.motors[0].motor;
        println!(
            "50 km/h at 15 %: {:.1} km/h after 55 s, {:.1} km/h after 1500 s, {:.1} degC",
            early * 3.6,
            v.car.out.speed * 3.6,
            m.theta - ZERO_CELSIUS
        );
        assert!(early > 0.97 * 50.0 / 3.6, "it reaches 50 km/h cold: {}", early * 3.6);
        // The temperature ends in the derating band below thetaMax, never above it ...
        assert!(
            m.theta >= m.theta_max - m.delta_theta && m.theta <= m.theta_max + 1e-6,
            "{}",
            m.theta - ZERO_CELSIUS
        );
        assert!(v.motors[0].peak_temperature <= m.theta_max + 1e-6);
        // ... and the speed has fallen to what the derated motor can hold.
        assert!(
            v.car.out.speed < 0.6 * early && v.car.out.speed > 0.0,
            "{} then {}",
            early * 3.6,
            v.car.out.speed * 3.6
        );
    }

    #[test]
    fn on_the_battery_the_bus_energy_is_what_the_pack_delivers() {
        let mut v = car(|v| v.dc.kind = DcBus::Battery);
        drive(&mut v, 1180.0);
        let b = &v.dc.battery;
        // What the pack delivered at its terminals is the bus energy, returned energy counted
        // with 'regeneration' (1 by default); the current is solved with the open-circuit voltage
        // at each step's start, which drifts by about 1e-7 of itself over a step.
        assert!(
            ((b.energy_terminal - v.car.ledger.bus_accounted) / v.car.ledger.bus_drawn).abs() < 1e-6,
            "{} vs {}",
            b.energy_terminal,
            v.car.ledger.bus_accounted
        );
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
            let mut v = car(|v| v.motors[0].choice = MotorChoice::Custom);
            drive(&mut v, 300.0);
            v
        };
        assert_eq!(preset.car.ledger.bus.energy.to_bits(), custom.car.ledger.bus.energy.to_bits());
        assert_eq!(preset.car.driveline.omega.to_bits(), custom.car.driveline.omega.to_bits());
        let mut bad = ElectricVehicle::default();
        bad.motors[1].choice = MotorChoice::Custom;
        bad.motors[1].motor.custom.k_m = 0.0;
        let e = bad.initialize(&env()).unwrap_err();
        assert!(e.starts_with("EM2:") && e.contains("Km"), "{e}");
    }

    #[test]
    fn consumption_counts_returned_energy_times_regeneration_and_the_rms_is_a_root_mean_square() {
        // With the ideal bus the motors do not depend on `regeneration`: consumption is linear in
        // it, between the no-regeneration and the full-regeneration figures.
        let run = |regeneration: f64| {
            let mut v = car(|v| v.car.regeneration = regeneration);
            let (dt, mut sq, mut n) = (v.car.step, 0.0, 0usize);
            for k in 0..(400.0 / dt) as usize {
                let t = k as f64 * dt;
                let e = v.car.driveline.omega * v.car.driveline.radius_over_ratio() - v.car.reference_at(t);
                sq += e * e;
                n += 1;
                v.step(t, dt, &env()).unwrap();
            }
            v.update_outputs();
            (v.car.out.clone(), (sq / n as f64).sqrt())
        };
        let (none, _) = run(0.0);
        let (half, rms) = run(0.5);
        let (full, _) = run(1.0);
        assert_eq!(none.wh_per_km_net, none.wh_per_km_drawn);
        assert_eq!(full.wh_per_km_net, full.wh_per_km_full);
        let mean = 0.5 * (none.wh_per_km_net + full.wh_per_km_net);
        assert!((half.wh_per_km_net - mean).abs() < 1e-12 * mean, "{} against {mean}", half.wh_per_km_net);
        assert!(full.wh_per_km_net < 0.9 * none.wh_per_km_net, "the ECE part of the NEDC regenerates");
        // The RMS trace error from the samples the test saw (equal steps, so time-weighted alike).
        assert!((half.error_rms - rms).abs() < 1e-12 * rms, "{} against {rms}", half.error_rms);
        // The powertrain efficiency is the useful work and stored energy over the net bus energy.
        let l = {
            let mut v = car(|_| {});
            drive(&mut v, 400.0);
            v
        };
        let useful = l.car.ledger.drag.energy
            + l.car.ledger.rolling.energy
            + l.car.ledger.grade.energy
            + l.car.ledger.friction.energy
            + l.car.out.kinetic;
        assert!((l.car.out.efficiency - useful / l.car.ledger.bus.energy).abs() < 1e-12);
        assert!(l.car.out.efficiency > 0.5 && l.car.out.efficiency < 1.0, "{}", l.car.out.efficiency);
    }

    #[test]
    fn a_pack_too_small_for_the_demand_holds_the_car_back_at_its_window() {
        // One cell behind the 80 N m start: its window is its 6.5 A rating, about 24 W (E^2 / 4R
        // is about 100 W), and the motor draws what the window allows over each step, so the
        // car crawls instead of asking the impossible.
        let mut v = car(|v| {
            v.dc.kind = DcBus::Battery;
            v.dc.battery.n_series = 1;
            v.dc.battery.n_parallel = 1;
        });
        let dt = v.car.step;
        let mut worst = 0.0f64;
        for k in 0..(100.0 / dt) as usize {
            let window = v.dc.battery.window;
            v.step(k as f64 * dt, dt, &env()).unwrap();
            let b = &v.dc.battery;
            worst = worst.max(b.power / window.max);
            assert!(b.voltage >= 0.5 * b.ocv * (1.0 - 1e-6), "{} V of {} V", b.voltage, b.ocv);
            assert!(b.current <= window.i_max * (1.0 + 1e-3), "{} A against {} A", b.current, window.i_max);
        }
        v.update_outputs();
        // the window's edge, reached within what the step's current moves (its bound is steady)
        assert!(worst <= 1.0 + 1e-3 && worst > 0.9, "{worst} of the window");
        assert!(v.car.out.speed < 0.5 * v.car.out.reference.max(1.0) && v.car.ledger.distance > 0.0);
    }

    #[test]
    fn the_grade_input_is_a_slope_as_declared() {
        // grade is declared in unit 1 with display unit %: 0.1 is a 10 % slope, whose force on
        // the car is m g sin(atan 0.1). (It was once read as percent, a slope a hundred times less.)
        let mut v = car(|v| {
            v.car.reference.source = SpeedSource::Input;
            v.car.reference.input = 30.0 / 3.6;
            v.car.grade = 0.1;
        });
        drive(&mut v, 1.0);
        let m = v.car.driveline.car.mass;
        let force = v.car.ledger.grade.power / v.car.out.speed.max(1e-9);
        let exact = m * crate::physics::road_load::G * 0.1f64.atan().sin();
        // The grade force is booked at the mid-step speed, the speed read at the step's end: they
        // differ by the step's acceleration times dt / 2, well under 1 %.
        assert!((force - exact).abs() < 0.01 * exact, "{force} N against {exact} N");
    }

    #[test]
    fn flat_coast_down_from_50_kmh_matches_the_closed_form() {
        let mut v = car(|v| {
            v.car.reference.source = SpeedSource::Input;
            v.car.reference.input = 50.0 / 3.6;
            v.car.driver.kp = 0.0;
            v.car.driver.ki = 0.0;
        });
        let m_eq = v.car.driveline.j_eq
            / (v.car.driveline.radius_over_ratio() * v.car.driveline.radius_over_ratio());
        // With the thesis' 100 Hz current loop and no torque requested, the loop lags the falling
        // back-EMF by about 0.01 A: a residual 0.02 N m that makes the coast 0.5 % longer at 60 s.
        // This test is about the vehicle, so the motor's loop is made near-ideal (2 kHz; its
        // exact solution takes any step).
        let m = &mut v.motors[0].motor;
        m.gains = PiGains::for_bandwidth(&m.data, 2000.0);
        for until in [10.0, 30.0, 60.0, 90.0] {
            drive(&mut v, until);
            let exact = v.car.driveline.car.coast_down(50.0 / 3.6, until, m_eq);
            let tolerance = 1e-3 * 50.0 / 3.6; // 0.1 % of the initial speed
            assert!(
                (v.car.out.speed - exact).abs() < tolerance,
                "t = {until}: {} vs {exact}",
                v.car.out.speed
            );
        }
    }

    #[test]
    fn at_its_voltage_limit_on_a_sagging_pack_the_motor_holds_a_steady_torque() {
        // At the top of the EUDC the TMK0175-100 at tau 4.5 is voltage-limited: its draw follows
        // the bus voltage (Km / Ra = 4 N m per volt) and the pack's resistance seen by the
        // armature is several times the armature's own. Holding the pack's voltage of the last
        // step made the torque swing between -90 and +155 N m from one 20 ms step to the next;
        // with the bus voltage balanced against the motors' draw it settles, and the voltage the
        // inverter was held at is the one the pack then had.
        let mut v = car(|v| v.dc.kind = DcBus::Battery);
        let dt = v.car.step;
        let (mut prev, mut swing, mut mismatch, mut capability) = (0.0, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..(1128.0 / dt).round() as usize {
            let t = k as f64 * dt;
            v.step(t, dt, &env()).unwrap();
            let m = &v.motors[0].motor;
            if t >= 1110.0 {
                swing = swing.max((m.out.torque - prev).abs());
                mismatch = mismatch.max((m.v_dc - v.dc.voltage()).abs() / m.v_dc);
                capability = capability.max(m.out.max_torque);
                let speed = v.car.driveline.omega * v.car.driveline.radius_over_ratio();
                assert!(speed < v.car.reference_at(t + dt), "the car keeps up at {t} s");
            }
            prev = m.out.torque;
        }
        println!(
            "1110-1128 s: torque changes at most {swing:.3} N m a step, held voltage within {mismatch:.2e}"
        );
        // the car is held back by the voltage limit there (below its reference, with a torque
        // capability far below the 164 N m peak), and its torque moves with speed and SOC only
        assert!(capability < 100.0, "not at the voltage limit: {capability} N m available");
        assert!(swing < 1.0, "{swing} N m in one step");
        // the pack's voltage moves within a step as its state does, by 1e-5 of itself at most
        assert!(mismatch < 1e-4, "{mismatch}");
    }
}
