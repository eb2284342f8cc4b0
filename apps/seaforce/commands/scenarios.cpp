/// seaforce scenarios: the shipped scenario files (configs/*.yaml) with their name and
/// description. A file that does not load is reported (and the exit code is 2), the others are
/// still listed.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "command_registry.hpp"
#include "data_paths.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::cli {
namespace {

void list(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw ConfigError(dir.string() + ": no such directory of scenarios");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  int failures = 0;
  for (const auto& file : files) {
    try {
      const Scenario s = load_scenario(file);
      std::cout << file.filename().string() << "\n  " << s.name << ": "
                << (s.description.empty() ? "(no description)" : s.description) << '\n';
    } catch (const ConfigError& e) {
      std::cerr << "seaforce: error: " << e.what() << '\n';
      ++failures;
    }
  }
  if (failures > 0) {
    throw ConfigError(std::to_string(failures) + " of " + std::to_string(files.size()) +
                      " scenario files in " + dir.string() + " do not load");
  }
}

void add_scenarios(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("scenarios", "List the shipped scenarios (configs/*.yaml)");
  cmd->add_option("--dir", *dir, "Directory of scenario files (default: the shipped configs/)");
  cmd->callback([dir] { list(dir->empty() ? configs_dir() : std::filesystem::path(*dir)); });
}

const CommandRegistration kScenarios("scenarios", &add_scenarios);

}  // namespace
}  // namespace seaforce::cli
