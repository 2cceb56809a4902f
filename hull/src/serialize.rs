//! The FMU state as bytes (fmi2SerializeFMUstate): a fixed layout of little-endian values,
//! refused on the way back in unless every field is what an instance can hold.
//!
//! Layout: 8 bytes magic `TrkHull1`, u32 format version, u16 state, then f64s: mass, pitch
//! inertia, CG x and z, driver x, station count, 16 pivots (x, z), the motion (z, v, φ, φ̇),
//! 16 × 6 loads, the stations' work, time, start time, stop time (NaN: none), last
//! successful time; for the extrapolation of the loads (`Instance::loads_now`): the last
//! step's 16 × 6 loads and size (NaN: none), the loads and size of the step before (size
//! NaN: none), and whether an input was set since the last step (0 or 1).

use crate::body::{Loads, MAX_STATIONS};
use crate::instance::Snapshot;
use crate::variables::{load_field, load_value};
use fmu_common::state_machine::State;

const MAGIC: &[u8; 8] = b"TrkHull1";
const VERSION: u32 = 1;
const N_LOADS: usize = 6 * MAX_STATIONS;
const N_REALS: usize = 6 + 2 * MAX_STATIONS + 4 + N_LOADS + 5 + N_LOADS + 1 + N_LOADS + 1 + 1;
/// where the extrapolation's part begins, and which reals may be NaN (a "none")
const HISTORY: usize = 6 + 2 * MAX_STATIONS + 4 + N_LOADS + 5;
const STOP: usize = HISTORY - 2;
const LAST_STEP: usize = HISTORY + N_LOADS;
const BEFORE_STEP: usize = LAST_STEP + 1 + N_LOADS;
pub const SIZE: usize = 8 + 4 + 2 + 8 * N_REALS;

const STATES: [State; 6] = [State::Instantiated, State::InitializationMode, State::StepComplete, State::StepFailed, State::Terminated, State::Error];

pub fn serialize(s: &Snapshot) -> Vec<u8> {
    let mut b = Vec::with_capacity(SIZE);
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&VERSION.to_le_bytes());
    b.extend_from_slice(&(s.state as u16).to_le_bytes());
    let h = &s.hull;
    let mut reals = vec![h.mass, h.pitch_inertia, h.cg_x, h.cg_z, h.driver_x, h.station_count as f64];
    reals.extend(h.pivots.iter().flat_map(|p| [p.0, p.1]));
    reals.extend([s.motion.z, s.motion.v, s.motion.pitch, s.motion.pitch_rate]);
    reals.extend(s.loads.iter().flat_map(|l| (0..6).map(|j| load_value(l, j))));
    reals.extend([s.work, s.time, s.start_time, s.stop_time.unwrap_or(f64::NAN), s.last_successful_time]);
    let flat = |loads: &[Loads; MAX_STATIONS]| loads.iter().flat_map(|l| (0..6).map(|j| load_value(l, j))).collect::<Vec<f64>>();
    reals.extend(flat(&s.step_loads));
    reals.push(s.last_step.unwrap_or(f64::NAN));
    let (before, h_before) = s.before.unwrap_or(([Loads::default(); MAX_STATIONS], f64::NAN));
    reals.extend(flat(&before));
    reals.push(h_before);
    reals.push(if s.inputs_fresh { 1.0 } else { 0.0 });
    debug_assert_eq!(reals.len(), N_REALS);
    for r in reals {
        b.extend_from_slice(&r.to_le_bytes());
    }
    b
}

