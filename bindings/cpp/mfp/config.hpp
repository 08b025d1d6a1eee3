// mfp C++ binding: build configuration.
#ifndef MFP_CPP_CONFIG_HPP
#define MFP_CPP_CONFIG_HPP

// MFP_CPP_EXCEPTIONS: 1 when the binding may throw, which gives every fallible call a throwing form
// beside its try_ form (see result.hpp); 0 when the code is built without exceptions
// (-fno-exceptions, /EHs-c-), which leaves the try_ forms only. Detected from the compiler; define
// it to 0 before including mfp.hpp to use the try_ forms only even with exceptions on (a raycaster
// must then not throw: nothing would catch it before the C frames).
#ifndef MFP_CPP_EXCEPTIONS
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#define MFP_CPP_EXCEPTIONS 1
#else
#define MFP_CPP_EXCEPTIONS 0
#endif
#endif

#endif
