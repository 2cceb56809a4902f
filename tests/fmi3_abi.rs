//! The FMI 3.0 C ABI in process, for what the fmpy tests (tests/test_fmi3.py) and the
//! state-machine harness (tests/fmi3/state_machine.c) do not reach: the description's own
//! variables (`time`, the event indicators) against the model-exchange functions, Boolean
//! reads longer than the ABI's block, Int64 values outside Int32, FMU states moved between
//! the two ABIs, and the model-exchange loop against FMI 2.0's, bit for bit.

mod common;

use common::{vr, Fmu, DISCARD, ERROR, OK, WARNING};
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::fmi3::ffi::*;
use tracked_station::fmi::fmi3::model_description::{INDICATOR_VR, TIME_VR};

type Log = Mutex<Vec<String>>;

unsafe extern "C" fn record(env: *mut c_void, _status: fmi3Status, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Fmu3 {
    fn new(model_exchange: bool) -> Fmu3 {
        let log: Box<Log> = Box::new(Mutex::new(vec![]));
        let env = &*log as *const Log as *mut c_void;
        let name = CString::new("fmi3").unwrap();
        let token = CString::new(guid()).unwrap();
        let c = unsafe {
            if model_exchange {
                fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, env, Some(record))
            } else {
                fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, 0, 0, std::ptr::null(), 0, env, Some(record), None)
            }
        };
        assert!(!c.is_null());
        Fmu3 { c, log }
    }

    fn last(&self) -> String {
        self.log.lock().unwrap().last().cloned().unwrap_or_default()
    }

    fn reals(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let s = unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
        (s, v)
    }

    fn init(&self) {
        assert_eq!(unsafe { fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(self.c) }, OK);
    }

    fn update(&self) -> (bool, Option<f64>) {
        // valuesOfContinuousStatesChanged is set where the right-hand side is not smooth (the
        // integrator restarts); it is not checked here
        let (mut a, mut terminate, mut n, mut restart, mut defined, mut next) = (1, 1, 1, 2, 0, 0.0);
        assert_eq!(unsafe { fmi3UpdateDiscreteStates(self.c, &mut a, &mut terminate, &mut n, &mut restart, &mut defined, &mut next) }, OK);
        assert!(a == 0 && n == 0 && restart <= 1);
        (terminate != 0, (defined != 0).then_some(next))
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// `time` reads the instance's time and the `eventIndicator.*` variables read what
/// fmi3GetEventIndicators gives, in model exchange; in co-simulation they read those of the
/// station's current state (checked below).
#[test]
fn time_and_the_event_indicators_read_as_variables() {
    let f = Fmu3::new(true);
    f.init();
    f.update();
    assert_eq!(unsafe { fmi3EnterContinuousTimeMode(f.c) }, OK);
    let (mut nx, mut nz) = (0usize, 0usize);
    assert_eq!(unsafe { fmi3GetNumberOfContinuousStates(f.c, &mut nx) }, OK);
    assert_eq!(unsafe { fmi3GetNumberOfEventIndicators(f.c, &mut nz) }, OK);
    assert_eq!((nx, nz), (22, 8));
    assert_eq!(unsafe { fmi3SetTime(f.c, 0.25) }, OK);
    let mut z = [0.0; 8];
    assert_eq!(unsafe { fmi3GetEventIndicators(f.c, z.as_mut_ptr(), 8) }, OK);
    let vrs: Vec<u32> = std::iter::once(TIME_VR).chain((0..8).map(|k| INDICATOR_VR + k)).chain([vr("hull.mass")]).collect();
    let (s, v) = f.reals(&vrs);
    assert_eq!(s, OK, "{}", f.last());
    assert_eq!(v[0], 0.25);
    assert_eq!(&v[1..9], &z[..]);
    assert_eq!(v[9], tracked_station::physics::Params::default().hull_mass, "a table variable beside them");
    assert!(z.iter().all(|x| x.is_finite()) && z[0] > 0.0, "resting on the ground: the contact is engaged {z:?}");
    // co-simulation: time reads, and at the start the indicators are model exchange's
    let g = Fmu3::new(false);
    g.init();
    let (s, v) = g.reals(&[TIME_VR]);
    assert_eq!((s, v[0]), (OK, 0.0));
    let m = Fmu3::new(true);
    m.init();
    let mut z0 = [0.0; 8];
    assert_eq!(unsafe { fmi3GetEventIndicators(m.c, z0.as_mut_ptr(), 8) }, OK);
    let (s, zc) = g.reals(&(0..8).map(|k| INDICATOR_VR + k).collect::<Vec<_>>());
    assert_eq!(s, OK, "{}", g.last());
    assert_eq!(zc.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), z0.map(f64::to_bits).to_vec());
}

