//! The analytic permanent-magnet motor of thesis section 2.3 in its mono-phase equivalent
//! (equations 2.3.1 to 2.3.9) with the current controller of section 2.4.
//!
//! Armature: L_a di1/dt = V - R_a(T) i1 - K_m w, R_a(T) = R_a0 (1 + alpha (T - T_ref)).
//! Iron branch: L_f di2/dt = K_m w - R_f i2. Its time constant L_f/R_f is below a nanosecond,
//! so over any step this code takes its exact exponential is e^(-10^6): i2 = K_m w / R_f exactly.
//! Torque: T = K_m (i1 - i2) - T_loss(w), T_loss = sign(w) (T_0 + T_2 w^2), its dry friction
//! linear in w below `DRY_FRICTION_BAND`.
//! Thermal node: tau dT/dt + T - T_amb = R_th (R_a i1^2 + R_f i2^2 + w T_loss).

use super::thermal::ThermalNode;
use crate::numerics::linear2::{self, GAUSS5, M2};
use serde::{Deserialize, Serialize};

/// The speed below which the dry friction is linear in the speed, rad/s (0.01 rpm: a car at
/// 6e-5 m/s through tau_T = 4.5; at any speed the models drive, the thesis' sign(w) T_0).
pub const DRY_FRICTION_BAND: f64 = 1e-3;

/// One motor's parameters in the mono-phase equivalent, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorData {
    /// Back-EMF and torque constant, V s/rad = N m/A.
    pub k_m: f64,
    /// Armature resistance at `theta_ref`, ohm.
    pub r_a0: f64,
    /// Armature inductance, H.
    pub l_a: f64,
    /// Iron-loss equivalent resistance and inductance, ohm and H.
    pub r_f: f64,
    pub l_f: f64,
    /// Dry-friction torque, N m.
    pub t0: f64,
    /// Windage coefficient, N m s^2.
    pub t2: f64,
    pub thermal: ThermalNode,
    /// Peak current of the mono-phase equivalent, A.
    pub i_peak: f64,
    /// Rotor inertia, kg m^2.
    pub j: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Maximum speed, rad/s.
    pub omega_max: f64,
    /// Maximum steady-state mechanical power of the datasheet, W: the constant-power part of
    /// the steady-state torque envelope (not a limit of the dynamic model, whose current and
    /// temperature controllers protect it).
    pub p_max: f64,
}

/// Copper temperature coefficient (thesis: 0.00392 1/degC for these motors) and the reference
/// temperature of the datasheet resistance.
pub const ALPHA_COPPER: f64 = 0.00392;
pub const THETA_REF: f64 = 273.15 + 20.0;

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The mono-phase equivalent of a datasheet (thesis Table 2.6.1). The identification, checked
/// against the thesis' characterization points (see the FMU documentation): K_m is half the
/// datasheet torque constant, the datasheet's P_w is the windage loss at maximum speed
/// (T_2 = P_w / w_max^3), T_0 = 0.1 N m is assumed, and the peak current is the one that gives the
/// datasheet's maximum torque (T_max / K_m, which equals sqrt(3)/2 I_p within 0.1 % for the -100).
#[allow(clippy::too_many_arguments)]
pub const fn from_datasheet(
    p_max: f64,
    k_t: f64,
    r_s: f64,
    l_s: f64,
    r_i: f64,
    l_i: f64,
    p_w: f64,
    tau_th: f64,
    r_th: f64,
    t_max: f64,
    j: f64,
    mass: f64,
    rpm_max: f64,
) -> MotorData {
    let k_m = k_t / 2.0;
    let w_max = rpm_max * RPM;
    MotorData {
        k_m,
        r_a0: r_s,
        l_a: l_s,
        r_f: r_i,
        l_f: l_i,
        t0: 0.1,
        t2: p_w / (w_max * w_max * w_max),
        thermal: ThermalNode { r_th, tau: tau_th },
        i_peak: t_max / k_m,
        j,
        mass,
        omega_max: w_max,
        p_max,
    }
}

pub const TMK0175_050: MotorData = from_datasheet(
    15.9e3, 3.86, 1.08, 7.62e-3, 1750.0, 7.62e-6, 1660.0, 100.0, 0.0643, 80.0, 7.8e-3, 15.0, 5170.0,
);
pub const TMK0175_100: MotorData = from_datasheet(
    30.9e3, 4.04, 0.483, 4.15e-3, 972.0, 0.415e-6, 2910.0, 82.0, 0.0352, 164.0, 1.4e-2, 24.0, 4960.0,
);

/// The temperature controller (thesis Figure 2.4.2): 1 below T_max - dT, 0 above T_max,
/// linear between.
pub fn derating(theta: f64, theta_max: f64, delta: f64) -> f64 {
    if theta >= theta_max {
        0.0
    } else if theta <= theta_max - delta {
        1.0
    } else {
        (theta_max - theta) / delta
    }
}

/// Current-controller gains: PI on the torque-producing current with its zero on the armature
/// pole at the reference temperature (Ki / Kp = R_a0 / L_a), so the closed loop is first order
/// with the bandwidth asked for; the loop is integrated exactly, so any internal step is stable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PiGains {
    pub kp: f64,
    pub ki: f64,
}

impl PiGains {
    pub fn for_bandwidth(m: &MotorData, hz: f64) -> PiGains {
        let kp = m.l_a * 2.0 * std::f64::consts::PI * hz;
        PiGains { kp, ki: kp * m.r_a0 / m.l_a }
    }
}

/// A steady operating point (all derivatives zero) at a given temperature.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Steady {
    pub torque: f64,
    pub omega: f64,
    pub i1: f64,
    pub i2: f64,
    pub voltage: f64,
    pub p_copper: f64,
    pub p_iron: f64,
    pub p_mech_loss: f64,
    pub p_elec: f64,
    pub p_mech: f64,
    pub theta: f64,
}

impl Steady {
    pub fn losses(&self) -> f64 {
        self.p_copper + self.p_iron + self.p_mech_loss
    }
    /// Mechanical over electric power when driving, electric over mechanical when braking.
    pub fn efficiency(&self) -> f64 {
        efficiency(self.p_elec, self.p_mech)
    }
}

pub fn efficiency(p_elec: f64, p_mech: f64) -> f64 {
    if p_mech > 0.0 && p_elec > 0.0 {
        p_mech / p_elec
    } else if p_mech < 0.0 && p_elec < 0.0 {
        p_elec / p_mech
    } else {
        0.0
    }
}

impl MotorData {
    pub fn r_a(&self, theta: f64) -> f64 {
        self.r_a0 * (1.0 + ALPHA_COPPER * (theta - THETA_REF))
    }
    /// T_loss(w): dry friction and windage, opposing the motion. Dry friction at rest is no
    /// torque of its own (it holds what is applied, up to T_0), so below `DRY_FRICTION_BAND` it
    /// is taken linear in w rather than as sign(w) T_0: with the sign, a car at rest whose
    /// motors' residual torque predicted 1e-11 rad/s at mid-step engaged the whole T_0, the
    /// current loop held T_0 / K_m against it, and the next step stood at 0 again: a cycle of two
    /// steps at every stop, and a launch that depended on its phase.
    pub fn loss_torque(&self, w: f64) -> f64 {
        if w.abs() < DRY_FRICTION_BAND {
            self.t0 * w / DRY_FRICTION_BAND + w.signum() * self.t2 * w * w
        } else {
            w.signum() * (self.t0 + self.t2 * w * w)
        }
    }
    pub fn iron_current(&self, w: f64) -> f64 {
        self.k_m * w / self.r_f
    }

