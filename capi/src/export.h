// Marks the C ABI's functions for export; everything else is hidden
// (-fvisibility=hidden, and the version script exports mfp_* only).
#pragma once

#define MFP_EXPORT extern "C" __attribute__((visibility("default")))
