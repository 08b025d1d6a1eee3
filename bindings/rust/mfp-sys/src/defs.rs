//! The definition, frame and solver structs of mfp.h, field for field.
use super::types::{mfp_fixed, mfp_quat, mfp_vec3};

/// One limb's definition (see mfp.h for every default and range).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_limb_def {
    /// sizeof(mfp_limb_def).
    pub struct_size: u32,
    /// MFP_LIMB_*.
    pub limb: i32,
    /// 0/1: plant at touch-down.
    pub plant_foot: i32,
    /// Release distance, metres.
    pub disable_plant_distance: mfp_fixed,
    /// Release yaw, degrees.
    pub disable_plant_angle: mfp_fixed,
    /// Reference-pose foot forward.
    pub forward: mfp_vec3,
    /// The limb's up vector.
    pub up: mfp_vec3,
    /// Added to the knee hint, in the root's frame.
    pub ik_hint_offset: mfp_vec3,
    /// Rays start this far above the FK foot along up.
    pub foot_offset_distance: mfp_fixed,
    /// Ankle to toe ray.
    pub foot_length: mfp_fixed,
    /// Ankle to side ray.
    pub foot_half_width: mfp_fixed,
    /// Ankle above the contact.
    pub foot_height: mfp_fixed,
    /// Max pitch and roll, degrees.
    pub foot_rotation_limit: mfp_fixed,
    /// IK <-> FK fade, seconds.
    pub transition_time: mfp_fixed,
    /// Added to every ray's length.
    pub extra_ray_distance: mfp_fixed,
    /// 0/1: choose extra_ray_distance_min/max per step.
    pub auto_extra_ray_distance: i32,
    /// Foot within this of the root along up -> max.
    pub foot_ground_threshold: mfp_fixed,
    /// Automatic extra ray distance, low end.
    pub extra_ray_distance_min: mfp_fixed,
    /// Automatic extra ray distance, high end.
    pub extra_ray_distance_max: mfp_fixed,
    /// 0/1: keep this limb's rays for mfp_get_debug_rays.
    pub debug_rays: i32,
    /// 0/1: solve the leg in mfp_step.
    pub solve_leg: i32,
    /// 0..1: the leg solve's soften.
    pub leg_soften: mfp_fixed,
    /// 2.0. Metres, 0..foot_height: each ray is a sphere of this radius (0: rays).
    pub foot_radius: mfp_fixed,
    /// 2.0. Seconds, 0 off: the placed ankle's height eases in over this time.
    pub height_smoothing_time: mfp_fixed,
    /// 2.0. Seconds, 0 off: the placed rotation eases in over this time.
    pub rotation_smoothing_time: mfp_fixed,
    /// 2.0. 0/1: 1 rests the tilted sole on the ground (0: Mec's contact + up * foot_height).
    pub sole_on_slope: i32,
    /// 2.0. m/s, 0 off: a plant also ends when the FK ankle moves faster than this.
    pub disable_plant_speed: mfp_fixed,
    /// 2.0. 0: linear IK/FK fades; 1: smoothstep.
    pub transition_curve: i32,
}

/// The pelvis adjustment's definition.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_pelvis_def {
    /// sizeof(mfp_pelvis_def).
    pub struct_size: u32,
    /// 0/1.
    pub adjust_vertically: i32,
    /// 0/1: ease in near the target.
    pub damp: i32,
    /// Hip to ankle at full stretch.
    pub max_leg_length: mfp_fixed,
    /// Shortest leg before raising.
    pub min_leg_length: mfp_fixed,
    /// m/s.
    pub adjust_speed: mfp_fixed,
    /// 2.0. Metres, default 0 (no cap): the applied pelvis offset's length is at most this.
    pub max_offset: mfp_fixed,
    /// 2.0. Seconds, default 0.15: damp's ease time (1.x's fixed 0.15 s); 0: no ease.
    pub damp_time: mfp_fixed,
    /// 2.0. 0/1, default 0: compute mfp_frame_output.body_rotation.
    pub align_body: i32,
    /// 2.0. Degrees per second, default 90, 0..3600: how fast body_rotation turns toward its target.
    pub align_speed: mfp_fixed,
    /// 2.0. Degrees, default 30, 0..90: body_rotation's largest angle from the identity.
    pub align_limit: mfp_fixed,
}

