//! Fuzzing of the hull's C ABI through the test kit's harness (`fmi_testkit::fuzz::calls`):
//! a deterministic run from seeds, and the replay of the committed libFuzzer corpus
//! (`hull/fuzz/corpus/calls`, minimised from the coverage-guided runs, docs/reliability.md).
//!
//! `FUZZ_SEED` (default 20261213) and `FUZZ_ITERATIONS` (default 3000) fix the seeded run;
//! `FUZZ_FILE=path` replays one input (a crash artifact).

#[path = "fuzzing/hull.rs"]
mod hull;

use fmi_testkit::fmi2_api;
use fmi_testkit::fuzz::{calls, Rng, Tally};
use std::path::Path;

fn run(rng: &mut Rng, tally: &mut Tally) {
    calls(&fmi2_api!(tracked_hull_fmu), &hull::fixture(), &hull::space(), rng, tally);
}

/// Random call sequences. Besides "no finding", the run must have stepped, failed and been
/// refused (the bounds are a quarter of what the default run produces).
#[test]
fn random_call_sequences() {
    let seed = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20261213u64);
    let iterations = std::env::var("FUZZ_ITERATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(3000u64);
    let mut tally = Tally::default();
    let mut failing = None;
    for i in 0..iterations {
        let before = tally.findings.len();
        run(&mut Rng::Seeded(seed + i), &mut tally);
        if tally.findings.len() > before && failing.is_none() {
            failing = Some(seed + i);
        }
    }
    println!("fuzz hull: {tally:?}");
    if let Some(seed) = failing {
        panic!(
            "{:#?}\nreproduce the first: FUZZ_SEED={seed} FUZZ_ITERATIONS=1 cargo test --release -p tracked_hull_fmu --test fuzz random_call_sequences",
            &tally.findings[..tally.findings.len().min(10)]
        );
    }
    if iterations >= 3000 {
        assert!(tally.steps_ok > iterations, "only {} successful steps", tally.steps_ok);
        assert!(tally.discards >= 10, "only {} discards", tally.discards);
        assert!(tally.errors > iterations / 4, "only {} errors", tally.errors);
    }
}

#[test]
fn corpus_replays_without_findings() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus/calls");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).map(|e| e.expect("entry").path()).collect();
    files.sort();
    let every = std::env::var("FUZZ_CORPUS_EVERY").ok().and_then(|s| s.parse().ok()).unwrap_or(1usize).max(1);
    let mut tally = Tally::default();
    for path in files.iter().step_by(every) {
        let before = tally.findings.len();
        run(&mut Rng::Bytes(&std::fs::read(path).expect("readable")), &mut tally);
        assert_eq!(tally.findings.len(), before, "{}: {:#?}", path.display(), &tally.findings[before..]);
    }
    println!("corpus hull calls: {} inputs, {tally:?}", files.len());
    assert!(files.len() >= 20, "the corpus holds only {} inputs", files.len());
}

#[test]
fn one_input_from_the_environment() {
    let Ok(file) = std::env::var("FUZZ_FILE") else { return };
    let mut tally = Tally::default();
    run(&mut Rng::Bytes(&std::fs::read(&file).expect("readable")), &mut tally);
    assert!(tally.findings.is_empty(), "{file}: {:#?}", tally.findings);
}

/// An importer that sets only some of the stations' loads between steps: a load not set goes
/// on along its own line (docs/vehicle.md). Loads linear in time lie on their lines, so an
/// importer that sets a random subset of them (each at least every other step, every one at
/// the first two points, when there is no line yet) gets, at both coupling orders, the motion
/// of a hull that is given every load at every step (the reference: the exact loads), to
/// rounding.
#[test]
fn random_subsets_of_the_loads_mean_only_themselves() {
    use fmi_testkit::{Fmu, Importer};
    let seed = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20261213u64);
    let iterations = std::env::var("FUZZ_ITERATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(3000u64) / 10;
    let api = fmi2_api!(tracked_hull_fmu);
    let fx = hull::fixture();
    let names: Vec<String> = (1..=4).flat_map(|k| ["force0", "forceX0", "moment0", "forceSlope"].map(move |n| format!("station{k}.{n}"))).collect();
    let vrs: Vec<u32> = names.iter().map(|n| hull::vr(n)).collect();
    let outputs = ["hull.z", "hull.v", "hull.pitch", "hull.pitchRate", "hull.a", "hull.pitchAcc", "driver.a", "energy.stationWork"].map(hull::vr);
    let (mut worst, mut steps) = (0.0f64, 0u64);
    for i in 0..iterations {
        let mut rng = Rng::Seeded(seed + i);
        let order = 1 + rng.below(2) as i32;
        let h = rng.pick(&[1e-3, 5e-3, 1e-2, 2e-2]);
        // load j at t: a_j + b_j·t, sized as the default stations' loads and their changes
        let scale = [3.6e4, 500.0, 500.0, -60.0];
        let lines: Vec<(f64, f64)> = (0..vrs.len()).map(|j| (scale[j % 4] * (0.5 + rng.unit()), scale[j % 4] * 40.0 * (2.0 * rng.unit() - 1.0))).collect();
        let at = |j: usize, t: f64| lines[j].0 + lines[j].1 * t;
        let (full, some) = (Fmu::new(&api, &fx), Fmu::new(&api, &fx));
        for f in [&full, &some] {
            f.setup(0.0);
            for (vr, n) in [(hull::vr("stationCount"), 4), (hull::vr("coupling.order"), order)] {
                assert_eq!(unsafe { (api.set_integer)(f.c, &vr, 1, &n) }, 0);
            }
            unsafe {
                assert_eq!((api.enter_initialization_mode)(f.c), 0, "{}", f.last());
                assert_eq!((api.exit_initialization_mode)(f.c), 0, "{}", f.last());
            }
        }
        let mut unset_last = vec![false; vrs.len()];
        for k in 0..(5 + rng.below(30)) {
            let t = k as f64 * h;
            for (j, &vr) in vrs.iter().enumerate() {
                assert_eq!(full.set(vr, at(j, t)), 0);
                let skip = k >= 2 && !unset_last[j] && rng.below(2) == 0;
                if !skip {
                    assert_eq!(some.set(vr, at(j, t)), 0);
                }
                unset_last[j] = skip;
            }
            assert_eq!(full.step(t, h), 0, "{}", full.last());
            assert_eq!(some.step(t, h), 0, "{}", some.last());
            steps += 1;
            let ((_, a), (_, b)) = (full.get(&outputs), some.get(&outputs));
            for (n, (x, y)) in a.iter().zip(&b).enumerate() {
                let e = (x - y).abs() / (1e-3 + x.abs());
                assert!(e < 1e-9, "seed {}: order {order}, h {h}, step {k}: output {} is {x:e} with every load set, {y:e} with a subset", seed + i, outputs[n]);
                worst = worst.max(e);
            }
        }
    }
    println!("hull load subsets: {iterations} runs, {steps} steps, largest relative difference {worst:e}");
    assert!(steps > 5 * iterations);
}
