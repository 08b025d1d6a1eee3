//! `PelvisDef` and `CharacterDef`, with the library's defaults.
use crate::error::{Error, Result};
use crate::limb_def::{flag, LimbDef};
use crate::sys;
use crate::Fixed;

/// The pelvis adjustment (mfp.h: `mfp_pelvis_def`, whose comment gives the rule). `Default` is the library's
/// (`mfp_pelvis_def_default`): off, max 1.0, min 0.2, 1 m/s.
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
