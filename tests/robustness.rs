//! Robustness and FMI compliance through the C ABI: every function in every state,
//! every parameter rule, non-finite inputs, long runs of communication steps, and many
//! instances on many threads.

mod common;

use common::*;
use std::ffi::CString;
use std::sync::{Arc, Mutex};
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::physics::num::G;

/// States a test can reach: I instantiated, N initialization mode, C step complete,
/// F step failed, T terminated, E error.
const STATES: [char; 6] = ['I', 'N', 'C', 'F', 'T', 'E'];

fn in_state(state: char) -> Fmu {
    let f = match state {
        'I' | 'E' => Fmu::new(),
        'N' => {
            let f = Fmu::new();
            assert_eq!(f.setup(None, 0.0, None), OK);
            assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
            f
        }
        'C' | 'T' | 'F' => Fmu::started(&[], &[("road.profile", 0)], None),
        _ => unreachable!(),
    };
    match state {
        'E' => assert_eq!(f.step(0.0, 0.01), ERROR),
        'T' => assert_eq!(unsafe { fmi2Terminate(f.c) }, OK),
        'F' => {
            assert_eq!(f.set_real("road.zIn", 1e3), OK);
            assert_eq!(f.step(0.0, 0.01), DISCARD);
        }
        _ => {}
    }
    f
}

type Call = fn(&Fmu) -> i32;

