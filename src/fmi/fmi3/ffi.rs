//! The C ABI of FMI 3.0, co-simulation and model exchange: the core's
//! (`fmu_common::fmi3`), all 75 functions of `fmi3Functions.h` exported for the station's
//! instance, with the station's FMI 3.0 typing of its variables (`Component3` below:
//! enumerations as Int64, `time` and the event indicators as variables).
//!
//! Offered: co-simulation with variable communication steps, model exchange, FMU state
//! get/set/serialize. Not offered (each such function returns fmi3Error with a message):
//! co-simulation's event mode (`hasEventMode = false`: the station has no events an importer
//! must handle; its contact and stops switch inside a step), intermediate update and early
//! return (a step always ends at its communication point, so `intermediateUpdate` is never
//! called), scheduled execution, clocks, structural parameters (configuration modes),
//! directional and adjoint derivatives, output derivatives, per-element dependencies.

use super::{check_types, get_float64, refuse_extras, Type3};
use crate::fmi::instance::{Failure, Instance, Status};
use crate::fmi::state_machine::State;
use crate::physics::continuous::{NX, NZ};
use fmu_common::component::Component;
pub use fmu_common::fmi3::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Char, fmi3Clock, fmi3ClockUpdateCallback, fmi3DependencyKind, fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance,
    fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback, fmi3IntervalQualifier, fmi3LockPreemptionCallback, fmi3LogMessageCallback,
    fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64, fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
};
use fmu_common::fmi3::{Access3, Component3};

impl Component3 for Instance {
    const NX: usize = NX;
    const NZ: usize = NZ;
    const NO_EVENT_MODE: &'static str = "co-simulation's event mode (hasEventMode = false): the station handles its contact and stops inside each step";
    const NO_EVALUATE_DISCRETE_STATES: &'static str =
        "the evaluation of discrete states (providesEvaluateDiscreteStates = false): the station has no discrete states that inputs change between events";

    /// The station's Enumerations are FMI 3.0's Int64 variables.
    fn check_types(vrs: &[u32], want: Option<Access3>, call: &str) -> Result<(), Failure> {
        let want = want.map(|a| match a {
            Access3::Float64 => Type3::Float64,
            Access3::Int32 => Type3::Int32,
            Access3::Int64 => Type3::Enumeration,
            Access3::Boolean => Type3::Boolean,
        });
        check_types(vrs, want, call)
    }
    fn refuse_extras(vrs: &[u32]) -> Result<(), Failure> {
        refuse_extras(vrs)
    }
    fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        get_float64(self, vrs, values)
    }
    fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> Result<(), Failure> {
        let mut block = [0i32; 32];
        for (vrs, values) in vrs.chunks(block.len()).zip(values.chunks_mut(block.len())) {
            self.get_integer(vrs, &mut block[..vrs.len()])?;
            for (v, &x) in values.iter_mut().zip(&block) {
                *v = i64::from(x);
            }
        }
        Ok(())
    }
    /// A value outside Int32 is refused by name (no item has one); all are checked before
    /// any is stored, as fmi2SetInteger does.
    fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Result<(), Failure> {
        let mut narrow = Vec::with_capacity(values.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let name = crate::fmi::variables::by_vr(vr).map_or("?", |v| v.name);
            narrow.push(i32::try_from(x).map_err(|_| Failure::new(Status::Error, format!("{name} = {x} is refused: it is not one of the enumeration's items")))?);
        }
        self.set_integer(vrs, &narrow)
    }
    fn time_reached(&self) -> f64 {
        if self.state() == State::StepFailed {
            self.core.last_successful_time
        } else {
            self.now()
        }
    }
}

fmu_common::export_fmi3!(component Instance);
