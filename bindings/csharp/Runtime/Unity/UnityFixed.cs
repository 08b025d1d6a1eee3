#if UNITY_5_3_OR_NEWER
using UnityEngine;

namespace Mfp.Unity
{
    /// <summary>Unity's float vectors to mfp's fixed point and back (the binding's pure C#
    /// conversion, bit-identical to mfp_fixed_from_float / mfp_fixed_to_float).</summary>
    internal static class UnityFixed
    {
        internal static FixedVector3 ToFixed(Vector3 v) { return FixedVector3.FromFloats(v.x, v.y, v.z); }
        internal static FixedQuaternion ToFixed(Quaternion q) { return FixedQuaternion.FromFloats(q.x, q.y, q.z, q.w); }
        internal static Vector3 ToUnity(FixedVector3 v) { return new Vector3(v.X.ToFloat(), v.Y.ToFloat(), v.Z.ToFloat()); }
        internal static Quaternion ToUnity(FixedQuaternion q) { return new Quaternion(q.X.ToFloat(), q.Y.ToFloat(), q.Z.ToFloat(), q.W.ToFloat()); }
    }
}
#endif
