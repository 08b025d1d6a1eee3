using System;

namespace Mfp
{
    /// <summary>
    /// A character of a <see cref="Context"/>: 1 to 4 limbs placed on the ground every step. Every
    /// call that fails throws (MfpException with the status name, or ArgumentException /
    /// ObjectDisposedException caught before the native call) and changes nothing.
    /// </summary>
    public sealed class Character : IDisposable
    {
        private readonly CharacterHandle handle;
        private readonly RaycastBridge bridge; // null: the context has no ray caster

        internal Character(CharacterHandle handle, RaycastBridge bridge)
        {
            this.handle = handle;
            this.bridge = bridge;
        }

        /// <summary>The native handle, for the raw layer (<see cref="Native"/>).</summary>
        public CharacterHandle Handle { get { return handle; } }

        /// <summary>True once this character or its context is disposed.</summary>
        public bool IsDisposed { get { return handle.IsClosed; } }

        /// <summary>Destroys the character (its context stays). Safe to call twice.</summary>
        public void Dispose()
        {
            if (!handle.IsClosed) handle.DisposeOnOwnerThread();
        }

        /// <summary>Activates or deactivates a limb (an inactive limb casts no rays and fades to FK).</summary>
        public void SetLimbActive(Limb limb, bool active)
        {
            Check(Native.mfp_set_limb_active(Live(), (int)limb, active ? 1 : 0), "mfp_set_limb_active");
        }

        /// <summary>Whether a limb is active.</summary>
        public bool IsLimbActive(Limb limb)
        {
            int active;
            Check(Native.mfp_is_limb_active(Live(), (int)limb, out active), "mfp_is_limb_active");
            return active != 0;
        }

        /// <summary>The layer mask carried on every ray.</summary>
        public uint LayerMask
        {
            get
            {
                uint mask;
                Check(Native.mfp_get_layer_mask(Live(), out mask), "mfp_get_layer_mask");
                return mask;
            }
            set { Check(Native.mfp_set_layer_mask(Live(), value), "mfp_set_layer_mask"); }
        }

        /// <summary>Moves the limb's plant blend weight toward 1 by blendSpeed per second (>= 0).</summary>
        public void EnablePlant(Limb limb, Fixed blendSpeed)
        {
            Check(Native.mfp_enable_plant(Live(), (int)limb, blendSpeed.Raw), "mfp_enable_plant");
        }

        /// <summary>Moves the limb's plant blend weight toward 0 by blendSpeed per second (>= 0).</summary>
        public void DisablePlant(Limb limb, Fixed blendSpeed)
        {
            Check(Native.mfp_disable_plant(Live(), (int)limb, blendSpeed.Raw), "mfp_disable_plant");
        }

        /// <summary>Sets the limb's plant blend weight (0..1) at once.</summary>
        public void SetPlantBlendWeight(Limb limb, Fixed weight)
        {
            Check(Native.mfp_set_plant_blend_weight(Live(), (int)limb, weight.Raw), "mfp_set_plant_blend_weight");
        }

        /// <summary>The limb's plant blend weight.</summary>
        public Fixed GetPlantBlendWeight(Limb limb)
        {
            int raw;
            Check(Native.mfp_get_plant_blend_weight(Live(), (int)limb, out raw), "mfp_get_plant_blend_weight");
            return Fixed.FromRaw(raw);
        }

        /// <summary>Re-tunes the limb def.Limb, keeping its run-time state. MfpException
        /// MFP_ERR_NO_MEMORY, nothing changed, when it is the first limb to turn debug rays on
        /// and their room cannot be allocated.</summary>
        public unsafe void SetLimbDef(LimbDef def)
        {
            def.StructSize = (uint)sizeof(LimbDef);
            Check(Native.mfp_set_limb_def(Live(), ref def), "mfp_set_limb_def");
        }

        /// <summary>A limb's current definition; MfpException MFP_ERR_NO_LIMB when it has no such limb.</summary>
        public unsafe LimbDef GetLimbDef(Limb limb)
        {
            LimbDef def = default(LimbDef);
            def.StructSize = (uint)sizeof(LimbDef);
            Check(Native.mfp_get_limb_def(Live(), (int)limb, ref def), "mfp_get_limb_def");
            return def;
        }

        /// <summary>Replaces the pelvis settings.</summary>
        public unsafe void SetPelvisDef(PelvisDef def)
        {
            def.StructSize = (uint)sizeof(PelvisDef);
            Check(Native.mfp_set_pelvis_def(Live(), ref def), "mfp_set_pelvis_def");
        }

        /// <summary>The current pelvis settings.</summary>
        public unsafe PelvisDef GetPelvisDef()
        {
            PelvisDef def = default(PelvisDef);
            def.StructSize = (uint)sizeof(PelvisDef);
            Check(Native.mfp_get_pelvis_def(Live(), ref def), "mfp_get_pelvis_def");
            return def;
        }

