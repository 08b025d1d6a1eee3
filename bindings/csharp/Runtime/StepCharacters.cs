using System;

namespace Mfp
{
    /// <summary>
    /// The native pointers of the characters of one step, each with a reference held on its
    /// SafeHandle (DangerousAddRef) so that a Dispose or a finalizer cannot destroy it while native
    /// code uses it: for the length of a StepMany call, or for as long as a two-phase step is open.
    /// The arrays are reused and only ever grow, so a step allocates nothing once they are large
    /// enough.
    /// </summary>
    internal sealed class StepCharacters
    {
        private IntPtr[] pointers = new IntPtr[0];
        private bool[] refs = new bool[0];
        private CharacterHandle[] handles = new CharacterHandle[0];
        private int count;

        /// <summary>The pointers of the acquired characters, for mfp_step_many / mfp_step_begin.</summary>
        internal IntPtr[] Pointers { get { return pointers; } }

        /// <summary>How many characters are acquired.</summary>
        internal int Count { get { return count; } }

        /// <summary>Holds characters[0..n). ArgumentNullException / ObjectDisposedException for a
        /// null or disposed element, with the earlier ones still held: call Release in a finally.</summary>
        internal void Acquire(Character[] characters, int n)
        {
            if (pointers.Length < n)
            {
                pointers = new IntPtr[n];
                refs = new bool[n];
                handles = new CharacterHandle[n];
            }
            count = n;
            for (int i = 0; i < n; ++i)
            {
                if (characters[i] == null) throw new ArgumentNullException("characters", "element " + i + " is null");
                CharacterHandle h = characters[i].Handle;
                if (h.IsClosed) throw new ObjectDisposedException("Character", "element " + i + " is disposed");
                handles[i] = h;
                h.DangerousAddRef(ref refs[i]);
                pointers[i] = h.DangerousGetHandle();
            }
        }

        /// <summary>Releases every reference Acquire took; a character disposed meanwhile is
        /// destroyed now, by its last release.</summary>
        internal void Release()
        {
            for (int i = 0; i < count; ++i)
            {
                if (refs[i]) handles[i].DangerousRelease();
                refs[i] = false;
                handles[i] = null;
            }
            count = 0;
        }
    }
}
