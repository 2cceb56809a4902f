//! FMI 2.0: the model description (co-simulation and model exchange) and the C ABI.

pub mod ffi;
pub mod model_description;
