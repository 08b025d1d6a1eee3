//! Stepping with a raycaster passed per call (`step_many_with`), on the
//! two-phase path: begin, cast, end, or cancel when the cast fails.
use crate::character::Character;
use crate::context::Context;
use crate::error::{Error, Result};
use crate::raycast::{Hit, Ray, Raycaster};
use crate::{FrameInput, FrameOutput};

/// The rays and hits of a step with a per-call raycaster, kept by the
/// context so that its steps do not allocate once warm.
#[derive(Default)]
pub(crate) struct CastScratch {
    rays: Vec<Ray>,
    hits: Vec<Hit>,
}

impl<'r> Context<'r> {
    /// [`Context::step_many`] with the rays cast by `raycaster` instead of
    /// the context's (which it need not have: [`Context::without_raycaster`]):
    /// one call with every ray of the batch, none when there are no rays.
    /// Bit-identical to `step_many`. A raycaster error gives
    /// [`Error::Callback`]; it and a panic (which unwinds from here, never
    /// through C) cancel the step, so no character and no output changes.
    pub fn step_many_with<R: Raycaster + ?Sized>(
        &self,
        characters: &mut [&mut Character<'_>],
        inputs: &[FrameInput],
        outputs: &mut [FrameOutput],
        raycaster: &mut R,
    ) -> Result<()> {
        if outputs.len() != characters.len() {
            return Err(Error::InvalidArg);
        }
        // Busy only if the raycaster steps this context from inside a cast.
        let mut scratch = self.cast_scratch.try_borrow_mut().map_err(|_| Error::InStep)?;
        let CastScratch { rays, hits } = &mut *scratch;
        let open = self.step_begin(characters, inputs, rays)?;
        hits.clear();
        hits.resize(rays.len(), Hit::MISS);
        if !rays.is_empty() {
            raycaster.raycast(rays, hits).map_err(|_| Error::Callback)?;
        }
        open.end(hits, outputs)
    }
}
