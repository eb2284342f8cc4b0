// What `seaforce` does with hostile inputs and failing outputs: every one is refused with a
// message naming the file or option and why, never a hang, a silent conversion or an exit 0.
// Commands that hung before run under timeout(1), so that a regression fails (exit 124) instead
// of hanging the suite; no test asserts how long anything took.

#include <sys/stat.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support_test.hpp"
#include "gtest/gtest.h"

namespace seaforce::testing {
namespace {

namespace fs = std::filesystem;

// A shell command line that runs `seaforce args...`.
std::string seaforce_line(const std::vector<std::string>& args) {
  std::string line = shell_quote(SEAFORCE_CLI_PATH);
  for (const std::string& a : args) line.append(" ").append(shell_quote(a));
  return line;
}

// `prefix seaforce args...` through the shell, stdout and stderr captured. stderr goes through a
// pipe, so that a file-size limit in `prefix` does not cut the error message short.
CommandResult run_shell(const std::string& prefix, const std::vector<std::string>& args,
                        const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt";
  const fs::path err = scratch / "stderr.txt";
  const std::string command = "{ " + prefix + " " + seaforce_line(args) + " >" +
                              shell_quote(out.string()) + " </dev/null; } 2>&1 | cat >" +
                              shell_quote(err.string()) + "; exit ${PIPESTATUS[0]}";
  const int status = std::system(("bash -c " + shell_quote(command)).c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// At most 20 s for a command that used to hang: timeout(1) exits 124 when it has to stop it.
constexpr const char* kHangGuard = "timeout -k 2 20";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> entries(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(directory)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// ---- item 9: a trace that cannot be written fails the run -------------------------------------

TEST(CliHostileInput, ARunWhoseTraceCannotBeWrittenFailsNamingTheFileTheReasonAndTheLoss) {
  ScratchDir dir("run_full");
  const fs::path json = dir.path() / "report.json";
  const CommandResult r = run_shell(kHangGuard,
                                    {"run", "--hardware", "sim", "--duration", "0.2", "--out",
                                     "/dev/full", "--json", json.string(), "-q"},
                                    dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "--out /dev/full")) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  // The report says how many records the trace lost: all of them (none reached /dev/full).
  const auto report = nlohmann::json::parse(read_file(json));
  const auto records = report["trace"]["records"].get<std::uint64_t>();
  EXPECT_GT(records, 0u);
  EXPECT_EQ(report["trace"]["write_lost"].get<std::uint64_t>(), records);
  EXPECT_FALSE(report["trace"]["complete"].get<bool>());
  EXPECT_TRUE(contains(report["trace"]["error"].get<std::string>(), "No space left on device"));
}

TEST(CliHostileInput, ARunTraceReplacesTheOldFileOnlyWhenWhole) {
  ScratchDir dir("run_staged");
  const fs::path trace = dir.path() / "trace.csv";
  write_file(trace, "an older trace\n");
  // 64 KiB of file size: the header and a few hundred rows, far less than 0.5 s at 3 kHz.
  const CommandResult r = run_shell(
      "ulimit -f 64; trap '' XFSZ; " + std::string(kHangGuard),
      {"run", "--hardware", "sim", "--duration", "0.5", "--out", trace.string(), "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_EQ(read_file(trace), "an older trace\n");
  // No partial trace is left beside it.
  EXPECT_EQ(entries(dir.path()),
            (std::vector<std::string>{"stderr.txt", "stdout.txt", "trace.csv"}));

  // Without the limit the same run replaces the file with a whole trace.
  const CommandResult ok = run_shell(
      kHangGuard, {"run", "--hardware", "sim", "--duration", "0.2", "--out", trace.string(), "-q"},
      dir.path());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const Csv csv = read_csv(trace);
  EXPECT_EQ(csv.header.front(), "cycle");
  EXPECT_GT(csv.rows.size(), 100u);
}

// ---- item 11: no input hangs or exhausts the memory ---------------------------------------------

TEST(CliHostileInput, AFifoAsKeyFileIsRefusedByItsKind) {
  ScratchDir dir("key_fifo");
  const fs::path fifo = dir.path() / "key";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"run", "--hardware", "udp", "--duration", "0.1", "--key-file", fifo.string()},
           {"drive-sim", "--duration", "0.1", "--key-file", fifo.string()}}) {
    const CommandResult r = run_shell(kHangGuard, args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--key-file = '" + fifo.string() + "' is a FIFO")) << r.err;
  }
}

TEST(CliHostileInput, ALoggedRunThatIsNotARegularCsvFileIsRefusedByWhatItIs) {
  ScratchDir dir("identify_inputs");
  const fs::path fifo = dir.path() / "log.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path hdf5 = dir.path() / "trace.h5";
  write_file(hdf5, std::string("\x89HDF\r\n\x1a\n", 8) + std::string(64, '\0'));
  const struct Case {
    fs::path trace;
    std::string why;
  } cases[] = {{fifo, "it is a FIFO (named pipe), not a regular file"},
               {"/dev/zero", "it is a character device, not a regular file"},
               {hdf5, "it is an HDF5 file, and this reads CSV text"}};
  for (const Case& c : cases) {
    const CommandResult r =
        run_shell(kHangGuard,
                  {"identify", "--trace", c.trace.string(), "--param", "plant.spring_stiffness",
                   "--no-plot", "--out", (dir.path() / "out").string()},
                  dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.trace << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.trace.string() + ": cannot read the logged run: " + c.why))
        << r.err;
  }
}

TEST(CliHostileInput, ANonFiniteDurationIsRefused) {
  ScratchDir dir("duration_nan");
  write_file(dir.path() / "key", std::string(64, 'a') + "\n");
  ::chmod((dir.path() / "key").c_str(), 0600);
  const CommandResult r = run_shell(
      kHangGuard, {"drive-sim", "--duration", "nan", "--key-file", (dir.path() / "key").string()},
      dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--duration: 'nan' is not a finite number")) << r.err;
}

TEST(CliHostileInput, AnInterpreterThatNeverAnswersMeetsTheTimeoutOfThePlotCheck) {
  ScratchDir dir("plot_hang");
  const fs::path python = dir.path() / "python";
  write_file(python, "#!/bin/sh\nexec sleep 60\n");
  ::chmod(python.c_str(), 0755);
  const CommandResult r =
      run_shell("SEAFORCE_PYTHON=" + shell_quote(python.string()) +
                    " SEAFORCE_PLOT_CHECK_TIMEOUT=1 " + kHangGuard,
                {"simulate", "--plot", "--set", "sim.duration=0.1", "--set",
                 "human.release_time=0.05", "--out", (dir.path() / "out").string()},
                dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(
      contains(r.err, python.string() + " did not finish `import matplotlib, numpy` within 1 s"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(CliHostileInput, TheMemoryCheckHonoursTheAddressSpaceLimit) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: a binary built with it "
                  "cannot run under ulimit -v (the normal build runs this test)";
#endif
  ScratchDir dir("ulimit_v");
  // 2000 s at 3 kHz: a 684 MB trace, refused under a 600 MB address space whatever the machine.
  const CommandResult r = run_shell(
      "ulimit -v 600000;",
      {"simulate", "--set", "sim.duration=2000", "--out", (dir.path() / "out").string(), "-q"},
      dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "the simulation needs 652 MiB for its trace")) << r.err;
  EXPECT_TRUE(contains(r.err, "of memory available")) << r.err;
}

// ---- item 10: an interrupted verb leaves nothing beside --out -----------------------------------

TEST(CliHostileInput, AnInterruptedSimulationLeavesNothingBesideItsOutput) {
  for (const std::string signal : {"INT", "TERM"}) {
    ScratchDir dir("interrupt_" + signal);
    // 600 s at 3 kHz: seconds of work, interrupted once its staging directory exists.
    // set -m: the background job gets its own process group and keeps SIGINT, which a
    // non-interactive shell would otherwise ignore for it.
    const std::string script =
        "set -m; " +
        seaforce_line({"simulate", "--set", "sim.duration=600", "-q", "--out",
                       (dir.path() / "out").string()}) +
        " & pid=$!; for i in $(seq 400); do ls -A " + shell_quote(dir.path().string()) +
        " | grep -q '^\\.out\\.seaforce-' && break; sleep 0.05; done; kill -" + signal +
        " $pid; wait $pid; echo $? >" + shell_quote((dir.path() / "rc").string());
    ASSERT_EQ(std::system(("bash -c " + shell_quote(script)).c_str()), 0);
    // Ended by the signal (128 + its number), not by a normal exit ...
    EXPECT_EQ(read_file(dir.path() / "rc"), signal == "INT" ? "130\n" : "143\n");
    // ... and neither --out nor a staging directory beside it is left.
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"rc"})) << signal;
  }
}

// ---- item 12: no silent conversion, every message names the option -----------------------------

TEST(CliHostileInput, ANegativeValueOfAnUnsignedOptionIsRefusedInEveryVerb) {
  ScratchDir dir("negative");
  const fs::path out = dir.path() / "out";
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"sweep", "--param", "plant.spring_stiffness=100:200:2", "--seed", "-1", "--out",
            out.string()},
           {"tune", "--held-out-seed", "-1", "--out", out.string()},
           {"calibrate", "--budget", "-1", "--out", out.string()},
           {"drive-sim", "--seed", "-1", "--duration", "0.1", "--key-file", "k"}}) {
    const CommandResult r = run_shell(kHangGuard, args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "'-1' is negative: this option takes a whole number of 0 or more"))
        << args[0] << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args[0];
  }
}

