//! Deterministic fuzzing of the C ABI (random call sequences, and random bytes as
//! serialized FMU states) through the shared harness `tests/fuzzing/harness.rs`.
//!
//! Execution i uses the seed `FUZZ_SEED + i`, so a run is fixed by `FUZZ_SEED` (default
//! 20261213) and `FUZZ_ITERATIONS` (default 3000), and a finding names the one command that
//! replays its execution alone.

mod common;
#[path = "fuzzing/harness.rs"]
mod harness;
#[path = "fuzzing/inputs.rs"]
mod inputs;
#[path = "fuzzing/surfaces.rs"]
mod surfaces;

use harness::{Rng, Tally};

fn settings() -> (u64, u64) {
    let seed = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20261213);
    let iterations = std::env::var("FUZZ_ITERATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(3000);
    (seed, iterations)
}

fn report(what: &str, test: &str, tally: &Tally, failing: &[u64]) {
    println!(
        "fuzz {what}: {} executions, {} calls, {} successful steps, {} discarded steps, {} errors, {} findings",
        tally.executions,
        tally.calls,
        tally.steps_ok,
        tally.discards,
        tally.errors,
        tally.findings.len()
    );
    if let Some(seed) = failing.first() {
        panic!(
            "{} findings, first: {:#?}\nreproduce the first failing execution: FUZZ_SEED={seed} FUZZ_ITERATIONS=1 cargo test --release --test fuzz {test}",
            tally.findings.len(),
            &tally.findings[..tally.findings.len().min(10)]
        );
    }
}

/// Random FMI call sequences. Besides "no finding", the run must have exercised stepping
/// and failure: with the default seed and count, thousands of successful steps and dozens
/// of fmi2Discard (the counts scale with FUZZ_ITERATIONS; the bounds are a quarter of what
/// the default run produces).
#[test]
fn random_call_sequences() {
    let (seed, iterations) = settings();
    let mut tally = Tally::default();
    let mut failing = vec![];
    for i in 0..iterations {
        let before = tally.findings.len();
        harness::execution(&mut Rng::Seeded(seed + i), &mut tally);
        if tally.findings.len() > before {
            failing.push(seed + i);
        }
    }
    report("calls", "random_call_sequences", &tally, &failing);
    assert_eq!(tally.executions, iterations);
    if iterations >= 3000 {
        assert!(tally.steps_ok > iterations, "only {} successful steps", tally.steps_ok);
        assert!(tally.discards >= 10, "only {} discards", tally.discards);
        assert!(tally.errors > iterations / 4, "only {} errors", tally.errors);
    }
}

/// Runs `iterations` executions of one harness from consecutive seeds and reports.
fn seeded(what: &str, test: &str, run: fn(&mut Rng, &mut Tally)) -> Tally {
    let (seed, iterations) = settings();
    let mut tally = Tally::default();
    let mut failing = vec![];
    for i in 0..iterations {
        let before = tally.findings.len();
        run(&mut Rng::Seeded(seed + i), &mut tally);
        if tally.findings.len() > before {
            failing.push(seed + i);
        }
    }
    report(what, test, &tally, &failing);
    assert_eq!(tally.executions, iterations);
    tally
}

/// Model exchange: times, states and inputs in any order, explicit Euler steps with event
/// handling. It must have stepped, been discarded (trial states) and refused.
#[test]
fn random_model_exchange_sequences() {
    let tally = seeded("model exchange", "random_model_exchange_sequences", surfaces::model_exchange);
    if tally.executions >= 3000 {
        assert!(tally.steps_ok > tally.executions, "only {} successful steps", tally.steps_ok);
        assert!(tally.discards >= 10, "only {} discards", tally.discards);
        assert!(tally.errors > tally.executions / 4, "only {} errors", tally.errors);
    }
}

/// FMI 3.0, model exchange and co-simulation.
#[test]
fn random_fmi3_sequences() {
    let tally = seeded("FMI 3.0", "random_fmi3_sequences", surfaces::fmi3);
    if tally.executions >= 3000 {
        assert!(tally.steps_ok > tally.executions, "only {} successful steps", tally.steps_ok);
        assert!(tally.discards >= 10, "only {} discards", tally.discards);
        assert!(tally.errors > tally.executions / 4, "only {} errors", tally.errors);
    }
}

