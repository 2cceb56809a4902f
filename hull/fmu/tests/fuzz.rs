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

/// An importer that sets only some of the stations' loads between steps gets, with
/// coupling.order = 1 (loads held), what it gets by setting every other load to the value
/// it reads back, bit for bit (`fmi_testkit::fuzz::input_subsets`). With order 2 a load set
/// restarts its line by design (docs/model.md §9.3); `abi.rs` checks that a load not set
/// goes on along its own line against the closed form.
#[test]
fn random_subsets_of_the_loads_mean_only_themselves() {
    use fmi_testkit::fuzz::{input_subsets, Carried, Input, Subsets};
    let seed = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20261213u64);
    let iterations = std::env::var("FUZZ_ITERATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(3000u64) / 10;
    let fx = hull::fixture();
    let inputs: Vec<Input> = (1..=4)
        .flat_map(|k| [("force0", 3.6e4), ("forceX0", 500.0), ("moment0", 500.0), ("forceSlope", 300.0)].map(move |(n, typical)| (k, n, typical)))
        .map(|(k, n, typical)| Input { vr: hull::vr(&format!("station{k}.{n}")), typical, carried: Carried::ReadBack })
        .collect();
    let outputs = ["hull.z", "hull.v", "hull.a", "hull.pitch", "hull.pitchAcc", "driver.a", "station2.aOut", "energy.stationWork"].map(hull::vr);
    let integers = [(hull::vr("stationCount"), 4), (hull::vr("coupling.order"), 1)];
    let run = Subsets { reals: &[], integers: &integers, inputs: &inputs, outputs: &outputs };
    let mut tally = Tally::default();
    let mut failing = None;
    for i in 0..iterations {
        let before = tally.findings.len();
        input_subsets(&fmi2_api!(tracked_hull_fmu), &fx, &run, &mut Rng::Seeded(seed + i), &mut tally);
        if tally.findings.len() > before && failing.is_none() {
            failing = Some(seed + i);
        }
    }
    println!("fuzz hull load subsets: {tally:?}");
    if let Some(seed) = failing {
        panic!(
            "{:#?}\nreproduce the first: FUZZ_SEED={seed} FUZZ_ITERATIONS=10 cargo test --release -p tracked_hull_fmu --test fuzz random_subsets_of_the_loads",
            &tally.findings[..tally.findings.len().min(10)]
        );
    }
    assert!(tally.steps_ok > 5 * iterations, "only {} successful steps", tally.steps_ok);
}
