// The pictures and progress of the long commands: `simulate --plot` and `sweep --plot` write
// PNGs, --plot fails before simulating when Python cannot draw, progress goes to stderr as plain
// lines when stderr is not a terminal (and nowhere with -q), and simulate's summary line states
// the run's RMS error as metrics.json does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

// Short runs: 0.5 s at 3 kHz, a 20 Hz reference (10 periods), released at 0.25 s.
const std::vector<std::string> kShortRun = {"--set", "sim.duration=0.5",
                                            "--set", "human.release_time=0.25",
                                            "--set", "reference.frequency=20"};

std::vector<std::string> with_short_run(std::vector<std::string> args) {
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  return args;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// Sets an environment variable for one scope (the child process inherits it).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

TEST(CliPlot, SimulatePlotWritesTheFourPanelPngBesideTheTrace) {
  ScratchDir dir("simulate_plot");
  const auto out = dir.path() / "run";
  const CommandResult r =
      run_seaforce(with_short_run({"simulate", "--out", out.string(), "--plot"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_drawn_png(out / "four_panel.png", dir.path()));
  EXPECT_TRUE(std::filesystem::exists(out / "trace.csv"));
  EXPECT_NE(r.out.find("four_panel.png"), std::string::npos) << r.out;
}

TEST(CliPlot, SweepPlotWritesTheDistributionAndTheGridPngs) {
  ScratchDir dir("sweep_plot");
  const auto out = dir.path() / "sweep";
  const CommandResult r = run_seaforce(
      with_short_run({"sweep", "--out", out.string(), "--param", "human.stiffness=1:100:3:log",
                      "--controller", "ila,ilar", "--plot", "--quiet"}),
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_drawn_png(out / "sweep_distribution.png", dir.path()));
  EXPECT_TRUE(is_drawn_png(out / "sweep_grid.png", dir.path()));
}

TEST(CliPlot, PlotFailsBeforeSimulatingWhenPythonCannotDraw) {
  ScratchDir dir("plot_no_python");
  const ScopedEnv python("SEAFORCE_PYTHON", "/bin/false");
  const auto out = dir.path() / "run";
  const CommandResult r =
      run_seaforce(with_short_run({"simulate", "--out", out.string(), "--plot"}), dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot import matplotlib and numpy"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "trace.csv")) << "it simulated before failing";
  const CommandResult sweep =
      run_seaforce(with_short_run({"sweep", "--out", (dir.path() / "sweep").string(), "--param",
                                   "human.stiffness=1:100:2", "--plot"}),
                   dir.path());
  EXPECT_EQ(sweep.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sweep" / "sweep.csv"));
  // Without --plot, Python is not needed.
  EXPECT_EQ(run_seaforce(with_short_run({"simulate", "--out", out.string()}), dir.path()).exit_code,
            0);
}

TEST(CliProgress, SweepWritesPlainProgressLinesToStderrUnlessQuiet) {
  ScratchDir dir("sweep_progress");
  const std::vector<std::string> args = with_short_run(
      {"sweep", "--param", "human.stiffness=1:100:5", "--controller", "ila,ism", "--threads", "2"});
  std::vector<std::string> loud = args;
  loud.insert(loud.end(), {"--out", (dir.path() / "loud").string()});
  const CommandResult r = run_seaforce(loud, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // stderr is a file here: whole lines, no carriage-return redraws, the last one complete.
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_GE(count(r.err, "seaforce: sweep: "), 2u) << r.err;
  EXPECT_LE(count(r.err, "seaforce: sweep: "), 11u) << r.err;  // a tenth at a time
  EXPECT_NE(r.err.find("seaforce: sweep: 10/10 runs (100%)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 diverged"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("runs (100%)"), std::string::npos) << "progress leaked into stdout";

  std::vector<std::string> quiet = args;
  quiet.insert(quiet.end(), {"--out", (dir.path() / "quiet").string(), "-q"});
  const CommandResult q = run_seaforce(quiet, dir.path());
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.err, "");
}

TEST(CliSummary, SimulateSummaryLineCarriesTheRunsRmsAndMaxAndDivergence) {
  ScratchDir dir("simulate_summary");
  const auto out = dir.path() / "run";
  const CommandResult r =
      run_seaforce(with_short_run({"simulate", "--out", out.string()}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json metrics = nlohmann::json::parse(read_file(out / "metrics.json"));
  const double rms = metrics["whole_run"]["error"]["rms"].get<double>();
  const double max = metrics["whole_run"]["error"]["max_abs"].get<double>();
  std::smatch m;
  const std::regex line(
      R"(RMS error ([0-9.eE+-]+) Nm, max ([0-9.eE+-]+) Nm, not diverged; wrote )");
  ASSERT_TRUE(std::regex_search(r.out, m, line)) << r.out;
  EXPECT_NEAR(std::stod(m[1].str()), rms, 5e-4 * rms);  // printed with 4 significant digits
  EXPECT_NEAR(std::stod(m[2].str()), max, 5e-4 * max);
  EXPECT_NE(r.out.find(out.string()), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line";
}

}  // namespace
}  // namespace seaforce::testing
