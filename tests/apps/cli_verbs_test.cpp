// The informational verbs, --help and --version, and the generated configuration reference.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli_support_test.hpp"
#include "seaforce/control/controller_registry.hpp"

namespace seaforce::testing {
namespace {

const std::filesystem::path kRepository(SEAFORCE_SOURCE_DIR);

TEST(CliVerbs, HelpListsTheVerbsAndExitsZero) {
  ScratchDir dir("help");
  const CommandResult r = run_seaforce({"--help"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* verb : {"simulate", "controllers", "scenarios", "config-doc", "show-config"}) {
    EXPECT_NE(r.out.find(verb), std::string::npos) << verb;
  }
}

TEST(CliVerbs, EveryVerbHasHelp) {
  ScratchDir dir("verb_help");
  for (const char* verb : {"simulate", "controllers", "scenarios", "config-doc", "show-config"}) {
    const CommandResult r = run_seaforce({verb, "--help"}, dir.path());
    EXPECT_EQ(r.exit_code, 0) << verb;
    EXPECT_NE(r.out.find(std::string("Usage: ")), std::string::npos) << verb;
  }
  const CommandResult simulate = run_seaforce({"simulate", "--help"}, dir.path());
  for (const char* option : {"--config", "--controller", "--set", "--out"}) {
    EXPECT_NE(simulate.out.find(option), std::string::npos) << option;
  }
}

TEST(CliVerbs, VersionPrintsTheProjectVersion) {
  ScratchDir dir("version");
  const CommandResult r = run_seaforce({"--version"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("seaforce 0.", 0), 0u) << r.out;
}

TEST(CliVerbs, NoVerbOrAnUnknownOneIsAUsageError) {
  ScratchDir dir("usage");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, std::vector<std::string>{"simulat"},
        std::vector<std::string>{"controllers", "--bogus"}}) {
    const CommandResult r = run_seaforce(args, dir.path());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind("seaforce: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}

TEST(CliVerbs, ControllersListsEveryKindWithItsLaw) {
  ScratchDir dir("controllers");
  const CommandResult r = run_seaforce({"controllers"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  std::istringstream lines(r.out);
  std::vector<std::string> first_words;
  for (std::string line; std::getline(lines, line);) {
    first_words.push_back(line.substr(0, line.find(' ')));
  }
  std::vector<std::string> expected;
  for (const seaforce::ControllerRow& row : seaforce::kControllerRegistry) {
    expected.emplace_back(row.name);
  }
  EXPECT_EQ(first_words, expected);
  EXPECT_NE(r.out.find("Eq. (7)"), std::string::npos);
}

TEST(CliVerbs, ScenariosListsEveryShippedFile) {
  ScratchDir dir("scenarios");
  const CommandResult r = run_seaforce({"scenarios"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const auto& entry : std::filesystem::directory_iterator(kRepository / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NE(r.out.find(entry.path().filename().string()), std::string::npos) << entry.path();
  }
}

TEST(CliVerbs, ScenariosReportsAFileThatDoesNotLoad) {
  ScratchDir dir("scenarios_bad");
  write_file(dir.path() / "good.yaml", "name: good\ndescription: fine\n");
  write_file(dir.path() / "bad.yaml", "name: bad\nplant:\n  sprin_stiffness: 1\n");
  const CommandResult r = run_seaforce({"scenarios", "--dir", dir.path().string()}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("good: fine"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("bad.yaml:3: unknown key 'plant.sprin_stiffness'"), std::string::npos)
      << r.err;
}

TEST(CliVerbs, ShowConfigPrintsTheEffectiveConfiguration) {
  ScratchDir dir("show_config");
  const CommandResult r =
      run_seaforce({"show-config", "--set", "plant.spring_stiffness=2"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The nominal model follows the plant.
  EXPECT_NE(r.out.find("plant:\n  spring_stiffness: 2 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  nominal:\n    spring_stiffness: 2 "), std::string::npos) << r.out;
}

// docs/configuration.md is generated: it must be what `seaforce config-doc` prints now.
TEST(CliVerbs, ConfigurationReferenceIsUpToDate) {
  ScratchDir dir("config_doc");
  const CommandResult r = run_seaforce({"config-doc"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("| `plant.spring_stiffness` | number | `1.04` | Nm/rad | (0, 1e+06] |"),
            std::string::npos);
  EXPECT_EQ(read_file(kRepository / "docs" / "configuration.md"), r.out)
      << "regenerate: seaforce config-doc > docs/configuration.md";
}

}  // namespace
}  // namespace seaforce::testing
