//! The raw C ABI of `capi/include/mfp.h`, one to one: `#[repr(C)]` structs,
//! opaque handles, the callback type, every constant and every function.
//!
//! Everything here is `unsafe` to call and follows the header's rules; the
//! safe API, the `mfp` crate, is built on it. Names are the C names. The
//! build script builds (or finds) libmfp.a and links it, with libfixmath and
//! the C++ runtime the target needs (README.md in the binding's folder).
#![allow(non_camel_case_types)]

mod constants;
mod defs;
mod functions;
mod types;

pub use constants::*;
pub use defs::*;
pub use functions::*;
pub use types::*;
