//! A panicking raycaster: the panic never crosses C, the step fails inside
//! the library (nothing changes), and the panic resumes from the stepping
//! call with its payload; the next step works. A raycaster passed per call
//! panics outside C: the open step is cancelled as the panic unwinds.
mod common;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};

use common::{biped, floor, standing};
use mfp::{Context, FrameOutput, Hit, Ray, RaycastError};

fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .expect("a text payload")
}

#[test]
fn step_resumes_the_raycaster_panic() {
    // Atomic, not a Cell: the context stores its raycaster, so it must be Send.
    let explode = AtomicBool::new(false);
    let ground = floor(0.0);
    let ctx = Context::new(|rays: &[Ray], hits: &mut [Hit]| {
        if explode.load(Relaxed) {
            panic!("ground exploded under {} rays", rays.len());
        }
        ground.raycast(rays, hits);
        Ok::<(), RaycastError>(())
    })
    .unwrap();
    let mut ch = ctx.create_character(&biped()).unwrap();
    let mut twin = ctx.create_character(&biped()).unwrap(); // never panics
    for _ in 0..10 {
        ch.step(&standing(0.05)).unwrap();
        twin.step(&standing(0.05)).unwrap();
    }
    let before = ch.state_hash().unwrap();
    explode.store(true, Relaxed);
    let caught = catch_unwind(AssertUnwindSafe(|| ch.step(&standing(0.05)))).expect_err("the panic resumes");
    assert_eq!(payload_text(&*caught), "ground exploded under 12 rays");
    assert_eq!(ch.state_hash().unwrap(), before, "the failed step changed nothing");
    explode.store(false, Relaxed);
    let after = ch.step(&standing(0.05)).unwrap();
    assert_eq!(after, twin.step(&standing(0.05)).unwrap(), "as if the panic never happened");
    assert_eq!(ch.state_hash(), twin.state_hash());
}

#[test]
fn step_many_resumes_the_raycaster_panic() {
    // Atomic, not a Cell: the context stores its raycaster, so it must be Send.
    let explode = AtomicBool::new(false);
    let ground = floor(0.0);
    let ctx = Context::new(|rays: &[Ray], hits: &mut [Hit]| {
        if explode.load(Relaxed) {
            std::panic::panic_any(41_u32 + rays.len() as u32);
        }
        ground.raycast(rays, hits);
        Ok::<(), RaycastError>(())
    })
    .unwrap();
    let (mut a, mut b) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    let inputs = [standing(0.05), standing(0.03)];
    let mut outputs = [FrameOutput::new(); 2];
    for _ in 0..10 {
        ctx.step_many(&mut [&mut a, &mut b], &inputs, &mut outputs).unwrap();
    }
    let before = (a.state_hash().unwrap(), b.state_hash().unwrap());
    let last = outputs;
    explode.store(true, Relaxed);
    let caught = catch_unwind(AssertUnwindSafe(|| ctx.step_many(&mut [&mut a, &mut b], &inputs, &mut outputs)))
        .expect_err("the panic resumes");
    assert_eq!(caught.downcast_ref::<u32>(), Some(&(41 + 24)), "the payload, whatever its type (two planted bipeds: 24 rays)");
    assert_eq!((a.state_hash().unwrap(), b.state_hash().unwrap()), before);
    assert_eq!(outputs, last, "no output changed");
    explode.store(false, Relaxed);
    ctx.step_many(&mut [&mut a, &mut b], &inputs, &mut outputs).unwrap();
    assert_ne!(a.state_hash().unwrap(), 0);
    // The batch equals stepping each (the library's promise, through the binding).
    let (mut c, mut d) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    let mut single = [FrameOutput::new(); 2];
    for _ in 0..11 {
        // a and b stepped 10 + 1 times; the failed step does not count.
        single = [c.step(&inputs[0]).unwrap(), d.step(&inputs[1]).unwrap()];
    }
    assert_eq!(single, outputs);
    assert_eq!((c.state_hash(), d.state_hash()), (a.state_hash(), b.state_hash()));
}

#[test]
fn step_with_cancels_on_the_raycaster_panic() {
    let ground = floor(0.0);
    let ctx = Context::without_raycaster().unwrap();
    let (mut ch, mut twin) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    let mut cast = |rays: &[Ray], hits: &mut [Hit]| {
        ground.raycast(rays, hits);
        Ok::<(), RaycastError>(())
    };
    for _ in 0..10 {
        ch.step_with(&standing(0.05), &mut cast).unwrap();
        twin.step_with(&standing(0.05), &mut cast).unwrap();
    }
    let before = ch.state_hash().unwrap();
    let mut explode = |_: &[Ray], _: &mut [Hit]| -> Result<(), RaycastError> { panic!("query failed") };
    let caught = catch_unwind(AssertUnwindSafe(|| ch.step_with(&standing(0.05), &mut explode))).expect_err("unwinds");
    assert_eq!(payload_text(&*caught), "query failed");
    assert_eq!(ch.state_hash().unwrap(), before, "the cancelled step changed nothing");
    // Not left open: the next step works, as if the panic never happened.
    let after = ch.step_with(&standing(0.05), &mut cast).unwrap();
    assert_eq!(after, twin.step_with(&standing(0.05), &mut cast).unwrap());
    assert_eq!(ch.state_hash(), twin.state_hash());
}
