//! The one variable table. Name, value reference (declared in the row), type, causality,
//! variability, unit and description live here; `modelDescription.xml` is generated from
//! it, get/set dispatch goes through it, and start values are read from
//! `Params::default()` and `Inputs::default()` through the same accessors.

use crate::physics::continuous::STATES;
use crate::physics::params::{ParamKind, Parameter, Params, PARAMETERS};
use crate::physics::station::{self, Config, Inputs, Needs, Outputs};

/// How a variable is read and written.
#[derive(Clone, Copy)]
pub enum Kind {
    RealParameter {
        get: fn(&Params) -> f64,
        set: fn(&mut Params, f64),
    },
    IntegerParameter {
        get: fn(&Params) -> i32,
        set: fn(&mut Params, i32),
    },
    /// an enumeration parameter with its declared type (a `TypeDefinitions` entry)
    EnumParameter {
        get: fn(&Params) -> i32,
        set: fn(&mut Params, i32),
        declared_type: &'static str,
    },
    BooleanParameter {
        get: fn(&Params) -> bool,
        set: fn(&mut Params, bool),
    },
    RealInput {
        get: fn(&Inputs) -> f64,
        set: fn(&mut Inputs, f64),
    },
    RealCalculated(fn(&Config) -> f64),
    RealOutput(fn(&Outputs) -> f64),
    BooleanOutput(fn(&Outputs) -> bool),
    /// a continuous state of Model Exchange (`physics::continuous::STATES`)
    RealState(usize),
    /// the derivative of a continuous state
    RealDerivative(usize),
}

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
}

/// One row of the table.
#[derive(Clone, Copy)]
pub struct Variable {
    /// the value reference, declared with the row and never reused (the rows stand in its
    /// order, which a compile-time check enforces)
    pub vr: u32,
    pub name: &'static str,
    pub kind: Kind,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    /// for outputs: the inputs they depend on directly (names)
    pub depends_on: &'static [&'static str],
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// for outputs: what must be computed to read it
    pub needs: Needs,
    /// for outputs that are a state of the integrator in every model (hull.z, hull.v and
    /// the energy integrals): its index, read without computing the other outputs
    pub state: Option<usize>,
}

