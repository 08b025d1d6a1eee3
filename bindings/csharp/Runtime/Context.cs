using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>
    /// An mfp context: the ray caster its characters use (if any), and the step scratch they share.
    /// One thread at a time may use a context and its characters. Dispose cancels a two-phase step
    /// still open, then destroys the context and every character still in it (their objects then
    /// throw ObjectDisposedException); a context that is only dropped is destroyed by the finalizer
    /// after its last character. Stepping in two phases is in ContextTwoPhase.cs.
    /// </summary>
    public sealed partial class Context : IDisposable
    {
        private readonly ContextHandle handle;
        private readonly RaycastBridge bridge; // null: no ray caster, two-phase steps only
        // Weak, so that a dropped Character can still be finalized while its context lives.
        private readonly List<WeakReference> characters = new List<WeakReference>();
        private StepCharacters stepScratch = new StepCharacters(); // held for one call

        /// <summary>A context whose characters cast their rays with raycaster; malloc/free inside.</summary>
        public Context(IRaycaster raycaster) : this(raycaster, null) { }

        /// <summary>A context whose characters cast their rays with raycaster, allocating with
        /// allocator (null: malloc/free). The allocator's functions must outlive the context.</summary>
        public Context(IRaycaster raycaster, NativeAllocator? allocator) : this(BridgeTo(raycaster), allocator) { }

        /// <summary>A context without a ray caster (mfp_context_def.raycast NULL, ABI 1.1): its
        /// characters step only in two phases (<see cref="StepBegin"/>), so native code never calls
        /// back into managed code, which is what IL2CPP wants. Step and StepMany throw MfpException
        /// MFP_ERR_NULL. malloc/free inside.</summary>
        public Context() : this((RaycastBridge)null, null) { }

        /// <summary>A context without a ray caster (see <see cref="Context()"/>) allocating with
        /// allocator, whose functions must outlive the context.</summary>
        public Context(NativeAllocator allocator) : this((RaycastBridge)null, allocator) { }

        private unsafe Context(RaycastBridge bridge, NativeAllocator? allocator)
        {
            Native.EnsureAbi();
            this.bridge = bridge;
            ContextDef def;
            Native.mfp_context_def_default(out def);
            NativeAllocator copy = allocator.GetValueOrDefault(); // mfp copies it during create
            def.Allocator = allocator.HasValue ? (IntPtr)(&copy) : IntPtr.Zero;
            GCHandle callback = default(GCHandle);
            if (bridge != null)
            {
                callback = GCHandle.Alloc(bridge);
                MfpDiagnostics.GCHandles(1);
                def.Raycast = RaycastTrampoline.FunctionPointer;
                def.RaycastUser = GCHandle.ToIntPtr(callback);
            }
            IntPtr ptr;
            int status = Native.mfp_context_create(ref def, out ptr);
            if (status != Native.MFP_OK)
            {
                if (callback.IsAllocated)
                {
                    callback.Free();
                    MfpDiagnostics.GCHandles(-1);
                }
                throw new MfpException(status, "mfp_context_create");
            }
            handle = new ContextHandle(ptr, callback);
        }

        private static RaycastBridge BridgeTo(IRaycaster raycaster)
        {
            if (raycaster == null) throw new ArgumentNullException("raycaster");
            return new RaycastBridge(raycaster);
        }

        /// <summary>The native handle, for the raw layer (<see cref="Native"/>).</summary>
        public ContextHandle Handle { get { return handle; } }

        /// <summary>True once disposed.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        internal RaycastBridge Bridge { get { return bridge; } }

        /// <summary>Creates a character with these limbs (1..4, unique ids), pelvis settings and
        /// layer mask. MfpException on invalid definitions (e.g. MFP_ERR_RANGE).</summary>
        public unsafe Character CreateCharacter(LimbDef[] limbs, PelvisDef pelvis, uint layerMask = 0xFFFFFFFFu)
        {
            if (limbs == null) throw new ArgumentNullException("limbs");
            ThrowIfDisposed();
            handle.DestroyFinalizedCharacters();
            LimbDef[] copy = (LimbDef[])limbs.Clone();
            for (int i = 0; i < copy.Length; ++i) copy[i].StructSize = (uint)sizeof(LimbDef);
            pelvis.StructSize = (uint)sizeof(PelvisDef);
            CharacterDef def;
            Native.mfp_character_def_default(out def);
            def.LayerMask = layerMask;
            def.LimbCount = copy.Length;
            IntPtr ptr;
            fixed (LimbDef* l = copy)
            {
                def.Limbs = (IntPtr)l;
                def.Pelvis = (IntPtr)(&pelvis);
                MfpException.Check(Native.mfp_character_create(handle, ref def, out ptr), "mfp_character_create");
            }
            CharacterHandle ch = new CharacterHandle(ptr, handle);
            characters.RemoveAll(w => !w.IsAlive);
            characters.Add(new WeakReference(ch));
            return new Character(ch, bridge);
        }

        /// <summary>Creates a character with the default pelvis settings.</summary>
        public Character CreateCharacter(LimbDef[] limbs, uint layerMask = 0xFFFFFFFFu)
        {
            return CreateCharacter(limbs, PelvisDef.Default(), layerMask);
        }

        /// <summary>Grows the step scratch up front for this many characters (mfp_context_reserve).</summary>
        public void Reserve(int characterCount)
        {
            ThrowIfDisposed();
            handle.DestroyFinalizedCharacters();
            MfpException.Check(Native.mfp_context_reserve(handle, characterCount), "mfp_context_reserve");
        }

        /// <summary>
        /// Steps characters[i] with inputs[i] into outputs[i], i &lt; count, with all their rays in
        /// one raycast call (mfp_step_many), bit-identical to stepping each. The binding sets the
        /// StructSize fields. On any error nothing changes, outputs included: MfpException, or the
        /// very exception the ray caster threw.
        /// </summary>
        public unsafe void StepMany(Character[] characters, FrameInput[] inputs, FrameOutput[] outputs, int count)
        {
            if (outputs == null) throw new ArgumentNullException("outputs");
            PrepareStep(characters, inputs, count, outputs.Length);
            int status;
            try
            {
                stepScratch.Acquire(characters, count);
                SetStructSizes(inputs, outputs, count);
                fixed (IntPtr* p = stepScratch.Pointers)
                fixed (FrameInput* pin = inputs)
                fixed (FrameOutput* pout = outputs)
                {
                    status = Native.mfp_step_many(handle, p, pin, pout, count);
                }
            }
            finally
            {
                stepScratch.Release();
            }
            if (bridge != null) bridge.RethrowPending();
            MfpException.Check(status, "mfp_step_many");
        }

        /// <summary>Destroys every character still alive in the context, then the context.</summary>
        public void Dispose()
        {
            if (handle.IsClosed) return;
            CancelOpenStep(); // else mfp_context_destroy would do nothing
            foreach (WeakReference w in characters)
            {
                CharacterHandle ch = w.Target as CharacterHandle;
                if (ch != null) ch.DisposeOnOwnerThread();
            }
            characters.Clear();
            handle.DestroyFinalizedCharacters();
            handle.Dispose();
        }

        // The checks every step makes before native code runs, and the queued characters destroyed.
        private void PrepareStep(Character[] characters, FrameInput[] inputs, int count, int outputCount)
        {
            if (characters == null) throw new ArgumentNullException("characters");
            if (inputs == null) throw new ArgumentNullException("inputs");
            if (count < 0 || count > characters.Length || count > inputs.Length || count > outputCount)
                throw new ArgumentOutOfRangeException("count", count, "negative or longer than an array");
            ThrowIfDisposed();
            handle.DestroyFinalizedCharacters();
        }

        private static unsafe void SetStructSizes(FrameInput[] inputs, FrameOutput[] outputs, int count)
        {
            for (int i = 0; i < count; ++i)
            {
                if (inputs != null) inputs[i].StructSize = (uint)sizeof(FrameInput);
                if (outputs != null) outputs[i].StructSize = (uint)sizeof(FrameOutput);
            }
        }

        private void ThrowIfDisposed()
        {
            if (handle.IsClosed) throw new ObjectDisposedException("Context");
        }
    }
}
