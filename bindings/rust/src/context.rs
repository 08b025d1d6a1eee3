//! `Context`: owns the library context, its raycaster, and its characters
//! (through borrows, or by id).
use core::cell::{Cell, RefCell};
use core::ffi::c_void;
use core::marker::PhantomData;
use core::ptr::{self, NonNull};
use std::panic::resume_unwind;

use crate::character::Character;
use crate::character_def::CharacterDef;
use crate::character_id::OwnedCharacters;
use crate::error::{check, Error, Result};
use crate::raycast::{trampoline, CallbackSlot, Raycaster};
use crate::step_with::CastScratch;
use crate::sys;
use crate::{FrameInput, FrameOutput, Ground};

/// A library context: its raycaster and its characters' scratch.
///
/// Characters either borrow the context ([`Character<'ctx>`], from
/// [`Context::create_character`]), so none can outlive it
/// (`mfp_context_destroy` destroys them), or are owned by it and named by a
/// [`crate::CharacterId`] ([`Context::add_character`]), so that a context and its
/// characters can live together in one struct, component or resource. The
/// raycaster lives as long as the context (`'r`).
///
/// **Threads.** A context is `Send` (its stored raycaster must be `Send`
/// too): move it, with the characters it owns, to another thread and step
/// it there. It is not `Sync`, and a borrowing [`Character`] is not `Send`:
/// the library allows one thread at a time per context, so two characters
/// of one context must not be driven from two threads. A [`Ground`] is
/// `Sync` and can serve many contexts on many threads at once.
///
/// **Stepping.** [`Character::step`] and [`Context::step_many`] cast their
/// rays through the stored raycaster; [`Character::step_with`] and
/// [`Context::step_many_with`] through one passed per call (an ECS
/// system's query); [`Context::step_begin`] hands the rays out and takes
/// the hits back ([`crate::OpenStep`]), for engines that batch their own queries.
/// All of them give the same results, bit for bit.
///
/// ```
/// use mfp::{CharacterDef, Context, Fixed, FrameInput, Hit, Limb, LimbDef, Ray, RaycastError, Vec3};
/// // A raycaster that sees a floor at y = 0 under every ray.
/// let ctx = Context::new(|rays: &[Ray], hits: &mut [Hit]| {
///     for (ray, hit) in rays.iter().zip(hits.iter_mut()) {
///         let distance = ray.origin.y; // rays point straight down
///         *hit = Hit::on_ray(ray, distance, Vec3::Y);
///     }
///     Ok::<(), RaycastError>(())
/// })?;
/// let mut ch = ctx.create_character(&CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot)]))?;
/// let mut input = FrameInput::new(Fixed::from_f64(1.0 / 60.0));
/// input.limb_mut(Limb::LeftFoot).foot_position = Vec3::from_f64(0.0, 0.1, 0.0);
/// let out = ch.step(&input)?;
/// assert!(out.limb(Limb::LeftFoot).flags.contains(mfp::LimbFlags::GROUNDED));
/// # Ok::<(), mfp::Error>(())
/// ```
pub struct Context<'r> {
    raw: NonNull<sys::mfp_context>,
    /// Box::into_raw of the callback slot: reached only through this pointer
    /// (by the trampoline during a step, by `run` after it).
    slot: NonNull<CallbackSlot<'r>>,
    stepping: Cell<bool>,
    /// Reused by step_many and step_begin, so that stepping a batch does not allocate.
    batch: RefCell<Vec<*mut sys::mfp_character>>,
    /// The rays and hits of step_many_with, reused for the same reason.
    pub(crate) cast_scratch: RefCell<CastScratch>,
    /// The characters the context owns (add_character).
    pub(crate) owned: OwnedCharacters,
    _raycaster: PhantomData<&'r ()>,
}

