using System;
using System.IO;

namespace Mfp.Tests
{
    public static class TraceTests
    {
        /// <summary>Every golden trace replays through the binding with every hash equal.</summary>
        [Test]
        public static void EveryGoldenTraceMatches()
        {
            int frames;
            TestRunner.TracesMatched = ReplayAll(false, out frames);
            TestRunner.TraceFrames = frames;
        }

        /// <summary>Every golden trace replays through Context.StepBegin / OpenStep.End (a context
        /// without a ray caster) with every hash equal too.</summary>
        [Test]
        public static void EveryGoldenTraceMatchesInTwoPhases()
        {
            int frames;
            TestRunner.TracesMatchedInTwoPhases = ReplayAll(true, out frames);
        }

        private static int ReplayAll(bool twoPhase, out int frames)
        {
            Check.True(TestRunner.TracePaths.Length > 0, "golden trace files on the command line");
            int matched = 0;
            frames = 0;
            foreach (string path in TestRunner.TracePaths)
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
            foreach (string path in TestRunner.TracePaths)
            {
                byte[] data = File.ReadAllBytes(path);
                int[] at = { 0, data.Length - 8 - 16, data.Length - 8 - 1 };
                string[] expected = { "not a version 1 trace", "output hash differs", "state hash differs" };
                for (int k = 0; k < at.Length; ++k)
                {
                    byte[] copy = (byte[])data.Clone();
                    copy[at[k]] ^= 0x10;
                    Reseal(copy);
                    Exception e = Check.Throws<Exception>(() => TraceReplayer.Replay(copy, twoPhase), Path.GetFileName(path) + " corrupted at " + at[k]);
                    Check.True(e.Message.Contains(expected[k]), Path.GetFileName(path) + ": '" + expected[k] + "' in '" + e.Message + "'");
                }
                byte[] unsealed = (byte[])data.Clone();
                unsealed[data.Length - 8 - 1] ^= 0x10;
                Exception bad = Check.Throws<Exception>(() => TraceReplayer.Replay(unsealed, twoPhase), "a flip without re-sealing");
                Check.True(bad.Message.Contains("file checksum mismatch"), "checksum mismatch reported: " + bad.Message);
            }
        }

        private static void Reseal(byte[] data)
        {
            ulong sum = Xxh64.Hash(data, data.Length - 8);
            for (int i = 0; i < 8; ++i) data[data.Length - 8 + i] = (byte)(sum >> (8 * i));
        }
    }
}
