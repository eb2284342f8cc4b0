/// seaforce merge DIR... --out DIR
///
/// Joins the outputs of `seaforce sweep --shard K/N` (one DIR per shard, in any order) into the
/// outputs of the whole sweep: DIR/sweep.csv and sweep.json with every run in run order, the
/// statistics recomputed from the runs (statistics.csv with --monte-carlo), and the summary on
/// stdout. The result equals, byte for byte, what the sweep writes when it runs unsplit. Refuses
/// parts of different sweeps (plan fingerprint, shard count or build differ), a shard given
/// twice and a missing one, naming the directories, and a part whose sweep.csv and sweep.json
/// disagree (an edited or NaN cell), naming the file, the row and the column.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"
#include "sweep_output.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
};

/// One shard's outputs as read back.
struct Part {
  std::filesystem::path dir;
  json sweep;
  std::string csv_header;
  std::string csv_rows;
  std::size_t csv_row_count = 0;
};

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw UsageError(file.string() + ": cannot read it: is it the --out of a sweep --shard?");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Part read_part(const std::filesystem::path& dir) {
  Part part{dir, {}, {}, {}, 0};
  const std::filesystem::path json_file = dir / "sweep.json";
  try {
    part.sweep = json::parse(read_file(json_file));
  } catch (const json::exception& e) {
    throw UsageError(json_file.string() + ": not valid JSON: " + e.what());
  }
  if (!part.sweep.is_object() || part.sweep.value("command", "") != "sweep") {
    throw UsageError(json_file.string() + ": not the sweep.json of `seaforce sweep`");
  }
  if (!part.sweep.contains("shard")) {
    throw UsageError(dir.string() + ": a whole sweep, not a part: it was run without --shard");
  }
  const std::string csv = read_file(dir / "sweep.csv");
  const std::size_t header_end = csv.find('\n');
  if (header_end == std::string::npos) throw UsageError((dir / "sweep.csv").string() + ": empty");
  part.csv_header = csv.substr(0, header_end + 1);
  part.csv_rows = csv.substr(header_end + 1);
  part.csv_row_count = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  return part;
}

// The parts must be the shards 1..N of one sweep, each once, each holding its block of runs.
void check_parts(const std::vector<Part>& parts) {
  const json& first = parts.front().sweep["shard"];
  const std::size_t count = first.at("count").get<std::size_t>();
  const std::size_t total = first.at("total_runs").get<std::size_t>();
  std::vector<const Part*> by_index(count + 1, nullptr);
  for (const Part& p : parts) {
    const json& s = p.sweep["shard"];
    const std::string where = p.dir.string();
    if (s.at("fingerprint") != first.at("fingerprint") || s.at("count") != first.at("count") ||
        s.at("total_runs") != first.at("total_runs")) {
      throw UsageError(where + " is part of another sweep than " + parts.front().dir.string() +
                       " (plan fingerprint " + s.at("fingerprint").get<std::string>() + " of " +
                       std::to_string(s.at("count").get<std::size_t>()) + " shards, against " +
                       first.at("fingerprint").get<std::string>() + " of " + std::to_string(count) +
                       ")");
    }
    if (p.sweep["build"] != parts.front().sweep["build"] ||
        p.csv_header != parts.front().csv_header) {
      throw UsageError(where + " was written by another seaforce build than " +
                       parts.front().dir.string() + ": run every shard with the same one");
    }
    const std::size_t k = s.at("index").get<std::size_t>();
    if (by_index[k] != nullptr) {
      throw UsageError("shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is given twice: " + by_index[k]->dir.string() + " and " + where);
    }
    by_index[k] = &p;
    const RunRange expected = shard_runs(total, {k, count});
    const json& runs = p.sweep.at("runs");
    bool indices_match = runs.size() == expected.size() && p.csv_row_count == expected.size();
    for (std::size_t i = 0; indices_match && i < runs.size(); ++i) {
      indices_match = runs[i].at("index").get<std::size_t>() == expected.begin + i;
    }
    if (!indices_match) {
      throw UsageError(where + ": shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " should hold runs " + std::to_string(expected.begin) + " to " +
                       std::to_string(expected.end) +
                       " (exclusive) in sweep.json and sweep.csv; "
                       "it does not (edited or truncated?)");
    }
  }
  std::string missing;
  for (std::size_t k = 1; k <= count; ++k) {
    if (by_index[k] == nullptr) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) {
    throw UsageError("the parts are incomplete: shard " + missing + " of " + std::to_string(count) +
                     " missing");
  }
}

