//! Internal steps that long communication steps take on rough roads, against the work
//! budget of one fmi2DoStep (`STEP_BUDGET`): 100 s of road in one call per case, steps per
//! simulated second and the time they took.
//!     cargo run --release --example step_budget
use tracked_station::physics::station::{Inputs, Station, STEP_BUDGET};
use tracked_station::physics::Params;

fn main() {
    let cases = [
        ("class D, 10 m/s, rtol 1e-6", 4, 10.0, 1e-6),
        ("class H, 20 m/s, rtol 1e-6", 8, 20.0, 1e-6),
        ("class H, 20 m/s, rtol 1e-12", 8, 20.0, 1e-12),
        ("class D, 10 m/s, rtol 1e-12", 4, 10.0, 1e-12),
    ];
    println!("budget: {STEP_BUDGET} internal steps per fmi2DoStep");
    for (what, class, speed, tol) in cases {
        let p = Params { road_profile: 3, road_iso_class: class, road_speed: speed, ..Params::default() };
        let mut s = Station::new(&p, Inputs::default(), 0.0, Some(tol)).unwrap();
        let t0 = std::time::Instant::now();
        let r = s.advance(100.0);
        let el = t0.elapsed().as_secs_f64();
        let (st, _) = s.work();
        let steps = (st.accepted + st.rejected) as f64;
        println!(
            "{what}: {:?}; {:.0} steps per simulated second, {:.2e} per 1000 s; {:.2} s of CPU per 10⁶ steps",
            r.err().map(|e| e.message),
            steps / s.time(),
            steps / s.time() * 1000.0,
            el / steps * 1e6
        );
    }
}
