//! The hull's communication step allocates nothing, through either ABI: after
//! initialisation, setting the fourteen stations' loads, fmi2DoStep/fmi3DoStep and reading
//! the pivots' motion and the hull's outputs (Real, Integer, Boolean getters included) go
//! through the FMI core without touching the heap, as the station's do (tests/no_alloc.rs
//! of the station). A counting global allocator watches each thread.

use fmi_testkit::alloc::{allocations, Counting};
use std::ffi::CString;
use tracked_hull::model_description::guid;
use tracked_hull::variables::vr_of;
use tracked_hull_fmu::*;

#[global_allocator]
static GLOBAL: Counting = Counting;

fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// The loads' and the outputs' value references of the 14 default stations.
fn references() -> (Vec<u32>, Vec<u32>) {
    let loads = (1..=14).flat_map(|k| ["force0", "forceX0", "moment0", "forceSlope", "forceXSlope", "momentSlope"].map(|n| vr(&format!("station{k}.{n}")))).collect();
    let mut outputs: Vec<u32> = (1..=14).flat_map(|k| ["zOut", "vOut", "aOut"].map(|n| vr(&format!("station{k}.{n}")))).collect();
    outputs.extend(["hull.z", "hull.pitch", "hull.a", "driver.a", "energy.mechanical", "energy.stationWork"].map(vr));
    (loads, outputs)
}

/// Static loads for 14 stations carrying the default hull, with added mass.
fn loads(t: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i % 6 == 0 {
                2.6e4 + 10.0 * t
            } else if i % 6 == 3 {
                -270.0
            } else {
                0.0
            }
        })
        .collect()
}

#[test]
fn a_communication_step_allocates_nothing_through_fmi2() {
    let (name, token) = (CString::new("hull").unwrap(), CString::new(guid()).unwrap());
    let cb = fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() };
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, token.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
    let (load_vrs, out_vrs) = references();
    let mut out = vec![0.0; out_vrs.len()];
    let values: Vec<Vec<f64>> = (0..200).map(|i| loads(i as f64 * 1e-3, load_vrs.len())).collect();
    let (count_vr, mut count) = (vr("stationCount"), 0);
    let before = allocations();
    for (i, v) in values.iter().enumerate() {
        unsafe {
            assert_eq!(fmi2SetReal(c, load_vrs.as_ptr(), load_vrs.len(), v.as_ptr()), 0);
            assert_eq!(fmi2DoStep(c, i as f64 * 1e-3, 1e-3, 1), 0);
            assert_eq!(fmi2GetReal(c, out_vrs.as_ptr(), out_vrs.len(), out.as_mut_ptr()), 0);
            assert_eq!(fmi2GetInteger(c, &count_vr, 1, &mut count), 0);
            assert_eq!(fmi2GetBoolean(c, std::ptr::null(), 0, std::ptr::null_mut()), 0);
        }
    }
    let made = allocations() - before;
    unsafe { fmi2FreeInstance(c) };
    assert_eq!(made, 0, "{made} allocations in 200 communication steps");
    assert_eq!(count, 14);
    assert!(out.iter().all(|x| x.is_finite()) && out[out.len() - 6] != 0.0, "{out:?}");
}

#[test]
fn a_communication_step_allocates_nothing_through_fmi3() {
    let (name, token) = (CString::new("hull").unwrap(), CString::new(guid()).unwrap());
    let c = unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, 0, 0, std::ptr::null(), 0, std::ptr::null_mut(), None, None) };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi3ExitInitializationMode(c), 0);
    }
    let (load_vrs, mut out_vrs) = references();
    out_vrs.push(fmu_common::fmi3::time_vr::<tracked_hull::model::TrackedHull>());
    let mut out = vec![0.0; out_vrs.len()];
    let values: Vec<Vec<f64>> = (0..200).map(|i| loads(i as f64 * 1e-3, load_vrs.len())).collect();
    let (count_vr, mut count) = (vr("stationCount"), 0);
    let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
    let before = allocations();
    for (i, v) in values.iter().enumerate() {
        unsafe {
            assert_eq!(fmi3SetFloat64(c, load_vrs.as_ptr(), load_vrs.len(), v.as_ptr(), v.len()), 0);
            assert_eq!(fmi3DoStep(c, i as f64 * 1e-3, 1e-3, 1, &mut event, &mut terminate, &mut early, &mut last), 0);
            assert_eq!(fmi3GetFloat64(c, out_vrs.as_ptr(), out_vrs.len(), out.as_mut_ptr(), out.len()), 0);
            assert_eq!(fmi3GetInt32(c, &count_vr, 1, &mut count, 1), 0);
        }
    }
    let made = allocations() - before;
    unsafe { fmi3FreeInstance(c) };
    assert_eq!(made, 0, "{made} allocations in 200 communication steps");
    assert_eq!((count, *out.last().unwrap()), (14, 0.2));
}