double number_of(const json& value) {
  if (value.is_number()) return value.get<double>();
  if (value == "inf") return kInf;
  if (value == "-inf") return -kInf;
  return kNaN;  // "nan"
}

// The layout as sweep.json describes it: what the outputs are formatted from.
SweepLayout layout_of(const json& j) {
  SweepLayout layout;
  layout.controllers = j.at("controllers").get<std::vector<std::string>>();
  std::vector<ParameterRange> ranges;
  for (const json& p : j.at("parameters")) {
    ParameterRange r;
    r.key = r.spec = p.at("key").get<std::string>();
    r.start = p.at("start").get<double>();
    r.stop = p.at("stop").get<double>();
    r.points = p.at("points").get<std::size_t>();
    r.logarithmic = p.at("log").get<bool>();
    r.values = p.at("values").get<std::vector<double>>();
    // The text of a grid value is its shortest round-trip form (parameter_grid.hpp).
    for (const double v : r.values) r.text.push_back(format_number(v));
    ranges.push_back(std::move(r));
  }
  layout.grid = SweepGrid(std::move(ranges));
  const json& mc = j.at("monte_carlo");
  if (mc.is_object()) {
    layout.monte_carlo = mc.at("samples").get<std::size_t>();
    layout.seed = mc.at("seed").get<std::uint64_t>();
    layout.distribution = parse_distribution(mc.at("distribution").get<std::string>());
    for (const json& p : mc.at("perturbations")) {
      Perturbation q;
      q.key = q.spec = p.at("key").get<std::string>();
      q.relative = p.at("relative").get<double>();
      layout.perturbations.push_back(std::move(q));
    }
  }
  layout.metrics = j.at("metric_names").get<std::vector<std::string>>();
  return layout;
}

SweepRow row_of(const SweepLayout& layout, const json& run) {
  SweepRow row;
  row.run = run.at("index").get<std::size_t>();
  for (const Perturbation& p : layout.perturbations) {
    row.perturbed.push_back(number_of(run.at("perturbed").at(p.key)));
  }
  const json& d = run.at("divergence");
  row.summary.diverged = d.at("diverged").get<bool>();
  row.summary.divergence_reason = d.at("reason").get<std::string>();
  row.summary.divergence_time = d.at("time").is_null() ? kNaN : number_of(d.at("time"));
  for (const std::string& m : layout.metrics) {
    const json& value = run.at("metrics").at(m);
    row.summary.values.push_back(value.is_null() ? kNaN : number_of(value));
    row.summary.defined.push_back(!value.is_null());
  }
  return row;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma = line.find(','); comma != std::string::npos;
       start = comma + 1, comma = line.find(',', start)) {
    cells.push_back(line.substr(start, comma - start));
  }
  cells.push_back(line.substr(start));
  return cells;
}

// A part's sweep.csv must be exactly what its sweep.json formats to, as the sweep wrote both:
// an edited, truncated or NaN cell in either one is refused, naming the file, the row (its line
// in sweep.csv) and the column, with both values.
void check_csv_matches_json(const Part& part, const SweepLayout& layout,
                            std::span<const SweepRow> rows) {
  const std::filesystem::path csv = part.dir / "sweep.csv";
  if (part.csv_header != sweep_csv_header(layout)) {
    throw UsageError(csv.string() + ": its header does not name the columns sweep.json describes");
  }
  const std::vector<std::string> header =
      split_cells(part.csv_header.substr(0, part.csv_header.size() - 1));
  const std::vector<std::string> expected = split_lines(sweep_csv_rows(layout, rows));
  const std::vector<std::string> found = split_lines(part.csv_rows);
  for (std::size_t i = 0; i < expected.size() && i < found.size(); ++i) {
    if (expected[i] == found[i]) continue;
    const std::vector<std::string> want = split_cells(expected[i]);
    const std::vector<std::string> got = split_cells(found[i]);
    std::size_t c = 0;
    while (c < want.size() && c < got.size() && want[c] == got[c]) ++c;
    const std::string column = c < header.size() ? header[c] : "#" + std::to_string(c + 1);
    throw UsageError(csv.string() + ": row " + std::to_string(i + 2) + " (run " +
                     std::to_string(rows[i].run) + "), column '" + column + "': '" +
                     (c < got.size() ? got[c] : std::string()) + "', but " +
                     (part.dir / "sweep.json").string() + " says '" +
                     (c < want.size() ? want[c] : std::string()) +
                     "': the two files of this part disagree (edited?); run the shard again");
  }
}

