#include "controller_fields.hpp"

#include <algorithm>

#include "scalar_text.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce::config_detail {

namespace {

constexpr std::string_view kPrefix = "controller.";

std::vector<FieldValue> fields_of(ControllerKind kind) {
  return std::visit([](const auto& p) { return field_values(p); }, controller_row(kind).preset());
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The top-level keys a kind accepts under controller: (sections once).
std::vector<std::string> keys_of(ControllerKind kind) {
  std::vector<std::string> keys{"kind"};
  for (const FieldValue& f : fields_of(kind)) {
    std::string key = f.path.substr(0, f.path.find('.'));
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

std::vector<std::string> kinds_declaring(std::string_view field) {
  std::vector<std::string> kinds;
  for (const ControllerRow& row : kControllerRegistry) {
    for (const FieldValue& f : fields_of(row.kind)) {
      if (f.path == field) kinds.emplace_back(row.name);
    }
  }
  return kinds;
}

// One law field: reads and writes the active law's member through its visit().
FieldInfo law_field(const FieldValue& field) {
  const std::string path = std::string(kPrefix) + field.path;
  const std::string sub = field.path;
  const bool is_flag = std::holds_alternative<bool>(field.value);
  const bool automatic = !is_flag && field.spec.range.automatic;
  FieldInfo f;
  f.path = path;
  f.type = is_flag     ? FieldType::kBoolean
           : automatic ? FieldType::kNumberOrAuto
                       : FieldType::kNumber;
  f.unit = std::string(field.spec.unit);
  f.description = std::string(field.spec.doc);
  f.allowed = is_flag ? "true, false" : to_string(field.spec.range);
  f.range = field.spec.range;
  f.kinds = kinds_declaring(sub);
  f.get = [path, sub, automatic](const Scenario& s) -> std::string {
    if (const double* x = find_number(s.controller, sub)) {
      return automatic ? format_number_or_auto(*x) : format_double(*x);
    }
    if (const bool* b = find_flag(s.controller, sub)) return *b ? "true" : "false";
    throw ConfigError(not_a_field_of_kind(path, s.controller.kind()));
  };
  const std::string unit = f.unit;
  f.set = [path, sub, automatic, unit](Scenario& s, std::string_view text) {
    if (double* x = find_number(s.controller, sub)) {
      *x = automatic ? parse_number_or_auto(path, text, unit) : parse_number(path, text, unit);
    } else if (bool* b = find_flag(s.controller, sub)) {
      *b = parse_boolean(path, text);
    } else {
      throw ConfigError(not_a_field_of_kind(path, s.controller.kind()));
    }
  };
  return f;
}

FieldInfo kind_field() {
  FieldInfo f;
  f.path = "controller.kind";
  f.type = FieldType::kEnum;
  for (const ControllerRow& row : kControllerRegistry) f.choices.emplace_back(row.name);
  f.allowed = join(f.choices);
  f.description = "the control law (`seaforce controllers`); set first: it decides the fields";
  f.get = [](const Scenario& s) { return std::string(to_string(s.controller.kind())); };
  f.set = [choices = f.choices](Scenario& s, std::string_view text) {
    const std::size_t index = parse_choice("controller.kind", text, choices);
    s.controller.set_kind(kControllerRegistry[index].kind);
  };
  return f;
}

}  // namespace

std::string not_a_field_of_kind(std::string_view path, ControllerKind kind) {
  const std::string_view sub =
      path.starts_with(kPrefix) ? path.substr(kPrefix.size()) : std::string_view(path);
  std::string message = std::string(path) + " is not a field of controller kind '" +
                        std::string(to_string(kind)) + "'";
  const std::vector<std::string> users = kinds_declaring(sub);
  message += users.empty() ? " (" : " (it is used by " + join(users) + "; ";
  return message + std::string(to_string(kind)) + " accepts: " + join(keys_of(kind)) + ")";
}

std::vector<FieldInfo> controller_fields() {
  // The union of every kind's fields, a field first met placed after the field that precedes
  // it in that kind's declaration, so that related fields stay together.
  std::vector<FieldValue> order;
  for (const ControllerRow& row : kControllerRegistry) {
    std::size_t at = 0;
    for (const FieldValue& f : fields_of(row.kind)) {
      const auto found = std::find_if(order.begin(), order.end(),
                                      [&](const FieldValue& o) { return o.path == f.path; });
      if (found != order.end()) {
        at = static_cast<std::size_t>(found - order.begin()) + 1;
      } else {
        order.insert(order.begin() + static_cast<std::ptrdiff_t>(at), f);
        ++at;
      }
    }
  }
  std::vector<FieldInfo> rows{kind_field()};
  for (const FieldValue& f : order) rows.push_back(law_field(f));
  return rows;
}

}  // namespace seaforce::config_detail
