//! The fuzzing harness shared by three drivers: the deterministic fuzzer of the test
//! command (`tests/fuzz.rs`, SplitMix64 from a seed), the replay of the committed libFuzzer
//! corpus (`tests/fuzz_corpus.rs`), and the coverage-guided cargo-fuzz targets (`fuzz/`),
//! which feed it the fuzzer's bytes.
//!
//! `execution` instantiates an FMU and makes 1–60 FMI calls chosen by the source: any
//! function, in any state, with valid, invalid, NULL and extreme arguments (unknown value
//! references, NaN and infinite values, negative, tiny or huge steps, corrupted serialized
//! states). `deserialize` feeds arbitrary bytes (optionally resealed with a valid length and
//! checksum, so that they reach the payload checks) to fmi2DeSerializeFMUstate, then
//! fmi2SetFMUstate and a few steps. Invariants (a violation is a finding):
//! - the process survives (a crash fails the run);
//! - every status is fmi2OK…fmi2Error: fmi2Fatal would mean a caught panic, i.e. a bug;
//! - every output read with fmi2OK is finite;
//! - energy.dissipated and ride.vdv never decrease between two successful steps;
//! - fmi2FreeInstance always works.

// each driver uses part of the harness
#![allow(dead_code)]

use super::common::*;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::variables::{vr_of, VARIABLES};

pub use fmi_testkit::fuzz::{Rng, Tally};

/// A value reference of the table, or one outside it.
fn vr(rng: &mut Rng) -> u32 {
    if rng.below(12) == 0 {
        rng.pick(&[VARIABLES.len() as u32, u32::MAX, 100_000])
    } else {
        rng.below(VARIABLES.len() as u64) as u32
    }
}

/// Value references of the inputs (road.zIn, road.dzIn, hull.zIn, hull.vIn, hull.aIn).
pub const INPUTS: [u32; 5] = [42, 43, 44, 45, 46];

/// A value of the size a variable has: a parameter's default (0.1 for a default of 0), 0.05
/// for the others.
pub fn typical(vr: u32) -> f64 {
    use tracked_station::fmi::variables::Kind;
    match VARIABLES.get(vr as usize).map(|v| v.kind) {
        Some(Kind::RealParameter { get, .. }) => {
            let v = get(&tracked_station::physics::Params::default());
            if v == 0.0 {
                0.1
            } else {
                v
            }
        }
        _ => 0.05,
    }
}

/// Outputs whose value never decreases.
fn monotone() -> [u32; 2] {
    [vr_of("energy.dissipated").expect("variable"), vr_of("ride.vdv").expect("variable")]
}