void run(const MergeOptions& o) {
  std::vector<Part> parts;
  for (const std::string& dir : o.parts) parts.push_back(read_part(dir));
  check_parts(parts);
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) {
    return a.sweep["shard"]["index"].get<std::size_t>() <
           b.sweep["shard"]["index"].get<std::size_t>();
  });

  json merged = parts.front().sweep;
  merged.erase("shard");
  merged["runs"] = json::array();
  std::string csv = parts.front().csv_header;
  for (const Part& p : parts) {
    for (const json& r : p.sweep["runs"]) merged["runs"].push_back(r);
    csv += p.csv_rows;
  }
  SweepLayout layout;
  std::vector<SweepRow> rows;
  std::vector<std::size_t> shown;
  try {
    layout = layout_of(merged);
    for (const json& r : merged["runs"]) rows.push_back(row_of(layout, r));
    std::size_t first = 0;
    for (const Part& p : parts) {
      const std::size_t count = p.sweep["runs"].size();
      check_csv_matches_json(p, layout, std::span<const SweepRow>(rows).subspan(first, count));
      first += count;
    }
    for (const json& name : merged.at("shown_metrics")) {
      shown.push_back(layout.metric_index(name.get<std::string>()));
      if (shown.back() == layout.metrics.size()) throw UsageError("unknown metric " + name.dump());
    }
  } catch (const json::exception& e) {
    throw UsageError(parts.front().dir.string() +
                     "/sweep.json: not as `seaforce sweep` writes it: " + e.what());
  }
  if (shown.empty()) throw UsageError(parts.front().dir.string() + "/sweep.json: no shown_metrics");
  const SweepReport report{layout, rows, sweep_statistics(layout, rows), shown};
  add_summary_json(merged, report);

  OutputDirectory output(o.out, "sweep");
  write_text_file(output.path() / "sweep.csv", csv);
  write_text_file(output.path() / "sweep.json", merged.dump(2) + "\n");
  if (layout.is_monte_carlo()) {
    write_text_file(output.path() / "statistics.csv", statistics_csv(report));
  }
  output.commit();

  std::size_t diverged = 0;
  std::size_t non_finite = 0;
  for (const SweepRow& r : rows) {
    diverged += r.summary.diverged ? 1 : 0;
    non_finite += r.summary.divergence_reason == "non_finite" ? 1 : 0;
  }
  std::cout << "seaforce: merge: " << parts.size() << (parts.size() == 1 ? " shard, " : " shards, ")
            << rows.size() << " runs, " << diverged << " diverged; wrote "
            << (std::filesystem::path(o.out) / "sweep.csv").string() << ", sweep.json"
            << (layout.is_monte_carlo() ? ", statistics.csv" : "") << "\n";
  print_summary(report);
  if (non_finite > 0) {
    throw NonFiniteResult("merge: " + std::to_string(non_finite) + " of " +
                          std::to_string(rows.size()) +
                          " runs produced non-finite values (divergence_reason non_finite in "
                          "sweep.csv)");
  }
}

void add_merge(CLI::App& app) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join the outputs of `seaforce sweep --shard K/N` into those of the whole sweep");
  cmd->add_option("parts", options->parts, "The --out directories of the shards, in any order")
      ->required();
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful merge")
      ->required();
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kMerge("merge", &add_merge);

}  // namespace
}  // namespace seaforce::cli
