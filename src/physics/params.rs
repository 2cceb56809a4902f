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
}

/// Integration method (docs/variables.md, `solver.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverMethod {
    Adaptive = 1,
    FixedStep = 2,
}

/// Raw parameter values in SI units (angles in rad, pressures in Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub hull_mass: f64,
    pub wheel_mass: f64,
    pub wheel_radius: f64,
    pub arm_mass: f64,
    pub arm_length: f64,
    pub arm_cg_distance: f64,
    pub arm_inertia: f64,
    pub bump_stop_angle: f64,
    pub rebound_stop_angle: f64,
    pub stop_stiffness: f64,
    pub stop_damping: f64,
    pub crank_radius: f64,
    pub crank_angle: f64,
    pub mount_x: f64,
    pub mount_z: f64,
    pub piston_diameter: f64,
    pub charge_pressure: f64,
    pub charge_volume: f64,
    pub polytropic_index: f64,
    pub atmospheric_pressure: f64,
    pub damping_bump: f64,
    pub damping_rebound: f64,
    pub track_stiffness: f64,
    pub track_damping: f64,
    pub g: f64,
    pub model: i32,
    pub coupling: i32,
    pub road_profile: i32,
    pub road_speed: f64,
    pub road_start: f64,
    pub road_offset: f64,
    pub road_amplitude: f64,
    pub road_wavelength: f64,
    pub road_bump_height: f64,
    pub road_bump_length: f64,
    pub road_iso_class: i32,
    pub road_seed: i32,
    /// RMS elevation of the random road's wavelengths up to 60 ft (m); 0: the class sets it
    pub road_rms_elevation: f64,
    /// the contact follows the wheel's geometric envelope of the profile
    pub wheel_envelope: bool,
    pub init_hull_offset: f64,
    pub init_hull_velocity: f64,
    pub solver_method: i32,
    pub solver_rel_tol: f64,
    pub solver_fixed_step: f64,
    /// hullDriven: the pivot's acceleration over a communication step, held (1) or
    /// extrapolated linearly (2)
    pub coupling_order: i32,
}

