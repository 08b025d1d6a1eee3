using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    // The start-up check that the loaded library is the one this binding was written for.
    public static partial class Native
    {
        // Run once, on first use of the idiomatic layer; a failure is kept and rethrown each time.
        private static class AbiGuard
        {
            internal static readonly Exception Error = Run();

            private static Exception Run()
            {
                try
                {
                    CheckAbi();
                    return null;
                }
                catch (DllNotFoundException e)
                {
                    return new MfpAbiException("the native library '" + Library + "' was not found (see the package's " +
                                               "the package's Runtime/Plugins/README.md for where it goes): " + e.Message);
                }
                catch (EntryPointNotFoundException e)
                {
                    return new MfpAbiException("the native library '" + Library + "' lacks an mfp function: " + e.Message);
                }
                catch (MfpAbiException e)
                {
                    return e;
                }
            }
        }

        /// <summary>Throws the start-up check's MfpAbiException if it failed; the idiomatic layer
        /// calls this before its first native call.</summary>
        public static void EnsureAbi()
        {
            Exception e = AbiGuard.Error;
            if (e != null) throw new MfpAbiException(e.Message);
        }

        /// <summary>Checks the library's major version and the size of every struct against the
        /// binding's; MfpAbiException on the first mismatch.</summary>
        public static unsafe void CheckAbi()
        {
            CheckVersion(mfp_version());
            CheckSize(MFP_TYPE_VEC3, "FixedVector3", Marshal.SizeOf(typeof(FixedVector3)), sizeof(FixedVector3));
            CheckSize(MFP_TYPE_QUAT, "FixedQuaternion", Marshal.SizeOf(typeof(FixedQuaternion)), sizeof(FixedQuaternion));
            CheckSize(MFP_TYPE_RAY, "GroundRay", Marshal.SizeOf(typeof(GroundRay)), sizeof(GroundRay));
            CheckSize(MFP_TYPE_HIT, "GroundHit", Marshal.SizeOf(typeof(GroundHit)), sizeof(GroundHit));
            CheckSize(MFP_TYPE_ALLOCATOR, "NativeAllocator", Marshal.SizeOf(typeof(NativeAllocator)), sizeof(NativeAllocator));
            CheckSize(MFP_TYPE_CONTEXT_DEF, "ContextDef", Marshal.SizeOf(typeof(ContextDef)), sizeof(ContextDef));
            CheckSize(MFP_TYPE_LIMB_DEF, "LimbDef", Marshal.SizeOf(typeof(LimbDef)), sizeof(LimbDef));
            CheckSize(MFP_TYPE_PELVIS_DEF, "PelvisDef", Marshal.SizeOf(typeof(PelvisDef)), sizeof(PelvisDef));
            CheckSize(MFP_TYPE_CHARACTER_DEF, "CharacterDef", Marshal.SizeOf(typeof(CharacterDef)), sizeof(CharacterDef));
            CheckSize(MFP_TYPE_LIMB_POSE, "LimbPose", Marshal.SizeOf(typeof(LimbPose)), sizeof(LimbPose));
            CheckSize(MFP_TYPE_FRAME_INPUT, "FrameInput", Marshal.SizeOf(typeof(FrameInput)), sizeof(FrameInput));
            CheckSize(MFP_TYPE_LIMB_OUTPUT, "LimbOutput", Marshal.SizeOf(typeof(LimbOutput)), sizeof(LimbOutput));
            CheckSize(MFP_TYPE_FRAME_OUTPUT, "FrameOutput", Marshal.SizeOf(typeof(FrameOutput)), sizeof(FrameOutput));
            CheckSize(MFP_TYPE_DEBUG_RAY, "DebugRay", Marshal.SizeOf(typeof(DebugRay)), sizeof(DebugRay));
            CheckSize(MFP_TYPE_TWO_BONE_INPUT, "TwoBoneInput", Marshal.SizeOf(typeof(TwoBoneInput)), sizeof(TwoBoneInput));
            CheckSize(MFP_TYPE_TWO_BONE_OUTPUT, "TwoBoneOutput", Marshal.SizeOf(typeof(TwoBoneOutput)), sizeof(TwoBoneOutput));
        }

        /// <summary>MfpAbiException unless the library's major version is MFP_VERSION_MAJOR.</summary>
        public static void CheckVersion(uint libraryVersion)
        {
            uint major = libraryVersion >> 16;
            if (major != MFP_VERSION_MAJOR)
                throw new MfpAbiException("the native mfp library is version " + major + "." + (libraryVersion >> 8 & 0xFF) + "." +
                                          (libraryVersion & 0xFF) + ", this binding needs major version " + MFP_VERSION_MAJOR);
        }

        /// <summary>MfpAbiException unless the marshalled size and the unmanaged sizeof of a struct
        /// both equal mfp_abi_sizeof(typeId).</summary>
        public static void CheckSize(int typeId, string name, int marshalSize, int unmanagedSize)
        {
            int native = mfp_abi_sizeof(typeId);
            if (native != marshalSize || native != unmanagedSize)
                throw new MfpAbiException("ABI mismatch: " + name + " is " + marshalSize + " bytes marshalled and " + unmanagedSize +
                                          " unmanaged in the binding, but " + native + " in the native library (type id " + typeId + ")");
        }
    }
}