/// An importer that reads every declared variable once after initialisation (as the
/// Reference-FMUs' simulator does) reads every Float64 of the FMI 3.0 description in
/// co-simulation with fmi3OK, and keeps doing so while stepping through a drop test, in the
/// air and on the ground. The indicators are those of the branches the state is on, so none
/// is crossed: every one is ≥ 0 (docs/model.md §10).
#[test]
fn every_declared_float64_reads_in_co_simulation() {
    let md = tracked_station::fmi::fmi3::model_description::model_description();
    let vrs: Vec<u32> = md
        .lines()
        .filter(|l| l.trim_start().starts_with("<Float64 "))
        .map(|l| l.split("valueReference=\"").nth(1).and_then(|r| r.split('"').next()).and_then(|r| r.parse().ok()).expect("a value reference"))
        .collect();
    assert!(vrs.len() > 100 && vrs.contains(&INDICATOR_VR) && vrs.contains(&TIME_VR), "{} Float64 variables", vrs.len());
    let f = Fmu3::new(false);
    let (mut a, mut b, mut c, mut last) = (0, 0, 0, 0.0);
    // the drop test: the station starts 5 cm up, the wheel in the air, and lands
    let offset = vr("init.hullOffset");
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &offset, 1, &0.05, 1) }, OK);
    f.init();
    let contact = vr("track.inContact");
    let (mut airborne, mut grounded) = (0, 0);
    for k in 0..1500 {
        let (s, v) = f.reals(&vrs);
        assert_eq!(s, OK, "at step {k}: {}", f.last());
        assert!(v.iter().all(|x| x.is_finite()));
        let mut on = [0u8];
        assert_eq!(unsafe { fmi3GetBoolean(f.c, &contact, 1, on.as_mut_ptr(), 1) }, OK);
        let (_, z) = f.reals(&(0..8).map(|k| INDICATOR_VR + k).collect::<Vec<_>>());
        assert!(z.iter().all(|&z| z >= 0.0), "at step {k}: {z:?}");
        if on[0] == 1 {
            grounded += 1;
        } else {
            airborne += 1;
        }
        assert_eq!(unsafe { fmi3DoStep(f.c, k as f64 * 1e-3, 1e-3, 0, &mut a, &mut b, &mut c, &mut last) }, OK, "{}", f.last());
    }
    assert!(airborne > 0 && grounded > 0, "the run never left the ground ({airborne} steps off, {grounded} on)");
}