impl Default for Params {
    /// The defaults (docs/variables.md).
    fn default() -> Self {
        Params {
            hull_mass: 3700.0,
            wheel_mass: 180.0,
            wheel_radius: 0.35,
            arm_mass: 90.0,
            arm_length: 0.5,
            arm_cg_distance: 0.25,
            arm_inertia: 2.0,
            bump_stop_angle: (-10.0f64).to_radians(),
            rebound_stop_angle: 50.0f64.to_radians(),
            stop_stiffness: 5e6,
            stop_damping: 2e4,
            crank_radius: 0.15,
            crank_angle: -std::f64::consts::FRAC_PI_2,
            mount_x: 0.55,
            mount_z: 0.13,
            piston_diameter: 0.09,
            charge_pressure: 110e5,
            charge_volume: 1.2e-3,
            polytropic_index: 1.4,
            atmospheric_pressure: 101325.0,
            damping_bump: 1.5e5,
            damping_rebound: 1.5e5,
            track_stiffness: 2e6,
            track_damping: 2e3,
            g: 9.80665,
            model: Model::TrailingArm as i32,
            coupling: Coupling::FreeHull as i32,
            road_profile: RoadProfile::Bump as i32,
            road_speed: 5.0,
            road_start: 2.0,
            road_offset: 0.0,
            road_amplitude: 0.05,
            road_wavelength: 5.0,
            road_bump_height: 0.1,
            road_bump_length: 1.0,
            road_iso_class: 4,
            road_seed: 1,
            road_rms_elevation: 0.0,
            wheel_envelope: false,
            init_hull_offset: 0.0,
            init_hull_velocity: 0.0,
            solver_method: SolverMethod::Adaptive as i32,
            coupling_order: 2,
            solver_rel_tol: 1e-6,
            solver_fixed_step: 1e-4,
        }
    }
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

/// The range each real parameter must lie in: physical signs and orders (docs/model.md §13) first,
/// then bounds that keep every quantity the model computes a finite number in double
/// precision. They are wide: a hundred times beyond any tracked vehicle in both directions
/// (a 1 mm to 10 m arm, 1 kg to 1000 t of hull), so that only a mistaken or corrupted value
/// is refused. Units as the variable table's (SI). The solver's two settings are held to
/// their ranges only where their solver runs (`validate`). modelDescription.xml declares
/// these ranges as the variables' min and max.
pub const RANGES: [(&str, f64, f64, &str); 36] = [
    ("hull.mass", 1.0, 1e6, "kg"),
    ("wheel.mass", 0.1, 1e5, "kg"),
    ("wheel.radius", 1e-3, 10.0, "m"),
    ("arm.mass", 0.1, 1e5, "kg"),
    ("arm.length", 1e-3, 10.0, "m"),
    ("arm.cgDistance", 1e-3, 10.0, "m"),
    ("arm.inertia", 1e-4, 1e5, "kg·m²"),
    ("arm.bumpStopAngle", -std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2, "rad (−90°…90°: the arm trails its pivot)"),
    ("arm.reboundStopAngle", -std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2, "rad (−90°…90°: the arm trails its pivot)"),
    ("stop.stiffness", 1.0, 1e12, "N·m/rad"),
    ("stop.damping", 0.0, 1e9, "N·m·s/rad"),
    ("hsu.crankRadius", 1e-3, 10.0, "m"),
    ("hsu.crankAngle", -std::f64::consts::TAU, std::f64::consts::TAU, "rad (−360°…360°)"),
    ("hsu.mountX", -10.0, 10.0, "m"),
    ("hsu.mountZ", -10.0, 10.0, "m"),
    ("hsu.pistonDiameter", 1e-3, 1.0, "m"),
    ("hsu.chargePressure", 1e3, 1e10, "Pa"),
    ("hsu.chargeVolume", 1e-7, 1.0, "m³"),
    ("hsu.atmosphericPressure", 1e3, 1e6, "Pa"),
    ("hsu.dampingBump", 0.0, 1e9, "N·s/m"),
    ("hsu.dampingRebound", 0.0, 1e9, "N·s/m"),
    ("track.stiffness", 1.0, 1e12, "N/m"),
    ("track.damping", 0.0, 1e9, "N·s/m"),
    ("g", 0.1, 100.0, "m/s²"),
    ("road.speed", 0.0, 200.0, "m/s"),
    ("road.start", -1e7, 1e7, "m"),
    ("road.offset", -1e7, 1e7, "m"),
    ("road.amplitude", -10.0, 10.0, "m"),
    ("road.wavelength", 1e-3, 1e6, "m"),
    ("road.bumpHeight", -10.0, 10.0, "m"),
    ("road.bumpLength", 1e-3, 1e6, "m"),
    ("road.rmsElevation", 0.0, 10.0, "m"),
    ("init.hullOffset", -10.0, 10.0, "m"),
    ("init.hullVelocity", -100.0, 100.0, "m/s"),
    ("solver.relTol", REL_TOL_RANGE.0, REL_TOL_RANGE.1, ""),
    ("solver.fixedStep", MIN_FIXED_STEP, 10.0, "s"),
];

/// The range of a real parameter (`RANGES`), if it has one.
pub fn range_of(name: &str) -> Option<(f64, f64)> {
    RANGES.iter().find(|r| r.0 == name).map(|r| (r.1, r.2))
}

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
    /// Every real parameter with its variable name, for the finiteness check.
    fn reals(&self) -> [(&'static str, f64); 37] {
        [
            ("hull.mass", self.hull_mass),
            ("wheel.mass", self.wheel_mass),
            ("wheel.radius", self.wheel_radius),
            ("arm.mass", self.arm_mass),
            ("arm.length", self.arm_length),
            ("arm.cgDistance", self.arm_cg_distance),
            ("arm.inertia", self.arm_inertia),
            ("arm.bumpStopAngle", self.bump_stop_angle),
            ("arm.reboundStopAngle", self.rebound_stop_angle),
            ("stop.stiffness", self.stop_stiffness),
            ("stop.damping", self.stop_damping),
            ("hsu.crankRadius", self.crank_radius),
            ("hsu.crankAngle", self.crank_angle),
            ("hsu.mountX", self.mount_x),
            ("hsu.mountZ", self.mount_z),
            ("hsu.pistonDiameter", self.piston_diameter),
            ("hsu.chargePressure", self.charge_pressure),
            ("hsu.chargeVolume", self.charge_volume),
            ("hsu.polytropicIndex", self.polytropic_index),
            ("hsu.atmosphericPressure", self.atmospheric_pressure),
            ("hsu.dampingBump", self.damping_bump),
            ("hsu.dampingRebound", self.damping_rebound),
            ("track.stiffness", self.track_stiffness),
            ("track.damping", self.track_damping),
            ("g", self.g),
            ("road.speed", self.road_speed),
            ("road.start", self.road_start),
            ("road.offset", self.road_offset),
            ("road.amplitude", self.road_amplitude),
            ("road.wavelength", self.road_wavelength),
            ("road.bumpHeight", self.road_bump_height),
            ("road.bumpLength", self.road_bump_length),
            ("road.rmsElevation", self.road_rms_elevation),
            ("init.hullOffset", self.init_hull_offset),
            ("init.hullVelocity", self.init_hull_velocity),
            ("solver.relTol", self.solver_rel_tol),
            ("solver.fixedStep", self.solver_fixed_step),
        ]
    }

    /// The rules of docs/model.md §13 that concern single values and their order, all of them: every
    /// refused parameter is reported, not only the first. The rules that need the geometry
    /// (stops inside the mechanism's travel, gas volume inside the travel, static
    /// equilibrium) are checked when the station is built (`Config::new`), once these pass.
    pub fn validate(&self) -> Result<Modes, Refusal> {
        let mut errors = vec![];
        let mut bad = |e: ParamError| errors.push(e);
        let finite = |name: &str| self.reals().iter().any(|(n, v)| *n == name && v.is_finite());
        for (name, v) in self.reals() {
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
        for (name, v) in self.reals() {
            let Some(&(_, lo, hi, unit)) = RANGES.iter().find(|r| r.0 == name) else { continue };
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
            v => {
                bad(refuse("road.profile", v as f64, "must be input (0), sine (1), bump (2), random (3) or halfRound (4)"));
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

// FMU states: every parameter, in the struct's order (read builds the struct from this list).
fmu_common::persist_fields!(Params {
    hull_mass,
    wheel_mass,
    wheel_radius,
    arm_mass,
    arm_length,
    arm_cg_distance,
    arm_inertia,
    bump_stop_angle,
    rebound_stop_angle,
    stop_stiffness,
    stop_damping,
    crank_radius,
    crank_angle,
    mount_x,
    mount_z,
    piston_diameter,
    charge_pressure,
    charge_volume,
    polytropic_index,
    atmospheric_pressure,
    damping_bump,
    damping_rebound,
    track_stiffness,
    track_damping,
    g,
    model,
    coupling,
    road_profile,
    road_speed,
    road_start,
    road_offset,
    road_amplitude,
    road_wavelength,
    road_bump_height,
    road_bump_length,
    road_iso_class,
    road_seed,
    road_rms_elevation,
    wheel_envelope,
    init_hull_offset,
    init_hull_velocity,
    solver_method,
    solver_rel_tol,
    solver_fixed_step,
    coupling_order,
});
