//! The C ABI of FMI 3.0, co-simulation and model exchange, for any [`Model`]: the C
//! types, the importer's logger, one generic function per FMI 3.0 function, and
//! [`export_fmi3!`](crate::export_fmi3) to export all 75 functions of `fmi3Functions.h`
//! under their C names.
//!
//! Each function null-checks its pointers, turns them into slices and strings, runs the call
//! under the state machine inside the panic guard ([`crate::handle::call`]) on the same
//! instance as FMI 2.0, created with [`Standard::Fmi3`] so that every message names FMI
//! 3.0's functions and types. What FMI 3.0 asks of the [`Instance`] beyond FMI 2.0's calls
//! is here:
//! - its typing of the model's variables: Float64 for Real, Int32 for Integer, Boolean; a
//!   getter or setter of a type the model has none of says so, naming the variable;
//! - the variables FMI 3.0 makes explicit, with value references just above the model's
//!   largest ([`time_vr`]): the independent variable `time`, read-only, and one local
//!   Float64 per event indicator, which ModelStructure/EventIndicator names;
//! - scalars only: `nValues` must equal the number of value references.
//!
//! Offered: co-simulation with variable steps, model exchange where the model offers it,
//! FMU states get, set and serialized. Not offered (fmi3Error with the reason):
//! co-simulation's event mode (`hasEventMode = false`), intermediate update and early
//! return, scheduled execution, clocks, configuration mode, directional and adjoint
//! derivatives, output derivatives, per-element dependencies, the evaluation of discrete
//! states.

#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]

