//! The C ABI of FMI 2.0, co-simulation and model exchange: the only `unsafe` code of the
//! crate.
//!
//! Every export null-checks its pointers (and builds no slice when a count is 0), turns
//! them into slices and strings, runs the call inside `catch_unwind` so that no panic
//! crosses the boundary, and maps the result to an `fmi2Status`. All semantics live in the
//! safe `Instance`.

#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types)]

use super::model_description::{guid, guid_of_flavour, Flavour};
use crate::fmi::instance::{Failure, Instance, Snapshot, Status, StatusKind};
use crate::fmi::state_machine::{Function, Interface};
pub use fmu_common::c_api::{
    escape, fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment, fmi2EventInfo, fmi2FMUstate, fmi2Integer, fmi2Real,
    fmi2Status, fmi2String, fmi2ValueReference,
};
use fmu_common::c_api::{foreign_state, guarded, null_argument, ok, sink, slice, slice_mut, Logger};
use libc::{c_char, c_int, size_t};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub(crate) const INSTANCE_MAGIC: u64 = 0x5472_6b53_7461_7469; // "TrkStati"
pub(crate) const STATE_MAGIC: u64 = 0x5472_6b53_7461_7465; // "TrkState"

/// What fmi2Component (and fmi3Instance) points to.
pub(crate) struct Handle {
    pub(crate) magic: u64,
    pub(crate) instance: Instance,
}

pub(crate) type StateBox = fmu_common::c_api::StateBox<Snapshot>;

/// The instance behind a component pointer, or None for NULL. The magic number catches a
/// live pointer of the wrong kind (an FMU state passed as the component); it cannot make a
/// freed or foreign pointer safe: reading one is undefined behaviour, which FMI leaves to
/// the importer (a component is valid from fmi2Instantiate to fmi2FreeInstance).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
pub(crate) unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the contract above, c points to a live Handle.
    let h = unsafe { &mut *(c as *mut Handle) };
    (h.magic == INSTANCE_MAGIC).then_some(&mut h.instance)
}

/// Test-only (feature `panic-injection`): the entry point that panics on its next calls.
#[cfg(feature = "panic-injection")]
static PANIC_AT: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Make the named entry point (`"fmi2DoStep"`, …) panic from now on, or none.
#[cfg(feature = "panic-injection")]
pub fn inject_panic(at: Option<&str>) {
    *PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()) = at.map(str::to_owned);
}

#[cfg(feature = "panic-injection")]
pub(crate) fn maybe_panic_named(name: &str) {
    let hit = PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()).as_deref() == Some(name);
    if hit {
        panic!("injected panic in {name}");
    }
}

#[cfg(not(feature = "panic-injection"))]
pub(crate) fn maybe_panic_named(_: &str) {}

#[cfg(feature = "panic-injection")]
fn maybe_panic(inst: &Instance, f: Function) {
    maybe_panic_named(inst.fname(f));
}

#[cfg(not(feature = "panic-injection"))]
#[inline(always)]
fn maybe_panic(_: &Instance, _: Function) {}

/// Run `body` on the instance under the state machine, catching panics.
///
/// # Safety
/// As for [`instance`].
pub(crate) unsafe fn call(c: fmi2Component, f: Function, body: impl FnOnce(&mut Instance) -> Result<Status, Failure>) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call_fast(c, f, |_| None, body) }
}

/// As `call`, trying `fast` first: it returns None when the call needs the general path
/// (any check that fails, any work to do). Both run under the same panic guard.
///
/// # Safety
/// As for [`instance`].
#[inline]
pub(crate) unsafe fn call_fast(
    c: fmi2Component,
    f: Function,
    fast: impl FnOnce(&mut Instance) -> Option<Status>,
    body: impl FnOnce(&mut Instance) -> Result<Status, Failure>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Status::Error as fmi2Status;
    };
    guarded(
        inst,
        |inst| inst.fname(f),
        |inst| {
            maybe_panic(inst, f);
            match fast(inst) {
                Some(status) => Ok(status),
                None => inst.run(f, body),
            }
        },
        |inst, text| inst.poison(text),
    )
}

// ---- functions without an instance -------------------------------------------------------

