using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>FrameOutput.BodyRotation through the binding (PelvisDef.AlignBody), held to the geometry
    /// of a quadruped on a plane rising along +z (normal (0, cos a, -sin a)): the body turns the legs' up
    /// onto the normal, at most AlignSpeed a second and AlignLimit in all; a biped stays upright.</summary>
    [TestFixture]
    public static class BodyAlignmentTests
    {
        private static readonly Limb[] Quadruped = { Limb.LeftFoot, Limb.RightFoot, Limb.LeftHand, Limb.RightHand };
        private static readonly Limb[] Biped = { Limb.LeftFoot, Limb.RightFoot };

        /// <summary>Feet 0.4 m behind the root, hands 0.4 m ahead, 0.15 m to each side, every ankle 5 cm
        /// over the slope with its knee and hip above it.</summary>
        private static FrameInput StandingOn(double degrees, Limb[] limbs)
        {
            FrameInput f = FrameInput.Create(TestScene.Dt);
            f.RootPosition = TestScene.V(0, 0.7, 0);
            foreach (Limb l in limbs)
            {
                double x = l == Limb.LeftFoot || l == Limb.LeftHand ? -0.15 : 0.15;
                double z = l == Limb.LeftHand || l == Limb.RightHand ? 0.4 : -0.4;
                double y = z * Math.Tan(degrees * Math.PI / 180) + 0.05;
                LimbPose p;
                p.FootPosition = TestScene.V(x, y, z);
                p.FootRotation = FixedQuaternion.Identity;
                p.KneePosition = TestScene.V(x, y + 0.3, z + 0.05);
                p.HipPosition = TestScene.V(x, y + 0.6, z);
                f[l] = p;
            }
            return f;
        }

        /// <summary>Each output of frames steps of a character with these limbs on the slope.</summary>
        private static FrameOutput[] Run(double degrees, Limb[] limbs, int alignBody, int frames)
        {
            double a = degrees * Math.PI / 180;
            using (Ground ground = new Ground())
            using (Context ctx = new Context(ground))
            {
                ground.AddPlane(TestScene.V(0, 0, 0), TestScene.V(0, Math.Cos(a), -Math.Sin(a)));
                LimbDef[] defs = Array.ConvertAll(limbs, LimbDef.Default);
                PelvisDef pelvis = PelvisDef.Default(); // 90 deg/s, 30 degrees
                pelvis.AlignBody = alignBody;
                Character ch = ctx.CreateCharacter(defs, pelvis);
                FrameInput input = StandingOn(degrees, limbs);
                FrameOutput[] outputs = new FrameOutput[frames];
                for (int i = 0; i < frames; ++i)
                {
                    outputs[i] = FrameOutput.Create();
                    ch.Step(ref input, ref outputs[i]);
                }
                return outputs;
            }
        }

        private static double Angle(FixedQuaternion q)
        {
            double x = q.X.ToDouble(), y = q.Y.ToDouble(), z = q.Z.ToDouble(), w = q.W.ToDouble();
            return 2 * Math.Acos(Math.Min(1, Math.Abs(w) / Math.Sqrt(x * x + y * y + z * z + w * w))) * 180 / Math.PI;
        }

        /// <summary>The angle in degrees between where q takes +y and (0, cos, -sin) of degrees.</summary>
        private static double UpOffTilt(FixedQuaternion q, double degrees)
        {
            double x, y, z, a = degrees * Math.PI / 180;
            q.Rotate(0, 1, 0, out x, out y, out z);
            double dot = (y * Math.Cos(a) - z * Math.Sin(a)) / Math.Sqrt(x * x + y * y + z * z);
            return Math.Acos(Math.Min(1, dot)) * 180 / Math.PI;
        }

        /// <summary>On a 20 degree slope the body settles (within 1 s at 90 deg/s) on the shortest turn of
        /// up onto the normal: 20 degrees, exactly the same from then on.</summary>
        [Test]
        public static void AQuadrupedTurnsItsUpOntoTheSlopeNormal()
        {
            FrameOutput[] o = Run(20, Quadruped, 1, 30);
            FixedQuaternion last = o[o.Length - 1].BodyRotation;
            Assert.IsTrue(UpOffTilt(last, 20) < 0.01, "up off the normal by " + UpOffTilt(last, 20) + " degrees: " + last);
            Assert.IsTrue(Math.Abs(Angle(last) - 20) < 0.01, "turned by " + Angle(last) + " degrees");
            Assert.AreEqual(o[o.Length - 2].BodyRotation, last, "settled exactly");
        }

        /// <summary>mfp.h: a turn of 4 atan(a / 4) a step toward the target, a = AlignSpeed * dt in radians.</summary>
        [Test]
        public static void TheBodyTurnsAtMostAlignSpeed()
        {
            double a = 90 * TestScene.Dt.ToDouble() * Math.PI / 180, step = 4 * Math.Atan(a / 4) * 180 / Math.PI;
            FrameOutput[] o = Run(20, Quadruped, 1, 3);
            for (int k = 0; k < o.Length; ++k)
            {
                double turned = Angle(o[k].BodyRotation);
                Assert.IsTrue(Math.Abs(turned - step * (k + 1)) < 0.01, "step " + k + ": " + turned + " degrees, " + step + " a step");
                Assert.IsTrue(UpOffTilt(o[k].BodyRotation, 20) < 20 - turned + 0.01, "step " + k + ": toward the normal");
            }
        }

        /// <summary>On a 40 degree slope the body stops at AlignLimit: 30 degrees toward the normal.</summary>
        [Test]
        public static void TheBodyTurnsAtMostAlignLimit()
        {
            FrameOutput[] o = Run(40, Quadruped, 1, 30);
            FixedQuaternion last = o[o.Length - 1].BodyRotation;
            Assert.IsTrue(Math.Abs(Angle(last) - 30) < 0.01, "turned by " + Angle(last) + " degrees");
            Assert.IsTrue(UpOffTilt(last, 30) < 0.01, "30 degrees toward the normal: " + last);
        }

        /// <summary>Two grounded limbs, or AlignBody 0, leave the body upright.</summary>
        [Test]
        public static void ABipedOrAlignmentOffStaysUpright()
        {
            foreach (FrameOutput x in Run(20, Biped, 1, 15)) Assert.AreEqual(FixedQuaternion.Identity, x.BodyRotation, "a biped");
            foreach (FrameOutput x in Run(20, Quadruped, 0, 15)) Assert.AreEqual(FixedQuaternion.Identity, x.BodyRotation, "AlignBody 0");
        }
    }
}
