using System;
using System.IO;

namespace Mfp.Tests
{
    /// <summary>
    /// Replays a golden trace (tools/trace/TRACE_FORMAT.md) through the idiomatic API, exactly as
    /// tools/trace/replay.c does through the C ABI: recorded hits come back through an IRaycaster,
    /// and every step status, rays hash, output hash and state hash must equal the recorded one.
    /// In two phases (as replay.c --two-phase) every step goes through Context.StepBegin and
    /// OpenStep.End on a context without a ray caster, the recorded hits as the engine's answer,
    /// and a recorded callback failure becomes a cancel (OpenStep.Dispose without End), which must
    /// leave the same state as the failing step did.
    /// </summary>
    public sealed class TraceReplayer : IRaycaster
    {
        private const uint Magic = 0x5450464D;
        /// <summary>Trace format 2: ABI 2.0's limb definitions, rays and hits.</summary>
        private const uint Version = 2;
        private const int MaxCharacters = 64;

        private readonly bool twoPhase;
        // Two phases: the rays and hits buffers, and one-character arrays for the per-character mode.
        private readonly GroundRay[] rays = new GroundRay[MaxCharacters * Context.MaxRaysPerCharacter];
        private readonly GroundHit[] hits = new GroundHit[MaxCharacters * Context.MaxRaysPerCharacter];
        private readonly Character[] oneCharacter = new Character[1];
        private readonly FrameInput[] oneInput = new FrameInput[1];
        private readonly FrameOutput[] oneOutput = new FrameOutput[1];
        private TraceReader input;
        private int frame;
        private string failure;
        // The callback record being replayed.
        private int result;
        private uint rayCount;
        private ulong raysHash;
        private int called;

        /// <summary>The frame count on success, else throws with the first mismatch.</summary>
        public static int Replay(byte[] data, bool twoPhase = false)
        {
            TraceReplayer r = new TraceReplayer(twoPhase);
            int frames = r.Run(data);
            if (r.failure != null) throw new Exception(r.failure);
            return frames;
        }

        /// <summary>Replays a file; throws naming it on a mismatch.</summary>
        public static int ReplayFile(string path, bool twoPhase = false)
        {
            try
            {
                return Replay(File.ReadAllBytes(path), twoPhase);
            }
            catch (Exception e)
            {
                throw new Exception(Path.GetFileName(path) + ": " + e.Message);
            }
        }

        private TraceReplayer(bool twoPhase) { this.twoPhase = twoPhase; }

        private void Fail(string why, int character)
        {
            if (failure == null) failure = "frame " + frame + ", character " + character + ": " + why;
        }

        bool IRaycaster.Raycast(GroundRay[] rays, GroundHit[] hits, int count) { return AnswerRays(rays, hits, count); }

        // The recorded answer to the step's rays: checks them against the record, fills the hits,
        // and returns whether the recorded callback succeeded.
        private bool AnswerRays(GroundRay[] rays, GroundHit[] hits, int count)
        {
            called++;
            if ((uint)count != rayCount) { Fail("the library cast a different number of rays", -1); return false; }
            if (TraceWriter.RaysHash(rays, count) != raysHash) { Fail("the library cast different rays", -1); return false; }
            for (int i = 0; i < count; ++i)
                if (!input.GroundHit(ref rays[i], out hits[i])) { Fail("bad hit record", -1); return false; }
            return result == 0;
        }

        // A step of characters[0..count) in two phases, as an engine without a callback does it.
        private void StepInTwoPhases(Context context, Character[] characters, FrameInput[] inputs, FrameOutput[] outputs, int count)
        {
            using (OpenStep step = context.StepBegin(characters, inputs, count, rays))
            {
                if (step.RayCount > 0)
                {
                    Array.Clear(hits, 0, step.RayCount);
                    if (!AnswerRays(rays, hits, step.RayCount))
                        throw new MfpException(Native.MFP_ERR_CALLBACK, "the engine's ray casts (cancelled)");
                }
                step.End(hits, outputs);
            }
        }

        // Character k alone in two phases, through the one-element arrays.
        private void StepOneInTwoPhases(Context context, Character[] chars, FrameInput[] inputs, FrameOutput[] outputs, int k)
        {
            oneCharacter[0] = chars[k];
            oneInput[0] = inputs[k];
            oneOutput[0] = outputs[k];
            try
            {
                StepInTwoPhases(context, oneCharacter, oneInput, oneOutput, 1);
            }
            finally
            {
                outputs[k] = oneOutput[0];
            }
        }

        private void ReadRecord()
        {
            result = input.I32();
            rayCount = input.U32();
            raysHash = input.U64();
            called = 0;
        }

        // Runs one step (mode 0: a character, mode 1: all) and checks it against its record.
        private void Step(Action step, int character)
        {
            ReadRecord();
            int got = Native.MFP_OK;
            try
            {
                step();
            }
            catch (MfpException e)
            {
                got = (int)e.Status;
            }
            int want = input.I32();
            if (failure != null) return;
            if (called != (rayCount > 0 ? 1 : 0)) Fail("the raycast callback was not called as recorded", character);
            else if (got != want) Fail("step returned " + MfpException.NameOf(got) + ", recorded " + MfpException.NameOf(want), character);
        }

