// `seaforce sweep` end to end: the grid's rows, columns and order, independence from the thread
// count, agreement with `seaforce simulate` at a grid point, reproducible Monte Carlo runs in
// which the controller keeps its nominal model, and bad options exiting with 2.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

using nlohmann::json;

// Short runs: 0.5 s at 3 kHz, a 20 Hz reference (10 periods), released at 0.25 s.
const std::vector<std::string> kShortRun = {"--set", "sim.duration=0.5",
                                            "--set", "human.release_time=0.25",
                                            "--set", "reference.frequency=20"};

std::vector<std::string> sweep_args(const std::filesystem::path& out,
                                    std::vector<std::string> extra) {
  std::vector<std::string> args = {"sweep", "--out", out.string()};
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const std::string& cell(const Csv& csv, std::size_t row, const std::string& column) {
  const std::size_t c = csv.column(column);
  EXPECT_LT(c, csv.header.size()) << column;
  return csv.rows.at(row).at(c);
}

TEST(ToolsSweep, GridOfThreePointsAndTwoControllersWritesSixOrderedRows) {
  ScratchDir dir("sweep_grid");
  const auto out = dir.path() / "sweep";
  const CommandResult r = run_seaforce(
      sweep_args(out, {"--param", "human.stiffness=1:100:3:log", "--controller", "ilar,ila",
                       "--metric", "after_release.rms_mean,sliding.inside_boundary"}),
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("after_release.rms_mean [Nm]  sliding.inside_boundary [-]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("lowest after_release.rms_mean per controller"), std::string::npos);
  const Csv csv = read_csv(out / "sweep.csv");
  ASSERT_EQ(csv.rows.size(), 6u);
  const std::vector<std::string> leading = {"controller",    "human.stiffness",
                                            "diverged",      "divergence_reason",
                                            "whole_run.rms", "whole_run.max_abs"};
  ASSERT_GE(csv.header.size(), leading.size());
  for (std::size_t i = 0; i < leading.size(); ++i) EXPECT_EQ(csv.header[i], leading[i]);
  for (const char* column :
       {"before_release.rms_mean", "before_release.rms_std", "before_release.max_mean",
        "before_release.max_std", "after_release.rms_mean", "after_release.rms_std",
        "after_release.max_mean", "after_release.max_std", "chattering.rms_above_cutoff",
        "effort.rms", "effort.max_abs", "sliding.inside_boundary"}) {
    EXPECT_LT(csv.column(column), csv.header.size()) << column;
  }
  // Controllers in the order listed, the grid in increasing order within each.
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"ilar", "1"}, {"ilar", "10"}, {"ilar", "100"}, {"ila", "1"}, {"ila", "10"}, {"ila", "100"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), csv.header.size());
    EXPECT_EQ(cell(csv, i, "controller"), expected[i].first);
    EXPECT_EQ(cell(csv, i, "human.stiffness"), expected[i].second);
    EXPECT_EQ(cell(csv, i, "diverged"), "0");
    const double rms = std::stod(cell(csv, i, "whole_run.rms"));
    EXPECT_GT(rms, 0.0);
    EXPECT_LT(rms, 0.2);  // below the 0.2 Nm reference amplitude: the loop tracks
  }
  const json j = json::parse(read_file(out / "sweep.json"));
  ASSERT_EQ(j["runs"].size(), 6u);
  EXPECT_EQ(j["runs"][1]["controller"], "ilar");
  EXPECT_EQ(j["runs"][1]["parameters"]["human.stiffness"].get<double>(), 10.0);
  EXPECT_EQ(j["parameters"][0]["values"], json::array({1.0, 10.0, 100.0}));
  EXPECT_EQ(j["best"].size(), 2u);
  // Progress on stderr, not a terminal here: plain lines ending with every run done.
  EXPECT_NE(r.err.find("seaforce: sweep: 6/6 runs (100%)"), std::string::npos) << r.err;
}

TEST(ToolsSweep, ResultsDoNotDependOnTheThreadCount) {
  ScratchDir dir("sweep_threads");
  const std::vector<std::string> grid = {"--param",      "controller.boundary_layer=10:40:3",
                                         "--param",      "human.damping=0.05:0.15:2",
                                         "--controller", "ila,ilar",
                                         "--quiet"};
  std::vector<std::string> one = grid, three = grid;
  one.insert(one.end(), {"--threads", "1"});
  three.insert(three.end(), {"--threads", "3"});
  ASSERT_EQ(run_seaforce(sweep_args(dir.path() / "one", one), dir.path()).exit_code, 0);
  ASSERT_EQ(run_seaforce(sweep_args(dir.path() / "three", three), dir.path()).exit_code, 0);
  const std::string a = read_file(dir.path() / "one" / "sweep.csv");
  EXPECT_EQ(a, read_file(dir.path() / "three" / "sweep.csv"));
  EXPECT_EQ(read_csv(dir.path() / "one" / "sweep.csv").rows.size(), 12u);  // 2 x 3 x 2
  // First --param slowest: the damping alternates within each boundary layer.
  const Csv csv = read_csv(dir.path() / "one" / "sweep.csv");
  EXPECT_EQ(cell(csv, 0, "controller.boundary_layer"), "10");
  EXPECT_EQ(cell(csv, 0, "human.damping"), "0.05");
  EXPECT_EQ(cell(csv, 1, "controller.boundary_layer"), "10");
  EXPECT_EQ(cell(csv, 1, "human.damping"), "0.15");
  EXPECT_EQ(cell(csv, 2, "controller.boundary_layer"), "25");
}

