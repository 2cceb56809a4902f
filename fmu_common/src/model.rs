//! What a model gives the FMI core: its variables, its values, its start and its step. A
//! model knows nothing of FMI's calls, states or C types; [`crate::instance::Instance`]
//! holds the semantics of every call around it, and the ABIs (`crate::fmi2`) only convert
//! pointers.
//!
//! Division of labour for a value:
//! - the instance checks every value reference, its type, whether it may be set in the
//!   instance's state, that a Real is finite and that it obeys the variable's range, for
//!   every value of a call before any is stored; the model's setters are then infallible;
//! - the instance checks that every value read with OK is finite;
//! - the model computes, and says in a typed error what it cannot compute ([`Fault`]).

use crate::persist::Persist;
use crate::state_machine::{Interface, Standard, State};
use crate::status::Status;

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
}

impl BaseType {
    /// "a Real", "an Integer": the type with its article, for messages.
    pub fn with_article(self) -> &'static str {
        match self {
            BaseType::Real => "a Real",
            BaseType::Integer => "an Integer",
            BaseType::Boolean => "a Boolean",
        }
    }

    /// The type with its article as a version names it ("a Real" in FMI 2.0, "a Float64"
    /// in FMI 3.0).
    pub fn with_article_in(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi2, _) => self.with_article(),
            (Standard::Fmi3, BaseType::Real) => "a Float64",
            (Standard::Fmi3, BaseType::Integer) => "an Int32",
            (Standard::Fmi3, BaseType::Boolean) => "a Boolean",
        }
    }
}

/// FMI causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// a fixed parameter: set before fmi2ExitInitializationMode
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    /// "a parameter", "an output": for messages.
    pub fn with_article(self) -> &'static str {
        match self {
            Causality::Parameter => "a parameter",
            Causality::CalculatedParameter => "a calculated parameter",
            Causality::Input => "an input",
            Causality::Output => "an output",
            Causality::Local => "a local variable",
        }
    }
}

/// What the instance needs to know of a variable to check a call (no name: building one
/// is left to the messages, see [`Model::name`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    pub base: BaseType,
    pub causality: Causality,
    /// the rule of a parameter or input, (min, max) inclusive: refused outside it at every
    /// set and in every restored state; the model description declares it as min and max
    pub range: Option<(f64, f64)>,
    /// an Integer that is an enumeration (FMI 3.0 reads and writes it as Int64)
    pub enumeration: bool,
}

/// Where a variable's value lives: its getter, and its setter where it can be set.
pub enum Access<M> {
    Real(fn(&M) -> f64, Option<fn(&mut M, f64)>),
    Integer(fn(&M) -> i32, Option<fn(&mut M, i32)>),
    Boolean(fn(&M) -> bool, Option<fn(&mut M, bool)>),
}

/// One variable of a model, declared once.
pub struct Row<M> {
    pub vr: u32,
    pub name: &'static str,
    pub causality: Causality,
    pub unit: Option<&'static str>,
    /// the rule of a parameter or input, (min, max) inclusive (the description's min and max)
    pub range: Option<(f64, f64)>,
    pub description: &'static str,
    pub access: Access<M>,
    /// for a state derivative: the value reference of its state
    pub derivative_of: Option<u32>,
}

impl<M> Row<M> {
    pub const fn parameter(vr: u32, name: &'static str, unit: &'static str, range: (f64, f64), description: &'static str, get: fn(&M) -> f64, set: fn(&mut M, f64)) -> Self {
        Row { vr, name, causality: Causality::Parameter, unit: Some(unit), range: Some(range), description, access: Access::Real(get, Some(set)), derivative_of: None }
    }
    pub const fn input(vr: u32, name: &'static str, unit: &'static str, description: &'static str, get: fn(&M) -> f64, set: fn(&mut M, f64)) -> Self {
        Row { vr, name, causality: Causality::Input, unit: Some(unit), range: None, description, access: Access::Real(get, Some(set)), derivative_of: None }
    }
    pub const fn output(vr: u32, name: &'static str, unit: &'static str, description: &'static str, get: fn(&M) -> f64) -> Self {
        Row { vr, name, causality: Causality::Output, unit: Some(unit), range: None, description, access: Access::Real(get, None), derivative_of: None }
    }
    /// The derivative of the state at value reference `of`.
    pub const fn derivative(vr: u32, name: &'static str, unit: &'static str, description: &'static str, of: u32, get: fn(&M) -> f64) -> Self {
        Row { vr, name, causality: Causality::Local, unit: Some(unit), range: None, description, access: Access::Real(get, None), derivative_of: Some(of) }
    }

