//! The C ABI of FMI 3.0, co-simulation and model exchange: every function of
//! `fmi3Functions.h`, each a thin conversion onto the common `Instance`. The instance
//! pointer, the panic guard and the state machine are the core's (`fmu_common::handle`),
//! as for FMI 2.0, so both ABIs behave alike under misuse.
//!
//! Offered: co-simulation with variable communication steps, model exchange, FMU state
//! get/set/serialize. Not offered (each such function returns fmi3Error with a message):
//! co-simulation's event mode (`hasEventMode = false`: the station has no events an importer
//! must handle; its contact and stops switch inside a step), intermediate update and early
//! return (a step always ends at its communication point, so `intermediateUpdate` is never
//! called), scheduled execution, clocks, structural parameters (configuration modes),
//! directional and adjoint derivatives, output derivatives, per-element dependencies.

#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types)]

use super::{check_scalars, check_types, get_float64, refuse_extras, Type3};
use crate::fmi::fmi2::model_description::guid;
use crate::fmi::instance::{Failure, Instance, Snapshot, Status};
use crate::fmi::state_machine::{Function, Interface, Standard, State};
use crate::physics::continuous::{NX, NZ};
use fmu_common::c_api::{foreign_state, null_argument, ok, slice, slice_mut, StateBox};
use fmu_common::component::Component;
use fmu_common::handle;
use libc::{c_char, c_void, size_t};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmu_common::fmi3::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Char, fmi3Clock, fmi3ClockUpdateCallback, fmi3DependencyKind, fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance,
    fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback, fmi3IntervalQualifier, fmi3LockPreemptionCallback, fmi3LogMessageCallback,
    fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64, fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
};
use fmu_common::fmi3::{out_pointers, sink3, text, truth, Logger3};

/// Run `body` on the instance under the state machine, catching panics.
///
/// # Safety
/// `c` must be NULL or a live instance.
unsafe fn call(c: fmi3Instance, f: Function, body: impl FnOnce(&mut Instance) -> Result<Status, Failure>) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { handle::call::<Instance>(c, f, body) }
}

/// As `call`, trying `fast` first (`fmu_common::handle::call_fast`).
///
/// # Safety
/// `c` must be NULL or a live instance.
#[inline]
unsafe fn call_fast(c: fmi3Instance, f: Function, fast: impl FnOnce(&mut Instance) -> Option<Status>, body: impl FnOnce(&mut Instance) -> Result<Status, Failure>) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { handle::call_fast::<Instance>(c, f, fast, body) }
}

/// # Safety
/// As for `fmu_common::c_api::state_box`.
unsafe fn state_box<'a>(s: fmi3FMUState) -> Option<&'a mut StateBox<Snapshot>> {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::c_api::state_box(s, Instance::STATE_MAGIC) }
}

/// # Safety
/// As for `fmu_common::c_api::store`.
unsafe fn store(target: *mut fmi3FMUState, snapshot: Snapshot) -> Result<Status, Failure> {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::c_api::store(target, snapshot, Instance::STATE_MAGIC) }
}

/// The checks both instantiation functions share; the instance, or NULL after a message.
///
/// # Safety
/// The strings must be NULL or NUL-terminated; `logMessage`, if set, has the FMI signature.
unsafe fn instantiate(
    call_name: &str,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3Boolean,
    (instanceEnvironment, logMessage): (fmi3InstanceEnvironment, Option<fmi3LogMessageCallback>),
    interface: Interface,
    refusal: Option<String>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        Instance::entered(call_name);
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
        // SAFETY: forwarded contract.
        let Some(name) = unsafe { text(instanceName) }.filter(|n| !n.trim().is_empty()) else {
            return refuse("the instance name is NULL or empty".into());
        };
        // SAFETY: forwarded contract.
        let Some(token) = (unsafe { text(instantiationToken) }) else {
            return refuse("instantiationToken is NULL".into());
        };
        if token != guid() {
            return refuse(format!("instantiationToken {token} does not match this binary's {}", guid()));
        }
        let instance = Instance::new(name, truth(loggingOn), make_sink(), interface).for_standard(Standard::Fmi3);
        handle::into_pointer(instance) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

// ---- inquire version, logging, instances -------------------------------------------------

/// # Safety
/// None: returns a static string.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// `c` must be NULL or a live instance; `categories` NULL or `nCategories` strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(c: fmi3Instance, loggingOn: fmi3Boolean, nCategories: size_t, categories: *const fmi3String) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetDebugLogging, |inst| {
            let raw = slice(categories, nCategories, "categories[]")?;
            let mut names = Vec::with_capacity(raw.len());
            for &p in raw {
                names.push(text(p).ok_or_else(|| null_argument("a category name"))?);
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            ok(inst.set_debug_logging(truth(loggingOn), &refs))
        })
    }
}

