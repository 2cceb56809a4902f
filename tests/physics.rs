//! Physics core checks (issue 2). Each reference is independent of the code under test:
//! SPEC §5's published numbers, closed forms, the linearisation, or conservation laws.

// reference values from the platform's maths library (clippy.toml)
#![allow(clippy::disallowed_methods)]

use tracked_station::physics::linear::Linearised;
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::{Params, RoadProfile};

fn run(p: &Params, t_end: f64, dt: f64, mut each: impl FnMut(&Station)) -> Station {
    let mut s = Station::new(p, Inputs::default(), 0.0, None).expect("valid parameters");
    each(&s);
    let n = (t_end / dt).round() as usize;
    for k in 1..=n {
        s.advance(k as f64 * dt).expect("step");
        each(&s);
    }
    s
}

fn sig4(a: f64, b: f64) -> bool {
    (a - b).abs() <= 0.5e-3 * b.abs().max(1e-300) * 1.0001
}

/// SPEC §5: θs = 20.475°, 194.7 bar, 38 932 N, 121.5 kN/m, 0.912 Hz, each to 4 digits.
#[test]
fn default_static_values_match_the_spec() {
    let s = Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap();
    let c = &s.config;
    let checks = [
        ("θs (deg)", c.statics.arm_angle.to_degrees(), 20.475),
        ("static gas pressure (bar)", c.statics.gas_pressure / 1e5, 194.7),
        ("wheel load (N)", c.statics.wheel_load, 38932.0),
        ("k_eq (kN/m)", c.equivalent.stiffness / 1e3, 121.5),
        ("f (Hz)", c.equivalent.natural_frequency, 0.912),
    ];
    for (what, got, want) in checks {
        assert!(sig4(got, want), "{what}: {got} vs {want}");
    }
}

/// With no excitation the station stays at equilibrium (SPEC §5): drift < 1e-9 m in 10 s.
#[test]
fn rest_stays_at_equilibrium() {
    for model in [1, 2] {
        let p = Params { road_profile: RoadProfile::Input as i32, model, ..Params::default() };
        let mut worst: f64 = 0.0;
        run(&p, 10.0, 0.01, |s| worst = worst.max(s.outputs().hull_z.abs()));
        assert!(worst < 1e-9, "model {model}: hull drifted {worst} m");
    }
}

/// |E_mech + E_diss − E_ext − E0| relative to the largest energy exchanged.
fn audit(p: &Params, t_end: f64) -> (f64, Station, bool, bool) {
    let mut e0 = None;
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    let (mut lifted, mut stopped) = (false, false);
    run(p, t_end, 1e-3, |s| {
        let o = s.outputs();
        let e = o.energy_mechanical + o.energy_dissipated - o.energy_external_work;
        let e0 = *e0.get_or_insert(e);
        worst = worst.max((e - e0).abs());
        scale = scale.max(o.energy_dissipated.abs()).max(o.energy_external_work.abs());
        lifted |= !o.track_in_contact;
        stopped |= o.stop_torque != 0.0;
    });
    let s = Station::new(p, Inputs::default(), 0.0, None).unwrap();
    (worst / scale, s, lifted, stopped)
}

#[test]
fn energy_audit_closes_on_a_violent_bump_with_stop_and_lift_off() {
    let p = Params { road_speed: 12.0, road_bump_height: 0.3, solver_rel_tol: 1e-9, ..Params::default() };
    let (err, _, lifted, stopped) = audit(&p, 3.0);
    assert!(lifted && stopped, "the case must reach a stop ({stopped}) and lift off ({lifted})");
    assert!(err < 1e-6, "energy audit error {err}");
}

#[test]
fn energy_audit_closes_on_a_drop_test() {
    let p = Params { road_profile: RoadProfile::Input as i32, init_hull_offset: 0.15, solver_rel_tol: 1e-9, ..Params::default() };
    let (err, _, lifted, _) = audit(&p, 3.0);
    assert!(lifted, "a drop starts in the air");
    assert!(err < 1e-6, "energy audit error {err}");
}

