// `seaforce tune` end to end: tuned.yaml is a complete scenario that simulate runs and that holds
// the tuned value, tune.json lists every evaluation and the held-out result (the tuned gains
// better than the start there), --plot draws the convergence and stderr shows the best value
// so far, a problem without a feasible candidate exits with 5 and writes no tuned.yaml, and a
// bad --param exits with 2 naming it.

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

using nlohmann::json;

std::vector<std::string> tune_args(const std::filesystem::path& out,
                                   std::vector<std::string> extra) {
  std::vector<std::string> args = {"tune",
                                   "--out",
                                   out.string(),
                                   "--controller",
                                   "ila",
                                   "--set",
                                   "sim.duration=0.5",
                                   "--set",
                                   "human.schedule=held",
                                   "--set",
                                   "reference.frequency=10",
                                   "--param",
                                   "controller.boundary_layer=5:40",
                                   "--monte-carlo",
                                   "3",
                                   "--perturb",
                                   "human.stiffness=50%",
                                   "--budget",
                                   "12",
                                   "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(ToolsTune, WritesALoadableTunedScenarioAndEveryEvaluation) {
  ScratchDir dir("tune");
  const auto out = dir.path() / "tune";
  const CommandResult r = run_seaforce(tune_args(out, {}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("held-out change: -"), std::string::npos) << r.out;

  const json j = json::parse(read_file(out / "tune.json"));
  EXPECT_EQ(j["command"], "tune");
  EXPECT_EQ(j["optimizer"]["library"], "pagmo");
  ASSERT_EQ(j["evaluations"].size(), 12u);
  EXPECT_EQ(j["evaluations"][0]["parameters"]["controller.boundary_layer"].get<double>(), 20.0);
  for (const json& e : j["evaluations"]) EXPECT_EQ(e["samples"].get<int>(), 3);
  const json& held = j["held_out"];
  EXPECT_EQ(held["seed"].get<int>(), 2);
  const double start = held["start"]["objective"].get<double>();
  const double tuned = held["tuned"]["objective"].get<double>();
  EXPECT_LT(tuned, start);
  const double phi = j["parameters"][0]["tuned"].get<double>();

  // tuned.yaml runs as it is and holds the tuned boundary layer.
  const auto sim = dir.path() / "sim";
  const CommandResult s = run_seaforce(
      {"simulate", "--config", (out / "tuned.yaml").string(), "--out", sim.string()}, dir.path());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const CommandResult show =
      run_seaforce({"show-config", "--config", (out / "tuned.yaml").string()}, dir.path());
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("kind: ila"), std::string::npos);
  const json metrics = json::parse(read_file(sim / "metrics.json"));
  EXPECT_TRUE(metrics.contains("whole_run"));
  const std::string yaml = read_file(out / "tuned.yaml");
  const std::size_t at = yaml.find("boundary_layer: ");
  ASSERT_NE(at, std::string::npos) << yaml;
  EXPECT_DOUBLE_EQ(std::stod(yaml.substr(at + 16)), phi);
}

TEST(ToolsTune, PlotAndProgressShowTheBestValueSoFar) {
  ScratchDir dir("tune_plot");
  const auto out = dir.path() / "tune";
  std::vector<std::string> args = tune_args(out, {"--plot"});
  args.erase(std::find(args.begin(), args.end(), "--quiet"));
  const CommandResult r = run_seaforce(args, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_drawn_png(out / "tune_convergence.png", dir.path()));
  // One line per candidate on stderr, each with the best so far.
  EXPECT_NE(r.err.find("seaforce: tune: [1/12] whole_run.rms mean "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seaforce: tune: [12/12] "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", best "), std::string::npos) << r.err;
}

TEST(ToolsTune, NoFeasibleCandidateExitsFiveWithoutATunedScenario) {
  ScratchDir dir("tune_infeasible");
  const auto out = dir.path() / "tune";
  const CommandResult r =
      run_seaforce(tune_args(out, {"--limit", "effort.rms<=0.000001"}), dir.path());
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("no feasible candidate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit effort.rms<=0.000001 broken"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "tune.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "tuned.yaml"));
}

TEST(ToolsTune, BadParameterExitsTwoNamingIt) {
  ScratchDir dir("tune_bad");
  const auto out = dir.path() / "tune";
  std::vector<std::string> args = tune_args(out, {"--param", "controller.kind=1:2"});
  const CommandResult r = run_seaforce(args, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--param 'controller.kind=1:2'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace seaforce::testing
