//! The fuzzing harness shared by three drivers: the deterministic fuzzer of the test
//! command (`tests/fuzz.rs`, SplitMix64 from a seed), the replay of the committed libFuzzer
//! corpus (`tests/fuzz_corpus.rs`), and the coverage-guided cargo-fuzz targets (`fuzz/`),
//! which feed it the fuzzer's bytes.
//!
//! `execution` runs the test kit's call-sequence fuzzer on the station
//! (`fmi_testkit::fuzz::calls`: 1–60 FMI calls chosen by the source, any function in any
//! state, with valid, invalid, NULL and extreme arguments; unknown value references, NaN and
//! infinite values, negative, tiny or huge steps, corrupted serialized states; its
//! invariants are the kit's, with the station's `energy.dissipated` and `ride.vdv` never
//! decreasing between two successful steps). `deserialize` feeds arbitrary bytes
//! (optionally resealed with a valid length and checksum, so that they reach the payload
//! checks) to fmi2DeSerializeFMUstate, then fmi2SetFMUstate and a few steps. Invariants (a
//! violation is a finding):
//! - the process survives (a crash fails the run);
//! - every status is fmi2OK…fmi2Error: fmi2Fatal would mean a caught panic, i.e. a bug;
//! - every output read with fmi2OK is finite;
//! - fmi2FreeInstance always works.

// each driver uses part of the harness
#![allow(dead_code)]

use super::common::*;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::variables::{vr_of, VARIABLES};

pub use fmi_testkit::fuzz::{Rng, Tally};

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

/// One execution of the test kit's call-sequence fuzzer (`fmi_testkit::fuzz::calls`) on the
/// station: every variable of the table with a typical value, the inputs set three times in
/// four, the parameters and inputs reading back what was set (the station checks them when
/// it uses them), `energy.dissipated` and `ride.vdv` never decreasing over consecutive
/// steps, input derivatives given.
pub fn execution(rng: &mut Rng, tally: &mut Tally) {
    fmi_testkit::fuzz::calls(&fmi_testkit::fmi2_api!(tracked_station::fmi::fmi2::ffi), &fixture(), &space(), rng, tally);
}

/// The station's variables as the kit's fuzzer sets and reads them.
pub fn space() -> fmi_testkit::fuzz::Space {
    use tracked_station::fmi::variables::{BaseType, Kind};
    let of = |want: fn(&tracked_station::fmi::variables::Variable) -> bool| VARIABLES.iter().filter(|v| want(v)).map(|v| v.vr).collect::<Vec<u32>>();
    fmi_testkit::fuzz::Space {
        reals: VARIABLES.iter().filter(|v| v.base_type() == BaseType::Real).map(|v| (v.vr, typical(v.vr))).collect(),
        integers: of(|v| v.base_type() == BaseType::Integer).into_iter().map(|vr| (vr, vec![0, 1, 2, 3, 4, 8, 9, -1, i32::MAX])).collect(),
        end: VARIABLES.len() as u32,
        inputs: INPUTS.to_vec(),
        booleans: of(|v| v.base_type() == BaseType::Boolean),
        read_back: of(|v| matches!(v.kind, Kind::RealParameter { .. } | Kind::RealInput { .. })),
        non_decreasing: monotone().to_vec(),
        input_derivatives: true,
    }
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
