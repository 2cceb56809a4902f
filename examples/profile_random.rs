//! 10 s of a class D road at 10 m/s with 1 ms communication steps, for profilers:
//!     valgrind --tool=callgrind target/release/examples/profile_random
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::Params;

fn main() {
    let random = std::env::args().nth(1).is_none_or(|a| a != "bump");
    let p = if random { Params { road_profile: 3, road_iso_class: 4, road_speed: 10.0, ..Params::default() } } else { Params::default() };
    let mut s = Station::new(&p, Inputs::default(), 0.0, Some(1e-6)).unwrap();
    for k in 1..=10_000 {
        s.advance(k as f64 * 1e-3).unwrap();
    }
    let (stats, _) = s.work();
    println!("{:?} hull.z {}", stats, s.outputs().hull_z);
}
