#pragma once
/// Range validation derived from a struct's visit(): every number it declares must lie in its
/// declared Range. Cross-field rules stay in the struct's validate(), as code.
///
///   if (auto error = check_fields(parameters, "controller")) return error->message();

#include <optional>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"

namespace seaforce {

/// Calls visit() on a const struct. The visitors of this library that go through here only read.
template <class T, class V>
void visit_fields(const T& object, V& visitor) {
  const_cast<T&>(object).visit(visitor);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

/// The visitor behind check_fields(): records the first declared number out of its range.
class RangeChecker {
 public:
  explicit RangeChecker(std::string_view prefix) : prefix_(prefix) {}

  void field(std::string_view name, double& value, const FieldSpec& spec);
  void field(std::string_view, bool&, const FieldSpec&) noexcept {}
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
