using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>A rotation as a unit quaternion of Q16.16 numbers: the raw <c>mfp_quat</c>
    /// (blittable). q * v * conj(q) rotates v.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public readonly struct FixedQuaternion : IEquatable<FixedQuaternion>
    {
        /// <summary>The x component of the vector part.</summary>
        public readonly Fixed X;
        /// <summary>The y component of the vector part.</summary>
        public readonly Fixed Y;
        /// <summary>The z component of the vector part.</summary>
        public readonly Fixed Z;
        /// <summary>The scalar part.</summary>
        public readonly Fixed W;

        /// <summary>The quaternion (x, y, z, w).</summary>
        public FixedQuaternion(Fixed x, Fixed y, Fixed z, Fixed w) { X = x; Y = y; Z = z; W = w; }

        /// <summary>The identity rotation (0, 0, 0, 1).</summary>
        public static readonly FixedQuaternion Identity = new FixedQuaternion(Fixed.Zero, Fixed.Zero, Fixed.Zero, Fixed.One);

        /// <summary>Each component converted by <see cref="Fixed.FromFloat"/> (mfp normalises
        /// rotations within 10% of unit length).</summary>
        public static FixedQuaternion FromFloats(float x, float y, float z, float w)
        {
            return new FixedQuaternion(Fixed.FromFloat(x), Fixed.FromFloat(y), Fixed.FromFloat(z), Fixed.FromFloat(w));
        }

        /// <summary>Each component converted by <see cref="Fixed.FromDouble"/>.</summary>
        public static FixedQuaternion FromDoubles(double x, double y, double z, double w)
        {
            return new FixedQuaternion(Fixed.FromDouble(x), Fixed.FromDouble(y), Fixed.FromDouble(z), Fixed.FromDouble(w));
        }

        /// <summary>Rotates v by this quaternion, in double precision (for display and tests, not
        /// for anything that must be deterministic).</summary>
        public void Rotate(double vx, double vy, double vz, out double rx, out double ry, out double rz)
        {
            double x = X.ToDouble(), y = Y.ToDouble(), z = Z.ToDouble(), w = W.ToDouble();
            // t = 2 (q.xyz x v); v' = v + w t + q.xyz x t
            double tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
            rx = vx + w * tx + (y * tz - z * ty);
            ry = vy + w * ty + (z * tx - x * tz);
            rz = vz + w * tz + (x * ty - y * tx);
        }

        /// <summary>Componentwise equality of the raw bits.</summary>
        public static bool operator ==(FixedQuaternion a, FixedQuaternion b) { return a.Equals(b); }
        /// <summary>Componentwise inequality of the raw bits.</summary>
        public static bool operator !=(FixedQuaternion a, FixedQuaternion b) { return !a.Equals(b); }

        /// <summary>Componentwise equality of the raw bits.</summary>
        public bool Equals(FixedQuaternion o) { return X == o.X && Y == o.Y && Z == o.Z && W == o.W; }
        /// <summary>Equality with a boxed quaternion.</summary>
        public override bool Equals(object obj) { return obj is FixedQuaternion && Equals((FixedQuaternion)obj); }
        /// <summary>A hash of the raw bits.</summary>
        public override int GetHashCode() { return X.Raw ^ (Y.Raw * 397) ^ (Z.Raw * 7919) ^ (W.Raw * 104729); }
        /// <summary>"(x, y, z, w)".</summary>
        public override string ToString() { return "(" + X + ", " + Y + ", " + Z + ", " + W + ")"; }
    }
}
