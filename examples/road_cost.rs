//! Cost of one random-road evaluation: the direct 500-harmonic sum against the table.
//!
//!     cargo run --release --example road_cost
//!
//! Both are timed in the same run, alternating, over the same random distances; medians of
//! 31 repetitions of 20 000 evaluations each are reported with their ratio.

use std::hint::black_box;
use std::time::Instant;
use tracked_station::physics::random_road::{splitmix64, RandomRoad};

fn main() {
    let t_build = Instant::now();
    let road = RandomRoad::new(4, 1);
    let build = t_build.elapsed().as_secs_f64();
    let span = 1000.0;
    let mut state = 99u64;
    let points: Vec<f64> = (0..20_000).map(|_| 1.0 + (span - 1.0) * (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64).collect();
    let (mut exact, mut table) = (vec![], vec![]);
    for _ in 0..31 {
        let t0 = Instant::now();
        for &s in &points {
            black_box(road.exact(black_box(s)));
        }
        exact.push(t0.elapsed().as_secs_f64() / points.len() as f64);
        let t0 = Instant::now();
        for &s in &points {
            black_box(road.at(black_box(s)));
        }
        table.push(t0.elapsed().as_secs_f64() / points.len() as f64);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        v[v.len() / 2]
    };
    let (e, t) = (median(&mut exact), median(&mut table));
    println!("direct sum: {:.1} ns per evaluation (median of 31)", e * 1e9);
    println!("table:      {:.1} ns per evaluation (median of 31)", t * 1e9);
    println!("ratio:      {:.0}x", e / t);
    println!("table build: {:.1} ms once per road (4096 nodes of one period)", build * 1e3);
    // accuracy, class H (the roughest), 10⁵ points over 200 km
    let h = RandomRoad::new(8, 3);
    let mut worst: f64 = 0.0;
    for _ in 0..100_000 {
        let x = 2e5 * (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
        worst = worst.max((h.at(x).0 - h.exact(x).0).abs());
    }
    println!("table error, class H, 10^5 points: {:.3} µm at most", worst * 1e6);
}