TEST(ToolsSweep, RowAgreesWithSimulateAtTheSamePoint) {
  ScratchDir dir("sweep_vs_simulate");
  ASSERT_EQ(run_seaforce(sweep_args(dir.path() / "sweep",
                                    {"--param", "controller.switching_gain=0.3:0.3:1", "-q"}),
                         dir.path())
                .exit_code,
            0);
  std::vector<std::string> simulate = {"simulate", "--out", (dir.path() / "sim").string(), "--set",
                                       "controller.switching_gain=0.3"};
  simulate.insert(simulate.end(), kShortRun.begin(), kShortRun.end());
  ASSERT_EQ(run_seaforce(simulate, dir.path()).exit_code, 0);
  const json metrics = json::parse(read_file(dir.path() / "sim" / "metrics.json"));
  const Csv csv = read_csv(dir.path() / "sweep" / "sweep.csv");
  ASSERT_EQ(csv.rows.size(), 1u);
  // The same deterministic simulation: equal to the last bit (both in round-trip form).
  EXPECT_EQ(std::stod(cell(csv, 0, "whole_run.rms")),
            metrics["whole_run"]["error"]["rms"].get<double>());
  EXPECT_EQ(std::stod(cell(csv, 0, "after_release.rms_mean")),
            metrics["windows"]["after_release"]["periodic"]["rms_mean"].get<double>());
}

TEST(ToolsSweep, MonteCarloIsReproducibleForASeed) {
  ScratchDir dir("sweep_mc");
  auto mc = [&](const std::string& name, const std::string& seed) {
    const auto out = dir.path() / name;
    const CommandResult r = run_seaforce(
        sweep_args(out, {"--controller", "ila,ilar", "--monte-carlo", "4", "--perturb",
                         "plant.spring_stiffness=5%", "--perturb", "plant.motor_inertia=10%",
                         "--seed", seed, "--threads", name == "b" ? "1" : "2"}),
        dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const auto a = mc("a", "7");
  const auto b = mc("b", "7");
  const auto c = mc("c", "8");
  EXPECT_EQ(read_file(a / "sweep.csv"), read_file(b / "sweep.csv"));
  EXPECT_EQ(read_file(a / "statistics.csv"), read_file(b / "statistics.csv"));
  EXPECT_NE(read_file(a / "sweep.csv"), read_file(c / "sweep.csv"));

  const Csv csv = read_csv(a / "sweep.csv");
  ASSERT_EQ(csv.rows.size(), 8u);  // 2 controllers x 4 samples
  std::set<std::string> stiffness;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double k = std::stod(cell(csv, i, "plant.spring_stiffness"));
    const double jm = std::stod(cell(csv, i, "plant.motor_inertia"));
    EXPECT_LE(std::abs(k / 1.040 - 1.0), 0.05);
    EXPECT_LE(std::abs(jm / 0.00041 - 1.0), 0.10);
    stiffness.insert(cell(csv, i, "plant.spring_stiffness"));
    // Sample k gets the same plant for both controllers (paired comparison).
    EXPECT_EQ(cell(csv, i, "plant.spring_stiffness"), cell(csv, i % 4, "plant.spring_stiffness"));
    EXPECT_EQ(cell(csv, i, "sample"), std::to_string(i % 4));
  }
  EXPECT_EQ(stiffness.size(), 4u);  // four distinct draws

  const json j = json::parse(read_file(a / "sweep.json"));
  ASSERT_EQ(j["statistics"].size(), 2u);
  const json& ila = j["statistics"][0];
  EXPECT_EQ(ila["controller"], "ila");
  EXPECT_EQ(ila["runs"].get<int>(), 4);
  EXPECT_EQ(ila["diverged"].get<int>(), 0);
  const json& rms = ila["metrics"]["whole_run.rms"];
  double worst = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double v = std::stod(cell(csv, i, "whole_run.rms"));
    worst = std::max(worst, v);
    sum += v;
  }
  EXPECT_EQ(rms["worst"].get<double>(), worst);
  EXPECT_NEAR(rms["mean"].get<double>(), sum / 4.0, 1e-15);
  EXPECT_GT(rms["std"].get<double>(), 0.0);
}

