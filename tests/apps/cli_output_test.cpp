// What `seaforce` does with its outputs when something goes wrong: a failed run leaves --out as
// it was (no truncated file beside an older run's), a write error says why, a directory that
// holds other files is never replaced, and a run too large for the memory is refused up front.
// Also what the verbs say for configuration paths that are not regular text files.

#include <sys/stat.h>

#include <fstream>
#include <string>
#include <vector>

#include "cli_support_test.hpp"
#include "gtest/gtest.h"

namespace seaforce::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kShortRun = {"--set", "sim.duration=0.5", "--set",
                                            "human.release_time=0.25"};

std::vector<std::string> simulate_args(const fs::path& out) {
  std::vector<std::string> args = {"simulate", "--out", out.string(), "-q"};
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  return args;
}

// `seaforce args...` under a file-size limit of `kib` KiB, with SIGXFSZ ignored, so that a
// write past the limit fails with EFBIG as a full disk fails with ENOSPC.
CommandResult run_with_file_size_limit(const std::vector<std::string>& args, int kib,
                                       const fs::path& scratch) {
  std::string command = "ulimit -f " + std::to_string(2 * kib) + "; trap '' XFSZ; exec " +
                        shell_quote(SEAFORCE_CLI_PATH);
  for (const std::string& a : args) command.append(" ").append(shell_quote(a));
  command += " >" + shell_quote((scratch / "stdout.txt").string()) + " 2>" +
             shell_quote((scratch / "stderr.txt").string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(scratch / "stdout.txt");
  r.err = read_file(scratch / "stderr.txt");
  return r;
}

std::vector<std::string> entries(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(directory)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CliOutput, AFailedRunLeavesThePreviousOutputWhole) {
  ScratchDir dir("failed_run");
  const fs::path out = dir.path() / "run";
  ASSERT_EQ(run_seaforce(simulate_args(out), dir.path()).exit_code, 0);
  const std::string trace = read_file(out / "trace.csv");
  const std::string metrics = read_file(out / "metrics.json");
  ASSERT_GT(trace.size(), 64u * 1024u);

  // The same run again, but the trace cannot be written past 64 KiB.
  const CommandResult r = run_with_file_size_limit(simulate_args(out), 64, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("trace.csv: cannot write: File too large"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out / "trace.csv"), trace);
  EXPECT_EQ(read_file(out / "metrics.json"), metrics);
  // Nothing of the failed run is left beside the output either.
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"run", "stderr.txt", "stdout.txt"}));
}

TEST(CliOutput, ASecondRunReplacesTheWholeOutput) {
  ScratchDir dir("replace");
  const fs::path out = dir.path() / "run";
  ASSERT_EQ(run_seaforce(simulate_args(out), dir.path()).exit_code, 0);
  write_file(out / "left_over.csv", "from an older run\n");
  ASSERT_EQ(run_seaforce(simulate_args(out), dir.path()).exit_code, 0);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".seaforce-output", "config.yaml",
                                                    "metrics.json", "trace.csv"}));
}

TEST(CliOutput, ADirectoryWithOtherFilesIsNeverReplaced) {
  ScratchDir dir("foreign");
  const fs::path out = dir.path() / "mine";
  fs::create_directories(out);
  write_file(out / "notes.txt", "my notes\n");
  const CommandResult r = run_seaforce(simulate_args(out), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds files seaforce did not write"), std::string::npos) << r.err;
  EXPECT_EQ(entries(out), (std::vector<std::string>{"notes.txt"}));
}

TEST(CliOutput, ARunTooLargeForTheMemoryIsRefusedWithTheEstimate) {
  // 3600 s at 100 kHz: a 38 GiB trace. Skipped on a machine that could hold it (the test
  // must not allocate it).
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  unsigned long long kib = 0;
  while (meminfo >> key >> kib && key != "MemAvailable:") meminfo.ignore(256, '\n');
  if (key == "MemAvailable:" && kib > 30ull * 1024 * 1024) GTEST_SKIP() << "over 30 GiB free";
  ScratchDir dir("memory");
  const CommandResult r =
      run_seaforce({"simulate", "--out", (dir.path() / "o").string(), "--set", "sim.duration=3600",
                    "--set", "sim.control_rate=100000", "--set", "human.schedule=held"},
                   dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the simulation needs 38 GiB for its trace (sim.duration 3600 s x "
                       "sim.control_rate 1e+05 Hz = 360000000 control periods x 114 bytes), "
                       "more than the "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(CliOutput, AWriteErrorOnStandardOutputSaysWhy) {
  ScratchDir dir("full");
  const std::string command = shell_quote(SEAFORCE_CLI_PATH) + " config-doc >/dev/full 2>" +
                              shell_quote((dir.path() / "stderr.txt").string());
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(read_file(dir.path() / "stderr.txt").find("No space left on device"),
            std::string::npos);
}

TEST(CliOutput, AJsonFileThatCannotBeWrittenSaysWhy) {
  ScratchDir dir("json");
  const CommandResult r = run_seaforce(
      {"analyze", "--json", (dir.path() / "no_such_dir" / "a.json").string()}, dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a.json: cannot write: No such file or directory"), std::string::npos)
      << r.err;
}

TEST(CliOutput, ConfigurationPathsThatAreNotTextFilesAreRefused) {
  ScratchDir dir("config_paths");
  const fs::path fifo = dir.path() / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path binary = dir.path() / "binary.yaml";
  write_file(binary, std::string("\x7f"
                                 "ELF\x02\x01\x01\x00",
                                 8));
  struct Case {
    fs::path config;
    std::string says;
  };
  for (const Case& c : {Case{"/dev/zero", "it is a character device, not a regular file"},
                        Case{fifo, "it is a FIFO (named pipe), not a regular file"},
                        Case{binary, "a NUL byte at column 8"}}) {
    const CommandResult r = run_seaforce(
        {"simulate", "--config", c.config.string(), "--out", (dir.path() / "o").string()},
        dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.config;
    EXPECT_NE(r.err.find(c.config.string() + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace seaforce::testing
