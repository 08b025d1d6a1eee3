using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>ABI 2.0's five pelvis settings (MaxOffset .. AlignLimit): their defaults, a round trip
    /// through the native library, and bad values refused without a change.</summary>
    [TestFixture]
    public static class PelvisSettingsTests
    {
        /// <summary>mfp.h: no offset cap, 1.x's 0.15 s ease, no body alignment (90 deg/s and 30 degrees
        /// once on).</summary>
        [Test]
        public static void TheNewSettingsDefaultTo1x()
        {
            PelvisDef d = PelvisDef.Default();
            Assert.AreEqual(0, d.MaxOffset.Raw, "MaxOffset");
            Assert.AreEqual(TestScene.F(0.15), d.DampTime, "DampTime");
            Assert.AreEqual(0, d.AlignBody, "AlignBody");
            Assert.AreEqual(TestScene.F(90), d.AlignSpeed, "AlignSpeed");
            Assert.AreEqual(TestScene.F(30), d.AlignLimit, "AlignLimit");
        }

        private static PelvisDef Tuned()
        {
            PelvisDef d = PelvisDef.Default();
            d.MaxOffset = TestScene.F(0.05);
            d.DampTime = TestScene.F(0.4);
            d.AlignBody = 1;
            d.AlignSpeed = TestScene.F(45);
            d.AlignLimit = TestScene.F(12);
            return d;
        }

        /// <summary>Set at creation or at run time, every new field reads back as it was set.</summary>
        [Test]
        public static void TheNewSettingsRoundTrip()
        {
            using (Context ctx = new Context(new SwitchableRaycaster()))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs(), Tuned());
                Assert.AreEqual(Tuned(), ch.GetPelvisDef(), "set at creation");
                PelvisDef retuned = Tuned();
                retuned.AlignBody = 0;
                retuned.DampTime = Fixed.Zero;
                ch.SetPelvisDef(retuned);
                Assert.AreEqual(retuned, ch.GetPelvisDef(), "set at run time");
            }
        }

        private static void Refused(Character ch, PelvisDef bad, Status status, string what)
        {
            PelvisDef before = ch.GetPelvisDef();
            MfpException e = Assert.Throws<MfpException>(() => ch.SetPelvisDef(bad), what);
            Assert.AreEqual(status, e.Status, what);
            Assert.AreEqual(before, ch.GetPelvisDef(), what + ": the definition is unchanged");
        }

        /// <summary>Each range is its own field's (91 degrees is a fine speed but not a limit); a flag
        /// other than 0/1 is not a flag.</summary>
        [Test]
        public static void BadNewSettingsAreRefused()
        {
            using (Context ctx = new Context(new SwitchableRaycaster()))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                Fixed tiny = Fixed.FromRaw(1);
                PelvisDef d = Tuned();
                d.MaxOffset = -tiny;
                Refused(ch, d, Status.Range, "negative MaxOffset");
                d = Tuned();
                d.MaxOffset = TestScene.F(Native.MFP_MAX_LENGTH) + tiny;
                Refused(ch, d, Status.Range, "MaxOffset past MFP_MAX_LENGTH");
                d = Tuned();
                d.DampTime = -tiny;
                Refused(ch, d, Status.Range, "negative DampTime");
                d = Tuned();
                d.AlignSpeed = TestScene.F(3600) + tiny;
                Refused(ch, d, Status.Range, "AlignSpeed past 3600");
                d = Tuned();
                d.AlignLimit = TestScene.F(90) + tiny;
                Refused(ch, d, Status.Range, "AlignLimit past 90");
                d = Tuned();
                d.AlignLimit = -tiny;
                Refused(ch, d, Status.Range, "negative AlignLimit");
                d = Tuned();
                d.AlignBody = 2;
                Refused(ch, d, Status.InvalidArg, "AlignBody 2");
                d = Tuned();
                d.AlignSpeed = TestScene.F(3600);
                d.AlignLimit = TestScene.F(90);
                ch.SetPelvisDef(d); // both edges are in range
                d.AlignSpeed = TestScene.F(91);
                ch.SetPelvisDef(d);
            }
        }
    }
}