/// What mfp_character_create needs.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct mfp_character_def {
    /// sizeof(mfp_character_def).
    pub struct_size: u32,
    /// Carried on every ray.
    pub layer_mask: u32,
    /// NULL: defaults.
    pub pelvis: *const mfp_pelvis_def,
    /// 1..4.
    pub limb_count: i32,
    /// limb_count definitions, copied.
    pub limbs: *const mfp_limb_def,
}

/// FK pose of one limb, world space.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_limb_pose {
    /// Ankle joint.
    pub foot_position: mfp_vec3,
    /// Within 10% of unit length.
    pub foot_rotation: mfp_quat,
    /// Knee (or elbow).
    pub knee_position: mfp_vec3,
    /// Hip (or shoulder).
    pub hip_position: mfp_vec3,
}

/// One step's input.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_frame_input {
    /// sizeof(mfp_frame_input).
    pub struct_size: u32,
    /// Seconds, 0 < dt <= 1.
    pub dt: mfp_fixed,
    /// The character's root, world space.
    pub root_position: mfp_vec3,
    /// As foot_rotation.
    pub root_rotation: mfp_quat,
    /// Indexed by limb id.
    pub limbs: [mfp_limb_pose; super::MFP_LIMB_COUNT],
}


/// One limb's result of a step.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_limb_output {
    /// Final ankle.
    pub ik_position: mfp_vec3,
    /// Final foot rotation.
    pub ik_rotation: mfp_quat,
    /// Knee (or elbow) hint.
    pub hint_position: mfp_vec3,
    /// 0 = FK .. 1 = placed.
    pub ik_weight: mfp_fixed,
    /// Effective planted contribution.
    pub plant_weight: mfp_fixed,
    /// MFP_FLAG_*.
    pub flags: i32,
    /// Last foot-ray contact.
    pub contact_point: mfp_vec3,
    /// Its unit normal.
    pub contact_normal: mfp_vec3,
    /// solve_leg: thigh world delta.
    pub thigh_rotation: mfp_quat,
    /// solve_leg: calf world delta.
    pub calf_rotation: mfp_quat,
    /// solve_leg: solved knee.
    pub knee_solved: mfp_vec3,
}

/// One step's output.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_frame_output {
    /// sizeof(mfp_frame_output).
    pub struct_size: u32,
    /// Add to the hips.
    pub pelvis_offset: mfp_vec3,
    /// Indexed by limb id.
    pub limbs: [mfp_limb_output; super::MFP_LIMB_COUNT],
    /// 2.0. World-space delta to left-multiply onto the pelvis/spine root, turning about
    /// root_position; the identity unless align_body.
    pub body_rotation: mfp_quat,
}

/// A ray of the last step, for drawing.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_debug_ray {
    /// Ray origin.
    pub from: mfp_vec3,
    /// origin + direction * max_distance.
    pub to: mfp_vec3,
    /// The hit, or `to` on a miss.
    pub hit_point: mfp_vec3,
    /// 0/1.
    pub hit: i32,
    /// MFP_LIMB_*.
    pub limb: i32,
    /// MFP_RAY_*.
    pub kind: i32,
    /// MFP_DEBUG_RGBA_*.
    pub rgba: u32,
}

/// Input of mfp_solve_two_bone.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_two_bone_input {
    /// Current hip.
    pub hip: mfp_vec3,
    /// Current knee.
    pub knee: mfp_vec3,
    /// Current ankle.
    pub ankle: mfp_vec3,
    /// Where the ankle should go.
    pub target: mfp_vec3,
    /// The knee bends toward it.
    pub hint: mfp_vec3,
    /// 0 off .. 1.
    pub soften: mfp_fixed,
}

/// Output of mfp_solve_two_bone.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_two_bone_output {
    /// World-space delta for hip->knee.
    pub upper_rotation: mfp_quat,
    /// World-space delta for knee->ankle.
    pub lower_rotation: mfp_quat,
    /// Solved knee.
    pub knee: mfp_vec3,
    /// Solved ankle.
    pub ankle: mfp_vec3,
    /// 1: the ankle is within 1/1024 m of the target.
    pub reached: i32,
}
