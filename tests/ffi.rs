//! The FMU through its C ABI, in process.

mod common;

use common::*;
use std::ffi::CString;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::{guid, model_description};

/// The committed model description is the one the variable table generates.
#[test]
fn committed_model_description_matches_the_table() {
    let committed = include_str!("../modelDescription/modelDescription.xml");
    assert!(committed == model_description(), "modelDescription/modelDescription.xml drifted: run `cargo run -p build_fmu -- --update-model-description`");
    assert!(committed.contains(guid()));
    let integers = include_str!("../modelDescription/TrackedStation-integers.xml");
    assert!(integers == tracked_station::fmi::fmi2::model_description::model_description_integer_enums(), "modelDescription/TrackedStation-integers.xml drifted");
    let page = include_str!("../docs/variables.md");
    assert!(page == tracked_station::fmi::fmi2::model_description::variables_markdown(), "docs/variables.md drifted: run `cargo run -p build_fmu -- --update-model-description`");
}

#[test]
fn static_values_through_the_abi() {
    let f = Fmu::started(&[], &[], None);
    assert!((f.real("static.armAngle").to_degrees() - 20.475).abs() < 5e-4);
    assert!((f.real("static.gasPressure") / 1e5 - 194.7).abs() < 0.05);
    assert!((f.real("equiv.naturalFrequency") - 0.912).abs() < 5e-4);
    assert_eq!(f.real("hull.z"), 0.0);
}

#[test]
fn instantiate_refuses_wrong_guid_empty_name_null_callbacks_and_unknown_types() {
    let (c, log, _cb) = Fmu::instantiate_with("x", "{00000000-0000-0000-0000-000000000000}");
    assert!(c.is_null());
    assert!(log.lock().unwrap().iter().any(|m| m.0 == ERROR && m.2.contains("does not match")));
    let (c, log, _cb) = Fmu::instantiate_with("", guid());
    assert!(c.is_null());
    assert!(log.lock().unwrap().iter().any(|m| m.2.contains("instance name")));
    let g = CString::new(guid()).unwrap();
    let n = CString::new("a").unwrap();
    assert!(unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) }.is_null());
    let f = Fmu::new();
    let cb = fmi2CallbackFunctions { logger: Some(logger()), allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: &*f.log as *const Log as *mut _ };
    assert!(unsafe { fmi2Instantiate(n.as_ptr(), 2, g.as_ptr(), std::ptr::null(), &cb, 0, 0) }.is_null());
    assert!(f.last_message().contains("fmuType = 2 is refused"), "{}", f.last_message());
    let me = unsafe { fmi2Instantiate(n.as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!me.is_null(), "model exchange (0) is an interface of this FMU");
    unsafe { fmi2FreeInstance(me) };
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

#[test]
fn illegal_calls_are_errors_with_a_message() {
    let f = Fmu::new();
    assert_eq!(f.step(0.0, 0.001), ERROR);
    assert!(f.last_message().contains("illegal call"), "{:?}", f.messages());
    // after fmi2Error only reset, free and the state functions are allowed
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, 0.001), OK);
}

#[test]
fn null_and_unknown_arguments() {
    let f = Fmu::started(&[], &[], None);
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(std::ptr::null_mut(), &0, 1, &mut v) }, ERROR);
    assert_eq!(unsafe { fmi2GetReal(f.c, std::ptr::null(), 0, std::ptr::null_mut()) }, OK);
    assert_eq!(unsafe { fmi2GetReal(f.c, std::ptr::null(), 1, &mut v) }, ERROR);
    assert!(f.last_message().contains("vr[] is NULL"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    let bad = 100_000u32;
    assert_eq!(unsafe { fmi2GetReal(f.c, &bad, 1, &mut v) }, ERROR);
    assert!(f.last_message().contains("value reference 100000 is not a variable of TrackedStation"), "{}", f.last_message());
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    let vr_int = vr("road.isoClass");
    assert_eq!(unsafe { fmi2SetReal(f.c, &vr_int, 1, &1.0) }, ERROR);
    assert!(f.last_message().contains("road.isoClass"));
}

#[test]
fn refused_parameter_names_itself_and_reset_allows_a_retry() {
    let f = Fmu::new();
    assert_eq!(f.setup(None, 0.0, None), OK);
    assert_eq!(f.set_real("hsu.polytropicIndex", 2.5), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
    let m = f.last_message();
    assert!(m.contains("hsu.polytropicIndex") && m.contains("2.5") && m.contains("1 <= n <= 2"), "{m}");
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(f.set_real("hsu.polytropicIndex", 1.3), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    // a fixed parameter cannot change after initialisation
    assert_eq!(f.set_real("hull.mass", 3000.0), ERROR);
    assert!(f.last_message().contains("fixed parameter"));
}

#[test]
fn non_finite_input_is_refused_and_the_state_is_unchanged() {
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    assert_eq!(f.step(0.0, 0.01), OK);
    let before = f.reals(&["hull.z", "arm.angle", "energy.mechanical"]);
    assert_eq!(f.set_real("road.zIn", f64::NAN), OK);
    assert_eq!(f.step(0.01, 0.01), ERROR);
    assert!(f.last_message().contains("road.zIn") && f.last_message().contains("not a finite"));
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 2, &mut t) }, OK_OR_STATUS_NOT_ALLOWED);
    let after = f.reals(&["hull.z", "arm.angle"]);
    assert_eq!(before[..2], after[..]);
}

