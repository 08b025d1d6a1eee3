using System;
using System.Runtime.InteropServices;
using NUnit.Framework;

namespace Mfp.Tests
{
    [TestFixture]
    public static class AbiTests
    {
        /// <summary>The start-up check passes against the built library, and each struct's size
        /// equals mfp_abi_sizeof (checked here once more, independently of CheckAbi).</summary>
        [Test]
        public static void EveryStructMatchesTheLibrary()
        {
            Native.CheckAbi();
            Native.EnsureAbi();
            Type[] types =
            {
                typeof(FixedVector3), typeof(FixedQuaternion), typeof(GroundRay), typeof(GroundHit), typeof(NativeAllocator), typeof(ContextDef),
                typeof(LimbDef), typeof(PelvisDef), typeof(CharacterDef), typeof(LimbPose), typeof(FrameInput), typeof(LimbOutput),
                typeof(FrameOutput), typeof(DebugRay), typeof(TwoBoneInput), typeof(TwoBoneOutput),
            };
            for (int id = 1; id <= types.Length; ++id)
                Assert.AreEqual(Native.mfp_abi_sizeof(id), Marshal.SizeOf(types[id - 1]), types[id - 1].Name + " size");
            Assert.AreEqual(-1, Native.mfp_abi_sizeof(0), "unknown type id 0");
            Assert.AreEqual(-1, Native.mfp_abi_sizeof(17), "unknown type id 17");
        }

        /// <summary>ABI 2.0's last fields sit where a C program compiled against mfp.h on x86_64 Linux
        /// (gcc 12) printed offsetof of them, and the MFP_SIZE_2_0_* are the sizes it printed (the
        /// pointer-holding two where pointers are 8 bytes).</summary>
        [Test]
        public static void The2_0FieldsAndSizesAreTheCOnes()
        {
            string[] pelvis = { "MaxOffset", "DampTime", "AlignBody", "AlignSpeed", "AlignLimit" };
            for (int i = 0; i < pelvis.Length; ++i)
                Assert.AreEqual(24 + 4 * i, (int)Marshal.OffsetOf(typeof(PelvisDef), pelvis[i]), "PelvisDef." + pelvis[i]);
            Assert.AreEqual(496, (int)Marshal.OffsetOf(typeof(FrameOutput), "BodyRotation"), "FrameOutput.BodyRotation");
            Assert.AreEqual(136u, Native.MFP_SIZE_2_0_LIMB_DEF, "MFP_SIZE_2_0_LIMB_DEF");
            Assert.AreEqual(44u, Native.MFP_SIZE_2_0_PELVIS_DEF, "MFP_SIZE_2_0_PELVIS_DEF");
            Assert.AreEqual(244u, Native.MFP_SIZE_2_0_FRAME_INPUT, "MFP_SIZE_2_0_FRAME_INPUT");
            Assert.AreEqual(512u, Native.MFP_SIZE_2_0_FRAME_OUTPUT, "MFP_SIZE_2_0_FRAME_OUTPUT");
            if (IntPtr.Size != 8) return;
            Assert.AreEqual(32u, Native.MFP_SIZE_2_0_CONTEXT_DEF, "MFP_SIZE_2_0_CONTEXT_DEF");
            Assert.AreEqual(32u, Native.MFP_SIZE_2_0_CHARACTER_DEF, "MFP_SIZE_2_0_CHARACTER_DEF");
        }

        /// <summary>The library takes a context definition of its 2.0 size and refuses one 4 bytes short
        /// (mfp.h's "Conventions"): MFP_SIZE_2_0_CONTEXT_DEF is the smallest it accepts.</summary>
        [Test]
        public static void TheLibraryAcceptsThe2_0SizeAndNothingShorter()
        {
            ContextDef def;
            Native.mfp_context_def_default(out def);
            IntPtr context;
            def.StructSize = Native.MFP_SIZE_2_0_CONTEXT_DEF - 4;
            Assert.AreEqual(Native.MFP_ERR_STRUCT_SIZE, Native.mfp_context_create(ref def, out context), "4 bytes short");
            def.StructSize = Native.MFP_SIZE_2_0_CONTEXT_DEF;
            Assert.AreEqual(Native.MFP_OK, Native.mfp_context_create(ref def, out context), "the 2.0 size");
            Native.mfp_context_destroy(context);
        }