/// # Safety
/// The strings must be NULL or NUL-terminated; `logMessage`, if set, has the FMI signature.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    // SAFETY: forwarded contract.
    unsafe { instantiate("fmi3InstantiateModelExchange", instanceName, instantiationToken, loggingOn, (instanceEnvironment, logMessage), Interface::ModelExchange, None) }
}

/// # Safety
/// As for fmi3InstantiateModelExchange; `requiredIntermediateVariables` is not read.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: size_t,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let refusal = truth(eventModeUsed).then(|| "eventModeUsed = true is refused: this FMU has no event mode in co-simulation (hasEventMode = false)".to_string());
    // SAFETY: forwarded contract.
    unsafe { instantiate("fmi3InstantiateCoSimulation", instanceName, instantiationToken, loggingOn, (instanceEnvironment, logMessage), Interface::CoSimulation, refusal) }
}

/// # Safety
/// As for fmi3InstantiateModelExchange.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _clockUpdate: Option<fmi3ClockUpdateCallback>,
    _lockPreemption: Option<fmi3LockPreemptionCallback>,
    _unlockPreemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    let refusal = Some("scheduled execution is not offered by this FMU (no ScheduledExecution element)".to_string());
    // SAFETY: forwarded contract.
    unsafe { instantiate("fmi3InstantiateScheduledExecution", instanceName, instantiationToken, loggingOn, (instanceEnvironment, logMessage), Interface::CoSimulation, refusal) }
}

/// # Safety
/// `c` must be NULL or a live instance; it is invalid after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // SAFETY: forwarded contract.
    unsafe { handle::free::<Instance>(c, "fmi3FreeInstance") }
}

// ---- life cycle --------------------------------------------------------------------------

/// fmi2SetupExperiment and fmi2EnterInitializationMode in one call.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    let setup = unsafe {
        call(c, Function::SetupExperiment, |inst| inst.setup_experiment(truth(toleranceDefined).then_some(tolerance), startTime, truth(stopTimeDefined).then_some(stopTime)))
    };
    if setup > Status::Warning as fmi3Status {
        return setup;
    }
    // SAFETY: forwarded contract.
    let enter = unsafe { call(c, Function::EnterInitializationMode, |inst| ok(inst.enter_initialization_mode())) };
    setup.max(enter)
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::ExitInitializationMode, |inst| inst.exit_initialization_mode()) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { no_event_mode_in_co_simulation(c, "fmi3EnterEventMode").unwrap_or_else(|| call(c, Function::EnterEventMode, |inst| ok(inst.enter_event_mode()))) }
}

/// FMI 3.0's event-mode functions are common to both interfaces; a co-simulation instance
/// here has no event mode (hasEventMode = false): they are refused as not offered, where the
/// state machine would call them a model-exchange function. None for any other instance.
///
/// # Safety
/// `c` must be NULL or a live instance.
unsafe fn no_event_mode_in_co_simulation(c: fmi3Instance, name: &'static str) -> Option<fmi3Status> {
    // SAFETY: forwarded contract.
    let inst = unsafe { handle::instance::<Instance>(c) }?;
    (inst.interface() == Interface::CoSimulation)
        .then(|| unsafe { not_offered(c, name, "co-simulation's event mode (hasEventMode = false): the station handles its contact and stops inside each step") })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::Terminate, |inst| ok(inst.terminate())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::Reset, |inst| ok(inst.reset())) }
}

// ---- getters and setters -----------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements; `values` NULL or
/// `nValues` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Float64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call_fast(
            c,
            Function::GetReal,
            |inst| match (nvr == nValues, slice(vr, nvr, "valueReferences[]"), slice_mut(values, nvr, "values[]")) {
                (true, Ok(vrs), Ok(values)) => inst.get_real_fast(vrs, values),
                _ => None,
            },
            |inst| {
                check_scalars(nvr, nValues)?;
                let vrs = slice(vr, nvr, "valueReferences[]")?;
                check_types(vrs, Some(Type3::Float64), "fmi3GetFloat64")?;
                ok(get_float64(inst, vrs, slice_mut(values, nvr, "values[]")?))
            },
        )
    }
}

