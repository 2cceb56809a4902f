//! Hardening against misuse, through the C ABI unless said: every call returns
//! in bounded time, no non-finite output with fmi2OK, RK4's stability, doses that never
//! decrease, inputs checked at initialisation, status inquiries, messages, plausibility
//! warnings, atomic setters, and checked FMU states. Each test names the class it covers.

// reference values and road shapes from the platform's maths library (clippy.toml)
#![allow(clippy::disallowed_methods)]

mod common;
use common::Worst;

use common::*;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::variables::{BaseType, VARIABLES};
use tracked_station::physics::linear::{eigenvalues, rk4_stable_step};
use tracked_station::physics::station::{Stop, STEP_BUDGET};
use tracked_station::physics::{Inputs, Params, Station};

type Reals = Vec<(&'static str, f64)>;
type Ints = Vec<(&'static str, i32)>;

/// Every Real output of the table.
fn output_names() -> Vec<&'static str> {
    VARIABLES.iter().filter(|v| v.causality() == "output" && v.base_type() == BaseType::Real).map(|v| v.name).collect()
}

fn exit_init(f: &Fmu) -> i32 {
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        fmi2ExitInitializationMode(f.c)
    }
}

/// A fresh instance with parameters set, initialisation entered and left; returns the
/// status of fmi2ExitInitializationMode.
fn init_with(reals: &[(&str, f64)], ints: &[(&str, i32)], tolerance: Option<f64>, start: f64, stop: Option<f64>) -> (Fmu, i32) {
    let f = Fmu::new();
    assert_eq!(f.setup(tolerance, start, stop), OK);
    for (n, v) in reals {
        assert_eq!(f.set_real(n, *v), OK, "set {n}");
    }
    for (n, v) in ints {
        assert_eq!(f.set_int(n, *v), OK, "set {n}");
    }
    let s = exit_init(&f);
    (f, s)
}

fn last_successful_time(f: &Fmu) -> f64 {
    let mut t = f64::NAN;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 2, &mut t) }, OK);
    t
}

// ---- 1. unbounded work -------------------------------------------------------------------

/// A fixed step below the floor of 1e-7 s, or below 1024 ulps of the run's largest time, is
/// refused at fmi2ExitInitializationMode with the rule.
#[test]
fn fixed_steps_below_the_floor_are_refused_at_initialisation() {
    let (f, s) = init_with(&[("solver.fixedStep", 1e-9)], &[("solver.method", 2)], None, 0.0, None);
    assert_eq!(s, ERROR);
    assert!(f.last_message().contains("solver.fixedStep = 1e-9") && f.last_message().contains(">= 1e-7 s"), "{}", f.last_message());
    // at t = 1e10 s the spacing of doubles is 1.9e-6 s: a 1e-6 s step cannot advance time
    let (f, s) = init_with(&[("solver.fixedStep", 1e-6)], &[("solver.method", 2)], None, 1e10, None);
    assert_eq!(s, ERROR);
    assert!(f.last_message().contains("spacing of doubles"), "{}", f.last_message());
    // the same through the stop time
    let (f, s) = init_with(&[("solver.fixedStep", 1e-6)], &[("solver.method", 2)], None, 0.0, Some(1e10));
    assert_eq!(s, ERROR, "{}", f.last_message());
    // an unused fixed step is not held to the floor
    let (_, s) = init_with(&[("solver.fixedStep", 1e-9)], &[], None, 0.0, None);
    assert_eq!(s, OK);
}

