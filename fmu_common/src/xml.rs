//! Writing model descriptions with quick-xml: elements from attribute lists, the parts
//! every FMU of the workspace declares alike (the unit catalogue, log categories), and whole
//! FMI 2.0 and FMI 3.0 descriptions from what a model lists of itself ([`Fmi2Description`],
//! [`Fmi3Description`]).

use crate::state_machine::Standard;
use crate::status::LOG_CATEGORIES;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// A unit: name, base-unit exponents, optional display unit (name, factor).
pub type Unit = (&'static str, &'static [(&'static str, &'static str)], Option<(&'static str, &'static str)>);

/// Every unit a model of the workspace may use, with its SI base-unit exponents and display
/// unit. A description's `UnitDefinitions` are the units its variables name, in this order
/// ([`units_of`]); a unit not listed here is a bug the description writers stop at.
pub const UNITS: &[Unit] = &[
    ("kg", &[("kg", "1")], None),
    ("m", &[("m", "1")], None),
    ("m/s", &[("m", "1"), ("s", "-1")], None),
    ("m/s2", &[("m", "1"), ("s", "-2")], None),
    ("m3", &[("m", "3")], None),
    ("s", &[("s", "1")], None),
    ("Hz", &[("s", "-1")], None),
    ("rad", &[("rad", "1")], Some(("deg", "57.29577951308232"))),
    ("rad/s", &[("rad", "1"), ("s", "-1")], None),
    ("kg.m2", &[("kg", "1"), ("m", "2")], None),
    ("kg.m", &[("kg", "1"), ("m", "1")], None),
    ("N", &[("kg", "1"), ("m", "1"), ("s", "-2")], None),
    ("N/m", &[("kg", "1"), ("s", "-2")], None),
    ("N.s/m", &[("kg", "1"), ("s", "-1")], None),
    ("N.m", &[("kg", "1"), ("m", "2"), ("s", "-2")], None),
    ("N.m/rad", &[("kg", "1"), ("m", "2"), ("s", "-2"), ("rad", "-1")], None),
    ("N.m.s/rad", &[("kg", "1"), ("m", "2"), ("s", "-1"), ("rad", "-1")], None),
    ("Pa", &[("kg", "1"), ("m", "-1"), ("s", "-2")], Some(("bar", "1e-05"))),
    ("J", &[("kg", "1"), ("m", "2"), ("s", "-2")], None),
    ("W", &[("kg", "1"), ("m", "2"), ("s", "-3")], None),
    ("rad/s2", &[("rad", "1"), ("s", "-2")], None),
    ("m2/s3", &[("m", "2"), ("s", "-3")], None),
    ("m2/s4", &[("m", "2"), ("s", "-4")], None),
    ("m4/s7", &[("m", "4"), ("s", "-7")], None),
    ("m4/s8", &[("m", "4"), ("s", "-8")], None),
    // s^-1.75 has no integer base-unit exponents in FMI 2.0: declared without BaseUnit
    ("m/s1.75", &[], None),
];

/// The units of the catalogue that `used` names, in the catalogue's order.
///
/// # Panics
/// When a name is not in [`UNITS`] (a model's table names a unit nobody defined).
pub fn units_of<'a>(used: impl IntoIterator<Item = &'a str>) -> Vec<Unit> {
    let used: Vec<&str> = used.into_iter().collect();
    if let Some(unknown) = used.iter().find(|u| !UNITS.iter().any(|(name, _, _)| name == *u)) {
        panic!("unit {unknown} is not in fmu_common::xml::UNITS");
    }
    UNITS.iter().filter(|(name, _, _)| used.contains(name)).copied().collect()
}

fn start<'a>(name: &'a str, attrs: &[(&'a str, &'a str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

/// `<name a="…"/>`
pub fn element(w: &mut Writer<Vec<u8>>, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Empty(start(name, attrs))).expect("in-memory write");
}

/// `<name a="…">`
pub fn open(w: &mut Writer<Vec<u8>>, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Start(start(name, attrs))).expect("in-memory write");
}

/// `</name>`
pub fn close(w: &mut Writer<Vec<u8>>, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name))).expect("in-memory write");
}

