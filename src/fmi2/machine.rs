//! The FMI 2.0 co-simulation state machine as data (FMI 2.0.4 §4.2.4, in the manner of
//! Reference-FMUs' `fmi2Functions.c`): one mask of allowed states per function, checked at the
//! top of every entry point.
//!
//! `StepInProgress` and `StepCanceled` exist in the table for completeness but are never
//! entered: `fmi2DoStep` runs synchronously and never returns `fmi2Pending`
//! (`canRunAsynchronuously = false`).
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};

/// A state of the FMI 2.0 co-simulation state machine (one bit each, so masks are unions).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[repr(u16)]
pub enum MState {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepComplete = 1 << 3,
    StepInProgress = 1 << 4,
    StepFailed = 1 << 5,
    StepCanceled = 1 << 6,
    Terminated = 1 << 7,
    Error = 1 << 8,
    Fatal = 1 << 9,
}

impl MState {
    /// Every state, in the order of the standard's table.
    pub const ALL: [MState; 10] = [
        MState::StartAndEnd,
        MState::Instantiated,
        MState::InitializationMode,
        MState::StepComplete,
        MState::StepInProgress,
        MState::StepFailed,
        MState::StepCanceled,
        MState::Terminated,
        MState::Error,
        MState::Fatal,
    ];
    pub fn bit(self) -> u16 {
        self as u16
    }
}

use MState::*;

const fn m(states: &[MState]) -> u16 {
    let mut mask = 0;
    let mut i = 0;
    while i < states.len() {
        mask |= states[i] as u16;
        i += 1;
    }
    mask
}

/// Every state an instance can be in, except `Fatal`.
const ANY_INSTANCE: u16 = m(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// Where an instance may be freed or reset, and FMU states handled.
/// `Fatal` is added for `fmi2FreeInstance` only: freeing memory is the one safe thing left.
const RESETTABLE: u16 = m(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const GETTABLE: u16 = m(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const SETTABLE: u16 = m(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: u16 = m(&[StepComplete, StepInProgress, StepFailed, Terminated]);

/// One FMI 2.0 function (common + co-simulation: the 34 this FMU exports).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Func {
    pub name: &'static str,
    /// The states in which the call is allowed.
    pub mask: u16,
}

macro_rules! funcs {
    ($($id:ident = $name:literal : $mask:expr;)*) => {
        $(pub const $id: Func = Func { name: $name, mask: $mask };)*
        /// The 34 functions, in the order of the standard's tables.
        pub const FUNCTIONS: [Func; 34] = [$($id),*];
    };
}

funcs! {
    GET_TYPES_PLATFORM = "fmi2GetTypesPlatform": m(&[StartAndEnd]) | ANY_INSTANCE | Fatal as u16;
    GET_VERSION = "fmi2GetVersion": m(&[StartAndEnd]) | ANY_INSTANCE | Fatal as u16;
    SET_DEBUG_LOGGING = "fmi2SetDebugLogging": ANY_INSTANCE;
    INSTANTIATE = "fmi2Instantiate": m(&[StartAndEnd]);
    FREE_INSTANCE = "fmi2FreeInstance": RESETTABLE | Fatal as u16;
    SETUP_EXPERIMENT = "fmi2SetupExperiment": m(&[Instantiated]);
    ENTER_INITIALIZATION_MODE = "fmi2EnterInitializationMode": m(&[Instantiated]);
    EXIT_INITIALIZATION_MODE = "fmi2ExitInitializationMode": m(&[InitializationMode]);
    TERMINATE = "fmi2Terminate": m(&[StepComplete, StepFailed]);
    RESET = "fmi2Reset": RESETTABLE;
    GET_REAL = "fmi2GetReal": GETTABLE;
    GET_INTEGER = "fmi2GetInteger": GETTABLE;
    GET_BOOLEAN = "fmi2GetBoolean": GETTABLE;
    GET_STRING = "fmi2GetString": GETTABLE;
    SET_REAL = "fmi2SetReal": SETTABLE;
    SET_INTEGER = "fmi2SetInteger": SETTABLE;
    SET_BOOLEAN = "fmi2SetBoolean": SETTABLE;
    SET_STRING = "fmi2SetString": SETTABLE;
    GET_FMU_STATE = "fmi2GetFMUstate": RESETTABLE;
    SET_FMU_STATE = "fmi2SetFMUstate": RESETTABLE;
    FREE_FMU_STATE = "fmi2FreeFMUstate": RESETTABLE;
    SERIALIZED_FMU_STATE_SIZE = "fmi2SerializedFMUstateSize": RESETTABLE;
    SERIALIZE_FMU_STATE = "fmi2SerializeFMUstate": RESETTABLE;
    DESERIALIZE_FMU_STATE = "fmi2DeSerializeFMUstate": RESETTABLE;
    GET_DIRECTIONAL_DERIVATIVE = "fmi2GetDirectionalDerivative": GETTABLE;
    SET_REAL_INPUT_DERIVATIVES = "fmi2SetRealInputDerivatives": SETTABLE;
    GET_REAL_OUTPUT_DERIVATIVES = "fmi2GetRealOutputDerivatives":
        m(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    DO_STEP = "fmi2DoStep": m(&[StepComplete]);
    CANCEL_STEP = "fmi2CancelStep": m(&[StepInProgress]);
    GET_STATUS = "fmi2GetStatus": STATUS;
    GET_REAL_STATUS = "fmi2GetRealStatus": STATUS;
    GET_INTEGER_STATUS = "fmi2GetIntegerStatus": STATUS;
    GET_BOOLEAN_STATUS = "fmi2GetBooleanStatus": STATUS;
    GET_STRING_STATUS = "fmi2GetStringStatus": STATUS;
}

impl Func {
    /// Whether the call is allowed in `state`.
    pub fn allowed_in(&self, state: MState) -> bool {
        self.mask & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thirty_four_distinct_functions() {
        for (i, a) in FUNCTIONS.iter().enumerate() {
            for b in &FUNCTIONS[i + 1..] {
                assert_ne!(a.name, b.name);
            }
        }
    }

    #[test]
    fn fatal_allows_only_freeing() {
        let in_fatal: Vec<_> = FUNCTIONS
            .iter()
            .filter(|f| f.allowed_in(Fatal))
            .map(|f| f.name)
            .collect();
        assert_eq!(
            in_fatal,
            ["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2FreeInstance"]
        );
    }
}
