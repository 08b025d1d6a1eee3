using System;

namespace Mfp
{
    /// <summary>
    /// A two-phase step that <see cref="Context.StepBegin"/> opened: its rays are in the buffer given
    /// to StepBegin, the engine casts them its own way, and <see cref="End"/> hands back the hits.
    /// Dispose cancels the step (nothing changes) unless End succeeded, so that
    /// <c>using (OpenStep step = context.StepBegin(...))</c> never leaves a context stuck in a step.
    /// A struct, so a step allocates nothing; copies of it name the same step, and once the step is
    /// ended or cancelled, End on any copy throws InvalidOperationException and Dispose does nothing.
    /// </summary>
    public struct OpenStep : IDisposable
    {
        private readonly Context context;
        private readonly int token;
        private readonly int rayCount;

        internal OpenStep(Context context, int token, int rayCount)
        {
            this.context = context;
            this.token = token;
            this.rayCount = rayCount;
        }

        /// <summary>How many rays the step needs answered: rays[0..RayCount) of the StepBegin buffer.</summary>
        public int RayCount { get { return rayCount; } }

        /// <summary>True until End succeeds or the step is cancelled (or its context disposed).</summary>
        public bool IsOpen { get { return context != null && context.IsStepOpen(token); } }

        /// <summary>
        /// Phase two (mfp_step_end): hits[i] answers ray i (hits may be longer than RayCount), and
        /// outputs[i] gets the output of the i-th character given to StepBegin. The same outputs and
        /// state hashes as StepMany with a ray caster that returned those hits, bit for bit. The
        /// binding sets the outputs' StructSize. On MfpException or ArgumentException the step stays
        /// open (End may be retried, or Dispose cancels it); InvalidOperationException when it is no
        /// longer open.
        /// </summary>
        public void End(GroundHit[] hits, FrameOutput[] outputs)
        {
            if (context == null) throw new InvalidOperationException("a default OpenStep is no step");
            context.EndStep(token, hits, outputs);
        }

        /// <summary>Cancels the step (mfp_step_cancel) if it is still open: nothing changes.</summary>
        public void Dispose()
        {
            if (context != null) context.CancelStep(token);
        }
    }
}
