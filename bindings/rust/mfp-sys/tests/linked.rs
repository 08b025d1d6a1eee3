//! The raw layer links and answers: the library's version is the header's,
//! and its size table agrees with the declarations.
use core::mem::size_of;

use mfp_sys::*;

#[test]
fn the_linked_library_is_the_declared_version() {
    let declared = MFP_VERSION_MAJOR << 16 | MFP_VERSION_MINOR << 8 | MFP_VERSION_PATCH;
    // SAFETY: no arguments, no state.
    assert_eq!(unsafe { mfp_version() }, declared);
    assert_eq!(declared, 0x02_00_00, "2.0.0, as Cargo.toml says");
}

#[test]
fn the_statuses_are_named_by_the_library() {
    for (status, name) in [(MFP_OK, "MFP_OK"), (MFP_ERR_IN_STEP, "MFP_ERR_IN_STEP"), (MFP_ERR_NULL, "MFP_ERR_NULL")] {
        // SAFETY: mfp_status_name returns a static NUL-terminated string.
        let got = unsafe { core::ffi::CStr::from_ptr(mfp_status_name(status)) };
        assert_eq!(got.to_str(), Ok(name));
    }
}

#[test]
fn the_two_phase_structs_have_the_library_sizes() {
    // SAFETY: mfp_abi_sizeof only reads its argument.
    assert_eq!(size_of::<mfp_ray>(), unsafe { mfp_abi_sizeof(MFP_TYPE_RAY) } as usize);
    assert_eq!(size_of::<mfp_hit>(), unsafe { mfp_abi_sizeof(MFP_TYPE_HIT) } as usize);
}
