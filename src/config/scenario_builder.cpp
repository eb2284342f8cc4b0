#include "seaforce/config/scenario_builder.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "scalar_text.hpp"
#include "seaforce/config/config_file.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce {
namespace {

// The fields of the nominal model that follow the plant when no source sets them.
constexpr std::array<std::string_view, 4> kNominalFollowsPlant = {
    "spring_stiffness", "motor_inertia", "link_inertia", "torque_constant"};

std::string describe_node(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "nothing";
  return "the value " + config_detail::quoted(node.Scalar());
}

std::string join_children(std::string_view section) {
  std::string out;
  for (const std::string& key : section_keys(section)) out += (out.empty() ? "" : ", ") + key;
  return out;
}

bool is_section(std::string_view path) {
  const auto& sections = scenario_sections();
  return std::find(sections.begin(), sections.end(), path) != sections.end();
}

std::string at_line(std::string_view source, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return std::string(source);
  return std::string(source) + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void fail(const std::string& where, const std::string& message) {
  throw ConfigError(where + ": " + message);
}

// Where the first node of each document of a YAML stream is, without building the documents.
// yaml-cpp 0.7's LoadAll() never returns on some malformed streams (a lone ','), growing without
// bound: its parser reports empty documents without consuming the offending token (upstream
// yaml-cpp pull request 1319). The caller bounds the number of documents it asks for.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;  ///< one per document: the mark of its '---' or first token
  std::vector<YAML::Mark> roots;   ///< one per document: its root node's mark

  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    root_seen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!root_seen_) roots.push_back(mark);
    root_seen_ = true;
  }
  bool root_seen_ = false;
};

}  // namespace

ScenarioBuilder::ScenarioBuilder(const Scenario& base) : scenario_(base) {
  for (const FieldInfo& f : scenario_fields()) origins_[f.path] = "the base scenario";
  last_source_ = "the base scenario";
}

void ScenarioBuilder::merge_file(const std::filesystem::path& file) {
  merge_yaml(read_config_file(file), file.string());
}

void ScenarioBuilder::merge_yaml(std::string_view yaml, std::string_view source_name) {
  merge_section_yaml("", yaml, source_name);
}