// SAFETY: the context and everything its pointers reach (the library
// context, the callback slot, the owned characters) belong to this value
// alone; the library lets any one thread at a time use a context; the stored
// raycaster is Send (Context::new requires it) and so is a caught panic's
// payload. Borrowing Characters hold a &Context, so none exists while the
// context moves, and Context is not Sync, so no two threads share it.
unsafe impl Send for Context<'_> {}

impl<'r> Context<'r> {
    /// A context whose rays go to `raycaster` (a closure, a [`Ground`], or
    /// any [`Raycaster`]), through an `extern "C"` trampoline. The context
    /// stores it, so it must be `Send`, as the context is.
    pub fn new<R: Raycaster + Send + 'r>(raycaster: R) -> Result<Context<'r>> {
        let slot = CallbackSlot { raycaster: Some(Box::new(raycaster)), panic: None };
        Context::create(slot, Some(trampoline), None)
    }

    /// A context whose rays go straight to the reference ground's own
    /// `mfp_ground_raycast` (no trampoline); the ground is borrowed.
    pub fn with_ground(ground: &'r Ground) -> Result<Context<'r>> {
        let slot = CallbackSlot { raycaster: None, panic: None };
        Context::create(slot, Some(sys::mfp_ground_raycast), Some(ground.as_raw().cast()))
    }

    /// A context without a raycaster: it steps with one passed per call
    /// ([`Character::step_with`], [`Context::step_many_with`]) or in two
    /// phases ([`Context::step_begin`]); [`Character::step`] and
    /// [`Context::step_many`] give [`Error::Null`].
    pub fn without_raycaster() -> Result<Context<'r>> {
        let slot = CallbackSlot { raycaster: None, panic: None };
        Context::create(slot, None, None)
    }

