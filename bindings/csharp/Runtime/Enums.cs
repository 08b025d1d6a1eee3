using System;

namespace Mfp
{
    /// <summary>The status codes of the C ABI (mfp_status).</summary>
    public enum Status
    {
        /// <summary>MFP_OK.</summary>
        Ok = Native.MFP_OK,
        /// <summary>MFP_ERR_NULL: a required pointer is NULL.</summary>
        Null = Native.MFP_ERR_NULL,
        /// <summary>MFP_ERR_STRUCT_SIZE: struct_size is not the library's sizeof.</summary>
        StructSize = Native.MFP_ERR_STRUCT_SIZE,
        /// <summary>MFP_ERR_INVALID_ARG: not a valid value of its kind.</summary>
        InvalidArg = Native.MFP_ERR_INVALID_ARG,
        /// <summary>MFP_ERR_RANGE: a number outside its documented range.</summary>
        Range = Native.MFP_ERR_RANGE,
        /// <summary>MFP_ERR_NO_MEMORY: the allocator returned NULL.</summary>
        NoMemory = Native.MFP_ERR_NO_MEMORY,
        /// <summary>MFP_ERR_CALLBACK: the raycast callback reported an error.</summary>
        Callback = Native.MFP_ERR_CALLBACK,
        /// <summary>MFP_ERR_BAD_STATE: a malformed state buffer.</summary>
        BadState = Native.MFP_ERR_BAD_STATE,
        /// <summary>MFP_ERR_BUFFER_TOO_SMALL: the output buffer cannot hold the result.</summary>
        BufferTooSmall = Native.MFP_ERR_BUFFER_TOO_SMALL,
        /// <summary>MFP_ERR_NO_LIMB: the character has no such limb.</summary>
        NoLimb = Native.MFP_ERR_NO_LIMB,
        /// <summary>MFP_ERR_IN_STEP: a two-phase step is open on this context (1.1).</summary>
        InStep = Native.MFP_ERR_IN_STEP,
    }

    /// <summary>Limb ids (MFP_LIMB_*), also the index into the frame input and output.</summary>
    public enum Limb
    {
        /// <summary>MFP_LIMB_LEFT_FOOT.</summary>
        LeftFoot = Native.MFP_LIMB_LEFT_FOOT,
        /// <summary>MFP_LIMB_RIGHT_FOOT.</summary>
        RightFoot = Native.MFP_LIMB_RIGHT_FOOT,
        /// <summary>MFP_LIMB_LEFT_HAND (a quadruped's front left foot).</summary>
        LeftHand = Native.MFP_LIMB_LEFT_HAND,
        /// <summary>MFP_LIMB_RIGHT_HAND (a quadruped's front right foot).</summary>
        RightHand = Native.MFP_LIMB_RIGHT_HAND,
    }

    /// <summary>What a ray is for (MFP_RAY_*).</summary>
    public enum RayKind
    {
        /// <summary>MFP_RAY_FOOT: from above the ankle, the contact.</summary>
        Foot = Native.MFP_RAY_FOOT,
        /// <summary>MFP_RAY_TOE: from above the toe, the pitch.</summary>
        Toe = Native.MFP_RAY_TOE,
        /// <summary>MFP_RAY_SIDE: from above the heel corner, the roll.</summary>
        Side = Native.MFP_RAY_SIDE,
    }

    /// <summary>A limb's output flags (MFP_FLAG_*).</summary>
    [Flags]
    public enum LimbFlags
    {
        /// <summary>No flag.</summary>
        None = 0,
        /// <summary>MFP_FLAG_ACTIVE: the limb is active.</summary>
        Active = Native.MFP_FLAG_ACTIVE,
        /// <summary>MFP_FLAG_GROUNDED: its foot ray hit this step.</summary>
        Grounded = Native.MFP_FLAG_GROUNDED,
        /// <summary>MFP_FLAG_PLANTED: it is planted.</summary>
        Planted = Native.MFP_FLAG_PLANTED,
        /// <summary>MFP_FLAG_TOE_HIT: its toe ray hit this step.</summary>
        ToeHit = Native.MFP_FLAG_TOE_HIT,
        /// <summary>MFP_FLAG_SIDE_HIT: its side ray hit this step.</summary>
        SideHit = Native.MFP_FLAG_SIDE_HIT,
        /// <summary>MFP_FLAG_REACHED: solve_leg reached ik_position within 1/1024 m.</summary>
        Reached = Native.MFP_FLAG_REACHED,
    }
}
