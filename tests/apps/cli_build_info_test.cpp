// The build in every output: `seaforce --version`, and the "build" member of the JSON files the
// commands write (version, git revision, compiler, standard library), all the same build.
// Also pins the Monte Carlo perturbation draws, which are portable (core/portable_random.hpp).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

using nlohmann::json;

const std::vector<std::string> kShortRun = {"--set", "sim.duration=0.5", "--set",
                                            "human.release_time=0.25"};

std::vector<std::string> with_short_run(std::vector<std::string> args) {
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  return args;
}

// The build as --version states it.
json version_build(const std::filesystem::path& scratch) {
  const CommandResult r = run_seaforce({"--version"}, scratch);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  const std::regex line(R"(seaforce (\S+) \(([^,]+), ([^,]+), ([^,]+)\)\n)");
  EXPECT_TRUE(std::regex_match(r.out, m, line)) << r.out;
  if (m.size() != 5) return {};
  return {{"version", m[1]}, {"revision", m[2]}, {"compiler", m[3]}, {"standard_library", m[4]}};
}

TEST(CliBuildInfo, VersionNamesTheProjectVersionAndTheRevision) {
  ScratchDir dir("version");
  const json b = version_build(dir.path());
  EXPECT_EQ(b["version"], SEAFORCE_PROJECT_VERSION);
  EXPECT_FALSE(b["revision"].get<std::string>().empty());
  EXPECT_EQ(b["standard_library"], "libstdc++");
}

TEST(CliBuildInfo, EveryJsonOutputCarriesTheBuild) {
  ScratchDir dir("outputs");
  const json expected = version_build(dir.path());
  ASSERT_FALSE(expected.empty());

  const auto simulate = dir.path() / "simulate";
  ASSERT_EQ(run_seaforce(with_short_run({"simulate", "-q", "--out", simulate.string()}), dir.path())
                .exit_code,
            0);
  EXPECT_EQ(json::parse(read_file(simulate / "metrics.json"))["build"], expected);

  const auto sweep = dir.path() / "sweep";
  ASSERT_EQ(
      run_seaforce(with_short_run({"sweep", "-q", "--controller", "ila", "--out", sweep.string()}),
                   dir.path())
          .exit_code,
      0);
  EXPECT_EQ(json::parse(read_file(sweep / "sweep.json"))["build"], expected);

  const CommandResult analyze = run_seaforce({"analyze", "--json", "-"}, dir.path());
  ASSERT_EQ(analyze.exit_code, 0) << analyze.err;
  EXPECT_EQ(json::parse(analyze.out)["build"], expected);
}

// The perturbed values of the first samples, as sweep.csv writes them (shortest round-trip
// text). They are a pure function of seed, sample and field name, computed by portable code, so
// they are the same on every platform and standard library; a change here changes every
// published Monte Carlo result.
TEST(CliBuildInfo, MonteCarloDrawsArePinned) {
  ScratchDir dir("draws");
  auto draws = [&](const std::string& distribution) {
    const auto out = dir.path() / distribution;
    const CommandResult r = run_seaforce(
        {"sweep", "-q", "--controller", "ila", "--set", "sim.duration=0.2", "--set",
         "human.release_time=0.1", "--monte-carlo", "3", "--perturb", "plant.spring_stiffness=5%",
         "--seed", "1", "--distribution", distribution, "--out", out.string()},
        dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const Csv csv = read_csv(out / "sweep.csv");
    std::vector<std::string> values;
    for (const auto& row : csv.rows) values.push_back(row.at(csv.column("plant.spring_stiffness")));
    return values;
  };
  EXPECT_EQ(draws("uniform"), (std::vector<std::string>{"1.0368346008196347", "1.0736732947232936",
                                                        "1.054205527851366"}));
  EXPECT_EQ(draws("normal"), (std::vector<std::string>{"0.985182102045158", "0.9455263322515729",
                                                       "1.1131004085845453"}));
}

}  // namespace
}  // namespace seaforce::testing
