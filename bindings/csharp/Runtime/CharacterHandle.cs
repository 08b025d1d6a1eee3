using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>
    /// Owns an mfp_character and a reference on its <see cref="ContextHandle"/>, so the context
    /// outlives it. Released by <see cref="Character.Dispose"/> (destroyed at once, on the owning
    /// thread) or by the finalizer (queued on the context, see ContextHandle): never destroyed twice,
    /// and never after its context.
    /// </summary>
    public sealed class CharacterHandle : SafeHandle
    {
        private readonly ContextHandle context;
        private volatile bool releasedByOwner;

        internal CharacterHandle(IntPtr character, ContextHandle context) : base(IntPtr.Zero, true)
        {
            bool added = false;
            context.DangerousAddRef(ref added);
            this.context = context;
            SetHandle(character);
            MfpDiagnostics.Characters(1);
        }

        /// <summary>True when no character is held.</summary>
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }

        /// <summary>The context this character lives in.</summary>
        internal ContextHandle Context { get { return context; } }

        /// <summary>Disposes on the owning thread: the character is destroyed right away.</summary>
        internal void DisposeOnOwnerThread()
        {
            releasedByOwner = true;
            Dispose();
        }

        /// <summary>Destroys the character, or queues it when a finalizer releases it.</summary>
        protected override bool ReleaseHandle()
        {
            if (releasedByOwner)
            {
                Native.mfp_character_destroy(handle);
                MfpDiagnostics.Characters(-1);
            }
            else
            {
                context.QueueFinalizedCharacter(handle);
            }
            context.DangerousRelease();
            return true;
        }
    }
}
