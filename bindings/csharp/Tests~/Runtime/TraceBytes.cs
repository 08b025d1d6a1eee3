using System;
using System.Collections.Generic;

namespace Mfp.Tests
{
    /// <summary>Little-endian reads of a trace (tools/trace/trace_io.h); Failed once past the end.</summary>
    public sealed class TraceReader
    {
        private readonly byte[] data;
        private readonly int size;
        public int Position;
        public bool Failed;

        public TraceReader(byte[] data, int size) { this.data = data; this.size = size; }

        public int Size { get { return size; } }

        private ulong Get(int bytes)
        {
            if (Failed || size - Position < bytes)
            {
                Failed = true;
                return 0;
            }
            ulong v = 0;
            for (int i = 0; i < bytes; ++i) v |= (ulong)data[Position + i] << (8 * i);
            Position += bytes;
            return v;
        }

        public uint U8() { return (uint)Get(1); }
        public uint U16() { return (uint)Get(2); }
        public uint U32() { return (uint)Get(4); }
        public ulong U64() { return Get(8); }
        public int I32() { return (int)(uint)Get(4); }
        public Fixed Fx() { return Fixed.FromRaw(I32()); }
        public FixedVector3 Vec() { Fixed x = Fx(), y = Fx(); return new FixedVector3(x, y, Fx()); }
        public FixedQuaternion Quat() { Fixed x = Fx(), y = Fx(), z = Fx(); return new FixedQuaternion(x, y, z, Fx()); }

        /// <summary>The 33 fields of a limb definition after struct_size (trace format 2), over the defaults.</summary>
        public LimbDef LimbDef()
        {
            LimbDef d = Mfp.LimbDef.Default(Limb.LeftFoot);
            d.Limb = (Limb)I32();
            d.PlantFoot = I32();
            d.DisablePlantDistance = Fx();
            d.DisablePlantAngle = Fx();
            d.Forward = Vec();
            d.Up = Vec();
            d.IkHintOffset = Vec();
            d.FootOffsetDistance = Fx();
            d.FootLength = Fx();
            d.FootHalfWidth = Fx();
            d.FootHeight = Fx();
            d.FootRotationLimit = Fx();
            d.TransitionTime = Fx();
            d.ExtraRayDistance = Fx();
            d.AutoExtraRayDistance = I32();
            d.FootGroundThreshold = Fx();
            d.ExtraRayDistanceMin = Fx();
            d.ExtraRayDistanceMax = Fx();
            d.DebugRays = I32();
            d.SolveLeg = I32();
            d.LegSoften = Fx();
            d.FootRadius = Fx();
            d.HeightSmoothingTime = Fx();
            d.RotationSmoothingTime = Fx();
            d.SoleOnSlope = I32();
            d.DisablePlantSpeed = Fx();
            d.TransitionCurve = I32();
            return d;
        }

        /// <summary>The 10 fields of a pelvis definition after struct_size (1.x's five, then 2.0's MaxOffset
        /// .. AlignLimit), over the defaults.</summary>
        public PelvisDef PelvisDef()
        {
            PelvisDef d = Mfp.PelvisDef.Default();
            d.AdjustVertically = I32();
            d.Damp = I32();
            d.MaxLegLength = Fx();
            d.MinLegLength = Fx();
            d.AdjustSpeed = Fx();
            d.MaxOffset = Fx();
            d.DampTime = Fx();
            d.AlignBody = I32();
            d.AlignSpeed = Fx();
            d.AlignLimit = Fx();
            return d;
        }

        /// <summary>dt, root, then each present limb's pose; everything else zero.</summary>
        public FrameInput FrameInput(uint limbsPresent)
        {
            FrameInput f = default(FrameInput);
            f.Dt = Fx();
            f.RootPosition = Vec();
            f.RootRotation = Quat();
            for (int l = 0; l < Native.MFP_LIMB_COUNT; ++l)
            {
                if ((limbsPresent >> l & 1) == 0) continue;
                LimbPose p;
                p.FootPosition = Vec();
                p.FootRotation = Quat();
                p.KneePosition = Vec();
                p.HipPosition = Vec();
                f[(Limb)l] = p;
            }
            return f;
        }

