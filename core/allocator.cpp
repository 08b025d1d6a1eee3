#include "allocator.h"

#include <stdlib.h>

namespace mfp::core {
namespace {

void *system_alloc(size_t size, size_t align, void *) {
  if (align < sizeof(void *)) align = sizeof(void *);
  void *p = nullptr;
  if (posix_memalign(&p, align, size ? size : 1) != 0) return nullptr;
  return p;
}

void system_free(void *ptr, size_t, void *) { ::free(ptr); }

// A constant (read-only after relocation), not a value built in .data.
constexpr Allocator kSystemAllocator = {system_alloc, system_free, nullptr};

}  // namespace

Allocator default_allocator() { return kSystemAllocator; }

}  // namespace mfp::core
