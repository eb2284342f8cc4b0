#include "scenario_access.hpp"

#include <pybind11/pybind11.h>

#include <algorithm>
#include <charconv>
#include <set>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

// numpy scalars are not Python ints/bools: recognise them by their dtype kind.
char numpy_kind(py::handle value) {
  if (!py::hasattr(value, "dtype") || !py::hasattr(value, "item")) return 0;
  const auto kind = py::str(value.attr("dtype").attr("kind")).cast<std::string>();
  if (py::len(value.attr("shape")) != 0) return 0;  // an array, not a scalar
  return kind.empty() ? 0 : kind[0];
}

std::string join(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

void flatten_into(py::handle mapping, const std::string& prefix,
                  std::vector<std::pair<std::string, py::object>>& out,
                  std::set<std::string>& seen) {
  for (const auto& item : py::dict(py::reinterpret_borrow<py::object>(mapping))) {
    if (!py::isinstance<py::str>(item.first)) {
      throw ConfigError((prefix.empty() ? std::string("key ") : prefix + ": key ") +
                        py::repr(item.first).cast<std::string>() + " is not a string");
    }
    const std::string path = join(prefix, item.first.cast<std::string>());
    if (py::isinstance(item.second, py::module_::import("collections.abc").attr("Mapping"))) {
      flatten_into(item.second, path, out, seen);
      continue;
    }
    if (py::isinstance<ScenarioSection>(item.second)) {
      flatten_into(item.second.attr("to_dict")(), path, out, seen);
      continue;
    }
    if (is_section(path)) {
      throw ConfigError(path + " is a section: expected a mapping of its fields, got " +
                        py::repr(item.second).cast<std::string>());
    }
    if (!seen.insert(path).second) throw ConfigError("duplicate key '" + path + "'");
    out.emplace_back(path, py::reinterpret_borrow<py::object>(item.second));
  }
}

}  // namespace

py::object field_value(const Scenario& scenario, const FieldInfo& field) {
  const std::string text = field.get(scenario);
  switch (field.type) {
    case FieldType::kNumberOrAuto:
      if (text == "auto") return py::str(text);
      [[fallthrough]];
    case FieldType::kNumber:
      return py::float_(py::float_(py::str(text)));
    case FieldType::kInteger:
    case FieldType::kUnsigned:
      return py::int_(py::int_(py::str(text)));
    case FieldType::kBoolean:
      return py::bool_(text == "true");
    case FieldType::kEnum:
    case FieldType::kString:
      return py::str(text);
  }
  return py::str(text);
}

std::string field_text(const FieldInfo& field, py::handle value) {
  if (value.is_none()) return field.type == FieldType::kNumberOrAuto ? "auto" : "null";
  if (py::isinstance<py::str>(value)) {
    // The YAML loader's rule on quoted values (check_value_form): a str is text, and text is not
    // a number or a boolean.
    std::string text = value.cast<std::string>();
    check_value_form(field, text, ValueForm::kText);
    return text;
  }
  const char kind = numpy_kind(value);
  if (PyBool_Check(value.ptr()) || kind == 'b') {
    return PyObject_IsTrue(value.ptr()) == 1 ? "true" : "false";
  }
  if (PyLong_Check(value.ptr()) || kind == 'i' || kind == 'u') {
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  }
  if (PyFloat_Check(value.ptr()) || kind == 'f') {
    // A float for an integer field is written as YAML would have it ("3.0"), so that it is
    // rejected as `3.0` is in a file.
    if (field.type == FieldType::kInteger || field.type == FieldType::kUnsigned) {
      return py::repr(py::float_(value.cast<double>())).cast<std::string>();
    }
    return format_number(value.cast<double>());
  }
  throw ConfigError(field.path + " = " + py::repr(value).cast<std::string>() +
                    " is not a scalar: expected a " + std::string(to_string(field.type)));
}

std::vector<std::pair<std::string, py::object>> flatten_dict(py::handle mapping,
                                                             std::string_view prefix) {
  if (!py::isinstance(mapping, py::module_::import("collections.abc").attr("Mapping"))) {
    throw py::type_error("expected a dict of configuration fields, got " +
                         py::repr(mapping).cast<std::string>());
  }
  std::vector<std::pair<std::string, py::object>> out;
  std::set<std::string> seen;
  flatten_into(mapping, std::string(prefix), out, seen);
  // The kind first, as in a YAML file: it decides which controller fields exist.
  std::stable_partition(out.begin(), out.end(),
                        [](const auto& entry) { return entry.first == "controller.kind"; });
  return out;
}

bool is_section(std::string_view path) {
  const auto& sections = scenario_sections();
  return std::find(sections.begin(), sections.end(), path) != sections.end();
}

Scenario& scenario_of(py::handle object) {
  if (py::isinstance<Scenario>(object)) return object.cast<Scenario&>();
  if (py::isinstance<ScenarioSection>(object)) {
    return object.cast<ScenarioSection&>().owner.cast<Scenario&>();
  }
  throw py::type_error("expected a seaforce.Scenario, got " + py::repr(object).cast<std::string>());
}

Scenario scenario_from_dict(py::handle mapping, std::string_view prefix) {
  ScenarioBuilder builder;
  for (const auto& [path, value] : flatten_dict(mapping, prefix)) {
    const FieldInfo* field = find_field(path);
    if (field == nullptr) throw ConfigError(unknown_key_message(path));
    builder.set(path, field_text(*field, value), "Scenario.from_dict");
  }
  return builder.build();
}

ControllerConfig controller_config_of(py::handle object) {
  if (py::isinstance<Scenario>(object)) return object.cast<Scenario&>().controller;
  if (py::isinstance<ScenarioSection>(object)) {
    const auto& section = object.cast<ScenarioSection&>();
    if (section.prefix != "controller") {
      throw py::type_error("expected the controller section, got the '" + section.prefix +
                           "' section");
    }
    return scenario_of(object).controller;
  }
  if (py::isinstance<py::dict>(object)) return scenario_from_dict(object, "controller").controller;
  throw py::type_error(
      "expected a controller configuration (scenario.controller, a Scenario or a dict), got " +
      py::repr(object).cast<std::string>());
}

}  // namespace seaforce::python
