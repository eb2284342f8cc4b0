/// seaforce keygen PATH
/// Writes a new shared key for the UDP drive protocol (32 bytes from libsodium's randombytes, as
/// 64 hex digits) to PATH with mode 0600, for `seaforce drive-sim --key-file PATH` and
/// `seaforce run --hardware udp --key-file PATH`. Never overwrites a file.

#ifdef SEAFORCE_RT_AVAILABLE

#include <iostream>
#include <memory>
#include <string>

#include "command_registry.hpp"
#include "seaforce/rt/protocol_key.hpp"

namespace seaforce::cli {
namespace {

void add_keygen(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "keygen", "Write a new key file for the UDP drive protocol (mode 0600, never overwrites)");
  cmd->add_option("path", *path, "The key file to create")->required();
  cmd->callback([path] {
    rt::write_new_key_file(*path);
    std::cout << "seaforce keygen: wrote a new 32-byte key to " << *path << " (mode 0600)"
              << std::endl;
  });
}

const CommandRegistration kKeygen("keygen", &add_keygen);

}  // namespace
}  // namespace seaforce::cli

#endif  // SEAFORCE_RT_AVAILABLE