/// fmi2GetRealStatus is not allowed in the Error state (FMI 2.0 table): the call is refused.
const OK_OR_STATUS_NOT_ALLOWED: i32 = ERROR;

#[test]
fn communication_point_and_stop_time_are_checked() {
    let f = Fmu::new();
    assert_eq!(f.setup(None, 0.0, Some(0.05)), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, 0.03), OK);
    assert_eq!(f.step(0.03, 0.02), OK, "the last step lands on the stop time");
    assert_eq!(f.step(0.05, 0.01), ERROR);
    assert!(f.last_message().contains("stopTime"));
    let g = Fmu::started(&[], &[], None);
    assert_eq!(g.step(0.5, 0.01), ERROR);
    assert!(g.last_message().contains("does not match"));
}

#[test]
fn a_step_beyond_physics_is_a_discard_with_the_last_good_time_and_state_recovery() {
    // A 1 km step in the road: the contact force and the gas stiffen beyond anything the
    // solver can follow, so the step cannot be completed physically. (Road steps of up to
    // 50 m are followed: they launch the vehicle.)
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    for k in 0..10 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK);
    }
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, OK);
    assert_eq!(f.set_real("road.zIn", 1e3), OK);
    let mut status = OK;
    let mut t = 0.1;
    while status == OK && t < 1.0 {
        status = f.step(t, 0.01);
        t += 0.01;
    }
    assert_eq!(status, DISCARD, "{:?}", f.messages());
    assert!(f.last_message().contains("last successful time"), "{}", f.last_message());
    let mut last = -1.0;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 2, &mut last) }, OK);
    assert!((last - 0.1).abs() < 1e-12, "last successful time {last}");
    assert!(f.real("hsu.gasVolume") > 0.0);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK);
    assert_eq!(f.set_real("road.zIn", 0.0), OK);
    assert_eq!(f.step(0.1, 0.01), OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut saved) }, OK);
    assert!(saved.is_null());
}

fn trajectory(f: &Fmu, t0: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            assert_eq!(f.step(t0 + k as f64 * 0.01, 0.01), OK);
            f.reals(&["hull.z", "hull.a", "arm.angle", "track.force", "ride.awRms", "energy.dissipated"])
        })
        .collect()
}

#[test]
fn fmu_state_get_set_and_serialize_reproduce_bit_for_bit() {
    fmu_state_case(&[("road.speed", 8.0)], &[]);
    // the random road's table is rebuilt from class and seed on deserialisation
    fmu_state_case(&[("road.speed", 15.0)], &[("road.profile", 3), ("road.isoClass", 5)]);
}

fn fmu_state_case(reals: &[(&str, f64)], ints: &[(&str, i32)]) {
    let f = Fmu::started(reals, ints, None);
    trajectory(&f, 0.0, 30);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
    let first = trajectory(&f, 0.3, 50);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(trajectory(&f, 0.3, 50), first);

    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut size) }, OK);
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) }, OK);
    let g = Fmu::new();
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut s2) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, s2) }, OK);
    assert_eq!(trajectory(&g, 0.3, 50), first);

    for corrupt in [size / 2, size - 1, 30] {
        let mut b = bytes.clone();
        b[corrupt] ^= 0x10;
        let mut s3: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, b.as_ptr(), size, &mut s3) }, ERROR);
        assert!(g.last_message().contains("refused"), "{}", g.last_message());
        assert_eq!(unsafe { fmi2Reset(g.c) }, OK);
    }
    let mut s4: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size - 9, &mut s4) }, ERROR);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut s2) }, OK);
}