/// A communication step that needs more than the budget of internal steps is a Discard at
/// once, with no work done and the state where it was: RK4 (steps = h / fixedStep) and the
/// adaptive solver (at least h / 0.5 s steps).
#[test]
fn steps_beyond_the_work_budget_are_discarded_before_any_work() {
    let p = Params { solver_method: 2, solver_fixed_step: 1e-6, ..Params::default() };
    let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    s.advance(0.01).unwrap();
    let work = s.work();
    let fail = s.advance(0.01 + 100.0).unwrap_err();
    assert!(matches!(fail.reason, Stop::Budget { needed: Some(n), .. } if n > STEP_BUDGET as f64), "{fail:?}");
    assert_eq!((s.work(), s.time()), (work, 0.01));
    assert!(fail.message.contains("solver.fixedStep = 1e-6") && fail.message.contains("shorter communication steps"), "{}", fail.message);

    let f = Fmu::started(&[], &[], None);
    assert_eq!(f.step(0.0, 0.5), OK);
    assert_eq!(f.step(0.5, 1e12), DISCARD);
    assert!(f.last_message().contains("internal steps"), "{}", f.last_message());
    assert_eq!(last_successful_time(&f), 0.5);
    assert!(f.real("hull.z").is_finite());
}

/// A communication step that looks sane but needs more internal steps than the budget (a
/// 1 mm sine wavelength at 200 m/s: 800 000 steps per second) ends with fmi2Discard at the
/// budget, keeping the progress: LastSuccessfulTime inside the step, outputs readable there.
#[test]
fn a_step_that_exhausts_the_budget_keeps_its_progress() {
    let f = Fmu::started(&[("road.wavelength", 1e-3), ("road.amplitude", 1e-4), ("road.speed", 200.0), ("road.start", 0.0)], &[("road.profile", 1)], None);
    assert_eq!(f.step(0.0, 40.0), DISCARD);
    let m = f.last_message();
    assert!(m.contains(&format!("after {STEP_BUDGET} internal steps")) && m.contains("shorter communication steps"), "{m}");
    let t = last_successful_time(&f);
    assert!(t > 0.0 && t < 40.0, "last successful time {t}");
    for name in output_names() {
        assert!(f.real(name).is_finite(), "{name}");
    }
}

/// 1 000 s of class-D road in one fmi2DoStep: a long but sane step works.
#[test]
fn a_thousand_seconds_of_random_road_in_one_call() {
    let f = Fmu::started(&[("road.speed", 10.0)], &[("road.profile", 3)], None);
    assert_eq!(f.step(0.0, 1000.0), OK, "{}", f.last_message());
    assert!(f.real("ride.awRms") > 0.1);
}

/// A step below the spacing of doubles at the current time is refused with a message, not a
/// silent no-op; a step of a few ulps that does advance time is taken.
#[test]
fn a_step_that_does_not_advance_time_is_an_error() {
    let f = Fmu::started(&[], &[], None);
    assert_eq!(f.step(0.0, 1.0), OK);
    assert_eq!(f.step(1.0, 4.0 * f64::EPSILON), OK, "{:?}", f.messages());
    let t = 1.0 + 4.0 * f64::EPSILON;
    assert_eq!(f.step(t, 1e-17), ERROR);
    assert!(f.last_message().contains("does not advance time"), "{}", f.last_message());
    // RK4 too
    let f = Fmu::started(&[], &[("solver.method", 2)], None);
    assert_eq!(f.step(0.0, 1.0), OK);
    assert_eq!(f.step(1.0, 1e-17), ERROR);
}

// ---- 2. non-finite outputs ---------------------------------------------------------------

/// solver.relTol outside [1e-12, 1e-2] is refused; an fmi2SetupExperiment tolerance outside
/// it is clamped with a warning.
#[test]
fn tolerances_outside_the_range_are_refused_or_clamped() {
    for tol in [0.5, 1e-13] {
        let (f, s) = init_with(&[("solver.relTol", tol)], &[], None, 0.0, None);
        assert_eq!(s, ERROR);
        assert!(f.last_message().contains("[1e-12, 0.01]"), "{}", f.last_message());
    }
    let f = Fmu::new();
    assert_eq!(f.setup(Some(0.5), 0.0, None), WARNING);
    assert!(f.last_message().contains("0.01 is used"), "{}", f.last_message());
    assert_eq!(exit_init(&f), OK);
    for k in 0..300 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK);
    }
}

