//! The motor places of a car: each holds a Motor FMU model (unchanged), chosen by an
//! enumeration, so that the car's `EMk.*` variables are the Motor FMU's own.

use crate::fmi_enum;
use crate::model::{Env, Model, StepError};
use crate::models::motor::{MotorFmu, MotorType};
use crate::vehicle::machine::Traction;
use crate::vehicle::machine::{Limits, ShaftMachine, Surroundings};
use serde::{Deserialize, Serialize};

fmi_enum! {
    pub enum MotorChoice: MOTOR_CHOICE = "MotorChoice", "A motor of thesis Table 2.6.1, or none" {
        None = 0, "none", "no motor";
        Tmk0175_050 = 1, "TMK0175_050", "ETEL TMK0175-050";
        Tmk0175_100 = 2, "TMK0175_100", "ETEL TMK0175-100";
        Custom = 3, "custom", "the EMk.custom.* parameters";
    }
}

impl MotorChoice {
    pub fn motor_type(self) -> Option<MotorType> {
        match self {
            MotorChoice::None => None,
            MotorChoice::Tmk0175_050 => Some(MotorType::Tmk0175_050),
            MotorChoice::Tmk0175_100 => Some(MotorType::Tmk0175_100),
            MotorChoice::Custom => Some(MotorType::Custom),
        }
    }
}

/// The Motor FMU's outputs a car reports for a motor place.
pub const MOTOR_OUTPUTS: &[&str] = &[
    "torque",
    "current",
    "temperature",
    "lossPower",
    "energyCopper",
    "energyIron",
    "energyMechanicalLoss",
    "energyMagnetic",
];

/// One motor place. The motor is always there, so that its parameters can be set before the
/// choice is known; a place whose choice is none takes no part and reports its motor at rest.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Slot {
    pub choice: MotorChoice,
    pub motor: MotorFmu,
    pub peak_temperature: f64,
}

impl Slot {
    pub fn new(choice: MotorChoice) -> Self {
        Slot { choice, motor: MotorFmu::default(), peak_temperature: 0.0 }
    }

    #[inline]
    pub fn active(&self) -> Option<&MotorFmu> {
        (self.choice != MotorChoice::None).then_some(&self.motor)
    }

    /// Sets the motor up for a run: its type from the choice, the car's initial temperature,
    /// internal step and bus voltage, its current loop holding the back-EMF of `at.omega`.
    pub fn initialize(
        &mut self,
        theta0: f64,
        internal_step: f64,
        at: Surroundings,
        env: &dyn Env,
    ) -> Result<(), String> {
        let Some(motor_type) = self.choice.motor_type() else {
            // An empty place reads as a motor at rest in the ambient air.
            self.motor.theta = at.ambient;
            return Ok(());
        };
        let m = &mut self.motor;
        m.motor_type = motor_type;
        m.theta0 = theta0;
        m.internal_step = internal_step;
        m.ambient = at.ambient;
        m.v_dc = at.v_dc;
        (m.p_max, m.p_min) = (at.power.max, at.power.min);
        m.omega = at.omega;
        m.torque_ref = 0.0;
        m.initialize(env)?;
        // The car gave the motor its speed at the start: its armature starts from that one, not
        // from the mid-step speed the first step passes.
        m.stepped = true;
        self.peak_temperature = m.theta;
        Ok(())
    }
}

impl ShaftMachine for Slot {
    /// What the motor can give now (nothing for an empty place).
    #[inline]
    fn limits(&self) -> Limits {
        self.active().map_or(Limits::default(), |m| Limits::new(m.out.max_torque, m.out.min_torque))
    }

    /// Runs the motor over dt with torque reference `torque`; returns the torque impulse it
    /// gave the shaft.
    #[inline]
    fn drive(
        &mut self,
        torque: f64,
        at: Surroundings,
        t: f64,
        dt: f64,
        env: &dyn Env,
    ) -> Result<f64, StepError> {
        if self.choice == MotorChoice::None {
            return Ok(0.0);
        }
        let m = &mut self.motor;
        m.torque_ref = torque;
        m.omega = at.omega;
        m.v_dc = at.v_dc;
        (m.p_max, m.p_min) = (at.power.max, at.power.min);
        m.ambient = at.ambient;
        let i0 = m.total.impulse;
        m.step(t, dt, env)?;
        m.update_drive();
        self.peak_temperature = self.peak_temperature.max(m.theta);
        Ok(m.total.impulse - i0)
    }

    fn inertia(&self) -> f64 {
        self.active().map_or(0.0, |m| m.data.j)
    }
}

impl Traction for Slot {
    #[inline]
    fn present(&self) -> bool {
        self.choice != MotorChoice::None
    }
    #[inline]
    fn torque(&self) -> f64 {
        self.motor.out.torque
    }
    #[inline]
    fn electric_energy(&self) -> f64 {
        self.motor.total.electric
    }
    fn settled_power(&self, torque: f64, omega: f64, v_dc: f64) -> f64 {
        if self.choice == MotorChoice::None {
            0.0
        } else {
            self.motor.settled_power(torque, omega, v_dc)
        }
    }
    fn standing(&self) -> bool {
        self.choice == MotorChoice::None || self.motor.standing()
    }
}

impl crate::vehicle::machine::BeltMotor for Slot {
    #[inline]
    fn starter_torque(&self) -> f64 {
        self.active().map_or(0.0, |m| m.starter_torque())
    }
    #[inline]
    fn temperature(&self) -> f64 {
        self.motor.theta
    }
    #[inline]
    fn losses(&self) -> f64 {
        self.motor.total.losses()
    }
}
