//! Parameters of one station (docs/variables.md) and their validation (docs/model.md §13).
//!
//! `Params` holds the values exactly as a user set them. Enumerations are kept as raw
//! integers so that an out-of-range value set through the FMI layer can be refused with a
//! message instead of being silently mapped. `Params::default()` is the single source of
//! the default values; the FMI variable table reads its start values from it.

use super::num::G;
use std::fmt;

/// Which equations of motion run (docs/model.md §3, §5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    TrailingArm = 1,
    EquivalentVertical = 2,
}

/// How the hull is treated (docs/model.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coupling {
    /// Hull vertical motion is a state; the station carries the hull's share of weight.
    FreeHull = 1,
    /// Hull motion at the pivot is an input; the station reports its loads on the hull.
    HullDriven = 2,
}

/// Road excitation under the wheel (docs/model.md §12).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RoadProfile {
    Input = 0,
    Sine = 1,
    Bump = 2,
    Random = 3,
    HalfRound = 4,
    Measured = 5,
}

/// Integration method (docs/variables.md, `solver.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverMethod {
    Adaptive = 1,
    FixedStep = 2,
}

/// How a parameter's value is held in [`Params`]: its type, getter and setter.
#[derive(Clone, Copy)]
pub enum ParamKind {
    Real {
        get: fn(&Params) -> f64,
        set: fn(&mut Params, f64),
    },
    Integer {
        get: fn(&Params) -> i32,
        set: fn(&mut Params, i32),
    },
    /// an enumeration, held as its raw integer, with its type's name (docs/variables.md)
    Enum {
        get: fn(&Params) -> i32,
        set: fn(&mut Params, i32),
        type_name: &'static str,
    },
    Boolean {
        get: fn(&Params) -> bool,
        set: fn(&mut Params, bool),
    },
}

/// One parameter, declared once: its value reference and variable name, the field that
/// holds it and its default, its unit (and the unit importers show), the range
/// [`Params::validate`] holds a real to (with the unit its messages name), other bounds
/// the model description declares, and its description. The FMI layer's variable table,
/// both model descriptions, the FMU state and docs/variables.md follow from this list.
#[derive(Clone, Copy)]
pub struct Parameter {
    pub vr: u32,
    pub name: &'static str,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// (min, max, the unit as messages name it): refused outside it by `validate`
    pub range: Option<(f64, f64, &'static str)>,
    /// bounds the description declares where another rule of `validate` holds the value
    pub limits: Option<(f64, f64)>,
    pub description: &'static str,
    pub kind: ParamKind,
}

/// `Params`, its `Default`, its FMU-state persistence and [`PARAMETERS`] from one list.
macro_rules! parameters {
    ($( ($vr:literal, $name:literal, $field:ident, $kind:ident $(($ty:literal))?, $default:expr, $unit:expr, $display:expr, $range:expr, $limits:expr, $desc:literal) ),* $(,)?) => {
        /// Raw parameter values in SI units (angles in rad, pressures in Pa), in the order of
        /// [`PARAMETERS`], which is also their order in an FMU state.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params {
            $( pub $field: parameters!(@type $kind), )*
        }

        impl Default for Params {
            /// The defaults (docs/variables.md).
            fn default() -> Self {
                Params { $( $field: $default, )* }
            }
        }

        // FMU states: every parameter, in the struct's order.
        fmu_common::persist_fields!(Params { $($field),* });

        /// Every parameter (docs/variables.md), in the order of `Params`' fields.
        pub const PARAMETERS: &[Parameter] = &[
            $( Parameter { vr: $vr, name: $name, unit: $unit, display_unit: $display, range: $range, limits: $limits, description: $desc, kind: parameters!(@kind $kind $(($ty))?, $field) }, )*
        ];
    };
    (@type Real) => { f64 };
    (@type Integer) => { i32 };
    (@type Enum) => { i32 };
    (@type Boolean) => { bool };
    (@kind Real, $f:ident) => { ParamKind::Real { get: |p| p.$f, set: |p, v| p.$f = v } };
    (@kind Integer, $f:ident) => { ParamKind::Integer { get: |p| p.$f, set: |p, v| p.$f = v } };
    (@kind Enum($ty:literal), $f:ident) => { ParamKind::Enum { get: |p| p.$f, set: |p, v| p.$f = v, type_name: $ty } };
    (@kind Boolean, $f:ident) => { ParamKind::Boolean { get: |p| p.$f, set: |p, v| p.$f = v } };
}