/// No output is ever non-finite with fmi2OK: every profile, both models and couplings, at
/// the loosest accepted tolerance and RK4's largest stable step, read at every 1 ms.
#[test]
fn no_output_is_non_finite_with_ok() {
    let names = output_names();
    let cases: Vec<(Reals, Ints, Option<f64>)> = vec![
        (vec![("road.bumpHeight", 0.3), ("road.speed", 12.0)], vec![], Some(1e-2)),
        (vec![("road.speed", 20.0)], vec![("road.profile", 3), ("road.isoClass", 7)], Some(1e-2)),
        (vec![("road.amplitude", 0.05), ("road.wavelength", 1.0), ("road.speed", 11.0)], vec![("road.profile", 1)], Some(1e-2)),
        (vec![("road.bumpHeight", 0.3), ("road.speed", 12.0)], vec![("model", 2)], Some(1e-2)),
        (vec![("road.bumpHeight", 0.2), ("solver.fixedStep", 2e-3)], vec![("solver.method", 2)], None),
        (vec![], vec![("coupling", 2), ("road.profile", 0)], Some(1e-2)),
    ];
    for (reals, ints, tol) in cases {
        let f = Fmu::started(&reals, &ints, tol);
        let mut t: f64 = 0.0;
        for k in 0..3000 {
            if ints.contains(&("coupling", 2)) {
                let a = (6.0 * t).sin();
                assert_eq!(f.set_real("hull.aIn", a), OK);
                assert_eq!(f.set_real("road.zIn", 0.02 * (9.0 * t).sin()), OK);
            }
            let st = f.step(t, 1e-3);
            t = (k + 1) as f64 * 1e-3;
            if st != OK {
                break;
            }
            for (name, x) in names.iter().zip(f.reals(&names)) {
                assert!(x.is_finite(), "{name} = {x} at t = {t} with fmi2OK ({reals:?} {ints:?})");
            }
        }
    }
}

/// A state that becomes non-finite (an input of 1e300 m drives the contact force to
/// infinity) is fmi2Discard, with the last good state kept and readable.
#[test]
fn a_non_finite_state_is_a_discard_with_the_last_good_state() {
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    assert_eq!(f.step(0.0, 0.1), OK);
    let before = f.reals(&["hull.z", "arm.angle"]);
    assert_eq!(f.set_real("road.zIn", 1e300), OK);
    assert_eq!(f.step(0.1, 0.01), DISCARD);
    assert_eq!(last_successful_time(&f), 0.1);
    assert_eq!(f.reals(&["hull.z", "arm.angle"]), before);
}

// ---- 3. fixed-step stability -------------------------------------------------------------

/// A fixed step beyond RK4's stability limit for the resting station (a track 10⁶ times
/// stiffer) is refused with the limit. The limit is checked against an independent
/// closed form: for the 2-DOF station with the track far stiffer than the HSU, the wheel
/// hop is the unsprung point mass on the track, ω ≈ √(k_t/m_eff) with m_eff the wheel's
/// effective mass at W (M0's Schur complement), lightly damped: h_max ≈ 2√2/ω.
#[test]
fn fixed_steps_beyond_rk4_stability_are_refused() {
    let kt = 5e11;
    let (f, s) = init_with(&[("track.stiffness", kt)], &[("solver.method", 2)], None, 0.0, None);
    assert_eq!(s, ERROR);
    let m = f.last_message();
    assert!(m.contains("solver.fixedStep = 0.0001") && m.contains("RK4 is unstable"), "{m}");
    let p = Params { track_stiffness: kt, solver_method: 2, solver_fixed_step: 1e-7, ..Params::default() };
    let c = Station::new(&p, Inputs::default(), 0.0, None).unwrap().config;
    let limit = rk4_stable_step(&eigenvalues(&c, false));
    // independent estimate: the wheel as a point mass at W on the arm, z and θ free
    let (mw, ma, lc, l, ia, ms) = (180.0, 90.0, 0.25, 0.5, 2.0, 3700.0);
    let jp = mw * l * l + ma * lc * lc + ia;
    let (cs, m_total, s1) = (c.statics.cos, ms + mw + ma, mw * l + ma * lc);
    // the wheel's vertical effective mass: 1 / (Jᵀ M0⁻¹ J) with J = (1, −L cos θ)
    let det = m_total * jp - (s1 * cs).powi(2);
    let inv = [[jp / det, s1 * cs / det], [s1 * cs / det, m_total / det]];
    let jv = [1.0, -l * cs];
    let mobility = jv[0] * (inv[0][0] * jv[0] + inv[0][1] * jv[1]) + jv[1] * (inv[1][0] * jv[0] + inv[1][1] * jv[1]);
    let omega = (kt * mobility).sqrt();
    let closed = 2.0 * std::f64::consts::SQRT_2 / omega;
    assert!((limit / closed - 1.0).abs() < 0.02, "limit {limit} vs closed form {closed}");
    // 0.9 of the limit runs a bump without a Discard
    let (f, s) = init_with(&[("track.stiffness", kt), ("solver.fixedStep", 0.9 * limit)], &[("solver.method", 2)], None, 0.0, None);
    assert_eq!(s, OK, "{}", f.last_message());
    for k in 0..100 {
        assert_eq!(f.step(2.0 + k as f64 * 0.005, 0.005).min(OK), OK, "{}", f.last_message());
    }
}