    fn create(
        slot: CallbackSlot<'r>,
        raycast: sys::mfp_raycast_fn,
        user: Option<*mut c_void>,
    ) -> Result<Context<'r>> {
        let slot = NonNull::from(Box::leak(Box::new(slot)));
        // SAFETY: mfp_context_def_default writes every field; NULL pointers are valid values.
        let mut def: sys::mfp_context_def = unsafe { core::mem::zeroed() };
        unsafe { sys::mfp_context_def_default(&mut def) };
        def.raycast = raycast;
        def.raycast_user = user.unwrap_or(slot.as_ptr().cast());
        let mut raw = ptr::null_mut();
        // SAFETY: def is valid; raw receives the new context.
        let status = unsafe { sys::mfp_context_create(&def, &mut raw) };
        match (check(status), NonNull::new(raw)) {
            (Ok(()), Some(raw)) => Ok(Context {
                raw,
                slot,
                stepping: Cell::new(false),
                batch: RefCell::new(Vec::new()),
                cast_scratch: RefCell::new(CastScratch::default()),
                owned: OwnedCharacters::default(),
                _raycaster: PhantomData,
            }),
            (result, _) => {
                // SAFETY: slot came from Box::leak above and was never shared.
                drop(unsafe { Box::from_raw(slot.as_ptr()) });
                Err(result.err().unwrap_or(Error::NoMemory))
            }
        }
    }

    pub(crate) fn as_raw(&self) -> *mut sys::mfp_context {
        self.raw.as_ptr()
    }

    /// Fills the reused pointer array with `characters` for a call that reads
    /// it, then makes the call; [`Error::InStep`] if a step of this context
    /// already holds the array (a raycaster stepping its own context).
    pub(crate) fn with_batch(
        &self,
        characters: &mut [&mut Character<'_>],
        call: impl FnOnce(*const *mut sys::mfp_character) -> Result<()>,
    ) -> Result<()> {
        let mut batch = self.batch.try_borrow_mut().map_err(|_| Error::InStep)?;
        batch.clear();
        batch.extend(characters.iter().map(|c| c.as_raw()));
        call(batch.as_ptr())
    }

    /// Grows the step scratch for `characters` characters up front (it
    /// never shrinks), e.g. before a crowd spawns.
    pub fn reserve(&self, characters: usize) -> Result<()> {
        let n = i32::try_from(characters).map_err(|_| Error::Range)?;
        // SAFETY: raw is a live context.
        check(unsafe { sys::mfp_context_reserve(self.raw.as_ptr(), n) })
    }

    /// A new character; every limb starts active, at IK weight 0 (FK).
    pub fn create_character(&self, def: &CharacterDef) -> Result<Character<'_>> {
        let limbs: Vec<sys::mfp_limb_def> = def.limbs.iter().map(|l| l.to_raw()).collect();
        let pelvis = def.pelvis.to_raw();
        // SAFETY: mfp_character_def_default writes every field.
        let mut raw_def: sys::mfp_character_def = unsafe { core::mem::zeroed() };
        unsafe { sys::mfp_character_def_default(&mut raw_def) };
        raw_def.layer_mask = def.layer_mask;
        raw_def.pelvis = &pelvis;
        raw_def.limb_count = i32::try_from(limbs.len()).map_err(|_| Error::InvalidArg)?;
        raw_def.limbs = limbs.as_ptr();
        let mut raw = ptr::null_mut();
        // SAFETY: every pointer in raw_def is valid for the call (the library copies).
        check(unsafe { sys::mfp_character_create(self.raw.as_ptr(), &raw_def, &mut raw) })?;
        let raw = NonNull::new(raw).ok_or(Error::NoMemory)?;
        // Character<'ctx> keeps a &'ctx Context<'ctx>: Context is covariant in 'r.
        Ok(Character::from_raw(raw, self))
    }

    /// Steps distinct characters of this context at once, `characters[i]`
    /// with `inputs[i]` into `outputs[i]`, with all their rays in one
    /// raycast call (`Ray::character` is the index i). Bit-identical to
    /// stepping each. On any error no character and no output changes;
    /// [`Error::InvalidArg`] also for slices of different lengths or a
    /// character of another context. Allocation-free once the context has
    /// stepped a batch this large.
    pub fn step_many(
        &self,
        characters: &mut [&mut Character<'_>],
        inputs: &[FrameInput],
        outputs: &mut [FrameOutput],
    ) -> Result<()> {
        if inputs.len() != characters.len() || outputs.len() != characters.len() {
            return Err(Error::InvalidArg);
        }
        let count = i32::try_from(characters.len()).map_err(|_| Error::Range)?;
        let (ins, outs) = (inputs.as_ptr().cast(), outputs.as_mut_ptr().cast());
        // SAFETY: count entries behind each pointer; FrameInput and
        // FrameOutput have the layouts of the C structs (tests/layout.rs).
        let ctx = self.as_raw();
        self.with_batch(characters, |chars| self.run(|| unsafe { sys::mfp_step_many(ctx, chars, ins, outs, count) }))
    }

    /// Runs a stepping call: no re-entry (a raycaster cannot reach its own
    /// context's steps, but the guard keeps the slot's access exclusive
    /// regardless), then a panic caught in the raycaster is resumed here,
    /// after the library has returned.
    pub(crate) fn run(&self, call: impl FnOnce() -> sys::mfp_status) -> Result<()> {
        assert!(!self.stepping.replace(true), "mfp: a step of this context is already running");
        let status = call();
        self.stepping.set(false);
        // SAFETY: the library has returned, so nothing else reaches the slot.
        if let Some(payload) = unsafe { (*self.slot.as_ptr()).panic.take() } {
            resume_unwind(payload);
        }
        check(status)
    }
}

impl Drop for Context<'_> {
    fn drop(&mut self) {
        // SAFETY: every Character borrowed self and is gone; the library
        // destroys any that were leaked. Then the slot is no longer reachable.
        unsafe {
            sys::mfp_context_destroy(self.raw.as_ptr());
            drop(Box::from_raw(self.slot.as_ptr()));
        }
    }
}
