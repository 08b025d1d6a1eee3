using System;
using System.Globalization;

namespace Mfp
{
    /// <summary>
    /// A Q16.16 fixed-point number: the raw <c>mfp_fixed</c> (libfixmath's <c>fix16_t</c>), blittable.
    /// Conversions from and to float/double go through the library's bit-exact
    /// <c>mfp_fixed_from_float</c> family, so every platform gets the same bits.
    /// The arithmetic operators never wrap and are the same in the C++ and Rust bindings:
    /// <c>+</c>/<c>-</c> saturate; <c>*</c> and <c>/</c> round the exact result to nearest, halves
    /// away from zero, then saturate (<c>*</c> is libfixmath's <c>fix16_smul</c>). Division by zero
    /// throws <see cref="DivideByZeroException"/>.
    /// </summary>
    [Serializable]
    public readonly struct Fixed : IEquatable<Fixed>, IComparable<Fixed>
    {
        /// <summary>The raw Q16.16 bits: value * 65536.</summary>
        public readonly int Raw;

        private Fixed(int raw) { Raw = raw; }

        /// <summary>The raw value of 1.0 (MFP_FIXED_ONE).</summary>
        public const int OneRaw = Native.MFP_FIXED_ONE;
        /// <summary>0.</summary>
        public static readonly Fixed Zero = new Fixed(0);
        /// <summary>1.</summary>
        public static readonly Fixed One = new Fixed(OneRaw);
        /// <summary>The largest value, 32767.99998.</summary>
        public static readonly Fixed MaxValue = new Fixed(int.MaxValue);
        /// <summary>The smallest value, -32768.</summary>
        public static readonly Fixed MinValue = new Fixed(int.MinValue);

        /// <summary>The number with these raw Q16.16 bits.</summary>
        public static Fixed FromRaw(int raw) { return new Fixed(raw); }

        /// <summary>v exactly; ArgumentOutOfRangeException outside -32768..32767.</summary>
        public static Fixed FromInt(int v)
        {
            if (v < -32768 || v > 32767) throw new ArgumentOutOfRangeException("v", v, "outside the Q16.16 range");
            return new Fixed(v * OneRaw);
        }

        /// <summary>Nearest value (halves away from zero), saturated, NaN to 0: mfp_fixed_from_float,
        /// computed in C# (<see cref="FloatConversion"/>), bit-identical and without a native call.</summary>
        public static Fixed FromFloat(float v) { return new Fixed(FloatConversion.FixedFromFloat(v)); }

        /// <summary>Nearest value (halves away from zero), saturated, NaN to 0: mfp_fixed_from_double.</summary>
        public static Fixed FromDouble(double v) { return new Fixed(Native.mfp_fixed_from_double(v)); }

        /// <summary>Like <see cref="FromDouble"/>, but MfpException (MFP_ERR_RANGE) for NaN, infinities
        /// and values that would saturate.</summary>
        public static Fixed FromDoubleChecked(double v)
        {
            int raw;
            MfpException.Check(Native.mfp_fixed_from_double_checked(v, out raw), "mfp_fixed_from_double_checked");
            return new Fixed(raw);
        }

        /// <summary>Raw / 65536 rounded to the nearest float (ties to even): mfp_fixed_to_float,
        /// computed in C# (<see cref="FloatConversion"/>), bit-identical and without a native call.</summary>
        public float ToFloat() { return FloatConversion.FixedToFloat(Raw); }

        /// <summary>Raw / 65536 exactly: mfp_fixed_to_double.</summary>
        public double ToDouble() { return Native.mfp_fixed_to_double(Raw); }

        /// <summary>See <see cref="FromFloat"/>.</summary>
        public static explicit operator Fixed(float v) { return FromFloat(v); }
        /// <summary>See <see cref="FromDouble"/>.</summary>
        public static explicit operator Fixed(double v) { return FromDouble(v); }
        /// <summary>See <see cref="ToFloat"/>.</summary>
        public static explicit operator float(Fixed v) { return v.ToFloat(); }
        /// <summary>See <see cref="ToDouble"/>.</summary>
        public static explicit operator double(Fixed v) { return v.ToDouble(); }

        /// <summary>The sum, saturated.</summary>
        public static Fixed operator +(Fixed a, Fixed b) { return new Fixed(FixedArithmetic.Add(a.Raw, b.Raw)); }
        /// <summary>The difference, saturated.</summary>
        public static Fixed operator -(Fixed a, Fixed b) { return new Fixed(FixedArithmetic.Sub(a.Raw, b.Raw)); }
        /// <summary>0 - a, saturated (so -MinValue is MaxValue).</summary>
        public static Fixed operator -(Fixed a) { return new Fixed(FixedArithmetic.Sub(0, a.Raw)); }
        /// <summary>The product rounded to nearest, halves away from zero, saturated.</summary>
        public static Fixed operator *(Fixed a, Fixed b) { return new Fixed(FixedArithmetic.Mul(a.Raw, b.Raw)); }
        /// <summary>The quotient rounded to nearest, halves away from zero, saturated;
        /// DivideByZeroException when b is zero.</summary>
        public static Fixed operator /(Fixed a, Fixed b) { return new Fixed(FixedArithmetic.Div(a.Raw, b.Raw)); }

        /// <summary>Raw equality.</summary>
        public static bool operator ==(Fixed a, Fixed b) { return a.Raw == b.Raw; }
        /// <summary>Raw inequality.</summary>
        public static bool operator !=(Fixed a, Fixed b) { return a.Raw != b.Raw; }
        /// <summary>Ordering by value.</summary>
        public static bool operator <(Fixed a, Fixed b) { return a.Raw < b.Raw; }
        /// <summary>Ordering by value.</summary>
        public static bool operator >(Fixed a, Fixed b) { return a.Raw > b.Raw; }
        /// <summary>Ordering by value.</summary>
        public static bool operator <=(Fixed a, Fixed b) { return a.Raw <= b.Raw; }
        /// <summary>Ordering by value.</summary>
        public static bool operator >=(Fixed a, Fixed b) { return a.Raw >= b.Raw; }

        /// <summary>Raw equality.</summary>
        public bool Equals(Fixed other) { return Raw == other.Raw; }
        /// <summary>Raw equality with a boxed Fixed.</summary>
        public override bool Equals(object obj) { return obj is Fixed && ((Fixed)obj).Raw == Raw; }
        /// <summary>The raw value.</summary>
        public override int GetHashCode() { return Raw; }
        /// <summary>Ordering by value.</summary>
        public int CompareTo(Fixed other) { return Raw.CompareTo(other.Raw); }
        /// <summary>The exact decimal value (invariant culture).</summary>
        public override string ToString() { return ToDouble().ToString("R", CultureInfo.InvariantCulture); }
    }
}
