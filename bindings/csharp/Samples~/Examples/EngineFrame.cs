// An engine frame with mfp, in C#: the worked example of docs/INTEGRATION.md. The scene is the C
// example's: a floor, a 10 cm step under the left foot, a crate lid under the right one on a layer
// the feet ignore, and an idle pose authored on flat ground at the step's height. The engine casts
// mfp's rays with its own physics (an IRaycaster) and, unlike the other examples, bends the legs
// with its own IK, fed mfp's goals, as Unity's Animator IK would be (Runtime/Unity/MfpFootPlacer.cs);
// TwoBone.Solve stands in for that IK here. Each frame: sample the animation, hand mfp the pose,
// step, then apply the outputs (the pelvis first, then the IK goals).
using System;
using System.Globalization;
using Mfp;

public static class EngineFrame
{
    private const int GroundLayer = 0;
    private const int DebrisLayer = 3; // loose props: feet must not stand on them
    private static readonly Limb[] LimbOfLeg = { Limb.LeftFoot, Limb.RightFoot };

    // The engine's maths (Unity's Vector3 and Quaternion, say).
    private struct Vec
    {
        public readonly double X, Y, Z;
        public Vec(double x, double y, double z) { X = x; Y = y; Z = z; }
        public static Vec operator +(Vec a, Vec b) { return new Vec(a.X + b.X, a.Y + b.Y, a.Z + b.Z); }
        public static Vec operator -(Vec a, Vec b) { return new Vec(a.X - b.X, a.Y - b.Y, a.Z - b.Z); }
        public static Vec operator *(Vec a, double s) { return new Vec(a.X * s, a.Y * s, a.Z * s); }
        public static Vec Cross(Vec a, Vec b)
        {
            return new Vec(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
        }
    }

    private struct Rot // q * v * conj(q) rotates v, as mfp's quaternions
    {
        public readonly double X, Y, Z, W;
        public Rot(double x, double y, double z, double w) { X = x; Y = y; Z = z; W = w; }
        public static readonly Rot Identity = new Rot(0, 0, 0, 1);
        public static Rot operator *(Rot a, Rot b)
        {
            return new Rot(a.W * b.X + a.X * b.W + a.Y * b.Z - a.Z * b.Y,
                           a.W * b.Y - a.X * b.Z + a.Y * b.W + a.Z * b.X,
                           a.W * b.Z + a.X * b.Y - a.Y * b.X + a.Z * b.W,
                           a.W * b.W - a.X * b.X - a.Y * b.Y - a.Z * b.Z);
        }
        public Rot Inverse() { return new Rot(-X, -Y, -Z, W); }
        public Vec Rotate(Vec v)
        {
            Vec u = new Vec(X, Y, Z), t = Vec.Cross(u, v) * 2;
            return v + t * W + Vec.Cross(u, t);
        }
    }

    // Engine numbers to mfp's Q16.16 and back: exact, bit for bit, on every platform.
    private static FixedVector3 ToFixed(Vec v) { return FixedVector3.FromDoubles(v.X, v.Y, v.Z); }
    private static FixedQuaternion ToFixed(Rot q) { return FixedQuaternion.FromDoubles(q.X, q.Y, q.Z, q.W); }
    private static Vec ToVec(FixedVector3 v) { return new Vec(v.X.ToDouble(), v.Y.ToDouble(), v.Z.ToDouble()); }
    private static Rot ToRot(FixedQuaternion q)
    {
        return new Rot(q.X.ToDouble(), q.Y.ToDouble(), q.Z.ToDouble(), q.W.ToDouble());
    }

    // The engine's physics: horizontal surfaces (the tops of things), each on a layer, each with a
    // velocity (m/s: a moving platform's; zero for static things).
    private sealed class Physics : IRaycaster
    {
        private struct Surface
        {
            public double MinX, MaxX, MinZ, MaxZ, Y;
            public int Layer;
            public Vec Velocity;
        }

        private static readonly Surface[] World =
        {
            new Surface { MinX = 0, MaxX = 2, MinZ = -2, MaxZ = 2, Y = 0, Layer = GroundLayer },     // the floor
            new Surface { MinX = -2, MaxX = 0, MinZ = -2, MaxZ = 2, Y = 0.1, Layer = GroundLayer },  // the step
            new Surface { MinX = 0.05, MaxX = 0.3, MinZ = -0.3, MaxZ = 0.4, Y = 0.05, Layer = DebrisLayer }, // a crate
        };

        // What the engine's cast found: how far the centre travelled, the contact on the surface, the
        // normal from the contact toward the centre, the surface's velocity.
        private struct Contact
        {
            public double Distance;
            public Vec Point, Normal, Velocity;
        }

