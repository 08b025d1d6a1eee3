#if UNITY_5_3_OR_NEWER
using System;
using UnityEngine;

namespace Mfp.Unity
{
    /// <summary>
    /// Foot placement for a humanoid Animator. Each OnAnimatorIK it reads this frame's animated
    /// foot goals (Animator.GetIKPosition / GetIKRotation), steps mfp in two phases with the rays
    /// cast as one RaycastCommand batch (SpherecastCommands with a <see cref="footRadius"/>) against
    /// <see cref="groundLayers"/>, then drives the foot IK goals, knee hints and body position (and, with
    /// <see cref="alignBody"/>, turns the body about the root by mfp's body rotation). Enable "IK Pass"
    /// on the Animator layer. Inspector changes apply at the next OnAnimatorIK; a frame allocates
    /// nothing. A starting point, not a finished rig: the foot goal is taken as the ankle.
    /// </summary>
    [RequireComponent(typeof(Animator))]
    public sealed partial class MfpFootPlacer : MonoBehaviour
    {
        // The Inspector settings and how they become limb and pelvis definitions: MfpFootPlacerSettings.cs.

        private static readonly AvatarIKGoal[] Goals = { AvatarIKGoal.LeftFoot, AvatarIKGoal.RightFoot };
        private static readonly AvatarIKHint[] Hints = { AvatarIKHint.LeftKnee, AvatarIKHint.RightKnee };
        private static readonly HumanBodyBones[] Knees = { HumanBodyBones.LeftLowerLeg, HumanBodyBones.RightLowerLeg };
        private static readonly HumanBodyBones[] Hips = { HumanBodyBones.LeftUpperLeg, HumanBodyBones.RightUpperLeg };
        private static readonly Limb[] Limbs = { Limb.LeftFoot, Limb.RightFoot };

        private Animator animator;
        private Context context;
        private RaycastCommandCaster caster;
        private bool settingsChanged;
        // Everything a frame uses, allocated once.
        private readonly Character[] characters = new Character[1];
        private readonly FrameInput[] inputs = new FrameInput[1];
        private readonly FrameOutput[] outputs = new FrameOutput[1];
        private readonly GroundRay[] rays = new GroundRay[Context.MaxRaysPerCharacter];
        private readonly GroundHit[] hits = new GroundHit[Context.MaxRaysPerCharacter];
        private readonly DebugRay[] debugRays = new DebugRay[Context.MaxRaysPerCharacter];

        private void Awake()
        {
            animator = GetComponent<Animator>();
            context = new Context(); // no ray caster: two phases only, no callback into C# (IL2CPP)
            caster = new RaycastCommandCaster(Context.MaxRaysPerCharacter);
            LimbDef[] defs = new LimbDef[Limbs.Length];
            for (int i = 0; i < defs.Length; ++i) defs[i] = WithInspectorSettings(LimbDef.Default(Limbs[i]));
            characters[0] = context.CreateCharacter(defs, WithInspectorSettings(PelvisDef.Default()), unchecked((uint)groundLayers));
            inputs[0] = FrameInput.Create(Fixed.One);
            outputs[0] = FrameOutput.Create();
        }

        // Unity calls this after an Inspector edit (in play mode too): apply it before the next step.
        private void OnValidate() { settingsChanged = true; }

        private void OnDestroy()
        {
            if (context != null) context.Dispose(); // cancels an open step, destroys the character
            if (caster != null) caster.Dispose();
            context = null;
            caster = null;
            characters[0] = null;
        }

        private void OnAnimatorIK(int layerIndex)
        {
            Character character = characters[0];
            if (character == null) return;
            if (settingsChanged) ApplyInspectorSettings(character);
            ReadAnimatedPose(ref inputs[0]);
            using (OpenStep step = context.StepBegin(characters, inputs, 1, rays))
            {
                caster.Cast(rays, hits, step.RayCount);
                step.End(hits, outputs);
            }
            WriteGoals(ref outputs[0]);
            if (drawDebugRays) DrawDebugRays(character);
        }

