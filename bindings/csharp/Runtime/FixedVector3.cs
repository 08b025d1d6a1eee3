using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>A vector of three Q16.16 numbers: the raw <c>mfp_vec3</c> (blittable).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public readonly struct FixedVector3 : IEquatable<FixedVector3>
    {
        /// <summary>The x component.</summary>
        public readonly Fixed X;
        /// <summary>The y component.</summary>
        public readonly Fixed Y;
        /// <summary>The z component.</summary>
        public readonly Fixed Z;

        /// <summary>The vector (x, y, z).</summary>
        public FixedVector3(Fixed x, Fixed y, Fixed z) { X = x; Y = y; Z = z; }

        /// <summary>Each component converted by <see cref="Fixed.FromFloat"/>.</summary>
        public static FixedVector3 FromFloats(float x, float y, float z)
        {
            return new FixedVector3(Fixed.FromFloat(x), Fixed.FromFloat(y), Fixed.FromFloat(z));
        }

        /// <summary>Each component converted by <see cref="Fixed.FromDouble"/>.</summary>
        public static FixedVector3 FromDoubles(double x, double y, double z)
        {
            return new FixedVector3(Fixed.FromDouble(x), Fixed.FromDouble(y), Fixed.FromDouble(z));
        }

        /// <summary>(0, 0, 0).</summary>
        public static readonly FixedVector3 Zero = default(FixedVector3);

        /// <summary>Componentwise <see cref="Fixed"/> addition.</summary>
        public static FixedVector3 operator +(FixedVector3 a, FixedVector3 b) { return new FixedVector3(a.X + b.X, a.Y + b.Y, a.Z + b.Z); }
        /// <summary>Componentwise <see cref="Fixed"/> subtraction.</summary>
        public static FixedVector3 operator -(FixedVector3 a, FixedVector3 b) { return new FixedVector3(a.X - b.X, a.Y - b.Y, a.Z - b.Z); }
        /// <summary>Each component times s (fix16_mul).</summary>
        public static FixedVector3 operator *(FixedVector3 a, Fixed s) { return new FixedVector3(a.X * s, a.Y * s, a.Z * s); }
        /// <summary>Componentwise equality of the raw bits.</summary>
        public static bool operator ==(FixedVector3 a, FixedVector3 b) { return a.Equals(b); }
        /// <summary>Componentwise inequality of the raw bits.</summary>
        public static bool operator !=(FixedVector3 a, FixedVector3 b) { return !a.Equals(b); }

        /// <summary>Componentwise equality of the raw bits.</summary>
        public bool Equals(FixedVector3 o) { return X == o.X && Y == o.Y && Z == o.Z; }
        /// <summary>Equality with a boxed vector.</summary>
        public override bool Equals(object obj) { return obj is FixedVector3 && Equals((FixedVector3)obj); }
        /// <summary>A hash of the raw bits.</summary>
        public override int GetHashCode() { return X.Raw ^ (Y.Raw * 397) ^ (Z.Raw * 7919); }
        /// <summary>"(x, y, z)".</summary>
        public override string ToString() { return "(" + X + ", " + Y + ", " + Z + ")"; }
    }
}