    /// The steady point that delivers shaft torque `torque` at speed `w` with the copper at `theta`.
    pub fn steady_at(&self, torque: f64, w: f64, theta: f64) -> Steady {
        let t_loss = self.loss_torque(w);
        let i2 = self.iron_current(w);
        let i1 = (torque + t_loss) / self.k_m + i2;
        let r = self.r_a(theta);
        let voltage = r * i1 + self.k_m * w;
        Steady {
            torque,
            omega: w,
            i1,
            i2,
            voltage,
            p_copper: r * i1 * i1,
            p_iron: self.r_f * i2 * i2,
            p_mech_loss: w * t_loss,
            p_elec: voltage * i1,
            p_mech: torque * w,
            theta,
        }
    }

    /// The thermal steady state of a point: the copper loss rises linearly with temperature, so
    /// the fixed point has a closed form. None if the losses outgrow the cooling (runaway).
    pub fn steady(&self, torque: f64, w: f64, ambient: f64) -> Option<Steady> {
        let cold = self.steady_at(torque, w, THETA_REF);
        let i1sq = cold.i1 * cold.i1;
        let rth = self.thermal.r_th;
        let gain = rth * self.r_a0 * ALPHA_COPPER * i1sq;
        if gain >= 1.0 {
            return None;
        }
        let theta = (ambient
            + rth * (self.r_a0 * i1sq * (1.0 - ALPHA_COPPER * THETA_REF) + cold.p_iron + cold.p_mech_loss))
            / (1.0 - gain);
        Some(self.steady_at(torque, w, theta))
    }

    /// The largest steady shaft torque (driving, `sign` = 1, or braking, -1) at speed w, with the
    /// current and temperature controllers and the DC-bus voltage as limits; with
    /// `theta_max` = infinity, the thermal limit is left out.
    pub fn steady_limit(
        &self,
        w: f64,
        sign: f64,
        ambient: f64,
        v_dc: f64,
        theta_max: f64,
        delta: f64,
    ) -> Steady {
        let ok = |i3: f64| -> Option<Steady> {
            let torque = self.k_m * i3 - self.loss_torque(w);
            let s = self.steady(torque, w, ambient)?;
            let limit = self.i_peak * derating(s.theta, theta_max, delta);
            (i3.abs() <= limit + 1e-12 && s.voltage.abs() <= v_dc).then_some(s)
        };
        let (mut lo, mut hi) = (0.0, self.i_peak);
        let fallback = self.steady_at(-self.loss_torque(w), w, ambient);
        let mut best = match ok(0.0) {
            Some(s) => s,
            None => return fallback,
        };
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            match ok(sign * mid) {
                Some(s) => {
                    best = s;
                    lo = mid
                }
                None => hi = mid,
            }
        }
        best
    }
}

/// The electrical states of the armature and its current controller.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Armature {
    /// Armature current i1, A.
    pub i1: f64,
    /// Integral of the current error, A s.
    pub z: f64,
}

/// What is held over a step.
#[derive(Clone, Copy, Debug)]
pub struct Held {
    pub omega: f64,
    pub v_dc: f64,
    /// Reference of the torque-producing current i3 = i1 - i2, already limited.
    pub i_ref: f64,
    pub theta: f64,
}

/// Energies over a step, J.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Energies {
    pub electric: f64,
    pub copper: f64,
    pub iron: f64,
    pub mech_loss: f64,
    pub mechanical: f64,
    /// Integral of the shaft torque, N m s: what a driveline integrates (defined at standstill too).
    pub impulse: f64,
}

impl Energies {
    pub fn add(&mut self, o: &Energies) {
        self.electric += o.electric;
        self.copper += o.copper;
        self.iron += o.iron;
        self.mech_loss += o.mech_loss;
        self.mechanical += o.mechanical;
        self.impulse += o.impulse;
    }
    pub fn losses(&self) -> f64 {
        self.copper + self.iron + self.mech_loss
    }
}

/// The loop in one of its two regimes over a piece of a step.
enum Regime {
    /// The PI output is within +-V_dc: a linear system in (i1, z), solved exactly.
    Linear { a: M2, eq: [f64; 2] },
    /// The output is held at the limit `v`; i1 relaxes exponentially towards (v - K w) / R and
    /// the integrator tracks the limit, z = (v - Kp e) / Ki (anti-windup), so the loop resumes
    /// without a jump as soon as the linear dynamics would move the voltage back inside.
    Saturated { v: f64 },
}

struct Loop<'a> {
    m: &'a MotorData,
    g: PiGains,
    h: Held,
    r: f64,
    i2: f64,
}

impl Loop<'_> {
    fn error(&self, i1: f64) -> f64 {
        self.h.i_ref + self.i2 - i1
    }

    fn pi_output(&self, x: &Armature) -> f64 {
        self.g.kp * self.error(x.i1) + self.g.ki * x.z
    }

    /// dV/dt of the unclamped PI output if the inverter applied `v`.
    fn output_rate(&self, i1: f64, v: f64) -> f64 {
        let di1 = (v - self.r * i1 - self.m.k_m * self.h.omega) / self.m.l_a;
        -self.g.kp * di1 + self.g.ki * self.error(i1)
    }

    fn regime(&self, x: &Armature) -> Regime {
        let v = self.pi_output(x);
        let vdc = self.h.v_dc;
        if v.abs() >= vdc * (1.0 - 1e-12) {
            let lim = v.signum() * vdc;
            if v.abs() > vdc * (1.0 + 1e-9) || lim * self.output_rate(x.i1, lim) > 0.0 {
                return Regime::Saturated { v: lim };
            }
        }
        let (l, kp, ki) = (self.m.l_a, self.g.kp, self.g.ki);
        let a = [[-(kp + self.r) / l, ki / l], [-1.0, 0.0]];
        let b = [(kp * (self.h.i_ref + self.i2) - self.m.k_m * self.h.omega) / l, self.h.i_ref + self.i2];
        let eq = linear2::equilibrium(&a, &b).expect("det = Ki/L > 0");
        Regime::Linear { a, eq }
    }

    fn state(&self, reg: &Regime, x0: &Armature, t: f64) -> (Armature, f64) {
        match reg {
            Regime::Linear { a, eq } => {
                let s = linear2::state_at(a, eq, &[x0.i1, x0.z], t);
                let x = Armature { i1: s[0], z: s[1] };
                (x, self.pi_output(&x))
            }
            Regime::Saturated { v } => {
                let inf = (v - self.m.k_m * self.h.omega) / self.r;
                let i1 = inf + (x0.i1 - inf) * (-self.r / self.m.l_a * t).exp();
                (Armature { i1, z: (v - self.g.kp * self.error(i1)) / self.g.ki }, *v)
            }
        }
    }

    /// How long the regime lasts from x0, up to `h`: until the PI output crosses the DC-bus limit
    /// (linear), or until the loop would pull the voltage back inside (saturated); the instant
    /// is located by bisection on the exact solution.
    fn duration(&self, reg: &Regime, x0: &Armature, h: f64) -> f64 {
        let leaves = |t: f64| -> bool {
            let (x, _) = self.state(reg, x0, t);
            match reg {
                Regime::Linear { .. } => self.pi_output(&x).abs() > self.h.v_dc,
                Regime::Saturated { v } => v * self.output_rate(x.i1, *v) < 0.0,
            }
        };
        let probe = [0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0];
        let Some(k) = probe.iter().position(|f| leaves(f * h)) else {
            return h;
        };
        let (mut lo, mut hi) = (if k == 0 { 0.0 } else { probe[k - 1] * h }, probe[k] * h);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if leaves(mid) {
                hi = mid
            } else {
                lo = mid
            }
        }
        // Never a zero-length piece: progress is guaranteed.
        hi.max(h * 1e-9)
    }
}

