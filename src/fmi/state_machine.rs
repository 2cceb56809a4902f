//! The FMI 2.0 co-simulation state machine (FMI 2.0.4, §4.2.4): for each function, the set
//! of states in which a call is allowed. Checked in one place, `Instance::enter`.

/// States of a co-simulation slave. `StepInProgress` and `StepCanceled` never occur here
/// (this FMU does not run asynchronously) but are kept so that the table is the standard's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u16)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepInProgress = 1 << 3,
    StepFailed = 1 << 4,
    StepCanceled = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
    Fatal = 1 << 8,
}

/// Every FMI function called on an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const INS: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const DONE: u16 = State::StepComplete as u16;
const PROG: u16 = State::StepInProgress as u16;
const FAIL: u16 = State::StepFailed as u16;
const CANC: u16 = State::StepCanceled as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;

impl Function {
    /// The states in which the standard allows the call.
    pub const fn allowed(self) -> u16 {
        use Function::*;
        match self {
            SetDebugLogging => INS | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
            FreeInstance | Reset | GetFMUstate | SetFMUstate | FreeFMUstate | SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => {
                INS | INIT | DONE | FAIL | CANC | TERM | ERR
            }
            SetupExperiment | EnterInitializationMode => INS,
            ExitInitializationMode => INIT,
            Terminate => DONE | FAIL,
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
            SetReal => INS | INIT | DONE,
            SetInteger | SetBoolean | SetString => INS | INIT | DONE,
            SetRealInputDerivatives => INS | INIT | DONE,
            GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
            DoStep => DONE,
            CancelStep => PROG,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => DONE | PROG | FAIL | TERM,
        }
    }

    pub fn allows(self, state: State) -> bool {
        self.allowed() & state as u16 != 0
    }

    /// The C name, for messages (static: the hot path must not allocate).
    pub fn c_name(self) -> &'static str {
        use Function::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_few_rows_of_the_standard() {
        assert!(Function::DoStep.allows(State::StepComplete));
        assert!(!Function::DoStep.allows(State::StepFailed));
        assert!(!Function::SetupExperiment.allows(State::InitializationMode));
        assert!(Function::Reset.allows(State::Error));
        assert!(!Function::Reset.allows(State::Fatal));
        assert!(!Function::Terminate.allows(State::Instantiated));
        assert!(Function::SetReal.allows(State::Instantiated));
        assert!(!Function::GetReal.allows(State::Instantiated));
    }

    #[test]
    fn names_are_the_c_names() {
        for f in [Function::DoStep, Function::SetupExperiment, Function::GetRealStatus, Function::DeSerializeFMUstate] {
            assert_eq!(f.c_name(), format!("fmi2{f:?}"));
        }
    }
}
