//! What the car's controllers need of any machine on a shaft (a motor place today, the engine
//! and the belt motor of the hybrid next), after FASTSim's `Powertrain` trait: first it says what
//! it can give now, then it runs one internal step at the torque asked of it and reports what it
//! gave. The driveline integrates the shaft with the impulses; the ledger books the energies.

use crate::model::{Env, StepError};
use crate::physics::torque_split::Limits;

/// What a machine runs in over a step, held: the shaft speed, the bus voltage (for an electric
/// machine), the air around it.
#[derive(Clone, Copy, Debug)]
pub struct Surroundings {
    pub omega: f64,
    pub v_dc: f64,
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