/// A stop far stiffer than the track: the station is stable at rest, so initialisation
/// warns (naming solver.fixedStep and the stop's limit); driven onto the bump stop, RK4
/// diverges and the energy audit turns it into fmi2Discard naming solver.fixedStep.
#[test]
fn a_diverging_rk4_step_is_a_discard_naming_the_fixed_step() {
    let (f, s) = init_with(&[("stop.stiffness", 1e11), ("road.bumpHeight", 0.3), ("road.speed", 12.0)], &[("solver.method", 2)], None, 0.0, None);
    assert_eq!(s, WARNING, "{:?}", f.messages());
    assert!(f.messages().iter().any(|m| m.2.contains("with a stop engaged") && m.2.contains("solver.fixedStep")), "{:?}", f.messages());
    let mut status = OK;
    let mut t = 0.0;
    while status == OK && t < 2.0 {
        status = f.step(t, 1e-3);
        t += 1e-3;
    }
    assert_eq!(status, DISCARD, "the run through the stop impact did not fail");
    let m = f.last_message();
    assert!(m.contains("solver.fixedStep") && m.contains("RK4"), "{m}");
}

/// RK4 at a stable step keeps the energy audit within 10⁻³ of the energy exchanged through a
/// stop impact and lift-off (the 0.3 m bump at 12 m/s), 50 times inside the divergence
/// limit `DRIFT_LIMIT` = 0.05.
#[test]
fn a_stable_rk4_step_keeps_the_energy_audit() {
    for h in [1e-4, 1e-3] {
        let f = Fmu::started(&[("road.bumpHeight", 0.3), ("road.speed", 12.0), ("solver.fixedStep", h)], &[("solver.method", 2)], None);
        let e0 = f.real("energy.mechanical");
        let static_energy = 38932.4 * 38932.4 / 2e6;
        let mut worst: f64 = 0.0;
        for k in 0..3000 {
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "h = {h}: {}", f.last_message());
            let [em, ed, ew] = f.reals(&["energy.mechanical", "energy.dissipated", "energy.externalWork"])[..] else { unreachable!() };
            worst = worst.worst((em + ed - ew - e0).abs() / (ed + ew.abs() + static_energy));
        }
        assert!(worst < 1e-3, "h = {h}: audit residual {worst} of the energy exchanged");
    }
}

// ---- 4. doses ----------------------------------------------------------------------------

