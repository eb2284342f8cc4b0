// `seaforce analyze` end to end: the Table 1 surface gains in the text and the JSON (expected
// values computed here from the formulas), the keys of the JSON, the Eq. (17) margins that tell
// SM's k_p = -1 from ISM's k_p = 0, the ILAR boundary bound, `analyze gains`, and bad options
// exiting with 2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

using nlohmann::json;

// Table 1.
constexpr double kStiffness = 1.040;       // k [Nm/rad]
constexpr double kMotorInertia = 0.00041;  // Jm [kg m^2]
constexpr double kLinkInertia = 0.00025;   // Jl, the wood load [kg m^2]

std::string five_digits(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.5g", v);
  return buffer;
}

json read_json(const std::filesystem::path& file) { return json::parse(read_file(file)); }

TEST(ToolsAnalyze, PrintsTheTable1SurfaceGains) {
  ScratchDir dir("analyze_text");
  const CommandResult r = run_seaforce({"analyze"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // ERRATA 2: lambda1 = 2 sqrt(k/Jm), lambda2 = k/Jm (k_p = 0, critically damped).
  const double lambda2 = kStiffness / kMotorInertia;
  const double lambda1 = 2.0 * std::sqrt(lambda2);
  EXPECT_EQ(five_digits(lambda1), "100.73");
  EXPECT_NE(r.out.find("lambda1 = " + five_digits(lambda1) + " rad/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lambda2 = " + five_digits(lambda2) + " rad^2/s^2"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("k_p = Jm/k lambda2 - 1 = 0,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Eq. (17) margins"), std::string::npos);
  EXPECT_NE(r.out.find("k_r stability bound"), std::string::npos);  // default controller: ILA
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(ToolsAnalyze, JsonHasTheKeysAndTheFormulaValues) {
  ScratchDir dir("analyze_json");
  const auto file = dir.path() / "analysis.json";
  const CommandResult r =
      run_seaforce({"analyze", "--controller", "ilar", "--json", file.string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = read_json(file);
  for (const char* key : {"scenario", "controller", "nominal", "plant", "units", "surface",
                          "switching", "margins", "boundary"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const json& s = j["surface"];
  for (const char* key :
       {"lambda1", "lambda2", "k_p", "k_d", "natural_frequency_hz", "damping_ratio"}) {
    ASSERT_TRUE(s.contains(key)) << key;
  }
  const double lambda2 = kStiffness / kMotorInertia;
  const double lambda1 = 2.0 * std::sqrt(lambda2);
  EXPECT_NEAR(s["lambda1"].get<double>(), lambda1, 1e-9 * lambda1);
  EXPECT_NEAR(s["lambda2"].get<double>(), lambda2, 1e-9 * lambda2);
  EXPECT_EQ(s["k_p"].get<double>(), 0.0);  // Appendix A: exactly zero
  EXPECT_NEAR(s["k_d"].get<double>(), kMotorInertia / kStiffness * lambda1, 1e-12);
  EXPECT_NEAR(s["natural_frequency_hz"].get<double>(), std::sqrt(lambda2) / (2 * std::numbers::pi),
              1e-9);
  EXPECT_NEAR(s["damping_ratio"].get<double>(), 1.0, 1e-12);

  const json& m = j["margins"];
  ASSERT_TRUE(m["applies"].get<bool>());
  ASSERT_EQ(m["grid"].size(), 11u);
  for (const char* key :
       {"human_inertia", "load_coefficient", "paper_gain_margin", "classical_gain_margin",
        "dominant_pole_real", "delay_margin", "sampled_spectral_radius", "sampled_gain_margin",
        "continuous_stable", "sampled_stable"}) {
    EXPECT_TRUE(m["grid"][0].contains(key)) << key;
  }
  EXPECT_EQ(m["sampling"]["control_rate"].get<double>(), 3000.0);
  EXPECT_EQ(m["sampling"]["delay_samples"].get<int>(), 1);
  // k_p = 0: mu_g = c0 = 1 + Jm / (Jl + J_h), and no loop-gain factor destabilises.
  const json& light = m["grid"][0];
  const double jh = light["human_inertia"].get<double>();
  EXPECT_NEAR(jh, 1e-5, 1e-15);
  EXPECT_NEAR(light["paper_gain_margin"].get<double>(), 1.0 + kMotorInertia / (kLinkInertia + jh),
              1e-12);
  EXPECT_EQ(light["classical_gain_margin"], "inf");
  ASSERT_EQ(m["configured_human"].size(), 2u);  // hold_release: held and released inertia

  // ILAR boundary: the Routh bound of docs/analysis.md, written out from its formula.
  const json& b = j["boundary"];
  ASSERT_TRUE(b["applies"].get<bool>());
  const double g = 0.5, phi = 20.0, psi = 0.9, kr = 0.2;
  const double wr = 2 * std::numbers::pi * 4.0, q = kStiffness / kMotorInertia;
  const double alpha = g * q / phi;
  const double upper = 2 * psi * (alpha * alpha + 2 * psi * wr * alpha + wr * wr) / (wr * g * q);
  EXPECT_NEAR(b["alpha"].get<double>(), alpha, 1e-9 * alpha);
  EXPECT_NEAR(b["k_r_bound"]["upper"].get<double>(), upper, 1e-9 * upper);
  EXPECT_NEAR(b["k_r_bound"]["lower"].get<double>(), -1.0 / phi, 1e-12);
  EXPECT_NEAR(b["break_even_k_r"].get<double>(), 4 * psi * wr / (g * q), 1e-12);
  EXPECT_TRUE(b["stable"].get<bool>());
  EXPECT_LT(b["at_resonator_frequency"]["relative"].get<double>(), 1.0);  // 0.2 > break-even
  EXPECT_NEAR(b["resonator"]["gain"].get<double>(), kr, 0.0);
}

TEST(ToolsAnalyze, JsonDashWritesOnlyJsonToStdout) {
  ScratchDir dir("analyze_dash");
  const CommandResult r = run_seaforce({"analyze", "--json", "-"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);  // throws if text were mixed in
  EXPECT_EQ(j["controller"], "ila");
}

// A law the report has no section of its own for (the disturbance observer) reports the gains
// its visit() declares, with their units, and the PD it closes the loop with (it used to be
// shown the adaptive law's bandwidths, as n/a).
TEST(ToolsAnalyze, ALawWithoutItsOwnSectionReportsItsDeclaredGains) {
  ScratchDir dir("analyze_dob");
  const CommandResult r = run_seaforce({"analyze", "--controller", "dob", "--set",
                                        "controller.observer_bandwidth=30", "--json", "-"},
                                       dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(r.out)["surface"];
  EXPECT_FALSE(s.contains("reference_bandwidth_hz"));
  std::map<std::string, json> gains;
  for (const json& g : s["gains"]) gains[g["name"].get<std::string>()] = g;
  EXPECT_EQ(gains.at("observer_bandwidth")["value"].get<double>(), 30.0);
  EXPECT_EQ(gains.at("observer_bandwidth")["unit"], "Hz");
  EXPECT_EQ(gains.at("d_gain")["unit"], "s");
  EXPECT_EQ(gains.at("p_gain")["value"].get<double>(), 3.0);
  EXPECT_EQ(gains.count("torque_limit"), 0u);
  EXPECT_EQ(s["k_p"].get<double>(), 3.0);
  EXPECT_EQ(s["k_d"].get<double>(), 0.1);
  const CommandResult text = run_seaforce({"analyze", "--controller", "dob"}, dir.path());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("p_gain = 3, d_gain = 0.1 s, observer_bandwidth = 20 Hz"),
            std::string::npos)
      << text.out;
}

TEST(ToolsAnalyze, StandardSurfaceMarginVanishesWithHumanInertia) {
  ScratchDir dir("analyze_sm");
  const CommandResult r =
      run_seaforce({"analyze", "--controller", "sm", "--json", "-"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(r.out)["margins"];
  ASSERT_EQ(json::parse(r.out)["surface"]["k_p"].get<double>(), -1.0);
  // Eq. (17) with k_p = -1: mu_g = Jm / (Jl + J_h), the classical margin c0.
  for (const json& p : m["grid"]) {
    const double jh = p["human_inertia"].get<double>();
    EXPECT_NEAR(p["paper_gain_margin"].get<double>(), kMotorInertia / (kLinkInertia + jh), 1e-12);
    EXPECT_NEAR(p["classical_gain_margin"].get<double>(), 1.0 + kMotorInertia / (kLinkInertia + jh),
                1e-12);
  }
  EXPECT_LT(m["grid"].back()["paper_gain_margin"].get<double>(), 1e-3);  // J_h = 1 kg m^2
}

TEST(ToolsAnalyze, ModelMismatchScalesTheLoopGain) {
  ScratchDir dir("analyze_mismatch");
  // A plant 4 % stiffer than the controller believes: the measured torque k_nom (theta_m -
  // theta_h) under-reads by 1/1.04.
  const CommandResult r = run_seaforce(
      {"analyze", "--controller", "sm", "--set", "plant.spring_stiffness=1.0816", "--set",
       "controller.nominal.spring_stiffness=1.04", "--inertia-points", "1", "--json", "-"},
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(r.out)["margins"];
  EXPECT_NEAR(m["loop_gain_factor"].get<double>(), 1.04 / 1.0816, 1e-12);
  EXPECT_NEAR(m["grid"][0]["k_p"].get<double>(), -1.04 / 1.0816, 1e-12);
}

TEST(ToolsAnalyze, FeedforwardLeavesStandardSurfaceMarginallyStable) {
  ScratchDir dir("analyze_ff");
  // ERRATA 12: with the acceleration feed-forward, k_p = -1 puts a closed-loop pole at s = 0
  // whatever the human: mu_g = 0 and no decay.
  const CommandResult r = run_seaforce({"analyze", "--controller", "sm", "--with-feedforward",
                                        "--inertia-points", "3", "--json", "-"},
                                       dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Named: a range-for over a member of a temporary would iterate a destroyed object.
  const json parsed = json::parse(r.out);
  for (const json& p : parsed["margins"]["grid"]) {
    EXPECT_NEAR(p["paper_gain_margin"].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(p["dominant_pole_real"].get<double>(), 0.0, 1e-9);
  }
}

TEST(ToolsAnalyze, GainsForABandwidthFollowTheFormula) {
  ScratchDir dir("analyze_gains");
  const CommandResult r = run_seaforce(
      {"analyze", "gains", "--bandwidth", "5", "--damping", "0.7", "--json", "-"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const double omega = 2 * std::numbers::pi * 5.0;
  EXPECT_NEAR(j["lambda1"].get<double>(), 2 * 0.7 * omega, 1e-9);
  EXPECT_NEAR(j["lambda2"].get<double>(), omega * omega, 1e-9);
  EXPECT_NEAR(j["k_p"].get<double>(), kMotorInertia / kStiffness * omega * omega - 1.0, 1e-12);
  EXPECT_NEAR(j["without_proportional_action"]["lambda2"].get<double>(), kStiffness / kMotorInertia,
              1e-9);

  const CommandResult text = run_seaforce(
      {"analyze", "gains", "--bandwidth", "5", "--nominal-stiffness", "2"}, dir.path());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("lambda1 = 2 zeta omega = " + five_digits(2 * omega)), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("--set controller.lambda1="), std::string::npos);
  // The k_p = 0 design of the overridden nominal model: lambda2 = 2 / Jm.
  EXPECT_NE(text.out.find("lambda2 = k/Jm = " + five_digits(2.0 / kMotorInertia)),
            std::string::npos)
      << text.out;
}

TEST(ToolsAnalyze, BadOptionsExitWithTwoNamingTheProblem) {
  ScratchDir dir("analyze_bad");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"analyze", "gains", "--bandwidth", "-1"}, "--bandwidth = -1 is out of range"},
      {{"analyze", "gains", "--bandwidth", "8", "--damping", "0"}, "--damping = 0"},
      {{"analyze", "gains"}, "--bandwidth"},
      {{"analyze", "--inertia-min", "0"}, "--inertia-min = 0"},
      {{"analyze", "--inertia-min", "1", "--inertia-max", "0.1"}, "--inertia-max"},
      {{"analyze", "--inertia-max", "20"}, "--inertia-max = 20 is out of range"},
      {{"analyze", "--derivative", "forward"}, "--derivative 'forward'"},
      {{"analyze", "--set", "controller.lambda9=3"}, "controller.lambda9"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_seaforce(c.args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.expected;
    EXPECT_EQ(r.err.rfind("seaforce: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace seaforce::testing
