//! A step's input and output: `FrameInput`, `LimbPose`, `FrameOutput`,
//! `LimbOutput`, `LimbFlags`. Each has the layout of its C struct, so a batch
//! of them goes to the library as it is.
use crate::limb::Limb;
use crate::sys;
use crate::{Fixed, Quat, Vec3};

/// One limb's FK pose from the animation, world space (`mfp_limb_pose`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LimbPose {
    /// The ankle joint.
    pub foot_position: Vec3,
    /// Within 10% of unit length; normalised inside.
    pub foot_rotation: Quat,
    /// The knee (or elbow).
    pub knee_position: Vec3,
    /// The hip (or shoulder).
    pub hip_position: Vec3,
}

/// One step's input (`mfp_frame_input`). [`FrameInput::new`] starts with
/// identity rotations and zero positions.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameInput {
    struct_size: u32,
    /// Seconds, 0 < dt <= 1.
    pub dt: Fixed,
    /// The character's root, world space.
    pub root_position: Vec3,
    /// The root's rotation, as a foot rotation.
    pub root_rotation: Quat,
    /// Indexed by limb id ([`Limb::index`]); entries of absent limbs are ignored.
    pub limbs: [LimbPose; 4],
}

impl FrameInput {
    /// A step of `dt` seconds, every pose at the origin with no rotation.
    pub fn new(dt: Fixed) -> FrameInput {
        FrameInput {
            struct_size: core::mem::size_of::<FrameInput>() as u32,
            dt,
            root_position: Vec3::ZERO,
            root_rotation: Quat::IDENTITY,
            limbs: [LimbPose::default(); 4],
        }
    }

    /// The pose of `limb`.
    pub fn limb_mut(&mut self, limb: Limb) -> &mut LimbPose {
        &mut self.limbs[limb.index()]
    }

    pub(crate) fn as_raw(&self) -> *const sys::mfp_frame_input {
        (self as *const FrameInput).cast()
    }
}

/// The `MFP_FLAG_*` bits of a limb's output.
#[repr(transparent)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct LimbFlags(i32);

impl LimbFlags {
    /// The limb is active.
    pub const ACTIVE: LimbFlags = LimbFlags(sys::MFP_FLAG_ACTIVE);
    /// Its foot ray hit this step.
    pub const GROUNDED: LimbFlags = LimbFlags(sys::MFP_FLAG_GROUNDED);
    /// It is planted.
    pub const PLANTED: LimbFlags = LimbFlags(sys::MFP_FLAG_PLANTED);
    /// Its toe ray hit this step.
    pub const TOE_HIT: LimbFlags = LimbFlags(sys::MFP_FLAG_TOE_HIT);
    /// Its side ray hit this step.
    pub const SIDE_HIT: LimbFlags = LimbFlags(sys::MFP_FLAG_SIDE_HIT);
    /// solve_leg: the solved ankle is within 1/1024 m of ik_position.
    pub const REACHED: LimbFlags = LimbFlags(sys::MFP_FLAG_REACHED);

    /// The bits.
    pub const fn bits(self) -> i32 {
        self.0
    }

    /// Whether every bit of `other` is set.
    pub const fn contains(self, other: LimbFlags) -> bool {
        self.0 & other.0 == other.0
    }
}

/// One limb's result (`mfp_limb_output`). `Default` is all zero, what an
/// absent limb gets.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LimbOutput {
    /// The final ankle, blended FK <-> placed by ik_weight.
    pub ik_position: Vec3,
    /// The final foot rotation: ground delta * FK rotation, blended likewise.
    pub ik_rotation: Quat,
    /// The knee (or elbow) hint.
    pub hint_position: Vec3,
    /// 0 = FK .. 1 = placed.
    pub ik_weight: Fixed,
    /// Plant blend weight * plantedness, 0..1.
    pub plant_weight: Fixed,
    /// What happened this step.
    pub flags: LimbFlags,
    /// The last foot-ray contact (held while the ray misses).
    pub contact_point: Vec3,
    /// Its unit normal, facing up the ray.
    pub contact_normal: Vec3,
    /// solve_leg: world delta, left-multiplied, for the thigh.
    pub thigh_rotation: Quat,
    /// solve_leg: world delta, left-multiplied, for the calf.
    pub calf_rotation: Quat,
    /// solve_leg: the solved knee (else the FK knee).
    pub knee_solved: Vec3,
}

impl LimbOutput {
    /// Every field zero (rotations included: they are not identities).
    pub const ZERO: LimbOutput = LimbOutput {
        ik_position: Vec3::ZERO,
        ik_rotation: Quat::ZERO,
        hint_position: Vec3::ZERO,
        ik_weight: Fixed::ZERO,
        plant_weight: Fixed::ZERO,
        flags: LimbFlags(0),
        contact_point: Vec3::ZERO,
        contact_normal: Vec3::ZERO,
        thigh_rotation: Quat::ZERO,
        calf_rotation: Quat::ZERO,
        knee_solved: Vec3::ZERO,
    };
}

impl Default for LimbOutput {
    fn default() -> LimbOutput {
        LimbOutput::ZERO
    }
}

/// One step's output (`mfp_frame_output`); absent limbs are zeroed.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameOutput {
    struct_size: u32,
    /// Add to the hips, along a foot's up vector.
    pub pelvis_offset: Vec3,
    /// Indexed by limb id.
    pub limbs: [LimbOutput; 4],
    /// 2.0. The body's turn toward the ground under its grounded limbs
    /// ([`crate::PelvisDef::align_body`]): a world-space delta to left-multiply onto the
    /// pelvis/spine root, turning it about the input's root_position. The identity unless
    /// align_body. The leg solve's thigh and calf rotations already include it.
    pub body_rotation: Quat,
}

impl FrameOutput {
    /// All zero but for the hidden struct_size (what `step_many` outputs
    /// should start as).
    pub fn new() -> FrameOutput {
        FrameOutput {
            struct_size: core::mem::size_of::<FrameOutput>() as u32,
            pelvis_offset: Vec3::ZERO,
            limbs: [LimbOutput::ZERO; 4],
            body_rotation: Quat::ZERO,
        }
    }

    /// The output of `limb`.
    pub fn limb(&self, limb: Limb) -> &LimbOutput {
        &self.limbs[limb.index()]
    }

    pub(crate) fn as_raw_mut(&mut self) -> *mut sys::mfp_frame_output {
        (self as *mut FrameOutput).cast()
    }
}

impl Default for FrameOutput {
    fn default() -> FrameOutput {
        FrameOutput::new()
    }
}

/// A ray of the last step, for drawing (`mfp_debug_ray`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DebugRay {
    /// The ray origin.
    pub from: Vec3,
    /// origin + direction * max_distance.
    pub to: Vec3,
    /// The hit, or `to` on a miss.
    pub hit_point: Vec3,
    /// 0/1.
    pub hit: i32,
    /// The limb id.
    pub limb: i32,
    /// The ray kind (`MFP_RAY_*`).
    pub kind: i32,
    /// `MFP_DEBUG_RGBA_*` by kind.
    pub rgba: u32,
}
