//! `PelvisDef` and `CharacterDef`, with the library's defaults.
use crate::error::{Error, Result};
use crate::limb_def::{flag, LimbDef};
use crate::sys;
use crate::Fixed;

/// The pelvis adjustment and the body alignment (mfp.h: `mfp_pelvis_def`, whose comments give
/// the rules). `Default` is the library's (`mfp_pelvis_def_default`): off, max 1.0, min 0.2,
/// 1 m/s, no offset cap, a 0.15 s damp, no body alignment (90 deg/s, 30 deg when on): 1.x's pelvis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PelvisDef {
    /// Move the pelvis along up to keep the feet reachable (default off).
    pub adjust_vertically: bool,
    /// Ease in near the target (default off).
    pub damp: bool,
    /// Default 1.0: hip to ankle at full stretch; 0 < max <= 64.
    pub max_leg_length: Fixed,
    /// Default 0.2; 0 <= min <= max.
    pub min_leg_length: Fixed,
    /// m/s, default 1.0.
    pub adjust_speed: Fixed,
    /// Metres, 0..MFP_MAX_LENGTH, default 0 (no cap). Above 0, the pelvis target and the applied
    /// offset are both shortened to at most this length.
    pub max_offset: Fixed,
    /// Seconds, 0..MFP_MAX_LENGTH, default 0.15 (1.x's fixed ease time): with `damp`, each step
    /// covers at most the remaining distance * dt / damp_time; 0: no ease.
    pub damp_time: Fixed,
    /// Default off: compute [`crate::FrameOutput::body_rotation`], the shortest turn of the
    /// grounded limbs' mean up onto the normal of the ground under them (the identity unless at
    /// least three limbs are grounded, among them a hand, a foot, a left and a right limb: a
    /// biped stays upright). Off: the identity at once.
    pub align_body: bool,
    /// Degrees per second, 0..3600, default 90: the body rotation turns toward its target by at
    /// most align_speed * dt a step, and snaps to it when closer.
    pub align_speed: Fixed,
    /// Degrees, 0..90, default 30: the body rotation's largest angle from the identity.
    pub align_limit: Fixed,
}

impl PelvisDef {
    /// The C struct, struct_size set.
    pub fn to_raw(&self) -> sys::mfp_pelvis_def {
        sys::mfp_pelvis_def {
            struct_size: core::mem::size_of::<sys::mfp_pelvis_def>() as u32,
            adjust_vertically: self.adjust_vertically as i32,
            damp: self.damp as i32,
            max_leg_length: self.max_leg_length.raw(),
            min_leg_length: self.min_leg_length.raw(),
            adjust_speed: self.adjust_speed.raw(),
            max_offset: self.max_offset.raw(),
            damp_time: self.damp_time.raw(),
            align_body: self.align_body as i32,
            align_speed: self.align_speed.raw(),
            align_limit: self.align_limit.raw(),
        }
    }
}

impl Default for PelvisDef {
    fn default() -> PelvisDef {
        let mut raw = sys::mfp_pelvis_def::default();
        // SAFETY: raw is a valid, writable mfp_pelvis_def.
        unsafe { sys::mfp_pelvis_def_default(&mut raw) };
        PelvisDef::try_from(raw).expect("the library's defaults are valid")
    }
}

impl TryFrom<sys::mfp_pelvis_def> for PelvisDef {
    type Error = Error;
    /// [`Error::InvalidArg`] for a flag other than 0/1.
    fn try_from(d: sys::mfp_pelvis_def) -> Result<PelvisDef> {
        Ok(PelvisDef {
            adjust_vertically: flag(d.adjust_vertically)?,
            damp: flag(d.damp)?,
            max_leg_length: Fixed::from_raw(d.max_leg_length),
            min_leg_length: Fixed::from_raw(d.min_leg_length),
            adjust_speed: Fixed::from_raw(d.adjust_speed),
            max_offset: Fixed::from_raw(d.max_offset),
            damp_time: Fixed::from_raw(d.damp_time),
            align_body: flag(d.align_body)?,
            align_speed: Fixed::from_raw(d.align_speed),
            align_limit: Fixed::from_raw(d.align_limit),
        })
    }
}

/// What a character is made of: 1 to 4 limbs with distinct ids, a pelvis
/// and a layer mask. `Default` is the library's (`mfp_character_def_default`)
/// with no limbs, which must then be added.
///
/// ```
/// use mfp::{CharacterDef, Limb, LimbDef};
/// let def = CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot), LimbDef::new(Limb::RightFoot)]);
/// assert_eq!(def.layer_mask, u32::MAX);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CharacterDef {
    /// Carried on every ray; default all layers.
    pub layer_mask: u32,
    /// The pelvis adjustment.
    pub pelvis: PelvisDef,
    /// The limbs, copied at creation.
    pub limbs: Vec<LimbDef>,
}

impl CharacterDef {
    /// The defaults with these limbs.
    pub fn new(limbs: Vec<LimbDef>) -> CharacterDef {
        CharacterDef { limbs, ..CharacterDef::default() }
    }
}

impl Default for CharacterDef {
    fn default() -> CharacterDef {
        // SAFETY: mfp_character_def_default only writes the struct; the
        // zeroed pointers are valid values (NULL).
        let raw = unsafe {
            let mut raw: sys::mfp_character_def = core::mem::zeroed();
            sys::mfp_character_def_default(&mut raw);
            raw
        };
        CharacterDef { layer_mask: raw.layer_mask, pelvis: PelvisDef::default(), limbs: Vec::new() }
    }
}