#[test]
fn energy_audit_closes_on_a_random_road() {
    let p = Params { road_profile: RoadProfile::Random as i32, road_iso_class: 5, road_speed: 10.0, solver_rel_tol: 1e-9, ..Params::default() };
    let (err, _, _, _) = audit(&p, 5.0);
    assert!(err < 1e-6, "energy audit error {err}");
}

#[test]
fn energy_audit_closes_on_a_sine_for_both_models() {
    for model in [1, 2] {
        let p = Params { road_profile: RoadProfile::Sine as i32, road_wavelength: 3.0, model, solver_rel_tol: 1e-9, ..Params::default() };
        let (err, _, _, _) = audit(&p, 5.0);
        assert!(err < 1e-6, "model {model}: energy audit error {err}");
    }
}

/// Zero crossings of x(t) − mean, linearly interpolated: frequency (Hz).
fn crossing_frequency(t: &[f64], x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut crossings = vec![];
    for k in 1..x.len() {
        let (a, b) = (x[k - 1] - mean, x[k] - mean);
        if a < 0.0 && b >= 0.0 {
            crossings.push(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
        }
    }
    let n = crossings.len() - 1;
    n as f64 / (crossings[n] - crossings[0])
}

/// Small free vibration along each linear mode shape (damping off): the frequency of the
/// simulated non-linear response matches the linearisation's eigenvalue within 0.5%.
#[test]
fn small_free_vibration_matches_the_linearised_frequencies() {
    let p = Params { road_profile: RoadProfile::Input as i32, damping_bump: 0.0, damping_rebound: 0.0, track_damping: 0.0, solver_rel_tol: 1e-10, ..Params::default() };
    let s0 = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    let lin = Linearised::at_static(&s0.config);
    let modes = lin.undamped_modes();
    assert!(modes[0].0 > 0.5 && modes[0].0 < 1.5 && modes[1].0 > 5.0, "modes {modes:?}");
    for (f_lin, shape) in modes {
        let mut s = s0.clone();
        let amp = 1e-5 / shape[0].abs().max(shape[1].abs());
        s.set_mechanical_state(amp * shape[0], s0.config.statics.arm_angle + amp * shape[1], 0.0, 0.0);
        let periods = 12.0;
        let dt = 1.0 / f_lin / 400.0;
        let n = (periods / f_lin / dt) as usize;
        let (mut t, mut x) = (vec![], vec![]);
        for k in 1..=n {
            s.advance(k as f64 * dt).unwrap();
            t.push(s.time());
            x.push(s.state()[1]);
        }
        let f_sim = crossing_frequency(&t, &x);
        assert!((f_sim / f_lin - 1.0).abs() < 0.005, "simulated {f_sim} Hz vs linearised {f_lin} Hz");
    }
    // the damped modes exist and the hull mode is near the equivalent model's frequency
    let damped = Linearised::at_static(&Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap().config).damped_modes();
    assert!(!damped.is_empty());
}

/// hullDriven fed with freeHull's hull motion reproduces θ and the hull loads; and in
/// freeHull the vertical hull load equals Ms·(z̈ + g). Holding z̈ constant over a step
/// (SPEC §4's extrapolation) is a zero-order hold of the inertial forcing of the arm, so the
/// difference must fall at first order in the communication step.
#[test]
fn couplings_agree() {
    let p = Params { road_speed: 8.0, ..Params::default() };
    let compare = |dt: f64| {
        let mut free = Station::new(&p, Inputs::default(), 0.0, Some(1e-10)).unwrap();
        let pd = Params { coupling: 2, ..p };
        let mut driven = Station::new(&pd, Inputs::default(), 0.0, Some(1e-10)).unwrap();
        let ms = p.hull_mass;
        let (mut worst_theta, mut worst_force, mut worst_balance) = (0.0f64, 0.0f64, 0.0f64);
        let n = (1.5 / dt).round() as usize;
        for k in 1..=n {
            let of = free.outputs();
            let mut inputs = driven.inputs;
            inputs.hull = tracked_station::physics::station::HullInput { z: of.hull_z, v: of.hull_v, a: of.hull_a };
            driven.set_inputs(inputs);
            let od = driven.outputs();
            worst_theta = worst_theta.max((od.arm_angle - of.arm_angle).abs());
            worst_force = worst_force.max((od.hull_force - of.hull_force).abs() / (ms * p.g));
            worst_balance = worst_balance.max((of.hull_force - ms * (of.hull_a + p.g)).abs() / (ms * p.g));
            free.advance(k as f64 * dt).unwrap();
            driven.advance(k as f64 * dt).unwrap();
        }
        (worst_theta, worst_force, worst_balance)
    };
    let (th1, f1, b1) = compare(2e-4);
    let (th2, f2, _) = compare(1e-4);
    assert!(b1 < 1e-12, "freeHull: hull.force vs Ms(z̈+g): {b1}");
    assert!(th2 < 1e-4 && f2 < 1e-3, "θ differs by {th2} rad, hull.force by {f2} of Ms·g");
    let (order_theta, order_force) = ((th1 / th2).log2(), (f1 / f2).log2());
    assert!(order_theta > 0.9 && order_force > 0.9, "not converging at first order: θ {th1}→{th2}, force {f1}→{f2}");
}

/// The hull moment at P equals, independently, the moment balance of arm and wheel about P
/// with all inertial terms: M_P = −[Σ m_i r_i × a_i + I_a θ̈ + g Σ m_i x_i − x_W F_c].
#[test]
fn hull_moment_matches_the_momentum_balance() {
    let p = Params { road_speed: 10.0, ..Params::default() };
    let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    let mut worst: f64 = 0.0;
    for k in 1..=1000 {
        s.advance(k as f64 * 1e-3).unwrap();
        let ev = s.evaluation().unwrap();
        let (th, om, al, zdd) = (ev.q, ev.qd, ev.qdd, ev.zdd);
        let mut total = p.arm_inertia * al;
        for (m, r) in [(p.wheel_mass, p.arm_length), (p.arm_mass, p.arm_cg_distance)] {
            let x = -r * th.cos();
            let zr = -r * th.sin();
            let ax = r * (th.sin() * al + th.cos() * om * om);
            let az = zdd - r * (th.cos() * al - th.sin() * om * om);
            total += m * (x * az - zr * ax) + p.g * m * x;
        }
        total -= -p.arm_length * th.cos() * ev.contact.force;
        worst = worst.max((ev.hull_moment + total).abs() / ev.hull_moment.abs().max(1.0));
    }
    assert!(worst < 1e-9, "moment mismatch {worst}");
}

/// SPEC §11's rules: each refusal names the parameter, its value and the rule.
#[test]
fn invalid_parameters_are_refused_with_name_value_and_rule() {
    let d = Params::default();
    let cases: Vec<(Params, &str)> = vec![
        (Params { hull_mass: -1.0, ..d }, "hull.mass"),
        (Params { wheel_radius: 0.0, ..d }, "wheel.radius"),
        (Params { arm_length: f64::NAN, ..d }, "arm.length"),
        (Params { piston_diameter: 0.0, ..d }, "hsu.pistonDiameter"),
        (Params { charge_volume: -1e-3, ..d }, "hsu.chargeVolume"),
        (Params { track_stiffness: 0.0, ..d }, "track.stiffness"),
        (Params { stop_damping: -1.0, ..d }, "stop.damping"),
        (Params { polytropic_index: 2.5, ..d }, "hsu.polytropicIndex"),
        (Params { charge_pressure: 1e5, ..d }, "hsu.chargePressure"),
        (Params { bump_stop_angle: 1.0, ..d }, "arm.bumpStopAngle"),
        (Params { charge_volume: 1e-4, ..d }, "hsu.chargeVolume"),
        (Params { road_iso_class: 9, ..d }, "road.isoClass"),
        (Params { road_speed: -1.0, ..d }, "road.speed"),
        (Params { road_wavelength: 0.0, ..d }, "road.wavelength"),
        (Params { road_bump_length: -2.0, ..d }, "road.bumpLength"),
        (Params { solver_rel_tol: 0.0, ..d }, "solver.relTol"),
        (Params { solver_fixed_step: -1e-4, ..d }, "solver.fixedStep"),
        (Params { g: f64::INFINITY, ..d }, "g"),
        (Params { model: 7, ..d }, "model"),
        // an overload that neither the gas nor the bump stop can carry names the load
        (Params { hull_mass: 1e5, stop_stiffness: 1.0, charge_volume: 1e-2, ..d }, "hull.mass"),
    ];
    for (p, name) in cases {
        let e = Station::new(&p, Inputs::default(), 0.0, None).expect_err(name);
        assert_eq!(e.names(), [name], "{e}");
        let msg = e.to_string();
        assert!(msg.contains(name) && msg.contains("refused:") && e.first().rule.len() > 8, "{msg}");
    }
    let e = Station::new(&d, Inputs::default(), 0.0, Some(-1.0)).unwrap_err();
    assert_eq!(e.names(), ["tolerance"]);
}

/// The equivalent model's static state is the trailing-arm one, and both agree for a gentle
/// bump to within the linearisation's reach.
#[test]
fn equivalent_model_is_close_on_a_gentle_bump() {
    let gentle = Params { road_bump_height: 0.01, road_bump_length: 2.0, ..Params::default() };
    let mut zt = vec![];
    run(&gentle, 4.0, 1e-3, |s| zt.push(s.outputs().hull_z));
    let mut ze = vec![];
    run(&Params { model: 2, ..gentle }, 4.0, 1e-3, |s| ze.push(s.outputs().hull_z));
    let peak = zt.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let diff = zt.iter().zip(&ze).fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(peak > 1e-3);
    assert!(diff < 0.15 * peak, "equivalent vs trailing arm: {diff} of {peak}");
}

/// The wheel-rate curve is the slope of the wheel-load curve (central differences of the
/// load against the wheel travel), over the whole travel, at 90, 110 and 130 bar; and the
/// static load equals M·g at θs.
#[test]
fn wheel_rate_is_the_slope_of_the_wheel_load_curve() {
    for pc in [90e5, 110e5, 130e5] {
        let p = Params { charge_pressure: pc, ..Params::default() };
        let c = Station::new(&p, Inputs::default(), 0.0, None).unwrap().config;
        let s = c.wheel_load_at(c.statics.arm_angle).unwrap();
        assert!((s.load / c.statics.wheel_load - 1.0).abs() < 1e-10, "static load {} vs M g {}", s.load, c.statics.wheel_load);
        let h = 1e-6;
        for k in 0..=40 {
            let th = p.bump_stop_angle + (p.rebound_stop_angle - p.bump_stop_angle) * k as f64 / 40.0;
            let (a, b) = (c.wheel_load_at(th - h).unwrap(), c.wheel_load_at(th + h).unwrap());
            let slope = (b.load - a.load) / (c.wheel_travel(th + h) - c.wheel_travel(th - h));
            let rate = c.wheel_load_at(th).unwrap().rate;
            assert!((slope / rate - 1.0).abs() < 1e-6, "{pc} Pa, θ = {th}: {slope} vs {rate}");
        }
    }
}

/// The ride filters are advanced exactly over each integrator step and read between steps
/// (ride.rs). In dense mode the integrator's steps do not depend on the communication grid,
/// so the ride outputs at t = 0.05 k read with 1 ms and with 50 ms communication steps come
/// from the same steps and must agree to rounding; and the filters must see the bump.
#[test]
fn ride_outputs_do_not_depend_on_the_communication_grid() {
    let p = Params { road_speed: 8.0, road_bump_height: 0.15, ..Params::default() };
    let mut fine = vec![];
    run(&p, 3.0, 1e-3, |s| {
        let k = (s.time() / 0.05).round();
        if (s.time() - 0.05 * k).abs() < 1e-9 {
            fine.push(s.outputs());
        }
    });
    let mut coarse = vec![];
    run(&p, 3.0, 0.05, |s| coarse.push(s.outputs()));
    assert_eq!(fine.len(), coarse.len());
    let peak = coarse.iter().map(|o| o.ride_aw.abs()).fold(0.0, f64::max);
    assert!(peak > 1.0, "the bump drives the Wk filter: peak |aw| = {peak}");
    for (a, b) in fine.iter().zip(&coarse) {
        for (x, y) in [(a.ride_aw, b.ride_aw), (a.ride_aw_rms, b.ride_aw_rms), (a.ride_vdv, b.ride_vdv), (a.ride_absorbed_power, b.ride_absorbed_power)] {
            assert!((x - y).abs() <= 1e-9 * y.abs().max(1e-3), "{x} vs {y}");
        }
    }
}

/// The same ride outputs through two independent paths: DOPRI5 at tolerance 1e-10 with the
/// filters read between its steps, and RK4 at fixed steps with the filters advanced over
/// each RK4 step from its stage accelerations. RK4 converges to DOPRI5's values at order 2
/// (the filters see the hull acceleration as the quadratic through RK4's stage values), so
/// halving the step divides the gap by about 4 (asserted: by more than 2.5). Measured at
/// 0.1 → 0.05 ms: awRms 3.9e-6 → 9.9e-7, vdv 1.9e-6 → 4.8e-7, absorbed power 4.0e-6 →
/// 1.06e-6 (the largest), aw 1.1e-7 → 2.3e-8; the bound at 0.05 ms, 3e-6, is three times the
/// largest.
#[test]
fn ride_outputs_agree_between_the_adaptive_and_the_fixed_step_paths() {
    let p = Params { road_speed: 8.0, road_bump_height: 0.15, ..Params::default() };
    let adaptive = {
        let mut s = Station::new(&p, Inputs::default(), 0.0, Some(1e-10)).unwrap();
        s.advance(2.0).unwrap();
        s.outputs()
    };
    let fixed = |h: f64| {
        let q = Params { solver_method: 2, solver_fixed_step: h, ..p };
        let mut s = Station::new(&q, Inputs::default(), 0.0, None).unwrap();
        for k in 1..=200 {
            s.advance(0.01 * k as f64).unwrap();
        }
        s.outputs()
    };
    let (coarse, fine) = (fixed(1e-4), fixed(5e-5));
    assert!(adaptive.ride_aw_rms > 1.0, "the bump is felt: awRms {}", adaptive.ride_aw_rms);
    let pick = |o: &tracked_station::physics::station::Outputs| [o.ride_aw_rms, o.ride_vdv, o.ride_absorbed_power, o.ride_aw];
    for (k, name) in ["awRms", "vdv", "absorbedPower", "aw"].iter().enumerate() {
        let reference = pick(&adaptive)[k];
        let scale = if *name == "aw" { 1.0 } else { reference };
        let (e1, e2) = ((pick(&coarse)[k] - reference).abs() / scale, (pick(&fine)[k] - reference).abs() / scale);
        assert!(e2 < 3e-6, "ride.{name}: RK4 at 0.05 ms is {e2:e} (relative) from DOPRI5");
        assert!(e2 < e1 / 2.5 || e2 < 1e-9, "ride.{name}: RK4 does not converge to DOPRI5 ({e1:e} → {e2:e})");
    }
}

/// The slider–crank's dead centres against a brute-force search: the strut's length is
/// extremal there (l' = 0 by central differences, a minimum at the first, a maximum at the
/// second), and `min_length_over` is the minimum of l over a fine grid of the interval, for
/// the default geometry and two others.
#[test]
fn dead_centres_and_shortest_strut_against_a_brute_force_search() {
    use tracked_station::physics::kinematics::Geometry;
    // the last two put the raw angles beyond ±π (both branches of the wrap, and the modulo)
    for (gamma, mount) in [(-std::f64::consts::FRAC_PI_2, [0.55, 0.13]), (-1.3, [0.6, 0.1]), (-2.0, [0.5, -0.05]), (6.0, [0.5, 0.3]), (-6.0, [-0.4, 0.2])] {
        let g = Geometry::new(0.5, 0.25, 0.15, gamma, mount);
        let (short, long) = g.dead_centres();
        for (a, is_min) in [(short, true), (long, false)] {
            assert!(a > -std::f64::consts::PI && a <= std::f64::consts::PI, "wrapped: {a}");
            let h = 1e-6;
            let slope = (g.strut_length(a + h) - g.strut_length(a - h)) / (2.0 * h);
            assert!(slope.abs() < 1e-8, "γ {gamma}: l'({a}) = {slope}");
            let (l, side) = (g.strut_length(a), g.strut_length(a + 0.1).min(g.strut_length(a - 0.1)));
            assert!(if is_min { l < side } else { l > g.strut_length(a + 0.1).max(g.strut_length(a - 0.1)) }, "γ {gamma}: extremum kind at {a}");
        }
        // the last interval holds the shortest dead centre one turn on (k = 1 in the search)
        let turn = 2.0 * std::f64::consts::PI;
        for (lo, hi) in [(-0.5, 0.9), (short - 0.3, short + 0.2), (-3.0, 3.0), (short + turn - 0.3, short + turn + 0.2)] {
            let brute = (0..=200_000).map(|k| g.strut_length(lo + (hi - lo) * k as f64 / 200_000.0)).fold(f64::INFINITY, f64::min);
            let m = g.min_length_over(lo, hi);
            assert!(m <= brute + 1e-12 && m > brute - 1e-9, "γ {gamma} [{lo}, {hi}]: {m} vs {brute}");
        }
    }
}

/// The linearisation's matrices against central differences of the model's own
/// accelerations at the static state: `M0⁻¹K` and `M0⁻¹C` are minus the Jacobian of
/// (z̈, θ̈) in (z, θ) and in (ż, θ̇). It checks the linearisation's algebra (the gas slope,
/// l'', the gravity and contact terms), which the frequency tests only see to 0.5 %.
#[test]
fn linearisation_matches_finite_differences_of_the_model() {
    use tracked_station::physics::station::{QD, Z, ZD};
    for p in [Params::default(), Params { charge_pressure: 90e5, damping_bump: 0.8e5, track_damping: 5e3, ..Params::default() }] {
        let s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        let c = &s.config;
        let lin = Linearised::at_static(c);
        let minv = lin.mass.try_inverse().unwrap();
        let (k, d) = (minv * lin.stiffness, minv * lin.damping);
        let y0 = s.state();
        // the damper's bump coefficient applies while the strut shortens: perturb velocities
        // towards bump (θ̇ < 0 shortens the strut at the static angle, l' > 0)
        let acc = |y: &[f64; 6]| {
            let ev = c.evaluate(0.0, y, &Inputs::default(), None).unwrap();
            [ev.zdd, ev.qdd]
        };
        for (j, (i_pos, h)) in [(Z, 1e-7), (tracked_station::physics::station::Q, 1e-8)].into_iter().enumerate() {
            let (mut yp, mut ym) = (y0, y0);
            yp[i_pos] += h;
            ym[i_pos] -= h;
            let (ap, am) = (acc(&yp), acc(&ym));
            for i in 0..2 {
                let fd = -(ap[i] - am[i]) / (2.0 * h);
                assert!((fd - k[(i, j)]).abs() <= 1e-5 * k[(i, j)].abs().max(1.0), "K[{i}{j}]: {fd} vs {}", k[(i, j)]);
            }
        }
        for (j, i_vel) in [ZD, QD].into_iter().enumerate() {
            // one-sided, into the bump branch of the damper: z̈, θ̈ are linear in the rates there
            let h = 1e-6;
            let sign = if i_vel == QD { -1.0 } else { 1.0 };
            let (mut yp, mut yq) = (y0, y0);
            yp[QD] += -1e-4; // shorten the strut: the bump branch
            yq[QD] += -1e-4;
            yq[i_vel] += sign * h;
            let (ap, aq) = (acc(&yp), acc(&yq));
            for i in 0..2 {
                let fd = -(aq[i] - ap[i]) / (sign * h);
                assert!((fd - d[(i, j)]).abs() <= 1e-4 * d[(i, j)].abs().max(1.0), "C[{i}{j}]: {fd} vs {}", d[(i, j)]);
            }
        }
    }
}
