//! libFuzzer target: the station's FMI 2.0 model-exchange surface, call sequences decided by the
//! fuzzer's bytes (the shared harness, `tests/fuzzing/surfaces.rs`). A finding panics.
#![no_main]

#[path = "../../tests/common/mod.rs"]
mod common;
#[path = "../../tests/fuzzing/harness.rs"]
mod harness;
#[path = "../../tests/fuzzing/surfaces.rs"]
mod surfaces;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut tally = harness::Tally::default();
    surfaces::model_exchange(&mut harness::Rng::Bytes(data), &mut tally);
    assert!(tally.findings.is_empty(), "{:#?}", tally.findings);
});