/// ride.vdv and energy.dissipated never decrease and ride.awRms, ride.absorbedPower are
/// never negative, read at every 1 ms and at 0.1 ms inside the integrator's steps, on
/// every road profile and both solvers. (The default experiment alone had ride.vdv fall at
/// 177 communication points.)
#[test]
fn doses_never_decrease() {
    let cases: Vec<(Reals, Ints)> = vec![
        (vec![], vec![]),
        (vec![("road.bumpHeight", 0.3), ("road.speed", 12.0)], vec![]),
        (vec![("road.speed", 10.0)], vec![("road.profile", 3)]),
        (vec![("road.wavelength", 1.5)], vec![("road.profile", 1)]),
        (vec![], vec![("road.profile", 0)]),
        (vec![], vec![("model", 2)]),
        (vec![("road.bumpHeight", 0.3), ("road.speed", 12.0)], vec![("solver.method", 2)]),
    ];
    for (reals, ints) in cases {
        for dt in [1e-3, 1e-4] {
            let f = Fmu::started(&reals, &ints, None);
            let mut prev = [0.0, 0.0];
            let n = (4.0 / dt) as usize;
            for k in 0..n {
                let t = k as f64 * dt;
                if ints.contains(&("road.profile", 0)) {
                    assert_eq!(f.set_real("road.zIn", 0.05 * (20.0 * t).sin().max(0.0)), OK);
                }
                assert_eq!(f.step(t, dt), OK);
                let [vdv, diss, rms, ap] = f.reals(&["ride.vdv", "energy.dissipated", "ride.awRms", "ride.absorbedPower"])[..] else { unreachable!() };
                assert!(vdv >= prev[0] && diss >= prev[1], "{reals:?} {ints:?} dt {dt}: vdv {} → {vdv}, dissipated {} → {diss} at t = {}", prev[0], prev[1], t + dt);
                assert!(rms >= 0.0 && ap >= 0.0);
                prev = [vdv, diss];
            }
            assert!(prev[0] > 0.0);
        }
    }
}

// ---- 5. inputs at initialisation ---------------------------------------------------------

