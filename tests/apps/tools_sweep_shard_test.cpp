// `seaforce sweep --shard K/N` and `seaforce merge`: the shards of a sweep, merged, write the
// same bytes as the unsplit sweep (Monte Carlo with statistics, and a plain grid), and merge
// refuses parts that are not the complete shards of one sweep.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

using nlohmann::json;

// 2 controllers x 2 grid points x 5 samples = 20 runs of 0.5 s.
const std::vector<std::string> kMonteCarlo = {"--set",         "sim.duration=0.5",
                                              "--set",         "human.release_time=0.25",
                                              "--set",         "reference.frequency=20",
                                              "--controller",  "ila,ilar",
                                              "--param",       "human.stiffness=50:500:2",
                                              "--monte-carlo", "5",
                                              "--perturb",     "plant.spring_stiffness=5%",
                                              "--perturb",     "plant.motor_inertia=10%",
                                              "--seed",        "4",
                                              "--metric",      "whole_run.rms,effort.rms"};

// 3 controllers x 3 grid points, no Monte Carlo.
const std::vector<std::string> kGrid = {"--set",        "sim.duration=0.5",
                                        "--set",        "human.release_time=0.25",
                                        "--set",        "reference.frequency=20",
                                        "--controller", "ila,ilar,stw",
                                        "--param",      "human.stiffness=10:1000:3:log"};

CommandResult sweep(const std::filesystem::path& scratch, const std::filesystem::path& out,
                    const std::vector<std::string>& options, const std::string& shard,
                    const std::string& threads = "2") {
  std::vector<std::string> args = {"sweep", "-q", "--out", out.string(), "--threads", threads};
  args.insert(args.end(), options.begin(), options.end());
  if (!shard.empty()) {
    args.emplace_back("--shard");
    args.push_back(shard);
  }
  return run_seaforce(args, scratch);
}

CommandResult merge(const std::filesystem::path& scratch, const std::vector<std::string>& parts,
                    const std::filesystem::path& out) {
  std::vector<std::string> args = {"merge"};
  args.insert(args.end(), parts.begin(), parts.end());
  args.emplace_back("--out");
  args.push_back(out.string());
  return run_seaforce(args, scratch);
}

