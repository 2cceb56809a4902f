//! The work of one station in the engine-coupled vehicle, through the C ABI, as libcosim
//! drives it once per 1 ms step: set the hull's motion at the pivot (hull.zIn, hull.vIn,
//! hull.aIn), fmi2DoStep, read the six affine load outputs. 10 s of the default bump met at
//! 8 m/s, the hull's motion a 1.5 Hz, 20 mm bounce.
//!     cargo run --release --example hull_driven_cost            # wall time per step
//!     valgrind --tool=callgrind target/release/examples/hull_driven_cost   # instructions
use std::ffi::CString;
use std::time::Instant;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::vr_of;
use tracked_station::math;

fn main() {
    let name = CString::new("cost").unwrap();
    let g = CString::new(guid()).unwrap();
    let cb = fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() };
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    let vr = |n: &str| vr_of(n).unwrap();
    let (coupling, speed) = (vr("coupling"), vr("road.speed"));
    let inputs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
    let loads = ["hull.force0", "hull.forceX0", "hull.moment0", "hull.forceSlope", "hull.forceXSlope", "hull.momentSlope"].map(vr);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2SetInteger(c, &coupling, 1, &2), 0);
        assert_eq!(fmi2SetReal(c, &speed, 1, &8.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
    let h = 1e-3;
    let w = 2.0 * std::f64::consts::PI * 1.5;
    let mut out = [0.0; 6];
    let mut check = 0.0;
    let t0 = Instant::now();
    let n = 10_000;
    for k in 0..n {
        let t = k as f64 * h;
        let (sn, cs) = (math::sin(w * t), math::cos(w * t));
        let motion = [0.02 * sn, 0.02 * w * cs, -0.02 * w * w * sn];
        unsafe {
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 3, motion.as_ptr()), 0);
            assert_eq!(fmi2DoStep(c, t, h, 1), 0);
            assert_eq!(fmi2GetReal(c, loads.as_ptr(), 6, out.as_mut_ptr()), 0);
        }
        check += out[0];
    }
    let per_step = t0.elapsed().as_secs_f64() / n as f64 * 1e9;
    println!("{per_step:.0} ns per step (set 3 inputs, fmi2DoStep, get 6 loads); checksum {check:.6e}");
    unsafe { fmi2FreeInstance(c) };
}
