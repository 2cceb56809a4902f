//! Integrator work for 4 s of the default bump at 1 ms communication steps, per tolerance:
//!     cargo run --release --example step_stats
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::Params;

fn main() {
    for tol in [1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 1e-10] {
        let t_new = std::time::Instant::now();
        let mut s = Station::new(&Params::default(), Inputs::default(), 0.0, Some(tol)).unwrap();
        let setup = t_new.elapsed();
        let t0 = std::time::Instant::now();
        for k in 1..=4000 {
            s.advance(k as f64 * 1e-3).unwrap();
            std::hint::black_box(s.component(tracked_station::physics::station::Z));
        }
        let el = t0.elapsed();
        let (stats, _) = s.work();
        println!("tol {tol:e}: {stats:?}  stepping {:.3} ms, Station::new {:.1} µs", el.as_secs_f64() * 1e3, setup.as_secs_f64() * 1e6);
    }
}
