//! `Ground`: the library's deterministic reference ray caster.
use core::ptr::{self, NonNull};

use crate::error::{check, Error, Result};
use crate::raycast::{Hit, RaycastError, Raycaster, Ray};
use crate::sys;
use crate::{Fixed, Quat, Vec3};

/// Planes, boxes, heightfields and triangle meshes, each on a layer 0..31,
/// ray cast (and sphere cast, for rays with a radius) in integer arithmetic: for tests, tools and engines without a
/// physics engine. A ray sees the layers in its mask and reports the nearest
/// hit. Use it as a context's raycaster: owned or borrowed through the
/// trampoline ([`crate::Context::new`]), or borrowed as the native callback
/// ([`crate::Context::with_ground`]).
///
/// `Send` and `Sync`: adding shapes needs `&mut self`, and ray casting only
/// reads the ground.
///
/// ```
/// use mfp::{Ground, Vec3};
/// let mut ground = Ground::new()?;
/// ground.add_plane(Vec3::ZERO, Vec3::Y, 0)?;
/// assert_eq!(ground.add_plane(Vec3::ZERO, Vec3::Y, 32), Err(mfp::Error::InvalidArg));
/// # Ok::<(), mfp::Error>(())
/// ```
pub struct Ground {
    raw: NonNull<sys::mfp_ground>,
}

// SAFETY: the ground is only mutated through &mut self, and
// mfp_ground_raycast reads it as const (capi/src/ground_api.cpp).
unsafe impl Send for Ground {}
unsafe impl Sync for Ground {}

/// A layer as the library takes it; past i32 it is as invalid as 32.
fn layer_id(layer: u32) -> Result<i32> {
    i32::try_from(layer).map_err(|_| Error::InvalidArg)
}

impl Ground {
    /// An empty ground (malloc/free).
    pub fn new() -> Result<Ground> {
        let mut raw = ptr::null_mut();
        // SAFETY: NULL allocator means malloc/free; raw receives the ground.
        check(unsafe { sys::mfp_ground_create(ptr::null(), &mut raw) })?;
        Ok(Ground { raw: NonNull::new(raw).ok_or(Error::NoMemory)? })
    }

    pub(crate) fn as_raw(&self) -> *mut sys::mfp_ground {
        self.raw.as_ptr()
    }

    /// A two-sided plane through `point`; `normal` any non-zero direction.
    pub fn add_plane(&mut self, point: Vec3, normal: Vec3, layer: u32) -> Result<()> {
        // SAFETY: live ground.
        check(unsafe { sys::mfp_ground_add_plane(self.as_raw(), point.into(), normal.into(), layer_id(layer)?) })
    }

    /// A box; `half_extents` > 0 on each axis, `rotation` a rotation.
    pub fn add_box(&mut self, center: Vec3, half_extents: Vec3, rotation: Quat, layer: u32) -> Result<()> {
        let layer = layer_id(layer)?;
        // SAFETY: live ground.
        check(unsafe {
            sys::mfp_ground_add_box(self.as_raw(), center.into(), half_extents.into(), rotation.into(), layer)
        })
    }

    /// A grid of `columns` x `rows` heights (each >= 2), y up: vertex (c, r)
    /// at origin + (c * cell_size, heights[r * columns + c], r * cell_size).
    /// [`Error::InvalidArg`] when `heights` does not hold columns * rows values.
    pub fn add_heightfield(
        &mut self,
        origin: Vec3,
        cell_size: Fixed,
        columns: usize,
        rows: usize,
        heights: &[Fixed],
        layer: u32,
    ) -> Result<()> {
        if columns.checked_mul(rows) != Some(heights.len()) {
            return Err(Error::InvalidArg);
        }
        let c = i32::try_from(columns).map_err(|_| Error::InvalidArg)?;
        let r = i32::try_from(rows).map_err(|_| Error::InvalidArg)?;
        let layer = layer_id(layer)?;
        // SAFETY: live ground; heights holds columns * rows values (Fixed is an i32).
        check(unsafe {
            sys::mfp_ground_add_heightfield(self.as_raw(), origin.into(), cell_size.raw(), c, r, heights.as_ptr().cast(), layer)
        })
    }

