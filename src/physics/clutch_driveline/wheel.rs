//! Option (c) of Figure 3.2.1: the wheels turn on their own, joined to the car by their tyres
//! (`physics::tyre`). The gearbox now drives the wheels' inertia alone; the tyres' force drives
//! the car against the road; the friction brakes act on the wheels, so braking too passes through
//! the tyres.
//!
//! Numerics: the tyres make the stiffest motion of the car. On the defaults the wheels ring on the
//! tyres' spring near 700 rad/s when declutched, and the slip relaxes at V / a, 1000 1/s at
//! 120 km/h. An internal step is therefore cut into sub-steps of at most 0.2 / (omega_n + V / a),
//! about 40 of them in 5 ms, each an explicit midpoint step whose speeds are then set so that
//! every body's kinetic energy changes by exactly the work booked on it at the mid-sub-step speeds
//! (the discrete gradient of the rigid driveline). The tyres' force changes with their slip, which
//! no held value over the whole step could follow; the machines' torque stays held over the whole
//! step, their work booked at the step's mid-step speed as in the other options, shared evenly
//! among the sub-steps. The books close to rounding: the work into the tyres is booked as such,
//! their deflection's energy and their slip's loss told apart from it afterwards.

use super::{Clutch, ClutchDriveline, Energies, Loads, Mid};
use crate::physics::tyre::Tyre;

/// The largest number of sub-steps in one internal step (a safeguard: the defaults need about 40).
const MAX_SUBSTEPS: usize = 100_000;

impl ClutchDriveline {
    pub(super) fn advance_on_tyres(&mut self, tyre: Tyre, loads: &Loads, mid: Mid, dt: f64) -> Energies {
        let n = self.sub_step_count(tyre, dt);
        self.sub_steps(tyre, loads, mid, dt, n)
    }

    /// The sub-steps a step of dt takes now: each at most 0.2 / (omega_n + V / a), omega_n the
    /// wheels' (and the crankshaft's when locked) natural frequency on the tyres' spring.
    fn sub_step_count(&self, tyre: Tyre, dt: f64) -> usize {
        let (r, tau, m) = (self.car.radius, self.ratio(), self.car.mass);
        let rim = if self.clutch == Clutch::Locked {
            self.wheel_mass() + self.j_p * (tau / r) * (tau / r)
        } else {
            self.wheel_mass()
        };
        let spring = self.normal_load() * tyre.slip_stiffness() / tyre.relaxation;
        let rate = (spring * (1.0 / rim + 1.0 / m)).sqrt() + self.v.max(self.wheel_v) / tyre.relaxation;
        ((dt * rate / 0.2).ceil() as usize).clamp(1, MAX_SUBSTEPS)
    }

    /// The step of dt in `n` equal sub-steps.
    fn sub_steps(&mut self, tyre: Tyre, loads: &Loads, mid: Mid, dt: f64, n: usize) -> Energies {
        let h = dt / n as f64;
        let mut e = Energies { machines: loads.crank * mid.omega * dt, ..Energies::default() };
        let crank_in = e.machines / n as f64;
        for _ in 0..n {
            self.sub_step(tyre, loads, crank_in, h, &mut e);
        }
        e
    }

