//! Model Exchange through the C ABI: every function in every state (FMI 2.0 §3.2.3, the
//! model-exchange state table typed here from the standard), the interface check, bad
//! arguments, FMU states, and an event-locating integration loop of the test's own.

mod common;

use common::*;
use tracked_station::fmi::fmi2::ffi::*;

const NX: usize = 22;
const NZ: usize = 8;

/// States a test can reach: I instantiated, N initialization mode, V event mode,
/// C continuous-time mode, T terminated, E error.
const STATES: [char; 6] = ['I', 'N', 'V', 'C', 'T', 'E'];

fn in_state(state: char) -> Fmu {
    let f = match state {
        'I' => Fmu::new_me(),
        'N' => {
            let f = Fmu::new_me();
            assert_eq!(f.setup(None, 0.0, None), OK);
            assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
            f
        }
        _ => Fmu::started_me(&[], &[]),
    };
    match state {
        'E' => assert_eq!(f.step(0.0, 0.01), ERROR, "a co-simulation call on a model-exchange instance"),
        'V' => assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, OK),
        'T' => assert_eq!(unsafe { fmi2Terminate(f.c) }, OK),
        _ => {}
    }
    f
}

type Call = fn(&Fmu) -> i32;

/// Each function with valid arguments and the states in which FMI 2.0 allows it for model
/// exchange.
fn calls() -> Vec<(&'static str, &'static str, Call)> {
    vec![
        ("SetDebugLogging", "INVCTE", |f| unsafe { fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) }),
        ("SetupExperiment", "I", |f| f.setup(None, 0.0, None)),
        ("EnterInitializationMode", "I", |f| unsafe { fmi2EnterInitializationMode(f.c) }),
        ("ExitInitializationMode", "N", |f| unsafe { fmi2ExitInitializationMode(f.c) }),
        ("Terminate", "VC", |f| unsafe { fmi2Terminate(f.c) }),
        ("Reset", "INVCTE", |f| unsafe { fmi2Reset(f.c) }),
        ("GetReal", "NVCTE", |f| {
            let (r, mut v) = (vr("hull.z"), 0.0);
            unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }
        }),
        ("GetBoolean", "NVCTE", |f| {
            let (r, mut v) = (vr("track.inContact"), 0);
            unsafe { fmi2GetBoolean(f.c, &r, 1, &mut v) }
        }),
        ("SetReal", "INVC", |f| f.set_real("road.zIn", 0.0)),
        ("SetInteger", "INV", |f| unsafe { fmi2SetInteger(f.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("GetFMUstate", "INVCTE", |f| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let r = unsafe { fmi2GetFMUstate(f.c, &mut s) };
            if !s.is_null() {
                unsafe { fmi2FreeFMUstate(f.c, &mut s) };
            }
            r
        }),
        ("EnterEventMode", "VC", |f| unsafe { fmi2EnterEventMode(f.c) }),
        ("NewDiscreteStates", "V", |f| {
            let mut e = EventInfo::default();
            unsafe { fmi2NewDiscreteStates(f.c, &mut e.0) }
        }),
        ("EnterContinuousTimeMode", "V", |f| unsafe { fmi2EnterContinuousTimeMode(f.c) }),
        ("CompletedIntegratorStep", "C", |f| {
            let (mut a, mut b) = (1, 1);
            unsafe { fmi2CompletedIntegratorStep(f.c, 1, &mut a, &mut b) }
        }),
        ("SetTime", "VC", |f| unsafe { fmi2SetTime(f.c, 0.0) }),
        ("SetContinuousStates", "C", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) };
            unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }
        }),
        ("GetDerivatives", "VCTE", |f| {
            let mut dx = [0.0; NX];
            unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) }
        }),
        ("GetEventIndicators", "NVCTE", |f| {
            let mut z = [0.0; NZ];
            unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ) }
        }),
        ("GetContinuousStates", "NVCTE", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }
        }),
        ("GetNominalsOfContinuousStates", "IVCTE", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), NX) }
        }),
        // co-simulation functions: never allowed on a model-exchange instance
        ("DoStep", "", |f| f.step(0.0, 0.01)),
        ("SetRealInputDerivatives", "", |f| {
            let (r, o, v) = (vr("road.zIn"), 1, 0.0);
            unsafe { fmi2SetRealInputDerivatives(f.c, &r, 1, &o, &v) }
        }),
        ("GetRealStatus", "", |f| {
            let mut t = 0.0;
            unsafe { fmi2GetRealStatus(f.c, 2, &mut t) }
        }),
    ]
}

