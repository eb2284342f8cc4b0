// The claims that compare the hold-and-release figures (Figs. 4-9, 11, 12) with one another, and
// the error scale that Figs. 4-9 share so that they compare at a glance.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "reproduce/experiments/experiments.hpp"
#include "reproduce/text.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

class SineComparison final : public Comparison {
 public:
  void conclude(const Findings& findings, Report& report) const override;
};

void share_error_scale(const Findings& findings, Report& report) {
  double peak = 0.0;
  for (const auto& [id, h] : findings.hold_release) {
    if (!h.passive && std::isfinite(h.error_peak)) peak = std::max(peak, h.error_peak);
  }
  for (json& fig : report.figures) {
    if (!fig.contains("group")) continue;
    if (fig["group"] == "smc" && peak > 0.0) fig["error_ylim"] = {-1.1 * peak, 1.1 * peak};
    fig.erase("group");
  }
}

void SineComparison::conclude(const Findings& findings, Report& report) const {
  share_error_scale(findings, report);
  const auto& found = findings.hold_release;
  const char* smc[5] = {"fig4", "fig5", "fig6", "fig7", "fig9"};
  for (const char* id : smc) {
    if (!found.count(id)) return;
  }
  const HoldReleaseFindings& sm = found.at("fig4");
  const HoldReleaseFindings& ism = found.at("fig5");
  const HoldReleaseFindings& ila = found.at("fig6");
  const HoldReleaseFindings& ilar = found.at("fig7");
  const HoldReleaseFindings& stw = found.at("fig9");

  // The paper's headline claims open the report's table of claims.
  std::vector<Claim> headline;

  // "Reasonable accuracy": no divergence and RMS error below 15 % of the 0.2 Nm amplitude in
  // both conditions (the paper's own worst case, ILA at low impedance, is 21.0e-3 Nm = 10.5 %).
  bool retained = true;
  std::vector<double> compared;
  std::string evidence = "RMS held / released (10^-3 Nm):";
  for (const char* id : smc) {
    const HoldReleaseFindings& h = found.at(id);
    retained = retained && !h.diverged && h.held_rms < 0.03 && h.released_rms < 0.03;
    compared.insert(compared.end(), {h.held_rms, h.released_rms});
    evidence += fmt::format(" {} {} / {};", h.label, milli(h.held_rms), milli(h.released_rms));
  }
  evidence.pop_back();
  headline.push_back(judge("fig4",
                           "torque tracking is retained in high and low impedance by every SMC "
                           "(RMS < 15 % of the amplitude)",
                           retained ? Verdict::kYes : Verdict::kNo, evidence, compared));

  const bool chatter_free = ila.chattering < stw.chattering && ilar.chattering < stw.chattering;
  const bool stw_below_ism = stw.chattering < ism.chattering;
  headline.push_back(judge(
      "fig9", "ILA and ILAR are chattering-free; STW shows some chattering (less than ISM/SM)",
      chatter_free && stw_below_ism ? Verdict::kYes
                                    : (chatter_free ? Verdict::kPartly : Verdict::kNo),
      fmt::format("RMS of τ_m above 50 Hz: ILA {:.4f}, ILAR {:.4f}, STW {:.4f}, ISM {:.4f}, SM "
                  "{:.4f} Nm",
                  ila.chattering, ilar.chattering, stw.chattering, ism.chattering, sm.chattering),
      {ila.chattering, ilar.chattering, stw.chattering, ism.chattering}));

  // After the release the command changes amplitude while the tracking stays similar.
  const double change = ila.tau_m_released / ila.tau_m_held;
  const bool adapts = std::abs(change - 1.0) > 0.2 && ila.released_rms < 2.0 * ila.held_rms;
  headline.push_back(
      judge("fig6", "after the release τ_m changes its amplitude to retain the same tracking (ILA)",
            adapts ? Verdict::kYes : Verdict::kNo,
            fmt::format("τ_m amplitude {:.3f} → {:.3f} Nm (x{:.2f}); RMS error {} → {} (10^-3 Nm)",
                        ila.tau_m_held, ila.tau_m_released, change, milli(ila.held_rms),
                        milli(ila.released_rms)),
            {change, ila.held_rms, ila.released_rms}));

  const bool similar = sm.held_rms < 1.5 * ism.held_rms && ism.held_rms < 1.5 * sm.held_rms &&
                       sm.released_rms < 1.5 * ism.released_rms &&
                       ism.released_rms < 1.5 * sm.released_rms;
  headline.push_back(judge(
      "fig4", "SM behaves similarly to ISM on the sine (RMS within a factor 1.5)",
      similar ? Verdict::kYes : Verdict::kNo,
      fmt::format("RMS held {} vs {}, released {} vs {} (SM vs ISM, 10^-3 Nm)", milli(sm.held_rms),
                  milli(ism.held_rms), milli(sm.released_rms), milli(ism.released_rms)),
      {sm.held_rms, ism.held_rms, sm.released_rms, ism.released_rms}));
  report.claims.insert(report.claims.begin(), headline.begin(), headline.end());

  if (found.count("fig11") && found.count("fig12")) {
    const HoldReleaseFindings& pid = found.at("fig11");
    const HoldReleaseFindings& pd = found.at("fig12");
    const double d_ila = std::abs(ila.ratio_released - ila.ratio_held);
    const double d_pid = std::abs(pid.ratio_released - pid.ratio_held);
    const double d_pd = std::abs(pd.ratio_released - pd.ratio_held);
    report.claims.push_back(judge(
        "fig12",
        "passive controllers cannot give the same force dynamics in different environments",
        d_pid > d_ila && d_pd > d_ila ? Verdict::kYes : Verdict::kNo,
        fmt::format("change of |τ_s|/|τ_d| at 4 Hz from held to released: PID {:.2f} → {:.2f}, PD "
                    "{:.2f} → {:.2f}, ILA {:.3f} → {:.3f}",
                    pid.ratio_held, pid.ratio_released, pd.ratio_held, pd.ratio_released,
                    ila.ratio_held, ila.ratio_released),
        {d_ila, d_pid, d_pd}));
  }
}

}  // namespace

std::unique_ptr<Comparison> sine_comparison() { return std::make_unique<SineComparison>(); }

}  // namespace seaforce::reproduce