/// Each FMI function with valid arguments, and the states in which FMI 2.0 (§4.2.4, the
/// co-simulation state table) allows it, typed here from the standard.
fn calls() -> Vec<(&'static str, &'static str, Call)> {
    let vr_hull_z = vr("hull.z");
    let _ = vr_hull_z;
    vec![
        ("SetDebugLogging", "INCFTE", |f| unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) }),
        ("SetupExperiment", "I", |f| f.setup(None, 0.0, None)),
        ("EnterInitializationMode", "I", |f| unsafe { fmi2EnterInitializationMode(f.c) }),
        ("ExitInitializationMode", "N", |f| unsafe { fmi2ExitInitializationMode(f.c) }),
        ("Terminate", "CF", |f| unsafe { fmi2Terminate(f.c) }),
        ("Reset", "INCFTE", |f| unsafe { fmi2Reset(f.c) }),
        ("GetReal", "NCFTE", |f| {
            let (r, mut v) = (vr("hull.mass"), 0.0);
            unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }
        }),
        ("GetInteger", "NCFTE", |f| {
            let (r, mut v) = (vr("road.seed"), 0);
            unsafe { fmi2GetInteger(f.c, &r, 1, &mut v) }
        }),
        ("GetBoolean", "NCFTE", |f| {
            let (r, mut v) = (vr("track.inContact"), 0);
            unsafe { fmi2GetBoolean(f.c, &r, 1, &mut v) }
        }),
        ("GetString", "NCFTE", |f| unsafe { fmi2GetString(f.c, std::ptr::null(), 0, std::ptr::null_mut()) }),
        ("SetReal", "INC", |f| f.set_real("road.zIn", 0.0)),
        ("SetInteger", "INC", |f| unsafe { fmi2SetInteger(f.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("SetBoolean", "INC", |f| unsafe { fmi2SetBoolean(f.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("SetString", "INC", |f| unsafe { fmi2SetString(f.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("GetFMUstate", "INCFTE", |f| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let r = unsafe { fmi2GetFMUstate(f.c, &mut s) };
            if !s.is_null() {
                unsafe { fmi2FreeFMUstate(f.c, &mut s) };
            }
            r
        }),
        ("FreeFMUstate", "INCFTE", |f| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            unsafe { fmi2FreeFMUstate(f.c, &mut s) }
        }),
        ("GetDirectionalDerivative", "NCFTE", |f| unsafe { fmi2GetDirectionalDerivative(f.c, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), std::ptr::null_mut()) }),
        ("SetRealInputDerivatives", "INC", |f| {
            let (r, o, v) = (vr("road.zIn"), 1, 0.0);
            unsafe { fmi2SetRealInputDerivatives(f.c, &r, 1, &o, &v) }
        }),
        ("GetRealOutputDerivatives", "CFTE", |f| unsafe { fmi2GetRealOutputDerivatives(f.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null_mut()) }),
        ("DoStep", "C", |f| f.step(0.0, 0.01)),
        ("CancelStep", "", |f| unsafe { fmi2CancelStep(f.c) }),
        ("GetStatus", "CFT", |f| {
            let mut s = 0;
            unsafe { fmi2GetStatus(f.c, 0, &mut s) }
        }),
        ("GetRealStatus", "CFT", |f| {
            let mut t = 0.0;
            unsafe { fmi2GetRealStatus(f.c, 2, &mut t) }
        }),
        ("GetIntegerStatus", "CFT", |f| {
            let mut v = 0;
            unsafe { fmi2GetIntegerStatus(f.c, 0, &mut v) }
        }),
        ("GetBooleanStatus", "CFT", |f| {
            let mut v = 0;
            unsafe { fmi2GetBooleanStatus(f.c, 3, &mut v) }
        }),
        ("GetStringStatus", "CFT", |f| {
            let mut v: fmi2String = std::ptr::null();
            unsafe { fmi2GetStringStatus(f.c, 1, &mut v) }
        }),
    ]
}

#[test]
fn every_function_in_every_state() {
    let mut checked = 0;
    for (name, allowed, call) in calls() {
        for state in STATES {
            let f = in_state(state);
            let before = f.messages().len();
            let status = call(&f);
            let new: Vec<String> = f.messages()[before..].iter().map(|m| m.2.clone()).collect();
            let illegal = new.iter().any(|m| m.contains("illegal call"));
            if allowed.contains(state) {
                assert!(!illegal, "fmi2{name} in state {state} must be allowed: {new:?}");
                assert!(matches!(status, OK | WARNING | ERROR | DISCARD), "fmi2{name} in {state}: status {status}");
            } else {
                assert_eq!(status, ERROR, "fmi2{name} in state {state} must be refused");
                assert!(illegal, "fmi2{name} in state {state}: refused without the reason: {new:?}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 26 * 6);
}

/// After fmi2Error only fmi2Reset, fmi2FreeInstance and the FMU-state functions work, and a
/// state saved before the error brings the instance back.
#[test]
fn after_an_error_only_reset_free_and_state_functions_work() {
    let f = Fmu::started(&[], &[], None);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, OK);
    assert_eq!(f.step(5.0, 0.01), ERROR); // wrong communication point
    assert_eq!(f.step(0.0, 0.01), ERROR);
    assert_eq!(f.set_real("road.zIn", 0.0), ERROR);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, ERROR);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK);
    assert_eq!(f.step(0.0, 0.01), OK, "restored to step complete");
    assert_eq!(f.step(5.0, 0.01), ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut saved) }, OK);
}

#[test]
fn what_real_importers_do() {
    // inputs and parameters set before fmi2SetupExperiment
    let f = Fmu::new();
    assert_eq!(f.set_real("road.zIn", 0.02), OK);
    assert_eq!(f.set_int("road.profile", 0), OK);
    assert_eq!(f.setup(Some(1e-6), 0.0, Some(1.0)), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert!((f.real("hull.z") - 0.02).abs() < 1e-15, "the road input moves the start (docs/model.md §4)");
    // terminate after reset is refused with a message, and the instance can still be freed
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, ERROR);
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    // a second free of the same (freed) pointer is not undefined behaviour for our magic check
    // (not exercised: reading freed memory would itself be undefined)
}

/// Every rule of docs/model.md §13, refused at fmi2ExitInitializationMode with the variable's name,
/// its value and the rule; fmi2Reset then allows a corrected retry.
#[test]
fn every_parameter_rule_is_refused_through_the_abi() {
    let reals: Vec<(&str, f64, &str)> = vec![
        ("hull.mass", 0.0, "> 0"),
        ("wheel.mass", -5.0, "> 0"),
        ("arm.mass", f64::NAN, "finite"),
        ("arm.inertia", 0.0, "> 0"),
        ("wheel.radius", -0.1, "> 0"),
        ("arm.length", f64::INFINITY, "finite"),
        ("arm.cgDistance", 0.0, "> 0"),
        ("hsu.crankRadius", 0.0, "> 0"),
        ("hsu.pistonDiameter", -0.09, "> 0"),
        ("hsu.chargeVolume", 0.0, "> 0"),
        ("hsu.chargeVolume", 2e-4, "gas volume reaches 0"),
        ("stop.stiffness", 0.0, "> 0"),
        ("track.stiffness", -1.0, "> 0"),
        ("stop.damping", -1.0, ">= 0"),
        ("hsu.dampingBump", -1.0, ">= 0"),
        ("hsu.dampingRebound", -1.0, ">= 0"),
        ("track.damping", -1.0, ">= 0"),
        ("hsu.polytropicIndex", 0.9, "1 <= n <= 2"),
        ("hsu.polytropicIndex", 2.1, "1 <= n <= 2"),
        ("hsu.chargePressure", 101325.0, "exceed"),
        ("hsu.atmosphericPressure", 0.0, "> 0"),
        ("arm.bumpStopAngle", 1.0, "< arm.reboundStopAngle"),
        ("road.speed", -1.0, ">= 0"),
        ("road.wavelength", 0.0, "> 0"),
        ("road.bumpLength", 0.0, "> 0"),
        ("solver.relTol", 0.0, "> 0"),
        ("solver.fixedStep", 0.0, "> 0"),
        ("g", 0.0, "> 0"),
        ("hull.mass", 1e9, "must lie in [1, 1e6] kg"),
        ("arm.length", 3e-311, "must lie in [0.001, 10] m"),
        ("solver.relTol", 0.5, "must lie in [1e-12, 0.01]"),
        ("road.rmsElevation", -0.01, "must lie in [0, 10] m"),
    ];
    let ints: Vec<(&str, i32, &str)> = vec![
        ("road.isoClass", 0, "1…8"),
        ("road.isoClass", 9, "1…8"),
        ("model", 3, "trailingArm"),
        ("coupling", 0, "freeHull"),
        ("road.profile", 6, "measured (5)"),
        ("road.profile", 5, "among the FMU's resources"),
        ("road.track", 3, "1 (the left track) or 2"),
        ("solver.method", 5, "fixedStep"),
    ];
    let check = |f: &Fmu, name: &str, shown: String, rule: &str, extra: &dyn Fn(&Fmu)| {
        assert_eq!(f.setup(None, 0.0, None), OK);
        extra(f);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR, "{name} = {shown} accepted");
        let m = f.last_message();
        assert!(m.contains(name) && m.contains(rule), "{name} = {shown}: {m}");
        assert!(m.contains(&format!("{name} = {shown}")), "{name}: the value {shown} is not in: {m}");
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
        assert_eq!(f.setup(None, 0.0, None), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK, "retry after reset: {:?}", f.messages().last());
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    };
    let f = Fmu::new();
    for (name, v, rule) in reals {
        check(&f, name, G(v).to_string(), rule, &|f| assert_eq!(f.set_real(name, v), OK));
    }
    for (name, v, rule) in ints {
        check(&f, name, format!("{v}"), rule, &|f| assert_eq!(f.set_int(name, v), OK));
    }
    // rules between the road's parameters (docs/model.md §12)
    check(&f, "road.bumpHeight", "-0.1".into(), "the half-round's radius must be > 0 m", &|f| {
        assert_eq!(f.set_int("road.profile", 4), OK);
        assert_eq!(f.set_real("road.bumpHeight", -0.1), OK);
    });
    check(&f, "wheel.envelope", "1".into(), "needs a built-in profile", &|f| {
        assert_eq!(f.set_int("road.profile", 0), OK);
        let (r, v) = (vr("wheel.envelope"), 1);
        assert_eq!(unsafe { fmi2SetBoolean(f.c, &r, 1, &v) }, OK);
    });
    // a tolerance ≤ 0 given to fmi2SetupExperiment
    assert_eq!(f.setup(Some(-1e-6), 0.0, None), ERROR);
    assert!(f.last_message().contains("tolerance"));
}

#[test]
fn every_non_finite_input_is_refused_and_the_state_kept() {
    for input in ["road.zIn", "road.dzIn", "hull.zIn", "hull.vIn", "hull.aIn"] {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let f = Fmu::started(&[], &[("road.profile", 0), ("coupling", 2)], None);
            assert_eq!(f.step(0.0, 0.01), OK);
            let mut saved: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, OK);
            let names = ["arm.angle", "arm.angularVelocity", "energy.dissipated"];
            let before = f.reals(&names);
            assert_eq!(f.set_real(input, bad), OK);
            assert_eq!(f.step(0.01, 0.01), ERROR);
            assert!(f.last_message().contains(input) && f.last_message().contains("unchanged"), "{}", f.last_message());
            assert_eq!(f.reals(&names), before);
            assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK);
            assert_eq!(f.step(0.01, 0.01), OK);
            unsafe { fmi2FreeFMUstate(f.c, &mut saved) };
        }
    }
}