/// fmi3GetBoolean reads through FMI 2.0's integers a block of 32 at a time: a read of 70
/// gives the FMI 2.0 value at every position; fmi3SetInt64 refuses a value outside Int32 by
/// name, and stores nothing.
#[test]
fn booleans_in_blocks_and_int64_beyond_int32() {
    let f = Fmu3::new(false);
    f.init();
    let mut h = [0u8; 1];
    let (b, z) = (vr("track.inContact"), vr("wheel.envelope"));
    let vrs: Vec<u32> = (0..70).map(|k| if k % 3 == 0 { z } else { b }).collect();
    let mut got = vec![0u8; vrs.len()];
    assert_eq!(unsafe { fmi3GetBoolean(f.c, vrs.as_ptr(), vrs.len(), got.as_mut_ptr(), got.len()) }, OK, "{}", f.last());
    assert_eq!(unsafe { fmi3GetBoolean(f.c, &b, 1, h.as_mut_ptr(), 1) }, OK);
    assert_eq!(h[0], 1, "at rest the wheel is on the ground");
    for (k, x) in got.iter().enumerate() {
        assert_eq!(*x, (k % 3 != 0) as u8, "position {k}");
    }
    let g = Fmu3::new(false);
    let profile = vr("road.profile");
    let big: i64 = 1 << 40;
    assert_eq!(unsafe { fmi3SetInt64(g.c, &profile, 1, &big, 1) }, ERROR);
    assert!(g.last().contains("road.profile") && g.last().contains(&big.to_string()), "{}", g.last());
}

/// A state saved and serialized through one ABI restores through the other: the snapshot and
/// its bytes are the same, and the runs continue bit for bit.
#[test]
fn fmu_states_move_between_the_two_abis() {
    let two = Fmu::started(&[("road.speed", 8.0)], &[], None);
    for k in 0..200 {
        assert_eq!(two.step(k as f64 * 1e-3, 1e-3), OK);
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(two.c, &mut state) }, OK);
    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(two.c, state, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(two.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) }, OK);
    let three = Fmu3::new(false);
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3DeserializeFMUState(three.c, bytes.as_ptr(), size, &mut restored) }, OK, "{}", three.last());
    assert_eq!(unsafe { fmi3SetFMUState(three.c, restored) }, OK, "{}", three.last());
    let outputs = [vr("hull.z"), vr("arm.angle"), vr("track.force"), vr("ride.awRms")];
    let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
    for k in 200..400 {
        let t = k as f64 * 1e-3;
        assert_eq!(two.step(t, 1e-3), OK);
        assert_eq!(unsafe { fmi3DoStep(three.c, t, 1e-3, 0, &mut event, &mut terminate, &mut early, &mut last) }, OK);
        assert_eq!(last, t + 1e-3);
        let a = two.reals(&["hull.z", "arm.angle", "track.force", "ride.awRms"]);
        let (_, b) = three.reals(&outputs);
        assert_eq!(a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), b.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), "at t = {t}");
    }
    // and the other way: FMI 3.0's bytes are FMI 2.0's
    let mut size3 = 0usize;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(three.c, restored, &mut size3) }, OK);
    let mut bytes3 = vec![0u8; size3];
    assert_eq!(unsafe { fmi3SerializeFMUState(three.c, restored, bytes3.as_mut_ptr(), size3) }, OK);
    assert_eq!(bytes3, bytes);
    unsafe {
        fmi3FreeFMUState(three.c, &mut restored);
        fmi2FreeFMUstate(two.c, &mut state);
    }
}

