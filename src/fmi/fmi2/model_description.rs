//! `modelDescription.xml`, written with quick-xml from the variable table.
//!
//! The GUID is a 128-bit FNV-1a hash of the document written without it, so it changes
//! exactly when the interface changes.

use crate::fmi::structure;
use crate::fmi::variables::{BaseType, Kind, Variable, ENUMERATIONS, VARIABLES};
#[cfg(test)]
use crate::physics::continuous::NZ;
use fmu_common::text::guid_of;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::sync::OnceLock;

pub const MODEL_NAME: &str = "TrackedStation";
pub const FMI_VERSION: &str = "2.0";
/// The FMU's version: modelDescription.xml's `version`, the documentation's and the packager's.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// numberOfEventIndicators, as text (checked against `continuous::NZ` by a test).
const NZ_TEXT: &str = "8";

use crate::fmi::variables::UNITS;
use fmu_common::xml::{self, close, element, open};

pub use fmu_common::status::LOG_CATEGORIES;

/// 1-based index of continuous state `k`'s variable in ModelVariables.
fn state_index(k: usize) -> usize {
    structure::state_vr(k) + 1
}

fn write_variable(w: &mut Writer<Vec<u8>>, vr: usize, v: &Variable, flavour: Flavour) {
    let vr_text = vr.to_string();
    // the integer flavour names an enumeration's items in its description and bounds it
    let items = match (flavour, v.kind) {
        (Flavour::IntegerEnums, Kind::EnumParameter { declared_type, .. }) => ENUMERATIONS.iter().find(|(n, _)| *n == declared_type).map(|(_, i)| *i),
        _ => None,
    };
    let description = match items {
        Some(items) => format!("{} ({})", v.description, items.iter().map(|(n, k, _)| format!("{k} = {n}")).collect::<Vec<_>>().join(", ")),
        None => v.description.to_string(),
    };
    let mut attrs =
        vec![("name", v.name), ("valueReference", vr_text.as_str()), ("description", description.as_str()), ("causality", v.causality()), ("variability", v.variability())];
    if let Some(i) = v.initial() {
        attrs.push(("initial", i));
    }
    open(w, "ScalarVariable", &attrs);
    let bounds = items.map(|items| (items.iter().map(|(_, k, _)| *k).min().unwrap_or(0), items.iter().map(|(_, k, _)| *k).max().unwrap_or(0)));
    let values = v.value_attributes(bounds);
    let mut a: Vec<(&str, &str)> = vec![];
    let tag = match (v.base_type(), v.kind) {
        (_, Kind::EnumParameter { declared_type, .. }) if flavour == Flavour::Standard => {
            a.push(("declaredType", declared_type));
            "Enumeration"
        }
        (BaseType::Real, _) => "Real",
        (BaseType::Integer, _) => "Integer",
        (BaseType::Boolean, _) => "Boolean",
    };
    a.extend(values.iter().map(|(k, v)| (*k, v.as_str())));
    let derivative_of = match v.kind {
        Kind::RealDerivative(k) => Some(state_index(k).to_string()),
        _ => None,
    };
    if let Some(d) = &derivative_of {
        a.push(("derivative", d));
    }
    element(w, tag, &a);
    close(w, "ScalarVariable");
}

/// The two model descriptions the binary answers to. `Standard` is the FMU's, with the
/// enumerations the variable table declares. `IntegerEnums` declares those four parameters
/// (`model`, `coupling`, `road.profile`, `solver.method`) as Integer, with the same value
/// references, values and bounds, for engines that ignore FMI 2.0 Enumeration variables
/// (libcosim: docs/vehicle.md); fmi2SetInteger sets an enumeration in FMI 2.0, so the same
/// binary serves both. Each has its own GUID, and fmi2Instantiate accepts either.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flavour {
    Standard,
    IntegerEnums,
}

fn document(guid: Option<&str>, flavour: Flavour) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("in-memory write");
    let mut root = vec![
        ("fmiVersion", FMI_VERSION),
        ("modelName", MODEL_NAME),
        ("description", "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension (after Banerjee, Balamurugan and Krishnakumar, J. Terramechanics 53, 2014)"),
        ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION"))),
        ("version", VERSION),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", NZ_TEXT),
    ];
    if flavour == Flavour::IntegerEnums {
        root[2].1 = "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension; the variant whose enumeration parameters are declared as Integer, for engines that ignore FMI 2.0 enumerations";
    }
    if let Some(g) = guid {
        root.insert(2, ("guid", g));
    }
    open(&mut w, "fmiModelDescription", &root);
    element(
        &mut w,
        "ModelExchange",
        &[
            ("modelIdentifier", MODEL_NAME),
            ("needsExecutionTool", "false"),
            ("completedIntegratorStepNotNeeded", "true"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );
    element(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_NAME),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );
    xml::units(&mut w, UNITS);
    if flavour == Flavour::Standard {
        type_definitions(&mut w);
    }
    xml::log_categories(&mut w);
    element(&mut w, "DefaultExperiment", &[("startTime", "0"), ("stopTime", "10"), ("tolerance", "1e-06"), ("stepSize", "0.001")]);
    open(&mut w, "ModelVariables", &[]);
    for (vr, v) in VARIABLES.iter().enumerate() {
        write_variable(&mut w, vr, v, flavour);
    }
    close(&mut w, "ModelVariables");
    model_structure(&mut w);
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    text.push('\n');
    text
}

