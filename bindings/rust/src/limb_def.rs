//! `LimbDef`, one limb's tuning, with the library's defaults.
use crate::error::{Error, Result};
use crate::limb::{Limb, TransitionCurve};
use crate::sys;
use crate::{Fixed, Vec3};

/// One limb's definition. [`LimbDef::new`] gives the library's defaults
/// (`mfp_limb_def_default`); change fields with struct update syntax:
///
/// ```
/// use mfp::{Fixed, Limb, LimbDef};
/// let left = LimbDef { foot_height: Fixed::from_f64(0.08), ..LimbDef::new(Limb::LeftFoot) };
/// assert_eq!(left.foot_length, Fixed::from_f64(0.22)); // a library default
/// ```
///
/// Ranges are checked by the library when the definition is used (see mfp.h).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LimbDef {
    /// Which limb.
    pub limb: Limb,
    /// Plant at touch-down (default on).
    pub plant_foot: bool,
    /// Metres, default 0.30: release distance in the plane normal to up.
    pub disable_plant_distance: Fixed,
    /// Degrees, default 60: release yaw, 0..180.
    pub disable_plant_angle: Fixed,
    /// Reference-pose foot forward, default (0,0,1); non-zero.
    pub forward: Vec3,
    /// Default (0,1,0); any non-zero direction.
    pub up: Vec3,
    /// Default 0, in the root's frame, added to the knee hint.
    pub ik_hint_offset: Vec3,
    /// Default 0.5: rays start this far above the FK foot along up.
    pub foot_offset_distance: Fixed,
    /// Default 0.22: ankle to toe ray; > 0.
    pub foot_length: Fixed,
    /// Default 0.05: ankle to side ray; > 0.
    pub foot_half_width: Fixed,
    /// Default 0.1: ankle above the contact.
    pub foot_height: Fixed,
    /// Degrees, default 45: max pitch and roll, 0..89.
    pub foot_rotation_limit: Fixed,
    /// Seconds, default 0.2: IK <-> FK fade.
    pub transition_time: Fixed,
    /// Default 0: added to every ray's length.
    pub extra_ray_distance: Fixed,
    /// Default off: choose extra_ray_distance_min/max per step.
    pub auto_extra_ray_distance: bool,
    /// Default 0.1: foot within this of the root along up -> max.
    pub foot_ground_threshold: Fixed,
    /// Default 0.
    pub extra_ray_distance_min: Fixed,
    /// Default 2; >= extra_ray_distance_min.
    pub extra_ray_distance_max: Fixed,
    /// Default off: keep this limb's rays for `Character::debug_rays`.
    pub debug_rays: bool,
    /// Default off: solve the leg in each step.
    pub solve_leg: bool,
    /// 0..1, default 0 (off): the leg solve's soften.
    pub leg_soften: Fixed,
    /// Metres, 0..foot_height, default 0 (thin rays). Above 0, each of the
    /// limb's rays is a sphere of this radius ([`crate::Ray::radius`]), so a
    /// foot does not fall through a grate or snag on an edge; the ankle rests
    /// foot_height above where the sphere stopped.
    pub foot_radius: Fixed,
    /// Seconds, 0..MFP_MAX_LENGTH, default 0 (off). The placed ankle's height
    /// closes on this step's placement by min(1, dt / T) of the way each step,
    /// so a step onto a stair lip eases in instead of popping.
    pub height_smoothing_time: Fixed,
    /// Seconds, 0..MFP_MAX_LENGTH, default 0 (off). The same for the placed
    /// rotation (a normalised lerp by min(1, dt / T)).
    pub rotation_smoothing_time: Fixed,
    /// Default off (Mec: contact + up * foot_height, which sinks the heel on a
    /// slope by foot_height * (1 - cos slope)). On: the tilted sole rests on
    /// the ground, within 1 mm on a plane at any slope within foot_rotation_limit.
    pub sole_on_slope: bool,
    /// Metres per second, 0..MFP_MAX_LENGTH, default 0 (off). A plant also
    /// ends when the FK ankle moves faster than this in the plane normal to up.
    pub disable_plant_speed: Fixed,
    /// Default [`TransitionCurve::Linear`]: the shape of the IK <-> FK fades.
    pub transition_curve: TransitionCurve,
}

impl LimbDef {
    /// The library's defaults for `limb`.
    pub fn new(limb: Limb) -> LimbDef {
        let mut raw = sys::mfp_limb_def::default();
        // SAFETY: raw is a valid, writable mfp_limb_def.
        unsafe { sys::mfp_limb_def_default(&mut raw, limb.id()) };
        LimbDef::try_from(raw).expect("the library's defaults are valid")
    }

