//! `Character`: one character of a context, its run-time calls and its step.
use core::ptr::{self, NonNull};

use crate::character_def::PelvisDef;
use crate::context::Context;
use crate::error::{check, Result};
use crate::limb::Limb;
use crate::limb_def::LimbDef;
use crate::raycast::Raycaster;
use crate::sys;
use crate::{DebugRay, Fixed, FrameInput, FrameOutput};

/// A character of a [`Context`], which it borrows: it cannot outlive it.
/// Either its own ([`Context::create_character`]: dropping it destroys it,
/// `mfp_character_destroy`) or a view of a character the context owns
/// ([`Context::character`]: dropping the view leaves the character). Every
/// failing call returns the library's [`crate::Error`] and changes nothing.
///
/// Not `Send`: two characters of one context on two threads would use the
/// context at once. To move characters, let the context own them
/// ([`Context::add_character`]) and move the context.
///
/// ```compile_fail
/// fn assert_send<T: Send>() {}
/// assert_send::<mfp::Character<'static>>();
/// ```
pub struct Character<'ctx> {
    raw: NonNull<sys::mfp_character>,
    ctx: &'ctx Context<'ctx>,
    destroy_on_drop: bool,
}

impl<'ctx> Character<'ctx> {
    /// A character the caller owns: dropping it destroys it.
    pub(crate) fn from_raw(raw: NonNull<sys::mfp_character>, ctx: &'ctx Context<'ctx>) -> Character<'ctx> {
        Character { raw, ctx, destroy_on_drop: true }
    }

    /// A view of a character its context owns: dropping it leaves the character.
    pub(crate) fn view(raw: NonNull<sys::mfp_character>, ctx: &'ctx Context<'ctx>) -> Character<'ctx> {
        Character { raw, ctx, destroy_on_drop: false }
    }

    /// Hands the character over to its context (no destroy on drop).
    pub(crate) fn into_owned_by_context(mut self) -> NonNull<sys::mfp_character> {
        self.destroy_on_drop = false;
        self.raw
    }

    pub(crate) fn as_raw(&self) -> *mut sys::mfp_character {
        self.raw.as_ptr()
    }

    fn ptr(&self) -> *const sys::mfp_character {
        self.raw.as_ptr()
    }

    /// One step of `input.dt` seconds: every ray in one raycast call, then
    /// placement, planting, the pelvis and leg solves. A panic in the
    /// raycaster fails the step inside the library (nothing changes) and is
    /// then resumed here.
    pub fn step(&mut self, input: &FrameInput) -> Result<FrameOutput> {
        let mut out = FrameOutput::new();
        let (ch, inp, outp) = (self.as_raw(), input.as_raw(), out.as_raw_mut());
        // SAFETY: live character; input and output have the C layouts.
        self.ctx.run(|| unsafe { sys::mfp_step(ch, inp, outp) })?;
        Ok(out)
    }

    /// [`Character::step`] with its rays cast by `raycaster` instead of the
    /// context's (which it need not have: [`Context::without_raycaster`]),
    /// e.g. an ECS system's per-frame query. Bit-identical to `step`. A
    /// panic in the raycaster cancels the step (nothing changes) and
    /// unwinds from here.
    pub fn step_with<R: Raycaster + ?Sized>(&mut self, input: &FrameInput, raycaster: &mut R) -> Result<FrameOutput> {
        let ctx = self.ctx;
        let mut outputs = [FrameOutput::new()];
        ctx.step_many_with(&mut [self], core::slice::from_ref(input), &mut outputs, raycaster)?;
        Ok(outputs[0])
    }

    /// Activates or deactivates a limb (an inactive limb casts no rays and
    /// fades to FK over its transition time).
    pub fn set_limb_active(&mut self, limb: Limb, active: bool) -> Result<()> {
        // SAFETY: live character.
        check(unsafe { sys::mfp_set_limb_active(self.as_raw(), limb.id(), active as i32) })
    }

    /// Whether a limb is active.
    pub fn is_limb_active(&self, limb: Limb) -> Result<bool> {
        let mut out = 0;
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_is_limb_active(self.ptr(), limb.id(), &mut out) })?;
        Ok(out != 0)
    }

    /// Sets the layer mask carried on every ray.
    pub fn set_layer_mask(&mut self, mask: u32) -> Result<()> {
        // SAFETY: live character.
        check(unsafe { sys::mfp_set_layer_mask(self.as_raw(), mask) })
    }

    /// The layer mask.
    pub fn layer_mask(&self) -> Result<u32> {
        let mut out = 0;
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_get_layer_mask(self.ptr(), &mut out) })?;
        Ok(out)
    }

    /// Moves the plant blend weight toward 1 by `blend_speed` per second
    /// (>= 0; 0 leaves it where it is).
    pub fn enable_plant(&mut self, limb: Limb, blend_speed: Fixed) -> Result<()> {
        // SAFETY: live character.
        check(unsafe { sys::mfp_enable_plant(self.as_raw(), limb.id(), blend_speed.raw()) })
    }

    /// Moves the plant blend weight toward 0 by `blend_speed` per second.
    pub fn disable_plant(&mut self, limb: Limb, blend_speed: Fixed) -> Result<()> {
        // SAFETY: live character.
        check(unsafe { sys::mfp_disable_plant(self.as_raw(), limb.id(), blend_speed.raw()) })
    }

    /// Sets the plant blend weight at once (0..1), cancelling a ramp.
    pub fn set_plant_blend_weight(&mut self, limb: Limb, weight: Fixed) -> Result<()> {
        // SAFETY: live character.
        check(unsafe { sys::mfp_set_plant_blend_weight(self.as_raw(), limb.id(), weight.raw()) })
    }

    /// The plant blend weight.
    pub fn plant_blend_weight(&self, limb: Limb) -> Result<Fixed> {
        let mut out = 0;
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_get_plant_blend_weight(self.ptr(), limb.id(), &mut out) })?;
        Ok(Fixed::from_raw(out))
    }

    /// Re-tunes the limb `def.limb`, which must exist, keeping its run-time state.
    /// [`crate::Error::NoMemory`], nothing changed, when it is the first limb to turn
    /// debug rays on and their room cannot be allocated.
    pub fn set_limb_def(&mut self, def: &LimbDef) -> Result<()> {
        let raw = def.to_raw();
        // SAFETY: live character, valid definition.
        check(unsafe { sys::mfp_set_limb_def(self.as_raw(), &raw) })
    }

    /// A limb's definition.
    pub fn limb_def(&self, limb: Limb) -> Result<LimbDef> {
        let mut raw = LimbDef::new(limb).to_raw(); // struct_size set
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_get_limb_def(self.ptr(), limb.id(), &mut raw) })?;
        LimbDef::try_from(raw)
    }

    /// Re-tunes the pelvis adjustment.
    pub fn set_pelvis_def(&mut self, def: &PelvisDef) -> Result<()> {
        let raw = def.to_raw();
        // SAFETY: live character, valid definition.
        check(unsafe { sys::mfp_set_pelvis_def(self.as_raw(), &raw) })
    }

    /// The pelvis definition.
    pub fn pelvis_def(&self) -> Result<PelvisDef> {
        let mut raw = PelvisDef::default().to_raw();
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_get_pelvis_def(self.ptr(), &mut raw) })?;
        PelvisDef::try_from(raw)
    }

    /// How many debug rays the last successful step kept.
    pub fn debug_ray_count(&self) -> Result<usize> {
        let mut count = 0;
        // SAFETY: live character; NULL with capacity 0 asks for the count.
        check(unsafe { sys::mfp_get_debug_rays(self.ptr(), ptr::null_mut(), 0, &mut count) })?;
        Ok(count as usize)
    }

    /// Copies the last step's debug rays (limbs with `debug_rays` on, in cast
    /// order) into `out` and returns how many; [`crate::Error::BufferTooSmall`] and
    /// nothing written when they do not fit.
    pub fn debug_rays_into(&self, out: &mut [DebugRay]) -> Result<usize> {
        let capacity = i32::try_from(out.len()).unwrap_or(i32::MAX);
        let mut count = 0;
        // SAFETY: DebugRay has the layout of mfp_debug_ray; capacity <= out.len().
        check(unsafe { sys::mfp_get_debug_rays(self.ptr(), out.as_mut_ptr().cast(), capacity, &mut count) })?;
        Ok(count as usize)
    }

    /// The last step's debug rays.
    pub fn debug_rays(&self) -> Result<Vec<DebugRay>> {
        let mut rays = vec![DebugRay::default(); self.debug_ray_count()?];
        let n = self.debug_rays_into(&mut rays)?;
        rays.truncate(n);
        Ok(rays)
    }

    /// The size of the saved state in bytes (at most [`sys::MFP_STATE_MAX_SIZE`]).
    pub fn state_size(&self) -> Result<usize> {
        let mut written = 0;
        // SAFETY: live character; NULL asks for the size.
        check(unsafe { sys::mfp_save_state(self.ptr(), ptr::null_mut(), 0, &mut written) })?;
        Ok(written)
    }

    /// Saves the state into `buffer`, returning the bytes written;
    /// [`crate::Error::BufferTooSmall`] and nothing written when it does not fit.
    pub fn save_state_into(&self, buffer: &mut [u8]) -> Result<usize> {
        let mut written = 0;
        // SAFETY: live character; buffer.len() bytes are writable.
        check(unsafe {
            sys::mfp_save_state(self.ptr(), buffer.as_mut_ptr().cast(), buffer.len(), &mut written)
        })?;
        Ok(written)
    }

    /// The state as bytes (portable, versioned, checksummed: capi/STATE_FORMAT.md).
    pub fn save_state(&self) -> Result<Vec<u8>> {
        let mut buffer = [0u8; sys::MFP_STATE_MAX_SIZE];
        let n = self.save_state_into(&mut buffer)?;
        Ok(buffer[..n].to_vec())
    }

    /// Replaces the state (definitions and limb set included) with a saved
    /// one; [`crate::Error::BadState`] and nothing changed for malformed bytes,
    /// [`crate::Error::NoMemory`] and nothing changed when a state with more
    /// limbs (or debug rays) than the character has room for cannot be given it.
    pub fn load_state(&mut self, state: &[u8]) -> Result<()> {
        // SAFETY: live character; state.len() bytes are readable.
        check(unsafe { sys::mfp_load_state(self.as_raw(), state.as_ptr().cast(), state.len()) })
    }

    /// The state's 64-bit hash: equal states hash equal on every platform.
    pub fn state_hash(&self) -> Result<u64> {
        let mut out = 0;
        // SAFETY: live character, valid out pointer.
        check(unsafe { sys::mfp_state_hash(self.ptr(), &mut out) })?;
        Ok(out)
    }
}

impl Drop for Character<'_> {
    fn drop(&mut self) {
        if self.destroy_on_drop {
            // SAFETY: the character is live (its context outlives it) and owned.
            unsafe { sys::mfp_character_destroy(self.raw.as_ptr()) }
        }
    }
}

