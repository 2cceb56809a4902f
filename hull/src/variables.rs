//! The hull's variable table: every variable's name, value reference, causality, unit,
//! start value and description in one place. `modelDescription.xml`, get/set dispatch and
//! the start values all go through [`variable`]; no table is held in memory (names are made
//! on demand, so the library owns no heap memory between calls).
//!
//! Value references: 0–4 the hull's Real parameters, 5 `stationCount`, 6–14 the hull's
//! outputs, 15 `coupling.order`, 16–18 the accelerations of the last step's start, and from 100 on 20 per station k = 1…16: its pivot position (two parameters),
//! its six load inputs and its three pivot-motion outputs.

use crate::body::{Hull, Loads, Motion, MAX_STATIONS};

/// A hull output, computed from the motion and the accelerations of the instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HullOutput {
    Z,
    V,
    A,
    Pitch,
    PitchRate,
    PitchAcc,
    DriverA,
    EnergyMechanical,
    EnergyStationWork,
    /// the accelerations at the last step's start, exact for the loads set then
    AStepStart,
    PitchAccStepStart,
    DriverAStepStart,
}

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
    Output(HullOutput),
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
        matches!(self, Role::StationCount | Role::CouplingOrder)
    }

    /// Outputs that depend on the inputs of the instant (the accelerations do).
    pub fn feeds_through(self) -> bool {
        matches!(self, Role::Output(HullOutput::A | HullOutput::PitchAcc | HullOutput::DriverA) | Role::PivotMotion(_, 2))
    }
}

/// The six load inputs of a station, in `Loads`' order, with their units and the station
/// output each connects to.
pub const LOAD_NAMES: [(&str, &str, &str); 6] = [
    ("force0", "N", "hull.force0"),
    ("forceX0", "N", "hull.forceX0"),
    ("moment0", "N.m", "hull.moment0"),
    ("forceSlope", "kg", "hull.forceSlope"),
    ("forceXSlope", "kg", "hull.forceXSlope"),
    ("momentSlope", "kg.m", "hull.momentSlope"),
];

const MOTION_NAMES: [(&str, &str, &str); 3] = [("zOut", "m", "hull.zIn"), ("vOut", "m/s", "hull.vIn"), ("aOut", "m/s2", "hull.aIn")];

const STATION_BASE: u32 = 100;
const STATION_STRIDE: u32 = 20;

/// FMI 3.0's `time`, above every other value reference (the event indicators would follow
/// it; the hull has none).
pub const TIME_VR: u32 = 411;

const HULL_OUTPUTS: [(HullOutput, &str, &str, &str); 9] = [
    (HullOutput::Z, "hull.z", "m", "bounce of the CG from its start position, up +"),
    (HullOutput::V, "hull.v", "m/s", "bounce velocity of the CG"),
    (HullOutput::A, "hull.a", "m/s2", "bounce acceleration of the CG, from the stations' loads of the instant"),
    (HullOutput::Pitch, "hull.pitch", "rad", "pitch angle, nose up +"),
    (HullOutput::PitchRate, "hull.pitchRate", "rad/s", "pitch rate"),
    (HullOutput::PitchAcc, "hull.pitchAcc", "rad/s2", "pitch acceleration, from the stations' loads of the instant"),
    (HullOutput::DriverA, "driver.a", "m/s2", "vertical acceleration at driver.x (hull.a + (driver.x - hull.cgX) * hull.pitchAcc)"),
    (HullOutput::EnergyMechanical, "energy.mechanical", "J", "the hull's kinetic and gravity energy, 0 at rest in the start position"),
    (HullOutput::EnergyStationWork, "energy.stationWork", "J", "work of the stations' loads on the hull since the start; equals energy.mechanical's change"),
];

/// The accelerations at the last step's start (value references 16–18).
const STEP_START_OUTPUTS: [(HullOutput, &str, &str, &str); 3] = [
    (HullOutput::AStepStart, "hull.aStepStart", "m/s2", "hull.a at the start of the last step, from the stations' loads set then (exact, one communication step late; before the first step: hull.a)"),
    (HullOutput::PitchAccStepStart, "hull.pitchAccStepStart", "rad/s2", "hull.pitchAcc at the start of the last step (exact, one communication step late)"),
    (
        HullOutput::DriverAStepStart,
        "driver.aStepStart",
        "m/s2",
        "driver.a at the start of the last step (exact, one communication step late: for ride metrics, which a delay does not change, in engines that read the outputs right after a step)",
    ),
];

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
    }
}