// (vr, name, field, type, default, unit, display unit, range (min, max, unit in messages),
// description bounds, description). The ranges are the physical signs and orders of
// docs/model.md §13 widened to bounds that keep every quantity the model computes a finite
// number in double precision: a hundred times beyond any tracked vehicle in both directions
// (a 1 mm to 10 m arm, 1 kg to 1000 t of hull), so that only a mistaken or corrupted value
// is refused. The solver's two settings are held to their ranges only where their solver
// runs (`validate`). The model descriptions declare the ranges as the variables' min and max.
parameters! {
    (0, "hull.mass", hull_mass, Real, 3700.0, Some("kg"), None, Some((1.0, 1e6, "kg")), None, "sprung-mass share of this station"),
    (1, "wheel.mass", wheel_mass, Real, 180.0, Some("kg"), None, Some((0.1, 1e5, "kg")), None, "road wheel with hub (point mass at the wheel centre)"),
    (2, "wheel.radius", wheel_radius, Real, 0.35, Some("m"), None, Some((1e-3, 10.0, "m")), None, "road-wheel radius R"),
    (3, "arm.mass", arm_mass, Real, 90.0, Some("kg"), None, Some((0.1, 1e5, "kg")), None, "road-arm mass"),
    (4, "arm.length", arm_length, Real, 0.5, Some("m"), None, Some((1e-3, 10.0, "m")), None, "pivot to wheel centre, L"),
    (5, "arm.cgDistance", arm_cg_distance, Real, 0.25, Some("m"), None, Some((1e-3, 10.0, "m")), None, "pivot to arm centre of mass, Lc"),
    (6, "arm.inertia", arm_inertia, Real, 2.0, Some("kg.m2"), None, Some((1e-4, 1e5, "kg·m²")), None, "arm moment of inertia about its centre of mass"),
    (7, "arm.bumpStopAngle", bump_stop_angle, Real, (-10.0f64).to_radians(), Some("rad"), Some("deg"), Some((-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2, "rad (−90°…90°: the arm trails its pivot)")), None, "arm angle below which the bump stop acts"),
    (8, "arm.reboundStopAngle", rebound_stop_angle, Real, 50.0f64.to_radians(), Some("rad"), Some("deg"), Some((-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2, "rad (−90°…90°: the arm trails its pivot)")), None, "arm angle above which the rebound stop acts; also the HSU charging position"),
    (9, "stop.stiffness", stop_stiffness, Real, 5e6, Some("N.m/rad"), None, Some((1.0, 1e12, "N·m/rad")), None, "rubber stop stiffness on the arm angle"),
    (10, "stop.damping", stop_damping, Real, 2e4, Some("N.m.s/rad"), None, Some((0.0, 1e9, "N·m·s/rad")), None, "rubber stop damping on the arm angle"),
    (11, "hsu.crankRadius", crank_radius, Real, 0.15, Some("m"), None, Some((1e-3, 10.0, "m")), None, "pivot to crank point B, r"),
    (12, "hsu.crankAngle", crank_angle, Real, -std::f64::consts::FRAC_PI_2, Some("rad"), Some("deg"), Some((-std::f64::consts::TAU, std::f64::consts::TAU, "rad (−360°…360°)")), None, "angle of the crank PB from the arm, gamma"),
    (13, "hsu.mountX", mount_x, Real, 0.55, Some("m"), None, Some((-10.0, 10.0, "m")), None, "HSU cylinder mount A, x from the pivot (forward)"),
    (14, "hsu.mountZ", mount_z, Real, 0.13, Some("m"), None, Some((-10.0, 10.0, "m")), None, "HSU cylinder mount A, z from the pivot (up)"),
    (15, "hsu.pistonDiameter", piston_diameter, Real, 0.09, Some("m"), None, Some((1e-3, 1.0, "m")), None, "piston diameter D"),
    (16, "hsu.chargePressure", charge_pressure, Real, 110e5, Some("Pa"), Some("bar"), Some((1e3, 1e10, "Pa")), None, "absolute gas charging pressure at full rebound"),
    (17, "hsu.chargeVolume", charge_volume, Real, 1.2e-3, Some("m3"), None, Some((1e-7, 1.0, "m³")), None, "gas volume at full rebound"),
    (18, "hsu.polytropicIndex", polytropic_index, Real, 1.4, None, None, None, Some((1.0, 2.0)), "polytropic index n of the gas"),
    (19, "hsu.atmosphericPressure", atmospheric_pressure, Real, 101325.0, Some("Pa"), Some("bar"), Some((1e3, 1e6, "Pa")), None, "atmospheric pressure acting on the piston's rod side"),
    (20, "hsu.dampingBump", damping_bump, Real, 1.5e5, Some("N.s/m"), None, Some((0.0, 1e9, "N·s/m")), None, "equivalent viscous damping along the strut while it shortens"),
    (21, "hsu.dampingRebound", damping_rebound, Real, 1.5e5, Some("N.s/m"), None, Some((0.0, 1e9, "N·s/m")), None, "equivalent viscous damping along the strut while it lengthens"),
    (22, "track.stiffness", track_stiffness, Real, 2e6, Some("N/m"), None, Some((1.0, 1e12, "N/m")), None, "radial stiffness of road-wheel rubber and track pad"),
    (23, "track.damping", track_damping, Real, 2e3, Some("N.s/m"), None, Some((0.0, 1e9, "N·s/m")), None, "damping of road-wheel rubber and track pad"),
    (24, "g", g, Real, 9.80665, Some("m/s2"), None, Some((0.1, 100.0, "m/s²")), None, "gravitational acceleration"),
    (25, "model", model, Enum("Model"), Model::TrailingArm as i32, None, None, None, None, "equations of motion: trailing arm or equivalent vertical spring"),
    (26, "coupling", coupling, Enum("Coupling"), Coupling::FreeHull as i32, None, None, None, None, "hull as a free mass, or hull motion given as input"),
    (27, "road.profile", road_profile, Enum("RoadProfile"), RoadProfile::Bump as i32, None, None, None, None, "road excitation under the wheel"),
    (28, "road.speed", road_speed, Real, 5.0, Some("m/s"), None, Some((0.0, 200.0, "m/s")), None, "vehicle speed"),
    (29, "road.start", road_start, Real, 2.0, Some("m"), None, Some((-1e7, 1e7, "m")), None, "distance to the start of the profile"),
    (30, "road.offset", road_offset, Real, 0.0, Some("m"), None, Some((-1e7, 1e7, "m")), None, "station position ahead of the vehicle reference point"),
    (31, "road.amplitude", road_amplitude, Real, 0.05, Some("m"), None, Some((-10.0, 10.0, "m")), None, "sine road amplitude"),
    (32, "road.wavelength", road_wavelength, Real, 5.0, Some("m"), None, Some((1e-3, 1e6, "m")), None, "sine road wavelength"),
    (33, "road.bumpHeight", road_bump_height, Real, 0.1, Some("m"), None, Some((-10.0, 10.0, "m")), None, "height of the (1 - cos) bump"),
    (34, "road.bumpLength", road_bump_length, Real, 1.0, Some("m"), None, Some((1e-3, 1e6, "m")), None, "length of the (1 - cos) bump"),
    (35, "road.isoClass", road_iso_class, Integer, 4, None, None, None, Some((1.0, 8.0)), "ISO 8608 road class of the random road, 1 to 8 = A to H"),
    (36, "road.seed", road_seed, Integer, 1, None, None, None, None, "seed of the random road's phases (SplitMix64)"),
    (110, "road.rmsElevation", road_rms_elevation, Real, 0.0, Some("m"), None, Some((0.0, 10.0, "m")), None, "random road: RMS elevation of its wavelengths up to 60 ft (18.288 m); > 0 rescales the ISO 8608 spectrum to it and road.isoClass is ignored; 0 keeps the class"),
    (111, "wheel.envelope", wheel_envelope, Boolean, false, None, None, None, None, "the contact follows the geometric envelope of the road wheel (a disc of radius wheel.radius) over the profile rather than the point under its centre; halfRound always uses it"),
    (37, "init.hullOffset", init_hull_offset, Real, 0.0, Some("m"), None, Some((-10.0, 10.0, "m")), None, "initial hull displacement from equilibrium (the station moves with it)"),
    (38, "init.hullVelocity", init_hull_velocity, Real, 0.0, Some("m/s"), None, Some((-100.0, 100.0, "m/s")), None, "initial hull velocity (the station moves with it)"),
    (39, "solver.method", solver_method, Enum("SolverMethod"), SolverMethod::Adaptive as i32, None, None, None, None, "integration method"),
    (40, "solver.relTol", solver_rel_tol, Real, 1e-6, None, None, Some((REL_TOL_RANGE.0, REL_TOL_RANGE.1, "")), None, "relative tolerance of the adaptive solver when the importer sets none"),
    (41, "solver.fixedStep", solver_fixed_step, Real, 1e-4, Some("s"), None, Some((MIN_FIXED_STEP, 10.0, "s")), None, "step of the fixed-step RK4 solver"),
    (134, "coupling.order", coupling_order, Integer, 2, None, None, None, Some((1.0, 2.0)), "coupling = hullDriven: the pivot's acceleration over a communication step; 1 holds hull.aIn (first order in the step), 2 extends it linearly, along the input derivative the importer gives where it gives one, otherwise through its values at the last two communication points (second order)"),
    (135, "road.track", road_track, Integer, 1, None, None, None, Some((1.0, 2.0)), "random road on two tracks: 1 = the left track (the reference), 2 = the right track, road.trackSpacing to its right, whose profile is coherent with the left's as on an isotropic surface"),
    (136, "road.trackSpacing", road_track_spacing, Real, 0.0, Some("m"), None, Some((0.0, 100.0, "m")), None, "random road on two tracks: the lateral distance between the tracks' centre lines; 0 puts both on one profile"),
}

