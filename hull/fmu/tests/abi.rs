//! TrackedHull through its C ABI, for what is the hull's own (the state machine, misuse and
//! FMU states common to every model are the test families', `tests/families.rs`): its
//! refusals with their messages, its FMU states, and its motion against closed forms.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;
use tracked_hull::model_description::guid;
use tracked_hull::variables::vr_of;
use tracked_hull_fmu::*;

type Log = Mutex<Vec<(i32, String)>>;

unsafe extern "C" fn record(env: *mut c_void, _name: *const c_char, status: c_int, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()));
}

/// The logger as FMI declares it (variadic); on x86-64 System V a non-variadic function
/// with the fixed arguments is called correctly through a variadic pointer.
fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    fmi2CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<Fixed, fmu_common::c_api::fmi2CallbackLogger>(record) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;
const G: f64 = 9.80665;

fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

struct Hull {
    c: fmi2Component,
    log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Hull {
    fn new() -> Hull {
        let log: Box<Log> = Box::new(Mutex::new(vec![]));
        let cb = Box::new(callbacks(&log));
        let (n, g) = (CString::new("hull").unwrap(), CString::new(guid()).unwrap());
        let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &*cb, 0, 1) };
        assert!(!c.is_null());
        Hull { c, log, _cb: cb }
    }

    /// Instantiated, parameters set, initialised at t = 0.
    fn started(reals: &[(&str, f64)], count: i32) -> Hull {
        let h = Hull::new();
        assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(h.set_int("stationCount", count), OK);
        for (n, v) in reals {
            assert_eq!(h.set(n, *v), OK, "{n}: {}", h.last());
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, OK, "{}", h.last());
        h
    }

    fn set(&self, name: &str, v: f64) -> i32 {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &v) }
    }

    fn set_int(&self, name: &str, v: i32) -> i32 {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &v) }
    }

    fn get_int(&self, name: &str) -> i32 {
        let r = vr(name);
        let mut v = -1;
        assert_eq!(unsafe { fmi2GetInteger(self.c, &r, 1, &mut v) }, OK, "{name}: {}", self.last());
        v
    }

    fn get(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &r, 1, &mut v) }, OK, "{name}: {}", self.last());
        v
    }

    fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    fn last(&self) -> String {
        self.log.lock().unwrap().last().map(|m| m.1.clone()).unwrap_or_default()
    }
}

impl Drop for Hull {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// An instance initialised at t = 0 with the default hull (every function in every state is
/// the test families': tests/families.rs).
fn initialised() -> Hull {
    let h = Hull::new();
    assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, OK);
    h
}

// ---- misuse -------------------------------------------------------------------------

