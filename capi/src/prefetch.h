// A hint that this thread is about to write memory that another thread has in its cache: the
// parallel step's workers write rays and clear hits that the calling thread read or wrote last
// (the one raycast), and without the hint each such cache line costs a round trip between the
// cores at the moment of the write. Changes no result.
#pragma once

#include <stddef.h>

#if defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
#include <intrin.h>
#endif

namespace mfp::core {

inline void prefetch_line_for_write(const void *p) {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
  // prefetchw whatever the -march: __builtin_prefetch gives a read prefetch without -mprfchw.
  __asm__ volatile("prefetchw %0" : : "m"(*static_cast<const char *>(p)));
#elif defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
  _m_prefetchw(p);
#elif defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 1, 3);
#else
  (void)p;
#endif
}

// Every cache line of [p, p + bytes).
inline void prefetch_for_write(const void *p, size_t bytes) {
  const char *at = static_cast<const char *>(p);
  for (size_t off = 0; off < bytes; off += 64) prefetch_line_for_write(at + off);
  if (bytes > 0) prefetch_line_for_write(at + bytes - 1);
}

}  // namespace mfp::core
