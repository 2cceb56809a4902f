//! What the C ABIs ask of an instance: [`Component`], the FMI semantics of every call in
//! safe Rust. The ABIs ([`crate::fmi2`], [`crate::fmi3`]) convert pointers and run these
//! methods under the state machine and the panic guard ([`crate::handle`]); they know
//! nothing else of the instance.
//!
//! The core's generic [`Instance`](crate::instance::Instance) is a component for any
//! [`Model`](crate::model::Model) (its impl is beside it). An FMU whose instance needs
//! semantics of its own (the station keeps values it refuses only when they are used, for
//! one) implements the trait on its own instance type, on the core's
//! [`Shell`], and is exported by the same ABIs. What is the same for every instance is
//! provided here: logging, fmi2Terminate, the mode changes of model exchange, the status
//! inquiries of co-simulation, and FMU states (saved, checked, restored and serialized in the
//! core's frame, [`SavedState`]).

use crate::persist::{self, Format, Persist};
use crate::state_machine::{Function, Interface, Standard, State};
use crate::status::{error, step_status, EventInfo, Failure, LogSink, Machine, Shell, Status, StatusKind};
use crate::text::G;

/// What an FMU state is to the core: everything of an instance but its [`Shell`], written in
/// the core's frame ([`persist::seal`]: magic, format version, length, GUID, checksum) and
/// checked before it is restored, whether it comes from fmi2GetFMUstate or from bytes.
pub trait SavedState: Clone + Persist + 'static {
    /// The identity of its serialized form.
    fn format() -> Format;
    /// The interface of the instance that saved it.
    fn interface(&self) -> Interface;
    /// The instance's time in it, for the log.
    fn time(&self) -> f64;
    /// Its invariants (a state this FMU could have saved); the reason where one fails.
    fn check(&self) -> Result<(), String>;
}

