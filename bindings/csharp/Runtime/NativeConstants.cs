using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    // Every #define of mfp.h, with its C name, so the raw layer reads like the header.
    public static partial class Native
    {
        /// <summary>MFP_VERSION_MAJOR the binding was written for; checked against mfp_version().</summary>
        public const int MFP_VERSION_MAJOR = 2;
        /// <summary>MFP_VERSION_MINOR the binding was written for.</summary>
        public const int MFP_VERSION_MINOR = 0;
        /// <summary>MFP_VERSION_PATCH the binding was written for.</summary>
        public const int MFP_VERSION_PATCH = 0;

        /// <summary>1.0 as a raw Q16.16 value.</summary>
        public const int MFP_FIXED_ONE = 65536;
        /// <summary>Metres: positions are within +- this.</summary>
        public const int MFP_MAX_COORDINATE = 16384;
        /// <summary>Metres: limb joints are within this of the root.</summary>
        public const int MFP_MAX_LIMB_REACH = 64;
        /// <summary>Metres: definition lengths are within 0..this.</summary>
        public const int MFP_MAX_LENGTH = 64;

        /// <summary>Success.</summary>
        public const int MFP_OK = 0;
        /// <summary>A required pointer is NULL.</summary>
        public const int MFP_ERR_NULL = -1;
        /// <summary>struct_size is not this library's sizeof.</summary>
        public const int MFP_ERR_STRUCT_SIZE = -2;
        /// <summary>Not a valid value of its kind.</summary>
        public const int MFP_ERR_INVALID_ARG = -3;
        /// <summary>A number outside its documented range.</summary>
        public const int MFP_ERR_RANGE = -4;
        /// <summary>The allocator returned NULL.</summary>
        public const int MFP_ERR_NO_MEMORY = -5;
        /// <summary>The raycast callback reported an error.</summary>
        public const int MFP_ERR_CALLBACK = -6;
        /// <summary>A malformed state buffer.</summary>
        public const int MFP_ERR_BAD_STATE = -7;
        /// <summary>The output buffer cannot hold the result.</summary>
        public const int MFP_ERR_BUFFER_TOO_SMALL = -8;
        /// <summary>The character has no such limb.</summary>
        public const int MFP_ERR_NO_LIMB = -9;
        /// <summary>A two-phase step is open on this context (1.1).</summary>
        public const int MFP_ERR_IN_STEP = -10;

        /// <summary>mfp_abi_sizeof id of mfp_vec3.</summary>
        public const int MFP_TYPE_VEC3 = 1;
        /// <summary>mfp_abi_sizeof id of mfp_quat.</summary>
        public const int MFP_TYPE_QUAT = 2;
        /// <summary>mfp_abi_sizeof id of mfp_ray.</summary>
        public const int MFP_TYPE_RAY = 3;
        /// <summary>mfp_abi_sizeof id of mfp_hit.</summary>
        public const int MFP_TYPE_HIT = 4;
        /// <summary>mfp_abi_sizeof id of mfp_allocator.</summary>
        public const int MFP_TYPE_ALLOCATOR = 5;
        /// <summary>mfp_abi_sizeof id of mfp_context_def.</summary>
        public const int MFP_TYPE_CONTEXT_DEF = 6;
        /// <summary>mfp_abi_sizeof id of mfp_limb_def.</summary>
        public const int MFP_TYPE_LIMB_DEF = 7;
        /// <summary>mfp_abi_sizeof id of mfp_pelvis_def.</summary>
        public const int MFP_TYPE_PELVIS_DEF = 8;
        /// <summary>mfp_abi_sizeof id of mfp_character_def.</summary>
        public const int MFP_TYPE_CHARACTER_DEF = 9;
        /// <summary>mfp_abi_sizeof id of mfp_limb_pose.</summary>
        public const int MFP_TYPE_LIMB_POSE = 10;
        /// <summary>mfp_abi_sizeof id of mfp_frame_input.</summary>
        public const int MFP_TYPE_FRAME_INPUT = 11;
        /// <summary>mfp_abi_sizeof id of mfp_limb_output.</summary>
        public const int MFP_TYPE_LIMB_OUTPUT = 12;
        /// <summary>mfp_abi_sizeof id of mfp_frame_output.</summary>
        public const int MFP_TYPE_FRAME_OUTPUT = 13;
        /// <summary>mfp_abi_sizeof id of mfp_debug_ray.</summary>
        public const int MFP_TYPE_DEBUG_RAY = 14;
        /// <summary>mfp_abi_sizeof id of mfp_two_bone_input.</summary>
        public const int MFP_TYPE_TWO_BONE_INPUT = 15;
        /// <summary>mfp_abi_sizeof id of mfp_two_bone_output.</summary>
        public const int MFP_TYPE_TWO_BONE_OUTPUT = 16;

        /// <summary>Left foot limb id.</summary>
        public const int MFP_LIMB_LEFT_FOOT = 0;
        /// <summary>Right foot limb id.</summary>
        public const int MFP_LIMB_RIGHT_FOOT = 1;
        /// <summary>Left hand limb id.</summary>
        public const int MFP_LIMB_LEFT_HAND = 2;
        /// <summary>Right hand limb id.</summary>
        public const int MFP_LIMB_RIGHT_HAND = 3;
        /// <summary>How many limb ids there are (the size of the per-limb arrays).</summary>
        public const int MFP_LIMB_COUNT = 4;

        /// <summary>The foot ray: from above the ankle.</summary>
        public const int MFP_RAY_FOOT = 0;
        /// <summary>The toe ray: pitch.</summary>
        public const int MFP_RAY_TOE = 1;
        /// <summary>The side ray: roll.</summary>
        public const int MFP_RAY_SIDE = 2;

        /// <summary>The limb is active.</summary>
        public const int MFP_FLAG_ACTIVE = 1;
        /// <summary>Its foot ray hit this step.</summary>
        public const int MFP_FLAG_GROUNDED = 2;
        /// <summary>It is planted.</summary>
        public const int MFP_FLAG_PLANTED = 4;
        /// <summary>Its toe ray hit this step.</summary>
        public const int MFP_FLAG_TOE_HIT = 8;
        /// <summary>Its side ray hit this step.</summary>
        public const int MFP_FLAG_SIDE_HIT = 16;
        /// <summary>solve_leg: the solved ankle is within 1/1024 m of ik_position.</summary>
        public const int MFP_FLAG_REACHED = 32;

        /// <summary>Debug colour of foot rays (red).</summary>
        public const uint MFP_DEBUG_RGBA_FOOT = 0xFF0000FFu;
        /// <summary>Debug colour of side rays (green).</summary>
        public const uint MFP_DEBUG_RGBA_SIDE = 0x00FF00FFu;
        /// <summary>Debug colour of toe rays (blue).</summary>
        public const uint MFP_DEBUG_RGBA_TOE = 0x0000FFFFu;

        /// <summary>The largest saved state in bytes (a character with four limbs).</summary>
        public const int MFP_STATE_MAX_SIZE = 1244;

        // Each struct's 2.0 size: where its last 2.0 field ends, as mfp.h writes it (the field's offset
        // plus its size). Read-only fields, not consts: two hold pointers, whose size is the process's
        // (4 bytes in a 32-bit player such as WebGL's).
        /// <summary>2.0 size of mfp_context_def (ContextDef): the smallest StructSize a 2.x library
        /// accepts for it.</summary>
        public static readonly uint MFP_SIZE_2_0_CONTEXT_DEF = EndOf(typeof(ContextDef), "Allocator");
        /// <summary>2.0 size of mfp_limb_def (LimbDef).</summary>
        public static readonly uint MFP_SIZE_2_0_LIMB_DEF = EndOf(typeof(LimbDef), "TransitionCurve");
        /// <summary>2.0 size of mfp_pelvis_def (PelvisDef).</summary>
        public static readonly uint MFP_SIZE_2_0_PELVIS_DEF = EndOf(typeof(PelvisDef), "AlignLimit");
        /// <summary>2.0 size of mfp_character_def (CharacterDef).</summary>
        public static readonly uint MFP_SIZE_2_0_CHARACTER_DEF = EndOf(typeof(CharacterDef), "Limbs");
        /// <summary>2.0 size of mfp_frame_input (FrameInput): its limbs[4] ends with RightHand.</summary>
        public static readonly uint MFP_SIZE_2_0_FRAME_INPUT = EndOf(typeof(FrameInput), "RightHand");
        /// <summary>2.0 size of mfp_frame_output (FrameOutput).</summary>
        public static readonly uint MFP_SIZE_2_0_FRAME_OUTPUT = EndOf(typeof(FrameOutput), "BodyRotation");

        // Where a field of a sequential struct ends: its marshalled offset plus its type's size.
        private static uint EndOf(Type type, string field)
        {
            return (uint)((int)Marshal.OffsetOf(type, field) + Marshal.SizeOf(type.GetField(field).FieldType));
        }
    }
}