/// The snapshot in `bytes`, or the reason it is refused.
pub fn deserialize(bytes: &[u8]) -> Result<Snapshot, String> {
    if bytes.len() != SIZE {
        return Err(format!("the serialized state has {} bytes; a TrackedHull state has {SIZE}", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("the serialized state is not a TrackedHull state (wrong magic bytes)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != VERSION {
        return Err(format!("the serialized state has format version {version}; this binary reads version {VERSION}"));
    }
    let code = u16::from_le_bytes(bytes[12..14].try_into().expect("2 bytes"));
    let state = STATES.iter().copied().find(|s| *s as u16 == code).ok_or_else(|| format!("the serialized state names instance state {code}, which a state can not hold"))?;
    let reals: Vec<f64> = bytes[14..].chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
    let stop = reals[STOP];
    if reals.iter().enumerate().any(|(i, r)| !r.is_finite() && ![STOP, LAST_STEP, BEFORE_STEP].contains(&i)) {
        return Err("the serialized state holds a value that is not a finite number".into());
    }
    let mut s = Snapshot::fresh();
    s.state = state;
    let h = &mut s.hull;
    (h.mass, h.pitch_inertia, h.cg_x, h.cg_z, h.driver_x) = (reals[0], reals[1], reals[2], reals[3], reals[4]);
    let count = reals[5];
    if !(count >= 1.0 && count <= MAX_STATIONS as f64 && count.fract() == 0.0 && h.mass > 0.0 && h.pitch_inertia > 0.0) {
        return Err("the serialized state holds a hull no instance can have (station count, mass or inertia out of range)".into());
    }
    h.station_count = count as usize;
    for (k, p) in h.pivots.iter_mut().enumerate() {
        *p = (reals[6 + 2 * k], reals[7 + 2 * k]);
    }
    let mut i = 6 + 2 * MAX_STATIONS;
    (s.motion.z, s.motion.v, s.motion.pitch, s.motion.pitch_rate) = (reals[i], reals[i + 1], reals[i + 2], reals[i + 3]);
    i += 4;
    for l in s.loads.iter_mut() {
        *l = Loads::default();
        for j in 0..6 {
            *load_field(l, j) = reals[i];
            i += 1;
        }
    }
    (s.work, s.time, s.start_time) = (reals[i], reals[i + 1], reals[i + 2]);
    s.stop_time = (!stop.is_nan()).then_some(stop);
    s.last_successful_time = reals[i + 4];
    let unflat = |at: usize| {
        let mut loads = [Loads::default(); MAX_STATIONS];
        for (k, l) in loads.iter_mut().enumerate() {
            for j in 0..6 {
                *load_field(l, j) = reals[at + 6 * k + j];
            }
        }
        loads
    };
    let positive = |h: f64| {
        if h.is_nan() {
            Ok(None)
        } else if h > 0.0 && h.is_finite() {
            Ok(Some(h))
        } else {
            Err("the serialized state holds a step size that is not a positive number".to_string())
        }
    };
    s.step_loads = unflat(HISTORY);
    s.last_step = positive(reals[LAST_STEP])?;
    s.before = positive(reals[BEFORE_STEP])?.map(|h| (unflat(LAST_STEP + 1), h));
    s.inputs_fresh = match reals[BEFORE_STEP + 1] {
        0.0 => false,
        1.0 => true,
        _ => return Err("the serialized state holds an input flag that is neither 0 nor 1".into()),
    };
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_round_trips_and_damage_is_refused() {
        let mut s = Snapshot::fresh();
        s.motion.z = 0.0123;
        s.loads[3].force_slope = -58.9;
        s.stop_time = Some(4.0);
        s.last_step = Some(0.001);
        s.before = Some(([Loads { moment0: 3.0, ..Loads::default() }; MAX_STATIONS], 0.002));
        s.inputs_fresh = true;
        s.state = State::StepComplete;
        let b = serialize(&s);
        assert_eq!(b.len(), SIZE);
        assert_eq!(deserialize(&b).unwrap(), s);
        assert!(deserialize(&b[..SIZE - 1]).is_err());
        let mut bad = b.clone();
        bad[0] = b'X';
        assert!(deserialize(&bad).unwrap_err().contains("magic"));
        let mut nan = b.clone();
        nan[14..22].copy_from_slice(&f64::NAN.to_le_bytes());
        assert!(deserialize(&nan).unwrap_err().contains("finite"));
    }
}
