//! The native cost of one fmi2GetDerivatives (and one fmi2GetEventIndicators) through the
//! C ABI, against its peer measured in the same run: one evaluation of the co-simulation
//! right-hand side (`Config::evaluate`) at the same state. Medians of 15 batches of 20 000
//! calls each, on the bump at its crest.
//!     cargo run --release --example me_cost
use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::physics::station::{Inputs, Station, Q, QD, Z, ZD};
use tracked_station::physics::Params;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn batches(mut f: impl FnMut()) -> f64 {
    const N: usize = 20_000;
    let mut per_call = vec![];
    for _ in 0..15 {
        let t0 = Instant::now();
        for _ in 0..N {
            f();
        }
        per_call.push(t0.elapsed().as_secs_f64() / N as f64 * 1e9);
    }
    median(per_call)
}

fn main() {
    let name = CString::new("cost").unwrap();
    let g = CString::new(guid()).unwrap();
    let cb = fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() };
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let (mut x, mut dx, mut z) = ([0.0; 22], [0.0; 22], [0.0; 8]);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), 0);
        assert_eq!(fmi2EnterContinuousTimeMode(c), 0);
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 22), 0);
        // the bump's crest (t = 0.5 s), the hull and the arm moving
        x[1] = 0.2;
        x[3] = -1.0;
        assert_eq!(fmi2SetTime(c, 0.5), 0);
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 22), 0);
    }
    let station = Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap();
    // the model-exchange state's mechanical part (x: z, ż, θ, θ̇) in the station's order
    let mut y = station.state();
    (y[Z], y[Q], y[ZD], y[QD]) = (x[0], x[2], x[1], x[3]);
    let config = station.config;
    let inputs = Inputs::default();
    for round in 0..3 {
        let peer = batches(|| {
            black_box(config.evaluate(black_box(0.5), black_box(&y), &inputs, None).unwrap());
        });
        let der = batches(|| unsafe {
            black_box(fmi2GetDerivatives(c, dx.as_mut_ptr(), 22));
        });
        let ind = batches(|| unsafe {
            black_box(fmi2GetEventIndicators(c, z.as_mut_ptr(), 8));
        });
        println!(
            "round {round}: fmi2GetDerivatives {der:.0} ns, fmi2GetEventIndicators {ind:.0} ns, Config::evaluate (the CS right-hand side) {peer:.0} ns; ratio {:.2}",
            der / peer
        );
    }
    unsafe { fmi2FreeInstance(c) };
}