/// # Safety
/// None: returns a static string.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// None: returns a static string.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` must be NULL or point to
/// an `fmi2CallbackFunctions` whose logger, if set, has the FMI signature.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        maybe_panic_named("fmi2Instantiate");
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, and points to the importer's struct per the contract.
        let f = unsafe { &*functions };
        let name = if instanceName.is_null() {
            None
        } else {
            // SAFETY: non-null NUL-terminated string per the contract.
            Some(unsafe { CStr::from_ptr(instanceName) }.to_string_lossy().into_owned())
        };
        let shown = name.clone().filter(|n| !n.is_empty()).unwrap_or_else(|| "TrackedStation".into());
        let make_sink = || f.logger.map(|callback| sink(Logger { callback, environment: f.componentEnvironment, name: CString::new(shown.clone()).unwrap_or_default() }));
        let refuse = |message: String| {
            if let Some(s) = make_sink() {
                s(Status::Error, "logStatusError", &format!("fmi2Instantiate: {message}"));
            }
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return refuse("the instance name is NULL or empty".into());
        };
        let interface = match fmuType {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            other => return refuse(format!("fmuType = {other} is refused: it must be fmi2ModelExchange (0) or fmi2CoSimulation (1)")),
        };
        if fmuGUID.is_null() {
            return refuse("fmuGUID is NULL".into());
        }
        // SAFETY: non-null NUL-terminated string per the contract.
        let given = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        if given != guid() && given != guid_of_flavour(Flavour::IntegerEnums) {
            return refuse(format!("fmuGUID {given} does not match this binary's {}", guid()));
        }
        let instance = Instance::new(name, loggingOn != 0, make_sink(), interface);
        Box::into_raw(Box::new(Handle { magic: INSTANCE_MAGIC, instance })) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` must be NULL or a live instance; it is invalid after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: forwarded contract.
    if unsafe { instance(c) }.is_none() {
        return;
    }
    // SAFETY: c is a live Handle made by Box::into_raw in fmi2Instantiate.
    let mut h = unsafe { Box::from_raw(c as *mut Handle) };
    h.magic = 0;
    // a panic while dropping is caught; the memory is released either way by the unwinding
    let _ = catch_unwind(AssertUnwindSafe(move || {
        maybe_panic_named("fmi2FreeInstance");
        drop(h);
    }));
}

// ---- life cycle --------------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `categories` must be NULL or hold
/// `nCategories` NULL or NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: size_t, categories: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetDebugLogging, |inst| {
            let raw = slice(categories, nCategories, "categories[]")?;
            let mut names = Vec::with_capacity(raw.len());
            for &p in raw {
                if p.is_null() {
                    return Err(null_argument("a category name"));
                }
                names.push(CStr::from_ptr(p).to_string_lossy().into_owned());
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            ok(inst.set_debug_logging(loggingOn != 0, &refs))
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetupExperiment, |inst| inst.setup_experiment((toleranceDefined != 0).then_some(tolerance), startTime, (stopTimeDefined != 0).then_some(stopTime))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::EnterInitializationMode, |inst| ok(inst.enter_initialization_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::ExitInitializationMode, |inst| inst.exit_initialization_mode()) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::Terminate, |inst| ok(inst.terminate())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::Reset, |inst| ok(inst.reset())) }
}

// ---- getters and setters -----------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` must be NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call_fast(
            c,
            Function::GetReal,
            |inst| match (slice(vr, nvr, "vr[]"), slice_mut(value, nvr, "value[]")) {
                (Ok(vrs), Ok(values)) => inst.get_real_fast(vrs, values),
                _ => None,
            },
            |inst| ok(inst.get_real(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?)),
        )
    }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetInteger, |inst| ok(inst.get_integer(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetBoolean, |inst| ok(inst.get_boolean(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetString, |_| {
            let vrs = slice(vr, nvr, "vr[]")?;
            slice_mut(value, nvr, "value[]")?;
            match vrs.first() {
                None => Ok(Status::Ok),
                Some(v) => Err(Failure::new(Status::Error, format!("value reference {v} is not a String: this FMU has no String variables"))),
            }
        })
    }
}

/// # Safety
/// As for fmi2GetReal, with `value` read.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetReal, |inst| ok(inst.set_real(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2SetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetInteger, |inst| ok(inst.set_integer(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2SetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetBoolean, |inst| ok(inst.set_boolean(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2SetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetString, |_| {
            let vrs = slice(vr, nvr, "vr[]")?;
            slice(value, nvr, "value[]")?;
            match vrs.first() {
                None => Ok(Status::Ok),
                Some(v) => Err(Failure::new(Status::Error, format!("value reference {v} is not a String: this FMU has no String variables"))),
            }
        })
    }
}

// ---- FMU state ---------------------------------------------------------------------------

/// # Safety
/// As for `fmu_common::c_api::state_box`.
pub(crate) unsafe fn state_box<'a>(s: fmi2FMUstate) -> Option<&'a mut StateBox> {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::c_api::state_box(s, STATE_MAGIC) }
}

