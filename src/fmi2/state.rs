//! The FMI 2.0 co-simulation state machine (standard, section 4.2.4): the states, and for each
//! function the set of states in which it may be called.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl FmiState {
    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }
    pub fn is_in(self, mask: u16) -> bool {
        mask & self.bit() != 0
    }
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initialization mode",
            FmiState::StepComplete => "step complete",
            FmiState::StepInProgress => "step in progress",
            FmiState::StepFailed => "step failed",
            FmiState::StepCanceled => "step canceled",
            FmiState::Terminated => "terminated",
            FmiState::Error => "error",
            FmiState::Fatal => "fatal",
        }
    }
}

use FmiState::*;

const fn bits(states: &[FmiState]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

pub const NONE: u16 = 0;
pub const ANY_BUT_FATAL: u16 = bits(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
pub const SET_DEBUG_LOGGING: u16 = ANY_BUT_FATAL;
/// Releasing memory is always safe, so fmi2FreeInstance is accepted even after a fatal error.
pub const FREE_INSTANCE: u16 = ANY_BUT_FATAL | Fatal.bit();
pub const SETUP_EXPERIMENT: u16 = bits(&[Instantiated]);
pub const ENTER_INITIALIZATION_MODE: u16 = bits(&[Instantiated]);
pub const EXIT_INITIALIZATION_MODE: u16 = bits(&[InitializationMode]);
pub const TERMINATE: u16 = bits(&[StepComplete, StepFailed, StepCanceled]);
pub const RESET: u16 =
    bits(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
pub const GET_VALUES: u16 =
    bits(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
pub const SET_VALUES: u16 = bits(&[Instantiated, InitializationMode, StepComplete]);
pub const FMU_STATE: u16 = RESET;
pub const DIRECTIONAL_DERIVATIVE: u16 = GET_VALUES;
pub const SET_INPUT_DERIVATIVES: u16 = bits(&[Instantiated, InitializationMode, StepComplete]);
pub const GET_OUTPUT_DERIVATIVES: u16 = bits(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
pub const DO_STEP: u16 = bits(&[StepComplete]);
pub const CANCEL_STEP: u16 = bits(&[StepInProgress]);
pub const GET_STATUS: u16 = bits(&[StepComplete, StepInProgress, StepFailed, StepCanceled, Terminated]);
/// Model Exchange functions: never legal on a co-simulation instance, but refused with a reason.
pub const MODEL_EXCHANGE_ONLY: u16 = ANY_BUT_FATAL;
