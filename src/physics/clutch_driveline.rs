//! The driveline of the parallel hybrid (thesis Figure 3.1.1, equations 3.2.1 to 3.2.3, option
//! (a) of Figure 3.2.1): the crankshaft, carrying the engine and the belt motor (inertia J_p,eq),
//! a clutch, the gearbox and final drive, the wheels and the car (J_w,eq and J_v,eq). Locked, the
//! clutch makes one shaft of it, all inertias reported to the crankshaft for the engaged gear;
//! slipping, it passes a torque set by its controller; open, none.
//!
//! Numerics: the machines' torques, the road load and the friction brakes are held over an
//! internal step at the mid-step speeds (predicted from the torques asked for); the speeds are
//! then updated so that the kinetic energy changes by exactly the work booked over the step (a
//! discrete-gradient update). Momentum then differs from the exact one at second order in the
//! step, as with the predictor itself, and the books close to rounding: every joule the machines
//! give is found in the road load, the brakes, the gearbox, the clutch or the kinetic energy.
//! A clutch that locks (its slip changing sign within a step) does so as an inelastic impact,
//! its momentum kept and the kinetic energy it loses booked as clutch loss.
//!
//! Option (b) of Figure 3.2.1, the clutch's torsional compliance k_c and damping c_c between the
//! crankshaft and the gearbox's primary shaft, adds a degree of freedom while the clutch is
//! locked: the two shafts turn apart by the twist of a spring and damper. Its natural frequency
//! (sqrt(k_c / J_red), near 100 rad/s with the defaults, 3000 rad/s for a near-rigid clutch) is
//! above what a 5 ms step resolves, so it is sub-stepped: the machines' torque and the road load
//! stay held at the step's mid-step speeds, and the two shafts and the twist advance in sub-steps
//! of at most 0.2 / (omega_n + c_c / J_red), each with the same energy-consistent update, the
//! twist by the midpoint rule; so the spring's energy, the damper's loss and the shafts' kinetic
//! energies account for every joule, at any stiffness. Opening the clutch releases the twist,
//! its energy booked as clutch loss.

use super::gearbox::Gearbox;
use super::road_load::{Slope, Vehicle, G};
use super::tyre::Tyre;
use serde::{Deserialize, Serialize};

mod wheel;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Clutch {
    Open,
    Slipping,
    Locked,
}

/// What acts on the driveline over one step, held.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Mean torque of the machines on the crankshaft (engine, and the belt motor through the belt).
    pub crank: f64,
    /// Torque the slipping clutch passes, signed as the slip (crank faster: >= 0).
    pub clutch: f64,
    /// Friction-brake force at the wheels, >= 0 (it only opposes motion).
    pub brake: f64,
}

/// The energies of one step, J; `clutch` is what crossed the clutch at its crank side.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    pub machines: f64,
    pub clutch: f64,
    pub slip: f64,
    pub gearbox: f64,
    pub drag: f64,
    pub rolling: f64,
    pub grade: f64,
    pub brakes: f64,
    /// Energy the clutch's spring took up (compliant clutch; negative: it gave back).
    pub spring: f64,
    /// Work into the tyres (option (c)): their slip's loss and their deflection's energy.
    pub tyre: f64,
}

/// What a clutch locking at once did: the energy that crossed it from the crankshaft, and the
/// part the impact dissipated (J).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lock {
    pub clutch: f64,
    pub slip: f64,
}

