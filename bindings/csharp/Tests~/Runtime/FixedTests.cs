using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    [TestFixture]
    public static class FixedTests
    {
        private static Fixed R(int raw) { return Fixed.FromRaw(raw); }

        /// <summary>Products and quotients worked out by hand in Q16.16.</summary>
        [Test]
        public static void KnownProductsAndQuotients()
        {
            // 1.5 * 2.25 = 3.375 exactly: 98304 * 147456 / 65536 = 221184.
            Assert.AreEqual(221184, (R(98304) * R(147456)).Raw, "1.5 * 2.25");
            Assert.AreEqual(-221184, (R(-98304) * R(147456)).Raw, "-1.5 * 2.25");
            Assert.AreEqual(221184, (R(-98304) * R(-147456)).Raw, "-1.5 * -2.25");
            // Tiny products: 2^-16 * 2^-16 = 2^-32 rounds to 0; 256 * 128 = 2^15 raw^2 is exactly half
            // a unit: away from zero, to 1 and -1; 181 * 181 = 32761 is just below half: 0.
            Assert.AreEqual(0, (R(1) * R(1)).Raw, "2^-16 squared");
            Assert.AreEqual(0, (R(-1) * R(1)).Raw, "-(2^-16 squared)");
            Assert.AreEqual(1, (R(256) * R(128)).Raw, "exactly half a unit");
            Assert.AreEqual(-1, (R(-256) * R(128)).Raw, "minus exactly half a unit");
            Assert.AreEqual(0, (R(181) * R(181)).Raw, "just below half a unit");
            Assert.AreEqual(1, (R(182) * R(181)).Raw, "just above half a unit (32942)");
            Assert.AreEqual(Fixed.MaxValue, R(200 << 16) * R(200 << 16), "200 * 200 saturates");
            Assert.AreEqual(Fixed.MinValue, R(-200 << 16) * R(200 << 16), "-200 * 200 saturates");
            // 1 / 3 = 21845.33 raw -> 21845; 2 / 3 = 43690.67 -> 43691; 1 / 0 throws.
            Assert.AreEqual(21845, (Fixed.One / R(3 << 16)).Raw, "1 / 3");
            Assert.AreEqual(43691, (R(2 << 16) / R(3 << 16)).Raw, "2 / 3");
            Assert.AreEqual(-43691, (R(-2 << 16) / R(3 << 16)).Raw, "-2 / 3");
            Assert.AreEqual(-43691, (R(2 << 16) / R(-3 << 16)).Raw, "2 / -3");
            Assert.Throws<DivideByZeroException>(() => (Fixed.One / Fixed.Zero).ToString(), "1 / 0");
            Assert.AreEqual(Fixed.MaxValue, R(30000 << 16) / R(1 << 14), "30000 / 0.25 saturates");
            // Sums: exact, or saturated, including the negation of MinValue.
            Assert.AreEqual(3 << 16, (Fixed.One + R(2 << 16)).Raw, "1 + 2");
            Assert.AreEqual(Fixed.MaxValue, Fixed.MaxValue + R(1), "MaxValue + raw 1");
            Assert.AreEqual(Fixed.MinValue, Fixed.MinValue - R(1), "MinValue - raw 1");
            Assert.AreEqual(Fixed.MaxValue, -Fixed.MinValue, "-MinValue");
            Assert.AreEqual(-(5 << 16), (-R(5 << 16)).Raw, "-5");
            Assert.IsTrue(R(1) > R(0) && R(-1) < R(0) && R(3) >= R(3) && R(3) <= R(3) && R(3) != R(4), "comparisons");
            Assert.IsTrue(R(7).Equals(R(7)) && R(7).CompareTo(R(8)) < 0 && R(7).GetHashCode() == 7, "equality and ordering");
        }

        /// <summary>+, - and * against the real libfixmath's saturating fix16_sadd, fix16_ssub and
        /// fix16_smul (and fix16_mul where it does not overflow), / against the exact quotient by
        /// remainder, over 2 million operand pairs spread over every magnitude (random raw values
        /// shifted right by 0..31), plus the edge values.</summary>
        [Test]
        public static void OperatorsMatchLibfixmathAndTheExactQuotient()
        {
            int[] edges = { 0, 1, -1, 2, 32767, 32768, 65535, 65536, -65536, 1 << 20, (1 << 20) - 1, int.MaxValue, int.MinValue, int.MinValue + 1, 0x7FFF8000, -0x7FFF8000 };
            foreach (int a in edges)
                foreach (int b in edges)
                    CompareAll(a, b);
            ulong s = 0x9E3779B97F4A7C15UL;
            for (int i = 0; i < 2000000; ++i)
                CompareAll(Pick(ref s), Pick(ref s));
        }

        private static ulong Next(ref ulong s) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; }

        private static int Pick(ref ulong s)
        {
            ulong r = Next(ref s);
            return (int)(uint)Next(ref s) >> (int)(r % 32);
        }

        private static void CompareAll(int a, int b)
        {
            Fixed x = R(a), y = R(b);
            // libfixmath takes an exact result of int.MinValue for its overflow marker and
            // saturates it to the first operand's sign; that one value is the exact result here.
            int sum = (long)a + b == int.MinValue ? int.MinValue : LibFixMath.fix16_sadd(a, b);
            int difference = (long)a - b == int.MinValue ? int.MinValue : LibFixMath.fix16_ssub(a, b);
            if ((x + y).Raw != sum) throw new Exception("add " + a + ", " + b);
            if ((x - y).Raw != difference) throw new Exception("sub " + a + ", " + b);
            if ((x * y).Raw != LibFixMath.fix16_smul(a, b)) throw new Exception("mul " + a + ", " + b);
            int plain = LibFixMath.fix16_mul(a, b);
            if (plain != int.MinValue && (x * y).Raw != plain) throw new Exception("mul (in range) " + a + ", " + b);
            if (b != 0 && (x / y).Raw != ExactQuotient(a, b)) throw new Exception("div " + a + ", " + b);
        }

        // a * 65536 / b: the truncated quotient, one more in magnitude when the remainder is at
        // least half the divisor, then clamped.
        private static int ExactQuotient(int a, int b)
        {
            long n = (long)a << 16, q = n / b, r = n % b;
            if (2 * Math.Abs(r) >= Math.Abs((long)b)) q += (n < 0) == (b < 0) ? 1 : -1;
            return q > int.MaxValue ? int.MaxValue : q < int.MinValue ? int.MinValue : (int)q;
        }

        /// <summary>The library's conversions on values worked out by hand.</summary>
        [Test]
        public static void KnownConversions()
        {
            Assert.AreEqual(98304, Fixed.FromDouble(1.5).Raw, "1.5");
            Assert.AreEqual(6554, Fixed.FromFloat(0.1f).Raw, "0.1f = 6553.6001 raw");
            Assert.AreEqual(6554, Fixed.FromDouble(0.1).Raw, "0.1 = 6553.6 raw");
            Assert.AreEqual(1, Fixed.FromDouble(0.5 / 65536).Raw, "half a unit rounds away from zero");
            Assert.AreEqual(-1, Fixed.FromDouble(-0.5 / 65536).Raw, "minus half a unit rounds away from zero");
            Assert.AreEqual(2, Fixed.FromDouble(1.5 / 65536).Raw, "1.5 units");
            Assert.AreEqual(int.MaxValue, Fixed.FromDouble(1e9).Raw, "saturates up");
            Assert.AreEqual(int.MinValue, Fixed.FromFloat(-1e9f).Raw, "saturates down");
            Assert.AreEqual(0, Fixed.FromDouble(double.NaN).Raw, "NaN");
            Assert.AreEqual(int.MaxValue, ((Fixed)double.PositiveInfinity).Raw, "infinity");
            Assert.AreEqual(1.0 / 65536, Fixed.FromRaw(1).ToDouble(), "raw 1 to double");
            Assert.AreEqual(32768f, Fixed.MaxValue.ToFloat(), "MaxValue to float rounds to 32768");
            Assert.AreEqual(-32768.0, (double)Fixed.MinValue, "MinValue to double");
            Assert.AreEqual(3 << 16, Fixed.FromInt(3).Raw, "FromInt");
            Assert.Throws<ArgumentOutOfRangeException>(() => Fixed.FromInt(40000), "FromInt out of range");
            Assert.AreEqual(32767 << 16, Fixed.FromDoubleChecked(32767).Raw, "checked in range");
            MfpAssert.Status("MFP_ERR_RANGE", () => Fixed.FromDoubleChecked(1e9), "checked saturation");
            MfpAssert.Status("MFP_ERR_RANGE", () => Fixed.FromDoubleChecked(double.NaN), "checked NaN");
            Assert.AreEqual("1.5", Fixed.FromDouble(1.5).ToString(), "ToString");
        }

        /// <summary>Over 200,000 random floats and raw values, the conversions equal an independent
        /// derivation: v * 65536 is exact in double for any float, so from_float is that rounded half
        /// away from zero and saturated; raw / 65536 is exact in double, and to_float is its one
        /// rounding to float.</summary>
        [Test]
        public static void ConversionsMatchTheirDefinition()
        {
            ulong s = 12345;
            for (int i = 0; i < 200000; ++i)
            {
                uint bits = (uint)Next(ref s);
                float f = BitConverter.ToSingle(BitConverter.GetBytes(bits), 0);
                if (float.IsNaN(f)) continue;
                double scaled = Math.Round((double)f * 65536.0, MidpointRounding.AwayFromZero);
                int expected = scaled >= int.MaxValue ? int.MaxValue : scaled <= int.MinValue ? int.MinValue : (int)scaled;
                if (Fixed.FromFloat(f).Raw != expected) throw new Exception("from_float " + f.ToString("R"));
                if (Fixed.FromDouble(f).Raw != expected) throw new Exception("from_double " + f.ToString("R"));
                int raw = (int)(uint)Next(ref s);
                if (Fixed.FromRaw(raw).ToDouble() != raw / 65536.0) throw new Exception("to_double " + raw);
                if (Fixed.FromRaw(raw).ToFloat() != (float)(raw / 65536.0)) throw new Exception("to_float " + raw);
            }
        }

        /// <summary>The vector and quaternion types compose the scalar operators.</summary>
        [Test]
        public static void VectorsAndQuaternions()
        {
            FixedVector3 a = TestScene.V(1, 2, 3), b = TestScene.V(0.5, -1, 0.25);
            Assert.AreEqual(TestScene.V(1.5, 1, 3.25), a + b, "sum");
            Assert.AreEqual(TestScene.V(0.5, 3, 2.75), a - b, "difference");
            Assert.AreEqual(TestScene.V(1.5, 3, 4.5), a * Fixed.FromDouble(1.5), "scaled");
            double x, y, z;
            // 90 degrees about y takes +z to +x.
            FixedQuaternion q = FixedQuaternion.FromDoubles(0, Math.Sqrt(0.5), 0, Math.Sqrt(0.5));
            q.Rotate(0, 0, 1, out x, out y, out z);
            Assert.IsTrue(Math.Abs(x - 1) < 1e-4 && Math.Abs(y) < 1e-4 && Math.Abs(z) < 1e-4, "rotated to +x: " + x + ", " + y + ", " + z);
            Assert.AreEqual(FixedQuaternion.Identity, FixedQuaternion.FromFloats(0, 0, 0, 1), "identity");
        }
    }
}
