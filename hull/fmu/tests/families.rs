//! The test families every FMU of the workspace runs (fmi_testkit), on the hull's FMI 2.0
//! and FMI 3.0 functions.

#[path = "fuzzing/hull.rs"]
mod hull;

use fmi_testkit::{fmi2_api, fmi3_api};
use hull::fixture;
use tracked_hull::variables::variable;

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

#[test]
fn fmi3_every_function_in_every_state() {
    fmi_testkit::fmi3::state_machine(&fmi3_api!(tracked_hull_fmu), &fixture());
}

#[test]
fn fmi3_misuse_is_refused_by_name_and_changes_nothing() {
    let time = fmu_common::fmi3::time_vr::<tracked_hull::model::TrackedHull>();
    fmi_testkit::fmi3::misuse(&fmi3_api!(tracked_hull_fmu), &fixture(), |vr| variable(vr).map(|v| v.name).unwrap_or_default(), time);
}

#[test]
fn fmi3_fmu_states_round_trip_and_damage_is_refused() {
    fmi_testkit::fmi3::fmu_states(&fmi3_api!(tracked_hull_fmu), &fixture());
}

/// Every function of `fmi2Functions.h` but model exchange's, and every one of
/// `fmi3Functions.h`, typed as the headers type it (fmi_testkit::c_abi): a mismatch does not
/// compile.
#[test]
fn every_exported_function_has_the_signature_of_the_standard_headers() {
    assert_eq!(fmi_testkit::fmi2_c_abi!(tracked_hull_fmu, co_simulation), 34);
    assert_eq!(fmi_testkit::fmi3_c_abi!(tracked_hull_fmu), 75);
}
