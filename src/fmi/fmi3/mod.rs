//! FMI 3.0: the model description (co-simulation and model exchange) and the C ABI.
//!
//! The semantics are the common core's (`fmi::instance`); what this module adds is FMI 3.0's
//! typing of the same variables: Float64 for Real, Int32 for Integer, Enumeration (read and
//! written as Int64) and Boolean.

pub mod ffi;
pub mod model_description;

use super::instance::{error_with, Failure, Instance};
use super::state_machine::Interface;
use super::variables::{by_vr, BaseType, Kind, Variable};
use crate::physics::continuous::NZ;
use fmu_common::component::Component;
use model_description::Extra;

/// The FMI 3.0 type of a variable of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Enumeration,
    Boolean,
}

impl Type3 {
    pub fn of(v: &Variable) -> Type3 {
        match (v.base_type(), v.kind) {
            (_, Kind::EnumParameter { .. }) => Type3::Enumeration,
            (BaseType::Real, _) => Type3::Float64,
            (BaseType::Integer, _) => Type3::Int32,
            (BaseType::Boolean, _) => Type3::Boolean,
        }
    }

    /// The element name in the model description, and the name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::Enumeration => "Enumeration",
            Type3::Boolean => "Boolean",
        }
    }

    /// The type with its article, for messages ("an Int32", "a Float64").
    pub fn with_article(self) -> &'static str {
        match self {
            Type3::Float64 => "a Float64",
            Type3::Int32 => "an Int32",
            Type3::Enumeration => "an Enumeration",
            Type3::Boolean => "a Boolean",
        }
    }

    /// The getter that reads a variable of this type.
    pub fn getter(self) -> &'static str {
        match self {
            Type3::Float64 => "fmi3GetFloat64",
            Type3::Int32 => "fmi3GetInt32",
            Type3::Enumeration => "fmi3GetInt64",
            Type3::Boolean => "fmi3GetBoolean",
        }
    }
}

/// The name and FMI 3.0 type of the variable a value reference names: a row of the table,
/// or one of the description's own (`time`, the event indicators).
fn variable_of(vr: u32) -> Option<(&'static str, Type3)> {
    match Extra::of(vr) {
        Some(e) => Some((e.name(), Type3::Float64)),
        None => by_vr(vr).map(|v| (v.name, Type3::of(v))),
    }
}

/// Every value reference names a variable of type `want` (None: a type this FMU has no
/// variables of); `call` is the function, for the message. The Enumerations are the Int64
/// variables of FMI 3.0 here.
pub fn check_types(vrs: &[u32], want: Option<Type3>, call: &str) -> Result<(), Failure> {
    for &vr in vrs {
        let (name, have) = variable_of(vr).ok_or_else(|| error_with(|| format!("unknown value reference {vr}")))?;
        if Some(have) != want {
            return Err(error_with(|| {
                format!("value reference {vr} ({name}) is {} variable: {call} cannot access it (use {})", have.with_article(), have.getter().replace("Get", "Get/Set"))
            }));
        }
    }
    Ok(())
}

/// The description's own variables cannot be set.
pub fn refuse_extras(vrs: &[u32]) -> Result<(), Failure> {
    match vrs.iter().find_map(|&vr| Extra::of(vr)) {
        Some(Extra::Time) => Err(error_with(|| "time is the independent variable: it cannot be set (the importer gives it with fmi3DoStep or fmi3SetTime)".to_string())),
        Some(e) => Err(error_with(|| format!("{} is a local (an event indicator) and cannot be set", e.name()))),
        None => Ok(()),
    }
}

/// fmi3GetFloat64 of value references that may include the description's own variables.
pub fn get_float64(inst: &mut Instance, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
    if !vrs.iter().any(|&vr| Extra::of(vr).is_some()) {
        return inst.get_real(vrs, values);
    }
    for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
        *value = match Extra::of(vr) {
            None => {
                let mut x = [0.0];
                inst.get_real(&[vr], &mut x)?;
                x[0]
            }
            Some(Extra::Time) => inst.now(),
            Some(Extra::Indicator(k)) => {
                // a declared variable is readable in every interface: in co-simulation, the
                // indicators of the station's current state
                let mut z = [0.0; NZ];
                if inst.interface() == Interface::ModelExchange {
                    inst.get_event_indicators(&mut z)?;
                } else {
                    inst.station_indicators(&mut z)?;
                }
                z[k]
            }
        };
    }
    Ok(())
}

pub use fmu_common::fmi3::check_scalars;
