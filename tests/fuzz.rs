//! Random call sequences and values through the C ABI (issue 6, item 12).
//!
//! Each execution instantiates an FMU and makes 1–60 random FMI calls: any function, in any
//! state, with valid, invalid, NULL and extreme arguments (unknown value references, NaN and
//! infinite values, negative or huge steps, corrupted serialized states). Invariants:
//! - the process survives (a crash fails the run);
//! - every status is fmi2OK…fmi2Error: fmi2Fatal would mean a caught panic, i.e. a bug;
//! - outputs read with fmi2OK after a successful step are finite;
//! - fmi2FreeInstance always works.
//!
//! `FUZZ_SECONDS` (default 3) sets the duration, `FUZZ_SEED` the first seed; the summary line
//! reports executions, calls and findings.

mod common;

use common::*;
use std::time::{Duration, Instant};
use tracked_station::fmi::ffi::*;
use tracked_station::fmi::variables::VARIABLES;
use tracked_station::physics::random_road::splitmix64;

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        splitmix64(&mut self.0)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }
    /// A value near a typical one, or an extreme.
    fn real(&mut self, typical: f64) -> f64 {
        match self.below(10) {
            0 => self.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e300, -1e300, 5e-324]),
            1 => -typical,
            _ => typical * (0.25 + 1.75 * self.unit()),
        }
    }
    fn vr(&mut self) -> u32 {
        if self.below(12) == 0 {
            self.pick(&[VARIABLES.len() as u32, u32::MAX, 100_000])
        } else {
            self.below(VARIABLES.len() as u64) as u32
        }
    }
}

/// Value references of the inputs (road.zIn, road.dzIn, hull.zIn, hull.vIn, hull.aIn).
const INPUTS: [u32; 5] = [42, 43, 44, 45, 46];

fn typical(vr: u32) -> f64 {
    use tracked_station::fmi::variables::Kind;
    match VARIABLES.get(vr as usize).map(|v| v.kind) {
        Some(Kind::RealParameter { get, .. }) => {
            let v = get(&tracked_station::physics::Params::default());
            if v == 0.0 { 0.1 } else { v }
        }
        _ => 0.05,
    }
}

#[derive(Default)]
struct Tally {
    executions: u64,
    calls: u64,
    steps_ok: u64,
    discards: u64,
    findings: Vec<String>,
}

fn execution(rng: &mut Rng, tally: &mut Tally) {
    let f = Fmu::new();
    let mut t = 0.0;
    let mut states: Vec<fmi2FMUstate> = vec![];
    let mut blob: Vec<fmi2Byte> = vec![];
    let n = 1 + rng.below(60);
    let mut last_step_ok = false;
    // half of the executions start initialised, so that the sequences reach stepping
    if rng.below(2) == 0 {
        f.setup(None, 0.0, None);
        unsafe {
            fmi2EnterInitializationMode(f.c);
            fmi2ExitInitializationMode(f.c);
        }
    }
    for _ in 0..n {
        tally.calls += 1;
        let op = rng.below(22);
        let status = unsafe {
            match op {
                0 | 1 => {
                    // mostly inputs: a parameter set after initialisation ends the sequence
                    let vr = if rng.below(4) == 0 { rng.vr() } else { rng.pick(&INPUTS) };
                    let v = rng.real(typical(vr));
                    fmi2SetReal(f.c, &vr, 1, &v)
                }
                2 => {
                    let vr = rng.vr();
                    let v = rng.pick(&[0, 1, 2, 3, 4, 8, 9, -1, i32::MAX]);
                    fmi2SetInteger(f.c, &vr, 1, &v)
                }
                3 => {
                    let k = 1 + rng.below(8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| rng.vr()).collect();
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
                    let vr = rng.vr();
                    let mut v = 0;
                    fmi2GetInteger(f.c, &vr, 1, &mut v)
                }
                5 => {
                    let vr = rng.vr();
                    let mut v = 0;
                    fmi2GetBoolean(f.c, &vr, 1, &mut v)
                }
                6 => {
                    let tol = rng.real(1e-6);
                    let stop = rng.real(5.0);
                    fmi2SetupExperiment(f.c, rng.below(2) as i32, tol, 0.0, rng.below(2) as i32, stop)
                }
                7 => fmi2EnterInitializationMode(f.c),
                8 | 9 => fmi2ExitInitializationMode(f.c),
                10..=13 => {
                    let h = rng.pick(&[1e-3, 1e-2, 0.1, 1.0, 1e-6, 0.0, -1e-3, f64::NAN, 3.7, 25.0]);
                    let tc = if rng.below(15) == 0 { t + 1.0 } else { t };
                    let s = fmi2DoStep(f.c, tc, h, 0);
                    if s == OK {
                        t = tc + h;
                        tally.steps_ok += 1;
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
                    let vr = rng.vr();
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

#[test]
fn random_call_sequences() {
    for (k, name) in ["road.zIn", "road.dzIn", "hull.zIn", "hull.vIn", "hull.aIn"].iter().enumerate() {
        assert_eq!(INPUTS[k], vr(name));
    }
    let seconds: f64 = std::env::var("FUZZ_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(3.0);
    let seed: u64 = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20261213);
    let deadline = Instant::now() + Duration::from_secs_f64(seconds);
    let mut tally = Tally::default();
    let mut rng = Rng(seed);
    while Instant::now() < deadline {
        execution(&mut rng, &mut tally);
    }
    println!(
        "fuzz: {} executions, {} calls, {} successful steps, {} discarded steps, {} findings in {seconds} s (seed {seed})",
        tally.executions,
        tally.calls,
        tally.steps_ok,
        tally.discards,
        tally.findings.len()
    );
    assert!(tally.executions > 100);
    assert!(tally.findings.is_empty(), "{:#?}", &tally.findings[..tally.findings.len().min(20)]);
}