/// # Safety
/// As for fmi3GetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Int32, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetInteger, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Int32), "fmi3GetInt32")?;
            ok(inst.get_integer(vrs, slice_mut(values, nvr, "values[]")?))
        })
    }
}

/// Enumerations, as Int64.
///
/// # Safety
/// As for fmi3GetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Int64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetInt64, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Enumeration), "fmi3GetInt64")?;
            let values = slice_mut(values, nvr, "values[]")?;
            for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
                let mut v = [0i32];
                inst.get_integer(&[vr], &mut v)?;
                *value = i64::from(v[0]);
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// As for fmi3GetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Boolean, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetBoolean, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Boolean), "fmi3GetBoolean")?;
            let values = slice_mut(values, nvr, "values[]")?;
            ok(inst.get_boolean(vrs, values))
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements; `values` NULL or
/// `nValues` readable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Float64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetReal, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Float64), "fmi3SetFloat64")?;
            refuse_extras(vrs)?;
            ok(inst.set_real(vrs, slice(values, nvr, "values[]")?))
        })
    }
}

/// # Safety
/// As for fmi3SetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Int32, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetInteger, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Int32), "fmi3SetInt32")?;
            ok(inst.set_integer(vrs, slice(values, nvr, "values[]")?))
        })
    }
}

/// Enumerations, as Int64: a value outside Int32 is refused by name (no item has one).
///
/// # Safety
/// As for fmi3SetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Int64, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetInt64, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Enumeration), "fmi3SetInt64")?;
            let values = slice(values, nvr, "values[]")?;
            // all checked before any is stored, as fmi2SetInteger does
            let mut narrow = Vec::with_capacity(values.len());
            for (&vr, &x) in vrs.iter().zip(values) {
                let name = crate::fmi::variables::by_vr(vr).map_or("?", |v| v.name);
                narrow.push(i32::try_from(x).map_err(|_| Failure::new(Status::Error, format!("{name} = {x} is refused: it is not one of the enumeration's items")))?);
            }
            ok(inst.set_integer(vrs, &narrow))
        })
    }
}

/// # Safety
/// As for fmi3SetFloat64.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Boolean, nValues: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SetBoolean, |inst| {
            check_scalars(nvr, nValues)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            check_types(vrs, Some(Type3::Boolean), "fmi3SetBoolean")?;
            let values: Vec<bool> = slice(values, nvr, "values[]")?.iter().map(|&b| b != 0).collect();
            ok(inst.set_boolean(vrs, &values))
        })
    }
}

/// The getters and setters of types this FMU has no variables of: fmi3OK for no value
/// references, else fmi3Error naming the variable and its type.
macro_rules! absent_type {
    ($get:ident, $set:ident, $ty:ty, $getname:literal, $setname:literal) => {
        /// # Safety
        /// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $get(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _values: *mut $ty, _nValues: size_t) -> fmi3Status {
            // SAFETY: forwarded contract.
            unsafe { call(c, Function::GetOtherType($getname), |_| ok(check_types(slice(vr, nvr, "valueReferences[]")?, None, $getname))) }
        }

        /// # Safety
        /// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $set(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _values: *const $ty, _nValues: size_t) -> fmi3Status {
            // SAFETY: forwarded contract.
            unsafe { call(c, Function::SetOtherType($setname), |_| ok(check_types(slice(vr, nvr, "valueReferences[]")?, None, $setname))) }
        }
    };
}

absent_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "fmi3GetFloat32", "fmi3SetFloat32");
absent_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "fmi3GetInt8", "fmi3SetInt8");
absent_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "fmi3GetUInt8", "fmi3SetUInt8");
absent_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "fmi3GetInt16", "fmi3SetInt16");
absent_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "fmi3GetUInt16", "fmi3SetUInt16");
absent_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "fmi3GetUInt32", "fmi3SetUInt32");
absent_type!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "fmi3GetUInt64", "fmi3SetUInt64");
absent_type!(fmi3GetString, fmi3SetString, fmi3String, "fmi3GetString", "fmi3SetString");

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    _valueSizes: *mut size_t,
    _values: *mut fmi3Binary,
    _nValues: size_t,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetOtherType("fmi3GetBinary"), |_| ok(check_types(slice(vr, nvr, "valueReferences[]")?, None, "fmi3GetBinary"))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    _valueSizes: *const size_t,
    _values: *const fmi3Binary,
    _nValues: size_t,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetOtherType("fmi3SetBinary"), |_| ok(check_types(slice(vr, nvr, "valueReferences[]")?, None, "fmi3SetBinary"))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