/// The linear regime in modal form, x(t) = x* + u1 e^{l1 t} + u2 e^{l2 t}, for real distinct
/// eigenvalues (what these gains give): energies have closed forms and the PI output has at most
/// one extremum, so a piece needs a handful of exponentials instead of a quadrature and probes.
struct Modal {
    l: [f64; 2],
    eq: [f64; 2],
    u: [[f64; 2]; 2],
}

impl Modal {
    fn new(a: &M2, eq: &[f64; 2], x0: &Armature) -> Option<Modal> {
        let tr = a[0][0] + a[1][1];
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let disc = 0.25 * tr * tr - det;
        if disc <= 1e-6 * 0.25 * tr * tr {
            return None; // complex or nearly repeated: the general path
        }
        let d = disc.sqrt();
        let (l1, l2) = (0.5 * tr + d, 0.5 * tr - d);
        let dx = [x0.i1 - eq[0], x0.z - eq[1]];
        // Sylvester: e^{At} = [e^{l1 t} (A - l2 I) - e^{l2 t} (A - l1 I)] / (l1 - l2)
        let m = |lam: f64| linear2::mul(&[[a[0][0] - lam, a[0][1]], [a[1][0], a[1][1] - lam]], &dx);
        let (p, q) = (m(l2), m(l1));
        let k = 1.0 / (l1 - l2);
        Some(Modal { l: [l1, l2], eq: *eq, u: [[p[0] * k, p[1] * k], [-q[0] * k, -q[1] * k]] })
    }
}

/// Integrals over [0, d] of products of (c0 + c1 e^{l1 t} + c2 e^{l2 t}): the table of
/// int e^{(r_j + r_k) t} dt for the rates r = (0, l1, l2) is made once per piece.
#[derive(Clone, Copy, Debug, Default)]
struct Products {
    e: [[f64; 3]; 3],
    /// e^{l1 d} and e^{l2 d}, for the state at the end of the piece.
    end: [f64; 2],
}

/// The last whole step's table, kept between steps: the rates depend only on the gains and the
/// resistance, so a caller that holds the resistance (a motor whose temperature moved less than a
/// band) and steps with one length reuses its two exponentials: a table is reused only for the
/// very same rates and rounded length (`numerics::rounded_length`: a host's equal steps differ
/// by ulps of the time), and the table is the one computed anew at that length.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rates {
    key: [f64; 3],
    products: Products,
}

impl Rates {
    fn products(&mut self, l: [f64; 2], d: f64) -> Products {
        let key = [l[0], l[1], crate::numerics::rounded_length(d)];
        if key != self.key {
            self.products = Products::new(l, key[2]);
            self.key = key;
        }
        self.products
    }
}

impl Products {
    fn new(l: [f64; 2], d: f64) -> Products {
        let m1 = |lam: f64| (lam * d).exp_m1();
        let (x1, x2) = (m1(l[0]), m1(l[1]));
        let f = |lam: f64, x: f64| if lam == 0.0 { d } else { x / lam };
        let (a, b) = (f(l[0], x1), f(l[1], x2));
        // e^{2 l d} - 1 = x (x + 2); e^{(l1 + l2) d} - 1 = x1 + x2 + x1 x2
        let (c, dd, ee) = (
            f(2.0 * l[0], x1 * (x1 + 2.0)),
            f(l[0] + l[1], x1 + x2 + x1 * x2),
            f(2.0 * l[1], x2 * (x2 + 2.0)),
        );
        Products { e: [[d, a, b], [a, c, dd], [b, dd, ee]], end: [1.0 + x1, 1.0 + x2] }
    }
    fn at_end(&self, c: [f64; 3]) -> f64 {
        c[0] + c[1] * self.end[0] + c[2] * self.end[1]
    }
    /// a^T E b, summed in row order (the order fixes the last bits of every motor energy).
    fn of(&self, a: [f64; 3], b: [f64; 3]) -> f64 {
        a.iter()
            .zip(&self.e)
            .flat_map(|(aj, row)| b.iter().zip(row).map(move |(bk, e)| aj * bk * e))
            .fold(0.0, |sum, x| sum + x)
    }
}

impl Loop<'_> {
    /// The energies of one piece and its final state, in closed form where the regime allows.
    fn piece(&self, reg: &Regime, x0: &Armature, left: f64, rates: &mut Rates) -> (f64, Armature, [f64; 3]) {
        let kp = self.g.kp;
        let ki = self.g.ki;
        match reg {
            Regime::Linear { a, eq } => {
                if let Some(m) = Modal::new(a, eq, x0) {
                    // V(t) = Kp (iref + i2 - i1) + Ki z, also of modal form
                    let v_eq = kp * (self.h.i_ref + self.i2 - m.eq[0]) + ki * m.eq[1];
                    let p = [-kp * m.u[0][0] + ki * m.u[0][1], -kp * m.u[1][0] + ki * m.u[1][1]];
                    let v_at = |t: f64| v_eq + p[0] * (m.l[0] * t).exp() + p[1] * (m.l[1] * t).exp();
                    let vdc = self.h.v_dc;
                    let mut d = left;
                    let out = |t: f64| v_at(t).abs() > vdc;
                    let i1 = [m.eq[0], m.u[0][0], m.u[1][0]];
                    let z = [m.eq[1], m.u[0][1], m.u[1][1]];
                    let v = [v_eq, p[0], p[1]];
                    let whole = rates.products(m.l, left);
                    // The output's only extremum, where p1 l1 e^{l1 t} + p2 l2 e^{l2 t} = 0.
                    // Both rates are negative, so |V| never exceeds |V*| + |p1| + |p2|: when that
                    // bound is inside the bus voltage (most steps), no crossing needs looking for.
                    let bounded = v_eq.abs() + p[0].abs() + p[1].abs() <= vdc;
                    let ratio = -(p[1] * m.l[1]) / (p[0] * m.l[0]);
                    let t_ext = if !bounded && ratio > 0.0 { ratio.ln() / (m.l[0] - m.l[1]) } else { -1.0 };
                    let first_out = if bounded {
                        None
                    } else if t_ext > 0.0 && t_ext < left && out(t_ext) {
                        Some(t_ext)
                    } else if whole.at_end(v).abs() > vdc {
                        Some(left)
                    } else {
                        None
                    };
                    if let Some(hi) = first_out {
                        // V is monotone on [0, hi]: bisect to the crossing.
                        let (mut lo, mut hi) = (0.0, hi);
                        for _ in 0..60 {
                            let mid = 0.5 * (lo + hi);
                            if out(mid) {
                                hi = mid
                            } else {
                                lo = mid
                            }
                        }
                        d = hi.max(left * 1e-9);
                    }
                    let pr = if d == left { whole } else { Products::new(m.l, d) };
                    let ints = [pr.of(v, i1), pr.of(i1, i1), pr.of(i1, [1.0, 0.0, 0.0])];
                    return (d, Armature { i1: pr.at_end(i1), z: pr.at_end(z) }, ints);
                }
            }
            Regime::Saturated { v } => {
                let k = self.r / self.m.l_a;
                let inf = (v - self.m.k_m * self.h.omega) / self.r;
                let c = x0.i1 - inf;
                let d = self.duration(reg, x0, left);
                let pr = Products::new([-k, 0.0], d);
                let i1 = [inf, c, 0.0];
                let ints = [pr.of([*v, 0.0, 0.0], i1), pr.of(i1, i1), pr.of(i1, [1.0, 0.0, 0.0])];
                return (d, self.state(reg, x0, d).0, ints);
            }
        }
        // General path: probes for the regime change, 5-point Gauss-Legendre for the energies.
        let d = self.duration(reg, x0, left);
        let mut ints = [0.0; 3];
        for (node, w) in GAUSS5 {
            let (s, v) = self.state(reg, x0, node * d);
            ints[0] += w * v * s.i1 * d;
            ints[1] += w * s.i1 * s.i1 * d;
            ints[2] += w * s.i1 * d;
        }
        (d, self.state(reg, x0, d).0, ints)
    }
}