#[test]
fn logger_receives_escaped_formats_and_debug_logging_is_filtered() {
    let f = Fmu::new();
    let cat = CString::new("50% #3 %s").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) }, ERROR);
    let m = f.last_message();
    assert!(m.contains("50%% ##3 %%s"), "format as received: {m}");
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    // debug (logEvents) messages only while logging is on
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 0, 0, std::ptr::null()) }, OK);
    let n = f.messages().len();
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.messages().len(), n, "{:?}", f.messages());
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert!(f.messages().iter().any(|m| m.1 == "logEvents" && m.2.contains("initialised")));
}

/// Input derivatives: a ramp given as value + derivative at coarse steps drives the road as
/// the exact ramp; held without derivative it is a staircase.
#[test]
fn road_input_derivative_is_used_over_the_step() {
    let run = |with_derivative: bool| {
        let f = Fmu::started(&[], &[("road.profile", 0)], None);
        let rate = 0.05;
        let vz = vr("road.zIn");
        let mut t = 0.0;
        for _ in 0..20 {
            assert_eq!(f.set_real("road.zIn", rate * t), OK);
            if with_derivative {
                assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vz, 1, &1, &rate) }, OK);
            }
            assert_eq!(f.step(t, 0.05), OK);
            t += 0.05;
        }
        f.real("road.z")
    };
    let (ramp, stairs) = (run(true), run(false));
    assert!((ramp - 0.05).abs() < 1e-12, "extrapolated road at t = 1 s: {ramp}");
    assert!((stairs - 0.0475).abs() < 1e-12, "held road at t = 1 s: {stairs}");
}

/// Every output computed with only the groups its table row declares equals the full
/// computation, bit for bit (a wrong tier would read NaN or a stale value).
#[test]
fn each_output_tier_computes_its_output() {
    use tracked_station::fmi::variables::{Kind, VARIABLES};
    use tracked_station::physics::station::{HullInput, Inputs, Station};
    use tracked_station::physics::Params;
    for (model, coupling, profile) in [(1, 1, 2), (2, 1, 1), (1, 2, 0), (2, 2, 3), (1, 1, 3)] {
        let p = Params { model, coupling, road_profile: profile, road_start: 0.0, road_speed: 9.0, ..Params::default() };
        let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        for k in 1..=300 {
            let mut i = s.inputs;
            i.hull = HullInput { z: 1e-4 * k as f64, v: 0.01, a: 0.3, ..Default::default() };
            i.road.z = 2e-4 * k as f64;
            s.set_inputs(i);
            s.advance(k as f64 * 1e-3).unwrap();
        }
        let full = s.outputs();
        for v in VARIABLES {
            if let Kind::RealOutput(get) = v.kind {
                let part = s.outputs_for(v.needs);
                assert!(get(&full).is_finite(), "{} not finite", v.name);
                assert_eq!(get(&part).to_bits(), get(&full).to_bits(), "{} with {:?}", v.name, v.needs);
            }
        }
    }
}