/// A NaN road.zIn or hull.zIn set in initialisation mode is fmi2Error at
/// fmi2ExitInitializationMode naming the input, and no output reads as NaN with fmi2OK.
#[test]
fn non_finite_inputs_at_initialisation_are_refused() {
    for (input, ints) in [("road.zIn", vec![("road.profile", 0)]), ("hull.zIn", vec![("coupling", 2)])] {
        let f = Fmu::new();
        assert_eq!(f.setup(None, 0.0, None), OK);
        for (n, v) in &ints {
            assert_eq!(f.set_int(n, *v), OK);
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(f.set_real(input, f64::NAN), OK);
        let (r, mut x) = (vr("hull.z"), 0.0);
        assert_eq!(unsafe { fmi2GetReal(f.c, &r, 1, &mut x) }, ERROR, "hull.z = {x} read with fmi2OK");
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
        assert_eq!(f.setup(None, 0.0, None), OK);
        for (n, v) in &ints {
            assert_eq!(f.set_int(n, *v), OK);
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(f.set_real(input, f64::NAN), OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
        assert!(f.last_message().contains(&format!("input {input} = NaN")), "{}", f.last_message());
    }
}

// ---- 6. status inquiries -----------------------------------------------------------------

/// Kinds a status function does not provide are fmi2Discard (FMI 2.0 §2.1.3) with an
/// accurate reason, and the instance stays usable.
#[test]
fn unavailable_status_kinds_are_discards_and_the_instance_goes_on() {
    let f = Fmu::started(&[], &[], None);
    assert_eq!(f.step(0.0, 0.01), OK);
    let mut status = 0;
    let mut real = 0.0;
    let mut int = 0;
    let mut boolean = 0;
    let mut string: fmi2String = std::ptr::null();
    unsafe {
        assert_eq!(fmi2GetStatus(f.c, 1, &mut status), DISCARD);
        assert!(f.last_message().contains("no step is ever pending"), "{}", f.last_message());
        assert_eq!(fmi2GetStatus(f.c, 2, &mut status), DISCARD);
        assert!(f.last_message().contains("fmi2LastSuccessfulTime") && !f.last_message().contains("Pending"), "{}", f.last_message());
        assert_eq!(fmi2GetRealStatus(f.c, 0, &mut real), DISCARD);
        assert_eq!(fmi2GetIntegerStatus(f.c, 0, &mut int), DISCARD);
        assert_eq!(fmi2GetBooleanStatus(f.c, 2, &mut boolean), DISCARD);
        assert_eq!(fmi2GetStringStatus(f.c, 1, &mut string), DISCARD);
        assert_eq!(fmi2GetStatus(f.c, 0, &mut status), OK);
        assert_eq!(status, OK);
        assert_eq!(fmi2GetBooleanStatus(f.c, 3, &mut boolean), OK);
    }
    assert_eq!(f.step(0.01, 0.01), OK);
}

// ---- 7. messages -------------------------------------------------------------------------

/// Every refused parameter is reported in one message, each with its value and rule.
#[test]
fn every_refused_parameter_is_reported_at_once() {
    let (f, s) = init_with(&[("hull.mass", -1.0), ("track.stiffness", 0.0), ("hsu.polytropicIndex", 3.0)], &[("road.isoClass", 9)], None, 0.0, None);
    assert_eq!(s, ERROR);
    let m = f.last_message();
    assert!(m.contains("4 values are refused"), "{m}");
    for part in ["hull.mass = -1", "track.stiffness = 0", "hsu.polytropicIndex = 3", "road.isoClass = 9"] {
        assert!(m.contains(part), "{part} missing: {m}");
    }
}

/// Causes are attributed: an overload names hull.mass; a rebound stop past the slider–
/// crank's dead centre names arm.reboundStopAngle and the dead centre, not an inverted
/// range.
#[test]
fn causes_are_attributed_to_the_right_parameter() {
    let p = Params { hull_mass: 1e5, stop_stiffness: 1.0, charge_volume: 1e-2, ..Params::default() };
    let e = Station::new(&p, Inputs::default(), 0.0, None).unwrap_err();
    assert_eq!(e.names(), ["hull.mass"], "{e}");
    assert!(e.to_string().contains("more than the gas spring and the bump stop can carry"), "{e}");
    // γ = −74.5°: the longest strut (a dead centre) at atan2(z_A, x_A) − γ = 87.8°
    let (f, s) = init_with(&[("hsu.crankAngle", -1.3), ("arm.reboundStopAngle", 89f64.to_radians())], &[], None, 0.0, None);
    assert_eq!(s, ERROR);
    let m = f.last_message();
    let dead = (0.13f64.atan2(0.55) + 1.3).to_degrees();
    assert!(m.contains("arm.reboundStopAngle") && m.contains("dead centre") && m.contains(&format!("{dead:.2}°")), "{m}");
    let (f, s) = init_with(&[("arm.reboundStopAngle", 95f64.to_radians())], &[], None, 0.0, None);
    assert_eq!(s, ERROR);
    assert!(f.last_message().contains("arm.reboundStopAngle") && f.last_message().contains("90°"), "{}", f.last_message());
}

/// Numbers are printed compactly (never hundreds of digits), and the grammar is right.
#[test]
fn messages_print_numbers_compactly() {
    let (f, s) = init_with(&[("hull.mass", 1e300), ("road.start", -1e300)], &[], None, 0.0, None);
    assert_eq!(s, ERROR);
    let m = f.last_message();
    assert!(m.contains("hull.mass = 1e300") && m.contains("road.start = -1e300"), "{m}");
    let longest_number = m.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0);
    assert!(longest_number < 20, "{m}");
    let f = Fmu::started(&[], &[], None);
    let (r, x) = (vr("hull.z"), 1.0);
    assert_eq!(unsafe { fmi2SetReal(f.c, &r, 1, &x) }, ERROR);
    assert!(f.last_message().contains("hull.z is an output"), "{}", f.last_message());
}

/// A Discard caused by the integrator's settings names the setting: the tightest accepted
/// tolerance on a class-H road at 20 m/s cannot be held in double precision.
#[test]
fn a_too_tight_tolerance_on_a_rough_road_is_named() {
    let f = Fmu::started(&[("road.speed", 20.0), ("solver.relTol", 1e-12)], &[("road.profile", 3), ("road.isoClass", 8)], None);
    let mut status = OK;
    let mut t = 0.0;
    while status == OK && t < 100.0 {
        status = f.step(t, 1.0);
        t += 1.0;
    }
    assert_eq!(status, DISCARD);
    let m = f.last_message();
    assert!(m.contains("tolerance 1e-12") && m.contains("loosen it"), "{m}");
    assert!(last_successful_time(&f) > 0.0);
}

// ---- 8. plausibility warnings --------------------------------------------------------------

/// A static state on a stop, or a static gas pressure outside 20–400 bar, is fmi2Warning at
/// fmi2ExitInitializationMode with the arm angle, the stop and the likely causes.
#[test]
fn implausible_static_states_are_warnings() {
    // a charge pressure given as if in kPa: 110e3 Pa is 1.1 bar
    let (f, s) = init_with(&[("hsu.chargePressure", 110e3)], &[], None, 0.0, None);
    assert_eq!(s, WARNING);
    let w: Vec<String> = f.messages().into_iter().filter(|m| m.0 == WARNING).map(|m| m.2).collect();
    let stop = w.iter().find(|m| m.contains("rests on the bump stop")).unwrap_or_else(|| panic!("{w:?}"));
    let angle = f.real("static.armAngle").to_degrees();
    assert!(stop.contains(&format!("static arm angle {angle:.2}°")) && stop.contains("hsu.chargePressure") && stop.contains("hull.mass"), "{stop}");
    // a hull far too heavy for the unit
    let (f, s) = init_with(&[("hull.mass", 3e4)], &[], None, 0.0, None);
    assert_eq!(s, WARNING, "{:?}", f.messages());
    // the static gas pressure above 400 bar without resting on a stop
    let (f, s) = init_with(&[("hull.mass", 8000.0), ("hsu.chargePressure", 200e5)], &[], None, 0.0, None);
    let p = f.real("static.gasPressure");
    assert!(p > 400e5 && f.real("static.armAngle") > (-10f64).to_radians(), "static pressure {p}");
    assert_eq!(s, WARNING);
    assert!(f.messages().iter().any(|m| m.2.contains("outside the working range")), "{:?}", f.messages());
    // the defaults are plausible
    let (_, s) = init_with(&[], &[], None, 0.0, None);
    assert_eq!(s, OK);
}

// ---- 9. atomic setters ---------------------------------------------------------------------

/// An fmi2SetReal or fmi2SetInteger with one bad value reference writes nothing.
#[test]
fn setters_with_a_bad_reference_write_nothing() {
    let f = Fmu::new();
    let vrs = [vr("hull.mass"), 99_999, vr("road.speed")];
    let values = [5000.0, 1.0, 9.0];
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, values.as_ptr()) }, ERROR);
    assert_eq!(f.reals(&["hull.mass", "road.speed"]), [3700.0, 5.0]);
    let f = Fmu::new();
    let vrs = [vr("road.seed"), vr("hull.mass")];
    let values = [7, 1];
    assert_eq!(unsafe { fmi2SetInteger(f.c, vrs.as_ptr(), 2, values.as_ptr()) }, ERROR);
    let (r, mut seed) = (vr("road.seed"), 0);
    assert_eq!(unsafe { fmi2GetInteger(f.c, &r, 1, &mut seed) }, OK);
    assert_eq!(seed, 1);
    // a fixed parameter among inputs after initialisation
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    let vrs = [vr("road.zIn"), vr("hull.mass")];
    let values = [0.05, 5000.0];
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, values.as_ptr()) }, ERROR);
    assert_eq!(f.reals(&["road.zIn"]), [0.0]);
}

