using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>The input of the closed-form two-bone solve: the raw <c>mfp_two_bone_input</c>.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct TwoBoneInput
    {
        /// <summary>Current hip (or shoulder).</summary>
        public FixedVector3 Hip;
        /// <summary>Current knee (or elbow); within MFP_MAX_LIMB_REACH of Hip.</summary>
        public FixedVector3 Knee;
        /// <summary>Current ankle (or wrist).</summary>
        public FixedVector3 Ankle;
        /// <summary>Where the ankle should go.</summary>
        public FixedVector3 Target;
        /// <summary>The knee bends toward it.</summary>
        public FixedVector3 Hint;
        /// <summary>0 off .. 1: removes the knee pop at full extension.</summary>
        public Fixed Soften;
    }

    /// <summary>The result of the two-bone solve: the raw <c>mfp_two_bone_output</c>.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct TwoBoneOutput
    {
        /// <summary>World-space delta for hip to knee (left-multiplied).</summary>
        public FixedQuaternion UpperRotation;
        /// <summary>World-space delta for knee to ankle (left-multiplied).</summary>
        public FixedQuaternion LowerRotation;
        /// <summary>The solved knee.</summary>
        public FixedVector3 Knee;
        /// <summary>The solved ankle.</summary>
        public FixedVector3 Ankle;
        /// <summary>1: the ankle is within 1/1024 m of the target.</summary>
        public int Reached;
    }

    /// <summary>Closed-form two-bone IK on its own (mfp_solve_two_bone).</summary>
    public static class TwoBone
    {
        /// <summary>Solves the chain; MfpException with MFP_ERR_RANGE (a position or soften out of
        /// range) or MFP_ERR_INVALID_ARG (a bone of zero length).</summary>
        public static TwoBoneOutput Solve(TwoBoneInput input)
        {
            Native.EnsureAbi();
            TwoBoneOutput output;
            MfpException.Check(Native.mfp_solve_two_bone(ref input, out output), "mfp_solve_two_bone");
            return output;
        }
    }
}
