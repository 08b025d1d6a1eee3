//! Rays, hits, the [`Raycaster`] trait and the `extern "C"` trampoline that
//! lets a Rust closure serve as the library's raycast callback.
use core::ffi::c_void;
use core::num::NonZeroI32;
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::limb::{Limb, RayKind};
use crate::sys;
use crate::{Fixed, Vec3};

/// One ray of a step: the same layout as `mfp_ray`, so the library's rays
/// reach a [`Raycaster`] without a copy.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ray {
    /// World space.
    pub origin: Vec3,
    /// Unit length: minus the limb's up vector.
    pub direction: Vec3,
    /// Metres along direction.
    pub max_distance: Fixed,
    /// Metres. 0: a thin ray; above 0: a sphere of this radius, centred on
    /// origin, swept along direction (the limb's `foot_radius`). The engine
    /// must honour it with a sphere cast (a PhysX sweep, Unity's
    /// SpherecastCommand), or the foot falls through gaps the sphere spans.
    pub radius: Fixed,
    /// The character's layer mask: ignore layers not in it.
    pub layer_mask: u32,
    /// Index in the `step_many` batch (0 for a single step).
    pub character: i32,
    /// The limb id (`MFP_LIMB_*`); see [`Ray::limb`].
    pub limb: i32,
    /// The ray kind (`MFP_RAY_*`); see [`Ray::kind`].
    pub kind: i32,
    /// 1: cast from the planted position.
    pub from_plant: i32,
}

impl Ray {
    /// The limb that cast it.
    pub fn limb(&self) -> Option<Limb> {
        Limb::try_from(self.limb).ok()
    }

    /// Foot, toe or side.
    pub fn kind(&self) -> Option<RayKind> {
        RayKind::try_from(self.kind).ok()
    }

    /// Whether it was cast from the limb's plant.
    pub fn is_from_plant(&self) -> bool {
        self.from_plant != 0
    }

    /// origin + direction * distance, in [`Fixed`] arithmetic.
    pub fn point_at(&self, distance: Fixed) -> Vec3 {
        self.origin + self.direction * distance
    }
}

/// What a ray hit: the same layout as `mfp_hit`. The fields are plain
/// integers so that a raycaster may write anything; mfp treats a hit that
/// contradicts its ray as a miss.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Hit {
    /// 0 miss, 1 hit.
    pub hit: i32,
    /// How far the ray (a sphere's centre) travelled, 0..max_distance.
    pub distance: Fixed,
    /// The contact on the surface: within radius + 1/256 m of
    /// origin + direction * distance (for a thin ray, that point itself).
    pub point: Vec3,
    /// Surface normal at the contact, facing the ray origin; any length but zero.
    pub normal: Vec3,
    /// Metres per second of the surface at `point` (a moving platform); zero,
    /// the default, for static ground. A planted foot moves with it.
    pub surface_velocity: Vec3,
}

impl Hit {
    /// A miss: every field 0.
    pub const MISS: Hit =
        Hit { hit: 0, distance: Fixed::ZERO, point: Vec3::ZERO, normal: Vec3::ZERO, surface_velocity: Vec3::ZERO };

    /// A hit on static ground at `distance` along a thin `ray`, its point
    /// computed by [`Ray::point_at`].
    pub fn on_ray(ray: &Ray, distance: Fixed, normal: Vec3) -> Hit {
        Hit { hit: 1, distance, point: ray.point_at(distance), normal, surface_velocity: Vec3::ZERO }
    }

    /// The same hit on a surface moving at `velocity` (m/s).
    pub fn with_surface_velocity(self, velocity: Vec3) -> Hit {
        Hit { surface_velocity: velocity, ..self }
    }

    /// Whether it is a hit.
    pub fn is_hit(&self) -> bool {
        self.hit != 0
    }
}

/// A raycaster's failure: the non-zero code the callback returns, after
/// which the step fails with [`crate::Error::Callback`] and changes nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RaycastError {
    code: NonZeroI32,
}

impl RaycastError {
    /// Code 1.
    pub const fn new() -> RaycastError {
        match NonZeroI32::new(1) {
            Some(code) => RaycastError { code },
            None => unreachable!(),
        }
    }

    /// A specific code; `None` for 0, which means success.
    pub const fn with_code(code: i32) -> Option<RaycastError> {
        match NonZeroI32::new(code) {
            Some(code) => Some(RaycastError { code }),
            None => None,
        }
    }

    /// The code returned to the library.
    pub const fn code(self) -> i32 {
        self.code.get()
    }
}

impl Default for RaycastError {
    fn default() -> RaycastError {
        RaycastError::new()
    }
}

/// Casts a step's rays: fill `hits[i]` for `rays[i]` (both slices have the
/// same length, and `hits` starts as misses). mfp calls it exactly once per
/// step with every ray of the step, and not at all when there are none.
///
/// Closures `FnMut(&[Ray], &mut [Hit]) -> Result<(), RaycastError>` are
/// raycasters, and so is a [`crate::Ground`] (owned or borrowed). A panic
/// inside fails the step and is resumed once the library has returned; it
/// never unwinds through C.
pub trait Raycaster {
    /// Fills `hits` for `rays`; an error fails the step.
    fn raycast(&mut self, rays: &[Ray], hits: &mut [Hit]) -> Result<(), RaycastError>;
}

impl<F> Raycaster for F
where
    F: FnMut(&[Ray], &mut [Hit]) -> Result<(), RaycastError>,
{
    fn raycast(&mut self, rays: &[Ray], hits: &mut [Hit]) -> Result<(), RaycastError> {
        self(rays, hits)
    }
}

/// What the trampoline's user pointer points at: the context's raycaster and
/// the payload of a panic caught in it, taken by the stepping call.
pub(crate) struct CallbackSlot<'r> {
    pub(crate) raycaster: Option<Box<dyn Raycaster + Send + 'r>>,
    pub(crate) panic: Option<Box<dyn Any + Send + 'static>>,
}

/// The `mfp_raycast_fn` of every context made with a Rust raycaster.
///
/// # Safety
/// `user` is the context's `CallbackSlot`, which nothing else references
/// while a step runs (the context's stepping guard ensures it).
pub(crate) unsafe extern "C" fn trampoline(
    rays: *const sys::mfp_ray,
    hits: *mut sys::mfp_hit,
    count: i32,
    user: *mut c_void,
) -> i32 {
    let slot = &mut *(user as *mut CallbackSlot<'_>);
    let Some(raycaster) = slot.raycaster.as_mut() else { return 1 };
    let count = match usize::try_from(count) {
        Ok(count) => count,
        Err(_) => return 1,
    };
    let (rays, hits): (&[Ray], &mut [Hit]) = if count == 0 || rays.is_null() || hits.is_null() {
        (&[], &mut [])
    } else {
        // Ray and Hit have the layouts of mfp_ray and mfp_hit (tests/layout.rs),
        // and every bit pattern is a valid value of theirs.
        (
            core::slice::from_raw_parts(rays as *const Ray, count),
            core::slice::from_raw_parts_mut(hits as *mut Hit, count),
        )
    };
    match catch_unwind(AssertUnwindSafe(|| raycaster.raycast(rays, hits))) {
        Ok(Ok(())) => 0,
        Ok(Err(e)) => e.code(),
        Err(payload) => {
            slot.panic = Some(payload);
            1
        }
    }
}