#[test]
fn every_function_in_every_model_exchange_state() {
    let mut checked = 0;
    for (name, allowed, call) in calls() {
        for state in STATES {
            let f = in_state(state);
            let before = f.messages().len();
            let status = call(&f);
            let new: Vec<String> = f.messages()[before..].iter().map(|m| m.2.clone()).collect();
            let refused = new.iter().any(|m| m.contains("illegal call") || m.contains("a co-simulation function"));
            if allowed.contains(state) {
                assert!(!refused, "fmi2{name} in state {state} must be allowed: {new:?}");
                assert_eq!(status, OK, "fmi2{name} in {state}: {new:?}");
            } else {
                assert_eq!(status, ERROR, "fmi2{name} in state {state} must be refused");
                assert!(refused, "fmi2{name} in state {state}: refused without the reason: {new:?}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 24 * 6);
}

#[test]
fn model_exchange_functions_are_refused_on_a_co_simulation_instance() {
    let f = Fmu::started(&[], &[], None);
    let mut x = [0.0; NX];
    assert_eq!(unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }, ERROR);
    assert!(f.last_message().contains("a model exchange function, called on a co-simulation instance"), "{}", f.last_message());
    let f = Fmu::new();
    assert_eq!(unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), NX) }, ERROR);
}

#[test]
fn wrong_sizes_and_non_finite_states_are_refused_and_change_nothing() {
    let f = Fmu::started_me(&[], &[]);
    let mut x = [0.0; NX];
    assert_eq!(unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX - 1) }, ERROR);
    assert!(f.last_message().contains("nx = 21, but the FMU has 22"), "{}", f.last_message());
    let f = Fmu::started_me(&[], &[]);
    assert_eq!(unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }, OK);
    let mut bad = x;
    bad[2] = f64::NAN;
    assert_eq!(unsafe { fmi2SetContinuousStates(f.c, bad.as_ptr(), NX) }, DISCARD);
    assert!(f.last_message().contains("state.arm.angle = NaN is not a finite number"), "{}", f.last_message());
    let mut after = [0.0; NX];
    assert_eq!(unsafe { fmi2GetContinuousStates(f.c, after.as_mut_ptr(), NX) }, OK);
    assert_eq!(after.map(f64::to_bits), x.map(f64::to_bits), "the states are unchanged");
    assert_eq!(unsafe { fmi2SetTime(f.c, f64::INFINITY) }, ERROR);
    assert!(f.last_message().contains("time = inf is refused"), "{}", f.last_message());
}

/// The continuous states at initialisation are the static equilibrium: every derivative 0
/// (to the static solve's rounding); the state variables read the same values as
/// fmi2GetContinuousStates, and `der(...)` the same as fmi2GetDerivatives.
#[test]
fn states_and_derivatives_read_as_variables() {
    let f = Fmu::started_me(&[], &[]);
    let (mut x, mut dx) = ([0.0; NX], [0.0; NX]);
    unsafe {
        assert_eq!(fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX), OK);
        assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), OK);
    }
    assert!(dx.iter().all(|d| d.abs() < 1e-6), "{dx:?}");
    assert_eq!(f.real("state.arm.angle"), x[2]);
    assert!((x[2] - 20.475f64.to_radians()).abs() < 1e-4, "the static angle of docs/model.md §4");
    assert_eq!(f.real("der(state.hull.v)"), dx[1]);
}