/// `<UnitDefinitions>` of these units.
pub fn units(w: &mut Writer<Vec<u8>>, units: &[Unit]) {
    open(w, "UnitDefinitions", &[]);
    for (name, base, display) in units {
        open(w, "Unit", &[("name", name)]);
        if !base.is_empty() {
            element(w, "BaseUnit", base);
        }
        if let Some((d, f)) = display {
            element(w, "DisplayUnit", &[("name", d), ("factor", f)]);
        }
        close(w, "Unit");
    }
    close(w, "UnitDefinitions");
}

/// `<LogCategories>` of [`LOG_CATEGORIES`], the statuses named as the version names them
/// (fmi2Warning, fmi3Warning).
pub fn log_categories(w: &mut Writer<Vec<u8>>, standard: Standard) {
    open(w, "LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        let description = match standard {
            Standard::Fmi2 => description.to_string(),
            Standard::Fmi3 => description.replace("status fmi2", "status fmi3"),
        };
        element(w, "Category", &[("name", name), ("description", &description)]);
    }
    close(w, "LogCategories");
}

/// One `ScalarVariable` of an FMI 2.0 model description: its attributes in order (name,
/// valueReference, description, causality, variability, initial), its type element's tag
/// and that element's attributes in order.
pub struct ScalarVariable {
    pub attributes: Vec<(&'static str, String)>,
    pub tag: &'static str,
    pub values: Vec<(&'static str, String)>,
}

/// One `Unknown` of the ModelStructure: its 1-based index and, when declared, its
/// dependencies and their kinds (space-separated lists).
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<String>,
    pub kinds: Option<String>,
}

/// An enumeration type: its name and items (name, value, description).
pub type Enumeration<'a> = (&'a str, &'a [(&'a str, i32, &'a str)]);

/// Everything an FMI 2.0 model description holds, in the order it is written; the GUID is
/// given to [`Fmi2Description::write`] (the document written without it is what the GUID
/// hashes).
pub struct Fmi2Description<'a> {
    /// the root's attributes but the GUID, which is written third
    pub root: Vec<(&'static str, String)>,
    /// `ModelExchange` and/or `CoSimulation`, each with its attributes
    pub interfaces: Vec<(&'static str, Vec<(&'static str, &'static str)>)>,
    pub enumerations: &'a [Enumeration<'a>],
    pub default_experiment: Vec<(&'static str, &'static str)>,
    /// (the `UnitDefinitions` are the units these name, [`units_of`])
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<Unknown>,
    /// None: no `Derivatives` element
    pub derivatives: Option<Vec<Unknown>>,
    pub initial_unknowns: Vec<Unknown>,
}

fn unknowns(w: &mut Writer<Vec<u8>>, name: &str, list: &[Unknown]) {
    open(w, name, &[]);
    for u in list {
        let index = u.index.to_string();
        let mut a = vec![("index", index.as_str())];
        a.extend(u.dependencies.as_deref().map(|d| ("dependencies", d)));
        a.extend(u.kinds.as_deref().map(|k| ("dependenciesKind", k)));
        element(w, "Unknown", &a);
    }
    close(w, name);
}

fn pairs<'a>(list: &'a [(&'static str, String)]) -> Vec<(&'a str, &'a str)> {
    list.iter().map(|(k, v)| (*k, v.as_str())).collect()
}

impl Fmi2Description<'_> {
    /// The document, with the GUID when given.
    pub fn write(&self, guid: Option<&str>) -> String {
        use quick_xml::events::BytesDecl;
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("in-memory write");
        let mut root = pairs(&self.root);
        if let Some(g) = guid {
            root.insert(2, ("guid", g));
        }
        open(&mut w, "fmiModelDescription", &root);
        for (tag, attrs) in &self.interfaces {
            element(&mut w, tag, attrs);
        }
        units(&mut w, &units_of(self.variables.iter().flat_map(|v| v.values.iter()).filter(|(k, _)| *k == "unit").map(|(_, u)| u.as_str())));
        if !self.enumerations.is_empty() {
            open(&mut w, "TypeDefinitions", &[]);
            for (name, items) in self.enumerations {
                open(&mut w, "SimpleType", &[("name", name)]);
                open(&mut w, "Enumeration", &[]);
                for (item, value, description) in items.iter() {
                    let v = value.to_string();
                    element(&mut w, "Item", &[("name", item), ("value", &v), ("description", description)]);
                }
                close(&mut w, "Enumeration");
                close(&mut w, "SimpleType");
            }
            close(&mut w, "TypeDefinitions");
        }
        log_categories(&mut w, Standard::Fmi2);
        element(&mut w, "DefaultExperiment", &self.default_experiment);
        open(&mut w, "ModelVariables", &[]);
        for v in &self.variables {
            open(&mut w, "ScalarVariable", &pairs(&v.attributes));
            element(&mut w, v.tag, &pairs(&v.values));
            close(&mut w, "ScalarVariable");
        }
        close(&mut w, "ModelVariables");
        open(&mut w, "ModelStructure", &[]);
        unknowns(&mut w, "Outputs", &self.outputs);
        if let Some(d) = &self.derivatives {
            unknowns(&mut w, "Derivatives", d);
        }
        unknowns(&mut w, "InitialUnknowns", &self.initial_unknowns);
        close(&mut w, "ModelStructure");
        close(&mut w, "fmiModelDescription");
        let mut text = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
        text.push('\n');
        text
    }
}

/// A GUID computed once from the document written without it, held inline: a static that
/// owned heap memory would leak it at every dlclose of the library.
pub struct GuidCell(std::sync::OnceLock<[u8; 38]>);

impl GuidCell {
    pub const fn new() -> Self {
        GuidCell(std::sync::OnceLock::new())
    }

