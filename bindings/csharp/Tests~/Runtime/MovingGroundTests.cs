using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>The reference ground's moving shapes (Ground.SetVelocity, Ground.MoveShape), held to
    /// geometry: a vertical ray onto an axis-aligned box top.</summary>
    [TestFixture]
    public static class MovingGroundTests
    {
        // Shape 0 the plane y = 0; shape 1 a box whose top is at center.y + half.y.
        private static readonly FixedVector3 Center = TestScene.V(0, 0.2, 0), Half = TestScene.V(0.5, 0.1, 0.5);

        private static Ground PlaneAndBox()
        {
            Ground g = TestScene.Flat(0);
            g.AddBox(Center, Half, FixedQuaternion.Identity);
            return g;
        }

        private static GroundHit CastDown(Ground g, double x)
        {
            GroundRay[] rays = { new GroundRay { Origin = TestScene.V(x, 1, 0), Direction = TestScene.V(0, -1, 0), MaxDistance = TestScene.F(2), LayerMask = ~0u } };
            GroundHit[] hits = new GroundHit[1];
            Assert.IsTrue(g.Raycast(rays, hits, 1), "the cast");
            Assert.AreEqual(1, hits[0].Hit, "a hit at x " + x);
            return hits[0];
        }

        /// <summary>A hit on a shape given a velocity reports it; the other shape still reports zero.</summary>
        [Test]
        public static void AHitReportsItsShapesVelocity()
        {
            using (Ground g = PlaneAndBox())
            {
                FixedVector3 v = TestScene.V(1, 0, -0.5);
                g.SetVelocity(1, v);
                Assert.AreEqual(v, CastDown(g, 0).SurfaceVelocity, "on the box");
                Assert.AreEqual(default(FixedVector3), CastDown(g, 2).SurfaceVelocity, "on the plane, off the box");
                g.SetVelocity(1, default(FixedVector3));
                Assert.AreEqual(default(FixedVector3), CastDown(g, 0).SurfaceVelocity, "velocity set back to zero");
            }
        }

        /// <summary>Moved up by delta, the box's hit is delta.y nearer and delta.y higher.</summary>
        [Test]
        public static void AMovedShapesHitMovesByTheDelta()
        {
            using (Ground g = PlaneAndBox())
            {
                int top = Center.Y.Raw + Half.Y.Raw, origin = Fixed.One.Raw;
                GroundHit before = CastDown(g, 0);
                Assert.AreEqual(origin - top, before.Distance.Raw, "distance to the box top");
                Assert.AreEqual(top, before.Point.Y.Raw, "the box top");
                Fixed up = TestScene.F(0.25);
                g.MoveShape(1, new FixedVector3(Fixed.Zero, up, Fixed.Zero));
                GroundHit after = CastDown(g, 0);
                Assert.AreEqual(origin - top - up.Raw, after.Distance.Raw, "distance after the move");
                Assert.AreEqual(top + up.Raw, after.Point.Y.Raw, "the moved top");
                Assert.AreEqual(0, CastDown(g, 2).Point.Y.Raw, "the plane did not move");
            }
        }

        /// <summary>No such shape, a velocity or a move out of range: refused, nothing changes.</summary>
        [Test]
        public static void BadShapeCallsAreRefused()
        {
            using (Ground g = PlaneAndBox())
            {
                GroundHit before = CastDown(g, 0);
                FixedVector3 far = new FixedVector3(Fixed.FromRaw(Native.MFP_MAX_COORDINATE << 16), Fixed.Zero, Fixed.Zero);
                FixedVector3 fast = new FixedVector3(Fixed.FromRaw((Native.MFP_MAX_LENGTH << 16) + 1), Fixed.Zero, Fixed.Zero);
                Assert.AreEqual(Status.InvalidArg, Assert.Throws<MfpException>(() => g.SetVelocity(2, TestScene.V(1, 0, 0))).Status, "shape 2");
                Assert.AreEqual(Status.InvalidArg, Assert.Throws<MfpException>(() => g.SetVelocity(-1, TestScene.V(1, 0, 0))).Status, "shape -1");
                Assert.AreEqual(Status.InvalidArg, Assert.Throws<MfpException>(() => g.MoveShape(2, TestScene.V(0, 1, 0))).Status, "move shape 2");
                Assert.AreEqual(Status.Range, Assert.Throws<MfpException>(() => g.SetVelocity(1, fast)).Status, "velocity past MFP_MAX_LENGTH");
                Assert.AreEqual(Status.Range, Assert.Throws<MfpException>(() => g.MoveShape(1, far)).Status, "a move past MFP_MAX_COORDINATE");
                Assert.AreEqual(before, CastDown(g, 0), "the box neither moved nor gained a velocity");
            }
        }
    }
}
