#pragma once
/// Builds "Name(field=value, ...)" strings for __repr__, numbers in their shortest round-trip form
/// (the form the configuration messages use).

#include <string>
#include <string_view>

#include "seaforce/core/validation.hpp"

namespace seaforce::python {

class Repr {
 public:
  explicit Repr(std::string_view type) : text_(type) { text_ += '('; }
  Repr& field(std::string_view name, double value) { return raw(name, format_number(value)); }
  Repr& raw(std::string_view name, std::string_view value) {
    if (!first_) text_ += ", ";
    first_ = false;
    text_ += name;
    text_ += '=';
    text_ += value;
    return *this;
  }
  [[nodiscard]] std::string str() const { return text_ + ')'; }

 private:
  std::string text_;
  bool first_ = true;
};

}  // namespace seaforce::python
