//! Every function of mfp.h.
use core::ffi::{c_char, c_void};

use super::defs::*;
use super::types::*;

extern "C" {
    /// "MFP_OK", "MFP_ERR_NULL", ...; "MFP_ERR_UNKNOWN" for other values. Never NULL.
    pub fn mfp_status_name(s: mfp_status) -> *const c_char;
    /// MAJOR << 16 | MINOR << 8 | PATCH of the library actually linked.
    pub fn mfp_version() -> u32;
    /// sizeof the public struct with that MFP_TYPE_* id; -1 for an unknown id.
    pub fn mfp_abi_sizeof(type_id: i32) -> i32;

    /// Round to nearest (halves away from zero), saturate, NaN -> 0.
    pub fn mfp_fixed_from_float(v: f32) -> mfp_fixed;
    /// As mfp_fixed_from_float, from a double.
    pub fn mfp_fixed_from_double(v: f64) -> mfp_fixed;
    /// v / 65536, rounded to nearest even.
    pub fn mfp_fixed_to_float(v: mfp_fixed) -> f32;
    /// v / 65536, exact.
    pub fn mfp_fixed_to_double(v: mfp_fixed) -> f64;
    /// MFP_ERR_RANGE (out untouched) for NaN, infinities and values that would saturate.
    pub fn mfp_fixed_from_double_checked(v: f64, out: *mut mfp_fixed) -> mfp_status;

    /// Every field to its default.
    pub fn mfp_context_def_default(def: *mut mfp_context_def);
    /// Creates a context.
    pub fn mfp_context_create(def: *const mfp_context_def, out: *mut *mut mfp_context) -> mfp_status;
    /// Destroys the context and every character still in it. NULL is a no-op.
    pub fn mfp_context_destroy(ctx: *mut mfp_context);
    /// Grows the step scratch up front for `characters` characters.
    pub fn mfp_context_reserve(ctx: *mut mfp_context, characters: i32) -> mfp_status;

    /// Every field to its default; limb may be any value.
    pub fn mfp_limb_def_default(def: *mut mfp_limb_def, limb: i32);
    /// Every field to its default.
    pub fn mfp_pelvis_def_default(def: *mut mfp_pelvis_def);
    /// Every field to its default.
    pub fn mfp_character_def_default(def: *mut mfp_character_def);
    /// Creates a character in ctx.
    pub fn mfp_character_create(
        ctx: *mut mfp_context,
        def: *const mfp_character_def,
        out: *mut *mut mfp_character,
    ) -> mfp_status;
    /// Destroys a character. NULL is a no-op.
    pub fn mfp_character_destroy(ch: *mut mfp_character);

    /// Activates or deactivates a limb.
    pub fn mfp_set_limb_active(ch: *mut mfp_character, limb: i32, active: i32) -> mfp_status;
    /// Whether a limb is active.
    pub fn mfp_is_limb_active(ch: *const mfp_character, limb: i32, out: *mut i32) -> mfp_status;
    /// Sets the layer mask carried on every ray.
    pub fn mfp_set_layer_mask(ch: *mut mfp_character, mask: u32) -> mfp_status;
    /// The layer mask.
    pub fn mfp_get_layer_mask(ch: *const mfp_character, out: *mut u32) -> mfp_status;
    /// Moves the plant blend weight toward 1 at blend_speed per second.
    pub fn mfp_enable_plant(ch: *mut mfp_character, limb: i32, blend_speed: mfp_fixed) -> mfp_status;
    /// Moves the plant blend weight toward 0 at blend_speed per second.
    pub fn mfp_disable_plant(ch: *mut mfp_character, limb: i32, blend_speed: mfp_fixed) -> mfp_status;
    /// Sets the plant blend weight at once (0..1).
    pub fn mfp_set_plant_blend_weight(ch: *mut mfp_character, limb: i32, weight: mfp_fixed) -> mfp_status;
    /// The plant blend weight.
    pub fn mfp_get_plant_blend_weight(ch: *const mfp_character, limb: i32, out: *mut mfp_fixed) -> mfp_status;
    /// Re-tunes the limb def->limb.
    pub fn mfp_set_limb_def(ch: *mut mfp_character, def: *const mfp_limb_def) -> mfp_status;
    /// A limb's definition; out->struct_size must be set.
    pub fn mfp_get_limb_def(ch: *const mfp_character, limb: i32, out: *mut mfp_limb_def) -> mfp_status;
    /// Re-tunes the pelvis.
    pub fn mfp_set_pelvis_def(ch: *mut mfp_character, def: *const mfp_pelvis_def) -> mfp_status;
    /// The pelvis definition; out->struct_size must be set.
    pub fn mfp_get_pelvis_def(ch: *const mfp_character, out: *mut mfp_pelvis_def) -> mfp_status;

    /// One step of one character.
    pub fn mfp_step(ch: *mut mfp_character, input: *const mfp_frame_input, out: *mut mfp_frame_output) -> mfp_status;
    /// Steps count distinct characters of ctx with all their rays in one raycast call.
    pub fn mfp_step_many(
        ctx: *mut mfp_context,
        chars: *const *mut mfp_character,
        inputs: *const mfp_frame_input,
        outputs: *mut mfp_frame_output,
        count: i32,
    ) -> mfp_status;
    /// Phase one of a two-phase step (1.1): the step's rays into rays[0..capacity).
    pub fn mfp_step_begin(
        ctx: *mut mfp_context,
        chars: *const *mut mfp_character,
        inputs: *const mfp_frame_input,
        count: i32,
        rays: *mut mfp_ray,
        capacity: i32,
        ray_count: *mut i32,
    ) -> mfp_status;
    /// Phase two (1.1): hits[i] answers rays[i] of the open step.
    pub fn mfp_step_end(
        ctx: *mut mfp_context,
        hits: *const mfp_hit,
        hit_count: i32,
        outputs: *mut mfp_frame_output,
    ) -> mfp_status;
    /// Closes the open step; nothing changes (1.1).
    pub fn mfp_step_cancel(ctx: *mut mfp_context);
    /// mfp_step_many with the work split across the engine's parallel-for (2.0).
    pub fn mfp_step_many_parallel(
        ctx: *mut mfp_context,
        chars: *const *mut mfp_character,
        inputs: *const mfp_frame_input,
        outputs: *mut mfp_frame_output,
        count: i32,
        parallel_for: mfp_parallel_for_fn,
        parallel_user: *mut c_void,
    ) -> mfp_status;
    /// mfp_step_begin with the work split across the engine's parallel-for (2.0).
    pub fn mfp_step_begin_parallel(
        ctx: *mut mfp_context,
        chars: *const *mut mfp_character,
        inputs: *const mfp_frame_input,
        count: i32,
        rays: *mut mfp_ray,
        capacity: i32,
        ray_count: *mut i32,
        parallel_for: mfp_parallel_for_fn,
        parallel_user: *mut c_void,
    ) -> mfp_status;
    /// mfp_step_end with the work split across the engine's parallel-for (2.0).
    pub fn mfp_step_end_parallel(
        ctx: *mut mfp_context,
        hits: *const mfp_hit,
        hit_count: i32,
        outputs: *mut mfp_frame_output,
        parallel_for: mfp_parallel_for_fn,
        parallel_user: *mut c_void,
    ) -> mfp_status;
    /// The rays of the last successful step of limbs with debug_rays on.
    pub fn mfp_get_debug_rays(
        ch: *const mfp_character,
        out: *mut mfp_debug_ray,
        capacity: i32,
        count: *mut i32,
    ) -> mfp_status;

    /// Saves the character's state; buffer NULL asks for the size.
    pub fn mfp_save_state(ch: *const mfp_character, buffer: *mut c_void, capacity: usize, written: *mut usize)
        -> mfp_status;
    /// Replaces the character's state with a saved one.
    pub fn mfp_load_state(ch: *mut mfp_character, buffer: *const c_void, size: usize) -> mfp_status;
    /// A 64-bit hash of the state.
    pub fn mfp_state_hash(ch: *const mfp_character, out: *mut u64) -> mfp_status;

    /// Closed-form two-bone IK.
    pub fn mfp_solve_two_bone(input: *const mfp_two_bone_input, out: *mut mfp_two_bone_output) -> mfp_status;

    /// Creates an empty reference ground; allocator may be NULL.
    pub fn mfp_ground_create(allocator: *const mfp_allocator, out: *mut *mut mfp_ground) -> mfp_status;
    /// Destroys a ground. NULL is a no-op.
    pub fn mfp_ground_destroy(g: *mut mfp_ground);
    /// Adds a two-sided plane.
    pub fn mfp_ground_add_plane(g: *mut mfp_ground, point: mfp_vec3, normal: mfp_vec3, layer: i32) -> mfp_status;
    /// Adds an oriented box.
    pub fn mfp_ground_add_box(
        g: *mut mfp_ground,
        center: mfp_vec3,
        half_extents: mfp_vec3,
        rotation: mfp_quat,
        layer: i32,
    ) -> mfp_status;
    /// Adds a heightfield of columns x rows heights, y up.
    pub fn mfp_ground_add_heightfield(
        g: *mut mfp_ground,
        origin: mfp_vec3,
        cell_size: mfp_fixed,
        columns: i32,
        rows: i32,
        heights: *const mfp_fixed,
        layer: i32,
    ) -> mfp_status;
    /// Adds index_count / 3 triangles.
    pub fn mfp_ground_add_triangles(
        g: *mut mfp_ground,
        vertices: *const mfp_vec3,
        vertex_count: i32,
        indices: *const i32,
        index_count: i32,
        layer: i32,
    ) -> mfp_status;
    /// 2.0. The velocity (m/s) hits on shape report as surface_velocity; does not move it.
    pub fn mfp_ground_set_velocity(g: *mut mfp_ground, shape: i32, velocity: mfp_vec3) -> mfp_status;
    /// 2.0. Moves shape by delta.
    pub fn mfp_ground_move_shape(g: *mut mfp_ground, shape: i32, delta: mfp_vec3) -> mfp_status;
    /// An mfp_raycast_fn over the ground passed as user pointer.
    pub fn mfp_ground_raycast(rays: *const mfp_ray, hits: *mut mfp_hit, count: i32, ground: *mut c_void) -> i32;
}
