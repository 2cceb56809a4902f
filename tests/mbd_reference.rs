//! The model against the MuJoCo multibody references, in Rust (the same data and bounds as
//! tests/test_mbd.py, through `Station` instead of the FMU): an independent reference for
//! the physics modules, so that a wrong mass property, force law or damping direction fails
//! a Rust test too. The references come from mbd/station_mbd.py, which shares no code with
//! the project; tests/test_mbd.py states the bounds and their reasons.

use tracked_station::fmi::variables::{Kind, VARIABLES};
use tracked_station::physics::{Inputs, Params, Station};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/mbd");

/// (NRMSE, peak) bounds as fractions of the reference's range, by case (test_mbd.py).
fn bounds(case: &str, signal: &str) -> (f64, f64) {
    match case {
        "bump12_stop_liftoff" if signal == "hull.a" => (5e-4, 2e-2),
        "bump12_stop_liftoff" => (1e-4, 2e-3),
        "drop" => (4e-5, 4e-4),
        c if c.contains("asymmetric_damping") => (6e-5, 2e-3),
        _ => (3e-6, 1e-5),
    }
}

fn params_of(parameters: &serde_json::Map<String, serde_json::Value>) -> Params {
    let mut p = Params::default();
    for (name, value) in parameters {
        let v = VARIABLES.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"));
        let x = value.as_f64().expect("a number");
        match v.kind {
            Kind::RealParameter { set, .. } => set(&mut p, x),
            Kind::IntegerParameter { set, .. } | Kind::EnumParameter { set, .. } => set(&mut p, x as i32),
            Kind::BooleanParameter { set, .. } => set(&mut p, x != 0.0),
            _ => panic!("{name} is not a parameter"),
        }
    }
    p
}

#[test]
fn every_reference_case_agrees_in_every_signal() {
    let meta: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(format!("{DIR}/metadata.json")).unwrap()).unwrap();
    let columns: Vec<&str> = meta["columns"].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
    let cases = meta["cases"].as_object().unwrap();
    assert!(cases.len() >= 15, "{} cases", cases.len());
    let mut compared = 0;
    for (case, spec) in cases {
        let p = params_of(spec["parameters"].as_object().unwrap());
        let text = std::fs::read_to_string(format!("{DIR}/{case}.csv")).unwrap();
        let rows: Vec<Vec<f64>> = text.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
        let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        let mut ours: Vec<[f64; 6]> = vec![];
        for (k, row) in rows.iter().enumerate() {
            if k > 0 {
                s.advance(row[0]).unwrap();
            }
            let o = s.outputs();
            ours.push([o.hull_z, o.hull_a, o.arm_angle, o.wheel_travel, o.track_force, o.hsu_gas_pressure]);
        }
        for (j, signal) in columns[1..].iter().enumerate() {
            let reference: Vec<f64> = rows.iter().map(|r| r[j + 1]).collect();
            if reference.iter().all(|x| x.is_nan()) || (p.model == 2 && *signal == "arm.angle") {
                continue; // the equivalent model has no arm and no gas
            }
            let (lo, hi) = reference.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
            let span = hi - lo;
            assert!(span > 0.0, "{case} {signal}: constant reference");
            let errors: Vec<f64> = ours.iter().zip(&reference).map(|(o, r)| o[j] - r).collect();
            let nrmse = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt() / span;
            let peak = errors.iter().fold(0.0f64, |a, e| a.max(e.abs())) / span;
            let (b_rms, b_peak) = bounds(case, signal);
            assert!(nrmse <= b_rms && peak <= b_peak, "{case} {signal}: NRMSE {nrmse:.2e} (bound {b_rms:e}), peak {peak:.2e} (bound {b_peak:e})");
            compared += 1;
        }
    }
    assert!(compared >= 80, "{compared} signals compared");
}
