#pragma once
/// The text side of a real-time settings struct, derived from its visit() with the same
/// declarations (core/field_spec.hpp: unit, range, doc, CLI flag) and the same walk as every
/// parameter struct of the library: set one field from text, and list every field with its
/// value and declaration. Ranges are checked by core's check_fields(). Member types: double,
/// int, std::uint32_t, std::uint16_t, bool, and enums that provide, found by argument-dependent
/// lookup, `to_string(E)`, `bool parse_setting(std::string_view, E&)` (which may accept
/// aliases) and `std::string_view setting_choices(E)`.
///
///   set_setting(config, "supervisor", "missing_limit", "7");   // throws ConfigError
///   for (const SettingValue& s : setting_values(config)) std::cout << s.path << " = " << s.text;
///   if (auto e = check_fields(config, "supervisor")) throw ConfigError(e->message());

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce::rt {

/// One declared field: its dotted path below the struct, its value as text and its declaration.
struct SettingValue {
  std::string path;
  std::string text;
  FieldSpec spec;
  std::string type;  ///< "number", "integer", "boolean" or "one of a, b"
};

namespace settings_detail {

/// Text form of every supported member type, and back. parse() throws ConfigError naming path.
std::string format(double value);
std::string format(long long value);
double parse_number(std::string_view path, std::string_view text);
long long parse_integer(std::string_view path, std::string_view text, long long lo, long long hi);
bool parse_boolean(std::string_view path, std::string_view text);
[[noreturn]] void bad_choice(std::string_view path, std::string_view text,
                             std::string_view choices);
[[noreturn]] void unknown_key(std::string_view path, const std::vector<std::string>& known);

template <class T>
std::string to_text(const T& member) {
  if constexpr (std::is_same_v<T, bool>) {
    return member ? "true" : "false";
  } else if constexpr (kIsIntegerField<T>) {
    return format(static_cast<long long>(member));
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(to_string(member));
  } else {
    return format(static_cast<double>(member));
  }
}

template <class T>
void from_text(std::string_view path, std::string_view text, T& member) {
  if constexpr (std::is_same_v<T, bool>) {
    member = parse_boolean(path, text);
  } else if constexpr (kIsIntegerField<T>) {
    member = static_cast<T>(
        parse_integer(path, text, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
  } else if constexpr (std::is_enum_v<T>) {
    if (!parse_setting(text, member)) bad_choice(path, text, setting_choices(member));
  } else {
    member = static_cast<T>(parse_number(path, text));
  }
}

template <class T>
std::string type_name(const T& member) {
  if constexpr (std::is_same_v<T, bool>) {
    return "boolean";
  } else if constexpr (kIsIntegerField<T>) {
    return "integer";
  } else if constexpr (std::is_enum_v<T>) {
    return "one of " + std::string(setting_choices(member));
  } else {
    return "number";
  }
}

inline std::string joined(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

}  // namespace settings_detail

/// Every declared field of object, in declaration order.
template <class T>
[[nodiscard]] std::vector<SettingValue> setting_values(const T& object) {
  std::vector<SettingValue> values;
  walk_fields(object, [&](const std::string& path, auto& member, const FieldSpec& s) {
    values.push_back(
        {path, settings_detail::to_text(member), s, settings_detail::type_name(member)});
  });
  return values;
}

/// Sets the field at key (its path below object) from text. Throws ConfigError naming
/// "<prefix>.<key>": an unknown key (listing the known ones) or text of the wrong type. Ranges
/// are check_fields()'s.
template <class T>
void set_setting(T& object, std::string_view prefix, std::string_view key, std::string_view text) {
  bool found = false;
  std::vector<std::string> known;
  walk_fields(object, [&](const std::string& path, auto& member, const FieldSpec&) {
    known.push_back(path);
    if (path != key) return;
    found = true;
    settings_detail::from_text(settings_detail::joined(prefix, key), text, member);
  });
  if (!found) settings_detail::unknown_key(settings_detail::joined(prefix, key), known);
}

}  // namespace seaforce::rt
