//! libFuzzer target: an importer that sets only some of the station's inputs between steps,
//! against one that sets all of them (the shared harness, `tests/fuzzing/inputs.rs`, over
//! the test kit's `input_subsets`). A finding panics.
#![no_main]

#[path = "../../tests/fuzzing/inputs.rs"]
mod inputs;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut tally = fmi_testkit::fuzz::Tally::default();
    inputs::input_sets(&mut fmi_testkit::fuzz::Rng::Bytes(data), &mut tally);
    assert!(tally.findings.is_empty(), "{:#?}", tally.findings);
});