TEST(ToolsSweep, PerturbedPlantKeepsTheNominalModel) {
  ScratchDir dir("sweep_nominal");
  const auto out = dir.path() / "mc";
  ASSERT_EQ(
      run_seaforce(sweep_args(out, {"--monte-carlo", "1", "--perturb", "plant.spring_stiffness=20%",
                                    "--distribution", "normal", "-q"}),
                   dir.path())
          .exit_code,
      0);
  const Csv csv = read_csv(out / "sweep.csv");
  ASSERT_EQ(csv.rows.size(), 1u);
  const std::string k = cell(csv, 0, "plant.spring_stiffness");
  EXPECT_NE(k, "1.04");
  EXPECT_LE(std::abs(std::stod(k) / 1.04 - 1.0), 3 * 0.20);  // truncated at 3 sigma

  // The same plant, the controller pinned to the unperturbed nominal stiffness: the same run.
  auto simulate = [&](const std::string& name, bool pin_nominal) {
    std::vector<std::string> args = {"simulate", "--out", (dir.path() / name).string(), "--set",
                                     "plant.spring_stiffness=" + k};
    if (pin_nominal) args.insert(args.end(), {"--set", "controller.nominal.spring_stiffness=1.04"});
    args.insert(args.end(), kShortRun.begin(), kShortRun.end());
    EXPECT_EQ(run_seaforce(args, dir.path()).exit_code, 0);
    return json::parse(read_file(dir.path() / name / "metrics.json"))["whole_run"]["error"]["rms"]
        .get<double>();
  };
  const double swept = std::stod(cell(csv, 0, "whole_run.rms"));
  EXPECT_EQ(swept, simulate("pinned", true));
  EXPECT_NE(swept, simulate("following", false));  // a controller that knew the new stiffness
}

TEST(ToolsSweep, BadOptionsExitWithTwoNamingTheProblem) {
  ScratchDir dir("sweep_bad");
  struct Case {
    std::vector<std::string> extra;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"--param", "human.stifness=1:10:3"},
       "--param 'human.stifness=1:10:3': unknown key 'human.stifness' (did you mean "
       "'human.stiffness'?)"},
      {{"--param", "human.stiffness=1:10"}, "expected dotted.key=START:STOP:N"},
      {{"--param", "human.stiffness=1-10:3"}, "expected dotted.key=START:STOP:N"},
      {{"--param", "human.stiffness=a:10:3"}, "START 'a' is not a finite number"},
      {{"--param", "human.stiffness=1:10:0"}, "N = 0"},
      {{"--param", "human.stiffness=1:10:2.5"}, "N '2.5' is not a whole number"},
      {{"--param", "human.stiffness=0:10:3:log"}, "a log range needs START > 0"},
      {{"--param", "human.stiffness=1:10:3:lin"}, "must be 'log'"},
      {{"--param", "human.schedule=1:2:2"}, "human.schedule is not a number"},
      {{"--param", "sensors.actuation_delay_samples=0:1:3"}, "whole number"},
      {{"--param", "human.stiffness=-5:5:3"}, "human.stiffness = -5 is out of range"},
      {{"--param", "human.stiffness=1:2:2", "--param", "human.stiffness=3:4:2"}, "swept twice"},
      {{"--controller", "ila,foo"}, "foo"},
      {{"--controller", "ila,ila"}, "listed twice"},
      {{"--controller", "ila,ilar", "--set", "controller.kind=sm"},
       "would replace every controller"},
      {{"--metric", "whole_run.rmss"}, "--metric 'whole_run.rmss': unknown metric"},
      {{"--monte-carlo", "3"}, "needs at least one --perturb"},
      {{"--perturb", "plant.spring_stiffness=5%"}, "--perturb needs --monte-carlo"},
      {{"--monte-carlo", "2", "--perturb", "plant.spring_stiffness=5"}, "must be a percentage"},
      {{"--monte-carlo", "2", "--perturb", "plant.spring_stiffness=150%"}, "allowed (0, 100)%"},
      {{"--monte-carlo", "2", "--perturb", "plant.spring_stifness=5%"}, "unknown key"},
      {{"--monte-carlo", "2", "--perturb", "plant.spring_stiffness=5%", "--distribution", "beta"},
       "--distribution 'beta'"},
      {{"--threads", "0"}, "--threads"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_seaforce(sweep_args(dir.path() / "out", c.extra), dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.expected << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("seaforce: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  // Nothing ran: no output directory was made by a rejected sweep.
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "sweep.csv"));
}

}  // namespace
}  // namespace seaforce::testing
