//! Fixed arithmetic: hand-derived values, and bit-identity with libfixmath
//! (linked with the library) over many operands.
use mfp::Fixed;

extern "C" {
    fn fix16_mul(a: i32, b: i32) -> i32;
    fn fix16_smul(a: i32, b: i32) -> i32;
}

/// The exact quotient a / b in Q16.16, by remainder in i128: rounded half away
/// from zero, then clamped to i32.
fn exact_quotient(a: i32, b: i32) -> i32 {
    let (n, d) = ((a as i128) << 16, b as i128);
    let (mut q, r) = (n / d, n % d);
    if 2 * r.abs() >= d.abs() {
        q += if (n < 0) == (d < 0) { 1 } else { -1 };
    }
    q.clamp(i32::MIN as i128, i32::MAX as i128) as i32
}

fn f(raw: i32) -> Fixed {
    Fixed::from_raw(raw)
}

#[test]
fn products_by_hand() {
    // 1.5 = 98304, 2.25 = 147456, 3.375 = 221184 (x 65536).
    assert_eq!(f(98304) * f(147456), f(221184));
    assert_eq!(f(-98304) * f(147456), f(-221184));
    assert_eq!(f(-32768) * f(-32768), f(16384)); // -0.5 * -0.5 = 0.25
    // Tiny products round to nearest, halves away from zero.
    assert_eq!(Fixed::EPSILON * Fixed::EPSILON, Fixed::ZERO); // 2^-32
    assert_eq!(f(32768) * Fixed::EPSILON, f(1)); // exactly half an ulp: up
    assert_eq!(f(-32768) * Fixed::EPSILON, f(-1)); // and down
    assert_eq!(f(32767) * Fixed::EPSILON, f(0)); // just under half
    assert_eq!(f(98304) * Fixed::EPSILON, f(2)); // 1.5 ulp -> 2
    assert_eq!(f(-98304) * Fixed::EPSILON, f(-2));
    // Out of range saturates.
    assert_eq!(Fixed::from_int(200) * Fixed::from_int(200), Fixed::MAX);
    assert_eq!(Fixed::from_int(-200) * Fixed::from_int(200), Fixed::MIN);
}

#[test]
fn sums_quotients_and_order() {
    assert_eq!(Fixed::ONE + Fixed::ONE, Fixed::from_int(2));
    assert_eq!(Fixed::MAX + Fixed::EPSILON, Fixed::MAX);
    assert_eq!(Fixed::MIN - Fixed::EPSILON, Fixed::MIN);
    assert_eq!(-Fixed::MIN, Fixed::MAX);
    assert_eq!(-f(98304), f(-98304));
    assert_eq!(Fixed::ONE / Fixed::from_int(3), f(21845)); // 21845.33
    assert_eq!(Fixed::from_int(2) / Fixed::from_int(3), f(43691)); // 43690.67
    assert_eq!(Fixed::from_int(-2) / Fixed::from_int(3), f(-43691));
    assert_eq!(Fixed::from_int(2) / Fixed::from_int(-3), f(-43691));
    assert_eq!(Fixed::from_int(1000) / Fixed::EPSILON, Fixed::MAX);
    let mut x = Fixed::from_int(5);
    x -= Fixed::ONE;
    x *= Fixed::from_f64(0.5);
    x /= Fixed::from_int(4);
    x += Fixed::from_f64(0.25);
    assert_eq!(x, Fixed::from_f64(0.75));
    assert!(Fixed::from_int(-1) < Fixed::ZERO && Fixed::ZERO < Fixed::EPSILON);
    assert_eq!(Fixed::from_int(-3).max(Fixed::ONE), Fixed::ONE);
    assert_eq!(Fixed::MIN.abs(), Fixed::MAX);
}

#[test]
#[should_panic(expected = "divide a Fixed by zero")]
fn division_by_zero_panics() {
    let _ = Fixed::ONE / Fixed::ZERO;
}

