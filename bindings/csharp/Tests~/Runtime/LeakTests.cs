using System;
using System.Runtime.CompilerServices;
using System.Threading;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>Every native object and GCHandle the binding makes is released exactly once, by
    /// Dispose or by the finalizers, in any order.</summary>
    [TestFixture]
    public static class LeakTests
    {
        private static void AllReleased(string what)
        {
            Assert.AreEqual(0, CountingAllocator.Live, what + ": live native blocks");
            Assert.AreEqual(0, CountingAllocator.BadFrees, what + ": bad or double frees");
            Assert.AreEqual(0, MfpDiagnostics.LiveContexts, what + ": live contexts");
            Assert.AreEqual(0, MfpDiagnostics.LiveCharacters, what + ": live characters");
            Assert.AreEqual(0, MfpDiagnostics.LiveGrounds, what + ": live grounds");
            Assert.AreEqual(0, MfpDiagnostics.LiveGCHandles, what + ": live GCHandles");
        }

        private static void CollectUntil(Func<bool> done)
        {
            // A ground held by a context's callback is only unreachable once the context is gone,
            // so it may take more than one collection.
            for (int i = 0; i < 10 && !done(); ++i)
            {
                GC.Collect();
                GC.WaitForPendingFinalizers();
            }
        }

        // On a thread of its own, so no stale stack slot keeps the objects reachable (Mono scans
        // stacks conservatively).
        private static void OnOtherThread(Action action)
        {
            Exception error = null;
            Thread t = new Thread(() => { try { action(); } catch (Exception e) { error = e; } });
            t.Start();
            t.Join();
            if (error != null) throw error;
        }

        private static Character[] Populate(Context ctx, int n)
        {
            Character[] chars = new Character[n];
            for (int i = 0; i < n; ++i) chars[i] = ctx.CreateCharacter(TestScene.BipedLimbs(debugRays: true));
            FrameInput[] inputs = new FrameInput[n];
            FrameOutput[] outputs = new FrameOutput[n];
            for (int i = 0; i < n; ++i) inputs[i] = TestScene.Standing(0.1);
            ctx.StepMany(chars, inputs, outputs, n);
            return chars;
        }

        [Test]
        public static void DisposeReleasesEverything()
        {
            AllReleased("at start");
            Ground ground = new Ground(CountingAllocator.Native);
            ground.AddPlane(FixedVector3.Zero, TestScene.V(0, 1, 0));
            Context ctx = new Context(ground, CountingAllocator.Native);
            Character[] chars = Populate(ctx, 3);
            Assert.IsTrue(CountingAllocator.Live > 0, "the allocator is used");
            Assert.AreEqual(3, MfpDiagnostics.LiveCharacters, "three characters");
            Assert.AreEqual(1, MfpDiagnostics.LiveGCHandles, "one GCHandle per context");
            chars[0].Dispose(); // one by hand, the rest by the context
            Assert.AreEqual(2, MfpDiagnostics.LiveCharacters, "one destroyed");
            ctx.Dispose();
            ctx.Dispose();
            foreach (Character ch in chars) Assert.IsTrue(ch.IsDisposed, "character disposed with its context");
            ground.Dispose();
            AllReleased("after Dispose");
        }

        [Test]
        public static void FinalizersReleaseEverything()
        {
            AllReleased("at start");
            OnOtherThread(() =>
            {
                Ground ground = new Ground(CountingAllocator.Native);
                ground.AddPlane(FixedVector3.Zero, TestScene.V(0, 1, 0));
                Populate(new Context(ground, CountingAllocator.Native), 4);
                Assert.AreEqual(4, MfpDiagnostics.LiveCharacters, "four characters");
            });
            CollectUntil(() => CountingAllocator.Live == 0 && MfpDiagnostics.LiveGrounds == 0);
            AllReleased("after the finalizers");
        }

        /// <summary>A dropped character of a live context is queued by its finalizer (which must not
        /// touch a context another thread may step) and destroyed by the context's next call.</summary>
        [Test]
        public static void FinalizedCharactersOfALiveContextAreDestroyedByItsNextCall()
        {
            using (Ground ground = TestScene.Flat(0))
            using (Context ctx = new Context(ground, CountingAllocator.Native))
            {
                Character kept = ctx.CreateCharacter(TestScene.BipedLimbs());
                ctx.Reserve(4); // the step scratch for four now, so only the characters come and go
                int baseline = CountingAllocator.Live;
                OnOtherThread(() => Populate(ctx, 3));
                Assert.IsTrue(CountingAllocator.Live > baseline, "the dropped characters hold memory");
                for (int i = 0; i < 3; ++i)
                {
                    GC.Collect();
                    GC.WaitForPendingFinalizers();
                }
                Assert.AreEqual(4, MfpDiagnostics.LiveCharacters, "finalized, queued, not yet destroyed");
                ctx.Reserve(0);
                Assert.AreEqual(1, MfpDiagnostics.LiveCharacters, "destroyed by the next context call");
                Assert.AreEqual(baseline, CountingAllocator.Live, "their memory is back");
                FrameInput input = TestScene.Standing(0.1);
                FrameOutput output = FrameOutput.Create();
                kept.Step(ref input, ref output);
            }
            AllReleased("after Dispose");
        }
    }
}
