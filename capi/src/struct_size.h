// Structs that grow (mfp.h, "Conventions"): every struct with struct_size accepts any size
// from its 2.0 size up to this library's sizeof, in multiples of 4. The library reads a
// caller's struct only through its first struct_size bytes and writes an output only there.
#pragma once

#include <stddef.h>
#include <string.h>

#include <type_traits>

#include "mfp.h"

namespace mfp::core {

template <class T>
struct StructSize;  // size_2_0: the smallest struct_size accepted
template <>
struct StructSize<mfp_context_def> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_CONTEXT_DEF; };
template <>
struct StructSize<mfp_limb_def> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_LIMB_DEF; };
template <>
struct StructSize<mfp_pelvis_def> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_PELVIS_DEF; };
template <>
struct StructSize<mfp_character_def> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_CHARACTER_DEF; };
template <>
struct StructSize<mfp_frame_input> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_FRAME_INPUT; };
template <>
struct StructSize<mfp_frame_output> { static constexpr uint32_t size_2_0 = MFP_SIZE_2_0_FRAME_OUTPUT; };

template <class T>
bool is_struct_size(uint32_t size) {
  return size >= StructSize<T>::size_2_0 && size <= sizeof(T) && size % 4 == 0;
}

// Element i of an array strided by its first element's struct_size (checked already).
template <class T>
T *element(T *first, int32_t i) {
  using Byte = typename std::conditional<std::is_const<T>::value, const unsigned char, unsigned char>::type;
  return reinterpret_cast<T *>(reinterpret_cast<Byte *>(first) + (size_t)i * first->struct_size);
}

// MFP_OK when every element of the array has a valid struct_size, the first one's.
template <class T>
mfp_status check_struct_sizes(const T *first, int32_t count) {
  if (count > 0 && !is_struct_size<T>(first->struct_size)) return MFP_ERR_STRUCT_SIZE;
  for (int32_t i = 1; i < count; ++i)
    if (element(first, i)->struct_size != first->struct_size) return MFP_ERR_STRUCT_SIZE;
  return MFP_OK;
}

// The caller's input as the library's struct: `defaults`, with the caller's first struct_size
// bytes over them (struct_size valid). Returns in itself when it is full size.
template <class T>
const T *widened(const T *in, T *room, const T &defaults) {
  if (in->struct_size == sizeof(T)) return in;
  *room = defaults;
  memcpy(room, in, in->struct_size);
  room->struct_size = sizeof(T);
  return room;
}

// What an exported *_default writes: the first 2.0-size bytes of the library's defaults, and
// struct_size the 2.0 size. It is given no size, and the caller's struct may be a 2.0 one.
template <class T>
void write_defaults(const T &full, T *out) {
  memcpy(out, &full, StructSize<T>::size_2_0);
  out->struct_size = StructSize<T>::size_2_0;
}

// Writes full's first out->struct_size bytes (struct_size valid) into out, struct_size kept.
template <class T>
void write_prefix(const T &full, T *out) {
  const uint32_t size = out->struct_size;
  memcpy(out, &full, size);
  out->struct_size = size;
}

}  // namespace mfp::core