    /// `indices.len() / 3` triangles over `vertices`.
    pub fn add_triangles(&mut self, vertices: &[Vec3], indices: &[i32], layer: u32) -> Result<()> {
        let vc = i32::try_from(vertices.len()).map_err(|_| Error::InvalidArg)?;
        let ic = i32::try_from(indices.len()).map_err(|_| Error::InvalidArg)?;
        let layer = layer_id(layer)?;
        // SAFETY: live ground; Vec3 has the layout of mfp_vec3; the counts are the slices'.
        check(unsafe {
            sys::mfp_ground_add_triangles(self.as_raw(), vertices.as_ptr().cast(), vc, indices.as_ptr(), ic, layer)
        })
    }

    /// Shapes are numbered in the order they were added, from 0, whatever
    /// their kind. Sets the velocity (m/s, each component within
    /// ±MFP_MAX_LENGTH) that hits on `shape` report as
    /// [`Hit::surface_velocity`]: a moving platform. It does not move the
    /// shape ([`Ground::move_shape`] does). Every shape starts at zero.
    /// [`Error::InvalidArg`] for no such shape, [`Error::Range`] for a
    /// velocity out of range; either way nothing changes.
    pub fn set_velocity(&mut self, shape: usize, velocity: Vec3) -> Result<()> {
        let shape = i32::try_from(shape).map_err(|_| Error::InvalidArg)?;
        // SAFETY: live ground, mutated through &mut self.
        check(unsafe { sys::mfp_ground_set_velocity(self.as_raw(), shape, velocity.into()) })
    }

    /// Moves `shape` (numbered as for [`Ground::set_velocity`]) by `delta`,
    /// for tools and tests that animate a platform. [`Error::Range`], and the
    /// shape unmoved, when any of its points would leave
    /// ±MFP_MAX_COORDINATE; [`Error::InvalidArg`] for no such shape.
    pub fn move_shape(&mut self, shape: usize, delta: Vec3) -> Result<()> {
        let shape = i32::try_from(shape).map_err(|_| Error::InvalidArg)?;
        // SAFETY: live ground, mutated through &mut self.
        check(unsafe { sys::mfp_ground_move_shape(self.as_raw(), shape, delta.into()) })
    }

    /// Casts `rays`, writing `hits[i]` for `rays[i]` (the nearest hit, or a
    /// miss). Panics if the slices differ in length.
    pub fn raycast(&self, rays: &[Ray], hits: &mut [Hit]) {
        assert_eq!(rays.len(), hits.len(), "one hit per ray");
        let Ok(count) = i32::try_from(rays.len()) else { panic!("too many rays") };
        // SAFETY: live ground, read only; Ray and Hit have the C layouts.
        let status = unsafe {
            sys::mfp_ground_raycast(rays.as_ptr().cast(), hits.as_mut_ptr().cast(), count, self.as_raw().cast())
        };
        debug_assert_eq!(status, 0, "mfp_ground_raycast fails only for NULL or a negative count");
    }
}

impl Drop for Ground {
    fn drop(&mut self) {
        // SAFETY: owned, live ground.
        unsafe { sys::mfp_ground_destroy(self.raw.as_ptr()) }
    }
}

impl Raycaster for &Ground {
    fn raycast(&mut self, rays: &[Ray], hits: &mut [Hit]) -> core::result::Result<(), RaycastError> {
        Ground::raycast(self, rays, hits);
        Ok(())
    }
}

impl Raycaster for Ground {
    fn raycast(&mut self, rays: &[Ray], hits: &mut [Hit]) -> core::result::Result<(), RaycastError> {
        Ground::raycast(self, rays, hits);
        Ok(())
    }
}
