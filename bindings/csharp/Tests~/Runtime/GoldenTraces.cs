using System;
using System.IO;
using System.Linq;
using System.Runtime.CompilerServices;

namespace Mfp.Tests
{
    /// <summary>
    /// Where the golden traces (tests/golden/traces/*.mfpt of the repository) are: the folder the
    /// environment variable MFP_GOLDEN_TRACES names (csharp.mk sets it); without it, the first
    /// tests/golden/traces found walking up from the current directory (Unity runs tests in the
    /// project's folder) or from this source file's folder (a clone: bindings/csharp/Tests~/Runtime).
    /// </summary>
    public static class GoldenTraces
    {
        /// <summary>The environment variable naming the folder of the golden traces.</summary>
        public const string Variable = "MFP_GOLDEN_TRACES";

        /// <summary>The trace files, in ordinal order of their paths; none if no folder was found.</summary>
        public static string[] Paths()
        {
            string folder = Folder();
            if (folder == null) return new string[0];
            string[] paths = Directory.GetFiles(folder, "*.mfpt");
            Array.Sort(paths, StringComparer.Ordinal);
            return paths;
        }

        /// <summary>The folder of the golden traces, or null.</summary>
        public static string Folder()
        {
            string named = Environment.GetEnvironmentVariable(Variable);
            if (!string.IsNullOrEmpty(named)) return named;
            return FindAbove(Directory.GetCurrentDirectory()) ?? FindAbove(Path.GetDirectoryName(ThisSourceFile()));
        }

        /// <summary>Where this file was compiled from (filled in by the compiler).</summary>
        private static string ThisSourceFile([CallerFilePath] string path = "")
        {
            return path;
        }

        private static string FindAbove(string start)
        {
            for (string dir = start; !string.IsNullOrEmpty(dir); dir = Path.GetDirectoryName(dir))
            {
                string candidate = Path.Combine(Path.Combine(Path.Combine(dir, "tests"), "golden"), "traces");
                if (Directory.Exists(candidate)) return candidate;
            }
            return null;
        }
    }
}
