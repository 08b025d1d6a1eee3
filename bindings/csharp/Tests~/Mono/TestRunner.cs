using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;

namespace Mfp.Tests
{
    /// <summary>Marks a public static method without parameters as a test.</summary>
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class TestAttribute : Attribute { }

    /// <summary>A minimal test runner (no NUnit here): runs every [Test] method, prints each failure,
    /// then one summary line; exit code 1 on any failure.</summary>
    public static class TestRunner
    {
        /// <summary>The golden trace files, from the command line.</summary>
        public static string[] TracePaths = new string[0];
        /// <summary>Set by the golden-trace test for the summary line.</summary>
        public static int TracesMatched, TraceFrames;
        /// <summary>Set by the two-phase golden-trace test for the summary line.</summary>
        public static int TracesMatchedInTwoPhases;

        public static int Main(string[] args)
        {
            bool verbose = args.Contains("-v");
            TracePaths = args.Where(a => a != "-v").ToArray();
            List<MethodInfo> tests = typeof(TestRunner).Assembly.GetTypes()
                .SelectMany(t => t.GetMethods(BindingFlags.Public | BindingFlags.Static))
                .Where(m => m.GetCustomAttributes(typeof(TestAttribute), false).Length > 0)
                .OrderBy(m => m.DeclaringType.Name + "." + m.Name).ToList();
            int failed = 0;
            foreach (MethodInfo test in tests)
            {
                string name = test.DeclaringType.Name + "." + test.Name;
                DateTime start = DateTime.UtcNow;
                try
                {
                    test.Invoke(null, null);
                    if (verbose) Console.WriteLine("ok   " + name + " (" + (int)(DateTime.UtcNow - start).TotalMilliseconds + " ms)");
                }
                catch (TargetInvocationException e)
                {
                    failed++;
                    Console.WriteLine("FAIL " + name + ": " + e.InnerException);
                }
            }
            if (failed > 0)
            {
                Console.WriteLine("test-csharp: " + failed + " of " + tests.Count + " tests FAILED");
                return 1;
            }
            Console.WriteLine("test-csharp: " + TracesMatched + " of " + TracePaths.Length + " golden traces match (" + TraceFrames +
                              " frames), " + TracesMatchedInTwoPhases + " in two phases too, " + tests.Count + " tests passed");
            return 0;
        }
    }

    /// <summary>Assertions: each throws with a message saying what differed.</summary>
    public static class Check
    {
        public static void True(bool condition, string what)
        {
            if (!condition) throw new Exception("expected: " + what);
        }

        public static void Equal<T>(T expected, T actual, string what)
        {
            if (!EqualityComparer<T>.Default.Equals(expected, actual))
                throw new Exception(what + ": expected " + expected + ", got " + actual);
        }

        /// <summary>Runs action, which must throw exactly TException; returns it.</summary>
        public static TException Throws<TException>(Action action, string what) where TException : Exception
        {
            try
            {
                action();
            }
            catch (TException e)
            {
                if (e.GetType() != typeof(TException))
                    throw new Exception(what + ": expected " + typeof(TException).Name + ", got " + e.GetType().Name);
                return e;
            }
            catch (Exception e)
            {
                throw new Exception(what + ": expected " + typeof(TException).Name + ", got " + e.GetType().Name + ": " + e.Message);
            }
            throw new Exception(what + ": expected " + typeof(TException).Name + ", nothing was thrown");
        }

        /// <summary>Runs action, which must throw an MfpException with this status name; returns it.</summary>
        public static MfpException Status(string statusName, Action action, string what)
        {
            MfpException e = Throws<MfpException>(action, what);
            Equal(statusName, e.StatusName, what + " (status name)");
            Equal(statusName, MfpException.NameOf((int)e.Status), what + " (status code)");
            return e;
        }
    }
}
