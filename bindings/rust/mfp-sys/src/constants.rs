//! Every `#define` of mfp.h.
use core::mem::{offset_of, size_of};

use super::{
    mfp_allocator, mfp_character_def, mfp_context_def, mfp_fixed, mfp_frame_input, mfp_frame_output, mfp_limb_def,
    mfp_limb_pose, mfp_pelvis_def, mfp_quat, mfp_status,
};

/// Major version of the header this binding was written against.
pub const MFP_VERSION_MAJOR: u32 = 2;
/// Minor version of the header.
pub const MFP_VERSION_MINOR: u32 = 0;
/// Patch version of the header.
pub const MFP_VERSION_PATCH: u32 = 0;

/// 1.0 in Q16.16.
pub const MFP_FIXED_ONE: mfp_fixed = 65536;
/// Metres: positions are within +- this.
pub const MFP_MAX_COORDINATE: i32 = 16384;
/// Metres: limb joints within this of the root.
pub const MFP_MAX_LIMB_REACH: i32 = 64;
/// Metres: definition lengths within 0..this.
pub const MFP_MAX_LENGTH: i32 = 64;

/// Success.
pub const MFP_OK: mfp_status = 0;
/// A required pointer is NULL.
pub const MFP_ERR_NULL: mfp_status = -1;
/// struct_size is not this library's sizeof.
pub const MFP_ERR_STRUCT_SIZE: mfp_status = -2;
/// Not a valid value of its kind.
pub const MFP_ERR_INVALID_ARG: mfp_status = -3;
/// A number outside its documented range.
pub const MFP_ERR_RANGE: mfp_status = -4;
/// The allocator returned NULL.
pub const MFP_ERR_NO_MEMORY: mfp_status = -5;
/// The raycast callback reported an error.
pub const MFP_ERR_CALLBACK: mfp_status = -6;
/// A malformed state buffer.
pub const MFP_ERR_BAD_STATE: mfp_status = -7;
/// The output buffer cannot hold the result.
pub const MFP_ERR_BUFFER_TOO_SMALL: mfp_status = -8;
/// The character has no such limb.
pub const MFP_ERR_NO_LIMB: mfp_status = -9;
/// A two-phase step is open on this context (1.1).
pub const MFP_ERR_IN_STEP: mfp_status = -10;

/// Type id of `mfp_vec3` for `mfp_abi_sizeof`.
pub const MFP_TYPE_VEC3: i32 = 1;
/// Type id of `mfp_quat`.
pub const MFP_TYPE_QUAT: i32 = 2;
/// Type id of `mfp_ray`.
pub const MFP_TYPE_RAY: i32 = 3;
/// Type id of `mfp_hit`.
pub const MFP_TYPE_HIT: i32 = 4;
/// Type id of `mfp_allocator`.
pub const MFP_TYPE_ALLOCATOR: i32 = 5;
/// Type id of `mfp_context_def`.
pub const MFP_TYPE_CONTEXT_DEF: i32 = 6;
/// Type id of `mfp_limb_def`.
pub const MFP_TYPE_LIMB_DEF: i32 = 7;
/// Type id of `mfp_pelvis_def`.
pub const MFP_TYPE_PELVIS_DEF: i32 = 8;
/// Type id of `mfp_character_def`.
pub const MFP_TYPE_CHARACTER_DEF: i32 = 9;
/// Type id of `mfp_limb_pose`.
pub const MFP_TYPE_LIMB_POSE: i32 = 10;
/// Type id of `mfp_frame_input`.
pub const MFP_TYPE_FRAME_INPUT: i32 = 11;
/// Type id of `mfp_limb_output`.
pub const MFP_TYPE_LIMB_OUTPUT: i32 = 12;
/// Type id of `mfp_frame_output`.
pub const MFP_TYPE_FRAME_OUTPUT: i32 = 13;
/// Type id of `mfp_debug_ray`.
pub const MFP_TYPE_DEBUG_RAY: i32 = 14;
/// Type id of `mfp_two_bone_input`.
pub const MFP_TYPE_TWO_BONE_INPUT: i32 = 15;
/// Type id of `mfp_two_bone_output`.
pub const MFP_TYPE_TWO_BONE_OUTPUT: i32 = 16;

