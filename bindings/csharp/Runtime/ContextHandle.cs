using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>
    /// Owns an mfp_context and the GCHandle its raycast callback gets as user pointer (none for a
    /// context without a ray caster). Each live
    /// <see cref="CharacterHandle"/> holds a reference on it (DangerousAddRef), so the native context
    /// is destroyed only after its last character handle is released, in whatever order
    /// finalizers run. Characters whose handles were finalized wait in a queue: a finalizer must not
    /// touch a context another thread may be stepping, so they are destroyed by the next context
    /// call on the owning thread, or by mfp_context_destroy, whichever comes first.
    /// </summary>
    public sealed class ContextHandle : SafeHandle
    {
        private readonly IntPtr callbackHandle; // GCHandle of the RaycastBridge; zero without one
        private readonly List<IntPtr> finalizedCharacters = new List<IntPtr>();
        private volatile int finalizedCount;

        internal ContextHandle(IntPtr context, GCHandle callback) : base(IntPtr.Zero, true)
        {
            callbackHandle = callback.IsAllocated ? GCHandle.ToIntPtr(callback) : IntPtr.Zero;
            SetHandle(context);
            MfpDiagnostics.Contexts(1);
        }

        /// <summary>True when no context is held.</summary>
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }

        /// <summary>Queues a finalized character of this context for destruction on the owning thread.</summary>
        internal void QueueFinalizedCharacter(IntPtr character)
        {
            lock (finalizedCharacters)
            {
                finalizedCharacters.Add(character);
                finalizedCount = finalizedCharacters.Count;
            }
        }

        /// <summary>Destroys the queued characters; only on the owning thread, with a reference held.</summary>
        internal void DestroyFinalizedCharacters()
        {
            if (finalizedCount == 0) return;
            lock (finalizedCharacters)
            {
                foreach (IntPtr ch in finalizedCharacters) Native.mfp_character_destroy(ch);
                MfpDiagnostics.Characters(-finalizedCharacters.Count);
                finalizedCharacters.Clear();
                finalizedCount = 0;
            }
        }

        /// <summary>Destroys the context (and so any queued character) and frees the callback's GCHandle.</summary>
        protected override bool ReleaseHandle()
        {
            Native.mfp_context_destroy(handle);
            lock (finalizedCharacters)
            {
                MfpDiagnostics.Characters(-finalizedCharacters.Count);
                finalizedCharacters.Clear();
                finalizedCount = 0;
            }
            MfpDiagnostics.Contexts(-1);
            if (callbackHandle != IntPtr.Zero)
            {
                GCHandle.FromIntPtr(callbackHandle).Free();
                MfpDiagnostics.GCHandles(-1);
            }
            return true;
        }
    }
}