/// The model-exchange loop through the FMI 3.0 functions gives FMI 2.0's derivatives and
/// indicators at the same states, bit for bit, over a bump with its events (explicit Euler).
#[test]
fn model_exchange_through_fmi3_is_fmi2s() {
    let two = Fmu::started_me(&[("road.speed", 8.0)], &[]);
    let three = Fmu3::new(true);
    let rs = vr("road.speed");
    assert_eq!(unsafe { fmi3SetFloat64(three.c, &rs, 1, &8.0, 1) }, OK);
    three.init();
    three.update();
    assert_eq!(unsafe { fmi3EnterContinuousTimeMode(three.c) }, OK);
    let mut x = [0.0; 22];
    assert_eq!(unsafe { fmi3GetContinuousStates(three.c, x.as_mut_ptr(), 22) }, OK);
    let h = 1e-4;
    let mut events = 0;
    for k in 1..=10_000 {
        let t = k as f64 * h;
        let (mut d3, mut d2, mut z3, mut z2) = ([0.0; 22], [0.0; 22], [0.0; 8], [0.0; 8]);
        assert_eq!(unsafe { fmi3GetContinuousStateDerivatives(three.c, d3.as_mut_ptr(), 22) }, OK);
        assert_eq!(unsafe { fmi2GetDerivatives(two.c, d2.as_mut_ptr(), 22) }, OK);
        assert_eq!(d3.map(f64::to_bits), d2.map(f64::to_bits), "derivatives at t = {t}");
        for i in 0..22 {
            x[i] += h * d3[i];
        }
        unsafe {
            assert_eq!(fmi3SetTime(three.c, t), OK);
            assert_eq!(fmi3SetContinuousStates(three.c, x.as_ptr(), 22), OK);
            assert_eq!(fmi2SetTime(two.c, t), OK);
            assert_eq!(fmi2SetContinuousStates(two.c, x.as_ptr(), 22), OK);
            assert_eq!(fmi3GetEventIndicators(three.c, z3.as_mut_ptr(), 8), OK);
            assert_eq!(fmi2GetEventIndicators(two.c, z2.as_mut_ptr(), 8), OK);
        }
        assert_eq!(z3.map(f64::to_bits), z2.map(f64::to_bits), "indicators at t = {t}");
        let (mut enter, mut terminate) = (1, 1);
        assert_eq!(unsafe { fmi3CompletedIntegratorStep(three.c, 0, &mut enter, &mut terminate) }, OK);
        assert!(enter == 0 && terminate == 0);
        if z3.iter().any(|&z| z <= 0.0) {
            events += 1;
            assert_eq!(unsafe { fmi3EnterEventMode(three.c) }, OK);
            three.update();
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(three.c) }, OK);
            let mut info = common::EventInfo::default();
            unsafe {
                assert_eq!(fmi2EnterEventMode(two.c), OK);
                assert_eq!(fmi2NewDiscreteStates(two.c, &mut info.0), OK);
                assert_eq!(fmi2EnterContinuousTimeMode(two.c), OK);
            }
        }
    }
    assert!(events > 1, "the bump engages switches");
    // the events are counted from 1 in the log
    let log = three.log.lock().unwrap().clone();
    for n in 1..=2 {
        assert!(log.iter().any(|m| m.starts_with(&format!("state event {n} at t = "))), "event {n} not logged: {log:?}");
    }
}

/// The committed FMI 3.0 model description is what the table generates.
#[test]
fn committed_fmi3_model_description_matches_the_table() {
    let committed = include_str!("../modelDescription/TrackedStation-fmi3.xml");
    assert!(
        committed == tracked_station::fmi::fmi3::model_description::model_description(),
        "modelDescription/TrackedStation-fmi3.xml drifted: run `cargo run -p build_fmu -- --update-model-description`"
    );
    assert!(committed.contains(&format!("instantiationToken=\"{}\"", guid())));
}

/// An FMI 3.0 instance speaks FMI 3.0: its messages name the fmi3 functions, and after
/// fmi3Error only restoring a state, resetting and freeing work (FMI 3.0 §2.2.3), where
/// FMI 2.0 still allows reading values.
#[test]
fn after_an_fmi3_error_values_cannot_be_read() {
    let f = Fmu3::new(false);
    f.init();
    let (mut a, mut b, mut c, mut last) = (0, 0, 0, 0.0);
    assert_eq!(unsafe { fmi3DoStep(f.c, 5.0, 1e-3, 0, &mut a, &mut b, &mut c, &mut last) }, ERROR);
    assert!(f.last().starts_with("fmi3DoStep: "), "{}", f.last());
    assert_eq!(f.reals(&[vr("hull.z")]).0, ERROR);
    assert!(f.last().contains("fmi3GetFloat64: illegal call in state Error"), "{}", f.last());
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    // FMI 2.0 reads values after its error
    let two = Fmu::started(&[], &[], None);
    assert_eq!(two.step(5.0, 1e-3), ERROR);
    let mut v = 0.0;
    let r = vr("hull.z");
    assert_eq!(unsafe { fmi2GetReal(two.c, &r, 1, &mut v) }, OK);
}

