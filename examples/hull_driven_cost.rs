//! The work of one station in the engine-coupled vehicle, through the C ABI, as libcosim
//! drives it once per 1 ms step: set the hull's motion at the pivot (hull.zIn, hull.vIn,
//! hull.aIn), fmi2DoStep, read the six affine load outputs. 10 s of the default bump met at
//! 8 m/s, the hull's motion a 1.5 Hz, 20 mm bounce.
//!     cargo run --release --example hull_driven_cost            # wall time per step
//!     valgrind --tool=callgrind target/release/examples/hull_driven_cost   # instructions
//!     cargo run --release --example hull_driven_cost -- 14 evict   # as in the engine
//!
//! The arguments: the number of instances stepped in turn (default 1), `evict` to sweep
//! 1 MiB of memory between two instances' steps, as the engine's thread switches and the
//! other FMUs do (the step then starts with cold first-level caches), `rk4` for
//! `solver.method = fixedStep` at `solver.fixedStep` = 1 ms instead of the adaptive solver,
//! `h=<s>` for another communication step (the same 10 s), and `order=1` for the held
//! coupling (coupling.order = 1; the default is 2).
//!
//! It also times one evaluation of the right-hand side in a dependent chain, each
//! evaluation's state taken from the one before, as a step's stages are.
use std::ffi::CString;
use std::time::Instant;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::vr_of;
use tracked_station::math;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let count: usize = args.first().map_or(1, |a| a.parse().expect("the number of instances"));
    let evict = args.iter().any(|a| a == "evict");
    let mut sweep = vec![0u64; 1 << 17];
    let rk4 = args.iter().any(|a| a == "rk4");
    let order: i32 = if args.iter().any(|a| a == "order=1") { 1 } else { 2 };
    let h: f64 = args.iter().find_map(|a| a.strip_prefix("h=")).map_or(1e-3, |x| x.parse().expect("h=<seconds>"));
    let stations: Vec<_> = (0..count).map(|_| instantiate(rk4, order)).collect();
    let vr = |n: &str| vr_of(n).unwrap();
    let inputs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
    let loads = ["hull.force0", "hull.forceX0", "hull.moment0", "hull.forceSlope", "hull.forceXSlope", "hull.momentSlope"].map(vr);
    let w = 2.0 * std::f64::consts::PI * 1.5;
    let mut out = [0.0; 6];
    let mut check = 0.0;
    let mut busy = std::time::Duration::ZERO;
    let n = (10.0 / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let (sn, cs) = (math::sin(w * t), math::cos(w * t));
        let motion = [0.02 * sn, 0.02 * w * cs, -0.02 * w * w * sn];
        for &c in &stations {
            if evict {
                for (i, x) in sweep.iter_mut().enumerate().step_by(8) {
                    *x = x.wrapping_add(i as u64);
                }
            }
            let t0 = Instant::now();
            unsafe {
                assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 3, motion.as_ptr()), 0);
                assert_eq!(fmi2DoStep(c, t, h, 1), 0);
                assert_eq!(fmi2GetReal(c, loads.as_ptr(), 6, out.as_mut_ptr()), 0);
            }
            busy += t0.elapsed();
            check += out[0];
        }
    }
    let per_step = busy.as_secs_f64() / (n * count) as f64 * 1e9;
    println!(
        "{per_step:.0} ns per step of {} ms (set 3 inputs, fmi2DoStep, get 6 loads; {count} instance(s), coupling.order {order}{}{}); checksum {check:.6e} {}",
        h * 1e3,
        if evict { ", caches evicted before each" } else { "" },
        if rk4 { ", RK4 at 1 ms" } else { "" },
        sweep[8]
    );
    for c in stations {
        unsafe { fmi2FreeInstance(c) };
    }
    println!("{:.0} ns per evaluation of the right-hand side in a dependent chain", chained_evaluation());
}

/// ns per evaluation (`Config::evaluate_in` with a gas memo) when each evaluation's state
/// moves by its own rates, as the stages of a step do.
fn chained_evaluation() -> f64 {
    use tracked_station::physics::gas_spring::GasMemo;
    use tracked_station::physics::station::{Inputs, Station, Q, QD, ZD};
    use tracked_station::physics::Params;
    let p = Params { coupling: 2, road_speed: 8.0, ..Params::default() };
    let s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    let (memo, inputs) = (GasMemo::default(), s.inputs);
    let mut y = s.state();
    let n = 1_000_000;
    let t0 = Instant::now();
    for k in 0..n {
        let ev = s.config.evaluate_in(k as f64 * 1e-7, &y, &inputs, None, None, &memo).unwrap();
        y[Q] += 1e-7 * y[QD];
        y[QD] += 1e-7 * ev.qdd;
        y[ZD] += 1e-7 * ev.zdd;
    }
    t0.elapsed().as_secs_f64() / n as f64 * 1e9
}

/// A station in hullDriven at 8 m/s at the given coupling.order, initialised; on RK4 at 1 ms
/// if `rk4`.
fn instantiate(rk4: bool, order: i32) -> fmi2Component {
    let name = CString::new("cost").unwrap();
    let g = CString::new(guid()).unwrap();
    let cb = fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() };
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    let (coupling, speed) = (vr_of("coupling").unwrap(), vr_of("road.speed").unwrap());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2SetInteger(c, &coupling, 1, &2), 0);
        assert_eq!(fmi2SetReal(c, &speed, 1, &8.0), 0);
        assert_eq!(fmi2SetInteger(c, &vr_of("coupling.order").unwrap(), 1, &order), 0);
        if rk4 {
            assert_eq!(fmi2SetInteger(c, &vr_of("solver.method").unwrap(), 1, &2), 0);
            assert_eq!(fmi2SetReal(c, &vr_of("solver.fixedStep").unwrap(), 1, &1e-3), 0);
        }
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
    c
}
