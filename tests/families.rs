//! The test families every FMU of the workspace runs (fmi_testkit), on the station's FMI 2.0
//! and FMI 3.0 functions.

mod common;

use common::fixture;
use fmi_testkit::{fmi2_api, fmi3_api};
use tracked_station::fmi::variables::VARIABLES;

#[test]
fn every_function_in_every_state() {
    fmi_testkit::state_machine(&fmi2_api!(tracked_station::fmi::fmi2::ffi), &fixture());
}

#[test]
fn misuse_is_refused_by_name_and_changes_nothing() {
    fmi_testkit::misuse(&fmi2_api!(tracked_station::fmi::fmi2::ffi), &fixture(), |vr| VARIABLES[vr as usize].name.to_string());
}

#[test]
fn fmu_states_round_trip_and_damage_is_refused() {
    fmi_testkit::fmu_states(&fmi2_api!(tracked_station::fmi::fmi2::ffi), &fixture());
}

#[test]
fn fmi3_every_function_in_every_state() {
    fmi_testkit::fmi3::state_machine(&fmi3_api!(tracked_station::fmi::fmi3::ffi), &fixture());
}

#[test]
fn fmi3_misuse_is_refused_by_name_and_changes_nothing() {
    let time = tracked_station::fmi::fmi3::model_description::TIME_VR;
    fmi_testkit::fmi3::misuse(&fmi3_api!(tracked_station::fmi::fmi3::ffi), &fixture(), |vr| VARIABLES[vr as usize].name.to_string(), time);
}

#[test]
fn fmi3_fmu_states_round_trip_and_damage_is_refused() {
    fmi_testkit::fmi3::fmu_states(&fmi3_api!(tracked_station::fmi::fmi3::ffi), &fixture());
}

/// Every function of `fmi2Functions.h` and `fmi3Functions.h`, typed as the headers type it
/// (fmi_testkit::c_abi): a mismatch does not compile.
#[test]
fn every_exported_function_has_the_signature_of_the_standard_headers() {
    assert_eq!(fmi_testkit::fmi2_c_abi!(tracked_station::fmi::fmi2::ffi), 44);
    assert_eq!(fmi_testkit::fmi3_c_abi!(tracked_station::fmi::fmi3::ffi), 75);
}
