//! The station's extrapolation of the pivot's motion in hullDriven (docs/model.md §9.3), through
//! the C ABI: with coupling.order = 2 a pivot acceleration linear in time is followed
//! exactly, from the station's own extrapolation (no input derivatives, as libcosim) or from
//! fmi2SetRealInputDerivatives; order 1 holds it; an FMU state carries the extrapolation.
//!
//! Reference: the closed form of a pivot moving with z̈ = a₀ + c·t, z(t) = a₀t²/2 + c·t³/6.
mod common;

use common::{vr, Fmu, OK, WARNING};
use tracked_station::fmi::fmi2::ffi::*;

const A0: f64 = 0.4;
const C: f64 = 3.0;
const H: f64 = 0.01;

fn exact(t: f64) -> (f64, f64, f64) {
    (A0 * t * t / 2.0 + C * t * t * t / 6.0, A0 * t + C * t * t / 2.0, A0 + C * t)
}

/// A hullDriven station at the given order, tolerance 1e-10.
fn station(order: i32) -> Fmu {
    Fmu::started(&[], &[("coupling", 2), ("coupling.order", order)], Some(1e-10))
}

/// Each step: the exact pivot motion at its start, then the station's own pivot at its end
/// (hull.z, hull.v before new inputs are set) against the closed form. `derivative`: the
/// importer gives hull.aIn's derivative, c.
fn pivot_errors(f: &Fmu, steps: usize, derivative: bool) -> Vec<f64> {
    let (zin, vin, ain) = (vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn"));
    let mut errors = vec![];
    for k in 0..steps {
        let t = k as f64 * H;
        let (z, v, a) = exact(t);
        let vrs = [zin, vin, ain];
        assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, [z, v, a].as_ptr()) }, OK);
        if derivative {
            assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &ain, 1, &1, &C) }, OK, "{}", f.last_message());
        }
        assert_eq!(f.step(t, H), OK, "{}", f.last_message());
        let (z1, _, _) = exact(t + H);
        errors.push((f.real("hull.z") - z1).abs());
    }
    errors
}

#[test]
fn the_second_order_extrapolation_follows_a_linear_pivot_acceleration() {
    // the first step has one point only: held, off by c·h³/6
    let hold = C * H * H * H / 6.0;
    let own = pivot_errors(&station(2), 10, false);
    assert!((own[0] - hold).abs() < 1e-3 * hold, "first step {} vs {hold}", own[0]);
    assert!(own[1..].iter().all(|&e| e < 1e-6 * hold), "{own:?}");
    // the importer's derivative: exact from the first step
    let given = pivot_errors(&station(2), 10, true);
    assert!(given.iter().all(|&e| e < 1e-6 * hold), "{given:?}");
    // order 1 holds hull.aIn
    let held = pivot_errors(&station(1), 10, false);
    assert!(held.iter().all(|&e| (e - hold).abs() < 1e-3 * hold), "{held:?}");
}

/// A long step after a very short one across a jump in hull.aIn (a master that shortened its
/// step to the jump): the station follows the line through its last two points for two of
/// the short intervals (ρ = 2δ, docs/model.md §9.3) and holds it beyond, instead of taking
/// the short interval's slope over the whole step; an importer's derivative is followed
/// over any step. Closed form: z̈ = a₂ + d·min(τ, ρ), d = (a₂ − a₁)/δ, from rest, integrated
/// twice; bound: 1e-6 of the motion (the integrator meets its tolerance, 1e-10, at about
/// 1e-8 across the kink at τ = ρ; the slope over the whole step would be 15 times off).
#[test]
fn a_long_step_after_a_short_one_follows_the_line_two_short_intervals_and_holds_beyond() {
    let (a1, a2, delta, long) = (0.4, 1.4, 1e-4, 0.01);
    let vrs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
    let at_rest_with = |f: &Fmu, a: f64| assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, [0.0, 0.0, a].as_ptr()) }, OK);
    let prepared = || {
        let f = station(2);
        at_rest_with(&f, a1);
        assert_eq!(f.step(0.0, H), OK);
        at_rest_with(&f, a1);
        assert_eq!(f.step(H, delta), OK);
        at_rest_with(&f, a2);
        f
    };
    let t = H + delta;
    let f = prepared();
    let mut state = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut state) }, OK);
    assert_eq!(f.step(t, long), OK, "{}", f.last_message());
    let (d, rho) = ((a2 - a1) / delta, 2.0 * delta);
    let v = a2 * long + d * (rho * rho / 2.0 + rho * (long - rho));
    let z = a2 * long * long / 2.0 + d * (rho * rho * rho / 6.0 + rho * rho / 2.0 * (long - rho) + rho * (long - rho) * (long - rho) / 2.0);
    let (zs, vs) = (f.real("hull.z"), f.real("hull.v"));
    assert!((vs - v).abs() < 1e-6 * v && (zs - z).abs() < 1e-6 * z, "hull.v = {vs} vs {v}, hull.z = {zs} vs {z}");
    // the slope over the whole step would give v = a₂·h + d·h²/2 = 0.51 m/s
    assert!(v < 0.04, "{v}");
    // the reach is part of the FMU state
    let first = f.reals(&["hull.z", "hull.v", "arm.angle", "hull.force"]);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, state) }, OK);
    assert_eq!(f.step(t, long), OK);
    let again = f.reals(&["hull.z", "hull.v", "arm.angle", "hull.force"]);
    assert_eq!(first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), again.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut state) }, OK);
    // the importer's derivative at the same point is followed over the whole step
    let f = prepared();
    let ain = vrs[2];
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &ain, 1, &1, &C) }, OK);
    assert_eq!(f.step(t, long), OK);
    let v = a2 * long + C * long * long / 2.0;
    assert!((f.real("hull.v") - v).abs() < 1e-6 * v, "hull.v = {} vs {v}", f.real("hull.v"));
}

