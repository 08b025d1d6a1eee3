using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>A ray mfp asks the engine to cast: the raw <c>mfp_ray</c>. Not named Ray, which
    /// would clash with UnityEngine.Ray in any script that imports both namespaces.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct GroundRay
    {
        /// <summary>World-space start.</summary>
        public FixedVector3 Origin;
        /// <summary>Unit length: minus the limb's up vector.</summary>
        public FixedVector3 Direction;
        /// <summary>Metres along Direction.</summary>
        public Fixed MaxDistance;
        /// <summary>Metres. 0: a thin ray; above 0: a sphere of this radius, centred on Origin, swept
        /// along Direction (the limb's FootRadius). The engine must honour it: a sphere cast, not a
        /// ray cast, or the foot falls through gaps narrower than the sphere.</summary>
        public Fixed Radius;
        /// <summary>The character's layer mask: ignore layers not in it.</summary>
        public uint LayerMask;
        /// <summary>Index in the StepMany batch (0 for Step).</summary>
        public int Character;
        /// <summary>The limb that casts it.</summary>
        public Limb Limb;
        /// <summary>What the ray is for.</summary>
        public RayKind Kind;
        /// <summary>1: cast from the planted position.</summary>
        public int FromPlant;
    }

    /// <summary>The engine's answer to one ray: the raw <c>mfp_hit</c> (GroundHit beside GroundRay).</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct GroundHit
    {
        /// <summary>0 miss, 1 hit.</summary>
        public int Hit;
        /// <summary>How far the ray (a sphere's centre) travelled, 0..MaxDistance.</summary>
        public Fixed Distance;
        /// <summary>The contact on the surface: within Radius + 1/256 m of Origin + Direction * Distance
        /// (for a thin ray, that point itself).</summary>
        public FixedVector3 Point;
        /// <summary>Surface normal at the contact, facing the ray origin; any length but zero.</summary>
        public FixedVector3 Normal;
        /// <summary>Metres per second of the surface at Point (a moving platform); zero, the default,
        /// for static ground. A planted foot moves with it.</summary>
        public FixedVector3 SurfaceVelocity;

        /// <summary>A miss (every field zero).</summary>
        public static readonly GroundHit Miss = default(GroundHit);

        /// <summary>A hit at distance with this point and normal, on static ground (SurfaceVelocity zero).</summary>
        public static GroundHit At(Fixed distance, FixedVector3 point, FixedVector3 normal)
        {
            return At(distance, point, normal, default(FixedVector3));
        }

        /// <summary>A hit at distance with this point and normal, on a surface moving at surfaceVelocity (m/s).</summary>
        public static GroundHit At(Fixed distance, FixedVector3 point, FixedVector3 normal, FixedVector3 surfaceVelocity)
        {
            GroundHit h;
            h.Hit = 1;
            h.Distance = distance;
            h.Point = point;
            h.Normal = normal;
            h.SurfaceVelocity = surfaceVelocity;
            return h;
        }
    }

    /// <summary>A ray of the last step kept for drawing: the raw <c>mfp_debug_ray</c>.</summary>
    [Serializable, StructLayout(LayoutKind.Sequential)]
    public struct DebugRay
    {
        /// <summary>The ray origin.</summary>
        public FixedVector3 From;
        /// <summary>Origin + direction * max distance.</summary>
        public FixedVector3 To;
        /// <summary>The hit, or To on a miss.</summary>
        public FixedVector3 HitPoint;
        /// <summary>0/1.</summary>
        public int Hit;
        /// <summary>The limb that cast it.</summary>
        public Limb Limb;
        /// <summary>What the ray was for.</summary>
        public RayKind Kind;
        /// <summary>0xRRGGBBAA, MFP_DEBUG_RGBA_* by kind.</summary>
        public uint Rgba;
    }
}
