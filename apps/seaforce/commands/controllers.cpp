/// seaforce controllers: every controller kind with one line on its law.

#include <iostream>

#include "command_registry.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/controller_config.hpp"

namespace seaforce::cli {
namespace {

void add_controllers(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "controllers", "List the controllers (values of controller.kind) with their laws");
  cmd->callback([] {
    for (const std::string& name : find_field("controller.kind")->choices) {
      const auto kind = parse_controller_kind(name);
      std::cout << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ')
                << (kind ? describe(*kind) : std::string_view("(unknown to the control library)"))
                << '\n';
    }
  });
}

const CommandRegistration kControllers("controllers", &add_controllers);

}  // namespace
}  // namespace seaforce::cli