impl MotorData {
    /// Advances the armature and its controller by h with `held` constant, and returns the
    /// energies of the step, integrated exactly over every piece between regime changes.
    pub fn advance(&self, g: PiGains, held: Held, x: &mut Armature, h: f64) -> Energies {
        self.advance_cached(g, held, x, h, &mut Rates::default())
    }

    /// `advance` with the caller's table of the loop's rates, kept from its last step.
    pub fn advance_cached(
        &self,
        g: PiGains,
        held: Held,
        x: &mut Armature,
        h: f64,
        rates: &mut Rates,
    ) -> Energies {
        let lp = Loop { m: self, g, h: held, r: self.r_a(held.theta), i2: self.iron_current(held.omega) };
        let mut e = Energies::default();
        let t_loss = self.loss_torque(held.omega);
        let p_iron = self.r_f * lp.i2 * lp.i2;
        let mut left = h;
        let mut pieces = 0;
        while left > 0.0 {
            let reg = lp.regime(x);
            if let Regime::Saturated { .. } = reg {
                *x = lp.state(&reg, x, 0.0).0; // the integrator joins the tracked value
            }
            let (d, end, [vi, i1sq, i1]) = if pieces < 64 {
                lp.piece(&reg, x, left, rates)
            } else {
                let (x1, _) = lp.state(&reg, x, left);
                let (_, _, ints) = lp.piece(&reg, x, left, rates);
                (left, x1, ints)
            };
            e.add(&Energies {
                electric: vi,
                copper: lp.r * i1sq,
                iron: p_iron * d,
                mech_loss: held.omega * t_loss * d,
                // w K i3 - w T_loss, with w K i2 = R_f i2^2
                mechanical: held.omega * self.k_m * i1 - p_iron * d - held.omega * t_loss * d,
                impulse: self.k_m * (i1 - lp.i2 * d) - t_loss * d,
            });
            *x = end;
            left = if d >= left { 0.0 } else { left - d };
            pieces += 1;
        }
        e
    }

    /// The PI output voltage in the state x (what the inverter applies, before the DC-bus clamp).
    pub fn inverter_voltage(&self, g: PiGains, held: Held, x: &Armature) -> f64 {
        let v = g.kp * (held.i_ref + self.iron_current(held.omega) - x.i1) + g.ki * x.z;
        v.clamp(-held.v_dc, held.v_dc)
    }

    /// Steady-state limits of the torque-producing current now: the current limit and what the
    /// DC-bus voltage allows at this speed and temperature. (driving, braking)
    pub fn current_range(&self, w: f64, theta: f64, v_dc: f64, i_limit: f64) -> (f64, f64) {
        let r = self.r_a(theta);
        let i2 = self.iron_current(w);
        let hi = ((v_dc - self.k_m * w) / r - i2).min(i_limit);
        let lo = ((-v_dc - self.k_m * w) / r - i2).max(-i_limit);
        (hi, lo)
    }
}

/// The range of the armature current i1 in which the steady electric power (Ra i1 + Km w) i1
/// stays within [p_min, p_max] (p_min <= 0 <= p_max), the piece that holds i1 = 0: what the
/// inverter may take while the pack allows drawing p_max and returning -p_min. The power is a
/// parabola in i1 with its least value -(Km w)^2 / 4Ra at i1 = -Km w / 2Ra; a return beyond it
/// does not bind. The roots near zero are taken in the form 2P / (b + sqrt(b^2 + 4aP)), exact
/// for a small resistance and at Ra = 0. (hi, lo)
pub fn power_current_range(r: f64, emf: f64, p_max: f64, p_min: f64) -> (f64, f64) {
    // in the frame where the back-EMF b is not negative; mirrored back at the end
    let b = emf.abs();
    let d_max = b * b + 4.0 * r * p_max;
    let hi = if p_max.is_infinite() || (b == 0.0 && r == 0.0) {
        f64::INFINITY
    } else if p_max <= 0.0 {
        0.0
    } else {
        2.0 * p_max / (b + d_max.sqrt())
    };
    // the other root of p_max, where the current reverses against the back-EMF
    let far = if r > 0.0 && p_max.is_finite() { -(b + d_max.sqrt()) / (2.0 * r) } else { f64::NEG_INFINITY };
    let d_min = b * b + 4.0 * r * p_min;
    let lo = if b > 0.0 && d_min > 0.0 { 2.0 * p_min / (b + d_min.sqrt()) } else { far };
    if emf >= 0.0 {
        (hi, lo)
    } else {
        (-lo, -hi)
    }
}

/// `power_current_range` for a current that moves from `now` over a step: the piece of the range
/// that holds `now`. With the inductance's share of a short step (the resistance then R + L/2h)
/// the return's parabola is narrow, and the return it allows can exclude an interval around
/// its vertex: a braking current beyond that interval (larger, returning less as more of it
/// goes into copper and the field) is in the window as well, and the piece that holds zero
/// would pull it back across the excluded interval, giving the pack more than the window at
/// the step's end and leaving the motor short of its braking torque the shorter the step.
pub fn power_current_piece(r: f64, emf: f64, p_max: f64, p_min: f64, now: f64) -> (f64, f64) {
    let (hi, lo) = power_current_range(r, emf, p_max, p_min);
    let b = emf.abs();
    let x = if emf >= 0.0 { now } else { -now };
    let d_min = b * b + 4.0 * r * p_min;
    if !(r > 0.0 && b > 0.0 && d_min > 0.0) {
        return (hi, lo);
    }
    let far_min = -(b + d_min.sqrt()) / (2.0 * r);
    if x > far_min {
        return (hi, lo);
    }
    let d_max = b * b + 4.0 * r * p_max;
    let far_max = if p_max.is_finite() { -(b + d_max.sqrt()) / (2.0 * r) } else { f64::NEG_INFINITY };
    if emf >= 0.0 {
        (far_min, far_max)
    } else {
        (-far_max, -far_min)
    }
}

