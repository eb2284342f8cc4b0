#pragma once
/// Python values <-> the text form of the configuration field table (config/field_table.hpp), so
/// that a field reads and writes the same from a dict, an attribute and a YAML file, with the
/// same error messages as the CLI.

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::python {

/// seaforce.Section: a live view of one section of a seaforce.Scenario ("plant",
/// "controller.resonator"). Attribute reads and writes go to the scenario it belongs to.
struct ScenarioSection {
  pybind11::object owner;  ///< the seaforce.Scenario, kept alive by the view
  std::string prefix;      ///< dotted path of the section
};

/// The value of one field as a Python object: float, int, bool or str; "auto" for a surface gain
/// derived from the nominal model.
[[nodiscard]] pybind11::object field_value(const Scenario& scenario, const FieldInfo& field);
/// The text the field table parses for a Python value: numbers in shortest round-trip form,
/// booleans as true/false, None as "auto" for number-or-auto fields. A str is text, under the
/// YAML loader's rule (check_value_form()): "1.5" for a number is an error, as `"1.5"` is in a
/// file. Throws ConfigError naming the field for that, or for a value of no scalar kind.
[[nodiscard]] std::string field_text(const FieldInfo& field, pybind11::handle value);

/// (dotted path, value) pairs of a dict whose keys may be nested ({"plant": {"k": 1}}) or dotted
/// ({"plant.k": 1}), both relative to prefix ("" or "controller"). Throws ConfigError for a key
/// given twice, a non-string key, or a scalar given for a whole section.
[[nodiscard]] std::vector<std::pair<std::string, pybind11::object>> flatten_dict(
    pybind11::handle mapping, std::string_view prefix);

/// True when path names a section ("plant", "controller.resonator").
[[nodiscard]] bool is_section(std::string_view path);

/// The C++ Scenario behind a seaforce.Scenario, or the one a seaforce.Section view belongs to.
/// Throws TypeError otherwise.
[[nodiscard]] Scenario& scenario_of(pybind11::handle object);

/// A scenario from a dict of fields (nested or dotted keys) on top of the built-in defaults,
/// through ScenarioBuilder: the controller's nominal model follows the plant unless set, and the
/// result is validated. prefix is prepended to every key ("controller" for a controller dict).
[[nodiscard]] Scenario scenario_from_dict(pybind11::handle mapping, std::string_view prefix);

/// The ControllerConfig a Python object stands for: a Scenario (its controller), a Section view
/// of "controller", or a dict of controller fields.
[[nodiscard]] ControllerConfig controller_config_of(pybind11::handle object);

}  // namespace seaforce::python
