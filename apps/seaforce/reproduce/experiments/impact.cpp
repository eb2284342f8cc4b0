// Fig. 14: the free frame strikes a compliant body again and again; the adaptive law against ILAR.

#include <fmt/core.h>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "reproduce/text.hpp"
#include "seaforce/analysis/metrics.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

class Impact final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings&) const override {
    return {"fig14",
            "intermittent impact: adaptive vs ILAR",
            {{"fig14_adaptive", "Adaptive", "impact.yaml", {"controller.kind=adaptive"}},
             {"fig14_ilar", "ILAR", "impact.yaml", {"controller.kind=ilar"}}}};
  }
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

void Impact::evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings&,
                      Report& report) const {
  json traces = json::array(), labels = json::array(), peaks = json::array();
  json summary = json::object();
  double peak[2], mean_peak[2], rms[2], rms_desired[2];
  std::size_t impacts[2];
  const char* ids[2] = {"fig14_adaptive", "fig14_ilar"};
  for (int i = 0; i < 2; ++i) {
    const RunResult& r = e.run(ids[i]);
    const ContactPeaks& c = r.metrics.contact;
    peak[i] = c.peak;
    impacts[i] = c.impacts.size();
    double sum = 0.0;
    for (const ContactImpact& x : c.impacts) sum += x.peak;
    mean_peak[i] = c.impacts.empty() ? 0.0 : sum / static_cast<double>(c.impacts.size());
    rms[i] = r.metrics.error.rms;
    // The adaptive law's error is measured against its reference model; this one against tau_d.
    const Trace& tr = *r.trace;
    rms_desired[i] = error_summary(tr.column("t"), tr.column("tau_d"), tr.column("tau_s"),
                                   {r.spec.settle_time, kInf})
                         .rms;
    traces.push_back(context.trace_file(r.spec));
    labels.push_back(r.spec.label);
    peaks.push_back(peak[i]);
    summary[r.spec.label] = {{"peak_contact_torque_nm", peak[i]},
                             {"mean_impact_peak_nm", mean_peak[i]},
                             {"impacts", impacts[i]},
                             {"tracking_rms_nm", number(rms[i])},
                             {"rms_against_tau_d_nm", number(rms_desired[i])},
                             {"diverged", r.metrics.divergence.diverged}};
  }
  report.summary["fig14"] = summary;
  const Scenario& s = e.runs.front().scenario;
  report.figures.push_back(
      {{"file", "fig14_impact.png"},
       {"kind", "impact"},
       {"title", fmt::format("Fig. 14: intermittent contact (body at {:.2f} rad, {:g} Nm/rad): "
                             "adaptive (top) vs ILAR (bottom)",
                             s.contact.position, s.contact.stiffness)},
       {"traces", traces},
       {"labels", labels},
       {"peak_contact", peaks}});
  const std::string body = fmt::format(
      "Scenario `configs/impact.yaml`: free frame, contact body at {:.2f} rad (stiffness {:g} "
      "Nm/rad, damping {:g} Nm s/rad); statistics from {:.1f} s on.\n\n"
      "| controller | impacts | peak contact torque [Nm] | mean impact peak [Nm] | tracking RMS "
      "[10^-3 Nm] | RMS against τ_d [10^-3 Nm] |\n|---|---|---|---|---|---|\n"
      "| adaptive (against τ_r) | {} | {:.3f} | {:.3f} | {} | {} |\n| ILAR | {} | {:.3f} | {:.3f} "
      "| "
      "{} | {} |\n",
      s.contact.position, s.contact.stiffness, s.contact.damping, e.runs.front().spec.settle_time,
      impacts[0], peak[0], mean_peak[0], milli(rms[0]), milli(rms_desired[0]), impacts[1], peak[1],
      mean_peak[1], milli(rms[1]), milli(rms_desired[1]));
  report.claims.push_back(
      judge("fig14", "the adaptive controller lowers the impact force",
            mean_peak[0] < mean_peak[1] ? Verdict::kYes : Verdict::kNo,
            fmt::format("mean impact peak {:.3f} vs {:.3f} Nm, largest {:.3f} vs {:.3f} Nm "
                        "(adaptive vs ILAR)",
                        mean_peak[0], mean_peak[1], peak[0], peak[1]),
            {mean_peak[0], mean_peak[1]}));
  report.claims.push_back(judge(
      "fig14", "ILAR keeps higher tracking performance during the impacts",
      rms[1] < rms[0] ? Verdict::kYes : Verdict::kNo,
      fmt::format("tracking RMS {} (ILAR, against τ_d) vs {} (adaptive, against its reference "
                  "model τ_r; {} against τ_d), 10^-3 Nm",
                  milli(rms[1]), milli(rms[0]), milli(rms_desired[0])),
      {rms[0], rms[1]}));
  report.sections.push_back(
      {"fig14", "Fig. 14: intermittent impact, adaptive vs ILAR", {"fig14_impact.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> impact_experiment() { return std::make_unique<Impact>(); }

}  // namespace seaforce::reproduce
