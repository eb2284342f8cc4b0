#pragma once
/// Range validation derived from a struct's visit(): every number and integer it declares must
/// lie in its declared Range, every enum be one of its named values. Cross-field rules stay in
/// the struct's own check, as code.
///
///   if (auto error = check_fields(parameters, "controller")) return error->message();

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "seaforce/core/field_choices.hpp"
#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"

namespace seaforce {

/// Calls visit() on a const struct. The visitors of this library that go through here only read.
template <class T, class V>
void visit_fields(const T& object, V& visitor) {
  const_cast<T&>(object).visit(visitor);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

/// An integer member of a declaration (bool is a flag, not an integer).
template <class T>
inline constexpr bool kIsIntegerField = std::is_integral_v<T> && !std::is_same_v<T, bool>;

/// The visitor behind check_fields(): records the first declared value out of its range.
class RangeChecker {
 public:
  explicit RangeChecker(std::string_view prefix) : prefix_(prefix) {}

  template <class T>
  void field(std::string_view name, T& value, const FieldSpec& spec) {
    if (error_) return;
    if constexpr (kIsIntegerField<T>) {
      check_integer(name, static_cast<long double>(value), spec);
    } else if constexpr (std::is_floating_point_v<T>) {
      check_number(name, static_cast<double>(value), spec);
    } else if constexpr (NamedEnum<T>) {
      if (!choice_name(value)) {
        error_ = ValidationError{path(name), std::to_string(static_cast<long long>(value)),
                                 joined_choices(choices_of<T>()), ""};
      }
    }
    // bool, std::string and enums without named values have no range.
  }
  template <class T>
  void section(std::string_view name, T& nested) {
    const std::string outer = prefix_;
    prefix_ = path(name);
    nested.visit(*this);
    prefix_ = outer;
  }

  [[nodiscard]] const std::optional<ValidationError>& error() const noexcept { return error_; }

 private:
  [[nodiscard]] std::string path(std::string_view name) const;
  void check_number(std::string_view name, double value, const FieldSpec& spec);
  void check_integer(std::string_view name, long double value, const FieldSpec& spec);

  std::string prefix_;
  std::optional<ValidationError> error_;
};

/// The first field of object (named prefix.field) outside its declared range, if any.
template <class T>
[[nodiscard]] std::optional<ValidationError> check_fields(const T& object,
                                                          std::string_view prefix) {
  RangeChecker checker(prefix);
  visit_fields(object, checker);
  return checker.error();
}

}  // namespace seaforce
