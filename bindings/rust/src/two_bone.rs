//! The closed-form two-bone IK solver on its own.
use crate::error::{check, Result};
use crate::sys;
use crate::{Fixed, Quat, Vec3};

/// A chain to solve (`mfp_two_bone_input`): hip -> knee -> ankle, or
/// shoulder -> elbow -> wrist. Every point within 64 m of the hip.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TwoBoneInput {
    /// The current hip.
    pub hip: Vec3,
    /// The current knee.
    pub knee: Vec3,
    /// The current ankle.
    pub ankle: Vec3,
    /// Where the ankle should go.
    pub target: Vec3,
    /// The knee bends toward it.
    pub hint: Vec3,
    /// 0 off .. 1: removes the knee pop at full extension.
    pub soften: Fixed,
}

/// The solved chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TwoBoneOutput {
    /// World-space delta for hip->knee, left-multiplied.
    pub upper_rotation: Quat,
    /// World-space delta for knee->ankle, left-multiplied.
    pub lower_rotation: Quat,
    /// The solved knee.
    pub knee: Vec3,
    /// The solved ankle.
    pub ankle: Vec3,
    /// The ankle is within 1/1024 m of the target.
    pub reached: bool,
}

/// Solves a two-bone chain by the law of cosines (`mfp_solve_two_bone`):
/// [`crate::Error::Range`] for a point or soften out of range,
/// [`crate::Error::InvalidArg`] for a bone of zero length.
///
/// ```
/// use mfp::{solve_two_bone, TwoBoneInput, Vec3};
/// let leg = TwoBoneInput {
///     hip: Vec3::from_f64(0.0, 1.0, 0.0),
///     knee: Vec3::from_f64(0.0, 0.5, 0.1),
///     ankle: Vec3::from_f64(0.0, 0.0, 0.0),
///     target: Vec3::from_f64(0.0, 0.2, 0.1),
///     hint: Vec3::from_f64(0.0, 0.5, 1.0),
///     ..Default::default()
/// };
/// let solved = solve_two_bone(&leg)?;
/// assert!(solved.reached);
/// # Ok::<(), mfp::Error>(())
/// ```
pub fn solve_two_bone(input: &TwoBoneInput) -> Result<TwoBoneOutput> {
    let mut out = sys::mfp_two_bone_output::default();
    // SAFETY: TwoBoneInput has the layout of mfp_two_bone_input (tests/layout.rs).
    check(unsafe { sys::mfp_solve_two_bone((input as *const TwoBoneInput).cast(), &mut out) })?;
    Ok(TwoBoneOutput {
        upper_rotation: out.upper_rotation.into(),
        lower_rotation: out.lower_rotation.into(),
        knee: out.knee.into(),
        ankle: out.ankle.into(),
        reached: out.reached != 0,
    })
}
