// Table 4 and Fig. 13: per-period RMS and maximum errors of ILA, ILAR and the adaptive law at high
// impedance (frame held) and low impedance (free), with the passive PID and PD beside them.

#include <fmt/core.h>

#include <algorithm>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "reproduce/text.hpp"
#include "seaforce/sim/experiment_measures.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

constexpr const char* kKinds[5] = {"ila", "ilar", "adaptive", "pid", "pd"};
constexpr const char* kLabels[5] = {"ILA", "ILAR", "AD", "PID", "PD"};
constexpr const char* kConditions[2] = {"held", "free"};  // high, low impedance

/// Settling time before the periodic statistics [s] (4 whole periods at 4 Hz).
constexpr double kSettleTime = 1.0;

// Paper, Table 4 [Nm]: High ILA, ILAR, AD; Low ILA, ILAR, AD. Quoted, not computed.
constexpr double kPaperRms[6] = {13.9e-3, 5.3e-3, 6.0e-3, 21.0e-3, 9.5e-3, 6.2e-3};
constexpr double kPaperRmsStd[6] = {0.3e-3, 0.4e-3, 0.19e-3, 0.3e-3, 0.8e-3, 0.27e-3};
constexpr double kPaperMax[6] = {22.4e-3, 10.8e-3, 13.6e-3, 32.0e-3, 18.6e-3, 13.5e-3};
constexpr double kPaperMaxStd[6] = {1.2e-3, 1.0e-3, 1.0e-3, 1.0e-3, 2.4e-3, 2.1e-3};
constexpr std::size_t kPaperPeriods = kTable4Periods;

/// Whole reference periods averaged per controller and condition.
int periods(const PlanSettings& settings) {
  return static_cast<int>(settings.quick ? kTable4QuickPeriods : kTable4Periods);
}

std::string run_id(const char* condition, const char* kind) {
  return fmt::format("table4_{}_{}", condition, kind);
}

class Table4Experiment final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings& settings) const override;
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

ExperimentSpec Table4Experiment::plan(const PlanSettings& settings) const {
  ExperimentSpec e{"table4",
                   fmt::format("per-period errors, {} periods held and free: ILA / ILAR / AD / "
                               "PID / PD",
                               periods(settings)),
                   {}};
  const double duration = kSettleTime + periods(settings) * kSinePeriod;
  for (const char* condition : kConditions) {
    for (const char* kind : kKinds) {
      e.runs.push_back(
          {run_id(condition, kind),
           kind,
           fmt::format("sine_{}.yaml", condition),
           {fmt::format("controller.kind={}", kind), "sim.duration=" + plain(duration)},
           false,
           kSettleTime});
    }
  }
  return e;
}