#[test]
fn instantiation_is_refused_with_a_reason() {
    let log: Box<Log> = Box::new(Mutex::new(vec![]));
    let cb = callbacks(&log);
    let name = CString::new("h").unwrap();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let good = CString::new(guid()).unwrap();
    unsafe {
        assert!(fmi2Instantiate(name.as_ptr(), 1, bad.as_ptr(), std::ptr::null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(name.as_ptr(), 0, good.as_ptr(), std::ptr::null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(std::ptr::null(), 1, good.as_ptr(), std::ptr::null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(name.as_ptr(), 1, good.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0).is_null());
    }
    let msgs: Vec<String> = log.lock().unwrap().iter().map(|m| m.1.clone()).collect();
    assert!(msgs[0].contains("does not match"), "{msgs:?}");
    assert!(msgs[1].contains("co-simulation FMU"), "{msgs:?}");
    assert!(msgs[2].contains("instance name"), "{msgs:?}");
}

#[test]
fn bad_values_are_refused_by_name_and_change_nothing() {
    let h = Hull::new();
    assert_eq!(h.set("hull.mass", -5.0), ERROR);
    assert!(h.last().contains("hull.mass = -5 is refused: it must lie in [1, 1e7]"), "{}", h.last());
    let h = initialised();
    assert_eq!(h.set("station3.force0", f64::NAN), ERROR);
    assert!(h.last().contains("station3.force0 = NaN is refused: it must be a finite number"), "{}", h.last());
    let h = initialised();
    // two values, the second bad: neither is stored
    let vrs = [vr("station1.force0"), vr("station2.force0")];
    let vals = [123.0, f64::INFINITY];
    assert_eq!(unsafe { fmi2SetReal(h.c, vrs.as_ptr(), 2, vals.as_ptr()) }, ERROR);
    let h2 = initialised();
    assert_eq!(h2.get("station1.force0"), 0.0);
    assert_eq!(h2.set("hull.mass", 10.0), ERROR);
    assert!(h2.last().contains("fixed parameter"), "{}", h2.last());
    let h3 = initialised();
    assert_eq!(h3.set("hull.z", 1.0), ERROR);
    assert!(h3.last().contains("output"), "{}", h3.last());
    let h4 = Hull::new();
    assert_eq!(h4.set_int("stationCount", 17), ERROR);
    assert!(h4.last().contains("stationCount = 17 is refused: it must lie in [1, 16]"), "{}", h4.last());
    let h5 = initialised();
    let r = 9999;
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(h5.c, &r, 1, &mut x) }, ERROR);
    assert!(h5.last().contains("value reference 9999"), "{}", h5.last());
    let h6 = initialised();
    let r = vr("hull.mass");
    let mut b = 0;
    assert_eq!(unsafe { fmi2GetBoolean(h6.c, &r, 1, &mut b) }, ERROR);
    assert!(h6.last().contains("hull.mass is a Real"), "{}", h6.last());
    let h7 = initialised();
    assert_eq!(unsafe { fmi2GetReal(h7.c, std::ptr::null(), 1, &mut x) }, ERROR);
    assert!(h7.last().contains("vr[] is NULL"), "{}", h7.last());
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1) }, ERROR);
}

/// Slopes that cancel the hull's mass are a wiring fault: every call that needs the
/// accelerations refuses them alike, fmi2Error with the same reason.
#[test]
fn singular_slopes_are_refused_alike_by_every_call() {
    let reason = |h: &Hull| h.last().split_once(": ").map(|(_, r)| r.to_string()).unwrap_or_default();
    let read = initialised();
    assert_eq!(read.step(0.0, 0.01), OK);
    assert_eq!(read.set("station1.forceSlope", 1e9), OK);
    let (r, mut x) = (vr("hull.a"), 0.0);
    assert_eq!(unsafe { fmi2GetReal(read.c, &r, 1, &mut x) }, ERROR);
    let step = initialised();
    assert_eq!(step.step(0.0, 0.01), OK);
    assert_eq!(step.set("station1.forceSlope", 1e9), OK);
    assert_eq!(step.step(0.01, 0.01), ERROR);
    assert!(reason(&read).contains("no solution") && reason(&read).contains("t = 0.01 s"), "{}", read.last());
    assert_eq!(reason(&read), reason(&step));
    // the state is kept: it is still readable (FMI 2.0 allows reads after an error)
    assert_eq!(step.get("energy.stationWork"), read.get("energy.stationWork"));
}

/// Loads too large for a finite acceleration (1e303 N: Σ F overflows) are refused by name,
/// the load of the largest size with its value, not as an inertia that is not usable.
#[test]
fn loads_too_large_are_refused_naming_the_load() {
    let h = initialised();
    assert_eq!(h.step(0.0, 0.01), OK);
    assert_eq!(h.set("station3.force0", 1e303), OK);
    assert_eq!(h.set("station4.force0", 1e303), OK);
    assert_eq!(h.set("station5.moment0", -1e308), OK);
    let (r, mut x) = (vr("hull.a"), 0.0);
    assert_eq!(unsafe { fmi2GetReal(h.c, &r, 1, &mut x) }, ERROR);
    let m = h.last();
    assert!(m.contains("station5.moment0 = -1e308 N.m") && !m.contains("inertia"), "{m}");
    let step = initialised();
    assert_eq!(step.step(0.0, 0.01), OK);
    assert_eq!(step.set("station2.force0", 1.5e308), OK);
    assert_eq!(step.set("station3.force0", 1e308), OK);
    assert_eq!(step.step(0.01, 0.01), ERROR);
    assert!(step.last().contains("station2.force0 = 1.5e308 N"), "{}", step.last());
}

