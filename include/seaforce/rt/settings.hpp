#pragma once
/// Everything derived from a settings struct's visit() (rt/setting_spec.hpp): set one field from
/// text, list every field with its value and declaration, and check every number against its
/// declared range. Member types: double, int, std::uint32_t, std::uint16_t, bool, and enums
/// that provide, found by argument-dependent lookup, `to_string(E)`,
/// `bool parse_setting(std::string_view, E&)` and `std::string_view setting_choices(E)`.
///
///   set_setting(config, "supervisor", "missing_limit", "7");   // throws ConfigError
///   for (const SettingValue& s : setting_values(config)) std::cout << s.path << " = " << s.text;
///   if (auto e = check_settings(config, "supervisor")) throw ConfigError(e->message());

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "seaforce/rt/setting_spec.hpp"

namespace seaforce::rt {

/// One declared field: its dotted path below the struct, its value as text and its declaration.
struct SettingValue {
  std::string path;
  std::string text;
  SettingSpec spec;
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
constexpr bool kIsInteger = std::is_integral_v<T> && !std::is_same_v<T, bool>;

template <class T>
std::string to_text(const T& member) {
  if constexpr (std::is_same_v<T, bool>) {
    return member ? "true" : "false";
  } else if constexpr (kIsInteger<T>) {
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
  } else if constexpr (kIsInteger<T>) {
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
  } else if constexpr (kIsInteger<T>) {
    return "integer";
  } else if constexpr (std::is_enum_v<T>) {
    return "one of " + std::string(setting_choices(member));
  } else {
    return "number";
  }
}

/// Walks the declared fields with their dotted paths and calls on(path, member, spec).
template <class On>
class Walker {
 public:
  explicit Walker(On& on) : on_(on) {}
  template <class T>
  void field(std::string_view name, T& member, const SettingSpec& spec) {
    on_(path(name), member, spec);
  }
  template <class T>
  void section(std::string_view name, T& nested) {
    const std::string outer = prefix_;
    prefix_ = path(name);
    nested.visit(*this);
    prefix_ = outer;
  }

 private:
  [[nodiscard]] std::string path(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  On& on_;
  std::string prefix_;
};

template <class T, class On>
void walk(const T& object, On on) {
  Walker<On> walker(on);
  // visit() takes members by reference to serve setters too; the walks through here only read.
  const_cast<T&>(object).visit(walker);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

inline std::string joined(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

}  // namespace settings_detail

/// Every declared field of object, in declaration order.
template <class T>
[[nodiscard]] std::vector<SettingValue> setting_values(const T& object) {
  std::vector<SettingValue> values;
  settings_detail::walk(object, [&](const std::string& path, auto& member, const SettingSpec& s) {
    values.push_back(
        {path, settings_detail::to_text(member), s, settings_detail::type_name(member)});
  });
  return values;
}

/// Sets the field at key (its path below object) from text. Throws ConfigError naming
/// "<prefix>.<key>": an unknown key (listing the known ones) or text of the wrong type. Ranges
/// are check_settings()'s.
template <class T>
void set_setting(T& object, std::string_view prefix, std::string_view key, std::string_view text) {
  bool found = false;
  std::vector<std::string> known;
  settings_detail::walk(object, [&](const std::string& path, auto& member, const SettingSpec&) {
    known.push_back(path);
    if (path != key) return;
    found = true;
    using Member = std::remove_cvref_t<decltype(member)>;
    settings_detail::from_text(settings_detail::joined(prefix, key), text,
                               const_cast<Member&>(member));  // NOLINT: object is not const
  });
  if (!found) settings_detail::unknown_key(settings_detail::joined(prefix, key), known);
}

/// The first number of object outside its declared range, named "<prefix>.<path>".
template <class T>
[[nodiscard]] std::optional<SettingError> check_settings(const T& object, std::string_view prefix) {
  std::optional<SettingError> error;
  settings_detail::walk(object, [&](const std::string& path, auto& member, const SettingSpec& s) {
    using Member = std::remove_cvref_t<decltype(member)>;
    if constexpr (!std::is_same_v<Member, bool> && !std::is_enum_v<Member>) {
      if (error || s.range.contains(static_cast<double>(member))) return;
      error = SettingError{settings_detail::joined(prefix, path), settings_detail::to_text(member),
                           to_string(s.range, settings_detail::kIsInteger<Member>),
                           std::string(s.unit)};
    }
  });
  return error;
}

}  // namespace seaforce::rt