TEST(CliHostileInput, AnEmptyValueOrAnOptionTakenAsAValueIsRefusedNamingTheOption) {
  ScratchDir dir("empty");
  const fs::path out = dir.path() / "out";
  const struct Case {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"simulate", "--controller", "", "--out", out.string()},
       "--controller: the empty value '' is not allowed"},
      {{"sweep", "--param", "plant.spring_stiffness=100:200:2", "--shard", "", "--out",
        out.string()},
       "--shard: the empty value '' is not allowed"},
      {{"simulate", "--set", "--out", out.string()}, "--set: '--out' is an option, not a value"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_shell(kHangGuard, c.args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CliHostileInput, YamlTooDeepAndNumbersTooSmallSayWhatIsWrong) {
  ScratchDir dir("yaml");
  const fs::path deep = dir.path() / "deep.yaml";
  write_file(deep, "plant: " + std::string(3000, '[') + std::string(3000, ']') + "\n");
  const CommandResult nested = run_seaforce({"show-config", "--config", deep.string()}, dir.path());
  EXPECT_EQ(nested.exit_code, 2);
  EXPECT_TRUE(contains(nested.err, "deep.yaml:1: malformed YAML: nested")) << nested.err;
  EXPECT_FALSE(contains(nested.err, "bad file")) << nested.err;

  const CommandResult tiny =
      run_seaforce({"show-config", "--set", "plant.spring_stiffness=1e-400"}, dir.path());
  EXPECT_EQ(tiny.exit_code, 2);
  EXPECT_TRUE(contains(tiny.err, "'1e-400' is too small to represent as a double")) << tiny.err;
  const CommandResult huge =
      run_seaforce({"show-config", "--set", "plant.spring_stiffness=1e400"}, dir.path());
  EXPECT_TRUE(contains(huge.err, "'1e400' is too large to represent")) << huge.err;
}

TEST(CliHostileInput, AKeyThatCannotBeWrittenSaysWhyAndLeavesNothing) {
  ScratchDir dir("keygen");
  const fs::path key = dir.path() / "new.key";
  // A file-size limit of 32 bytes: the 65-byte key is written short, then refused (EFBIG).
  const CommandResult r =
      run_shell("trap '' XFSZ; prlimit --fsize=32", {"keygen", key.string()}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, key.string() + ": cannot write the key file: File too large"))
      << r.err;
  EXPECT_FALSE(contains(r.err, "Success")) << r.err;
  EXPECT_FALSE(fs::exists(key));
}

}  // namespace
}  // namespace seaforce::testing