/// A step whose end is not a finite state (fmi2DoStep(0, 1e160): h² overflows) is a
/// Discard with the last good time, and the hull stays where it was; a step from another
/// time than the FMU's is refused.
#[test]
fn a_step_to_a_state_that_is_not_finite_is_a_discard_and_changes_nothing() {
    let h = initialised();
    assert_eq!(h.step(0.0, 0.01), OK);
    let before = ["hull.z", "hull.v", "energy.mechanical", "energy.stationWork"].map(|n| h.get(n).to_bits());
    assert_eq!(h.step(0.01, 1e160), DISCARD);
    assert!(h.last().contains("not a finite number") && h.last().contains("t = 0.01 s"), "{}", h.last());
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h.c, 2, &mut t) }, OK);
    assert_eq!(t, 0.01);
    assert_eq!(["hull.z", "hull.v", "energy.mechanical", "energy.stationWork"].map(|n| h.get(n).to_bits()), before);
    let h = initialised();
    assert_eq!(h.step(0.5, 0.01), ERROR);
    assert!(h.last().contains("does not match the FMU's time"), "{}", h.last());
}

/// At t = 1e10 s the spacing of doubles is 1.9e-6 s: a step of 1e-7 s does not move time
/// and is refused, the hull unchanged (it would otherwise fall through a step of no time).
#[test]
fn a_step_that_does_not_move_time_is_refused() {
    let h = Hull::new();
    assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 1e10, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, OK);
    assert_eq!(h.step(1e10, 1e-3), OK);
    let v = h.get("hull.v");
    assert_eq!(h.step(1e10 + 1e-3, 1e-7), ERROR);
    assert!(h.last().contains("does not advance time"), "{}", h.last());
    assert_eq!(h.get("hull.v"), v);
}

/// The communication point may differ from the FMU's time by 1e-9 of it (1 ms at 1e6 s);
/// the clock then moves to the point plus the step, and the hull integrates exactly the
/// time its clock moves: in free fall (no loads) v = −g·(t − t0) (closed form).
#[test]
fn the_clock_moves_by_the_time_integrated() {
    let t0 = 1e6;
    let h = Hull::new();
    assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, t0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, OK);
    assert_eq!(h.step(t0, 1e-3), OK);
    assert_eq!(h.step(t0 + 1.9e-3, 1e-3), OK);
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h.c, 2, &mut t) }, OK);
    assert!((t - (t0 + 2.9e-3)).abs() < 1e-9, "{t}");
    let v = h.get("hull.v");
    assert!((v + G * (t - t0)).abs() < 1e-6 * G * (t - t0), "v = {v}, −g·(t − t0) = {}", -G * (t - t0));
}

// ---- FMU states ---------------------------------------------------------------------

