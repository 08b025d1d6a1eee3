using NUnit.Framework;

namespace Mfp.Tests
{
    [TestFixture]
    public static class Xxh64Tests
    {
        /// <summary>Reference values from the C xxHash (xxhash.h, XXH_INLINE_ALL) over
        /// byte i = i * 7 + 3, for the lengths that reach every branch.</summary>
        [Test]
        public static void MatchesTheReferenceImplementation()
        {
            byte[] b = new byte[100];
            for (int i = 0; i < b.Length; ++i) b[i] = (byte)(i * 7 + 3);
            int[] lengths = { 0, 1, 3, 4, 8, 31, 32, 33, 100 };
            ulong[] expected =
            {
                0xEF46DB3751D8E999UL, 0x1F25C8D0BC1F4BB6UL, 0x31D2363F52E564C9UL, 0x9BB64B7D66EE9FDAUL, 0xDAB99D95C6F90092UL,
                0xA2AA5F33CC4A6119UL, 0x23C3C17EF790FD97UL, 0x50A7CFC7BA588784UL, 0xA61F8D4C170FE531UL,
            };
            for (int k = 0; k < lengths.Length; ++k)
                Assert.AreEqual(expected[k], Xxh64.Hash(b, lengths[k]), "XXH64 of " + lengths[k] + " bytes");
        }
    }
}
