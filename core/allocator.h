// The caller's allocator, as the core sees it (the C layer fills it in;
// malloc/free when the caller gives none).
#pragma once

#include <stddef.h>

namespace mfp::core {

struct Allocator {
  void *(*alloc)(size_t size, size_t align, void *user);
  void (*free)(void *ptr, size_t size, void *user);
  void *user;

  template <typename T>
  T *allocate_array(size_t count) const {
    return (T *)alloc(sizeof(T) * count, alignof(T), user);
  }
  template <typename T>
  void free_array(T *p, size_t count) const {
    if (p) free(p, sizeof(T) * count, user);
  }
};

// malloc/free with the requested alignment.
Allocator default_allocator();

}  // namespace mfp::core
