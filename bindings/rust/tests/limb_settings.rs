//! ABI 2.0's six limb settings (foot_radius .. transition_curve): their
//! defaults, a round trip through the library, and bad values refused
//! without a change.
mod common;

use mfp::{Context, Error, Fixed, Limb, LimbDef, TransitionCurve};

#[test]
fn the_new_settings_default_to_zero() {
    // mfp.h: thin rays, no smoothing, Mec's sole, no speed release, linear fades.
    for limb in Limb::ALL {
        let d = LimbDef::new(limb);
        assert_eq!(d.foot_radius, Fixed::ZERO, "{limb:?}");
        assert_eq!(d.height_smoothing_time, Fixed::ZERO, "{limb:?}");
        assert_eq!(d.rotation_smoothing_time, Fixed::ZERO, "{limb:?}");
        assert!(!d.sole_on_slope, "{limb:?}");
        assert_eq!(d.disable_plant_speed, Fixed::ZERO, "{limb:?}");
        assert_eq!(d.transition_curve, TransitionCurve::Linear, "{limb:?}");
        let raw = d.to_raw();
        let fields = [raw.foot_radius, raw.height_smoothing_time, raw.rotation_smoothing_time];
        assert_eq!(fields, [0; 3], "{limb:?}: raw");
        assert_eq!([raw.sole_on_slope, raw.disable_plant_speed, raw.transition_curve], [0; 3], "{limb:?}: raw");
    }
}

fn tuned(limb: Limb) -> LimbDef {
    LimbDef {
        foot_radius: Fixed::from_f64(0.03),
        height_smoothing_time: Fixed::from_f64(0.1),
        rotation_smoothing_time: Fixed::from_f64(0.15),
        sole_on_slope: true,
        disable_plant_speed: Fixed::from_f64(2.5),
        transition_curve: TransitionCurve::Smoothstep,
        ..LimbDef::new(limb)
    }
}

#[test]
fn the_new_settings_round_trip() {
    let ground = common::floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let def = mfp::CharacterDef::new(vec![tuned(Limb::LeftFoot), LimbDef::new(Limb::RightFoot)]);
    let mut ch = ctx.create_character(&def).unwrap();
    assert_eq!(ch.limb_def(Limb::LeftFoot), Ok(tuned(Limb::LeftFoot)), "set at creation");
    ch.set_limb_def(&tuned(Limb::RightFoot)).unwrap();
    assert_eq!(ch.limb_def(Limb::RightFoot), Ok(tuned(Limb::RightFoot)), "set at run time");
    let raw = tuned(Limb::LeftFoot).to_raw();
    assert_eq!((raw.sole_on_slope, raw.transition_curve), (1, 1), "the C values of true and Smoothstep");
}

#[test]
fn bad_new_settings_are_refused() {
    let ground = common::floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&common::biped()).unwrap();
    let before = ch.limb_def(Limb::LeftFoot).unwrap();
    let base = tuned(Limb::LeftFoot);
    let cases = [
        (LimbDef { foot_radius: base.foot_height + Fixed::from_raw(1), ..base }, "foot_radius above foot_height"),
        (LimbDef { height_smoothing_time: Fixed::from_f64(-0.1), ..base }, "negative height_smoothing_time"),
        (LimbDef { rotation_smoothing_time: Fixed::from_f64(-0.1), ..base }, "negative rotation_smoothing_time"),
        (LimbDef { disable_plant_speed: Fixed::from_f64(-1.0), ..base }, "negative disable_plant_speed"),
    ];
    for (bad, what) in cases {
        assert_eq!(ch.set_limb_def(&bad), Err(Error::Range), "{what}");
        assert_eq!(ch.limb_def(Limb::LeftFoot), Ok(before), "{what}: unchanged");
    }
    // Values the safe types cannot hold, as the library would refuse them.
    let mut raw = base.to_raw();
    raw.sole_on_slope = 2;
    assert_eq!(LimbDef::try_from(raw), Err(Error::InvalidArg), "sole_on_slope 2");
    raw = base.to_raw();
    raw.transition_curve = 2;
    assert_eq!(LimbDef::try_from(raw), Err(Error::InvalidArg), "transition_curve 2");
    assert_eq!(TransitionCurve::try_from(1), Ok(TransitionCurve::Smoothstep));
}