void Table4Experiment::evaluate(const ExperimentResult& e, const EvaluationContext&, Findings&,
                                Report& report) const {
  auto cell = [&](const char* condition, const char* kind) {
    const PeriodicErrorStatistics& p = e.run(run_id(condition, kind)).metrics.periodic;
    return Table4Cell{p.rms_mean, p.rms_std, p.max_mean, p.max_std, p.periods};
  };
  Table4& table = report.table4;
  for (int c = 0; c < 6; ++c) {
    table.simulated[c] = cell(kConditions[c / 3], kKinds[c % 3]);
    table.paper[c] = {kPaperRms[c], kPaperRmsStd[c], kPaperMax[c], kPaperMaxStd[c], kPaperPeriods};
  }
  table.filled = true;

  std::string body = fmt::format(
      "Scenarios `configs/sine_held.yaml` (high impedance) and `configs/sine_free.yaml` (low "
      "impedance), separate runs as in the paper; statistics over whole 4 Hz periods after {:.1f} "
      "s. [table4.csv](table4.csv), [table4.md](table4.md). The adaptive controller's error is "
      "measured against its reference model τ_r (8 Hz, critically damped, Eq. (26)), as Appendix "
      "B defines it; every other error against τ_d.\n\n",
      kSettleTime);
  body +=
      "Per-period RMS and maximum error in 10^-3 Nm, simulation (paper):\n\n"
      "| | High ILA | High ILAR | High AD | Low ILA | Low ILAR | Low AD |\n"
      "|---|---|---|---|---|---|---|\n";
  auto row = [&](const char* name, double Table4Cell::*field, int digits) {
    body += fmt::format("| {}", name);
    for (int c = 0; c < 6; ++c) {
      body += fmt::format(" | {} ({})", milli(table.simulated[c].*field, digits),
                          milli(table.paper[c].*field, digits));
    }
    body += " |\n";
  };
  row("RMS", &Table4Cell::rms_mean, 1);
  row("σ_RMS", &Table4Cell::rms_std, 2);
  row("Max", &Table4Cell::max_mean, 1);
  row("σ_Max", &Table4Cell::max_std, 2);
  body += "| periods";
  for (const Table4Cell& c : table.simulated) body += fmt::format(" | {}", c.periods);
  body += " |\n";
  body +=
      "\nThe simulated human is deterministic (no voluntary torque, tremor or sensor noise in "
      "these scenarios), so the run settles into a periodic steady state and the standard "
      "deviations over periods are far below the paper's, which reflect a real hand.\n";
  body +=
      "\nFig. 13 adds the passive controllers (RMS / Max, 10^-3 Nm):\n\n"
      "| | held RMS | held Max | free RMS | free Max |\n|---|---|---|---|---|\n";

  json summary = json::object(), stats = json::object();
  double rms[2][5];  // [high, low][ILA, ILAR, AD, PID, PD]
  for (int k = 0; k < 5; ++k) {
    json per = json::object();
    for (int c = 0; c < 2; ++c) {
      const char* condition = kConditions[c];
      const Table4Cell x = cell(condition, kKinds[k]);
      rms[c][k] = x.rms_mean;
      per[c == 0 ? "high" : "low"] = {{"rms", {x.rms_mean, number(x.rms_std)}},
                                      {"max", {x.max_mean, number(x.max_std)}}};
      summary[fmt::format("{}_{}", condition, kKinds[k])] = {
          {"rms_mean_nm", number(x.rms_mean)},
          {"rms_std_nm", number(x.rms_std)},
          {"max_mean_nm", number(x.max_mean)},
          {"max_std_nm", number(x.max_std)},
          {"periods", x.periods},
          {"diverged", e.run(run_id(condition, kKinds[k])).metrics.divergence.diverged}};
    }
    const Table4Cell h = cell("held", kKinds[k]), l = cell("free", kKinds[k]);
    body +=
        fmt::format("| {} | {} ± {} | {} ± {} | {} ± {} | {} ± {} |\n", kLabels[k],
                    milli(h.rms_mean), milli(h.rms_std, 2), milli(h.max_mean), milli(h.max_std, 2),
                    milli(l.rms_mean), milli(l.rms_std, 2), milli(l.max_mean), milli(l.max_std, 2));
    stats[kLabels[k]] = per;
  }
  report.summary["table4"] = summary;

  json paper = json::object();
  for (int k = 0; k < 3; ++k) {
    paper[kLabels[k]] = {
        {"high",
         {{"rms", {kPaperRms[k], kPaperRmsStd[k]}}, {"max", {kPaperMax[k], kPaperMaxStd[k]}}}},
        {"low",
         {{"rms", {kPaperRms[k + 3], kPaperRmsStd[k + 3]}},
          {"max", {kPaperMax[k + 3], kPaperMaxStd[k + 3]}}}}};
  }
  json fig = {{"file", "fig13_comparison.png"},
              {"kind", "table4_bars"},
              {"title", fmt::format("Fig. 13: per-period errors, mean ± 3σ over {} periods "
                                    "(x: the paper's Table 4)",
                                    table.simulated[0].periods)},
              {"stats", stats},
              {"paper", paper},
              {"sigma", 3.0}};
  // JSON keeps object keys sorted; plot.py draws the controllers in the paper's order.
  fig["order"] = {"PID", "PD", "ILA", "ILAR", "AD"};
  report.figures.push_back(fig);

  const bool ilar_high = rms[0][1] < 0.8 * rms[0][0], ilar_low = rms[1][1] < 0.8 * rms[1][0];
  report.claims.push_back(judge(
      "table4", "ILAR shows an evident improvement w.r.t. ILA (RMS at least 20 % lower)",
      ilar_high && ilar_low ? Verdict::kYes
                            : (ilar_high || ilar_low ? Verdict::kPartly : Verdict::kNo),
      fmt::format("RMS high {} vs {}, low {} vs {} (ILAR vs ILA, 10^-3 Nm; paper 5.3 vs 13.9, 9.5 "
                  "vs 21.0)",
                  milli(rms[0][1]), milli(rms[0][0]), milli(rms[1][1]), milli(rms[1][0])),
      {rms[0][0], rms[0][1], rms[1][0], rms[1][1]}));
  const double ad = 0.5 * (rms[0][2] + rms[1][2]), ilar = 0.5 * (rms[0][1] + rms[1][1]);
  report.claims.push_back(judge(
      "table4",
      "the adaptive controller is only slightly better than ILAR (mean RMS of both conditions "
      "lower, by less than a factor 2)",
      ad <= ilar && ad > 0.5 * ilar ? Verdict::kYes
                                    : (ad <= ilar ? Verdict::kPartly : Verdict::kNo),
      fmt::format("AD {} vs ILAR {} (mean of high and low, 10^-3 Nm; paper 6.1 vs 7.4); high {} "
                  "vs {}, low {} vs {}",
                  milli(ad), milli(ilar), milli(rms[0][2]), milli(rms[0][1]), milli(rms[1][2]),
                  milli(rms[1][1])),
      {ad, ilar}));
  int passive_worse = 0;
  for (int c = 0; c < 2; ++c) {
    const double best_passive = std::min(rms[c][3], rms[c][4]);
    const double worst_other = std::max({rms[c][0], rms[c][1], rms[c][2]});
    passive_worse += best_passive > worst_other ? 1 : 0;
  }
  report.claims.push_back(judge(
      "table4",
      "the passive PID and PD are less accurate than ILA, ILAR and AD (Fig. 13), in both "
      "conditions",
      passive_worse == 2 ? Verdict::kYes : (passive_worse == 1 ? Verdict::kPartly : Verdict::kNo),
      fmt::format("RMS high: PID {}, PD {} vs ILA {}, ILAR {}, AD {}; low: PID {}, PD {} vs ILA "
                  "{}, ILAR {}, AD {} (10^-3 Nm)",
                  milli(rms[0][3]), milli(rms[0][4]), milli(rms[0][0]), milli(rms[0][1]),
                  milli(rms[0][2]), milli(rms[1][3]), milli(rms[1][4]), milli(rms[1][0]),
                  milli(rms[1][1]), milli(rms[1][2])),
      {rms[0][0], rms[0][1], rms[0][2], rms[0][3], rms[0][4], rms[1][0], rms[1][1], rms[1][2],
       rms[1][3], rms[1][4]}));
  report.claims.push_back(
      judge("table4", "ILA and ILAR errors are larger at low impedance than at high (Table 4)",
            rms[1][0] > rms[0][0] && rms[1][1] > rms[0][1] ? Verdict::kYes : Verdict::kNo,
            fmt::format("ILA low {} vs high {}, ILAR low {} vs high {} (10^-3 Nm)",
                        milli(rms[1][0]), milli(rms[0][0]), milli(rms[1][1]), milli(rms[0][1])),
            {rms[0][0], rms[0][1], rms[1][0], rms[1][1]}));

  report.sections.push_back(
      {"table4", "Table 4 and Fig. 13: quantitative comparison", {"fig13_comparison.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> table4_experiment() { return std::make_unique<Table4Experiment>(); }

}  // namespace seaforce::reproduce