/// Genuine serialized states with random bit flips, truncations and splices, resealed
/// half of the time so that they pass the checksum and reach the payload checks.
#[test]
fn random_serialized_states() {
    let (seed, iterations) = settings();
    let genuine = harness::genuine_states();
    let mut tally = Tally::default();
    let mut failing = vec![];
    let mut accepted = 0;
    for i in 0..iterations {
        let mut rng = Rng::Seeded(seed + i);
        let mut bytes = genuine[rng.below(genuine.len() as u64) as usize].clone();
        let flips = rng.below(4);
        for _ in 0..flips {
            let k = rng.below(bytes.len() as u64) as usize;
            bytes[k] ^= 1 << rng.below(8);
        }
        if rng.below(5) == 0 {
            bytes.truncate(rng.below(bytes.len() as u64) as usize);
        }
        let reseal = rng.below(2) as u8;
        if reseal == 1 {
            bytes.truncate(bytes.len().saturating_sub(8)); // the harness appends a new checksum
        }
        let mut data = vec![reseal | 2];
        data.extend_from_slice(&bytes);
        let (before, steps) = (tally.findings.len(), tally.steps_ok);
        let errors = tally.errors;
        harness::deserialize(&data, &mut tally);
        if tally.errors == errors {
            accepted += 1;
        }
        let _ = steps;
        if tally.findings.len() > before {
            failing.push(seed + i);
        }
    }
    report("states", "random_serialized_states", &tally, &failing);
    if iterations >= 3000 {
        assert!(accepted > iterations / 20 && tally.errors > iterations / 4, "accepted {accepted}, refused {}", tally.errors);
    }
}

/// Writes the seed corpus of the libFuzzer targets (genuine serialized states, plain and
/// to be resealed; short call sequences from seeds): `cargo test --release --test fuzz --
/// --ignored write_seed_corpus`. The committed corpus is the minimised result of the runs.
#[test]
#[ignore]
fn write_seed_corpus() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds");
    std::fs::create_dir_all(dir.join("deserialize")).unwrap();
    for target in ["calls", "model_exchange", "fmi3"] {
        std::fs::create_dir_all(dir.join(target)).unwrap();
    }
    for (k, state) in harness::genuine_states().iter().enumerate() {
        let mut plain = vec![2u8];
        plain.extend_from_slice(state);
        std::fs::write(dir.join(format!("deserialize/genuine-{k}")), plain).unwrap();
        let mut resealed = vec![3u8];
        resealed.extend_from_slice(&state[..state.len() - 8]);
        std::fs::write(dir.join(format!("deserialize/resealed-{k}")), resealed).unwrap();
    }
    for k in 0..32u64 {
        let mut rng = Rng::Seeded(k);
        let bytes: Vec<u8> = (0..64).flat_map(|_| rng.word().to_le_bytes()).collect();
        for target in ["calls", "model_exchange", "fmi3"] {
            std::fs::write(dir.join(format!("{target}/seed-{k}")), &bytes).unwrap();
        }
    }
}

/// An importer that sets only some inputs between steps gets what it would get by setting
/// every other input to the value the station carries on with (`tests/fuzzing/inputs.rs`),
/// bit for bit. Besides "no finding", the run must have stepped.
#[test]
fn random_subsets_of_the_inputs_mean_only_themselves() {
    let (seed, iterations) = settings();
    let iterations = iterations / 10;
    let mut tally = Tally::default();
    let mut failing = vec![];
    for i in 0..iterations {
        let before = tally.findings.len();
        inputs::input_sets(&mut Rng::Seeded(seed + i), &mut tally);
        if tally.findings.len() > before {
            failing.push(seed + i);
        }
    }
    report("input subsets", "random_subsets_of_the_inputs_mean_only_themselves", &tally, &failing);
    assert_eq!(tally.executions, iterations);
    assert!(tally.steps_ok > 5 * iterations, "only {} successful steps", tally.steps_ok);
}