/// No FMI 2.0 name reaches an FMI 3.0 user: not in the FMI 3.0 model description, and not
/// in the messages of the steps the work budget refuses (their texts are the model's, the
/// function named by the ABI the instance was created through).
#[test]
fn an_fmi3_instance_names_no_fmi2_function() {
    let committed = include_str!("../modelDescription/TrackedStation-fmi3.xml");
    assert!(!committed.contains("fmi2"), "the FMI 3.0 description names an FMI 2.0 function or status");
    let step = |f: &Fmu3, h: f64| {
        let (mut a, mut b, mut c, mut last) = (0, 0, 0, 0.0);
        unsafe { fmi3DoStep(f.c, 0.0, h, 0, &mut a, &mut b, &mut c, &mut last) }
    };
    // the adaptive solver: a step of 1e12 s needs more internal steps than one step may take
    let adaptive = Fmu3::new(false);
    adaptive.init();
    assert_eq!(step(&adaptive, 1e12), DISCARD);
    assert!(adaptive.last().starts_with("fmi3DoStep: ") && adaptive.last().contains("internal steps"), "{}", adaptive.last());
    // RK4 at 1e-6 s over 100 s: the same refusal, naming the fixed step
    let fixed = Fmu3::new(false);
    let (method, h) = (vr("solver.method"), vr("solver.fixedStep"));
    assert_eq!(unsafe { fmi3SetInt64(fixed.c, &method, 1, &2, 1) }, OK);
    assert_eq!(unsafe { fmi3SetFloat64(fixed.c, &h, 1, &1e-6, 1) }, OK);
    fixed.init();
    assert_eq!(step(&fixed, 100.0), DISCARD);
    assert!(fixed.last().contains("solver.fixedStep = 1e-6 s"), "{}", fixed.last());
    for f in [&adaptive, &fixed] {
        let log = f.log.lock().unwrap();
        assert!(log.iter().all(|m| !m.contains("fmi2")), "{log:?}");
    }
}

/// An instance created with these fmi3Boolean bytes for loggingOn and eventModeUsed.
fn instantiated_with(logging_on: u8, event_mode_used: u8) -> (fmi3Instance, Box<Log>) {
    let log: Box<Log> = Box::new(Mutex::new(vec![]));
    let env = &*log as *const Log as *mut c_void;
    let (name, token) = (CString::new("bytes").unwrap(), CString::new(guid()).unwrap());
    let c =
        unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, logging_on, event_mode_used, 0, std::ptr::null(), 0, env, Some(record), None) };
    (c, log)
}

/// fmi3Boolean arguments are bytes, and any non-zero byte is true (C's bool is one byte; an
/// importer may pass any): loggingOn = 0x02 or 0xFF logs debug messages as 0x01 does,
/// toleranceDefined = 0x02 gives the tolerance, eventModeUsed = 0x02 is refused.
#[test]
fn any_non_zero_boolean_byte_is_true() {
    for (byte, on) in [(0u8, false), (1, true), (2, true), (0xFF, true)] {
        let (c, log) = instantiated_with(byte, 0);
        assert!(!c.is_null());
        assert_eq!(unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
        let initialised = log.lock().unwrap().iter().any(|m| m.starts_with("initialised"));
        assert_eq!(initialised, on, "loggingOn = {byte:#04x}");
        // the same byte switches logging through fmi3SetDebugLogging
        assert_eq!(unsafe { fmi3SetDebugLogging(c, 0, 0, std::ptr::null()) }, OK);
        assert_eq!(unsafe { fmi3SetDebugLogging(c, byte, 0, std::ptr::null()) }, OK);
        assert_eq!(unsafe { fmi3Reset(c) }, OK);
        let reset = log.lock().unwrap().iter().any(|m| m.starts_with("reset"));
        assert_eq!(reset, on, "fmi3SetDebugLogging({byte:#04x})");
        unsafe { fmi3FreeInstance(c) };
    }
    // a tolerance outside the solver's range, given with toleranceDefined = 0x02: clamped,
    // with fmi3Warning (it is not ignored)
    let (c, _log) = instantiated_with(1, 0);
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, 2, 0.5, 0.0, 0, 0.0) }, WARNING);
    unsafe { fmi3FreeInstance(c) };
    let (c, log) = instantiated_with(1, 2);
    assert!(c.is_null(), "eventModeUsed = 0x02 accepted");
    assert!(log.lock().unwrap().iter().any(|m| m.contains("eventModeUsed")), "{log:?}");
}

