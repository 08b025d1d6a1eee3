using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>ABI 2.0's six limb settings (FootRadius .. TransitionCurve): their defaults, a round trip
    /// through the native library, and bad values refused without a change.</summary>
    [TestFixture]
    public static class LimbSettingsTests
    {
        private static readonly Limb[] AllLimbs = { Limb.LeftFoot, Limb.RightFoot, Limb.LeftHand, Limb.RightHand };

        /// <summary>mfp.h: every one of the six defaults to 0 (thin rays, no smoothing, Mec's sole, no speed
        /// release, linear fades), for every limb.</summary>
        [Test]
        public static void TheNewSettingsDefaultToZero()
        {
            foreach (Limb l in AllLimbs)
            {
                LimbDef d = LimbDef.Default(l);
                Assert.AreEqual(0, d.FootRadius.Raw, l + " FootRadius");
                Assert.AreEqual(0, d.HeightSmoothingTime.Raw, l + " HeightSmoothingTime");
                Assert.AreEqual(0, d.RotationSmoothingTime.Raw, l + " RotationSmoothingTime");
                Assert.AreEqual(0, d.SoleOnSlope, l + " SoleOnSlope");
                Assert.AreEqual(0, d.DisablePlantSpeed.Raw, l + " DisablePlantSpeed");
                Assert.AreEqual(0, d.TransitionCurve, l + " TransitionCurve");
            }
        }

        private static LimbDef Tuned(Limb l)
        {
            LimbDef d = LimbDef.Default(l);
            d.FootRadius = TestScene.F(0.03);
            d.HeightSmoothingTime = TestScene.F(0.1);
            d.RotationSmoothingTime = TestScene.F(0.15);
            d.SoleOnSlope = 1;
            d.DisablePlantSpeed = TestScene.F(2.5);
            d.TransitionCurve = 1;
            return d;
        }

        /// <summary>Set at creation or at run time, every new field reads back as it was set.</summary>
        [Test]
        public static void TheNewSettingsRoundTrip()
        {
            using (Context ctx = new Context(new SwitchableRaycaster()))
            {
                Character ch = ctx.CreateCharacter(new[] { Tuned(Limb.LeftFoot), LimbDef.Default(Limb.RightFoot) });
                Assert.AreEqual(Tuned(Limb.LeftFoot), ch.GetLimbDef(Limb.LeftFoot), "set at creation");
                ch.SetLimbDef(Tuned(Limb.RightFoot));
                Assert.AreEqual(Tuned(Limb.RightFoot), ch.GetLimbDef(Limb.RightFoot), "set at run time");
            }
        }

        private static void Refused(Character ch, LimbDef bad, Status status, string what)
        {
            LimbDef before = ch.GetLimbDef(bad.Limb);
            MfpException e = Assert.Throws<MfpException>(() => ch.SetLimbDef(bad), what);
            Assert.AreEqual(status, e.Status, what);
            Assert.AreEqual(before, ch.GetLimbDef(bad.Limb), what + ": the definition is unchanged");
        }

        /// <summary>A radius past FootHeight, a negative time or speed, a sole flag or curve other than 0/1:
        /// refused with the documented status, and nothing changes.</summary>
        [Test]
        public static void BadNewSettingsAreRefused()
        {
            using (Context ctx = new Context(new SwitchableRaycaster()))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                LimbDef d = Tuned(Limb.LeftFoot);
                d.FootRadius = d.FootHeight + Fixed.FromRaw(1);
                Refused(ch, d, Status.Range, "FootRadius above FootHeight");
                d = Tuned(Limb.LeftFoot);
                d.HeightSmoothingTime = TestScene.F(-0.1);
                Refused(ch, d, Status.Range, "negative HeightSmoothingTime");
                d = Tuned(Limb.LeftFoot);
                d.RotationSmoothingTime = TestScene.F(-0.1);
                Refused(ch, d, Status.Range, "negative RotationSmoothingTime");
                d = Tuned(Limb.LeftFoot);
                d.DisablePlantSpeed = TestScene.F(-1);
                Refused(ch, d, Status.Range, "negative DisablePlantSpeed");
                d = Tuned(Limb.LeftFoot);
                d.SoleOnSlope = 2;
                Refused(ch, d, Status.InvalidArg, "SoleOnSlope 2");
                d = Tuned(Limb.LeftFoot);
                d.TransitionCurve = 2;
                Refused(ch, d, Status.InvalidArg, "TransitionCurve 2");
            }
        }
    }
}