/// Left foot limb id.
pub const MFP_LIMB_LEFT_FOOT: i32 = 0;
/// Right foot limb id.
pub const MFP_LIMB_RIGHT_FOOT: i32 = 1;
/// Left hand limb id.
pub const MFP_LIMB_LEFT_HAND: i32 = 2;
/// Right hand limb id.
pub const MFP_LIMB_RIGHT_HAND: i32 = 3;
/// Number of limb ids.
pub const MFP_LIMB_COUNT: usize = 4;

/// Ray from above the ankle: the contact.
pub const MFP_RAY_FOOT: i32 = 0;
/// Ray from above the toe: pitch.
pub const MFP_RAY_TOE: i32 = 1;
/// Ray from above the heel corner: roll.
pub const MFP_RAY_SIDE: i32 = 2;

/// The limb is active.
pub const MFP_FLAG_ACTIVE: i32 = 1;
/// Its foot ray hit this step.
pub const MFP_FLAG_GROUNDED: i32 = 2;
/// It is planted.
pub const MFP_FLAG_PLANTED: i32 = 4;
/// Its toe ray hit this step.
pub const MFP_FLAG_TOE_HIT: i32 = 8;
/// Its side ray hit this step.
pub const MFP_FLAG_SIDE_HIT: i32 = 16;
/// solve_leg: the solved ankle is within 1/1024 m of ik_position.
pub const MFP_FLAG_REACHED: i32 = 32;

/// Debug colour of foot rays (red).
pub const MFP_DEBUG_RGBA_FOOT: u32 = 0xFF00_00FF;
/// Debug colour of side rays (green).
pub const MFP_DEBUG_RGBA_SIDE: u32 = 0x00FF_00FF;
/// Debug colour of toe rays (blue).
pub const MFP_DEBUG_RGBA_TOE: u32 = 0x0000_FFFF;

/// Bytes of a saved state for a character with four limbs (the most).
pub const MFP_STATE_MAX_SIZE: usize = 1244;

// Each struct's 2.0 size: where its last 2.0 field ends, written as mfp.h writes it (offsetof the
// field + its size), so that the pointer-holding ones follow the target's pointer width.
/// 2.0 size of `mfp_context_def`: the smallest struct_size a 2.x library accepts for it.
pub const MFP_SIZE_2_0_CONTEXT_DEF: u32 =
    (offset_of!(mfp_context_def, allocator) + size_of::<*const mfp_allocator>()) as u32;
/// 2.0 size of `mfp_limb_def`.
pub const MFP_SIZE_2_0_LIMB_DEF: u32 = (offset_of!(mfp_limb_def, transition_curve) + size_of::<i32>()) as u32;
/// 2.0 size of `mfp_pelvis_def`.
pub const MFP_SIZE_2_0_PELVIS_DEF: u32 = (offset_of!(mfp_pelvis_def, align_limit) + size_of::<mfp_fixed>()) as u32;
/// 2.0 size of `mfp_character_def`.
pub const MFP_SIZE_2_0_CHARACTER_DEF: u32 =
    (offset_of!(mfp_character_def, limbs) + size_of::<*const mfp_limb_def>()) as u32;
/// 2.0 size of `mfp_frame_input`.
pub const MFP_SIZE_2_0_FRAME_INPUT: u32 =
    (offset_of!(mfp_frame_input, limbs) + size_of::<[mfp_limb_pose; MFP_LIMB_COUNT]>()) as u32;
/// 2.0 size of `mfp_frame_output`.
pub const MFP_SIZE_2_0_FRAME_OUTPUT: u32 = (offset_of!(mfp_frame_output, body_rotation) + size_of::<mfp_quat>()) as u32;
