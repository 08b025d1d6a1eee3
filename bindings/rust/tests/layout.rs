//! The binding's structs against the library's: every size against
//! mfp_abi_sizeof, key field offsets against the C layout, and each safe
//! type that is passed by pointer against its sys twin.
//!
//! The expected offsets were printed by a C program compiled against mfp.h
//! on x86_64 Linux (gcc 12), `printf("%zu", offsetof(mfp_ray, max_distance))`
//! and so on; they hold on every ABI where int32_t is 4-aligned and
//! pointers are 8 bytes (the pointer-holding structs are checked only there).
use core::mem::{align_of, offset_of, size_of};

use mfp::sys::*;
use mfp::{DebugRay, FrameInput, FrameOutput, Hit, LimbOutput, LimbPose, Quat, Ray, TwoBoneInput, Vec3};

fn abi(id: i32) -> usize {
    let size = unsafe { mfp_abi_sizeof(id) };
    assert!(size > 0, "type id {id} unknown to the library");
    size as usize
}

#[test]
fn every_sys_struct_has_the_library_size() {
    assert_eq!(size_of::<mfp_vec3>(), abi(MFP_TYPE_VEC3));
    assert_eq!(size_of::<mfp_quat>(), abi(MFP_TYPE_QUAT));
    assert_eq!(size_of::<mfp_ray>(), abi(MFP_TYPE_RAY));
    assert_eq!(size_of::<mfp_hit>(), abi(MFP_TYPE_HIT));
    assert_eq!(size_of::<mfp_allocator>(), abi(MFP_TYPE_ALLOCATOR));
    assert_eq!(size_of::<mfp_context_def>(), abi(MFP_TYPE_CONTEXT_DEF));
    assert_eq!(size_of::<mfp_limb_def>(), abi(MFP_TYPE_LIMB_DEF));
    assert_eq!(size_of::<mfp_pelvis_def>(), abi(MFP_TYPE_PELVIS_DEF));
    assert_eq!(size_of::<mfp_character_def>(), abi(MFP_TYPE_CHARACTER_DEF));
    assert_eq!(size_of::<mfp_limb_pose>(), abi(MFP_TYPE_LIMB_POSE));
    assert_eq!(size_of::<mfp_frame_input>(), abi(MFP_TYPE_FRAME_INPUT));
    assert_eq!(size_of::<mfp_limb_output>(), abi(MFP_TYPE_LIMB_OUTPUT));
    assert_eq!(size_of::<mfp_frame_output>(), abi(MFP_TYPE_FRAME_OUTPUT));
    assert_eq!(size_of::<mfp_debug_ray>(), abi(MFP_TYPE_DEBUG_RAY));
    assert_eq!(size_of::<mfp_two_bone_input>(), abi(MFP_TYPE_TWO_BONE_INPUT));
    assert_eq!(size_of::<mfp_two_bone_output>(), abi(MFP_TYPE_TWO_BONE_OUTPUT));
    assert_eq!(unsafe { mfp_abi_sizeof(0) }, -1);
    assert_eq!(unsafe { mfp_abi_sizeof(17) }, -1);
}

