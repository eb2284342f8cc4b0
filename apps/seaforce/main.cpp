/// `seaforce`: one executable, verbs registered by the files in commands/ and reproduce/
/// (command_registry.hpp). Exit codes: exit_codes.hpp; errors are one line
/// "seaforce: error: <message>" on stderr.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "seaforce/core/build_info.hpp"
#include "seaforce/core/config_error.hpp"
#ifdef SEAFORCE_MUJOCO_AVAILABLE
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#endif

namespace {

using seaforce::cli::kExitRuntime;
using seaforce::cli::kExitUsage;

int report(const std::string& message, int code) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "seaforce: error: " << line << '\n';
  return code;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef SEAFORCE_MUJOCO_AVAILABLE
  seaforce::register_mujoco_plant_engine();  // sim.engine = mujoco in every verb
#endif
  CLI::App app{
      "seaforce: robust force control of series elastic actuators (Calanca, Capisani, "
      "Fiorini). Run `seaforce VERB --help` for a verb's options.",
      "seaforce"};
  app.set_version_flag("--version", seaforce::build_info_line());
  app.require_subcommand(1);
  app.fallthrough(false);
  for (const seaforce::cli::RegisteredCommand& command : seaforce::cli::registered_commands()) {
    command.add(app);
  }
  seaforce::cli::check_every_option(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RequiredError& e) {
    const std::string what = e.what();
    return report(what + " (see seaforce --help)", kExitUsage);
  } catch (const CLI::ParseError& e) {
    return report(std::string(e.what()) + " (see seaforce --help)", kExitUsage);
  } catch (const seaforce::ConfigError& e) {
    return report(e.what(), kExitUsage);
  } catch (const seaforce::cli::UsageError& e) {
    return report(e.what(), kExitUsage);
  } catch (const seaforce::cli::ExitFailure& e) {
    return report(e.what(), e.code());
  } catch (const std::exception& e) {
    return report(e.what(), kExitRuntime);
  }
  return seaforce::cli::kExitOk;
}