/// The loads on the hull are affine in the pivot's acceleration (docs/vehicle.md, for a hull solver
/// without iteration): hull.force0 + hull.forceSlope·a against hull.force read at several
/// hull.aIn (finite differences through the C ABI), in hullDriven over a bump, and in
/// freeHull against hull.force at the station's own hull.a.
#[test]
fn the_hull_loads_are_affine_in_the_pivot_acceleration() {
    let names = ["hull.force", "hull.forceX", "hull.moment", "hull.force0", "hull.forceX0", "hull.moment0", "hull.forceSlope", "hull.forceXSlope", "hull.momentSlope"];
    for model in [1, 2] {
        let f = Fmu::started(&[], &[("coupling", 2), ("model", model)], None);
        let mut checked = 0;
        for k in 0..600 {
            let t = k as f64 * 1e-3;
            assert_eq!(f.set_real("hull.aIn", 0.0), OK);
            assert_eq!(f.step(t, 1e-3), OK);
            if k % 50 != 0 {
                continue;
            }
            let at = |a: f64| {
                assert_eq!(f.set_real("hull.aIn", a), OK);
                f.reals(&names)
            };
            let (r1, r2) = (at(-4.0), at(6.0));
            for j in 0..3 {
                let scale = r1[j].abs().max(r2[j].abs()).max(1.0);
                let fd = (r2[j] - r1[j]) / 10.0;
                assert!((fd - r1[6 + j]).abs() < 1e-9 * scale, "model {model} t {t}: {} slope {} against {fd}", names[j], r1[6 + j]);
                for (a, r) in [(-4.0, &r1), (6.0, &r2)] {
                    assert!((r[j] - (r[3 + j] + r[6 + j] * a)).abs() < 1e-9 * scale, "{}: affine at a = {a}", names[j]);
                }
                // load0 and the slopes do not depend on the acceleration set (load0 = load −
                // slope·a, to the rounding of that product)
                assert!((r1[3 + j] - r2[3 + j]).abs() < 1e-12 * (scale + 10.0 * r1[6 + j].abs()), "{} at zero acceleration", names[3 + j]);
                assert_eq!(r1[6 + j].to_bits(), r2[6 + j].to_bits(), "{}", names[6 + j]);
            }
            if model == 1 {
                assert!(r1[6] < 0.0 && r1[6] > -270.0, "the hull feels part of the 270 kg unsprung mass: {}", r1[6]);
            } else {
                assert_eq!(&r1[6..], &[0.0, 0.0, 0.0], "the equivalent spring carries no inertia");
            }
            checked += 1;
        }
        assert_eq!(checked, 12);
    }
    // freeHull: the same relation at the station's own hull acceleration
    let f = Fmu::started(&[], &[], None);
    for k in 0..500 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
        let r = f.reals(&["hull.force", "hull.force0", "hull.forceSlope", "hull.a"]);
        assert!((r[0] - (r[1] + r[2] * r[3])).abs() < 1e-9 * r[0].abs(), "{r:?}");
    }
}

/// One fmi2GetReal may mix kinds: an input, a parameter and a state output read beside an
/// output that needs the forces computed give the values set, the parameter and the same
/// state output as when read alone.
#[test]
fn one_read_mixes_inputs_parameters_and_computed_outputs() {
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    assert_eq!(f.set_real("road.zIn", 0.004), OK);
    assert_eq!(f.step(0.0, 0.01), OK);
    let alone = [f.real("road.zIn"), f.real("hull.mass"), f.real("hull.z"), f.real("track.force")];
    let mixed = f.reals(&["track.force", "road.zIn", "hull.mass", "hull.z"]);
    assert_eq!(mixed, vec![alone[3], 0.004, 3700.0, alone[2]]);
    assert_eq!(alone[0], 0.004);
}

/// fmi2GetNominalsOfContinuousStates gives the nominals of docs/model.md §10's state table
/// (typed here from that table).
#[test]
fn the_nominals_are_the_documented_ones() {
    let f = Fmu::started_me(&[], &[]);
    let mut x = [0.0; 22];
    assert_eq!(unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), 22) }, OK);
    // hull z, v; arm θ, θ̇; unsprung z, v; the two energy integrals
    assert_eq!(&x[..8], &[0.01, 0.1, 0.1, 1.0, 0.01, 0.1, 100.0, 100.0]);
    // the filters' modes lie in 0.1 … 0.001 m/s, the three running integrals at 1e-6
    assert!(x[8..19].iter().all(|&n| (0.001..=0.1).contains(&n)), "{x:?}");
    assert_eq!(&x[19..], &[1e-6, 1e-6, 1e-6]);
}

/// fmi2SetRealInputDerivatives: order 0 is refused by name and nothing is stored; order 2 is
/// a warning and ignored; a derivative given at a communication point lasts until
/// `road.zIn` is set at a later one without it, and one given with the height at the same
/// point stays (the road then follows the ramp, else it is held).
#[test]
fn input_derivatives_orders_and_their_lifetime() {
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    let vz = vr("road.zIn");
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vz, 1, &0, &1.0) }, ERROR);
    assert!(f.last_message().contains("order 0 of road.zIn must be >= 1"), "{}", f.last_message());
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vz, 1, &2, &1.0) }, WARNING);
    assert!(f.last_message().contains("order-2 derivative of road.zIn is not used"), "{}", f.last_message());
    // the height, then its rate, at t = 0: the ramp is followed over the step
    assert_eq!(f.set_real("road.zIn", 0.01), OK);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vz, 1, &1, &0.1) }, OK);
    assert_eq!(f.step(0.0, 0.01), OK);
    assert!((f.real("road.z") - 0.011).abs() < 1e-15, "{}", f.real("road.z"));
    // a new height at t = 0.01 without a rate: held over the next step
    assert_eq!(f.set_real("road.zIn", 0.02), OK);
    assert_eq!(f.step(0.01, 0.01), OK);
    assert_eq!(f.real("road.z"), 0.02);
}