#[test]
fn field_offsets_match_the_c_layout() {
    assert_eq!(offset_of!(mfp_ray, direction), 12);
    assert_eq!(offset_of!(mfp_ray, max_distance), 24);
    assert_eq!(offset_of!(mfp_ray, radius), 28);
    assert_eq!(offset_of!(mfp_ray, layer_mask), 32);
    assert_eq!(offset_of!(mfp_ray, character), 36);
    assert_eq!(offset_of!(mfp_ray, from_plant), 48);
    assert_eq!(size_of::<mfp_ray>(), 52);
    assert_eq!(offset_of!(mfp_hit, distance), 4);
    assert_eq!(offset_of!(mfp_hit, point), 8);
    assert_eq!(offset_of!(mfp_hit, normal), 20);
    assert_eq!(offset_of!(mfp_hit, surface_velocity), 32);
    assert_eq!(size_of::<mfp_hit>(), 44);
    assert_eq!(offset_of!(mfp_limb_def, disable_plant_distance), 12);
    assert_eq!(offset_of!(mfp_limb_def, forward), 20);
    assert_eq!(offset_of!(mfp_limb_def, up), 32);
    assert_eq!(offset_of!(mfp_limb_def, ik_hint_offset), 44);
    assert_eq!(offset_of!(mfp_limb_def, foot_offset_distance), 56);
    assert_eq!(offset_of!(mfp_limb_def, foot_height), 68);
    assert_eq!(offset_of!(mfp_limb_def, auto_extra_ray_distance), 84);
    assert_eq!(offset_of!(mfp_limb_def, extra_ray_distance_max), 96);
    assert_eq!(offset_of!(mfp_limb_def, debug_rays), 100);
    assert_eq!(offset_of!(mfp_limb_def, leg_soften), 108);
    assert_eq!(offset_of!(mfp_limb_def, foot_radius), 112);
    assert_eq!(offset_of!(mfp_limb_def, height_smoothing_time), 116);
    assert_eq!(offset_of!(mfp_limb_def, rotation_smoothing_time), 120);
    assert_eq!(offset_of!(mfp_limb_def, sole_on_slope), 124);
    assert_eq!(offset_of!(mfp_limb_def, disable_plant_speed), 128);
    assert_eq!(offset_of!(mfp_limb_def, transition_curve), 132);
    assert_eq!(size_of::<mfp_limb_def>(), 136);
    assert_eq!(offset_of!(mfp_pelvis_def, max_leg_length), 12);
    assert_eq!(offset_of!(mfp_pelvis_def, adjust_speed), 20);
    assert_eq!(offset_of!(mfp_pelvis_def, max_offset), 24);
    assert_eq!(offset_of!(mfp_pelvis_def, damp_time), 28);
    assert_eq!(offset_of!(mfp_pelvis_def, align_body), 32);
    assert_eq!(offset_of!(mfp_pelvis_def, align_speed), 36);
    assert_eq!(offset_of!(mfp_pelvis_def, align_limit), 40);
    assert_eq!(size_of::<mfp_pelvis_def>(), 44);
    assert_eq!(offset_of!(mfp_limb_pose, foot_rotation), 12);
    assert_eq!(offset_of!(mfp_limb_pose, knee_position), 28);
    assert_eq!(offset_of!(mfp_limb_pose, hip_position), 40);
    assert_eq!(offset_of!(mfp_frame_input, dt), 4);
    assert_eq!(offset_of!(mfp_frame_input, root_position), 8);
    assert_eq!(offset_of!(mfp_frame_input, root_rotation), 20);
    assert_eq!(offset_of!(mfp_frame_input, limbs), 36);
    assert_eq!(offset_of!(mfp_limb_output, ik_rotation), 12);
    assert_eq!(offset_of!(mfp_limb_output, hint_position), 28);
    assert_eq!(offset_of!(mfp_limb_output, ik_weight), 40);
    assert_eq!(offset_of!(mfp_limb_output, flags), 48);
    assert_eq!(offset_of!(mfp_limb_output, contact_point), 52);
    assert_eq!(offset_of!(mfp_limb_output, contact_normal), 64);
    assert_eq!(offset_of!(mfp_limb_output, thigh_rotation), 76);
    assert_eq!(offset_of!(mfp_limb_output, calf_rotation), 92);
    assert_eq!(offset_of!(mfp_limb_output, knee_solved), 108);
    assert_eq!(offset_of!(mfp_frame_output, pelvis_offset), 4);
    assert_eq!(offset_of!(mfp_frame_output, limbs), 16);
    assert_eq!(offset_of!(mfp_frame_output, body_rotation), 496);
    assert_eq!(size_of::<mfp_frame_output>(), 512);
    assert_eq!(offset_of!(mfp_debug_ray, to), 12);
    assert_eq!(offset_of!(mfp_debug_ray, hit_point), 24);
    assert_eq!(offset_of!(mfp_debug_ray, hit), 36);
    assert_eq!(offset_of!(mfp_debug_ray, rgba), 48);
    assert_eq!(offset_of!(mfp_two_bone_input, knee), 12);
    assert_eq!(offset_of!(mfp_two_bone_input, target), 36);
    assert_eq!(offset_of!(mfp_two_bone_input, hint), 48);
    assert_eq!(offset_of!(mfp_two_bone_input, soften), 60);
    assert_eq!(offset_of!(mfp_two_bone_output, lower_rotation), 16);
    assert_eq!(offset_of!(mfp_two_bone_output, knee), 32);
    assert_eq!(offset_of!(mfp_two_bone_output, ankle), 44);
    assert_eq!(offset_of!(mfp_two_bone_output, reached), 56);
}

