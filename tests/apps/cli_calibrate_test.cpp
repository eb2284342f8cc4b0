// `seaforce calibrate` end to end: the paper's spec on a small budget, the files it writes and
// what they hold; a fit with no finite evaluation exits 5 without calibrated.yaml; a bad option
// is a configuration error naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

const std::filesystem::path kRepository(SEAFORCE_SOURCE_DIR);
const std::string kPaperSpec = (kRepository / "configs" / "calibration" / "paper.yaml").string();

TEST(CliCalibrate, PaperSpecFitsTheFitTargetsAndPredictsTheOthers) {
  ScratchDir dir("calibrate_paper");
  const auto out = dir.path() / "out";
  const CommandResult r = run_seaforce(
      {"calibrate", "--spec", kPaperSpec, "--out", out.string(), "--quick", "--budget", "24", "-q"},
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("high_ila_rms"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(out / "calibrate.txt").substr(0, 20), r.out.substr(r.out.find('\n') + 1, 20));

  const auto j = nlohmann::json::parse(read_file(out / "calibrate.json"));
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["optimizer"]["library"], "nlopt");
  ASSERT_EQ(j["targets"].size(), 14u);
  std::set<std::string> fit;
  for (const auto& t : j["targets"]) {
    if (t["role"] == "fit") fit.insert(t["id"].get<std::string>());
    EXPECT_TRUE(t["before"].is_number()) << t["id"];
    EXPECT_TRUE(t["after"].is_number()) << t["id"];
  }
  EXPECT_EQ(fit.size(), 6u);
  EXPECT_TRUE(fit.contains("high_ila_rms") && fit.contains("low_ad_rms"));
  // The search saw only the fit targets, never the predictions.
  ASSERT_GE(j["evaluations"].size(), 12u);
  EXPECT_LE(j["evaluations"].size(), 24u);
  for (const auto& e : j["evaluations"]) {
    std::set<std::string> seen;
    for (const auto& [id, value] : e["fit_targets"].items()) seen.insert(id);
    EXPECT_EQ(seen, fit);
  }
  // The fit is the best evaluation, and no worse than the shipped values (the first start).
  const double best = j["evaluations"][j["best"].get<std::size_t>()]["cost"].get<double>();
  EXPECT_DOUBLE_EQ(j["cost_after"].get<double>(), best);
  EXPECT_LE(best, j["cost_before"].get<double>());
  EXPECT_DOUBLE_EQ(j["evaluations"][0]["cost"].get<double>(), j["cost_before"].get<double>());

  const std::string yaml = read_file(out / "calibrated.yaml");
  for (const auto& p : j["parameters"]) {
    const std::string path = p["path"];
    const std::string key = path.substr(path.rfind('.') + 1);
    EXPECT_NE(yaml.find(key + ": "), std::string::npos) << yaml;
  }

  // reproduce measures what calibrate reported: its Table 4 with the shipped scenarios is the
  // "before" column, and with --model calibrated.yaml the "after" column.
  const auto table4 = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"reproduce", "--quick", "--no-plots",
                                     "-q",        "--out",   (dir.path() / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult rr = run_seaforce(args, dir.path());
    EXPECT_EQ(rr.exit_code, 0) << rr.err;
    return nlohmann::json::parse(read_file(dir.path() / name / "summary.json"))["table4_nm"];
  };
  const auto shipped = table4({}, "shipped");
  const auto calibrated = table4({"--model", (out / "calibrated.yaml").string()}, "calibrated");
  std::size_t compared = 0;
  for (const auto& t : j["targets"]) {
    if (t["metric"] != "rms_mean" && t["metric"] != "max_mean") continue;
    // "high_ila_rms" -> table4_nm's "high_ila"; AD is "adaptive" there.
    std::string id = t["id"];
    std::string cell = id.substr(0, id.rfind('_'));
    if (cell.ends_with("_ad")) cell += "aptive";
    const std::string metric = t["metric"];
    EXPECT_DOUBLE_EQ(shipped[cell][metric].get<double>(), t["before"].get<double>()) << id;
    EXPECT_DOUBLE_EQ(calibrated[cell][metric].get<double>(), t["after"].get<double>()) << id;
    ++compared;
  }
  EXPECT_EQ(compared, 12u);
}

TEST(CliCalibrate, NoFiniteEvaluationExitsFiveWithoutCalibratedYaml) {
  ScratchDir dir("calibrate_diverged");
  // SM at zero switching gain with a 5 % torque-constant mismatch diverges (reproduce's
  // zero-gain test) whatever the viscous friction, so no evaluation has a value.
  const auto spec = dir.path() / "diverges.yaml";
  write_file(spec, "configs: " + (kRepository / "configs").string() +
                       "\n"
                       "parameters:\n"
                       "  - {path: plant.motor_viscous_friction, lower: 1.0e-4, upper: 1.0e-3}\n"
                       "targets:\n"
                       "  - {id: zero_gain_sm, config: zero_gain_mismatch.yaml, metric: rms_mean,\n"
                       "     periods: 20, paper: 0.01, role: fit}\n");
  const auto out = dir.path() / "out";
  const CommandResult r = run_seaforce(
      {"calibrate", "--spec", spec.string(), "--out", out.string(), "--budget", "4", "-q"},
      dir.path());
  EXPECT_EQ(r.exit_code, 5) << r.out << r.err;
  EXPECT_NE(r.err.find("no evaluation of the 4 had a finite value for every fit target; the "
                       "first: zero_gain_sm: the run diverged"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "calibrated.yaml"));
  const auto j = nlohmann::json::parse(read_file(out / "calibrate.json"));
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_TRUE(j["fitted"].is_null());
}

TEST(CliCalibrate, ASeedWithOneStartIsAConfigurationError) {
  ScratchDir dir("calibrate_seed");
  const auto spec = dir.path() / "one_start.yaml";
  write_file(spec, "configs: " + (kRepository / "configs").string() +
                       "\n"
                       "parameters:\n"
                       "  - {path: plant.motor_friction, lower: 0, upper: 0.4}\n"
                       "targets:\n"
                       "  - {id: a, config: sine_held.yaml, metric: rms_mean, periods: 4,\n"
                       "     paper: 0.0139, role: fit}\n");
  const CommandResult r = run_seaforce(
      {"calibrate", "--spec", spec.string(), "--out", (dir.path() / "out").string(), "--seed", "4"},
      dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("seed = 4: the seed only draws the starts after the first, and starts = 1"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(CliCalibrate, ReproduceRefusesAModelFileThatIsNotThere) {
  ScratchDir dir("calibrate_model_missing");
  const auto missing = dir.path() / "missing.yaml";
  const CommandResult r = run_seaforce({"reproduce", "--quick", "--no-plots", "-q", "--model",
                                        missing.string(), "--out", (dir.path() / "out").string()},
                                       dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--model " + missing.string() + ": no such file"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace seaforce::testing
