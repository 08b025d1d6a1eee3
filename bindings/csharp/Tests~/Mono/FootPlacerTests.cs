using System;
using System.Reflection;
using Unity.Collections;
using UnityEngine;
using Mfp.Unity;
using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>The Unity adapter MfpFootPlacer driven for a few frames over the stub Animator and a
    /// RaycastCommand batch answered by a plane (FootPlacerRig), its results held to geometry.</summary>
    [TestFixture]
    public static class FootPlacerTests
    {
        private const float Tolerance = 1f / 256; // mfp's hit point precision, above the float <-> fixed rounding

        private static void CheckNear(float expected, float actual, string what)
        {
            Assert.IsTrue(Math.Abs(expected - actual) <= Tolerance, what + ": expected " + expected + ", got " + actual);
        }

        // Both foot goals after IK: fully weighted, on the animated feet's x and z and turned as they
        // are (not as the stale bones), ankleY high.
        private static void CheckFeetAt(FootPlacerRig rig, float ankleY, string what)
        {
            for (int side = 0; side < 2; ++side)
            {
                Vector3 goal = rig.Animator.GetIKPosition(FootPlacerRig.Goals[side]);
                string foot = what + ", foot " + side;
                CheckNear(ankleY, goal.y, foot + ": ankle height");
                CheckNear(rig.AnimatedFeet[side].x, goal.x, foot + ": x of the animated goal");
                CheckNear(rig.AnimatedFeet[side].z, goal.z, foot + ": z of the animated goal");
                Assert.AreEqual(1f, rig.Animator.GetIKPositionWeight(FootPlacerRig.Goals[side]), foot + ": goal weight");
                // A flat ground turns the foot by nothing: the placed rotation is the animated one.
                Quaternion q = rig.Animator.GetIKRotation(FootPlacerRig.Goals[side]), animated = rig.AnimatedRotations[side];
                float dot = Math.Abs(q.x * animated.x + q.y * animated.y + q.z * animated.z + q.w * animated.w);
                CheckNear(1f, dot, foot + ": |q . animated rotation| (1: the same rotation)");
            }
        }

        [Test]
        public static void FeetStandFootHeightAboveThePlane()
        {
            const float h = 0.25f;
            int batches = StubScene.Batches;
            FootPlacerRig.Run(h, 0.05f, p => p.groundLayers = 1 << 3, rig =>
            {
                rig.Frames(30); // 1 s, past the 0.2 s fade to IK
                CheckFeetAt(rig, h + 0.1f, "plane at " + h);
                Assert.AreEqual(30, StubScene.Batches - batches, "one RaycastCommand batch a frame");
                Assert.AreEqual(0, FootPlacerRig.WrongMasks, "commands without the ground layers as their mask");
                Assert.AreEqual(0, FootPlacerRig.WrongDirections, "commands not straight down");
            });
        }

        [Test]
        public static void AMissLeavesTheAnimatedFoot()
        {
            // The plane 2 m below the feet: out of every ray's reach (0.5 above the foot + 0.22 + ...).
            FootPlacerRig.Run(-2f, 2f, null, rig =>
            {
                rig.Frames(10);
                for (int side = 0; side < 2; ++side)
                {
                    Assert.AreEqual(0f, rig.Animator.GetIKPositionWeight(FootPlacerRig.Goals[side]), "no IK without ground, foot " + side);
                    CheckNear(rig.AnimatedFeet[side].y, rig.Animator.GetIKPosition(FootPlacerRig.Goals[side]).y, "the animated ankle, foot " + side);
                }
            });
        }

        [Test]
        public static void InspectorChangesApplyAtRunTime()
        {
            const float h = -0.5f;
            FootPlacerRig.Run(h, 0.05f, null, rig =>
            {
                rig.Frames(30);
                CheckFeetAt(rig, h + 0.1f, "default foot height");
                rig.Placer.footHeight = 0.15f;
                rig.Send("OnValidate"); // what the Inspector does after an edit
                rig.Frames(30);
                CheckFeetAt(rig, h + 0.15f, "foot height 0.15 set in play mode");
                int lines = Debug.StubLinesDrawn;
                rig.Frames(1);
                Assert.AreEqual(lines, Debug.StubLinesDrawn, "no debug rays drawn while drawDebugRays is off");
                rig.Placer.groundLayers = FootPlacerRig.ExpectedMask = 1 << 5;
                rig.Placer.drawDebugRays = true;
                rig.Send("OnValidate");
                rig.Frames(1);
                Assert.AreEqual(0, FootPlacerRig.WrongMasks, "commands without the new ground layers as their mask");
                Assert.IsTrue(Debug.StubLinesDrawn > lines, "debug rays drawn once drawDebugRays is on");
            });
        }

        /// <summary>The Inspector's defaults are mfp_limb_def_default's, mfp_pelvis_def_default's and its
        /// layer mask's.</summary>
        [Test]
        public static void InspectorDefaultsAreTheLibraryDefaults()
        {
            MfpFootPlacer placer = new GameObject().AddComponent<MfpFootPlacer>();
            LimbDef d = LimbDef.Default(Limb.LeftFoot);
            Assert.AreEqual(d.FootHeight, Fixed.FromFloat(placer.footHeight), "footHeight");
            Assert.AreEqual(d.Forward, FixedVector3.FromFloats(placer.footForward.x, placer.footForward.y, placer.footForward.z), "footForward");
            Assert.AreEqual(d.Up, FixedVector3.FromFloats(placer.footUp.x, placer.footUp.y, placer.footUp.z), "footUp");
            Assert.AreEqual(-1, placer.groundLayers, "every layer");
            PelvisDef p = PelvisDef.Default();
            Assert.AreEqual(p.MaxOffset, Fixed.FromFloat(placer.maxPelvisOffset), "maxPelvisOffset");
            Assert.AreEqual(p.DampTime, Fixed.FromFloat(placer.pelvisDampTime), "pelvisDampTime");
            Assert.AreEqual(p.AlignBody != 0, placer.alignBody, "alignBody");
            Assert.AreEqual(p.AlignSpeed, Fixed.FromFloat(placer.alignSpeed), "alignSpeed");
            Assert.AreEqual(p.AlignLimit, Fixed.FromFloat(placer.alignLimit), "alignLimit");
        }

        private static PelvisDef CharacterPelvis(FootPlacerRig rig)
        {
            FieldInfo field = typeof(MfpFootPlacer).GetField("characters", BindingFlags.Instance | BindingFlags.NonPublic);
            return ((Character[])field.GetValue(rig.Placer))[0].GetPelvisDef();
        }

        /// <summary>The pelvis settings reach the character at Awake and after an Inspector edit.</summary>
        [Test]
        public static void PelvisSettingsReachTheCharacter()
        {
            FootPlacerRig.Run(0f, 0.05f, p => { p.maxPelvisOffset = 0.03f; p.pelvisDampTime = 0.3f; p.alignBody = true; p.alignSpeed = 45; p.alignLimit = 10; }, rig =>
            {
                PelvisDef d = CharacterPelvis(rig);
                Assert.AreEqual(TestScene.F(0.03), d.MaxOffset, "maxPelvisOffset");
                Assert.AreEqual(TestScene.F(0.3), d.DampTime, "pelvisDampTime");
                Assert.AreEqual(1, d.AlignBody, "alignBody");
                Assert.AreEqual(TestScene.F(45), d.AlignSpeed, "alignSpeed");
                Assert.AreEqual(TestScene.F(10), d.AlignLimit, "alignLimit");
                rig.Placer.alignBody = false;
                rig.Placer.alignLimit = 20;
                rig.Send("OnValidate");
                rig.Frames(1);
                d = CharacterPelvis(rig);
                Assert.AreEqual(0, d.AlignBody, "alignBody turned off in play mode");
                Assert.AreEqual(TestScene.F(20), d.AlignLimit, "alignLimit set in play mode");
            });
        }

        /// <summary>On two feet the body stays upright with alignBody on: mfp's body rotation needs a
        /// grounded hand, so the body rotation the animation set is kept.</summary>
        [Test]
        public static void TwoFeetKeepTheBodyUpright()
        {
            FootPlacerRig.Run(0f, 0.05f, p => p.alignBody = true, rig =>
            {
                Quaternion animated = FootPlacerRig.Yaw(30);
                rig.Animator.bodyRotation = animated;
                rig.Frames(30);
                Quaternion q = rig.Animator.bodyRotation;
                Assert.AreEqual(new[] { animated.x, animated.y, animated.z, animated.w }, new[] { q.x, q.y, q.z, q.w }, "bodyRotation");
            });
        }

        /// <summary>How the body is turned about the root: a quarter turn about +x takes a point 1 m ahead
        /// of the pivot to 1 m below it, a half turn about +y one to the right to the left.</summary>
        [Test]
        public static void TheBodyTurnsAboutTheRoot()
        {
            float h = (float)Math.Sqrt(0.5);
            Vector3 pivot = new Vector3(0, 1, 0);
            Vector3 a = MfpFootPlacer.TurnedAbout(pivot, new Quaternion(h, 0, 0, h), new Vector3(0, 1, 1));
            Vector3 b = MfpFootPlacer.TurnedAbout(pivot, new Quaternion(0, 1, 0, 0), new Vector3(1, 1, 0));
            float[] expected = { 0, 0, 0, -1, 1, 0 }, got = { a.x, a.y, a.z, b.x, b.y, b.z };
            for (int i = 0; i < expected.Length; ++i) CheckNear(expected[i], got[i], "component " + i);
        }

        /// <summary>Once running, a frame allocates no managed memory, debug rays drawn included,
        /// and OnDestroy frees the NativeArrays.</summary>
        [Test]
        public static void AFrameAllocatesNothing()
        {
            int liveArrays = StubNativeMemory.Live;
            FootPlacerRig.Run(0f, 0.05f, p => p.drawDebugRays = true, rig =>
            {
                Assert.AreEqual(liveArrays + 4, StubNativeMemory.Live, "the caster's four persistent NativeArrays (rays and spheres, commands and results)");
                rig.Frames(3); // the binding's reused step arrays grow in the first steps
                int lines = Debug.StubLinesDrawn;
                long bytes = GC.GetAllocatedBytesForCurrentThread();
                rig.Frames(50);
                long allocated = GC.GetAllocatedBytesForCurrentThread() - bytes;
                Assert.AreEqual(0L, allocated, "managed bytes allocated by 50 frames");
                Assert.IsTrue(Debug.StubLinesDrawn - lines >= 50 * 6, "debug rays drawn (three a foot a frame at least)");
            });
            Assert.AreEqual(liveArrays, StubNativeMemory.Live, "NativeArrays disposed in OnDestroy");
        }
    }
}