/// A refused parameter: which variable, its value, and the rule it breaks.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// "parameter", or "input" for an input checked at initialisation
    pub what: &'static str,
    pub name: &'static str,
    pub value: f64,
    pub rule: String,
}

impl ParamError {
    /// A refused input value (checked with the parameters at initialisation).
    pub fn input(name: &'static str, value: f64, rule: impl Into<String>) -> ParamError {
        ParamError { what: "input", name, value, rule: rule.into() }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {} = {} is refused: {}", self.what, self.name, G(self.value), self.rule)
    }
}

impl std::error::Error for ParamError {}

pub(crate) fn refuse(name: &'static str, value: f64, rule: impl Into<String>) -> ParamError {
    ParamError { what: "parameter", name, value, rule: rule.into() }
}

/// Every parameter refused in one validation, in the order of the variable table's rules.
/// Never empty.
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal(pub Vec<ParamError>);

impl Refusal {
    /// The first refused parameter.
    pub fn first(&self) -> &ParamError {
        &self.0[0]
    }

    /// The names of the refused parameters.
    pub fn names(&self) -> Vec<&'static str> {
        self.0.iter().map(|e| e.name).collect()
    }
}

impl From<ParamError> for Refusal {
    fn from(e: ParamError) -> Refusal {
        Refusal(vec![e])
    }
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let [one] = self.0.as_slice() {
            return write!(f, "{one}");
        }
        write!(f, "{} values are refused:", self.0.len())?;
        for (k, e) in self.0.iter().enumerate() {
            write!(f, "{} {} {} = {}: {}", if k == 0 { "" } else { ";" }, e.what, e.name, G(e.value), e.rule)?;
        }
        Ok(())
    }
}

