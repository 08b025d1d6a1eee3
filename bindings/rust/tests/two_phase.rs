//! Stepping in two phases through the safe API: the results equal the
//! callback path's, cancelling (explicitly, by drop, or by a failed end)
//! changes nothing, and what the borrow checker cannot refuse while a step is
//! open the library refuses with Error::InStep, changing nothing.
mod common;

use common::{biped, floor, standing, warm};
use mfp::{Context, Error, Fixed, FrameOutput, Hit, Limb, LimbDef, PelvisDef, Ray};

#[test]
fn two_phases_equal_the_callback_and_the_floor() {
    let ground = floor(0.0);
    let by_callback = Context::with_ground(&ground).unwrap();
    let two_phase = Context::without_raycaster().unwrap();
    let (mut a, mut b) = (by_callback.create_character(&biped()).unwrap(), two_phase.create_character(&biped()).unwrap());
    let (mut rays, mut hits, mut out) = (Vec::new(), Vec::new(), [FrameOutput::new()]);
    for _ in 0..40 {
        let want = a.step(&standing(0.05)).unwrap();
        let open = two_phase.step_begin(&mut [&mut b], &[standing(0.05)], &mut rays).unwrap();
        assert_eq!(open.ray_count(), rays.len());
        hits.clear();
        hits.resize(rays.len(), Hit::MISS);
        ground.raycast(&rays, &mut hits); // the engine's own query
        open.end(&hits, &mut out).unwrap();
        assert_eq!(out[0], want);
        assert_eq!(b.state_hash(), a.state_hash());
    }
    // Geometry: settled on the floor, each foot foot_height above it.
    let foot_height = LimbDef::new(Limb::LeftFoot).foot_height;
    assert_eq!(out[0].limb(Limb::LeftFoot).ik_position.y, foot_height);
    assert_eq!(out[0].limb(Limb::LeftFoot).ik_weight, Fixed::ONE);
}

#[test]
fn a_context_without_a_raycaster_steps_only_with_one_given() {
    let ground = floor(0.0);
    let ctx = Context::without_raycaster().unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    let before = ch.state_hash().unwrap();
    assert_eq!(ch.step(&standing(0.05)), Err(Error::Null));
    let mut outputs = [FrameOutput::new()];
    assert_eq!(ctx.step_many(&mut [&mut ch], &[standing(0.05)], &mut outputs), Err(Error::Null));
    assert_eq!(ch.state_hash().unwrap(), before);
    let out = ch.step_with(&standing(0.05), &mut &ground).unwrap();
    assert_ne!(ch.state_hash().unwrap(), before);
    let reference = Context::with_ground(&ground).unwrap();
    let mut twin = reference.create_character(&biped()).unwrap();
    assert_eq!(twin.step(&standing(0.05)).unwrap(), out);
}

#[test]
fn cancelling_changes_nothing() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let (mut ch, mut twin) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    warm(&mut ch);
    warm(&mut twin);
    let (before, mut rays) = (ch.state_hash().unwrap(), Vec::new());

    ctx.step_begin(&mut [&mut ch], &[standing(0.07)], &mut rays).unwrap().cancel();
    assert_eq!(ch.state_hash().unwrap(), before, "cancel");
    drop(ctx.step_begin(&mut [&mut ch], &[standing(0.07)], &mut rays).unwrap());
    assert_eq!(ch.state_hash().unwrap(), before, "drop");
    let mut outputs = [FrameOutput::new()];
    let open = ctx.step_begin(&mut [&mut ch], &[standing(0.07)], &mut rays).unwrap();
    assert_eq!(open.end(&[Hit::MISS], &mut outputs), Err(Error::InvalidArg), "one hit for 12 rays");
    assert_eq!(outputs, [FrameOutput::new()], "no output changes");
    assert_eq!(ch.state_hash().unwrap(), before, "a failed end");

    // Closed each time: the next step works and equals the twin's, which never began one.
    assert_eq!(ch.step(&standing(0.07)), twin.step(&standing(0.07)));
    assert_eq!(ch.state_hash(), twin.state_hash());
}