void ScenarioBuilder::merge_section_yaml(std::string_view section_path, std::string_view yaml,
                                         std::string_view source_name) {
  const std::string source(source_name);
  const std::string top(section_path);
  if (!top.empty() && !is_section(top)) fail(source, unknown_key_message(top));
  check_config_text(yaml, source);
  YAML::Node root;
  DocumentStarts documents;
  try {
    const std::string text(yaml);
    root = YAML::Load(text);
    // Three documents at most: enough to reject a second one and to see the parser stuck on a
    // token (a document that starts where the previous one did).
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (documents.starts.size() < 3 && parser.HandleNextDocument(documents)) {
    }
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file".
    fail(at_line(source, e.mark), "malformed YAML: nested " + std::to_string(e.depth()) +
                                      " levels deep, more than the parser takes (a scenario "
                                      "needs a few: section, field, list)");
  } catch (const YAML::Exception& e) {
    fail(at_line(source, e.mark), "malformed YAML: " + e.msg);
  }
  for (std::size_t i = 1; i < documents.starts.size(); ++i) {
    if (documents.starts[i].pos == documents.starts[i - 1].pos) {
      fail(at_line(source, documents.starts[i]), "malformed YAML: no value can start here");
    }
  }
  if (root.IsNull()) {
    fail(source, "the configuration is empty (write {} to take every default)");
  }
  if (documents.starts.size() > 1) {
    fail(at_line(source, documents.roots.size() > 1 ? documents.roots[1] : documents.starts[1]),
         "a second YAML document ('---'): a scenario file holds exactly one");
  }
  if (!root.IsMap()) {
    fail(at_line(source, root.Mark()),
         (top.empty() ? std::string("the top level must be a map of sections (")
                      : "the section " + top + " must be a map of its keys (") +
             join_children(top) + "), got " + describe_node(root));
  }

  // The line where each field was set, over the whole file: `plant: {spring_stiffness: 1}` and
  // `plant.spring_stiffness: 5` are two keys of two maps but one field.
  std::map<std::string, int, std::less<>> field_lines;
  // Depth-first walk: sections recurse, fields are set, anything else is an error.
  auto walk = [&](auto& self, const YAML::Node& map, const std::string& section) -> void {
    std::map<std::string, int> first_line;
    for (const auto& entry : map) {
      // Copies: a Node is a handle, and the iterator's pair is a temporary.
      const YAML::Node key = entry.first;
      const YAML::Node value = entry.second;
      const std::string where = at_line(source, key.Mark());
      if (!key.IsScalar()) {
        fail(where, "a key must be a plain name, got " + describe_node(key) +
                        (section.empty() ? "" : " in section " + section));
      }
      const std::string path = section.empty() ? key.Scalar() : section + "." + key.Scalar();
      const int line = key.Mark().line + 1;
      if (const auto seen = first_line.find(key.Scalar()); seen != first_line.end()) {
        fail(where, "duplicate key '" + path + "' (first set at line " +
                        std::to_string(seen->second) + ")");
      }
      first_line.emplace(key.Scalar(), line);

      if (in_accepted_section(path) && !value.IsMap()) {
        if (path.find('.') == std::string::npos) {
          fail(where,
               path + " is a section: expected a map of its sections, got " + describe_node(value));
        }
        if (!value.IsScalar() || value.IsNull()) {
          fail(where, path + ": expected a value, got " + describe_node(value));
        }
        if (const auto seen = field_lines.find(path); seen != field_lines.end()) {
          fail(where, "duplicate field '" + path + "' (first set at line " +
                          std::to_string(seen->second) +
                          "; a file sets each field once, nested or dotted)");
        }
        field_lines.emplace(path, line);
        entries_.push_back({path, value.Scalar(), where});
      } else if (in_accepted_section(path)) {
        self(self, value, path);
      } else if (const FieldInfo* field = find_field(path)) {
        if (value.IsNull() && field->type != FieldType::kString) {
          fail(where, path + " has no value: " + expected_value(*field));
        }
        if (value.IsNull()) fail(where, path + " has no value: write \"\" for empty text");
        if (!value.IsScalar()) {
          fail(where, path + ": " + expected_value(*field) + ", got " + describe_node(value));
        }
        if (value.Tag() != "?" && value.Tag() != "!") {
          fail(where, path + " has the YAML tag '" + value.Tag() + "': " + expected_value(*field) +
                          " (write the plain value)");
        }
        try {
          check_value_form(*field, value.Scalar(),
                           value.Tag() == "!" ? ValueForm::kText : ValueForm::kPlain);
        } catch (const ConfigError& e) {
          fail(where, e.what());
        }
        if (const auto seen = field_lines.find(path); seen != field_lines.end()) {
          fail(where, "duplicate field '" + path + "' (first set at line " +
                          std::to_string(seen->second) +
                          "; a file sets each field once, nested or dotted)");
        }
        field_lines.emplace(path, line);
        set(path, value.Scalar(), where);
      } else if (is_section(path)) {
        if (!value.IsMap()) {
          fail(where, path + " is a section: expected a map of its keys (" + join_children(path) +
                          "), got " + describe_node(value));
        }
        self(self, value, path);
      } else {
        fail(where, unknown_key_message(path));
      }
    }
  };
  // The kind first, wherever the file writes it: it decides which controller fields exist.
  const YAML::Node& document = root;
  std::vector<YAML::Node> kinds;
  if (top.empty()) {
    const YAML::Node section = document["controller"];
    if (section.IsDefined() && section.IsMap()) kinds.push_back(section["kind"]);
    kinds.push_back(document["controller.kind"]);
  } else if (top == "controller") {
    kinds.push_back(document["kind"]);
  }
  for (const YAML::Node& kind : kinds) {
    if (kind.IsDefined() && kind.IsScalar()) {
      set("controller.kind", kind.Scalar(), at_line(source, kind.Mark()));
    }
  }
  walk(walk, root, top);
  last_source_ = source;
}

