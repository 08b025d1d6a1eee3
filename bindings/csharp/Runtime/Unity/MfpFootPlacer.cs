#if UNITY_5_3_OR_NEWER
using System;
using UnityEngine;

namespace Mfp.Unity
{
    /// <summary>
    /// Example adapter: foot placement for a humanoid Animator. Each OnAnimatorIK it reads the FK
    /// foot, knee and hip bones, steps mfp (whose rays are cast with Physics.Raycast against
    /// <see cref="groundLayers"/>), then drives the Animator's foot IK goals, knee hints and body
    /// position. Enable "IK Pass" on the Animator layer. A starting point, not a finished rig: it
    /// treats the foot bone as the ankle and assumes the model's feet point along +z and up +y.
    /// </summary>
    [RequireComponent(typeof(Animator))]
    public sealed class MfpFootPlacer : MonoBehaviour, IRaycaster
    {
        /// <summary>Layers the feet stand on (a Unity layer mask, carried on every mfp ray).</summary>
        public int groundLayers = ~0;
        /// <summary>Ankle height above the ground contact, metres.</summary>
        public float footHeight = 0.1f;
        /// <summary>Lower (or raise) the hips so both feet reach the ground.</summary>
        public bool adjustPelvis = true;
        /// <summary>Draw the last step's rays in the Scene view.</summary>
        public bool drawDebugRays;

        private Animator animator;
        private Context context;
        private Character character;
        private FrameInput input;
        private FrameOutput output;

        private static readonly HumanBodyBones[] Feet = { HumanBodyBones.LeftFoot, HumanBodyBones.RightFoot };
        private static readonly HumanBodyBones[] Knees = { HumanBodyBones.LeftLowerLeg, HumanBodyBones.RightLowerLeg };
        private static readonly HumanBodyBones[] Hips = { HumanBodyBones.LeftUpperLeg, HumanBodyBones.RightUpperLeg };
        private static readonly AvatarIKGoal[] Goals = { AvatarIKGoal.LeftFoot, AvatarIKGoal.RightFoot };
        private static readonly AvatarIKHint[] Hints = { AvatarIKHint.LeftKnee, AvatarIKHint.RightKnee };
        private static readonly Limb[] Limbs = { Limb.LeftFoot, Limb.RightFoot };

        private void Awake()
        {
            animator = GetComponent<Animator>();
            context = new Context(this);
            LimbDef[] defs = new LimbDef[2];
            for (int i = 0; i < 2; ++i)
            {
                defs[i] = LimbDef.Default(Limbs[i]);
                defs[i].FootHeight = Fixed.FromFloat(footHeight);
                defs[i].DebugRays = drawDebugRays ? 1 : 0;
            }
            PelvisDef pelvis = PelvisDef.Default();
            pelvis.AdjustVertically = adjustPelvis ? 1 : 0;
            pelvis.Damp = 1;
            character = context.CreateCharacter(defs, pelvis, unchecked((uint)groundLayers));
            input = FrameInput.Create(Fixed.One);
            output = FrameOutput.Create();
        }

        private void OnDestroy()
        {
            if (context != null) context.Dispose(); // destroys the character too
            context = null;
            character = null;
        }

        private void OnAnimatorIK(int layerIndex)
        {
            if (character == null) return;
            input.Dt = Fixed.FromFloat(Mathf.Clamp(Time.deltaTime, 1e-4f, 1f));
            input.RootPosition = ToFixed(transform.position);
            input.RootRotation = ToFixed(transform.rotation);
            for (int i = 0; i < 2; ++i)
            {
                Transform foot = animator.GetBoneTransform(Feet[i]);
                LimbPose pose;
                pose.FootPosition = ToFixed(foot.position);
                pose.FootRotation = ToFixed(foot.rotation);
                pose.KneePosition = ToFixed(animator.GetBoneTransform(Knees[i]).position);
                pose.HipPosition = ToFixed(animator.GetBoneTransform(Hips[i]).position);
                input[Limbs[i]] = pose;
            }
            character.Step(ref input, ref output);

            for (int i = 0; i < 2; ++i)
            {
                LimbOutput limb = output[Limbs[i]];
                float weight = limb.IkWeight.ToFloat();
                // IkPosition and IkRotation are already blended FK <-> placed by IkWeight: weighting
                // the goals by it again would fade the feet in by its square.
                float goalWeight = weight > 0f ? 1f : 0f;
                animator.SetIKPositionWeight(Goals[i], goalWeight);
                animator.SetIKRotationWeight(Goals[i], goalWeight);
                animator.SetIKPosition(Goals[i], ToUnity(limb.IkPosition));
                animator.SetIKRotation(Goals[i], ToUnity(limb.IkRotation));
                animator.SetIKHintPositionWeight(Hints[i], weight);
                animator.SetIKHintPosition(Hints[i], ToUnity(limb.HintPosition));
            }
            animator.bodyPosition = animator.bodyPosition + ToUnity(output.PelvisOffset);
            if (drawDebugRays) DrawDebugRays();
        }

        /// <summary>mfp's ray callback: one Physics.Raycast per ray.</summary>
        public bool Raycast(GroundRay[] rays, GroundHit[] hits, int count)
        {
            for (int i = 0; i < count; ++i)
            {
                RaycastHit hit;
                Vector3 origin = ToUnity(rays[i].Origin), direction = ToUnity(rays[i].Direction);
                if (!Physics.Raycast(origin, direction, out hit, rays[i].MaxDistance.ToFloat(), unchecked((int)rays[i].LayerMask)))
                    continue; // hits[i] arrives as a miss
                hits[i] = GroundHit.At(Fixed.FromFloat(hit.distance), ToFixed(hit.point), ToFixed(hit.normal));
            }
            return true;
        }

        private void DrawDebugRays()
        {
            foreach (DebugRay r in character.GetDebugRays())
            {
                Color c = new Color((r.Rgba >> 24) / 255f, (r.Rgba >> 16 & 0xFF) / 255f, (r.Rgba >> 8 & 0xFF) / 255f, 1f);
                Debug.DrawLine(ToUnity(r.From), ToUnity(r.HitPoint), c);
            }
        }

        private static FixedVector3 ToFixed(Vector3 v) { return FixedVector3.FromFloats(v.x, v.y, v.z); }
        private static FixedQuaternion ToFixed(Quaternion q) { return FixedQuaternion.FromFloats(q.x, q.y, q.z, q.w); }
        private static Vector3 ToUnity(FixedVector3 v) { return new Vector3(v.X.ToFloat(), v.Y.ToFloat(), v.Z.ToFloat()); }
        private static Quaternion ToUnity(FixedQuaternion q) { return new Quaternion(q.X.ToFloat(), q.Y.ToFloat(), q.Z.ToFloat(), q.W.ToFloat()); }
    }
}
#endif
