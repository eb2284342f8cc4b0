#include "seaforce/config/scenario_yaml.hpp"

#include <algorithm>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

// YAML double-quoted form, so that any text (empty, "true", "1.5", "a: b", "~") reads back as
// the same string.
std::string yaml_string(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::vector<std::string_view> split_path(std::string_view path) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file) {
  ScenarioBuilder builder;
  builder.merge_file(file);
  return builder.build();
}

Scenario load_scenario(const std::filesystem::path& file, std::span<const std::string> overrides) {
  ScenarioBuilder builder;
  builder.merge_file(file);
  for (const std::string& o : overrides) builder.apply_override(o);
  return builder.build();
}

Scenario load_scenario_string(std::string_view yaml, std::string_view source_name) {
  ScenarioBuilder builder;
  builder.merge_yaml(yaml, source_name);
  return builder.build();
}

void apply_override(Scenario& scenario, std::string_view assignment) {
  ScenarioBuilder builder(scenario);
  builder.apply_override(assignment);
  scenario = builder.current();
}

std::string to_yaml(const Scenario& scenario) {
  constexpr std::size_t kCommentColumn = 44;
  std::string out =
      "# seaforce scenario: every field, as the run used it. Reference: docs/configuration.md\n";
  std::vector<std::string_view> open;  // the sections of the previous line
  for (const FieldInfo& f : scenario_fields()) {
    if (!field_applies(f, scenario)) continue;
    const std::vector<std::string_view> parts = split_path(f.path);
    const std::size_t depth = parts.size() - 1;
    // Keep the common prefix of sections open; open the rest.
    std::size_t common = 0;
    while (common < open.size() && common < depth && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t level = common; level < depth; ++level) {
      if (level == 0) out += "\n";
      out += std::string(2 * level, ' ') + std::string(parts[level]) + ":\n";
      open.push_back(parts[level]);
    }
    std::string line = std::string(2 * depth, ' ') + std::string(parts.back()) + ": ";
    line += f.type == FieldType::kString ? yaml_string(f.get(scenario)) : f.get(scenario);
    std::string comment = f.unit.empty() ? "" : "[" + f.unit + "] ";
    comment += f.description;
    if (!comment.empty()) {
      line.resize(std::max(line.size() + 1, kCommentColumn), ' ');
      line += "# " + comment;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace seaforce