void ScenarioBuilder::apply_override(std::string_view assignment) {
  const std::string origin = "--set '" + std::string(assignment) + "'";
  const auto equals = assignment.find('=');
  auto trim = [](std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  };
  if (equals == std::string_view::npos) {
    fail(origin, "expected dotted.key=value, e.g. controller.switching_gain=0.2");
  }
  const std::string_view key = trim(assignment.substr(0, equals));
  if (key.empty()) fail(origin, "the key before '=' is empty: expected dotted.key=value");
  set(key, trim(assignment.substr(equals + 1)), origin);
}

void ScenarioBuilder::accept_section(std::string name) {
  accepted_sections_.push_back(std::move(name));
}

bool ScenarioBuilder::in_accepted_section(std::string_view path) const {
  const std::string_view top = path.substr(0, path.find('.'));
  return std::find(accepted_sections_.begin(), accepted_sections_.end(), top) !=
         accepted_sections_.end();
}

void ScenarioBuilder::set(std::string_view path, std::string_view value, std::string_view origin) {
  if (in_accepted_section(path)) {
    entries_.push_back({std::string(path), std::string(value), std::string(origin)});
    return;
  }
  try {
    set_field(scenario_, path, value);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(origin) + ": " + e.what());
  }
  origins_.insert_or_assign(std::string(path), std::string(origin));
}

bool ScenarioBuilder::is_set(std::string_view path) const {
  return origins_.find(path) != origins_.end();
}

std::string ScenarioBuilder::origin(std::string_view path) const {
  const auto it = origins_.find(path);
  return it == origins_.end() ? std::string() : it->second;
}

Scenario ScenarioBuilder::resolve() const {
  Scenario s = scenario_;
  for (const std::string_view field : kNominalFollowsPlant) {
    const std::string nominal = "controller.nominal." + std::string(field);
    if (!is_set(nominal)) set_field(s, nominal, get_field(s, "plant." + std::string(field)));
  }
  return s;
}

std::string ScenarioBuilder::value_and_origin(const Scenario& resolved,
                                              std::string_view path) const {
  std::string text = std::string(path) + " = " + get_field(resolved, path);
  if (const std::string where = origin(path); !where.empty()) return text + " (from " + where + ")";
  const std::string_view nominal_prefix = "controller.nominal.";
  if (path.starts_with(nominal_prefix)) {
    const std::string plant = "plant." + std::string(path.substr(nominal_prefix.size()));
    const std::string where = origin(plant);
    return text + " (follows " + plant + ", " +
           (where.empty() ? std::string("the built-in default") : "from " + where) + ")";
  }
  return text + " (the built-in default)";
}

std::string ScenarioBuilder::input_origin(std::span<const std::string_view> inputs) const {
  for (const std::string_view path : inputs) {
    if (const std::string where = origin(path); !where.empty()) return where;
    const std::string_view nominal_prefix = "controller.nominal.";
    if (path.starts_with(nominal_prefix)) {
      const std::string plant = "plant." + std::string(path.substr(nominal_prefix.size()));
      if (const std::string where = origin(plant); !where.empty()) return where;
    }
  }
  return last_source_;
}

