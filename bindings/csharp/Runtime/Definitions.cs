using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>How one limb is placed: the raw <c>mfp_limb_def</c>. Start from
    /// <see cref="Default"/>; the binding sets StructSize itself.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct LimbDef
    {
        /// <summary>sizeof(mfp_limb_def); filled in by the binding.</summary>
        public uint StructSize;
        /// <summary>Which limb this defines.</summary>
        public Limb Limb;
        /// <summary>0/1, default 1: plant at touch-down.</summary>
        public int PlantFoot;
        /// <summary>Metres, default 0.30: release distance in the plane normal to up.</summary>
        public Fixed DisablePlantDistance;
        /// <summary>Degrees, default 60: release yaw, 0..180.</summary>
        public Fixed DisablePlantAngle;
        /// <summary>Reference-pose foot forward, default (0,0,1); non-zero.</summary>
        public FixedVector3 Forward;
        /// <summary>The limb's up, default (0,1,0); any non-zero direction.</summary>
        public FixedVector3 Up;
        /// <summary>Default 0, in the root's frame, added to the knee hint.</summary>
        public FixedVector3 IkHintOffset;
        /// <summary>Default 0.5: rays start this far above the FK foot along up.</summary>
        public Fixed FootOffsetDistance;
        /// <summary>Default 0.22: ankle to toe ray; > 0.</summary>
        public Fixed FootLength;
        /// <summary>Default 0.05: ankle to side ray; > 0.</summary>
        public Fixed FootHalfWidth;
        /// <summary>Default 0.1: ankle above the contact.</summary>
        public Fixed FootHeight;
        /// <summary>Degrees, default 45: max pitch and roll, 0..89.</summary>
        public Fixed FootRotationLimit;
        /// <summary>Seconds, default 0.2: IK to FK fade.</summary>
        public Fixed TransitionTime;
        /// <summary>Default 0: added to every ray's length.</summary>
        public Fixed ExtraRayDistance;
        /// <summary>0/1, default 0: choose ExtraRayDistanceMin/Max per step.</summary>
        public int AutoExtraRayDistance;
        /// <summary>Default 0.1: foot within this of the root along up gives the max.</summary>
        public Fixed FootGroundThreshold;
        /// <summary>Default 0.</summary>
        public Fixed ExtraRayDistanceMin;
        /// <summary>Default 2; >= ExtraRayDistanceMin.</summary>
        public Fixed ExtraRayDistanceMax;
        /// <summary>0/1, default 0: keep this limb's rays for Character.GetDebugRays.</summary>
        public int DebugRays;
        /// <summary>0/1, default 0: solve the leg in the step.</summary>
        public int SolveLeg;
        /// <summary>0..1, default 0 (off): the leg solve's soften.</summary>
        public Fixed LegSoften;
        /// <summary>Metres, 0..FootHeight, default 0 (thin rays). Above 0, each of the limb's rays is a
        /// sphere of this radius (GroundRay.Radius), so a foot does not fall through a grate or snag on
        /// an edge; the ankle rests FootHeight above where the sphere stopped.</summary>
        public Fixed FootRadius;
        /// <summary>Seconds, 0..MFP_MAX_LENGTH, default 0 (off). The placed ankle's height closes on this
        /// step's placement by min(1, dt / T) of the way each step, so a step onto a stair lip eases in.</summary>
        public Fixed HeightSmoothingTime;
        /// <summary>Seconds, 0..MFP_MAX_LENGTH, default 0 (off). The same for the placed rotation (a
        /// normalised lerp by min(1, dt / T)).</summary>
        public Fixed RotationSmoothingTime;
        /// <summary>0/1, default 0 (Mec: contact + up * FootHeight, which sinks the heel on a slope by
        /// FootHeight * (1 - cos slope)). 1: the tilted sole rests on the ground, within 1 mm on a plane
        /// at any slope within FootRotationLimit.</summary>
        public int SoleOnSlope;
        /// <summary>Metres per second, 0..MFP_MAX_LENGTH, default 0 (off). A plant also ends when the FK
        /// ankle moves faster than this in the plane normal to up.</summary>
        public Fixed DisablePlantSpeed;
        /// <summary>Default 0: linear IK/FK fades (Mec); 1: a smoothstep of the same weight, 3w^2 - 2w^3.</summary>
        public int TransitionCurve;

        /// <summary>Every field at its documented default (mfp_limb_def_default).</summary>
        public static LimbDef Default(Limb limb)
        {
            Native.EnsureAbi();
            LimbDef d;
            Native.mfp_limb_def_default(out d, (int)limb);
            return d;
        }
    }

    /// <summary>The pelvis adjustment and the body alignment: the raw <c>mfp_pelvis_def</c>. Start from
    /// <see cref="Default"/>; the 2.0 fields' defaults (MaxOffset .. AlignLimit) keep 1.x's pelvis.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct PelvisDef
    {
        /// <summary>sizeof(mfp_pelvis_def); filled in by the binding.</summary>
        public uint StructSize;
        /// <summary>0/1, default 0.</summary>
        public int AdjustVertically;
        /// <summary>0/1, default 0: ease in near the target.</summary>
        public int Damp;
        /// <summary>Default 1.0: hip to ankle at full stretch.</summary>
        public Fixed MaxLegLength;
        /// <summary>Default 0.2; 0 &lt;= min &lt;= max.</summary>
        public Fixed MinLegLength;
        /// <summary>m/s, default 1.0.</summary>
        public Fixed AdjustSpeed;
        /// <summary>Metres, 0..MFP_MAX_LENGTH, default 0 (no cap). Above 0, the pelvis target and the applied
        /// offset are both shortened to at most this length.</summary>
        public Fixed MaxOffset;
        /// <summary>Seconds, 0..MFP_MAX_LENGTH, default 0.15 (1.x's fixed ease time): with Damp, each step covers
        /// at most the remaining distance * dt / DampTime; 0: no ease.</summary>
        public Fixed DampTime;
        /// <summary>0/1, default 0: compute FrameOutput.BodyRotation, the shortest turn of the grounded limbs'
        /// mean up onto the normal of the ground under them (the identity unless at least three limbs are
        /// grounded, among them a hand, a foot, a left and a right limb: a biped stays upright). 0: the
        /// identity at once.</summary>
        public int AlignBody;
        /// <summary>Degrees per second, 0..3600, default 90: BodyRotation turns toward its target by at most
        /// AlignSpeed * dt a step, and snaps to it when closer.</summary>
        public Fixed AlignSpeed;
        /// <summary>Degrees, 0..90, default 30: BodyRotation's largest angle from the identity.</summary>
        public Fixed AlignLimit;

        /// <summary>Every field at its documented default (mfp_pelvis_def_default).</summary>
        public static PelvisDef Default()
        {
            Native.EnsureAbi();
            PelvisDef d;
            Native.mfp_pelvis_def_default(out d);
            return d;
        }
    }

    /// <summary>The raw <c>mfp_allocator</c>: C function pointers (cdecl) and their user pointer.
    /// They must stay callable for as long as any context or ground created with them lives.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeAllocator
    {
        /// <summary>void *(*)(size_t size, size_t align, void *user); NULL on failure.</summary>
        public IntPtr Alloc;
        /// <summary>void (*)(void *ptr, size_t size, void *user); size as allocated.</summary>
        public IntPtr Free;
        /// <summary>Passed to both.</summary>
        public IntPtr User;
    }

    /// <summary>The raw <c>mfp_context_def</c> (the idiomatic <see cref="Context"/> fills it).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct ContextDef
    {
        /// <summary>sizeof(mfp_context_def).</summary>
        public uint StructSize;
        /// <summary>mfp_raycast_fn, required.</summary>
        public IntPtr Raycast;
        /// <summary>The callback's last argument.</summary>
        public IntPtr RaycastUser;
        /// <summary>const mfp_allocator *; NULL for malloc/free.</summary>
        public IntPtr Allocator;
    }

    /// <summary>The raw <c>mfp_character_def</c> (the idiomatic <see cref="Context.CreateCharacter(LimbDef[], PelvisDef, uint)"/>
    /// fills it).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct CharacterDef
    {
        /// <summary>sizeof(mfp_character_def).</summary>
        public uint StructSize;
        /// <summary>Default 0xFFFFFFFF: carried on every ray.</summary>
        public uint LayerMask;
        /// <summary>const mfp_pelvis_def *; NULL for defaults.</summary>
        public IntPtr Pelvis;
        /// <summary>1..4, ids unique.</summary>
        public int LimbCount;
        /// <summary>const mfp_limb_def *: LimbCount definitions.</summary>
        public IntPtr Limbs;
    }
}
