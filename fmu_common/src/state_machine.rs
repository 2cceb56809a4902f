//! The state machines of co-simulation (FMI 2.0.4, §4.2.4) and model exchange (§3.2.3):
//! for each function, the set of states in which a call is allowed, and the interface it
//! belongs to. Checked in one place, `Instance::run`.
//!
//! FMI 3.0 (§3.2, §4.2) names the states differently (Step Mode for Step Complete, and the
//! step discarded for Step Failed) and adds states for features these FMUs do not offer
//! (Configuration and Reconfiguration Mode, Clock Activation Mode, Intermediate Update Mode,
//! co-simulation's Event Mode). For the states an instance here can reach, its rules for the
//! functions both versions share are the table below; its own functions map onto the same
//! rows (`Function::fmi3_name`).

/// The version of the C ABI an instance was created through: it names the functions in
/// messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The interface an instance was instantiated for (fmi2Type).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "model exchange",
            Interface::CoSimulation => "co-simulation",
        }
    }
}

/// States of an instance, of both interfaces. `StepInProgress` and `StepCanceled` never occur
/// here (this FMU does not run asynchronously) but are kept so that the table is the
/// standard's.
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
    EventMode = 1 << 9,
    ContinuousTimeMode = 1 << 10,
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
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    /// fmi3GetInt64 (FMI 3.0 reads and writes enumerations as Int64)
    GetInt64,
    /// fmi3SetInt64
    SetInt64,
    /// a getter of a type the FMU has no variables of (fmi3GetFloat32, …), by its name
    GetOtherType(&'static str),
    /// a setter of a type the FMU has no variables of (fmi3SetFloat32, …)
    SetOtherType(&'static str),
    /// fmi3EvaluateDiscreteStates
    EvaluateDiscreteStates,
    /// fmi3GetNumberOfContinuousStates
    GetNumberOfContinuousStates,
    /// fmi3GetNumberOfEventIndicators
    GetNumberOfEventIndicators,
    /// a function of a feature the FMU does not offer (clocks, configuration mode, …): an
    /// error with a message in every state
    NotOffered(&'static str),
}

const INS: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const DONE: u16 = State::StepComplete as u16;
const PROG: u16 = State::StepInProgress as u16;
const FAIL: u16 = State::StepFailed as u16;
const CANC: u16 = State::StepCanceled as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;
const EVT: u16 = State::EventMode as u16;
const CT: u16 = State::ContinuousTimeMode as u16;

impl Function {
    /// The states in which the standard allows the call (both tables merged: a state of one
    /// interface never occurs in an instance of the other).
    pub const fn allowed(self) -> u16 {
        use Function::*;
        match self {
            SetDebugLogging => INS | INIT | DONE | PROG | FAIL | CANC | TERM | ERR | EVT | CT,
            FreeInstance | Reset | GetFMUstate | SetFMUstate | FreeFMUstate | SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => {
                INS | INIT | DONE | FAIL | CANC | TERM | ERR | EVT | CT
            }
            SetupExperiment | EnterInitializationMode => INS,
            ExitInitializationMode => INIT,
            Terminate => DONE | FAIL | EVT | CT,
            GetReal | GetInteger | GetInt64 | GetBoolean | GetString | GetOtherType(_) | GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR | EVT | CT,
            // in Continuous-Time Mode only continuous inputs may be set: every input here is
            SetReal => INS | INIT | DONE | EVT | CT,
            SetInteger | SetInt64 | SetBoolean | SetString | SetOtherType(_) => INS | INIT | DONE | EVT,
            SetRealInputDerivatives => INS | INIT | DONE,
            GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
            DoStep => DONE,
            CancelStep => PROG,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => DONE | PROG | FAIL | TERM,
            EnterEventMode => EVT | CT,
            NewDiscreteStates | EnterContinuousTimeMode => EVT,
            CompletedIntegratorStep | SetContinuousStates => CT,
            SetTime => EVT | CT,
            GetEventIndicators | GetContinuousStates => INIT | EVT | CT | TERM | ERR,
            GetDerivatives => EVT | CT | TERM | ERR,
            GetNominalsOfContinuousStates => INS | EVT | CT | TERM | ERR,
            GetNumberOfContinuousStates | GetNumberOfEventIndicators => INS | INIT | EVT | CT | TERM | ERR,
            EvaluateDiscreteStates => EVT | CT,
            NotOffered(_) => INS | INIT | DONE | PROG | FAIL | CANC | TERM | ERR | EVT | CT,
        }
    }

    /// The interface the function belongs to; None for the functions both share.
    pub const fn interface(self) -> Option<Interface> {
        use Function::*;
        match self {
            SetRealInputDerivatives | GetRealOutputDerivatives | DoStep | CancelStep | GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                Some(Interface::CoSimulation)
            }
            EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetDerivatives
            | GetEventIndicators
            | GetContinuousStates
            | GetNominalsOfContinuousStates
            | GetNumberOfContinuousStates
            | GetNumberOfEventIndicators
            | EvaluateDiscreteStates => Some(Interface::ModelExchange),
            _ => None,
        }
    }

    pub fn allows(self, state: State) -> bool {
        self.allowed() & state as u16 != 0
    }

    /// As `allows`, under a version's rules. They differ in one place: after an error FMI 2.0
    /// still allows the getters and the FMU-state functions (§2.1.3), FMI 3.0 only restoring
    /// a state, freeing, resetting (§2.2.3, fmi3Error) and, harmless, logging and freeing a
    /// saved state. (A function of a feature not offered says so in every state.)
    pub fn allows_in(self, state: State, standard: Standard) -> bool {
        use Function::*;
        match (standard, state) {
            (Standard::Fmi3, State::Error) => matches!(self, SetFMUstate | FreeFMUstate | FreeInstance | Reset | SetDebugLogging | NotOffered(_)),
            _ => self.allows(state),
        }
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
            EnterEventMode => "fmi2EnterEventMode",
            NewDiscreteStates => "fmi2NewDiscreteStates",
            EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            SetTime => "fmi2SetTime",
            SetContinuousStates => "fmi2SetContinuousStates",
            GetDerivatives => "fmi2GetDerivatives",
            GetEventIndicators => "fmi2GetEventIndicators",
            GetContinuousStates => "fmi2GetContinuousStates",
            GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            GetInt64 | SetInt64 | EvaluateDiscreteStates | GetNumberOfContinuousStates | GetNumberOfEventIndicators => self.fmi3_name(),
            GetOtherType(name) | SetOtherType(name) | NotOffered(name) => name,
        }
    }

    /// The name of the function in the given version's C ABI.
    pub fn c_name_in(self, standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi2 => self.c_name(),
            Standard::Fmi3 => self.fmi3_name(),
        }
    }

    /// The FMI 3.0 function that carries this row's semantics (FMI 3.0 merged
    /// fmi2SetupExperiment into fmi3EnterInitializationMode, and has no input derivatives,
    /// asynchronous steps or status functions: those rows keep their FMI 2.0 names).
    pub fn fmi3_name(self) -> &'static str {
        use Function::*;
        match self {
            SetDebugLogging => "fmi3SetDebugLogging",
            FreeInstance => "fmi3FreeInstance",
            SetupExperiment | EnterInitializationMode => "fmi3EnterInitializationMode",
            ExitInitializationMode => "fmi3ExitInitializationMode",
            Terminate => "fmi3Terminate",
            Reset => "fmi3Reset",
            GetReal => "fmi3GetFloat64",
            GetInteger => "fmi3GetInt32",
            GetInt64 => "fmi3GetInt64",
            GetBoolean => "fmi3GetBoolean",
            GetString => "fmi3GetString",
            SetReal => "fmi3SetFloat64",
            SetInteger => "fmi3SetInt32",
            SetInt64 => "fmi3SetInt64",
            SetBoolean => "fmi3SetBoolean",
            SetString => "fmi3SetString",
            GetFMUstate => "fmi3GetFMUState",
            SetFMUstate => "fmi3SetFMUState",
            FreeFMUstate => "fmi3FreeFMUState",
            SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
            SerializeFMUstate => "fmi3SerializeFMUState",
            DeSerializeFMUstate => "fmi3DeserializeFMUState",
            GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            DoStep => "fmi3DoStep",
            EnterEventMode => "fmi3EnterEventMode",
            NewDiscreteStates => "fmi3UpdateDiscreteStates",
            EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            SetTime => "fmi3SetTime",
            SetContinuousStates => "fmi3SetContinuousStates",
            GetDerivatives => "fmi3GetContinuousStateDerivatives",
            GetEventIndicators => "fmi3GetEventIndicators",
            GetContinuousStates => "fmi3GetContinuousStates",
            GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
            EvaluateDiscreteStates => "fmi3EvaluateDiscreteStates",
            GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            GetOtherType(name) | SetOtherType(name) | NotOffered(name) => name,
            SetRealInputDerivatives | CancelStep | GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => self.c_name(),
        }
    }
}