        // The engine's sphere cast (a ray cast when radius is 0): the nearest surface within maxDistance
        // on a layer in layerMask that a sphere of radius, swept from origin along direction, touches, on a
        // top's face or, centred past its rim, on the rim. Exact for this engine's casts, which go
        // straight down or up.
        private static bool Cast(Vec origin, Vec direction, double maxDistance, double radius, uint layerMask, out Contact c)
        {
            bool found = false;
            c = default(Contact);
            foreach (Surface s in World)
            {
                if ((layerMask & (1u << s.Layer)) == 0 || direction.Y == 0) continue;
                double through = (s.Y - origin.Y) / direction.Y; // where the centre crosses the top's plane
                Vec centre = origin + direction * through;
                Vec rim = new Vec(Math.Min(Math.Max(centre.X, s.MinX), s.MaxX), s.Y, Math.Min(Math.Max(centre.Z, s.MinZ), s.MaxZ));
                double gap2 = (centre.X - rim.X) * (centre.X - rim.X) + (centre.Z - rim.Z) * (centre.Z - rim.Z);
                if (gap2 > radius * radius) continue; // the sphere passes beside the top
                double t = through - Math.Sqrt(radius * radius - gap2) / Math.Abs(direction.Y);
                if (t < 0 || t > maxDistance || (found && t >= c.Distance)) continue;
                found = true;
                c.Distance = t;
                c.Point = rim;
                c.Normal = radius > 0 ? origin + direction * t - rim : new Vec(0, direction.Y < 0 ? 1 : -1, 0);
                c.Velocity = s.Velocity;
            }
            return found;
        }

        // excerpt: raycast
        // Each ray goes to the engine's query as a sphere cast of its Radius (the limb's FootRadius;
        // 0 is a plain ray cast).
        public bool Raycast(GroundRay[] rays, GroundHit[] hits, int count)
        {
            for (int i = 0; i < count; ++i)
            {
                Contact c;
                if (!Cast(ToVec(rays[i].Origin), ToVec(rays[i].Direction), rays[i].MaxDistance.ToDouble(), rays[i].Radius.ToDouble(),
                          rays[i].LayerMask, out c))
                    continue; // hits[i] arrives as a miss
                // distance: how far the sphere's centre went; the contact, on the surface; the normal,
                // facing the ray's origin; the hit body's velocity, which a planted foot rides along.
                hits[i] = GroundHit.At(Fixed.FromDouble(c.Distance), ToFixed(c.Point), ToFixed(c.Normal), ToFixed(c.Velocity));
            }
            return true; // false fails the step (MfpException MFP_ERR_CALLBACK), and nothing changes
        }
        // excerpt end
    }

    // The engine's skeleton: world-space joints, as sampled from the animation.
    private sealed class Leg
    {
        public Vec Hip, Knee, Ankle, Toe;
        public Rot FootRotation; // the foot bone's world rotation
    }

    private sealed class Skeleton
    {
        public Vec Root, Pelvis;
        public Rot RootRotation;
        public readonly Leg[] Legs = { new Leg(), new Leg() }; // left (-x), right (+x)
    }

    // The animation: hips 0.95 m above the root (on the step's top), ankles 0.1 m, knees bent a
    // little forward (+z), toes 15 cm ahead.
    private static Skeleton SampleAnimation()
    {
        Skeleton s = new Skeleton
        {
            Root = new Vec(0, 0.1, 0), Pelvis = new Vec(0, 1.05, 0), RootRotation = Rot.Identity,
        };
        for (int i = 0; i < 2; ++i)
        {
            double x = i == 0 ? -0.1 : 0.1;
            Leg leg = s.Legs[i];
            leg.Hip = new Vec(x, 1.05, 0);
            leg.Knee = new Vec(x, 0.62, 0.06);
            leg.Ankle = new Vec(x, 0.2, 0);
            leg.Toe = new Vec(x, 0.12, 0.15);
            leg.FootRotation = Rot.Identity;
        }
        return s;
    }

    private static void FillInput(Skeleton s, ref FrameInput input)
    {
        input.RootPosition = ToFixed(s.Root);
        input.RootRotation = ToFixed(s.RootRotation);
        for (int i = 0; i < 2; ++i)
        {
            LimbPose pose;
            pose.FootPosition = ToFixed(s.Legs[i].Ankle);
            pose.FootRotation = ToFixed(s.Legs[i].FootRotation);
            pose.KneePosition = ToFixed(s.Legs[i].Knee);
            pose.HipPosition = ToFixed(s.Legs[i].Hip);
            input[LimbOfLeg[i]] = pose;
        }
    }

