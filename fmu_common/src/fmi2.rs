//! The C ABI of FMI 2.0, co-simulation and model exchange, for any [`Model`]: one
//! generic function per FMI function, and [`export_fmi2!`](crate::export_fmi2) to export
//! them under their C names from the model's library.
//!
//! Every function null-checks its pointers (and builds no slice when a count is 0), turns
//! them into slices and strings, runs the call under the state machine inside the panic
//! guard, and maps the result to an `fmi2Status`. All semantics live in the safe
//! generic [`Instance`] of the model.

#![allow(unsafe_code)]
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::c_api::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference, null_argument, ok, sink, slice, slice_mut,
    Logger,
};
use crate::handle::{call, call_fast};
use crate::instance::Instance;
use crate::model::Model;
use crate::state_machine::{Function, Interface, Standard};
use crate::status::{Failure, Status, StatusKind};
use libc::{c_char, c_int, size_t};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` must be NULL or point to
/// an `fmi2CallbackFunctions` whose logger, if set, has the FMI signature.
pub unsafe fn instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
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
        let shown = name.clone().filter(|n| !n.is_empty()).unwrap_or_else(|| M::NAME.into());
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
        let offered = M::interfaces();
        let interface = match fmuType {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            _ => Interface::CoSimulation,
        };
        if !(0..=1).contains(&fmuType) || !offered.contains(&interface) {
            let rule = match offered {
                [Interface::CoSimulation] => format!("{} is a co-simulation FMU (fmi2CoSimulation = 1)", M::NAME),
                [Interface::ModelExchange] => format!("{} is a model-exchange FMU (fmi2ModelExchange = 0)", M::NAME),
                _ => "it must be fmi2ModelExchange (0) or fmi2CoSimulation (1)".into(),
            };
            return refuse(format!("fmuType = {fmuType} is refused: {rule}"));
        }
        if fmuGUID.is_null() {
            return refuse("fmuGUID is NULL".into());
        }
        // SAFETY: non-null NUL-terminated string per the contract.
        let given = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        if !M::accepts(&given) {
            return refuse(format!("fmuGUID {given} does not match this binary's {}", M::guid()));
        }
        // SAFETY: NULL or NUL-terminated per the contract.
        let location = (!fmuResourceLocation.is_null()).then(|| unsafe { CStr::from_ptr(fmuResourceLocation) }.to_string_lossy().into_owned());
        let folder = location.as_deref().and_then(crate::shared::folder_of_uri);
        let instance = Instance::<M>::new(name, loggingOn != 0, make_sink(), interface, Standard::Fmi2).with_resources(folder);
        crate::handle::into_pointer(instance) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` must be NULL or a live instance; `categories` NULL or `n` NULL or NUL-terminated
/// strings.
pub unsafe fn set_debug_logging<M: Model>(c: fmi2Component, loggingOn: fmi2Boolean, n: size_t, categories: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetDebugLogging, |inst| {
            let mut names = Vec::with_capacity(n);
            for &p in slice(categories, n, "categories[]")? {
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
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stopDefined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetupExperiment, |inst| inst.setup_experiment((toleranceDefined != 0).then_some(tolerance), start, (stopDefined != 0).then_some(stop))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::EnterInitializationMode, |inst| ok(inst.enter_initialization_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::ExitInitializationMode, |inst| inst.exit_initialization_mode()) }
}

// ---- getters and setters -----------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or `nvr` elements long.
pub unsafe fn get_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call_fast::<M>(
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
/// As for [`get_real`].
pub unsafe fn get_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetInteger, |inst| ok(inst.get_integer(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for [`get_real`].
pub unsafe fn get_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetBoolean, |inst| ok(inst.get_boolean(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for [`get_real`].
pub unsafe fn get_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::GetString, |inst| {
            slice_mut(value, nvr, "value[]")?;
            ok(inst.no_strings(slice(vr, nvr, "vr[]")?))
        })
    }
}

/// # Safety
/// As for [`get_real`], with `value` read.
pub unsafe fn set_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetReal, |inst| ok(inst.set_real(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for [`set_real`].
pub unsafe fn set_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Integer) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetInteger, |inst| ok(inst.set_integer(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?))) }
}

/// # Safety
/// As for [`set_real`]. Any non-zero fmi2Boolean is true.
pub unsafe fn set_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetBoolean, |inst| {
            let values: Vec<bool> = slice(value, nvr, "value[]")?.iter().map(|&b| b != 0).collect();
            ok(inst.set_boolean(slice(vr, nvr, "vr[]")?, &values))
        })
    }
}

