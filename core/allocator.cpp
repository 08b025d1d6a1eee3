#include "allocator.h"

#include <stdlib.h>
#if defined(_WIN32)
#include <malloc.h>
#endif

namespace mfp::core {
namespace {

// Aligned memory from the C runtime: posix_memalign, or on Windows (which has none, and whose
// free cannot release an over-aligned block) _aligned_malloc with its own _aligned_free.
// align is a power of two (the library asks for alignof of its types).
void *system_alloc(size_t size, size_t align, void *) {
  if (align < sizeof(void *)) align = sizeof(void *);
  if (size == 0) size = 1;
#if defined(_WIN32)
  return _aligned_malloc(size, align);
#else
  void *p = nullptr;
  if (posix_memalign(&p, align, size) != 0) return nullptr;
  return p;
#endif
}

void system_free(void *ptr, size_t, void *) {
#if defined(_WIN32)
  _aligned_free(ptr);
#else
  ::free(ptr);
#endif
}

// A constant (read-only after relocation), not a value built in .data.
constexpr Allocator kSystemAllocator = {system_alloc, system_free, nullptr};

}  // namespace

Allocator default_allocator() { return kSystemAllocator; }

}  // namespace mfp::core