impl MotorData {
    /// The range of the torque-producing current i3 = i1 - i2 within the power window at speed
    /// w and temperature theta (steady state). (driving, braking)
    pub fn power_range(&self, w: f64, theta: f64, p_max: f64, p_min: f64) -> (f64, f64) {
        let (hi, lo) = power_current_range(self.r_a(theta), self.k_m * w, p_max, p_min);
        let i2 = self.iron_current(w);
        (hi - i2, lo - i2)
    }

    /// The steady-state envelope of thesis Figure 2.3.4a at speed w: the peak current, the
    /// datasheet's maximum steady power and the DC-bus voltage (at the point's own steady
    /// temperature); the temperature reached on it is the thermal node's business, as at point A.
    pub fn envelope(&self, w: f64, sign: f64, ambient: f64, v_dc: f64) -> Steady {
        let s = self.steady_limit(w, sign, ambient, v_dc, f64::INFINITY, 1.0);
        let cap = if w.abs() > 0.0 { self.p_max / w.abs() } else { f64::INFINITY };
        if s.torque.abs() > cap {
            self.steady(sign * cap, w, ambient).unwrap_or(s)
        } else {
            s
        }
    }
}

/// The steady points A, B and C of thesis section 2.3 (Figure 2.3.4) for the TMK0175-100 in air
/// at 20 degC: (torque N m, speed rpm, temperature degC, efficiency where the thesis gives one).
/// A: 164 N m at 500 rpm, about 230 degC and below 60 %; B: 74 N m at 2150 rpm, about 63 degC
/// and about 90 %; C: 80 N m at 3700 rpm, about 130 degC.
pub const FIGURE_2_3_4_POINTS: [(f64, f64, f64, Option<f64>); 3] =
    [(164.0, 500.0, 230.0, Some(0.60)), (74.0, 2150.0, 63.0, Some(0.90)), (80.0, 3700.0, 130.0, None)];

#[cfg(test)]
mod tests {

    #[test]
    fn the_power_window_bounds_the_armature_current_where_the_steady_power_meets_it() {
        // R = 0.1 ohm, back-EMF 100 V: P(i) = 0.1 i^2 + 100 i
        let p = |i: f64| 0.1 * i * i + 100.0 * i;
        // 10 kW drawn: 0.1 i^2 + 100 i = 1e4 -> i = (-100 + sqrt(1e4 + 4e3)) / 0.2 = 91.6080 A
        // 5 kW returned: i = (-100 + sqrt(1e4 - 2e3)) / 0.2 = -52.7864 A
        let (hi, lo) = power_current_range(0.1, 100.0, 1e4, -5e3);
        assert!((hi - 91.60797831).abs() < 1e-6 && (lo + 52.78640450).abs() < 1e-6, "{hi} {lo}");
        assert!((p(hi) - 1e4).abs() < 1e-9 && (p(lo) + 5e3).abs() < 1e-9);
        // reversed: the same window mirrored
        let (hi_r, lo_r) = power_current_range(0.1, -100.0, 1e4, -5e3);
        assert_eq!((hi_r, lo_r), (-lo, -hi));
        // a return beyond the most the machine can generate, b^2 / 4R = 25 kW, does not bind:
        // the bound is the far root of the drawn power, (-100 - sqrt(14000)) / 0.2
        let (_, lo) = power_current_range(0.1, 100.0, 1e4, -30e3);
        assert!((lo + (100.0 + 14000f64.sqrt()) / 0.2).abs() < 1e-9, "{lo}");
        // at standstill: +-sqrt(P / R); without resistance: P / b; no window: no bound
        let (hi, lo) = power_current_range(0.1, 0.0, 1e4, -5e3);
        assert!((hi - 316.227766).abs() < 1e-5 && (lo + hi).abs() < 1e-12 * hi);
        let (hi, lo) = power_current_range(0.0, 100.0, 1e4, -5e3);
        assert_eq!((hi, lo), (100.0, -50.0));
        let (hi, lo) = power_current_range(0.1, 100.0, f64::INFINITY, f64::NEG_INFINITY);
        assert_eq!((hi, lo), (f64::INFINITY, f64::NEG_INFINITY));
        // nothing allowed: no current either way, at speed and at standstill
        assert_eq!(power_current_range(0.1, 100.0, 0.0, 0.0), (0.0, 0.0));
        let (hi, lo) = power_current_range(0.1, 0.0, 0.0, 0.0);
        assert!(hi == 0.0 && lo == 0.0, "{hi} {lo}");
    }
    use super::*;
    const C: f64 = 273.15;

    fn at(torque: f64, rpm: f64) -> Steady {
        TMK0175_100.steady(torque, rpm * RPM, C + 20.0).unwrap()
    }

    #[test]
    fn characterization_points_of_the_thesis() {
        // The thesis reads its temperatures and efficiencies off a figure: within 8 K and 3 points.
        for (name, (t, rpm, theta, eta)) in ["A", "B", "C"].iter().zip(FIGURE_2_3_4_POINTS) {
            let s = at(t, rpm);
            println!("{name} {:.1} degC {:.1} %", s.theta - C, 100.0 * s.efficiency());
            assert!((s.theta - C - theta).abs() <= 8.0, "{name}: {} degC", s.theta - C);
            if let Some(eta) = eta {
                assert!((s.efficiency() - eta).abs() <= 0.03, "{name}: {}", s.efficiency());
            }
        }
    }

    #[test]
    fn thermal_step_responses_of_figures_2_3_2_and_3_7_11() {
        // 3125 W into the TMK0175-100 and 1711 W into the TMK0175-050 from 20 degC: the closed form
        // 20 + Rth P (1 - e^{-t/tau}), settling at 130 degC with the initial slope Rth P / tau.
        for (m, p) in [(TMK0175_100, 3125.0), (TMK0175_050, 1711.0)] {
            let (rth, tau) = (m.thermal.r_th, m.thermal.tau);
            // the datasheet's Rth P is 110 K to its 3 digits (0.0643 K/W x 1711 W = 110.02 K)
            assert!((m.thermal.steady(C + 20.0, p) - (C + 130.0)).abs() < 0.03);
            let mut theta = C + 20.0;
            for k in 1..=1000 {
                theta = m.thermal.step(theta, C + 20.0, p, 1.0);
                let t = k as f64;
                let closed = C + 20.0 + rth * p * (1.0 - (-t / tau).exp());
                // exact for held power: a thousand steps add a thousand roundings of 400 K (6e-14 each)
                assert!((theta - closed).abs() < 1e-10, "t = {t}: {theta} vs {closed}");
            }
            let first = m.thermal.step(C + 20.0, C + 20.0, p, 1e-3) - (C + 20.0);
            assert!((first / 1e-3 - rth * p / tau).abs() < 1e-3 * rth * p / tau);
        }
    }