/// # Safety
/// As for [`set_real`].
pub unsafe fn set_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetString, |inst| {
            slice(value, nvr, "value[]")?;
            ok(inst.no_strings(slice(vr, nvr, "vr[]")?))
        })
    }
}

// ---- FMU state ---------------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetDirectionalDerivative, |_| Err(Failure::new(Status::Error, "not provided by this FMU (providesDirectionalDerivative = false)"))) }
}

// ---- co-simulation -----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn set_real_input_derivatives<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SetRealInputDerivatives, |inst| {
            inst.set_real_input_derivatives(slice(vr, nvr, "vr[]")?, slice(order, nvr, "order[]")?, slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetRealOutputDerivatives, |_| Err(Failure::new(Status::Error, "output derivatives are not provided (maxOutputDerivativeOrder = 0)"))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn do_step<M: Model>(c: fmi2Component, tc: fmi2Real, h: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call_fast::<M>(c, Function::DoStep, |inst| inst.do_step_fast(tc, h), |inst| ok(inst.do_step(tc, h))) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract. (Allowed only in StepInProgress, which never occurs.)
    unsafe { call::<M>(c, Function::CancelStep, |_| Ok(Status::Ok)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
unsafe fn status_into<M: Model, T>(c: fmi2Component, f: Function, value: *mut T, get: impl FnOnce(&Instance<M>) -> Result<T, Failure>) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, f, |inst| {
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
pub unsafe fn get_status<M: Model>(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into::<M, _>(c, Function::GetStatus, value, |inst| inst.get_status(StatusKind::from_c(s)).map(|v| v as fmi2Status)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
pub unsafe fn get_real_status<M: Model>(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into::<M, _>(c, Function::GetRealStatus, value, |inst| inst.get_real_status(StatusKind::from_c(s))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
pub unsafe fn get_boolean_status<M: Model>(c: fmi2Component, s: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_into::<M, _>(c, Function::GetBooleanStatus, value, |inst| inst.get_boolean_status(StatusKind::from_c(s)).map(|b| b as fmi2Boolean)) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, s: c_int) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetIntegerStatus, |inst| inst.get_integer_status(StatusKind::from_c(s)).map(|_| Status::Ok)) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_string_status<M: Model>(c: fmi2Component, s: c_int) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetStringStatus, |inst| inst.get_string_status(StatusKind::from_c(s)).map(|()| Status::Ok)) }
}

// ---- model exchange ----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance; `info` NULL or writable.
pub unsafe fn new_discrete_states<M: Model>(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::NewDiscreteStates, |inst| {
            if info.is_null() {
                return Err(null_argument("eventInfo"));
            }
            let (e, status) = inst.new_discrete_states()?;
            *info = fmi2EventInfo {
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
/// `c` must be NULL or a live instance; the two flags NULL or writable.
pub unsafe fn completed_integrator_step<M: Model>(c: fmi2Component, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::CompletedIntegratorStep, |_| {
            if enter_event_mode.is_null() || terminate.is_null() {
                return Err(null_argument("enterEventMode or terminateSimulation"));
            }
            // nothing happens at a completed step (completedIntegratorStepNotNeeded)
            *enter_event_mode = 0;
            *terminate = 0;
            Ok(Status::Ok)
        })
    }
}

/// Export the FMI 2.0 functions for a [`Model`](crate::model::Model) under their C names,
/// each a one-line forward to this module's generic function of the same name:
/// `export_fmi2!(M)` for co-simulation and model exchange, and
/// `export_fmi2!(M, co_simulation)` for an FMU that offers co-simulation only (it exports no
/// model-exchange function).
/// Invoke it once, in the crate that builds the model's shared library.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::export_fmi2!($model, co_simulation);
        $crate::export_fmi2_model_exchange!();
    };
    ($model:ty, co_simulation) => {
        type Fmi2Model = $model;
        $crate::export_fmi2_co_simulation!();
    };
}

/// The co-simulation functions of [`export_fmi2!`], for the model it named.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_co_simulation {
    () => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::c_api::{fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference};
            use $crate::fmi2 as abi;
            use $crate::libc::{c_char, c_int, size_t};
            use $crate::shared;
            type M = super::Fmi2Model;

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { abi::instantiate::<M>(name, fmu_type, guid, resources, functions, logging_on) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { shared::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: size_t, categories: *const fmi2String) -> fmi2Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { abi::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { shared::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { shared::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *mut fmi2Real) -> fmi2Status {
                unsafe { abi::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *mut fmi2Integer) -> fmi2Status {
                unsafe { abi::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *mut fmi2Boolean) -> fmi2Status {
                unsafe { abi::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *mut fmi2String) -> fmi2Status {
                unsafe { abi::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *const fmi2Real) -> fmi2Status {
                unsafe { abi::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *const fmi2Integer) -> fmi2Status {
                unsafe { abi::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *const fmi2Boolean) -> fmi2Status {
                unsafe { abi::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: size_t, v: *const fmi2String) -> fmi2Status {
                unsafe { abi::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { shared::get_fmu_state::<M>(c, s, "the FMU-state pointer") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                unsafe { shared::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { shared::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut size_t) -> fmi2Status {
                unsafe { shared::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, s: fmi2FMUstate, bytes: *mut fmi2Byte, size: size_t) -> fmi2Status {
                unsafe { shared::serialize_fmu_state::<M>(c, s, bytes as *mut u8, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, bytes: *const fmi2Byte, size: size_t, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { shared::deserialize_fmu_state::<M>(c, bytes as *const u8, size, s, "the FMU-state pointer") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknowns: *const fmi2ValueReference,
                _n_unknown: size_t,
                _knowns: *const fmi2ValueReference,
                _n_known: size_t,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::get_directional_derivative::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::set_real_input_derivatives::<M>(c, vr, n, order, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: size_t,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::get_real_output_derivatives::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, tc: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) -> fmi2Status {
                unsafe { abi::do_step::<M>(c, tc, h) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { abi::cancel_step::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: c_int, v: *mut fmi2Status) -> fmi2Status {
                unsafe { abi::get_status::<M>(c, s, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: c_int, v: *mut fmi2Real) -> fmi2Status {
                unsafe { abi::get_real_status::<M>(c, s, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: c_int, _v: *mut fmi2Integer) -> fmi2Status {
                unsafe { abi::get_integer_status::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: c_int, v: *mut fmi2Boolean) -> fmi2Status {
                unsafe { abi::get_boolean_status::<M>(c, s, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: c_int, _v: *mut fmi2String) -> fmi2Status {
                unsafe { abi::get_string_status::<M>(c, s) }
            }
        }
        pub use fmi2_exports::*;
    };
}

/// The model-exchange functions of [`export_fmi2!`], for the model it named.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_model_exchange {
    () => {
        mod fmi2_model_exchange_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::c_api::{fmi2Boolean, fmi2Component, fmi2Real, fmi2Status};
            use $crate::fmi2 as abi;
            use $crate::libc::size_t;
            use $crate::shared;
            type M = super::Fmi2Model;

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::enter_event_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut $crate::c_api::fmi2EventInfo) -> fmi2Status {
                unsafe { abi::new_discrete_states::<M>(c, info) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::enter_continuous_time_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { abi::completed_integrator_step::<M>(c, enter_event_mode, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { shared::set_time::<M>(c, time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status {
                unsafe { shared::set_continuous_states::<M>(c, x, nx, "x[]") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: size_t) -> fmi2Status {
                unsafe { shared::get_derivatives::<M>(c, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: size_t) -> fmi2Status {
                unsafe { shared::get_event_indicators::<M>(c, z, ni) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status {
                unsafe { shared::get_continuous_states::<M>(c, x, nx, "x[]") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status {
                unsafe { shared::get_nominals_of_continuous_states::<M>(c, x, nx, "x_nominal[]") }
            }
        }
        pub use fmi2_model_exchange_exports::*;
    };
}