/// The mid-step speeds at which the machines and the loads are held.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mid {
    pub omega: f64,
    pub v: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ClutchDriveline {
    pub car: Vehicle,
    pub gearbox: Gearbox,
    /// Engaged gear, 1-based.
    pub gear: i32,
    /// J_p,eq of equation 3.2.1: the engine and the belt motor at the crankshaft.
    pub j_p: f64,
    /// Crankshaft speed, rad/s (>= 0: the engine never turns backwards).
    pub omega: f64,
    /// Car speed, m/s (>= 0: at rest the brakes hold the car; it does not roll back).
    pub v: f64,
    pub clutch: Clutch,
    pub slope: Slope,
    /// Option (b): the clutch's torsional stiffness and damping while locked; None: rigid.
    pub compliance: Option<Compliance>,
    /// Twist of the clutch's spring, rad (compliant and locked only).
    pub twist: f64,
    /// Option (c): the wheels' own degree of freedom on their tyres; None: they roll without slip.
    pub tyre: Option<Tyre>,
    /// Speed of the wheels' rim, w_W r_L, m/s (option (c); else the car's speed).
    pub wheel_v: f64,
    /// The tyres' transient slip u (module `tyre`; option (c)).
    pub tyre_slip: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Compliance {
    /// k_c, N m/rad
    pub stiffness: f64,
    /// c_c, N m s/rad
    pub damping: f64,
}

/// sqrt(max(x, 0)): a speed from twice a kinetic energy over an inertia.
#[inline]
fn speed_from(x: f64) -> f64 {
    x.max(0.0).sqrt()
}

impl ClutchDriveline {
    pub fn new(car: Vehicle, gearbox: Gearbox) -> Self {
        ClutchDriveline {
            car,
            gearbox,
            gear: 1,
            j_p: 0.0,
            omega: 0.0,
            v: 0.0,
            clutch: Clutch::Open,
            slope: Slope::new(0.0),
            compliance: None,
            twist: 0.0,
            tyre: None,
            wheel_v: 0.0,
            tyre_slip: 0.0,
        }
    }

    /// The four wheels as a mass at their rim, kg.
    #[inline]
    pub fn wheel_mass(&self) -> f64 {
        4.0 * self.car.wheel_inertia / (self.car.radius * self.car.radius)
    }

    /// The mass the gearbox drives: the car and its wheels, or with option (c) the wheels alone.
    #[inline]
    fn gear_mass(&self) -> f64 {
        if self.tyre.is_some() {
            self.wheel_mass()
        } else {
            self.m_eq()
        }
    }

    /// Speed of what the gearbox drives at the wheels' rim, m/s.
    #[inline]
    pub fn gear_v(&self) -> f64 {
        if self.tyre.is_some() {
            self.wheel_v
        } else {
            self.v
        }
    }

    fn set_gear_v(&mut self, v: f64) {
        if self.tyre.is_some() {
            self.wheel_v = v;
        } else {
            self.v = v;
        }
    }

    /// Speed of the clutch's gearbox side now.
    #[inline]
    pub fn gear_speed(&self) -> f64 {
        self.omega_gear(self.gear_v())
    }

    /// The tyres' normal load, N (the whole car on its four wheels lumped as one, as the thesis'
    /// J_w,eq lumps their inertia).
    #[inline]
    fn normal_load(&self) -> f64 {
        self.car.mass * G * self.slope.cos
    }

    /// Energy in the tyres' deflection, J (option (c)).
    pub fn tyre_energy(&self) -> f64 {
        self.tyre.map_or(0.0, |t| self.normal_load() * t.deflection_energy(self.tyre_slip))
    }

    /// The tyres' force on the car now, N (option (c)).
    pub fn tyre_force(&self) -> f64 {
        self.tyre.map_or(0.0, |t| self.normal_load() * t.mu(self.tyre_slip))
    }

    /// Energy in the clutch's spring, J.
    pub fn spring_energy(&self) -> f64 {
        self.compliance.map_or(0.0, |c| 0.5 * c.stiffness * self.twist * self.twist)
    }

    /// The torque through a compliant locked clutch now.
    fn spring_torque(&self, c: Compliance) -> f64 {
        c.stiffness * self.twist + c.damping * (self.omega - self.omega_gear(self.v))
    }

    /// tau_gear tau_final of the engaged gear.
    #[inline]
    pub fn ratio(&self) -> f64 {
        self.gearbox.ratio(self.gear)
    }

    /// The car and its four wheels as a mass, kg (J_w,eq and J_v,eq of 3.2.2, 3.2.3 over (r/tau)^2).
    #[inline]
    pub fn m_eq(&self) -> f64 {
        let r = self.car.radius;
        self.car.mass + 4.0 * self.car.wheel_inertia / (r * r)
    }

    /// How the car's speed answers a force at the wheels through `gear` with the clutch locked:
    /// the acceleration per newton, and the road load's deceleration now, m/s^2 (the force
    /// drives the car and, through the gear, the crankshaft: M_eq + eta J_p (tau / r)^2).
    /// What the driver's request over a step needs to be implicit.
    #[inline]
    pub fn response(&self, gear: i32) -> (f64, f64) {
        let k = self.gearbox.ratio(gear) / self.car.radius;
        let m = self.m_eq() + self.gearbox.efficiency(gear) * self.j_p * k * k;
        (1.0 / m, self.resisting(self.v, 0.0) / m)
    }

    /// Speed of the clutch's gearbox side for car speed v.
    #[inline]
    pub fn omega_gear(&self, v: f64) -> f64 {
        v * self.ratio() / self.car.radius
    }

    /// J_w,eq + J_v,eq at the crankshaft for the engaged gear (with option (c): J_w,eq alone).
    #[inline]
    pub fn j_vehicle(&self) -> f64 {
        let rt = self.car.radius / self.ratio();
        self.gear_mass() * rt * rt
    }

    pub fn kinetic_crank(&self) -> f64 {
        0.5 * self.j_p * self.omega * self.omega
    }

    /// The car's and its wheels' kinetic energy, J.
    pub fn kinetic_vehicle(&self) -> f64 {
        if self.tyre.is_some() {
            0.5 * (self.car.mass * self.v * self.v + self.wheel_mass() * self.wheel_v * self.wheel_v)
        } else {
            0.5 * self.m_eq() * self.v * self.v
        }
    }

    #[inline]
    pub fn set_grade(&mut self, percent: f64) {
        if percent != self.slope.percent {
            self.slope = Slope::new(percent);
        }
    }

    /// Locks the clutch now (speeds equal), keeping the momentum at the crankshaft; returns what
    /// crossed the clutch (the kinetic energy the crankshaft gave) and what the impact dissipated.
    pub fn lock(&mut self) -> Lock {
        let (jp, jv) = (self.j_p, self.j_vehicle());
        let (crank, car) = (self.kinetic_crank(), self.kinetic_vehicle());
        let w = (jp * self.omega + jv * self.gear_speed()) / (jp + jv);
        self.omega = w;
        self.set_gear_v(w * self.car.radius / self.ratio());
        self.clutch = Clutch::Locked;
        let clutch = crank - self.kinetic_crank();
        Lock { clutch, slip: clutch - (self.kinetic_vehicle() - car) }
    }

    /// Road load and friction brakes at car speed v (the passive parts only while moving).
    fn resisting(&self, v: f64, brake: f64) -> f64 {
        let r = self.car.resistances_on(v, &self.slope);
        r.total() + if v > 0.0 { brake } else { 0.0 }
    }

    /// Force that holds a car at rest before it breaks away: rolling at rest and the brakes.
    fn hold(&self, brake: f64) -> f64 {
        self.car.mass * G * self.slope.cos * self.car.f0 + brake
    }

    /// Whether the car stays at rest: the force `push` forward on it (the drive, or the tyres')
    /// and the grade's pull downhill do not overcome rolling at rest and the brakes.
    fn stays_at_rest(&self, push: f64, brake: f64) -> bool {
        self.v <= 0.0 && push - self.car.mass * G * self.slope.sin <= self.hold(brake)
    }

    /// Locked: the crankshaft acceleration and the clutch torque for machine torque `t` and
    /// resisting force `f` at the wheels (the gearbox efficiency taken in the direction the
    /// clutch torque sends power: its sign is that of t M r / tau + J_p f, whatever the efficiency).
    fn locked_dynamics(&self, t: f64, f: f64) -> (f64, f64) {
        let (m, r, tau, jp) = (self.gear_mass(), self.car.radius, self.ratio(), self.j_p);
        let sign = t * m * r / tau + jp * f;
        let k = self.gearbox.factor(self.gear, sign);
        let a = (t - f * r / (tau * k)) / (jp + m * r * r / (tau * tau * k));
        (a, t - jp * a)
    }

    /// The mid-step speeds if `loads` were held over dt from now.
    pub fn predict_mid(&self, loads: &Loads, dt: f64) -> Mid {
        if self.tyre.is_some() {
            // The machines' speed as if the wheels rolled without slip (their slip is a few per
            // cent of it); the car's from its own speed.
            let rolling = Self { tyre: None, v: self.wheel_v, ..self.clone() }.predict_mid(loads, dt);
            return Mid { omega: rolling.omega, v: (self.v + rolling.v - self.wheel_v).max(0.0) };
        }
        let (r, tau) = (self.car.radius, self.ratio());
        if let (Clutch::Locked, Some(c)) = (self.clutch, self.compliance) {
            return Self { clutch: Clutch::Slipping, ..self.clone() }
                .predict_mid(&Loads { clutch: self.spring_torque(c), ..*loads }, dt);
        }
        match self.clutch {
            Clutch::Locked => {
                let f = self.resisting(self.v, loads.brake);
                let (a, t_c) = self.locked_dynamics(loads.crank, f);
                if self.stays_at_rest(t_c * tau * self.gearbox.factor(self.gear, t_c) / r, loads.brake) {
                    return Mid::default();
                }
                let w = (self.omega + 0.5 * dt * a).max(0.0);
                Mid { omega: w, v: w * r / tau }
            }
            Clutch::Slipping | Clutch::Open => {
                let t_c = if self.clutch == Clutch::Open { 0.0 } else { loads.clutch };
                let w = (self.omega + 0.5 * dt * (loads.crank - t_c) / self.j_p).max(0.0);
                let drive = t_c * tau * self.gearbox.factor(self.gear, t_c) / r;
                let v = if self.stays_at_rest(drive, loads.brake) {
                    0.0
                } else {
                    (self.v + 0.5 * dt * (drive - self.resisting(self.v, loads.brake)) / self.m_eq()).max(0.0)
                };
                Mid { omega: w, v }
            }
        }
    }

    /// Advances dt with `loads` held at the mid-step speeds `mid`; returns the step's energies.
    pub fn advance(&mut self, loads: &Loads, mid: Mid, dt: f64) -> Energies {
        if let Some(tyre) = self.tyre {
            return self.advance_on_tyres(tyre, loads, mid, dt);
        }
        let (r, tau) = (self.car.radius, self.ratio());
        // A slip predicted to end before mid-step ends now: the clutch locks at the step's start,
        // and the step runs locked at the machines' mid-step speed.
        let (mut mid, mut early) = (mid, Lock::default());
        if self.clutch == Clutch::Slipping {
            let slip0 = self.omega - self.omega_gear(self.v);
            let slip_mid = mid.omega - self.omega_gear(mid.v);
            if slip0 == 0.0 || slip_mid.signum() != slip0.signum() {
                early = self.lock();
                mid.v = mid.omega * r / tau;
            }
        }
        let road = self.car.resistances_on(mid.v, &self.slope);
        let moving = mid.v > 0.0;
        let mut e = Energies {
            machines: loads.crank * mid.omega * dt,
            drag: road.drag * mid.v * dt,
            rolling: road.rolling * mid.v * dt,
            grade: road.grade * mid.v * dt,
            brakes: if moving { loads.brake * mid.v * dt } else { 0.0 },
            ..Energies::default()
        };
        let road_work = e.drag + e.rolling + e.grade + e.brakes;
        // Predicted to stop before mid-step: the passive forces take what the shafts had and got.
        let stopping = self.v > 0.0 && !moving;
        // The clutch opened: its spring unwinds, and the energy it held is lost in the clutch.
        let mut released = 0.0;
        if self.clutch != Clutch::Locked && self.twist != 0.0 {
            released = self.spring_energy();
            self.twist = 0.0;
        }
        if let (Clutch::Locked, Some(c), false) = (self.clutch, self.compliance, stopping) {
            self.advance_compliant(c, loads, mid, road_work, dt, &mut e);
            e.clutch += early.clutch;
            e.slip += early.slip;
            return e;
        }
        match self.clutch {
            Clutch::Locked if stopping => {
                e.slip += self.spring_energy();
                self.twist = 0.0;
                let k = self.kinetic_crank() + self.kinetic_vehicle() + e.machines;
                self.stop_on_passive(&mut e, k, loads.brake);
                e.clutch = self.kinetic_crank() + e.machines;
                self.omega = 0.0;
                self.v = 0.0;
            }
            Clutch::Locked => {
                let f = if moving { road.total() + loads.brake } else { 0.0 };
                let (_, t_c) = self.locked_dynamics(loads.crank, f);
                e.gearbox = t_c * mid.omega * (1.0 - self.gearbox.factor(self.gear, t_c)) * dt;
                let j = self.j_p + self.j_vehicle();
                let work = e.machines - e.gearbox - road_work;
                let w0 = self.omega;
                let twice = w0 * w0 + 2.0 * work / j;
                if twice < 0.0 {
                    // It stops within the step: the passive forces did only what was left to do.
                    Self::spend_less(&mut e, -0.5 * j * twice);
                }
                self.omega = speed_from(twice);
                self.v = self.omega * r / tau;
                e.clutch = e.machines - 0.5 * self.j_p * (self.omega * self.omega - w0 * w0);
            }
            Clutch::Slipping | Clutch::Open => {
                let t_c = if self.clutch == Clutch::Open { 0.0 } else { loads.clutch };
                let w_gear = mid.v * tau / r;
                let k = self.gearbox.factor(self.gear, t_c);
                e.clutch = t_c * mid.omega * dt;
                e.slip = t_c * (mid.omega - w_gear) * dt;
                e.gearbox = t_c * w_gear * (1.0 - k) * dt;
                let (w0, v0) = (self.omega, self.v);
                let slip0 = w0 - self.omega_gear(v0);
                let crank = w0 * w0 + 2.0 * (e.machines - e.clutch) / self.j_p;
                if crank < 0.0 {
                    // The clutch drained the crankshaft to a stop: what the crankshaft did not have
                    // was neither passed nor dissipated.
                    let deficit = -0.5 * self.j_p * crank;
                    e.clutch -= deficit;
                    e.slip -= deficit;
                }
                self.omega = speed_from(crank);
                let m = self.m_eq();
                let car = if stopping {
                    let k = self.kinetic_vehicle();
                    self.stop_on_passive(&mut e, k, loads.brake);
                    0.0
                } else {
                    v0 * v0 + 2.0 * (t_c * w_gear * k * dt - road_work) / m
                };
                if car < 0.0 {
                    Self::spend_less(&mut e, -0.5 * m * car);
                }
                self.v = speed_from(car);
                let slip1 = self.omega - self.omega_gear(self.v);
                if self.clutch == Clutch::Slipping && (slip1 == 0.0 || slip1.signum() != slip0.signum()) {
                    let lock = self.lock();
                    e.clutch += lock.clutch;
                    e.slip += lock.slip;
                }
            }
        }
        e.clutch += early.clutch;
        e.slip += early.slip + released;
        e
    }

    /// A compliant locked clutch over dt: sub-steps of the two shafts and the twist (see the module
    /// comment), the machines' work and the road's taken as booked at the step's mid-step speeds.
    fn advance_compliant(
        &mut self,
        c: Compliance,
        loads: &Loads,
        mid: Mid,
        road_work: f64,
        dt: f64,
        e: &mut Energies,
    ) {
        let (r, tau, jp, m) = (self.car.radius, self.ratio(), self.j_p, self.m_eq());
        let jv = self.j_vehicle();
        let mu = 1.0 / jp + 1.0 / jv;
        let rate = (c.stiffness * mu).sqrt() + c.damping * mu;
        let n = ((dt * rate / 0.2).ceil() as usize).max(1);
        let h = dt / n as f64;
        let (crank_in, road) = (e.machines / n as f64, road_work / n as f64);
        for done in 0..n {
            let t0 = self.spring_torque(c);
            let w_m = (self.omega + 0.5 * h * (loads.crank - t0) / jp).max(0.0);
            let drive0 = t0 * tau * self.gearbox.factor(self.gear, t0) / r;
            // A car at rest that the spring does not break away stays at rest (no road work was
            // booked for it: predicted so, it is held so): the crankshaft winds the spring.
            let held = self.stays_at_rest(drive0, loads.brake);
            let v_m = if held {
                0.0
            } else {
                let f = self.resisting(self.v, loads.brake);
                (self.v + 0.5 * h * (drive0 - f) / m).max(0.0)
            };
            let (wg_m, s_m) = (v_m * tau / r, w_m - v_m * tau / r);
            let theta_m = self.twist + 0.5 * h * s_m;
            let t_s = c.stiffness * theta_m + c.damping * s_m;
            let k = self.gearbox.factor(self.gear, t_s);
            let through = t_s * w_m * h;
            let crank = self.omega * self.omega + 2.0 * (crank_in - through) / jp;
            let car = self.v * self.v + 2.0 * (t_s * wg_m * k * h - road) / m;
            if crank < 0.0 || car < 0.0 {
                // A shaft would turn backwards (a stop, or a launch from rest): the spring lets go,
                // the clutch closes rigidly, and the rest of the step runs as one shaft with the
                // same machines' work and road load as booked.
                e.slip += self.spring_energy();
                self.twist = 0.0;
                let l = self.lock();
                e.clutch += l.clutch;
                e.slip += l.slip;
                let saved = self.compliance.take();
                let rest = self.advance(loads, mid, dt - done as f64 * h);
                self.compliance = saved;
                // (the rest runs rigid and locked: it slips nothing)
                e.clutch += rest.clutch;
                e.gearbox += rest.gearbox;
                if mid.v > 0.0 {
                    // The road's work as booked for the whole step, less what the rest (booking
                    // its share at the same speeds) could not pay: off the brakes first, as in a
                    // rigid stop.
                    let left = 1.0 - done as f64 / n as f64;
                    let booked = e.drag + e.rolling + e.grade + e.brakes;
                    let paid = rest.drag + rest.rolling + rest.grade + rest.brakes;
                    Self::spend_less(e, (booked * left - paid).max(0.0));
                } else {
                    // None was booked (predicted at rest): what the rest's stop books.
                    (e.drag, e.rolling, e.grade, e.brakes) =
                        (rest.drag, rest.rolling, rest.grade, rest.brakes);
                }
                break;
            }
            self.omega = crank.sqrt();
            self.v = car.sqrt();
            self.twist += h * s_m;
            e.clutch += through;
            e.gearbox += t_s * wg_m * (1.0 - k) * h;
            e.slip += c.damping * s_m * s_m * h;
            e.spring += c.stiffness * theta_m * s_m * h;
        }
    }

    /// Books `energy` on the passive forces in proportion to their forces at the present speed
    /// (the friction brakes alone when none resists, on a downhill).
    fn stop_on_passive(&self, e: &mut Energies, energy: f64, brake: f64) {
        let r = self.car.resistances_on(self.v, &self.slope);
        let (drag, rolling, grade) = (r.drag.max(0.0), r.rolling.max(0.0), r.grade.max(0.0));
        let total = drag + rolling + grade + brake;
        if total > 0.0 {
            e.drag += energy * drag / total;
            e.rolling += energy * rolling / total;
            e.grade += energy * grade / total;
            e.brakes += energy * brake / total;
        } else {
            e.brakes += energy;
        }
    }

    /// Books `deficit` less work on the passive forces, friction brakes first: they stop the car
    /// within the step and do no more than its kinetic energy allowed.
    fn spend_less(e: &mut Energies, mut deficit: f64) {
        for term in [&mut e.brakes, &mut e.rolling, &mut e.drag] {
            let cut = deficit.min(term.max(0.0));
            *term -= cut;
            deficit -= cut;
        }
        e.grade -= deficit;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::road_load::CITY_CAR;

    fn driveline(clutch: Clutch) -> ClutchDriveline {
        let mut d = ClutchDriveline::new(CITY_CAR, Gearbox::ADVISOR_5SPD_SI);
        d.j_p = 0.12;
        d.clutch = clutch;
        d
    }

    /// Every joule the machines gave, against where it went.
    fn residual(e: &Energies, dk: f64) -> f64 {
        e.machines - e.slip - e.gearbox - e.drag - e.rolling - e.grade - e.brakes - dk
    }

    #[test]
    fn locked_books_close_and_the_clutch_passes_what_the_crank_did_not_keep() {
        let mut d = driveline(Clutch::Locked);
        d.gear = 2;
        d.v = 10.0;
        d.omega = d.omega_gear(d.v);
        let (mut machines, mut clutch, mut spent, k0) =
            (0.0, 0.0, 0.0, d.kinetic_crank() + d.kinetic_vehicle());
        for k in 0..500 {
            let loads = Loads { crank: if k < 250 { 60.0 } else { -20.0 }, clutch: 0.0, brake: 0.0 };
            let mid = d.predict_mid(&loads, 0.02);
            let e = d.advance(&loads, mid, 0.02);
            machines += e.machines;
            clutch += e.clutch;
            spent += e.gearbox + e.drag + e.rolling + e.grade + e.brakes + e.slip;
        }
        let k1 = d.kinetic_crank() + d.kinetic_vehicle();
        assert!(
            (machines - spent - (k1 - k0)).abs() < 1e-9 * machines.abs(),
            "{machines} {spent} {}",
            k1 - k0
        );
        // the clutch passed the machines' work less what the crankshaft's inertia kept
        let dk_crank = d.kinetic_crank() - 0.5 * d.j_p * (10.0 * d.ratio() / d.car.radius).powi(2);
        assert!((clutch - (machines - dk_crank)).abs() < 1e-9 * machines.abs());
    }

    #[test]
    fn locked_acceleration_matches_the_one_shaft_equation_with_the_gearbox_efficiency() {
        // Thesis 2.2.1 at the crankshaft: (J_p + J_v / k) dw/dt = T - F r / (tau k), k = eta when
        // the clutch's torque drives the car, 1 / eta when it brakes it. Its sign, that of
        // T M r / tau + J_p F, is not the machines': 1 N m of engine drag (T M r / tau = -23 N m
        // kg... in first gear) against 5000 N of brakes (J_p F = 600) still leaves the
        // crankshaft's inertia pushing the car, through eta; near the boundary, 1 N m of drag at
        // 1 m/s (J_p F = 14) is braked through 1 / eta, at 5 m/s with 100 N of brakes (28) driven.
        for (t, v, brake, k) in [
            (50.0, 5.0, 0.0, 0.95),
            (-1.0, 5.0, 5000.0, 0.95),
            (-50.0, 5.0, 0.0, 1.0 / 0.95),
            (-1.0, 1.0, 0.0, 1.0 / 0.95),
            (-1.0, 5.0, 100.0, 0.95),
        ] {
            let mut d = driveline(Clutch::Locked);
            d.v = v;
            d.omega = d.omega_gear(d.v);
            let dt = 1e-3;
            let loads = Loads { crank: t, clutch: 0.0, brake };
            let f = d.car.resistances_on(d.v, &d.slope).total() + brake;
            let (tau, r) = (d.ratio(), d.car.radius);
            let a = (t - f * r / (tau * k)) / (d.j_p + d.j_vehicle() / k);
            let w0 = d.omega;
            let mid = d.predict_mid(&loads, dt);
            d.advance(&loads, mid, dt);
            let measured = (d.omega - w0) / dt;
            // the step's mean acceleration against the one at its start: they differ by the road
            // load's change over half a step (dF/dv dv/dt dt / 2 = 4 mN here), 2e-6 of a
            assert!((measured - a).abs() < 1e-5 * a.abs(), "{t} N m, {brake} N: {measured} against {a}");
        }
    }

    #[test]
    fn a_slipping_launch_locks_when_the_slip_ends_and_books_close() {
        let mut d = driveline(Clutch::Slipping);
        d.omega = 125.0; // 1200 rpm
        let k0 = d.kinetic_crank();
        let (mut machines, mut spent, mut locked_at) = (0.0, 0.0, None);
        for k in 0..2000 {
            let t_c = 40.0;
            // a governor holds the engine near its launch speed while the clutch slips
            let crank = if d.clutch == Clutch::Locked { 40.0 } else { t_c + d.j_p * (125.0 - d.omega) / 0.1 };
            let loads = Loads { crank, clutch: t_c, brake: 0.0 };
            let mid = d.predict_mid(&loads, 0.01);
            let e = d.advance(&loads, mid, 0.01);
            machines += e.machines;
            spent += e.slip + e.gearbox + e.drag + e.rolling + e.grade + e.brakes;
            if d.clutch == Clutch::Locked && locked_at.is_none() {
                locked_at = Some(k);
            }
            assert!(e.slip >= 0.0, "a clutch never makes energy: {e:?}");
        }
        let dk = d.kinetic_crank() + d.kinetic_vehicle() - k0;
        assert!(locked_at.is_some(), "the slip never ended");
        assert!((machines - spent - dk).abs() < 1e-9 * machines, "{machines} {spent} {dk}");
        assert_eq!(d.omega, d.omega_gear(d.v));
    }

    #[test]
    fn the_lock_keeps_momentum_and_loses_the_closed_form_energy() {
        let mut d = driveline(Clutch::Slipping);
        d.gear = 3;
        d.v = 10.0;
        d.omega = 300.0;
        let (jp, jv, wg) = (d.j_p, d.j_vehicle(), d.omega_gear(d.v));
        let lost = d.lock().slip;
        let exact = 0.5 * jp * jv / (jp + jv) * (300.0 - wg).powi(2);
        assert!((lost - exact).abs() < 1e-9 * exact, "{lost} vs {exact}");
        assert!((d.omega * (jp + jv) - (jp * 300.0 + jv * wg)).abs() < 1e-9);
    }

    #[test]
    fn braking_to_a_stop_books_only_the_kinetic_energy_there_was() {
        let mut d = driveline(Clutch::Open);
        d.v = 0.5;
        let loads = Loads { crank: 0.0, clutch: 0.0, brake: 5000.0 };
        // The brakes would stop it in 0.09 s: within two steps of 0.1 s, every step's books closed.
        for _ in 0..2 {
            let k0 = d.kinetic_vehicle();
            let mid = d.predict_mid(&loads, 0.1);
            let e = d.advance(&loads, mid, 0.1);
            assert!((residual(&e, d.kinetic_vehicle() - k0)).abs() < 1e-12, "{e:?}");
            assert!(e.brakes >= 0.0 && e.brakes <= k0);
        }
        assert_eq!(d.v, 0.0);
        // and at rest it is held: nothing moves, nothing is booked
        let e = d.advance(&loads, d.predict_mid(&loads, 0.1), 0.1);
        assert_eq!((d.v, e.brakes, e.rolling), (0.0, 0.0, 0.0));
    }
}

#[cfg(test)]
mod compliance_tests {
    use super::*;
    use crate::physics::road_load::CITY_CAR;

    fn compliant(k: f64, c: f64) -> ClutchDriveline {
        let mut d = ClutchDriveline::new(CITY_CAR, Gearbox::ADVISOR_5SPD_SI);
        d.j_p = 0.12;
        d.clutch = Clutch::Locked;
        d.compliance = Some(Compliance { stiffness: k, damping: c });
        d.gear = 2;
        d.v = 10.0;
        d.omega = d.omega_gear(d.v);
        d
    }

    fn total(d: &ClutchDriveline) -> f64 {
        d.kinetic_crank() + d.kinetic_vehicle() + d.spring_energy()
    }

    #[test]
    fn a_twisted_clutch_rings_at_its_natural_frequency_and_the_books_close() {
        // No road load: the relative motion is the free, lightly damped oscillator of
        // J_red = J_p J_v / (J_p + J_v) on k_c, with the gearbox's efficiency on the car side.
        let mut d = compliant(1000.0, 0.0);
        d.car.f0 = 0.0;
        d.car.k = 0.0;
        d.car.cx = 0.0;
        d.gearbox.efficiency = [1.0; 5];
        d.twist = 0.01;
        let (jp, jv) = (d.j_p, d.j_vehicle());
        let wn = (1000.0 * (jp + jv) / (jp * jv)).sqrt();
        let e0 = total(&d);
        let (dt, mut t, mut last, mut crossings) = (0.005, 0.0, d.twist, vec![]);
        let loads = Loads::default();
        let mut spent = 0.0;
        for _ in 0..400 {
            let mid = d.predict_mid(&loads, dt);
            let e = d.advance(&loads, mid, dt);
            spent += e.slip + e.gearbox;
            t += dt;
            if d.twist.signum() != last.signum() {
                crossings.push(t);
            }
            last = d.twist;
        }
        // every half period a zero crossing: the mean half period is pi / omega_n
        let half = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        assert!(
            (half - std::f64::consts::PI / wn).abs() < 0.01 * std::f64::consts::PI / wn,
            "{half} vs {}",
            std::f64::consts::PI / wn
        );
        // undamped and lossless: the energy stays (to the sub-steps' midpoint error)
        assert!((total(&d) + spent - e0).abs() < 1e-3 * e0, "{} vs {e0}", total(&d));
    }

    #[test]
    fn a_damped_twist_decays_as_the_closed_form_oscillator() {
        // No road load, a lossless gearbox: the twist is the free damped oscillator
        // J_red th'' + c_c th' + k_c th = 0, th = th0 e^{-s t} (cos w_d t + s / w_d sin w_d t),
        // s = c_c / (2 J_red), w_d = sqrt(w_n^2 - s^2). The sub-steps' midpoint rule lags the
        // phase by (w_n h)^2 / 24 a radian, h = 0.2 / (w_n + c_c / J_red): w_n h = 0.14, 9.4 rad
        // in 0.1 s, 7e-3 rad of phase, so 5e-5 rad of twist at most (it is 1.3e-5; the step's
        // predictor with the damping's sign flipped, 4e-4).
        let mut d = compliant(1000.0, 5.0);
        (d.car.f0, d.car.k, d.car.cx) = (0.0, 0.0, 0.0);
        d.gearbox.efficiency = [1.0; 5];
        d.twist = 0.01;
        let (jp, jv) = (d.j_p, d.j_vehicle());
        let j_red = jp * jv / (jp + jv);
        let (s, wn2) = (5.0 / (2.0 * j_red), 1000.0 / j_red);
        let wd = (wn2 - s * s).sqrt();
        let (dt, mut worst) = (0.005, 0.0_f64);
        for k in 1..=20 {
            let mid = d.predict_mid(&Loads::default(), dt);
            d.advance(&Loads::default(), mid, dt);
            let t = k as f64 * dt;
            let exact = 0.01 * (-s * t).exp() * ((wd * t).cos() + s / wd * (wd * t).sin());
            worst = worst.max((d.twist - exact).abs());
        }
        assert!(worst < 5e-5, "{worst} rad of 0.01");
    }

    #[test]
    fn a_damped_twist_between_a_light_car_and_the_crankshaft_decays_as_the_closed_form() {
        // As above with a car of 60 kg (J_v = 0.144 kg m2 in second gear against J_p = 0.12): the
        // car's side now carries more than half the motion, and its own mid-sub-step speed
        // counts. With a constant rolling resistance F (f0 = 0.2, 118 N: a constant force while
        // it moves) the twist decays the same way to th_eq = J_red F r / (tau J_v k_c). w_n = 124
        // rad/s, 4 sub-steps of 1.25 ms a step, w_n h = 0.155: a phase lag of (w_n h)^2 / 24 =
        // 1e-3 a radian, 12.4 rad in 0.1 s, so 1.3e-4 rad of twist at most (it is 5.7e-5; the
        // car's mid-sub-step speed without its acceleration, 1e-3).
        for f0 in [0.0, 0.2] {
            let mut d = compliant(1000.0, 1.0);
            (d.car.f0, d.car.k, d.car.cx, d.car.mass) = (f0, 0.0, 0.0, 60.0);
            d.gearbox.efficiency = [1.0; 5];
            d.omega = d.omega_gear(d.v);
            d.twist = 0.01;
            let (jp, jv, r, tau) = (d.j_p, d.j_vehicle(), d.car.radius, d.ratio());
            let j_red = jp * jv / (jp + jv);
            let (s, wn2) = (1.0 / (2.0 * j_red), 1000.0 / j_red);
            let wd = (wn2 - s * s).sqrt();
            let eq = j_red * 60.0 * G * f0 * r / (tau * jv * 1000.0);
            let (dt, mut worst) = (0.005, 0.0_f64);
            for k in 1..=20 {
                let mid = d.predict_mid(&Loads::default(), dt);
                d.advance(&Loads::default(), mid, dt);
                let t = k as f64 * dt;
                let exact = eq + (0.01 - eq) * (-s * t).exp() * ((wd * t).cos() + s / wd * (wd * t).sin());
                worst = worst.max((d.twist - exact).abs());
            }
            assert!((jv - 0.144).abs() < 1e-3 && worst < 1.3e-4, "f0 {f0}: {worst} rad of 0.01 (J_v {jv})");
        }
    }

    #[test]
    fn a_very_stiff_clutch_gives_the_rigid_answer_and_every_joule_is_booked() {
        let run = |compliance: Option<Compliance>| {
            let mut d = compliant(1.0, 0.0);
            d.compliance = compliance;
            let (mut machines, mut spent, k0) = (0.0, 0.0, total(&d));
            for k in 0..1000 {
                let loads = Loads { crank: if k < 500 { 60.0 } else { -15.0 }, clutch: 0.0, brake: 0.0 };
                let mid = d.predict_mid(&loads, 0.005);
                let e = d.advance(&loads, mid, 0.005);
                machines += e.machines;
                spent += e.slip + e.gearbox + e.drag + e.rolling + e.grade + e.brakes;
            }
            let residual = machines - spent - (total(&d) - k0);
            (d.v, residual / machines.abs())
        };
        let (rigid, r0) = run(None);
        let (stiff, r1) =
            run(Some(Compliance { stiffness: 1e6, damping: 2.0 * 0.3 * (1e6f64 * 0.1).sqrt() }));
        let (soft, r2) = run(Some(Compliance { stiffness: 1000.0, damping: 5.0 }));
        println!(
            "v after 5 s: rigid {rigid}, stiff {stiff}, default {soft}; residuals {r0:.1e} {r1:.1e} {r2:.1e}"
        );
        assert!((stiff - rigid).abs() < 1e-4 * rigid, "{stiff} vs {rigid}");
        assert!((soft - rigid).abs() < 1e-2 * rigid, "{soft} vs {rigid}");
        for r in [r0, r1, r2] {
            assert!(r.abs() < 1e-9, "{r}");
        }
    }
}

/// One step from each of the driveline's regimes against what it must give: closed forms where
/// the held forces make the step exact (a rolling resistance without its speed-squared part and no
/// drag: constant forces, so the discrete-gradient update is the exact uniform acceleration), and
/// where it is not, the books of that one step, term by term.
#[cfg(test)]
mod step_tests {
    use super::*;
    use crate::physics::road_load::CITY_CAR;

    /// The city car with only its constant rolling resistance m g f0 while it moves.
    fn constant_road(clutch: Clutch, gear: i32, v: f64, omega: f64) -> ClutchDriveline {
        let mut d = ClutchDriveline::new(Vehicle { cx: 0.0, k: 0.0, ..CITY_CAR }, Gearbox::ADVISOR_5SPD_SI);
        (d.j_p, d.clutch, d.gear, d.v, d.omega) = (0.12, clutch, gear, v, omega);
        d
    }

    fn stored(d: &ClutchDriveline) -> f64 {
        d.kinetic_crank() + d.kinetic_vehicle() + d.spring_energy()
    }

    /// One step of dt with `loads`; asserts its books close (to rounding of the stored energies).
    fn step(d: &mut ClutchDriveline, loads: Loads, dt: f64) -> Energies {
        let mid = d.predict_mid(&loads, dt);
        step_at(d, loads, mid, dt)
    }

    fn step_at(d: &mut ClutchDriveline, loads: Loads, mid: Mid, dt: f64) -> Energies {
        let k0 = stored(d);
        let e = d.advance(&loads, mid, dt);
        let spent = e.slip + e.gearbox + e.drag + e.rolling + e.grade + e.brakes;
        let residual = e.machines - spent - (stored(d) - k0);
        assert!(residual.abs() < 1e-12 * k0.max(1.0), "books off by {residual} J: {e:?}");
        e
    }

    fn close(a: f64, b: f64, what: &str) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-3), "{what}: {a} against {b}");
    }

    #[test]
    fn slipping_or_open_each_shaft_follows_its_own_torques_exactly() {
        // Crankshaft: J_p dw/dt = T - T_c; car: m_eq dv/dt = T_c tau k / r - m g f0, with k = eta
        // when the clutch drives the car and 1 / eta when it brakes it; open, T_c = 0.
        let (dt, eta) = (0.01, 0.95);
        for (clutch, v0, w0, t, t_c) in [
            (Clutch::Slipping, 5.0, 300.0, 80.0, 50.0),
            (Clutch::Slipping, 12.0, 100.0, 10.0, -30.0),
            (Clutch::Open, 8.0, 150.0, 25.0, 50.0),
        ] {
            let mut d = constant_road(clutch, 2, v0, w0);
            let (tau, r, m) = (d.ratio(), d.car.radius, d.m_eq());
            let passed = if clutch == Clutch::Open { 0.0 } else { t_c };
            let k = if passed >= 0.0 { eta } else { 1.0 / eta };
            let rolling = d.car.mass * G * d.car.f0;
            let e = step(&mut d, Loads { crank: t, clutch: t_c, brake: 0.0 }, dt);
            let (a_crank, a_car) = ((t - passed) / d.j_p, (passed * tau * k / r - rolling) / m);
            close(d.omega, w0 + a_crank * dt, "crankshaft speed");
            close(d.v, v0 + a_car * dt, "car speed");
            // the clutch's work at the mid-step speeds: through it, in its slip, in the gearbox
            let (w_m, wg_m) = (w0 + 0.5 * dt * a_crank, (v0 + 0.5 * dt * a_car) * tau / r);
            close(e.clutch, passed * w_m * dt, "through the clutch");
            close(e.slip, passed * (w_m - wg_m) * dt, "slip");
            close(e.gearbox, passed * wg_m * (1.0 - k) * dt, "gearbox");
            close(e.rolling, rolling * (v0 + 0.5 * dt * a_car) * dt, "rolling");
            assert_eq!(d.clutch, clutch);
        }
    }

    #[test]
    fn at_rest_the_car_waits_for_a_torque_that_beats_rolling_at_rest_and_the_brakes() {
        // Break-away at m g f0 + brake = 118 N (+ 100 N braked): in first gear a torque at the
        // wheels of T tau eta / r = 76 N for 2 N m, 152 N for 4 N m, 114 N for 3 N m (126 N
        // through 1 / eta, the wrong direction's factor); locked, the clutch passes T less what
        // speeds up the crankshaft, 84 % of it (3.5 N m: 111 N, 123 N through 1 / eta).
        let dt = 0.01;
        for (clutch, torque, brake, moves) in [
            (Clutch::Locked, 2.0, 0.0, false),
            (Clutch::Locked, 3.5, 0.0, false),
            (Clutch::Slipping, 3.0, 0.0, false),
            (Clutch::Locked, 4.0, 0.0, true),
            (Clutch::Locked, 4.0, 100.0, false),
            (Clutch::Slipping, 2.0, 0.0, false),
            (Clutch::Slipping, 4.0, 0.0, true),
            (Clutch::Slipping, 4.0, 100.0, false),
        ] {
            let w0 = if clutch == Clutch::Locked { 0.0 } else { 100.0 };
            let mut d = constant_road(clutch, 1, 0.0, w0);
            let loads = Loads { crank: torque, clutch: torque, brake };
            let e = step(&mut d, loads, dt);
            let case = format!("{clutch:?} {torque} N m, {brake} N braking");
            assert_eq!(d.v > 0.0, moves, "{case}: v = {}", d.v);
            assert_eq!((e.rolling > 0.0, e.brakes), (moves, 0.0), "{case}: {e:?}");
            if clutch == Clutch::Slipping {
                // the crank sees the clutch's torque either way; held, all it passes is slip
                close(d.omega, w0, &format!("{case}: crank"));
                if !moves {
                    close(e.slip, torque * w0 * dt, &format!("{case}: slip"));
                    assert_eq!(e.gearbox, 0.0);
                } else {
                    // from rest the predictor sees no rolling resistance yet: v_m from the drive alone
                    let drive = torque * d.ratio() * 0.95 / d.car.radius;
                    let v_m = 0.5 * dt * drive / d.m_eq();
                    let rolling = d.car.mass * G * d.car.f0;
                    close(d.v, (2.0 * v_m * dt * (drive - rolling) / d.m_eq()).sqrt(), &case);
                }
            } else if !moves {
                assert_eq!((d.omega, e.machines), (0.0, 0.0), "{case}");
            }
        }
    }

    #[test]
    fn at_rest_on_a_grade_the_pull_downhill_counts_against_rolling_at_rest_and_the_brakes() {
        // 10 % downhill the grade pulls 903 N forward against 117 N of rolling at rest: unbraked
        // the car rolls away, declutched or dragging its engine; 1000 N of brakes hold it. On a
        // 40 % climb (3370 N back, rolling at rest m g cos f0 = 110 N), 92.4 N m in first gear
        // (91.8 N m through the clutch as the crankshaft speeds up, 3487 N at the wheels) just
        // moves it (without the cosine, rolling at rest would be 127 N); 85 N m does not.
        for (clutch, grade, torque, brake, moves) in [
            (Clutch::Open, -10.0, 0.0, 0.0, true),
            (Clutch::Locked, -10.0, 0.0, 0.0, true),
            (Clutch::Open, -10.0, 0.0, 1000.0, false),
            (Clutch::Locked, -10.0, 0.0, 1000.0, false),
            (Clutch::Locked, 40.0, 92.4, 0.0, true),
            (Clutch::Locked, 40.0, 85.0, 0.0, false),
        ] {
            let mut d = constant_road(clutch, 1, 0.0, 0.0);
            d.set_grade(grade);
            step(&mut d, Loads { crank: torque, clutch: 0.0, brake }, 0.01);
            assert_eq!(d.v > 0.0, moves, "{clutch:?} on {grade} %, {torque} N m, {brake} N: v = {}", d.v);
        }
    }

    #[test]
    fn a_slip_that_ends_before_mid_step_locks_at_the_start_with_the_impact_loss() {
        // 0.5 rad/s of slip and 100 N m through the clutch: the slip ends in about 0.6 ms, so the
        // clutch locks at the step's start, losing J_p J_v / (J_p + J_v) s^2 / 2, and the rest of
        // the step runs locked (no more slip).
        let mut d = constant_road(Clutch::Slipping, 2, 10.0, 0.0);
        d.omega = d.omega_gear(10.0) + 0.5;
        let (jp, jv) = (d.j_p, d.j_vehicle());
        let e = step(&mut d, Loads { crank: 20.0, clutch: 100.0, brake: 0.0 }, 0.01);
        assert_eq!(d.clutch, Clutch::Locked);
        // (the loss is a difference of kinetic energies near 46 kJ: rounding 1e-11 J)
        let exact = 0.5 * jp * jv / (jp + jv) * 0.25;
        assert!((e.slip - exact).abs() < 1e-15 * stored(&d), "impact loss {} against {exact}", e.slip);
        close(d.omega, d.omega_gear(d.v), "one shaft");
        // the road's work at the locked car's speed: the step runs at the machines' mid-step
        // speed as predicted while slipping, (T - T_c) dt / (2 J_p) = 3.3 rad/s below the locked
        // one, which is 1.1 % of the car's speed (the speed's own change, 0.2 mm/s, adds 2e-5)
        let rolling = d.car.mass * G * d.car.f0;
        let mean = 0.5 * (10.0 + d.v);
        let off = 80.0 / jp * 0.005 * d.car.radius / d.ratio();
        assert!(
            (e.rolling / (rolling * 0.01) - mean).abs() < off + 1e-3,
            "{} m/s",
            e.rolling / (rolling * 0.01)
        );
        // a slip of exactly zero locks at once too, losing nothing (to rounding), even when the
        // machines would make the crankshaft run ahead of the clutch's 100 N m
        let mut d = constant_road(Clutch::Slipping, 2, 10.0, 0.0);
        d.omega = d.omega_gear(10.0);
        let e = step(&mut d, Loads { crank: 200.0, clutch: 100.0, brake: 0.0 }, 0.01);
        assert_eq!(d.clutch, Clutch::Locked);
        assert!(e.slip.abs() < 1e-15 * stored(&d), "{e:?}");
    }

    #[test]
    fn an_opened_clutch_lets_its_spring_go_as_clutch_loss() {
        let mut d = constant_road(Clutch::Open, 2, 10.0, 200.0);
        d.compliance = Some(Compliance { stiffness: 1000.0, damping: 5.0 });
        d.twist = 0.02;
        let e = step(&mut d, Loads::default(), 0.01);
        close(e.slip, 0.5 * 1000.0 * 0.02 * 0.02, "the spring's 0.2 J");
        assert_eq!(d.twist, 0.0);
    }

    #[test]
    fn a_locked_car_stopping_before_mid_step_gives_its_energy_to_the_forces_in_proportion() {
        // 0.05 m/s against 5000 N of brakes stops within 10 ms: the kinetic energy of the car and
        // the crankshaft goes to the brakes and the rolling resistance as their forces, 5000 to
        // m g f0; the crankshaft's part crosses the clutch. A compliant clutch lets go its spring.
        for compliance in [None, Some(Compliance { stiffness: 1000.0, damping: 5.0 })] {
            let mut d = constant_road(Clutch::Locked, 1, 0.05, 0.0);
            d.omega = d.omega_gear(0.05);
            d.compliance = compliance;
            d.twist = if compliance.is_some() { 0.01 } else { 0.0 };
            let (crank, car, spring) = (d.kinetic_crank(), d.kinetic_vehicle(), d.spring_energy());
            let rolling = d.car.mass * G * d.car.f0;
            let e = step(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 5000.0 }, 0.1);
            assert_eq!((d.v, d.omega, d.twist), (0.0, 0.0, 0.0));
            close(e.brakes, (crank + car) * 5000.0 / (5000.0 + rolling), "brakes");
            close(e.rolling, (crank + car) * rolling / (5000.0 + rolling), "rolling");
            close(e.clutch, crank, "through the clutch");
            close(e.slip, spring, "the spring let go");
        }
        // declutched, the car alone stops so; the crankshaft keeps turning, passing nothing
        let mut d = constant_road(Clutch::Open, 1, 0.05, 100.0);
        let car = d.kinetic_vehicle();
        let rolling = d.car.mass * G * d.car.f0;
        let e = step(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 5000.0 }, 0.1);
        assert_eq!((d.v, d.omega, e.clutch), (0.0, 100.0, 0.0));
        close(e.brakes, car * 5000.0 / (5000.0 + rolling), "brakes, declutched");
        close(e.rolling, car * rolling / (5000.0 + rolling), "rolling, declutched");
    }

    #[test]
    fn a_car_stopping_within_the_step_cuts_the_brakes_work_first() {
        // The mid-step speeds come from the torques and forces asked for: here no brakes, so the
        // car still moves at mid-step; 5000 N of brakes at that speed would then take 153 J from
        // the 51 J there are. Rolling stays booked at the mid-step speed and the brakes do only
        // what is left.
        for clutch in [Clutch::Locked, Clutch::Open] {
            let mut d = constant_road(clutch, 1, 0.3, 0.0);
            if clutch == Clutch::Locked {
                d.omega = d.omega_gear(0.3);
            }
            let mid = d.predict_mid(&Loads::default(), 0.1);
            let rolling = d.car.mass * G * d.car.f0;
            let k0 = stored(&d);
            let e = step_at(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 5000.0 }, mid, 0.1);
            assert_eq!((d.v, d.omega), (0.0, 0.0), "{clutch:?}");
            close(e.rolling, rolling * mid.v * 0.1, "rolling at the mid-step speed");
            close(e.brakes, k0 - e.rolling - e.gearbox, "the brakes, what was left");
            assert!(e.brakes < 5000.0 * mid.v * 0.1);
        }
    }

    #[test]
    fn a_clutch_that_takes_more_than_the_crankshaft_has_passes_only_what_it_had() {
        // The mid-step speeds come from the torques asked for; the clutch then takes 100 N m from
        // a crankshaft at 5 rad/s: over 10 ms it could pass 0.5 J J_p w^2 + the machines' work only.
        let mut d = constant_road(Clutch::Slipping, 2, 0.1, 5.0);
        let mid = d.predict_mid(&Loads { crank: 10.0, clutch: 0.0, brake: 0.0 }, 0.01);
        let crank = d.kinetic_crank();
        let e = step_at(&mut d, Loads { crank: 10.0, clutch: 100.0, brake: 0.0 }, mid, 0.01);
        assert_eq!(d.omega, d.omega_gear(d.v), "it locked when the slip ended");
        // all it had and was given, less what the lock gave back to the crankshaft from the car
        close(e.clutch, crank + e.machines - d.kinetic_crank(), "through the clutch");
    }

    #[test]
    fn a_compliant_clutch_whose_car_stops_within_a_sub_step_closes_rigidly_and_books_close() {
        // As above, brakes the mid-step speeds did not expect: a sub-step's car would turn
        // backwards, so the spring lets go and the step ends as one rigid shaft, stopped. The
        // whole car on a 2 % climb too, so that every passive term is booked in two parts.
        let whole = |v| {
            let mut d = constant_road(Clutch::Locked, 1, v, 0.0);
            d.car = CITY_CAR;
            d.set_grade(2.0);
            d
        };
        for mut d in [constant_road(Clutch::Locked, 1, 0.3, 0.0), whole(0.3)] {
            d.omega = d.omega_gear(0.3);
            let c = Compliance { stiffness: 1000.0, damping: 5.0 };
            d.compliance = Some(c);
            let mid = d.predict_mid(&Loads::default(), 0.1);
            let e = step_at(&mut d, Loads { crank: 0.0, clutch: 0.0, brake: 5000.0 }, mid, 0.1);
            assert_eq!((d.v, d.omega, d.twist, d.compliance), (0.0, 0.0, 0.0, Some(c)));
            assert!(e.rolling > 0.0 && e.brakes > 0.0, "{e:?}");
            assert_eq!(e.drag > 0.0 && e.grade > 0.0, d.car.cx > 0.0, "{e:?}");
            if d.car.cx == 0.0 {
                // the sub-steps done and the rigid rest book rolling at mid.v over the whole
                // step; the shortfall comes off the brakes
                let rolling = d.car.mass * G * d.car.f0;
                close(e.rolling, rolling * mid.v * 0.1, "rolling");
            }
        }
    }

    #[test]
    fn a_compliant_clutch_launching_from_rest_closes_rigidly_and_the_car_goes_on() {
        // A twisted spring (50 N m, 2.3 kN at the wheels) launches the car from rest on a 2 %
        // climb against 100 N of brakes. The road's work is booked at the step's mid-step speed,
        // shared evenly among 71 sub-steps; the first one's car, from rest, cannot pay its share,
        // so the spring lets go at once and the whole step runs rigid, the car moving off: each
        // passive term is booked by that rigid rest of the step.
        let mut d = constant_road(Clutch::Locked, 1, 0.0, 0.0);
        d.car = CITY_CAR;
        d.set_grade(2.0);
        let c = Compliance { stiffness: 1000.0, damping: 5.0 };
        (d.compliance, d.twist) = (Some(c), 0.05);
        let e = step(&mut d, Loads { crank: 60.0, clutch: 0.0, brake: 100.0 }, 0.1);
        assert_eq!((d.twist, d.compliance, d.clutch), (0.0, Some(c), Clutch::Locked));
        assert!(d.v > 0.0, "{}", d.v);
        assert!(e.drag > 0.0 && e.rolling > 0.0 && e.grade > 0.0 && e.brakes > 0.0, "{e:?}");
        assert!(e.gearbox > 0.0, "{e:?}");
        close(e.slip, 0.5 * 1000.0 * 0.05 * 0.05, "the spring let go (both shafts at rest: no impact)");
    }

    #[test]
    fn a_twisted_clutch_at_rest_holds_the_car_below_break_away_through_the_gearbox_efficiency() {
        // The spring's torque T_s = m g f0 r / tau balanced by the machines: at the wheels it
        // gives eta = 95 % of rolling at rest (through 1 / eta it would be 105 %): the car stays,
        // and with the crankshaft at rest the twist stays too.
        let mut d = constant_road(Clutch::Locked, 1, 0.0, 0.0);
        let t_s = d.car.mass * G * d.car.f0 * d.car.radius / d.ratio();
        (d.compliance, d.twist) = (Some(Compliance { stiffness: 1000.0, damping: 5.0 }), t_s / 1000.0);
        step(&mut d, Loads { crank: t_s, clutch: 0.0, brake: 0.0 }, 0.01);
        assert_eq!((d.v, d.omega), (0.0, 0.0));
        close(d.twist, t_s / 1000.0, "the twist");
    }

    #[test]
    fn a_stop_gives_the_energy_to_the_forces_resisting_in_proportion_the_brakes_if_none() {
        // 10 m/s, 3 % downhill: drag and rolling resist, the grade pulls (no share); none at all
        // on a frictionless car rolling downhill unbraked: the brakes take it (nothing else can).
        let mut d = constant_road(Clutch::Open, 2, 10.0, 0.0);
        d.car = CITY_CAR;
        d.set_grade(-3.0);
        let r = d.car.resistances_on(10.0, &d.slope);
        assert!(r.drag > 0.0 && r.rolling > 0.0 && r.grade < 0.0);
        let mut e = Energies::default();
        d.stop_on_passive(&mut e, 100.0, 400.0);
        let total = r.drag + r.rolling + 400.0;
        close(e.drag, 100.0 * r.drag / total, "drag");
        close(e.rolling, 100.0 * r.rolling / total, "rolling");
        close(e.brakes, 100.0 * 400.0 / total, "brakes");
        assert_eq!(e.grade, 0.0);
        // uphill the grade resists too
        d.set_grade(3.0);
        let r = d.car.resistances_on(10.0, &d.slope);
        let mut e = Energies::default();
        d.stop_on_passive(&mut e, 100.0, 400.0);
        let total = r.drag + r.rolling + r.grade + 400.0;
        close(e.grade, 100.0 * r.grade / total, "grade");
        close(e.brakes, 100.0 * 400.0 / total, "brakes uphill");
        d.set_grade(-3.0);
        (d.car.f0, d.car.k, d.car.cx) = (0.0, 0.0, 0.0);
        let mut e = Energies::default();
        d.stop_on_passive(&mut e, 100.0, 0.0);
        assert_eq!(e, Energies { brakes: 100.0, ..Energies::default() });
    }

    #[test]
    fn a_shortfall_comes_off_the_brakes_then_rolling_then_drag_then_the_grade() {
        // A negative term (drag pushing, with a tailwind) is not cut; the grade takes the rest.
        let books = Energies { brakes: 3.0, rolling: 2.0, drag: 1.0, grade: 10.0, ..Energies::default() };
        for (deficit, brakes, rolling, drag, grade) in [
            (2.0, 1.0, 2.0, 1.0, 10.0),
            (4.0, 0.0, 1.0, 1.0, 10.0),
            (5.5, 0.0, 0.0, 0.5, 10.0),
            (8.0, 0.0, 0.0, 0.0, 8.0),
        ] {
            let mut e = books;
            ClutchDriveline::spend_less(&mut e, deficit);
            assert_eq!((e.brakes, e.rolling, e.drag, e.grade), (brakes, rolling, drag, grade), "{deficit} J");
        }
        let mut e = Energies { drag: -1.0, ..books };
        ClutchDriveline::spend_less(&mut e, 6.0);
        assert_eq!((e.brakes, e.rolling, e.drag, e.grade), (0.0, 0.0, -1.0, 9.0));
    }

    #[test]
    fn a_compliant_clutch_locking_before_mid_step_books_the_impact_and_the_crankshafts_work() {
        // As the rigid case above, with the spring: the clutch passes what the crankshaft did not
        // keep, impact included, and the books close.
        let mut d = constant_road(Clutch::Slipping, 2, 10.0, 0.0);
        d.compliance = Some(Compliance { stiffness: 1000.0, damping: 5.0 });
        d.omega = d.omega_gear(10.0) + 0.5;
        let crank = d.kinetic_crank();
        let e = step(&mut d, Loads { crank: 20.0, clutch: 100.0, brake: 0.0 }, 0.01);
        assert_eq!(d.clutch, Clutch::Locked);
        close(e.clutch, e.machines - (d.kinetic_crank() - crank), "through the clutch");
        assert!(e.slip > 0.5 * d.j_p * 0.25 * 0.9, "the impact's loss: {e:?}");
    }

    #[test]
    fn a_compliant_clutch_at_rest_winds_its_spring_against_held_wheels_then_breaks_away() {
        // 10 N m on the crankshaft, the wheels held by 2000 N of brakes: the twist is the
        // overdamped oscillator J_p th'' + c th' + k th = T from rest (c twice the critical
        // damping, so the crankshaft never turns back), th = T/k (1 - (r2 e^(r1 t) - r1 e^(r2 t))
        // / (r2 - r1)), r = -s +- sqrt(s^2 - w_n^2); its spring torque stays below T (440 N at the
        // wheels, far below the hold). The sub-steps take the machines' work at the step's
        // mid-step speed, an error that shrinks with the step near its square: 3.2e-4 rad of the
        // 0.01 over 0.1 s at 5 ms, 9.3e-5 at 2.5 ms. Then the brakes let go and the spring moves
        // the car.
        let mut d = constant_road(Clutch::Locked, 1, 0.0, 0.0);
        let c = 2.0 * 2.0 * (1000.0 * d.j_p).sqrt();
        d.compliance = Some(Compliance { stiffness: 1000.0, damping: c });
        let (jp, t, dt) = (d.j_p, 10.0, 0.005);
        let (s, wn2) = (c / (2.0 * jp), 1000.0 / jp);
        let (r1, r2) = (-s + (s * s - wn2).sqrt(), -s - (s * s - wn2).sqrt());
        let mut worst = 0.0_f64;
        for k in 1..=20 {
            let spring = d.spring_energy();
            let e = step(&mut d, Loads { crank: t, clutch: 0.0, brake: 2000.0 }, dt);
            // the spring's work at the mid-sub-step twist is its energy's change, exactly
            close(e.spring, d.spring_energy() - spring, "the spring's energy");
            assert_eq!((d.v, e.rolling, e.brakes), (0.0, 0.0, 0.0), "held at step {k}");
            let x = k as f64 * dt;
            let exact = t / 1000.0 * (1.0 - (r2 * (r1 * x).exp() - r1 * (r2 * x).exp()) / (r2 - r1));
            worst = worst.max((d.twist - exact).abs());
        }
        assert!(d.omega > 0.0 && worst < 4e-4, "{worst} rad of {}", t / 1000.0);
        // As the crankshaft's speed dies away, the machines' work booked at the step's mid-step
        // speed takes a sub-step's speed below 0: the clutch closes rigidly, the spring lets go
        // and the crankshaft stops with the held car, which takes the machines' work still booked.
        for k in 21..=100 {
            let crank = d.kinetic_crank();
            let e = step(&mut d, Loads { crank: t, clutch: 0.0, brake: 2000.0 }, dt);
            assert_eq!(d.v, 0.0, "held at step {k}");
            close(e.clutch, e.machines - (d.kinetic_crank() - crank), "through the clutch");
        }
        for _ in 0..10 {
            step(&mut d, Loads { crank: t, clutch: 0.0, brake: 0.0 }, dt);
        }
        assert!(d.v > 0.0, "released, it moves");
    }

    #[test]
    fn a_new_grade_takes_effect_and_the_same_one_keeps_its_slope() {
        let mut d = constant_road(Clutch::Open, 1, 0.0, 0.0);
        d.set_grade(10.0);
        close(d.slope.sin, 0.1 / 1.01f64.sqrt(), "sin");
        d.slope.sin = 0.5; // the same percent again must not recompute (it is a cache)
        d.set_grade(10.0);
        assert_eq!(d.slope.sin, 0.5);
    }
}
