//! FMI 2.0 statuses, failures with their messages, the log categories, and the status
//! inquiries of co-simulation (a call is checked against the state machine in
//! `crate::instance::Instance::run`).

use crate::state_machine::Standard;

/// fmi2Status
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

/// A call that did not succeed: its status and the reason, already in words. Boxed, so
/// that `Result<(), Failure>` is one word on the fast paths that never fail.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure(Box<FailureText>);

#[derive(Clone, Debug, PartialEq)]
pub struct FailureText {
    pub status: Status,
    pub message: String,
}

impl Failure {
    #[cold]
    pub fn new(status: Status, message: impl Into<String>) -> Failure {
        Failure(Box::new(FailureText { status, message: message.into() }))
    }
}

impl std::ops::Deref for Failure {
    type Target = FailureText;
    fn deref(&self) -> &FailureText {
        &self.0
    }
}

#[cold]
pub fn error(message: impl Into<String>) -> Failure {
    Failure::new(Status::Error, message)
}

/// An fmi2Error whose message is formatted out of line (keeps the hot paths' frames small).
#[cold]
#[inline(never)]
pub fn error_with(message: impl FnOnce() -> String) -> Failure {
    Failure::new(Status::Error, message())
}

/// Where messages go: (status, category, message). Built by the FFI layer around the
/// importer's logger callback.
pub type LogSink = Box<dyn Fn(Status, &str, &str) + Send>;

/// FMI status kinds (fmi2StatusKind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
    Unknown(i32),
}

impl StatusKind {
    pub fn from_c(k: i32) -> Self {
        match k {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            other => StatusKind::Unknown(other),
        }
    }
}

/// fmi2EventInfo, in Rust.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// fmi2Discard for a status kind that a status function does not provide (FMI 2.0 §2.1.3).
#[cold]
pub fn status_unavailable(kind: StatusKind, provided: &str) -> Failure {
    let name = match kind {
        StatusKind::DoStepStatus => "fmi2DoStepStatus".to_string(),
        StatusKind::PendingStatus => "fmi2PendingStatus".to_string(),
        StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime".to_string(),
        StatusKind::Terminated => "fmi2Terminated".to_string(),
        StatusKind::Unknown(k) => format!("{k} (not an fmi2StatusKind)"),
    };
    let why = match kind {
        StatusKind::PendingStatus => " (no step is ever pending: canRunAsynchronuously = false)",
        _ => "",
    };
    Failure::new(Status::Discard, format!("{name} is not provided here{why}; this function provides {provided}"))
}

/// Log categories declared in every model description of the workspace.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "initialisation, steps, resets and state handling"),
    ("logStatusWarning", "messages with status fmi2Warning"),
    ("logStatusDiscard", "messages with status fmi2Discard (a step that could not be completed)"),
    ("logStatusError", "messages with status fmi2Error (refused calls, parameters and inputs)"),
    ("logStatusFatal", "messages with status fmi2Fatal"),
    ("logAll", "all of the above"),
];

/// Bits of every declared category (logEvents is bit 0).
const ALL_CATEGORIES: u32 = (1 << LOG_CATEGORIES.len() as u32) - 1;

/// The enabled log categories of an instance, one bit per entry of [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Categories(u32);

impl Categories {
    /// With `logging_on` false (fmi2Instantiate's loggingOn) debug messages (logEvents) are
    /// off and the status categories (warnings, discards, errors, fatal) on: they are not
    /// debug logging, and a refused call should say why.
    pub fn new(logging_on: bool) -> Self {
        Categories(if logging_on { ALL_CATEGORIES } else { ALL_CATEGORIES & !1 })
    }

    /// The category of a message with this status, if it is enabled.
    pub fn enabled(self, status: Status) -> Option<&'static str> {
        let category = match status {
            Status::Ok => "logEvents",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        };
        let bit = LOG_CATEGORIES.iter().position(|(c, _)| *c == category).unwrap_or(0);
        (self.0 & (1 << bit) != 0).then_some(category)
    }

    /// FMI 2.0 §2.1.5: `loggingOn` applies to the listed categories, or to all of them when
    /// none is listed (`logAll` stands for all). So fmi2SetDebugLogging(fmi2False, 0, NULL)
    /// silences the instance completely.
    pub fn set(&mut self, on: bool, categories: &[&str]) -> Result<(), Failure> {
        let mut mask = 0u32;
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(_) if *c == "logAll" => mask = ALL_CATEGORIES,
                Some(i) => mask |= 1 << i,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(error(format!("unknown log category \"{c}\"; the FMU declares {}", known.join(", "))));
                }
            }
        }
        if categories.is_empty() {
            mask = ALL_CATEGORIES;
        }
        if on {
            self.0 |= mask;
        } else {
            self.0 &= !mask;
        }
        Ok(())
    }
}

/// What every instance holds besides its state: its name, its log categories and logger,
/// and the C ABI it was created through (which names the functions in its messages).
pub struct Shell {
    pub name: String,
    categories: Categories,
    sink: Option<LogSink>,
    standard: Standard,
}

impl Shell {
    /// Logging as [`Categories::new`] sets it from the instantiation's loggingOn.
    pub fn new(name: String, logging_on: bool, sink: Option<LogSink>, standard: Standard) -> Self {
        Shell { name, categories: Categories::new(logging_on), sink, standard }
    }

    /// Send a message if its category is enabled.
    pub fn log(&self, status: Status, message: &str) {
        if let (Some(category), Some(sink)) = (self.categories.enabled(status), &self.sink) {
            sink(status, category, message);
        }
    }

    /// The C ABI the instance was created through.
    #[inline]
    pub fn standard(&self) -> Standard {
        self.standard
    }

    /// fmi2SetDebugLogging ([`Categories::set`]).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Failure> {
        self.categories.set(on, categories)
    }
}

/// The co-simulation status functions of an FMU that never runs asynchronously and never
/// ends a simulation on its own (fmi2GetStatus and the typed variants, FMI 2.0 §4.2.3): what
/// each provides, and fmi2Discard with a message for the kinds it does not.
pub mod step_status {
    use super::{status_unavailable, Failure, Status, StatusKind};
    use crate::state_machine::State;

    /// fmi2GetStatus: the last doStep's status.
    pub fn status(kind: StatusKind, state: State) -> Result<Status, Failure> {
        match kind {
            StatusKind::DoStepStatus => Ok(if state == State::StepFailed { Status::Discard } else { Status::Ok }),
            other => Err(status_unavailable(other, "fmi2DoStepStatus")),
        }
    }

    /// fmi2GetRealStatus: the last successful time.
    pub fn real(kind: StatusKind, last_successful_time: f64) -> Result<f64, Failure> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(last_successful_time),
            other => Err(status_unavailable(other, "fmi2LastSuccessfulTime")),
        }
    }

    /// fmi2GetBooleanStatus: fmi2Terminated, always false.
    pub fn boolean(kind: StatusKind) -> Result<bool, Failure> {
        match kind {
            StatusKind::Terminated => Ok(false),
            other => Err(status_unavailable(other, "fmi2Terminated")),
        }
    }

    /// fmi2GetIntegerStatus and fmi2GetStringStatus: nothing.
    pub fn none<T>(kind: StatusKind) -> Result<T, Failure> {
        Err(status_unavailable(kind, "none"))
    }
}
