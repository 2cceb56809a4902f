//! The right-hand side and the step do not allocate: a counting global allocator watches
//! `Station::advance` over bumps, stops, lift-off and both models and solvers.

// reference values and road shapes from the platform's maths library (clippy.toml)
#![allow(clippy::disallowed_methods)]

mod common;

use fmi_testkit::alloc::{allocations, Counting};
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::Params;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    // the counter sees allocations
    let before = allocations();
    std::hint::black_box(vec![0u8; 64]);
    assert!(allocations() > before);
    let cases = [
        Params::default(),
        Params { road_speed: 12.0, road_bump_height: 0.3, ..Params::default() },
        Params { model: 2, road_profile: 1, ..Params::default() },
        Params { coupling: 2, ..Params::default() },
        Params { solver_method: 2, ..Params::default() },
        Params { road_profile: 3, road_speed: 15.0, ..Params::default() },
    ];
    for p in cases {
        let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        s.advance(0.001).unwrap();
        let before = allocations();
        for k in 2..=2000 {
            s.advance(k as f64 * 1e-3).unwrap();
            std::hint::black_box(s.outputs());
        }
        let after = allocations();
        assert_eq!(after - before, 0, "{} allocations while stepping {p:?}", after - before);
    }
}

/// The same through the C ABI: fmi2DoStep, fmi2GetReal of every output and fmi2GetBoolean
/// of track.inContact allocate nothing,
/// in dense mode (bump), with inputs changing every step (hullDriven), and on a random road.
#[test]
fn fmi_do_step_and_get_real_do_not_allocate() {
    use tracked_station::fmi::fmi2::ffi::{fmi2DoStep, fmi2GetBoolean, fmi2GetReal, fmi2SetReal};
    use tracked_station::fmi::variables::{Kind, VARIABLES};
    let outputs: Vec<u32> = VARIABLES.iter().enumerate().filter(|(_, v)| matches!(v.kind, Kind::RealOutput(_))).map(|(i, _)| i as u32).collect();
    let mut values = vec![0.0; outputs.len()];
    for ints in [vec![], vec![("coupling", 2), ("road.profile", 0)], vec![("road.profile", 3)]] {
        let f = common::Fmu::started(&[], &ints, None);
        let zin = common::vr("hull.aIn");
        let contact = common::vr("track.inContact");
        let mut in_contact = 0;
        unsafe { fmi2DoStep(f.c, 0.0, 1e-3, 1) };
        let before = allocations();
        for k in 1..2000 {
            let a = (k as f64 * 0.01).sin();
            unsafe {
                assert_eq!(fmi2SetReal(f.c, &zin, 1, &a), 0);
                assert_eq!(fmi2DoStep(f.c, k as f64 * 1e-3, 1e-3, 1), 0);
                assert_eq!(fmi2GetReal(f.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), 0);
                assert_eq!(fmi2GetBoolean(f.c, &contact, 1, &mut in_contact), 0);
            }
        }
        let after = allocations();
        assert_eq!(after - before, 0, "{} allocations through the C ABI with {ints:?}", after - before);
    }
}

/// Model Exchange's hot path: fmi2SetTime, fmi2SetContinuousStates, fmi2GetDerivatives and
/// fmi2GetEventIndicators allocate nothing, in both models and on the random road.
#[test]
fn model_exchange_derivatives_and_indicators_do_not_allocate() {
    use tracked_station::fmi::fmi2::ffi::{fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators, fmi2SetContinuousStates, fmi2SetTime};
    for ints in [vec![], vec![("model", 2)], vec![("road.profile", 3)], vec![("coupling", 2)]] {
        let f = common::Fmu::started_me(&[], &ints);
        let (mut x, mut dx, mut z) = ([0.0; 22], [0.0; 22], [0.0; 8]);
        unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), 22) };
        let before = allocations();
        for k in 1..2000 {
            unsafe {
                assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 22), 0);
                for i in 0..22 {
                    x[i] += 1e-5 * dx[i];
                }
                assert_eq!(fmi2SetTime(f.c, k as f64 * 1e-5), 0);
                assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), 22), 0);
                assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), 8), 0);
            }
        }
        let after = allocations();
        assert_eq!(after - before, 0, "{} allocations in model exchange with {ints:?}", after - before);
    }
}
