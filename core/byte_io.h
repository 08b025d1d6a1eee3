// Little-endian byte writing and bounds-checked reading, value by value:
// serialised state never depends on the host's byte order or struct layout.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "math/quat.h"

namespace mfp::core {

// Writes to out, or only counts when out is null.
class ByteWriter {
 public:
  explicit ByteWriter(uint8_t *out) : out_(out) {}
  void u8(uint8_t v) { put(v, 1); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void i32(int32_t v) { put((uint32_t)v, 4); }
  void flag(bool v) { u8(v ? 1 : 0); }
  void vec(vec3 v) { i32(v.x), i32(v.y), i32(v.z); }
  void rot(quat q) { i32(q.x), i32(q.y), i32(q.z), i32(q.w); }
  size_t size() const { return size_; }

 private:
  void put(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i)
      if (out_) out_[size_ + i] = (uint8_t)(v >> (8 * i));
    size_ += bytes;
  }
  uint8_t *out_;
  size_t size_ = 0;
};

// Reads until the data runs out; then ok() turns false and every read
// gives 0, so a parser can check once at the end.
class ByteReader {
 public:
  ByteReader(const uint8_t *data, size_t size) : data_(data), size_(size) {}
  uint8_t u8() { return (uint8_t)get(1); }
  uint16_t u16() { return (uint16_t)get(2); }
  uint32_t u32() { return (uint32_t)get(4); }
  uint64_t u64() { return get(8); }
  int32_t i32() { return (int32_t)(uint32_t)get(4); }
  // A byte that must be 0 or 1; anything else makes the reader fail.
  bool flag() {
    uint8_t v = u8();
    if (v > 1) ok_ = false;
    return v == 1;
  }
  vec3 vec() {
    vec3 v;
    v.x = i32(), v.y = i32(), v.z = i32();
    return v;
  }
  quat rot() {
    quat q;
    q.x = i32(), q.y = i32(), q.z = i32(), q.w = i32();
    return q;
  }
  void fail() { ok_ = false; }
  bool ok() const { return ok_; }
  bool at_end() const { return ok_ && pos_ == size_; }

 private:
  uint64_t get(int bytes) {
    if (!ok_ || size_ - pos_ < (size_t)bytes) {
      ok_ = false;
      return 0;
    }
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= (uint64_t)data_[pos_ + i] << (8 * i);
    pos_ += bytes;
    return v;
  }
  const uint8_t *data_;
  size_t size_;
  size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace mfp::core
