//! The FMI 3.0 `modelDescription.xml`, written with quick-xml from the same variable table
//! as FMI 2.0's, with the same value references.
//!
//! FMI 3.0 makes explicit two things FMI 2.0 leaves implicit, and this description adds a
//! variable for each, with value references above the table's: the independent variable
//! `time` (`TIME_VR`), and one local Float64 per event indicator (`INDICATOR_VR` + k), which
//! ModelStructure/EventIndicator names. The instantiation token is the FMI 2.0 GUID: both
//! describe the same binary and the same variables, and the GUID changes whenever the table
//! does.

use crate::fmi::fmi2::model_description::{guid, MODEL_NAME, VERSION};
use crate::fmi::structure;
use crate::fmi::variables::{Kind, Variable, ENUMERATIONS, VARIABLES};
use crate::physics::continuous::{INDICATORS, NZ};
use fmu_common::xml::{self, Fmi3Description, Unknown3, Variable3};

use super::Type3;

/// The value reference of the independent variable `time`.
pub const TIME_VR: u32 = 1000;
/// The value reference of event indicator 0; indicator k has `INDICATOR_VR + k`.
pub const INDICATOR_VR: u32 = 1001;

/// The event indicators' variable names, in the order of `physics::continuous::INDICATORS`.
pub const INDICATOR_NAMES: [&str; NZ] = [
    "eventIndicator.contact",
    "eventIndicator.contactLaw",
    "eventIndicator.bumpStop",
    "eventIndicator.bumpStopLaw",
    "eventIndicator.reboundStop",
    "eventIndicator.reboundStopLaw",
    "eventIndicator.damperBump",
    "eventIndicator.gasVolume",
];

/// What an FMI 3.0 value reference beyond the table names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extra {
    Time,
    Indicator(usize),
}

impl Extra {
    pub fn of(vr: u32) -> Option<Extra> {
        match vr {
            TIME_VR => Some(Extra::Time),
            v if (INDICATOR_VR..INDICATOR_VR + NZ as u32).contains(&v) => Some(Extra::Indicator((v - INDICATOR_VR) as usize)),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Extra::Time => "time",
            Extra::Indicator(k) => INDICATOR_NAMES[k],
        }
    }
}

/// A variable of the table as FMI 3.0 declares it.
fn variable(v: &Variable) -> Variable3 {
    let mut a: Vec<(&'static str, String)> = vec![
        ("name", v.name.into()),
        ("valueReference", v.vr.to_string()),
        ("description", v.description.into()),
        ("causality", v.causality().into()),
        ("variability", v.variability().into()),
    ];
    a.extend(v.initial().map(|i| ("initial", i.to_string())));
    if let Kind::EnumParameter { declared_type, .. } = v.kind {
        a.push(("declaredType", declared_type.into()));
    }
    // (an enumeration has no bounds of its own: its range is its type's items)
    a.extend(v.value_attributes(None));
    if let Kind::RealDerivative(k) = v.kind {
        a.push(("derivative", structure::state_vr(k).to_string()));
    }
    Variable3 { tag: Type3::of(v).name(), attributes: a }
}

/// The event indicator `k`'s local variable.
fn indicator(k: usize) -> Variable3 {
    let attributes = [
        ("name", INDICATOR_NAMES[k].to_string()),
        ("valueReference", (INDICATOR_VR + k as u32).to_string()),
        ("description", format!("event indicator: {} while > 0", INDICATORS[k])),
        ("causality", "local".into()),
        ("variability", "continuous".into()),
        ("initial", "calculated".into()),
    ];
    Variable3 { tag: "Float64", attributes: attributes.into() }
}

/// An unknown with the dependencies the model structure gives it.
fn unknown(vr: u32, deps: &[usize]) -> Unknown3 {
    let (d, k) = structure::dependency_lists(deps, 0);
    Unknown3 { vr, dependencies: Some(d), kinds: Some(k) }
}

fn document() -> String {
    let description = Fmi3Description {
        root: vec![
            ("modelName", MODEL_NAME.into()),
            ("description", "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension (after Banerjee, Balamurugan and Krishnakumar, J. Terramechanics 53, 2014)".into()),
            ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION")).into()),
            ("version", VERSION.into()),
            ("variableNamingConvention", "structured".into()),
        ],
        interfaces: vec![("ModelExchange", xml::fmi3_model_exchange(MODEL_NAME)), ("CoSimulation", xml::fmi3_co_simulation(MODEL_NAME))],
        enumerations: ENUMERATIONS,
        default_experiment: vec![("startTime", "0"), ("stopTime", "10"), ("tolerance", "1e-06"), ("stepSize", "0.001")],
        variables: std::iter::once(xml::time_variable(TIME_VR)).chain(VARIABLES.iter().map(variable)).chain((0..NZ).map(indicator)).collect(),
        outputs: VARIABLES.iter().filter(|v| v.causality() == "output").map(|v| unknown(v.vr, &structure::output_dependencies(v))).collect(),
        derivatives: VARIABLES
            .iter()
            .filter_map(|v| match v.kind {
                Kind::RealDerivative(i) => Some(unknown(v.vr, &structure::derivative_dependencies(i))),
                _ => None,
            })
            .collect(),
        initial_unknowns: structure::initial_unknowns()
            .map(|vr| Unknown3 { vr: vr as u32, dependencies: Some(structure::dependency_lists(&structure::initial_dependencies(vr), 0).0), kinds: None })
            .collect(),
        event_indicators: (0..NZ).map(|k| Unknown3::of(INDICATOR_VR + k as u32)).collect(),
    };
    description.write(guid())
}

/// The full FMI 3.0 `modelDescription.xml` (generated on each call).
pub fn model_description() -> String {
    document()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extra_value_references_lie_beyond_the_table() {
        assert!(VARIABLES.len() < TIME_VR as usize);
        assert_eq!(Extra::of(TIME_VR), Some(Extra::Time));
        assert_eq!(Extra::of(INDICATOR_VR + NZ as u32 - 1), Some(Extra::Indicator(NZ - 1)));
        assert_eq!(Extra::of(INDICATOR_VR + NZ as u32), None);
        assert_eq!(Extra::of(0), None);
    }
}
