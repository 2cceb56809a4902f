//! The macros that export the generic functions of [`crate::fmi3`] under their C names.

/// Export the 75 functions of FMI 3.0's `fmi3Functions.h` for a [`Model`](crate::model::Model) under their C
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
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                unsafe { abi::instantiate::<M>("fmi3InstantiateModelExchange", (name, token, resources), logging_on, (environment, log), Interface::ModelExchange, None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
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
                unsafe { abi::instantiate::<M>("fmi3InstantiateCoSimulation", (name, token, resources), logging_on, (environment, log), Interface::CoSimulation, refusal) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                _clock_update: Option<fmi3ClockUpdateCallback>,
                _lock: Option<fmi3LockPreemptionCallback>,
                _unlock: Option<fmi3UnlockPreemptionCallback>,
            ) -> fmi3Instance {
                let refusal = Some("scheduled execution is not offered by this FMU (no ScheduledExecution element)".to_string());
                unsafe { abi::instantiate::<M>("fmi3InstantiateScheduledExecution", (name, token, resources), logging_on, (environment, log), Interface::CoSimulation, refusal) }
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
