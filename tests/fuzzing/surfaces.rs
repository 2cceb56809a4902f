//! Fuzzing of the station's other surfaces, shared like `harness.rs` by the deterministic
//! run (`tests/fuzz.rs`), the corpus replay (`tests/fuzz_corpus.rs`) and the cargo-fuzz
//! targets `model_exchange` and `fmi3` (`fuzz/`):
//! - [`model_exchange`]: FMI 2.0 model exchange; times, continuous states and inputs set in
//!   any order, an importer's explicit Euler steps with event handling, the event and
//!   continuous-time modes, FMU states;
//! - [`fmi3`]: the FMI 3.0 functions, on a model-exchange or a co-simulation instance, the
//!   same operations plus fmi3DoStep, Booleans as arbitrary bytes and the functions of
//!   features not offered.
//!
//! Invariants (a violation is a finding): the process survives; every status is OK…Error
//! (Fatal would be a caught panic, a bug); every Real read with OK is finite, but an input's
//! or a parameter's, which read back what the importer set; every derivative, indicator,
//! state and nominal read with OK is finite, and every nominal > 0; fmi2Reset/fmi3Reset works
//! after any error; the instance is always freed.

// each driver uses part of the harness
#![allow(dead_code)]

use super::common::{EventInfo, Fmu};
use super::harness::{typical, Rng, Tally, INPUTS};
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::fmi3::ffi::*;
use tracked_station::fmi::fmi3::model_description::{INDICATOR_VR, TIME_VR};
use tracked_station::fmi::variables::VARIABLES;
use tracked_station::physics::continuous::{NX, NZ};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// A value reference: mostly an input, else any of the table, FMI 3.0's own (`time`, the
/// event indicators), or none.
fn vr(rng: &mut Rng) -> u32 {
    match rng.below(12) {
        0..=4 => rng.pick(&INPUTS),
        5 => {
            let indicator = INDICATOR_VR + rng.below(9) as u32;
            rng.pick(&[VARIABLES.len() as u32, u32::MAX, TIME_VR, indicator])
        }
        _ => rng.below(VARIABLES.len() as u64) as u32,
    }
}

/// An integer worth trying for a value reference (the enumerations' values and beyond).
fn integer(rng: &mut Rng) -> i32 {
    rng.pick(&[0, 1, 2, 3, 4, 5, 8, 9, -1, i32::MAX])
}

/// A continuous state near the current one, or an extreme.
fn perturbed(rng: &mut Rng, x: &[f64; NX]) -> [f64; NX] {
    let mut y = *x;
    match rng.below(6) {
        0 => {
            let k = rng.below(NX as u64) as usize;
            y[k] = rng.real(if x[k] == 0.0 { 0.1 } else { x[k] });
        }
        1 => {
            let k = rng.below(NX as u64) as usize;
            y[k] = rng.pick(&[-1.0, 1.0, 1e200, -1e200, 1e308, f64::NAN, 0.5]);
        }
        _ => {
            for v in y.iter_mut() {
                *v += 0.01 * (rng.unit() - 0.5) * v.abs().max(0.01);
            }
        }
    }
    y
}

/// A value reference's name, for the findings.
fn name(vr: u32) -> String {
    match vr {
        TIME_VR => "time".into(),
        _ if (INDICATOR_VR..INDICATOR_VR + NZ as u32).contains(&vr) => format!("eventIndicator {}", vr - INDICATOR_VR),
        _ => VARIABLES.get(vr as usize).map_or(format!("vr {vr}"), |v| v.name.to_string()),
    }
}

/// Every value read with OK is finite, but an input's or a parameter's, which reads back what
/// the importer set (a non-finite one is refused by name when the model next uses it: a
/// parameter at fmi2ExitInitializationMode, an input at the next evaluation).
fn readings(tally: &mut Tally, what: &str, vrs: &[u32], xs: &[f64]) {
    for (vr, x) in vrs.iter().zip(xs) {
        let set_by_importer = VARIABLES.get(*vr as usize).is_some_and(|v| matches!(v.causality(), "input" | "parameter"));
        if !x.is_finite() && !set_by_importer {
            tally.findings.push(format!("{what} of {} = {x} with OK", name(*vr)));
        }
    }
}

