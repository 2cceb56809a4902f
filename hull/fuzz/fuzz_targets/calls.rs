//! libFuzzer target: FMI call sequences and values through the hull's C ABI, decided by the
//! fuzzer's bytes (the test kit's harness, `fmi_testkit::fuzz::calls`). A finding panics.
#![no_main]

#[path = "../../fmu/tests/fuzzing/hull.rs"]
mod hull;

use fmi_testkit::fmi2_api;
use fmi_testkit::fuzz::{calls, Rng, Tally};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut tally = Tally::default();
    calls(&fmi2_api!(tracked_hull_fmu), &hull::fixture(), &hull::space(), &mut Rng::Bytes(data), &mut tally);
    assert!(tally.findings.is_empty(), "{:#?}", tally.findings);
});
