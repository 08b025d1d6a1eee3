//! Every error path returns the exact Error (status) and changes nothing.
mod common;

use std::sync::atomic::{AtomicBool, Ordering::Relaxed};

use common::{biped, floor, standing, warm};
use mfp::{
    solve_two_bone, Context, DebugRay, Error, Fixed, FrameInput, FrameOutput, Hit, Limb, LimbDef, Ray,
    RaycastError, TwoBoneInput, Vec3,
};

#[test]
fn a_limb_the_character_lacks_or_an_unknown_id() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    warm(&mut ch);
    let before = ch.state_hash().unwrap();
    assert_eq!(ch.set_limb_active(Limb::LeftHand, false), Err(Error::NoLimb));
    assert_eq!(ch.set_plant_blend_weight(Limb::RightHand, Fixed::ONE), Err(Error::NoLimb));
    assert_eq!(ch.plant_blend_weight(Limb::LeftHand), Err(Error::NoLimb));
    assert_eq!(ch.limb_def(Limb::LeftHand), Err(Error::NoLimb));
    assert_eq!(ch.state_hash().unwrap(), before);
    // An id outside 0..4 cannot reach the library: it fails as the library would.
    assert_eq!(Limb::try_from(4), Err(Error::InvalidArg));
    assert_eq!(Limb::try_from(-1), Err(Error::InvalidArg));
    assert_eq!(Limb::try_from(3), Ok(Limb::RightHand));
    let mut raw = LimbDef::new(Limb::LeftFoot).to_raw();
    raw.limb = 7;
    assert_eq!(LimbDef::try_from(raw), Err(Error::InvalidArg));
}

#[test]
fn an_out_of_range_limb_definition() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    warm(&mut ch);
    let (before, def_before) = (ch.state_hash().unwrap(), ch.limb_def(Limb::LeftFoot).unwrap());
    let bad = LimbDef { foot_rotation_limit: Fixed::from_int(90), ..def_before };
    assert_eq!(ch.set_limb_def(&bad), Err(Error::Range));
    let negative = LimbDef { transition_time: Fixed::from_f64(-0.1), ..def_before };
    assert_eq!(ch.set_limb_def(&negative), Err(Error::Range));
    assert_eq!(ch.state_hash().unwrap(), before);
    assert_eq!(ch.limb_def(Limb::LeftFoot).unwrap(), def_before);
    let mut def = biped();
    def.limbs[1] = LimbDef { foot_rotation_limit: Fixed::from_int(90), ..LimbDef::new(Limb::RightFoot) };
    assert_eq!(ctx.create_character(&def).err(), Some(Error::Range));
    def.limbs[1] = LimbDef::new(Limb::LeftFoot); // a duplicate limb
    assert_eq!(ctx.create_character(&def).err(), Some(Error::InvalidArg));
}

#[test]
fn a_corrupt_state_buffer() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    warm(&mut ch);
    let before = ch.state_hash().unwrap();
    let state = ch.save_state().unwrap();
    assert_eq!(state.len(), ch.state_size().unwrap());
    let mut flipped = state.clone();
    flipped[state.len() / 2] ^= 0x01;
    assert_eq!(ch.load_state(&flipped), Err(Error::BadState));
    assert_eq!(ch.load_state(&state[..state.len() - 1]), Err(Error::BadState));
    assert_eq!(ch.load_state(&[]), Err(Error::BadState));
    assert_eq!(ch.state_hash().unwrap(), before);
    ch.load_state(&state).unwrap(); // the intact bytes load
    assert_eq!(ch.state_hash().unwrap(), before);
}

#[test]
fn a_too_small_buffer() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let def = mfp::CharacterDef::new(vec![LimbDef { debug_rays: true, ..LimbDef::new(Limb::LeftFoot) }]);
    let mut ch = ctx.create_character(&def).unwrap();
    warm(&mut ch);
    let before = ch.state_hash().unwrap();
    let mut small = [0u8; 16];
    assert_eq!(ch.save_state_into(&mut small), Err(Error::BufferTooSmall));
    assert_eq!(small, [0u8; 16], "nothing written");
    let rays = ch.debug_ray_count().unwrap();
    assert_eq!(rays, 6, "foot, toe and side rays, from the FK pose and from the plant");
    let mut five = [DebugRay::default(); 5];
    assert_eq!(ch.debug_rays_into(&mut five), Err(Error::BufferTooSmall));
    assert_eq!(five, [DebugRay::default(); 5], "nothing written");
    let all = ch.debug_rays().unwrap();
    assert_eq!(all.len(), 6);
    assert_eq!(all[0].rgba, mfp::sys::MFP_DEBUG_RGBA_FOOT);
    assert_eq!(ch.state_hash().unwrap(), before);
}

