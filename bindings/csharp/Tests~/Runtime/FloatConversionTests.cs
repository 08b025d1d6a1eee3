using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>
    /// FloatConversion against the native mfp_fixed_from_float / mfp_fixed_to_float, bit for bit.
    /// All 2^32 patterns each way would take minutes under Mono (about 100 ns a pair here), so the
    /// proof is in Runtime/FloatConversion.cs and this is a dense sample aimed at where a bit
    /// manipulation can go wrong: every exponent with the fraction patterns that decide rounding
    /// (a tie, one below, one above, at every bit position), every subnormal class, the signed
    /// zeros, infinities and NaNs, the saturation edges, the carry into a new binade, and millions
    /// of random patterns (anywhere, and within the exponents whose results are neither 0 nor
    /// saturated). Floats are compared by their bits, so -0 and +0 differ.
    /// </summary>
    [TestFixture]
    public static class FloatConversionTests
    {
        private static ulong state = 0x9E3779B97F4A7C15ul;

        // xorshift64*: a fixed sequence, so a failure can be reproduced.
        private static uint Random32()
        {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            return (uint)((state * 0x2545F4914F6CDD1Dul) >> 32);
        }

        private static unsafe void CheckFromFloat(uint bits, ref int checkedCount)
        {
            float f = *(float*)&bits;
            int native = Native.mfp_fixed_from_float(f), managed = FloatConversion.FixedFromFloat(f);
            if (native != managed)
                throw new Exception("from_float of bits 0x" + bits.ToString("X8") + ": native " + native + ", C# " + managed);
            checkedCount++;
        }

        private static unsafe void CheckToFloat(int raw, ref int checkedCount)
        {
            float native = Native.mfp_fixed_to_float(raw), managed = FloatConversion.FixedToFloat(raw);
            if (*(uint*)&native != *(uint*)&managed)
                throw new Exception("to_float of raw " + raw + ": native 0x" + (*(uint*)&native).ToString("X8") +
                                    ", C# 0x" + (*(uint*)&managed).ToString("X8"));
            checkedCount++;
        }

        // Fractions (23 bits) that matter for rounding at every position d: the low d bits at
        // exactly half, one below and one above, zero and all ones, with a few high parts (even and
        // odd kept bit); single bits and runs of ones.
        private static void ForEachTellingFraction(Action<uint> check)
        {
            for (int j = 0; j < 23; ++j)
            {
                uint bit = 1u << j;
                check(bit);
                check(bit - 1);
                check(bit + 1 & 0x7FFFFFu);
                check(0x7FFFFFu - bit);
                check(0x7FFFFFu ^ (bit - 1));
            }
            check(0x7FFFFFu);
            for (int d = 1; d <= 23; ++d)
            {
                uint half = 1u << (d - 1), low = (1u << d) - 1;
                for (int h = 0; h < 8; ++h)
                {
                    uint high = (h < 2 ? (uint)h : Random32()) << d & 0x7FFFFFu;
                    check(high | half);
                    check(high | (half - 1));
                    check(high | (half + 1) & low);
                    check(high | low);
                    check(high);
                }
            }
        }

        [Test]
        public static void FromFloatMatchesTheLibrary()
        {
            int n = 0;
            // Every exponent, both signs, the telling fractions.
            for (uint sign = 0; sign < 2; ++sign)
                for (uint biased = 0; biased < 256; ++biased)
                {
                    uint top = sign << 31 | biased << 23;
                    ForEachTellingFraction(f => CheckFromFloat(top | f, ref n));
                }
            // Signed zeros, infinities, NaNs (quiet, signalling, payloads), the largest float.
            uint[] special = { 0, 0x80000000u, 0x7F800000u, 0xFF800000u, 0x7FC00000u, 0xFFC00000u, 0x7F800001u,
                               0xFF800001u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x7FA00000u, 0x7F7FFFFFu, 0xFF7FFFFFu };
            foreach (uint bits in special) CheckFromFloat(bits, ref n);
            // Saturation edges: 32768 = 2^15 (0x47000000), the float below it, +-, and their
            // neighbours; the halves around +-1/65536 (2^-17, 0x37000000), where 0 turns into 1.
            uint[] edges = { 0x47000000u, 0x46FFFFFFu, 0x47000001u, 0x37000000u, 0x36FFFFFFu, 0x37000001u,
                             0x37800000u, 0x377FFFFFu, 0x3F000000u, 0x3EFFFFFFu };
            foreach (uint bits in edges)
            {
                CheckFromFloat(bits, ref n);
                CheckFromFloat(bits | 0x80000000u, ref n);
            }
            // Every subnormal class: each highest fraction bit, with random lower bits, both signs.
            for (int j = 0; j < 23; ++j)
                for (int r = 0; r < 4096; ++r)
                {
                    uint fraction = (1u << j) | (Random32() & ((1u << j) - 1));
                    CheckFromFloat(fraction, ref n);
                    CheckFromFloat(0x80000000u | fraction, ref n);
                }
            // Random patterns anywhere, then within the exponents that give neither 0 nor
            // saturation (|v| in [2^-18, 2^16): biased 109..142).
            for (int r = 0; r < 3000000; ++r) CheckFromFloat(Random32(), ref n);
            for (int r = 0; r < 3000000; ++r)
            {
                uint bits = Random32();
                uint biased = 109 + (bits >> 23 & 0xFF) % 34;
                CheckFromFloat((bits & 0x807FFFFFu) | biased << 23, ref n);
            }
            Assert.IsTrue(n > 6000000, "patterns checked: " + n);
        }

        [Test]
        public static void ToFloatMatchesTheLibrary()
        {
            int n = 0;
            // Exact range around zero, every value.
            for (int raw = -70000; raw <= 70000; ++raw) CheckToFloat(raw, ref n);
            // For every highest bit t and both signs: the low t - 23 bits at a tie, one below and
            // one above, with an even and an odd kept bit, all ones (the carry into 2^(t+1)), and
            // random high parts.
            for (int t = 0; t < 31; ++t)
            {
                long top = 1L << t;
                int d = Math.Max(t - 23, 0);
                long half = d > 0 ? 1L << (d - 1) : 0, low = (1L << d) - 1;
                for (int h = 0; h < 64; ++h)
                {
                    long kept = h < 2 ? h << d : ((long)Random32() << d) & (top - 1) & ~low;
                    long[] rests = { half, half - 1, half + 1, 0, low };
                    foreach (long rest in rests)
                    {
                        long a = top | kept | (rest & low);
                        CheckToFloat((int)a, ref n);
                        CheckToFloat((int)-a, ref n);
                    }
                }
                CheckToFloat((int)(2 * top - 1), ref n);
                CheckToFloat((int)-(2 * top - 1), ref n);
            }
            int[] special = { 0, 1, -1, int.MaxValue, int.MinValue, int.MinValue + 1, int.MaxValue - 1, 1 << 24, (1 << 24) + 1 };
            foreach (int raw in special) CheckToFloat(raw, ref n);
            // Random raw values, uniform and at a random scale (uniform highest bit).
            for (int r = 0; r < 3000000; ++r) CheckToFloat((int)Random32(), ref n);
            for (int r = 0; r < 3000000; ++r)
            {
                uint v = Random32();
                CheckToFloat((int)(v >> (int)(Random32() % 32)), ref n);
            }
            Assert.IsTrue(n > 6000000, "values checked: " + n);
        }
    }
}
