using System.Threading;

namespace Mfp
{
    /// <summary>Counts of what the binding holds right now, for leak checks: native objects it owns
    /// and GCHandles it allocated. Every count is back to zero once everything is disposed or
    /// finalized.</summary>
    public static class MfpDiagnostics
    {
        private static int contexts, characters, grounds, gcHandles;

        /// <summary>Native contexts not yet destroyed.</summary>
        public static int LiveContexts { get { return Volatile.Read(ref contexts); } }
        /// <summary>Native characters not yet destroyed (queued ones included).</summary>
        public static int LiveCharacters { get { return Volatile.Read(ref characters); } }
        /// <summary>Native grounds not yet destroyed.</summary>
        public static int LiveGrounds { get { return Volatile.Read(ref grounds); } }
        /// <summary>GCHandles allocated by the binding and not yet freed.</summary>
        public static int LiveGCHandles { get { return Volatile.Read(ref gcHandles); } }

        internal static void Contexts(int delta) { Interlocked.Add(ref contexts, delta); }
        internal static void Characters(int delta) { Interlocked.Add(ref characters, delta); }
        internal static void Grounds(int delta) { Interlocked.Add(ref grounds, delta); }
        internal static void GCHandles(int delta) { Interlocked.Add(ref gcHandles, delta); }
    }
}