use crate::c_api::{null_argument, ok, slice, slice_mut};
use crate::handle::{call, call_fast};
use crate::instance::Instance;
use crate::model::{BaseType, Model, Var};
use crate::state_machine::{Function, Interface, Standard, State};
use crate::status::{error_with, Failure, LogSink, Status};
use libc::{c_char, c_int, c_void, size_t};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`, taken as the byte it is: an importer may pass any byte, and any non-zero byte
/// is true (reading a byte other than 0 or 1 as a Rust `bool` would be undefined behaviour).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C99 `bool` too, taken as its byte for the same reason (no model on the core has clocks).
pub type fmi3Clock = u8;
pub type fmi3Status = c_int;
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback`: the message is plain text (no format).
pub type fmi3LogMessageCallback = unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3IntermediateUpdateCallback` (never called: intermediate update is not offered).
pub type fmi3IntermediateUpdateCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Float64);
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

/// An `fmi3Boolean` argument's truth.
#[inline]
pub fn truth(b: fmi3Boolean) -> bool {
    b != 0
}

/// The importer's logger and environment, carried into the safe sink.
pub struct Logger3 {
    pub callback: fmi3LogMessageCallback,
    pub environment: fmi3InstanceEnvironment,
}

// SAFETY: the environment pointer is only handed back to the importer's own callback; FMI
// lets an instance be used from any thread as long as calls to it are not concurrent.
unsafe impl Send for Logger3 {}

/// The safe sink an FMI 3.0 instance logs through: plain text, NUL bytes dropped.
pub fn sink3(logger: Logger3) -> LogSink {
    Box::new(move |status: Status, category: &str, message: &str| {
        let logger = &logger;
        let category = CString::new(category).unwrap_or_default();
        let message = CString::new(message.replace('\0', "")).unwrap_or_default();
        // SAFETY: the callback is the importer's fmi3LogMessageCallback; both strings are
        // valid NUL-terminated strings that outlive the call.
        unsafe { (logger.callback)(logger.environment, status as c_int, category.as_ptr(), message.as_ptr()) }
    })
}

/// A string argument, or None for NULL.
///
/// # Safety
/// `p` must be NULL or a NUL-terminated string.
pub unsafe fn text(p: fmi3String) -> Option<String> {
    // SAFETY: forwarded contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Out-arguments that must not be NULL.
pub fn out_pointers(pointers: &[(*const c_void, &str)]) -> Result<(), Failure> {
    match pointers.iter().find(|(p, _)| p.is_null()) {
        Some((_, what)) => Err(null_argument(what)),
        None => Ok(()),
    }
}

/// FMI 3.0 passes an array's length beside its value references; every variable of a model
/// on the core is a scalar, so the two must agree.
pub fn check_scalars(n_vr: usize, n_values: usize) -> Result<(), Failure> {
    if n_vr != n_values {
        return Err(error_with(|| format!("nValues = {n_values} with {n_vr} value references: every variable of this FMU is a scalar, so the two must be equal")));
    }
    Ok(())
}

// ---- the variables FMI 3.0 makes explicit ------------------------------------------------

/// The value reference of the independent variable `time`: the model's
/// [`TIME_VR3`](Model::TIME_VR3), by default one above its largest.
pub fn time_vr<M: Model>() -> u32 {
    M::TIME_VR3.unwrap_or_else(|| M::value_references().max().map_or(0, |v| v + 1))
}

/// Why co-simulation has no event mode, for the refusal of its functions.
const NO_EVENT_MODE: &str = "co-simulation's event mode (hasEventMode = false): a step always ends at its communication point";
/// Why fmi3EvaluateDiscreteStates is not offered.
const NO_EVALUATE_DISCRETE_STATES: &str = "the evaluation of discrete states (providesEvaluateDiscreteStates = false)";

/// What a value reference that is not one of the model's names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extra {
    Time,
    Indicator(usize),
}

impl Extra {
    /// The extra variable of `vr`, None for a model's variable or an unknown reference.
    pub fn of<M: Model>(vr: u32) -> Option<Extra> {
        if M::variable(vr).is_some() {
            return None;
        }
        let t = time_vr::<M>();
        match vr.checked_sub(t)? {
            0 => Some(Extra::Time),
            k if (k as usize) <= M::NZ => Some(Extra::Indicator(k as usize - 1)),
            _ => None,
        }
    }

    pub fn name<M: Model>(self) -> String {
        match self {
            Extra::Time => "time".into(),
            Extra::Indicator(k) => M::indicator_name(k),
        }
    }
}

/// The FMI 3.0 type name of a variable's accessor family, and its accessors.
fn type_name(a: Access3) -> (&'static str, &'static str) {
    match a {
        Access3::Float64 => ("Float64", "fmi3GetFloat64/fmi3SetFloat64"),
        Access3::Int32 => ("Int32", "fmi3GetInt32/fmi3SetInt32"),
        Access3::Int64 => ("Enumeration", "fmi3GetInt64/fmi3SetInt64"),
        Access3::Boolean => ("Boolean", "fmi3GetBoolean/fmi3SetBoolean"),
    }
}

/// The accessor family of a model's variable in FMI 3.0: enumerations are Int64.
fn access_of(v: &Var) -> Access3 {
    match v.base {
        BaseType::Real => Access3::Float64,
        BaseType::Integer if v.enumeration => Access3::Int64,
        BaseType::Integer => Access3::Int32,
        BaseType::Boolean => Access3::Boolean,
    }
}

/// Every value reference names a variable the accessor `want` reads (None: a type the
/// model has no variables of); `call` names the function. The extra variables are Float64.
fn check_types<M: Model>(vrs: &[u32], want: Option<Access3>, call: &str) -> Result<(), Failure> {
    for &vr in vrs {
        let (extra, have) = match M::variable(vr) {
            Some(v) => (None, access_of(&v)),
            None => match Extra::of::<M>(vr) {
                Some(e) => (Some(e), Access3::Float64),
                None => return Err(error_with(|| format!("value reference {vr} is not a variable of {}", M::NAME))),
            },
        };
        if Some(have) != want {
            return Err(error_with(|| {
                let (ty, accessors) = type_name(have);
                let name = extra.map_or_else(|| M::name(vr), Extra::name::<M>);
                let article = if ty.starts_with(['A', 'E', 'I', 'O', 'U']) { "an" } else { "a" };
                format!("{name} (value reference {vr}) is {article} {ty} variable: {call} cannot access it (use {accessors})")
            }));
        }
    }
    Ok(())
}

/// The extra variables cannot be set.
fn refuse_extras<M: Model>(vrs: &[u32]) -> Result<(), Failure> {
    match vrs.iter().find_map(|&vr| Extra::of::<M>(vr)) {
        Some(Extra::Time) => Err(error_with(|| "time is the independent variable: it cannot be set (the importer gives it with fmi3DoStep or fmi3SetTime)".to_string())),
        Some(e) => Err(error_with(|| format!("{} is a local (an event indicator) and cannot be set", e.name::<M>()))),
        None => Ok(()),
    }
}

/// The accessor family of an FMI 3.0 getter or setter that the core's components have
/// variables for (the others, `fmi3GetFloat32` and the like, find none).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access3 {
    Float64,
    Int32,
    /// FMI 3.0 reads and writes enumerations as Int64
    Int64,
    Boolean,
}

/// What the FMI 3.0 ABI asks of an instance beyond FMI 2.0's calls: FMI 3.0's typing of its
/// variables and the variables FMI 3.0 makes explicit (`time`, the event indicators).
impl<M: Model> Instance<M> {
    /// fmi3GetInt64: enumerations, as the model's Integers, a block at a time (no allocation).
    pub fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> Result<(), Failure> {
        let mut block = [0i32; 32];
        for (vrs, values) in vrs.chunks(block.len()).zip(values.chunks_mut(block.len())) {
            self.get_integer(vrs, &mut block[..vrs.len()])?;
            for (v, &x) in values.iter_mut().zip(&block) {
                *v = i64::from(x);
            }
        }
        Ok(())
    }
    /// A value outside Int32 is refused by name (no enumeration item has one); all are
    /// checked before any is stored, as fmi3SetInt32 does.
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Result<(), Failure> {
        let mut narrow = Vec::with_capacity(values.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            narrow.push(i32::try_from(x).map_err(|_| error_with(|| format!("{} = {x} is refused: it is not one of the enumeration's items", M::name(vr))))?);
        }
        self.set_integer(vrs, &narrow)
    }
    /// fmi3GetFloat64 of references that may include the explicit variables.
    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        get_float64_of(self, vrs, values)
    }
    /// fmi3DoStep's lastSuccessfulTime after a step: the step's end, or after fmi3Discard
    /// the last time the instance reached.
    pub fn time_reached(&self) -> f64 {
        if self.core.state == State::StepFailed {
            self.core.last_successful_time
        } else {
            self.core.time
        }
    }
}

// ---- inquire version, logging, instances -------------------------------------------------

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// `c` must be NULL or a live instance; `categories` NULL or `n` strings.
pub unsafe fn set_debug_logging<M: Model>(c: fmi3Instance, loggingOn: fmi3Boolean, n: size_t, categories: *const fmi3String) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetDebugLogging, |inst| {
            let mut names = Vec::with_capacity(n);
            for &p in slice(categories, n, "categories[]")? {
                names.push(text(p).ok_or_else(|| null_argument("a category name"))?);
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            ok(inst.set_debug_logging(truth(loggingOn), &refs))
        })
    }
}

/// The checks both instantiation functions share; the instance, or NULL after a message.
///
/// # Safety
/// The strings must be NULL or NUL-terminated; `logMessage`, if set, has the FMI signature.
pub unsafe fn instantiate<M: Model>(
    call_name: &str,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3Boolean,
    (instanceEnvironment, logMessage): (fmi3InstanceEnvironment, Option<fmi3LogMessageCallback>),
    interface: Interface,
    refusal: Option<String>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let make_sink = || logMessage.map(|callback| sink3(Logger3 { callback, environment: instanceEnvironment }));
        let refuse = |message: String| {
            if let Some(s) = make_sink() {
                s(Status::Error, "logStatusError", &format!("{call_name}: {message}"));
            }
            std::ptr::null_mut()
        };
        if let Some(message) = refusal {
            return refuse(message);
        }
        if !M::interfaces().contains(&interface) {
            return refuse(format!("{} does not offer {} (no {} element in its model description)", M::NAME, interface.name(), interface_element(interface)));
        }
        // SAFETY: forwarded contract.
        let Some(name) = unsafe { text(instanceName) }.filter(|n| !n.trim().is_empty()) else {
            return refuse("the instance name is NULL or empty".into());
        };
        // SAFETY: forwarded contract.
        let Some(token) = (unsafe { text(instantiationToken) }) else {
            return refuse("instantiationToken is NULL".into());
        };
        if !M::accepts(&token) {
            return refuse(format!("instantiationToken {token} does not match this binary's {}", M::guid()));
        }
        let instance = Instance::<M>::new(name, truth(loggingOn), make_sink(), interface, Standard::Fmi3);
        crate::handle::into_pointer(instance)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

fn interface_element(interface: Interface) -> &'static str {
    match interface {
        Interface::ModelExchange => "ModelExchange",
        Interface::CoSimulation => "CoSimulation",
    }
}

// ---- life cycle --------------------------------------------------------------------------

/// FMI 2.0's setup of the experiment and entering initialisation, in one call.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    let setup = unsafe {
        call::<M>(c, Function::SetupExperiment, |inst| inst.setup_experiment(truth(toleranceDefined).then_some(tolerance), startTime, truth(stopTimeDefined).then_some(stopTime)))
    };
    if setup > Status::Warning as fmi3Status {
        return setup;
    }
    // SAFETY: forwarded contract.
    let enter = unsafe { call::<M>(c, Function::EnterInitializationMode, |inst| ok(inst.enter_initialization_mode())) };
    setup.max(enter)
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::ExitInitializationMode, |inst| inst.exit_initialization_mode()) }
}

/// FMI 3.0's event-mode functions are common to both interfaces; a co-simulation instance
/// has no event mode (hasEventMode = false): they are refused as not offered, where the
/// state machine would call them a model-exchange function. None for any other instance.
///
/// # Safety
/// `c` must be NULL or a live instance.
unsafe fn no_event_mode_in_co_simulation<M: Model>(c: fmi3Instance, name: &'static str) -> Option<fmi3Status> {
    // SAFETY: forwarded contract.
    let inst = unsafe { crate::handle::instance::<M>(c) }?;
    (inst.interface() == Interface::CoSimulation).then(|| unsafe { not_offered::<M>(c, name, NO_EVENT_MODE) })
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { no_event_mode_in_co_simulation::<M>(c, "fmi3EnterEventMode").unwrap_or_else(|| call::<M>(c, Function::EnterEventMode, |inst| ok(inst.enter_event_mode()))) }
}

// ---- getters and setters -----------------------------------------------------------------

/// fmi3GetFloat64 of references that may include the extra variables.
fn get_float64_of<M: Model>(inst: &mut Instance<M>, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
    if vrs.iter().all(|&vr| M::variable(vr).is_some()) {
        return inst.get_real(vrs, values);
    }
    for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
        *value = match Extra::of::<M>(vr) {
            None => {
                let mut x = [0.0];
                inst.get_real(&[vr], &mut x)?;
                x[0]
            }
            Some(Extra::Time) => inst.core.time,
            Some(Extra::Indicator(k)) => {
                // a declared variable is readable in either interface
                let mut z = vec![0.0; M::NZ];
                inst.get_event_indicators(&mut z)?;
                z[k]
            }
        };
    }
    Ok(())
}

/// The value references of a typed getter or setter, checked: as many values as references
/// (every variable is a scalar), a readable array, each a variable of the accessor's type.
///
/// # Safety
/// `vr` NULL or `nvr` elements.
unsafe fn typed<'a, M: Model>(vr: *const fmi3ValueReference, nvr: size_t, nValues: size_t, access: Access3, call: &str) -> Result<&'a [u32], Failure> {
    check_scalars(nvr, nValues)?;
    // SAFETY: forwarded contract.
    let vrs = unsafe { slice(vr, nvr, "valueReferences[]") }?;
    check_types::<M>(vrs, Some(access), call)?;
    Ok(vrs)
}

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements; `values` NULL or
/// `nValues` writable elements.
pub unsafe fn get_float64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Float64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call_fast::<M>(
            c,
            Function::GetReal,
            |inst| match (nvr == nValues, slice(vr, nvr, "valueReferences[]"), slice_mut(values, nvr, "values[]")) {
                (true, Ok(vrs), Ok(values)) => inst.get_real_fast(vrs, values),
                _ => None,
            },
            |inst| ok(inst.get_float64(typed::<M>(vr, nvr, nValues, Access3::Float64, "fmi3GetFloat64")?, slice_mut(values, nvr, "values[]")?)),
        )
    }
}

/// # Safety
/// As for [`get_float64`].
pub unsafe fn get_int32<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Int32, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetInteger, |inst| ok(inst.get_integer(typed::<M>(vr, nvr, nValues, Access3::Int32, "fmi3GetInt32")?, slice_mut(values, nvr, "values[]")?))) }
}

/// # Safety
/// As for [`get_float64`].
pub unsafe fn get_boolean<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Boolean, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::GetBoolean, |inst| ok(inst.get_boolean(typed::<M>(vr, nvr, nValues, Access3::Boolean, "fmi3GetBoolean")?, slice_mut(values, nvr, "values[]")?)))
    }
}

/// Enumerations, as FMI 3.0 reads them.
///
/// # Safety
/// As for [`get_float64`].
pub unsafe fn get_int64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Int64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetInt64, |inst| ok(inst.get_int64(typed::<M>(vr, nvr, nValues, Access3::Int64, "fmi3GetInt64")?, slice_mut(values, nvr, "values[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements; `values` NULL or
/// `nValues` readable elements.
pub unsafe fn set_float64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Float64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetReal, |inst| {
            let vrs = typed::<M>(vr, nvr, nValues, Access3::Float64, "fmi3SetFloat64")?;
            refuse_extras::<M>(vrs)?;
            ok(inst.set_real(vrs, slice(values, nvr, "values[]")?))
        })
    }
}

/// # Safety
/// As for [`set_float64`].
pub unsafe fn set_int32<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Int32, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetInteger, |inst| ok(inst.set_integer(typed::<M>(vr, nvr, nValues, Access3::Int32, "fmi3SetInt32")?, slice(values, nvr, "values[]")?))) }
}

/// Any non-zero byte is true.
///
/// # Safety
/// As for [`set_float64`].
pub unsafe fn set_boolean<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Boolean, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetBoolean, |inst| {
            let vrs = typed::<M>(vr, nvr, nValues, Access3::Boolean, "fmi3SetBoolean")?;
            let values: Vec<bool> = slice(values, nvr, "values[]")?.iter().map(|&b| truth(b)).collect();
            ok(inst.set_boolean(vrs, &values))
        })
    }
}

/// Enumerations, as FMI 3.0 writes them.
///
/// # Safety
/// As for [`set_float64`].
pub unsafe fn set_int64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Int64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetInt64, |inst| ok(inst.set_int64(typed::<M>(vr, nvr, nValues, Access3::Int64, "fmi3SetInt64")?, slice(values, nvr, "values[]")?))) }
}

/// A getter of a type no model on the core has variables of (fmi3GetFloat32, …, String,
/// Binary): fmi3OK for no value references, else fmi3Error naming the variable and its type.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements.
pub unsafe fn get_absent<M: Model>(c: fmi3Instance, name: &'static str, vr: *const fmi3ValueReference, nvr: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetOtherType(name), |_| ok(check_types::<M>(slice(vr, nvr, "valueReferences[]")?, None, name))) }
}

/// The setter of such a type.
///
/// # Safety
/// As for [`get_absent`].
pub unsafe fn set_absent<M: Model>(c: fmi3Instance, name: &'static str, vr: *const fmi3ValueReference, nvr: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetOtherType(name), |_| ok(check_types::<M>(slice(vr, nvr, "valueReferences[]")?, None, name))) }
}

/// A function of a feature the core does not offer: fmi3Error with the reason, in every
/// state.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn not_offered<M: Model>(c: fmi3Instance, name: &'static str, why: &'static str) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::NotOffered(name), |_| Err(Failure::new(Status::Error, format!("not offered by this FMU: {why}")))) }
}

// ---- FMU state ---------------------------------------------------------------------------

// ---- co-simulation -----------------------------------------------------------------------

/// Steps always end at the communication point: `earlyReturn` and `eventHandlingNeeded` are
/// false, `terminateSimulation` too; `lastSuccessfulTime` is the step's end, or on
/// fmi3Discard the last time the instance reached.
///
/// # Safety
/// `c` must be NULL or a live instance; the four out-arguments NULL or writable.
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    tc: fmi3Float64,
    h: fmi3Float64,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let outs = [
        (eventHandlingNeeded as *const c_void, "eventHandlingNeeded"),
        (terminateSimulation as *const c_void, "terminateSimulation"),
        (earlyReturn as *const c_void, "earlyReturn"),
        (lastSuccessfulTime as *const c_void, "lastSuccessfulTime"),
    ];
    // SAFETY: the pointers are checked for NULL before they are written; writable per the
    // contract.
    let report = |inst: &Instance<M>| unsafe {
        *eventHandlingNeeded = 0;
        *terminateSimulation = 0;
        *earlyReturn = 0;
        *lastSuccessfulTime = inst.time_reached();
    };
    // SAFETY: forwarded contract.
    unsafe {
        call_fast::<M>(
            c,
            Function::DoStep,
            |inst| {
                out_pointers(&outs).ok()?;
                let status = inst.do_step_fast(tc, h)?;
                report(inst);
                Some(status)
            },
            |inst| {
                out_pointers(&outs)?;
                let result = inst.do_step(tc, h);
                report(inst);
                ok(result)
            },
        )
    }
}

// ---- model exchange ----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; the six out-arguments NULL or writable.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    if let Some(refused) = unsafe { no_event_mode_in_co_simulation::<M>(c, "fmi3UpdateDiscreteStates") } {
        return refused;
    }
    // SAFETY: forwarded contract; the pointers are checked for NULL before they are written.
    unsafe {
        call::<M>(c, Function::NewDiscreteStates, |inst| {
            out_pointers(&[
                (discreteStatesNeedUpdate as *const c_void, "discreteStatesNeedUpdate"),
                (terminateSimulation as *const c_void, "terminateSimulation"),
                (nominalsOfContinuousStatesChanged as *const c_void, "nominalsOfContinuousStatesChanged"),
                (valuesOfContinuousStatesChanged as *const c_void, "valuesOfContinuousStatesChanged"),
                (nextEventTimeDefined as *const c_void, "nextEventTimeDefined"),
                (nextEventTime as *const c_void, "nextEventTime"),
            ])?;
            let (e, status) = inst.new_discrete_states()?;
            *discreteStatesNeedUpdate = e.new_discrete_states_needed as fmi3Boolean;
            *terminateSimulation = e.terminate_simulation as fmi3Boolean;
            *nominalsOfContinuousStatesChanged = e.nominals_changed as fmi3Boolean;
            *valuesOfContinuousStatesChanged = e.values_changed as fmi3Boolean;
            *nextEventTimeDefined = e.next_event_time.is_some() as fmi3Boolean;
            *nextEventTime = e.next_event_time.unwrap_or(0.0);
            Ok(status)
        })
    }
}

/// Not offered (providesEvaluateDiscreteStates = false).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn evaluate_discrete_states<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        no_event_mode_in_co_simulation::<M>(c, "fmi3EvaluateDiscreteStates").unwrap_or_else(|| not_offered::<M>(c, "fmi3EvaluateDiscreteStates", NO_EVALUATE_DISCRETE_STATES))
    }
}

/// # Safety
/// `c` must be NULL or a live instance; the two flags NULL or writable.
pub unsafe fn completed_integrator_step<M: Model>(c: fmi3Instance, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::CompletedIntegratorStep, |_| {
            out_pointers(&[(enterEventMode as *const c_void, "enterEventMode"), (terminateSimulation as *const c_void, "terminateSimulation")])?;
            // nothing happens at a completed step (needsCompletedIntegratorStep = false)
            *enterEventMode = 0;
            *terminateSimulation = 0;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `n` NULL or writable.
pub unsafe fn get_number_of_event_indicators<M: Model>(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::GetNumberOfEventIndicators, |_| {
            out_pointers(&[(n as *const c_void, "nEventIndicators")])?;
            *n = M::NZ;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `n` NULL or writable.
pub unsafe fn get_number_of_continuous_states<M: Model>(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::GetNumberOfContinuousStates, |_| {
            out_pointers(&[(n as *const c_void, "nContinuousStates")])?;
            *n = M::NX;
            Ok(Status::Ok)
        })
    }
}

/// Export the 75 functions of FMI 3.0's `fmi3Functions.h` for a [`Model`] under their C
/// names, each a one-line forward to this module's generic function: `export_fmi3!(M)`.
/// Every function is exported whatever the model offers (importers resolve them all); an
/// interface the model does not offer is refused at instantiation. Invoke it once, in the
/// crate that builds the model's shared library, beside `export_fmi2!` if the FMU offers
/// both versions.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        type Fmi3Model = $model;
        $crate::export_fmi3_functions!();
    };
}

/// The 75 functions of [`export_fmi3!`], for the model it named.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_functions {
    () => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use $crate::fmi3 as abi;
            use $crate::shared;
            use $crate::fmi3::*;
            use $crate::libc::{c_char, size_t};
            type M = super::Fmi3Model;
            use $crate::state_machine::Interface;

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(c: fmi3Instance, on: fmi3Boolean, n: size_t, categories: *const fmi3String) -> fmi3Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                unsafe { abi::instantiate::<M>("fmi3InstantiateModelExchange", name, token, logging_on, (environment, log), Interface::ModelExchange, None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate: *const fmi3ValueReference,
                _n_required_intermediate: size_t,
                environment: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                _intermediate_update: Option<fmi3IntermediateUpdateCallback>,
            ) -> fmi3Instance {
                let refusal = truth(event_mode_used).then(|| "eventModeUsed = true is refused: this FMU has no event mode in co-simulation (hasEventMode = false)".to_string());
                unsafe { abi::instantiate::<M>("fmi3InstantiateCoSimulation", name, token, logging_on, (environment, log), Interface::CoSimulation, refusal) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                _clock_update: Option<fmi3ClockUpdateCallback>,
                _lock: Option<fmi3LockPreemptionCallback>,
                _unlock: Option<fmi3UnlockPreemptionCallback>,
            ) -> fmi3Instance {
                let refusal = Some("scheduled execution is not offered by this FMU (no ScheduledExecution element)".to_string());
                unsafe { abi::instantiate::<M>("fmi3InstantiateScheduledExecution", name, token, logging_on, (environment, log), Interface::CoSimulation, refusal) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { shared::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(c: fmi3Instance, tol_defined: fmi3Boolean, tol: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean, stop: fmi3Float64) -> fmi3Status {
                unsafe { abi::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                unsafe { abi::enter_event_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe { shared::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { shared::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Float64, nv: size_t) -> fmi3Status {
                unsafe { abi::get_float64::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Int32, nv: size_t) -> fmi3Status {
                unsafe { abi::get_int32::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Boolean, nv: size_t) -> fmi3Status {
                unsafe { abi::get_boolean::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Int64, nv: size_t) -> fmi3Status {
                unsafe { abi::get_int64::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Int64, nv: size_t) -> fmi3Status {
                unsafe { abi::set_int64::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Float64, nv: size_t) -> fmi3Status {
                unsafe { abi::set_float64::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Int32, nv: size_t) -> fmi3Status {
                unsafe { abi::set_int32::<M>(c, vr, nvr, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Boolean, nv: size_t) -> fmi3Status {
                unsafe { abi::set_boolean::<M>(c, vr, nvr, v, nv) }
            }
            $crate::export_fmi3_absent!(
                fmi3GetFloat32 fmi3SetFloat32 fmi3Float32,
                fmi3GetInt8 fmi3SetInt8 fmi3Int8,
                fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8,
                fmi3GetInt16 fmi3SetInt16 fmi3Int16,
                fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16,
                fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32,
                fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64,
                fmi3GetString fmi3SetString fmi3String
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _sizes: *mut size_t, _v: *mut fmi3Binary, _nv: size_t) -> fmi3Status {
                unsafe { abi::get_absent::<M>(c, "fmi3GetBinary", vr, nvr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _sizes: *const size_t, _v: *const fmi3Binary, _nv: size_t) -> fmi3Status {
                unsafe { abi::set_absent::<M>(c, "fmi3SetBinary", vr, nvr) }
            }
            $crate::export_fmi3_not_offered!(
                fmi3GetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Clock) "it has no clocks";
                fmi3SetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Clock) "it has no clocks";
                fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: size_t, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) "it has no clocks";
                fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) "it has no clocks";
                fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *mut fmi3Float64) "it has no clocks";
                fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) "it has no clocks";
                fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: size_t, intervals: *const fmi3Float64) "it has no clocks";
                fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) "it has no clocks";
                fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *const fmi3Float64) "it has no clocks";
                fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) "it has no clocks";
                fmi3ActivateModelPartition(clock: fmi3ValueReference, time: fmi3Float64) "scheduled execution (it has no clocks)";
                fmi3EnterConfigurationMode() "it has no structural parameters";
                fmi3ExitConfigurationMode() "it has no structural parameters";
                fmi3EnterStepMode() "co-simulation's event mode (hasEventMode = false): an instance is in Step Mode from fmi3ExitInitializationMode on";
                fmi3GetNumberOfVariableDependencies(dependent: fmi3ValueReference, n: *mut size_t) "per-element dependencies (providesPerElementDependencies = false)";
                fmi3GetVariableDependencies(dependent: fmi3ValueReference, e_dependent: *mut size_t, independents: *mut fmi3ValueReference, e_independents: *mut size_t, kinds: *mut fmi3DependencyKind, n: size_t) "per-element dependencies (providesPerElementDependencies = false)";
                fmi3GetDirectionalDerivative(unknowns: *const fmi3ValueReference, nu: size_t, knowns: *const fmi3ValueReference, nk: size_t, seed: *const fmi3Float64, ns: size_t, sensitivity: *mut fmi3Float64, nsens: size_t) "providesDirectionalDerivatives = false";
                fmi3GetAdjointDerivative(unknowns: *const fmi3ValueReference, nu: size_t, knowns: *const fmi3ValueReference, nk: size_t, seed: *const fmi3Float64, ns: size_t, sensitivity: *mut fmi3Float64, nsens: size_t) "providesAdjointDerivatives = false";
                fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, nvr: size_t, orders: *const fmi3Int32, values: *mut fmi3Float64, nv: size_t) "output derivatives (maxOutputDerivativeOrder = 0)"
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::get_fmu_state::<M>(c, s, "FMUState") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
                unsafe { shared::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(c: fmi3Instance, s: fmi3FMUState, size: *mut size_t) -> fmi3Status {
                unsafe { shared::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: size_t) -> fmi3Status {
                unsafe { shared::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(c: fmi3Instance, bytes: *const fmi3Byte, size: size_t, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::deserialize_fmu_state::<M>(c, bytes, size, s, "FMUState") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                tc: fmi3Float64,
                h: fmi3Float64,
                _no_set_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { abi::do_step::<M>(c, tc, h, event_handling_needed, terminate, early_return, last_successful_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                need_update: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { abi::update_discrete_states::<M>(c, need_update, terminate, nominals_changed, values_changed, next_defined, next) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                unsafe { abi::evaluate_discrete_states::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                unsafe { shared::enter_continuous_time_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(c: fmi3Instance, _no_set_prior: fmi3Boolean, enter_event_mode: *mut fmi3Boolean, terminate: *mut fmi3Boolean) -> fmi3Status {
                unsafe { abi::completed_integrator_step::<M>(c, enter_event_mode, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                unsafe { shared::set_time::<M>(c, time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(c: fmi3Instance, x: *const fmi3Float64, n: size_t) -> fmi3Status {
                unsafe { shared::set_continuous_states::<M>(c, x, n, "continuousStates[]") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, n: size_t) -> fmi3Status {
                unsafe { shared::get_derivatives::<M>(c, dx, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, n: size_t) -> fmi3Status {
                unsafe { shared::get_event_indicators::<M>(c, z, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: size_t) -> fmi3Status {
                unsafe { shared::get_continuous_states::<M>(c, x, n, "continuousStates[]") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: size_t) -> fmi3Status {
                unsafe { shared::get_nominals_of_continuous_states::<M>(c, x, n, "nominals[]") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
                unsafe { abi::get_number_of_event_indicators::<M>(c, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
                unsafe { abi::get_number_of_continuous_states::<M>(c, n) }
            }
        }
        pub use fmi3_exports::*;
    };
}

/// The getters and setters of [`export_fmi3!`] for types no model on the core has.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_absent {
    ($($get:ident $set:ident $ty:ty),*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut $ty, _nv: size_t) -> fmi3Status {
                unsafe { abi::get_absent::<M>(c, stringify!($get), vr, nvr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn $set(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const $ty, _nv: size_t) -> fmi3Status {
                unsafe { abi::set_absent::<M>(c, stringify!($set), vr, nvr) }
            }
        )*
    };
}

/// The functions of [`export_fmi3!`] for features the core does not offer.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_not_offered {
    ($($name:ident($($arg:ident: $ty:ty),*) $why:literal);*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
                $(let _ = $arg;)*
                unsafe { abi::not_offered::<M>(c, stringify!($name), $why) }
            }
        )*
    };
}
