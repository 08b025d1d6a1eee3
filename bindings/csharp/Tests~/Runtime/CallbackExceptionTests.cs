using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>An exception thrown by a ray caster never reaches native code: it is caught in the
    /// trampoline and rethrown, the very same object with its stack, by the step that made the call.</summary>
    [TestFixture]
    public static class CallbackExceptionTests
    {
        [Test]
        public static void StepRethrowsTheRaycastersException()
        {
            SwitchableRaycaster caster = new SwitchableRaycaster();
            using (Context ctx = new Context(caster))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                TestScene.StepFrames(ch, TestScene.Standing(0.1), 3);
                ulong before = ch.StateHash;
                InvalidOperationException boom = new InvalidOperationException("boom");
                caster.Throw = boom;
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                InvalidOperationException e = Assert.Throws<InvalidOperationException>(() => ch.Step(ref input, ref output), "step");
                Assert.IsTrue(ReferenceEquals(boom, e), "the very exception object");
                Assert.AreEqual("boom", e.Message, "message");
                Assert.IsTrue(e.StackTrace != null && e.StackTrace.Contains("SwitchableRaycaster.Raycast"), "the ray caster's frame is in the stack: " + e.StackTrace);
                Assert.AreEqual(before, ch.StateHash, "state hash unchanged");
                Assert.AreEqual(Fixed.Zero, output.LeftFoot.IkWeight, "output untouched");
                caster.Throw = null;
                ch.Step(ref input, ref output);
                Assert.IsTrue(ch.StateHash != before, "the next step works");
                Assert.IsTrue((output.LeftFoot.Flags & LimbFlags.Grounded) != 0, "and sees the ground");
            }
        }

        [Test]
        public static void StepManyRethrowsTheRaycastersException()
        {
            SwitchableRaycaster caster = new SwitchableRaycaster();
            using (Context ctx = new Context(caster))
            {
                Character[] chars = { ctx.CreateCharacter(TestScene.BipedLimbs()), ctx.CreateCharacter(TestScene.BipedLimbs()) };
                FrameInput[] inputs = { TestScene.Standing(0.1), TestScene.Standing(0.05) };
                FrameOutput[] outputs = { FrameOutput.Create(), FrameOutput.Create() };
                ctx.StepMany(chars, inputs, outputs, 2);
                ulong before0 = chars[0].StateHash, before1 = chars[1].StateHash;
                caster.Throw = new InvalidOperationException("boom");
                FrameOutput[] fresh = { FrameOutput.Create(), FrameOutput.Create() };
                InvalidOperationException e = Assert.Throws<InvalidOperationException>(() => ctx.StepMany(chars, inputs, fresh, 2), "step_many");
                Assert.AreEqual("boom", e.Message, "message");
                Assert.AreEqual(before0, chars[0].StateHash, "first state unchanged");
                Assert.AreEqual(before1, chars[1].StateHash, "second state unchanged");
                Assert.AreEqual(Fixed.Zero, fresh[1].LeftFoot.IkWeight, "outputs untouched");
                caster.Throw = null;
                ctx.StepMany(chars, inputs, fresh, 2);
                Assert.IsTrue(chars[0].StateHash != before0 && chars[1].StateHash != before1, "the next batch works");
            }
        }

        /// <summary>The zero-copy path catches exceptions too; here a disposed Ground used as a
        /// context's ray caster throws ObjectDisposedException from inside the callback.</summary>
        [Test]
        public static void UnsafePathRethrowsToo()
        {
            Ground ground = TestScene.Flat(0);
            using (Context ctx = new Context(ground))
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                TestScene.StepFrames(ch, TestScene.Standing(0.1), 2);
                ulong before = ch.StateHash;
                ground.Dispose();
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                Assert.Throws<ObjectDisposedException>(() => ch.Step(ref input, ref output), "step over a disposed ground");
                Assert.AreEqual(before, ch.StateHash, "state unchanged");
            }
        }
    }
}
