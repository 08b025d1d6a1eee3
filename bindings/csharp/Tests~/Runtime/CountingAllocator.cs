using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;

namespace Mfp.Tests
{
    /// <summary>An mfp_allocator over Marshal.AllocHGlobal that counts live blocks and catches a
    /// free of a block it does not own (a double free) or with the wrong size.</summary>
    public static class CountingAllocator
    {
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        private delegate IntPtr AllocFn(UIntPtr size, UIntPtr align, IntPtr user);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        private delegate void FreeFn(IntPtr ptr, UIntPtr size, IntPtr user);

        // Static, so the function pointers stay valid for the whole run.
        private static readonly AllocFn AllocDelegate = Alloc;
        private static readonly FreeFn FreeDelegate = Free;
        // aligned pointer -> (raw block, size)
        private static readonly Dictionary<IntPtr, KeyValuePair<IntPtr, ulong>> blocks = new Dictionary<IntPtr, KeyValuePair<IntPtr, ulong>>();

        /// <summary>Blocks allocated and not yet freed.</summary>
        public static int Live { get { lock (blocks) return blocks.Count; } }
        /// <summary>Frees of unknown pointers or with the wrong size.</summary>
        public static int BadFrees;
        /// <summary>Allocations so far.</summary>
        public static int Allocations;

        /// <summary>The allocator to pass to Context and Ground.</summary>
        public static NativeAllocator Native
        {
            get
            {
                NativeAllocator a;
                a.Alloc = Marshal.GetFunctionPointerForDelegate(AllocDelegate);
                a.Free = Marshal.GetFunctionPointerForDelegate(FreeDelegate);
                a.User = new IntPtr(0x1234);
                return a;
            }
        }

        [MonoPInvokeCallback(typeof(AllocFn))]
        private static IntPtr Alloc(UIntPtr size, UIntPtr align, IntPtr user)
        {
            try
            {
                ulong a = Math.Max(align.ToUInt64(), 1);
                IntPtr raw = Marshal.AllocHGlobal((IntPtr)(long)(size.ToUInt64() + a));
                long aligned = ((long)raw + (long)a - 1) / (long)a * (long)a;
                lock (blocks)
                {
                    blocks.Add((IntPtr)aligned, new KeyValuePair<IntPtr, ulong>(raw, size.ToUInt64()));
                    Allocations++;
                }
                return (IntPtr)aligned;
            }
            catch
            {
                return IntPtr.Zero;
            }
        }

        [MonoPInvokeCallback(typeof(FreeFn))]
        private static void Free(IntPtr ptr, UIntPtr size, IntPtr user)
        {
            lock (blocks)
            {
                KeyValuePair<IntPtr, ulong> block;
                if (user != new IntPtr(0x1234) || !blocks.TryGetValue(ptr, out block) || block.Value != size.ToUInt64())
                {
                    BadFrees++;
                    return;
                }
                blocks.Remove(ptr);
                Marshal.FreeHGlobal(block.Key);
            }
        }
    }
}
