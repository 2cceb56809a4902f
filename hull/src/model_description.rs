//! TrackedHull's `modelDescription.xml`, FMI 2.0's and FMI 3.0's, written from the variable
//! table (`variables::variable`); the GUID hashes the FMI 2.0 document written without it,
//! and is FMI 3.0's instantiation token (both describe the same binary and variables).

use crate::variables::{self, default_hull, Role, Variable};
use fmu_common::xml::{Fmi2Description, Fmi3Description, GuidCell, ScalarVariable, Unknown, Unknown3, Variable3};

pub const MODEL_NAME: &str = "TrackedHull";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Start value of a parameter or input, as text: the description's and the documentation
/// page's.
pub fn start(v: &Variable) -> Option<String> {
    let h = default_hull();
    match v.role {
        Role::StationCount => Some(h.station_count.to_string()),
        Role::CouplingOrder => Some(h.coupling_order.to_string()),
        Role::LeftStations => Some(h.left_stations.to_string()),
        Role::Load(..) => Some("0".into()),
        Role::Output(_) | Role::PivotMotion(..) => None,
        role => Some(format!("{:?}", variables::get_parameter(&h, role))),
    }
}

const DESCRIPTION: &str = "The rigid hull of a tracked vehicle in bounce and pitch (and roll, with its tracks apart), carried by TrackedStation FMUs (coupling = hullDriven) through their affine load outputs: the stations' inertia enters the hull's equations exactly, without iteration";

fn document(guid: Option<&str>) -> String {
    let rows: Vec<Variable> = variables::all().filter_map(variables::variable).collect();
    let root = vec![
        ("fmiVersion", "2.0".to_string()),
        ("modelName", MODEL_NAME.to_string()),
        ("description", DESCRIPTION.to_string()),
        ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION")).to_string()),
        ("version", VERSION.to_string()),
        ("variableNamingConvention", "structured".to_string()),
        ("numberOfEventIndicators", variables::NZ.to_string()),
    ];
    let co_simulation = fmu_common::xml::co_simulation(MODEL_NAME, variables::INTERPOLATES_INPUTS);
    let variables = rows.iter().map(scalar_variable).collect();
    // ModelStructure: the accelerations depend on every input of the instant; the
    // positions and velocities on none (they are the hull's state)
    let index = |v: &Variable| rows.iter().position(|r| r.vr == v.vr).expect("a row") + 1;
    let inputs: Vec<String> = rows.iter().filter(|r| r.role.causality() == "input").map(|r| index(r).to_string()).collect();
    let all_inputs = inputs.join(" ");
    let kinds = vec!["dependent"; inputs.len()].join(" ");
    let outputs: Vec<&Variable> = rows.iter().filter(|r| r.role.causality() == "output").collect();
    let initial = |v: &Variable| initial_dependencies(&rows, v, |r| index(r));
    Fmi2Description {
        root,
        interfaces: vec![("CoSimulation", co_simulation)],
        enumerations: &[],
        default_experiment: vec![("startTime", "0"), ("stopTime", "4"), ("stepSize", "0.001")],
        variables,
        outputs: outputs
            .iter()
            .map(|v| match v.role.feeds_through() {
                true => Unknown { index: index(v), dependencies: Some(all_inputs.clone()), kinds: Some(kinds.clone()) },
                false => Unknown { index: index(v), dependencies: Some(String::new()), kinds: None },
            })
            .collect(),
        derivatives: None,
        initial_unknowns: outputs.iter().map(|v| Unknown { index: index(v), dependencies: Some(initial(v)), kinds: None }).collect(),
    }
    .write(guid)
}

/// What an output depends on at initialisation, as the references `reference` gives (FMI 2.0's
/// indices, FMI 3.0's value references), ascending: every parameter (the hull's mass,
/// inertia and geometry enter everything it reports), and the stations' loads for the
/// outputs computed from the accelerations (`Role::initially_depends_on_inputs`). Its
/// positions and velocities depend on no input: the hull starts at rest at its datum.
fn initial_dependencies(rows: &[Variable], v: &Variable, reference: impl Fn(&Variable) -> usize) -> String {
    let inputs = v.role.initially_depends_on_inputs();
    let mut deps: Vec<usize> = rows
        .iter()
        .filter(|r| match r.role {
            Role::Output(_) | Role::PivotMotion(..) => false,
            Role::Load(..) => inputs,
            _ => true,
        })
        .map(reference)
        .collect();
    deps.sort_unstable();
    deps.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" ")
}