/// The communication point is matched within 1e-9 s per s of time: 5e-8 s off at t = 100 s
/// is accepted, 5e-7 s off is refused; a step that ends as far past the stop time ends at it;
/// a step of 0 is refused as not > 0.
#[test]
fn the_communication_point_tolerance_scales_with_time() {
    let f = Fmu::new();
    assert_eq!(f.setup(None, 100.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(100.0 + 5e-8, 0.01), OK, "{}", f.last_message());
    assert_eq!(f.step(100.01 + 5e-7, 0.01), ERROR);
    assert!(f.last_message().contains("does not match the FMU's time"), "{}", f.last_message());
    // the stop time the same way: a step ending 5e-8 s past a stop time of 100.02 s ends at it
    let s = Fmu::new();
    assert_eq!(s.setup(None, 100.0, Some(100.02)), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(s.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, OK);
    assert_eq!(s.step(100.0, 0.01), OK);
    assert_eq!(s.step(100.01, 0.01 + 5e-8), OK, "{}", s.last_message());
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(s.c, 2, &mut t) }, OK);
    assert_eq!(t, 100.02);
    let g = Fmu::started(&[], &[], None);
    assert_eq!(g.step(0.0, 0.0), ERROR);
    assert!(g.last_message().contains("communicationStepSize = 0 is refused: it must be a finite number > 0"), "{}", g.last_message());
}

/// An FMU state saved by an instance with a stop time restores (the check of a restored
/// state refuses non-finite times only), and the restored instance still refuses a step
/// past that stop time.
#[test]
fn a_state_with_a_stop_time_restores() {
    let f = Fmu::new();
    assert_eq!(f.setup(None, 0.0, Some(0.05)), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, 0.01), OK);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
    assert_eq!(f.step(0.01, 0.01), OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK, "{}", f.last_message());
    assert_eq!(f.step(0.01, 0.1), ERROR);
    assert!(f.last_message().contains("past the stopTime"), "{}", f.last_message());
    unsafe { fmi2FreeFMUstate(f.c, &mut s) };
}

/// fmi2GetReal right after a step computes the outputs once for all the references asked
/// for (the fast path). A read that also asks for a calculated parameter goes through the
/// general path. Both must give the same bits for every real variable, read in one call,
/// through a bump with contact, lift-off and the stops, on the free hull and hull-driven.
#[test]
fn the_fast_read_gives_the_general_reads_bits() {
    use tracked_station::fmi::variables::{BaseType, Kind, VARIABLES};
    let names: Vec<&str> =
        VARIABLES.iter().filter(|v| v.base_type() == BaseType::Real && v.causality() != "local" && !matches!(v.kind, Kind::RealCalculated(_))).map(|v| v.name).collect();
    let calculated = VARIABLES.iter().find(|v| matches!(v.kind, Kind::RealCalculated(_))).expect("a calculated parameter").name;
    let mut with_calculated = names.clone();
    with_calculated.push(calculated);
    for coupling in [1, 2] {
        let f = Fmu::started(&[("road.bumpHeight", 0.25), ("road.speed", 8.0)], &[("coupling", coupling)], None);
        for k in 0..400 {
            let t = k as f64 * 5e-3;
            if coupling == 2 {
                let w = 2.0 * std::f64::consts::PI * 1.5;
                let (sn, cs) = tracked_station::math::sin_cos(w * t);
                for (name, x) in [("hull.zIn", 0.02 * sn), ("hull.vIn", 0.02 * w * cs), ("hull.aIn", -0.02 * w * w * sn)] {
                    assert_eq!(f.set_real(name, x), OK);
                }
            }
            assert_eq!(f.step(t, 5e-3), OK, "{}", f.last_message());
            let fast = f.reals(&names);
            let general = f.reals(&with_calculated);
            let differing: Vec<_> =
                names.iter().zip(fast.iter().zip(&general)).filter(|(_, (a, b))| a.to_bits() != b.to_bits()).map(|(n, (a, b))| format!("{n}: {a} vs {b}")).collect();
            assert!(differing.is_empty(), "coupling {coupling} at t = {}: {differing:?}", t + 5e-3);
        }
    }
}
