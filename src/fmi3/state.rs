//! The FMI 3.0 co-simulation state machine (standard, sections 2.3 and 4.2) on the instance's
//! states: Step Mode is the instance's step-complete state, and an fmi3Error leaves it in
//! Terminated (`Instance::enter_error_state`). The other FMI 2.0 states are never entered by an
//! FMI 3.0 instance (a restored FMU state is mapped on entry), so each mask below names only the
//! states FMI 3.0 has.

use crate::fmi2::state::FmiState::{self, *};

const fn bits(states: &[FmiState]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

/// The super state "FMU State Setable": everything from instantiation to a fatal error.
pub const FMU_STATE_SETABLE: u16 = bits(&[Instantiated, InitializationMode, StepComplete, Terminated]);
pub const SET_DEBUG_LOGGING: u16 = FMU_STATE_SETABLE;
pub const RESET: u16 = FMU_STATE_SETABLE;
pub const FMU_STATE: u16 = FMU_STATE_SETABLE;
pub const ENTER_INITIALIZATION_MODE: u16 = bits(&[Instantiated]);
pub const EXIT_INITIALIZATION_MODE: u16 = bits(&[InitializationMode]);
/// "Initialized" (Step Mode here) is left by fmi3Terminate.
pub const TERMINATE: u16 = bits(&[StepComplete]);
pub const GET_VALUES: u16 = bits(&[InitializationMode, StepComplete, Terminated]);
/// Which variable may be set in which of these is the instance's rule (`Instance::settable`).
pub const SET_VALUES: u16 = bits(&[Instantiated, InitializationMode, StepComplete]);
pub const DO_STEP: u16 = bits(&[StepComplete]);
/// Functions of features this FMU does not have: refused from any state with the reason.
pub const ANY: u16 = FMU_STATE_SETABLE;

/// The states as FMI 3.0 names them.
pub fn name(s: FmiState) -> &'static str {
    match s {
        Instantiated => "Instantiated",
        InitializationMode => "Initialization Mode",
        StepComplete => "Step Mode",
        Terminated => "Terminated",
        Fatal => "Start and End (after fmi3Fatal)",
        // Never entered by an FMI 3.0 instance; named for completeness.
        StepInProgress | StepFailed | StepCanceled | Error => s.name(),
    }
}
