//! The test families every FMU of the workspace runs (fmi_testkit), on the hull.

// the inputs that drive the runs use the platform's sin: any smooth signal will do
#![allow(clippy::disallowed_methods)]

use fmi_testkit::{fmi2_api, Fixture};
use tracked_hull::model_description::guid;
use tracked_hull::variables::{variable, vr_of};

fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn fixture() -> Fixture {
    Fixture {
        guid: guid().to_string(),
        // hull.mass, in [1, 1e7]
        parameter: (vr("hull.mass"), 40_000.0, 0.5),
        input: vr("station1.force0"),
        outputs: ["hull.z", "hull.v", "hull.pitch", "hull.pitchRate", "energy.stationWork"].map(vr).to_vec(),
        parameters: vec![],
        step: 1e-3,
        // the fourteen default stations nearly carry the hull, with a ripple
        drive: |t| (1..=14).map(|k| (vr(&format!("station{k}.force0")), 3700.0 * 9.80665 * (1.0 + 0.1 * (30.0 * t + k as f64).sin()))).collect(),
    }
}

#[test]
fn every_function_in_every_state() {
    fmi_testkit::state_machine(&fmi2_api!(tracked_hull_fmu), &fixture());
}

#[test]
fn misuse_is_refused_by_name_and_changes_nothing() {
    fmi_testkit::misuse(&fmi2_api!(tracked_hull_fmu), &fixture(), |vr| variable(vr).map(|v| v.name).unwrap_or_default());
}

#[test]
fn fmu_states_round_trip_and_damage_is_refused() {
    fmi_testkit::fmu_states(&fmi2_api!(tracked_hull_fmu), &fixture());
}
