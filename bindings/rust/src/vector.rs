//! `Vec3` and `Quat`: the library's vector and rotation, in [`Fixed`].
use core::ops::{Add, Mul, Neg, Sub};

use crate::sys;
use crate::Fixed;

/// A vector of three [`Fixed`]: the same layout as `mfp_vec3`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Vec3 {
    /// X.
    pub x: Fixed,
    /// Y.
    pub y: Fixed,
    /// Z.
    pub z: Fixed,
}

impl Vec3 {
    /// (0, 0, 0).
    pub const ZERO: Vec3 = Vec3::new(Fixed::ZERO, Fixed::ZERO, Fixed::ZERO);
    /// (0, 1, 0), the default up vector.
    pub const Y: Vec3 = Vec3::new(Fixed::ZERO, Fixed::ONE, Fixed::ZERO);

    /// From its components.
    pub const fn new(x: Fixed, y: Fixed, z: Fixed) -> Vec3 {
        Vec3 { x, y, z }
    }

    /// From floats, each by [`Fixed::from_f32`].
    pub fn from_f32(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::new(Fixed::from_f32(x), Fixed::from_f32(y), Fixed::from_f32(z))
    }

    /// From doubles, each by [`Fixed::from_f64`].
    pub fn from_f64(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3::new(Fixed::from_f64(x), Fixed::from_f64(y), Fixed::from_f64(z))
    }

    /// As floats.
    pub fn to_f32(self) -> [f32; 3] {
        [self.x.to_f32(), self.y.to_f32(), self.z.to_f32()]
    }

    /// As doubles (exact).
    pub fn to_f64(self) -> [f64; 3] {
        [self.x.to_f64(), self.y.to_f64(), self.z.to_f64()]
    }

    /// The dot product, with each product rounded as `Fixed` multiplies.
    pub fn dot(self, o: Vec3) -> Fixed {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
}

impl Add for Vec3 {
    type Output = Vec3;
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for Vec3 {
    type Output = Vec3;
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Neg for Vec3 {
    type Output = Vec3;
    fn neg(self) -> Vec3 {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<Fixed> for Vec3 {
    type Output = Vec3;
    fn mul(self, s: Fixed) -> Vec3 {
        Vec3::new(self.x * s, self.y * s, self.z * s)
    }
}

impl From<sys::mfp_vec3> for Vec3 {
    fn from(v: sys::mfp_vec3) -> Vec3 {
        Vec3::new(Fixed::from_raw(v.x), Fixed::from_raw(v.y), Fixed::from_raw(v.z))
    }
}

impl From<Vec3> for sys::mfp_vec3 {
    fn from(v: Vec3) -> sys::mfp_vec3 {
        sys::mfp_vec3 { x: v.x.raw(), y: v.y.raw(), z: v.z.raw() }
    }
}

/// A unit quaternion (q * v * conj(q) rotates v): the same layout as `mfp_quat`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Quat {
    /// X.
    pub x: Fixed,
    /// Y.
    pub y: Fixed,
    /// Z.
    pub z: Fixed,
    /// W, the scalar part.
    pub w: Fixed,
}

impl Quat {
    /// No rotation.
    pub const IDENTITY: Quat = Quat::new(Fixed::ZERO, Fixed::ZERO, Fixed::ZERO, Fixed::ONE);

    /// All zero: not a rotation, what zeroed outputs hold.
    pub const ZERO: Quat = Quat::new(Fixed::ZERO, Fixed::ZERO, Fixed::ZERO, Fixed::ZERO);

    /// From its components (x, y, z, w).
    pub const fn new(x: Fixed, y: Fixed, z: Fixed, w: Fixed) -> Quat {
        Quat { x, y, z, w }
    }

    /// From floats (x, y, z, w), each by [`Fixed::from_f32`].
    pub fn from_f32(x: f32, y: f32, z: f32, w: f32) -> Quat {
        Quat::new(Fixed::from_f32(x), Fixed::from_f32(y), Fixed::from_f32(z), Fixed::from_f32(w))
    }

    /// From doubles (x, y, z, w), each by [`Fixed::from_f64`].
    pub fn from_f64(x: f64, y: f64, z: f64, w: f64) -> Quat {
        Quat::new(Fixed::from_f64(x), Fixed::from_f64(y), Fixed::from_f64(z), Fixed::from_f64(w))
    }

    /// As doubles (x, y, z, w), exact.
    pub fn to_f64(self) -> [f64; 4] {
        [self.x.to_f64(), self.y.to_f64(), self.z.to_f64(), self.w.to_f64()]
    }
}

impl Default for Quat {
    /// The identity.
    fn default() -> Quat {
        Quat::IDENTITY
    }
}

impl From<sys::mfp_quat> for Quat {
    fn from(q: sys::mfp_quat) -> Quat {
        Quat::new(Fixed::from_raw(q.x), Fixed::from_raw(q.y), Fixed::from_raw(q.z), Fixed::from_raw(q.w))
    }
}

impl From<Quat> for sys::mfp_quat {
    fn from(q: Quat) -> sys::mfp_quat {
        sys::mfp_quat { x: q.x.raw(), y: q.y.raw(), z: q.z.raw(), w: q.w.raw() }
    }
}
