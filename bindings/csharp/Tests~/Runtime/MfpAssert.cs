using NUnit.Framework;

namespace Mfp.Tests
{
    /// <summary>The binding's own assertion, beside NUnit's (written in what NUnit 2.6 and 3 share).</summary>
    public static class MfpAssert
    {
        /// <summary>Runs code, which must throw exactly an MfpException whose status is statusName,
        /// both as the exception names it and as the library names its code; returns it.</summary>
        public static MfpException Status(string statusName, TestDelegate code, string what)
        {
            MfpException e = Assert.Throws<MfpException>(code, what);
            Assert.AreEqual(statusName, e.StatusName, what + " (status name)");
            Assert.AreEqual(statusName, MfpException.NameOf((int)e.Status), what + " (status code)");
            return e;
        }
    }
}