#[test]
fn a_bad_begin_opens_nothing() {
    let ground = floor(0.0);
    let ctx = Context::with_ground(&ground).unwrap();
    let (mut a, mut b) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    let mut rays = vec![Ray::default(); 3];
    let two = [standing(0.05), standing(0.05)];
    assert_eq!(ctx.step_begin(&mut [&mut a], &two, &mut rays).err(), Some(Error::InvalidArg), "two inputs, one character");
    let mut bad = standing(0.05);
    bad.dt = Fixed::from_f64(-1.0);
    assert_eq!(ctx.step_begin(&mut [&mut a, &mut b], &[standing(0.05), bad], &mut rays).err(), Some(Error::Range));
    assert!(rays.is_empty(), "no rays handed out");
    assert!(a.step(&standing(0.05)).is_ok(), "no step left open");
}

/// Every refusal of the open-step table that the borrow checker leaves to the
/// library: through another view of a stepped character, another character,
/// and the context. Each one changes nothing: the step then ends exactly as a
/// twin's that saw none of them.
#[test]
fn an_open_step_refuses_with_in_step() {
    let ground = floor(0.0);
    let mut ctx = Context::with_ground(&ground).unwrap();
    let (stepped, bystander) = (ctx.add_character(&biped()).unwrap(), ctx.add_character(&biped()).unwrap());
    let (mut a, mut b) = (ctx.character(stepped).unwrap(), ctx.character(bystander).unwrap());
    warm(&mut a);
    warm(&mut b);
    let reference = Context::with_ground(&ground).unwrap();
    let mut twin = reference.create_character(&biped()).unwrap();
    warm(&mut twin);
    let (a_before, b_before) = (a.state_hash().unwrap(), b.state_hash().unwrap());
    let saved = a.save_state().unwrap();
    let input = [standing(0.06)];
    let (mut rays, mut outputs) = (Vec::new(), [FrameOutput::new(); 2]);

    let open = ctx.step_begin(&mut [&mut a], &input, &mut rays).unwrap();
    let mut alias = ctx.character(stepped).unwrap(); // a second view of `a`
    let limb = Limb::LeftFoot;
    let refused: [(&str, mfp::Result<()>); 16] = [
        ("set_limb_active", alias.set_limb_active(limb, false)),
        ("set_layer_mask", alias.set_layer_mask(2)),
        ("enable_plant", alias.enable_plant(limb, Fixed::ONE)),
        ("disable_plant", alias.disable_plant(limb, Fixed::ONE)),
        ("set_plant_blend_weight", alias.set_plant_blend_weight(limb, Fixed::ONE)),
        ("set_limb_def", alias.set_limb_def(&LimbDef { foot_height: Fixed::from_f64(0.2), ..LimbDef::new(limb) })),
        ("set_pelvis_def", alias.set_pelvis_def(&PelvisDef { adjust_vertically: true, ..PelvisDef::default() })),
        ("save_state", alias.save_state().map(drop)),
        ("load_state", alias.load_state(&saved)),
        ("step of the stepped", alias.step(&input[0]).map(drop)),
        ("step of another", b.step(&input[0]).map(drop)),
        ("step_with", b.step_with(&input[0], &mut &ground).map(drop)),
        ("step_many", ctx.step_many(&mut [&mut b], &input, &mut outputs[..1])),
        ("step_begin", ctx.step_begin(&mut [&mut b], &input, &mut Vec::new()).map(drop)),
        ("create_character", ctx.create_character(&biped()).map(drop)),
        ("reserve", ctx.reserve(8)),
    ];
    for (call, result) in refused {
        assert_eq!(result, Err(Error::InStep), "{call}");
    }
    assert_eq!(alias.state_hash(), Ok(a_before), "getters answer, from the state before the step");
    drop(alias); // a view: the character stays
    assert_eq!(b.state_hash(), Ok(b_before), "the bystander was not stepped");
    assert_eq!(b.set_layer_mask(1), Ok(()), "a character outside the step may change");

    let mut hits = vec![Hit::MISS; rays.len()];
    ground.raycast(&rays, &mut hits);
    open.end(&hits, &mut outputs[..1]).unwrap();
    assert_eq!(outputs[0], twin.step(&input[0]).unwrap(), "the refused calls changed nothing");
    assert_eq!(a.state_hash(), twin.state_hash());
}
