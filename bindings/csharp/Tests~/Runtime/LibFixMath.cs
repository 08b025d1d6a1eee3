using System.Runtime.InteropServices;

namespace Mfp.Tests
{
    /// <summary>The real libfixmath (Debian's liblibfixmath.a linked into a test-only shared
    /// library by csharp.mk), to compare the binding's Fixed operators with.</summary>
    public static class LibFixMath
    {
        private const string Lib = "fixref";
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] public static extern int fix16_sadd(int a, int b);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] public static extern int fix16_ssub(int a, int b);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] public static extern int fix16_smul(int a, int b);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] public static extern int fix16_mul(int a, int b);
    }
}
