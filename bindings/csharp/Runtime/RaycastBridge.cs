using System;
using System.Runtime.ExceptionServices;

namespace Mfp
{
    /// <summary>
    /// What the native raycast callback reaches through its GCHandle: the context's ray caster, the
    /// reused arrays of the safe path, and the exception a ray caster threw, kept until the step
    /// that made the call returns and rethrows it. It holds no reference to the Context, so an
    /// unreferenced Context can still be collected.
    /// </summary>
    internal sealed class RaycastBridge
    {
        private readonly IRaycaster raycaster;
        private readonly IUnsafeRaycaster unsafeRaycaster; // the same object when it offers both
        private GroundRay[] rays = new GroundRay[0];
        private GroundHit[] hits = new GroundHit[0];
        private ExceptionDispatchInfo pending;

        internal RaycastBridge(IRaycaster raycaster)
        {
            this.raycaster = raycaster;
            unsafeRaycaster = raycaster as IUnsafeRaycaster;
        }

        /// <summary>Runs the ray caster; 0 on success, 1 on failure or exception. Never throws.</summary>
        internal unsafe int Raycast(GroundRay* nativeRays, GroundHit* nativeHits, int count)
        {
            try
            {
                if (unsafeRaycaster != null) return unsafeRaycaster.Raycast(nativeRays, nativeHits, count) ? 0 : 1;
                if (rays.Length < count)
                {
                    rays = new GroundRay[count];
                    hits = new GroundHit[count];
                }
                for (int i = 0; i < count; ++i)
                {
                    rays[i] = nativeRays[i];
                    hits[i] = default(GroundHit);
                }
                if (!raycaster.Raycast(rays, hits, count)) return 1;
                for (int i = 0; i < count; ++i) nativeHits[i] = hits[i];
                return 0;
            }
            catch (Exception e)
            {
                pending = ExceptionDispatchInfo.Capture(e);
                return 1;
            }
        }

        /// <summary>Rethrows (with its original stack) the exception the last callback caught, if any.</summary>
        internal void RethrowPending()
        {
            ExceptionDispatchInfo e = pending;
            if (e == null) return;
            pending = null;
            e.Throw();
        }
    }
}
