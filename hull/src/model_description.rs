//! TrackedHull's `modelDescription.xml`, written from the variable table
//! (`variables::variable`); the GUID hashes the document written without it.

use crate::variables::{self, default_hull, Role, Variable};
use fmu_common::text::guid_of;
use fmu_common::xml::{self, close, element, open, Unit};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::sync::OnceLock;

pub const MODEL_NAME: &str = "TrackedHull";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

const UNITS: &[Unit] = &[
    ("kg", &[("kg", "1")], None),
    ("m", &[("m", "1")], None),
    ("m/s", &[("m", "1"), ("s", "-1")], None),
    ("m/s2", &[("m", "1"), ("s", "-2")], None),
    ("rad", &[("rad", "1")], Some(("deg", "57.29577951308232"))),
    ("rad/s", &[("rad", "1"), ("s", "-1")], None),
    ("rad/s2", &[("rad", "1"), ("s", "-2")], None),
    ("kg.m2", &[("kg", "1"), ("m", "2")], None),
    ("kg.m", &[("kg", "1"), ("m", "1")], None),
    ("N", &[("kg", "1"), ("m", "1"), ("s", "-2")], None),
    ("N.m", &[("kg", "1"), ("m", "2"), ("s", "-2")], None),
    ("J", &[("kg", "1"), ("m", "2"), ("s", "-2")], None),
];

/// Start value of a parameter or input, as text.
fn start(v: &Variable) -> Option<String> {
    let h = default_hull();
    match v.role {
        Role::StationCount => Some(h.station_count.to_string()),
        Role::Load(..) => Some("0".into()),
        Role::Output(_) | Role::PivotMotion(..) => None,
        role => Some(format!("{:?}", variables::get_parameter(&h, role))),
    }
}

fn document(guid: Option<&str>) -> String {
    let rows: Vec<Variable> = variables::all().filter_map(variables::variable).collect();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("in-memory write");
    let mut root = vec![
        ("fmiVersion", "2.0"),
        ("modelName", MODEL_NAME),
        ("description", "The rigid hull of a tracked vehicle in bounce and pitch, carried by TrackedStation FMUs (coupling = hullDriven) through their affine load outputs: the stations' inertia enters the hull's equations exactly, without iteration"),
        ("generationTool", concat!("TrackedStation build_fmu ", env!("CARGO_PKG_VERSION"))),
        ("version", VERSION),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ];
    if let Some(g) = guid {
        root.insert(2, ("guid", g));
    }
    open(&mut w, "fmiModelDescription", &root);
    element(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_NAME),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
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
    xml::log_categories(&mut w);
    element(&mut w, "DefaultExperiment", &[("startTime", "0"), ("stopTime", "4"), ("stepSize", "0.001")]);
    open(&mut w, "ModelVariables", &[]);
    for v in &rows {
        let vr = v.vr.to_string();
        let causality = v.role.causality();
        let mut attrs = vec![("name", v.name.as_str()), ("valueReference", vr.as_str()), ("description", v.description.as_str()), ("causality", causality)];
        attrs.push(("variability", if causality == "parameter" { "fixed" } else { "continuous" }));
        match causality {
            "parameter" => attrs.push(("initial", "exact")),
            "output" => attrs.push(("initial", "calculated")),
            _ => {}
        }
        open(&mut w, "ScalarVariable", &attrs);
        let start = start(v);
        let (lo, hi) = match v.range {
            Some((a, b)) if v.role.is_integer() => (Some((a as i64).to_string()), Some((b as i64).to_string())),
            Some((a, b)) => (Some(format!("{a:?}")), Some(format!("{b:?}"))),
            None => (None, None),
        };
        let mut a: Vec<(&str, &str)> = vec![];
        if let Some(u) = v.unit {
            a.push(("unit", u));
            if u == "rad" {
                a.push(("displayUnit", "deg"));
            }
        }
        for (k, x) in [("min", &lo), ("max", &hi), ("start", &start)] {
            if let Some(x) = x {
                a.push((k, x));
            }
        }
        element(&mut w, if v.role.is_integer() { "Integer" } else { "Real" }, &a);
        close(&mut w, "ScalarVariable");
    }
    close(&mut w, "ModelVariables");
    // ModelStructure: the accelerations depend on every input of the instant; the
    // positions and velocities on none (they are the hull's state)
    let index = |v: &Variable| rows.iter().position(|r| r.vr == v.vr).expect("a row") + 1;
    let inputs: Vec<String> = rows.iter().filter(|r| r.role.causality() == "input").map(|r| index(r).to_string()).collect();
    let all_inputs = inputs.join(" ");
    let kinds = vec!["dependent"; inputs.len()].join(" ");
    open(&mut w, "ModelStructure", &[]);
    open(&mut w, "Outputs", &[]);
    for v in rows.iter().filter(|r| r.role.causality() == "output") {
        let i = index(v).to_string();
        if v.role.feeds_through() {
            element(&mut w, "Unknown", &[("index", &i), ("dependencies", &all_inputs), ("dependenciesKind", &kinds)]);
        } else {
            element(&mut w, "Unknown", &[("index", &i), ("dependencies", "")]);
        }
    }
    close(&mut w, "Outputs");
    open(&mut w, "InitialUnknowns", &[]);
    for v in rows.iter().filter(|r| r.role.causality() == "output") {
        element(&mut w, "Unknown", &[("index", &index(v).to_string())]);
    }
    close(&mut w, "InitialUnknowns");
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    text.push('\n');
    text
}

/// The GUID, held inline (a static owning heap memory would leak at every dlclose).
static GUID: OnceLock<[u8; 38]> = OnceLock::new();

pub fn guid() -> &'static str {
    let bytes = GUID.get_or_init(|| {
        let mut b = [0u8; 38];
        b.copy_from_slice(guid_of(&document(None)).as_bytes());
        b
    });
    std::str::from_utf8(bytes).expect("the GUID is ASCII")
}

pub fn model_description() -> String {
    document(Some(guid()))
}
