//! The hull's variable table: every variable's name, value reference, causality, unit,
//! start value and description in one place. `modelDescription.xml`, get/set dispatch and
//! the start values all go through [`variable`]; no table is held in memory (names are made
//! on demand, so the library owns no heap memory between calls).
//!
//! Value references, each declared with its variable: 0–4 the hull's Real parameters, 5
//! `stationCount`, 6–14 the hull's outputs, 15 `coupling.order`, 16–18 the accelerations of
//! the last step's start, 19–22 the roll's parameters, 23–26 its outputs, and from 100 on 20
//! per station k = 1…16: its pivot position (two parameters), its six load inputs and its
//! three pivot-motion outputs.

use crate::body::{Acc, Hull, Loads, Motion, MAX_STATIONS};

/// Which accelerations an output is computed from: none (it is of the motion alone), those
/// of the instant (it feeds the stations' loads through), or those of the last step's start,
/// exact for the loads set then.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Accelerations {
    Unused,
    Now,
    StepStart,
}

/// An output's value from the hull, its motion, the accelerations (z̈, φ̈, θ̈) it is computed
/// from and the stations' work so far.
pub type Value = fn(&Hull, &Motion, Acc, f64) -> f64;

/// What a value reference designates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Mass,
    PitchInertia,
    CgX,
    CgZ,
    DriverX,
    StationCount,
    CouplingOrder,
    RollInertia,
    TrackSpacing,
    LeftStations,
    DriverY,
    /// one of the hull's outputs, by its value reference
    Output(u32),
    PivotX(usize),
    PivotZ(usize),
    /// station index, and which of `LOAD_NAMES`
    Load(usize, usize),
    /// station index, and 0 z, 1 v, 2 a
    PivotMotion(usize, usize),
}

impl Role {
    pub fn causality(self) -> &'static str {
        match self {
            Role::Output(_) | Role::PivotMotion(..) => "output",
            Role::Load(..) => "input",
            _ => "parameter",
        }
    }

    pub fn is_integer(self) -> bool {
        matches!(self, Role::StationCount | Role::CouplingOrder | Role::LeftStations)
    }

    /// Outputs that depend on the inputs of the instant (the accelerations do).
    /// Whether the output's value at initialisation may depend on the stations' loads: the
    /// outputs computed from the accelerations (of the instant or of the step's start). The hull starts at rest at its datum, so its
    /// positions and velocities depend on no input then.
    pub fn initially_depends_on_inputs(self) -> bool {
        match self {
            Role::Output(vr) => output_of(vr).is_some_and(|(acc, _)| acc != Accelerations::Unused),
            Role::PivotMotion(_, j) => j == 2,
            _ => false,
        }
    }

    pub fn feeds_through(self) -> bool {
        match self {
            Role::Output(vr) => output_of(vr).is_some_and(|(acc, _)| acc == Accelerations::Now),
            Role::PivotMotion(_, j) => j == 2,
            _ => false,
        }
    }
}

/// One variable, declared once: its value reference (for a station's, its offset in the
/// station's block), name (after `station{n}.` for a station's), what it designates, unit,
/// the rule a parameter obeys (min, max, inclusive) and description (`{n}`: the station's
/// number).
struct Row {
    vr: u32,
    name: &'static str,
    is: Is,
    unit: Option<&'static str>,
    range: Option<(f64, f64)>,
    description: &'static str,
}

/// What a row designates: a parameter or a station's variable (its role for station k), or
/// one of the hull's outputs with the accelerations it is computed from and its value.
enum Is {
    Role(fn(usize) -> Role),
    Output(Accelerations, Value),
}

const fn own(vr: u32, name: &'static str, role: fn(usize) -> Role, unit: Option<&'static str>, range: Option<(f64, f64)>, description: &'static str) -> Row {
    Row { vr, name, is: Is::Role(role), unit, range, description }
}

const fn out(vr: u32, name: &'static str, unit: &'static str, acc: Accelerations, value: Value, description: &'static str) -> Row {
    Row { vr, name, is: Is::Output(acc, value), unit: Some(unit), range: None, description }
}