/// Explicit Euler with event location by the sign of the indicators, through the C ABI.
fn integrate(f: &Fmu, t0: f64, t1: f64, h: f64, record: &mut Vec<u64>) -> f64 {
    let (mut x, mut dx, mut z, mut pre) = ([0.0; NX], [0.0; NX], [0.0; NZ], [0.0; NZ]);
    let mut t = t0;
    unsafe {
        fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX);
        fmi2GetEventIndicators(f.c, pre.as_mut_ptr(), NZ);
        while t < t1 - 1e-12 {
            assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), OK);
            for k in 0..NX {
                x[k] += h * dx[k];
            }
            t += h;
            assert_eq!(fmi2SetTime(f.c, t), OK);
            assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), NX), OK);
            assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ), OK);
            if (0..NZ).any(|k| pre[k] > 0.0 && z[k] <= 0.0) {
                assert_eq!(fmi2EnterEventMode(f.c), OK);
                let mut e = EventInfo::default();
                assert_eq!(fmi2NewDiscreteStates(f.c, &mut e.0), OK);
                assert_eq!(e.0.newDiscreteStatesNeeded, 0, "one pass settles an event");
                assert_eq!(fmi2EnterContinuousTimeMode(f.c), OK);
                assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ), OK);
                assert!(z.iter().all(|&v| v >= 0.0), "after the event every indicator is positive: {z:?}");
            }
            pre = z;
            record.extend(x.iter().map(|v| v.to_bits()));
        }
    }
    t
}

/// An FMU state saved mid-run, restored (directly and through serialization), continues
/// bit for bit, across the lift-offs of the wheel-hop sine.
#[test]
fn fmu_state_round_trips_in_model_exchange() {
    let f = Fmu::started_me(&[("road.wavelength", 0.365), ("road.amplitude", 0.02)], &[("road.profile", 1)]);
    let mut first = vec![];
    let t = integrate(&f, 0.0, 0.45, 1e-5, &mut first);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, OK);
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, saved, &mut size) }, OK);
    let mut blob = vec![0 as fmi2Byte; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, saved, blob.as_mut_ptr(), size) }, OK);
    let (mut a, mut b, mut c) = (vec![], vec![], vec![]);
    integrate(&f, t, t + 0.1, 1e-5, &mut a);
    assert!(f.messages().iter().any(|m| m.2.contains("contact releases")), "the window holds a lift-off");
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK);
    integrate(&f, t, t + 0.1, 1e-5, &mut b);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(f.c, blob.as_ptr(), size, &mut restored) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, restored) }, OK);
    integrate(&f, t, t + 0.1, 1e-5, &mut c);
    assert!(a == b && b == c, "the continuation differs after a restore");
    // a model-exchange state does not go into a co-simulation instance
    let cs = Fmu::started(&[], &[], None);
    let mut other: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(cs.c, blob.as_ptr(), size, &mut other) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(cs.c, other) }, ERROR);
    assert!(cs.last_message().contains("saved by a model exchange instance"), "{}", cs.last_message());
    unsafe {
        fmi2FreeFMUstate(f.c, &mut saved);
        fmi2FreeFMUstate(f.c, &mut restored);
        fmi2FreeFMUstate(cs.c, &mut other);
    }
}

/// The time events are the road's features: the bump's start and end, then none.
#[test]
fn the_road_features_are_time_events() {
    let f = Fmu::started_me(&[], &[]);
    let mut e = EventInfo::default();
    unsafe {
        assert_eq!(fmi2EnterEventMode(f.c), OK);
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut e.0), OK);
    }
    assert_eq!((e.0.nextEventTimeDefined, e.0.nextEventTime), (1, 0.4), "the bump starts at 2 m / 5 m/s");
    unsafe {
        assert_eq!(fmi2SetTime(f.c, 0.4), OK);
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut e.0), OK);
    }
    assert!((e.0.nextEventTime - 0.6).abs() < 1e-15, "and ends 1 m later: {}", e.0.nextEventTime);
    unsafe {
        assert_eq!(fmi2SetTime(f.c, e.0.nextEventTime), OK);
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut e.0), OK);
    }
    assert_eq!(e.0.nextEventTimeDefined, 0);
}