fn finite(tally: &mut Tally, what: &str, xs: &[f64]) {
    if let Some((k, x)) = xs.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        tally.findings.push(format!("{what}[{k}] = {x} with OK"));
    }
}

/// What the importer knows of the instance's time and state.
struct Importer {
    t: f64,
    x: [f64; NX],
    z: [f64; NZ],
}

/// FMI 2.0 model exchange.
pub fn model_exchange(rng: &mut Rng, tally: &mut Tally) {
    let f = Fmu::new_me();
    let c = f.c;
    let mut imp = Importer { t: 0.0, x: [0.0; NX], z: [0.0; NZ] };
    let mut states: Vec<fmi2FMUstate> = vec![];
    let mut blob: Vec<fmi2Byte> = vec![];
    // SAFETY (every block below): the pointers are valid for the lengths given, or NULL or
    // wrongly sized where the functions must refuse them.
    let event_iteration = |tally: &mut Tally| unsafe {
        let mut info = EventInfo::default();
        for _ in 0..10 {
            let s = fmi2NewDiscreteStates(c, &mut info.0);
            if s != OK || info.0.newDiscreteStatesNeeded == 0 {
                if s == OK && info.0.nextEventTimeDefined != 0 && !info.0.nextEventTime.is_finite() {
                    tally.findings.push(format!("nextEventTime = {} with OK", info.0.nextEventTime));
                }
                return s;
            }
        }
        OK
    };
    // initialised, after the initial event update, in Continuous-Time Mode
    let start = |tally: &mut Tally, imp: &mut Importer| unsafe {
        f.setup(None, 0.0, None);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        event_iteration(tally);
        fmi2EnterContinuousTimeMode(c);
        fmi2GetContinuousStates(c, imp.x.as_mut_ptr(), NX);
        fmi2GetEventIndicators(c, imp.z.as_mut_ptr(), NZ);
        imp.t = 0.0;
    };
    if rng.below(4) != 0 {
        start(tally, &mut imp);
    }
    let n = 1 + rng.below(60);
    for _ in 0..n {
        if rng.exhausted() {
            break;
        }
        tally.calls += 1;
        let op = rng.below(30);
        let status = unsafe {
            match op {
                0 | 1 => {
                    let vr = vr(rng);
                    let v = rng.real(typical(vr));
                    fmi2SetReal(c, &vr, 1, &v)
                }
                2 => {
                    let (vr, v) = (vr(rng), integer(rng));
                    fmi2SetInteger(c, &vr, 1, &v)
                }
                3 => {
                    let k = 1 + rng.below(8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| vr(rng)).collect();
                    let mut out = vec![0.0; k];
                    let s = fmi2GetReal(c, vrs.as_ptr(), k, out.as_mut_ptr());
                    if s == OK {
                        readings(tally, "fmi2GetReal", &vrs, &out);
                    }
                    s
                }
                4 => {
                    let tol = rng.pick(&[1e-6, 1e-3, 0.5, 1e-20, f64::NAN]);
                    fmi2SetupExperiment(c, rng.below(2) as i32, tol, rng.pick(&[0.0, 0.0, 1.0, 1e6]), rng.below(2) as i32, rng.real(5.0))
                }
                5 => fmi2EnterInitializationMode(c),
                6 => fmi2ExitInitializationMode(c),
                7 => fmi2EnterEventMode(c),
                8 => event_iteration(tally),
                9 => fmi2EnterContinuousTimeMode(c),
                10 => {
                    let t = match rng.below(5) {
                        0 => rng.pick(&[1.7e308, 1e17, -1.0, f64::NAN, f64::INFINITY, 1e10]),
                        _ => imp.t + rng.pick(&[1e-3, 0.01, 0.1, 0.4, 0.6 - imp.t]),
                    };
                    let s = fmi2SetTime(c, t);
                    if s == OK {
                        imp.t = t;
                    }
                    s
                }
                11 => {
                    let x = perturbed(rng, &imp.x);
                    let nx = if rng.below(20) == 0 { NX - 1 } else { NX };
                    let s = fmi2SetContinuousStates(c, x.as_ptr(), nx);
                    if s == OK {
                        imp.x = x;
                    }
                    s
                }
                12 => {
                    let mut dx = [0.0; NX];
                    let s = fmi2GetDerivatives(c, dx.as_mut_ptr(), NX);
                    if s == OK {
                        finite(tally, "derivative", &dx);
                    }
                    s
                }
                13 => {
                    let mut z = [0.0; NZ];
                    let s = fmi2GetEventIndicators(c, z.as_mut_ptr(), if rng.below(20) == 0 { NZ + 1 } else { NZ });
                    if s == OK {
                        finite(tally, "event indicator", &z);
                    }
                    s
                }
                14 => {
                    let mut x = [0.0; NX];
                    let nominal = rng.below(2) == 0;
                    let s = if nominal { fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), NX) } else { fmi2GetContinuousStates(c, x.as_mut_ptr(), NX) };
                    if s == OK {
                        finite(tally, if nominal { "nominal" } else { "state" }, &x);
                        if nominal && x.iter().any(|v| *v <= 0.0) {
                            tally.findings.push(format!("a nominal ≤ 0: {x:?}"));
                        }
                        if !nominal {
                            imp.x = x;
                        }
                    }
                    s
                }
                15 => {
                    let (mut enter, mut terminate) = (0, 0);
                    fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate)
                }
                16..=19 | 24.. => {
                    // an importer's explicit Euler step, then its event handling
                    let h = rng.pick(&[1e-4, 1e-3, 5e-3, 5e-3, 0.02, 0.1]);
                    let mut dx = [0.0; NX];
                    let mut s = fmi2GetDerivatives(c, dx.as_mut_ptr(), NX);
                    if s == OK {
                        finite(tally, "derivative", &dx);
                        let x: [f64; NX] = std::array::from_fn(|k| imp.x[k] + h * dx[k]);
                        s = fmi2SetTime(c, imp.t + h).max(fmi2SetContinuousStates(c, x.as_ptr(), NX));
                        if s == OK {
                            imp.t += h;
                            imp.x = x;
                            let mut z = [0.0; NZ];
                            s = fmi2GetEventIndicators(c, z.as_mut_ptr(), NZ);
                            if s == OK {
                                finite(tally, "event indicator", &z);
                                let crossed = z.iter().zip(&imp.z).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
                                imp.z = z;
                                let (mut enter, mut terminate) = (0, 0);
                                s = fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate);
                                if s <= DISCARD && (crossed || enter != 0) {
                                    s = fmi2EnterEventMode(c).max(event_iteration(tally)).max(fmi2EnterContinuousTimeMode(c));
                                    fmi2GetContinuousStates(c, imp.x.as_mut_ptr(), NX);
                                }
                            }
                        }
                    }
                    if s == OK {
                        tally.steps_ok += 1;
                    }
                    s
                }
                20 => fmi2Terminate(c),
                21 => {
                    imp.t = 0.0;
                    fmi2Reset(c)
                }
                22 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let r = fmi2GetFMUstate(c, &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    r
                }
                23 => match (states.last(), rng.below(3)) {
                    (Some(&s), 0) => fmi2SetFMUstate(c, s),
                    (Some(&s), 1) => {
                        let mut size = 0usize;
                        let r = fmi2SerializedFMUstateSize(c, s, &mut size);
                        if r == OK {
                            blob = vec![0; size];
                            fmi2SerializeFMUstate(c, s, blob.as_mut_ptr(), size)
                        } else {
                            r
                        }
                    }
                    _ => {
                        let mut b = blob.clone();
                        if !b.is_empty() && rng.below(2) == 0 {
                            let i = rng.below(b.len() as u64) as usize;
                            b[i] ^= 1 << rng.below(8);
                        }
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        let r = fmi2DeSerializeFMUstate(c, b.as_ptr(), b.len(), &mut s);
                        if !s.is_null() {
                            states.push(s);
                        }
                        r
                    }
                },
            }
        };
        account(tally, op, status, || f.last_message());
        if status == DISCARD {
            tally.discards += 1;
        }
        if status == ERROR && rng.below(4) != 0 {
            if unsafe { fmi2Reset(c) } != OK {
                tally.findings.push(format!("fmi2Reset refused after operation {op}: {}", f.last_message()));
            }
            imp.t = 0.0;
            if rng.below(4) != 0 {
                start(tally, &mut imp);
            }
        }
    }
    for mut s in states {
        unsafe { fmi2FreeFMUstate(c, &mut s) };
    }
    tally.executions += 1;
}

