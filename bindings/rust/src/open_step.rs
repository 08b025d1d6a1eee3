//! Two-phase stepping: `Context::step_begin` hands out a step's rays, the
//! engine casts them its own way, and `OpenStep::end` takes the hits.
use core::marker::PhantomData;

use crate::character::Character;
use crate::context::Context;
use crate::error::{check, Error, Result};
use crate::raycast::{Hit, Ray};
use crate::sys;
use crate::{FrameInput, FrameOutput};

/// A step begun by [`Context::step_begin`] and not yet ended: finish it with
/// [`OpenStep::end`], or drop it (or [`OpenStep::cancel`]) to close it with
/// nothing changed.
///
/// It borrows the stepped characters mutably, so the borrow checker keeps
/// them from any other use until the step closes, and the context shared,
/// so it cannot be dropped meanwhile. What the borrow checker cannot see
/// the library refuses with [`Error::InStep`], changing nothing: stepping
/// another character of the context, creating a character, reserving, and
/// changing, saving or loading a stepped character through another view of
/// it ([`Context::character`]).
///
/// ```compile_fail
/// # use mfp::{CharacterDef, Context, FrameInput, Fixed, Limb, LimbDef};
/// let ctx = Context::without_raycaster()?;
/// let mut ch = ctx.create_character(&CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot)]))?;
/// let (inputs, mut rays) = ([FrameInput::new(Fixed::from_f64(1.0 / 60.0))], Vec::new());
/// let mut batch = [&mut ch];
/// let open = ctx.step_begin(&mut batch, &inputs, &mut rays)?;
/// ch.set_layer_mask(2)?; // refused at compile time: `ch` is in the open step
/// open.cancel();
/// # Ok::<(), mfp::Error>(())
/// ```
#[must_use = "dropping an OpenStep cancels the step"]
pub struct OpenStep<'s> {
    ctx: &'s Context<'s>,
    characters: usize,
    rays: usize,
    /// Closed by a successful end; otherwise Drop cancels.
    open: bool,
    _stepped: PhantomData<&'s mut ()>,
}

impl<'r> Context<'r> {
    /// Phase one of a step of `characters[i]` with `inputs[i]`, checked as
    /// [`Context::step_many`] checks them: writes the step's rays into
    /// `rays` (cleared, grown as needed, and allocation-free once it has held
    /// this many rays) and opens the step. Cast them (`Ray::character` is the
    /// index in `characters`), then [`OpenStep::end`] with one hit per ray.
    /// On error nothing changes and no step is open; [`Error::InStep`] while
    /// another step of this context is open. The characters stay borrowed
    /// (`'c: 's`) as long as the step is open.
    pub fn step_begin<'s, 'c: 's>(
        &'s self,
        characters: &mut [&'c mut Character<'_>],
        inputs: &[FrameInput],
        rays: &mut Vec<Ray>,
    ) -> Result<OpenStep<'s>> {
        if inputs.len() != characters.len() {
            return Err(Error::InvalidArg);
        }
        let count = i32::try_from(characters.len()).map_err(|_| Error::Range)?;
        let ins: *const sys::mfp_frame_input = inputs.as_ptr().cast();
        // Use the whole capacity, so that a step with as many rays as an
        // earlier one is written in one call without allocating.
        rays.resize(rays.capacity(), Ray::default());
        let mut needed = 0;
        self.with_batch(characters, |chars| loop {
            let capacity = i32::try_from(rays.len()).unwrap_or(i32::MAX);
            // SAFETY: count characters and inputs (C layout); capacity rays
            // are writable (Ray has the layout of mfp_ray, tests/layout.rs).
            let status = unsafe {
                sys::mfp_step_begin(self.as_raw(), chars, ins, count, rays.as_mut_ptr().cast(), capacity, &mut needed)
            };
            match Error::from_status(status) {
                // Asked again with room for the number the library needs.
                Some(Error::BufferTooSmall) if needed as usize > rays.len() => {
                    rays.resize(needed as usize, Ray::default());
                }
                _ => return check(status),
            }
        })
        .inspect_err(|_| rays.clear())?;
        rays.truncate(needed as usize);
        Ok(OpenStep { ctx: self, characters: characters.len(), rays: rays.len(), open: true, _stepped: PhantomData })
    }
}

impl OpenStep<'_> {
    /// How many rays the step needs answered.
    pub fn ray_count(&self) -> usize {
        self.rays
    }

    /// Phase two: `hits[i]` answers ray i of [`Context::step_begin`] (a
    /// hit that contradicts its ray is a miss), and `outputs[i]` receives
    /// character i's output. Bit-identical to [`Context::step_many`] with a
    /// raycaster that returned those hits. On error (e.g.
    /// [`Error::InvalidArg`] for a slice of the wrong length) the step is
    /// cancelled: no character and no output changes.
    pub fn end(mut self, hits: &[Hit], outputs: &mut [FrameOutput]) -> Result<()> {
        if hits.len() != self.rays || outputs.len() != self.characters {
            return Err(Error::InvalidArg);
        }
        let count = i32::try_from(hits.len()).map_err(|_| Error::Range)?;
        // SAFETY: a step of this context is open; count hits and
        // self.characters outputs (C layouts).
        check(unsafe {
            sys::mfp_step_end(self.ctx.as_raw(), hits.as_ptr().cast(), count, outputs.as_mut_ptr().cast())
        })?;
        self.open = false;
        Ok(())
    }

    /// Closes the step; nothing changes (as dropping it does).
    pub fn cancel(self) {}
}

impl Drop for OpenStep<'_> {
    fn drop(&mut self) {
        if self.open {
            // SAFETY: the context is live (borrowed) and this step is its open one.
            unsafe { sys::mfp_step_cancel(self.ctx.as_raw()) }
        }
    }
}
