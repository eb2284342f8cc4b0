/// seaforce.Scenario, seaforce.Section, seaforce.FieldInfo and seaforce.load_config: scenarios
/// from YAML, from dicts and by attribute, every field named as in the YAML. All conversions go
/// through the configuration field table, so the messages are the CLI's.
///
///   s = seaforce.load_config("configs/sine_hold_release.yaml")
///   s.controller.kind = "ilar"                  # checked at once, ConfigError on a bad value
///   s = seaforce.Scenario.from_dict({"controller": {"kind": "ilar"}, "sim.duration": 1.0})
///   s.to_dict()["plant"]["spring_stiffness"]    # 1.04

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "scenario_access.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

std::string join(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

/// The part of path below prefix ("plant.spring_stiffness" under "plant" is "spring_stiffness"),
/// or nullopt when path is not inside prefix.
std::optional<std::string_view> relative_to(std::string_view path, std::string_view prefix) {
  if (prefix.empty()) return path;
  if (path.size() <= prefix.size() + 1 || path.substr(0, prefix.size()) != prefix ||
      path[prefix.size()] != '.') {
    return std::nullopt;
  }
  return path.substr(prefix.size() + 1);
}

/// Applies changes to a copy, and commits it only if it introduces no new validation error: a
/// bad assignment leaves the scenario as it was and raises the validator's message.
template <class Change>
void assign_checked(Scenario& scenario, Change change) {
  Scenario candidate = scenario;
  change(candidate);
  const auto after = candidate.validate();
  if (after && after != scenario.validate()) throw ConfigError(*after);
  scenario = std::move(candidate);
}

void set_fields(Scenario& target, py::handle mapping, std::string_view prefix) {
  for (const auto& [path, value] : flatten_dict(mapping, prefix)) {
    const FieldInfo* field = find_field(path);
    if (field == nullptr) throw ConfigError(unknown_key_message(path));
    field->set(target, field_text(*field, value));
  }
}

/// scenario.<path> = value, for a field or (with a mapping or a Section) a whole section.
void assign(Scenario& scenario, const std::string& path, py::handle value) {
  if (const FieldInfo* field = find_field(path)) {
    const std::string text = field_text(*field, value);
    assign_checked(scenario, [&](Scenario& s) { field->set(s, text); });
    return;
  }
  if (is_section(path)) {
    // A Section of another (or the same) scenario is read out first: the copy must not alias.
    py::object fields = py::isinstance<ScenarioSection>(value)
                            ? value.attr("to_dict")()
                            : py::reinterpret_borrow<py::object>(value);
    assign_checked(scenario, [&](Scenario& s) { set_fields(s, fields, path); });
    return;
  }
  throw ConfigError(unknown_key_message(path));
}

py::object read(py::object owner, const Scenario& scenario, const std::string& path) {
  if (const FieldInfo* field = find_field(path)) return field_value(scenario, *field);
  if (is_section(path)) return py::cast(ScenarioSection{std::move(owner), path});
  throw py::attribute_error(unknown_key_message(path));
}

/// The fields under prefix as a dict, nested by section, or flat with dotted keys.
py::dict section_dict(const Scenario& scenario, std::string_view prefix, bool flat) {
  py::dict out;
  for (const FieldInfo& field : scenario_fields()) {
    const auto rel = relative_to(field.path, prefix);
    if (!rel || !field_applies(field, scenario)) continue;
    if (flat) {
      out[py::str(std::string(*rel))] = field_value(scenario, field);
      continue;
    }
    py::dict node = out;
    std::string_view rest = *rel;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      const py::str key(std::string(rest.substr(0, dot)));
      if (!node.contains(key)) node[key] = py::dict();
      node = node[key].cast<py::dict>();
      rest.remove_prefix(dot + 1);
    }
    node[py::str(std::string(rest))] = field_value(scenario, field);
  }
  return out;
}

