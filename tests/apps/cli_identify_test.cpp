// `seaforce identify` end to end: a log written by `seaforce simulate` is fitted back to the
// values that made it; the files it writes; a parameter the log cannot tell; a fit that does not
// converge exits 5 without identified.yaml.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

// A held hand driven by a 1-15 Hz chirp for one second; the true values the fit must find.
constexpr const char* kBench = R"(name: bench
plant: {spring_stiffness: 1.2, motor_inertia: 0.00045, motor_friction: 0.05}
human: {schedule: held, stiffness: 8.0, damping: 0.12, inertia: 0.002}
reference: {kind: chirp, amplitude: 0.2, frequency: 1.0, frequency_end: 15.0}
sim: {duration: 1.0}
)";

struct Bench {
  ScratchDir dir{"identify"};
  std::filesystem::path config = dir.path() / "bench.yaml";
  std::filesystem::path trace = dir.path() / "truth" / "trace.csv";
  Bench() {
    write_file(config, kBench);
    const CommandResult r = run_seaforce(
        {"simulate", "--config", config.string(), "--out", (dir.path() / "truth").string(), "-q"},
        dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  // simulate's trace holds the true angles: the replay's encoders are exact.
  CommandResult identify(std::vector<std::string> extra, const std::string& out) const {
    std::vector<std::string> args = {"identify",
                                     "--config",
                                     config.string(),
                                     "--trace",
                                     trace.string(),
                                     "--set",
                                     "sensors.encoder_resolution_deg=0",
                                     "--no-plot",
                                     "--out",
                                     (dir.path() / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_seaforce(args, dir.path());
  }
};

nlohmann::json parameter(const nlohmann::json& report, const std::string& path) {
  for (const auto& p : report["parameters"]) {
    if (p["path"] == path) return p;
  }
  return {};
}

TEST(CliIdentify, FitsASimulatedLogBackToItsValues) {
  const Bench bench;
  const CommandResult r = bench.identify(
      {"--set", "plant.spring_stiffness=1.5", "--set", "human.stiffness=5", "--param",
       "plant.spring_stiffness=0.5:3", "--param", "human.stiffness", "--update-nominal"},
      "fit");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(bench.dir.path() / "fit" / "identify.json"));
  EXPECT_TRUE(report["solver"]["converged"].get<bool>());
  const auto k = parameter(report, "plant.spring_stiffness");
  const auto K = parameter(report, "human.stiffness");
  EXPECT_NEAR(k["estimate"].get<double>(), 1.2, 1e-6);
  EXPECT_NEAR(K["estimate"].get<double>(), 8.0, 1e-5);
  EXPECT_EQ(k["identifiability"], "identified");
  EXPECT_LE(k["interval_95"][0].get<double>(), k["estimate"].get<double>());
  EXPECT_GE(k["interval_95"][1].get<double>(), k["estimate"].get<double>());
  EXPECT_EQ(report["nominal_model_updated"][0], "controller.nominal.spring_stiffness");
  // identified.yaml holds the estimate in the plant and, with --update-nominal, in the nominal
  // model: the first two spring_stiffness lines.
  const std::string yaml = read_file(bench.dir.path() / "fit" / "identified.yaml");
  std::size_t at = 0;
  for (int section = 0; section < 2; ++section) {
    at = yaml.find("spring_stiffness: ", at);
    ASSERT_NE(at, std::string::npos) << yaml;
    at += std::string("spring_stiffness: ").size();
    EXPECT_NEAR(std::stod(yaml.substr(at, 30)), 1.2, 1e-6) << section;
  }
  // identified.yaml is a scenario: it loads and reproduces the log's motion.
  const CommandResult again =
      run_seaforce({"simulate", "--config", (bench.dir.path() / "fit" / "identified.yaml").string(),
                    "--out", (bench.dir.path() / "again").string(), "-q"},
                   bench.dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(r.out.find("identified"), std::string::npos) << r.out;
}

TEST(CliIdentify, DrawsMeasuredAgainstReSimulated) {
  const Bench bench;
  const CommandResult r =
      run_seaforce({"identify", "--config", bench.config.string(), "--trace", bench.trace.string(),
                    "--set", "sensors.encoder_resolution_deg=0", "--set", "human.damping=0.2",
                    "--param", "human.damping", "-q", "--out", (bench.dir.path() / "fit").string()},
                   bench.dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto png = bench.dir.path() / "fit" / "identify_fit.png";
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_TRUE(is_drawn_png(png, bench.dir.path()));
  const Csv replay = read_csv(bench.dir.path() / "fit" / "replay.csv");
  for (const char* column : {"t", "theta_m_measured", "theta_m_initial", "theta_m_fitted",
                             "theta_h_measured", "theta_h_initial", "theta_h_fitted"}) {
    EXPECT_LT(replay.column(column), replay.header.size()) << column;
  }
}

TEST(CliIdentify, ALogWithoutMotionDoesNotGiveAConfidentNumber) {
  const Bench bench;
  const CommandResult zero =
      run_seaforce({"simulate", "--config", bench.config.string(), "--set", "reference.kind=zero",
                    "--out", (bench.dir.path() / "still").string(), "-q"},
                   bench.dir.path());
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  const CommandResult r = run_seaforce(
      {"identify", "--config", bench.config.string(), "--trace",
       (bench.dir.path() / "still" / "trace.csv").string(), "--set", "reference.kind=zero",
       "--param", "human.inertia", "--no-plot", "--out", (bench.dir.path() / "fit").string()},
      bench.dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(bench.dir.path() / "fit" / "identify.json"));
  const auto j = parameter(report, "human.inertia");
  EXPECT_EQ(j["identifiability"], "no_effect");
  EXPECT_TRUE(j["standard_error"].is_null());
  EXPECT_FALSE(j["written_to_identified_yaml"].get<bool>());
}

TEST(CliIdentify, AFitThatDoesNotConvergeExitsFiveWithoutIdentifiedYaml) {
  const Bench bench;
  const CommandResult r =
      bench.identify({"--set", "plant.spring_stiffness=2.5", "--param", "plant.spring_stiffness",
                      "--param", "plant.motor_inertia", "--max-iterations", "1"},
                     "fit");
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(bench.dir.path() / "fit" / "identify.json"));
  EXPECT_FALSE(std::filesystem::exists(bench.dir.path() / "fit" / "identified.yaml"));
}

TEST(CliIdentify, RejectsAControllerFieldAndABoundOutsideTheRange) {
  const Bench bench;
  const CommandResult controller =
      bench.identify({"--param", "controller.nominal.spring_stiffness"}, "a");
  EXPECT_EQ(controller.exit_code, 2);
  EXPECT_NE(controller.err.find("only plant.* and human.*"), std::string::npos) << controller.err;
  const CommandResult range = bench.identify({"--param", "plant.motor_friction=-1:1"}, "b");
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.err.find("plant.motor_friction = -1 is out of range"), std::string::npos)
      << range.err;
}

}  // namespace
}  // namespace seaforce::testing
