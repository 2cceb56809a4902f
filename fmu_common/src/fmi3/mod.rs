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
//!
//! By concern: [`types`] (the C types, the logger, the argument helpers), [`variables`]
//! (FMI 3.0's typing of a model's variables and the variables it makes explicit), the
//! generic functions here, and [`export`] (the macros that export them).

#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]

pub mod export;
pub mod types;
pub mod variables;

pub use types::*;
pub use variables::{time_vr, Access3, Extra};

use crate::c_api::{null_argument, ok, slice, slice_mut};
use crate::handle::{call, call_fast};
use crate::instance::Instance;
use crate::model::Model;
use crate::state_machine::{Function, Interface, Standard};
use crate::status::{Failure, Status};
use libc::{c_char, c_void, size_t};
use std::panic::{catch_unwind, AssertUnwindSafe};
use variables::{check_types, refuse_extras, NO_EVALUATE_DISCRETE_STATES, NO_EVENT_MODE};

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
    (instanceName, instantiationToken, resourcePath): (fmi3String, fmi3String, fmi3String),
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
        // SAFETY: forwarded contract.
        let folder = unsafe { text(resourcePath) }.filter(|p| !p.is_empty()).map(std::path::PathBuf::from);
        let instance = Instance::<M>::new(name, truth(loggingOn), make_sink(), interface, Standard::Fmi3).with_resources(folder);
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