    /// One sub-step of h: the machines give `crank_in` to the crankshaft.
    fn sub_step(&mut self, tyre: Tyre, loads: &Loads, crank_in: f64, h: f64, e: &mut Energies) {
        let (r, tau, jp, m, m_w) =
            (self.car.radius, self.ratio(), self.j_p, self.car.mass, self.wheel_mass());
        let (a, fz) = (tyre.relaxation, self.normal_load());
        let (w0, rim0, v0, u0) = (self.omega, self.wheel_v, self.v, self.tyre_slip);
        let f0 = fz * tyre.mu(u0);
        let brake_at = |speed: f64| if speed > 0.0 { loads.brake } else { 0.0 };

        // Mid-sub-step speeds, explicit. At rest, the car stays while the tyres and the grade do
        // not overcome rolling at rest; the wheels, while the gearbox and the tyres do not
        // overcome the brakes.
        let v_m = if self.stays_at_rest(f0, 0.0) {
            0.0
        } else {
            (v0 + 0.5 * h * (f0 - self.car.resistances_on(v0, &self.slope).total()) / m).max(0.0)
        };
        let locked = self.clutch == Clutch::Locked;
        // Locked: the shaft's acceleration and the clutch's torque at the sub-step's start.
        let (acc, t_c) = match self.clutch {
            Clutch::Locked => self.locked_dynamics(loads.crank, f0 + brake_at(rim0)),
            Clutch::Slipping => (0.0, loads.clutch),
            Clutch::Open => (0.0, 0.0),
        };
        let drive = t_c * tau * self.gearbox.factor(self.gear, t_c) / r;
        let held = rim0 <= 0.0 && drive - f0 <= loads.brake;
        let (w_m, rim_m) = if locked {
            let w = if held { 0.0 } else { (w0 + 0.5 * h * acc).max(0.0) };
            (w, w * r / tau)
        } else {
            let rim =
                if held { 0.0 } else { (rim0 + 0.5 * h * (drive - f0 - brake_at(rim0)) / m_w).max(0.0) };
            ((w0 + 0.5 * h * (loads.crank - t_c) / jp).max(0.0), rim)
        };
        let u_m = u0 + 0.5 * h * (rim0 - v0 - v0 * u0) / a;
        let f_m = fz * tyre.mu(u_m);

        // The car: the tyres' work against the road's.
        let road = self.car.resistances_on(v_m, &self.slope);
        let mut car = Energies {
            drag: road.drag * v_m * h,
            rolling: road.rolling * v_m * h,
            grade: road.grade * v_m * h,
            ..Energies::default()
        };
        let mut into_car = f_m * v_m * h;
        if v0 > 0.0 && v_m == 0.0 {
            // Predicted to stop before mid-sub-step: the forces against it take its kinetic
            // energy, each in proportion to its force now.
            let r0 = self.car.resistances_on(v0, &self.slope);
            let (drag, rolling, grade, pull) = (r0.drag, r0.rolling, r0.grade.max(0.0), (-f0).max(0.0));
            let k = 0.5 * m * v0 * v0 / (drag + rolling + grade + pull);
            (car.drag, car.rolling, car.grade, into_car) = (k * drag, k * rolling, k * grade, -k * pull);
            self.v = 0.0;
        } else {
            let twice_car = v0 * v0 + 2.0 * (into_car - car.drag - car.rolling - car.grade) / m;
            if twice_car < 0.0 {
                // Stopped within the sub-step: the forces against it did less than booked at
                // mid-sub-step speed, the tyres' pull first (the brakes act through them), as
                // the brakes of the rigid driveline, then the road's.
                let deficit = -0.5 * m * twice_car;
                let cut = deficit.min((-into_car).max(0.0));
                into_car += cut;
                Self::spend_less(&mut car, deficit - cut);
            }
            self.v = twice_car.max(0.0).sqrt();
        }

        // The wheels (and the crankshaft with them while locked): the gearbox's work against the
        // tyres and the brakes; a wheel that stops within the sub-step had less to give them.
        let mut brakes = brake_at(rim_m) * rim_m * h;
        let mut to_tyres = f_m * rim_m * h;
        if locked {
            let t_c = self.locked_dynamics(loads.crank, f_m + brake_at(rim_m)).1;
            let j = jp + m_w * (r / tau) * (r / tau);
            let gearbox = t_c * w_m * (1.0 - self.gearbox.factor(self.gear, t_c)) * h;
            e.gearbox += gearbox;
            if w0 > 0.0 && w_m == 0.0 {
                (brakes, to_tyres) = Self::stopping(0.5 * j * w0 * w0 + crank_in, loads.brake, f0);
                self.omega = 0.0;
            } else {
                let twice = w0 * w0 + 2.0 * (crank_in - gearbox - f_m * rim_m * h - brakes) / j;
                if twice < 0.0 {
                    Self::wheels_give_less(-0.5 * j * twice, &mut brakes, &mut to_tyres);
                }
                self.omega = twice.max(0.0).sqrt();
            }
            self.wheel_v = self.omega * r / tau;
            e.clutch += crank_in - 0.5 * jp * (self.omega * self.omega - w0 * w0);
        } else {
            let k = self.gearbox.factor(self.gear, t_c);
            let w_gear = rim_m * tau / r;
            let (mut through, mut slip) = (t_c * w_m * h, t_c * (w_m - w_gear) * h);
            e.gearbox += t_c * w_gear * (1.0 - k) * h;
            let crank = w0 * w0 + 2.0 * (crank_in - through) / jp;
            if crank < 0.0 {
                // The clutch drained the crankshaft: what it did not have was neither passed nor lost.
                let deficit = -0.5 * jp * crank;
                through -= deficit;
                slip -= deficit;
            }
            self.omega = crank.max(0.0).sqrt();
            if rim0 > 0.0 && rim_m == 0.0 {
                (brakes, to_tyres) = Self::stopping(0.5 * m_w * rim0 * rim0, loads.brake, f0);
                self.wheel_v = 0.0;
            } else {
                let twice = rim0 * rim0 + 2.0 * (t_c * w_gear * k * h - f_m * rim_m * h - brakes) / m_w;
                if twice < 0.0 {
                    Self::wheels_give_less(-0.5 * m_w * twice, &mut brakes, &mut to_tyres);
                }
                self.wheel_v = twice.max(0.0).sqrt();
            }
            e.clutch += through;
            e.slip += slip;
            let (s0, s1) = (w0 - rim0 * tau / r, self.omega - self.gear_speed());
            if self.clutch == Clutch::Slipping && (s1 == 0.0 || s1.signum() != s0.signum()) {
                let lock = self.lock();
                e.clutch += lock.clutch;
                e.slip += lock.slip;
            }
        }
        self.tyre_slip = u0 + h * (rim_m - v_m - v_m * u_m) / a;
        e.brakes += brakes;
        e.tyre += to_tyres - into_car;
        e.drag += car.drag;
        e.rolling += car.rolling;
        e.grade += car.grade;
    }

    /// Wheels predicted to stop before mid-sub-step: their energy `k` to the brakes and to the
    /// tyres, in proportion to their forces against the wheels (the tyres alone if none resists).
    fn stopping(k: f64, brake: f64, tyre_force: f64) -> (f64, f64) {
        let resist = tyre_force.max(0.0);
        if brake + resist > 0.0 {
            (k * brake / (brake + resist), k * resist / (brake + resist))
        } else {
            (0.0, k)
        }
    }

    /// Wheels that stop within a sub-step give `deficit` less: the brakes first, then the tyres.
    fn wheels_give_less(deficit: f64, brakes: &mut f64, to_tyres: &mut f64) {
        let cut = deficit.min(*brakes);
        *brakes -= cut;
        *to_tyres -= deficit - cut;
    }
}

#[cfg(test)]
mod tyre_tests {
    use super::*;
    use crate::physics::gearbox::Gearbox;
    use crate::physics::road_load::{CITY_CAR, G};
    use crate::physics::tyre::TyreLaw;

