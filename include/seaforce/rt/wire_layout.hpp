#pragma once
/// A fixed-size datagram's byte layout, declared once as a list of fields in wire order: each
/// field's name, type, size and meaning; the offsets follow from the order. The encoder and the
/// decoder of the drive protocol (drive_protocol.cpp) take every offset from such a declaration
/// by name, checked at compile time, and docs/drive_protocol.md is generated from the same
/// declarations (drive_protocol_layout.hpp), so that the two cannot disagree.
///
///   constexpr auto kPing = make_layout({u64("time_ns", "sender's clock"), f32("value", "...")});
///   constexpr std::size_t kTimeAt = offset_of(kPing, "time_ns", WireType::kU64);  // 0

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace seaforce::rt {

enum class WireType : std::uint8_t { kU8, kU16, kU32, kU64, kF32, kBytes };

/// "u16", "f32", "u8[16]": the form of the docs' type column.
[[nodiscard]] constexpr std::string_view wire_type_name(WireType type) noexcept {
  switch (type) {
    case WireType::kU8:
      return "u8";
    case WireType::kU16:
      return "u16";
    case WireType::kU32:
      return "u32";
    case WireType::kU64:
      return "u64";
    case WireType::kF32:
      return "f32";
    case WireType::kBytes:
      return "u8[]";
  }
  return "?";
}

struct WireField {
  std::string_view name;
  WireType type = WireType::kBytes;
  std::size_t size = 0;  ///< [bytes]
  std::string_view doc;
  bool reserved = false;   ///< sent as zero; a receiver refuses a datagram where it is not
  std::size_t offset = 0;  ///< [bytes] from the start of the datagram; set by make_layout()
};

[[nodiscard]] constexpr WireField u8(std::string_view name, std::string_view doc) noexcept {
  return {name, WireType::kU8, 1, doc};
}
[[nodiscard]] constexpr WireField u16(std::string_view name, std::string_view doc) noexcept {
  return {name, WireType::kU16, 2, doc};
}
[[nodiscard]] constexpr WireField u32(std::string_view name, std::string_view doc) noexcept {
  return {name, WireType::kU32, 4, doc};
}
[[nodiscard]] constexpr WireField u64(std::string_view name, std::string_view doc) noexcept {
  return {name, WireType::kU64, 8, doc};
}
[[nodiscard]] constexpr WireField f32(std::string_view name, std::string_view doc) noexcept {
  return {name, WireType::kF32, 4, doc};
}
[[nodiscard]] constexpr WireField bytes(std::string_view name, std::size_t size,
                                        std::string_view doc) noexcept {
  return {name, WireType::kBytes, size, doc};
}
/// Zero bytes kept for later versions.
[[nodiscard]] constexpr WireField reserved(std::string_view name, std::size_t size) noexcept {
  return {name, WireType::kBytes, size, "reserved, zero", true};
}

template <std::size_t N>
struct WireLayout {
  std::array<WireField, N> fields{};
  std::size_t size = 0;  ///< [bytes]: the first offset after the last field

  /// The position of the field `name` in `fields`, N when there is none. An index rather than
  /// a pointer: GCC's sanitizers make a pointer's comparison with nullptr non-constant, and the
  /// offsets are looked up in constant expressions.
  [[nodiscard]] constexpr std::size_t index_of(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < N; ++i) {
      if (fields[i].name == name) return i;
    }
    return N;
  }
};

/// The fields in wire order, the first at `start` and each right after the one before.
template <std::size_t N>
[[nodiscard]] constexpr WireLayout<N> make_layout(const WireField (&fields)[N],
                                                  std::size_t start = 0) noexcept {
  WireLayout<N> layout;
  std::size_t at = start;
  for (std::size_t i = 0; i < N; ++i) {
    layout.fields[i] = fields[i];
    layout.fields[i].offset = at;
    at += fields[i].size;
  }
  layout.size = at;
  return layout;
}

/// The offset of the field `name`, which must exist with this type: used in constant
/// expressions, a wrong name or type is a compile error (the throw is not a constant).
template <std::size_t N>
[[nodiscard]] consteval std::size_t offset_of(const WireLayout<N>& layout, std::string_view name,
                                              WireType type) {
  const std::size_t i = layout.index_of(name);
  if (i == N || layout.fields[i].type != type) throw "no such field of that type in the layout";
  return layout.fields[i].offset;
}

}  // namespace seaforce::rt
