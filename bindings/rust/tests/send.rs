//! A context with the characters it owns is Send: it can live in one struct
//! (an ECS resource) and move to another thread, where it steps exactly as
//! it would have on this one. Owned characters come and go by id.
mod common;

use std::thread;

use common::{biped, floor, standing};
use mfp::{CharacterId, Context, FrameOutput, Ground};

fn assert_send<T: Send>() {}

/// What an engine would keep as one resource: a context and its characters.
struct Crowd {
    ctx: Context<'static>,
    heroes: Vec<CharacterId>,
}

#[test]
fn contexts_ids_and_crowds_are_send() {
    assert_send::<Context<'static>>();
    assert_send::<Context<'_>>(); // borrowing a Ground, which is Sync
    assert_send::<CharacterId>();
    assert_send::<Crowd>();
    assert_send::<Ground>();
}

/// Three bipeds owned by a context that owns its ground (a floor at y = 0).
fn crowd() -> Crowd {
    let mut ctx = Context::new(floor(0.0)).unwrap();
    let heroes = (0..3).map(|_| ctx.add_character(&biped()).unwrap()).collect();
    Crowd { ctx, heroes }
}

/// `frames` batch steps of the crowd (each hero at its own height): every
/// frame's outputs and state hashes.
fn run(crowd: &Crowd, first: usize, frames: usize) -> Vec<(Vec<FrameOutput>, Vec<u64>)> {
    let mut views: Vec<_> = crowd.heroes.iter().map(|id| crowd.ctx.character(*id).unwrap()).collect();
    let mut outputs = vec![FrameOutput::new(); views.len()];
    (first..first + frames)
        .map(|frame| {
            let inputs: Vec<_> = (0..views.len()).map(|i| standing(0.02 * i as f64 + 0.001 * frame as f64)).collect();
            let mut batch: Vec<_> = views.iter_mut().collect();
            crowd.ctx.step_many(&mut batch, &inputs, &mut outputs).unwrap();
            (outputs.clone(), views.iter().map(|v| v.state_hash().unwrap()).collect())
        })
        .collect()
}

#[test]
fn a_crowd_moved_to_another_thread_steps_as_on_this_one() {
    let (here, there) = (crowd(), crowd());
    assert_eq!(run(&here, 0, 10), run(&there, 0, 10), "the same crowd");
    let moved = thread::spawn(move || {
        let results = run(&there, 10, 50);
        (results, there) // and back again
    });
    let expected = run(&here, 10, 50);
    let (results, there) = moved.join().unwrap();
    assert_eq!(results, expected);
    assert_eq!(run(&there, 60, 5), run(&here, 60, 5), "still in step after coming back");
    assert_ne!(expected[0].1, expected[49].1, "the crowd moved meanwhile");
}

#[test]
fn owned_characters_come_and_go_by_id() {
    let mut ctx = Context::new(floor(0.0)).unwrap();
    let (first, second) = (ctx.add_character(&biped()).unwrap(), ctx.add_character(&biped()).unwrap());
    assert_ne!(first, second);
    let mut view = ctx.character(first).unwrap();
    let stepped = view.step(&standing(0.05)).unwrap();
    drop(view); // a view: the character stays, with its state
    assert_ne!(ctx.character(first).unwrap().state_hash(), ctx.character(second).unwrap().state_hash());

    assert!(ctx.remove_character(first));
    assert!(ctx.character(first).is_none());
    assert!(!ctx.remove_character(first), "already gone");
    let third = ctx.add_character(&biped()).unwrap(); // reuses the slot
    assert_ne!(third, first);
    assert!(ctx.character(first).is_none(), "a stale id names nothing");
    let fresh = ctx.character(third).unwrap().step(&standing(0.05)).unwrap();
    assert_eq!(fresh, stepped, "a new character, not the removed one's state");
    assert!(ctx.character(second).is_some());
}