        private void ReadAnimatedPose(ref FrameInput input)
        {
            input.Dt = Fixed.FromFloat(Mathf.Clamp(Time.deltaTime, 1e-4f, 1f));
            input.RootPosition = UnityFixed.ToFixed(transform.position);
            input.RootRotation = UnityFixed.ToFixed(transform.rotation);
            for (int i = 0; i < Limbs.Length; ++i)
            {
                LimbPose pose;
                // In OnAnimatorIK the bone Transforms still hold last frame's pose: this frame's
                // animated feet are the IK goals, which the Animator has set from the animation.
                pose.FootPosition = UnityFixed.ToFixed(animator.GetIKPosition(Goals[i]));
                pose.FootRotation = UnityFixed.ToFixed(animator.GetIKRotation(Goals[i]));
                // Knee and hip have no goal. Unity documents GetIKHintPosition only as the hint's
                // current position, not as the animated knee, and the hip has no IK query at all,
                // so both come from the bones, a frame old: mfp uses them for the knee hint's side
                // and the pelvis' leg length, never for where the foot meets the ground.
                pose.KneePosition = UnityFixed.ToFixed(animator.GetBoneTransform(Knees[i]).position);
                pose.HipPosition = UnityFixed.ToFixed(animator.GetBoneTransform(Hips[i]).position);
                input[Limbs[i]] = pose;
            }
        }

        private void WriteGoals(ref FrameOutput output)
        {
            for (int i = 0; i < Limbs.Length; ++i)
            {
                LimbOutput limb = output[Limbs[i]];
                float weight = limb.IkWeight.ToFloat();
                // IkPosition and IkRotation are already blended FK <-> placed by IkWeight: weighting
                // the goals by it again would fade the feet in by its square.
                float goalWeight = weight > 0f ? 1f : 0f;
                animator.SetIKPositionWeight(Goals[i], goalWeight);
                animator.SetIKRotationWeight(Goals[i], goalWeight);
                animator.SetIKPosition(Goals[i], UnityFixed.ToUnity(limb.IkPosition));
                animator.SetIKRotation(Goals[i], UnityFixed.ToUnity(limb.IkRotation));
                animator.SetIKHintPositionWeight(Hints[i], weight);
                animator.SetIKHintPosition(Hints[i], UnityFixed.ToUnity(limb.HintPosition));
            }
            // mfp solved the legs from the hips turned by BodyRotation about the root and then moved by
            // PelvisOffset: the body goes there too. BodyRotation is the identity unless alignBody.
            Vector3 body = animator.bodyPosition;
            if (alignBody)
            {
                Quaternion turn = UnityFixed.ToUnity(output.BodyRotation);
                body = TurnedAbout(transform.position, turn, body);
                animator.bodyRotation = turn * animator.bodyRotation;
            }
            animator.bodyPosition = body + UnityFixed.ToUnity(output.PelvisOffset);
        }

        /// <summary>point turned by turn about pivot.</summary>
        internal static Vector3 TurnedAbout(Vector3 pivot, Quaternion turn, Vector3 point)
        {
            return pivot + turn * (point - pivot);
        }

        // Re-tunes the running character (mfp_set_limb_def keeps its run-time state).
        private void ApplyInspectorSettings(Character character)
        {
            settingsChanged = false;
            for (int i = 0; i < Limbs.Length; ++i) character.SetLimbDef(WithInspectorSettings(character.GetLimbDef(Limbs[i])));
            character.SetPelvisDef(WithInspectorSettings(character.GetPelvisDef()));
            character.LayerMask = unchecked((uint)groundLayers);
        }

        private void DrawDebugRays(Character character)
        {
            int count = character.GetDebugRays(debugRays);
            for (int i = 0; i < count; ++i)
            {
                uint rgba = debugRays[i].Rgba;
                Color c = new Color((rgba >> 24) / 255f, (rgba >> 16 & 0xFF) / 255f, (rgba >> 8 & 0xFF) / 255f, 1f);
                Debug.DrawLine(UnityFixed.ToUnity(debugRays[i].From), UnityFixed.ToUnity(debugRays[i].HitPoint), c);
            }
        }
    }
}
#endif