pub fn execution(rng: &mut Rng, tally: &mut Tally) {
    let f = Fmu::new();
    let mut t = 0.0;
    let mut states: Vec<fmi2FMUstate> = vec![];
    let mut blob: Vec<fmi2Byte> = vec![];
    let n = 1 + rng.below(60);
    let mut last_step_ok = false;
    let mut doses: Option<[f64; 2]> = None;
    // half of the executions start initialised, so that the sequences reach stepping
    if rng.below(2) == 0 {
        f.setup(None, 0.0, None);
        unsafe {
            fmi2EnterInitializationMode(f.c);
            fmi2ExitInitializationMode(f.c);
        }
    }
    for _ in 0..n {
        if rng.exhausted() {
            break;
        }
        tally.calls += 1;
        let op = rng.below(22);
        let status = unsafe {
            match op {
                0 | 1 => {
                    // mostly inputs: a parameter set after initialisation ends the sequence
                    let vr = if rng.below(4) == 0 { vr(rng) } else { rng.pick(&INPUTS) };
                    let v = rng.real(typical(vr));
                    fmi2SetReal(f.c, &vr, 1, &v)
                }
                2 => {
                    let vr = vr(rng);
                    let v = rng.pick(&[0, 1, 2, 3, 4, 8, 9, -1, i32::MAX]);
                    fmi2SetInteger(f.c, &vr, 1, &v)
                }
                3 => {
                    let k = 1 + rng.below(8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| vr(rng)).collect();
                    let mut out = vec![0.0; k];
                    let s = if rng.below(20) == 0 { fmi2GetReal(f.c, std::ptr::null(), k, out.as_mut_ptr()) } else { fmi2GetReal(f.c, vrs.as_ptr(), k, out.as_mut_ptr()) };
                    if s == OK && last_step_ok {
                        for (vr, x) in vrs.iter().zip(&out) {
                            if matches!(VARIABLES[*vr as usize].causality(), "output") && !x.is_finite() {
                                tally.findings.push(format!("{} = {x} after a successful step", VARIABLES[*vr as usize].name));
                            }
                        }
                    }
                    s
                }
                4 => {
                    let vr = vr(rng);
                    let mut v = 0;
                    fmi2GetInteger(f.c, &vr, 1, &mut v)
                }
                5 => {
                    let vr = vr(rng);
                    let mut v = 0;
                    fmi2GetBoolean(f.c, &vr, 1, &mut v)
                }
                6 => {
                    let tol = if rng.below(3) == 0 { rng.pick(&[1.0, 0.5, 1e-13, 1e-20, 1e3]) } else { rng.real(1e-6) };
                    let stop = rng.real(5.0);
                    fmi2SetupExperiment(f.c, rng.below(2) as i32, tol, 0.0, rng.below(2) as i32, stop)
                }
                7 => fmi2EnterInitializationMode(f.c),
                8 | 9 => fmi2ExitInitializationMode(f.c),
                10..=13 => {
                    let h = rng.pick(&[1e-3, 1e-2, 0.1, 1.0, 1e-6, 0.0, -1e-3, f64::NAN, 3.7, 25.0, 1e-17, 1e7, 1e12]);
                    let tc = if rng.below(15) == 0 { t + 1.0 } else { t };
                    let s = fmi2DoStep(f.c, tc, h, 0);
                    if s == OK {
                        t = tc + h;
                        tally.steps_ok += 1;
                        let vrs = monotone();
                        let mut now = [0.0; 2];
                        if fmi2GetReal(f.c, vrs.as_ptr(), 2, now.as_mut_ptr()) == OK {
                            if let Some(before) = doses.filter(|_| last_step_ok) {
                                for k in 0..2 {
                                    if now[k] < before[k] {
                                        tally.findings.push(format!("{} fell from {} to {} in a step to t = {t}", VARIABLES[vrs[k] as usize].name, before[k], now[k]));
                                    }
                                }
                            }
                            doses = Some(now);
                        }
                    }
                    if s == DISCARD {
                        tally.discards += 1;
                    }
                    last_step_ok = s == OK;
                    s
                }
                14 => fmi2Terminate(f.c),
                15 => {
                    t = 0.0;
                    last_step_ok = false;
                    fmi2Reset(f.c)
                }
                16 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let r = fmi2GetFMUstate(f.c, &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    r
                }
                17 => match states.last() {
                    Some(&s) => {
                        last_step_ok = false;
                        let r = fmi2SetFMUstate(f.c, s);
                        let mut now = 0.0;
                        if fmi2GetRealStatus(f.c, 2, &mut now) == OK {
                            t = now;
                        }
                        r
                    }
                    None => fmi2SetFMUstate(f.c, std::ptr::null_mut()),
                },
                18 => match states.last() {
                    Some(&s) => {
                        let mut size = 0usize;
                        let r = fmi2SerializedFMUstateSize(f.c, s, &mut size);
                        if r == OK {
                            blob = vec![0; size];
                            fmi2SerializeFMUstate(f.c, s, blob.as_mut_ptr(), size)
                        } else {
                            r
                        }
                    }
                    None => fmi2SerializedFMUstateSize(f.c, std::ptr::null_mut(), std::ptr::null_mut()),
                },
                19 => {
                    let mut b = blob.clone();
                    if !b.is_empty() && rng.below(2) == 0 {
                        let i = rng.below(b.len() as u64) as usize;
                        b[i] ^= 1 << rng.below(8);
                    }
                    if !b.is_empty() && rng.below(4) == 0 {
                        b.truncate(rng.below(b.len() as u64) as usize);
                    }
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let r = fmi2DeSerializeFMUstate(f.c, b.as_ptr(), b.len(), &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    r
                }
                20 => {
                    let vr = vr(rng);
                    let order = rng.pick(&[1, 2, 0, -1]);
                    let v = rng.real(0.1);
                    fmi2SetRealInputDerivatives(f.c, &vr, 1, &order, &v)
                }
                _ => {
                    let mut v = 0.0;
                    fmi2GetRealStatus(f.c, rng.pick(&[0, 1, 2, 3, 7]), &mut v)
                }
            }
        };
        if status == ERROR {
            tally.errors += 1;
        }
        // the doses are compared across consecutive successful steps only (a restored
        // state or a reset legitimately goes back)
        if status != OK || !matches!(op, 3 | 10..=13) {
            doses = None;
        }
        if !(OK..=ERROR).contains(&status) {
            tally.findings.push(format!("operation {op} returned status {status}: {}", f.last_message()));
        }
        // after an error, usually recover (reset and initialise again) to explore further
        if status == ERROR && rng.below(4) != 0 {
            unsafe {
                if fmi2Reset(f.c) != OK {
                    tally.findings.push(format!("fmi2Reset refused after operation {op}: {}", f.last_message()));
                }
                if rng.below(2) == 0 {
                    f.setup(None, 0.0, None);
                    fmi2EnterInitializationMode(f.c);
                    fmi2ExitInitializationMode(f.c);
                }
            }
            t = 0.0;
            last_step_ok = false;
        }
    }
    for mut s in states {
        unsafe { fmi2FreeFMUstate(f.c, &mut s) };
    }
    tally.executions += 1;
}

/// Arbitrary bytes as a serialized FMU state: refused with fmi2Error, or accepted, restored
/// and stepped with finite outputs. The first byte's bit 1 writes this build's format version
/// and GUID into the header, bit 0 reseals the rest (a valid length and checksum): then mutations reach the
/// payload checks behind the header's.
pub fn deserialize(data: &[u8], tally: &mut Tally) {
    let Some((&mode, rest)) = data.split_first() else { return };
    let f = Fmu::new();
    f.setup(None, 0.0, None);
    unsafe {
        fmi2EnterInitializationMode(f.c);
        fmi2ExitInitializationMode(f.c);
    }
    let mut bytes = rest.to_vec();
    if mode & 2 == 2 && bytes.len() >= 58 {
        // the format version and the model description's GUID of this build, so that a
        // corpus made before a change of either still reaches the payload
        bytes[8..12].copy_from_slice(&tracked_station::fmi::serialize::VERSION.to_le_bytes());
        bytes[20..58].copy_from_slice(tracked_station::fmi::fmi2::model_description::guid().as_bytes());
    }
    if mode & 1 == 1 {
        fmi_testkit::sealed(&mut bytes);
    }
    tally.executions += 1;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let status = unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
    tally.calls += 1;
    match status {
        OK => {
            let r = unsafe { fmi2SetFMUstate(f.c, s) };
            if !(OK..=ERROR).contains(&r) {
                tally.findings.push(format!("fmi2SetFMUstate returned {r}"));
            }
            if r == OK {
                let mut t = 0.0;
                unsafe { fmi2GetRealStatus(f.c, 2, &mut t) };
                for _ in 0..3 {
                    let st = f.step(t, 0.01);
                    if !(OK..=ERROR).contains(&st) {
                        tally.findings.push(format!("fmi2DoStep after a restored state returned {st}"));
                    }
                    if st != OK {
                        break;
                    }
                    tally.steps_ok += 1;
                    t += 0.01;
                    for v in VARIABLES.iter().filter(|v| v.causality() == "output" && v.base_type() == tracked_station::fmi::variables::BaseType::Real) {
                        let vr = vr_of(v.name).expect("variable");
                        let mut x = 0.0;
                        if unsafe { fmi2GetReal(f.c, &vr, 1, &mut x) } == OK && !x.is_finite() {
                            tally.findings.push(format!("{} = {x} with fmi2OK after a restored state", v.name));
                        }
                    }
                }
            }
            unsafe { fmi2FreeFMUstate(f.c, &mut s) };
        }
        ERROR => tally.errors += 1,
        other => tally.findings.push(format!("fmi2DeSerializeFMUstate returned {other}")),
    }
}

/// Serialized states of a few configurations, as fmi2SerializeFMUstate writes them: the
/// seeds of the state fuzzing.
pub fn genuine_states() -> Vec<Vec<u8>> {
    type Settings<'a> = (&'a [(&'a str, f64)], &'a [(&'a str, i32)]);
    let configs: [Settings; 5] = [
        (&[], &[]),
        (&[("road.speed", 12.0)], &[("road.profile", 3)]),
        (&[("solver.fixedStep", 1e-3)], &[("solver.method", 2), ("road.profile", 1)]),
        (&[], &[("coupling", 2), ("road.profile", 0)]),
        (&[("hsu.dampingRebound", 3e5)], &[("model", 2)]),
    ];
    configs
        .iter()
        .map(|(reals, ints)| {
            let f = Fmu::started(reals, ints, None);
            for k in 0..50 {
                f.step(k as f64 * 0.01, 0.01);
            }
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let mut size = 0usize;
            unsafe {
                fmi2GetFMUstate(f.c, &mut s);
                fmi2SerializedFMUstateSize(f.c, s, &mut size);
                let mut blob = vec![0 as fmi2Byte; size];
                fmi2SerializeFMUstate(f.c, s, blob.as_mut_ptr(), size);
                fmi2FreeFMUstate(f.c, &mut s);
                blob.into_iter().map(|b| b as u8).collect()
            }
        })
        .collect()
}