use Accelerations::{Now, StepStart, Unused};

/// The vertical acceleration at the driver's seat.
fn driver(h: &Hull, acc: Acc) -> f64 {
    if h.rolls() {
        acc.0 + (h.driver_x - h.cg_x) * acc.1 + h.driver_y * acc.2
    } else {
        acc.0 + (h.driver_x - h.cg_x) * acc.1
    }
}

const POSITION: Option<(f64, f64)> = Some((-50.0, 50.0));
const M: Option<&str> = Some("m");
const M_S2: Option<&str> = Some("m/s2");

/// The hull's own variables, value references 0–26, in order.
const OWN: [Row; 27] = [
    own(0, "hull.mass", |_| Role::Mass, Some("kg"), Some((1.0, 1e7)), "sprung mass the stations carry (the hull)"),
    own(1, "hull.pitchInertia", |_| Role::PitchInertia, Some("kg.m2"), Some((1.0, 1e9)), "pitch moment of inertia about the lateral axis through the CG"),
    own(2, "hull.cgX", |_| Role::CgX, M, POSITION, "CG position in the datum frame, forward +"),
    own(3, "hull.cgZ", |_| Role::CgZ, M, POSITION, "CG height in the datum frame, up +"),
    own(4, "driver.x", |_| Role::DriverX, M, POSITION, "the driver's seat in the datum frame, forward +, where driver.a is reported"),
    own(5, "stationCount", |_| Role::StationCount, None, Some((1.0, MAX_STATIONS as f64)), "stations carried: station1 … stationN are used, the others ignored"),
    out(6, "hull.z", "m", Unused, |_, m, _, _| m.z, "bounce of the CG from its start position, up +"),
    out(7, "hull.v", "m/s", Unused, |_, m, _, _| m.v, "bounce velocity of the CG"),
    out(8, "hull.a", "m/s2", Now, |_, _, a, _| a.0, "bounce acceleration of the CG, from the stations' loads of the instant"),
    out(9, "hull.pitch", "rad", Unused, |_, m, _, _| m.pitch, "pitch angle, nose up +"),
    out(10, "hull.pitchRate", "rad/s", Unused, |_, m, _, _| m.pitch_rate, "pitch rate"),
    out(11, "hull.pitchAcc", "rad/s2", Now, |_, _, a, _| a.1, "pitch acceleration, from the stations' loads of the instant"),
    out(12, "driver.a", "m/s2", Now, |h, _, a, _| driver(h, a), "vertical acceleration at driver.x (hull.a + (driver.x - hull.cgX) * hull.pitchAcc)"),
    out(13, "energy.mechanical", "J", Unused, |h, m, _, _| h.energy(m), "the hull's kinetic and gravity energy, 0 at rest in the start position"),
    out(14, "energy.stationWork", "J", Unused, |_, _, _, work| work, "work of the stations' loads on the hull since the start; equals energy.mechanical's change"),
    own(
        15,
        "coupling.order",
        |_| Role::CouplingOrder,
        None,
        Some((1.0, 2.0)),
        "the stations' loads over a step: 1 holds them (first order in the step), 2 extends them linearly through their values at the last two communication points (second order)",
    ),
    out(16, "hull.aStepStart", "m/s2", StepStart, |_, _, a, _| a.0, "hull.a at the start of the last step, from the stations' loads set then (exact, one communication step late; before the first step: hull.a)"),
    out(17, "hull.pitchAccStepStart", "rad/s2", StepStart, |_, _, a, _| a.1, "hull.pitchAcc at the start of the last step (exact, one communication step late)"),
    out(
        18,
        "driver.aStepStart",
        "m/s2",
        StepStart,
        |h, _, a, _| driver(h, a),
        "driver.a at the start of the last step (exact, one communication step late: for ride metrics, which a delay does not change, in engines that read the outputs right after a step)",
    ),
    own(19, "hull.rollInertia", |_| Role::RollInertia, Some("kg.m2"), Some((1.0, 1e9)), "roll moment of inertia about the longitudinal axis through the CG"),
    own(20, "tracks.spacing", |_| Role::TrackSpacing, M, Some((0.0, 20.0)), "between the tracks' centre lines; 0: the hull does not roll (bounce and pitch only)"),
    own(21, "tracks.leftStations", |_| Role::LeftStations, None, Some((0.0, MAX_STATIONS as f64)), "stations on the left track, station1 on, at +tracks.spacing/2; the others on the right, at -tracks.spacing/2"),
    own(22, "driver.y", |_| Role::DriverY, M, POSITION, "the driver's seat to the left of the CG, where driver.a is reported with roll"),
    out(23, "hull.roll", "rad", Unused, |_, m, _, _| m.roll, "roll angle, the left side up +"),
    out(24, "hull.rollRate", "rad/s", Unused, |_, m, _, _| m.roll_rate, "roll rate"),
    out(25, "hull.rollAcc", "rad/s2", Now, |_, _, a, _| a.2, "roll acceleration, from the stations' loads of the instant"),
    out(26, "hull.rollAccStepStart", "rad/s2", StepStart, |_, _, a, _| a.2, "hull.rollAcc at the start of the last step (exact, one communication step late)"),
];

