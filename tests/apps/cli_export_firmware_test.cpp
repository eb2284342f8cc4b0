// `seaforce export-firmware` end to end: a bad configuration gets simulate's message and exit
// code, and the C header it writes compiles as strict C99 for every controller kind.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_support_test.hpp"
#include "seaforce/control/controller_registry.hpp"

namespace seaforce::testing {
namespace {

TEST(CliExportFirmware, ABadConfigurationGetsSimulatesMessageAndExitCode) {
  ScratchDir dir("export_bad");
  const auto config = dir.path() / "bad.yaml";
  write_file(config, "controller:\n  kind: ilar\n  switching_gain: -1\n");
  const std::vector<std::vector<std::string>> cases = {
      {"--config", config.string()},
      {"--controller", "ilr"},
      {"--set", "controller.boundary_layer=5", "--controller", "ism"},
  };
  for (const auto& options : cases) {
    std::vector<std::string> exported = {"export-firmware", "--out", (dir.path() / "e").string()};
    std::vector<std::string> simulated = {"simulate", "--out", (dir.path() / "s").string()};
    exported.insert(exported.end(), options.begin(), options.end());
    simulated.insert(simulated.end(), options.begin(), options.end());
    const CommandResult e = run_seaforce(exported, dir.path());
    const CommandResult s = run_seaforce(simulated, dir.path());
    EXPECT_EQ(e.exit_code, 2) << e.err;
    EXPECT_EQ(s.exit_code, 2) << s.err;
    EXPECT_EQ(e.err, s.err);
    EXPECT_NE(e.err.find("controller."), std::string::npos) << e.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "e"));
  }
}

TEST(CliExportFirmware, TheCHeaderCompilesAsStrictC99ForEveryKind) {
  ScratchDir dir("export_c99");
  const std::string include = std::string(SEAFORCE_SOURCE_DIR) + "/include";
  for (const ControllerRow& row : kControllerRegistry) {
    SCOPED_TRACE(std::string(row.name));
    const auto out = dir.path() / std::string(row.name);
    const CommandResult r = run_seaforce(
        {"export-firmware", "--controller", std::string(row.name), "--out", out.string()},
        dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("seaforce: export-firmware: " + std::string(row.name) + " at 3000 Hz"),
              std::string::npos)
        << r.out;
    for (const char* file : {"seaforce_params.h", "seaforce_law.hpp", "controller.yaml"}) {
      EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
    }
    const auto source = out / "use.c";
    write_file(source,
               "#include \"seaforce_params.h\"\n"
               "int main(void) {\n"
               "  sf_controller c;\n"
               "  return sf_controller_init(&c, &seaforce_exported_image) == SF_OK ? 0 : 1;\n"
               "}\n");
    const std::string command = "cc -std=c99 -Wall -Wextra -Werror -pedantic -fsyntax-only -I" +
                                shell_quote(include) + " -I" + shell_quote(out.string()) + " " +
                                shell_quote(source.string()) + " 2>" +
                                shell_quote((out / "cc.txt").string());
    EXPECT_EQ(std::system(command.c_str()), 0) << read_file(out / "cc.txt");
  }
}

}  // namespace
}  // namespace seaforce::testing
