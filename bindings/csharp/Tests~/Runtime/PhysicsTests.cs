using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>Results through the binding that follow from geometry alone.</summary>
    [TestFixture]
    public static class PhysicsTests
    {
        /// <summary>On a flat plane at y = 0.25 (FK ankles at 0.1, below it) each foot ends, at full
        /// IK weight, exactly foot_height above the plane: raw 16384 + 6554, flat, grounded.</summary>
        [Test]
        public static void FootRestsFootHeightAboveFlatGround()
        {
            using (Ground ground = TestScene.Flat(0.25))
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                FrameOutput o = TestScene.StepFrames(ch, TestScene.Standing(0.1), 30); // 1 s, past the 0.2 s fade
                LimbDef def = ch.GetLimbDef(Limb.LeftFoot);
                foreach (Limb l in new[] { Limb.LeftFoot, Limb.RightFoot })
                {
                    LimbOutput x = o[l];
                    Assert.AreEqual(Fixed.One, x.IkWeight, l + " IK weight");
                    Assert.AreEqual(Fixed.FromDouble(0.25).Raw + def.FootHeight.Raw, x.IkPosition.Y.Raw, l + " ankle height");
                    Assert.AreEqual(Fixed.FromDouble(0.25), x.ContactPoint.Y, l + " contact on the plane");
                    Assert.AreEqual(TestScene.V(0, 1, 0), x.ContactNormal, l + " contact normal");
                    Assert.AreEqual(FixedQuaternion.Identity, x.IkRotation, l + " flat foot");
                    Assert.IsTrue((x.Flags & (LimbFlags.Active | LimbFlags.Grounded | LimbFlags.ToeHit | LimbFlags.SideHit)) ==
                               (LimbFlags.Active | LimbFlags.Grounded | LimbFlags.ToeHit | LimbFlags.SideHit), l + " flags " + x.Flags);
                }
                Assert.AreEqual(Fixed.Zero, o.RightHand.IkWeight, "absent limbs are zero");
            }
        }

        /// <summary>On a plane rising 20 degrees along +z (normal (0, cos 20, -sin 20)) the foot's
        /// forward (0, 0, 1) is turned to (0, sin 20, cos 20): pitch 20 degrees within 0.1, no roll.</summary>
        [Test]
        public static void FootPitchesWithA20DegreeSlope()
        {
            double a = 20 * Math.PI / 180;
            using (Ground ground = new Ground())
            using (Context ctx = new Context(ground))
            {
                ground.AddPlane(TestScene.V(0, 0, 0), TestScene.V(0, Math.Cos(a), -Math.Sin(a)));
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                FrameOutput o = TestScene.StepFrames(ch, TestScene.Standing(0.1), 30);
                foreach (Limb l in new[] { Limb.LeftFoot, Limb.RightFoot })
                {
                    double fx, fy, fz, sx, sy, sz;
                    o[l].IkRotation.Rotate(0, 0, 1, out fx, out fy, out fz);
                    o[l].IkRotation.Rotate(1, 0, 0, out sx, out sy, out sz);
                    double pitch = Math.Atan2(fy, fz) * 180 / Math.PI, roll = Math.Atan2(sy, sx) * 180 / Math.PI;
                    Assert.IsTrue(Math.Abs(pitch - 20) <= 0.1, l + " pitch " + pitch);
                    Assert.IsTrue(Math.Abs(roll) <= 0.1, l + " roll " + roll);
                    Assert.IsTrue(Math.Abs(fx) < 1e-3, l + " no yaw " + fx);
                }
            }
        }

        /// <summary>The two-bone solve reaches a reachable target, keeps both bone lengths, and
        /// reports a zero-length bone and an out-of-range position.</summary>
        [Test]
        public static void TwoBoneSolve()
        {
            TwoBoneInput input;
            input.Hip = TestScene.V(0, 1, 0);
            input.Knee = TestScene.V(0, 0.5, 0.1);
            input.Ankle = TestScene.V(0, 0, 0);
            input.Target = TestScene.V(0, 0.2, 0.2);
            input.Hint = TestScene.V(0, 0.5, 1);
            input.Soften = Fixed.Zero;
            TwoBoneOutput o = TwoBone.Solve(input);
            Assert.AreEqual(1, o.Reached, "reached");
            Assert.IsTrue(Distance(o.Ankle, input.Target) <= 1.0 / 1024, "ankle on target");
            Assert.IsTrue(Math.Abs(Distance(o.Knee, input.Hip) - Distance(input.Knee, input.Hip)) < 2e-3, "thigh length kept");
            Assert.IsTrue(Math.Abs(Distance(o.Ankle, o.Knee) - Distance(input.Ankle, input.Knee)) < 2e-3, "calf length kept");
            Assert.IsTrue(o.Knee.Z.ToDouble() > 0.1, "knee bends toward the hint");
            TwoBoneInput zero = input;
            zero.Knee = zero.Hip;
            MfpAssert.Status("MFP_ERR_INVALID_ARG", () => TwoBone.Solve(zero), "a zero-length thigh");
            TwoBoneInput far = input;
            far.Target = TestScene.V(0, 100, 0);
            MfpAssert.Status("MFP_ERR_RANGE", () => TwoBone.Solve(far), "a target beyond MFP_MAX_LIMB_REACH");
        }

        private static double Distance(FixedVector3 a, FixedVector3 b)
        {
            double x = (a.X - b.X).ToDouble(), y = (a.Y - b.Y).ToDouble(), z = (a.Z - b.Z).ToDouble();
            return Math.Sqrt(x * x + y * y + z * z);
        }
    }
}