unsafe fn not_offered(c: fmi3Instance, name: &'static str, why: &'static str) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::NotOffered(name), |_| Err(Failure::new(Status::Error, format!("not offered by this FMU: {why}")))) }
}

/// The functions of features this FMU does not offer: fmi3Error with the reason.
macro_rules! not_offered {
    ($name:ident($($arg:ident: $ty:ty),*), $why:literal) => {
        /// # Safety
        /// `c` must be NULL or a live instance; the other arguments are not read.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded contract.
            unsafe { not_offered(c, stringify!($name), $why) }
        }
    };
}

not_offered!(fmi3GetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Clock), "it has no clocks");
not_offered!(fmi3SetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Clock), "it has no clocks");
not_offered!(fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: size_t, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier), "it has no clocks");
not_offered!(fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier), "it has no clocks");
not_offered!(fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *mut fmi3Float64), "it has no clocks");
not_offered!(fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64), "it has no clocks");
not_offered!(fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: size_t, intervals: *const fmi3Float64), "it has no clocks");
not_offered!(fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64), "it has no clocks");
not_offered!(fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *const fmi3Float64), "it has no clocks");
not_offered!(fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64), "it has no clocks");
not_offered!(fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64), "scheduled execution (it has no clocks)");
not_offered!(fmi3EnterConfigurationMode(), "it has no structural parameters");
not_offered!(fmi3ExitConfigurationMode(), "it has no structural parameters");
not_offered!(fmi3EnterStepMode(), "co-simulation's event mode (hasEventMode = false): an instance is in Step Mode from fmi3ExitInitializationMode on");
not_offered!(fmi3GetNumberOfVariableDependencies(dependent: fmi3ValueReference, nDependencies: *mut size_t), "per-element dependencies (providesPerElementDependencies = false); ModelStructure lists the dependencies");
not_offered!(
    fmi3GetVariableDependencies(dependent: fmi3ValueReference, elementIndicesOfDependent: *mut size_t, independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut size_t, dependencyKinds: *mut fmi3DependencyKind, nDependencies: size_t),
    "per-element dependencies (providesPerElementDependencies = false); ModelStructure lists the dependencies"
);
not_offered!(
    fmi3GetDirectionalDerivative(unknowns: *const fmi3ValueReference, nUnknowns: size_t, knowns: *const fmi3ValueReference, nKnowns: size_t, seed: *const fmi3Float64, nSeed: size_t, sensitivity: *mut fmi3Float64, nSensitivity: size_t),
    "providesDirectionalDerivatives = false"
);
not_offered!(
    fmi3GetAdjointDerivative(unknowns: *const fmi3ValueReference, nUnknowns: size_t, knowns: *const fmi3ValueReference, nKnowns: size_t, seed: *const fmi3Float64, nSeed: size_t, sensitivity: *mut fmi3Float64, nSensitivity: size_t),
    "providesAdjointDerivatives = false"
);
not_offered!(
    fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, nvr: size_t, orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: size_t),
    "output derivatives (maxOutputDerivativeOrder = 0)"
);

// ---- FMU state ---------------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` NULL or writable, `*FMUState` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::fmi2::get_fmu_state::<Instance>(c, FMUState) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::fmi2::set_fmu_state::<Instance>(c, FMUState) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` NULL or writable, `*FMUState` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::fmi2::free_fmu_state::<Instance>(c, FMUState) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` NULL or ours; `size` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(c: fmi3Instance, FMUState: fmi3FMUState, size: *mut size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_common::fmi2::serialized_fmu_state_size::<Instance>(c, FMUState, size) }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` NULL or ours; `serializedState` NULL or
/// `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(c: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::SerializeFMUstate, |_| {
            let b = state_box(FMUState).ok_or_else(foreign_state)?;
            let bytes = Instance::serialize(&b.snapshot);
            if size != bytes.len() {
                return Err(Failure::new(Status::Error, format!("size = {size} bytes, but the serialized state takes {} (fmi3SerializedFMUStateSize)", bytes.len())));
            }
            slice_mut(serializedState, size, "serializedState")?.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `serializedState` NULL or `size` readable bytes;