const STATES: [State; 11] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
    State::EventMode,
    State::ContinuousTimeMode,
];

/// A state as its index in the list above (an i32).
impl crate::persist::Persist for State {
    fn write(&self, w: &mut crate::persist::Writer) {
        (STATES.iter().position(|s| s == self).expect("every state is listed") as i32).write(w);
    }
    fn read(r: &mut crate::persist::Reader<'_>) -> Result<Self, crate::persist::Refused> {
        let k = i32::read(r)?;
        usize::try_from(k)
            .ok()
            .and_then(|k| STATES.get(k).copied())
            .ok_or_else(|| crate::persist::Refused::new(format!("the serialized state names instance state {k}, which does not exist")))
    }
}

/// An interface as a flag, true for model exchange.
impl crate::persist::Persist for Interface {
    fn write(&self, w: &mut crate::persist::Writer) {
        (*self == Interface::ModelExchange).write(w);
    }
    fn read(r: &mut crate::persist::Reader<'_>) -> Result<Self, crate::persist::Refused> {
        Ok(if bool::read(r)? { Interface::ModelExchange } else { Interface::CoSimulation })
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
        for f in [
            Function::DoStep,
            Function::SetupExperiment,
            Function::GetRealStatus,
            Function::DeSerializeFMUstate,
            Function::GetNominalsOfContinuousStates,
            Function::NewDiscreteStates,
        ] {
            assert_eq!(f.c_name(), format!("fmi2{f:?}"));
        }
    }
}
