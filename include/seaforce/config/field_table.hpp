#pragma once
/// The one table of every configurable field of a seaforce::Scenario. It drives the YAML loader,
/// `--set dotted.key=value` overrides, error messages, writing the effective configuration back
/// out, the generated docs/configuration.md and the Python bindings (dict <-> Scenario).
///
/// Every row is derived from the declarations of Scenario::visit() and the sections' visit()
/// (core/field_spec.hpp): name, type, unit, description and range are written once, there.
/// Paths are the struct layout with the C++ field names: `plant.spring_stiffness` is
/// Scenario::plant.spring_stiffness. Under `controller.` they are the names the chosen kind's
/// law declares in its Parameters::visit() (`controller.switching_gain` is
/// SlidingModeController::Parameters::switching_gain); a key of another kind's law is refused.
/// Values cross the table as text, exactly as they are written in a YAML file: numbers in shortest
/// round-trip form, enums as lowercase snake names, booleans as true/false, `auto` for a surface
/// gain derived from the nominal model (NaN in the struct).
///
///   for (const FieldInfo& f : scenario_fields()) std::cout << f.path << " = " << f.get(s);
///   set_field(s, "controller.kind", "ilar");          // throws ConfigError on a bad value
///   std::string k = get_field(s, "plant.spring_stiffness");  // "1.04"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce {

enum class FieldType {
  kNumber,        ///< a finite double
  kNumberOrAuto,  ///< a finite double, or `auto` (NaN in the struct: derived at configure time)
  kInteger,       ///< a signed integer
  kUnsigned,      ///< an unsigned 64-bit integer (seeds)
  kBoolean,       ///< true or false
  kEnum,          ///< one of FieldInfo::choices
  kString,        ///< free text
};

/// "number", "number or auto", "integer", "unsigned integer", "boolean", "enum", "string".
[[nodiscard]] std::string_view to_string(FieldType type) noexcept;

struct FieldInfo {
  std::string path;  ///< dotted path, e.g. "plant.spring_stiffness"
  FieldType type = FieldType::kNumber;
  std::string unit;         ///< e.g. "Nm/rad"; empty when the field has no unit
  std::string description;  ///< one line, for docs and `--help`
  /// Allowed range or values as documentation, e.g. "(0, 1e+06]" or "sine, step, square":
  /// the text of the declared range (or the enum's names).
  std::string allowed;
  /// The declared range of a number or an integer, as Scenario::field_error() enforces it;
  /// unbounded for the other types. Bounds a cross-field rule adds (a release time within the
  /// run) are in the description.
  Range range;
  std::vector<std::string> choices;  ///< the allowed names of an enum, in declaration order
  /// For a field of a controller law: the controller kinds whose law declares it (the others
  /// refuse it, naming the key and the kind). Empty: every scenario has the field.
  std::vector<std::string> kinds;
  /// The value as text (the form set() accepts back).
  std::function<std::string(const Scenario&)> get;
  /// Parses text and assigns the field; throws ConfigError naming the path, the value and what
  /// was expected (type and syntax only: ranges are Scenario::validate()'s job).
  std::function<void(Scenario&, std::string_view)> set;

  /// The value of this field in a default-constructed Scenario; for a field the default
  /// controller kind does not declare, in the preset of the first kind that does.
  [[nodiscard]] std::string default_value() const;
};

/// Whether the scenario has this field: always, but for a controller field whose kind's law
/// does not declare it. get() and set() throw ConfigError on a field that does not apply.
[[nodiscard]] bool field_applies(const FieldInfo& field, const Scenario& scenario);

/// The default Scenario, with the controller kind set to the first kind that declares the field
/// when the default kind does not: a scenario in which get() and set() work.
[[nodiscard]] Scenario default_scenario_for(const FieldInfo& field);

/// How a value was written: plain (a YAML scalar without quotes, a Python number or bool), or as
/// text (a quoted YAML scalar, a Python str).
enum class ValueForm { kPlain, kText };

/// What a field accepts, for messages: "expected a number [Nm/rad]", "expected one of sine, ...".
[[nodiscard]] std::string expected_value(const FieldInfo& field);

/// The one rule on how values are written, shared by the YAML loader and the Python bindings: a
/// number, an integer or a boolean written as text (`"0.5"` in YAML, "0.5" in Python) is an
/// error, not converted; `auto` may be text, since Python can only write it so. Throws
/// ConfigError "<path> = '0.5' is text (quoted in YAML, a str in Python): expected a number
/// [Nm/rad]; write it without quotes".
void check_value_form(const FieldInfo& field, std::string_view value, ValueForm form);

/// Every field, in the order of the structs (the order of to_yaml() and the docs).
[[nodiscard]] const std::vector<FieldInfo>& scenario_fields();

/// The field with this path, or nullptr.
[[nodiscard]] const FieldInfo* find_field(std::string_view path) noexcept;

/// The dotted paths of the sections that hold fields: "plant", "controller",
/// "controller.nominal", ... in table order.
[[nodiscard]] const std::vector<std::string>& scenario_sections();

/// The keys allowed directly under a section ("" = the top level): its fields and sub-sections,
/// in table order. Empty for a name that is not a section.
[[nodiscard]] std::vector<std::string> section_keys(std::string_view section);

/// Sets one field from text; throws ConfigError for an unknown path (with the closest name as a
/// suggestion) or a value of the wrong type.
void set_field(Scenario& scenario, std::string_view path, std::string_view value);

/// One field as text; throws ConfigError for an unknown path.
[[nodiscard]] std::string get_field(const Scenario& scenario, std::string_view path);

/// A numeric field's value; NaN for `auto` (a surface gain derived at configure time) or any
/// other text that is not a whole number. Throws ConfigError for an unknown path.
[[nodiscard]] double get_number_field(const Scenario& scenario, std::string_view path);

/// "unknown key 'plant.spring_stifness' (did you mean 'plant.spring_stiffness'?)", or with the
/// keys of the section listed when nothing is close. Used by every layer that meets a bad key.
[[nodiscard]] std::string unknown_key_message(std::string_view path);

/// True when every field of a and b has the same text form (the table's notion of equality:
/// NaN equals NaN, as `auto` does).
[[nodiscard]] bool same_fields(const Scenario& a, const Scenario& b);

}  // namespace seaforce