#[cfg(target_pointer_width = "64")]
#[test]
fn pointer_holding_structs_match_the_c_layout() {
    assert_eq!(offset_of!(mfp_allocator, free), 8);
    assert_eq!(offset_of!(mfp_allocator, user), 16);
    assert_eq!(offset_of!(mfp_context_def, raycast), 8);
    assert_eq!(offset_of!(mfp_context_def, raycast_user), 16);
    assert_eq!(offset_of!(mfp_context_def, allocator), 24);
    assert_eq!(offset_of!(mfp_character_def, layer_mask), 4);
    assert_eq!(offset_of!(mfp_character_def, pelvis), 8);
    assert_eq!(offset_of!(mfp_character_def, limb_count), 16);
    assert_eq!(offset_of!(mfp_character_def, limbs), 24);
}

/// The safe types the binding hands to C by pointer (or receives slices of).
macro_rules! same_layout {
    ($safe:ty, $raw:ty, [$($field:ident),*]) => {
        assert_eq!(size_of::<$safe>(), size_of::<$raw>(), stringify!($safe));
        assert_eq!(align_of::<$safe>(), align_of::<$raw>(), stringify!($safe));
        $(assert_eq!(offset_of!($safe, $field), offset_of!($raw, $field), concat!(stringify!($safe), ".", stringify!($field)));)*
    };
}

#[test]
fn safe_types_have_the_layout_of_their_c_structs() {
    same_layout!(Vec3, mfp_vec3, [x, y, z]);
    same_layout!(Quat, mfp_quat, [x, y, z, w]);
    same_layout!(Ray, mfp_ray, [origin, direction, max_distance, radius, layer_mask, character, limb, kind, from_plant]);
    same_layout!(Hit, mfp_hit, [hit, distance, point, normal, surface_velocity]);
    same_layout!(LimbPose, mfp_limb_pose, [foot_position, foot_rotation, knee_position, hip_position]);
    same_layout!(FrameInput, mfp_frame_input, [dt, root_position, root_rotation, limbs]);
    same_layout!(LimbOutput, mfp_limb_output, [ik_position, ik_rotation, hint_position, ik_weight, plant_weight,
        flags, contact_point, contact_normal, thigh_rotation, calf_rotation, knee_solved]);
    same_layout!(FrameOutput, mfp_frame_output, [pelvis_offset, limbs, body_rotation]);
    same_layout!(DebugRay, mfp_debug_ray, [from, to, hit_point, hit, limb, kind, rgba]);
    same_layout!(TwoBoneInput, mfp_two_bone_input, [hip, knee, ankle, target, hint, soften]);
}

#[test]
fn linked_library_is_the_header_version() {
    assert_eq!(mfp::version(), MFP_VERSION_MAJOR << 16 | MFP_VERSION_MINOR << 8 | MFP_VERSION_PATCH);
}