    pub fn get(&'static self, document_without_guid: impl FnOnce() -> String) -> &'static str {
        let bytes = self.0.get_or_init(|| {
            let mut b = [0u8; 38];
            b.copy_from_slice(crate::text::guid_of(&document_without_guid()).as_bytes());
            b
        });
        std::str::from_utf8(bytes).expect("the GUID is ASCII")
    }
}

impl Default for GuidCell {
    fn default() -> Self {
        Self::new()
    }
}

/// The FMI 2.0 `ModelExchange` element's attributes of every FMU on the core: no
/// completed-integrator-step call needed, FMU states get, set and serialized, no directional
/// derivatives.
pub fn model_exchange(model_identifier: &'static str) -> Vec<(&'static str, &'static str)> {
    vec![
        ("modelIdentifier", model_identifier),
        ("needsExecutionTool", "false"),
        ("completedIntegratorStepNotNeeded", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ]
}

/// The `CoSimulation` element's attributes of every FMU on the core: variable steps, FMU
/// states get, set and serialized, no asynchronous steps, output derivatives or directional
/// derivatives; whether it interpolates inputs is the model's.
pub fn co_simulation(model_identifier: &'static str, can_interpolate_inputs: bool) -> Vec<(&'static str, &'static str)> {
    vec![
        ("modelIdentifier", model_identifier),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", if can_interpolate_inputs { "true" } else { "false" }),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ]
}

/// One variable of an FMI 3.0 model description: its element (`Float64`, `Int32`,
/// `Boolean`, `Enumeration`) and its attributes in order.
pub struct Variable3 {
    pub tag: &'static str,
    pub attributes: Vec<(&'static str, String)>,
}

/// The independent variable every FMI 3.0 description declares, at the value reference
/// the core's FMI 3.0 ABI reads it from (`crate::fmi3::time_vr`).
pub fn time_variable(vr: u32) -> Variable3 {
    let attributes =
        [("name", "time"), ("valueReference", &vr.to_string()), ("description", "simulation time"), ("causality", "independent"), ("variability", "continuous"), ("unit", "s")];
    Variable3 { tag: "Float64", attributes: attributes.iter().map(|(k, v)| (*k, v.to_string())).collect() }
}

/// One element of an FMI 3.0 ModelStructure: the unknown's value reference and, when
/// declared, its dependencies and their kinds (space-separated lists).
pub struct Unknown3 {
    pub vr: u32,
    pub dependencies: Option<String>,
    pub kinds: Option<String>,
}

impl Unknown3 {
    /// An unknown that declares no dependencies (it may depend on every known).
    pub fn of(vr: u32) -> Self {
        Unknown3 { vr, dependencies: None, kinds: None }
    }
}

/// Everything an FMI 3.0 model description holds, in the order it is written; the
/// instantiation token is given to [`Fmi3Description::write`].
pub struct Fmi3Description<'a> {
    /// the root's attributes but `fmiVersion` (written first) and the instantiation token
    /// (written third)
    pub root: Vec<(&'static str, String)>,
    /// `ModelExchange` and/or `CoSimulation`, each with its attributes
    pub interfaces: Vec<(&'static str, Vec<(&'static str, &'static str)>)>,
    pub enumerations: &'a [Enumeration<'a>],
    pub default_experiment: Vec<(&'static str, &'static str)>,
    /// (the `UnitDefinitions` are the units these name, [`units_of`])
    pub variables: Vec<Variable3>,
    pub outputs: Vec<Unknown3>,
    pub derivatives: Vec<Unknown3>,
    pub initial_unknowns: Vec<Unknown3>,
    pub event_indicators: Vec<Unknown3>,
}

impl Fmi3Description<'_> {
    pub fn write(&self, token: &str) -> String {
        use quick_xml::events::BytesDecl;
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("in-memory write");
        let mut root = pairs(&self.root);
        root.insert(0, ("fmiVersion", "3.0"));
        root.insert(2.min(root.len()), ("instantiationToken", token));
        open(&mut w, "fmiModelDescription", &root);
        for (tag, attrs) in &self.interfaces {
            element(&mut w, tag, attrs);
        }
        units(&mut w, &units_of(self.variables.iter().flat_map(|v| v.attributes.iter()).filter(|(k, _)| *k == "unit").map(|(_, u)| u.as_str())));
        if !self.enumerations.is_empty() {
            open(&mut w, "TypeDefinitions", &[]);
            for (name, items) in self.enumerations {
                open(&mut w, "EnumerationType", &[("name", name)]);
                for (item, value, description) in items.iter() {
                    let v = value.to_string();
                    element(&mut w, "Item", &[("name", item), ("value", &v), ("description", description)]);
                }
                close(&mut w, "EnumerationType");
            }
            close(&mut w, "TypeDefinitions");
        }
        log_categories(&mut w, Standard::Fmi3);
        element(&mut w, "DefaultExperiment", &self.default_experiment);
        open(&mut w, "ModelVariables", &[]);
        for v in &self.variables {
            element(&mut w, v.tag, &pairs(&v.attributes));
        }
        close(&mut w, "ModelVariables");
        open(&mut w, "ModelStructure", &[]);
        for (tag, list) in
            [("Output", &self.outputs), ("ContinuousStateDerivative", &self.derivatives), ("InitialUnknown", &self.initial_unknowns), ("EventIndicator", &self.event_indicators)]
        {
            for u in list {
                let vr = u.vr.to_string();
                let mut a = vec![("valueReference", vr.as_str())];
                a.extend(u.dependencies.as_deref().map(|d| ("dependencies", d)));
                a.extend(u.kinds.as_deref().map(|k| ("dependenciesKind", k)));
                element(&mut w, tag, &a);
            }
        }
        close(&mut w, "ModelStructure");
        close(&mut w, "fmiModelDescription");
        let mut text = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
        text.push('\n');
        text
    }
}

/// The FMI 3.0 attributes shared by `ModelExchange` and `CoSimulation` for every FMU on the
/// core: FMU states get, set and serialized, no directional, adjoint or per-element
/// derivatives.
fn fmi3_common(model_identifier: &'static str) -> Vec<(&'static str, &'static str)> {
    vec![
        ("modelIdentifier", model_identifier),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("providesPerElementDependencies", "false"),
    ]
}

/// The FMI 3.0 `ModelExchange` element's attributes of every FMU on the core.
pub fn fmi3_model_exchange(model_identifier: &'static str) -> Vec<(&'static str, &'static str)> {
    let mut a = fmi3_common(model_identifier);
    a.extend([("needsCompletedIntegratorStep", "false"), ("providesEvaluateDiscreteStates", "false")]);
    a
}

/// The FMI 3.0 `CoSimulation` element's attributes of every FMU on the core: variable
/// steps, no output derivatives, intermediate update, early return or event mode.
pub fn fmi3_co_simulation(model_identifier: &'static str) -> Vec<(&'static str, &'static str)> {
    let mut a = fmi3_common(model_identifier);
    a.extend([
        ("canHandleVariableCommunicationStepSize", "true"),
        ("maxOutputDerivativeOrder", "0"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
        ("providesEvaluateDiscreteStates", "false"),
    ]);
    a
}
