// Little-endian byte writing and reading, value by value: serialised state never depends on the
// host's byte order or struct layout. The writer stores each value byte by byte with shifts,
// which gcc and clang merge into plain stores; the reader loads the host's value of its width and
// swaps it on a big-endian host (little_endian). (Composed from its bytes with shifts, a load
// was left as four byte loads where a load compares saved settings field by field: the ORs
// gathering the differences hid the pattern from gcc.)
// Neither class checks bounds: a state's size follows from its limb mask alone
// (state_fields.h), so its writer and reader check it once, before the first byte.
#pragma once

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "math/quat.h"

namespace mfp::core {

// v with its bytes in little-endian order: itself on a little-endian host, reversed on a
// big-endian one (MSVC's targets are all little-endian).
template <class U>
U little_endian(U v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  U swapped = 0;
  for (int i = 0; i < (int)sizeof(U); ++i) swapped = (U)((swapped << 8) | ((v >> (8 * i)) & 0xFF));
  return swapped;
#else
  return v;
#endif
}

// Writes from out on.
class ByteWriter {
 public:
  explicit ByteWriter(uint8_t *out) : out_(out) {}
  void u8(uint8_t v) { put<1>(v); }
  void u16(uint16_t v) { put<2>(v); }
  void u32(uint32_t v) { put<4>(v); }
  void u64(uint64_t v) { put<8>(v); }
  void i32(int32_t v) { put<4>((uint32_t)v); }
  void flag(bool v) { u8(v ? 1 : 0); }
  void vec(vec3 v) { i32(v.x), i32(v.y), i32(v.z); }
  void rot(quat q) { i32(q.x), i32(q.y), i32(q.z), i32(q.w); }
  // Where the next byte goes.
  uint8_t *position() const { return out_; }

 private:
  // Byte by byte with shifts through a local array: gcc merges these into wider stores than the
  // value's own (16 bytes at a time; a store of little_endian(v) took 3% longer to save a state).
  template <int kBytes>
  void put(uint64_t v) {
    uint8_t bytes[kBytes];
    for (int i = 0; i < kBytes; ++i) bytes[i] = (uint8_t)(v >> (8 * i));
    memcpy(out_, bytes, kBytes);
    out_ += kBytes;
  }
  uint8_t *out_;
};

// Reads from data on. A flag byte other than 0 or 1 turns ok() false, so a parser can check
// once at the end.
class ByteReader {
 public:
  explicit ByteReader(const uint8_t *data) : data_(data) {}
  uint8_t u8() { return get<uint8_t>(); }
  uint16_t u16() { return get<uint16_t>(); }
  uint32_t u32() { return get<uint32_t>(); }
  uint64_t u64() { return get<uint64_t>(); }
  int32_t i32() { return (int32_t)get<uint32_t>(); }
  bool flag() {
    const uint8_t v = u8();
    ok_ &= v <= 1;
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
  void skip(size_t bytes) { data_ += bytes; }
  bool ok() const { return ok_; }
  // Where the next byte comes from.
  const uint8_t *position() const { return data_; }

 private:
  template <class U>
  U get() {
    U v;
    memcpy(&v, data_, sizeof(U));
    data_ += sizeof(U);
    return little_endian(v);
  }
  const uint8_t *data_;
  bool ok_ = true;
};

}  // namespace mfp::core
