using System;
using System.IO;
using NUnit.Framework;

namespace Mfp.Tests
{
    [TestFixture]
    public static class TraceTests
    {
        /// <summary>Every golden trace replays through the binding with every hash equal. Prints the
        /// line csharp.mk's summary is made of.</summary>
        [Test]
        public static void EveryGoldenTraceMatches()
        {
            int frames;
            int matched = ReplayAll(false, out frames);
            Console.WriteLine("golden traces: " + matched + " of " + GoldenTraces.Paths().Length + " match (" + frames + " frames)");
        }

        /// <summary>Every golden trace replays through Context.StepBegin / OpenStep.End (a context
        /// without a ray caster) with every hash equal too.</summary>
        [Test]
        public static void EveryGoldenTraceMatchesInTwoPhases()
        {
            int frames;
            int matched = ReplayAll(true, out frames);
            Console.WriteLine("golden traces in two phases: " + matched + " match");
        }

        /// <summary>The golden trace files: at least one, or the test fails saying where it looked.</summary>
        private static string[] TracePaths()
        {
            string[] paths = GoldenTraces.Paths();
            Assert.IsTrue(paths.Length > 0, "golden traces (*.mfpt) in " + (GoldenTraces.Folder() ?? "no tests/golden/traces found") +
                                            "; set " + GoldenTraces.Variable + " to their folder");
            return paths;
        }

        private static int ReplayAll(bool twoPhase, out int frames)
        {
            int matched = 0;
            frames = 0;
            foreach (string path in TracePaths())
            {
                frames += TraceReplayer.ReplayFile(path, twoPhase);
                matched++;
            }
            return matched;
        }

        /// <summary>The replayer can fail: a flipped byte in the magic, in the last expected output
        /// hash and in the last expected state hash (checksum re-sealed each time, so only the
        /// replay itself can notice) must each be reported, and the file checksum must be checked.</summary>
        [Test]
        public static void CorruptedCopiesAreCaught()
        {
            CorruptedCopiesAreCaught(false);
        }

        /// <summary>The same through the two-phase path.</summary>
        [Test]
        public static void CorruptedCopiesAreCaughtInTwoPhases()
        {
            CorruptedCopiesAreCaught(true);
        }

        private static void CorruptedCopiesAreCaught(bool twoPhase)
        {
            foreach (string path in TracePaths())
            {
                byte[] data = File.ReadAllBytes(path);
                int[] at = { 0, data.Length - 8 - 16, data.Length - 8 - 1 };
                string[] expected = { "not a version 2 trace", "output hash differs", "state hash differs" };
                for (int k = 0; k < at.Length; ++k)
                {
                    byte[] copy = (byte[])data.Clone();
                    copy[at[k]] ^= 0x10;
                    Reseal(copy);
                    Exception e = Assert.Throws<Exception>(() => TraceReplayer.Replay(copy, twoPhase), Path.GetFileName(path) + " corrupted at " + at[k]);
                    Assert.IsTrue(e.Message.Contains(expected[k]), Path.GetFileName(path) + ": '" + expected[k] + "' in '" + e.Message + "'");
                }
                // Bytes 4-5, the format version: a version 1 trace is refused by name.
                byte[] old = (byte[])data.Clone();
                old[4] = 1;
                old[5] = 0;
                Reseal(old);
                Exception v1 = Assert.Throws<Exception>(() => TraceReplayer.Replay(old, twoPhase), "a version 1 trace");
                Assert.IsTrue(v1.Message.Contains("a version 1 trace"), "version 1 refused by name: " + v1.Message);
                byte[] unsealed = (byte[])data.Clone();
                unsealed[data.Length - 8 - 1] ^= 0x10;
                Exception bad = Assert.Throws<Exception>(() => TraceReplayer.Replay(unsealed, twoPhase), "a flip without re-sealing");
                Assert.IsTrue(bad.Message.Contains("file checksum mismatch"), "checksum mismatch reported: " + bad.Message);
            }
        }

        private static void Reseal(byte[] data)
        {
            ulong sum = Xxh64.Hash(data, data.Length - 8);
            for (int i = 0; i < 8; ++i) data[data.Length - 8 + i] = (byte)(sum >> (8 * i));
        }
    }
}