        /// <summary>
        /// One step of input.Dt seconds (mfp_step): casts every ray in one raycast call and writes
        /// output. The binding sets the StructSize fields. On any error nothing changes, output
        /// included: MfpException, or the very exception the ray caster threw; MFP_ERR_NULL when
        /// the context has no ray caster (step it with Context.StepBegin), MFP_ERR_IN_STEP while a
        /// two-phase step is open on the context.
        /// </summary>
        public unsafe void Step(ref FrameInput input, ref FrameOutput output)
        {
            CharacterHandle h = Live();
            input.StructSize = (uint)sizeof(FrameInput);
            output.StructSize = (uint)sizeof(FrameOutput);
            int status = Native.mfp_step(h, ref input, ref output);
            if (bridge != null) bridge.RethrowPending();
            Check(status, "mfp_step");
        }

        /// <summary>How many debug rays the last step kept (limbs with DebugRays on).</summary>
        public unsafe int DebugRayCount
        {
            get
            {
                int count;
                Check(Native.mfp_get_debug_rays(Live(), null, 0, out count), "mfp_get_debug_rays");
                return count;
            }
        }

        /// <summary>Copies the last step's debug rays into buffer and returns how many; MfpException
        /// MFP_ERR_BUFFER_TOO_SMALL (buffer untouched) when it cannot hold them all.</summary>
        public unsafe int GetDebugRays(DebugRay[] buffer)
        {
            if (buffer == null) throw new ArgumentNullException("buffer");
            int count;
            fixed (DebugRay* p = buffer)
                Check(Native.mfp_get_debug_rays(Live(), p, buffer.Length, out count), "mfp_get_debug_rays");
            return count;
        }

        /// <summary>The last step's debug rays in a new array.</summary>
        public DebugRay[] GetDebugRays()
        {
            DebugRay[] rays = new DebugRay[DebugRayCount];
            GetDebugRays(rays);
            return rays;
        }

        /// <summary>The size of the saved state in bytes (at most MFP_STATE_MAX_SIZE).</summary>
        public unsafe int StateSize
        {
            get
            {
                UIntPtr written;
                Check(Native.mfp_save_state(Live(), null, UIntPtr.Zero, out written), "mfp_save_state");
                return (int)written.ToUInt32();
            }
        }

        /// <summary>Saves the state into buffer and returns its size; MfpException
        /// MFP_ERR_BUFFER_TOO_SMALL (nothing written) when it does not fit.</summary>
        public unsafe int SaveState(byte[] buffer)
        {
            if (buffer == null) throw new ArgumentNullException("buffer");
            UIntPtr written;
            fixed (byte* p = buffer)
            {
                // A zero-length array pins as null, which would only ask for the size.
                if (p == null) throw new MfpException(Native.MFP_ERR_BUFFER_TOO_SMALL, "mfp_save_state");
                Check(Native.mfp_save_state(Live(), p, (UIntPtr)(uint)buffer.Length, out written), "mfp_save_state");
            }
            return (int)written.ToUInt32();
        }

        /// <summary>The saved state in a new array (rollback, desync reports).</summary>
        public byte[] SaveState()
        {
            byte[] state = new byte[StateSize];
            SaveState(state);
            return state;
        }

        /// <summary>Replaces the state with the first size bytes of buffer; MfpException
        /// MFP_ERR_BAD_STATE, and the character unchanged, when they are malformed, and
        /// MFP_ERR_NO_MEMORY, unchanged too, when a state with more limbs (or debug rays) than
        /// the character has room for cannot be given it.</summary>
        public unsafe void LoadState(byte[] buffer, int size)
        {
            if (buffer == null) throw new ArgumentNullException("buffer");
            if (size < 0 || size > buffer.Length) throw new ArgumentOutOfRangeException("size");
            fixed (byte* p = buffer)
            {
                byte dummy = 0;
                byte* data = p != null ? p : &dummy; // never NULL: an empty state is malformed, not a NULL
                Check(Native.mfp_load_state(Live(), data, (UIntPtr)(uint)size), "mfp_load_state");
            }
        }

        /// <summary>Replaces the state with a saved one (the whole array).</summary>
        public void LoadState(byte[] state)
        {
            if (state == null) throw new ArgumentNullException("state");
            LoadState(state, state.Length);
        }

        /// <summary>The 64-bit hash of the state: equal on every platform for equal states.</summary>
        public ulong StateHash
        {
            get
            {
                ulong hash;
                Check(Native.mfp_state_hash(Live(), out hash), "mfp_state_hash");
                return hash;
            }
        }

        private CharacterHandle Live()
        {
            if (handle.IsClosed) throw new ObjectDisposedException("Character");
            return handle;
        }

        private static void Check(int status, string function) { MfpException.Check(status, function); }
    }
}