    #[test]
    fn envelope_has_its_three_parts() {
        let m = TMK0175_100;
        let amb = C + 20.0;
        let low = m.envelope(500.0 * RPM, 1.0, amb, 850.0);
        assert!((low.torque - (164.0 - m.loss_torque(500.0 * RPM))).abs() < 1e-6, "{}", low.torque);
        let mid = m.envelope(3700.0 * RPM, 1.0, amb, 850.0);
        assert!((mid.torque - 30.9e3 / (3700.0 * RPM)).abs() < 1e-6);
        // Near 4000 rpm the back-EMF approaches 850 V and the voltage limit takes over; above
        // 4018 rpm (K w = 850 V) the motor cannot drive at all.
        let high = m.envelope(3950.0 * RPM, 1.0, amb, 850.0);
        assert!(
            high.torque < 30.9e3 / (3950.0 * RPM) - 1.0 && (high.voltage - 850.0).abs() < 1e-6,
            "{high:?}"
        );
        assert!(m.envelope(4100.0 * RPM, 1.0, amb, 850.0).torque <= 0.0);
    }

    #[test]
    fn the_datasheet_identification_of_table_2_6_1() {
        // K_m half the datasheet's 4.04 V s/rad, T_2 the windage P_w at w_max cubed, I_p the
        // maximum torque over K_m
        let m = TMK0175_100;
        let w_max = 4960.0 * RPM;
        assert_eq!((m.k_m, m.r_a0, m.l_a, m.r_f, m.l_f, m.t0), (2.02, 0.483, 4.15e-3, 972.0, 0.415e-6, 0.1));
        assert!((m.t2 * w_max.powi(3) - 2910.0).abs() < 1e-9 && (m.omega_max - w_max).abs() < 1e-12);
        assert!((m.i_peak * 2.02 - 164.0).abs() < 1e-12);
        assert_eq!(
            (m.j, m.mass, m.p_max, m.thermal.r_th, m.thermal.tau),
            (1.4e-2, 24.0, 30.9e3, 0.0352, 82.0)
        );
    }

    #[test]
    fn a_steady_point_books_every_watt_and_sits_on_its_thermal_fixed_point() {
        // V i1 = R i1^2 + K w i1 and K w i1 = w (T + T_loss) + R_f i2^2: the electric power is
        // the shaft's plus the three losses, to the roundings of a few 1e4 W (1e-9 relative);
        // the temperature is the node's: theta - ambient = R_th (losses at theta)
        let m = TMK0175_100;
        for (t, w) in [(74.0, 225.0), (-60.0, 300.0), (40.0, -150.0), (-30.0, -100.0), (10.0, 0.0)] {
            let s = m.steady(t, w, C + 20.0).unwrap();
            assert!((s.p_elec - s.p_mech - s.losses()).abs() < 1e-9 * s.p_elec.abs().max(1.0), "{s:?}");
            assert!((s.theta - C - 20.0 - m.thermal.r_th * s.losses()).abs() < 1e-9, "{s:?}");
            assert!((s.p_copper - m.r_a(s.theta) * s.i1 * s.i1).abs() < 1e-9 * s.p_copper.max(1.0));
            assert!((s.p_mech_loss - w * m.loss_torque(w)).abs() < 1e-12 && s.p_mech_loss >= 0.0);
            assert!((s.voltage - m.r_a(s.theta) * s.i1 - m.k_m * w).abs() < 1e-9);
            assert_eq!((s.torque, s.omega), (t, w));
        }
        // the copper loss outgrowing the cooling: R_th R_a0 alpha i1^2 >= 1 at i1 = 241 A
        let runaway = (1.0 / (m.thermal.r_th * m.r_a0 * ALPHA_COPPER)).sqrt();
        assert!(m.steady(m.k_m * runaway * 1.01, 0.0, C + 20.0).is_none());
        assert!(m.steady(m.k_m * runaway * 0.99, 0.0, C + 20.0).is_some());
    }

    #[test]
    fn losses_oppose_the_motion_and_efficiency_reads_the_power_flow() {
        let m = TMK0175_100;
        assert_eq!(m.loss_torque(0.0), 0.0);
        // continuous through rest: a speed of 1e-11 rad/s engages no dry friction to speak of
        assert!(m.loss_torque(1e-11).abs() <= 1e-8 * m.t0 * (1.0 + 1e-12) && m.loss_torque(-1e-11) < 0.0);
        let edge = m.loss_torque(DRY_FRICTION_BAND * (1.0 - 1e-12));
        assert!((edge - m.loss_torque(DRY_FRICTION_BAND)).abs() < 1e-9 * m.t0, "{edge}");
        assert_eq!(m.loss_torque(100.0), 0.1 + m.t2 * 1e4);
        assert_eq!(m.loss_torque(-100.0), -(0.1 + m.t2 * 1e4));
        assert!((m.iron_current(-97.2) + 2.02 * 0.1).abs() < 1e-15);
        // driving: mechanical over electric; braking: electric over mechanical; else none
        assert_eq!(efficiency(100.0, 90.0), 0.9);
        assert_eq!(efficiency(-90.0, -100.0), 0.9);
        assert_eq!(
            (efficiency(100.0, -10.0), efficiency(-10.0, 100.0), efficiency(0.0, 0.0)),
            (0.0, 0.0, 0.0)
        );
        // no shaft power while generating: none (not -inf); none drawn while braking: +0, not -0
        assert_eq!(efficiency(-10.0, 0.0), 0.0);
        assert!(efficiency(0.0, -10.0).is_sign_positive());
        let s = m.steady(-50.0, 300.0, C + 20.0).unwrap();
        assert_eq!(s.efficiency(), s.p_elec / s.p_mech);
    }

    #[test]
    fn the_current_range_is_what_the_bus_drives_through_the_back_emf() {
        // below the current limit the range's ends are the currents at +-V_dc in steady state
        let m = TMK0175_100;
        let (w, theta, v_dc) = (350.0, C + 80.0, 850.0);
        let (hi, lo) = m.current_range(w, theta, v_dc, 1e4);
        let i2 = m.iron_current(w);
        for (i3, v) in [(hi, v_dc), (lo, -v_dc)] {
            assert!((m.r_a(theta) * (i3 + i2) + m.k_m * w - v).abs() < 1e-9, "{i3} A");
        }
        assert_eq!(m.current_range(w, theta, v_dc, 20.0), (20.0, -20.0));
        // the inverter's voltage is the PI output clamped to the bus
        let g = PiGains::for_bandwidth(&m, 100.0);
        assert!(
            (g.ki / g.kp - m.r_a0 / m.l_a).abs() < 1e-9
                && (g.kp - m.l_a * 200.0 * std::f64::consts::PI).abs() < 1e-12
        );
        let held = Held { omega: w, v_dc, i_ref: 10.0, theta };
        for (z, v) in [(0.0, g.kp * (10.0 + i2 - 3.0)), (10.0, v_dc), (-10.0, -v_dc)] {
            assert_eq!(m.inverter_voltage(g, held, &Armature { i1: 3.0, z }), v, "z = {z}");
        }
    }

