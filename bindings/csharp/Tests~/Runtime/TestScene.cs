using System;

namespace Mfp.Tests
{
    /// <summary>A biped standing at the origin, feet 0.2 m apart, for the tests that step.</summary>
    public static class TestScene
    {
        public static readonly Fixed Dt = Fixed.FromRaw(Native.MFP_FIXED_ONE / 30);

        public static Fixed F(double v) { return Fixed.FromDouble(v); }
        public static FixedVector3 V(double x, double y, double z) { return FixedVector3.FromDoubles(x, y, z); }

        public static LimbDef[] BipedLimbs(bool debugRays = false)
        {
            LimbDef left = LimbDef.Default(Limb.LeftFoot), right = LimbDef.Default(Limb.RightFoot);
            left.DebugRays = right.DebugRays = debugRays ? 1 : 0;
            return new[] { left, right };
        }

        /// <summary>The FK pose with both ankles at height ankleY, knees and hips above.</summary>
        public static FrameInput Standing(double ankleY)
        {
            FrameInput f = FrameInput.Create(Dt);
            for (int side = 0; side < 2; ++side)
            {
                double x = side == 0 ? -0.1 : 0.1;
                LimbPose p;
                p.FootPosition = V(x, ankleY, 0);
                p.FootRotation = FixedQuaternion.Identity;
                p.KneePosition = V(x, ankleY + 0.45, 0.05);
                p.HipPosition = V(x, ankleY + 0.9, 0);
                f[side == 0 ? Limb.LeftFoot : Limb.RightFoot] = p;
            }
            f.RootPosition = V(0, ankleY + 0.9, 0);
            return f;
        }

        /// <summary>A ground with one plane through (0, y, 0) with normal (0, 1, 0).</summary>
        public static Ground Flat(double y)
        {
            Ground g = new Ground();
            g.AddPlane(V(0, y, 0), V(0, 1, 0));
            return g;
        }

        /// <summary>Steps n frames of the same input; returns the last output.</summary>
        public static FrameOutput StepFrames(Character ch, FrameInput input, int n)
        {
            FrameOutput output = FrameOutput.Create();
            for (int i = 0; i < n; ++i) ch.Step(ref input, ref output);
            return output;
        }
    }

    /// <summary>A ray caster whose behaviour a test switches: a flat plane at y = 0, a failure, or
    /// an exception.</summary>
    public sealed class SwitchableRaycaster : IRaycaster
    {
        public bool Fail;
        public Exception Throw;
        public int Calls;

        public bool Raycast(GroundRay[] rays, GroundHit[] hits, int count)
        {
            Calls++;
            if (Throw != null) throw Throw;
            if (Fail) return false;
            for (int i = 0; i < count; ++i)
            {
                // The plane y = 0 along a downward ray: distance = origin.y (when in reach).
                Fixed d = rays[i].Origin.Y;
                if (rays[i].Direction.Y.Raw != -Native.MFP_FIXED_ONE || d < Fixed.Zero || d > rays[i].MaxDistance) continue;
                hits[i] = GroundHit.At(d, new FixedVector3(rays[i].Origin.X, Fixed.Zero, rays[i].Origin.Z), TestScene.V(0, 1, 0));
            }
            return true;
        }
    }
}
