//! The serialized FMU state: the core's frame (`fmu_common::persist`: magic `TSFMUST\0`,
//! format version, total length, the GUID of the model description, the payload, a 64-bit
//! FNV-1a checksum) around the snapshot, which each type writes and reads itself (`Persist`
//! beside the type: `Snapshot`, `Params`, `Inputs`, `Station`, `Dopri5`, `RideTrack`,
//! `ContinuousState`, …). The station's configuration is rebuilt from its parameters (a
//! deterministic computation) and its dynamic part (time, states, integrator) is written bit
//! for bit.

use super::fmi2::model_description::guid;
use fmu_common::persist::{fnv1a, Format};

const MAGIC: &[u8; 8] = b"TSFMUST\0";
/// The serialized format's version (9: each type persists itself; the station carries its
/// own parameters; an option is a flag and, when set, its value; 10: the hull input's
/// derivative and the memory of its extrapolation, coupling.order; 11: the reach of the
/// extrapolation).
pub const VERSION: u32 = 11;
const HEADER: usize = 8 + 4 + 8 + 38;

pub(crate) fn format() -> Format {
    Format { name: "TrackedStation", magic: MAGIC, version: VERSION, guid: guid() }
}

/// Rewrite the length field and the checksum of a (possibly edited) serialized state, so
/// that a fuzzer's mutations reach the payload checks behind them. For testing tools.
pub fn reseal(bytes: &mut Vec<u8>) {
    if bytes.len() < HEADER {
        return;
    }
    let len = (bytes.len() + 8) as u64;
    bytes[12..20].copy_from_slice(&len.to_le_bytes());
    let sum = fnv1a(bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
}
