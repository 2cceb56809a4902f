//! TrackedHull's C ABI (FMI 2.0 co-simulation), the library packaged as
//! `binaries/<platform>/TrackedHull.{so,dll}`: the only `unsafe` code of the hull.
//! Every export null-checks its pointers, builds slices and strings, and runs the safe
//! `Instance` method under `fmu_common::c_api::guarded`, so that no panic crosses the
//! boundary. Handles carry a magic number that catches a live pointer of the wrong kind
//! (an FMU state passed as the component); a freed pointer cannot be recognised.

#![deny(unsafe_op_in_unsafe_fn)]
#![allow(non_snake_case)]

pub use fmu_common::c_api::{fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference};
use fmu_common::c_api::{foreign_state, guarded, null_argument, ok, sink, slice, slice_mut, Logger};
use fmu_common::state_machine::Function;
use fmu_common::status::{Failure, Status, StatusKind};
use libc::{c_char, c_int, size_t};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use tracked_hull::instance::{Instance, Snapshot};
use tracked_hull::model_description::guid;

const INSTANCE_MAGIC: u64 = 0x5472_6b48_756c_6c49; // "TrkHullI"
const STATE_MAGIC: u64 = 0x5472_6b48_756c_6c53; // "TrkHullS"

struct Handle {
    magic: u64,
    instance: Instance,
}

/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the contract, c points to a live Handle.
    let h = unsafe { &mut *(c as *mut Handle) };
    (h.magic == INSTANCE_MAGIC).then_some(&mut h.instance)
}

/// # Safety
/// As for [`instance`].
unsafe fn call(c: fmi2Component, f: Function, body: impl FnOnce(&mut Instance) -> Result<Status, Failure>) -> fmi2Status {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Status::Error as fmi2Status;
    };
    guarded(inst, |_| f.c_name(), |inst| inst.run(f, body), |inst, text| inst.poison(text))
}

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
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, the importer's struct per the contract.
        let f = unsafe { &*functions };
        // SAFETY: NULL or NUL-terminated per the contract.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) }.to_string_lossy().into_owned());
        let shown = name.clone().filter(|n| !n.is_empty()).unwrap_or_else(|| "TrackedHull".into());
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
        if fmuType != 1 {
            return refuse(format!("fmuType = {fmuType} is refused: TrackedHull is a co-simulation FMU (fmi2CoSimulation = 1)"));
        }
        if fmuGUID.is_null() {
            return refuse("fmuGUID is NULL".into());
        }
        // SAFETY: non-null NUL-terminated string per the contract.
        let given = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        if given != guid() {
            return refuse(format!("fmuGUID {given} does not match this binary's {}", guid()));
        }
        let instance = Instance::new(name, loggingOn != 0, make_sink());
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
    let _ = catch_unwind(AssertUnwindSafe(move || drop(h)));
}

/// # Safety
/// `c` must be NULL or a live instance; `categories` NULL or `nCategories` NULL or
/// NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: size_t, categories: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetDebugLogging, |inst| {
            let mut names = Vec::with_capacity(nCategories);
            for &p in slice(categories, nCategories, "categories[]")? {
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
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetupExperiment, |inst| ok(inst.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime)))) }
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
    unsafe { call(c, Function::ExitInitializationMode, |inst| ok(inst.exit_initialization_mode())) }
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

/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or `nvr` elements long.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetReal, |inst| ok(inst.get_real(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?))) }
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
    unsafe {
        call(c, Function::GetBoolean, |inst| {
            slice_mut(value, nvr, "value[]")?;
            ok(inst.no_such_type("fmi2GetBoolean", slice(vr, nvr, "vr[]")?))
        })
    }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetString, |inst| {
            slice_mut(value, nvr, "value[]")?;
            ok(inst.no_such_type("fmi2GetString", slice(vr, nvr, "vr[]")?))
        })
    }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetReal, |inst| ok(inst.set_real(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetInteger, |inst| ok(inst.set_integer(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetBoolean, |inst| {
            slice(value, nvr, "value[]")?;
            ok(inst.no_such_type("fmi2SetBoolean", slice(vr, nvr, "vr[]")?))
        })
    }
}

/// # Safety
/// As for fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetString, |inst| {
            slice(value, nvr, "value[]")?;
            ok(inst.no_such_type("fmi2SetString", slice(vr, nvr, "vr[]")?))
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUstate` NULL or writable, `*FMUstate` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetFMUstate, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            fmu_common::c_api::store(FMUstate, inst.snapshot(), STATE_MAGIC)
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
            let b = fmu_common::c_api::state_box::<Snapshot>(FMUstate, STATE_MAGIC).ok_or_else(foreign_state)?;
            inst.restore(&b.snapshot);
            Ok(Status::Ok)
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
            fmu_common::c_api::state_box::<Snapshot>(FMUstate, STATE_MAGIC).ok_or_else(foreign_state)?;
            if size.is_null() {
                return Err(null_argument("size"));
            }
            *size = tracked_hull::serialize::SIZE;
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
            let b = fmu_common::c_api::state_box::<Snapshot>(FMUstate, STATE_MAGIC).ok_or_else(foreign_state)?;
            let bytes = tracked_hull::serialize::serialize(&b.snapshot);
            if size != bytes.len() {
                return Err(Failure::new(Status::Error, format!("size = {size} bytes, but the serialized state takes {} (fmi2SerializedFMUstateSize)", bytes.len())));
            }
            slice_mut(serializedState as *mut u8, size, "serializedState")?.copy_from_slice(&bytes);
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
                return Err(null_argument("FMUstate"));
            }
            let snapshot = tracked_hull::serialize::deserialize(slice(serializedState as *const u8, size, "serializedState")?).map_err(|m| Failure::new(Status::Error, m))?;
            fmu_common::c_api::store(FMUstate, snapshot, STATE_MAGIC)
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

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetRealInputDerivatives, |_| Err(Failure::new(Status::Error, "input derivatives are not used (canInterpolateInputs = false)"))) }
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
    unsafe { call(c, Function::DoStep, |inst| ok(inst.do_step(currentCommunicationPoint, communicationStepSize))) }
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
unsafe fn status_into<T>(c: fmi2Component, f: Function, value: *mut T, get: impl FnOnce(&Instance) -> Result<T, Failure>) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, f, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            *value = get(inst)?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into(c, Function::GetStatus, value, |inst| inst.get_status(StatusKind::from_c(s)).map(|v| v as fmi2Status)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into(c, Function::GetRealStatus, value, |inst| inst.get_real_status(StatusKind::from_c(s))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into(c, Function::GetBooleanStatus, value, |inst| inst.get_boolean_status(StatusKind::from_c(s)).map(|b| b as fmi2Boolean)) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: c_int, _value: *mut fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetIntegerStatus, |_| fmu_common::status::step_status::none(StatusKind::from_c(s))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: c_int, _value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetStringStatus, |_| fmu_common::status::step_status::none(StatusKind::from_c(s))) }
}