// ---- 10. FMU states ------------------------------------------------------------------------

fn serialized(f: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
        let mut blob = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(f.c, s, blob.as_mut_ptr(), size), OK);
        fmi2FreeFMUstate(f.c, &mut s);
        blob.into_iter().map(|b| b as u8).collect()
    }
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> i32 {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let r = unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
    if !s.is_null() {
        unsafe { fmi2FreeFMUstate(f.c, &mut s) };
    }
    r
}

/// Replace the first occurrence of `from`'s bits after the header by `to`, and reseal.
fn edited(bytes: &[u8], from: f64, to: f64) -> Vec<u8> {
    edited_nth(bytes, from, to, 0)
}

/// Replace occurrence `n` (from 0) of `from`'s bits after the header by `to`, and reseal.
fn edited_nth(bytes: &[u8], from: f64, to: f64, n: usize) -> Vec<u8> {
    let pattern = from.to_bits().to_le_bytes();
    let at = (58..bytes.len() - 8).filter(|&i| bytes[i..i + 8] == pattern).nth(n).expect("value present");
    let mut b = bytes[..bytes.len() - 8].to_vec();
    b[at..at + 8].copy_from_slice(&to.to_bits().to_le_bytes());
    fmi_testkit::sealed(&mut b);
    b
}

