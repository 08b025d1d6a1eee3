// A Unity script's view of the binding: both namespaces imported, outside namespace Mfp (inside
// it, Mfp's own names would win and hide a clash). That this file compiles is the first test:
// every name below that both UnityEngine and Mfp had would be error CS0104 (an ambiguous
// reference), as Mfp.Ray against UnityEngine.Ray was before the rename to GroundRay.
using System;
using System.Linq;
using System.Reflection;
using UnityEngine;
using Mfp;
using Mfp.Tests;
using NUnit.Framework;

namespace UnityScriptView
{
    [TestFixture]
    public static class UnityNameClashTests
    {
        // UnityEngine type names that a Unity script commonly sees: the stubs' (UnityStubs.cs)
        // and others of the UnityEngine namespace, so that a new Mfp type cannot take one.
        private static readonly string[] CommonUnityNames =
        {
            "Ray", "Ray2D", "RaycastHit", "RaycastHit2D", "RaycastCommand", "Physics", "Physics2D", "Debug",
            "Color", "Color32", "Vector2", "Vector3", "Vector4", "Quaternion", "Matrix4x4", "Plane", "Bounds",
            "Mathf", "Random", "Time", "Object", "GameObject", "Component", "Behaviour", "MonoBehaviour",
            "Transform", "Animator", "AvatarIKGoal", "AvatarIKHint", "HumanBodyBones", "Collider", "Rigidbody",
            "CharacterController", "Camera", "Mesh", "LayerMask", "Gizmos", "Application", "Hash128", "Input",
            "Resources", "Handles", "Motion", "Avatar", "Pose", "Joint", "Terrain", "TerrainData", "Space",
        };

        /// <summary>The renamed ray types and UnityEngine's own, side by side in one file.</summary>
        [Test]
        public static void BothNamespacesInOneFile()
        {
            GroundRay mfpRay = default(GroundRay);
            mfpRay.Direction = FixedVector3.FromDoubles(0, -1, 0);
            GroundHit mfpHit = GroundHit.At(Fixed.One, FixedVector3.Zero, FixedVector3.FromDoubles(0, 1, 0));
            UnityEngine.Ray unityRay = new Ray { origin = new Vector3(0, 1, 0), direction = new Vector3(0, -1, 0) };
            RaycastHit unityHit = default(RaycastHit);
            Quaternion q = new Quaternion(0, 0, 0, 1);
            Color c = new Color(1, 0, 0, 1);
            Debug.DrawLine(unityRay.origin, unityHit.point, c);
            Assert.AreEqual(-1f, mfpRay.Direction.Y.ToFloat(), "Mfp's ray");
            Assert.AreEqual(1, mfpHit.Hit, "Mfp's hit");
            Assert.AreEqual(-1f, unityRay.direction.y, "Unity's ray");
            Assert.AreEqual(1f, q.w, "Unity's quaternion");
            Assert.AreEqual(typeof(UnityEngine.Ray), unityRay.GetType(), "Ray is UnityEngine's here");
            Assert.AreEqual(typeof(Mfp.GroundRay), typeof(GroundRay), "GroundRay is Mfp's");
        }

        /// <summary>No public type of Mfp.dll has the name of a UnityEngine type: neither one the
        /// stubs define nor one of the common names above.</summary>
        [Test]
        public static void NoMfpTypeHasAUnityEngineName()
        {
            string[] stubNames = typeof(Vector3).Assembly.GetTypes()
                .Where(t => t.Namespace == "UnityEngine").Select(t => t.Name).ToArray();
            Assert.IsTrue(stubNames.Contains("Ray") && stubNames.Contains("RaycastHit"), "the stubs have Unity's Ray and RaycastHit");
            string[] clashes = typeof(Context).Assembly.GetExportedTypes()
                .Where(t => t.Namespace == "Mfp" && (stubNames.Contains(t.Name) || CommonUnityNames.Contains(t.Name)))
                .Select(t => t.Name).ToArray();
            Assert.IsTrue(clashes.Length == 0, "no Mfp type named as a UnityEngine one, found: " + string.Join(", ", clashes));
        }
    }
}