#[test]
fn a_failing_raycaster_gives_callback_error() {
    let fail = AtomicBool::new(false); // the stored raycaster must be Send
    let ground = floor(0.0);
    let ctx = Context::new(|rays: &[Ray], hits: &mut [Hit]| {
        if fail.load(Relaxed) {
            return Err(RaycastError::with_code(7).unwrap());
        }
        ground.raycast(rays, hits);
        Ok(())
    })
    .unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    warm(&mut ch);
    let before = ch.state_hash().unwrap();
    fail.store(true, Relaxed);
    assert_eq!(ch.step(&standing(0.05)), Err(Error::Callback));
    let mut other = ctx.create_character(&biped()).unwrap();
    let inputs = [standing(0.05), standing(0.05)];
    let mut outputs = [FrameOutput::new(); 2];
    assert_eq!(ctx.step_many(&mut [&mut ch, &mut other], &inputs, &mut outputs), Err(Error::Callback));
    assert_eq!(outputs, [FrameOutput::new(); 2], "no output changes");
    assert_eq!(ch.state_hash().unwrap(), before);
    fail.store(false, Relaxed);
    assert!(ch.step(&standing(0.05)).is_ok());
}

#[test]
fn step_many_rejects_mismatched_batches() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let other_ctx = Context::with_ground(&ground).unwrap();
    let mut a = ctx.create_character(&biped()).unwrap();
    let mut stranger = other_ctx.create_character(&biped()).unwrap();
    warm(&mut a);
    let before = a.state_hash().unwrap();
    let inputs = [standing(0.05), standing(0.05)];
    let mut outputs = [FrameOutput::new(); 2];
    assert_eq!(ctx.step_many(&mut [&mut a], &inputs, &mut outputs), Err(Error::InvalidArg));
    assert_eq!(ctx.step_many(&mut [&mut a, &mut stranger], &inputs, &mut outputs), Err(Error::InvalidArg));
    let bad_dt = [FrameInput::new(Fixed::ZERO)];
    assert_eq!(ctx.step_many(&mut [&mut a], &bad_dt, &mut outputs[..1]), Err(Error::Range));
    assert_eq!(a.state_hash().unwrap(), before);
}

#[test]
fn two_bone_with_a_zero_length_bone() {
    let leg = TwoBoneInput {
        hip: Vec3::from_f64(0.0, 1.0, 0.0),
        knee: Vec3::from_f64(0.0, 1.0, 0.0),
        ankle: Vec3::from_f64(0.0, 0.0, 0.0),
        target: Vec3::from_f64(0.0, 0.2, 0.1),
        hint: Vec3::from_f64(0.0, 0.5, 1.0),
        soften: Fixed::ZERO,
    };
    assert_eq!(solve_two_bone(&leg), Err(Error::InvalidArg));
    let soft = TwoBoneInput { knee: Vec3::from_f64(0.0, 0.5, 0.1), soften: Fixed::from_int(2), ..leg };
    assert_eq!(solve_two_bone(&soft), Err(Error::Range));
}

#[test]
fn ground_with_a_bad_layer() {
    let mut ground = mfp::Ground::new().unwrap();
    let ray = Ray {
        origin: Vec3::from_f64(0.0, 1.0, 0.0),
        direction: -Vec3::Y,
        max_distance: Fixed::from_int(2),
        layer_mask: u32::MAX,
        ..Ray::default()
    };
    assert_eq!(ground.add_plane(Vec3::ZERO, Vec3::Y, 32), Err(Error::InvalidArg));
    assert_eq!(ground.add_box(Vec3::ZERO, Vec3::from_f64(1.0, 1.0, 1.0), mfp::Quat::IDENTITY, 40), Err(Error::InvalidArg));
    assert_eq!(ground.add_plane(Vec3::ZERO, Vec3::ZERO, 0), Err(Error::InvalidArg), "a zero normal");
    let mut hit = [Hit::default()];
    ground.raycast(&[ray], &mut hit);
    assert_eq!(hit[0], Hit::MISS, "nothing was added");
    let heights = [Fixed::ZERO; 3];
    assert_eq!(ground.add_heightfield(Vec3::ZERO, Fixed::ONE, 2, 2, &heights, 0), Err(Error::InvalidArg));
    ground.add_plane(Vec3::ZERO, Vec3::Y, 31).unwrap();
    ground.raycast(&[ray], &mut hit);
    assert_eq!((hit[0].hit, hit[0].distance), (1, Fixed::ONE));
}

#[test]
fn errors_display_the_status_name() {
    assert_eq!(Error::Range.to_string(), "MFP_ERR_RANGE");
    assert_eq!(Error::Callback.to_string(), "MFP_ERR_CALLBACK");
    assert_eq!(Error::from_status(-7), Some(Error::BadState));
    assert_eq!(Error::from_status(0), None);
    assert_eq!(Error::Unknown(-42).to_string(), "MFP_ERR_UNKNOWN (-42)");
    for code in -9..=-1 {
        let e = Error::from_status(code).unwrap();
        assert_eq!(e.status(), code);
        assert!(e.name().starts_with("MFP_ERR_") && e.name() != "MFP_ERR_UNKNOWN", "{code}");
    }
    let boxed: Box<dyn std::error::Error> = Box::new(Error::NoLimb);
    assert_eq!(boxed.to_string(), "MFP_ERR_NO_LIMB");
}