    #[test]
    fn the_steady_limit_holds_the_temperature_controllers_ramp_and_brakes_as_it_drives() {
        // at 1000 rpm the peak current heats the copper far past 130 degC: the limit is the
        // current whose steady temperature sits on the derating ramp, i = I_p derating(theta)
        let m = TMK0175_100;
        let (w, amb) = (1000.0 * RPM, C + 20.0);
        for sign in [1.0, -1.0] {
            let s = m.steady_limit(w, sign, amb, 850.0, C + 130.0, 10.0);
            let i3 = s.i1 - s.i2;
            assert!(s.theta > C + 120.0 && s.theta < C + 130.0, "{s:?}");
            assert!((i3.abs() - m.i_peak * derating(s.theta, C + 130.0, 10.0)).abs() < 1e-6, "{s:?}");
            assert_eq!(i3.signum(), sign);
            let free = m.steady_limit(w, sign, amb, 850.0, f64::INFINITY, 1.0);
            assert!((free.i1 - free.i2 - sign * m.i_peak).abs() < 1e-9, "{free:?}");
        }
        // no steady point at all (the bus below the back-EMF of 4100 rpm): the free-running one
        let s = m.steady_limit(4100.0 * RPM, 1.0, amb, 850.0, f64::INFINITY, 1.0);
        assert_eq!(s, m.steady_at(-m.loss_torque(4100.0 * RPM), 4100.0 * RPM, amb));
        // braking on the envelope is the driving one's mirror up to the losses' side
        let brake = m.envelope(500.0 * RPM, -1.0, amb, 850.0);
        assert!((brake.torque + 164.0 + m.loss_torque(500.0 * RPM)).abs() < 1e-6, "{}", brake.torque);
        let stall = m.envelope(0.0, 1.0, amb, 850.0);
        assert!((stall.torque - 164.0).abs() < 1e-6, "{}", stall.torque);
    }

    #[test]
    fn derating_ramp() {
        assert_eq!(derating(C + 100.0, C + 130.0, 10.0), 1.0);
        assert!((derating(C + 125.0, C + 130.0, 10.0) - 0.5).abs() < 1e-12);
        assert_eq!(derating(C + 131.0, C + 130.0, 10.0), 0.0);
    }

    #[test]
    fn current_loop_settles_on_its_reference_and_balances_energy() {
        let m = TMK0175_100;
        let g = PiGains::for_bandwidth(&m, 100.0);
        let held = Held { omega: 200.0, v_dc: 850.0, i_ref: 50.0, theta: C + 60.0 };
        let mut x = Armature::default();
        let e = steps(&m, g, held, &mut x, 1e-3, 200);
        let i3 = x.i1 - m.iron_current(200.0);
        assert!((i3 - 50.0).abs() < 1e-6, "{i3}");
        let magnetic = 0.5 * m.l_a * x.i1 * x.i1;
        let rhs = e.mechanical + e.losses() + magnetic;
        assert!(((e.electric - rhs) / e.electric).abs() < 1e-9, "{} vs {}", e.electric, rhs);
    }

    #[test]
    fn the_general_path_for_repeated_eigenvalues_agrees_with_the_modal_one() {
        // Kp = Ra0 (bandwidth Ra0 / (2 pi La)) gives a double eigenvalue at 20 degC: the modal form
        // does not exist and the probing, quadrature path runs; a 1 % higher bandwidth is modal.
        let m = TMK0175_100;
        let f = m.r_a0 / (2.0 * std::f64::consts::PI * m.l_a);
        let held = Held { omega: 300.0, v_dc: 850.0, i_ref: 60.0, theta: THETA_REF };
        let run = |hz: f64, h: f64| {
            let g = PiGains::for_bandwidth(&m, hz);
            let mut x = Armature::default();
            let mut e = Energies::default();
            for _ in 0..(0.3 / h).round() as usize {
                e.add(&m.advance(g, held, &mut x, h));
            }
            (x, e)
        };
        let (xg, eg) = run(f, 1e-3);
        let (xf, ef) = run(f, 1e-4);
        let (xm, _) = run(1.01 * f, 1e-3);
        let magnetic = 0.5 * m.l_a * xg.i1 * xg.i1;
        assert!(((eg.electric - eg.mechanical - eg.losses() - magnetic) / eg.electric).abs() < 1e-9);
        assert!(((eg.electric - ef.electric) / ef.electric).abs() < 1e-6, "{} {}", eg.electric, ef.electric);
        assert!(
            (xg.i1 - xf.i1).abs() < 1e-9 * xf.i1 && (xg.i1 - xm.i1).abs() < 1e-6 * xm.i1,
            "{xg:?} {xf:?} {xm:?}"
        );
    }

    /// What the energies of going from x0 to x leave unbooked, as a part of the electric energy:
    /// electric = mechanical + losses + the change of the inductance's magnetic energy.
    fn books(m: &MotorData, e: &Energies, x0: &Armature, x: &Armature) -> f64 {
        let magnetic = 0.5 * m.l_a * (x.i1 * x.i1 - x0.i1 * x0.i1);
        (e.electric - e.mechanical - e.losses() - magnetic) / e.electric
    }

    /// n steps of h with `held`, from x: the energies summed over them.
    fn steps(m: &MotorData, g: PiGains, held: Held, x: &mut Armature, h: f64, n: usize) -> Energies {
        let mut e = Energies::default();
        for _ in 0..n {
            e.add(&m.advance(g, held, x, h));
        }
        e
    }

    /// The clamped PI loop with its tracking integrator by explicit Euler at step dt, from x:
    /// i1 at each multiple of `every` up to `until`.
    fn euler_reference(
        m: &MotorData,
        g: PiGains,
        held: Held,
        x: Armature,
        dt: f64,
        every: f64,
        n: usize,
    ) -> Vec<f64> {
        let (r, i2, vdc) = (m.r_a(held.theta), m.iron_current(held.omega), held.v_dc);
        let (mut i1, mut z) = (x.i1, x.z);
        let per = (every / dt).round() as usize;
        let mut out = Vec::new();
        for _ in 0..n {
            for _ in 0..per {
                let v = (g.kp * (held.i_ref + i2 - i1) + g.ki * z).clamp(-vdc, vdc);
                i1 += dt * (v - r * i1 - m.k_m * held.omega) / m.l_a;
                let e = held.i_ref + i2 - i1;
                z += dt * e;
                let un = g.kp * e + g.ki * z;
                if un.abs() > vdc {
                    z = (un.signum() * vdc - g.kp * e) / g.ki;
                }
            }
            out.push(i1);
        }
        out
    }

    /// The worst difference of the current at the end of each of n steps of h from x against the
    /// clamped loop by explicit Euler at 1e-7 s and 5e-8 s, extrapolated (Euler's error is O(dt):
    /// it halves with dt; Richardson's 2 fine - coarse leaves O(dt^2)).
    fn worst_against_euler(m: &MotorData, g: PiGains, held: Held, x: Armature, h: f64, n: usize) -> f64 {
        let reference = euler_reference(m, g, held, x, 1e-7, h, n);
        let finer = euler_reference(m, g, held, x, 0.5e-7, h, n);
        let mut x = x;
        let mut worst = 0.0_f64;
        for (want, fine) in reference.iter().zip(&finer) {
            m.advance(g, held, &mut x, h);
            worst = worst.max((x.i1 - (2.0 * fine - want)).abs());
        }
        worst
    }