#[test]
fn fmu_states_restore_and_serialize_bit_for_bit() {
    let h = Hull::started(&[], 14);
    for k in 1..=14 {
        assert_eq!(h.set(&format!("station{k}.force0"), 3700.0 * G + 10.0 * k as f64), OK);
        assert_eq!(h.set(&format!("station{k}.forceSlope"), -58.9), OK);
    }
    for i in 0..10 {
        assert_eq!(h.step(i as f64 * 0.01, 0.01), OK);
    }
    let mut s = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut s) }, OK);
    let names = ["hull.z", "hull.v", "hull.pitch", "hull.pitchRate", "station5.zOut", "energy.stationWork"];
    let run = |h: &Hull, t0: f64| {
        for i in 0..20 {
            assert_eq!(h.step(t0 + i as f64 * 0.01, 0.01), OK);
        }
        names.map(|n| h.get(n).to_bits())
    };
    let first = run(&h, 0.1);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, OK);
    assert_eq!(run(&h, 0.1), first);
    // serialized, into a fresh instance
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, s, &mut size) }, OK);
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, s, bytes.as_mut_ptr(), size) }, OK);
    let other = Hull::new();
    let mut s2 = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut s2) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, s2) }, OK);
    assert_eq!(run(&other, 0.1), first);
    bytes[3] ^= 1;
    let mut s3 = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut s3) }, ERROR);
    assert!(other.last().contains("not a TrackedHull state"), "{}", other.last());
    unsafe {
        fmi2FreeFMUstate(h.c, &mut s);
        fmi2FreeFMUstate(other.c, &mut s2);
    }
    assert!(s.is_null() && s2.is_null());
}

/// A serialized state of a stepped hull with distinctive parameter values, and its size.
fn serialized_state(h: &Hull) -> Vec<u8> {
    let mut s = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut s) }, OK);
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, s, &mut size) }, OK);
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, s, bytes.as_mut_ptr(), size) }, OK);
    unsafe { fmi2FreeFMUstate(h.c, &mut s) };
    bytes.iter().map(|&b| b as u8).collect()
}