/// Model exchange through the C ABI, integrated by explicit Euler at 10 µs, against
/// co-simulation at tolerance 1e-10 (an independent integration of the same equations),
/// with unequal bump and rebound damping so that the damper's direction is an event: the
/// trailing-arm and the equivalent model on the bump, at 1 s. Euler is first order: its
/// difference at 10 µs was measured at most 2.2e-4 of a signal's scale (ride.awRms; the ME
/// run also ends 10 µs late); bound 2e-3.
#[test]
fn model_exchange_by_euler_agrees_with_co_simulation() {
    for model in [1, 2] {
        let reals = [("hsu.dampingBump", 0.75e5), ("hsu.dampingRebound", 3e5)];
        let ints = [("road.profile", 2), ("model", model)];
        let me = Fmu::started_me(&reals, &ints);
        let mut sink = vec![];
        let t = integrate(&me, 0.0, 1.0, 1e-5, &mut sink);
        let cs = Fmu::started(&reals, &ints, Some(1e-10));
        for k in 0..1000 {
            assert_eq!(cs.step(k as f64 * 1e-3, 1e-3), OK);
        }
        assert!((t - 1.0).abs() < 1e-5, "{t}");
        for (name, scale) in [("hull.z", 0.05f64), ("wheel.travel", 0.05), ("ride.awRms", 1.0), ("ride.absorbedPower", 1.0), ("energy.dissipated", 1e3)] {
            let (a, b) = (me.real(name), cs.real(name));
            assert!((a - b).abs() < 2e-3 * scale.max(b.abs()), "model {model}: {name} {a} (ME) vs {b} (CS)");
        }
        assert!(me.real("ride.awRms") > 0.05, "the bump has shaken the hull");
        let events: Vec<String> = me.messages().iter().filter(|m| m.2.contains("state event")).map(|m| m.2.clone()).collect();
        assert!(events.iter().any(|e| e.contains("damper")), "model {model}: the damper's direction changed: {events:?}");
    }
}

/// The continuous states now.
fn states(f: &Fmu) -> [f64; NX] {
    let mut x = [0.0; NX];
    assert_eq!(unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }, OK);
    x
}

/// Derivatives and indicators: each call's status, and whether its values are all finite.
fn evaluate(f: &Fmu) -> [(i32, bool); 2] {
    let (mut dx, mut z) = ([0.0; NX], [0.0; NZ]);
    let sd = unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) };
    let sz = unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ) };
    [(sd, dx.iter().all(|v| v.is_finite())), (sz, z.iter().all(|v| v.is_finite()))]
}

/// A non-finite input is refused in model exchange as co-simulation refuses it, naming it:
/// every input, with the road as an input and the hull driven (11 pairs of input and call).
#[test]
fn non_finite_inputs_are_refused_by_name() {
    let cases: [(&str, &[(&str, i32)]); 5] = [
        ("road.zIn", &[("road.profile", 0)]),
        ("road.dzIn", &[("road.profile", 0)]),
        ("hull.zIn", &[("coupling", 2)]),
        ("hull.vIn", &[("coupling", 2)]),
        ("hull.aIn", &[("coupling", 2)]),
    ];
    for (input, ints) in cases {
        for bad in [f64::NAN, f64::INFINITY] {
            let f = Fmu::started_me(&[], ints);
            assert_eq!(f.set_real(input, bad), OK, "set {input}");
            let mut dx = [0.0; NX];
            assert_eq!(unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) }, ERROR, "{input} = {bad}");
            assert!(f.last_message().contains(input), "{}", f.last_message());
        }
        let f = Fmu::started_me(&[], ints);
        assert_eq!(f.set_real(input, f64::NAN), OK);
        let mut z = [0.0; NZ];
        assert_eq!(unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ) }, ERROR, "{input}");
        assert!(f.last_message().contains(input), "{}", f.last_message());
    }
}