/// The stations and the hull follow their lines equally far (docs/model.md §9.3), so that
/// both sides of a long step extrapolate alike.
#[test]
fn the_stations_and_the_hull_extrapolate_equally_far() {
    assert_eq!(tracked_station::physics::equations::EXTRAPOLATION_REACH, tracked_hull::model::EXTRAPOLATION_REACH);
}

#[test]
fn order_1_ignores_the_derivative_and_order_2_takes_it() {
    for (order, used) in [(1, false), (2, true)] {
        let f = station(order);
        let ain = vr("hull.aIn");
        let status = unsafe { fmi2SetRealInputDerivatives(f.c, &ain, 1, &1, &C) };
        // order 1 acknowledges it with a warning, as a derivative it does not use
        assert_eq!(status, if used { OK } else { WARNING }, "order {order}: {}", f.last_message());
        assert_eq!(f.step(0.0, H), OK);
        let z = f.real("hull.z");
        let expected = if used { C * H * H * H / 6.0 } else { 0.0 };
        assert!((z - expected).abs() < 1e-6 * C * H * H * H, "order {order}: hull.z = {z}, expected {expected}");
    }
}

#[test]
fn an_fmu_state_restores_the_extrapolation() {
    let f = station(2);
    pivot_errors(&f, 3, false);
    let mut state = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut state) }, OK);
    let t = 3.0 * H;
    let (z, v, a) = exact(t);
    let vrs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
    let run = || {
        assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, [z, v, a].as_ptr()) }, OK);
        assert_eq!(f.step(t, H), OK);
        f.reals(&["hull.z", "hull.v", "arm.angle", "hull.force"])
    };
    let first = run();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, state) }, OK);
    let again = run();
    assert_eq!(first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), again.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
    // without the memory (a fresh station at the same point) the step would be held: the
    // restored one is the extrapolating one
    assert!((first[0] - exact(t + H).0).abs() < 1e-6 * C * H * H * H, "{first:?}");
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut state) }, OK);
}

#[test]
fn a_non_finite_derivative_of_the_pivot_acceleration_is_refused_by_name() {
    let f = station(2);
    let ain = vr("hull.aIn");
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &ain, 1, &1, &f64::NAN) }, OK);
    assert_ne!(f.step(0.0, H), OK);
    assert!(f.last_message().contains("derivative of hull.aIn"), "{}", f.last_message());
}

/// FMI 3.0 co-simulation has no input derivatives: the station's own extrapolation gives it
/// the second order all the same (the same closed form through fmi3SetFloat64/fmi3DoStep).
#[test]
fn fmi3_co_simulation_extrapolates_on_its_own() {
    use std::ffi::CString;
    use tracked_station::fmi::fmi2::model_description::guid;
    use tracked_station::fmi::fmi3::ffi::*;
    let name = CString::new("fmi3").unwrap();
    let token = CString::new(guid()).unwrap();
    let c = unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, 0, 0, std::ptr::null(), 0, std::ptr::null_mut(), None, None) };
    assert!(!c.is_null());
    let (coupling, order) = (vr("coupling"), vr("coupling.order"));
    assert_eq!(unsafe { fmi3SetInt64(c, &coupling, 1, &2, 1) }, OK);
    assert_eq!(unsafe { fmi3SetInt32(c, &order, 1, &2, 1) }, OK);
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, 1, 1e-10, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    let vrs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
    let hull_z = vr("hull.z");
    let hold = C * H * H * H / 6.0;
    let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    for k in 0..5 {
        let t = k as f64 * H;
        let (z, v, a) = exact(t);
        assert_eq!(unsafe { fmi3SetFloat64(c, vrs.as_ptr(), 3, [z, v, a].as_ptr(), 3) }, OK);
        assert_eq!(unsafe { fmi3DoStep(c, t, H, 0, &mut event, &mut terminate, &mut early, &mut last) }, OK);
        let mut got = 0.0;
        assert_eq!(unsafe { fmi3GetFloat64(c, &hull_z, 1, &mut got, 1) }, OK);
        let error = (got - exact(t + H).0).abs();
        if k == 0 {
            assert!((error - hold).abs() < 1e-3 * hold, "first step (held): {error} vs {hold}");
        } else {
            assert!(error < 1e-6 * hold, "step {k}: {error}");
        }
    }
    unsafe { fmi3FreeInstance(c) };
}