impl Variable {
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::RealParameter { .. } | Kind::RealInput { .. } | Kind::RealCalculated(_) | Kind::RealOutput(_) | Kind::RealState(_) | Kind::RealDerivative(_) => BaseType::Real,
            Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } => BaseType::Integer,
            Kind::BooleanOutput(_) | Kind::BooleanParameter { .. } => BaseType::Boolean,
        }
    }

    pub fn causality(&self) -> &'static str {
        match self.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } | Kind::BooleanParameter { .. } => "parameter",
            Kind::RealInput { .. } => "input",
            Kind::RealCalculated(_) => "calculatedParameter",
            Kind::RealOutput(_) | Kind::BooleanOutput(_) => "output",
            Kind::RealState(_) | Kind::RealDerivative(_) => "local",
        }
    }

    pub fn variability(&self) -> &'static str {
        match self.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } | Kind::BooleanParameter { .. } | Kind::RealCalculated(_) => "fixed",
            Kind::RealInput { .. } | Kind::RealOutput(_) | Kind::RealState(_) | Kind::RealDerivative(_) => "continuous",
            // FMI 2.0 allows no continuous Boolean
            Kind::BooleanOutput(_) => "discrete",
        }
    }

    /// The `initial` attribute (FMI 2.0 §2.2.7): exact for parameters, calculated for
    /// calculated parameters and outputs; inputs take none.
    pub fn initial(&self) -> Option<&'static str> {
        match self.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } | Kind::BooleanParameter { .. } => Some("exact"),
            Kind::RealInput { .. } => None,
            _ => Some("calculated"),
        }
    }

    /// The `nominal` attribute, where it helps an importer scale: a continuous state's own
    /// nominal (`physics::continuous::STATES`), and a real parameter whose default lies far
    /// from 1 (|x| ≥ 100 or ≤ 0.01: pressures, stiffnesses, dampings, volumes) at the
    /// magnitude of its default.
    pub fn nominal(&self) -> Option<f64> {
        match self.kind {
            Kind::RealState(k) => Some(crate::physics::continuous::STATES[k].nominal),
            Kind::RealParameter { get, .. } => {
                let x = get(&Params::default()).abs();
                (x != 0.0 && !(0.01..100.0).contains(&x)).then_some(x)
            }
            _ => None,
        }
    }

    /// The attributes both versions' model descriptions give a variable's value, in order:
    /// unit, displayUnit, min and max (the table's bounds, else the parameter's range in
    /// `physics::params::RANGES`; an enumeration's are its items', which `bounds` gives when
    /// asked), nominal, start; `derivative` is left to each version (an index in FMI 2.0, a
    /// value reference in FMI 3.0).
    pub fn value_attributes(&self, bounds: Option<(i32, i32)>) -> Vec<(&'static str, String)> {
        let mut a = vec![];
        if let Some(u) = self.unit {
            a.push(("unit", u.to_string()));
        }
        if let Some(d) = self.display_unit {
            a.push(("displayUnit", d.to_string()));
        }
        let bound = |x: f64| if self.base_type() == BaseType::Integer { format!("{}", x as i64) } else { format!("{x:?}") };
        let (min, max) = match bounds {
            Some((lo, hi)) => (Some(lo.to_string()), Some(hi.to_string())),
            None => (self.min.map(bound), self.max.map(bound)),
        };
        a.extend(min.map(|m| ("min", m)));
        a.extend(max.map(|m| ("max", m)));
        a.extend(self.nominal().map(|n| ("nominal", real_text(n))));
        a.extend(self.start().map(|s| ("start", s)));
        a
    }

    /// Start value as text, from the physics defaults.
    pub fn start(&self) -> Option<String> {
        let p = Params::default();
        let i = Inputs::default();
        match self.kind {
            Kind::RealParameter { get, .. } => Some(real_text(get(&p))),
            Kind::IntegerParameter { get, .. } | Kind::EnumParameter { get, .. } => Some(get(&p).to_string()),
            Kind::RealInput { get, .. } => Some(real_text(get(&i))),
            Kind::BooleanParameter { get, .. } => Some(get(&p).to_string()),
            _ => None,
        }
    }
}

/// Shortest text that reads back to the same f64.
pub fn real_text(v: f64) -> String {
    format!("{v:?}")
}

macro_rules! input {
    ($vr:literal, $name:literal, $($path:ident).+, $unit:literal, $desc:literal) => {
        Variable {
            vr: $vr,
            name: $name,
            kind: Kind::RealInput { get: |i| i.$($path).+, set: |i, v| i.$($path).+ = v },
            unit: Some($unit),
            display_unit: None,
            description: $desc,
            depends_on: &[],
            min: None,
            max: None,
            needs: Needs::NONE,
            state: None,
        }
    };
}

macro_rules! calculated {
    ($vr:literal, $name:literal, $get:expr, $unit:literal, $display:expr, $desc:literal) => {
        Variable {
            vr: $vr,
            name: $name,
            kind: Kind::RealCalculated($get),
            unit: Some($unit),
            display_unit: $display,
            description: $desc,
            depends_on: &[],
            min: None,
            max: None,
            needs: Needs::NONE,
            state: None,
        }
    };
}

macro_rules! output {
    ($vr:literal, $name:literal, $field:ident, $unit:expr, $display:expr, $deps:expr, $desc:literal) => {
        output!($vr, $name, $field, $unit, $display, $deps, $desc, Needs::FORCES)
    };
    ($vr:literal, $name:literal, $field:ident, $unit:expr, $display:expr, $deps:expr, $desc:literal, $needs:expr) => {
        Variable {
            vr: $vr,
            name: $name,
            kind: Kind::RealOutput(|o| o.$field),
            unit: $unit,
            display_unit: $display,
            description: $desc,
            depends_on: $deps,
            min: None,
            max: None,
            needs: $needs,
            state: None,
        }
    };
}

