// Not tests itself: the rig FootPlacerTests.cs drives MfpFootPlacer with.
using System;
using System.Reflection;
using UnityEngine;
using Mfp.Unity;

namespace Mfp.Tests
{
    /// <summary>
    /// A humanoid for the MfpFootPlacer tests, driven as Unity drives it: Awake, then per frame the
    /// animated foot goals set on the stub Animator and OnAnimatorIK. The bones hold a different,
    /// stale pose, so reading them instead of the goals shows. The ground is the plane y = GroundY,
    /// answering the RaycastCommand batches (UnityStubs.cs).
    /// </summary>
    public sealed class FootPlacerRig
    {
        public static readonly AvatarIKGoal[] Goals = { AvatarIKGoal.LeftFoot, AvatarIKGoal.RightFoot };
        private static readonly Collider Floor = new Collider();
        private static readonly StubScene.Caster CastOnPlane = HitPlane;

        /// <summary>The plane's height; commands with another layer mask than ExpectedMask are counted.</summary>
        public static float GroundY;
        public static int ExpectedMask, WrongMasks, WrongDirections;

        public readonly GameObject Body = new GameObject();
        public readonly Animator Animator;
        public readonly MfpFootPlacer Placer;
        /// <summary>This frame's animated ankles and foot rotations (the goals before IK): the feet
        /// turned out 20 degrees about +y.</summary>
        public readonly Vector3[] AnimatedFeet = new Vector3[2];
        public readonly Quaternion[] AnimatedRotations = { Yaw(-20), Yaw(20) };
        private readonly Action<int> onAnimatorIK;

        /// <summary>Feet ankleAboveGround above a plane at groundY; configure runs before Awake.</summary>
        public FootPlacerRig(float groundY, float ankleAboveGround, Action<MfpFootPlacer> configure = null)
        {
            GroundY = groundY;
            WrongMasks = WrongDirections = 0;
            StubScene.Cast = CastOnPlane;
            Time.StubDeltaTime = 1f / 30;
            Animator = Body.AddComponent<Animator>();
            Placer = Body.AddComponent<MfpFootPlacer>();
            float ankle = groundY + ankleAboveGround;
            Body.transform.position = new Vector3(0, ankle + 0.9f, 0);
            Body.transform.rotation = Quaternion.identity;
            for (int side = 0; side < 2; ++side)
            {
                float x = side == 0 ? -0.1f : 0.1f;
                AnimatedFeet[side] = new Vector3(x, ankle, 0);
                Bone(side == 0 ? HumanBodyBones.LeftLowerLeg : HumanBodyBones.RightLowerLeg, new Vector3(x, ankle + 0.45f, 0.05f));
                Bone(side == 0 ? HumanBodyBones.LeftUpperLeg : HumanBodyBones.RightUpperLeg, new Vector3(x, ankle + 0.9f, 0));
                // Last frame's feet: elsewhere, so that a placer reading them would not match.
                Bone(side == 0 ? HumanBodyBones.LeftFoot : HumanBodyBones.RightFoot, new Vector3(x + 0.3f, ankle + 0.4f, 0.25f));
            }
            if (configure != null) configure(Placer);
            ExpectedMask = Placer.groundLayers;
            Send("Awake");
            onAnimatorIK = (Action<int>)Delegate.CreateDelegate(typeof(Action<int>), Placer, Message("OnAnimatorIK"));
        }

        /// <summary>A rig (see the constructor) given to test, destroyed (OnDestroy) whatever happens,
        /// so that a failure leaves no context alive for the tests after it.</summary>
        public static void Run(float groundY, float ankleAboveGround, Action<MfpFootPlacer> configure, Action<FootPlacerRig> test)
        {
            FootPlacerRig rig = new FootPlacerRig(groundY, ankleAboveGround, configure);
            try
            {
                test(rig);
            }
            finally
            {
                rig.Send("OnDestroy");
            }
        }

        /// <summary>n frames: the animation sets the goals, then OnAnimatorIK.</summary>
        public void Frames(int n)
        {
            for (int frame = 0; frame < n; ++frame)
            {
                for (int side = 0; side < 2; ++side)
                {
                    Animator.SetIKPosition(Goals[side], AnimatedFeet[side]);
                    Animator.SetIKRotation(Goals[side], AnimatedRotations[side]);
                    Animator.SetIKPositionWeight(Goals[side], 0);
                }
                onAnimatorIK(0);
            }
        }

        /// <summary>Calls a Unity message method of the placer (Awake, OnValidate, OnDestroy).</summary>
        public void Send(string message) { Message(message).Invoke(Placer, null); }

        private static MethodInfo Message(string name)
        {
            return typeof(MfpFootPlacer).GetMethod(name, BindingFlags.Instance | BindingFlags.NonPublic);
        }

        /// <summary>A rotation of degrees about +y.</summary>
        public static Quaternion Yaw(double degrees)
        {
            double half = degrees * Math.PI / 360;
            return new Quaternion(0, (float)Math.Sin(half), 0, (float)Math.Cos(half));
        }

        private void Bone(HumanBodyBones bone, Vector3 position)
        {
            Transform t = new GameObject().transform;
            t.position = position;
            t.rotation = Yaw(90); // last frame's, and not the animated goals
            Animator.StubSetBone(bone, t);
        }

        // The plane y = GroundY along a ray straight down: distance = from.y - GroundY, in reach.
        private static bool HitPlane(RaycastCommand command, out RaycastHit hit)
        {
            hit = default(RaycastHit);
            if (command.layerMask != ExpectedMask) WrongMasks++;
            Vector3 d = command.direction;
            if (d.x != 0 || d.y != -1 || d.z != 0) { WrongDirections++; return false; }
            float distance = command.from.y - GroundY;
            if (distance < 0 || distance > command.distance) return false;
            hit = RaycastHit.StubHit(Floor, distance, new Vector3(command.from.x, GroundY, command.from.z), new Vector3(0, 1, 0));
            return true;
        }
    }
}
