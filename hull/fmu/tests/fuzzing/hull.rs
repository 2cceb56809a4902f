//! The hull as the test families and the fuzzers see it: a few of its variables
//! ([`fixture`]) and every variable with a typical value ([`space`]). Shared by
//! `tests/families.rs`, `tests/fuzz.rs` and the cargo-fuzz target in `hull/fuzz/`.

// each user takes part
#![allow(dead_code)]

use fmi_testkit::fuzz::Space;
use fmi_testkit::Fixture;
use tracked_hull::model_description::guid;
use tracked_hull::variables::{all, default_hull, get_parameter, variable, vr_of, Role};

pub fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// The fourteen default stations nearly carry the hull, with a ripple.
fn drive(t: f64) -> Vec<(u32, f64)> {
    // the platform's sin: any smooth signal will do
    #[allow(clippy::disallowed_methods)]
    (1..=14).map(|k| (vr(&format!("station{k}.force0")), 3700.0 * 9.80665 * (1.0 + 0.1 * (30.0 * t + k as f64).sin()))).collect()
}

pub fn fixture() -> Fixture {
    Fixture {
        guid: guid().to_string(),
        // hull.mass, in [1, 1e7]
        parameter: (vr("hull.mass"), 40_000.0, 0.5),
        input: vr("station1.force0"),
        outputs: ["hull.z", "hull.v", "hull.pitch", "hull.pitchRate", "energy.stationWork"].map(vr).to_vec(),
        parameters: vec![],
        step: 1e-3,
        drive,
    }
}

/// Every Real with its default (parameters) or a scale of its kind (loads, outputs), and
/// `stationCount` with counts inside and outside 1…16.
pub fn space() -> Space {
    let hull = default_hull();
    let reals = all()
        .filter_map(variable)
        .filter(|v| !v.role.is_integer())
        .map(|v| {
            let typical = match v.role {
                Role::Load(_, 0) => 36_000.0,
                Role::Load(_, 3) => 3000.0,
                Role::Load(..) => 500.0,
                Role::Output(_) | Role::PivotMotion(..) => 0.05,
                role => get_parameter(&hull, role),
            };
            (v.vr, typical)
        })
        .collect();
    Space { reals, integers: vec![(vr("stationCount"), vec![1, 2, 7, 14, 16, 0, 17])], end: all().max().expect("variables") + 1, ..Space::default() }
}