    pub fn base(&self) -> BaseType {
        match self.access {
            Access::Real(..) => BaseType::Real,
            Access::Integer(..) => BaseType::Integer,
            Access::Boolean(..) => BaseType::Boolean,
        }
    }

    pub fn var(&self) -> Var {
        Var { base: self.base(), causality: self.causality, range: self.range, enumeration: false }
    }

    /// FMI's causality, variability and initial of the row.
    pub(crate) fn roles(&self) -> (&'static str, &'static str, Option<&'static str>) {
        let discrete = matches!(self.access, Access::Boolean(..));
        match self.causality {
            Causality::Parameter => ("parameter", "fixed", Some("exact")),
            Causality::CalculatedParameter => ("calculatedParameter", "fixed", Some("calculated")),
            Causality::Input => ("input", if discrete { "discrete" } else { "continuous" }, None),
            Causality::Output => ("output", if discrete { "discrete" } else { "continuous" }, Some("calculated")),
            Causality::Local => ("local", if discrete { "discrete" } else { "continuous" }, Some("calculated")),
        }
    }

    /// The start value as text: a parameter's or input's, read from the model's defaults.
    pub(crate) fn start(&self, defaults: &M) -> Option<String> {
        if !matches!(self.causality, Causality::Parameter | Causality::Input) {
            return None;
        }
        Some(match self.access {
            Access::Real(get, _) => format!("{:?}", get(defaults)),
            Access::Integer(get, _) => get(defaults).to_string(),
            Access::Boolean(get, _) => get(defaults).to_string(),
        })
    }

    /// unit, min, max and start, in the order both standards write them.
    pub(crate) fn values(&self, defaults: &M) -> Vec<(&'static str, String)> {
        let mut a: Vec<(&'static str, String)> = self.unit.map(|u| ("unit", u.to_string())).into_iter().collect();
        if let Some((lo, hi)) = self.range {
            let bound = |x: f64| if self.base() == BaseType::Integer { (x as i64).to_string() } else { format!("{x:?}") };
            a.extend([("min", bound(lo)), ("max", bound(hi))]);
        }
        a.extend(self.start(defaults).map(|s| ("start", s)));
        a
    }
}

/// The row of a value reference.
pub fn row<M>(table: &'static [Row<M>], vr: u32) -> Option<&'static Row<M>> {
    table.iter().find(|r| r.vr == vr)
}

/// Values read through the rows' getters; every reference is a row of the type read
/// (the instance checked it before).
pub fn table_get<M: Model, T>(model: &M, vrs: &[u32], values: &mut [T], read: impl Fn(&Access<M>, &M) -> Option<T>) {
    for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
        if let Some(v) = row(M::TABLE, vr).and_then(|r| read(&r.access, model)) {
            *out = v;
        }
    }
}

/// Values written through the rows' setters (the instance checked each reference may be set).
pub fn table_set<M: Model, T: Copy>(model: &mut M, vrs: &[u32], values: &[T], write: impl Fn(&Access<M>, &mut M, T)) {
    for (&vr, &v) in vrs.iter().zip(values) {
        if let Some(r) = row(M::TABLE, vr) {
            write(&r.access, model, v);
        }
    }
}

/// A model's error, typed; the instance words it for the C ABI the instance was created
/// through, so that its text names that ABI's functions.
pub trait Fault {
    /// fmi2Discard for a state or step the model cannot complete but the importer may retry
    /// otherwise (a shorter step), fmi2Error for a refusal.
    fn status(&self) -> Status;
    fn describe(&self, standard: Standard) -> String;
}

/// The error of a model whose messages name no FMI function: a status and its text.
pub struct Message {
    pub status: Status,
    pub text: String,
}

impl Message {
    /// fmi2Discard: what the model cannot complete, which the importer may retry otherwise.
    pub fn discard(text: String) -> Self {
        Message { status: Status::Discard, text }
    }
}

impl Fault for Message {
    fn status(&self) -> Status {
        self.status
    }
    fn describe(&self, _: Standard) -> String {
        self.text.clone()
    }
}

/// A step the model could not complete: why, and the time up to which it did (its state
/// is there; a model whose steps are all or nothing leaves it at the step's start).
pub struct StepFailure<E> {
    pub error: E,
    pub last_good_time: f64,
}

/// What fmi2ExitInitializationMode reports: a line for the log, and the plausibility
/// warnings (fmi2Warning when there are any).
pub struct Initialized {
    pub summary: String,
    pub warnings: Vec<String>,
}

/// What an event update reports (fmi2NewDiscreteStates' eventInfo, but for the flag the core
/// owns): whether the simulation must end, whether the continuous states or their nominals
/// changed (the importer's integrator must then restart), and the next time event; and what
/// the log says of it: a line of what happened (logged with fmi2OK), and a warning (the call
/// then returns fmi2Warning), as of a simulation that must end.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EventUpdate {
    pub terminate: bool,
    pub values_changed: bool,
    pub nominals_changed: bool,
    pub next_event_time: Option<f64>,
    pub note: Option<String>,
    pub warning: Option<String>,
}