/// A serialized state with a valid checksum but a non-finite station value, or solver
/// settings that its parameters would not give, is refused with a message.
#[test]
fn restored_states_are_checked_against_their_parameters() {
    // a road input: the integrator's state is the state at the communication time
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    for k in 0..50 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK);
    }
    let bytes = serialized(&f);
    assert_eq!(deserialize(&f, &bytes), OK);
    // hull.z at t = 0.5 set to NaN
    let z = f.real("hull.z");
    assert_eq!(deserialize(&f, &edited(&bytes, z, f64::NAN)), ERROR);
    assert!(f.last_message().contains("non-finite"), "{}", f.last_message());
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    // solver.relTol in the state's parameters (the first 1e-6 of the payload) changed: the
    // station, which carries its own, was built from others
    assert_eq!(deserialize(&f, &edited(&bytes, 1e-6, 1e-4)), ERROR);
    assert!(f.last_message().contains("built from other parameters"), "{}", f.last_message());
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    // the integrator's own tolerance (after the two copies of the parameters) changed: it no
    // longer matches them
    assert_eq!(deserialize(&f, &edited_nth(&bytes, 1e-6, 1e-4, 2)), ERROR);
    assert!(f.last_message().contains("solver settings do not match"), "{}", f.last_message());
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    // the FMI state Fatal (index 8), in which no FMU state can be saved: restoring it would
    // leave the importer unable to free its FMU states (found by the fuzzer as a leak); the
    // state's index follows the interface byte at offset 58
    let mut fatal = bytes[..bytes.len() - 8].to_vec();
    fatal[59..63].copy_from_slice(&8i32.to_le_bytes());
    fmi_testkit::sealed(&mut fatal);
    assert_eq!(deserialize(&f, &fatal), ERROR);
    assert!(f.last_message().contains("no FMU state can be saved"), "{}", f.last_message());
}

/// An edited, resealed state of absurd size (the arm at 1e160 rad, the hull 1e174 m up) is
/// refused at restore, naming what is not finite, or, if restored, never gives a non-finite
/// output with fmi2OK: the guarantee the `deserialize` fuzzer once broke (energy.externalWork
/// = inf after a step).
#[test]
fn a_restored_state_of_absurd_size_never_reads_non_finite_with_ok() {
    let f = Fmu::started(&[], &[("road.profile", 0)], None);
    for k in 0..50 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK);
    }
    let bytes = serialized(&f);
    let (angle, z) = (f.real("arm.angle"), f.real("hull.z"));
    for forged in [edited(&bytes, angle, 1e160), edited(&edited(&bytes, angle, 1e160), z, 1e174)] {
        if deserialize(&f, &forged) == ERROR {
            assert!(f.last_message().contains("not a finite number") || f.last_message().contains("non-finite"), "{}", f.last_message());
            assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
            continue;
        }
        if f.step(0.5, 0.01) == OK {
            for name in ["arm.angle", "hull.z", "energy.externalWork", "energy.mechanical", "energy.dissipated"] {
                let r = tracked_station::fmi::variables::vr_of(name).unwrap();
                let mut v = 0.0;
                if unsafe { fmi2GetReal(f.c, &r, 1, &mut v) } == OK {
                    assert!(v.is_finite(), "{name} = {v} with fmi2OK");
                }
            }
        }
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    }
}
