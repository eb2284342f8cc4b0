// `seaforce pil`: every controller kind on the emulated Cortex-M7 (QEMU mps2-an500) gives the
// host's tau_m bit for bit in the closed loop, within the flash, RAM and instruction budgets of
// docs/embedded.md; the Cortex-M4's software doubles too; the timing method is checked against a
// loop of a known instruction count; and a target that is missing or silent stops the run with
// a non-zero exit, never a hang. The runs are 0.2 s (600 periods, the hand letting go at 0.1 s)
// to keep the suite short; docs/embedded.md's table runs the whole 3 s.

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support_test.hpp"
#include "seaforce/control/controller_registry.hpp"

namespace seaforce::testing {
namespace {

const std::string kConfigs = std::string(SEAFORCE_SOURCE_DIR) + "/configs/";

nlohmann::json read_json(const std::filesystem::path& file) {
  return nlohmann::json::parse(read_file(file));
}

/// The scenario docs/embedded.md runs a kind on: the hold-and-release sine, and the impact for
/// the adaptive law (the experiment of the paper it belongs to).
std::string config_of(std::string_view kind) {
  return kConfigs + (kind == "adaptive" ? "impact.yaml" : "sine_hold_release.yaml");
}

struct PilCase {
  std::string kind;
  std::string target;
};

class PilRun : public ::testing::TestWithParam<PilCase> {};

TEST_P(PilRun, TheTargetsTorqueIsBitIdenticalToTheHostsWithinTheBudgets) {
  const PilCase c = GetParam();
  ScratchDir scratch("pil_" + c.kind + "_" + c.target);
  const CommandResult r =
      run_seaforce({"pil", "--config", config_of(c.kind), "--controller", c.kind, "--target",
                    c.target, "--set", "sim.duration=0.2", "--set", "human.release_time=0.1",
                    "--out", (scratch.path() / "out").string()},
                   scratch.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json pil = read_json(scratch.path() / "out" / "pil.json");
  EXPECT_TRUE(pil["bit_identical"].get<bool>());
  EXPECT_EQ(pil["differing_samples"].get<int>(), 0);
  EXPECT_EQ(pil["max_abs_tau_m_difference"].get<double>(), 0.0);
  EXPECT_EQ(pil["samples"].get<int>(), 600);
  EXPECT_FALSE(pil["target_failed"].get<bool>());
  EXPECT_EQ(pil["qemu_exit_code"].get<int>(), 0);
  // A law's update is some hundreds of instructions: far more than the timing's own overhead,
  // far less than a loop that ran away.
  const double mean = pil["update_instructions"]["mean"].get<double>();
  const double max = pil["update_instructions"]["max"].get<double>();
  EXPECT_GT(mean, 30.0);
  EXPECT_GE(max, mean);
  EXPECT_LT(max, c.target == "m7" ? 1000.0 : 20000.0);
  const int stack = pil["update_stack_bytes"].get<int>();
  EXPECT_GT(stack, 0);
  EXPECT_LT(stack, 2048);
  // The budgets of issue 20 for a firmware with the whole registry, which bounds one law's.
  EXPECT_LE(pil["firmware_size"]["flash_bytes"].get<int>(), 48 * 1024);
  EXPECT_LE(pil["firmware_size"]["ram_bytes"].get<int>(), 8 * 1024);
  // The trace written is the target's run.
  const Csv trace = read_csv(scratch.path() / "out" / "trace.csv");
  EXPECT_EQ(trace.rows.size(), 600u);
}

std::vector<PilCase> every_kind_on_the_m7_and_two_on_the_m4() {
  std::vector<PilCase> cases;
  for (const ControllerRow& row : kControllerRegistry)
    cases.push_back({std::string(row.name), "m7"});
  cases.push_back({"ilar", "m4"});
  cases.push_back({"adaptive", "m4"});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Kinds, PilRun,
                         ::testing::ValuesIn(every_kind_on_the_m7_and_two_on_the_m4()),
                         [](const auto& info) {
                           return info.param.kind + "_" + info.param.target;
                         });

TEST(Pil, TheTimingIsCalibratedOnAKnownInstructionCount) {
  // QEMU's -icount shift 7 makes an instruction 128 ns of virtual time, and the MPS2 SysTick
  // runs at 25 MHz: 3.2 ticks per instruction, which the calibration loop must find.
  ScratchDir scratch("pil_calibration");
  const CommandResult r =
      run_seaforce({"pil", "--config", kConfigs + "sine_hold_release.yaml", "--controller", "pd",
                    "--set", "sim.duration=0.01", "--set", "human.release_time=0.005", "--out",
                    (scratch.path() / "out").string()},
                   scratch.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json timing =
      read_json(scratch.path() / "out" / "pil.json")["update_instructions"];
  EXPECT_NEAR(timing["ticks_per_instruction"].get<double>(), 3.2, 1e-3);
  EXPECT_LT(timing["timing_overhead_ticks"].get<double>(), 4 * 3.2);
}

TEST(Pil, ASilentTargetStopsTheRunWithinTheReplyTimeout) {
  // A stand-in for QEMU that connects to the UART socket and never answers.
  ScratchDir scratch("pil_silent");
  const std::filesystem::path fake = scratch.path() / "silent-qemu";
  write_file(fake,
             "#!/usr/bin/python3\n"
             "import socket, sys, time\n"
             "path = [a for a in sys.argv if a.startswith('socket,')][0].split('path=')[1]\n"
             "s = socket.socket(socket.AF_UNIX); s.connect(path); time.sleep(30)\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = run_seaforce(
      {"pil", "--config", kConfigs + "sine_hold_release.yaml", "--controller", "ilar", "--qemu",
       fake.string(), "--reply-timeout", "0.5", "--out", (scratch.path() / "out").string()},
      scratch.path());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("did not answer"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 10.0);
}

TEST(Pil, AMissingEmulatorIsNamed) {
  ScratchDir scratch("pil_no_qemu");
  const CommandResult r =
      run_seaforce({"pil", "--config", kConfigs + "sine_hold_release.yaml", "--qemu",
                    "/nonexistent/qemu", "--out", (scratch.path() / "out").string()},
                   scratch.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/qemu not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("qemu-system-arm"), std::string::npos) << r.err;
}

TEST(Pil, ABadFieldIsRefusedAsSimulateRefusesIt) {
  ScratchDir scratch("pil_bad_field");
  const std::vector<std::string> bad = {"--config",     kConfigs + "sine_hold_release.yaml",
                                        "--controller", "ilar",
                                        "--set",        "controller.switching_gain=-1"};
  std::vector<std::string> pil = {"pil"};
  pil.insert(pil.end(), bad.begin(), bad.end());
  pil.insert(pil.end(), {"--out", (scratch.path() / "a").string()});
  std::vector<std::string> simulate = {"simulate"};
  simulate.insert(simulate.end(), bad.begin(), bad.end());
  simulate.insert(simulate.end(), {"--out", (scratch.path() / "b").string()});
  const CommandResult p = run_seaforce(pil, scratch.path());
  const std::string pil_err = p.err;
  const CommandResult s = run_seaforce(simulate, scratch.path());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(pil_err, s.err);
  EXPECT_NE(pil_err.find("controller.switching_gain"), std::string::npos) << pil_err;
}

}  // namespace
}  // namespace seaforce::testing
