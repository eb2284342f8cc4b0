#include "command_registry.hpp"

#include <algorithm>
#include <cstring>

namespace seaforce::cli {
namespace {

// A function-local static: constructed on first use, so registrations from other translation
// units never run before the list exists (static initialisation order).
std::vector<RegisteredCommand>& registry() {
  static std::vector<RegisteredCommand> commands;
  return commands;
}

}  // namespace

CommandRegistration::CommandRegistration(const char* name, AddCommand add) {
  registry().push_back({name, add});
}

std::vector<RegisteredCommand> registered_commands() {
  std::vector<RegisteredCommand> sorted = registry();
  std::sort(sorted.begin(), sorted.end(),
            [](const RegisteredCommand& a, const RegisteredCommand& b) {
              return std::strcmp(a.name, b.name) < 0;
            });
  return sorted;
}

}  // namespace seaforce::cli
