#include <yaml-cpp/yaml.h>

#include <sstream>

#include "seaforce/calibration/calibrator.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::string calibrated_yaml(const CalibrationSpec& spec, std::span<const double> values,
                            std::string_view header) {
  YAML::Node root(YAML::NodeType::Map);
  for (std::size_t j = 0; j < spec.parameters.size() && j < values.size(); ++j) {
    const std::string& path = spec.parameters[j].path;
    YAML::Node node = root;
    std::size_t begin = 0;
    for (std::size_t dot = path.find('.'); dot != std::string::npos;
         begin = dot + 1, dot = path.find('.', begin)) {
      // reset() rebinds the handle; `node = node[key]` would assign to the node instead.
      node.reset(node[path.substr(begin, dot - begin)]);
    }
    node[path.substr(begin)] = format_number(values[j]);
  }
  YAML::Emitter emitter;
  emitter << root;
  std::ostringstream out;
  std::istringstream lines{std::string(header)};
  for (std::string line; std::getline(lines, line);)
    out << (line.empty() ? "#" : "# " + line) << "\n";
  out << emitter.c_str() << "\n";
  return out.str();
}

}  // namespace seaforce
