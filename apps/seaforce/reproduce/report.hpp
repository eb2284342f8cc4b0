#pragma once
/// What `seaforce reproduce` writes: the figures' manifest for python/seaforce/plot.py, the trace
/// CSVs, Table 4 (csv and markdown), report.md and summary.json. The experiments
/// (experiment.hpp) fill a Report; the functions here only format and write it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seaforce/sim/trace.hpp"

namespace seaforce::reproduce {

/// kUndetermined: a number the verdict compares is NaN or Inf, so no verdict can be given; the
/// command then exits with kExitNonFinite (exit_codes.hpp).
enum class Verdict { kYes, kPartly, kNo, kUndetermined };
[[nodiscard]] const char* to_string(Verdict verdict) noexcept;

/// One claim of the paper and whether the simulation reproduces it, with the numbers.
struct Claim {
  std::string experiment;  ///< the section it belongs to ("fig10")
  std::string statement;   ///< the paper's claim, in a few words
  Verdict verdict = Verdict::kNo;
  std::string evidence;  ///< the numbers, computed at run time
};

/// A claim whose verdict was computed by comparing `compared`: kUndetermined instead of `verdict`
/// when one of them is not finite (a comparison with NaN is false, which would read as "no").
[[nodiscard]] Claim judge(std::string experiment, std::string statement, Verdict verdict,
                          std::string evidence, const std::vector<double>& compared);

/// One section of report.md.
struct Section {
  std::string id;  ///< anchor, the experiment id
  std::string heading;
  std::vector<std::string> figures;  ///< PNG file names, shown in order
  std::string body;                  ///< markdown
};

/// Table 4 as the paper lays it out: columns high/low impedance x ILA/ILAR/AD.
struct Table4Cell {
  double rms_mean = 0.0;  ///< [Nm]
  double rms_std = 0.0;   ///< [Nm]
  double max_mean = 0.0;  ///< [Nm]
  double max_std = 0.0;   ///< [Nm]
  std::size_t periods = 0;
};
struct Table4 {
  static constexpr const char* kColumns[6] = {"high_ila", "high_ilar", "high_adaptive",
                                              "low_ila",  "low_ilar",  "low_adaptive"};
  Table4Cell simulated[6];
  Table4Cell paper[6];  ///< the paper's Table 4, quoted
  bool filled = false;
};

struct Report {
  bool quick = false;
  std::vector<Section> sections;
  std::vector<Claim> claims;
  nlohmann::json figures = nlohmann::json::array();   ///< manifest entries for plot.py
  nlohmann::json summary = nlohmann::json::object();  ///< per experiment numbers
  Table4 table4;
  std::vector<std::string> progress;  ///< the progress lines, repeated in the report
  double simulation_wall_seconds = 0.0;
  double simulated_seconds = 0.0;
  unsigned threads = 1;
  std::string model;  ///< the --model file; empty: the scenario files as shipped
};

/// "fig10: <statement>" for every undetermined claim.
[[nodiscard]] std::vector<std::string> undetermined_claims(const Report& report);

/// manifest.json.
void write_manifest(const std::filesystem::path& directory, const Report& report);
/// table4.csv and table4.md (values in 1e-3 Nm).
void write_table4(const std::filesystem::path& directory, const Table4& table);
/// report.md and summary.json. plot_seconds < 0: the figures were not rendered.
void write_report(const std::filesystem::path& directory, const Report& report,
                  double total_wall_seconds, double plot_seconds);

}  // namespace seaforce::reproduce
