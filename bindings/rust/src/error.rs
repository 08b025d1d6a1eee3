//! Status codes as a Rust error.
use core::fmt;

use crate::sys;

/// A failed call: the `mfp_status` the library returned, one variant per
/// `MFP_ERR_*`. A call that fails changes nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Error {
    /// MFP_ERR_NULL: a required pointer is NULL.
    Null,
    /// MFP_ERR_STRUCT_SIZE: a struct_size is not this library's sizeof.
    StructSize,
    /// MFP_ERR_INVALID_ARG: not a valid value of its kind (limb id, layer,
    /// flag, duplicate limb, zero vector, non-rotation, a count that does not fit).
    InvalidArg,
    /// MFP_ERR_RANGE: a number outside its documented range.
    Range,
    /// MFP_ERR_NO_MEMORY: the allocator returned NULL.
    NoMemory,
    /// MFP_ERR_CALLBACK: the raycaster reported an error (or panicked).
    Callback,
    /// MFP_ERR_BAD_STATE: a malformed state buffer.
    BadState,
    /// MFP_ERR_BUFFER_TOO_SMALL: the output buffer cannot hold the result.
    BufferTooSmall,
    /// MFP_ERR_NO_LIMB: the character has no such limb.
    NoLimb,
    /// MFP_ERR_IN_STEP: a two-phase step is open on this context (1.1).
    InStep,
    /// A status this binding does not know (a newer library).
    Unknown(i32),
}

/// The result of every fallible call of this crate.
pub type Result<T> = core::result::Result<T, Error>;

impl Error {
    /// The error for a non-zero status; `None` for MFP_OK.
    pub fn from_status(status: sys::mfp_status) -> Option<Error> {
        Some(match status {
            sys::MFP_OK => return None,
            sys::MFP_ERR_NULL => Error::Null,
            sys::MFP_ERR_STRUCT_SIZE => Error::StructSize,
            sys::MFP_ERR_INVALID_ARG => Error::InvalidArg,
            sys::MFP_ERR_RANGE => Error::Range,
            sys::MFP_ERR_NO_MEMORY => Error::NoMemory,
            sys::MFP_ERR_CALLBACK => Error::Callback,
            sys::MFP_ERR_BAD_STATE => Error::BadState,
            sys::MFP_ERR_BUFFER_TOO_SMALL => Error::BufferTooSmall,
            sys::MFP_ERR_NO_LIMB => Error::NoLimb,
            sys::MFP_ERR_IN_STEP => Error::InStep,
            other => Error::Unknown(other),
        })
    }

    /// The `mfp_status` code.
    pub fn status(self) -> sys::mfp_status {
        match self {
            Error::Null => sys::MFP_ERR_NULL,
            Error::StructSize => sys::MFP_ERR_STRUCT_SIZE,
            Error::InvalidArg => sys::MFP_ERR_INVALID_ARG,
            Error::Range => sys::MFP_ERR_RANGE,
            Error::NoMemory => sys::MFP_ERR_NO_MEMORY,
            Error::Callback => sys::MFP_ERR_CALLBACK,
            Error::BadState => sys::MFP_ERR_BAD_STATE,
            Error::BufferTooSmall => sys::MFP_ERR_BUFFER_TOO_SMALL,
            Error::NoLimb => sys::MFP_ERR_NO_LIMB,
            Error::InStep => sys::MFP_ERR_IN_STEP,
            Error::Unknown(code) => code,
        }
    }

    /// The library's name for the status: "MFP_ERR_RANGE", ...
    pub fn name(self) -> &'static str {
        status_name(self.status())
    }
}

/// The library's name for any status ("MFP_OK", "MFP_ERR_UNKNOWN", ...).
pub fn status_name(status: sys::mfp_status) -> &'static str {
    // SAFETY: mfp_status_name returns a static NUL-terminated ASCII string, never NULL.
    let name = unsafe { core::ffi::CStr::from_ptr(sys::mfp_status_name(status)) };
    name.to_str().unwrap_or("MFP_ERR_UNKNOWN")
}

/// Ok for MFP_OK, else the error.
pub(crate) fn check(status: sys::mfp_status) -> Result<()> {
    match Error::from_status(status) {
        None => Ok(()),
        Some(e) => Err(e),
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Unknown(code) => write!(f, "{} ({code})", self.name()),
            _ => f.write_str(self.name()),
        }
    }
}

impl std::error::Error for Error {}
