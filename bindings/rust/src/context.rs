//! `Context`: owns the library context, its raycaster, and (through
//! borrows) its characters.
use core::cell::{Cell, RefCell};
use core::ffi::c_void;
use core::marker::PhantomData;
use core::ptr::{self, NonNull};
use std::panic::resume_unwind;

use crate::character::Character;
use crate::character_def::CharacterDef;
use crate::error::{check, Error, Result};
use crate::raycast::{trampoline, CallbackSlot, Raycaster};
use crate::sys;
use crate::{FrameInput, FrameOutput, Ground};

/// A library context: its raycaster and its characters' scratch.
///
/// Characters borrow the context ([`Character<'ctx>`]), so none can outlive
/// it (`mfp_context_destroy` destroys them) and a character of one context
/// cannot be stepped after its context is gone. The raycaster lives as long
/// as the context (`'r`).
///
/// **Threads.** A context and its characters are neither `Send` nor `Sync`:
/// the library allows one thread at a time per context, the raycaster may
/// hold thread-bound state (an `Rc`, a `RefCell`), and characters borrow the
/// context. Run contexts on several threads by creating each one on its own
/// thread (e.g. `std::thread::scope`); a [`Ground`] is `Sync` and can serve
/// all of them at once.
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
    /// Reused by step_many, so that stepping a batch does not allocate.
    batch: RefCell<Vec<*mut sys::mfp_character>>,
    _raycaster: PhantomData<&'r ()>,
}

impl<'r> Context<'r> {
    /// A context whose rays go to `raycaster` (a closure, a [`Ground`], or
    /// any [`Raycaster`]), through an `extern "C"` trampoline.
    pub fn new<R: Raycaster + 'r>(raycaster: R) -> Result<Context<'r>> {
        let slot = CallbackSlot { raycaster: Some(Box::new(raycaster)), panic: None };
        Context::create(slot, Some(trampoline), None)
    }

    /// A context whose rays go straight to the reference ground's own
    /// `mfp_ground_raycast` (no trampoline); the ground is borrowed.
    pub fn with_ground(ground: &'r Ground) -> Result<Context<'r>> {
        let slot = CallbackSlot { raycaster: None, panic: None };
        Context::create(slot, Some(sys::mfp_ground_raycast), Some(ground.as_raw().cast()))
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
                _raycaster: PhantomData,
            }),
            (result, _) => {
                // SAFETY: slot came from Box::leak above and was never shared.
                drop(unsafe { Box::from_raw(slot.as_ptr()) });
                Err(result.err().unwrap_or(Error::NoMemory))
            }
        }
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
        let mut batch = self.batch.try_borrow_mut().map_err(|_| Error::InvalidArg)?;
        batch.clear();
        batch.extend(characters.iter().map(|c| c.as_raw()));
        let (chars, ins, outs) = (batch.as_ptr(), inputs.as_ptr().cast(), outputs.as_mut_ptr().cast());
        // SAFETY: count entries behind each pointer; FrameInput and
        // FrameOutput have the layouts of the C structs (tests/layout.rs).
        self.run(|| unsafe { sys::mfp_step_many(self.raw.as_ptr(), chars, ins, outs, count) })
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
