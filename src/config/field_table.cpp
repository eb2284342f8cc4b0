#include "seaforce/config/field_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "controller_fields.hpp"
#include "edit_distance.hpp"
#include "scalar_text.hpp"
#include "seaforce/core/assert.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

std::string_view to_string(FieldType type) noexcept {
  switch (type) {
    case FieldType::kNumber:
      return "number";
    case FieldType::kNumberOrAuto:
      return "number or auto";
    case FieldType::kInteger:
      return "integer";
    case FieldType::kUnsigned:
      return "unsigned integer";
    case FieldType::kBoolean:
      return "boolean";
    case FieldType::kEnum:
      return "enum";
    case FieldType::kString:
      return "string";
  }
  return "?";
}

namespace {

using config_detail::format_double;
using config_detail::format_number_or_auto;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The scenario's member of type M declared at path: the table reaches every field through
// Scenario::visit(), so a row's key is its declaration's name by construction.
template <class M, class S>
auto& member_at(S& scenario, const std::string& path) {
  using Member = std::conditional_t<std::is_const_v<S>, const M, M>;
  Member* member = find_member<M>(const_cast<Scenario&>(scenario), path);  // NOLINT: only read
  SEAFORCE_DEMAND(member != nullptr, "the field table's path is declared");
  return *member;
}

// One row from one declaration: the type, the allowed values and the text conversions follow
// from the member's C++ type and its FieldSpec.
template <class M>
FieldInfo declared_row(const std::string& path, const FieldSpec& spec) {
  FieldInfo f;
  f.path = path;
  f.unit = std::string(spec.unit);
  f.description = std::string(spec.doc);
  f.range = spec.range;
  const std::string unit = f.unit;
  if constexpr (std::is_same_v<M, double>) {
    const bool automatic = spec.range.automatic;
    f.type = automatic ? FieldType::kNumberOrAuto : FieldType::kNumber;
    f.allowed = to_string(spec.range);
    f.get = [path, automatic](const Scenario& s) {
      const double x = member_at<double>(s, path);
      return automatic ? format_number_or_auto(x) : format_double(x);
    };
    f.set = [path, unit, automatic](Scenario& s, std::string_view text) {
      member_at<double>(s, path) = automatic ? config_detail::parse_number_or_auto(path, text, unit)
                                             : config_detail::parse_number(path, text, unit);
    };
  } else if constexpr (std::is_same_v<M, bool>) {
    f.type = FieldType::kBoolean;
    f.allowed = "true, false";
    f.get = [path](const Scenario& s) {
      return std::string(member_at<bool>(s, path) ? "true" : "false");
    };
    f.set = [path](Scenario& s, std::string_view text) {
      member_at<bool>(s, path) = config_detail::parse_boolean(path, text);
    };
  } else if constexpr (std::is_same_v<M, std::uint64_t>) {
    f.type = FieldType::kUnsigned;
    f.allowed = "[0, 2^64 - 1]";
    f.get = [path](const Scenario& s) { return std::to_string(member_at<M>(s, path)); };
    f.set = [path](Scenario& s, std::string_view text) {
      member_at<M>(s, path) = config_detail::parse_unsigned(path, text);
    };
  } else if constexpr (kIsIntegerField<M>) {
    f.type = FieldType::kInteger;
    f.allowed = to_string(spec.range, true);
    f.get = [path](const Scenario& s) { return std::to_string(member_at<M>(s, path)); };
    f.set = [path](Scenario& s, std::string_view text) {
      const long long value = config_detail::parse_integer(path, text);
      if (value < std::numeric_limits<M>::min() || value > std::numeric_limits<M>::max()) {
        throw ConfigError(path + " = " + config_detail::quoted(text) +
                          " is too large: expected an integer in [" +
                          std::to_string(std::numeric_limits<M>::min()) + ", " +
                          std::to_string(std::numeric_limits<M>::max()) + "]");
      }
      member_at<M>(s, path) = static_cast<M>(value);
    };
  } else if constexpr (NamedEnum<M>) {
    f.type = FieldType::kEnum;
    for (const std::string_view name : choices_of<M>()) f.choices.emplace_back(name);
    f.allowed = join(f.choices);
    f.get = [path](const Scenario& s) {
      const M value = member_at<M>(s, path);
      const auto name = choice_name(value);
      return name ? std::string(*name)
                  : "invalid(" + std::to_string(static_cast<long long>(value)) + ")";
    };
    f.set = [path, choices = f.choices](Scenario& s, std::string_view text) {
      member_at<M>(s, path) = static_cast<M>(config_detail::parse_choice(path, text, choices));
    };
  } else {
    static_assert(std::is_same_v<M, std::string>,
                  "a field is a number, flag, integer, enum or text");
    f.type = FieldType::kString;
    f.allowed = "any text";
    f.get = [path](const Scenario& s) { return member_at<std::string>(s, path); };
    f.set = [path](Scenario& s, std::string_view text) {
      member_at<std::string>(s, path) = std::string(text);
    };
  }
  return f;
}

// Walks Scenario::visit() of a default scenario and makes a row of every declaration; the
// controller section, whose fields depend on the kind, is the union of every kind's law
// (controller_fields.cpp).
class TableBuilder {
 public:
  template <class M>
  void field(std::string_view name, M&, const FieldSpec& spec) {
    rows.push_back(declared_row<M>(path(name), spec));
  }
  template <class S>
  void section(std::string_view name, S& nested) {
    if constexpr (std::is_same_v<S, ControllerConfig>) {
      for (FieldInfo& f : config_detail::controller_fields()) rows.push_back(std::move(f));
    } else {
      const std::string outer = prefix_;
      prefix_ = path(name);
      nested.visit(*this);
      prefix_ = outer;
    }
  }