/// Each station's variables, at `STATION_BASE + STATION_STRIDE·k + offset` for station k.
const PER_STATION: [Row; 11] = [
    own(0, "pivotX", Role::PivotX, M, POSITION, "station {n}'s arm pivot in the datum frame, forward +"),
    own(1, "pivotZ", Role::PivotZ, M, POSITION, "station {n}'s arm pivot in the datum frame, up +"),
    own(2, "force0", |k| Role::Load(k, 0), Some("N"), None, "station {n}'s hull.force0 (connect from its output hull.force0)"),
    own(3, "forceX0", |k| Role::Load(k, 1), Some("N"), None, "station {n}'s hull.forceX0 (connect from its output hull.forceX0)"),
    own(4, "moment0", |k| Role::Load(k, 2), Some("N.m"), None, "station {n}'s hull.moment0 (connect from its output hull.moment0)"),
    own(5, "forceSlope", |k| Role::Load(k, 3), Some("kg"), None, "station {n}'s hull.forceSlope (connect from its output hull.forceSlope)"),
    own(6, "forceXSlope", |k| Role::Load(k, 4), Some("kg"), None, "station {n}'s hull.forceXSlope (connect from its output hull.forceXSlope)"),
    own(7, "momentSlope", |k| Role::Load(k, 5), Some("kg.m"), None, "station {n}'s hull.momentSlope (connect from its output hull.momentSlope)"),
    own(8, "zOut", |k| Role::PivotMotion(k, 0), M, None, "vertical displacement of station {n}'s pivot (connect to its input hull.zIn)"),
    own(9, "vOut", |k| Role::PivotMotion(k, 1), Some("m/s"), None, "vertical velocity of station {n}'s pivot (connect to its input hull.vIn)"),
    own(10, "aOut", |k| Role::PivotMotion(k, 2), M_S2, None, "vertical acceleration of station {n}'s pivot (connect to its input hull.aIn)"),
];

// each row stands at its own value reference (offset), so a row inserted among the others
// does not renumber them silently: it does not compile
const _: () = {
    let mut i = 0;
    while i < OWN.len() {
        assert!(OWN[i].vr as usize == i);
        i += 1;
    }
    let mut j = 0;
    while j < PER_STATION.len() {
        assert!(PER_STATION[j].vr as usize == j && PER_STATION[j].vr < STATION_STRIDE);
        j += 1;
    }
};

/// The six load inputs of a station, in `Loads`' order: their names and units.
pub const LOAD_NAMES: [(&str, &str); 6] = [("force0", "N"), ("forceX0", "N"), ("moment0", "N.m"), ("forceSlope", "kg"), ("forceXSlope", "kg"), ("momentSlope", "kg.m")];

const STATION_BASE: u32 = 100;
const STATION_STRIDE: u32 = 20;

