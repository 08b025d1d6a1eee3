using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>
    /// The raw layer: every function of mfp.h, one to one, with C names. Handles are the SafeHandle
    /// types (the marshaller keeps them alive and valid for the length of a call); Q16.16 scalars
    /// cross as raw int (a struct by value is avoided where a plain int does); pointers to arrays
    /// are unsafe pointers. Errors are status codes: see <see cref="MfpException.Check"/>.
    /// </summary>
    public static partial class Native
    {
        /// <summary>The native library: "mfp" (mfp.dll, libmfp.so, libmfp.dylib), or "__Internal"
        /// on iOS and WebGL, where libmfp.a is linked statically into the player.</summary>
#if (UNITY_IOS || UNITY_WEBGL) && !UNITY_EDITOR
        public const string Library = "__Internal";
#else
        public const string Library = "mfp";
#endif
        private const CallingConvention Cdecl = CallingConvention.Cdecl;

        /// <summary>const char *mfp_status_name(mfp_status): a static string, never NULL.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern IntPtr mfp_status_name(int status);
        /// <summary>MAJOR &lt;&lt; 16 | MINOR &lt;&lt; 8 | PATCH of the loaded library.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern uint mfp_version();
        /// <summary>sizeof the struct with that MFP_TYPE_* id in the library; -1 for an unknown id.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_abi_sizeof(int typeId);

        /// <summary>Nearest, halves away from zero, saturated, NaN to 0.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_fixed_from_float(float v);
        /// <summary>Nearest, halves away from zero, saturated, NaN to 0.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_fixed_from_double(double v);
        /// <summary>v / 65536 rounded to nearest even.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern float mfp_fixed_to_float(int v);
        /// <summary>v / 65536 exactly.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern double mfp_fixed_to_double(int v);
        /// <summary>MFP_ERR_RANGE (out untouched) for NaN, infinities and values that would saturate.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_fixed_from_double_checked(double v, out int result);

        /// <summary>Every field of the context definition to its default.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_context_def_default(out ContextDef def);
        /// <summary>Creates a context; the pointer goes to a <see cref="ContextHandle"/>.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_context_create(ref ContextDef def, out IntPtr context);
        /// <summary>Destroys the context and every character still in it; NULL is a no-op.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_context_destroy(IntPtr context);
        /// <summary>Grows the step scratch for this many characters up front.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_context_reserve(ContextHandle context, int characters);

        /// <summary>Every field of the limb definition to its default.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_limb_def_default(out LimbDef def, int limb);
        /// <summary>Every field of the pelvis definition to its default.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_pelvis_def_default(out PelvisDef def);
        /// <summary>Every field of the character definition to its default.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_character_def_default(out CharacterDef def);
        /// <summary>Creates a character in the context; the pointer goes to a <see cref="CharacterHandle"/>.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_character_create(ContextHandle context, ref CharacterDef def, out IntPtr character);
        /// <summary>Destroys a character; NULL is a no-op.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_character_destroy(IntPtr character);

        /// <summary>Activates (1) or deactivates (0) a limb.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_set_limb_active(CharacterHandle ch, int limb, int active);
        /// <summary>1 when the limb is active.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_is_limb_active(CharacterHandle ch, int limb, out int active);
        /// <summary>Sets the layer mask carried on every ray.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_set_layer_mask(CharacterHandle ch, uint mask);
        /// <summary>The layer mask carried on every ray.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_get_layer_mask(CharacterHandle ch, out uint mask);
        /// <summary>Moves the plant blend weight toward 1 by blendSpeed (raw Q16.16) per second.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_enable_plant(CharacterHandle ch, int limb, int blendSpeed);
        /// <summary>Moves the plant blend weight toward 0 by blendSpeed (raw Q16.16) per second.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_disable_plant(CharacterHandle ch, int limb, int blendSpeed);
        /// <summary>Sets the plant blend weight (raw Q16.16, 0..1) at once.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_set_plant_blend_weight(CharacterHandle ch, int limb, int weight);
        /// <summary>The plant blend weight (raw Q16.16).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_get_plant_blend_weight(CharacterHandle ch, int limb, out int weight);
        /// <summary>Re-tunes the limb def.Limb, keeping its run-time state.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_set_limb_def(CharacterHandle ch, ref LimbDef def);
        /// <summary>A limb's definition; def.StructSize must be set.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_get_limb_def(CharacterHandle ch, int limb, ref LimbDef def);
        /// <summary>Replaces the pelvis definition.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_set_pelvis_def(CharacterHandle ch, ref PelvisDef def);
        /// <summary>The pelvis definition; def.StructSize must be set.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_get_pelvis_def(CharacterHandle ch, ref PelvisDef def);

        /// <summary>One step of one character.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_step(CharacterHandle ch, ref FrameInput input, ref FrameOutput output);
        /// <summary>Steps count characters of the context with all their rays in one callback.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_many(ContextHandle context, IntPtr* characters, FrameInput* inputs, FrameOutput* outputs, int count);
        /// <summary>Phase one of a two-phase step (1.1): the step's rays into rays[0..capacity).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_begin(ContextHandle context, IntPtr* characters, FrameInput* inputs, int count, GroundRay* rays, int capacity, out int rayCount);
        /// <summary>Phase two (1.1): hits[i] answers rays[i] of the open step.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_end(ContextHandle context, GroundHit* hits, int hitCount, FrameOutput* outputs);
        /// <summary>Closes the open step; nothing changes (1.1).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_step_cancel(ContextHandle context);

        /// <summary>mfp_job_fn (2.0): items [first, first + count) of a parallel step's pass, callable
        /// from any thread on disjoint ranges at once.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate void JobFn(IntPtr job, int first, int count);
        /// <summary>mfp_parallel_for_fn (2.0): the engine's parallel-for, calling run(job, first, n)
        /// over ranges covering [0, count) exactly once each and returning when all have returned.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate int ParallelForFn(IntPtr run, IntPtr job, int count, IntPtr user);
        /// <summary>mfp_step_many with the work split across a parallel-for (2.0; IntPtr.Zero: serial).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_many_parallel(ContextHandle context, IntPtr* characters, FrameInput* inputs, FrameOutput* outputs, int count, IntPtr parallelFor, IntPtr parallelUser);
        /// <summary>mfp_step_begin with the work split across a parallel-for (2.0).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_begin_parallel(ContextHandle context, IntPtr* characters, FrameInput* inputs, int count, GroundRay* rays, int capacity, out int rayCount, IntPtr parallelFor, IntPtr parallelUser);
        /// <summary>mfp_step_end with the work split across a parallel-for (2.0).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_step_end_parallel(ContextHandle context, GroundHit* hits, int hitCount, FrameOutput* outputs, IntPtr parallelFor, IntPtr parallelUser);
        /// <summary>The last step's debug rays; out may be NULL with capacity 0 to ask the count.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_get_debug_rays(CharacterHandle ch, DebugRay* rays, int capacity, out int count);

        /// <summary>Saves the state; buffer NULL: written = the size needed.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_save_state(CharacterHandle ch, byte* buffer, UIntPtr capacity, out UIntPtr written);
        /// <summary>Replaces the state with a saved one.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_load_state(CharacterHandle ch, byte* buffer, UIntPtr size);
        /// <summary>A 64-bit hash of the state.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_state_hash(CharacterHandle ch, out ulong hash);

        /// <summary>Closed-form two-bone IK.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_solve_two_bone(ref TwoBoneInput input, out TwoBoneOutput output);

        /// <summary>Creates a reference ground; allocator: a const mfp_allocator * or NULL.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_ground_create(IntPtr allocator, out IntPtr ground);
        /// <summary>Destroys a ground; NULL is a no-op.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern void mfp_ground_destroy(IntPtr ground);
        /// <summary>Adds a two-sided plane.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_ground_add_plane(GroundHandle g, FixedVector3 point, FixedVector3 normal, int layer);
        /// <summary>Adds a box.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_ground_add_box(GroundHandle g, FixedVector3 center, FixedVector3 halfExtents, FixedQuaternion rotation, int layer);
        /// <summary>Adds a heightfield of columns x rows heights (raw Q16.16, cellSize too).</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_ground_add_heightfield(GroundHandle g, FixedVector3 origin, int cellSize, int columns, int rows, Fixed* heights, int layer);
        /// <summary>Adds indexCount / 3 triangles.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_ground_add_triangles(GroundHandle g, FixedVector3* vertices, int vertexCount, int* indices, int indexCount, int layer);
        /// <summary>Sets the velocity (m/s) hits on the shape report; does not move it.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_ground_set_velocity(GroundHandle g, int shape, FixedVector3 velocity);
        /// <summary>Moves the shape by delta.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern int mfp_ground_move_shape(GroundHandle g, int shape, FixedVector3 delta);
        /// <summary>The ground's mfp_raycast_fn, called with the ground as its user pointer.</summary>
        [DllImport(Library, CallingConvention = Cdecl)] public static extern unsafe int mfp_ground_raycast(GroundRay* rays, GroundHit* hits, int count, GroundHandle ground);
    }
}
