//! `Fixed`, the Q16.16 number every value of the library is made of.
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::error::{check, Result};
use crate::sys;

/// A Q16.16 fixed-point number: the same bits as `mfp_fixed` and libfixmath's
/// `fix16_t` (`raw / 65536`).
///
/// Arithmetic **saturates** at [`Fixed::MIN`] / [`Fixed::MAX`] and never
/// wraps: `+` and `-` clamp the exact result, `*` and `/` round to nearest
/// and then clamp, both with halves away from zero (`*` as libfixmath's
/// `fix16_smul`). For every product in range `*` is bit-identical to
/// `fix16_mul` (which returns the sentinel `0x80000000` on overflow instead,
/// a value that would be a silent wrong number here). `/` is the exact
/// quotient so rounded (libfixmath's `fix16_div` is not always nearest), the
/// same as the C++ and C# bindings' `/`. Division by zero panics, as it does
/// for Rust integers.
///
/// ```
/// use mfp::Fixed;
/// let a = Fixed::from_f64(1.5);
/// let b = Fixed::from_f64(2.25);
/// assert_eq!((a * b).to_f64(), 3.375);
/// assert_eq!(Fixed::from_int(3).raw(), 3 * 65536);
/// assert!(Fixed::MAX + Fixed::ONE == Fixed::MAX); // saturates
/// ```
#[repr(transparent)]
#[derive(Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Fixed(i32);

impl Fixed {
    /// 0.
    pub const ZERO: Fixed = Fixed(0);
    /// 1.0.
    pub const ONE: Fixed = Fixed(sys::MFP_FIXED_ONE);
    /// The largest value, 32767.99998.
    pub const MAX: Fixed = Fixed(i32::MAX);
    /// The smallest value, -32768.
    pub const MIN: Fixed = Fixed(i32::MIN);
    /// The smallest positive value, 1/65536.
    pub const EPSILON: Fixed = Fixed(1);

    /// The number with these bits.
    pub const fn from_raw(raw: i32) -> Fixed {
        Fixed(raw)
    }

    /// The bits.
    pub const fn raw(self) -> i32 {
        self.0
    }

    /// An integer, saturated to the range (-32768..=32767).
    pub const fn from_int(v: i32) -> Fixed {
        Fixed(saturate(v as i64 * sys::MFP_FIXED_ONE as i64))
    }

    /// Rounded to nearest (halves away from zero), saturated, NaN -> 0; by
    /// the library's exact `mfp_fixed_from_float`.
    pub fn from_f32(v: f32) -> Fixed {
        // SAFETY: a pure function of its argument.
        Fixed(unsafe { sys::mfp_fixed_from_float(v) })
    }

    /// As [`Fixed::from_f32`], by `mfp_fixed_from_double`.
    pub fn from_f64(v: f64) -> Fixed {
        // SAFETY: a pure function of its argument.
        Fixed(unsafe { sys::mfp_fixed_from_double(v) })
    }

    /// Like [`Fixed::from_f64`], but [`crate::Error::Range`] for NaN,
    /// infinities and values that would saturate.
    pub fn try_from_f64(v: f64) -> Result<Fixed> {
        let mut out = 0;
        // SAFETY: out is a valid pointer for the call.
        check(unsafe { sys::mfp_fixed_from_double_checked(v, &mut out) })?;
        Ok(Fixed(out))
    }

    /// `raw / 65536` rounded to the nearest float (ties to even).
    pub fn to_f32(self) -> f32 {
        // SAFETY: a pure function of its argument.
        unsafe { sys::mfp_fixed_to_float(self.0) }
    }

    /// `raw / 65536`, exact.
    pub fn to_f64(self) -> f64 {
        // SAFETY: a pure function of its argument.
        unsafe { sys::mfp_fixed_to_double(self.0) }
    }

    /// The absolute value, saturated (|MIN| = MAX).
    pub const fn abs(self) -> Fixed {
        Fixed(self.0.saturating_abs())
    }
}

/// Clamps a 64-bit raw value to the i32 range.
const fn saturate(v: i64) -> i32 {
    if v > i32::MAX as i64 {
        i32::MAX
    } else if v < i32::MIN as i64 {
        i32::MIN
    } else {
        v as i32
    }
}

/// n / d rounded to nearest, halves away from zero (d > 0).
const fn div_round(n: i64, d: i64) -> i64 {
    // n / d rounded half away from zero (d != 0); |n| < 2^63 - |d| here.
    let (un, ud) = (n.unsigned_abs(), d.unsigned_abs());
    let q = ((un + ud / 2) / ud) as i64;
    if (n < 0) != (d < 0) {
        -q
    } else {
        q
    }
}

impl Add for Fixed {
    type Output = Fixed;
    fn add(self, rhs: Fixed) -> Fixed {
        Fixed(self.0.saturating_add(rhs.0))
    }
}

impl Sub for Fixed {
    type Output = Fixed;
    fn sub(self, rhs: Fixed) -> Fixed {
        Fixed(self.0.saturating_sub(rhs.0))
    }
}

impl Neg for Fixed {
    type Output = Fixed;
    fn neg(self) -> Fixed {
        Fixed(self.0.saturating_neg())
    }
}

impl Mul for Fixed {
    type Output = Fixed;
    fn mul(self, rhs: Fixed) -> Fixed {
        // |a * b| <= 2^62: no overflow in i64.
        let product = self.0 as i64 * rhs.0 as i64;
        Fixed(saturate(div_round(product, 65536)))
    }
}

impl Div for Fixed {
    type Output = Fixed;
    /// Rounded to nearest, ties away from zero, saturated: the same rule as
    /// `*`, and the same result as the C++ and C# bindings' `/`, so clients
    /// in different languages agree. Panics when `rhs` is zero, as integer
    /// division does.
    fn div(self, rhs: Fixed) -> Fixed {
        assert!(rhs.0 != 0, "attempt to divide a Fixed by zero");
        // |a * 65536| < 2^47: no overflow in i64.
        Fixed(saturate(div_round((self.0 as i64) << 16, rhs.0 as i64)))
    }
}

macro_rules! assign_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Fixed {
            fn $method(&mut self, rhs: Fixed) {
                *self = *self $op rhs;
            }
        }
    };
}
assign_op!(AddAssign, add_assign, +);
assign_op!(SubAssign, sub_assign, -);
assign_op!(MulAssign, mul_assign, *);
assign_op!(DivAssign, div_assign, /);

impl From<i16> for Fixed {
    /// Exact: every i16 fits.
    fn from(v: i16) -> Fixed {
        Fixed::from_int(v as i32)
    }
}

impl fmt::Debug for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Fixed({} = {:#x})", self.to_f64(), self.0)
    }
}

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.to_f64(), f)
    }
}