/// An output that is the integrator's state component `$state`.
macro_rules! state_output {
    ($vr:literal, $name:literal, $field:ident, $unit:expr, $deps:expr, $desc:literal, $state:expr) => {
        Variable {
            vr: $vr,
            name: $name,
            kind: Kind::RealOutput(|o| o.$field),
            unit: $unit,
            display_unit: None,
            description: $desc,
            depends_on: $deps,
            min: None,
            max: None,
            needs: Needs::NONE,
            state: Some($state),
        }
    };
}

/// A continuous state (Model Exchange; in co-simulation it reads the same physical state).
macro_rules! state {
    ($vr:literal, $k:expr) => {
        Variable {
            vr: $vr,
            name: STATES[$k].name,
            kind: Kind::RealState($k),
            unit: STATES[$k].unit,
            display_unit: None,
            description: STATES[$k].description,
            depends_on: &[],
            min: None,
            max: None,
            needs: Needs::NONE,
            state: None,
        }
    };
}

/// The derivative of continuous state `$k`, named `der(<state>)`.
macro_rules! derivative {
    ($vr:literal, $k:expr, $name:literal) => {
        Variable {
            vr: $vr,
            name: $name,
            kind: Kind::RealDerivative($k),
            unit: STATES[$k].derivative_unit,
            display_unit: None,
            description: "derivative of the continuous state",
            depends_on: &[],
            min: None,
            max: None,
            needs: Needs::ALL,
            state: None,
        }
    };
}

const DEG: Option<&str> = Some("deg");
const BAR: Option<&str> = Some("bar");
const ROAD: &[&str] = &["road.zIn", "road.dzIn"];
const HULL_ROAD: &[&str] = &["road.zIn", "road.dzIn", "hull.zIn", "hull.vIn", "hull.aIn"];
const CONTACT: &[&str] = &["road.zIn", "road.dzIn", "hull.zIn", "hull.vIn"];

/// Every variable (docs/variables.md), in value-reference order: the parameters' rows
/// (from `physics::params::PARAMETERS`, where each is declared) and the others', each
/// placed at its value reference.
pub static VARIABLES: &[Variable] = &ALL;

const N: usize = PARAMETERS.len() + OTHERS.len();
static ALL: [Variable; N] = by_value_reference();

/// Each row at its value reference. Value references are declared with their variables and
/// stay with them: the committed model descriptions' references are a ledger
/// (`tests/value-references.txt`) that a test holds them to; a new variable takes the next
/// free reference. Two rows with one reference, or a reference left without a row, do not
/// compile.
const fn by_value_reference() -> [Variable; N] {
    let mut all = [OTHERS[0]; N];
    let mut placed = [false; N];
    let mut k = 0;
    while k < N {
        let row = if k < PARAMETERS.len() { parameter_row(&PARAMETERS[k]) } else { OTHERS[k - PARAMETERS.len()] };
        let vr = row.vr as usize;
        assert!(vr < N && !placed[vr], "two variables declare one value reference, or one lies beyond the table");
        placed[vr] = true;
        all[vr] = row;
        k += 1;
    }
    all
}

/// A parameter's row: its accessors and the bounds its description declares (its own, else
/// the range `validate` holds it to).
const fn parameter_row(p: &Parameter) -> Variable {
    let kind = match p.kind {
        ParamKind::Real { get, set } => Kind::RealParameter { get, set },
        ParamKind::Integer { get, set } => Kind::IntegerParameter { get, set },
        ParamKind::Enum { get, set, type_name } => Kind::EnumParameter { get, set, declared_type: type_name },
        ParamKind::Boolean { get, set } => Kind::BooleanParameter { get, set },
    };
    let (min, max) = match (p.limits, p.range) {
        (Some((lo, hi)), _) | (None, Some((lo, hi, _))) => (Some(lo), Some(hi)),
        (None, None) => (None, None),
    };
    Variable { vr: p.vr, name: p.name, kind, unit: p.unit, display_unit: p.display_unit, description: p.description, depends_on: &[], min, max, needs: Needs::NONE, state: None }
}