impl std::error::Error for Refusal {}

/// The accepted range of the adaptive solver's relative tolerance (`solver.relTol` and the
/// fmi2SetupExperiment tolerance). Below 1e-12 the error estimates of a 5th-order step
/// drown in the rounding of double precision (the absolute tolerances, nominal × rtol,
/// reach 1e-14 m); above 1e-2 the step control no longer resolves the wheel-hop mode and
/// the solution is not an approximation of the model any more.
pub const REL_TOL_RANGE: (f64, f64) = (1e-12, 1e-2);

/// The smallest `solver.fixedStep` (s): 10⁷ RK4 steps per simulated second, about a second
/// of CPU per simulated second. The model's fastest modes (a stop or the track at extreme
/// stiffness) stay below 10⁵ rad/s, which RK4 resolves with steps of 10⁻⁶ s; a smaller
/// step buys nothing but run time.
pub const MIN_FIXED_STEP: f64 = 1e-7;

/// A fixed step must advance time by at least this many units in the last place of the
/// largest time of the run: below that, the rounding of t + h makes the steps unequal
/// by more than 0.1 % and, far enough below, time stops advancing.
pub const MIN_STEP_ULPS: f64 = 1024.0;

/// The spacing of doubles at t (one unit in the last place).
pub fn ulp(t: f64) -> f64 {
    let a = t.abs().max(f64::MIN_POSITIVE);
    f64::from_bits(a.to_bits() + 1) - a
}

