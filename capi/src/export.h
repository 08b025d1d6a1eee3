// Marks the C ABI's functions for export; everything else is hidden
// (-fvisibility=hidden, and on ELF the version script exports mfp_* only).
// MFP_API (mfp.h) is dllexport when building mfp.dll, default visibility elsewhere.
#pragma once

#ifndef MFP_EXPORTS
#error "the library is built with -DMFP_EXPORTS (and -DMFP_DLL for mfp.dll): see MFP_API in mfp.h"
#endif

#include "mfp.h"

#define MFP_EXPORT extern "C" MFP_API