void ScenarioBuilder::check_derived_values(const Scenario& s) const {
  try {
    (void)make_controller(s.controller, s.sim.control_period());
    return;
  } catch (const ConfigError& e) {
    // A gain left at auto is derived when the controller is configured; Scenario::validate()
    // only saw `auto`. Validate again with one derived gain in place of `auto` to find which one
    // the controller rejected, and say what it was derived from and where that was set.
    const SurfaceGains derived = resolve_surface_gains(s.controller);
    const double* lambda1 = find_number(s.controller, "lambda1");
    const double* lambda2 = find_number(s.controller, "lambda2");
    const bool lambda1_auto = lambda1 != nullptr && std::isnan(*lambda1);
    const bool lambda2_auto = lambda2 == nullptr || std::isnan(*lambda2);
    constexpr std::array<std::string_view, 2> kModel = {"controller.nominal.motor_inertia",
                                                        "controller.nominal.spring_stiffness"};
    Scenario with_lambda1 = s;
    if (lambda1_auto) *find_number(with_lambda1.controller, "lambda1") = derived.lambda1;
    Scenario with_lambda2 = s;
    if (lambda2 != nullptr && lambda2_auto) {
      *find_number(with_lambda2.controller, "lambda2") = derived.lambda2;
    }

    std::vector<std::string_view> inputs;
    std::string how;
    std::optional<ValidationError> problem;
    if (lambda1_auto && (problem = with_lambda1.field_error())) {
      if (lambda2_auto) {
        inputs.assign(kModel.begin(), kModel.end());
        how =
            "controller.lambda1 was derived (auto) as 2 sqrt(k/J_m) = 2 "
            "sqrt(spring_stiffness/motor_inertia) from " +
            value_and_origin(s, kModel[0]) + " and " + value_and_origin(s, kModel[1]);
      } else {
        inputs = {"controller.lambda2"};
        how = "controller.lambda1 was derived (auto) as 2 sqrt(lambda2) from " +
              value_and_origin(s, "controller.lambda2");
      }
    } else if (lambda2 != nullptr && lambda2_auto && (problem = with_lambda2.field_error())) {
      inputs.assign(kModel.begin(), kModel.end());
      how =
          "controller.lambda2 was derived (auto) as k/J_m = spring_stiffness/motor_inertia from " +
          value_and_origin(s, kModel[0]) + " and " + value_and_origin(s, kModel[1]);
    } else {
      throw ConfigError(last_source_ + ": " + e.what());
    }
    throw ConfigError(input_origin(inputs) + ": " + problem->message() + "; " + how +
                      " (set the gain, or the nominal model, explicitly)");
  }
}

Scenario ScenarioBuilder::build() const {
  Scenario s = resolve();
  if (const std::optional<ValidationError> error = s.field_error()) {
    throw ConfigError(where_set(error->path) + error->message() + how_set(s, error->path));
  }
  // The rules of the controller's law are about the law as a whole.
  if (const auto law = s.controller.validate("controller")) {
    throw ConfigError(last_source_ + ": " + *law);
  }
  // The controller's derived gains first: a plant that makes them absurd also makes the
  // integrator check fail, and the gain's message names the inputs the user set.
  check_derived_values(s);
  // A model check is about no single field: it names the fields itself.
  if (const auto model = s.validate_model()) throw ConfigError(last_source_ + ": " + *model);
  return s;
}

std::string ScenarioBuilder::where_set(const std::string& path) const {
  if (const std::string where = origin(path); !where.empty()) return where + ": ";
  const std::string_view nominal_prefix = "controller.nominal.";
  if (path.starts_with(nominal_prefix)) {
    const std::string plant = "plant." + path.substr(nominal_prefix.size());
    if (const std::string where = origin(plant); !where.empty()) return where + ": ";
  }
  return last_source_ + ": ";
}

std::string ScenarioBuilder::how_set(const Scenario& resolved, const std::string& path) const {
  if (!origin(path).empty()) return "";
  const std::string_view nominal_prefix = "controller.nominal.";
  if (path.starts_with(nominal_prefix)) {
    const std::string plant = "plant." + path.substr(nominal_prefix.size());
    if (!origin(plant).empty()) return " (" + path + " follows " + plant + ")";
  }
  return " (" + path + " is not set: it has its default value " + get_field(resolved, path) + ")";
}

}  // namespace seaforce
