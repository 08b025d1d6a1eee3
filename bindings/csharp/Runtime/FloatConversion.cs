namespace Mfp
{
    /// <summary>
    /// float &lt;-&gt; Q16.16 in pure C#, bit-identical to mfp_fixed_from_float / mfp_fixed_to_float
    /// for every input (so a Unity script converts without a native call, and a Burst job could
    /// too). Like the native functions they work on the IEEE-754 bits alone: no floating-point
    /// arithmetic, comparison or conversion, so no FPU mode or JIT can change a result.
    /// tests/FloatConversionTests.cs holds them to the native functions; the reasoning is here.
    /// </summary>
    public static class FloatConversion
    {
        /// <summary>
        /// v * 65536 rounded to nearest, halves away from zero, saturated to [int.MinValue,
        /// int.MaxValue]; NaN gives 0, infinities saturate. The raw value of
        /// <see cref="Fixed.FromFloat"/>.
        /// </summary>
        public static unsafe int FixedFromFloat(float v)
        {
            // Why this is the exact rounding of v * 65536. A float's bits are sign s, biased
            // exponent b (8 bits), fraction f (23 bits). For 0 < b < 255, |v| = (2^23 + f) * 2^(b - 150);
            // for b = 0 (zero and subnormals), |v| = f * 2^(1 - 150). So |v| * 65536 = m * 2^k with
            // the integer m (< 2^24) and k = max(b, 1) - 134, which only shifts have to act on:
            //   k >= 0: the product is the integer m << k, exact; it fits when m <= limit >> k (the
            //           floor of limit / 2^k, so m * 2^k <= limit exactly then), and k >= 32 never
            //           fits since m >= 1 (k >= 0 means b >= 134, a normal m >= 2^23).
            //   k < 0:  m * 2^k = q + r / 2^-k with q = m >> -k, r < 2^-k. Rounding halves away
            //           from zero on the magnitude is floor(m * 2^k + 1/2) =
            //           (m + 2^(-k-1)) >> -k, an exact integer shift (m + 2^(-k-1) < 2^25: no overflow).
            //           For -k >= 25, m < 2^24 <= 2^(-k-1): below one half, so 0 (the shift
            //           formula gives 0 too, but 1 << 63 and up would overflow: skip it).
            // The magnitude is then compared with the limit of its sign (2^31 - 1 up, 2^31 down:
            // -32768.0 is exactly int.MinValue) and saturates beyond; the sign is applied in
            // two's complement, where 0 - 2^31 is int.MinValue. -0 gives 0, as 0 - 0.
            uint bits = *(uint*)&v;
            bool negative = (bits >> 31) != 0;
            int biased = (int)((bits >> 23) & 0xFF);
            uint fraction = bits & 0x7FFFFFu;
            if (biased == 0xFF) return fraction != 0 ? 0 : Saturated(negative);
            ulong m = biased == 0 ? fraction : fraction | 0x800000u;
            int k = (biased == 0 ? 1 : biased) - 134;
            ulong limit = negative ? 0x80000000ul : 0x7FFFFFFFul;
            ulong magnitude;
            if (k >= 0)
            {
                if (k >= 32 || m > (limit >> k)) return Saturated(negative);
                magnitude = m << k;
            }
            else if (k <= -25)
            {
                magnitude = 0;
            }
            else
            {
                magnitude = (m + (1ul << (-k - 1))) >> -k;
                if (magnitude > limit) return Saturated(negative);
            }
            return negative ? (int)(0u - (uint)magnitude) : (int)(uint)magnitude;
        }

        /// <summary>
        /// raw / 65536 as the nearest float, ties to even (what a float conversion does): the
        /// value of <see cref="Fixed.ToFloat"/>. Exact for |raw| &lt; 2^24.
        /// </summary>
        public static unsafe float FixedToFloat(int raw)
        {
            // Why this is the correctly rounded float. |raw| = a is an integer in [1, 2^31] with
            // highest set bit t (2^t <= a < 2^(t+1)), so a / 65536 lies in [2^(t-16), 2^(t-15)):
            // within the float range and never subnormal (t - 16 >= -16 > -126). A float there is
            // (2^23 + f) * 2^(t - 16 - 23): the 24-bit significand is a scaled to 24 bits.
            //   t <= 23: a << (23 - t), exact.
            //   t > 23:  d = t - 23 bits drop; q = a >> d, rest = a mod 2^d, half = 2^(d-1).
            //            Nearest is q + 1 when rest > half, q when rest < half, and on a tie the
            //            even of the two. If q + 1 reaches 2^24, the value is 2^(t+1-16) exactly
            //            representable: significand 2^23 in the next binade (t + 1).
            // Biased exponent t - 16 + 127, fraction the low 23 bits of the significand; the sign
            // bit is raw's. 0 gives +0.
            uint bits = 0;
            if (raw != 0)
            {
                uint sign = raw < 0 ? 1u : 0u;
                ulong a = raw < 0 ? (ulong)(-(long)raw) : (ulong)raw;
                int t = HighestBit(a);
                ulong significand;
                if (t <= 23)
                {
                    significand = a << (23 - t);
                }
                else
                {
                    int d = t - 23;
                    significand = a >> d;
                    ulong rest = a & ((1ul << d) - 1), half = 1ul << (d - 1);
                    if (rest > half || (rest == half && (significand & 1) != 0)) ++significand;
                    if (significand == 1ul << 24)
                    {
                        significand >>= 1;
                        ++t;
                    }
                }
                bits = (sign << 31) | ((uint)(t - 16 + 127) << 23) | ((uint)significand & 0x7FFFFFu);
            }
            return *(float*)&bits;
        }

        private static int Saturated(bool negative) { return negative ? int.MinValue : int.MaxValue; }

        // The index of the highest set bit of a, 0 < a < 2^32: a binary search over the halves.
        private static int HighestBit(ulong a)
        {
            int t = 0;
            for (int width = 16; width > 0; width >>= 1)
            {
                if ((a >> (t + width)) != 0) t += width;
            }
            return t;
        }
    }
}
