//! The serialized FMU state: the core's frame (`fmu_common::persist`: magic `TSFMUST\0`,
//! format version, total length, the GUID of the model description, the payload, a 64-bit
//! FNV-1a checksum) around the core's instance state and the station's model, which each
//! type writes and reads itself (`Persist` beside the type: `TrackedStation`, `Params`,
//! `Inputs`, `Station`, `Dopri5`, `RideTrack`, `ContinuousState`, …). The station's
//! configuration is rebuilt from its parameters (a deterministic computation) and its
//! dynamic part (time, states, integrator) is written bit for bit.

/// The first bytes of a serialized state.
pub const MAGIC: &[u8; 8] = b"TSFMUST\0";
/// The serialized format's version (9: each type persists itself; the station carries its
/// own parameters; an option is a flag and, when set, its value; 10: the hull input's
/// derivative and the memory of its extrapolation, coupling.order; 11: the reach of the
/// extrapolation; 12: the FMI core's instance state (interface, state, times) before the
/// station's; 13: which of the pivot's inputs were set since the last hand-over; 14: the
/// interface, times and tolerance are the core's alone, the station no longer copies them; 15:
/// road.track and road.trackSpacing among the parameters).
pub const VERSION: u32 = 15;
