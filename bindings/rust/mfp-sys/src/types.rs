//! The structs, handles and callback type of mfp.h, field for field.
use core::ffi::c_void;

/// Q16.16 fixed point: the same bits as libfixmath's fix16_t.
pub type mfp_fixed = i32;
/// 0 ok, negative error (`MFP_ERR_*`).
pub type mfp_status = i32;

/// A vector of three Q16.16 numbers.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_vec3 {
    /// X.
    pub x: mfp_fixed,
    /// Y.
    pub y: mfp_fixed,
    /// Z.
    pub z: mfp_fixed,
}

/// A unit quaternion: q * v * conj(q) rotates v.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_quat {
    /// X.
    pub x: mfp_fixed,
    /// Y.
    pub y: mfp_fixed,
    /// Z.
    pub z: mfp_fixed,
    /// W (the scalar part).
    pub w: mfp_fixed,
}

/// One ray of a step.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_ray {
    /// World space.
    pub origin: mfp_vec3,
    /// Unit length: minus the limb's up vector.
    pub direction: mfp_vec3,
    /// Metres along direction.
    pub max_distance: mfp_fixed,
    /// 2.0. 0: a ray; > 0: a sphere of this radius swept along direction (the limb's foot_radius).
    pub radius: mfp_fixed,
    /// The character's mask.
    pub layer_mask: u32,
    /// Index in the mfp_step_many batch (0 for mfp_step).
    pub character: i32,
    /// MFP_LIMB_*.
    pub limb: i32,
    /// MFP_RAY_*.
    pub kind: i32,
    /// 1: cast from the planted position.
    pub from_plant: i32,
}

/// What a ray hit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct mfp_hit {
    /// 0 miss, 1 hit.
    pub hit: i32,
    /// How far the ray (a sphere's centre) travelled, 0..max_distance.
    pub distance: mfp_fixed,
    /// The contact on the surface: within radius + 1/256 m of origin + direction * distance.
    pub point: mfp_vec3,
    /// Surface normal at the contact, facing the ray origin.
    pub normal: mfp_vec3,
    /// 2.0. m/s of the surface at point (a moving platform); 0 for static ground.
    pub surface_velocity: mfp_vec3,
}

/// The raycast callback: fills `hits[i]` for `rays[i]`; non-zero fails the step.
pub type mfp_raycast_fn =
    Option<unsafe extern "C" fn(rays: *const mfp_ray, hits: *mut mfp_hit, count: i32, user: *mut c_void) -> i32>;

/// A piece of a parallel step's work, items `[first, first + count)` (2.0): the engine's
/// parallel-for calls it with the job it was given, from any thread.
pub type mfp_job_fn = Option<unsafe extern "C" fn(job: *mut c_void, first: i32, count: i32)>;

/// The engine's parallel-for (2.0): runs `run(job, first, n)` over ranges covering `[0, count)`
/// exactly once each, on any threads, and returns when all have returned; 0, or non-zero when it
/// could not (mfp then runs what is left on the calling thread).
pub type mfp_parallel_for_fn =
    Option<unsafe extern "C" fn(run: mfp_job_fn, job: *mut c_void, count: i32, user: *mut c_void) -> i32>;

/// A custom allocator.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct mfp_allocator {
    /// NULL on failure.
    pub alloc: Option<unsafe extern "C" fn(size: usize, align: usize, user: *mut c_void) -> *mut c_void>,
    /// size as allocated.
    pub free: Option<unsafe extern "C" fn(ptr: *mut c_void, size: usize, user: *mut c_void)>,
    /// Passed to both.
    pub user: *mut c_void,
}

/// What mfp_context_create needs.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct mfp_context_def {
    /// sizeof(mfp_context_def).
    pub struct_size: u32,
    /// Required.
    pub raycast: mfp_raycast_fn,
    /// The callback's last argument.
    pub raycast_user: *mut c_void,
    /// NULL: malloc/free.
    pub allocator: *const mfp_allocator,
}

/// Opaque context handle.
#[repr(C)]
pub struct mfp_context {
    _opaque: [u8; 0],
    _pinned: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
}

/// Opaque character handle.
#[repr(C)]
pub struct mfp_character {
    _opaque: [u8; 0],
    _pinned: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
}

/// Opaque reference-ground handle.
#[repr(C)]
pub struct mfp_ground {
    _opaque: [u8; 0],
    _pinned: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
}
