//! Physics core checks. Each reference is independent of the code under test:
//! the default station's static values (docs/model.md §4–5), closed forms, the linearisation, or
//! conservation laws.

// reference values from the platform's maths library (clippy.toml)
#![allow(clippy::disallowed_methods)]

use tracked_station::physics::linear::Linearised;
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::{Params, RoadProfile};

mod common;
use common::Worst;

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

/// docs/model.md §4–5: θs = 20.475°, 194.7 bar, 38 932 N, 121.5 kN/m, 0.912 Hz, each to 4 digits.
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

/// With no excitation the station stays at equilibrium (docs/model.md §4): drift < 1e-9 m in 10 s.
#[test]
fn rest_stays_at_equilibrium() {
    for model in [1, 2] {
        let p = Params { road_profile: RoadProfile::Input as i32, model, ..Params::default() };
        let mut worst: f64 = 0.0;
        run(&p, 10.0, 0.01, |s| worst = worst.worst(s.outputs().hull_z.abs()));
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
        // f64::max skips NaN: a non-finite energy must fail here, not vanish
        assert!(e.is_finite(), "energy {} + {} - {} at t = {}", o.energy_mechanical, o.energy_dissipated, o.energy_external_work, s.time());
        let e0 = *e0.get_or_insert(e);
        worst = worst.worst((e - e0).abs());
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

/// hullDriven fed with freeHull's hull motion reproduces θ and the hull loads; and in
/// freeHull the vertical hull load equals Ms·(z̈ + g). Holding z̈ constant over a step
/// (docs/model.md §9.3's extrapolation) is a zero-order hold of the inertial forcing of the arm, so the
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
            inputs.hull = tracked_station::physics::station::HullInput { z: of.hull_z, v: of.hull_v, a: of.hull_a, ..Default::default() };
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
/// with all inertial terms: M_P = −[Σ m_i r_i × a_i + I_a θ̈ + g Σ m_i x_i − x_W F_c]; the
/// hull forces, the momentum balance of arm and wheel.
#[test]
fn hull_loads_match_the_momentum_balances() {
    let p = Params { road_speed: 10.0, ..Params::default() };
    let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    let mut worst: f64 = 0.0;
    let mut worst_force: f64 = 0.0;
    for k in 1..=1000 {
        s.advance(k as f64 * 1e-3).unwrap();
        let ev = s.config.evaluate(s.time(), &s.state(), &s.inputs, None).unwrap();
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
        worst = worst.worst((ev.hull_moment + total).abs() / ev.hull_moment.abs().max(1.0));
        // Newton's second law for arm and wheel: the hull's force on them at P plus the
        // contact force and their weight give Σ m_i a_i; the station's force on the hull
        // is minus the hull's force on them
        let (mut fz, mut fx) = (ev.contact.force, 0.0);
        for (m, r) in [(p.wheel_mass, p.arm_length), (p.arm_mass, p.arm_cg_distance)] {
            let ax = r * (th.sin() * al + th.cos() * om * om);
            let az = zdd - r * (th.cos() * al - th.sin() * om * om);
            fz -= m * (az + p.g);
            fx -= m * ax;
        }
        let scale = ev.contact.force.abs().max(1.0);
        worst_force = worst_force.max((ev.hull_force - fz).abs() / scale).max((ev.hull_force_x - fx).abs() / scale);
    }
    assert!(worst < 1e-9, "moment mismatch {worst}");
    assert!(worst_force < 1e-9, "force mismatch {worst_force}");
}

/// docs/model.md §13's rules: each refusal names the parameter, its value and the rule.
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
    let peak = coarse.iter().map(|o| o.ride_aw.abs()).fold(0.0, Worst::worst);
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

/// docs/model.md §2's stop law written out here: penetration e ≥ 0 below the bump stop or above the
/// rebound stop, τ = max(0, k·e + c·ė) pushing back into the travel, energy ½·k·e²,
/// dissipated power (τ − k·e)·ė; the static torque and its slope at zero rate.
#[test]
fn stop_law_is_the_spec_law_on_both_stops() {
    use tracked_station::physics::stops::Stops;
    let st = Stops { bump_angle: -0.2, rebound_angle: 0.6, stiffness: 5e6, damping: 2e4 };
    for theta in [-0.35, -0.2001, -0.2, 0.1, 0.6, 0.6001, 0.75] {
        for rate in [-3.0, -0.01, 0.0, 0.02, 4.0] {
            let (e, de, push): (f64, f64, f64) = if theta < -0.2 {
                (-0.2 - theta, -rate, 1.0)
            } else if theta > 0.6 {
                (theta - 0.6, rate, -1.0)
            } else {
                (0.0, 0.0, 0.0)
            };
            let tau = if e > 0.0 { (5e6 * e + 2e4 * de).max(0.0) } else { 0.0 };
            let l = st.load(theta, rate);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
            assert!(close(l.torque, push * tau), "θ {theta}, θ̇ {rate}: torque {} vs {}", l.torque, push * tau);
            assert!(close(l.energy, 0.5 * 5e6 * e * e), "θ {theta}: energy {} vs {}", l.energy, 0.5 * 5e6 * e * e);
            assert!(close(l.dissipation, (tau - 5e6 * e) * de), "θ {theta}, θ̇ {rate}: dissipation {}", l.dissipation);
            assert!(l.dissipation >= -1e-9, "a stop never feeds energy in");
        }
        // static torque: the law at zero rate, and its slope by central differences
        let (tau0, slope) = st.static_torque(theta);
        assert!((tau0 - st.load(theta, 0.0).torque).abs() <= 1e-9 * tau0.abs().max(1.0), "θ {theta}: static {tau0}");
        let h = 1e-7;
        let fd = (st.static_torque(theta + h).0 - st.static_torque(theta - h).0) / (2.0 * h);
        if (theta + 0.2).abs() > 2.0 * h && (theta - 0.6).abs() > 2.0 * h {
            assert!((slope - fd).abs() <= 1e-6 * 5e6, "θ {theta}: slope {slope} vs {fd}");
        }
    }
}

/// The static state the FMU starts from is an equilibrium of the equations of motion, which
/// are coded apart from the static solver (`statics::torque` against `Config::evaluate`):
/// at θs and the static deflection both accelerations vanish. Cases: the default, the arm
/// on its bump stop (charge too low for the load), on its rebound stop (charge too high),
/// a heavy hull, and another strut geometry.
#[test]
fn the_static_state_is_at_rest_in_the_equations_of_motion() {
    let cases: [(&str, Params); 5] = [
        ("default", Params::default()),
        ("on the bump stop", Params { charge_pressure: 15e5, ..Params::default() }),
        ("on the rebound stop", Params { charge_pressure: 260e5, rebound_stop_angle: 25f64.to_radians(), ..Params::default() }),
        ("heavy hull", Params { hull_mass: 5200.0, ..Params::default() }),
        ("other geometry", Params { mount_x: -0.5, mount_z: 0.16, crank_radius: 0.17, crank_angle: 0.3, ..Params::default() }),
    ];
    let mut angles = vec![];
    for (name, p) in cases {
        let p = Params { road_profile: RoadProfile::Input as i32, ..p };
        let s = Station::new(&p, Inputs::default(), 0.0, None).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let ev = s.config.evaluate(s.time(), &s.state(), &s.inputs, None).unwrap();
        let theta = s.config.statics.arm_angle;
        // accelerations against what one g of error would give, and the torque balance
        assert!(ev.zdd.abs() < 1e-9 * p.g, "{name}: z̈ = {} at θs = {theta}", ev.zdd);
        assert!(ev.qdd.abs() < 1e-9 * p.g / p.arm_length, "{name}: θ̈ = {} at θs = {theta}", ev.qdd);
        let on_bump = theta < p.bump_stop_angle;
        let on_rebound = theta > p.rebound_stop_angle;
        match name {
            "on the bump stop" => assert!(on_bump && ev.stop.torque > 0.0, "{name}: θs {theta}, stop torque {}", ev.stop.torque),
            "on the rebound stop" => assert!(on_rebound && ev.stop.torque < 0.0, "{name}: θs {theta}, stop torque {}", ev.stop.torque),
            _ => assert!(!on_bump && !on_rebound && ev.stop.torque == 0.0, "{name}: θs {theta} outside the travel"),
        }
        angles.push(theta);
    }
    // a heavier hull sits lower in its travel (smaller θ, towards bump)
    assert!(angles[3] < angles[0], "heavy hull {} vs default {}", angles[3], angles[0]);
}

/// docs/model.md §12's profiles written out here, with a start, an offset, a speed and a bump length
/// other than the defaults: z_r(s) at s = v·t + offset − start (0 while s < 0), and its
/// rate v·dz_r/ds; and the integrator's segments: it lands on the profile's start and on
/// the bump's end, with its step capped to a quarter of the feature's length on the way.
#[test]
fn road_profiles_are_the_spec_formulas() {
    use std::f64::consts::PI;
    use tracked_station::physics::random_road::RandomRoad;
    use tracked_station::physics::road::{Road, RoadInput, MAX_STEP};
    let (v, start, offset, a, lambda, h, len) = (4.0, 3.0, 0.7, 0.04, 2.5, 0.12, 1.6);
    let road = |profile| Road { profile, speed: v, start, offset, amplitude: a, wavelength: lambda, bump_height: h, bump_length: len, wheel_radius: 0.35, envelope: false };
    let input = RoadInput::default();
    let table = RandomRoad::new(5, 11);
    let random = tracked_station::physics::terrain::Ground::Random(Box::new(table.clone()));
    let close = |x: f64, y: f64, what: &str, t: f64| assert!((x - y).abs() <= 1e-12 * y.abs().max(1e-3), "{what} at t = {t}: {x} vs {y}");
    for k in 0..4000 {
        let t = k as f64 * 1e-3;
        let s = v * t + offset - start;
        let (w_b, w_s) = (2.0 * PI / len, 2.0 * PI / lambda);
        let bump = if (0.0..=len).contains(&s) { (0.5 * h * (1.0 - (w_b * s).cos()), v * 0.5 * h * w_b * (w_b * s).sin()) } else { (0.0, 0.0) };
        let sine = if s >= 0.0 { (a * (w_s * s).sin(), v * a * w_s * (w_s * s).cos()) } else { (0.0, 0.0) };
        let rand = if s >= 0.0 {
            let (z, dz) = table.exact(s);
            (z, v * dz)
        } else {
            (0.0, 0.0)
        };
        for (profile, (ze, dze), name, tol) in [(RoadProfile::Bump, bump, "bump", 1.0), (RoadProfile::Sine, sine, "sine", 1.0), (RoadProfile::Random, rand, "random", 0.0)] {
            let (z, dz) = road(profile).at(t, &input, Some(&random));
            if tol > 0.0 {
                close(z, ze, name, t);
                close(dz, dze, &format!("{name} rate"), t);
            } else {
                // the random road is tabulated: within its table's accuracy (1 µm)
                assert!((z - ze).abs() < 1e-6 && (dz - dze).abs() < 1e-4 * v, "random at t = {t}: {z} vs {ze}, {dz} vs {dze}");
                if s < 0.0 {
                    assert!(z == 0.0 && dz == 0.0, "random before its start at t = {t}");
                }
            }
        }
    }
    let t_start = (start - offset) / v;
    let t_end = t_start + len / v;
    let bump = road(RoadProfile::Bump);
    assert_eq!(bump.segment(0.0), (MAX_STEP, t_start));
    let (cap, next) = bump.segment(t_start + 0.01);
    assert!((cap - len / 4.0 / v).abs() < 1e-15 && (next - t_end).abs() < 1e-15, "on the bump: cap {cap}, next {next}");
    assert_eq!(bump.segment(t_end + 0.01), (MAX_STEP, f64::INFINITY));
    let (cap, next) = road(RoadProfile::Sine).segment(t_start + 1.0);
    assert!((cap - lambda / 4.0 / v).abs() < 1e-15 && next == f64::INFINITY, "sine: cap {cap}");
}

/// The static search's domain (`statics::travel_limits`) against a brute-force walk: from
/// the middle of the stops' travel outwards until l'(θ) changes sign (a dead centre of the
/// slider–crank) or the arm stops trailing (|θ| = π/2); and the search there finds the
/// state the station starts from.
#[test]
fn static_search_domain_against_a_brute_force_walk() {
    use std::f64::consts::FRAC_PI_2;
    use tracked_station::physics::statics::{static_angle, travel_limits};
    let cases = [
        ("default", Params::default()),
        ("other geometry", Params { mount_x: -0.5, mount_z: 0.16, crank_radius: 0.17, crank_angle: 0.3, ..Params::default() }),
        ("short travel", Params { rebound_stop_angle: 25f64.to_radians(), charge_pressure: 150e5, ..Params::default() }),
    ];
    for (name, p) in cases {
        let s = Station::new(&Params { road_profile: RoadProfile::Input as i32, ..p }, Inputs::default(), 0.0, None).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let c = &s.config;
        let slope = |t: f64| (c.geometry.strut_length(t + 1e-7) - c.geometry.strut_length(t - 1e-7)) / 2e-7;
        let mid = 0.5 * (c.stops.bump_angle + c.stops.rebound_angle);
        let walk = |dir: f64| {
            let (step, s0) = (1e-4 * dir, slope(mid).signum());
            let mut t = mid;
            while (t + step).abs() < FRAC_PI_2 && slope(t + step).signum() == s0 {
                t += step;
            }
            if (t + step).abs() >= FRAC_PI_2 {
                dir * FRAC_PI_2
            } else {
                t + 0.5 * step
            }
        };
        let (lo, hi) = travel_limits(&c.geometry, &c.stops);
        let (lo_bf, hi_bf) = (walk(-1.0), walk(1.0));
        assert!((lo - lo_bf).abs() < 1e-4 && (hi - hi_bf).abs() < 1e-4, "{name}: ({lo}, {hi}) vs brute force ({lo_bf}, {hi_bf})");
        assert!(lo < c.stops.bump_angle && hi > c.stops.rebound_angle, "{name}: the stops lie inside the domain");
        assert_eq!(static_angle(&c.geometry, &c.gas, &c.stops, &c.inertia, c.g), Ok(c.statics.arm_angle), "{name}");
    }
}

/// `road.rmsElevation` (docs/model.md §12): the generated profile's harmonics with wavelengths up to
/// 60 ft have the RMS set. Measured from the profile itself: its samples over two periods of
/// the harmonic comb (L = 2/Δn, over which the harmonics are orthogonal) projected on each
/// of docs/model.md §12's frequencies n_i, which gives each harmonic's amplitude independently of how
/// the road computes it.
#[test]
fn the_rms_elevation_is_the_profiles() {
    use tracked_station::physics::random_road::RandomRoad;
    let dn: f64 = (5.0 - 0.05) / 500.0;
    let length = 2.0 / dn;
    let ds: f64 = 0.01;
    let n_samples = (length / ds).round() as usize;
    for (rms, seed) in [(0.0254, 1), (0.0762, 7), (0.1016, -3)] {
        let p = Params { road_profile: 3, road_rms_elevation: rms, road_seed: seed, road_iso_class: 1, ..Params::default() };
        let road = RandomRoad::for_params(&p);
        // past the 1 m fade-in
        let z: Vec<f64> = (0..n_samples).map(|k| road.at(5.0 + k as f64 * ds).0).collect();
        let mut short = 0.0;
        let mut all = 0.0;
        for i in 0..500 {
            let n = 0.05 + (i as f64 + 0.5) * dn;
            let w = 2.0 * std::f64::consts::PI * n;
            let (mut c, mut s) = (0.0, 0.0);
            for (k, zk) in z.iter().enumerate() {
                let x = 5.0 + k as f64 * ds;
                c += zk * (w * x).cos();
                s += zk * (w * x).sin();
            }
            let amplitude2 = (2.0 * c / n_samples as f64).powi(2) + (2.0 * s / n_samples as f64).powi(2);
            all += amplitude2 / 2.0;
            if n >= 1.0 / 18.288 {
                short += amplitude2 / 2.0;
            }
        }
        let measured = short.sqrt();
        assert!((measured - rms).abs() < 5e-3 * rms, "rmsElevation {rms}: the profile's 60-ft RMS is {measured}");
        // docs/model.md §12's band starts at 0.05 cycles/m: its first harmonic, n_0 = 0.05495, has an
        // 18.20 m wavelength, inside 60 ft, so the whole profile counts
        assert!((all.sqrt() - measured).abs() < 1e-12 * rms, "{} {measured}", all.sqrt());
    }
    // 0 keeps the class: class 4's level
    let p = Params { road_profile: 3, ..Params::default() };
    assert_eq!(RandomRoad::for_params(&p), RandomRoad::new(4, 1));
}

/// The equivalent vertical model of docs/model.md §6, written out here: hull on the
/// equivalent spring and damper (bump damping while the wheel closes on the hull), wheel on
/// the unilateral track law, the spring's loads on the hull at the wheel's static x. Checked
/// at states off equilibrium in both damper directions, in contact (with track damping) and
/// lifted off, in freeHull and hullDriven, against `Config::evaluate`.
#[test]
fn the_equivalent_model_is_the_two_mass_model_written_out() {
    use tracked_station::physics::equations::{NS, Q, QD, Z, ZD};
    use tracked_station::physics::station::HullInput;
    for coupling in [1, 2] {
        let p = Params { model: 2, coupling, damping_bump: 0.75e5, damping_rebound: 3e5, track_damping: 4e3, road_profile: RoadProfile::Input as i32, ..Params::default() };
        let hull_in = HullInput { z: 0.01, v: -0.2, a: 1.7, ..Default::default() };
        let inputs = Inputs { hull: hull_in, ..Inputs::default() };
        let s = Station::new(&p, inputs, 0.0, None).unwrap();
        let c = &s.config;
        let (k, m_h, m_u, g) = (c.equivalent.stiffness, c.inertia.hull, c.inertia.unsprung, 9.80665);
        for (z, zd, q, qd) in [(0.01, -0.3, 0.03, 0.4), (-0.02, 0.5, -0.01, -0.2), (0.0, 0.0, 0.2, 0.1)] {
            let mut y = [0.0; NS];
            (y[Z], y[ZD], y[Q], y[QD]) = (z, zd, q, qd);
            let e = c.evaluate(0.0, &y, &inputs, None).unwrap();
            let (x, xd) = (q - z, qd - zd);
            // the equivalent damping (equiv.*) is derived from hsu.damping* at the static state
            let c_eq = if xd > 0.0 { c.equivalent.damping_bump } else { c.equivalent.damping_rebound };
            let spring = m_h * g + k * x + c_eq * xd;
            // the wheel rests on the road at its static height; δ = R + z_road − z_wheel
            let static_pen = c.statics.wheel_load / p.track_stiffness;
            let pen = static_pen - q;
            let law = p.track_stiffness * pen + p.track_damping * (0.0 - qd);
            let contact = if pen > 0.0 { law.max(0.0) } else { 0.0 };
            let zdd = if coupling == 2 { hull_in.a } else { (spring - m_h * g) / m_h };
            let qdd = (contact - m_u * g - spring) / m_u;
            let tol = |x: f64| 1e-9 * x.abs().max(1.0);
            assert!((e.zdd - zdd).abs() < tol(zdd), "coupling {coupling}: z̈ {} vs {zdd}", e.zdd);
            assert!((e.qdd - qdd).abs() < tol(qdd), "coupling {coupling}: z̈_u {} vs {qdd}", e.qdd);
            assert!((e.contact.force - contact).abs() < tol(contact), "{} vs {contact}", e.contact.force);
            assert!((e.hull_force - spring).abs() < tol(spring));
            let moment = -p.arm_length * c.statics.arm_angle.cos() * spring;
            assert!((e.hull_moment - moment).abs() < tol(moment), "{} vs {moment}", e.hull_moment);
            // power into the station: the road's (zero here: the road is still) and, when
            // the hull is driven, the hull's on the spring
            let power = if coupling == 2 { -spring * zd } else { 0.0 };
            assert!((e.external_power - power).abs() < tol(power), "{} vs {power}", e.external_power);
            let diss = c_eq * xd * xd + (contact - p.track_stiffness * pen.max(0.0)) * (-qd) * (pen > 0.0) as i32 as f64;
            assert!((e.dissipation - diss).abs() < tol(diss), "{} vs {diss}", e.dissipation);
            // mechanical energy: ½·m·v² terms, gravity, the equivalent spring from its
            // static stretch m_h·g/k, the track spring
            let hull = if coupling == 2 { 0.0 } else { m_h };
            let stretch = x + m_h * g / k;
            let energy = 0.5 * hull * zd * zd + 0.5 * m_u * qd * qd + g * (hull * z + m_u * q) + 0.5 * k * stretch * stretch + 0.5 * p.track_stiffness * pen.max(0.0).powi(2);
            let got = c.mechanical_energy(&y, &e);
            assert!((got - energy).abs() < 1e-9 * energy.abs(), "coupling {coupling}: energy {got} vs {energy}");
        }
    }
}

/// In both models and both couplings the mechanical energy at the static state is the
/// stated zero of every potential but the springs' stored energy, and finite: the audit
/// differences it, so only this pins its value.
#[test]
fn the_mechanical_energy_at_rest_is_finite_and_the_springs_only() {
    for model in [1, 2] {
        for coupling in [1, 2] {
            let p = Params { model, coupling, road_profile: RoadProfile::Input as i32, ..Params::default() };
            let s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
            let o = s.outputs();
            assert!(o.energy_mechanical.is_finite(), "model {model} coupling {coupling}: {}", o.energy_mechanical);
            assert_eq!(o.energy_dissipated, 0.0);
            assert_eq!(o.energy_external_work, 0.0);
        }
    }
}

/// wheel.z is the wheel centre's height change: on a road at rest without track damping the
/// track force is k_t·(δ_s + road.z − wheel.z) (the contact law, δ_s the static
/// penetration), for both models, at every output of a sine run.
#[test]
fn wheel_height_and_track_force_obey_the_contact_law() {
    for model in [1, 2] {
        let p = Params { model, track_damping: 0.0, road_profile: RoadProfile::Sine as i32, road_amplitude: 0.02, road_wavelength: 4.0, ..Params::default() };
        let s0 = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        let static_pen = s0.config.statics.wheel_load / p.track_stiffness;
        let mut checked = 0;
        run(&p, 3.0, 0.01, |s| {
            let o = s.outputs();
            let pen = static_pen + o.road_z - o.wheel_z;
            let want = if pen > 0.0 { p.track_stiffness * pen } else { 0.0 };
            assert!((o.track_force - want).abs() < 1e-6 * s0.config.statics.wheel_load, "model {model}: {} vs {want}", o.track_force);
            assert!((o.wheel_z - (o.hull_z + o.wheel_travel)).abs() < 1e-12, "model {model}: wheel.z is the hull's plus the travel");
            checked += 1;
        });
        assert!(checked > 300);
    }
}

/// Roots of a complex-coefficient polynomial (highest degree first) by Durand–Kerner: an
/// eigenvalue solver independent of nalgebra's Schur decomposition used by the model.
fn polynomial_roots(coeffs: &[f64]) -> Vec<nalgebra::Complex<f64>> {
    use nalgebra::Complex;
    let n = coeffs.len() - 1;
    let lead = coeffs[0];
    let eval = |x: Complex<f64>| coeffs.iter().fold(Complex::new(0.0, 0.0), |acc, &c| acc * x + c / lead);
    let mut roots: Vec<Complex<f64>> = (0..n).map(|k| Complex::from_polar(1.0 + k as f64 * 0.1, 0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64) * 10.0).collect();
    for _ in 0..2000 {
        for i in 0..n {
            let denom = (0..n).filter(|&j| j != i).fold(Complex::new(1.0, 0.0), |acc, j| acc * (roots[i] - roots[j]));
            let step = eval(roots[i]) / denom;
            roots[i] -= step;
        }
    }
    roots
}

/// det(λ²M + λC + K) of 2 × 2 matrices, as quartic coefficients (highest first).
fn quadratic_eigen_polynomial(m: [[f64; 2]; 2], c: [[f64; 2]; 2], k: [[f64; 2]; 2]) -> [f64; 5] {
    // each entry is the quadratic (m, c, k) in λ; det = a11·a22 − a12·a21
    let mul = |a: [f64; 3], b: [f64; 3]| [a[0] * b[0], a[0] * b[1] + a[1] * b[0], a[0] * b[2] + a[1] * b[1] + a[2] * b[0], a[1] * b[2] + a[2] * b[1], a[2] * b[2]];
    let e = |i: usize, j: usize| [m[i][j], c[i][j], k[i][j]];
    let (p, q) = (mul(e(0, 0), e(1, 1)), mul(e(0, 1), e(1, 0)));
    [p[0] - q[0], p[1] - q[1], p[2] - q[2], p[3] - q[3], p[4] - q[4]]
}

fn matrix(a: &nalgebra::Matrix2<f64>) -> [[f64; 2]; 2] {
    [[a[(0, 0)], a[(0, 1)]], [a[(1, 0)], a[(1, 1)]]]
}

/// The damped modes and the RK4 eigenvalues against the roots of det(λ²M + λC + K) found
/// by Durand–Kerner; the equivalent model's matrices are the ones docs/model.md states,
/// written here from the equivalent rates; hullDriven keeps the second coordinate alone
/// (a quadratic, solved in closed form); a stop adds its stiffness and damping to θ.
#[test]
fn linearised_eigenvalues_are_the_roots_of_the_characteristic_polynomial() {
    use tracked_station::physics::linear::{eigenvalues, rk4_stable_step};
    let close = |got: &mut Vec<nalgebra::Complex<f64>>, want: &mut Vec<nalgebra::Complex<f64>>, what: &str| {
        let key = |z: &nalgebra::Complex<f64>| (z.im * 1e6).round() as i64 * 1_000_000_000 + (z.re * 1e3).round() as i64;
        got.sort_by_key(key);
        want.sort_by_key(key);
        assert_eq!(got.len(), want.len(), "{what}");
        for (a, b) in got.iter().zip(want.iter()) {
            assert!((a - b).norm() < 1e-6 * b.norm().max(1.0), "{what}: {a} vs {b}");
        }
    };
    // trailing arm, freeHull: the damped modes and the eigenvalues (damper at the larger
    // coefficient), at rest and with a stop engaged
    let p = Params { damping_bump: 0.75e5, damping_rebound: 3e5, solver_method: 2, solver_fixed_step: 1e-5, ..Params::default() };
    let s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
    let c = &s.config;
    let lin = Linearised::at_static(c);
    let roots = polynomial_roots(&quadratic_eigen_polynomial(matrix(&lin.mass), matrix(&lin.damping), matrix(&lin.stiffness)));
    let mut want_modes: Vec<(f64, f64)> = roots.iter().filter(|l| l.im > 0.0).map(|l| (l.im / (2.0 * std::f64::consts::PI), -l.re / l.norm())).collect();
    want_modes.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    let got_modes = lin.damped_modes();
    assert_eq!(got_modes.len(), want_modes.len());
    for (a, b) in got_modes.iter().zip(&want_modes) {
        assert!((a.0 - b.0).abs() < 1e-7 * b.0 && (a.1 - b.1).abs() < 1e-7, "{a:?} vs {b:?}");
    }
    let ratio = c.geometry.pose(c.statics.arm_angle).ratio;
    for stops in [false, true] {
        let mut damping = matrix(&lin.damping);
        let mut stiffness = matrix(&lin.stiffness);
        damping[1][1] += (3e5 - 0.75e5) * ratio * ratio;
        if stops {
            damping[1][1] += p.stop_damping;
            stiffness[1][1] += p.stop_stiffness;
        }
        let mut want = polynomial_roots(&quadratic_eigen_polynomial(matrix(&lin.mass), damping, stiffness));
        close(&mut eigenvalues(c, stops), &mut want, &format!("trailing arm, stops {stops}"));
    }
    // equivalent vertical, freeHull: M = diag(M, m_u), K = [[k, −k], [−k, k + k_t]]
    let pe = Params { model: 2, ..p };
    let se = Station::new(&pe, Inputs::default(), 0.0, None).unwrap();
    let ce = &se.config;
    let (k, d) = (ce.equivalent.stiffness, ce.equivalent.damping_bump.max(ce.equivalent.damping_rebound));
    let (kt, dt) = (pe.track_stiffness, pe.track_damping);
    let mut want = polynomial_roots(&quadratic_eigen_polynomial([[ce.inertia.hull, 0.0], [0.0, ce.inertia.unsprung]], [[d, -d], [-d, d + dt]], [[k, -k], [-k, k + kt]]));
    close(&mut eigenvalues(ce, false), &mut want, "equivalent");
    // hullDriven: the arm alone, m·λ² + d·λ + k = 0
    let pd = Params { coupling: 2, ..p };
    let sd = Station::new(&pd, Inputs::default(), 0.0, None).unwrap();
    let ld = Linearised::at_static(&sd.config);
    let (m, dd, kk) = (ld.mass[(1, 1)], ld.damping[(1, 1)] + (3e5 - 0.75e5) * ratio * ratio, ld.stiffness[(1, 1)]);
    let disc = nalgebra::Complex::new(dd * dd - 4.0 * m * kk, 0.0).sqrt();
    let mut want = vec![(-dd + disc) / (2.0 * m), (-dd - disc) / (2.0 * m)];
    close(&mut eigenvalues(&sd.config, false), &mut want, "hullDriven");
    // RK4's limit on the negative real axis: |h·λ| = 2.7852935634, where
    // 1 + x + x²/2 + x³/6 + x⁴/24 = 1 (x < 0); none for λ = 0 or Re λ ≥ 0
    let h = rk4_stable_step(&[nalgebra::Complex::new(-1000.0, 0.0)]);
    assert!((h * 1000.0 - 2.785_293_563_4).abs() < 1e-6, "{h}");
    assert_eq!(rk4_stable_step(&[nalgebra::Complex::new(0.0, 0.0), nalgebra::Complex::new(1.0, 5.0)]), f64::INFINITY);
}

/// The fixed-step rules: a step above RK4's limit at rest is refused; one between the limit
/// at rest and the limit with a stop engaged is accepted with a warning naming the stop; one
/// below both draws no such warning (limits from `linear::rk4_stable_step`, checked against
/// the characteristic polynomial above); one below the time resolution is refused.
#[test]
fn fixed_steps_against_the_rk4_limits() {
    use tracked_station::physics::equations::Config;
    let base = Params { solver_method: 2, solver_fixed_step: 1e-5, ..Params::default() };
    let limits = Config::new(&base).unwrap().rk4_limits.unwrap();
    assert!(limits.stops < limits.resting);
    let with = |h: f64| Config::new(&Params { solver_fixed_step: h, ..base });
    let between = with(0.5 * (limits.stops + limits.resting)).unwrap();
    assert!(between.warnings().iter().any(|w| w.contains("not with a stop engaged")), "{:?}", between.warnings());
    let below = with(0.99 * limits.stops).unwrap();
    assert!(!below.warnings().iter().any(|w| w.contains("stop engaged")), "{:?}", below.warnings());
    let refused = with(1.01 * limits.resting).unwrap_err();
    assert_eq!(refused.names(), vec!["solver.fixedStep"]);
    let tiny = with(0.5 * tracked_station::physics::params::MIN_FIXED_STEP).unwrap_err();
    assert_eq!(tiny.names(), vec!["solver.fixedStep"]);
}

/// The travel rule of docs/model.md §2 names the limit a rebound stop passes: 90° when the
/// arm would reach the vertical first, else the strut's dead centre, at the angle where
/// dl/dθ = 0 (found here by bisection on central differences of l(θ)).
#[test]
fn a_rebound_stop_beyond_the_travel_names_its_limit() {
    use tracked_station::physics::equations::Config;
    // the range allows 90° itself; the travel rule needs the stop below it
    let beyond_vertical = Params { rebound_stop_angle: std::f64::consts::FRAC_PI_2, ..Params::default() };
    let e = Config::new(&beyond_vertical).unwrap_err();
    assert_eq!(e.names(), vec!["arm.reboundStopAngle"]);
    let text = e.to_string();
    // the default geometry's next dead centre lies beyond 90°, or the rule names it
    let s = Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap();
    let g = &s.config.geometry;
    let ratio = |th: f64| (g.pose(th + 1e-6).length - g.pose(th - 1e-6).length) / 2e-6;
    let bump = Params::default().bump_stop_angle;
    let mut dead = None;
    let mut th = bump;
    while th < 3.0 {
        if ratio(th) > 0.0 && ratio(th + 1e-3) <= 0.0 {
            let (mut a, mut b) = (th, th + 1e-3);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if ratio(m) > 0.0 {
                    a = m
                } else {
                    b = m
                }
            }
            dead = Some(a);
            break;
        }
        th += 1e-3;
    }
    let dead = dead.expect("a dead centre above the bump stop");
    if dead > std::f64::consts::FRAC_PI_2 {
        assert!(text.contains("90° (the arm trails its pivot)") && text.contains("at 90.00°"), "{text}");
    } else {
        assert!(text.contains("dead centre") && text.contains(&format!("at {:.2}°", dead.to_degrees())), "{text}");
    }
    // a crank angle that brings the dead centre inside 90°: the rule names the dead centre
    let mut found = false;
    for crank_deg in (-180..180).step_by(5) {
        let p = Params { crank_angle: (crank_deg as f64).to_radians(), ..Params::default() };
        let Ok(st) = Station::new(&p, Inputs::default(), 0.0, None) else { continue };
        let g = &st.config.geometry;
        let ratio = |th: f64| (g.pose(th + 1e-6).length - g.pose(th - 1e-6).length) / 2e-6;
        // first sign change of dl/dθ above the bump stop, below 90°
        let mut th = p.bump_stop_angle;
        while th < std::f64::consts::FRAC_PI_2 && ratio(th) > 0.0 {
            th += 1e-4;
        }
        if th >= std::f64::consts::FRAC_PI_2 - 0.02 || th <= p.rebound_stop_angle {
            continue;
        }
        let q = Params { rebound_stop_angle: 0.5 * (th + std::f64::consts::FRAC_PI_2), ..p };
        let e = Config::new(&q).unwrap_err().to_string();
        assert!(e.contains("the strut's dead centre") && e.contains(&format!("at {:.1}", th.to_degrees())), "crank {crank_deg}°: {e}");
        found = true;
        break;
    }
    assert!(found, "no crank angle put a dead centre inside the travel");
}

/// `ulp` is the spacing of doubles (closed forms: 2⁻⁵² at 1, 2⁻³³ at 10⁶, the smallest
/// subnormal at 0), which the refusal of a step that does not move time prints.
#[test]
fn ulp_is_the_spacing_of_doubles() {
    use tracked_station::physics::params::ulp;
    assert_eq!(ulp(1.0), 2f64.powi(-52));
    assert_eq!(ulp(-1.0), 2f64.powi(-52));
    assert_eq!(ulp(1e6), 2f64.powi(-33));
    assert_eq!(ulp(0.0), f64::from_bits(1));
}

/// The half-round obstacle's radius is road.bumpHeight: accepted when positive, refused
/// by name at 0, and not checked for the other profiles.
#[test]
fn a_half_round_needs_a_positive_radius() {
    use tracked_station::physics::equations::Config;
    let half = Params { road_profile: RoadProfile::HalfRound as i32, road_bump_height: 0.05, ..Params::default() };
    assert!(Config::new(&half).is_ok());
    let flat = Params { road_bump_height: 0.0, ..half };
    assert_eq!(Config::new(&flat).unwrap_err().names(), vec!["road.bumpHeight"]);
    assert!(Config::new(&Params { road_profile: RoadProfile::Sine as i32, ..flat }).is_ok());
}

/// The error is proportional to the tolerance (relative and absolute, the absolute one
/// scaled by each state's nominal magnitude): each 100× tighter tolerance divides the error
/// in hull.z and arm.angle against a 1e-11 run by more than 20 (an error-controlled
/// integrator of order 5 gives about 100×; measured 126× and 106×), on the default bump.
#[test]
fn the_error_follows_the_tolerance() {
    let record = |tol: f64| {
        let p = Params { solver_rel_tol: tol, ..Params::default() };
        let mut out = vec![];
        run(&p, 2.0, 1e-3, |s| {
            let o = s.outputs();
            out.push((o.hull_z, o.arm_angle));
        });
        out
    };
    let reference = record(1e-11);
    let errors: Vec<f64> = [1e-4, 1e-6, 1e-8]
        .iter()
        .map(|&tol| record(tol).iter().zip(&reference).map(|(a, b)| ((a.0 - b.0).abs() / 0.05).max((a.1 - b.1).abs() / 0.5)).fold(0.0, Worst::worst))
        .collect();
    assert!(reference.iter().all(|r| r.0.is_finite() && r.1.is_finite()));
    assert!(errors[0] > 20.0 * errors[1] && errors[1] > 20.0 * errors[2], "{errors:?}");
    assert!(errors[2] > 0.0 && errors[0] < 1e-2, "{errors:?}");
}

/// The undamped modes: each shape v solves (K − ω²·M)·v = 0 at its frequency and has unit
/// length; and a station resting on its rebound stop has the stop in its RK4 eigenvalues
/// even when no stop is asked for (`stops = false`), as the doc of `linear::eigenvalues`
/// states.
#[test]
fn mode_shapes_solve_the_eigenproblem_and_a_resting_stop_counts() {
    use tracked_station::physics::linear::eigenvalues;
    let s = Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap();
    let lin = Linearised::at_static(&s.config);
    for (f, v) in lin.undamped_modes() {
        let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
        let r = (lin.stiffness - lin.mass * w2) * nalgebra::Vector2::new(v[0], v[1]);
        let scale = lin.stiffness.norm();
        assert!(r.norm() < 1e-9 * scale, "{f} Hz: residual {}", r.norm());
        assert!((v[0].hypot(v[1]) - 1.0).abs() < 1e-12, "{v:?}");
    }
    let resting = Params { charge_pressure: 260e5, rebound_stop_angle: 25f64.to_radians(), solver_method: 2, solver_fixed_step: 1e-6, ..Params::default() };
    let c = Station::new(&resting, Inputs::default(), 0.0, None).unwrap().config;
    assert!(c.statics.arm_angle >= c.stops.rebound_angle, "the case rests on its rebound stop");
    let fastest = |e: Vec<nalgebra::Complex<f64>>| e.iter().map(|l| l.norm()).fold(0.0, Worst::worst);
    assert_eq!(fastest(eigenvalues(&c, false)), fastest(eigenvalues(&c, true)));
}

/// Outputs not asked for read NaN, never a plausible number (`Config::outputs_at`): with
/// no force evaluation requested, every force, strut, stop, road and hull-load output, the
/// hull acceleration and the mechanical energy are NaN; the states are read as they are.
#[test]
fn outputs_not_asked_for_are_nan() {
    use tracked_station::physics::station::Needs;
    let s = Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap();
    let o = s.outputs_for(Needs::NONE);
    let nan = [
        ("hull.a", o.hull_a),
        ("hsu.length", o.hsu_length),
        ("hsu.velocity", o.hsu_velocity),
        ("hsu.gasPressure", o.hsu_gas_pressure),
        ("hsu.gasVolume", o.hsu_gas_volume),
        ("hsu.force", o.hsu_force),
        ("track.force", o.track_force),
        ("stop.torque", o.stop_torque),
        ("road.z", o.road_z),
        ("road.dz", o.road_dz),
        ("hull.force", o.hull_force),
        ("hull.forceX", o.hull_force_x),
        ("hull.moment", o.hull_moment),
    ];
    for (name, v) in nan {
        assert!(v.is_nan(), "{name} = {v} without a force evaluation");
    }
    assert_eq!(o.hull_z, 0.0);
    assert_eq!(o.arm_angle, s.config.statics.arm_angle);
    let all = s.outputs_for(Needs::ALL);
    assert!(all.hsu_gas_pressure.is_finite() && all.track_force > 0.0);
}

/// An importer's road signal set at each communication point, its height `road.zIn` held
/// over the step (no input derivative) and its rate `road.dzIn` in the contact's damping:
/// the ground's power is then the damper's part of the contact force times `road.dzIn` only
/// (the spring's road end stands still), and the energy balance
/// `E_mech + E_diss − W_ext` moves only by the jumps of the height at the communication
/// points. Checked with that sum computed from the outputs here, for both solvers; and RK4
/// at 0.1 ms, whose energy audit judges the same sum, runs to the end (counting the spring's
/// work from the rate would stop it with a false "diverging" after 5 ms).
#[test]
fn a_held_road_height_with_its_rate_keeps_the_energy_balance() {
    for (method, fixed) in [(1, 1e-4), (2, 1e-4)] {
        let p = Params { road_profile: 0, solver_method: method, solver_fixed_step: fixed, ..Params::default() };
        let mut s = Station::new(&p, Inputs::default(), 0.0, Some(1e-9)).unwrap();
        let (a, w) = (0.02, 2.0 * std::f64::consts::PI * 2.0);
        let balance = |s: &Station| {
            let o = s.outputs();
            o.energy_mechanical + o.energy_dissipated - o.energy_external_work
        };
        let mut jumps = 0.0;
        let mut worst: f64 = 0.0;
        let start = balance(&s);
        let dt = 1e-3;
        for k in 0..1000 {
            let t = k as f64 * dt;
            let before = balance(&s);
            let mut inputs = s.inputs;
            inputs.road.z = a * (w * t).sin();
            inputs.road.dz = a * w * (w * t).cos();
            s.set_inputs(inputs);
            jumps += balance(&s) - before;
            s.advance(t + dt).unwrap_or_else(|e| panic!("method {method}: {}", e.message));
            worst = worst.worst((balance(&s) - start - jumps).abs());
        }
        // the scale: the static contact energy M·g·δ_s is about 2 J
        assert!(worst < 1e-6, "method {method}: the balance drifts by {worst} J");
    }
}
