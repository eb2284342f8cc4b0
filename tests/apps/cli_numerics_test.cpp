// Numerics that never lie, end to end (issue 9): an integrator that would blow up is refused
// before the run, a loop lost in saturation is reported diverged, and what a run writes keeps
// "undefined" (empty cell) apart from "failed" (nan).

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

nlohmann::json read_json(const std::filesystem::path& file) {
  return nlohmann::json::parse(read_file(file));
}

// The example: ended in NaN with exit code 0 before.
TEST(CliNumerics, AStiffSpringThatRk4CannotFollowIsRefusedNamingTheRemedy) {
  ScratchDir dir("stiff");
  const auto out = dir.path() / "run";
  const CommandResult r =
      run_seaforce({"simulate", "--controller", "pd", "--set", "plant.spring_stiffness=1e6",
                    "--set", "sim.duration=2", "--out", out.string()},
                   dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* part : {"sim.plant_substeps = 4", "RK4", "fastest mode",
                           "sim.plant_substeps >= 10", "sim.integrator = exact"}) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out / "trace.csv"));

  // With the remedy the run is finite: no nan cell, and w (PD has none) empty everywhere.
  const CommandResult fixed = run_seaforce(
      {"simulate", "--controller", "pd", "--set", "plant.spring_stiffness=1e6", "--set",
       "sim.duration=2", "--set", "sim.integrator=exact", "--out", out.string()},
      dir.path());
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const Csv csv = read_csv(out / "trace.csv");
  const std::size_t w = csv.column("w");
  for (const auto& row : csv.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      ASSERT_NE(row[c], "nan") << csv.header[c];
      if (c == w) {
        ASSERT_TRUE(row[c].empty());
      } else if (csv.header[c] != "tau_r") {
        ASSERT_FALSE(row[c].empty()) << csv.header[c];
      }
    }
  }
}

// Before: exit 0, "diverged": false, with the command saturated 70 % of the time and an error
// RMS nine times the reference's.
TEST(CliNumerics, ALoopLostInSaturationIsReportedDiverged) {
  ScratchDir dir("saturated");
  const auto out = dir.path() / "run";
  const CommandResult r = run_seaforce(
      {"simulate", "--set", "sim.control_rate=100", "--set", "sensors.velocity_cutoff=50", "--set",
       "sensors.acceleration_cutoff=15", "--out", out.string()},
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;  // finite: a result, not a failure
  EXPECT_NE(r.out.find("DIVERGED (saturated_oscillation"), std::string::npos) << r.out;
  const nlohmann::json d = read_json(out / "metrics.json")["divergence"];
  EXPECT_TRUE(d["diverged"].get<bool>());
  EXPECT_EQ(d["reason"], "saturated_oscillation");
  EXPECT_GE(d["saturated_share"].get<double>(), 0.5);
  EXPECT_GE(d["error_to_reference"].get<double>(), 3.0);
}

TEST(CliNumerics, TheHealthyDefaultRunIsNotDiverged) {
  ScratchDir dir("healthy");
  const auto out = dir.path() / "run";
  const CommandResult r = run_seaforce({"simulate", "--out", out.string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json d = read_json(out / "metrics.json")["divergence"];
  EXPECT_FALSE(d["diverged"].get<bool>());
  EXPECT_TRUE(d["time"].is_null());  // does not apply
  EXPECT_LT(d["saturated_share"].get<double>(), 0.5);
}

// Before: the adaptive law ran with a 1e-6 Nm command and status 0, exit 0.
TEST(CliNumerics, TheAdaptiveLawOnASpringTooStiffForItIsRefused) {
  ScratchDir dir("adaptive");
  const CommandResult r =
      run_seaforce({"simulate", "--controller", "adaptive", "--set", "plant.spring_stiffness=1e5",
                    "--out", (dir.path() / "run").string()},
                   dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("controller.tracking_bandwidth"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controller.nominal.spring_stiffness = 1e+05"), std::string::npos) << r.err;
}

TEST(CliNumerics, ASweepOverTheStiffSpringIsRefusedBeforeAnyRun) {
  ScratchDir dir("sweep");
  const CommandResult r =
      run_seaforce({"sweep", "--param", "plant.spring_stiffness=1e5:1e6:2", "--set",
                    "sim.duration=2", "--out", (dir.path() / "sweep").string(), "--quiet"},
                   dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("sim.integrator = exact"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sweep" / "sweep.csv"));
}

}  // namespace
}  // namespace seaforce::testing