/// `FMUState` NULL or writable, `*FMUState` NULL or ours.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(c: fmi3Instance, serializedState: *const fmi3Byte, size: size_t, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::DeSerializeFMUstate, |_| {
            if FMUState.is_null() {
                return Err(null_argument("FMUState"));
            }
            let snapshot: Snapshot = Instance::deserialize(slice(serializedState, size, "serializedState")?)?;
            store(FMUState, snapshot)
        })
    }
}

// ---- co-simulation -----------------------------------------------------------------------

/// Steps always end at the communication point: `earlyReturn` and `eventHandlingNeeded` are
/// false, `terminateSimulation` too; `lastSuccessfulTime` is the step's end, or on
/// fmi3Discard the last time the instance reached.
///
/// # Safety
/// `c` must be NULL or a live instance; the four out-arguments NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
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
    let report = |inst: &Instance| unsafe {
        *eventHandlingNeeded = 0;
        *terminateSimulation = 0;
        *earlyReturn = 0;
        *lastSuccessfulTime = if inst.state() == State::StepFailed { inst.core.last_successful_time } else { inst.now() };
    };
    // SAFETY: forwarded contract.
    unsafe {
        call_fast(
            c,
            Function::DoStep,
            |inst| {
                out_pointers(&outs).ok()?;
                let status = inst.do_step_fast(currentCommunicationPoint, communicationStepSize)?;
                report(inst);
                Some(status)
            },
            |inst| {
                out_pointers(&outs)?;
                let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
                report(inst);
                ok(result)
            },
        )
    }
}

// ---- model exchange ----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; the six out-arguments NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    if let Some(refused) = unsafe { no_event_mode_in_co_simulation(c, "fmi3UpdateDiscreteStates") } {
        return refused;
    }
    unsafe {
        call(c, Function::NewDiscreteStates, |inst| {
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

/// Not offered (providesEvaluateDiscreteStates = false): the station has no discrete
/// states that inputs change between events.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        no_event_mode_in_co_simulation(c, "fmi3EvaluateDiscreteStates").unwrap_or_else(|| {
            not_offered(
                c,
                "fmi3EvaluateDiscreteStates",
                "the evaluation of discrete states (providesEvaluateDiscreteStates = false): the station has no discrete states that inputs change between events",
            )
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::EnterContinuousTimeMode, |inst| ok(inst.enter_continuous_time_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance; the two flags NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::CompletedIntegratorStep, |_| {
            out_pointers(&[(enterEventMode as *const c_void, "enterEventMode"), (terminateSimulation as *const c_void, "terminateSimulation")])?;
            // nothing happens at a completed step (needsCompletedIntegratorStep = false)
            *enterEventMode = 0;
            *terminateSimulation = 0;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetTime, |inst| ok(inst.set_time(time))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(c: fmi3Instance, x: *const fmi3Float64, n: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::SetContinuousStates, |inst| ok(inst.set_continuous_states(slice(x, n, "continuousStates[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `dx` NULL or `n` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, n: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetDerivatives, |inst| ok(inst.get_derivatives(slice_mut(dx, n, "derivatives[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `z` NULL or `n` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, n: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetEventIndicators, |inst| ok(inst.get_event_indicators(slice_mut(z, n, "eventIndicators[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `n` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetContinuousStates, |inst| ok(inst.get_continuous_states(slice_mut(x, n, "continuousStates[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `nominals` NULL or `n` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: fmi3Instance, nominals: *mut fmi3Float64, n: size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, Function::GetNominalsOfContinuousStates, |inst| ok(inst.get_nominals(slice_mut(nominals, n, "nominals[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `n` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetNumberOfEventIndicators, |_| {
            out_pointers(&[(n as *const c_void, "nEventIndicators")])?;
            *n = NZ;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `n` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut size_t) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, Function::GetNumberOfContinuousStates, |_| {
            out_pointers(&[(n as *const c_void, "nContinuousStates")])?;
            *n = NX;
            Ok(Status::Ok)
        })
    }
}