    #[test]
    fn a_reference_step_through_saturation_follows_the_clamped_loop() {
        // at 300 rad/s (606 V of back-EMF) a step from 0 to 150 A asks 606 + 90 + Kp 150 = 1090 V
        // at first: the inverter holds 850 V, then the loop takes over again as the current
        // rises; the exact pieces against the Euler reference (3e-3 A off at 1e-7 s, 6e-8 A
        // once extrapolated: 1e-6 A bounds it; a mutated exit from saturation is 10 to 80 A off,
        // the rule's margin widened to 1 V 0.13 A). In steps of 1 ms, and of 0.1 ms, where the
        // saturation outlasts a step: a piece must then end with the step.
        let m = TMK0175_100;
        let g = PiGains::for_bandwidth(&m, 100.0);
        let rest = Held { omega: 300.0, v_dc: 850.0, i_ref: 0.0, theta: C + 60.0 };
        let mut x = Armature::default();
        steps(&m, g, rest, &mut x, 1e-3, 2000);
        // and a step that asks 850.5 V at first, just over the bus, where the rule that tells
        // saturation apart has only its 1e-9 margin to go by
        let just_over = (850.5 - m.inverter_voltage(g, rest, &x)) / g.kp;
        let mut worst = 0.0_f64;
        for i_ref in [150.0, just_over] {
            for (h, n) in [(1e-3, 20), (1e-4, 20)] {
                worst = worst.max(worst_against_euler(&m, g, Held { i_ref, ..rest }, x, h, n));
            }
        }
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn a_bandwidth_of_r_over_2_pi_l_gives_a_repeated_root_and_the_general_path_holds() {
        // At the winding's reference temperature, K_p = R (K_i = K_p R / L) makes the loop's
        // eigenvalues equal (-R / L twice): no modal form, so the pieces are found by probes and
        // bisection and integrated by Gauss-Legendre. Against the Euler reference as above,
        // linear (a 20 A step), and into saturation from the linear regime: the car speeds up
        // from 300 to 400 rad/s at 100 A, which then takes 808 V of back-EMF and 50 V in the
        // resistance (K_p = R cancels the loop's zero: a reference step alone moves the output
        // to its new steady value at once, with no overshoot towards the bus); books closed.
        let m = TMK0175_100;
        let theta = THETA_REF;
        let g = PiGains::for_bandwidth(&m, m.r_a0 / (2.0 * std::f64::consts::PI * m.l_a));
        let mut worst = 0.0_f64;
        for (before, after, i_ref) in [((100.0, 0.0), 100.0, 20.0), ((300.0, 100.0), 400.0, 100.0)] {
            let rest = Held { omega: before.0, v_dc: 850.0, i_ref: before.1, theta };
            let mut x0 = Armature::default();
            steps(&m, g, rest, &mut x0, 1e-3, 2000);
            let held = Held { omega: after, i_ref, ..rest };
            for (h, n) in [(1e-3, 100), (1e-4, 200)] {
                worst = worst.max(worst_against_euler(&m, g, held, x0, h, n));
            }
            let mut x = x0;
            let e = steps(&m, g, held, &mut x, 1e-3, 100);
            assert!(books(&m, &e, &x0, &x).abs() < 1e-9, "{e:?}");
            let v = m.inverter_voltage(g, held, &x);
            assert_eq!(v.abs() == 850.0, after > 300.0, "{v} V at the end");
        }
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn an_output_that_overshoots_the_bus_within_one_step_is_clamped_there() {
        // A cold winding (-40 degC: R 24 % under the R_a0 whose time constant the gains' zero
        // cancels) makes the loop's answer to a speed step overshoot: from 300 to 400.7 rad/s at
        // 100 A the output rises past its final 847 V to 850.5 V near 9 ms, then falls back.
        // One step of 30 ms (or three of 10) must find that excursion inside it, at the
        // output's one extremum, clamp it there and let the loop resume, as the Euler reference
        // does (1e-6 A, as above; missing the excursion is 0.1 A off).
        let m = TMK0175_100;
        let g = PiGains::for_bandwidth(&m, 100.0);
        let rest = Held { omega: 300.0, v_dc: 850.0, i_ref: 100.0, theta: C - 40.0 };
        let mut x0 = Armature::default();
        steps(&m, g, rest, &mut x0, 1e-3, 2000);
        let held = Held { omega: 400.7, ..rest };
        // the case is what it says: in steps of 0.1 ms the output reaches the bus, then leaves it
        let (mut x, mut reached) = (x0, 0);
        for _ in 0..300 {
            m.advance(g, held, &mut x, 1e-4);
            reached += (m.inverter_voltage(g, held, &x) == 850.0) as usize;
        }
        let end = m.inverter_voltage(g, held, &x);
        assert!(reached > 0 && end < 849.0, "{reached} steps on the bus, {end} V at the end");
        let worst =
            worst_against_euler(&m, g, held, x0, 0.03, 1).max(worst_against_euler(&m, g, held, x0, 0.01, 3));
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn on_the_bus_limit_a_long_step_ends_in_a_bounded_number_of_pieces() {
        // Asked exactly the current the bus allows (the steady output is the bus voltage itself),
        // the loop sits on the boundary between its regimes and each piece lasts only the 1e-9
        // of the step that guarantees progress: after 64 of them the rest of the step is taken in
        // one piece (either regime gives the same motion there). A 1-s step ends, on the current
        // asked, with its books closed.
        let m = TMK0175_100;
        let g = PiGains::for_bandwidth(&m, 100.0);
        let theta = C + 60.0;
        let (hi, _) = m.current_range(300.0, theta, 850.0, f64::INFINITY);
        let held = Held { omega: 300.0, v_dc: 850.0, i_ref: hi, theta };
        let mut x = Armature::default();
        steps(&m, g, held, &mut x, 1e-3, 300);
        let x0 = x;
        let e = m.advance(g, held, &mut x, 1.0);
        let i2 = m.iron_current(300.0);
        assert!((x.i1 - i2 - hi).abs() < 1e-9 * hi, "{} A against {hi}", x.i1 - i2);
        assert!(books(&m, &e, &x0, &x).abs() < 1e-9, "{e:?}");
    }

    #[test]
    fn saturation_is_located_and_independent_of_the_step() {
        // Near the back-EMF limit the voltage saturates; 1 ms and 0.1 ms steps agree.
        let m = TMK0175_100;
        let g = PiGains::for_bandwidth(&m, 100.0);
        let held = Held { omega: 405.0, v_dc: 850.0, i_ref: 80.0, theta: C + 60.0 };
        let run = |h: f64, n: usize| {
            let mut x = Armature::default();
            let e = steps(&m, g, held, &mut x, h, n);
            (x, e)
        };
        let (xa, ea) = run(1e-3, 100);
        let (xb, eb) = run(1e-4, 1000);
        assert!((xa.i1 - xb.i1).abs() < 1e-6 * xb.i1.abs(), "{xa:?} {xb:?}");
        assert!((ea.electric - eb.electric).abs() < 1e-6 * eb.electric.abs());
        // every watt booked over steps of several pieces (linear, then saturated), and over one
        // whole step of 0.1 s, whose energies are the sum of its pieces' alone
        let mut x1 = Armature::default();
        let e1 = m.advance(g, held, &mut x1, 0.1);
        for (x, e) in [(xa, ea), (xb, eb), (x1, e1)] {
            assert!(books(&m, &e, &Armature::default(), &x).abs() < 1e-9, "{e:?}");
        }
        // The current is capped by what the bus voltage drives through the back-EMF.
        let cap = (850.0 - m.k_m * 405.0) / m.r_a(C + 60.0);
        assert!((xa.i1 - cap).abs() < 1e-3 * cap && xa.i1 < 80.0, "{} vs {cap}", xa.i1);
    }
}
