/// seaforce config-doc: the configuration reference (Markdown), generated from the field table.
///   seaforce config-doc > docs/configuration.md

#include "seaforce/config/config_doc.hpp"

#include "command_registry.hpp"
#include "output_directory.hpp"

namespace seaforce::cli {
namespace {

void add_config_doc(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("config-doc",
                                     "Print the reference of every configuration field (Markdown)");
  cmd->callback([] { write_standard_output(configuration_markdown()); });
}

const CommandRegistration kConfigDoc("config-doc", &add_config_doc);

}  // namespace
}  // namespace seaforce::cli