        /// <summary>One hit record for ray r: 0 a miss, 1 a canonical hit (distance, normal; static
        /// ground), 2 every field raw; false for an unknown kind.</summary>
        public bool GroundHit(ref GroundRay r, out GroundHit h)
        {
            h = default(GroundHit);
            switch (U8())
            {
                case 0: return true;
                case 1:
                    h.Hit = 1;
                    h.Distance = Fx();
                    h.Point = CanonicalPoint(ref r, h.Distance);
                    h.Normal = Vec();
                    return true;
                case 2:
                    h.Hit = I32();
                    h.Distance = Fx();
                    h.Point = Vec();
                    h.Normal = Vec();
                    h.SurfaceVelocity = Vec();
                    return true;
                default: return false;
            }
        }

        /// <summary>origin + direction * distance per component, the product rounded half away from
        /// zero and the sum saturated (trace_canonical_point).</summary>
        public static FixedVector3 CanonicalPoint(ref GroundRay r, Fixed distance)
        {
            return new FixedVector3(Along(r.Origin.X, r.Direction.X, distance), Along(r.Origin.Y, r.Direction.Y, distance),
                                    Along(r.Origin.Z, r.Direction.Z, distance));
        }

        private static Fixed Along(Fixed o, Fixed d, Fixed distance)
        {
            long prod = (long)d.Raw * distance.Raw;
            long rounded = prod >= 0 ? (prod + 32768) / 65536 : -((-prod + 32768) / 65536);
            long s = o.Raw + rounded;
            return Fixed.FromRaw(s > int.MaxValue ? int.MaxValue : (s < int.MinValue ? int.MinValue : (int)s));
        }
    }

    /// <summary>Little-endian writes for the hashes the trace records.</summary>
    public sealed class TraceWriter
    {
        private readonly List<byte> bytes = new List<byte>();

        public void U32(uint v) { for (int i = 0; i < 4; ++i) bytes.Add((byte)(v >> (8 * i))); }
        public void I32(int v) { U32((uint)v); }
        public void Fx(Fixed v) { I32(v.Raw); }
        public void Vec(FixedVector3 v) { Fx(v.X); Fx(v.Y); Fx(v.Z); }
        public void Quat(FixedQuaternion q) { Fx(q.X); Fx(q.Y); Fx(q.Z); Fx(q.W); }
        public ulong Hash() { return Xxh64.Hash(bytes.ToArray()); }

        /// <summary>XXH64 of every field of the rays, in order (trace_rays_hash).</summary>
        public static ulong RaysHash(GroundRay[] rays, int count)
        {
            TraceWriter w = new TraceWriter();
            for (int i = 0; i < count; ++i)
            {
                w.Vec(rays[i].Origin);
                w.Vec(rays[i].Direction);
                w.Fx(rays[i].MaxDistance);
                w.Fx(rays[i].Radius);
                w.U32(rays[i].LayerMask);
                w.I32(rays[i].Character);
                w.I32((int)rays[i].Limb);
                w.I32((int)rays[i].Kind);
                w.I32(rays[i].FromPlant);
            }
            return w.Hash();
        }

        /// <summary>XXH64 of every field of a frame output after struct_size (trace_output_hash).</summary>
        public static ulong OutputHash(ref FrameOutput f)
        {
            TraceWriter w = new TraceWriter();
            w.Vec(f.PelvisOffset);
            for (int l = 0; l < Native.MFP_LIMB_COUNT; ++l)
            {
                LimbOutput x = f[(Limb)l];
                w.Vec(x.IkPosition);
                w.Quat(x.IkRotation);
                w.Vec(x.HintPosition);
                w.Fx(x.IkWeight);
                w.Fx(x.PlantWeight);
                w.I32((int)x.Flags);
                w.Vec(x.ContactPoint);
                w.Vec(x.ContactNormal);
                w.Quat(x.ThighRotation);
                w.Quat(x.CalfRotation);
                w.Vec(x.KneeSolved);
            }
            w.Quat(f.BodyRotation);
            return w.Hash();
        }
    }
}