/// Every variable but the parameters (those are `physics::params::PARAMETERS`).
const OTHERS: &[Variable] = &[
    input!(42, "road.zIn", road.z, "m", "road height under the wheel when road.profile = input"),
    input!(43, "road.dzIn", road.dz, "m/s", "rate of road.zIn (used by the contact damping)"),
    input!(44, "hull.zIn", hull.z, "m", "hull vertical displacement at the pivot when coupling = hullDriven"),
    input!(45, "hull.vIn", hull.v, "m/s", "hull vertical velocity at the pivot when coupling = hullDriven"),
    input!(46, "hull.aIn", hull.a, "m/s2", "hull vertical acceleration at the pivot when coupling = hullDriven"),
    calculated!(47, "static.armAngle", |c| c.statics.arm_angle, "rad", DEG, "static arm angle theta_s"),
    calculated!(48, "static.gasPressure", |c| c.statics.gas_pressure, "Pa", BAR, "absolute gas pressure at theta_s"),
    calculated!(49, "static.wheelLoad", |c| c.statics.wheel_load, "N", None, "static wheel load M g"),
    calculated!(50, "equiv.stiffness", |c| c.equivalent.stiffness, "N/m", None, "equivalent vertical wheel rate k_eq at theta_s"),
    calculated!(51, "equiv.dampingBump", |c| c.equivalent.damping_bump, "N.s/m", None, "equivalent vertical damping in bump"),
    calculated!(52, "equiv.dampingRebound", |c| c.equivalent.damping_rebound, "N.s/m", None, "equivalent vertical damping in rebound"),
    calculated!(53, "equiv.naturalFrequency", |c| c.equivalent.natural_frequency, "Hz", None, "hull natural frequency of the equivalent model, sqrt(k_eq/Ms)/2pi"),
    state_output!(54, "hull.z", hull_z, Some("m"), &["hull.zIn"], "hull (sprung mass CG) vertical displacement from static", station::Z),
    state_output!(55, "hull.v", hull_v, Some("m/s"), &["hull.vIn"], "hull vertical velocity", station::ZD),
    output!(56, "hull.a", hull_a, Some("m/s2"), None, HULL_ROAD, "hull vertical acceleration"),
    output!(57, "arm.angle", arm_angle, Some("rad"), DEG, &[], "arm angle theta", Needs::NONE),
    output!(58, "arm.angularVelocity", arm_angular_velocity, Some("rad/s"), None, &[], "arm angular velocity", Needs::NONE),
    output!(59, "wheel.z", wheel_z, Some("m"), None, &["hull.zIn"], "wheel centre vertical displacement from static", Needs::NONE),
    output!(60, "wheel.travel", wheel_travel, Some("m"), None, &["hull.zIn"], "wheel centre relative to the hull from static, positive in bump", Needs::NONE),
    output!(61, "hsu.length", hsu_length, Some("m"), None, &[], "strut length l"),
    output!(62, "hsu.velocity", hsu_velocity, Some("m/s"), None, &[], "strut velocity"),
    output!(63, "hsu.gasPressure", hsu_gas_pressure, Some("Pa"), BAR, &[], "absolute gas pressure"),
    output!(64, "hsu.gasVolume", hsu_gas_volume, Some("m3"), None, &[], "gas volume"),
    output!(65, "hsu.force", hsu_force, Some("N"), None, &[], "strut force F_s (gas + damper), positive extending"),
    output!(66, "hsu.wheelRate", hsu_wheel_rate, Some("N/m"), None, &[], "slope of the static vertical wheel-load curve at the current arm angle", Needs::RATE),
    output!(67, "track.force", track_force, Some("N"), None, CONTACT, "contact force on the wheel, upward"),
    Variable {
        vr: 68,
        name: "track.inContact",
        kind: Kind::BooleanOutput(|o| o.track_in_contact),
        unit: None,
        display_unit: None,
        description: "true while the contact force is positive",
        depends_on: CONTACT,
        min: None,
        max: None,
        needs: Needs::FORCES,
        state: None,
    },
    output!(69, "stop.torque", stop_torque, Some("N.m"), None, &[], "stop torque on the arm, positive in the +theta sense"),
    output!(70, "road.z", road_z, Some("m"), None, &["road.zIn"], "road height actually applied"),
    output!(71, "road.dz", road_dz, Some("m/s"), None, ROAD, "road rate actually applied"),
    output!(72, "hull.force", hull_force, Some("N"), None, HULL_ROAD, "vertical load of the station on the hull at the pivot"),
    output!(73, "hull.forceX", hull_force_x, Some("N"), None, HULL_ROAD, "horizontal load of the station on the hull at the pivot"),
    output!(74, "hull.moment", hull_moment, Some("N.m"), None, HULL_ROAD, "moment of the station on the hull about the pivot, nose-up positive"),
    output!(75, "ride.aw", ride_aw, Some("m/s2"), None, &[], "hull acceleration weighted with ISO 2631-1 Wk", Needs::RIDE),
    output!(76, "ride.awRms", ride_aw_rms, Some("m/s2"), None, &[], "running r.m.s. of ride.aw since the start", Needs::RIDE),
    output!(77, "ride.vdv", ride_vdv, Some("m/s1.75"), None, &[], "vibration dose value of ride.aw since the start", Needs::RIDE),
    output!(78, "ride.absorbedPower", ride_absorbed_power, Some("W"), None, &[], "vertical absorbed power (6-watt criterion), running mean since the start", Needs::RIDE),
    output!(79, "energy.mechanical", energy_mechanical, Some("J"), None, CONTACT, "kinetic + gravity + gas + contact + stop energy", Needs::ENERGY),
    state_output!(80, "energy.dissipated", energy_dissipated, Some("J"), &[], "work dissipated by the damper, the contact and the stops", station::E_DISS),
    state_output!(81, "energy.externalWork", energy_external_work, Some("J"), &[], "work done on the station by the road (and in hullDriven by the hull)", station::W_EXT),
    state!(82, 0),
    state!(83, 1),
    state!(84, 2),
    state!(85, 3),
    state!(86, 4),
    state!(87, 5),
    state!(88, 6),
    state!(89, 7),
    state!(90, 8),
    state!(91, 9),
    state!(92, 10),
    state!(93, 11),
    state!(94, 12),
    state!(95, 13),
    state!(96, 14),
    state!(97, 15),
    state!(98, 16),
    state!(99, 17),
    state!(100, 18),
    state!(101, 19),
    state!(102, 20),
    state!(103, 21),
    output!(
        104,
        "hull.force0",
        hull_force0,
        Some("N"),
        None,
        CONTACT,
        "hull.force at zero pivot acceleration: hull.force = hull.force0 + hull.forceSlope * hull.aIn (no direct feedthrough)"
    ),
    output!(105, "hull.forceX0", hull_force_x0, Some("N"), None, CONTACT, "hull.forceX at zero pivot acceleration"),
    output!(106, "hull.moment0", hull_moment0, Some("N.m"), None, CONTACT, "hull.moment at zero pivot acceleration"),
    output!(
        107,
        "hull.forceSlope",
        hull_force_slope,
        Some("kg"),
        None,
        &[],
        "derivative of hull.force with respect to the pivot's vertical acceleration (the arm and wheel inertia the hull feels)"
    ),
    output!(108, "hull.forceXSlope", hull_force_x_slope, Some("kg"), None, &[], "derivative of hull.forceX with respect to the pivot's vertical acceleration"),
    output!(
        109,
        "hull.momentSlope",
        hull_moment_slope,
        Some("kg.m"),
        None,
        &[],
        "derivative of hull.moment with respect to the pivot's vertical acceleration (0: the moment is the strut's and the stop's)"
    ),
    derivative!(112, 0, "der(state.hull.z)"),
    derivative!(113, 1, "der(state.hull.v)"),
    derivative!(114, 2, "der(state.arm.angle)"),
    derivative!(115, 3, "der(state.arm.angularVelocity)"),
    derivative!(116, 4, "der(state.unsprung.z)"),
    derivative!(117, 5, "der(state.unsprung.v)"),
    derivative!(118, 6, "der(state.energy.dissipated)"),
    derivative!(119, 7, "der(state.energy.externalWork)"),
    derivative!(120, 8, "der(state.ride.wk1.re)"),
    derivative!(121, 9, "der(state.ride.wk1.im)"),
    derivative!(122, 10, "der(state.ride.wk2.re)"),
    derivative!(123, 11, "der(state.ride.wk2.im)"),
    derivative!(124, 12, "der(state.ride.wk3.re)"),
    derivative!(125, 13, "der(state.ride.wk3.im)"),
    derivative!(126, 14, "der(state.ride.wk4.re)"),
    derivative!(127, 15, "der(state.ride.wk4.im)"),
    derivative!(128, 16, "der(state.ride.ap1)"),
    derivative!(129, 17, "der(state.ride.ap2.re)"),
    derivative!(130, 18, "der(state.ride.ap2.im)"),
    derivative!(131, 19, "der(state.ride.aw2Integral)"),
    derivative!(132, 20, "der(state.ride.aw4Integral)"),
    derivative!(133, 21, "der(state.ride.ap2Integral)"),
];

