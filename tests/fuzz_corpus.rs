//! Replays the committed libFuzzer corpus (`fuzz/corpus/<target>/*`, minimised from the
//! coverage-guided runs, see docs/reliability.md) through the shared harness, in seconds.
//! `FUZZ_FILE=path FUZZ_TARGET=calls|deserialize|model_exchange|fmi3|inputs` replays one input (a crash artifact);
//! `FUZZ_CORPUS_EVERY=k` replays every k-th input only.

mod common;
#[path = "fuzzing/harness.rs"]
mod harness;
#[path = "fuzzing/inputs.rs"]
mod inputs;
#[path = "fuzzing/surfaces.rs"]
mod surfaces;

use harness::{Rng, Tally};
use std::path::{Path, PathBuf};

fn run(target: &str, data: &[u8], tally: &mut Tally) {
    match target {
        "calls" => harness::execution(&mut Rng::Bytes(data), tally),
        "deserialize" => harness::deserialize(data, tally),
        "model_exchange" => surfaces::model_exchange(&mut Rng::Bytes(data), tally),
        "fmi3" => surfaces::fmi3(&mut Rng::Bytes(data), tally),
        "inputs" => inputs::input_sets(&mut Rng::Bytes(data), tally),
        other => panic!("unknown fuzz target {other}"),
    }
}

fn inputs(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus").join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).map(|e| e.expect("entry").path()).collect();
    files.sort();
    files
}

/// Every input, or every k-th with FUZZ_CORPUS_EVERY=k (under emulation, where the full
/// replay takes minutes).
fn replay(target: &str) {
    let mut tally = Tally::default();
    let files = inputs(target);
    let every = std::env::var("FUZZ_CORPUS_EVERY").ok().and_then(|s| s.parse().ok()).unwrap_or(1usize).max(1);
    for path in files.iter().step_by(every) {
        let before = tally.findings.len();
        run(target, &std::fs::read(path).expect("readable"), &mut tally);
        assert_eq!(tally.findings.len(), before, "{}: {:#?}", path.display(), &tally.findings[before..]);
    }
    println!("corpus {target}: {} inputs, {} calls, {} successful steps, {} discards, {} errors", files.len(), tally.calls, tally.steps_ok, tally.discards, tally.errors);
    assert!(files.len() >= 20, "the corpus of {target} holds only {} inputs", files.len());
}

#[test]
fn calls_corpus_replays_without_findings() {
    replay("calls");
}

#[test]
fn deserialize_corpus_replays_without_findings() {
    replay("deserialize");
}

#[test]
fn model_exchange_corpus_replays_without_findings() {
    replay("model_exchange");
}

#[test]
fn fmi3_corpus_replays_without_findings() {
    replay("fmi3");
}

#[test]
fn one_input_from_the_environment() {
    let (Ok(file), Ok(target)) = (std::env::var("FUZZ_FILE"), std::env::var("FUZZ_TARGET")) else { return };
    let mut tally = Tally::default();
    run(&target, &std::fs::read(&file).expect("readable"), &mut tally);
    println!("{file}: {tally:?}");
    assert!(tally.findings.is_empty(), "{file}: {:#?}", tally.findings);
}

#[test]
fn inputs_corpus_replays_without_findings() {
    replay("inputs");
}
