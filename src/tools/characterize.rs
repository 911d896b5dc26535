//! Characterization of a motor at thermal steady state (thesis Figure 2.3.4): the torque
//! envelope against speed, the efficiency and temperature maps, and the temperature and
//! efficiency transients at operating points. The map-based model's default files are made here.

use crate::model::{Model, Silent};
use crate::models::motor::{MotorFmu, MotorType};
use crate::physics::motor_map::MotorMap;
use crate::physics::pm_motor::MotorData;
use crate::units::ZERO_CELSIUS;

pub const AMBIENT: f64 = ZERO_CELSIUS + 20.0;
pub const V_DC: f64 = 850.0;
pub const SPEEDS: usize = 33;
pub const TORQUES: usize = 41;

pub struct Characterization {
    pub speeds: Vec<f64>,
    pub max_torque: Vec<f64>,
    pub min_torque: Vec<f64>,
    pub torques: Vec<f64>,
    /// [torque][speed]
    pub efficiency: Vec<Vec<f64>>,
    pub temperature: Vec<Vec<f64>>,
}

pub fn characterize(m: &MotorData) -> Characterization {
    let speeds: Vec<f64> = (0..SPEEDS).map(|k| m.omega_max * k as f64 / (SPEEDS - 1) as f64).collect();
    let max_torque: Vec<f64> =
        speeds.iter().map(|w| m.envelope(*w, 1.0, AMBIENT, V_DC).torque.max(0.0)).collect();
    let min_torque: Vec<f64> =
        speeds.iter().map(|w| m.envelope(*w, -1.0, AMBIENT, V_DC).torque.min(0.0)).collect();
    let peak = m.k_m * m.i_peak;
    let torques: Vec<f64> =
        (0..TORQUES).map(|k| -peak + 2.0 * peak * k as f64 / (TORQUES - 1) as f64).collect();
    let mut efficiency = vec![vec![0.0; SPEEDS]; TORQUES];
    let mut temperature = vec![vec![AMBIENT; SPEEDS]; TORQUES];
    for (i, t) in torques.iter().enumerate() {
        for (j, w) in speeds.iter().enumerate() {
            // Outside the envelope a map holds the value at its edge: interpolation near the edge
            // then stays on values the motor can reach.
            let clipped = t.clamp(min_torque[j], max_torque[j]);
            if let Some(s) = m.steady(clipped, *w, AMBIENT) {
                efficiency[i][j] = s.efficiency();
                temperature[i][j] = s.theta;
            }
        }
    }
    Characterization { speeds, max_torque, min_torque, torques, efficiency, temperature }
}

impl Characterization {
    pub fn torque_csv(&self) -> String {
        MotorMap::write_torque_csv(&self.speeds, &self.max_torque, &self.min_torque)
    }
    pub fn efficiency_csv(&self) -> String {
        MotorMap::write_efficiency_csv(&self.torques, &self.speeds, &self.efficiency)
    }
    /// One row per grid point, for plots.
    pub fn long_csv(&self) -> String {
        let mut s =
            String::from("torque_Nm,speed_rad_s,efficiency,temperature_K,max_torque_Nm,min_torque_Nm\n");
        for (i, t) in self.torques.iter().enumerate() {
            for (j, w) in self.speeds.iter().enumerate() {
                s.push_str(&format!(
                    "{t:.6},{w:.6},{:.8},{:.6},{:.6},{:.6}\n",
                    self.efficiency[i][j], self.temperature[i][j], self.max_torque[j], self.min_torque[j]
                ));
            }
        }
        s
    }
}

/// The analytic Motor model at a fixed torque and speed from `theta0`, with the temperature
/// controller out of the way (as in thesis Figure 2.3.4b, where point A reaches 230 degC):
/// (time, temperature, efficiency) every `every` seconds.
pub fn transient(
    motor_type: MotorType,
    torque: f64,
    omega: f64,
    duration: f64,
    every: f64,
) -> Vec<(f64, f64, f64)> {
    let mut m = crate::model::initialized(&Silent, |m: &mut MotorFmu| {
        m.motor_type = motor_type;
        m.theta_max = f64::INFINITY;
        m.torque_ref = torque;
        m.omega = omega;
    })
    .expect("presets initialize");
    let mut rows = vec![(0.0, m.theta, m.out.efficiency)];
    let n = (duration / every).round() as usize;
    let sub = (every / m.internal_step).round().max(1.0) as usize;
    for k in 0..n {
        for s in 0..sub {
            let t = k as f64 * every + s as f64 * every / sub as f64;
            m.step(t, every / sub as f64, &Silent).expect("no limits in a characterization");
        }
        m.update_outputs();
        rows.push(((k + 1) as f64 * every, m.theta, m.out.efficiency));
    }
    rows
}
