// `seaforce simulate` end to end: the files it writes, their columns and keys, the effective
// configuration reproducing the run, --set changing it, and bad input giving exit code 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

// Short runs: 0.5 s at 3 kHz, a 20 Hz reference (10 periods), released at 0.25 s.
const std::vector<std::string> kShortRun = {"--set", "sim.duration=0.5",
                                            "--set", "human.release_time=0.25",
                                            "--set", "reference.frequency=20"};

std::vector<std::string> simulate_args(const std::filesystem::path& out,
                                       std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"simulate", "--out", out.string()};
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

double max_abs_column(const Csv& csv, const std::string& name) {
  const std::size_t c = csv.column(name);
  double m = 0.0;
  for (const auto& row : csv.rows) m = std::max(m, std::abs(std::stod(row.at(c))));
  return m;
}

std::size_t empty_cells(const Csv& csv, const std::string& name) {
  const std::size_t c = csv.column(name);
  return static_cast<std::size_t>(std::count_if(
      csv.rows.begin(), csv.rows.end(), [c](const auto& row) { return row.at(c).empty(); }));
}

TEST(CliSimulate, WritesTheDocumentedColumns) {
  ScratchDir dir("columns");
  const CommandResult r = run_seaforce(simulate_args(dir.path() / "run"), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(dir.path() / "run" / "trace.csv");
  for (const char* column :
       {"t", "tau_d", "tau_s", "tau_s_meas", "tau_m", "tau_m_delivered", "theta_m", "theta_h",
        "omega_m", "omega_h", "w", "tau_r", "tau_contact", "tau_human", "status"}) {
    EXPECT_LT(csv.column(column), csv.header.size()) << column;
  }
  EXPECT_EQ(csv.rows.size(), 1500u);  // 0.5 s * 3000 Hz
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.header.size());
  EXPECT_EQ(std::stod(csv.rows[1].at(csv.column("t"))), 1.0 / 3000.0);
  // ILA has a sliding variable and no reference model: w everywhere, tau_r nowhere.
  EXPECT_EQ(empty_cells(csv, "w"), 0u);
  EXPECT_EQ(empty_cells(csv, "tau_r"), csv.rows.size());
  EXPECT_EQ(empty_cells(csv, "tau_s"), 0u);
}

