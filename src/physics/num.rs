//! Numbers in messages, printed like C's `%g` (`fmu_common::text`, shared with the other
//! FMUs of the workspace).

pub use fmu_common::text::G;