/// At finite states and times the importer chooses, no derivative, indicator or output is
/// non-finite with fmi2OK: outside the model's domain the answer is fmi2Discard, and the
/// instance goes on (a state it can evaluate is then OK again). Cases: an arm spinning at
/// 1e200 rad/s, a hull 1e308 m up, time 1.7e308 s on the sine road, and a solver's trial
/// state with no gas left (arm angle −1 rad).
#[test]
fn non_finite_values_at_finite_states_are_discards() {
    let state = |name: &str| tracked_station::physics::continuous::STATES.iter().position(|s| s.name == name).expect("a state");
    for (name, value) in [("state.arm.angularVelocity", 1e200), ("state.hull.z", 1e308), ("state.arm.angle", -1.0)] {
        let f = Fmu::started_me(&[], &[]);
        let good = states(&f);
        let mut x = good;
        x[state(name)] = value;
        assert_eq!(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, OK);
        for (s, finite) in evaluate(&f) {
            assert!(s == OK && finite || s == DISCARD, "{name} = {value:e}: status {s} with finite values {finite}");
        }
        for output in ["energy.mechanical", "hsu.wheelRate", "hull.a", "track.force"] {
            let (r, mut v) = (vr(output), 0.0);
            let s = unsafe { fmi2GetReal(f.c, &r, 1, &mut v) };
            assert!(s == OK && v.is_finite() || s == DISCARD, "{name} = {value:e}: {output} = {v} with status {s}");
        }
        assert_eq!(unsafe { fmi2SetContinuousStates(f.c, good.as_ptr(), NX) }, OK);
        assert_eq!(evaluate(&f), [(OK, true); 2], "{name}: the instance goes on");
        assert!(f.real("energy.mechanical").is_finite());
    }
    // the trial state without gas: a Discard, not an error that ends the instance
    let f = Fmu::started_me(&[], &[]);
    let mut x = states(&f);
    x[state("state.arm.angle")] = -1.0;
    assert_eq!(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, OK);
    let (r, mut v) = (vr("energy.mechanical"), 0.0);
    assert_eq!(unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }, DISCARD, "{}", f.last_message());
    // far out in time on the sine road
    let f = Fmu::started_me(&[], &[("road.profile", 1)]);
    assert_eq!(unsafe { fmi2SetTime(f.c, 1.7e308) }, OK);
    for (s, finite) in evaluate(&f) {
        assert!(s == OK && finite || s == DISCARD, "t = 1.7e308: status {s} with finite values {finite}");
    }
}

/// A unit that has bottomed ends the simulation at the event update: terminateSimulation
/// with fmi2Warning, logged in the warning category, and a text that gives the volume the gas
/// has fallen to (here below zero: the arm at −1 rad, beyond what the unit can reach).
#[test]
fn a_bottomed_unit_ends_the_simulation_with_a_warning_that_says_so() {
    let f = Fmu::started_me(&[], &[]);
    let mut x = states(&f);
    let k = tracked_station::physics::continuous::STATES.iter().position(|s| s.name == "state.arm.angle").expect("a state");
    x[k] = -1.0;
    assert_eq!(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, OK);
    assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, OK);
    let mut info = EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(f.c, &mut info.0) }, WARNING, "{:?}", f.messages());
    assert_eq!(info.0.terminateSimulation, 1);
    let (status, category, text) = f.messages().last().cloned().expect("a message");
    assert_eq!((status, category.as_str()), (WARNING, "logStatusWarning"), "{text}");
    assert!(text.contains("has fallen to -") && text.contains("below 1/1000 of its charge") && text.contains("terminateSimulation"), "{text}");
}

/// Model exchange integrates with the importer's solver, so the co-simulation integrator's
/// settings are neither used nor refused there: a fixed step below the floor (1e-9 s) or
/// beyond RK4's stability limit (0.1 s) starts in model exchange, is refused in
/// co-simulation, and an FMU state of such a model-exchange instance round-trips.
#[test]
fn co_simulation_integrator_settings_are_not_refused_in_model_exchange() {
    for step in [1e-9, 0.1] {
        let f = Fmu::started_me(&[("solver.fixedStep", step)], &[("solver.method", 2)]);
        assert_eq!(evaluate(&f), [(OK, true); 2], "solver.fixedStep = {step}");
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
        let mut size = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut size) }, OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) }, OK);
        let mut back: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr(), size, &mut back) }, OK, "{}", f.last_message());
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, back) }, OK, "{}", f.last_message());
        unsafe {
            fmi2FreeFMUstate(f.c, &mut s);
            fmi2FreeFMUstate(f.c, &mut back);
        }
        let cs = Fmu::new();
        assert_eq!(cs.setup(None, 0.0, None), OK);
        assert_eq!(cs.set_int("solver.method", 2), OK);
        assert_eq!(cs.set_real("solver.fixedStep", step), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(cs.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(cs.c) }, ERROR, "co-simulation with solver.fixedStep = {step}");
        assert!(cs.last_message().contains("solver.fixedStep"), "{}", cs.last_message());
    }
}

// ---- an importer that restarts its integrator only when told ------------------------------

