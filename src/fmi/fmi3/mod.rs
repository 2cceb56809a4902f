//! FMI 3.0: the model description (co-simulation and model exchange) and the C ABI.
//!
//! The semantics are the FMI core's (`fmu_common`), over the station's model
//! (`fmi::model`); what this module adds is FMI 3.0's typing of the same variables in the
//! model description: Float64 for Real, Int32 for Integer, Enumeration (read and written as
//! Int64) and Boolean.

pub mod ffi;
pub mod model_description;

use super::variables::{BaseType, Kind, Variable};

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

pub use fmu_common::fmi3::check_scalars;