    fn on_tyres(law: TyreLaw, clutch: Clutch, v: f64) -> ClutchDriveline {
        let mut d = ClutchDriveline::new(CITY_CAR, Gearbox::ADVISOR_5SPD_SI);
        d.j_p = 0.12;
        d.clutch = clutch;
        d.gear = 2;
        d.tyre = Some(Tyre { law, ..Tyre::DRY_TARMAC });
        (d.v, d.wheel_v) = (v, v);
        if clutch == Clutch::Locked {
            d.omega = d.gear_speed();
        }
        d
    }

    fn stored(d: &ClutchDriveline) -> f64 {
        d.kinetic_crank() + d.kinetic_vehicle()
    }

    /// The mass at the wheels' rim: theirs, and the crankshaft's through the gears when locked.
    fn rim_mass(d: &ClutchDriveline) -> f64 {
        let through = d.ratio() / d.car.radius;
        d.wheel_mass() + if d.clutch == Clutch::Locked { d.j_p * through * through } else { 0.0 }
    }

    /// w_n^2 of the rim and the car on the tyres' spring, F_z B C D / a (1/m_rim + 1/M).
    fn natural_frequency_squared(d: &ClutchDriveline) -> f64 {
        let tyre = d.tyre.unwrap();
        let spring = d.normal_load() * tyre.slip_stiffness() / tyre.relaxation;
        spring * (1.0 / rim_mass(d) + 1.0 / d.car.mass)
    }

    /// Runs `steps` of dt with loads(d, k); returns (machines' work, every joule booked elsewhere
    /// but the stored energies).
    fn run(
        d: &mut ClutchDriveline,
        steps: usize,
        dt: f64,
        loads: impl Fn(&ClutchDriveline, usize) -> Loads,
    ) -> (f64, f64) {
        let (mut machines, mut spent) = (0.0, 0.0);
        for k in 0..steps {
            let l = loads(d, k);
            let mid = d.predict_mid(&l, dt);
            let e = d.advance(&l, mid, dt);
            machines += e.machines;
            spent += self::spent(&e);
            assert!(e.slip >= -1e-12 && e.brakes >= 0.0, "{e:?}");
        }
        (machines, spent)
    }

    /// Every joule booked but the machines' and the stored energies.
    fn spent(e: &Energies) -> f64 {
        e.slip + e.gearbox + e.drag + e.rolling + e.grade + e.brakes + e.tyre
    }

    /// One step of dt, in the module's sub-steps or in `n`; asserts that its books close to
    /// rounding.
    fn run_one_in(d: &mut ClutchDriveline, l: Loads, dt: f64, n: Option<usize>) -> Energies {
        let k0 = stored(d);
        let mid = d.predict_mid(&l, dt);
        let e = match n {
            Some(n) => d.sub_steps(d.tyre.unwrap(), &l, mid, dt, n),
            None => d.advance(&l, mid, dt),
        };
        let residual = e.machines - spent(&e) - (stored(d) - k0);
        assert!(residual.abs() < 1e-12 * k0.max(1e-12), "books off by {residual} J: {e:?}");
        e
    }

    fn run_one(d: &mut ClutchDriveline, l: Loads, dt: f64) -> Energies {
        run_one_in(d, l, dt, None)
    }

    /// The state after `steps` of dt with `loads` held, each step in `n` sub-steps, as speeds:
    /// the car's, the wheels' rim, the crankshaft's through the gears, the slip speed u V.
    fn after(mut d: ClutchDriveline, loads: Loads, steps: usize, dt: f64, n: usize) -> [f64; 4] {
        let tyre = d.tyre.unwrap();
        for _ in 0..steps {
            let mid = d.predict_mid(&loads, dt);
            d.sub_steps(tyre, &loads, mid, dt, n);
        }
        [d.v, d.wheel_v, d.omega * d.car.radius / d.ratio(), d.tyre_slip * d.v]
    }

    #[test]
    fn the_sub_steps_converge_at_second_order() {
        // Explicit midpoint speeds, then each body's speed from the work booked at them: the
        // error in the state after 10 ms falls by 4 each time the sub-step halves (3 allowed: the
        // ratio is 3.6 to 4.1 here), against 2048 sub-steps a step as the answer. Locked and
        // driving, declutched and braking, slipping; none stops or locks within the 10 ms.
        let cases = [
            (Clutch::Locked, 10.0, 0.0, Loads { crank: 60.0, clutch: 0.0, brake: 0.0 }),
            (Clutch::Open, 10.0, 0.0, Loads { crank: 0.0, clutch: 0.0, brake: 800.0 }),
            (Clutch::Slipping, 5.0, 60.0, Loads { crank: 50.0, clutch: 30.0, brake: 0.0 }),
            (Clutch::Locked, 10.0, 0.0, Loads { crank: -10.0, clutch: 0.0, brake: 1500.0 }),
        ];
        for (clutch, v, slip, loads) in cases {
            let mut d = on_tyres(TyreLaw::MagicFormula, clutch, v);
            d.omega = d.gear_speed() + slip;
            let exact = after(d.clone(), loads, 10, 1e-3, 2048);
            let err = |n| {
                let s = after(d.clone(), loads, 10, 1e-3, n);
                [0, 1, 2, 3].map(|i| (s[i] - exact[i]).abs())
            };
            let (e4, e8, e16) = (err(4), err(8), err(16));
            for i in 0..4 {
                // a speed exact to rounding (the slipping crankshaft's, under constant torques)
                // stays so
                let order = e4[i] / e8[i] > 3.0 && e8[i] / e16[i] > 3.0;
                assert!(
                    order || e4[i].max(e8[i]) < 1e-12,
                    "{clutch:?}, speed {i}: {:e} {:e} {:e} m/s",
                    e4[i],
                    e8[i],
                    e16[i]
                );
            }
        }
    }

