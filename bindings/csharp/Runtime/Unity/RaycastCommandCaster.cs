#if UNITY_5_3_OR_NEWER
using System;
using Unity.Collections;
using Unity.Jobs;
using UnityEngine;

namespace Mfp.Unity
{
    /// <summary>
    /// Casts the rays of a two-phase step (<see cref="Context.StepBegin"/>) on Unity's job system:
    /// thin rays (Radius 0) as one batch of RaycastCommands, rays with a Radius above 0 (a limb's
    /// FootRadius) as one batch of SpherecastCommands, and turns the RaycastHits into GroundHits: the
    /// contact point and normal Unity reports, and the velocity of the hit Rigidbody at the contact
    /// (zero on a collider without one). Its NativeArrays are allocated once (Allocator.Persistent)
    /// and reused every frame; Dispose them (MfpFootPlacer does in OnDestroy). Uses the command
    /// constructors with a layer mask, which Unity 2022.2 and later mark obsolete in favour of
    /// QueryParameters but still accept.
    /// </summary>
    public sealed class RaycastCommandCaster : IDisposable
    {
        private NativeArray<RaycastCommand> rayCommands;
        private NativeArray<RaycastHit> rayResults;
        private NativeArray<SpherecastCommand> sphereCommands;
        private NativeArray<RaycastHit> sphereResults;
        // slot[i]: ray i's index in the ray batch, or ~(its index in the sphere batch).
        private readonly int[] slot;

        /// <summary>Room for capacity rays a batch (Context.MaxRaysPerCharacter per character stepped).</summary>
        public RaycastCommandCaster(int capacity)
        {
            if (capacity <= 0) throw new ArgumentOutOfRangeException("capacity");
            rayCommands = new NativeArray<RaycastCommand>(capacity, Allocator.Persistent);
            rayResults = new NativeArray<RaycastHit>(capacity, Allocator.Persistent);
            sphereCommands = new NativeArray<SpherecastCommand>(capacity, Allocator.Persistent);
            sphereResults = new NativeArray<RaycastHit>(capacity, Allocator.Persistent);
            slot = new int[capacity];
        }

        /// <summary>How many rays one batch can hold.</summary>
        public int Capacity { get { return slot.Length; } }

        /// <summary>
        /// Answers rays[0..count) into hits[0..count): one command per ray (its origin, direction,
        /// MaxDistance, layer mask and, for a sphere, Radius; one hit each), scheduled and completed
        /// here, so the results are ready on return. A result whose collider is null is a miss, and so
        /// is a sphere's at distance 0: Unity's answer for a sphere that starts overlapping a collider,
        /// which mfp's reference ground does not count as a hit either.
        /// </summary>
        public void Cast(GroundRay[] rays, GroundHit[] hits, int count, int minCommandsPerJob = 8)
        {
            if (!rayCommands.IsCreated) throw new ObjectDisposedException("RaycastCommandCaster");
            if (rays == null) throw new ArgumentNullException("rays");
            if (hits == null) throw new ArgumentNullException("hits");
            if (count < 0 || count > Capacity || count > rays.Length || count > hits.Length)
                throw new ArgumentOutOfRangeException("count", count, "negative, above Capacity, or longer than an array");
            int rayCount = 0, sphereCount = 0;
            for (int i = 0; i < count; ++i)
            {
                Vector3 origin = UnityFixed.ToUnity(rays[i].Origin), direction = UnityFixed.ToUnity(rays[i].Direction);
                float distance = rays[i].MaxDistance.ToFloat();
                int mask = unchecked((int)rays[i].LayerMask);
                if (rays[i].Radius.Raw > 0)
                {
                    sphereCommands[sphereCount] = new SpherecastCommand(origin, rays[i].Radius.ToFloat(), direction, distance, mask);
                    slot[i] = ~sphereCount++;
                }
                else
                {
                    rayCommands[rayCount] = new RaycastCommand(origin, direction, distance, mask, 1);
                    slot[i] = rayCount++;
                }
            }
            // Views of the first elements (no allocation), so stale commands are not cast; the two
            // batches run side by side.
            JobHandle raysJob = default(JobHandle), spheresJob = default(JobHandle);
            if (rayCount > 0)
                raysJob = RaycastCommand.ScheduleBatch(rayCommands.GetSubArray(0, rayCount), rayResults.GetSubArray(0, rayCount), minCommandsPerJob);
            if (sphereCount > 0)
                spheresJob = SpherecastCommand.ScheduleBatch(sphereCommands.GetSubArray(0, sphereCount),
                                                             sphereResults.GetSubArray(0, sphereCount), minCommandsPerJob);
            raysJob.Complete();
            spheresJob.Complete();
            for (int i = 0; i < count; ++i)
                hits[i] = slot[i] >= 0 ? ToGroundHit(rayResults[slot[i]], false) : ToGroundHit(sphereResults[~slot[i]], true);
        }

        private static GroundHit ToGroundHit(RaycastHit r, bool sphere)
        {
            if (r.collider == null || (sphere && r.distance <= 0f)) return GroundHit.Miss;
            Rigidbody body = r.rigidbody;
            Vector3 velocity = body != null ? body.GetPointVelocity(r.point) : default(Vector3);
            return GroundHit.At(Fixed.FromFloat(r.distance), UnityFixed.ToFixed(r.point), UnityFixed.ToFixed(r.normal),
                                UnityFixed.ToFixed(velocity));
        }

        /// <summary>Frees the native arrays. Safe to call twice.</summary>
        public void Dispose()
        {
            if (rayCommands.IsCreated) rayCommands.Dispose();
            if (rayResults.IsCreated) rayResults.Dispose();
            if (sphereCommands.IsCreated) sphereCommands.Dispose();
            if (sphereResults.IsCreated) sphereResults.Dispose();
        }
    }
}
#endif