/// The names directly below prefix: fields and sub-sections, in table order.
std::vector<std::string> children(std::string_view prefix) {
  std::vector<std::string> names;
  for (const FieldInfo& field : scenario_fields()) {
    const auto rel = relative_to(field.path, prefix);
    if (!rel) continue;
    std::string name(rel->substr(0, rel->find('.')));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

/// Every field as text: the pickled form (restored without validation, like a copy).
py::dict text_state(const Scenario& scenario) {
  py::dict state;
  for (const FieldInfo& field : scenario_fields()) {
    if (field_applies(field, scenario)) state[py::str(field.path)] = field.get(scenario);
  }
  return state;
}

Scenario from_text_state(const py::dict& state) {
  Scenario scenario;
  for (const auto& item : state) {
    set_field(scenario, item.first.cast<std::string>(), item.second.cast<std::string>());
  }
  return scenario;
}

/// load_config's overrides: None, a dict of fields (nested or dotted) or "key=value" strings.
void apply_overrides(ScenarioBuilder& builder, py::handle overrides) {
  if (overrides.is_none()) return;
  if (py::isinstance<py::str>(overrides)) {
    builder.apply_override(overrides.cast<std::string>());
    return;
  }
  if (py::isinstance(overrides, py::module_::import("collections.abc").attr("Mapping"))) {
    for (const auto& [path, value] : flatten_dict(overrides, "")) {
      const FieldInfo* field = find_field(path);
      if (field == nullptr) throw ConfigError(unknown_key_message(path));
      builder.set(path, field_text(*field, value), "load_config overrides");
    }
    return;
  }
  for (py::handle item : overrides) builder.apply_override(item.cast<std::string>());
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<FieldInfo>(m, "FieldInfo", "One configurable field of a Scenario.")
      .def_readonly("path", &FieldInfo::path, "dotted path, as in the YAML")
      .def_property_readonly("type",
                             [](const FieldInfo& f) { return std::string(to_string(f.type)); })
      .def_readonly("unit", &FieldInfo::unit)
      .def_readonly("description", &FieldInfo::description)
      .def_readonly("allowed", &FieldInfo::allowed, "allowed range or values, as text")
      .def_property_readonly(
          "range",
          [](const FieldInfo& f) -> py::object {
            if (f.type != FieldType::kNumber && f.type != FieldType::kNumberOrAuto &&
                f.type != FieldType::kInteger) {
              return py::none();
            }
            py::dict range;
            range["lo"] = f.range.lo;
            range["hi"] = f.range.hi;
            range["lo_open"] = f.range.lo_open;
            range["hi_open"] = f.range.hi_open;
            return range;
          },
          "the declared range of a number or integer field: {'lo', 'hi', 'lo_open', 'hi_open'}; "
          "None for other types")
      .def_readonly("choices", &FieldInfo::choices, "the names of an enum field")
      .def_readonly("kinds", &FieldInfo::kinds,
                    "controller fields: the kinds whose law declares it; empty: every scenario")
      .def_property_readonly(
          "default", [](const FieldInfo& f) { return field_value(default_scenario_for(f), f); })
      .def("__repr__", [](const FieldInfo& f) {
        return "FieldInfo(" + f.path + ": " + std::string(to_string(f.type)) +
               (f.unit.empty() ? "" : " [" + f.unit + "]") + ", allowed " + f.allowed + ")";
      });

  m.def("scenario_fields", &scenario_fields,
        "Every configurable field, in the order of the YAML and the docs.");
  m.def("scenario_sections", &scenario_sections,
        "The dotted paths of the sections: 'plant', 'controller', 'controller.nominal', ...");

  py::class_<ScenarioSection>(m, "Section",
                              "A live view of one section of a Scenario: attributes are its "
                              "fields (names as in the YAML) and sub-sections.")
      .def("__getattr__",
           [](const ScenarioSection& self, const std::string& name) {
             if (name.starts_with("_")) throw py::attribute_error(name);
             return read(self.owner, scenario_of(self.owner), join(self.prefix, name));
           })
      .def("__setattr__",
           [](const ScenarioSection& self, const std::string& name, const py::object& value) {
             assign(scenario_of(self.owner), join(self.prefix, name), value);
           })
      .def("__dir__", [](const ScenarioSection& self) { return children(self.prefix); })
      .def(
          "to_dict",
          [](const ScenarioSection& self, bool flat) {
            return section_dict(scenario_of(self.owner), self.prefix, flat);
          },
          py::arg("flat") = false, "The section's fields as a dict (nested, or dotted keys).")
      .def(
          "update",
          [](const ScenarioSection& self, const py::object& fields) {
            assign_checked(scenario_of(self.owner),
                           [&](Scenario& s) { set_fields(s, fields, self.prefix); });
          },
          py::arg("fields"), "Sets several fields at once; validated once, all or nothing.")
      .def("__eq__",
           [](const ScenarioSection& self, const py::object& other) {
             py::object theirs = py::isinstance<ScenarioSection>(other)
                                     ? other.attr("to_dict")()
                                     : py::reinterpret_borrow<py::object>(other);
             return section_dict(scenario_of(self.owner), self.prefix, false).equal(theirs);
           })
      .def("__repr__", [](const ScenarioSection& self) {
        return "seaforce.Section('" + self.prefix + "', " +
               py::repr(section_dict(scenario_of(self.owner), self.prefix, false))
                   .cast<std::string>() +
               ")";
      });

  py::class_<Scenario>(m, "Scenario",
                       "Everything that defines one simulated run. Attributes are the sections "
                       "and fields of the YAML (s.plant.spring_stiffness, s.controller.kind); an "
                       "assignment is checked at once and raises ConfigError, leaving the "
                       "scenario unchanged, when it makes the scenario invalid.")
      .def(py::init<>(), "The built-in defaults (Table 1 plant, ILA controller, 4 Hz sine).")
      .def_static(
          "from_dict", [](const py::object& fields) { return scenario_from_dict(fields, ""); },
          py::arg("fields"),
          "The defaults overridden by a dict with nested ({'plant': {'spring_stiffness': 1.1}}) "
          "or dotted ({'plant.spring_stiffness': 1.1}) keys. As for a YAML file, the controller's "
          "nominal model follows the plant unless given, and the result is validated.")
      .def_static("from_yaml", &load_scenario_string, py::arg("yaml"),
                  py::arg("source_name") = "<string>", "A scenario from YAML text.")
      .def_static(
          "load",
          [](const std::filesystem::path& path, const py::object& overrides) {
            ScenarioBuilder builder;
            builder.merge_file(path);
            apply_overrides(builder, overrides);
            return builder.build();
          },
          py::arg("path"), py::arg("overrides") = py::none(), "Same as seaforce.load_config.")
      .def(
          "to_dict", [](const Scenario& s, bool flat) { return section_dict(s, "", flat); },
          py::arg("flat") = false,
          "Every field as a dict, nested by section (or flat with dotted keys); "
          "Scenario.from_dict(s.to_dict()) == s.")
      .def("to_yaml", &to_yaml, "The YAML text of every field; from_yaml(s.to_yaml()) == s.")
      .def("validate", &Scenario::validate_or_throw,
           "Raises ConfigError with the first violated constraint.")
      .def_property_readonly(
          "validation_error", [](const Scenario& s) { return s.validate(); },
          "The first violated constraint, or None.")
      .def(
          "get",
          [](py::object self, const std::string& path) {
            return read(self, self.cast<const Scenario&>(), path);
          },
          py::arg("path"), "A field (or Section) by dotted path.")
      .def(
          "set",
          [](Scenario& s, const std::string& path, const py::object& value) {
            assign(s, path, value);
          },
          py::arg("path"), py::arg("value"), "Sets a field by dotted path, checked at once.")
      .def(
          "update",
          [](Scenario& s, const py::object& fields) {
            assign_checked(s, [&](Scenario& c) { set_fields(c, fields, ""); });
          },
          py::arg("fields"),
          "Sets several fields from a dict (nested or dotted keys); validated once at the end, all "
          "or nothing. Unlike from_dict, the nominal model does not follow the plant.")
      .def("copy", [](const Scenario& s) { return Scenario(s); })
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def(
          "__deepcopy__", [](const Scenario& s, py::handle) { return Scenario(s); },
          py::arg("memo"))
      .def("__eq__", [](const Scenario& a, const Scenario& b) { return same_fields(a, b); })
      .def("__getattr__",
           [](py::object self, const std::string& name) {
             if (name.starts_with("_")) throw py::attribute_error(name);
             return read(self, self.cast<const Scenario&>(), name);
           })
      .def("__setattr__",
           [](Scenario& s, const std::string& name, py::handle value) { assign(s, name, value); })
      .def("__dir__",
           [](py::object self) {
             std::vector<std::string> names = children("");
             for (py::handle name :
                  py::module_::import("builtins").attr("dir")(py::type::of(self))) {
               names.push_back(name.cast<std::string>());
             }
             return names;
           })
      .def(py::pickle([](const Scenario& s) { return text_state(s); },
                      [](const py::dict& state) { return from_text_state(state); }))
      .def("__repr__", [](const Scenario& s) {
        return "seaforce.Scenario(name=" + py::repr(py::str(s.name)).cast<std::string>() +
               ", controller.kind=" + get_field(s, "controller.kind") +
               ", reference.kind=" + get_field(s, "reference.kind") +
               ", sim.duration=" + get_field(s, "sim.duration") + ")";
      });

  m.def(
      "load_config",
      [](const std::filesystem::path& path, const py::object& overrides) {
        ScenarioBuilder builder;
        builder.merge_file(path);
        apply_overrides(builder, overrides);
        return builder.build();
      },
      py::arg("path"), py::arg("overrides") = py::none(),
      "Loads and validates a scenario file, as `seaforce run` does. overrides: a dict of fields "
      "(nested or dotted keys) or a list of 'key=value' strings, applied like the CLI's --set "
      "(the controller's nominal model follows the plant unless the file or an override sets "
      "it). Raises ConfigError with the CLI's message.");
}

}  // namespace seaforce::python
