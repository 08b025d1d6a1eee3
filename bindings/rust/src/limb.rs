//! Limb ids, ray kinds and fade curves.
use crate::error::Error;
use crate::sys;

/// A limb id (`MFP_LIMB_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(i32)]
pub enum Limb {
    /// MFP_LIMB_LEFT_FOOT.
    LeftFoot = sys::MFP_LIMB_LEFT_FOOT,
    /// MFP_LIMB_RIGHT_FOOT.
    RightFoot = sys::MFP_LIMB_RIGHT_FOOT,
    /// MFP_LIMB_LEFT_HAND.
    LeftHand = sys::MFP_LIMB_LEFT_HAND,
    /// MFP_LIMB_RIGHT_HAND.
    RightHand = sys::MFP_LIMB_RIGHT_HAND,
}

impl Limb {
    /// Every limb, in id order.
    pub const ALL: [Limb; 4] = [Limb::LeftFoot, Limb::RightFoot, Limb::LeftHand, Limb::RightHand];

    /// The C id.
    pub const fn id(self) -> i32 {
        self as i32
    }

    /// The index into per-limb arrays (`FrameInput::limbs`, ...).
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl TryFrom<i32> for Limb {
    type Error = Error;
    /// [`Error::InvalidArg`] for an id outside 0..4, as the library reports it.
    fn try_from(id: i32) -> Result<Limb, Error> {
        usize::try_from(id).ok().and_then(|i| Limb::ALL.get(i).copied()).ok_or(Error::InvalidArg)
    }
}

/// Which of a limb's rays (`MFP_RAY_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum RayKind {
    /// MFP_RAY_FOOT: from above the ankle, the contact.
    Foot = sys::MFP_RAY_FOOT,
    /// MFP_RAY_TOE: from above the toe, pitch.
    Toe = sys::MFP_RAY_TOE,
    /// MFP_RAY_SIDE: from above the heel corner, roll.
    Side = sys::MFP_RAY_SIDE,
}

impl TryFrom<i32> for RayKind {
    type Error = Error;
    /// [`Error::InvalidArg`] for an unknown kind.
    fn try_from(id: i32) -> Result<RayKind, Error> {
        match id {
            sys::MFP_RAY_FOOT => Ok(RayKind::Foot),
            sys::MFP_RAY_TOE => Ok(RayKind::Toe),
            sys::MFP_RAY_SIDE => Ok(RayKind::Side),
            _ => Err(Error::InvalidArg),
        }
    }
}

/// The shape of a limb's IK <-> FK fades (`LimbDef::transition_curve`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum TransitionCurve {
    /// 0, the default: the weight moves linearly over transition_time (Mec).
    #[default]
    Linear = 0,
    /// 1: the same weight w eased by a smoothstep, 3w^2 - 2w^3.
    Smoothstep = 1,
}

impl TryFrom<i32> for TransitionCurve {
    type Error = Error;
    /// [`Error::InvalidArg`] for anything but 0 or 1, as the library reports it.
    fn try_from(id: i32) -> Result<TransitionCurve, Error> {
        match id {
            0 => Ok(TransitionCurve::Linear),
            1 => Ok(TransitionCurve::Smoothstep),
            _ => Err(Error::InvalidArg),
        }
    }
}
