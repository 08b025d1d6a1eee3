using System;

namespace Mfp
{
    /// <summary>Marks a static method that native code calls through a delegate. IL2CPP (Unity's
    /// ahead-of-time compiler) and Xamarin look this attribute up by name, in any namespace, to
    /// generate the reverse P/Invoke wrapper; elsewhere it does nothing.</summary>
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class MonoPInvokeCallbackAttribute : Attribute
    {
        /// <summary>The delegate type native code calls the method as.</summary>
        public MonoPInvokeCallbackAttribute(Type delegateType) { DelegateType = delegateType; }

        /// <summary>The delegate type native code calls the method as.</summary>
        public Type DelegateType { get; private set; }
    }
}