/// What a value reference designates, without building its row (the get/set path: no
/// allocation).
pub fn role_of(vr: u32) -> Option<Role> {
    match vr {
        0 => Some(Role::Mass),
        1 => Some(Role::PitchInertia),
        2 => Some(Role::CgX),
        3 => Some(Role::CgZ),
        4 => Some(Role::DriverX),
        5 => Some(Role::StationCount),
        6..=14 => Some(Role::Output(HULL_OUTPUTS[(vr - 6) as usize].0)),
        15 => Some(Role::CouplingOrder),
        16..=18 => Some(Role::Output(STEP_START_OUTPUTS[(vr - 16) as usize].0)),
        _ if vr >= STATION_BASE && vr < STATION_BASE + STATION_STRIDE * MAX_STATIONS as u32 => {
            let k = ((vr - STATION_BASE) / STATION_STRIDE) as usize;
            match (vr - STATION_BASE) % STATION_STRIDE {
                0 => Some(Role::PivotX(k)),
                1 => Some(Role::PivotZ(k)),
                j @ 2..=7 => Some(Role::Load(k, (j - 2) as usize)),
                j @ 8..=10 => Some(Role::PivotMotion(k, (j - 8) as usize)),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The rule a parameter obeys: (min, max), inclusive.
pub fn range_of(role: Role) -> Option<(f64, f64)> {
    match role {
        Role::Mass => Some((1.0, 1e7)),
        Role::PitchInertia => Some((1.0, 1e9)),
        Role::CgX | Role::CgZ | Role::DriverX | Role::PivotX(_) | Role::PivotZ(_) => Some((-50.0, 50.0)),
        Role::StationCount => Some((1.0, MAX_STATIONS as f64)),
        Role::CouplingOrder => Some((1.0, 2.0)),
        _ => None,
    }
}

/// The row of a value reference, or None.
pub fn variable(vr: u32) -> Option<Variable> {
    let row = |role: Role, name: &str, unit: Option<&'static str>, description: &str| {
        Some(Variable { vr, name: name.to_string(), role, unit, description: description.to_string(), range: range_of(role) })
    };
    match vr {
        0 => row(Role::Mass, "hull.mass", Some("kg"), "sprung mass the stations carry (the hull)"),
        1 => row(Role::PitchInertia, "hull.pitchInertia", Some("kg.m2"), "pitch moment of inertia about the lateral axis through the CG"),
        2 => row(Role::CgX, "hull.cgX", Some("m"), "CG position in the datum frame, forward +"),
        3 => row(Role::CgZ, "hull.cgZ", Some("m"), "CG height in the datum frame, up +"),
        4 => row(Role::DriverX, "driver.x", Some("m"), "the driver's seat in the datum frame, forward +, where driver.a is reported"),
        5 => row(Role::StationCount, "stationCount", None, "stations carried: station1 … stationN are used, the others ignored"),
        6..=14 => {
            let (out, name, unit, description) = HULL_OUTPUTS[(vr - 6) as usize];
            row(Role::Output(out), name, Some(unit), description)
        }
        15 => row(
            Role::CouplingOrder,
            "coupling.order",
            None,
            "the stations' loads over a step: 1 holds them (first order in the step), 2 extends them linearly through their values at the last two communication points (second order)",
        ),
        16..=18 => {
            let (out, name, unit, description) = STEP_START_OUTPUTS[(vr - 16) as usize];
            row(Role::Output(out), name, Some(unit), description)
        }
        _ if vr >= STATION_BASE && vr < STATION_BASE + STATION_STRIDE * MAX_STATIONS as u32 => {
            let k = ((vr - STATION_BASE) / STATION_STRIDE) as usize;
            let j = (vr - STATION_BASE) % STATION_STRIDE;
            let n = k + 1;
            match j {
                0 => row(Role::PivotX(k), &format!("station{n}.pivotX"), Some("m"), &format!("station {n}'s arm pivot in the datum frame, forward +")),
                1 => row(Role::PivotZ(k), &format!("station{n}.pivotZ"), Some("m"), &format!("station {n}'s arm pivot in the datum frame, up +")),
                2..=7 => {
                    let (name, unit, from) = LOAD_NAMES[(j - 2) as usize];
                    row(Role::Load(k, (j - 2) as usize), &format!("station{n}.{name}"), Some(unit), &format!("station {n}'s {from} (connect from its output {from})"))
                }
                8..=10 => {
                    let (name, unit, to) = MOTION_NAMES[(j - 8) as usize];
                    let what = ["vertical displacement", "vertical velocity", "vertical acceleration"][(j - 8) as usize];
                    row(Role::PivotMotion(k, (j - 8) as usize), &format!("station{n}.{name}"), Some(unit), &format!("{what} of station {n}'s pivot (connect to its input {to})"))
                }
                _ => None,
            }
        }
        _ => None,
    }
}

/// Every value reference, in table order.
pub fn all() -> impl Iterator<Item = u32> {
    (0..19).chain((0..MAX_STATIONS as u32).flat_map(|k| (0..11).map(move |j| STATION_BASE + k * STATION_STRIDE + j)))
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

/// An output's value from the motion and the accelerations (z̈, φ̈) of the instant, with the
/// stations' work so far.
pub fn output(h: &Hull, m: &Motion, acc: (f64, f64), work: f64, role: Role) -> f64 {
    match role {
        Role::Output(o) => match o {
            HullOutput::Z => m.z,
            HullOutput::V => m.v,
            HullOutput::A => acc.0,
            HullOutput::Pitch => m.pitch,
            HullOutput::PitchRate => m.pitch_rate,
            HullOutput::PitchAcc => acc.1,
            HullOutput::DriverA => acc.0 + (h.driver_x - h.cg_x) * acc.1,
            HullOutput::EnergyMechanical => h.energy(m),
            HullOutput::EnergyStationWork => work,
            // the caller passes the accelerations of the last step's start
            HullOutput::AStepStart => acc.0,
            HullOutput::PitchAccStepStart => acc.1,
            HullOutput::DriverAStepStart => acc.0 + (h.driver_x - h.cg_x) * acc.1,
        },
        Role::PivotMotion(k, j) => {
            let (z, v) = h.pivot(m, k);
            let (x, _) = h.arm(k);
            [z, v, acc.0 + x * acc.1][j]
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
        assert_eq!(rows.len(), 19 + 11 * MAX_STATIONS);
        let mut names: Vec<&str> = rows.iter().map(|r| r.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), rows.len());
        for r in &rows {
            assert_eq!(vr_of(&r.name), Some(r.vr));
            assert_eq!(role_of(r.vr), Some(r.role));
        }
        assert!((0..5000).filter(|&vr| role_of(vr).is_some()).count() == rows.len());
        assert!(variable(19).is_none() && variable(111).is_none() && variable(100 + 20 * 16).is_none());
    }
}
