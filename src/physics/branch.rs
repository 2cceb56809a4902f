//! The branches of the non-smooth force laws (docs/model.md §2).
//!
//! The contact and each stop are unilateral spring–dampers, `F = max(0, k·e + c·ė)` while the
//! penetration `e > 0` and 0 otherwise: two switches, *engaged* (`e > 0`) and *pushing*
//! (`k·e + c·ė > 0`, the law not clipped). The damper has one, its direction: bump damping
//! while the strut closes.
//!
//! Co-simulation takes the branch from the state at every evaluation (`Clipped::of`). Model
//! Exchange freezes the branches between events (`continuous`): the importer's solver then
//! integrates a smooth right-hand side, and each switch is an event indicator.

/// The branch of one unilateral spring–damper.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Clipped {
    /// e > 0
    pub engaged: bool,
    /// k·e + c·ė > 0
    pub pushing: bool,
}

/// Force, stored energy and dissipated power of a unilateral spring–damper.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Unilateral {
    /// F on the branch: `k·e + c·ė` engaged and pushing, else 0
    pub force: f64,
    /// ½·k·e² engaged, else 0
    pub energy: f64,
    /// `(F − k·e)·ė` engaged, else 0
    pub dissipation: f64,
    /// the spring's part `k·e` engaged, else 0 (N): the force whose work is the energy's change
    pub spring: f64,
}

impl Clipped {
    /// The branch the state is on.
    #[inline]
    pub fn of(penetration: f64, law: f64) -> Clipped {
        Clipped { engaged: penetration > 0.0, pushing: law > 0.0 }
    }

    /// The law on this branch, for penetration `e` and its rate `de`, stiffness `k`, damping
    /// `c`. On the branch the state is on (`Clipped::of`) this is docs/model.md §2's law.
    #[inline]
    pub fn load(self, k: f64, c: f64, e: f64, de: f64) -> Unilateral {
        if !self.engaged {
            return Unilateral::default();
        }
        let spring = k * e;
        let force = if self.pushing { spring + c * de } else { 0.0 };
        Unilateral { force, energy: 0.5 * spring * e, dissipation: (force - spring) * de, spring }
    }
}

/// The branches of every switch in the equations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Branches {
    pub contact: Clipped,
    pub bump_stop: Clipped,
    pub rebound_stop: Clipped,
    /// bump damping (the strut closing; in the equivalent model, the spring compressing)
    pub damper_bump: bool,
}

// FMU states
fmu_common::persist_fields!(Clipped { engaged, pushing });
fmu_common::persist_fields!(Branches { contact, bump_stop, rebound_stop, damper_bump });

#[cfg(test)]
mod tests {
    use super::*;

    /// The branch the state is on gives `max(0, k·e + c·ė)` for e > 0 and 0 otherwise,
    /// written here from docs/model.md §2.
    #[test]
    fn the_branch_of_the_state_is_the_spec_law() {
        let (k, c): (f64, f64) = (2e6, 2e3);
        for &(e, de) in &[(0.01, 0.5), (0.01, -20.0), (-0.01, 3.0), (0.0, 1.0), (1e-3, -1.0), (1e-3, -0.5)] {
            let law = k * e + c * de;
            let expected = if e > 0.0 { law.max(0.0) } else { 0.0 };
            let got = Clipped::of(e, law).load(k, c, e, de);
            assert_eq!(got.force, expected, "e = {e}, de = {de}");
            let energy = if e > 0.0 { 0.5 * k * e * e } else { 0.0 };
            assert_eq!(got.energy, energy);
            assert_eq!(got.dissipation, if e > 0.0 { (expected - k * e) * de } else { 0.0 });
        }
    }

    /// A frozen branch continues its law past the switch (the extension an integrator sees
    /// until the event is located).
    #[test]
    fn a_frozen_branch_extends_its_law() {
        let on = Clipped { engaged: true, pushing: true };
        let f = on.load(1e3, 10.0, -0.001, 0.0).force;
        assert_eq!(f, -1.0, "engaged and pushing past e = 0: the spring pulls until the event");
        let clipped = Clipped { engaged: true, pushing: false };
        assert_eq!(clipped.load(1e3, 10.0, 0.01, 5.0).force, 0.0);
    }
}
