namespace Mfp.Tests
{
    /// <summary>XXH64 (seed 0 or any), written from the published xxHash specification: four
    /// accumulator lanes over 32-byte stripes, then the tail in 8-, 4- and 1-byte steps, then the
    /// avalanche.</summary>
    public static class Xxh64
    {
        private const ulong P1 = 0x9E3779B185EBCA87UL;
        private const ulong P2 = 0xC2B2AE3D27D4EB4FUL;
        private const ulong P3 = 0x165667B19E3779F9UL;
        private const ulong P4 = 0x85EBCA77C2B2AE63UL;
        private const ulong P5 = 0x27D4EB2F165667C5UL;

        public static ulong Hash(byte[] data, int length, ulong seed = 0)
        {
            unchecked
            {
                int pos = 0;
                ulong acc;
                if (length >= 32)
                {
                    ulong v1 = seed + P1 + P2, v2 = seed + P2, v3 = seed, v4 = seed - P1;
                    for (; pos + 32 <= length; pos += 32)
                    {
                        v1 = Round(v1, Read64(data, pos));
                        v2 = Round(v2, Read64(data, pos + 8));
                        v3 = Round(v3, Read64(data, pos + 16));
                        v4 = Round(v4, Read64(data, pos + 24));
                    }
                    acc = Rotl(v1, 1) + Rotl(v2, 7) + Rotl(v3, 12) + Rotl(v4, 18);
                    acc = Merge(acc, v1);
                    acc = Merge(acc, v2);
                    acc = Merge(acc, v3);
                    acc = Merge(acc, v4);
                }
                else
                {
                    acc = seed + P5;
                }
                acc += (ulong)length;
                for (; pos + 8 <= length; pos += 8)
                    acc = Rotl(acc ^ Round(0, Read64(data, pos)), 27) * P1 + P4;
                if (pos + 4 <= length)
                {
                    acc = Rotl(acc ^ (Read32(data, pos) * P1), 23) * P2 + P3;
                    pos += 4;
                }
                for (; pos < length; ++pos)
                    acc = Rotl(acc ^ (data[pos] * P5), 11) * P1;
                acc ^= acc >> 33;
                acc *= P2;
                acc ^= acc >> 29;
                acc *= P3;
                acc ^= acc >> 32;
                return acc;
            }
        }

        public static ulong Hash(byte[] data) { return Hash(data, data.Length); }

        private static ulong Round(ulong acc, ulong input)
        {
            unchecked { return Rotl(acc + input * P2, 31) * P1; }
        }

        private static ulong Merge(ulong acc, ulong lane)
        {
            unchecked { return (acc ^ Round(0, lane)) * P1 + P4; }
        }

        private static ulong Rotl(ulong v, int r) { return (v << r) | (v >> (64 - r)); }

        private static ulong Read64(byte[] d, int p) { return Read32(d, p) | (Read32(d, p + 4) << 32); }

        private static ulong Read32(byte[] d, int p)
        {
            return (ulong)d[p] | ((ulong)d[p + 1] << 8) | ((ulong)d[p + 2] << 16) | ((ulong)d[p + 3] << 24);
        }
    }
}