/// Whether the station follows derivatives of its inputs over a step (road.zIn's first,
/// hull.aIn's with coupling.order = 2): `Model::INTERPOLATES_INPUTS` and the description's
/// canInterpolateInputs.
pub const INTERPOLATES_INPUTS: bool = true;

/// Items of an enumeration type: (name, value, description).
pub type EnumItems = &'static [(&'static str, i32, &'static str)];

/// The enumeration types (docs/variables.md).
pub static ENUMERATIONS: &[(&str, EnumItems)] = &[
    ("Model", &[("trailingArm", 1, "2-DOF model on the real trailing-arm kinematics"), ("equivalentVertical", 2, "2-DOF quarter vehicle with the equivalent vertical spring")]),
    ("Coupling", &[("freeHull", 1, "hull vertical motion is a state"), ("hullDriven", 2, "hull motion at the pivot is an input")]),
    (
        "RoadProfile",
        &[
            ("input", 0, "road.zIn"),
            ("sine", 1, "sine road"),
            ("bump", 2, "(1 - cos) bump"),
            ("random", 3, "ISO 8608 random road"),
            ("halfRound", 4, "half-round obstacle of radius road.bumpHeight, met by the wheel's envelope"),
            ("measured", 5, "a measured profile, the CSV file terrain/track<road.track>.csv among the FMU's resources (docs/model.md §12)"),
        ],
    ),
    ("SolverMethod", &[("adaptive", 1, "error-controlled Dormand-Prince 5(4)"), ("fixedStep", 2, "classical RK4 at solver.fixedStep")]),
];