void expect_merged_equals_whole(const std::string& name, const std::vector<std::string>& options,
                                std::size_t shards, bool statistics) {
  ScratchDir dir(name);
  const auto whole = dir.path() / "whole";
  const CommandResult w = sweep(dir.path(), whole, options, "");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  std::vector<std::string> parts;
  // Given out of order, on one thread each: neither changes the result.
  for (std::size_t k = shards; k >= 1; --k) {
    const auto part = dir.path() / ("part" + std::to_string(k));
    const CommandResult r =
        sweep(dir.path(), part, options, std::to_string(k) + "/" + std::to_string(shards), "1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(std::filesystem::exists(part / "statistics.csv"));
    parts.push_back(part.string());
  }
  const auto merged = dir.path() / "merged";
  const CommandResult m = merge(dir.path(), parts, merged);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  for (const char* file : {"sweep.csv", "sweep.json", "statistics.csv"}) {
    if (!statistics && std::string(file) == "statistics.csv") {
      EXPECT_FALSE(std::filesystem::exists(merged / file));
      continue;
    }
    const std::string expected = read_file(whole / file);
    ASSERT_FALSE(expected.empty()) << file;
    EXPECT_TRUE(read_file(merged / file) == expected) << file << " differs";
  }
  // The summary on stdout is the whole sweep's, after the first line.
  EXPECT_EQ(m.out.substr(m.out.find('\n')), w.out.substr(w.out.find('\n')));
}

TEST(ToolsSweepShard, ThreeMergedShardsOfAMonteCarloSweepEqualTheWholeByteForByte) {
  expect_merged_equals_whole("shard_mc", kMonteCarlo, 3, true);
}

TEST(ToolsSweepShard, MergedShardsOfAGridEqualTheWholeEvenWithEmptyShards) {
  // 9 runs in 12 shards: three shards hold no run.
  expect_merged_equals_whole("shard_grid", kGrid, 12, false);
}

TEST(ToolsSweepShard, AShardHoldsItsBlockOfRunsAndTheFingerprint) {
  ScratchDir dir("shard_block");
  const auto out = dir.path() / "part";
  const CommandResult r = sweep(dir.path(), out, kMonteCarlo, "2/3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(read_file(out / "sweep.json"));
  EXPECT_EQ(j["shard"]["first_run"].get<int>(), 6);  // floor(20 / 3)
  EXPECT_EQ(j["shard"]["end_run"].get<int>(), 13);   // floor(40 / 3)
  EXPECT_EQ(j["shard"]["total_runs"].get<int>(), 20);
  EXPECT_EQ(j["shard"]["fingerprint"].get<std::string>().size(), 16u);
  ASSERT_EQ(j["runs"].size(), 7u);
  EXPECT_EQ(j["runs"][0]["index"].get<int>(), 6);
  EXPECT_FALSE(j.contains("statistics"));
  EXPECT_EQ(read_csv(out / "sweep.csv").rows.size(), 7u);
}

TEST(ToolsSweepShard, MergeRefusesPartsThatAreNotOneCompleteSweep) {
  ScratchDir dir("shard_refuse");
  auto part = [&](const std::string& name, const std::string& shard, const std::string& seed) {
    std::vector<std::string> options = kMonteCarlo;
    options.back() = "whole_run.rms";
    options[options.size() - 3] = seed;  // --seed
    const auto out = dir.path() / name;
    const CommandResult r = sweep(dir.path(), out, options, shard);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out.string();
  };
  const std::string one = part("one", "1/2", "4");
  const std::string two = part("two", "2/2", "4");
  const std::string other = part("other", "2/2", "5");
  const auto out = dir.path() / "merged";

  CommandResult r = merge(dir.path(), {one, other}, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is part of another sweep"), std::string::npos) << r.err;
  r = merge(dir.path(), {one, one}, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 1/2 is given twice"), std::string::npos) << r.err;
  r = merge(dir.path(), {two}, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 1 of 2 missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // A part whose rows were cut short.
  const std::string csv = read_file(std::filesystem::path(two) / "sweep.csv");
  write_file(std::filesystem::path(two) / "sweep.csv",
             csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1));
  r = merge(dir.path(), {one, two}, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("should hold runs 10 to 20"), std::string::npos) << r.err;

  r = run_seaforce({"sweep", "--out", out.string(), "--shard", "3/2"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shard '3/2': K = 3 is out of range"), std::string::npos) << r.err;
}

TEST(ToolsSweepShard, MergeRefusesAPartWhoseCsvAndJsonDisagreeNamingTheCell) {
  ScratchDir dir("shard_disagree");
  std::vector<std::string> parts;
  for (const char* shard : {"1/2", "2/2"}) {
    const auto out = dir.path() / (std::string("part") + shard[0]);
    const CommandResult r = sweep(dir.path(), out, kGrid, shard);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    parts.push_back(out.string());
  }
  const auto out = dir.path() / "merged";
  ASSERT_EQ(merge(dir.path(), parts, out).exit_code, 0);
  std::filesystem::remove_all(out);

  // A metric of shard 2's second run edited in sweep.csv: line 3, column whole_run.rms.
  const auto csv_file = std::filesystem::path(parts[1]) / "sweep.csv";
  const std::string csv = read_file(csv_file);
  const Csv table = read_csv(csv_file);
  const std::size_t column = table.column("whole_run.rms");
  ASSERT_LT(column, table.header.size());
  const std::string cell = table.rows[1][column];
  std::vector<std::string> lines;
  for (std::size_t at = 0, nl; (nl = csv.find('\n', at)) != std::string::npos; at = nl + 1) {
    lines.push_back(csv.substr(at, nl - at));
  }
  std::vector<std::string> cells = table.rows[1];
  cells[column] = "0.5";
  std::string edited_line;
  for (const std::string& c : cells) edited_line += (edited_line.empty() ? "" : ",") + c;
  lines[2] = edited_line;
  std::string edited;
  for (const std::string& l : lines) edited += l + "\n";
  write_file(csv_file, edited);
  CommandResult r = merge(dir.path(), parts, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(csv_file.string() + ": row 3 (run "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("column 'whole_run.rms': '0.5', but " + parts[1] + "/sweep.json says '" +
                       cell + "'"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // The same cell NaN in sweep.json instead: the files disagree again.
  write_file(csv_file, csv);
  const auto json_file = std::filesystem::path(parts[1]) / "sweep.json";
  json j = json::parse(read_file(json_file));
  j["runs"][1]["metrics"]["whole_run.rms"] = "nan";
  write_file(json_file, j.dump(2) + "\n");
  r = merge(dir.path(), parts, out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("column 'whole_run.rms': '" + cell + "'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace seaforce::testing