fn type_definitions(w: &mut Writer<Vec<u8>>) {
    open(w, "TypeDefinitions", &[]);
    for (name, items) in ENUMERATIONS {
        open(w, "SimpleType", &[("name", name)]);
        open(w, "Enumeration", &[]);
        for (item, value, description) in items.iter() {
            let v = value.to_string();
            element(w, "Item", &[("name", item), ("value", &v), ("description", description)]);
        }
        close(w, "Enumeration");
        close(w, "SimpleType");
    }
    close(w, "TypeDefinitions");
}

fn model_structure(w: &mut Writer<Vec<u8>>) {
    open(w, "ModelStructure", &[]);
    open(w, "Outputs", &[]);
    for (k, v) in VARIABLES.iter().enumerate() {
        if v.causality() == "output" {
            let index = (k + 1).to_string();
            let (deps_text, kinds) = structure::dependency_lists(&structure::output_dependencies(v), 1);
            element(w, "Unknown", &[("index", &index), ("dependencies", &deps_text), ("dependenciesKind", &kinds)]);
        }
    }
    close(w, "Outputs");
    open(w, "Derivatives", &[]);
    for (k, v) in VARIABLES.iter().enumerate() {
        if let Kind::RealDerivative(i) = v.kind {
            let index = (k + 1).to_string();
            let (deps_text, kinds) = structure::dependency_lists(&structure::derivative_dependencies(i), 1);
            element(w, "Unknown", &[("index", &index), ("dependencies", &deps_text), ("dependenciesKind", &kinds)]);
        }
    }
    close(w, "Derivatives");
    open(w, "InitialUnknowns", &[]);
    for k in structure::initial_unknowns() {
        let index = (k + 1).to_string();
        element(w, "Unknown", &[("index", &index)]);
    }
    close(w, "InitialUnknowns");
    close(w, "ModelStructure");
}

/// The GUID, held inline: a static that owned heap memory would leak it at every dlclose
/// of the library (statics are not dropped on unload).
static GUID: OnceLock<[u8; 38]> = OnceLock::new();
static GUID_INTEGER_ENUMS: OnceLock<[u8; 38]> = OnceLock::new();

/// The GUID of a flavour's model description; fmi2Instantiate accepts either.
pub fn guid_of_flavour(flavour: Flavour) -> &'static str {
    let cell = match flavour {
        Flavour::Standard => &GUID,
        Flavour::IntegerEnums => &GUID_INTEGER_ENUMS,
    };
    let bytes = cell.get_or_init(|| {
        let text = guid_of(&document(None, flavour));
        let mut b = [0u8; 38];
        b.copy_from_slice(text.as_bytes());
        b
    });
    std::str::from_utf8(bytes).expect("the GUID is ASCII")
}

/// The FMU's GUID (the standard flavour's).
pub fn guid() -> &'static str {
    guid_of_flavour(Flavour::Standard)
}

/// The full `modelDescription.xml` (generated on each call; the packager and tests use it).
pub fn model_description() -> String {
    document(Some(guid()), Flavour::Standard)
}

/// The model description of the Integer-typed variant (`Flavour::IntegerEnums`).
pub fn model_description_integer_enums() -> String {
    document(Some(guid_of_flavour(Flavour::IntegerEnums)), Flavour::IntegerEnums)
}

/// `docs/variables.md`: every variable of the table with its causality, type, unit, start
/// value, range and description, for users who read the interface without an importer.
pub fn variables_markdown() -> String {
    let mut s = String::from(
        "# Variables\n\nEvery variable of the FMU, generated from its variable table (the same table as\n\
         `modelDescription.xml`; a test fails when this page drifts from it). Units are SI: angles in\n\
         rad (importers show deg), pressures in Pa, absolute (importers show bar). Parameters are fixed:\n\
         they are set before `fmi2ExitInitializationMode`. The value reference is the row's position.\n",
    );
    let sections =
        [("Parameters", "parameter"), ("Inputs", "input"), ("Calculated parameters", "calculatedParameter"), ("Outputs", "output"), ("Model Exchange states (locals)", "local")];
    for (title, causality) in sections {
        s += &format!("\n## {title}\n\n| vr | name | type | unit | start | range | description |\n|---:|---|---|---|---|---|---|\n");
        for (vr, v) in VARIABLES.iter().enumerate().filter(|(_, v)| v.causality() == causality) {
            let ty = match v.kind {
                Kind::EnumParameter { declared_type, .. } => {
                    let items = ENUMERATIONS.iter().find(|(n, _)| *n == declared_type).map(|(_, i)| *i).unwrap_or(&[]);
                    let list: Vec<String> = items.iter().map(|(n, k, _)| format!("{n} = {k}")).collect();
                    format!("enumeration: {}", list.join(", "))
                }
                _ => format!("{:?}", v.base_type()),
            };
            let unit = match (v.unit, v.display_unit) {
                (Some(u), Some(d)) => format!("{u} ({d})"),
                (Some(u), None) => u.to_string(),
                _ => String::new(),
            };
            let range = crate::physics::params::range_of(v.name);
            let (lo, hi) = (v.min.or(range.map(|r| r.0)), v.max.or(range.map(|r| r.1)));
            let range = match (lo, hi) {
                (Some(a), Some(b)) => format!("[{}, {}]", crate::physics::num::G(a), crate::physics::num::G(b)),
                _ => String::new(),
            };
            let start = v.start().unwrap_or_default();
            s += &format!("| {vr} | `{}` | {ty} | {unit} | {start} | {range} | {} |\n", v.name, v.description.replace('|', "\\|"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_number_of_event_indicators_is_the_models() {
        assert_eq!(NZ_TEXT, NZ.to_string());
    }
}
