#pragma once
/// The names of an enum field's values, declared once beside the enum:
///
///   enum class ReferenceKind : std::uint8_t { kSine, kStep };
///   inline constexpr std::array<std::string_view, 2> kReferenceKindNames = {"sine", "step"};
///   constexpr std::span<const std::string_view> field_choices(ReferenceKind) noexcept {
///     return kReferenceKindNames;
///   }
///
/// The enumerators are dense from 0, so a value's name is the entry at its index. The checks,
/// the field table (YAML, `--set`, docs) and Python read these names through the helpers below.

#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace seaforce {

/// An enum whose value names field_choices() declares (found by argument-dependent lookup).
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { field_choices(e) } -> std::convertible_to<std::span<const std::string_view>>;
};

/// The names of E's values, in enumerator order.
template <NamedEnum E>
[[nodiscard]] constexpr std::span<const std::string_view> choices_of() noexcept {
  return field_choices(E{});
}

/// The name of value, or nullopt for a value that is not an enumerator.
template <NamedEnum E>
[[nodiscard]] constexpr std::optional<std::string_view> choice_name(E value) noexcept {
  const auto names = choices_of<E>();
  const auto index = static_cast<std::size_t>(value);
  if (index >= names.size()) return std::nullopt;
  return names[index];
}

/// The value named name, or nullopt.
template <NamedEnum E>
[[nodiscard]] constexpr std::optional<E> choice_value(std::string_view name) noexcept {
  const auto names = choices_of<E>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<E>(i);
  }
  return std::nullopt;
}

/// "sine, step, square": the names as messages and docs list them.
[[nodiscard]] std::string joined_choices(std::span<const std::string_view> names);

}  // namespace seaforce
