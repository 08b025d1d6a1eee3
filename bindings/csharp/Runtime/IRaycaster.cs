namespace Mfp
{
    /// <summary>
    /// The engine's ray caster, called once per step with every ray of the step (StepMany: of every
    /// character in the batch, GroundRay.Character telling whose). This is the safe, array-based API:
    /// the binding copies the native rays into a reused array and the hits back (arrays rather than
    /// ReadOnlySpan, which C# 7.2 on Mono and netstandard2.0 lack without System.Memory). For no
    /// copies, implement <see cref="IUnsafeRaycaster"/> as well: the binding then calls that.
    /// </summary>
    public interface IRaycaster
    {
        /// <summary>Fill hits[i] for rays[i], i &lt; count (the arrays may be longer; hits arrive
        /// zeroed, i.e. misses). Return false to fail the step (MfpException MFP_ERR_CALLBACK,
        /// nothing changes). An exception thrown here is caught before it can reach native code
        /// and rethrown, unchanged, by the Step or StepMany that made the call.</summary>
        bool Raycast(GroundRay[] rays, GroundHit[] hits, int count);
    }

    /// <summary>The zero-copy raycast API: the native arrays themselves, valid only during the call.
    /// Same contract as <see cref="IRaycaster.Raycast"/>; hits are not pre-zeroed.</summary>
    public unsafe interface IUnsafeRaycaster
    {
        /// <summary>Fill hits[i] for rays[i], i &lt; count; return false to fail the step.</summary>
        bool Raycast(GroundRay* rays, GroundHit* hits, int count);
    }
}
