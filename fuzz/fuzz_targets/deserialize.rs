//! libFuzzer target: arbitrary bytes to fmi2DeSerializeFMUstate, then fmi2SetFMUstate and
//! steps (the shared harness, `tests/fuzzing/harness.rs`). A finding panics.
#![no_main]

#[path = "../../tests/common/mod.rs"]
mod common;
#[path = "../../tests/fuzzing/harness.rs"]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut tally = harness::Tally::default();
    harness::deserialize(data, &mut tally);
    assert!(tally.findings.is_empty(), "{:#?}", tally.findings);
});
