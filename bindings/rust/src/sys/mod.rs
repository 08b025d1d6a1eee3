//! The raw C ABI of `capi/include/mfp.h`, one to one: `#[repr(C)]` structs,
//! opaque handles, the callback type, every constant and every function.
//!
//! Everything here is `unsafe` to call and follows the header's rules; the
//! safe API in the crate root is built on it. Names are the C names.
#![allow(non_camel_case_types)]

mod constants;
mod defs;
mod functions;
mod types;

pub use constants::*;
pub use defs::*;
pub use functions::*;
pub use types::*;
