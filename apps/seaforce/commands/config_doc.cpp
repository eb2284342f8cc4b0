/// seaforce config-doc: the configuration reference (Markdown), generated from the field table;
/// with --realtime, the real-time settings' reference, from their declarations.
///   seaforce config-doc > docs/configuration.md
///   seaforce config-doc --realtime > docs/realtime_settings.md
///   seaforce config-doc --protocol > docs/drive_protocol.md   (the drive protocol's wire format)

#include "seaforce/config/config_doc.hpp"

#include "command_registry.hpp"
#include "output_directory.hpp"
#include "realtime_options.hpp"
#ifdef SEAFORCE_RT_AVAILABLE
#include "seaforce/rt/drive_protocol_layout.hpp"
#endif

namespace seaforce::cli {
namespace {

void add_config_doc(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("config-doc",
                                     "Print the reference of every configuration field (Markdown)");
  auto realtime = std::make_shared<bool>(false);
  auto protocol = std::make_shared<bool>(false);
#ifdef SEAFORCE_RT_AVAILABLE
  cmd->add_flag("--realtime", *realtime,
                "The real-time settings instead (the scenario file's realtime: section)");
  cmd->add_flag("--protocol", *protocol,
                "The drive protocol's wire format instead (docs/drive_protocol.md)")
      ->excludes("--realtime");
#endif
  cmd->callback([realtime, protocol] {
#ifdef SEAFORCE_RT_AVAILABLE
    if (*realtime) return write_standard_output(realtime_settings_markdown());
    if (*protocol) return write_standard_output(rt::protocol_layout_markdown());
#endif
    write_standard_output(configuration_markdown());
  });
}

const CommandRegistration kConfigDoc("config-doc", &add_config_doc);

}  // namespace
}  // namespace seaforce::cli
