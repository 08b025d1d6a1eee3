using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>
    /// The one native raycast callback every context uses: a static method that finds the
    /// context's <see cref="RaycastBridge"/> through the GCHandle passed as the user pointer.
    /// Exceptions never cross into native frames: the bridge keeps them for the step to rethrow.
    /// </summary>
    internal static class RaycastTrampoline
    {
        /// <summary>mfp_raycast_fn as a delegate type (cdecl, which matters on 32-bit Windows).</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        internal unsafe delegate int RaycastFn(GroundRay* rays, GroundHit* hits, int count, IntPtr user);

#if NET5_0_OR_GREATER
        // .NET 5+: a real unmanaged entry point, no delegate to keep alive. (Not compiled by the
        // Mono build here; kept minimal and checked by reading.)
        [System.Runtime.InteropServices.UnmanagedCallersOnly(CallConvs = new[] { typeof(System.Runtime.CompilerServices.CallConvCdecl) })]
        private static unsafe int RaycastUnmanaged(GroundRay* rays, GroundHit* hits, int count, IntPtr user)
        {
            return Dispatch(rays, hits, count, user);
        }

        /// <summary>The function pointer to pass as mfp_context_def.raycast.</summary>
        internal static readonly unsafe IntPtr FunctionPointer =
            (IntPtr)(delegate* unmanaged[Cdecl]<GroundRay*, GroundHit*, int, IntPtr, int>)&RaycastUnmanaged;
#else
        // Held in a static field for the life of the process, so the function pointer made from it
        // stays valid (a collected delegate would leave native code calling freed memory).
        private static readonly unsafe RaycastFn Callback = Raycast;

        /// <summary>The function pointer to pass as mfp_context_def.raycast.</summary>
        internal static readonly IntPtr FunctionPointer = Marshal.GetFunctionPointerForDelegate(Callback);

        [MonoPInvokeCallback(typeof(RaycastFn))]
        private static unsafe int Raycast(GroundRay* rays, GroundHit* hits, int count, IntPtr user)
        {
            return Dispatch(rays, hits, count, user);
        }
#endif

        private static unsafe int Dispatch(GroundRay* rays, GroundHit* hits, int count, IntPtr user)
        {
            try
            {
                RaycastBridge bridge = (RaycastBridge)GCHandle.FromIntPtr(user).Target;
                return bridge.Raycast(rays, hits, count);
            }
            catch
            {
                return 1; // a bad user pointer: fail the step rather than throw into native code
            }
        }
    }
}
