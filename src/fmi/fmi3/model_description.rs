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
use crate::fmi::variables::{Kind, Variable, ENUMERATIONS, UNITS, VARIABLES};
use crate::physics::continuous::{INDICATORS, NZ};
use fmu_common::xml::{self, close, element, open};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::Type3;

pub const FMI_VERSION: &str = "3.0";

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

fn write_variable(w: &mut Writer<Vec<u8>>, vr: usize, v: &Variable) {
    let vr_text = vr.to_string();
    let ty = Type3::of(v);
    let mut a: Vec<(&str, &str)> =
        vec![("name", v.name), ("valueReference", &vr_text), ("description", v.description), ("causality", v.causality()), ("variability", v.variability())];
    if let Some(i) = v.initial() {
        a.push(("initial", i));
    }
    if let Kind::EnumParameter { declared_type, .. } = v.kind {
        a.push(("declaredType", declared_type));
    }
    // (an enumeration has no bounds of its own: its range is its type's items)
    let values = v.value_attributes(None);
    a.extend(values.iter().map(|(k, v)| (*k, v.as_str())));
    let derivative_of = match v.kind {
        Kind::RealDerivative(k) => Some(structure::state_vr(k).to_string()),
        _ => None,
    };
    if let Some(d) = &derivative_of {
        a.push(("derivative", d));
    }
    element(w, ty.name(), &a);
}

fn document() -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("in-memory write");
    let token = guid();
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", FMI_VERSION),
            ("modelName", MODEL_NAME),
            ("instantiationToken", token),
            ("description", "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension (after Banerjee, Balamurugan and Krishnakumar, J. Terramechanics 53, 2014)"),
            ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION"))),
            ("version", VERSION),
            ("variableNamingConvention", "structured"),
        ],
    );
    element(
        &mut w,
        "ModelExchange",
        &[
            ("modelIdentifier", MODEL_NAME),
            ("needsExecutionTool", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "false"),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("needsCompletedIntegratorStep", "false"),
            ("providesEvaluateDiscreteStates", "false"),
        ],
    );
    element(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_NAME),
            ("needsExecutionTool", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "false"),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
            ("hasEventMode", "false"),
            ("providesEvaluateDiscreteStates", "false"),
        ],
    );
    xml::units(&mut w, UNITS);
    open(&mut w, "TypeDefinitions", &[]);
    for (name, items) in ENUMERATIONS {
        open(&mut w, "EnumerationType", &[("name", name)]);
        for (item, value, description) in items.iter() {
            let v = value.to_string();
            element(&mut w, "Item", &[("name", item), ("value", &v), ("description", description)]);
        }
        close(&mut w, "EnumerationType");
    }
    close(&mut w, "TypeDefinitions");
    xml::log_categories(&mut w, fmu_common::state_machine::Standard::Fmi3);
    element(&mut w, "DefaultExperiment", &[("startTime", "0"), ("stopTime", "10"), ("tolerance", "1e-06"), ("stepSize", "0.001")]);
    open(&mut w, "ModelVariables", &[]);
    let time_vr = TIME_VR.to_string();
    element(
        &mut w,
        "Float64",
        &[("name", "time"), ("valueReference", &time_vr), ("description", "simulation time"), ("causality", "independent"), ("variability", "continuous"), ("unit", "s")],
    );
    for v in VARIABLES {
        write_variable(&mut w, v.vr as usize, v);
    }
    for (k, name) in INDICATOR_NAMES.iter().enumerate() {
        let vr = (INDICATOR_VR + k as u32).to_string();
        let description = format!("event indicator: {} while > 0", INDICATORS[k]);
        element(
            &mut w,
            "Float64",
            &[("name", name), ("valueReference", &vr), ("description", &description), ("causality", "local"), ("variability", "continuous"), ("initial", "calculated")],
        );
    }
    close(&mut w, "ModelVariables");
    open(&mut w, "ModelStructure", &[]);
    for v in VARIABLES {
        if v.causality() == "output" {
            let vr_text = v.vr.to_string();
            let (deps, kinds) = structure::dependency_lists(&structure::output_dependencies(v), 0);
            element(&mut w, "Output", &[("valueReference", &vr_text), ("dependencies", &deps), ("dependenciesKind", &kinds)]);
        }
    }
    for v in VARIABLES {
        if let Kind::RealDerivative(i) = v.kind {
            let vr_text = v.vr.to_string();
            let (deps, kinds) = structure::dependency_lists(&structure::derivative_dependencies(i), 0);
            element(&mut w, "ContinuousStateDerivative", &[("valueReference", &vr_text), ("dependencies", &deps), ("dependenciesKind", &kinds)]);
        }
    }
    for vr in structure::initial_unknowns() {
        let vr_text = vr.to_string();
        element(&mut w, "InitialUnknown", &[("valueReference", &vr_text)]);
    }
    for k in 0..NZ {
        let vr = (INDICATOR_VR + k as u32).to_string();
        element(&mut w, "EventIndicator", &[("valueReference", &vr)]);
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    text.push('\n');
    text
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