/// The row of a value reference.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    // the rows stand in value-reference order (checked at compile time above)
    VARIABLES.get(vr as usize)
}

/// The value reference of a name.
pub fn vr_of(name: &str) -> Option<u32> {
    VARIABLES.iter().find(|v| v.name == name).map(|v| v.vr)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each continuous state has its row and its derivative's row, `der(<name>)`.
    #[test]
    fn every_state_has_its_derivative() {
        for (k, st) in STATES.iter().enumerate() {
            let state = VARIABLES.iter().filter(|v| matches!(v.kind, Kind::RealState(i) if i == k)).count();
            let der: Vec<&Variable> = VARIABLES.iter().filter(|v| matches!(v.kind, Kind::RealDerivative(i) if i == k)).collect();
            assert_eq!(state, 1, "{}", st.name);
            assert_eq!(der.len(), 1, "{}", st.name);
            assert_eq!(der[0].name, format!("der({})", st.name));
        }
    }

    /// The inputs stand together in the table (fmi2DoStep checks that run only).
    #[test]
    fn inputs_are_contiguous() {
        let idx: Vec<usize> = VARIABLES.iter().enumerate().filter(|(_, v)| matches!(v.kind, Kind::RealInput { .. })).map(|(i, _)| i).collect();
        assert_eq!(idx.len(), 5);
        assert!(idx.windows(2).all(|w| w[1] == w[0] + 1));
    }
}
