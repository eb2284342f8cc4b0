// The one rule on how a value is written (field_table.hpp: check_value_form), shared by the YAML
// loader and the Python bindings.

#include "scalar_text.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {

std::string expected_value(const FieldInfo& field) {
  const std::string unit = field.unit.empty() ? "" : " [" + field.unit + "]";
  switch (field.type) {
    case FieldType::kNumber:
      return "expected a number" + unit;
    case FieldType::kNumberOrAuto:
      return "expected a number" + unit + " or auto";
    case FieldType::kInteger:
      return "expected an integer";
    case FieldType::kUnsigned:
      return "expected a non-negative integer";
    case FieldType::kBoolean:
      return "expected true or false";
    case FieldType::kEnum:
      return "expected one of " + field.allowed;
    case FieldType::kString:
      return "expected text";
  }
  return "expected a value";
}

void check_value_form(const FieldInfo& field, std::string_view value, ValueForm form) {
  if (form == ValueForm::kPlain) return;
  switch (field.type) {
    case FieldType::kString:
    case FieldType::kEnum:
      return;
    case FieldType::kNumberOrAuto:
      if (value == "auto") return;
      break;
    case FieldType::kNumber:
    case FieldType::kInteger:
    case FieldType::kUnsigned:
    case FieldType::kBoolean:
      break;
  }
  throw ConfigError(field.path + " = " + config_detail::quoted(value) +
                    " is text (quoted in YAML, a str in Python): " + expected_value(field) +
                    "; write it without quotes");
}

}  // namespace seaforce