/// FUZZ_TRACE=1 prints every operation with its status and the instance's last message
/// (to triage a finding).
fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("FUZZ_TRACE").is_some())
}

fn account(tally: &mut Tally, op: u64, status: i32, last: impl Fn() -> String) {
    if trace() {
        eprintln!("operation {op}: status {status}: {}", last());
    }
    if status == ERROR {
        tally.errors += 1;
    }
    if !(OK..=ERROR).contains(&status) {
        tally.findings.push(format!("operation {op} returned status {status}: {}", last()));
    }
}

type Log = Mutex<Vec<String>>;

unsafe extern "C" fn record(env: *mut c_void, _status: fmi3Status, _category: *const c_char, message: *const c_char) {
    // SAFETY: env is the instance's Log, message a NUL-terminated string.
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap_or_else(|e| e.into_inner()).push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

/// FMI 3.0, model exchange or co-simulation (the first decision).
pub fn fmi3(rng: &mut Rng, tally: &mut Tally) {
    let me = rng.below(2) == 0;
    let log: Box<Log> = Box::new(Mutex::new(vec![]));
    let env = &*log as *const Log as *mut c_void;
    let (name, token) = (CString::new("fuzz").expect("no NUL"), CString::new(guid()).expect("no NUL"));
    let c = unsafe {
        if me {
            fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, env, Some(record))
        } else {
            fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, 0, 0, std::ptr::null(), 0, env, Some(record), None)
        }
    };
    if c.is_null() {
        tally.findings.push("fmi3Instantiate… refused a valid call".into());
        return;
    }
    let last = || log.lock().unwrap_or_else(|e| e.into_inner()).last().cloned().unwrap_or_default();
    let mut imp = Importer { t: 0.0, x: [0.0; NX], z: [0.0; NZ] };
    let mut states: Vec<fmi3FMUState> = vec![];
    let mut blob: Vec<u8> = vec![];
    let event_iteration = |tally: &mut Tally| unsafe {
        for _ in 0..10 {
            let (mut again, mut terminate, mut nominals, mut values, mut defined, mut next) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
            let s = fmi3UpdateDiscreteStates(c, &mut again, &mut terminate, &mut nominals, &mut values, &mut defined, &mut next);
            if s != OK || again == 0 {
                if s == OK && defined != 0 && !next.is_finite() {
                    tally.findings.push(format!("nextEventTime = {next} with OK"));
                }
                return s;
            }
        }
        OK
    };
    let start = |tally: &mut Tally, imp: &mut Importer| unsafe {
        fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
        fmi3ExitInitializationMode(c);
        if me {
            event_iteration(tally);
            fmi3EnterContinuousTimeMode(c);
            fmi3GetContinuousStates(c, imp.x.as_mut_ptr(), NX);
            fmi3GetEventIndicators(c, imp.z.as_mut_ptr(), NZ);
        }
        imp.t = 0.0;
    };
    if rng.below(4) != 0 {
        start(tally, &mut imp);
    }
    let n = 1 + rng.below(60);
    for _ in 0..n {
        if rng.exhausted() {
            break;
        }
        tally.calls += 1;
        let op = rng.below(32);
        let status = unsafe {
            match op {
                0 | 1 => {
                    let vr = vr(rng);
                    let v = rng.real(typical(vr));
                    fmi3SetFloat64(c, &vr, 1, &v, 1)
                }
                2 => {
                    let (vr, v) = (vr(rng), integer(rng));
                    if rng.below(2) == 0 {
                        fmi3SetInt32(c, &vr, 1, &v, 1)
                    } else {
                        fmi3SetInt64(c, &vr, 1, &(v as i64 * rng.pick(&[1, 1 << 33])), 1)
                    }
                }
                3 => {
                    let k = 1 + rng.below(8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| vr(rng)).collect();
                    let mut out = vec![0.0; k];
                    let s = fmi3GetFloat64(c, vrs.as_ptr(), k, out.as_mut_ptr(), k);
                    if s == OK {
                        readings(tally, "fmi3GetFloat64", &vrs, &out);
                    }
                    s
                }
                4 => {
                    // Booleans as any byte
                    let vr = vr(rng);
                    let b = rng.pick(&[0u8, 1, 2, 0xFF]);
                    match rng.below(3) {
                        0 => fmi3SetBoolean(c, &vr, 1, &b, 1),
                        1 => fmi3SetDebugLogging(c, b, 0, std::ptr::null()),
                        _ => {
                            let mut out = [0u8; 3];
                            let vrs = [vr, vr, vr];
                            fmi3GetBoolean(c, vrs.as_ptr(), 3, out.as_mut_ptr(), 3)
                        }
                    }
                }
                5 => {
                    let tol = rng.pick(&[1e-6, 1e-3, 0.5, 1e-20, f64::NAN]);
                    fmi3EnterInitializationMode(c, rng.pick(&[0, 1, 2]), tol, rng.pick(&[0.0, 0.0, 1.0, 1e6]), rng.below(2) as u8, rng.real(5.0))
                }
                6 => fmi3ExitInitializationMode(c),
                7 => fmi3EnterEventMode(c),
                8 => event_iteration(tally),
                9 => fmi3EnterContinuousTimeMode(c),
                10 => {
                    let t = match rng.below(5) {
                        0 => rng.pick(&[1.7e308, 1e17, -1.0, f64::NAN, f64::INFINITY, 1e10]),
                        _ => imp.t + rng.pick(&[1e-3, 0.01, 0.1, 0.4, 0.6 - imp.t]),
                    };
                    let s = fmi3SetTime(c, t);
                    if s == OK {
                        imp.t = t;
                    }
                    s
                }
                11 => {
                    let x = perturbed(rng, &imp.x);
                    let s = fmi3SetContinuousStates(c, x.as_ptr(), if rng.below(20) == 0 { NX + 1 } else { NX });
                    if s == OK {
                        imp.x = x;
                    }
                    s
                }
                12 => {
                    let mut dx = [0.0; NX];
                    let s = fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), NX);
                    if s == OK {
                        finite(tally, "derivative", &dx);
                    }
                    s
                }
                13 => {
                    let mut z = [0.0; NZ];
                    let s = fmi3GetEventIndicators(c, z.as_mut_ptr(), NZ);
                    if s == OK {
                        finite(tally, "event indicator", &z);
                    }
                    s
                }
                14 => {
                    let mut x = [0.0; NX];
                    let nominal = rng.below(2) == 0;
                    let s = if nominal { fmi3GetNominalsOfContinuousStates(c, x.as_mut_ptr(), NX) } else { fmi3GetContinuousStates(c, x.as_mut_ptr(), NX) };
                    if s == OK {
                        finite(tally, if nominal { "nominal" } else { "state" }, &x);
                        if nominal && x.iter().any(|v| *v <= 0.0) {
                            tally.findings.push(format!("a nominal ≤ 0: {x:?}"));
                        }
                        if !nominal {
                            imp.x = x;
                        }
                    }
                    s
                }
                15 => {
                    let (mut enter, mut terminate) = (0u8, 0u8);
                    fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut terminate)
                }
                16..=19 | 26.. if me => {
                    let h = rng.pick(&[1e-4, 1e-3, 5e-3, 5e-3, 0.02, 0.1]);
                    let mut dx = [0.0; NX];
                    let mut s = fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), NX);
                    if s == OK {
                        finite(tally, "derivative", &dx);
                        let x: [f64; NX] = std::array::from_fn(|k| imp.x[k] + h * dx[k]);
                        s = fmi3SetTime(c, imp.t + h).max(fmi3SetContinuousStates(c, x.as_ptr(), NX));
                        if s == OK {
                            imp.t += h;
                            imp.x = x;
                            let mut z = [0.0; NZ];
                            s = fmi3GetEventIndicators(c, z.as_mut_ptr(), NZ);
                            if s == OK {
                                finite(tally, "event indicator", &z);
                                let crossed = z.iter().zip(&imp.z).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
                                imp.z = z;
                                let (mut enter, mut terminate) = (0u8, 0u8);
                                s = fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut terminate);
                                if s <= DISCARD && (crossed || enter != 0) {
                                    s = fmi3EnterEventMode(c).max(event_iteration(tally)).max(fmi3EnterContinuousTimeMode(c));
                                    fmi3GetContinuousStates(c, imp.x.as_mut_ptr(), NX);
                                }
                            }
                        }
                    }
                    if s == OK {
                        tally.steps_ok += 1;
                    }
                    s
                }
                16..=19 | 26.. => {
                    let h = rng.pick(&[1e-3, 1e-2, 0.1, 1.0, 1e-6, 0.0, -1e-3, f64::NAN, 25.0, 1e-17, 1e7, 1e160]);
                    let tc = if rng.below(15) == 0 { imp.t + 1.0 } else { imp.t };
                    let (mut event, mut terminate, mut early, mut last_time) = (0u8, 0u8, 0u8, f64::NAN);
                    let s = fmi3DoStep(c, tc, h, 0, &mut event, &mut terminate, &mut early, &mut last_time);
                    if s == OK {
                        tally.steps_ok += 1;
                        imp.t = tc + h;
                        if last_time != imp.t {
                            tally.findings.push(format!("fmi3DoStep({tc}, {h}) OK with lastSuccessfulTime = {last_time}"));
                        }
                    }
                    s
                }
                20 => fmi3Terminate(c),
                21 => {
                    imp.t = 0.0;
                    fmi3Reset(c)
                }
                22 => {
                    let mut s: fmi3FMUState = std::ptr::null_mut();
                    let r = fmi3GetFMUState(c, &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    r
                }
                23 => fmi3EvaluateDiscreteStates(c),
                24 | 25 => match (states.last(), rng.below(3)) {
                    (Some(&s), 0) => fmi3SetFMUState(c, s),
                    (Some(&s), 1) => {
                        let mut size = 0usize;
                        let r = fmi3SerializedFMUStateSize(c, s, &mut size);
                        if r == OK {
                            blob = vec![0; size];
                            fmi3SerializeFMUState(c, s, blob.as_mut_ptr(), size)
                        } else {
                            r
                        }
                    }
                    _ => {
                        let mut b = blob.clone();
                        if !b.is_empty() && rng.below(2) == 0 {
                            let i = rng.below(b.len() as u64) as usize;
                            b[i] ^= 1 << rng.below(8);
                        }
                        let mut s: fmi3FMUState = std::ptr::null_mut();
                        let r = fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut s);
                        if !s.is_null() {
                            states.push(s);
                        }
                        r
                    }
                },
            }
        };
        account(tally, op, status, last);
        if status == DISCARD {
            tally.discards += 1;
        }
        if status == ERROR && rng.below(4) != 0 {
            if unsafe { fmi3Reset(c) } != OK {
                tally.findings.push(format!("fmi3Reset refused after operation {op}: {}", last()));
            }
            imp.t = 0.0;
            if rng.below(4) != 0 {
                start(tally, &mut imp);
            }
        }
    }
    unsafe {
        for mut s in states {
            fmi3FreeFMUState(c, &mut s);
        }
        fmi3FreeInstance(c);
    }
    tally.executions += 1;
}
