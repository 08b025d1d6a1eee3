namespace Mfp
{
    /// <summary>
    /// Q16.16 arithmetic on raw values, the same rules as the C++ and Rust bindings' operators so
    /// that clients written in different languages compute the same bits: sums and differences
    /// saturate; products and quotients are the exact result rounded to nearest, halves away from
    /// zero, then saturated. Integer-only, so identical on every platform.
    /// </summary>
    public static class FixedArithmetic
    {
        /// <summary>a + b, clamped to the int range.</summary>
        public static int Add(int a, int b) { return Saturate((long)a + b); }

        /// <summary>a - b, clamped to the int range.</summary>
        public static int Sub(int a, int b) { return Saturate((long)a - b); }

        /// <summary>a * b / 65536 rounded half away from zero, clamped (as libfixmath's fix16_smul;
        /// fix16_mul where that does not overflow).</summary>
        public static int Mul(int a, int b) { return Saturate(DivideRounded((long)a * b, Native.MFP_FIXED_ONE)); }

        /// <summary>a * 65536 / b rounded half away from zero, clamped. DivideByZeroException for
        /// b = 0, as integer division throws.</summary>
        public static int Div(int a, int b)
        {
            if (b == 0) throw new System.DivideByZeroException("Fixed division by zero");
            return Saturate(DivideRounded((long)a << 16, b));
        }

        private static int Saturate(long v) { return v > int.MaxValue ? int.MaxValue : v < int.MinValue ? int.MinValue : (int)v; }

        // n / d rounded half away from zero; |n| <= 2^62 and 0 < |d| <= 2^31 here.
        private static long DivideRounded(long n, long d)
        {
            ulong un = n < 0 ? (ulong)(-n) : (ulong)n, ud = d < 0 ? (ulong)(-d) : (ulong)d;
            long q = (long)((un + ud / 2) / ud);
            return (n < 0) != (d < 0) ? -q : q;
        }
    }
}
