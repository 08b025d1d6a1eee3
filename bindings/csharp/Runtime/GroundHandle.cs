using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>Owns an mfp_ground. A ground shares nothing with contexts, so its finalizer may
    /// destroy it directly.</summary>
    public sealed class GroundHandle : SafeHandle
    {
        internal GroundHandle(IntPtr ground) : base(IntPtr.Zero, true)
        {
            SetHandle(ground);
            MfpDiagnostics.Grounds(1);
        }

        /// <summary>True when no ground is held.</summary>
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }

        /// <summary>Destroys the ground.</summary>
        protected override bool ReleaseHandle()
        {
            Native.mfp_ground_destroy(handle);
            MfpDiagnostics.Grounds(-1);
            return true;
        }
    }
}
