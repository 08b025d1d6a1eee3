using Mfp.Unity;
using NUnit.Framework;
using UnityEngine;

namespace Mfp.Tests
{
    /// <summary>RaycastCommandCaster on the stub job system: thin rays go out as RaycastCommands and rays
    /// with a Radius as SpherecastCommands, and each answer comes back in its ray's slot with Unity's
    /// contact point, normal and the hit Rigidbody's velocity.</summary>
    [TestFixture]
    public static class RaycastCommandCasterTests
    {
        private static readonly Collider StaticFloor = new Collider();
        private static readonly Rigidbody Platform = new Rigidbody { StubVelocity = new Vector3(1f, 0f, 0.5f) };
        private static readonly Collider MovingFloor = new Collider { attachedRigidbody = Platform };
        private const float OverlapX = -0.3f; // a sphere at negative x starts overlapping the floor (Unity: distance 0)
        private static float lastRadius;

        // The floor y = 0: rays hit the static floor, spheres the moving platform, a sphere's centre
        // stopping radius above it with the contact straight below.
        private static bool RayOnFloor(RaycastCommand c, out RaycastHit hit)
        {
            hit = RaycastHit.StubHit(StaticFloor, c.from.y, new Vector3(c.from.x, 0f, c.from.z), new Vector3(0f, 1f, 0f));
            return c.from.x >= 0f; // rays at negative x miss
        }

        private static bool SphereOnPlatform(SpherecastCommand c, out RaycastHit hit)
        {
            lastRadius = c.radius;
            float distance = c.origin.x < 0f ? 0f : c.origin.y - c.radius; // at OverlapX
            hit = RaycastHit.StubHit(MovingFloor, distance, new Vector3(c.origin.x, 0f, c.origin.z), new Vector3(0f, 1f, 0f));
            return true;
        }

        private static GroundRay Down(float x, float radius)
        {
            return new GroundRay { Origin = FixedVector3.FromFloats(x, 1f, 0f), Direction = FixedVector3.FromFloats(0f, -1f, 0f),
                                   MaxDistance = Fixed.FromFloat(2f), Radius = Fixed.FromFloat(radius), LayerMask = ~0u };
        }

        [Test]
        public static void RaysAndSpheresComeBackInTheirSlots()
        {
            StubScene.Cast = RayOnFloor;
            StubScene.SphereCast = SphereOnPlatform;
            GroundRay[] rays = { Down(0f, 0f), Down(0.3f, 0.05f), Down(OverlapX, 0.05f), Down(-0.5f, 0f) };
            GroundHit[] hits = new GroundHit[rays.Length];
            int batches = StubScene.Batches, sphereBatches = StubScene.SphereBatches;
            using (RaycastCommandCaster caster = new RaycastCommandCaster(8))
                caster.Cast(rays, hits, rays.Length);
            Assert.AreEqual(1, StubScene.Batches - batches, "one RaycastCommand batch");
            Assert.AreEqual(1, StubScene.SphereBatches - sphereBatches, "one SpherecastCommand batch");
            // Unity gets the radius as mfp holds it (0.05 in Q16.16), as a float.
            float radius = Fixed.FromFloat(0.05f).ToFloat();
            Assert.AreEqual(radius, lastRadius, "the sphere's radius reaches Unity");

            Assert.AreEqual(GroundHit.At(Fixed.FromFloat(1f), FixedVector3.FromFloats(0f, 0f, 0f), FixedVector3.FromFloats(0f, 1f, 0f)),
                            hits[0], "the ray on the static floor: no velocity");
            Assert.AreEqual(GroundHit.At(Fixed.FromFloat(1f - radius), FixedVector3.FromFloats(0.3f, 0f, 0f), FixedVector3.FromFloats(0f, 1f, 0f),
                                         FixedVector3.FromFloats(1f, 0f, 0.5f)),
                            hits[1], "the sphere on the platform: its contact and the platform's velocity");
            Assert.AreEqual(GroundHit.Miss, hits[2], "a sphere starting inside the floor (distance 0) is a miss");
            Assert.AreEqual(GroundHit.Miss, hits[3], "a ray Unity reports no collider for is a miss");
        }

        [Test]
        public static void ThinRaysScheduleNoSphereBatch()
        {
            StubScene.Cast = RayOnFloor;
            StubScene.SphereCast = SphereOnPlatform;
            GroundRay[] rays = { Down(0f, 0f), Down(0.2f, 0f) };
            GroundHit[] hits = new GroundHit[rays.Length];
            int sphereBatches = StubScene.SphereBatches;
            using (RaycastCommandCaster caster = new RaycastCommandCaster(8))
                caster.Cast(rays, hits, rays.Length);
            Assert.AreEqual(0, StubScene.SphereBatches - sphereBatches, "no SpherecastCommand batch");
            Assert.AreEqual(Fixed.FromFloat(1f), hits[1].Distance, "the second ray answered");
        }
    }
}