/// The right-hand side at (t, x): the FMU's derivatives.
fn rhs(f: &Fmu, t: f64, x: &[f64; NX]) -> [f64; NX] {
    let mut dx = [0.0; NX];
    assert_eq!(unsafe { fmi2SetTime(f.c, t) }, OK);
    assert_eq!(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, OK);
    assert_eq!(unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) }, OK, "{}", f.last_message());
    dx
}

fn indicators(f: &Fmu, t: f64, x: &[f64; NX]) -> [f64; NZ] {
    let mut z = [0.0; NZ];
    assert_eq!(unsafe { fmi2SetTime(f.c, t) }, OK);
    assert_eq!(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, OK);
    assert_eq!(unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ) }, OK);
    z
}

/// The cubic Hermite interpolant of a step (the integrator's dense output).
fn hermite(t0: f64, h: f64, y0: &[f64; NX], k0: &[f64; NX], y1: &[f64; NX], k1: &[f64; NX], t: f64) -> [f64; NX] {
    let s = (t - t0) / h;
    let (h00, h10, h01, h11) = (2.0 * s * s * s - 3.0 * s * s + 1.0, s * s * s - 2.0 * s * s + s, -2.0 * s * s * s + 3.0 * s * s, s * s * s - s * s);
    std::array::from_fn(|i| h00 * y0[i] + h10 * h * k0[i] + h01 * y1[i] + h11 * h * k1[i])
}

/// An importer in the manner of CVODE in normal mode without a stop time: an adaptive,
/// L-stable, linearly implicit integrator (the Rosenbrock method ROS2 with a finite-difference
/// Jacobian; stiff like CVODE's BDF, so that from rest its step grows tenfold at a time) with
/// no maximum step, that steps past the output points and interpolates, locates state events
/// by bisection on its dense output and handles time events after stepping past them, and
/// restarts (from the event, with a small step) only when the FMU reports
/// valuesOfContinuousStatesChanged or nominalsOfContinuousStatesChanged; otherwise it goes on
/// from the end of the step it took. Returns state.hull.z at every 1 ms point up to `t_end`.
fn normal_mode(f: &Fmu, t_end: f64) -> Vec<f64> {
    use nalgebra::{SMatrix, SVector};
    let mut nominal = [0.0; NX];
    assert_eq!(unsafe { fmi2GetNominalsOfContinuousStates(f.c, nominal.as_mut_ptr(), NX) }, OK);
    let mut info = EventInfo::default();
    let update = |info: &mut EventInfo, te: f64, xe: &[f64; NX]| {
        assert_eq!(unsafe { fmi2SetTime(f.c, te) }, OK);
        assert_eq!(unsafe { fmi2SetContinuousStates(f.c, xe.as_ptr(), NX) }, OK);
        assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2NewDiscreteStates(f.c, &mut info.0) }, OK, "{}", f.last_message());
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, OK);
        (info.0.nextEventTimeDefined != 0).then_some(info.0.nextEventTime).filter(|&n| n > te)
    };
    let (mut t, mut x) = (0.0, states(f));
    let mut next_event = update(&mut info, t, &x);
    let (mut h, rtol, gamma) = (1e-4, 1e-7, 1.0 + std::f64::consts::FRAC_1_SQRT_2);
    let mut out = vec![x[0]];
    let mut f0 = rhs(f, t, &x);
    let mut z = indicators(f, t, &x);
    while t < t_end {
        // the Jacobian at (t, x), by forward differences
        let mut jac = SMatrix::<f64, NX, NX>::zeros();
        for j in 0..NX {
            let d = 1e-7 * x[j].abs().max(nominal[j]);
            let mut xp = x;
            xp[j] += d;
            let fp = rhs(f, t, &xp);
            for i in 0..NX {
                jac[(i, j)] = (fp[i] - f0[i]) / d;
            }
        }
        let y = loop {
            let lu = (SMatrix::<f64, NX, NX>::identity() - jac * (gamma * h)).lu();
            let k1 = lu.solve(&SVector::<f64, NX>::from(f0)).expect("regular");
            let y_mid: [f64; NX] = std::array::from_fn(|i| x[i] + h * k1[i]);
            let k2 = lu.solve(&(SVector::<f64, NX>::from(rhs(f, t + h, &y_mid)) - 2.0 * k1)).expect("regular");
            let y: [f64; NX] = std::array::from_fn(|i| x[i] + 1.5 * h * k1[i] + 0.5 * h * k2[i]);
            let err = (0..NX).map(|i| (0.5 * h * (k1[i] + k2[i])).abs() / (rtol * nominal[i] + rtol * x[i].abs().max(y[i].abs()))).fold(0.0, f64::max);
            let factor = (0.9 / err.sqrt()).clamp(0.2, 10.0);
            if err <= 1.0 {
                break (y, factor);
            }
            h *= factor;
        };
        let (y, factor) = y;
        let t1 = t + h;
        let f1 = rhs(f, t1, &y);
        // the first event in the step: a crossed indicator (bisection) or a time event
        let z1 = indicators(f, t1, &y);
        let mut event = next_event.filter(|&te| te <= t1).map(|te: f64| te.max(t));
        if z.iter().zip(&z1).any(|(a, b)| *a > 0.0 && *b <= 0.0) {
            let (mut lo, mut hi) = (t, t1);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let zm = indicators(f, mid, &hermite(t, h, &x, &f0, &y, &f1, mid));
                if z.iter().zip(&zm).any(|(a, b)| *a > 0.0 && *b <= 0.0) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            event = Some(event.map_or(hi, |te| te.min(hi)));
        }
        let stop = event.unwrap_or(t1);
        while out.len() as f64 * 1e-3 <= stop.min(t_end) + 1e-12 {
            let tk = out.len() as f64 * 1e-3;
            out.push(hermite(t, h, &x, &f0, &y, &f1, tk)[0]);
        }
        match event {
            Some(te) => {
                next_event = update(&mut info, te, &hermite(t, h, &x, &f0, &y, &f1, te));
                if info.0.valuesOfContinuousStatesChanged != 0 || info.0.nominalsOfContinuousStatesChanged != 0 {
                    // told: restart from the event
                    (t, x, h) = (te, states(f), 1e-4);
                } else {
                    // not told: on from the end of the step already taken
                    (t, x, h) = (t1, y, h * factor);
                }
            }
            None => (t, x, h) = (t1, y, h * factor),
        }
        f0 = rhs(f, t, &x);
        z = indicators(f, t, &x);
    }
    out
}

