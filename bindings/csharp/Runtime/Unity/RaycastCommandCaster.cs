#if UNITY_5_3_OR_NEWER
using System;
using Unity.Collections;
using Unity.Jobs;
using UnityEngine;

namespace Mfp.Unity
{
    /// <summary>
    /// Casts the rays of a two-phase step (<see cref="Context.StepBegin"/>) as one batch of
    /// RaycastCommands on Unity's job system, and turns the RaycastHits into GroundHits. Its two
    /// NativeArrays are allocated once (Allocator.Persistent) and reused every frame; Dispose them
    /// (MfpFootPlacer does in OnDestroy). Uses the RaycastCommand constructor with a layer mask,
    /// which Unity 2022.2 and later mark obsolete in favour of QueryParameters but still accept.
    /// </summary>
    public sealed class RaycastCommandCaster : IDisposable
    {
        private NativeArray<RaycastCommand> commands;
        private NativeArray<RaycastHit> results;

        /// <summary>Room for capacity rays a batch (Context.MaxRaysPerCharacter per character stepped).</summary>
        public RaycastCommandCaster(int capacity)
        {
            if (capacity <= 0) throw new ArgumentOutOfRangeException("capacity");
            commands = new NativeArray<RaycastCommand>(capacity, Allocator.Persistent);
            results = new NativeArray<RaycastHit>(capacity, Allocator.Persistent);
        }

        /// <summary>How many rays one batch can hold.</summary>
        public int Capacity { get { return commands.Length; } }

        /// <summary>
        /// Answers rays[0..count) into hits[0..count): one command per ray (its origin, direction,
        /// MaxDistance and layer mask, one hit each), scheduled and completed here, so the results
        /// are ready on return. A result whose collider is null is a miss.
        /// </summary>
        public void Cast(GroundRay[] rays, GroundHit[] hits, int count, int minCommandsPerJob = 8)
        {
            if (!commands.IsCreated) throw new ObjectDisposedException("RaycastCommandCaster");
            if (rays == null) throw new ArgumentNullException("rays");
            if (hits == null) throw new ArgumentNullException("hits");
            if (count < 0 || count > Capacity || count > rays.Length || count > hits.Length)
                throw new ArgumentOutOfRangeException("count", count, "negative, above Capacity, or longer than an array");
            for (int i = 0; i < count; ++i)
            {
                commands[i] = new RaycastCommand(UnityFixed.ToUnity(rays[i].Origin), UnityFixed.ToUnity(rays[i].Direction),
                                                 rays[i].MaxDistance.ToFloat(), unchecked((int)rays[i].LayerMask), 1);
            }
            // Views of the first count elements (no allocation), so stale commands are not cast.
            JobHandle job = RaycastCommand.ScheduleBatch(commands.GetSubArray(0, count), results.GetSubArray(0, count), minCommandsPerJob);
            job.Complete();
            for (int i = 0; i < count; ++i)
            {
                RaycastHit r = results[i];
                hits[i] = r.collider == null
                    ? GroundHit.Miss
                    : GroundHit.At(Fixed.FromFloat(r.distance), UnityFixed.ToFixed(r.point), UnityFixed.ToFixed(r.normal));
            }
        }

        /// <summary>Frees the native arrays. Safe to call twice.</summary>
        public void Dispose()
        {
            if (commands.IsCreated) commands.Dispose();
            if (results.IsCreated) results.Dispose();
        }
    }
}
#endif