  std::vector<FieldInfo> rows;

 private:
  [[nodiscard]] std::string path(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  std::string prefix_;
};

std::vector<FieldInfo> make_table() {
  Scenario defaults;
  TableBuilder builder;
  defaults.visit(builder);
  return std::move(builder.rows);
}

std::vector<std::string> make_sections(const std::vector<FieldInfo>& fields) {
  std::vector<std::string> sections;
  for (const FieldInfo& f : fields) {
    for (std::size_t dot = f.path.find('.'); dot != std::string::npos;
         dot = f.path.find('.', dot + 1)) {
      std::string section = f.path.substr(0, dot);
      if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
        sections.push_back(std::move(section));
      }
    }
  }
  return sections;
}

std::string_view parent_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : path.substr(0, dot);
}

std::string_view leaf_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

}  // namespace

std::vector<std::string> section_keys(std::string_view section) {
  const std::string prefix = section.empty() ? "" : std::string(section) + ".";
  std::vector<std::string> keys;
  for (const FieldInfo& f : scenario_fields()) {
    if (f.path.rfind(prefix, 0) != 0) continue;
    const std::string rest = f.path.substr(prefix.size());
    std::string key = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

const std::vector<FieldInfo>& scenario_fields() {
  static const std::vector<FieldInfo> table = make_table();
  return table;
}

const std::vector<std::string>& scenario_sections() {
  static const std::vector<std::string> sections = make_sections(scenario_fields());
  return sections;
}

const FieldInfo* find_field(std::string_view path) noexcept {
  for (const FieldInfo& f : scenario_fields()) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

std::string unknown_key_message(std::string_view path) {
  std::string message = "unknown key '" + std::string(path) + "'";
  const std::string_view section = parent_of(path);
  const std::string_view leaf = leaf_of(path);
  const std::string prefix = section.empty() ? "" : std::string(section) + ".";
  const std::vector<std::string> siblings = section_keys(section);

  // 1. A typo of a key of the same section.
  if (const auto near = config_detail::closest_name(leaf, siblings)) {
    return message + " (did you mean '" + prefix + *near + "'?)";
  }
  // 2. A right key in the wrong section ("plant.switching_gain"), or a typo of a whole path.
  std::vector<std::string> paths;
  for (const std::string& s : scenario_sections()) paths.push_back(s);
  for (const FieldInfo& f : scenario_fields()) paths.push_back(f.path);
  for (const std::string& p : paths) {
    if (leaf_of(p) == leaf) return message + " (did you mean '" + p + "'?)";
  }
  if (const auto near = config_detail::closest_name(path, paths)) {
    return message + " (did you mean '" + *near + "'?)";
  }
  // 3. Nothing close: say what the section holds.
  if (siblings.empty()) return message;
  return message + " (" + (section.empty() ? std::string("the top level") : std::string(section)) +
         " has: " + join(siblings) + ")";
}

bool field_applies(const FieldInfo& field, const Scenario& scenario) {
  if (field.kinds.empty()) return true;
  const std::string_view kind = to_string(scenario.controller.kind());
  return std::find(field.kinds.begin(), field.kinds.end(), kind) != field.kinds.end();
}

Scenario default_scenario_for(const FieldInfo& field) {
  Scenario s;
  if (!field_applies(field, s)) {
    s.controller = ControllerConfig(*parse_controller_kind(field.kinds.front()));
  }
  return s;
}

std::string FieldInfo::default_value() const { return get(default_scenario_for(*this)); }

void set_field(Scenario& scenario, std::string_view path, std::string_view value) {
  const FieldInfo* field = find_field(path);
  if (field == nullptr) {
    const bool is_section = std::find(scenario_sections().begin(), scenario_sections().end(),
                                      path) != scenario_sections().end();
    if (is_section) {
      throw ConfigError(std::string("'").append(path) + "' is a section, not a field: set one of " +
                        std::string(path) + "." + join(section_keys(path)));
    }
    throw ConfigError(unknown_key_message(path));
  }
  field->set(scenario, value);
}

std::string get_field(const Scenario& scenario, std::string_view path) {
  const FieldInfo* field = find_field(path);
  if (field == nullptr) throw ConfigError(unknown_key_message(path));
  return field->get(scenario);
}

double get_number_field(const Scenario& scenario, std::string_view path) {
  const std::string text = get_field(scenario, path);
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return kNaN;
}

bool same_fields(const Scenario& a, const Scenario& b) {
  if (a.controller.kind() != b.controller.kind()) return false;
  return std::all_of(scenario_fields().begin(), scenario_fields().end(), [&](const FieldInfo& f) {
    return !field_applies(f, a) || f.get(a) == f.get(b);
  });
}

}  // namespace seaforce