#[test]
fn conversions() {
    assert_eq!(Fixed::from_f32(1.5).raw(), 98304);
    assert_eq!(Fixed::from_f64(-2.25).raw(), -147456);
    assert_eq!(Fixed::from_f64(0.5 / 65536.0).raw(), 1); // halves away from zero
    assert_eq!(Fixed::from_f64(-0.5 / 65536.0).raw(), -1);
    assert_eq!(Fixed::from_f64(0.49 / 65536.0).raw(), 0);
    assert_eq!(Fixed::from_f64(f64::NAN), Fixed::ZERO);
    assert_eq!(Fixed::from_f64(1e9), Fixed::MAX);
    assert_eq!(Fixed::from_f32(-1e9), Fixed::MIN);
    assert_eq!(Fixed::try_from_f64(1e9), Err(mfp::Error::Range));
    assert_eq!(Fixed::try_from_f64(f64::INFINITY), Err(mfp::Error::Range));
    assert_eq!(Fixed::try_from_f64(-0.75), Ok(f(-49152)));
    assert_eq!(f(-49152).to_f64(), -0.75);
    assert_eq!(Fixed::MAX.to_f64(), 32767.0 + 65535.0 / 65536.0); // exact
    assert_eq!(Fixed::MAX.to_f32(), 32768.0); // 24 bits: rounded to nearest
    assert_eq!(f(1).to_f32(), 1.0 / 65536.0);
    assert_eq!(Fixed::from_int(3).raw(), 196608);
    assert_eq!(Fixed::from_int(-32768), Fixed::MIN);
    assert_eq!(Fixed::from_int(40000), Fixed::MAX);
    assert_eq!(Fixed::from(-7i16).raw(), -7 * 65536);
    assert_eq!(Fixed::from_raw(12345).raw(), 12345);
    assert_eq!(Fixed::from_f64(0.1).to_string(), "0.100006103515625");
}

/// Operands: edge values and a deterministic spread over every magnitude.
fn operands() -> Vec<i32> {
    let mut v = vec![0, 1, -1, 2, -2, 32767, 32768, -32768, 65535, 65536, -65536, i32::MAX, i32::MIN, i32::MIN + 1];
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    for i in 0..3000 {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let shift = i % 32; // every magnitude, not only huge numbers
        v.push(((s >> 32) as i32) >> shift);
    }
    v
}

#[test]
fn mul_is_bit_identical_to_libfixmath() {
    let ops = operands();
    let (mut in_range, mut saturated) = (0, 0);
    for &a in &ops {
        for &b in ops.iter().step_by(7) {
            let ours = (f(a) * f(b)).raw();
            let theirs = unsafe { fix16_mul(a, b) };
            if theirs != i32::MIN {
                assert_eq!(ours, theirs, "{a} * {b}");
                in_range += 1;
            } else {
                saturated += 1;
            }
            assert_eq!(ours, unsafe { fix16_smul(a, b) }, "{a} * {b} saturating");
        }
    }
    assert!(in_range > 100_000 && saturated > 10_000, "{in_range} in range, {saturated} saturated");
}

#[test]
fn div_is_the_exact_quotient_rounded_and_saturated() {
    let ops = operands();
    let mut n = 0;
    for &a in &ops {
        for &b in ops.iter().step_by(11).filter(|&&b| b != 0) {
            assert_eq!((f(a) / f(b)).raw(), exact_quotient(a, b), "{a} / {b}");
            n += 1;
        }
    }
    assert!(n > 500_000);
    // By hand: 1/3 = 21845.33 ulps, 2/3 = 43690.67, and their negatives.
    assert_eq!((Fixed::ONE / Fixed::from_int(3)).raw(), 21845);
    assert_eq!((Fixed::from_int(2) / Fixed::from_int(3)).raw(), 43691);
    assert_eq!((Fixed::from_int(2) / Fixed::from_int(-3)).raw(), -43691);
}