        private int Run(byte[] data)
        {
            if (data.Length < 8) { Fail("too short", -1); return 0; }
            TraceReader tail = new TraceReader(data, data.Length);
            tail.Position = data.Length - 8;
            if (tail.U64() != Xxh64.Hash(data, data.Length - 8)) { Fail("file checksum mismatch", -1); return 0; }
            input = new TraceReader(data, data.Length - 8);
            if (input.U32() != Magic) { Fail("not a version 2 trace (no trace magic)", -1); return 0; }
            uint major = input.U16(), minor = input.U16();
            if (major == 1) { Fail("a version 1 trace: this replayer reads version 2 (ABI 2.0's rays and hits)", -1); return 0; }
            if (major != Version || minor != 0) { Fail("not a version 2 trace (version " + major + ")", -1); return 0; }
            uint count = input.U32(), frames = input.U32();
            if (count == 0 || count > MaxCharacters) { Fail("bad character count", -1); return 0; }

            using (Context context = twoPhase ? new Context() : new Context(this))
            {
                Character[] chars = new Character[count];
                uint[] limbs = new uint[count];
                FrameInput[] inputs = new FrameInput[count];
                FrameOutput[] outputs = new FrameOutput[count];
                byte[][] slots = new byte[count][];
                int[] slotSizes = new int[count];
                for (int i = 0; i < count; ++i)
                {
                    uint mask = input.U32();
                    PelvisDef pelvis = input.PelvisDef();
                    int limbCount = (int)input.U8();
                    if (limbCount < 1 || limbCount > Native.MFP_LIMB_COUNT) { Fail("bad limb count", i); return 0; }
                    LimbDef[] defs = new LimbDef[limbCount];
                    for (int l = 0; l < limbCount; ++l)
                    {
                        defs[l] = input.LimbDef();
                        limbs[i] |= 1u << ((int)defs[l].Limb & 3);
                    }
                    if (input.Failed) { Fail("truncated character", i); return 0; }
                    chars[i] = context.CreateCharacter(defs, pelvis, mask);
                    slots[i] = new byte[Native.MFP_STATE_MAX_SIZE];
                }

                for (frame = 0; frame < frames && failure == null && !input.Failed; ++frame)
                {
                    uint mode = input.U8(), calls = input.U16();
                    for (uint c = 0; c < calls && failure == null; ++c) ApplyCall(chars, slots, slotSizes);
                    for (int i = 0; i < count; ++i)
                    {
                        inputs[i] = input.FrameInput(limbs[i]);
                        outputs[i] = FrameOutput.Create(); // zero but for struct_size, as a failed step leaves it
                    }
                    if (mode == 1)
                    {
                        if (twoPhase) Step(() => StepInTwoPhases(context, chars, inputs, outputs, (int)count), -1);
                        else Step(() => context.StepMany(chars, inputs, outputs, (int)count), -1);
                    }
                    else
                    {
                        for (int i = 0; i < count && failure == null; ++i)
                        {
                            int k = i;
                            if (twoPhase) Step(() => StepOneInTwoPhases(context, chars, inputs, outputs, k), k);
                            else Step(() => chars[k].Step(ref inputs[k], ref outputs[k]), k);
                        }
                    }
                    for (int i = 0; i < count && failure == null; ++i)
                    {
                        ulong wantOutput = input.U64(), wantState = input.U64();
                        if (TraceWriter.OutputHash(ref outputs[i]) != wantOutput) Fail("output hash differs", i);
                        else if (chars[i].StateHash != wantState) Fail("state hash differs", i);
                    }
                }
            }
            if (failure != null) return 0;
            if (input.Failed || input.Position != input.Size) { Fail("malformed trace", -1); return 0; }
            return (int)frames;
        }

        private void ApplyCall(Character[] chars, byte[][] slots, int[] slotSizes)
        {
            uint op = input.U8(), c = input.U8();
            if (c >= chars.Length) { Fail("a call names no character", (int)c); return; }
            Character ch = chars[c];
            try
            {
                switch (op)
                {
                    case 1: { Limb l = (Limb)input.I32(); ch.SetLimbActive(l, input.I32() != 0); break; }
                    case 2: ch.LayerMask = input.U32(); break;
                    case 3: { Limb l = (Limb)input.I32(); ch.EnablePlant(l, input.Fx()); break; }
                    case 4: { Limb l = (Limb)input.I32(); ch.DisablePlant(l, input.Fx()); break; }
                    case 5: { Limb l = (Limb)input.I32(); ch.SetPlantBlendWeight(l, input.Fx()); break; }
                    case 6: ch.SetLimbDef(input.LimbDef()); break;
                    case 7: ch.SetPelvisDef(input.PelvisDef()); break;
                    case 8: slotSizes[c] = ch.SaveState(slots[c]); break;
                    case 9: ch.LoadState(slots[c], slotSizes[c]); break;
                    default: Fail("unknown call " + op, (int)c); break;
                }
            }
            catch (MfpException e)
            {
                Fail("a recorded run-time call failed: " + e.Message, (int)c);
            }
        }
    }
}