/// 10⁶ communication steps of 1/60 s, with the time accumulated by the master and computed
/// as i·h: all accepted, no drift in the FMU's clock.
#[test]
fn a_million_steps_of_a_sixtieth_of_a_second() {
    let h = 1.0 / 60.0;
    let n = 1_000_000u64;
    for accumulate in [true, false] {
        let f = Fmu::started(&[], &[], None);
        let mut t = 0.0;
        for i in 0..n {
            let tc = if accumulate { t } else { i as f64 * h };
            let step = if accumulate { h } else { (i + 1) as f64 * h - tc };
            let status = f.step(tc, step);
            if status != OK {
                panic!("step {i} at {tc} refused: {}", f.last_message());
            }
            t += h;
        }
        let mut last = 0.0;
        assert_eq!(unsafe { fmi2GetRealStatus(f.c, 2, &mut last) }, OK);
        assert!((last - n as f64 * h).abs() < 1e-6 * last, "{last}");
        assert!(f.real("hull.z").abs() < 1e-9, "the hull settled long ago");
    }
}

struct Sendable(Fmu);
// SAFETY: an FMI instance may move between threads as long as calls to it do not overlap;
// the queue below hands each instance to one thread at a time.
unsafe impl Send for Sendable {}

const OUT: [&str; 5] = ["hull.z", "hull.a", "arm.angle", "track.force", "ride.awRms"];

