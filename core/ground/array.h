// A growable array of trivially copyable values in the caller's allocator.
// Growth is geometric; reserve() either succeeds or leaves the array as it was.
#pragma once

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "allocator.h"

namespace mfp::core {

template <typename T>
struct Array {
  T *data;
  size_t size;
  size_t capacity;

  bool reserve(const Allocator &a, size_t n) {
    if (n <= capacity) return true;
    size_t grown = capacity < 4 ? 8 : capacity * 2;
    if (capacity > SIZE_MAX / 2) grown = SIZE_MAX;
    if (grown < n) grown = n;
    if (grown > SIZE_MAX / sizeof(T)) return false;
    T *p = a.allocate_array<T>(grown);
    if (!p) return false;
    if (size) memcpy((void *)p, (const void *)data, size * sizeof(T));
    a.free_array(data, capacity);
    data = p;
    capacity = grown;
    return true;
  }

  // Only after reserve(size + 1) succeeded.
  void push(const T &v) { data[size++] = v; }

  void release(const Allocator &a) {
    a.free_array(data, capacity);
    data = nullptr;
    size = capacity = 0;
  }
};

}  // namespace mfp::core