/// The importer above agrees with co-simulation to 1e-6 of the peak of hull.z on the bump,
/// a stop impact (a 0.3 m bump at 12 m/s) and a lift-off (the station dropped from 5 cm):
/// the FMU reports valuesOfContinuousStatesChanged wherever the right-hand side is not
/// smooth (a switch, or a breakpoint of the road), so the integrator restarts there. Without
/// it the response on the bump is flat (the integrator steps over the bump from rest).
#[test]
fn an_importer_that_restarts_only_when_told_agrees_with_co_simulation() {
    let cases: [(&str, &[(&str, f64)]); 3] = [("bump", &[]), ("stop impact", &[("road.bumpHeight", 0.3), ("road.speed", 12.0)]), ("lift-off", &[("init.hullOffset", 0.05)])];
    for (name, reals) in cases {
        let t_end = 1.5;
        let me = Fmu::started_me(reals, &[]);
        let z = normal_mode(&me, t_end);
        let cs = Fmu::started(reals, &[], Some(1e-8));
        let mut reference = vec![cs.real("hull.z")];
        let mut switches = (false, false);
        for k in 0..(t_end * 1e3).round() as usize {
            assert_eq!(cs.step(k as f64 * 1e-3, 1e-3), OK);
            reference.push(cs.real("hull.z"));
            switches.0 |= cs.real("stop.torque") != 0.0;
            switches.1 |= cs.real("track.force") <= 0.0;
        }
        let n = z.len().min(reference.len());
        let peak = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = (0..n).map(|k| (z[k] - reference[k]).abs()).fold(0.0, f64::max);
        assert!(peak > 1e-3, "{name}: peak {peak}");
        // measured: about 1e-7 of the peak in each case
        assert!(err <= 1e-6 * peak, "{name}: error {err:.3e} m against a peak of {peak:.3e} m ({:.2e} of it)", err / peak);
        let (stop, airborne) = switches;
        assert!(name != "stop impact" || stop, "the stop impact never reached a stop");
        assert!(name != "lift-off" || airborne, "the lift-off never left the ground");
    }
}