fn scalar_variable(v: &Variable) -> ScalarVariable {
    let causality = v.role.causality();
    let mut attributes = vec![("name", v.name.clone()), ("valueReference", v.vr.to_string()), ("description", v.description.clone()), ("causality", causality.to_string())];
    attributes.push(("variability", if causality == "parameter" { "fixed" } else { "continuous" }.to_string()));
    match causality {
        "parameter" => attributes.push(("initial", "exact".to_string())),
        "output" => attributes.push(("initial", "calculated".to_string())),
        _ => {}
    }
    let (lo, hi) = match v.range {
        Some((a, b)) if v.role.is_integer() => (Some((a as i64).to_string()), Some((b as i64).to_string())),
        Some((a, b)) => (Some(format!("{a:?}")), Some(format!("{b:?}"))),
        None => (None, None),
    };
    let mut values = vec![];
    if let Some(u) = v.unit {
        values.push(("unit", u.to_string()));
        if u == "rad" {
            values.push(("displayUnit", "deg".to_string()));
        }
    }
    for (k, x) in [("min", lo), ("max", hi), ("start", start(v))] {
        values.extend(x.map(|x| (k, x)));
    }
    ScalarVariable { attributes, tag: if v.role.is_integer() { "Integer" } else { "Real" }, values }
}

/// One variable of the FMI 3.0 description: the FMI 2.0 attributes, the type element's
/// merged into the variable's (Float64, or Int32 for the Integer parameters).
fn variable3(v: &Variable) -> Variable3 {
    let sv = scalar_variable(v);
    let mut attributes = sv.attributes;
    attributes.extend(sv.values);
    Variable3 { tag: if v.role.is_integer() { "Int32" } else { "Float64" }, attributes }
}

/// TrackedHull's FMI 3.0 `modelDescription.xml`: the variables of FMI 2.0's with the same
/// value references, `time` above them; the dependencies as value references.
pub fn model_description_fmi3() -> String {
    let rows: Vec<Variable> = variables::all().filter_map(variables::variable).collect();
    let mut variables = vec![fmu_common::xml::time_variable(variables::TIME_VR)];
    variables.extend(rows.iter().map(variable3));
    let inputs: Vec<String> = rows.iter().filter(|r| r.role.causality() == "input").map(|r| r.vr.to_string()).collect();
    let all_inputs = inputs.join(" ");
    let kinds = vec!["dependent"; inputs.len()].join(" ");
    let outputs: Vec<&Variable> = rows.iter().filter(|r| r.role.causality() == "output").collect();
    let initial = |v: &Variable| initial_dependencies(&rows, v, |r| r.vr as usize);
    Fmi3Description {
        root: vec![
            ("modelName", MODEL_NAME.to_string()),
            ("description", DESCRIPTION.to_string()),
            ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION")).to_string()),
            ("version", VERSION.to_string()),
            ("variableNamingConvention", "structured".to_string()),
        ],
        interfaces: vec![("CoSimulation", fmu_common::xml::fmi3_co_simulation(MODEL_NAME))],
        enumerations: &[],
        default_experiment: vec![("startTime", "0"), ("stopTime", "4"), ("stepSize", "0.001")],
        variables,
        outputs: outputs
            .iter()
            .map(|v| match v.role.feeds_through() {
                true => Unknown3 { vr: v.vr, dependencies: Some(all_inputs.clone()), kinds: Some(kinds.clone()) },
                false => Unknown3 { vr: v.vr, dependencies: Some(String::new()), kinds: None },
            })
            .collect(),
        derivatives: vec![],
        initial_unknowns: outputs.iter().map(|v| Unknown3 { vr: v.vr, dependencies: Some(initial(v)), kinds: None }).collect(),
        event_indicators: vec![],
    }
    .write(guid())
}

/// The GUID: a hash of the document written without it.
static GUID: GuidCell = GuidCell::new();

pub fn guid() -> &'static str {
    GUID.get(|| document(None))
}

pub fn model_description() -> String {
    document(Some(guid()))
}
