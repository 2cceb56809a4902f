//! `modelDescription.xml`, written with quick-xml from the variable table.
//!
//! The GUID is a 128-bit FNV-1a hash of the document written without it, so it changes
//! exactly when the interface changes.

use crate::fmi::structure;
use crate::fmi::variables::{BaseType, Kind, Variable, ENUMERATIONS, VARIABLES};
use crate::physics::continuous::NZ;

pub const MODEL_NAME: &str = "TrackedStation";
pub const FMI_VERSION: &str = "2.0";
/// The FMU's version: modelDescription.xml's `version`, the documentation's and the packager's.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

use fmu_common::xml::{Fmi2Description, GuidCell, ScalarVariable, Unknown};

pub use fmu_common::status::LOG_CATEGORIES;

/// 1-based index of continuous state `k`'s variable in ModelVariables.
fn state_index(k: usize) -> usize {
    structure::state_vr(k) + 1
}

fn scalar_variable(vr: usize, v: &Variable, flavour: Flavour) -> ScalarVariable {
    // the integer flavour names an enumeration's items in its description and bounds it
    let items = match (flavour, v.kind) {
        (Flavour::IntegerEnums, Kind::EnumParameter { declared_type, .. }) => ENUMERATIONS.iter().find(|(n, _)| *n == declared_type).map(|(_, i)| *i),
        _ => None,
    };
    let description = match items {
        Some(items) => format!("{} ({})", v.description, items.iter().map(|(n, k, _)| format!("{k} = {n}")).collect::<Vec<_>>().join(", ")),
        None => v.description.to_string(),
    };
    let mut attributes = vec![
        ("name", v.name.to_string()),
        ("valueReference", vr.to_string()),
        ("description", description),
        ("causality", v.causality().to_string()),
        ("variability", v.variability().to_string()),
    ];
    attributes.extend(v.initial().map(|i| ("initial", i.to_string())));
    let bounds = items.map(|items| (items.iter().map(|(_, k, _)| *k).min().unwrap_or(0), items.iter().map(|(_, k, _)| *k).max().unwrap_or(0)));
    let mut values = vec![];
    let tag = match (v.base_type(), v.kind) {
        (_, Kind::EnumParameter { declared_type, .. }) if flavour == Flavour::Standard => {
            values.push(("declaredType", declared_type.to_string()));
            "Enumeration"
        }
        (BaseType::Real, _) => "Real",
        (BaseType::Integer, _) => "Integer",
        (BaseType::Boolean, _) => "Boolean",
    };
    values.extend(v.value_attributes(bounds));
    if let Kind::RealDerivative(k) = v.kind {
        values.push(("derivative", state_index(k).to_string()));
    }
    ScalarVariable { attributes, tag, values }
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
    let description = match flavour {
        Flavour::Standard => "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension (after Banerjee, Balamurugan and Krishnakumar, J. Terramechanics 53, 2014)",
        Flavour::IntegerEnums => "Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension; the variant whose enumeration parameters are declared as Integer, for engines that ignore FMI 2.0 enumerations",
    };
    let root = vec![
        ("fmiVersion", FMI_VERSION.to_string()),
        ("modelName", MODEL_NAME.to_string()),
        ("description", description.to_string()),
        ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION")).to_string()),
        ("version", VERSION.to_string()),
        ("variableNamingConvention", "structured".to_string()),
        ("numberOfEventIndicators", NZ.to_string()),
    ];
    let model_exchange = fmu_common::xml::model_exchange(MODEL_NAME);
    let co_simulation = fmu_common::xml::co_simulation(MODEL_NAME, crate::fmi::variables::INTERPOLATES_INPUTS);
    let unknown = |k: usize, deps: Vec<usize>| {
        let (d, kinds) = structure::dependency_lists(&deps, 1);
        Unknown { index: k + 1, dependencies: Some(d), kinds: Some(kinds) }
    };
    Fmi2Description {
        root,
        interfaces: vec![("ModelExchange", model_exchange), ("CoSimulation", co_simulation)],
        enumerations: if flavour == Flavour::Standard { ENUMERATIONS } else { &[] },
        default_experiment: vec![("startTime", "0"), ("stopTime", "10"), ("tolerance", "1e-06"), ("stepSize", "0.001")],
        variables: VARIABLES.iter().enumerate().map(|(vr, v)| scalar_variable(vr, v, flavour)).collect(),
        outputs: VARIABLES.iter().enumerate().filter(|(_, v)| v.causality() == "output").map(|(k, v)| unknown(k, structure::output_dependencies(v))).collect(),
        derivatives: Some(
            VARIABLES
                .iter()
                .enumerate()
                .filter_map(|(k, v)| match v.kind {
                    Kind::RealDerivative(i) => Some(unknown(k, structure::derivative_dependencies(i))),
                    _ => None,
                })
                .collect(),
        ),
        initial_unknowns: structure::initial_unknowns()
            .map(|k| Unknown { index: k + 1, dependencies: Some(structure::dependency_lists(&structure::initial_dependencies(k), 1).0), kinds: None })
            .collect(),
    }
    .write(guid)
}

/// The GUIDs: hashes of the documents written without them.
static GUID: GuidCell = GuidCell::new();
static GUID_INTEGER_ENUMS: GuidCell = GuidCell::new();

/// The GUID of a flavour's model description; fmi2Instantiate accepts either.
pub fn guid_of_flavour(flavour: Flavour) -> &'static str {
    match flavour {
        Flavour::Standard => GUID.get(|| document(None, flavour)),
        Flavour::IntegerEnums => GUID_INTEGER_ENUMS.get(|| document(None, flavour)),
    }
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
         they are set before `fmi2ExitInitializationMode`. Each value reference is declared with its variable and stays with it.\n",
    );
    let sections =
        [("Parameters", "parameter"), ("Inputs", "input"), ("Calculated parameters", "calculatedParameter"), ("Outputs", "output"), ("Model Exchange states (locals)", "local")];
    for (title, causality) in sections {
        s += &format!("\n## {title}\n\n| vr | name | type | unit | start | range | description |\n|---:|---|---|---|---|---|---|\n");
        for v in VARIABLES.iter().filter(|v| v.causality() == causality) {
            let vr = v.vr;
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
            let (lo, hi) = (v.min, v.max);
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