/// FNV-1a of a model's name and a tag byte: the default magic numbers of its pointers.
pub const fn name_hash(name: &str, tag: u8) -> u64 {
    let (bytes, mut h, mut i) = (name.as_bytes(), 0xcbf2_9ce4_8422_2325u64, 0);
    while i <= bytes.len() {
        h = (h ^ if i < bytes.len() { bytes[i] } else { tag } as u64).wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h
}

/// A name's first eight bytes, padded with `_`: the default magic of a serialized state.
pub const fn name_bytes(name: &str) -> [u8; 8] {
    let (bytes, mut out, mut i) = (name.as_bytes(), [b'_'; 8], 0);
    while i < 8 && i < bytes.len() {
        out[i] = bytes[i];
        i += 1;
    }
    out
}

/// What the core knows of the instance, handed to the model with every call that may need
/// it, so that the model keeps no copy: the interface it was instantiated for, the state of
/// the state machine, the instance's time, and the experiment's settings (the tolerance
/// clamped into [`Model::TOLERANCE_RANGE`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context {
    pub interface: Interface,
    pub state: State,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl Context {
    /// Whether initialisation has ended (the model was started by [`Model::initialize`]).
    pub fn initialized(&self) -> bool {
        !matches!(self.state, State::Instantiated | State::InitializationMode)
    }
}

/// A model behind the FMI core. The model is the part of an FMU state that is not FMI's
/// (`Clone` for fmi2GetFMUstate, [`Persist`] for its serialization).
pub trait Model: Clone + Persist + Send + 'static {
    /// The model's name (the model description's modelName), in messages.
    const NAME: &'static str;
    /// Tags a live instance pointer, so that a pointer of another kind is recognised (by
    /// default a hash of the name).
    const INSTANCE_MAGIC: u64 = name_hash(Self::NAME, b'I');
    /// Tags a live FMU-state pointer.
    const STATE_MAGIC: u64 = name_hash(Self::NAME, b'S');
    /// The first bytes of a serialized state (by default the name's first eight, padded).
    const FORMAT_MAGIC: &'static [u8; 8] = &name_bytes(Self::NAME);
    /// The serialized state's format version: bytes of another version are refused, both
    /// versions named.
    const FORMAT_VERSION: u32 = 1;

    type Error: Fault;

    /// The GUID of the model description (FMI 2.0's fmuGUID).
    fn guid() -> &'static str;
    /// The interfaces the FMU offers (by default both).
    fn interfaces() -> &'static [Interface] {
        &[Interface::ModelExchange, Interface::CoSimulation]
    }
    /// A model with its default parameters and inputs.
    fn new() -> Self;
    /// The FMU's `resources` folder on this machine, as the importer gave it at
    /// instantiation (None where it gave none, or not a local one). The core gives it again
    /// after fmi2Reset/fmi3Reset and a restored FMU state. Models that read no resources
    /// ignore it.
    fn set_resources(&mut self, _folder: Option<&std::path::Path>) {}
    /// Whether an importer's GUID or instantiation token names this binary's model
    /// description (one binary may serve more than one description).
    fn accepts(token: &str) -> bool {
        token == Self::guid()
    }

    /// The variables, each declared once ([`Row`]): a model that lists them here has the
    /// lookups, getters and setters below and both model descriptions
    /// (`crate::description`) from them. A model with a table of its own overrides those.
    const TABLE: &'static [Row<Self>] = &[];

    /// The variable of a value reference, or None.
    fn variable(vr: u32) -> Option<Var> {
        row(Self::TABLE, vr).map(Row::var)
    }
    /// A variable's name (the cold path of messages).
    fn name(vr: u32) -> String {
        row(Self::TABLE, vr).map(|r| r.name.to_string()).unwrap_or_default()
    }
    /// Every value reference, in table order.
    fn value_references() -> impl Iterator<Item = u32> {
        Self::TABLE.iter().map(|r| r.vr)
    }

    /// Values at the context's time. Every reference is of the type asked for (checked).
    fn get_real(&mut self, _ctx: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), Self::Error> {
        table_get(self, vrs, values, |a, m| if let Access::Real(get, _) = a { Some(get(m)) } else { None });
        Ok(())
    }
    /// Values set at the context's time. Every reference is a Real the instance's state lets be set,
    /// every value finite and in its range (checked, unless the model [checks values at
    /// use](Model::VALUES_CHECKED_AT_USE)).
    fn set_real(&mut self, _ctx: &Context, vrs: &[u32], values: &[f64]) {
        table_set(self, vrs, values, |a, m, v| {
            if let Access::Real(_, Some(set)) = a {
                set(m, v)
            }
        });
    }
    fn get_integer(&mut self, _ctx: &Context, vrs: &[u32], values: &mut [i32]) -> Result<(), Self::Error> {
        table_get(self, vrs, values, |a, m| if let Access::Integer(get, _) = a { Some(get(m)) } else { None });
        Ok(())
    }
    fn set_integer(&mut self, _ctx: &Context, vrs: &[u32], values: &[i32]) {
        table_set(self, vrs, values, |a, m, v| {
            if let Access::Integer(_, Some(set)) = a {
                set(m, v)
            }
        });
    }
    fn get_boolean(&mut self, _ctx: &Context, vrs: &[u32], values: &mut [bool]) -> Result<(), Self::Error> {
        table_get(self, vrs, values, |a, m| if let Access::Boolean(get, _) = a { Some(get(m)) } else { None });
        Ok(())
    }
    fn set_boolean(&mut self, _ctx: &Context, vrs: &[u32], values: &[bool]) {
        table_set(self, vrs, values, |a, m, v| {
            if let Access::Boolean(_, Some(set)) = a {
                set(m, v)
            }
        });
    }

    /// Whether the model checks its parameters and inputs when it uses them rather than when
    /// they are set: a setter then stores any value of the right type (the importer may set
    /// parameters in any order, through combinations the rules refuse), the model refuses
    /// every value that breaks a rule at once in [`initialize`](Model::initialize) and a
    /// non-finite input at [`step`](Model::step), and a restored state is held to
    /// [`check`](Model::check) only. False: each value is checked against its variable's range
    /// as it is set.
    const VALUES_CHECKED_AT_USE: bool = false;

    /// The relative tolerances the model's solver accepts: an importer's tolerance outside
    /// them is clamped into them with a warning (importers pass their own default, and
    /// refusing it would make the FMU unusable there). None: any tolerance > 0 is used as
    /// given.
    const TOLERANCE_RANGE: Option<(f64, f64)> = None;

    /// Whether the model follows derivatives of its Real inputs over a step (the model
    /// description's canInterpolateInputs); fmi2SetRealInputDerivatives is refused otherwise.
    const INTERPOLATES_INPUTS: bool = false;
    /// The order-`order` derivative of the input `vr`, given at the context's time for the coming step
    /// (a Real input, an order >= 1 and a finite value: checked). True when the model uses
    /// it, false when it does not (the instance then warns that it is ignored).
    fn set_input_derivative(&mut self, _ctx: &Context, _vr: u32, _order: i32, _value: f64) -> bool {
        false
    }

    /// fmi2EnterInitializationMode (FMI 3.0's fmi3EnterInitializationMode): the experiment's
    /// settings are now in the context; a model that built anything from earlier ones drops it.
    fn enter_initialization(&mut self) {}

    /// fmi2ExitInitializationMode: check the parameters together and start at the context's
    /// start time.
    fn initialize(&mut self, ctx: &Context) -> Result<Initialized, Self::Error>;

    /// Advance from `from` to `to`; `h` is the length to integrate, `to − from` computed
    /// without rounding when the importer's communication point is the model's time. On an
    /// error the state is at the failure's `last_good_time`.
    fn step(&mut self, from: f64, to: f64, h: f64) -> Result<(), StepFailure<Self::Error>>;

    /// A shortcut for fmi2GetReal in the common case, tried first in a state that allows the
    /// call: true when it wrote every value, finite; false sends the call down the general
    /// path ([`get_real`](Model::get_real)), which reports what is wrong or does the work.
    #[inline(always)]
    fn get_real_fast(&self, _vrs: &[u32], _values: &mut [f64]) -> bool {
        false
    }
    /// A shortcut for fmi2DoStep from `from` to `to` when the step needs no computing (within
    /// an integrator step already taken): true when it was made; false sends the step to
    /// [`step`](Model::step).
    #[inline(always)]
    fn step_fast(&mut self, _from: f64, _to: f64) -> bool {
        false
    }

    /// The invariants of a restored state that its values' ranges do not cover, given the
    /// instance's context it holds; the reason otherwise.
    fn check(&self, _ctx: &Context) -> Result<(), String> {
        Ok(())
    }

    // ---- model exchange: a model that offers `Interface::ModelExchange` implements these;
    // the defaults are a model without continuous states or events -------------------------

    // ---- FMI 3.0's typing --------------------------------------------------------------

    /// The value reference of FMI 3.0's `time`; the event indicators follow it. None: one
    /// above the model's largest value reference.
    const TIME_VR3: Option<u32> = None;
    /// Event indicator `k`'s variable name in FMI 3.0.
    #[cold]
    fn indicator_name(k: usize) -> String {
        format!("eventIndicator{k}")
    }
    /// The number of continuous states.
    const NX: usize = 0;
    /// The number of event indicators.
    const NZ: usize = 0;
    /// Continuous state `k`'s name, in messages.
    #[cold]
    fn state_name(k: usize) -> String {
        format!("continuous state {k}")
    }
    /// The continuous states, `NX` of them (checked).
    fn continuous_states(&mut self, _ctx: &Context, _x: &mut [f64]) -> Result<(), Self::Error> {
        Ok(())
    }
    /// Every value finite (checked).
    fn set_continuous_states(&mut self, _x: &[f64]) {}
    /// The derivatives at `t` and the current states and inputs.
    fn derivatives(&mut self, _ctx: &Context, _dx: &mut [f64]) -> Result<(), Self::Error> {
        Ok(())
    }
    fn event_indicators(&mut self, _ctx: &Context, _z: &mut [f64]) -> Result<(), Self::Error> {
        Ok(())
    }
    fn nominals(&self, x: &mut [f64]) {
        x.fill(1.0);
    }
    /// The event update at `t`: move to the new discrete state, report what changed.
    fn update_discrete_states(&mut self, _ctx: &Context) -> Result<EventUpdate, Self::Error> {
        Ok(EventUpdate::default())
    }
}
