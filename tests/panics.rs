//! Panics never cross the C boundary. Built with the test-only feature:
//!     cargo test --release --features panic-injection --test panics
//! Each entry point is made to panic in turn: the call returns fmi2Fatal (or NULL for
//! fmi2Instantiate), the process lives on, and another instance is unaffected.

#![cfg(feature = "panic-injection")]

mod common;

use common::*;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;

type Call = fn(&Fmu) -> i32;

/// The injected panic and the panic hook are process-wide: the tests take turns.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn entry_points() -> Vec<(&'static str, Call)> {
    vec![
        ("fmi2SetDebugLogging", |f| unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) }),
        ("fmi2GetReal", |f| {
            let (r, mut v) = (vr("hull.z"), 0.0);
            unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }
        }),
        ("fmi2GetInteger", |f| {
            let (r, mut v) = (vr("road.seed"), 0);
            unsafe { fmi2GetInteger(f.c, &r, 1, &mut v) }
        }),
        ("fmi2GetBoolean", |f| {
            let (r, mut v) = (vr("track.inContact"), 0);
            unsafe { fmi2GetBoolean(f.c, &r, 1, &mut v) }
        }),
        ("fmi2SetReal", |f| f.set_real("road.zIn", 0.0)),
        ("fmi2DoStep", |f| f.step(0.0, 0.01)),
        ("fmi2GetNominalsOfContinuousStates", |f| {
            let mut x = [0.0; 22];
            unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), 22) }
        }),
        ("fmi2GetFMUstate", |f| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            unsafe { fmi2GetFMUstate(f.c, &mut s) }
        }),
        ("fmi2GetRealStatus", |f| {
            let mut t = 0.0;
            unsafe { fmi2GetRealStatus(f.c, 2, &mut t) }
        }),
        ("fmi2SetRealInputDerivatives", |f| {
            let (r, o, v) = (vr("road.zIn"), 1, 0.0);
            unsafe { fmi2SetRealInputDerivatives(f.c, &r, 1, &o, &v) }
        }),
        ("fmi2Terminate", |f| unsafe { fmi2Terminate(f.c) }),
        ("fmi2Reset", |f| unsafe { fmi2Reset(f.c) }),
    ]
}

#[test]
fn a_panic_in_any_entry_point_is_contained() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    std::panic::set_hook(Box::new(|_| {})); // keep the expected panics quiet
    let other = Fmu::started(&[], &[], None);
    let mut t_other = 0.0;
    for (name, call) in entry_points() {
        let f = Fmu::started(&[], &[("road.profile", 0)], None);
        inject_panic(Some(name));
        let status = call(&f);
        inject_panic(None);
        assert_eq!(status, FATAL, "{name}");
        assert!(f.last_message().contains("internal error") && f.last_message().contains(name), "{name}: {}", f.last_message());
        // the poisoned instance refuses further work, and can be freed
        assert_eq!(f.step(0.0, 0.01), ERROR);
        // the other instance is unaffected
        assert_eq!(other.step(t_other, 0.01), OK);
        t_other += 0.01;
    }
    // model exchange's hot path, on a model-exchange instance
    for name in ["fmi2GetDerivatives", "fmi2GetEventIndicators"] {
        let f = Fmu::started_me(&[], &[]);
        let mut v = [0.0; 22];
        inject_panic(Some(name));
        let status = unsafe {
            if name == "fmi2GetDerivatives" {
                fmi2GetDerivatives(f.c, v.as_mut_ptr(), 22)
            } else {
                fmi2GetEventIndicators(f.c, v.as_mut_ptr(), 8)
            }
        };
        inject_panic(None);
        assert_eq!(status, FATAL, "{name}");
        assert!(f.last_message().contains("internal error"), "{name}: {}", f.last_message());
        assert_eq!(unsafe { fmi2GetDerivatives(f.c, v.as_mut_ptr(), 22) }, ERROR, "a poisoned instance refuses further work");
    }
    // instantiate and free instance
    inject_panic(Some("fmi2Instantiate"));
    let (c, _log, _cb) = Fmu::instantiate_with("x", guid());
    inject_panic(None);
    assert!(c.is_null());
    let f = Fmu::new();
    inject_panic(Some("fmi2FreeInstance"));
    drop(f); // fmi2FreeInstance panics inside, caught
    inject_panic(None);
    assert_eq!(other.step(t_other, 0.01), OK);
    let _ = std::panic::take_hook();
}

/// The FMI 3.0 entry points run under the same guard: a panic in fmi3DoStep or
/// fmi3GetFloat64 is fmi3Fatal with the fmi3 name in the message, the instance refuses
/// further work, and fmi3InstantiateCoSimulation returns NULL.
#[test]
fn a_panic_in_an_fmi3_entry_point_is_contained() {
    use std::ffi::CString;
    use tracked_station::fmi::fmi3::ffi::*;
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    std::panic::set_hook(Box::new(|_| {}));
    let (name, token) = (CString::new("fmi3").unwrap(), CString::new(guid()).unwrap());
    let new = || unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, 0, 0, std::ptr::null(), 0, std::ptr::null_mut(), None, None) };
    let (mut a, mut b, mut c, mut last) = (0, 0, 0, 0.0);
    for entry in ["fmi3DoStep", "fmi3GetFloat64"] {
        let f = new();
        assert!(!f.is_null());
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(f, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi3ExitInitializationMode(f), OK);
        }
        let (r, mut v) = (vr("hull.z"), 0.0);
        inject_panic(Some(entry));
        let status = unsafe {
            if entry == "fmi3DoStep" {
                fmi3DoStep(f, 0.0, 0.01, 0, &mut a, &mut b, &mut c, &mut last)
            } else {
                fmi3GetFloat64(f, &r, 1, &mut v, 1)
            }
        };
        inject_panic(None);
        assert_eq!(status, FATAL, "{entry}");
        assert_eq!(unsafe { fmi3DoStep(f, 0.0, 0.01, 0, &mut a, &mut b, &mut c, &mut last) }, ERROR, "a poisoned instance refuses further work");
        unsafe { fmi3FreeInstance(f) };
    }
    inject_panic(Some("fmi3InstantiateCoSimulation"));
    assert!(new().is_null());
    inject_panic(None);
    let _ = std::panic::take_hook();
}