/// Deserialize: the status and the message.
fn deserialize(h: &Hull, bytes: &[u8]) -> (i32, String) {
    let mut s = std::ptr::null_mut();
    let status = unsafe { fmi2DeSerializeFMUstate(h.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
    if !s.is_null() {
        unsafe { fmi2FreeFMUstate(h.c, &mut s) };
    }
    (status, h.last())
}

/// Replace the one occurrence of `from`'s bytes with `to`'s.
fn replaced(bytes: &[u8], from: f64, to: f64) -> Vec<u8> {
    let pat = from.to_le_bytes();
    let at: Vec<usize> = (0..bytes.len() - 8).filter(|&i| bytes[i..i + 8] == pat).collect();
    assert_eq!(at.len(), 1, "{from} occurs {} times", at.len());
    let mut b = bytes.to_vec();
    b[at[0]..at[0] + 8].copy_from_slice(&to.to_le_bytes());
    b
}

/// A serialized state is refused when a single bit of it is flipped, anywhere: every bit
/// of a stepped hull's state is tried.
#[test]
fn every_single_bit_flip_of_a_serialized_state_is_refused() {
    let h = Hull::started(&[], 14);
    assert_eq!(h.set("station2.force0", 12345.0), OK);
    for i in 0..3 {
        assert_eq!(h.step(i as f64 * 0.01, 0.01), OK);
    }
    let bytes = serialized_state(&h);
    let other = Hull::new();
    assert_eq!(deserialize(&other, &bytes).0, OK);
    let mut accepted = vec![];
    for bit in 0..bytes.len() * 8 {
        let mut bad = bytes.clone();
        bad[bit / 8] ^= 1 << (bit % 8);
        if deserialize(&other, &bad).0 != ERROR {
            accepted.push(bit);
        }
    }
    assert!(accepted.is_empty(), "{} of {} single-bit flips accepted, e.g. bit {:?}", accepted.len(), bytes.len() * 8, accepted.first());
}

/// A state edited with its checksum recomputed is held to the rules the setters enforce:
/// each field a setter would refuse is refused, by name; and a state of another format
/// version is refused naming both versions.
#[test]
fn a_restored_state_obeys_the_setters_rules() {
    let h = Hull::started(&[("hull.mass", 12345.678), ("hull.cgX", 0.123456789), ("hull.pitchInertia", 98765.4321)], 14);
    assert_eq!(h.step(0.0, 0.01), OK);
    let bytes = serialized_state(&h);
    let other = Hull::new();
    assert_eq!(deserialize(&other, &fmi_testkit::resealed(bytes.clone())).0, OK);
    for (name, from, to) in [("hull.mass", 12345.678, 1e-300), ("hull.mass", 12345.678, 1e300), ("hull.cgX", 0.123456789, 1e200), ("hull.pitchInertia", 98765.4321, f64::NAN)] {
        let (status, message) = deserialize(&other, &fmi_testkit::resealed(replaced(&bytes, from, to)));
        assert_eq!(status, ERROR, "{name} = {to:e} accepted");
        assert!(message.contains(&format!("{name} = ")), "{name}: {message}");
    }
    let mut older = bytes.clone();
    older[8..12].copy_from_slice(&2u32.to_le_bytes());
    let (status, message) = deserialize(&other, &fmi_testkit::resealed(older));
    assert_eq!(status, ERROR);
    assert!(message.contains("format version 2") && message.contains("reads version 5"), "{message}");
}

// ---- motion against closed forms ----------------------------------------------------

/// A hull on four linear springs k at x = ±a, ±b (symmetric about the CG, at its height) is
/// two decoupled oscillators: ω_z² = 4k/m, ω_φ² = 2k(a² + b²)/J (closed form). The test
/// plays the springs: each step it feeds F_i = −k·z_Pi (gravity balanced by a preload) and
/// measures the periods from the zero crossings, at two steps: the scheme holds each
/// step's accelerations, so the error must fall with h.
#[test]
fn a_hull_on_springs_oscillates_at_the_closed_form_frequencies() {
    let (m, j, k, a, b): (f64, f64, f64, f64, f64) = (20_000.0, 60_000.0, 2.0e6, 1.5, 0.5);
    let xs = [a, b, -b, -a];
    let wz = (4.0 * k / m).sqrt();
    let wp = (2.0 * k * (a * a + b * b) / j).sqrt();
    let period_error = |h_step: f64, pitch: bool| {
        let mut params = vec![("hull.mass", m), ("hull.pitchInertia", j), ("hull.cgX", 0.0), ("hull.cgZ", 0.0)];
        let names: Vec<(String, String)> = (1..=4).map(|i| (format!("station{i}.pivotX"), format!("station{i}.pivotZ"))).collect();
        for (i, (nx, nz)) in names.iter().enumerate() {
            params.push((nx.as_str(), xs[i]));
            params.push((nz.as_str(), 0.0));
        }
        let h = Hull::started(&params, 4);
        // initial displacement through a one-off impulse: start at rest, then the springs see
        // an offset of 1 cm (bounce) or 1 mrad (pitch) in their rest position
        let offset = |i: usize| if pitch { 1e-3 * xs[i] } else { 0.01 };
        let mut crossings = vec![];
        let (mut t, mut prev) = (0.0, 0.0);
        let signal = |h: &Hull| if pitch { h.get("hull.pitch") - 1e-3 } else { h.get("hull.z") - 0.01 };
        while crossings.len() < 5 {
            for i in 0..4 {
                let zp = h.get(&format!("station{}.zOut", i + 1));
                assert_eq!(h.set(&format!("station{}.force0", i + 1), m * G / 4.0 - k * (zp - offset(i))), OK);
            }
            assert_eq!(h.step(t, h_step), OK);
            t += h_step;
            let s = signal(&h);
            if t > h_step && prev * s < 0.0 {
                crossings.push(t - h_step * s / (s - prev));
            }
            prev = s;
        }
        let period = (crossings[4] - crossings[0]) / 2.0;
        let exact = 2.0 * std::f64::consts::PI / if pitch { wp } else { wz };
        (period - exact).abs() / exact
    };
    for pitch in [false, true] {
        let coarse = period_error(1e-3, pitch);
        let fine = period_error(2.5e-4, pitch);
        assert!(fine < 1e-3, "pitch {pitch}: period error {fine} at 0.25 ms");
        assert!(fine < coarse, "pitch {pitch}: {fine} at 0.25 ms vs {coarse} at 1 ms");
    }
}

/// Hull free fall carrying stations under the CG that add mass m_a each through their
/// slopes: z = −½·g_eff·t², g_eff = m·g/(m + n·m_a), exactly for held accelerations.
#[test]
fn the_stations_added_mass_slows_the_fall_exactly() {
    let h = Hull::started(&[("hull.mass", 1000.0), ("hull.cgX", 0.0), ("station1.pivotX", 0.0), ("station2.pivotX", 0.0), ("station3.pivotX", 0.0)], 3);
    for k in 1..=3 {
        assert_eq!(h.set(&format!("station{k}.forceSlope"), -100.0), OK);
    }
    for i in 0..100 {
        assert_eq!(h.step(i as f64 * 0.01, 0.01), OK);
    }
    let g_eff = 1000.0 * G / 1300.0;
    assert!((h.get("hull.z") + 0.5 * g_eff).abs() < 1e-12, "{}", h.get("hull.z"));
    assert!((h.get("hull.a") + g_eff).abs() < 1e-12);
    assert!((h.get("station2.aOut") + g_eff).abs() < 1e-12);
}

/// Right after a step, before new loads are set, the accelerations are those of the new
/// time, the loads extrapolated linearly from the last two steps (a master that exchanges
/// all values at once reads them then). With loads linear in time the extrapolation is
/// exact: z̈(t) = (Σ F(t) − m·g)/m for stations under the CG (closed form). Setting the
/// loads of the new time replaces the extrapolation.
#[test]
fn accelerations_read_before_the_new_loads_are_extrapolated() {
    let h = Hull::started(&[("hull.mass", 1000.0), ("hull.cgX", 0.0), ("station1.pivotX", 0.0), ("station2.pivotX", 0.0)], 2);
    let load = |t: f64| 4000.0 + 2500.0 * t;
    let exact = |t: f64| (2.0 * load(t) - 1000.0 * G) / 1000.0;
    let steps = [0.01, 0.02, 0.015];
    let mut t = 0.0;
    for (i, dt) in steps.iter().enumerate() {
        for k in 1..=2 {
            assert_eq!(h.set(&format!("station{k}.force0"), load(t)), OK);
        }
        assert!((h.get("hull.a") - exact(t)).abs() < 1e-12, "with the loads of t = {t}");
        assert_eq!(h.step(t, *dt), OK);
        t += dt;
        let after = h.get("hull.a");
        if i == 0 {
            // one step made: nothing to extrapolate from, the step's loads are held
            assert!((after - exact(0.0)).abs() < 1e-12, "{after}");
        } else {
            assert!((after - exact(t)).abs() < 1e-9, "t = {t}: {after} vs {}", exact(t));
            assert!((h.get("driver.a") - exact(t)).abs() < 1e-9);
        }
    }
    // the inputs themselves read back as set, not extrapolated
    assert_eq!(h.get("station1.force0"), load(t - 0.015));
    // a new load replaces its own extrapolation at once; the load not set goes on along
    // its line (an importer that sets only the values that changed)
    assert_eq!(h.set("station1.force0", 0.0), OK);
    assert!((h.get("hull.a") - (load(t) - 1000.0 * G) / 1000.0).abs() < 1e-9, "{}", h.get("hull.a"));
}

/// coupling.order = 2: over a step the loads follow the line through the last two steps'
/// loads, so loads linear in time are followed exactly after the first step (which holds
/// them: there is nothing to extrapolate from yet). Closed form for stations under the CG:
/// z̈(t) = (Σ F(t) − m·g)/m with F linear in t, so z is a cubic; the only error left is the
/// first step's, δv = −c·h²/2 and δz = −c·h³/6 (c = ż̈), carried on exactly as a free motion.
/// coupling.order = 1 holds each step's loads and is off by O(h) (here 40× more).
#[test]
fn the_second_order_coupling_follows_loads_linear_in_time_exactly() {
    let (m, h_step) = (1000.0, 0.01);
    let load = |t: f64| 4000.0 + 2500.0 * t;
    let c = 2.0 * 2500.0 / m;
    let a0 = (2.0 * load(0.0) - m * G) / m;
    let exact = |t: f64| 0.5 * a0 * t * t + c * t * t * t / 6.0;
    let run = |order: i32| {
        assert_eq!(Hull::started(&[], 14).get_int("coupling.order"), 2, "the default");
        let h = Hull::new();
        assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        for (name, x) in [("hull.mass", m), ("hull.cgX", 0.0), ("station1.pivotX", 0.0), ("station2.pivotX", 0.0)] {
            assert_eq!(h.set(name, x), OK);
        }
        assert_eq!(h.set_int("stationCount", 2), OK);
        assert_eq!(h.set_int("coupling.order", order), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, OK);
        let mut t = 0.0;
        for _ in 0..100 {
            for k in 1..=2 {
                assert_eq!(h.set(&format!("station{k}.force0"), load(t)), OK);
            }
            assert_eq!(h.step(t, h_step), OK);
            t += h_step;
        }
        let out = (h.get("hull.z"), h.get("hull.v"), t);
        assert_eq!(h.set_int("coupling.order", 3 - order), ERROR, "coupling.order is fixed after initialisation");
        out
    };
    let (z2, v2, t) = run(2);
    let (dz, dv) = (-c * h_step * h_step * h_step / 6.0, -c * h_step * h_step / 2.0);
    let z_expected = exact(t) + dz + dv * (t - h_step);
    assert!((z2 - z_expected).abs() < 1e-12, "order 2: z = {z2}, closed form {z_expected}");
    assert!((v2 - (0.5 * c * t * t + a0 * t + dv)).abs() < 1e-12, "order 2: v = {v2}");
    let (z1, _, _) = run(1);
    assert!((z1 - exact(t)).abs() > 40.0 * (z2 - exact(t)).abs(), "order 1 {z1} vs order 2 {z2}, exact {}", exact(t));
}

/// A long step after a very short one (a master that shortened its step to a jump in the
/// loads): the loads follow the line through the last two steps' loads for two of the short
/// steps (docs/model.md §9.3) and are held beyond, rather than taking the short step's slope
/// over the whole long step. Closed form for two stations under the CG with the force
/// F(τ) = F₂ + s·min(τ, ρ), s = (F₂ − F₁)/δ, ρ = 2δ: z̈ = (2F − m·g)/m, integrated twice.
/// The stations' work still equals the change of the hull's energy.
#[test]
fn a_long_step_after_a_short_one_follows_the_line_two_short_steps_and_holds_beyond() {
    let m = 1000.0;
    let h = Hull::started(&[("hull.mass", m), ("hull.cgX", 0.0), ("station1.pivotX", 0.0), ("station2.pivotX", 0.0)], 2);
    let set_loads = |f: f64| (1..=2).for_each(|k| assert_eq!(h.set(&format!("station{k}.force0"), f), OK));
    let (f1, f2, delta, long) = (4000.0, 4500.0, 1e-4, 0.01);
    set_loads(3900.0);
    assert_eq!(h.step(0.0, 0.01), OK);
    set_loads(f1);
    assert_eq!(h.step(0.01, delta), OK);
    let t = 0.01 + delta;
    set_loads(f2);
    let (v0, e0, w0) = (h.get("hull.v"), h.get("energy.mechanical"), h.get("energy.stationWork"));
    assert_eq!(h.step(t, long), OK);
    let (s, rho) = ((f2 - f1) / delta, 2.0 * delta);
    let a2 = (2.0 * f2 - m * G) / m;
    let dv = a2 * long + 2.0 * s / m * (rho * rho / 2.0 + rho * (long - rho));
    assert!((h.get("hull.v") - v0 - dv).abs() < 1e-12, "Δv = {}, closed form {dv}", h.get("hull.v") - v0);
    // without the reach the slope s over the whole step would add 2·s·h²/(2m) = 0.5 m/s
    assert!(dv.abs() < 0.02, "{dv}");
    // read right after the step, the loads are extrapolated as far, no further
    let a_after = (2.0 * (f2 + s * rho) - m * G) / m;
    assert!((h.get("hull.a") - a_after).abs() < 1e-9, "hull.a = {} vs {a_after}", h.get("hull.a"));
    let (de, dw) = (h.get("energy.mechanical") - e0, h.get("energy.stationWork") - w0);
    assert!((de - dw).abs() < 1e-9 * dw.abs().max(1.0), "ΔE = {de}, work {dw}");
}

/// driver.aStepStart, read after a step, is the driver.a of that step's start with the loads
/// set then: what a sequential master reads before the step, exactly, one step late.
#[test]
fn the_step_start_accelerations_are_those_of_the_loads_set_then() {
    let h = Hull::started(&[], 14);
    let mut t = 0.0;
    for i in 0..5 {
        for k in 1..=14 {
            assert_eq!(h.set(&format!("station{k}.force0"), 36_300.0 + 500.0 * (i * k) as f64), OK);
        }
        let before = [h.get("hull.a"), h.get("hull.pitchAcc"), h.get("driver.a")];
        assert_eq!(h.step(t, 0.005), OK);
        t += 0.005;
        let after = [h.get("hull.aStepStart"), h.get("hull.pitchAccStepStart"), h.get("driver.aStepStart")];
        assert_eq!(before, after, "step {i}");
    }
}

/// A step taken without new loads starts from the accelerations the hull reported before it
/// (the loads along their lines), not from the loads of the last exchange; and a load not set
/// while another is goes on along its own line (an importer that sets only what changed).
/// Reference: with loads linear in time the line is exact, z̈(t) = (Σ F(t) − m·g)/m for
/// stations under the CG (closed form), and the motion that of a run that sets every load at
/// every step.
#[test]
fn a_step_without_new_loads_starts_where_the_hull_reported() {
    let params = [("hull.mass", 1000.0), ("hull.cgX", 0.0), ("station1.pivotX", 0.0), ("station2.pivotX", 0.0)];
    let h = Hull::started(&params, 2);
    let full = Hull::started(&params, 2);
    let load = |t: f64| 4000.0 + 2500.0 * t;
    let exact = |t: f64| (2.0 * load(t) - 1000.0 * G) / 1000.0;
    let set_all = |f: &Hull, t: f64| {
        for s in 1..=2 {
            assert_eq!(f.set(&format!("station{s}.force0"), load(t)), OK);
        }
    };
    for t in [0.0, 0.01] {
        set_all(&h, t);
        assert_eq!(h.step(t, 0.01), OK);
    }
    for t in [0.0, 0.01, 0.02] {
        set_all(&full, t);
        assert_eq!(full.step(t, 0.01), OK);
    }
    // no loads set at t = 0.02: the hull reports the line, and the step starts from it
    let reported = h.get("hull.a");
    assert!((reported - exact(0.02)).abs() < 1e-9, "{reported} vs {}", exact(0.02));
    assert_eq!(h.step(0.02, 0.01), OK);
    assert_eq!(h.get("hull.aStepStart").to_bits(), reported.to_bits(), "{} vs {reported}", h.get("hull.aStepStart"));
    assert!((h.get("hull.a") - exact(0.03)).abs() < 1e-9);
    assert!((h.get("hull.z") - full.get("hull.z")).abs() < 1e-12, "{} vs {}", h.get("hull.z"), full.get("hull.z"));
    assert!((h.get("hull.v") - full.get("hull.v")).abs() < 1e-12);
    // only station 1's load set at t = 0.03 (on the line): station 2's goes on along its own
    assert_eq!(h.set("station1.force0", load(0.03)), OK);
    assert!((h.get("hull.a") - exact(0.03)).abs() < 1e-9, "{} vs {}", h.get("hull.a"), exact(0.03));
    assert_eq!(h.step(0.03, 0.01), OK);
    assert!((h.get("hull.aStepStart") - exact(0.03)).abs() < 1e-9);
}
