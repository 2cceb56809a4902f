//! FMI 3.0's typing of a model's variables (Float64, Int32, enumerations as Int64, Boolean)
//! and the variables FMI 3.0 makes explicit: `time` and the event indicators.

use crate::instance::Instance;
use crate::model::{BaseType, Model, Var};
use crate::state_machine::State;
use crate::status::{error_with, Failure};

// ---- the variables FMI 3.0 makes explicit ------------------------------------------------

/// The value reference of the independent variable `time`: the model's
/// [`TIME_VR3`](Model::TIME_VR3), by default one above its largest.
pub fn time_vr<M: Model>() -> u32 {
    M::TIME_VR3.unwrap_or_else(|| M::value_references().max().map_or(0, |v| v + 1))
}

/// Why co-simulation has no event mode, for the refusal of its functions.
pub(super) const NO_EVENT_MODE: &str = "co-simulation's event mode (hasEventMode = false): a step always ends at its communication point";
/// Why fmi3EvaluateDiscreteStates is not offered.
pub(super) const NO_EVALUATE_DISCRETE_STATES: &str = "the evaluation of discrete states (providesEvaluateDiscreteStates = false)";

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
pub(super) fn check_types<M: Model>(vrs: &[u32], want: Option<Access3>, call: &str) -> Result<(), Failure> {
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
pub(super) fn refuse_extras<M: Model>(vrs: &[u32]) -> Result<(), Failure> {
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

/// fmi3GetFloat64 of references that may include the extra variables.
pub(super) fn get_float64_of<M: Model>(inst: &mut Instance<M>, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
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