    // excerpt: goals
    private static void ApplyOutputs(FrameOutput output, Skeleton s)
    {
        Vec offset = ToVec(output.PelvisOffset); // 1. the pelvis (Unity: animator.bodyPosition += offset)
        s.Pelvis += offset;
        foreach (Leg leg in s.Legs)
        {
            leg.Hip += offset;
            leg.Knee += offset;
            leg.Ankle += offset;
            leg.Toe += offset;
        }
        for (int i = 0; i < 2; ++i) // 2. the engine's IK, on the moved legs
        {
            LimbOutput o = output[LimbOfLeg[i]];
            Leg leg = s.Legs[i];
            // IkPosition and IkRotation are blended by IkWeight already: the IK takes them at full
            // weight. The hint at IkWeight, so that a leg in FK keeps its own plane.
            double w = o.IkWeight.ToDouble();
            EngineIk(leg, o.IkPosition, o.IkRotation, leg.Knee + (ToVec(o.HintPosition) - leg.Knee) * w);
        }
    }
    // excerpt end

    // The engine's two-bone IK, with TwoBone.Solve standing in for it: the thigh and calf turn by
    // world-space deltas, the foot takes the goal's world rotation.
    private static void EngineIk(Leg leg, FixedVector3 goal, FixedQuaternion goalRotation, Vec hint)
    {
        TwoBoneInput ik = new TwoBoneInput
        {
            Hip = ToFixed(leg.Hip), Knee = ToFixed(leg.Knee), Ankle = ToFixed(leg.Ankle),
            Target = goal, Hint = ToFixed(hint),
        };
        TwoBoneOutput solved = TwoBone.Solve(ik);
        Vec knee = leg.Hip + ToRot(solved.UpperRotation).Rotate(leg.Knee - leg.Hip);
        Vec ankle = knee + ToRot(solved.LowerRotation).Rotate(leg.Ankle - leg.Knee);
        Rot foot = ToRot(goalRotation);
        leg.Toe = ankle + (foot * leg.FootRotation.Inverse()).Rotate(leg.Toe - leg.Ankle);
        leg.Knee = knee;
        leg.Ankle = ankle;
        leg.FootRotation = foot;
    }

    public static int Main()
    {
        try
        {
            using (Context context = new Context(new Physics()))
            {
                LimbDef[] legs = new LimbDef[2];
                for (int i = 0; i < 2; ++i)
                {
                    legs[i] = LimbDef.Default(LimbOfLeg[i]); // forward +z, up +y; SolveLeg off: the engine's IK bends
                    legs[i].FootHeight = Fixed.FromDouble(0.1);
                    legs[i].FootLength = Fixed.FromDouble(0.15);
                    legs[i].ExtraRayDistance = Fixed.FromDouble(0.25);
                    legs[i].FootRadius = Fixed.FromDouble(0.02); // cast 2 cm spheres: no falling through gaps
                }
                PelvisDef pelvis = PelvisDef.Default();
                pelvis.AdjustVertically = 1;
                pelvis.MaxLegLength = Fixed.FromDouble(0.85);
                Character hero = context.CreateCharacter(legs, pelvis, 1u << GroundLayer);

                FrameInput input = FrameInput.Create(Fixed.FromRaw(Fixed.OneRaw / 60));
                FrameOutput output = FrameOutput.Create();
                Skeleton s = null;
                for (int frame = 0; frame < 60; ++frame)
                {
                    s = SampleAnimation();
                    FillInput(s, ref input);
                    hero.Step(ref input, ref output); // throws MfpException, and then nothing changed
                    ApplyOutputs(output, s);
                }

                Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                    "placed: pelvis_offset_y={0:F4} left_ankle_y={1:F4} right_ankle_y={2:F4}",
                    output.PelvisOffset.Y.ToDouble(), output[Limb.LeftFoot].IkPosition.Y.ToDouble(),
                    output[Limb.RightFoot].IkPosition.Y.ToDouble()));
                Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                    "skeleton: pelvis_y={0:F4} left_ankle_y={1:F4} right_ankle_y={2:F4} " +
                    "left_toe_y={3:F4} right_toe_y={4:F4}",
                    s.Pelvis.Y, s.Legs[0].Ankle.Y, s.Legs[1].Ankle.Y, s.Legs[0].Toe.Y, s.Legs[1].Toe.Y));
            }
            return 0;
        }
        catch (MfpException e)
        {
            Console.Error.WriteLine("engine_frame: " + e.Message);
            return 1;
        }
    }
}
