//! Once warm, stepping in two phases and with a per-call raycaster allocates
//! nothing on the Rust side (the library allocates nothing in a step): a
//! counting global allocator, counting this thread's allocations only.
mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use common::{biped, floor, standing};
use mfp::{Context, FrameOutput, Hit};

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// The system allocator, counting each thread's allocations.
struct Counting;

// SAFETY: every call is forwarded to System unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        System.realloc(ptr, layout, size)
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn warm_steps_allocate_nothing() {
    let ground = floor(0.0);
    let ctx = Context::without_raycaster().unwrap();
    let (mut a, mut b) = (ctx.create_character(&biped()).unwrap(), ctx.create_character(&biped()).unwrap());
    let inputs = [standing(0.05), standing(0.03)];
    let (mut rays, mut hits, mut outputs) = (Vec::new(), Vec::new(), [FrameOutput::new(); 2]);
    let mut two_phases = || {
        let open = ctx.step_begin(&mut [&mut a, &mut b], &inputs, &mut rays).unwrap();
        hits.clear();
        hits.resize(rays.len(), Hit::MISS);
        ground.raycast(&rays, &mut hits);
        open.end(&hits, &mut outputs).unwrap();
    };
    assert!(allocations_in(&mut two_phases) > 0, "the first step grows the buffers (the count works)");
    // Warm: the feet plant, which adds rays cast from the plants.
    (0..30).for_each(|_| two_phases());
    for frame in 0..5 {
        assert_eq!(allocations_in(&mut two_phases), 0, "step_begin / end, frame {frame}");
    }
    let mut with = || ctx.step_many_with(&mut [&mut a, &mut b], &inputs, &mut outputs, &mut &ground).unwrap();
    (0..30).for_each(|_| with());
    for frame in 0..5 {
        assert_eq!(allocations_in(&mut with), 0, "step_many_with, frame {frame}");
    }
}
