using System;
using System.Runtime.InteropServices;

namespace Mfp
{
    /// <summary>A call into mfp returned an error status.</summary>
    [Serializable]
    public class MfpException : Exception
    {
        /// <summary>The status code the C function returned.</summary>
        public Status Status { get; private set; }
        /// <summary>Its name from mfp_status_name, e.g. "MFP_ERR_RANGE".</summary>
        public string StatusName { get; private set; }
        /// <summary>The C function that failed.</summary>
        public string Function { get; private set; }

        /// <summary>An exception for status returned by function.</summary>
        public MfpException(int status, string function)
            : base(function + " failed: " + NameOf(status))
        {
            Status = (Status)status;
            StatusName = NameOf(status);
            Function = function;
        }

        /// <summary>The library's name for a status (mfp_status_name), never null.</summary>
        public static string NameOf(int status)
        {
            return Marshal.PtrToStringAnsi(Native.mfp_status_name(status)) ?? "MFP_ERR_UNKNOWN";
        }

        /// <summary>Throws for any status but MFP_OK.</summary>
        public static void Check(int status, string function)
        {
            if (status != Native.MFP_OK) throw new MfpException(status, function);
        }
    }

    /// <summary>The loaded native library does not match the binding: a different major version, or
    /// a struct whose size differs from the binding's.</summary>
    [Serializable]
    public class MfpAbiException : Exception
    {
        /// <summary>An exception with this explanation.</summary>
        public MfpAbiException(string message) : base(message) { }
    }
}
