using System;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>Context.StepBegin / OpenStep.End / cancel: the same results as the callback path,
    /// the open-step refusals of mfp.h (MFP_ERR_IN_STEP, nothing changed), and no allocation.</summary>
    [TestFixture]
    public static class TwoPhaseTests
    {
        private static readonly GroundRay[] Rays = new GroundRay[4 * Context.MaxRaysPerCharacter];
        private static readonly GroundHit[] Hits = new GroundHit[4 * Context.MaxRaysPerCharacter];

        // Ankle heights that walk the feet up and down through the plane at 0 (grounded, planted,
        // lifted), so that every phase of the step is exercised.
        private static double AnkleY(int frame) { return 0.05 + 0.1 * ((frame * 7) % 5); }

        // One two-phase step of characters[0..count), the ground answering the rays.
        private static void StepInTwoPhases(Context ctx, Ground ground, Character[] chars, FrameInput[] inputs, FrameOutput[] outputs, int count)
        {
            using (OpenStep step = ctx.StepBegin(chars, inputs, count, Rays))
            {
                // Not Assert.IsTrue: NUnit's assertions allocate, and AStepAllocatesNothing counts bytes.
                if (!ground.Raycast(Rays, Hits, step.RayCount)) Assert.Fail("the ground casts the rays");
                step.End(Hits, outputs);
            }
        }

        // A flat ground at 0, a context casting against it, and two bipeds in it.
        private static void WithTwoBipeds(Action<Ground, Context, Character, Character> test)
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
                test(ground, ctx, ctx.CreateCharacter(TestScene.BipedLimbs()), ctx.CreateCharacter(TestScene.BipedLimbs()));
        }

        [Test]
        public static void TwoPhasesGiveWhatTheCallbackGives()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context withCallback = new Context(ground))
            using (Context without = new Context())
            {
                Character a = withCallback.CreateCharacter(TestScene.BipedLimbs(true));
                Character[] b = { without.CreateCharacter(TestScene.BipedLimbs(true)) };
                FrameInput[] inputs = new FrameInput[1];
                FrameOutput[] outputs = { FrameOutput.Create() };
                FrameOutput expected = FrameOutput.Create();
                for (int frame = 0; frame < 40; ++frame)
                {
                    FrameInput input = TestScene.Standing(AnkleY(frame));
                    a.Step(ref input, ref expected);
                    inputs[0] = input;
                    StepInTwoPhases(without, ground, b, inputs, outputs, 1);
                    Assert.AreEqual(TraceWriter.OutputHash(ref expected), TraceWriter.OutputHash(ref outputs[0]), "output of frame " + frame);
                    Assert.AreEqual(a.StateHash, b[0].StateHash, "state of frame " + frame);
                }
                Assert.AreEqual(a.DebugRayCount, b[0].DebugRayCount, "debug rays kept");
            }
        }

        [Test]
        public static void ContextWithoutRaycasterStepsOnlyInTwoPhases()
        {
            using (Context ctx = new Context())
            {
                Character ch = ctx.CreateCharacter(TestScene.BipedLimbs());
                ulong before = ch.StateHash;
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                MfpAssert.Status("MFP_ERR_NULL", () => ch.Step(ref input, ref output), "Step without a ray caster");
                MfpAssert.Status("MFP_ERR_NULL", () => ctx.StepMany(new[] { ch }, new[] { input }, new FrameOutput[1], 1), "StepMany without one");
                Assert.AreEqual(before, ch.StateHash, "nothing changed");
            }
        }

        /// <summary>Every call mfp.h lists as refused while a step is open, through the binding.</summary>
        [Test]
        public static void CallsWhileAStepIsOpenAreRefused()
        {
            WithTwoBipeds((ground, ctx, ch, outside) =>
            {
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                TestScene.StepFrames(ch, input, 3);
                byte[] saved = ch.SaveState();
                ulong before = ch.StateHash;
                Character[] inStep = { ch };
                FrameInput[] inputs = { input };
                using (OpenStep step = ctx.StepBegin(inStep, inputs, 1, Rays))
                {
                    Assert.IsTrue(step.IsOpen && ctx.HasOpenStep, "the step is open");
                    string[] names = { "mfp_set_limb_active", "mfp_set_layer_mask", "mfp_enable_plant", "mfp_disable_plant",
                                       "mfp_set_plant_blend_weight", "mfp_set_limb_def", "mfp_set_pelvis_def", "mfp_save_state",
                                       "mfp_load_state", "mfp_step", "mfp_step_many", "mfp_step_many", "mfp_step_begin",
                                       "mfp_character_create", "mfp_context_reserve" };
                    TestDelegate[] calls =
                    {
                        () => ch.SetLimbActive(Limb.LeftFoot, false),
                        () => ch.LayerMask = 1,
                        () => ch.EnablePlant(Limb.LeftFoot, Fixed.One),
                        () => ch.DisablePlant(Limb.LeftFoot, Fixed.One),
                        () => ch.SetPlantBlendWeight(Limb.LeftFoot, Fixed.Zero),
                        () => ch.SetLimbDef(LimbDef.Default(Limb.LeftFoot)),
                        () => ch.SetPelvisDef(PelvisDef.Default()),
                        () => ch.SaveState(new byte[Native.MFP_STATE_MAX_SIZE]),
                        () => ch.LoadState(saved),
                        () => ch.Step(ref input, ref output),
                        () => ctx.StepMany(inStep, inputs, new FrameOutput[1], 1),
                        () => ctx.StepMany(new[] { outside }, inputs, new FrameOutput[1], 1), // the scratch is in use
                        () => ctx.StepBegin(new[] { outside }, inputs, 1, Rays),
                        () => ctx.CreateCharacter(TestScene.BipedLimbs()),
                        () => ctx.Reserve(8),
                    };
                    for (int i = 0; i < calls.Length; ++i)
                    {
                        MfpException e = MfpAssert.Status("MFP_ERR_IN_STEP", calls[i], names[i] + " while a step is open");
                        Assert.AreEqual(Status.InStep, e.Status, names[i] + ": Status.InStep");
                        Assert.AreEqual(names[i], e.Function, names[i] + ": the function named");
                        Assert.AreEqual(before, ch.StateHash, names[i] + ": state unchanged");
                        Assert.IsTrue(step.IsOpen, names[i] + ": the step is still open");
                    }
                    // Getters answer, and a character outside the step may still change.
                    Assert.IsTrue(ch.IsLimbActive(Limb.LeftFoot) && ch.LayerMask == 0xFFFFFFFFu, "getters answer");
                    outside.LayerMask = 2;
                    Assert.AreEqual(2u, outside.LayerMask, "a character outside the step changes");
                    Assert.IsTrue(ground.Raycast(Rays, Hits, step.RayCount), "cast");
                    step.End(Hits, new FrameOutput[1]);
                    Assert.IsTrue(!step.IsOpen && !ctx.HasOpenStep, "closed by End");
                }
                ch.SetLimbActive(Limb.LeftFoot, false); // accepted again
            });
        }

        [Test]
        public static void CancelChangesNothing()
        {
            WithTwoBipeds((ground, ctx, cancelled, twin) =>
            {
                FrameInput input = TestScene.Standing(0.1);
                TestScene.StepFrames(cancelled, input, 2);
                TestScene.StepFrames(twin, input, 2);
                ulong before = cancelled.StateHash;
                FrameInput lower = TestScene.Standing(0.05);
                OpenStep step = ctx.StepBegin(new[] { cancelled }, new[] { lower }, 1, Rays);
                OpenStep copy = step;
                step.Dispose();
                Assert.IsTrue(!copy.IsOpen && !ctx.HasOpenStep, "cancelled, for every copy");
                copy.Dispose(); // a no-op now
                Assert.Throws<InvalidOperationException>(() => copy.End(Hits, new FrameOutput[1]), "End after cancel");
                Assert.AreEqual(before, cancelled.StateHash, "state unchanged by the cancelled step");
                FrameOutput a = TestScene.StepFrames(cancelled, lower, 1), b = TestScene.StepFrames(twin, lower, 1);
                Assert.AreEqual(TraceWriter.OutputHash(ref b), TraceWriter.OutputHash(ref a), "the next step as if none had begun");
                Assert.AreEqual(twin.StateHash, cancelled.StateHash, "and the same state");
            });
        }

        [Test]
        public static void SmallBuffersAndBadEndsLeaveThingsAsTheyWere()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground))
            {
                Character[] chars = { ctx.CreateCharacter(TestScene.BipedLimbs()) };
                FrameInput[] inputs = { TestScene.Standing(0.1) };
                ulong before = chars[0].StateHash;
                // A biped standing casts three rays per foot.
                MfpAssert.Status("MFP_ERR_BUFFER_TOO_SMALL", () => ctx.StepBegin(chars, inputs, 1, new GroundRay[5]), "5 rays for 6");
                Assert.IsTrue(!ctx.HasOpenStep, "no step opened");
                Assert.AreEqual(before, chars[0].StateHash, "state unchanged");
                using (OpenStep step = ctx.StepBegin(chars, inputs, 1, new GroundRay[6]))
                {
                    Assert.AreEqual(6, step.RayCount, "six rays");
                    Assert.Throws<ArgumentException>(() => step.End(new GroundHit[5], new FrameOutput[1]), "5 hits for 6");
                    Assert.Throws<ArgumentException>(() => step.End(new GroundHit[6], new FrameOutput[0]), "no room for the output");
                    Assert.Throws<ArgumentNullException>(() => step.End(null, new FrameOutput[1]), "null hits");
                    Assert.IsTrue(step.IsOpen, "still open after bad ends");
                    Assert.AreEqual(before, chars[0].StateHash, "state unchanged");
                }
                Assert.IsTrue(!ctx.HasOpenStep, "cancelled by Dispose");
                Assert.AreEqual(before, chars[0].StateHash, "state unchanged after the cancel");
            }
        }

        [Test]
        public static void DisposingDuringAnOpenStep()
        {
            int live = MfpDiagnostics.LiveCharacters, blocks = CountingAllocator.Live;
            Ground ground = TestScene.Flat(0);
            Context ctx = new Context(ground, CountingAllocator.Native);
            Character[] chars = { ctx.CreateCharacter(TestScene.BipedLimbs()) };
            OpenStep step = ctx.StepBegin(chars, new[] { TestScene.Standing(0.1) }, 1, Rays);
            chars[0].Dispose();
            Assert.AreEqual(live + 1, MfpDiagnostics.LiveCharacters, "but destroyed only when the step closes");
            step.Dispose();
            Assert.AreEqual(live, MfpDiagnostics.LiveCharacters, "destroyed by the cancel");
            Assert.IsTrue(chars[0].IsDisposed, "and disposed");
            chars[0] = ctx.CreateCharacter(TestScene.BipedLimbs());
            step = ctx.StepBegin(chars, new[] { TestScene.Standing(0.1) }, 1, Rays);
            ctx.Dispose(); // cancels the open step first, else mfp_context_destroy would do nothing
            Assert.IsTrue(!step.IsOpen, "the step closed with its context");
            Assert.AreEqual(live, MfpDiagnostics.LiveCharacters, "its character destroyed");
            Assert.AreEqual(blocks, CountingAllocator.Live, "the context destroyed, its memory back");
            ground.Dispose();
        }

        /// <summary>Once its buffers are large enough, a two-phase step allocates nothing, managed
        /// (this thread's allocated bytes) or native (the counting allocator).</summary>
        [Test]
        public static void AStepAllocatesNothing()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(CountingAllocator.Native))
            {
                Character[] chars = { ctx.CreateCharacter(TestScene.BipedLimbs()), ctx.CreateCharacter(TestScene.BipedLimbs()) };
                FrameInput[] inputs = { TestScene.Standing(0.1), TestScene.Standing(0.2) };
                FrameOutput[] outputs = { FrameOutput.Create(), FrameOutput.Create() };
                FrameInput[] poses = new FrameInput[5];
                for (int i = 0; i < poses.Length; ++i) poses[i] = TestScene.Standing(AnkleY(i));
                // Two steps grow the reused arrays: the context swaps two sets of them (the open
                // step's and the per-call one), so each grows once.
                StepInTwoPhases(ctx, ground, chars, inputs, outputs, 2);
                StepInTwoPhases(ctx, ground, chars, inputs, outputs, 2);
                int allocations = CountingAllocator.Allocations;
                long bytes = GC.GetAllocatedBytesForCurrentThread();
                for (int frame = 0; frame < 50; ++frame)
                {
                    inputs[0] = poses[frame % poses.Length];
                    StepInTwoPhases(ctx, ground, chars, inputs, outputs, 2);
                }
                long allocated = GC.GetAllocatedBytesForCurrentThread() - bytes;
                Assert.AreEqual(0L, allocated, "managed bytes allocated by 50 steps");
                Assert.AreEqual(allocations, CountingAllocator.Allocations, "native allocations by 50 steps");
            }
        }
    }
}