/// The hull takes no input derivatives (it extrapolates its loads itself) and has no event
/// indicators: `Model::INTERPOLATES_INPUTS` and `Model::NZ`, and the description's
/// canInterpolateInputs and numberOfEventIndicators.
pub const INTERPOLATES_INPUTS: bool = false;
pub const NZ: usize = 0;

/// FMI 3.0's `time`, above every other value reference (the event indicators would follow
/// it; the hull has none).
pub const TIME_VR: u32 = 411;

/// One row: the name, role, unit and description.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub vr: u32,
    pub name: String,
    pub role: Role,
    pub unit: Option<&'static str>,
    pub description: String,
    /// the rule a parameter obeys: (min, max) inclusive
    pub range: Option<(f64, f64)>,
}

/// A value reference's declaration and its station, if it is a station's.
fn declared(vr: u32) -> Option<(&'static Row, Option<usize>)> {
    if let Some(r) = OWN.get(vr as usize) {
        return Some((r, None));
    }
    let k = vr.checked_sub(STATION_BASE)? / STATION_STRIDE;
    let r = PER_STATION.get(((vr - STATION_BASE) % STATION_STRIDE) as usize)?;
    ((k as usize) < MAX_STATIONS).then_some((r, Some(k as usize)))
}

/// The default vehicle: 2 × 7 stations 0.78 m apart, pivots 0.6 m below the CG, the datum
/// at the pivots' centroid, 3 700 kg of hull per station. The CG lies 0.474 m behind the
/// centroid, where the default stations' static moments balance in pitch (each station's
/// wheel load acts behind its pivot; checked against TrackedStation by
/// tests/test_hull.py).
pub fn default_hull() -> Hull {
    let mut pivots = [(0.0, -0.6); MAX_STATIONS];
    for (i, p) in pivots.iter_mut().enumerate().take(14) {
        p.0 = (3.0 - (i % 7) as f64) * 0.78;
    }
    let mass = 14.0 * 3700.0;
    let length = 7.0 * 0.78 + 1.5;
    Hull {
        mass,
        pitch_inertia: mass * (length * length + 2.2 * 2.2) / 12.0,
        cg_x: -0.474_108_740_274_502,
        cg_z: 0.0,
        station_count: 14,
        coupling_order: 2,
        pivots,
        driver_x: 2.6 - 0.474_108_740_274_502,
        // a uniform box 3.7 m wide and 2.2 m high; the tracks 2.9 m apart when given, the
        // first 7 stations on the left
        roll_inertia: 79988.0,
        track_spacing: 0.0,
        left_stations: 7,
        driver_y: 0.0,
    }
}

/// What a value reference designates, without building its row (the get/set path: no
/// allocation).
pub fn role_of(vr: u32) -> Option<Role> {
    declared(vr).map(|(r, k)| r.role(k))
}

/// One of the hull's outputs: the accelerations it is computed from, and its value.
pub fn output_of(vr: u32) -> Option<(Accelerations, Value)> {
    match OWN.get(vr as usize)?.is {
        Is::Output(acc, value) => Some((acc, value)),
        Is::Role(_) => None,
    }
}

impl Row {
    fn role(&self, station: Option<usize>) -> Role {
        match self.is {
            Is::Role(role) => role(station.unwrap_or(0)),
            Is::Output(..) => Role::Output(self.vr),
        }
    }
}

/// The rule a parameter obeys: (min, max), inclusive.
pub fn range_of(vr: u32) -> Option<(f64, f64)> {
    declared(vr).and_then(|(r, _)| r.range)
}

/// The row of a value reference, or None.
pub fn variable(vr: u32) -> Option<Variable> {
    let (r, k) = declared(vr)?;
    let (name, description) = match k {
        None => (r.name.to_string(), r.description.to_string()),
        Some(k) => (format!("station{}.{}", k + 1, r.name), r.description.replace("{n}", &(k + 1).to_string())),
    };
    Some(Variable { vr, name, role: r.role(k), unit: r.unit, description, range: r.range })
}