/// An FMU instance behind the C ABIs. Every method runs inside the state machine's check
/// for its function (the ABI does it); a refusal is a [`Failure`] whose text the ABI logs
/// prefixed with the function's name.
pub trait Component: Machine + Sized + 'static {
    /// The model's name (modelName): the logger's instance name when the importer gives none.
    const NAME: &'static str;
    /// Tags a live instance pointer, so that a pointer of another kind is recognised.
    const INSTANCE_MAGIC: u64;
    /// Tags a live FMU-state pointer.
    const STATE_MAGIC: u64;
    /// What an FMU state holds: the instance but its [`Shell`].
    type Saved: SavedState;

    /// The interfaces the FMU offers.
    fn interfaces() -> &'static [Interface];
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) the instance is created for.
    fn guid() -> &'static str;
    /// Whether an importer's GUID or token names this binary's model description (one
    /// binary may serve more than one description).
    fn accepts(token: &str) -> bool {
        token == Self::guid()
    }
    /// A new instance, created through `standard`'s C ABI.
    fn create(name: String, logging_on: bool, sink: Option<LogSink>, interface: Interface, standard: Standard) -> Self;

    /// A function's name in this instance's C ABI, for messages.
    fn fname(&self, f: Function) -> &'static str {
        f.c_name_in(self.standard())
    }
    /// Mark the instance fatal (after a caught panic).
    fn poison(&mut self, what: &str) {
        self.set_state(State::Fatal);
        self.log(Status::Fatal, what);
    }
    /// The [`Shell`] to change (its log categories).
    fn shell_mut(&mut self) -> &mut Shell;
    /// fmi2LastSuccessfulTime: the end of the last step completed, or after fmi2Discard the
    /// last time the instance reached.
    fn last_successful_time(&self) -> f64;

    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Failure> {
        self.shell_mut().set_debug_logging(on, categories)
    }
    /// fmi2SetupExperiment (FMI 3.0 passes the same values to fmi3EnterInitializationMode);
    /// fmi2Warning where a value is adjusted.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<Status, Failure>;
    fn enter_initialization_mode(&mut self) -> Result<(), Failure>;
    fn exit_initialization_mode(&mut self) -> Result<Status, Failure>;
    fn terminate(&mut self) -> Result<(), Failure> {
        self.set_state(State::Terminated);
        Ok(())
    }
    fn reset(&mut self) -> Result<(), Failure>;

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure>;
    /// A shortcut for the common case, tried first: None sends the call to [`get_real`]
    /// (any check that fails, any work to do).
    ///
    /// [`get_real`]: Component::get_real
    #[inline(always)]
    fn get_real_fast(&mut self, _vrs: &[u32], _values: &mut [f64]) -> Option<Status> {
        None
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Failure>;
    /// Booleans in the ABI's own type (fmi2Boolean or fmi3Boolean), written in place.
    fn get_boolean<B: From<bool>>(&mut self, vrs: &[u32], values: &mut [B]) -> Result<(), Failure>;
    /// Strings, which no FMU of the workspace has: an empty call is fine, any reference refused.
    fn no_strings(&self, vrs: &[u32]) -> Result<(), Failure>;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure>;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure>;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Failure>;
    /// fmi2SetRealInputDerivatives; refused unless the FMU declares canInterpolateInputs.
    fn set_real_input_derivatives(&mut self, _vrs: &[u32], _orders: &[i32], _values: &[f64]) -> Result<Status, Failure> {
        Err(error("input derivatives are not used (canInterpolateInputs = false)"))
    }

    fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure>;
    /// As [`get_real_fast`](Component::get_real_fast), for the step.
    #[inline(always)]
    fn do_step_fast(&mut self, _tc: f64, _h: f64) -> Option<Status> {
        None
    }

    // FMI 2.0 §2.1.3 (co-simulation status inquiries): a kind the FMU cannot provide is
    // answered with fmi2Discard, and the instance stays usable.

    fn get_status(&self, kind: StatusKind) -> Result<Status, Failure> {
        step_status::status(kind, self.state())
    }
    fn get_real_status(&self, kind: StatusKind) -> Result<f64, Failure> {
        step_status::real(kind, self.last_successful_time())
    }
    fn get_integer_status(&self, kind: StatusKind) -> Result<i32, Failure> {
        step_status::none(kind)
    }
    fn get_boolean_status(&self, kind: StatusKind) -> Result<bool, Failure> {
        step_status::boolean(kind)
    }
    fn get_string_status(&self, kind: StatusKind) -> Result<(), Failure> {
        step_status::none(kind)
    }

    fn enter_event_mode(&mut self) -> Result<(), Failure> {
        self.set_state(State::EventMode);
        Ok(())
    }
    fn enter_continuous_time_mode(&mut self) -> Result<(), Failure> {
        self.set_state(State::ContinuousTimeMode);
        Ok(())
    }
    /// The event update, and the status to return with it (fmi2Warning where the instance
    /// warns, as of a simulation that must end).
    fn new_discrete_states(&mut self) -> Result<(EventInfo, Status), Failure>;
    fn set_time(&mut self, t: f64) -> Result<(), Failure>;
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Failure>;
    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), Failure>;
    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), Failure>;
    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), Failure>;
    fn get_nominals(&self, x: &mut [f64]) -> Result<(), Failure>;

    /// The instance's FMU state as it stands.
    fn saved(&self) -> &Self::Saved;
    fn saved_mut(&mut self) -> &mut Self::Saved;

    fn snapshot(&self) -> Self::Saved {
        self.saved().clone()
    }
    /// Restore an FMU state after checking it (an instance of the same interface saved it,
    /// and it passes [`SavedState::check`]); a refused one leaves the instance as it was.
    fn restore(&mut self, s: &Self::Saved) -> Result<(), Failure> {
        if s.interface() != self.interface() {
            return Err(error(format!("FMU state refused: it was saved by a {} instance, and this one is {}", s.interface().name(), self.interface().name())));
        }
        s.check().map_err(|e| error(format!("FMU state refused: {e}")))?;
        *self.saved_mut() = s.clone();
        self.log(Status::Ok, &format!("FMU state restored at t = {} s", G(s.time())));
        Ok(())
    }
    fn serialize(s: &Self::Saved) -> Vec<u8> {
        persist::seal(&Self::Saved::format(), s)
    }
    /// The state in `bytes`, checked as a restored state is.
    fn deserialize(bytes: &[u8]) -> Result<Self::Saved, Failure> {
        let refused = |e: String| error(format!("serialized FMU state refused: {e}"));
        let s: Self::Saved = persist::unseal(&Self::Saved::format(), bytes).map_err(|e| refused(e.0))?;
        s.check().map_err(refused)?;
        Ok(s)
    }
}
