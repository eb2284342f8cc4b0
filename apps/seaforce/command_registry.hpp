#pragma once
/// Self-registration of `seaforce` verbs, so that each verb lives in its own file under
/// apps/seaforce/commands/ (or apps/seaforce/reproduce/) and main.cpp never changes:
///
///   // apps/seaforce/commands/hello.cpp
///   #include "command_registry.hpp"
///   namespace {
///   void add_hello(CLI::App& app) {
///     auto* cmd = app.add_subcommand("hello", "Print a greeting");
///     cmd->callback([] { std::cout << "hello\n"; });
///   }
///   const seaforce::cli::CommandRegistration kHello("hello", &add_hello);
///   }  // namespace
///
/// main() builds the CLI::App, calls every registered `add` in name order, parses and runs the
/// chosen verb's callback. Exit codes (exit_codes.hpp): 2 for seaforce::ConfigError,
/// seaforce::cli::UsageError or a CLI11 parse error; the code an ExitFailure carries; 1 for any
/// other exception (a runtime failure). Errors are printed as one line
/// "seaforce: error: <message>" on stderr.

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "exit_codes.hpp"

namespace seaforce::cli {

/// Adds one verb (a CLI11 subcommand with its options and callback) to the application.
using AddCommand = void (*)(CLI::App& app);

struct RegisteredCommand {
  const char* name;
  AddCommand add;
};

/// Registers a verb at static-initialisation time. Define one `const` instance per verb at
/// namespace scope in the verb's .cpp file.
struct CommandRegistration {
  CommandRegistration(const char* name, AddCommand add);
};

/// Every registered verb, sorted by name (the order of `seaforce --help`).
[[nodiscard]] std::vector<RegisteredCommand> registered_commands();

/// A usage error detected by a verb after parsing (e.g. two options that exclude each other):
/// exit code 2, like a configuration error.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace seaforce::cli