    /// The C struct, struct_size set.
    pub fn to_raw(&self) -> sys::mfp_limb_def {
        sys::mfp_limb_def {
            struct_size: core::mem::size_of::<sys::mfp_limb_def>() as u32,
            limb: self.limb.id(),
            plant_foot: self.plant_foot as i32,
            disable_plant_distance: self.disable_plant_distance.raw(),
            disable_plant_angle: self.disable_plant_angle.raw(),
            forward: self.forward.into(),
            up: self.up.into(),
            ik_hint_offset: self.ik_hint_offset.into(),
            foot_offset_distance: self.foot_offset_distance.raw(),
            foot_length: self.foot_length.raw(),
            foot_half_width: self.foot_half_width.raw(),
            foot_height: self.foot_height.raw(),
            foot_rotation_limit: self.foot_rotation_limit.raw(),
            transition_time: self.transition_time.raw(),
            extra_ray_distance: self.extra_ray_distance.raw(),
            auto_extra_ray_distance: self.auto_extra_ray_distance as i32,
            foot_ground_threshold: self.foot_ground_threshold.raw(),
            extra_ray_distance_min: self.extra_ray_distance_min.raw(),
            extra_ray_distance_max: self.extra_ray_distance_max.raw(),
            debug_rays: self.debug_rays as i32,
            solve_leg: self.solve_leg as i32,
            leg_soften: self.leg_soften.raw(),
            foot_radius: self.foot_radius.raw(),
            height_smoothing_time: self.height_smoothing_time.raw(),
            rotation_smoothing_time: self.rotation_smoothing_time.raw(),
            sole_on_slope: self.sole_on_slope as i32,
            disable_plant_speed: self.disable_plant_speed.raw(),
            transition_curve: self.transition_curve as i32,
        }
    }
}

impl Default for LimbDef {
    /// The library's defaults for the left foot.
    fn default() -> LimbDef {
        LimbDef::new(Limb::LeftFoot)
    }
}

/// A 0/1 flag; anything else is not a flag.
pub(crate) fn flag(v: i32) -> Result<bool> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(Error::InvalidArg),
    }
}

impl TryFrom<sys::mfp_limb_def> for LimbDef {
    type Error = Error;
    /// [`Error::InvalidArg`] for an unknown limb id, a flag other than 0/1 or
    /// an unknown transition curve (what the library would say); struct_size
    /// is ignored.
    fn try_from(d: sys::mfp_limb_def) -> Result<LimbDef> {
        Ok(LimbDef {
            limb: Limb::try_from(d.limb)?,
            plant_foot: flag(d.plant_foot)?,
            disable_plant_distance: Fixed::from_raw(d.disable_plant_distance),
            disable_plant_angle: Fixed::from_raw(d.disable_plant_angle),
            forward: d.forward.into(),
            up: d.up.into(),
            ik_hint_offset: d.ik_hint_offset.into(),
            foot_offset_distance: Fixed::from_raw(d.foot_offset_distance),
            foot_length: Fixed::from_raw(d.foot_length),
            foot_half_width: Fixed::from_raw(d.foot_half_width),
            foot_height: Fixed::from_raw(d.foot_height),
            foot_rotation_limit: Fixed::from_raw(d.foot_rotation_limit),
            transition_time: Fixed::from_raw(d.transition_time),
            extra_ray_distance: Fixed::from_raw(d.extra_ray_distance),
            auto_extra_ray_distance: flag(d.auto_extra_ray_distance)?,
            foot_ground_threshold: Fixed::from_raw(d.foot_ground_threshold),
            extra_ray_distance_min: Fixed::from_raw(d.extra_ray_distance_min),
            extra_ray_distance_max: Fixed::from_raw(d.extra_ray_distance_max),
            debug_rays: flag(d.debug_rays)?,
            solve_leg: flag(d.solve_leg)?,
            leg_soften: Fixed::from_raw(d.leg_soften),
            foot_radius: Fixed::from_raw(d.foot_radius),
            height_smoothing_time: Fixed::from_raw(d.height_smoothing_time),
            rotation_smoothing_time: Fixed::from_raw(d.rotation_smoothing_time),
            sole_on_slope: flag(d.sole_on_slope)?,
            disable_plant_speed: Fixed::from_raw(d.disable_plant_speed),
            transition_curve: TransitionCurve::try_from(d.transition_curve)?,
        })
    }
}
