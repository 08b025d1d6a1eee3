using System;

namespace Mfp
{
    // Stepping in two phases (ABI 1.1: mfp_step_begin / mfp_step_end / mfp_step_cancel), for engines
    // that batch their own ray casts (Unity's RaycastCommand): no callback from native code, and no
    // allocation once the reused arrays are large enough.
    public sealed partial class Context
    {
        /// <summary>The most rays one character can need in a step: six per limb (three from the
        /// FK pose, three more from a plant), four limbs. A StepBegin buffer of
        /// MaxRaysPerCharacter * count always suffices.</summary>
        public const int MaxRaysPerCharacter = 6 * Native.MFP_LIMB_COUNT;

        // The characters of the open step, held until it ends or is cancelled.
        private StepCharacters openScratch = new StepCharacters();
        private int openToken;     // 0: no step open (as far as this object knows)
        private int lastToken;
        private int openRayCount;

        /// <summary>
        /// Phase one (mfp_step_begin) of a step of characters[0..count) with inputs[0..count),
        /// checked exactly as StepMany checks them: writes the step's rays into rays[0..RayCount)
        /// and opens the step, which stays open until <see cref="OpenStep.End"/> or its Dispose
        /// (cancel). While it is open, calls that would change, save, load or step its characters,
        /// CreateCharacter and Reserve throw MfpException MFP_ERR_IN_STEP and change nothing;
        /// getters answer from the state before the step. Works on any context, with or without a
        /// ray caster. MfpException MFP_ERR_BUFFER_TOO_SMALL, and nothing opened, when rays cannot
        /// hold the step's rays (<see cref="MaxRaysPerCharacter"/> * count always can). The binding
        /// sets the inputs' StructSize. A character disposed while its step is open is destroyed
        /// when the step closes.
        /// </summary>
        public unsafe OpenStep StepBegin(Character[] characters, FrameInput[] inputs, int count, GroundRay[] rays)
        {
            if (rays == null) throw new ArgumentNullException("rays");
            PrepareStep(characters, inputs, count, int.MaxValue); // outputs come with End
            int status, rayCount;
            try
            {
                // The per-call scratch, not the open step's: a refused second begin must not
                // disturb the references the open step holds.
                stepScratch.Acquire(characters, count);
                SetStructSizes(inputs, null, count);
                fixed (IntPtr* p = stepScratch.Pointers)
                fixed (FrameInput* pin = inputs)
                fixed (GroundRay* pr = rays)
                {
                    status = Native.mfp_step_begin(handle, p, pin, count, pr, rays.Length, out rayCount);
                }
                if (status == Native.MFP_OK)
                {
                    // The step keeps its characters' references: swap the scratch sets.
                    StepCharacters held = openScratch;
                    openScratch = stepScratch;
                    stepScratch = held;
                }
            }
            finally
            {
                stepScratch.Release();
            }
            MfpException.Check(status, "mfp_step_begin");
            lastToken = lastToken == int.MaxValue ? 1 : lastToken + 1;
            openToken = lastToken;
            openRayCount = rayCount;
            return new OpenStep(this, openToken, rayCount);
        }

        /// <summary>True while a step begun here is open.</summary>
        public bool HasOpenStep { get { return openToken != 0; } }

        internal bool IsStepOpen(int token) { return token != 0 && token == openToken; }

        internal unsafe void EndStep(int token, GroundHit[] hits, FrameOutput[] outputs)
        {
            if (!IsStepOpen(token)) throw new InvalidOperationException("the step is no longer open");
            if (hits == null) throw new ArgumentNullException("hits");
            if (outputs == null) throw new ArgumentNullException("outputs");
            if (hits.Length < openRayCount) throw new ArgumentException("hits holds fewer than RayCount hits", "hits");
            int count = openScratch.Count;
            if (outputs.Length < count) throw new ArgumentException("outputs holds fewer than the step's characters", "outputs");
            SetStructSizes(null, outputs, count);
            int status;
            fixed (GroundHit* ph = hits)
            fixed (FrameOutput* pout = outputs)
            {
                status = Native.mfp_step_end(handle, ph, openRayCount, pout);
            }
            MfpException.Check(status, "mfp_step_end"); // the step stays open
            CloseStep();
        }

        internal void CancelStep(int token)
        {
            if (!IsStepOpen(token)) return;
            Native.mfp_step_cancel(handle);
            CloseStep();
        }

        private void CancelOpenStep() { CancelStep(openToken); }

        private void CloseStep()
        {
            openToken = 0;
            openRayCount = 0;
            openScratch.Release();
        }
    }
}
