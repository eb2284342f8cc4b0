// load_calibration_spec(): the YAML form of calibration_spec.hpp. Only the shape and the types
// are checked here (unknown, duplicate and missing keys, numbers that are not numbers); the
// Calibrator checks the values against the scenarios.

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <set>

#include "seaforce/calibration/calibration_spec.hpp"
#include "seaforce/config/config_file.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw ConfigError(file_ + ":" + std::to_string(node.Mark().line + 1) + ": " + what);
  }

  /// The keys of a map, each once and each among `allowed`; `required` must all be there.
  void check_keys(const YAML::Node& map, const std::string& where,
                  std::initializer_list<std::string_view> allowed,
                  std::initializer_list<std::string_view> required) const {
    if (!map.IsMap()) fail(map, where + ": expected a map");
    std::set<std::string, std::less<>> seen;
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const std::string_view a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        fail(entry.first, where + ": unknown key '" + key + "' (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(entry.first, where + ": duplicate key '" + key + "'");
    }
    for (const std::string_view r : required) {
      if (!seen.contains(r)) fail(map, where + ": missing key '" + std::string(r) + "'");
    }
  }

  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) fail(node, where + ": expected a scalar");
    return node.Scalar();
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& where) const {
    const std::string s = text(node, where);
    double value = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
      fail(node, where + " = '" + s + "': expected a finite number");
    }
    return value;
  }

  [[nodiscard]] std::uint64_t count(const YAML::Node& node, const std::string& where) const {
    const std::string s = text(node, where);
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc() || end != s.data() + s.size()) {
      fail(node, where + " = '" + s + "': expected a whole number >= 0");
    }
    return value;
  }

  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& where) const {
    const std::string s = text(node, where);
    if (s == "true") return true;
    if (s == "false") return false;
    fail(node, where + " = '" + s + "': expected true or false");
  }

 private:
  std::string file_;
};

CalibrationParameter read_parameter(const Reader& r, const YAML::Node& node,
                                    const std::string& where) {
  r.check_keys(node, where, {"path", "lower", "upper", "start", "log"}, {"path", "lower", "upper"});
  CalibrationParameter p;
  p.path = r.text(node["path"], where + ".path");
  p.lower = r.number(node["lower"], where + ".lower");
  p.upper = r.number(node["upper"], where + ".upper");
  if (node["start"]) p.start = r.number(node["start"], where + ".start");
  if (node["log"]) p.log = r.boolean(node["log"], where + ".log");
  return p;
}

CalibrationTarget read_target(const Reader& r, const YAML::Node& node, const std::string& where) {
  r.check_keys(node, where,
               {"id", "source", "config", "set", "metric", "settle_time", "periods", "paper",
                "scale", "weight", "role"},
               {"id", "config", "metric", "paper", "role"});
  CalibrationTarget t;
  t.id = r.text(node["id"], where + ".id");
  const std::string named = where + " (" + t.id + ")";
  if (node["source"]) t.source = r.text(node["source"], named + ".source");
  t.config = r.text(node["config"], named + ".config");
  if (const YAML::Node set = node["set"]) {
    if (!set.IsSequence()) r.fail(set, named + ".set: expected a list of dotted.key=value");
    for (const auto& o : set) t.overrides.push_back(r.text(o, named + ".set"));
  }
  try {
    t.metric = parse_target_metric(r.text(node["metric"], named + ".metric"), named + ".metric");
  } catch (const ConfigError& e) {
    r.fail(node["metric"], e.what());
  }
  if (node["settle_time"]) t.settle_time = r.number(node["settle_time"], named + ".settle_time");
  if (node["periods"]) t.periods = r.count(node["periods"], named + ".periods");
  t.paper = r.number(node["paper"], named + ".paper");
  if (node["scale"]) t.scale = r.number(node["scale"], named + ".scale");
  if (node["weight"]) t.weight = r.number(node["weight"], named + ".weight");
  const std::string role = r.text(node["role"], named + ".role");
  if (role == "fit") {
    t.role = TargetRole::kFit;
  } else if (role == "predict") {
    t.role = TargetRole::kPredict;
  } else {
    r.fail(node["role"], named + ".role = '" + role + "': allowed fit, predict");
  }
  return t;
}

}  // namespace

CalibrationSpec load_calibration_spec(const std::filesystem::path& file) {
  const std::string yaml = read_config_file(file);
  const Reader r(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  r.check_keys(root, "the spec",
               {"configs", "optimizer", "budget", "starts", "seed", "parameters", "targets"},
               {"parameters", "targets"});
  CalibrationSpec spec;
  const std::filesystem::path folder = file.parent_path();
  spec.configs_dir = folder;
  if (root["configs"]) {
    const std::filesystem::path configs = r.text(root["configs"], "configs");
    spec.configs_dir = configs.is_absolute() ? configs : folder / configs;
  }
  if (root["optimizer"]) {
    const std::string name = r.text(root["optimizer"], "optimizer");
    if (name == "bobyqa") {
      spec.optimizer = CalibrationOptimizer::kBobyqa;
    } else if (name == "sbplx") {
      spec.optimizer = CalibrationOptimizer::kSbplx;
    } else {
      r.fail(root["optimizer"], "optimizer = '" + name + "': allowed bobyqa, sbplx");
    }
  }
  if (root["budget"]) spec.budget = r.count(root["budget"], "budget");
  if (root["starts"]) spec.starts = r.count(root["starts"], "starts");
  if (root["seed"]) spec.seed = r.count(root["seed"], "seed");
  const YAML::Node parameters = root["parameters"], targets = root["targets"];
  if (!parameters.IsSequence()) r.fail(parameters, "parameters: expected a list");
  if (!targets.IsSequence()) r.fail(targets, "targets: expected a list");
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    spec.parameters.push_back(
        read_parameter(r, parameters[i], "parameters[" + std::to_string(i) + "]"));
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    spec.targets.push_back(read_target(r, targets[i], "targets[" + std::to_string(i) + "]"));
  }
  return spec;
}

}  // namespace seaforce