/// # Safety
/// As for `fmu_common::c_api::store`.
pub(crate) unsafe fn store(target: *mut fmi2FMUstate, snapshot: Snapshot) -> Result<Status, Failure> {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::c_api::store(target, snapshot, STATE_MAGIC) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or writable, `*FMUstate` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetFMUstate, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("the FMU-state pointer"));
            }
            store(FMUstate, inst.snapshot())
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetFMUstate, |inst| {
            let b = state_box(FMUstate).ok_or_else(foreign_state)?;
            ok(inst.restore(&b.snapshot))
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or writable, `*FMUstate` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::FreeFMUstate, |_| fmu_common::c_api::free_state::<Snapshot>(FMUstate, STATE_MAGIC)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or ours; `size` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SerializedFMUstateSize, |_| {
            let b = state_box(FMUstate).ok_or_else(foreign_state)?;
            if size.is_null() {
                return Err(null_argument("size"));
            }
            *size = Instance::serialize(&b.snapshot).len();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or ours; `serializedState` NULL or
/// `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SerializeFMUstate, |_| {
            let b = state_box(FMUstate).ok_or_else(foreign_state)?;
            let bytes = Instance::serialize(&b.snapshot);
            if size != bytes.len() {
                return Err(Failure::new(Status::Error, format!("size = {size} bytes, but the serialized state takes {} (fmi2SerializedFMUstateSize)", bytes.len())));
            }
            let out = slice_mut(serializedState as *mut u8, size, "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `serializedState` NULL or `size` readable bytes;
/// `FMUstate` NULL or writable, `*FMUstate` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: size_t, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::DeSerializeFMUstate, |_| {
            if FMUstate.is_null() {
                return Err(null_argument("the FMU-state pointer"));
            }
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let snapshot = Instance::deserialize(bytes)?;
            store(FMUstate, snapshot)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: size_t,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: size_t,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetDirectionalDerivative, |_| Err(Failure::new(Status::Error, "not provided by this FMU (providesDirectionalDerivative = false)"))) }
}

// ---- co-simulation -----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; the arrays NULL or `nvr` elements long.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetRealInputDerivatives, |inst| inst.set_real_input_derivatives(slice(vr, nvr, "vr[]")?, slice(order, nvr, "order[]")?, slice(value, nvr, "value[]")?))
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetRealOutputDerivatives, |_| Err(Failure::new(Status::Error, "output derivatives are not provided (maxOutputDerivativeOrder = 0)"))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call_fast(
            c,
            Function::DoStep,
            |inst| inst.do_step_fast(currentCommunicationPoint, communicationStepSize),
            |inst| ok(inst.do_step(currentCommunicationPoint, communicationStepSize)),
        )
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract. (Allowed only in StepInProgress, which never occurs.)
    unsafe { call(c, Function::CancelStep, |_| Ok(Status::Ok)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            *value = inst.get_status(StatusKind::from_c(s))? as fmi2Status;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetRealStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            *value = inst.get_real_status(StatusKind::from_c(s))?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: c_int, _value: *mut fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetIntegerStatus, |inst| inst.get_integer_status(StatusKind::from_c(s)).map(|_| Status::Ok)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetBooleanStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            *value = inst.get_boolean_status(StatusKind::from_c(s))? as fmi2Boolean;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: c_int, _value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetStringStatus, |inst| inst.get_string_status(StatusKind::from_c(s)).map(|()| Status::Ok)) }
}

// ---- model exchange ----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::EnterEventMode, |inst| ok(inst.enter_event_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance; `eventInfo` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::NewDiscreteStates, |inst| {
            if eventInfo.is_null() {
                return Err(null_argument("eventInfo"));
            }
            let (e, status) = inst.new_discrete_states()?;
            *eventInfo = fmi2EventInfo {
                newDiscreteStatesNeeded: e.new_discrete_states_needed as fmi2Boolean,
                terminateSimulation: e.terminate_simulation as fmi2Boolean,
                nominalsOfContinuousStatesChanged: e.nominals_changed as fmi2Boolean,
                valuesOfContinuousStatesChanged: e.values_changed as fmi2Boolean,
                nextEventTimeDefined: e.next_event_time.is_some() as fmi2Boolean,
                nextEventTime: e.next_event_time.unwrap_or(0.0),
            };
            Ok(status)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::EnterContinuousTimeMode, |inst| ok(inst.enter_continuous_time_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance; the two flags NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::CompletedIntegratorStep, |_| {
            if enterEventMode.is_null() || terminateSimulation.is_null() {
                return Err(null_argument("enterEventMode or terminateSimulation"));
            }
            // nothing happens at a completed step (completedIntegratorStepNotNeeded)
            *enterEventMode = 0;
            *terminateSimulation = 0;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetTime, |inst| ok(inst.set_time(time))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetContinuousStates, |inst| ok(inst.set_continuous_states(slice(x, nx, "x[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `derivatives` NULL or `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetDerivatives, |inst| ok(inst.get_derivatives(slice_mut(derivatives, nx, "derivatives[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `eventIndicators` NULL or `ni` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetEventIndicators, |inst| ok(inst.get_event_indicators(slice_mut(eventIndicators, ni, "eventIndicators[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetContinuousStates, |inst| ok(inst.get_continuous_states(slice_mut(x, nx, "x[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x_nominal` NULL or `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetNominalsOfContinuousStates, |inst| ok(inst.get_nominals(slice_mut(x_nominal, nx, "x_nominal[]")?))) }
}