/// Messages in FMI 3.0's words: a variable of the wrong type is "an Enumeration" or "an
/// Int32" variable, and a NULL FMU-state pointer is named as such.
#[test]
fn fmi3_messages_name_types_and_arguments_in_good_english() {
    let f = Fmu3::new(false);
    f.init();
    let (profile, class) = (vr("road.profile"), vr("road.isoClass"));
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(f.c, &profile, 1, &mut x, 1) }, ERROR);
    assert!(f.last().contains("is an Enumeration variable"), "{}", f.last());
    let g = Fmu3::new(false);
    g.init();
    let mut n = 0i64;
    assert_eq!(unsafe { fmi3GetInt64(g.c, &class, 1, &mut n, 1) }, ERROR);
    assert!(g.last().contains("is an Int32 variable"), "{}", g.last());
    let h = Fmu3::new(false);
    assert_eq!(unsafe { fmi3FreeFMUState(h.c, std::ptr::null_mut()) }, ERROR);
    assert!(h.last().contains("FMU-state pointer is NULL") && !h.last().contains("FMUstate"), "{}", h.last());
}

/// FMI 3.0's event-mode functions are common to both interfaces: on a co-simulation
/// instance, which has no event mode here (hasEventMode = false), they are refused as not
/// offered, naming that attribute; fmi3EvaluateDiscreteStates is refused in model exchange
/// too (providesEvaluateDiscreteStates = false). fmi3EnterEventMode and
/// fmi3UpdateDiscreteStates still work in model exchange.
#[test]
fn event_mode_functions_are_refused_for_what_they_are() {
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
    type Call = fn(&Fmu3, &mut [u8; 5], &mut f64) -> i32;
    let calls: [(&str, Call); 3] = [
        ("fmi3EnterEventMode", |f, _, _| unsafe { fmi3EnterEventMode(f.c) }),
        ("fmi3UpdateDiscreteStates", |f, o, t| {
            let [a, b, c, d, e] = o;
            unsafe { fmi3UpdateDiscreteStates(f.c, a, b, c, d, e, t) }
        }),
        ("fmi3EvaluateDiscreteStates", |f, _, _| unsafe { fmi3EvaluateDiscreteStates(f.c) }),
    ];
    for (name, call) in calls {
        let f = Fmu3::new(false);
        f.init();
        let mut out = [0u8; 5];
        assert_eq!(call(&f, &mut out, &mut t), ERROR, "{name}");
        assert!(f.last().contains("not offered") && f.last().contains("hasEventMode = false"), "{name}: {}", f.last());
        // the instance lives on: a refused feature is no illegal call
        let (mut x, mut y, mut z, mut last) = (0, 0, 0, 0.0);
        assert_eq!(unsafe { fmi3DoStep(f.c, 0.0, 1e-3, 0, &mut x, &mut y, &mut z, &mut last) }, ERROR, "{name}: after fmi3Error only a reset");
    }
    let m = Fmu3::new(true);
    m.init();
    assert_eq!(unsafe { fmi3EvaluateDiscreteStates(m.c) }, ERROR);
    assert!(m.last().contains("providesEvaluateDiscreteStates = false"), "{}", m.last());
    let m = Fmu3::new(true);
    m.init();
    assert_eq!(unsafe { fmi3EnterEventMode(m.c) }, OK, "{}", m.last());
    assert_eq!(unsafe { fmi3UpdateDiscreteStates(m.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t) }, OK, "{}", m.last());
}