        /// <summary>The checker catches a wrong size, in either of its two measures.</summary>
        [Test]
        public static void TheSizeCheckCatchesAMismatch()
        {
            int size = Marshal.SizeOf(typeof(GroundRay));
            Native.CheckSize(Native.MFP_TYPE_RAY, "GroundRay", size, size);
            MfpAbiException e = Assert.Throws<MfpAbiException>(() => Native.CheckSize(Native.MFP_TYPE_RAY, "GroundRay", size + 4, size + 4), "a ray 4 bytes too big");
            Assert.IsTrue(e.Message.Contains("GroundRay") && e.Message.Contains((size + 4).ToString()) && e.Message.Contains(size.ToString()), "message names the struct and both sizes: " + e.Message);
            Assert.Throws<MfpAbiException>(() => Native.CheckSize(Native.MFP_TYPE_RAY, "GroundRay", size, size - 4), "a wrong unmanaged size alone");
            Assert.Throws<MfpAbiException>(() => Native.CheckSize(Native.MFP_TYPE_FRAME_INPUT, "FrameInput", size, size), "the wrong struct's size");
        }

        /// <summary>The major version is checked; minor and patch may differ.</summary>
        [Test]
        public static void TheVersionCheckCatchesAnotherMajor()
        {
            uint v = Native.mfp_version();
            Assert.AreEqual(2u, v >> 16, "library major version");
            Native.CheckVersion(v);
            Native.CheckVersion(2u << 16 | 7u << 8 | 3u);
            MfpAbiException e = Assert.Throws<MfpAbiException>(() => Native.CheckVersion(1u << 16 | 1u << 8), "major 1");
            Assert.IsTrue(e.Message.Contains("1.1.0"), "message names the version: " + e.Message);
            e = Assert.Throws<MfpAbiException>(() => Native.CheckVersion(3u << 16), "major 3");
            Assert.IsTrue(e.Message.Contains("3.0.0"), "message names the version: " + e.Message);
            Assert.Throws<MfpAbiException>(() => Native.CheckVersion(0), "major 0");
        }

        /// <summary>Every status has its header name; anything else is MFP_ERR_UNKNOWN.</summary>
        [Test]
        public static void StatusNamesComeFromTheLibrary()
        {
            string[] names =
            {
                "MFP_OK", "MFP_ERR_NULL", "MFP_ERR_STRUCT_SIZE", "MFP_ERR_INVALID_ARG", "MFP_ERR_RANGE", "MFP_ERR_NO_MEMORY",
                "MFP_ERR_CALLBACK", "MFP_ERR_BAD_STATE", "MFP_ERR_BUFFER_TOO_SMALL", "MFP_ERR_NO_LIMB",
                "MFP_ERR_IN_STEP", // 1.1
            };
            for (int i = 0; i < names.Length; ++i)
            {
                Assert.AreEqual(names[i], MfpException.NameOf(-i), "name of " + (-i));
                Assert.AreEqual(-i, (int)Enum.Parse(typeof(Status), ((Status)(-i)).ToString()), "Status enum value " + (-i));
            }
            Assert.AreEqual("MFP_ERR_UNKNOWN", MfpException.NameOf(-11), "name of -11");
            Assert.AreEqual("MFP_ERR_UNKNOWN", MfpException.NameOf(5), "name of 5");
            MfpException e = new MfpException(Native.MFP_ERR_RANGE, "mfp_step");
            Assert.AreEqual(Status.Range, e.Status, "status");
            Assert.IsTrue(e.Message.Contains("mfp_step") && e.Message.Contains("MFP_ERR_RANGE"), "message: " + e.Message);
        }
    }
}
