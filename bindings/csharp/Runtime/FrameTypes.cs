using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>One limb's FK pose from the animation, world space: the raw <c>mfp_limb_pose</c>.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct LimbPose
    {
        /// <summary>The ankle joint.</summary>
        public FixedVector3 FootPosition;
        /// <summary>Within 10% of unit length; normalised inside.</summary>
        public FixedQuaternion FootRotation;
        /// <summary>The knee (or elbow).</summary>
        public FixedVector3 KneePosition;
        /// <summary>The hip (or shoulder).</summary>
        public FixedVector3 HipPosition;
    }

    /// <summary>One step's input: the raw <c>mfp_frame_input</c>. The C array limbs[4] is four named
    /// fields (so the struct stays blittable), also reachable by limb id through the indexer.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct FrameInput
    {
        /// <summary>sizeof(mfp_frame_input); filled in by the binding.</summary>
        public uint StructSize;
        /// <summary>Seconds, 0 &lt; dt &lt;= 1.</summary>
        public Fixed Dt;
        /// <summary>The character's root, world space.</summary>
        public FixedVector3 RootPosition;
        /// <summary>The root's rotation.</summary>
        public FixedQuaternion RootRotation;
        /// <summary>limbs[MFP_LIMB_LEFT_FOOT].</summary>
        public LimbPose LeftFoot;
        /// <summary>limbs[MFP_LIMB_RIGHT_FOOT].</summary>
        public LimbPose RightFoot;
        /// <summary>limbs[MFP_LIMB_LEFT_HAND].</summary>
        public LimbPose LeftHand;
        /// <summary>limbs[MFP_LIMB_RIGHT_HAND].</summary>
        public LimbPose RightHand;

        /// <summary>An input of dt seconds with every rotation the identity and every position 0.</summary>
        public static FrameInput Create(Fixed dt)
        {
            FrameInput f = default(FrameInput);
            f.StructSize = (uint)Marshal.SizeOf(typeof(FrameInput));
            f.Dt = dt;
            f.RootRotation = FixedQuaternion.Identity;
            f.LeftFoot.FootRotation = f.RightFoot.FootRotation = FixedQuaternion.Identity;
            f.LeftHand.FootRotation = f.RightHand.FootRotation = FixedQuaternion.Identity;
            return f;
        }

        /// <summary>The pose of a limb by id; ArgumentOutOfRangeException for an unknown id.</summary>
        public LimbPose this[Limb limb]
        {
            get
            {
                switch (limb)
                {
                    case Limb.LeftFoot: return LeftFoot;
                    case Limb.RightFoot: return RightFoot;
                    case Limb.LeftHand: return LeftHand;
                    case Limb.RightHand: return RightHand;
                    default: throw new ArgumentOutOfRangeException("limb");
                }
            }
            set
            {
                switch (limb)
                {
                    case Limb.LeftFoot: LeftFoot = value; break;
                    case Limb.RightFoot: RightFoot = value; break;
                    case Limb.LeftHand: LeftHand = value; break;
                    case Limb.RightHand: RightHand = value; break;
                    default: throw new ArgumentOutOfRangeException("limb");
                }
            }
        }
    }

    /// <summary>One limb's result of a step: the raw <c>mfp_limb_output</c>.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct LimbOutput
    {
        /// <summary>Final ankle, already blended FK to placed by IkWeight.</summary>
        public FixedVector3 IkPosition;
        /// <summary>Final foot rotation: ground delta * FK rotation, blended likewise.</summary>
        public FixedQuaternion IkRotation;
        /// <summary>Knee (or elbow) hint.</summary>
        public FixedVector3 HintPosition;
        /// <summary>0 = FK .. 1 = placed.</summary>
        public Fixed IkWeight;
        /// <summary>Effective planted contribution, 0..1.</summary>
        public Fixed PlantWeight;
        /// <summary>MFP_FLAG_*.</summary>
        public LimbFlags Flags;
        /// <summary>Last foot-ray contact (held while the ray misses).</summary>
        public FixedVector3 ContactPoint;
        /// <summary>Its unit normal, facing up the ray.</summary>
        public FixedVector3 ContactNormal;
        /// <summary>solve_leg: world delta, left-multiplied onto the FK thigh.</summary>
        public FixedQuaternion ThighRotation;
        /// <summary>solve_leg: world delta, left-multiplied onto the FK calf.</summary>
        public FixedQuaternion CalfRotation;
        /// <summary>solve_leg: the solved knee; without it the FK knee.</summary>
        public FixedVector3 KneeSolved;
    }

    /// <summary>One step's output: the raw <c>mfp_frame_output</c>, limbs[4] as four named fields.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct FrameOutput
    {
        /// <summary>sizeof(mfp_frame_output); filled in by the binding.</summary>
        public uint StructSize;
        /// <summary>Add to the hips.</summary>
        public FixedVector3 PelvisOffset;
        /// <summary>limbs[MFP_LIMB_LEFT_FOOT].</summary>
        public LimbOutput LeftFoot;
        /// <summary>limbs[MFP_LIMB_RIGHT_FOOT].</summary>
        public LimbOutput RightFoot;
        /// <summary>limbs[MFP_LIMB_LEFT_HAND].</summary>
        public LimbOutput LeftHand;
        /// <summary>limbs[MFP_LIMB_RIGHT_HAND].</summary>
        public LimbOutput RightHand;
        /// <summary>2.0. The body's turn toward the ground under its grounded limbs (PelvisDef.AlignBody): a
        /// world-space delta to left-multiply onto the pelvis/spine root, turning it about the input's
        /// RootPosition. The identity unless AlignBody. The leg solve's ThighRotation and CalfRotation
        /// already include it.</summary>
        public FixedQuaternion BodyRotation;

        /// <summary>An all-zero output with StructSize set.</summary>
        public static FrameOutput Create()
        {
            FrameOutput f = default(FrameOutput);
            f.StructSize = (uint)Marshal.SizeOf(typeof(FrameOutput));
            return f;
        }

        /// <summary>The output of a limb by id; ArgumentOutOfRangeException for an unknown id.</summary>
        public LimbOutput this[Limb limb]
        {
            get
            {
                switch (limb)
                {
                    case Limb.LeftFoot: return LeftFoot;
                    case Limb.RightFoot: return RightFoot;
                    case Limb.LeftHand: return LeftHand;
                    case Limb.RightHand: return RightHand;
                    default: throw new ArgumentOutOfRangeException("limb");
                }
            }
        }
    }
}
