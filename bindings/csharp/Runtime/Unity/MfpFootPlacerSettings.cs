#if UNITY_5_3_OR_NEWER
using UnityEngine;

namespace Mfp.Unity
{
    // MfpFootPlacer's Inspector settings, and the limb and pelvis definitions they make.
    public sealed partial class MfpFootPlacer
    {
        // The defaults below are mfp_limb_def_default's and mfp_pelvis_def_default's (FootPlacerTests
        // hold them to it); field initialisers cannot ask the native library, as Unity runs them while
        // deserialising.

        /// <summary>Layers the feet stand on: the layer mask of every RaycastCommand.</summary>
        [Tooltip("Layers the feet stand on: the layer mask of every ground ray.")]
        public int groundLayers = ~0;

        /// <summary>Ankle (foot IK goal) height above the ground contact, metres.</summary>
        [Tooltip("Height of the ankle (the foot IK goal) above the ground it stands on, in metres. mfp's default 0.1.")]
        public float footHeight = 0.1f;

        /// <summary>Where the toes point when the foot goal's rotation is the identity.</summary>
        [Tooltip("Where the toes point when the foot IK goal's rotation (Animator.GetIKRotation) is the identity. " +
                 "A Humanoid avatar's goal rotations are normalised so that this is its forward, +z (mfp's default).")]
        public Vector3 footForward = new Vector3(0, 0, 1);

        /// <summary>The legs' up, world space: the rays are cast along minus this.</summary>
        [Tooltip("The legs' up in world space: the ground rays are cast along minus this, from above the foot. " +
                 "+y, Unity's up (mfp's default).")]
        public Vector3 footUp = new Vector3(0, 1, 0);

        /// <summary>Lower (or raise) the hips so both feet reach the ground.</summary>
        [Tooltip("Lower or raise the hips (Animator.bodyPosition) so that both feet reach the ground.")]
        public bool adjustPelvis = true;

        /// <summary>Draw the last step's rays in the Scene view.</summary>
        [Tooltip("Draw each step's ground rays in the Scene view (Debug.DrawLine).")]
        public bool drawDebugRays;

        /// <summary>Sphere radius of the ground casts, metres (0: thin rays). 0..footHeight.</summary>
        [Tooltip("Radius of the sphere cast for each ground ray, in metres, 0 to Foot Height. 0 (mfp's default) casts thin rays; " +
                 "a few centimetres keep the feet from falling through grates and snagging on edges (SpherecastCommand).")]
        public float footRadius;

        /// <summary>Seconds over which the placed ankle height eases in (0: off).</summary>
        [Tooltip("Seconds over which the placed ankle's height eases toward the ground, so a step onto a stair lip does not pop. " +
                 "0 (mfp's default) places it at once.")]
        public float heightSmoothingTime;

        /// <summary>Seconds over which the placed foot rotation eases in (0: off).</summary>
        [Tooltip("Seconds over which the placed foot rotation eases toward the ground's slope. 0 (mfp's default) turns it at once.")]
        public float rotationSmoothingTime;

        /// <summary>Rest the tilted sole on a slope instead of sinking the heel.</summary>
        [Tooltip("Rest the tilted sole on sloped ground. Off (mfp's default) places the ankle Foot Height straight above the " +
                 "contact, which sinks the heel on a slope by Foot Height * (1 - cos slope).")]
        public bool soleOnSlope;

        /// <summary>A plant ends when the animated foot moves faster than this, m/s (0: off).</summary>
        [Tooltip("A planted foot lets go when the animated foot moves faster than this across the ground, in m/s. 0 (mfp's default): " +
                 "only distance and turning end a plant.")]
        public float disablePlantSpeed;

        /// <summary>Ease the IK fades with a smoothstep instead of linearly.</summary>
        [Tooltip("Ease the fades between animation and IK with a smoothstep. Off (mfp's default): linear fades.")]
        public bool smoothTransitions;

        /// <summary>Longest pelvis offset, metres (0: no cap).</summary>
        [Tooltip("The longest the hips are moved to keep the feet on the ground, in metres. 0 (mfp's default): no cap.")]
        public float maxPelvisOffset;

        /// <summary>Seconds over which the hips ease in near their target (0: no ease).</summary>
        [Tooltip("Seconds over which the hips ease into their target: each frame they cover at most the remaining " +
                 "distance times the frame time divided by this. mfp's default 0.15; 0: no easing.")]
        public float pelvisDampTime = 0.15f;

        /// <summary>Turn the body toward the ground under the grounded limbs (mfp's body rotation).</summary>
        [Tooltip("Turn the body (Animator.bodyRotation, about the character's root) toward the slope under the grounded " +
                 "limbs. It takes three grounded limbs with a hand among them: this component places the two feet only, " +
                 "so the body stays upright. Off (mfp's default).")]
        public bool alignBody;

        /// <summary>Degrees per second the body turns at most when aligning.</summary>
        [Tooltip("How fast the body turns toward the ground when Align Body is on, in degrees per second, 0 to 3600. " +
                 "mfp's default 90.")]
        public float alignSpeed = 90f;

        /// <summary>The largest angle the body turns from upright when aligning, degrees.</summary>
        [Tooltip("The most the body turns from upright when Align Body is on, in degrees, 0 to 90. mfp's default 30.")]
        public float alignLimit = 30f;

        private LimbDef WithInspectorSettings(LimbDef def)
        {
            def.FootHeight = Fixed.FromFloat(footHeight);
            def.Forward = UnityFixed.ToFixed(footForward);
            def.Up = UnityFixed.ToFixed(footUp);
            def.DebugRays = drawDebugRays ? 1 : 0;
            def.FootRadius = Fixed.FromFloat(footRadius);
            def.HeightSmoothingTime = Fixed.FromFloat(heightSmoothingTime);
            def.RotationSmoothingTime = Fixed.FromFloat(rotationSmoothingTime);
            def.SoleOnSlope = soleOnSlope ? 1 : 0;
            def.DisablePlantSpeed = Fixed.FromFloat(disablePlantSpeed);
            def.TransitionCurve = smoothTransitions ? 1 : 0;
            return def;
        }

        private PelvisDef WithInspectorSettings(PelvisDef def)
        {
            def.AdjustVertically = adjustPelvis ? 1 : 0;
            def.Damp = 1;
            def.MaxOffset = Fixed.FromFloat(maxPelvisOffset);
            def.DampTime = Fixed.FromFloat(pelvisDampTime);
            def.AlignBody = alignBody ? 1 : 0;
            def.AlignSpeed = Fixed.FromFloat(alignSpeed);
            def.AlignLimit = Fixed.FromFloat(alignLimit);
            return def;
        }
    }
}
#endif
