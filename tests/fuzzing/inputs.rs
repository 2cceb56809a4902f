//! The station as an importer that sets only some inputs sees it (`fmi_testkit::fuzz::
//! input_subsets`): random parameters (coupling, coupling.order, model, road), random subsets
//! of the five inputs set between steps, against an instance that sets all of them. An input
//! not set is carried on as the station carries it (docs/model.md §9.3): the road's inputs
//! are held (their read-back values), the pivot's position and velocity go on from the
//! station's own pivot (hull.z, hull.v in hullDriven), and hull.aIn, whose setting restarts
//! the extrapolation's line with coupling.order = 2, is held with order 1 and set in the
//! reference only when the subset sets it with order 2. Shared by `tests/fuzz.rs`,
//! `tests/fuzz_corpus.rs` and the cargo-fuzz target `fuzz/fuzz_targets/inputs.rs`.

use fmi_testkit::fuzz::{input_subsets, Carried, Input, Rng, Subsets, Tally};
use fmi_testkit::{fmi2_api, Fixture};
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::vr_of;

fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// One execution, its decisions from `rng`.
pub fn input_sets(rng: &mut Rng, tally: &mut Tally) {
    let driven = rng.below(4) != 0;
    let order = 1 + rng.below(2) as i32;
    let model = if rng.below(4) == 0 { 2 } else { 1 };
    // the road: the bump (road.zIn unused) or the importer's (road.profile = input)
    let profile = if rng.below(2) == 0 { 2 } else { 0 };
    let integers = [(vr("coupling"), if driven { 2 } else { 1 }), (vr("coupling.order"), order), (vr("model"), model), (vr("road.profile"), profile)];
    let pivot = |output: &str| if driven { Carried::Output(vr(output)) } else { Carried::ReadBack };
    let inputs = [
        Input { vr: vr("road.zIn"), typical: 0.03, carried: Carried::ReadBack },
        Input { vr: vr("road.dzIn"), typical: 0.3, carried: Carried::ReadBack },
        Input { vr: vr("hull.zIn"), typical: 0.01, carried: pivot("hull.z") },
        Input { vr: vr("hull.vIn"), typical: 0.1, carried: pivot("hull.v") },
        Input { vr: vr("hull.aIn"), typical: 3.0, carried: if order == 1 { Carried::ReadBack } else { Carried::NotSet } },
    ];
    let outputs = [
        "hull.z",
        "hull.v",
        "hull.a",
        "arm.angle",
        "arm.angularVelocity",
        "track.force",
        "hull.force",
        "hull.force0",
        "hull.forceSlope",
        "energy.dissipated",
        "energy.externalWork",
        "ride.awRms",
    ]
    .map(vr);
    let fx =
        Fixture { guid: guid().to_string(), parameter: (vr("arm.length"), 0.45, 20.0), input: vr("road.zIn"), outputs: vec![], parameters: vec![], step: 1e-3, drive: |_| vec![] };
    input_subsets(&fmi2_api!(tracked_station::fmi::fmi2::ffi), &fx, &Subsets { reals: &[], integers: &integers, inputs: &inputs, outputs: &outputs }, rng, tally);
}