    #[test]
    fn a_slipping_clutch_on_tyres_books_the_crankshaft_apart_step_by_step_until_it_locks() {
        // The crankshaft's own books: what the machines give less what the clutch takes is its
        // kinetic energy's change, to rounding, slipping and through the step it locks in; the
        // slip's loss is the clutch torque times the slip speed, the step's trapezoid within
        // 2e-3 of the loss at the first slip (0.2 ms steps, one sub-step each: the wheels ring on
        // the tyres at w_n h = 0.14, and the trapezoid and the midpoint differ by (w_n h)^2 / 12
        // of the ringing, 9e-4 of that loss at most in the launch); the gearbox's, exactly its
        // loss on the rest, in the direction the clutch torque sends power. A launch, the crankshaft 40 rad/s ahead and
        // driven, locking at 0.22 s; an engagement after a downshift, the crankshaft 40 rad/s
        // behind and pulled up by the clutch alone, locking when it has caught up (not before).
        for (ahead, crank, clutch) in [(40.0, 20.0, 35.0), (-40.0, 0.0, -35.0)] {
            let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Slipping, 2.0);
            d.gear = 1;
            d.omega = d.gear_speed() + ahead;
            let k_gear = d.gearbox.factor(1, clutch);
            let mut locked_in = None;
            for k in 0..10_000 {
                let (w0, gear0, crank0) = (d.omega, d.gear_speed(), d.kinetic_crank());
                let slipping = d.clutch == Clutch::Slipping;
                let e = run_one(&mut d, Loads { crank, clutch, brake: 0.0 }, 2e-4);
                let books = e.machines - e.clutch - (d.kinetic_crank() - crank0);
                assert!(books.abs() < 1e-12 * crank0, "step {k}: the crankshaft's books off by {books} J");
                if slipping && d.clutch == Clutch::Slipping {
                    let slip = 0.5 * (w0 - gear0 + d.omega - d.gear_speed());
                    assert!(slip * ahead > 0.0, "step {k}: still slipping at {slip} rad/s");
                    let at_first = (clutch * ahead * 2e-4).abs();
                    assert!((e.slip - clutch * slip * 2e-4).abs() < 2e-3 * at_first, "step {k}: {e:?}");
                    let gearbox = (e.clutch - e.slip) * (1.0 - k_gear);
                    assert!((e.gearbox - gearbox).abs() < 1e-12 * e.clutch.abs(), "step {k}: {e:?}");
                } else if slipping {
                    locked_in = Some(k);
                    assert!((w0 - gear0).abs() < 0.1, "step {k}: locked {} rad/s apart", w0 - gear0);
                }
            }
            let k = locked_in.expect("the clutch locks");
            assert!(k > 100 && d.v > 1.0, "{ahead}: locked in step {k} at {} m/s", d.v);
        }
    }

    #[test]
    fn wheels_stopping_within_a_sub_step_give_the_brakes_their_share_of_what_they_had() {
        // Wheels at 1 mm/s, the car at 1 m/s on, stop within the first sub-step of a
        // millisecond's step: under 30 kN of brakes, locked (with the crankshaft) or declutched,
        // in four sub-steps (the tyres' slip then moves by 0.03, too little to turn the wheels
        // again); locked and driven by 20 N m against 50 N of brakes and tyres resisting with
        // 11 kN (slip 0.1), in one sub-step: the step's mid-step speed, from the road load
        // alone, is not nought, nor the machines' work. What the wheels had (and the machines'
        // work of the sub-step when locked) goes to the brakes and the tyres in proportion to
        // the forces resisting them (none from tyres pushing them on); the books close.
        let cases = [
            (Clutch::Locked, 0.02, 0.0, 30_000.0, 4),
            (Clutch::Locked, -0.02, 0.0, 30_000.0, 4),
            (Clutch::Open, 0.02, 0.0, 30_000.0, 4),
            (Clutch::Open, -0.02, 0.0, 30_000.0, 4),
            (Clutch::Locked, 0.1, 20.0, 50.0, 1),
        ];
        for (clutch, u0, crank, brake, n) in cases {
            let mut d = on_tyres(TyreLaw::MagicFormula, clutch, 1.0);
            d.wheel_v = 1e-3;
            d.tyre_slip = u0;
            let mut wheels = 0.5 * d.wheel_mass() * 1e-6;
            if clutch == Clutch::Locked {
                d.omega = d.gear_speed();
                wheels += d.kinetic_crank();
            }
            let f0 = d.normal_load() * d.tyre.unwrap().mu(u0);
            let share = brake / (brake + f0.max(0.0));
            let e = run_one_in(&mut d, Loads { crank, clutch: 0.0, brake }, 1e-3, Some(n));
            assert_eq!((d.wheel_v, d.omega), (0.0, 0.0), "{clutch:?}, {u0}: {e:?}");
            assert_eq!(e.machines > 0.0, crank > 0.0, "{clutch:?}: {e:?}");
            wheels += e.machines;
            assert!(
                (e.brakes - share * wheels).abs() < 1e-12 * wheels,
                "{clutch:?}, {u0}: {e:?}, {wheels} J"
            );
            assert!(d.v > 0.9, "{clutch:?}: {} m/s", d.v);
        }
    }

    #[test]
    fn a_clutch_that_drains_the_crankshaft_passes_no_more_than_it_had() {
        // 20 N m on the crankshaft at 0.2 rad/s, the clutch taking 50: the step's mid-step
        // speed is nought, so the machines' work is, and the clutch's 50 N m drains the shaft
        // in the second of four sub-steps; the car held by its brakes, all that the shaft had is
        // lost in the clutch's slip, and no more.
        let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Slipping, 0.0);
        d.omega = 0.2;
        let tyre = d.tyre.unwrap();
        let had = d.kinetic_crank();
        let l = Loads { crank: 20.0, clutch: 50.0, brake: 3000.0 };
        let mid = d.predict_mid(&l, 0.005);
        assert_eq!(mid.omega, 0.0);
        let e = d.sub_steps(tyre, &l, mid, 0.005, 4);
        assert_eq!((d.omega, d.v, d.wheel_v, e.machines), (0.0, 0.0, 0.0, 0.0));
        assert!((e.clutch - had).abs() < 1e-15 && (e.slip - had).abs() < 1e-15, "{e:?} of {had} J");
    }

    #[test]
    fn steady_cruise_slips_by_the_road_load_over_the_slip_stiffness() {
        // A constant crank torque that balances the road load at 15 m/s: the car settles there
        // (600 s, five of its 117-s time constants M / (dF_road/dV)),
        // the tyres pass the road load, F_z B C D u = F_road (3.2.8), and u is the kinematic slip
        // of 3.2.6, w_W r / V - 1 (the relaxation equation's steady state).
        let mut d = on_tyres(TyreLaw::Linear, Clutch::Locked, 15.0);
        let target = d.car.resistances_on(15.0, &d.slope).total();
        let t = target * d.car.radius / (d.ratio() * d.gearbox.efficiency(d.gear));
        run(&mut d, 120_000, 0.005, |_, _| Loads { crank: t, clutch: 0.0, brake: 0.0 });
        let road = d.car.resistances_on(d.v, &d.slope).total();
        let bcd = Tyre::DRY_TARMAC.slip_stiffness();
        assert!((d.v - 15.0).abs() < 1e-4, "{}", d.v);
        assert!((d.tyre_force() - road).abs() < 1e-6 * road, "{} vs {road}", d.tyre_force());
        assert!((d.tyre_slip - road / (d.normal_load() * bcd)).abs() < 1e-9);
        assert!(
            (d.wheel_v / d.v - 1.0 - d.tyre_slip).abs() < 1e-9,
            "{} {}",
            d.wheel_v / d.v - 1.0,
            d.tyre_slip
        );
    }

    #[test]
    fn the_books_close_through_a_launch_a_drive_and_a_braking_to_rest() {
        for law in [TyreLaw::Linear, TyreLaw::MagicFormula] {
            let mut d = on_tyres(law, Clutch::Slipping, 0.0);
            d.gear = 1;
            d.omega = 125.0;
            // launch: the clutch passes 40 N m, a governor holds the engine near 1200 rpm; the
            // books are read while the car moves (the car's and the wheels' kinetic energies
            // apart), then after braking to rest
            let k0 = stored(&d);
            let (machines, spent) = run(&mut d, 1500, 0.005, |d, _| {
                let crank =
                    if d.clutch == Clutch::Locked { 40.0 } else { 40.0 + d.j_p * (125.0 - d.omega) / 0.1 };
                Loads { crank, clutch: 40.0, brake: 0.0 }
            });
            assert!(d.v > 5.0 && d.wheel_v != d.v, "{law:?}: {} {}", d.v, d.wheel_v);
            let residual = machines - spent - (stored(&d) - k0);
            assert!(residual.abs() < 1e-9 * machines.abs(), "{law:?}: {residual} of {machines}");
            let k1 = stored(&d);
            let (machines, spent) =
                run(&mut d, 1500, 0.005, |_, _| Loads { crank: -5.0, clutch: 0.0, brake: 3000.0 });
            assert_eq!(d.v, 0.0, "{law:?}: braked to rest");
            let residual = machines - spent - (stored(&d) - k1);
            assert!(residual.abs() < 1e-9 * k1, "{law:?}: {residual} of {k1}");
        }
    }

    #[test]
    fn the_wheels_ring_on_the_tyres_as_the_closed_form_oscillator() {
        // No road load, no torque, a lossless gearbox: with the linear law the slip obeys
        // u'' + (V/a) u' + w_n^2 u = 0 (V held: the tyres' force moves it by 0.4 %), w_n^2 =
        // F_z B C D / a (1/m_w + 1/M), m_w the wheels (and the crankshaft through tau / r when
        // locked), from u0 with u'(0) = 0 (wheels at V (1 + u0)): u = u0 e^-st (cos w_d t + s/w_d
        // sin w_d t), s = V / (2 a). The sub-steps' error is second order in h (declutched at
        // 2 m/s, 4.4e-4 at the rule's h = 2.6e-4 s, 2.8e-5 at a quarter of it), near the bound
        // the phase lag (w_n h)^2 / 24 a radian gives over T = 50 ms, u0 (w_n h)^2 / 24 w_n T,
        // with h = dt / ceil(dt (w_n + V / a) / 0.2), the module's rule (V the wheels' speed, the
        // faster): the bound is 1.3 times it.
        for (clutch, v0) in [(Clutch::Open, 2.0), (Clutch::Locked, 2.0), (Clutch::Open, 20.0)] {
            let mut d = on_tyres(TyreLaw::Linear, clutch, v0);
            (d.car.f0, d.car.k, d.car.cx) = (0.0, 0.0, 0.0);
            d.gearbox.efficiency = [1.0; 5];
            let u0 = 0.01;
            (d.tyre_slip, d.wheel_v) = (u0, v0 * (1.0 + u0));
            if clutch == Clutch::Locked {
                d.omega = d.wheel_v * d.ratio() / d.car.radius;
            }
            let tyre = d.tyre.unwrap();
            let wn2 = natural_frequency_squared(&d);
            let s = v0 / (2.0 * tyre.relaxation);
            let wd = (wn2 - s * s).sqrt();
            let (dt, mut worst) = (0.005, 0.0_f64);
            // the module's sub-steps are this rule's, from the oscillator's own frequency and the
            // faster of the wheels' and the car's speed
            let n = (dt * (wn2.sqrt() + d.wheel_v / tyre.relaxation) / 0.2).ceil();
            assert_eq!(d.sub_step_count(tyre, dt), n as usize, "{clutch:?} at {v0} m/s");
            for k in 1..=10 {
                let l = Loads::default();
                let mid = d.predict_mid(&l, dt);
                d.advance(&l, mid, dt);
                let t = k as f64 * dt;
                let exact = u0 * (-s * t).exp() * ((wd * t).cos() + s / wd * (wd * t).sin());
                worst = worst.max((d.tyre_slip - exact).abs());
            }
            let wn = wn2.sqrt();
            let h = dt / n;
            let bound = 1.3 * u0 * (wn * h).powi(2) / 24.0 * wn * 0.05;
            assert!(worst < bound, "{clutch:?} at {v0} m/s: {worst} of {u0}, bound {bound}");
        }
    }

    #[test]
    fn the_sub_step_count_is_the_rule_at_every_speed() {
        // ceil(dt (w_n + V / a) / 0.2), w_n of the wheels (with the crankshaft when locked) and
        // the car on the tyres' spring, V the faster of the wheels and the car: from rest to
        // 40 m/s in steps of 1 cm/s (the count of a 5-ms step rises by one every 1.3 m/s).
        for clutch in [Clutch::Open, Clutch::Locked] {
            let mut d = on_tyres(TyreLaw::MagicFormula, clutch, 0.0);
            let tyre = d.tyre.unwrap();
            let wn = natural_frequency_squared(&d).sqrt();
            for k in 0..4000 {
                let v = 0.01 * k as f64;
                (d.v, d.wheel_v) = if k % 2 == 0 { (v, 0.99 * v) } else { (0.99 * v, v) };
                let n = (0.005 * (wn + v / tyre.relaxation) / 0.2).ceil() as usize;
                assert_eq!(d.sub_step_count(tyre, 0.005), n, "{clutch:?} at {v} m/s");
            }
        }
    }

    #[test]
    fn on_a_grade_the_books_close_rolling_down_declutched_and_climbing_locked() {
        // The grade's work is booked with the road's: 4 % down, declutched and braking lightly;
        // 4 % up, locked, the machines driving.
        for (clutch, grade, crank, brake) in
            [(Clutch::Open, -4.0, 0.0, 100.0), (Clutch::Locked, 4.0, 60.0, 0.0)]
        {
            let mut d = on_tyres(TyreLaw::MagicFormula, clutch, 8.0);
            if clutch == Clutch::Open {
                // constant forces: a closed form for the speed
                (d.car.k, d.car.cx) = (0.0, 0.0);
            }
            d.set_grade(grade);
            let k0 = stored(&d);
            let (machines, spent) = run(&mut d, 400, 0.005, |_, _| Loads { crank, clutch: 0.0, brake });
            assert!(d.v > 0.0, "{clutch:?}: still moving");
            if clutch == Clutch::Open {
                // the car and its wheels pulled by the grade against rolling and the brakes, for
                // 2 s (the tyres' slip and their transient move the car's share: 6e-5 m/s)
                let (m, s, c) = (d.car.mass, d.slope.sin, d.slope.cos);
                let a = (-m * G * s - m * G * c * d.car.f0 - brake) / (m + d.wheel_mass());
                assert!((d.v - (8.0 + 2.0 * a)).abs() < 2e-4, "{} m/s against {}", d.v, 8.0 + 2.0 * a);
            }
            let residual = machines - spent - (stored(&d) - k0);
            assert!(residual.abs() < 1e-9 * k0, "{clutch:?} on {grade} %: {residual} of {k0}");
        }
    }

    #[test]
    fn stopping_wheels_give_their_energy_to_the_brakes_and_the_tyres_in_proportion() {
        // 90 J: brakes 300 N, the tyres resisting 600 N; tyres pushing the wheels on (a negative
        // force) take no share; with nothing resisting, the tyres take it all.
        assert_eq!(ClutchDriveline::stopping(90.0, 300.0, 600.0), (30.0, 60.0));
        assert_eq!(ClutchDriveline::stopping(90.0, 300.0, -600.0), (90.0, 0.0));
        assert_eq!(ClutchDriveline::stopping(90.0, 0.0, -600.0), (0.0, 90.0));
    }

    #[test]
    fn a_shortfall_of_the_wheels_comes_off_the_brakes_first_then_the_tyres() {
        // from 3 J booked on the brakes and 5 J into the tyres
        for (deficit, brakes, to_tyres) in [(2.0, 1.0, 5.0), (3.0, 0.0, 5.0), (4.5, 0.0, 3.5)] {
            let (mut b, mut t) = (3.0, 5.0);
            ClutchDriveline::wheels_give_less(deficit, &mut b, &mut t);
            assert_eq!((b, t), (brakes, to_tyres), "{deficit} J");
        }
    }

    #[test]
    fn a_sliding_car_that_stops_before_mid_sub_step_gives_its_energy_to_what_resists() {
        // 1 mm/s on locked, sliding wheels (slip -1): the tyres' pull back, F_z mu(-1), stops
        // it within 0.1 ms, before the first sub-step's middle; its kinetic energy goes to the
        // tyres, the rolling resistance and a climb in proportion to their forces (a descent
        // takes none: it pushes), and the books close. Flat, 10 % up, 4 % down.
        for grade in [0.0, 10.0, -4.0] {
            let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Open, 1e-3);
            d.set_grade(grade);
            (d.wheel_v, d.tyre_slip) = (0.0, -1.0);
            let pull = -d.normal_load() * d.tyre.unwrap().mu(-1.0);
            let road = d.car.resistances_on(1e-3, &d.slope);
            let e = run_one(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 30_000.0 }, 0.005);
            assert_eq!(d.v, 0.0);
            let car = 0.5 * d.car.mass * 1e-6;
            let share = car / (pull + road.rolling + road.drag + road.grade.max(0.0));
            assert!((e.rolling - share * road.rolling).abs() < 1e-12 * car, "{grade} %: {e:?}");
            assert!((e.grade - share * road.grade.max(0.0)).abs() < 1e-12 * car, "{grade} %: {e:?}");
            assert!((e.tyre - share * pull).abs() < 1e-12 * car, "{grade} %: {e:?}");
        }
    }

    #[test]
    fn wheels_that_stop_after_mid_sub_step_give_the_brakes_less_first() {
        // Wheels at 0.1 m/s on a car at 0.05, no slip yet, light brakes (half their speed gone by
        // mid-sub-step): in one sub-step of 50 ms the slip grows to 0.04 by its middle, and the
        // tyres' force booked there would take ten times what the wheels had (and the
        // crankshaft, locked). They stop; the brakes did nothing the wheels could pay for, the
        // tyres took the rest; the books close. Locked and declutched.
        for (clutch, brake) in [(Clutch::Locked, 140.0), (Clutch::Open, 23.0)] {
            let mut d = on_tyres(TyreLaw::MagicFormula, clutch, 0.05);
            (d.wheel_v, d.tyre_slip) = (0.1, 0.0);
            if clutch == Clutch::Locked {
                d.omega = d.gear_speed();
            }
            let rim = rim_mass(&d);
            let by_mid = brake / rim * 0.025;
            assert!(by_mid > 0.03 && by_mid < 0.07, "{clutch:?}: {by_mid} m/s by mid-sub-step");
            let e = run_one_in(&mut d, Loads { crank: 0.0, clutch: 0.0, brake }, 0.05, Some(1));
            assert_eq!((d.wheel_v, d.omega, e.brakes), (0.0, 0.0, 0.0), "{clutch:?}: {e:?}");
        }
    }

    #[test]
    fn a_car_that_stops_after_mid_sub_step_gives_the_tyres_less_first() {
        // Wheels held, the car at 0.1 m/s, no slip yet: in one sub-step of 50 ms (far beyond
        // the module's rule, to stop within it) the slip grows to -0.08 by mid-sub-step, and
        // the tyres' pull booked at that speed would take 40 J of the car's 4.6. The car stops;
        // the road's forces keep their work at mid-sub-step speed, the tyres took the rest of its
        // kinetic energy (not the grade, nor any force that was not there).
        let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Open, 0.1);
        (d.wheel_v, d.tyre_slip) = (0.0, 0.0);
        let car = d.kinetic_vehicle();
        let e = run_one_in(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 30_000.0 }, 0.05, Some(1));
        assert_eq!((d.v, d.wheel_v, e.grade), (0.0, 0.0, 0.0), "{e:?}");
        assert!(e.rolling > 0.0 && e.drag > 0.0 && e.tyre > 0.8 * car, "{e:?}");
        assert!((e.tyre - (car - e.rolling - e.drag)).abs() < 1e-12 * car, "{e:?} of {car} J");
    }

    #[test]
    fn very_stiff_tyres_give_the_rigid_answer() {
        let speed = |tyre: Option<Tyre>| {
            let mut d = on_tyres(TyreLaw::Linear, Clutch::Locked, 10.0);
            d.tyre = tyre;
            run(&mut d, 1000, 0.005, |_, k| Loads {
                crank: if k < 500 { 60.0 } else { -15.0 },
                clutch: 0.0,
                brake: 0.0,
            });
            d.v
        };
        let rigid = speed(None);
        // B C D 1000 times the default, a 1 mm relaxation: slip and deflection 1e-3 of the default
        let stiff = speed(Some(Tyre { b: 10_000.0, relaxation: 1e-3, ..Tyre::DRY_TARMAC }));
        let soft = speed(Some(Tyre::DRY_TARMAC));
        assert!((stiff - rigid).abs() < 1e-4 * rigid, "{stiff} vs {rigid}");
        // The default tyres: the crankshaft turns faster by their slip, which takes what the
        // machines give more (0.9 % of their work here); the car itself ends within 2e-4.
        assert!((soft - rigid).abs() < 2e-4 * rigid, "{soft} vs {rigid}");
    }

    #[test]
    fn a_locked_wheel_slides_at_the_magic_formulas_friction_at_full_slip() {
        // Brakes far beyond what the tyres can hold lock the wheels; the car then slows at
        // F_z mu(-1) plus the road load over its mass.
        let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Open, 20.0);
        run(&mut d, 100, 0.005, |_, _| Loads { crank: 0.0, clutch: 0.0, brake: 30_000.0 });
        assert_eq!(d.wheel_v, 0.0);
        let v0 = d.v;
        run(&mut d, 20, 0.005, |_, _| Loads { crank: 0.0, clutch: 0.0, brake: 30_000.0 });
        let tyre = Tyre { law: TyreLaw::MagicFormula, ..Tyre::DRY_TARMAC };
        let f = d.normal_load() * tyre.mu(-1.0).abs();
        let mid = 0.5 * (v0 + d.v);
        let expected = (f + d.car.resistances_on(mid, &d.slope).total()) / d.car.mass;
        let measured = (v0 - d.v) / 0.1;
        assert!((d.tyre_slip + 1.0).abs() < 1e-3, "{}", d.tyre_slip);
        assert!((measured - expected).abs() < 1e-3 * expected, "{measured} vs {expected}");
    }

    #[test]
    fn released_brakes_let_the_tyres_spin_locked_wheels_up_again() {
        // Wheels locked at 20 m/s by 30 kN, then the brakes eased to 2 kN, below the tyres'
        // sliding friction F_z |mu(-1)| (7 kN here): at rest, the tyres' force turns the wheels
        // at once, against the brakes, and within 0.1 s they roll again with a slip within the
        // grip of 2 kN (under 2 %); the books close step by step.
        let mut d = on_tyres(TyreLaw::MagicFormula, Clutch::Open, 20.0);
        run(&mut d, 100, 0.005, |_, _| Loads { crank: 0.0, clutch: 0.0, brake: 30_000.0 });
        assert_eq!(d.wheel_v, 0.0);
        let sliding = d.normal_load() * d.tyre.unwrap().mu(-1.0).abs();
        assert!(sliding > 3.0 * 2000.0, "{sliding} N");
        let eased = Loads { crank: 0.0, clutch: 0.0, brake: 2000.0 };
        run_one(&mut d, eased, 0.005);
        assert!(d.wheel_v > 0.0, "the wheels turn again");
        for _ in 0..19 {
            run_one(&mut d, eased, 0.005);
        }
        assert!(d.tyre_slip.abs() < 0.02 && d.v > 10.0, "slip {} at {} m/s", d.tyre_slip, d.v);
    }

    #[test]
    fn the_tyres_slip_loss_is_their_force_times_the_slip_times_the_car_speed() {
        // Into the tyres F (w r - V); their deflection energy F_z a int mu du changes at
        // F_z mu(u) (w r - V - V u), so what is lost is F_z mu(u) u V >= 0 (module `tyre`). At
        // 1 m/s on a 10 % climb the slip relaxes in a / V = 33 ms: sampled every 1 ms, the
        // trapezoid of that rate is within (1/33)^2 / 12 ~ 1e-4 of its integral.
        for law in [TyreLaw::Linear, TyreLaw::MagicFormula] {
            let mut d = on_tyres(law, Clutch::Locked, 1.0);
            d.gear = 1;
            d.omega = d.gear_speed();
            d.set_grade(10.0);
            let tyre = d.tyre.unwrap();
            let fz = d.car.mass * G / 1.01f64.sqrt();
            let rate = |d: &ClutchDriveline| fz * tyre.mu(d.tyre_slip) * d.tyre_slip * d.v;
            let (mut lost, mut trapezoid) = (0.0, 0.0);
            for _ in 0..100 {
                let (r0, e0) = (rate(&d), d.tyre_energy());
                let l = Loads { crank: 100.0, clutch: 0.0, brake: 0.0 };
                let mid = d.predict_mid(&l, 1e-3);
                lost += d.advance(&l, mid, 1e-3).tyre - (d.tyre_energy() - e0);
                trapezoid += 0.5 * (r0 + rate(&d)) * 1e-3;
            }
            assert!(trapezoid > 0.1, "{law:?}: {trapezoid} J: the tyres hardly slipped");
            assert!(
                (lost - trapezoid).abs() < 1e-3 * trapezoid,
                "{law:?}: lost {lost} J, against {trapezoid}"
            );
            assert!((d.tyre_force() - fz * tyre.mu(d.tyre_slip)).abs() < 1e-9 * d.tyre_force());
        }
    }

    #[test]
    fn the_predicted_mid_step_speed_of_the_car_covers_its_distance() {
        // The car's mid-step speed the caller books the distance with (the machines' speed as if
        // the wheels rolled without slip, the car's own from it less the slip speed) against the
        // trapezoid of the speeds the step reached: they differ at second order in the step
        // (dt^2 v'' / 12 a step), 1.1e-7 of the distance here; the wheels' rim speed in place of
        // the car's is the slip, 1 % of it.
        for law in [TyreLaw::Linear, TyreLaw::MagicFormula] {
            let mut d = on_tyres(law, Clutch::Locked, 5.0);
            let dt = 0.005;
            let (mut booked, mut covered) = (0.0, 0.0);
            for k in 0..400 {
                // 1 s of 80 N m locked, then 1 s declutched braking at 2000 N
                if k == 200 {
                    d.clutch = Clutch::Open;
                }
                let l = if k < 200 {
                    Loads { crank: 80.0, clutch: 0.0, brake: 0.0 }
                } else {
                    Loads { crank: 0.0, clutch: 0.0, brake: 2000.0 }
                };
                let mid = d.predict_mid(&l, dt);
                let v0 = d.v;
                d.advance(&l, mid, dt);
                booked += mid.v * dt;
                covered += 0.5 * (v0 + d.v) * dt;
            }
            assert!((booked - covered).abs() < 1e-6 * covered, "{law:?}: {booked} m against {covered}");
        }
    }
}