/// The time-resolution rule for a fixed step over a run reaching |t| = `t_max`.
pub fn fixed_step_resolution(step: f64, t_max: f64) -> Option<ParamError> {
    let floor = MIN_STEP_ULPS * ulp(t_max);
    (step < floor).then(|| {
        refuse(
            "solver.fixedStep",
            step,
            format!(
                "at t = {} s the spacing of doubles is {} s; a fixed step must be at least {} times that ({} s), or time stops advancing",
                G(t_max),
                G(ulp(t_max)),
                MIN_STEP_ULPS,
                G(floor)
            ),
        )
    })
}

/// The enumerations of a validated parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modes {
    pub model: Model,
    pub coupling: Coupling,
    pub road: RoadProfile,
    pub solver: SolverMethod,
}

impl Params {
    /// Every real parameter with its variable name and its range, in declaration order.
    fn reals(&self) -> impl Iterator<Item = (&'static str, f64, Option<(f64, f64, &'static str)>)> + '_ {
        PARAMETERS.iter().filter_map(move |p| match p.kind {
            ParamKind::Real { get, .. } => Some((p.name, get(self), p.range)),
            _ => None,
        })
    }

    /// The rules of docs/model.md §13 that concern single values and their order, all of them: every
    /// refused parameter is reported, not only the first. The rules that need the geometry
    /// (stops inside the mechanism's travel, gas volume inside the travel, static
    /// equilibrium) are checked when the station is built (`Config::new`), once these pass.
    pub fn validate(&self) -> Result<Modes, Refusal> {
        let mut errors = vec![];
        let mut bad = |e: ParamError| errors.push(e);
        let finite = |name: &str| self.reals().any(|(n, v, _)| n == name && v.is_finite());
        for (name, v, _) in self.reals() {
            if !v.is_finite() {
                bad(refuse(name, v, "must be a finite number"));
            }
        }
        let positive = [
            ("hull.mass", self.hull_mass, "a mass must be > 0 kg"),
            ("wheel.mass", self.wheel_mass, "a mass must be > 0 kg"),
            ("arm.mass", self.arm_mass, "a mass must be > 0 kg"),
            ("arm.inertia", self.arm_inertia, "an inertia must be > 0 kg·m²"),
            ("wheel.radius", self.wheel_radius, "a radius must be > 0 m"),
            ("arm.length", self.arm_length, "a length must be > 0 m"),
            ("arm.cgDistance", self.arm_cg_distance, "a length must be > 0 m"),
            ("hsu.crankRadius", self.crank_radius, "a radius must be > 0 m"),
            ("hsu.pistonDiameter", self.piston_diameter, "a diameter (piston area) must be > 0 m"),
            ("hsu.chargeVolume", self.charge_volume, "a volume must be > 0 m³"),
            ("stop.stiffness", self.stop_stiffness, "a stiffness must be > 0 N·m/rad"),
            ("track.stiffness", self.track_stiffness, "a stiffness must be > 0 N/m"),
            ("hsu.atmosphericPressure", self.atmospheric_pressure, "a pressure must be > 0 Pa"),
            ("g", self.g, "gravity must be > 0 m/s²"),
            ("road.wavelength", self.road_wavelength, "a wavelength must be > 0 m"),
            ("road.bumpLength", self.road_bump_length, "a bump length must be > 0 m"),
        ];
        for (name, v, rule) in positive {
            if v <= 0.0 {
                bad(refuse(name, v, rule));
            }
        }
        let non_negative =
            [("stop.damping", self.stop_damping), ("hsu.dampingBump", self.damping_bump), ("hsu.dampingRebound", self.damping_rebound), ("track.damping", self.track_damping)];
        for (name, v) in non_negative {
            if v < 0.0 {
                bad(refuse(name, v, "a damping coefficient must be >= 0"));
            }
        }
        if self.road_speed < 0.0 {
            bad(refuse("road.speed", self.road_speed, "the speed must be >= 0 m/s"));
        }
        if finite("hsu.polytropicIndex") && !(1.0..=2.0).contains(&self.polytropic_index) {
            bad(refuse("hsu.polytropicIndex", self.polytropic_index, "must satisfy 1 <= n <= 2"));
        }
        if self.charge_pressure <= self.atmospheric_pressure && self.atmospheric_pressure > 0.0 && finite("hsu.atmosphericPressure") {
            bad(refuse(
                "hsu.chargePressure",
                self.charge_pressure,
                format!("the absolute charge pressure must exceed hsu.atmosphericPressure = {} Pa (pressures are in Pa: 110 bar is 1.1e7)", G(self.atmospheric_pressure)),
            ));
        }
        if self.bump_stop_angle >= self.rebound_stop_angle && finite("arm.reboundStopAngle") {
            bad(refuse("arm.bumpStopAngle", self.bump_stop_angle, format!("must be < arm.reboundStopAngle = {} rad", G(self.rebound_stop_angle))));
        }
        // the ranges, for the values no sharper rule above has refused already
        for (name, v, range) in self.reals() {
            let Some((lo, hi, unit)) = range else { continue };
            if v.is_finite() && !errors.iter().any(|e| e.name == name) && !(lo..=hi).contains(&v) && !name.starts_with("solver.") {
                errors.push(refuse(name, v, format!("must lie in [{}, {}] {unit}, the range this model is built for", G(lo), G(hi))));
            }
        }
        let mut bad = |e: ParamError| errors.push(e);
        // each solver's setting is held to its range only where that solver runs
        let (lo, hi) = REL_TOL_RANGE;
        if !finite("solver.relTol") {
        } else if !(self.solver_rel_tol > 0.0) {
            bad(refuse("solver.relTol", self.solver_rel_tol, "a tolerance must be > 0"));
        } else if self.solver_method == SolverMethod::Adaptive as i32 && !(lo..=hi).contains(&self.solver_rel_tol) {
            bad(refuse("solver.relTol", self.solver_rel_tol, format!("the relative tolerance must lie in [{}, {}]", G(lo), G(hi))));
        }
        if !finite("solver.fixedStep") {
        } else if !(self.solver_fixed_step > 0.0) {
            bad(refuse("solver.fixedStep", self.solver_fixed_step, "a step size must be > 0 s"));
        } else if self.solver_method == SolverMethod::FixedStep as i32 && self.solver_fixed_step < MIN_FIXED_STEP {
            bad(refuse(
                "solver.fixedStep",
                self.solver_fixed_step,
                format!("a fixed step must be >= {} s (10⁷ steps per simulated second; the model's fastest modes need no smaller step)", G(MIN_FIXED_STEP)),
            ));
        }
        if !(1..=2).contains(&self.coupling_order) {
            bad(refuse("coupling.order", self.coupling_order as f64, "must be 1 (hull.aIn held over a communication step) or 2 (extrapolated linearly)"));
        }
        if !(1..=2).contains(&self.road_track) {
            bad(refuse("road.track", self.road_track as f64, "must be 1 (the left track) or 2 (the right track)"));
        }
        if !(1..=8).contains(&self.road_iso_class) {
            bad(refuse("road.isoClass", self.road_iso_class as f64, "must be 1…8 (ISO 8608 classes A…H)"));
        }
        let model = match self.model {
            1 => Some(Model::TrailingArm),
            2 => Some(Model::EquivalentVertical),
            v => {
                bad(refuse("model", v as f64, "must be trailingArm (1) or equivalentVertical (2)"));
                None
            }
        };
        let coupling = match self.coupling {
            1 => Some(Coupling::FreeHull),
            2 => Some(Coupling::HullDriven),
            v => {
                bad(refuse("coupling", v as f64, "must be freeHull (1) or hullDriven (2)"));
                None
            }
        };
        let road = match self.road_profile {
            0 => Some(RoadProfile::Input),
            1 => Some(RoadProfile::Sine),
            2 => Some(RoadProfile::Bump),
            3 => Some(RoadProfile::Random),
            4 => Some(RoadProfile::HalfRound),
            5 => Some(RoadProfile::Measured),
            v => {
                bad(refuse("road.profile", v as f64, "must be input (0), sine (1), bump (2), random (3), halfRound (4) or measured (5)"));
                None
            }
        };
        if road == Some(RoadProfile::HalfRound) && !(self.road_bump_height > 0.0) {
            bad(refuse("road.bumpHeight", self.road_bump_height, "the half-round's radius must be > 0 m (road.profile = halfRound)"));
        }
        if road == Some(RoadProfile::Input) && self.wheel_envelope {
            bad(refuse("wheel.envelope", 1.0, "needs a built-in profile: the road ahead of road.zIn is not known (road.profile = input)"));
        }
        let solver = match self.solver_method {
            1 => Some(SolverMethod::Adaptive),
            2 => Some(SolverMethod::FixedStep),
            v => {
                bad(refuse("solver.method", v as f64, "must be adaptive (1) or fixedStep (2)"));
                None
            }
        };
        match (model, coupling, road, solver) {
            (Some(model), Some(coupling), Some(road), Some(solver)) if errors.is_empty() => Ok(Modes { model, coupling, road, solver }),
            _ => Err(Refusal(errors)),
        }
    }
}