TEST(CliSimulate, UndefinedColumnsAreEmptyCellsPerController) {
  ScratchDir dir("per_controller");
  {
    const CommandResult r = run_seaforce(
        simulate_args(dir.path() / "adaptive", {"--controller", "adaptive"}), dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv csv = read_csv(dir.path() / "adaptive" / "trace.csv");
    EXPECT_EQ(empty_cells(csv, "tau_r"), 0u);
    EXPECT_EQ(empty_cells(csv, "w"), csv.rows.size());
  }
  {
    const CommandResult r =
        run_seaforce(simulate_args(dir.path() / "pid", {"--controller", "pid"}), dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv csv = read_csv(dir.path() / "pid" / "trace.csv");
    EXPECT_EQ(empty_cells(csv, "w"), csv.rows.size());
    EXPECT_EQ(empty_cells(csv, "tau_r"), csv.rows.size());
    EXPECT_EQ(empty_cells(csv, "tau_m"), 0u);
  }
}

TEST(CliSimulate, MetricsJsonHasTheDocumentedKeys) {
  ScratchDir dir("metrics");
  const CommandResult r = run_seaforce(simulate_args(dir.path() / "run"), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir.path() / "run" / "metrics.json"));
  EXPECT_EQ(j["controller"], "ila");
  EXPECT_EQ(j["samples"], 1500);
  EXPECT_EQ(j["divergence"]["diverged"], false);
  const auto& whole = j["whole_run"];
  for (const char* key : {"rms", "max_abs", "mean"}) {
    EXPECT_TRUE(whole["error"][key].is_number()) << key;
  }
  EXPECT_TRUE(whole["effort"]["rms"].is_number());
  EXPECT_TRUE(whole["chattering"]["rms_above_cutoff"].is_number());
  EXPECT_EQ(whole["contact"]["peak"], 0.0);
  // Held window: [0.05, 0.25) = 4 periods of 20 Hz; released: [0.30, 0.5) = 4 periods.
  for (const char* window : {"before_release", "after_release"}) {
    const auto& w = j["windows"][window];
    ASSERT_TRUE(w.is_object()) << window;
    EXPECT_EQ(w["periodic"]["periods"], 4) << window;
    for (const char* key : {"rms_mean", "rms_std", "max_mean", "max_std"}) {
      EXPECT_TRUE(w["periodic"][key].is_number()) << window << " " << key;
    }
    EXPECT_GT(w["periodic"]["max_mean"].get<double>(), w["periodic"]["rms_mean"].get<double>());
  }
  EXPECT_NEAR(j["windows"]["before_release"]["begin"].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(j["windows"]["after_release"]["begin"].get<double>(), 0.30, 1e-12);
}

TEST(CliSimulate, EffectiveConfigReproducesTheRun) {
  ScratchDir dir("round_trip");
  const auto first = dir.path() / "first";
  ASSERT_EQ(run_seaforce(simulate_args(first, {"--controller", "ilar", "--set",
                                               "controller.nominal.spring_stiffness=1.0"}),
                         dir.path())
                .exit_code,
            0);
  const auto config = first / "config.yaml";
  ASSERT_TRUE(std::filesystem::exists(config));
  const auto second = dir.path() / "second";
  const CommandResult r =
      run_seaforce({"simulate", "--config", config.string(), "--out", second.string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(first / "trace.csv"), read_file(second / "trace.csv"));
  EXPECT_EQ(read_file(first / "config.yaml"), read_file(second / "config.yaml"));
  EXPECT_NE(read_file(config).find("kind: ilar"), std::string::npos);
}

TEST(CliSimulate, SetChangesTheRun) {
  ScratchDir dir("set");
  ASSERT_EQ(run_seaforce(simulate_args(dir.path() / "a"), dir.path()).exit_code, 0);
  ASSERT_EQ(run_seaforce(simulate_args(dir.path() / "b", {"--set", "reference.amplitude=0.1"}),
                         dir.path())
                .exit_code,
            0);
  EXPECT_NEAR(max_abs_column(read_csv(dir.path() / "a" / "trace.csv"), "tau_d"), 0.2, 1e-3);
  EXPECT_NEAR(max_abs_column(read_csv(dir.path() / "b" / "trace.csv"), "tau_d"), 0.1, 1e-3);
}

TEST(CliSimulate, ConfigFileIsRead) {
  ScratchDir dir("config_file");
  write_file(dir.path() / "x.yaml",
             "name: from_file\nreference:\n  kind: zero\nsim:\n  duration: 0.1\n"
             "human:\n  schedule: free\n");
  const CommandResult r = run_seaforce({"simulate", "--config", (dir.path() / "x.yaml").string(),
                                        "--out", (dir.path() / "run").string()},
                                       dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(dir.path() / "run" / "trace.csv");
  EXPECT_EQ(csv.rows.size(), 300u);
  EXPECT_EQ(max_abs_column(csv, "tau_d"), 0.0);
  const auto j = nlohmann::json::parse(read_file(dir.path() / "run" / "metrics.json"));
  EXPECT_EQ(j["scenario"], "from_file");
  EXPECT_TRUE(j["windows"]["free"].is_object());
}

TEST(CliSimulate, BadConfigExitsWithTwoNamingTheField) {
  ScratchDir dir("bad_config");
  const auto file = dir.path() / "bad.yaml";
  write_file(file, "plant:\n  spring_stiffness: -1\n");
  const CommandResult r = run_seaforce(
      {"simulate", "--config", file.string(), "--out", (dir.path() / "o").string()}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "seaforce: error: " + file.string() +
                       ":2: plant.spring_stiffness = -1 is out of range: allowed (0, 1e+06] "
                       "Nm/rad\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o" / "trace.csv"));
}

TEST(CliSimulate, TraceFormatHdf5WritesTraceH5InsteadOfTheCsv) {
  ScratchDir dir("hdf5");
  const CommandResult r =
      run_seaforce(simulate_args(dir.path() / "run", {"--trace-format", "hdf5"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trace.h5"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run" / "trace.csv"));
  ASSERT_TRUE(std::filesystem::exists(dir.path() / "run" / "trace.h5"));
  const std::string h5 = read_file(dir.path() / "run" / "trace.h5");
  EXPECT_EQ(h5.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));

  const CommandResult bad =
      run_seaforce(simulate_args(dir.path() / "bad", {"--trace-format", "parquet"}), dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--trace-format"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("csv,hdf5"), std::string::npos) << bad.err;
}

TEST(CliSimulate, BadOverrideExitsWithTwo) {
  ScratchDir dir("bad_set");
  const CommandResult r = run_seaforce(
      simulate_args(dir.path() / "o", {"--set", "controller.switching_gian=0.2"}), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("seaforce: error: --set 'controller.switching_gian=0.2': unknown key", 0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("did you mean 'controller.switching_gain'?"), std::string::npos);
}

TEST(CliSimulate, UnknownControllerExitsWithTwo) {
  ScratchDir dir("bad_controller");
  const CommandResult r =
      run_seaforce(simulate_args(dir.path() / "o", {"--controller", "lqr"}), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("controller.kind = 'lqr' is not allowed"), std::string::npos) << r.err;
}

TEST(CliSimulate, MissingConfigFileExitsWithTwo) {
  ScratchDir dir("missing_config");
  const CommandResult r = run_seaforce(
      {"simulate", "--config", "/nonexistent.yaml", "--out", (dir.path() / "o").string()},
      dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaforce: error: /nonexistent.yaml: cannot read the configuration: No such file "
            "or directory\n");
}

TEST(CliSimulate, MissingOutIsAUsageError) {
  ScratchDir dir("missing_out");
  const CommandResult r = run_seaforce({"simulate"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("seaforce: error: ", 0), 0u);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST(CliSimulate, UnwritableOutputIsARuntimeFailure) {
  ScratchDir dir("unwritable");
  write_file(dir.path() / "a_file", "x");
  const CommandResult r = run_seaforce(simulate_args(dir.path() / "a_file" / "sub"), dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("seaforce: error: ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace seaforce::testing
