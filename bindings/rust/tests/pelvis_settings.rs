//! ABI 2.0's five pelvis settings (max_offset .. align_limit): their defaults, a round trip
//! through the library, bad values refused without a change, and the offset cap held to the
//! legs' geometry.
mod common;

use mfp::{CharacterDef, Context, Error, Fixed, Limb, LimbDef, PelvisDef};

#[test]
fn the_new_settings_default_to_1x() {
    // mfp.h: no cap, 1.x's 0.15 s ease, no alignment (90 deg/s and 30 deg once on).
    let d = PelvisDef::default();
    assert_eq!(d.max_offset, Fixed::ZERO);
    assert_eq!(d.damp_time, Fixed::from_f64(0.15));
    assert!(!d.align_body);
    assert_eq!(d.align_speed, Fixed::from_int(90));
    assert_eq!(d.align_limit, Fixed::from_int(30));
    assert_eq!(CharacterDef::default().pelvis, d, "a character's default pelvis");
}

fn tuned() -> PelvisDef {
    PelvisDef {
        max_offset: Fixed::from_f64(0.05),
        damp_time: Fixed::from_f64(0.4),
        align_body: true,
        align_speed: Fixed::from_int(45),
        align_limit: Fixed::from_int(12),
        ..PelvisDef::default()
    }
}

#[test]
fn the_new_settings_round_trip() {
    let ground = common::floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&CharacterDef { pelvis: tuned(), ..common::biped() }).unwrap();
    assert_eq!(ch.pelvis_def(), Ok(tuned()), "set at creation");
    let retuned = PelvisDef { align_body: false, damp_time: Fixed::ZERO, ..tuned() };
    ch.set_pelvis_def(&retuned).unwrap();
    assert_eq!(ch.pelvis_def(), Ok(retuned), "set at run time");
    assert_eq!(tuned().to_raw().align_body, 1, "the C value of true");
}

#[test]
fn bad_new_settings_are_refused() {
    let ground = common::floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&common::biped()).unwrap();
    let before = ch.pelvis_def().unwrap();
    let base = tuned();
    let past = |limit: i32| Fixed::from_int(limit) + Fixed::from_raw(1);
    // Each range is its own field's: 91 degrees is a fine speed but not a limit.
    let cases = [
        (PelvisDef { max_offset: Fixed::from_raw(-1), ..base }, "negative max_offset"),
        (PelvisDef { max_offset: past(mfp::sys::MFP_MAX_LENGTH), ..base }, "max_offset past MFP_MAX_LENGTH"),
        (PelvisDef { damp_time: Fixed::from_raw(-1), ..base }, "negative damp_time"),
        (PelvisDef { align_speed: Fixed::from_raw(-1), ..base }, "negative align_speed"),
        (PelvisDef { align_speed: past(3600), ..base }, "align_speed past 3600"),
        (PelvisDef { align_limit: Fixed::from_raw(-1), ..base }, "negative align_limit"),
        (PelvisDef { align_limit: past(90), ..base }, "align_limit past 90"),
    ];
    for (bad, what) in cases {
        assert_eq!(ch.set_pelvis_def(&bad), Err(Error::Range), "{what}");
        assert_eq!(ch.pelvis_def(), Ok(before), "{what}: unchanged");
    }
    let edges = PelvisDef { align_speed: Fixed::from_int(3600), align_limit: Fixed::from_int(90), ..base };
    assert_eq!(ch.set_pelvis_def(&edges), Ok(()), "3600 deg/s and 90 deg are in range");
    assert_eq!(ch.set_pelvis_def(&PelvisDef { align_speed: Fixed::from_int(91), ..base }), Ok(()));
    // A flag the safe type cannot hold, as the library would refuse it.
    let mut raw = base.to_raw();
    raw.align_body = 2;
    assert_eq!(PelvisDef::try_from(raw), Err(Error::InvalidArg), "align_body 2");
}

/// The pelvis offset after a second of standing with the feet 5 cm over the floor, instant IK
/// fades, legs at most 0.85 m: each placed ankle is 0.1 above the floor and 0.95 below its hip,
/// so the pelvis must come down 0.1 m (straight down: the legs are vertical).
fn settled_pelvis_offset(pelvis: PelvisDef) -> mfp::Vec3 {
    let ground = common::floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let limbs = [Limb::LeftFoot, Limb::RightFoot].map(|l| LimbDef { transition_time: Fixed::ZERO, ..LimbDef::new(l) });
    let pelvis = PelvisDef { adjust_vertically: true, max_leg_length: Fixed::from_f64(0.85), ..pelvis };
    let mut ch = ctx.create_character(&CharacterDef { pelvis, ..CharacterDef::new(limbs.to_vec()) }).unwrap();
    let input = common::standing(0.05);
    (0..60).map(|_| ch.step(&input).unwrap()).last().unwrap().pelvis_offset
}

#[test]
fn max_offset_caps_the_pelvis_offset() {
    let tolerance = 4; // raw units: the leg-length solve's rounding
    let free = settled_pelvis_offset(PelvisDef::default());
    assert!((free.y - Fixed::from_f64(-0.1)).raw().abs() <= tolerance, "uncapped: down 0.1 m, got {free:?}");
    let capped = settled_pelvis_offset(PelvisDef { max_offset: Fixed::from_f64(0.04), ..PelvisDef::default() });
    assert_eq!((capped.x, capped.z), (Fixed::ZERO, Fixed::ZERO), "straight down");
    assert!(capped.y >= Fixed::from_f64(-0.04), "at most 4 cm: {capped:?}");
    assert!((capped.y - Fixed::from_f64(-0.04)).raw().abs() <= tolerance, "held at the cap: {capped:?}");
}
