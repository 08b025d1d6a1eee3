using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>Bad input gives the exact status name the header documents, and changes nothing.</summary>
    [TestFixture]
    public static class ErrorTests
    {
        private static void Unchanged(Character ch, ulong before, string what)
        {
            Assert.AreEqual(before, ch.StateHash, what + ": state hash unchanged");
        }

        [Test]
        public static void DisposedObjectsThrowObjectDisposed()
        {
            Ground ground = TestScene.Flat(0);
            Context ctx = new Context(ground);
            Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
            Character other = ctx.CreateCharacter(TestScene.BipedLimbs());
            ch.Dispose();
            ch.Dispose(); // twice is fine
            FrameInput input = TestScene.Standing(0.1);
            FrameOutput output = FrameOutput.Create();
            Assert.Throws<ObjectDisposedException>(() => ch.Step(ref input, ref output), "step a disposed character");
            Assert.Throws<ObjectDisposedException>(() => ch.SetLimbActive(Limb.LeftFoot, false), "set_limb_active");
            Assert.Throws<ObjectDisposedException>(() => { ulong h = ch.StateHash; }, "state hash");
            Assert.Throws<ObjectDisposedException>(() => ctx.StepMany(new[] { other, ch }, new FrameInput[2], new FrameOutput[2], 2), "step_many with a disposed one");
            Assert.Throws<ArgumentNullException>(() => ctx.StepMany(new[] { other, null }, new FrameInput[2], new FrameOutput[2], 2), "step_many with a null");
            Assert.Throws<ArgumentOutOfRangeException>(() => ctx.StepMany(new[] { other }, new FrameInput[1], new FrameOutput[1], 2), "count too large");
            Assert.Throws<ArgumentNullException>(() => new Context((IRaycaster)null), "a null ray caster");
            ctx.Dispose();
            Assert.IsTrue(other.IsDisposed, "the context's Dispose disposed its characters");
            Assert.Throws<ObjectDisposedException>(() => { uint m = other.LayerMask; }, "a character of a disposed context");
            Assert.Throws<ObjectDisposedException>(() => ctx.CreateCharacter(TestScene.BipedLimbs()), "create in a disposed context");
            Assert.Throws<ObjectDisposedException>(() => ctx.Reserve(4), "reserve in a disposed context");
            ground.Dispose();
            Assert.Throws<ObjectDisposedException>(() => ground.AddPlane(FixedVector3.Zero, TestScene.V(0, 1, 0)), "a disposed ground");
        }

        [Test]
        public static void WrongLimbIds()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                ulong before = ch.StateHash;
                // Header: an unknown limb id is MFP_ERR_INVALID_ARG; a valid id the character lacks MFP_ERR_NO_LIMB.
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => ch.SetLimbActive((Limb)7, false), "limb id 7");
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => ch.EnablePlant((Limb)(-1), Fixed.One), "limb id -1");
                MfpAssert.Status("MFP_ERR_NO_LIMB", () => ch.SetLimbActive(Limb.LeftHand, false), "a biped's hand");
                MfpAssert.Status("MFP_ERR_NO_LIMB", () => ch.GetLimbDef(Limb.RightHand), "a biped's hand definition");
                MfpAssert.Status("MFP_ERR_NO_LIMB", () => ch.SetLimbDef(LimbDef.Default(Limb.LeftHand)), "re-tune a missing limb");
                MfpAssert.Status("MFP_ERR_NO_LIMB", () => ch.SetPlantBlendWeight(Limb.RightHand, Fixed.One), "plant weight of a missing limb");
                Unchanged(ch, before, "wrong limbs");
                LimbDef[] twice = { LimbDef.Default(Limb.LeftFoot), LimbDef.Default(Limb.LeftFoot) };
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => ctx.CreateCharacter(twice), "a duplicate limb");
            }
        }

        [Test]
        public static void OutOfRangeValues()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                ulong before = ch.StateHash;
                LimbDef def = ch.GetLimbDef(Limb.LeftFoot);
                LimbDef bad = def;
                bad.FootRotationLimit = Fixed.FromInt(90); // 0..89
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.SetLimbDef(bad), "rotation limit 90");
                bad = def;
                bad.FootHeight = Fixed.FromInt(100); // 0..MFP_MAX_LENGTH
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.SetLimbDef(bad), "foot height 100");
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.SetPlantBlendWeight(Limb.LeftFoot, Fixed.FromInt(2)), "plant weight 2");
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.EnablePlant(Limb.LeftFoot, -Fixed.One), "negative blend speed");
                PelvisDef pelvis = ch.GetPelvisDef();
                pelvis.MinLegLength = pelvis.MaxLegLength + Fixed.One;
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.SetPelvisDef(pelvis), "min leg above max");
                MfpAssert.Status("MFP_ERR_RANGE", () => ctx.Reserve(-1), "reserve -1");
                MfpAssert.Status("MFP_ERR_RANGE", () => ctx.CreateCharacter(new LimbDef[0]), "no limbs");
                Unchanged(ch, before, "out of range");
                Assert.AreEqual(def.FootRotationLimit, ch.GetLimbDef(Limb.LeftFoot).FootRotationLimit, "definition unchanged");

                FrameInput input = TestScene.Standing(0.1);
                input.Dt = Fixed.Zero; // 0 < dt <= 1
                FrameOutput output = FrameOutput.Create();
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.Step(ref input, ref output), "dt 0");
                input = TestScene.Standing(20000); // beyond MFP_MAX_COORDINATE
                MfpAssert.Status("MFP_ERR_RANGE", () => ch.Step(ref input, ref output), "a position out of range");
                Assert.AreEqual(Fixed.Zero, output.LeftFoot.IkWeight, "output untouched");
                Unchanged(ch, before, "failed steps");
            }
        }

        [Test]
        public static void CorruptStateIsRejected()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                TestScene.StepFrames(ch, TestScene.Standing(0.1), 5);
                byte[] state = ch.SaveState();
                ulong saved = ch.StateHash;
                TestScene.StepFrames(ch, TestScene.Standing(0.1), 5);
                ulong before = ch.StateHash;
                Assert.IsTrue(before != saved, "stepping changed the state");
                byte[] corrupt = (byte[])state.Clone();
                corrupt[corrupt.Length / 2] ^= 0x01;
                MfpAssert.Status("MFP_ERR_BAD_STATE", () => ch.LoadState(corrupt), "a flipped bit");
                MfpAssert.Status("MFP_ERR_BAD_STATE", () => ch.LoadState(state, state.Length - 1), "truncated");
                MfpAssert.Status("MFP_ERR_BAD_STATE", () => ch.LoadState(new byte[0]), "empty");
                Unchanged(ch, before, "bad states");
                MfpAssert.Status("MFP_ERR_BUFFER_TOO_SMALL", () => ch.SaveState(new byte[state.Length - 1]), "save into a short buffer");
                MfpAssert.Status("MFP_ERR_BUFFER_TOO_SMALL", () => ch.SaveState(new byte[0]), "save into an empty buffer");
                ch.LoadState(state);
                Assert.AreEqual(saved, ch.StateHash, "a good state loads");
            }
        }

        [Test]
        public static void TooSmallDebugBuffer()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs(debugRays: true));
                Assert.AreEqual(0, ch.DebugRayCount, "no rays before a step");
                TestScene.StepFrames(ch, TestScene.Standing(0.1), 1);
                int count = ch.DebugRayCount;
                Assert.AreEqual(6, count, "three rays per foot, not yet planted");
                DebugRay[] small = new DebugRay[count - 1];
                small[0].Rgba = 0xDEADBEEF;
                MfpAssert.Status("MFP_ERR_BUFFER_TOO_SMALL", () => ch.GetDebugRays(small), "one too few");
                Assert.AreEqual(0xDEADBEEFu, small[0].Rgba, "nothing written");
                DebugRay[] rays = ch.GetDebugRays();
                Assert.AreEqual(count, rays.Length, "all of them");
                foreach (DebugRay r in rays)
                {
                    uint want = r.Kind == RayKind.Foot ? Native.MFP_DEBUG_RGBA_FOOT : r.Kind == RayKind.Toe ? Native.MFP_DEBUG_RGBA_TOE : Native.MFP_DEBUG_RGBA_SIDE;
                    Assert.AreEqual(want, r.Rgba, "colour by kind");
                    Assert.AreEqual(1, r.Hit, "every ray hits the plane");
                    Assert.AreEqual(Fixed.Zero, r.HitPoint.Y, "on the plane");
                }
            }
        }

        [Test]
        public static void FailingCallbackGivesCallbackStatus()
        {
            SwitchableRaycaster caster = new SwitchableRaycaster();
            using (Context ctx = new Context(caster))
            {
                Character a = ctx.CreateCharacter(TestScene.BipedLimbs()), b = ctx.CreateCharacter(TestScene.BipedLimbs());
                TestScene.StepFrames(a, TestScene.Standing(0.1), 3);
                ulong before = a.StateHash;
                caster.Fail = true;
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                MfpAssert.Status("MFP_ERR_CALLBACK", () => a.Step(ref input, ref output), "step");
                Assert.AreEqual(Fixed.Zero, output.LeftFoot.IkWeight, "output untouched");
                Unchanged(a, before, "failed callback");
                FrameInput[] inputs = { input, input };
                FrameOutput[] outputs = { FrameOutput.Create(), FrameOutput.Create() };
                MfpAssert.Status("MFP_ERR_CALLBACK", () => ctx.StepMany(new[] { a, b }, inputs, outputs, 2), "step_many");
                Unchanged(a, before, "failed callback in step_many");
                caster.Fail = false;
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => ctx.StepMany(new[] { a, a }, inputs, outputs, 2), "a character listed twice");
                using (Context other = new Context(caster))
                {
                    Character c = other.CreateCharacter(TestScene.BipedLimbs());
                    MfpAssert.Status("MFP_ERR_INVALID_ARG", () => ctx.StepMany(new[] { a, c }, inputs, outputs, 2), "a character of another context");
                }
                Unchanged(a, before, "rejected batches");
                ctx.StepMany(new[] { a, b }, inputs, outputs, 2);
                Assert.IsTrue(a.StateHash != before, "a good batch steps");
            }
        }

        [Test]
        public static void BadGroundShapes()
        {
            using (Ground g = new Ground())
            {
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => g.AddPlane(FixedVector3.Zero, FixedVector3.Zero), "a zero normal");
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => g.AddPlane(FixedVector3.Zero, TestScene.V(0, 1, 0), 32), "layer 32");
                MfpAssert.Status("MFP_ERR_RANGE", () => g.AddPlane(TestScene.V(0, 20000, 0), TestScene.V(0, 1, 0)), "a point out of range");
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => g.AddTriangles(new[] { FixedVector3.Zero }, new[] { 0, 0, 5 }), "an index past the vertices");
                Assert.Throws<ArgumentException>(() => g.AddHeightfield(FixedVector3.Zero, Fixed.One, 3, 3, new Fixed[8]), "too few heights");
                MfpAssert.Status("MFP_ERR_INVALID_ARG", () => g.AddHeightfield(FixedVector3.Zero, Fixed.One, 1, 3, new Fixed[3]), "one column");
            }
        }
    }
}
