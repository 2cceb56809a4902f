//! A model's model descriptions from its variable table ([`Model::TABLE`]), both standards:
//! the variables with their start values read from [`Model::new`] through the table's own
//! getters, the interfaces the model offers with the capabilities it declares
//! ([`Model::INTERPOLATES_INPUTS`], [`Model::NZ`]), `time` and the event indicators of FMI
//! 3.0, the units its variables name (`xml::units_of`), and the model structure (outputs,
//! derivatives and initial unknowns, FMI 2.0 §2.2.8).

use crate::fmi3::time_vr;
use crate::model::{BaseType, Causality, Model, Row};
use crate::state_machine::Interface;
use crate::xml::{self, Fmi2Description, Fmi3Description, ScalarVariable, Unknown, Unknown3, Variable3};

/// What a description says of the model beyond its variables.
pub struct About {
    pub name: &'static str,
    pub description: &'static str,
    pub generation_tool: &'static str,
    pub version: &'static str,
    pub default_experiment: &'static [(&'static str, &'static str)],
}

fn root(about: &About, extra: Vec<(&'static str, String)>) -> Vec<(&'static str, String)> {
    let mut r = vec![("modelName", about.name.to_string()), ("description", about.description.into()), ("generationTool", about.generation_tool.into())];
    r.extend([("version", about.version.to_string()), ("variableNamingConvention", "structured".into())]);
    r.extend(extra);
    r
}

/// The initial unknowns: outputs, calculated parameters, state derivatives (FMI 2.0 §2.2.8).
fn initial_unknown<M>(r: &Row<M>) -> bool {
    matches!(r.causality, Causality::Output | Causality::CalculatedParameter) || r.derivative_of.is_some()
}

/// The model's FMI 2.0 `modelDescription.xml` from its table; `guid` None gives the document
/// the GUID is computed from.
pub fn fmi2_description<M: Model>(about: &About, guid: Option<&str>) -> String {
    let defaults = M::new();
    let index = |vr: u32| M::TABLE.iter().position(|r| r.vr == vr).expect("a derivative's state is a row") + 1;
    let variables = M::TABLE
        .iter()
        .map(|r| {
            let (causality, variability, initial) = r.roles();
            let mut attributes = vec![("name", r.name.to_string()), ("valueReference", r.vr.to_string()), ("description", r.description.to_string())];
            attributes.extend([("causality", causality.to_string()), ("variability", variability.to_string())]);
            attributes.extend(initial.map(|i| ("initial", i.to_string())));
            let mut values = r.values(&defaults);
            values.extend(r.derivative_of.map(|s| ("derivative", index(s).to_string())));
            ScalarVariable {
                attributes,
                tag: match r.base() {
                    BaseType::Real => "Real",
                    BaseType::Integer => "Integer",
                    BaseType::Boolean => "Boolean",
                },
                values,
            }
        })
        .collect();
    let unknowns =
        |keep: fn(&Row<M>) -> bool| M::TABLE.iter().enumerate().filter(|(_, r)| keep(r)).map(|(k, _)| Unknown { index: k + 1, dependencies: None, kinds: None }).collect();
    let mut interfaces = vec![];
    if M::interfaces().contains(&Interface::ModelExchange) {
        interfaces.push(("ModelExchange", xml::model_exchange(about.name)));
    }
    if M::interfaces().contains(&Interface::CoSimulation) {
        interfaces.push(("CoSimulation", xml::co_simulation(about.name, M::INTERPOLATES_INPUTS)));
    }
    let mut r = root(about, vec![("numberOfEventIndicators", M::NZ.to_string())]);
    r.insert(0, ("fmiVersion", "2.0".into()));
    Fmi2Description {
        root: r,
        interfaces,
        enumerations: &[],
        default_experiment: about.default_experiment.to_vec(),
        variables,
        outputs: unknowns(|r| r.causality == Causality::Output),
        derivatives: Some(unknowns(|r| r.derivative_of.is_some())),
        initial_unknowns: unknowns(initial_unknown),
    }
    .write(guid)
}

/// The model's FMI 3.0 `modelDescription.xml` from its table: the same variables with the same
/// value references, `time` and the event indicators above them; the instantiation token is
/// the FMI 2.0 GUID.
pub fn fmi3_description<M: Model>(about: &About) -> String {
    let defaults = M::new();
    let time = time_vr::<M>();
    let mut variables = vec![xml::time_variable(time)];
    variables.extend(M::TABLE.iter().map(|r| {
        let (causality, variability, initial) = r.roles();
        let mut attributes = vec![("name", r.name.to_string()), ("valueReference", r.vr.to_string()), ("description", r.description.to_string())];
        attributes.extend([("causality", causality.to_string()), ("variability", variability.to_string())]);
        attributes.extend(initial.map(|i| ("initial", i.to_string())));
        attributes.extend(r.values(&defaults));
        attributes.extend(r.derivative_of.map(|s| ("derivative", s.to_string())));
        let tag = match r.base() {
            BaseType::Real => "Float64",
            BaseType::Integer => "Int32",
            BaseType::Boolean => "Boolean",
        };
        Variable3 { tag, attributes }
    }));
    let indicator = |k: usize| time + 1 + k as u32;
    variables.extend((0..M::NZ).map(|k| {
        let attributes = [("name", M::indicator_name(k)), ("valueReference", indicator(k).to_string()), ("causality", "local".into())];
        Variable3 { tag: "Float64", attributes: attributes.into_iter().chain([("variability", "continuous".into()), ("initial", "calculated".into())]).collect() }
    }));
    let unknowns = |keep: fn(&Row<M>) -> bool| M::TABLE.iter().filter(|r| keep(r)).map(|r| Unknown3::of(r.vr)).collect();
    let mut interfaces = vec![];
    if M::interfaces().contains(&Interface::ModelExchange) {
        interfaces.push(("ModelExchange", xml::fmi3_model_exchange(about.name)));
    }
    if M::interfaces().contains(&Interface::CoSimulation) {
        interfaces.push(("CoSimulation", xml::fmi3_co_simulation(about.name)));
    }
    Fmi3Description {
        root: root(about, vec![]),
        interfaces,
        enumerations: &[],
        default_experiment: about.default_experiment.to_vec(),
        variables,
        outputs: unknowns(|r| r.causality == Causality::Output),
        derivatives: unknowns(|r| r.derivative_of.is_some()),
        initial_unknowns: unknowns(initial_unknown),
        event_indicators: (0..M::NZ).map(|k| Unknown3::of(indicator(k))).collect(),
    }
    .write(M::guid())
}