/// Every value reference, in table order.
pub fn all() -> impl Iterator<Item = u32> {
    OWN.iter().map(|r| r.vr).chain((0..MAX_STATIONS as u32).flat_map(|k| PER_STATION.iter().map(move |r| STATION_BASE + k * STATION_STRIDE + r.vr)))
}

/// The value reference of a name (tests and tools; linear in the table).
pub fn vr_of(name: &str) -> Option<u32> {
    all().find(|&vr| variable(vr).is_some_and(|v| v.name == name))
}

/// A Real parameter's value.
pub fn get_parameter(h: &Hull, role: Role) -> f64 {
    match role {
        Role::Mass => h.mass,
        Role::PitchInertia => h.pitch_inertia,
        Role::CgX => h.cg_x,
        Role::CgZ => h.cg_z,
        Role::DriverX => h.driver_x,
        Role::StationCount => h.station_count as f64,
        Role::CouplingOrder => h.coupling_order as f64,
        Role::RollInertia => h.roll_inertia,
        Role::TrackSpacing => h.track_spacing,
        Role::LeftStations => h.left_stations as f64,
        Role::DriverY => h.driver_y,
        Role::PivotX(k) => h.pivots[k].0,
        Role::PivotZ(k) => h.pivots[k].1,
        _ => f64::NAN,
    }
}

pub fn set_parameter(h: &mut Hull, role: Role, v: f64) {
    match role {
        Role::Mass => h.mass = v,
        Role::PitchInertia => h.pitch_inertia = v,
        Role::CgX => h.cg_x = v,
        Role::CgZ => h.cg_z = v,
        Role::DriverX => h.driver_x = v,
        Role::RollInertia => h.roll_inertia = v,
        Role::TrackSpacing => h.track_spacing = v,
        Role::DriverY => h.driver_y = v,
        Role::PivotX(k) => h.pivots[k].0 = v,
        Role::PivotZ(k) => h.pivots[k].1 = v,
        _ => {}
    }
}

/// Input j of `LOAD_NAMES`.
pub fn load_value(l: &Loads, j: usize) -> f64 {
    [l.force0, l.force_x0, l.moment0, l.force_slope, l.force_x_slope, l.moment_slope][j]
}

/// Input j of `LOAD_NAMES`, to write.
pub fn load_field(l: &mut Loads, j: usize) -> &mut f64 {
    match j {
        0 => &mut l.force0,
        1 => &mut l.force_x0,
        2 => &mut l.moment0,
        3 => &mut l.force_slope,
        4 => &mut l.force_x_slope,
        _ => &mut l.moment_slope,
    }
}

/// An output's value from the motion and the accelerations (z̈, φ̈, θ̈) it is computed from
/// ([`Accelerations`]), with the stations' work so far.
pub fn output(h: &Hull, m: &Motion, acc: Acc, work: f64, role: Role) -> f64 {
    match role {
        Role::Output(vr) => output_of(vr).map_or(f64::NAN, |(_, value)| value(h, m, acc, work)),
        Role::PivotMotion(k, j) => {
            let (z, v) = h.pivot(m, k);
            [z, v, h.pivot_acceleration(acc, k)][j]
        }
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn time_stands_above_every_other_value_reference() {
        assert_eq!(all().max().map(|v| v + 1), Some(TIME_VR));
    }

    use super::*;

    #[test]
    fn names_and_references_are_unique_and_round_trip() {
        let rows: Vec<Variable> = all().map(|vr| variable(vr).expect("a row")).collect();
        assert_eq!(rows.len(), 27 + 11 * MAX_STATIONS);
        let mut names: Vec<&str> = rows.iter().map(|r| r.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), rows.len());
        for r in &rows {
            assert_eq!(vr_of(&r.name), Some(r.vr));
            assert_eq!(role_of(r.vr), Some(r.role));
        }
        assert!((0..5000).filter(|&vr| role_of(vr).is_some()).count() == rows.len());
        assert!(variable(27).is_none() && variable(111).is_none() && variable(100 + 20 * 16).is_none());
    }
}