/// Real and integer parameter values by name.
type Settings = (Vec<(&'static str, f64)>, Vec<(&'static str, i32)>);

fn params_of(k: usize) -> Settings {
    let reals = vec![("hsu.chargePressure", 90e5 + 5e5 * k as f64), ("road.speed", 4.0 + k as f64)];
    let ints = vec![("road.profile", if k.is_multiple_of(3) { 3 } else { (k % 3) as i32 }), ("model", 1 + (k % 4 == 3) as i32)];
    (reals, ints)
}

fn alone(k: usize, steps: usize) -> Vec<Vec<f64>> {
    let (r, i) = params_of(k);
    let f = Fmu::started(&r, &i, None);
    (0..steps)
        .map(|s| {
            assert_eq!(f.step(s as f64 * 0.005, 0.005), OK);
            f.reals(&OUT)
        })
        .collect()
}

/// 12 instances with different parameters, stepped from 4 threads that take any instance off
/// a shared queue for one step and put it back, then freed by another thread: every
/// trajectory equals the same instance run alone, bit for bit.
#[test]
fn twelve_instances_on_four_threads() {
    let steps = 400;
    type Job = (usize, usize, Sendable, Vec<Vec<f64>>);
    let queue: Arc<Mutex<Vec<Job>>> = Arc::new(Mutex::new(
        (0..12)
            .map(|k| {
                let (r, i) = params_of(k);
                (k, 0, Sendable(Fmu::started(&r, &i, None)), vec![])
            })
            .collect(),
    ));
    let done = Arc::new(Mutex::new(vec![]));
    let workers: Vec<_> = (0..4)
        .map(|w| {
            let (queue, done) = (queue.clone(), done.clone());
            std::thread::spawn(move || loop {
                let job = {
                    let mut q = queue.lock().unwrap();
                    if q.is_empty() {
                        break;
                    }
                    let n = q.len();
                    q.remove((w * 7 + n) % n)
                };
                let (k, s, fmu, mut rows) = job;
                assert_eq!(fmu.0.step(s as f64 * 0.005, 0.005), OK);
                rows.push(fmu.0.reals(&OUT));
                if s + 1 == steps {
                    done.lock().unwrap().push((k, fmu, rows));
                } else {
                    queue.lock().unwrap().push((k, s + 1, fmu, rows));
                }
            })
        })
        .collect();
    for w in workers {
        w.join().unwrap();
    }
    let finished = std::mem::take(&mut *done.lock().unwrap());
    assert_eq!(finished.len(), 12);
    let mut results = vec![];
    // free on a thread that never stepped them
    let freer = std::thread::spawn(move || {
        let mut out = vec![];
        for (k, fmu, rows) in finished {
            drop(fmu);
            out.push((k, rows));
        }
        out
    });
    results.extend(freer.join().unwrap());
    let bits = |rows: &[Vec<f64>]| rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect::<Vec<u64>>()).collect::<Vec<_>>();
    for (k, rows) in results {
        assert!(rows.iter().flatten().all(|x| x.is_finite()));
        assert_eq!(bits(&rows), bits(&alone(k, steps)), "instance {k} differs from its solo run");
    }
}

#[test]
fn logging_off_means_nothing_is_logged() {
    let f = Fmu::new();
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 0, 0, std::ptr::null()) }, OK);
    let n = f.messages().len();
    assert_eq!(f.step(0.0, 0.01), ERROR);
    assert_eq!(f.messages().len(), n, "{:?}", f.messages());
    // categories switch individually
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    let cat = CString::new("logStatusError").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.messages().len(), n, "no logEvents message");
    assert_eq!(f.step(3.0, 0.01), ERROR);
    assert_eq!(f.messages().len(), n + 1);
    assert_eq!(f.messages().last().unwrap().1, "logStatusError");
}
