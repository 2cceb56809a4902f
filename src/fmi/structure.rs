//! The model structure both versions' model descriptions declare, in value references: what
//! each output and each state derivative may depend on, and the initial unknowns. FMI 2.0
//! writes these as 1-based indices into ModelVariables (`vr + 1`: the rows of the table stand in
//! value-reference order, without gaps, which `variables` checks at compile time), FMI 3.0 as the value references themselves.

use super::variables::{Kind, Variable, VARIABLES};

/// The value reference of continuous state `k`'s variable.
pub fn state_vr(k: usize) -> usize {
    VARIABLES.iter().find(|v| matches!(v.kind, Kind::RealState(i) if i == k)).expect("every state has its row").vr as usize
}

/// The value reference of a variable of the table, by name.
fn vr_named(name: &str) -> usize {
    VARIABLES.iter().find(|v| v.name == name).expect("dependency names a variable of the table").vr as usize
}

/// The value references of the inputs.
fn inputs() -> Vec<usize> {
    VARIABLES.iter().filter(|v| v.causality() == "input").map(|v| v.vr as usize).collect()
}

/// The continuous states an output may depend on: the mechanical and energy ones, and the
/// ride filters' for the ride outputs.
fn state_dependencies(needs_ride: bool) -> impl Iterator<Item = usize> {
    use crate::physics::continuous::{NX, X_RIDE};
    (0..if needs_ride { NX } else { X_RIDE }).map(state_vr)
}

/// What output `v` may depend on: the inputs the table names, and the states; sorted,
/// without repeats.
pub fn output_dependencies(v: &Variable) -> Vec<usize> {
    let mut deps: Vec<usize> = v.depends_on.iter().map(|n| vr_named(n)).collect();
    deps.extend(state_dependencies(v.needs.ride));
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// What the derivative of state `i` may depend on (`physics::continuous`): a position's
/// derivative on its velocity; an acceleration, a power and a filter mode on the mechanical
/// states and every input (and a mode on itself); an integral of a square on the modes of
/// its filter. Sorted, without repeats.
pub fn derivative_dependencies(i: usize) -> Vec<usize> {
    use crate::physics::continuous::*;
    let inputs = inputs();
    let mechanical = || (X_Z..=X_VU).map(state_vr).chain(inputs.iter().copied()).collect::<Vec<usize>>();
    let mut deps = match i {
        X_Z => vec![state_vr(X_V)],
        X_THETA => vec![state_vr(X_OMEGA)],
        X_ZU => vec![state_vr(X_VU)],
        X_V | X_OMEGA | X_VU | X_DISS | X_WEXT => mechanical(),
        X_AW2 | X_AW4 => (X_RIDE..X_RIDE + 8).map(state_vr).collect(),
        X_AP2 => (X_RIDE + 8..X_AW2).map(state_vr).collect(),
        _ => {
            // a filter mode: its own real and imaginary parts, and the hull acceleration
            let mut d = mechanical();
            let (start, complex) = RIDE_LAYOUT.iter().copied().find(|&(s, c)| s == i || (c && s + 1 == i)).expect("a ride state");
            d.push(state_vr(start));
            if complex {
                d.push(state_vr(start + 1));
            }
            d
        }
    };
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// The initial unknowns: outputs, calculated parameters, the states and their derivatives.
pub fn initial_unknowns() -> impl Iterator<Item = usize> {
    VARIABLES.iter().filter(|v| matches!(v.causality(), "output" | "calculatedParameter") || matches!(v.kind, Kind::RealState(_) | Kind::RealDerivative(_))).map(|v| v.vr as usize)
}

/// The inputs the initial state reads (docs/model.md §4): the road's height (an external
/// profile's), and in hullDriven the hull's position and velocity. Not the hull's
/// acceleration, so that a vehicle's loads at zero pivot acceleration and their slopes do
/// not close a loop through the hull at initialisation.
const INITIAL_STATE_INPUTS: [&str; 3] = ["road.zIn", "hull.zIn", "hull.vIn"];

/// What initial unknown `vr` depends on in initialization mode, ascending: every parameter
/// (the static equilibrium involves them all); the inputs the initial state reads, for
/// everything but the calculated parameters (which follow from the parameters alone); and
/// an output's or a derivative's own inputs of the instant (`output_dependencies`,
/// `derivative_dependencies`).
pub fn initial_dependencies(vr: usize) -> Vec<usize> {
    let v = VARIABLES.iter().find(|v| v.vr as usize == vr).expect("an initial unknown of the table");
    let mut deps: Vec<usize> = VARIABLES.iter().filter(|p| p.causality() == "parameter").map(|p| p.vr as usize).collect();
    if v.causality() != "calculatedParameter" {
        deps.extend(INITIAL_STATE_INPUTS.iter().map(|n| vr_named(n)));
    }
    let inputs = inputs();
    let of_the_instant: Vec<usize> = match v.kind {
        Kind::RealDerivative(i) => derivative_dependencies(i),
        _ if v.causality() == "output" => output_dependencies(v),
        _ => vec![],
    };
    deps.extend(of_the_instant.into_iter().filter(|d| inputs.contains(d)));
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// `dependencies` and `dependenciesKind` of one ModelStructure entry, each reference
/// shifted by `offset` (1 for FMI 2.0's indices, 0 for FMI 3.0's value references).
pub fn dependency_lists(deps: &[usize], offset: usize) -> (String, String) {
    let text = deps.iter().map(|d| (d + offset).to_string()).collect::<Vec<_>>().join(" ");
    (text, vec!["dependent"; deps.len()].join(" "))
}
