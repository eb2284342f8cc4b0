#include "reproduce/plan.hpp"

#include <cstdio>
#include <string>

namespace seaforce::reproduce {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

RunSpec run(std::string id, std::string label, std::string config,
            std::vector<std::string> overrides, bool keep_trace = true,
            double settle_time = kTable4SettleTime) {
  return {std::move(id),        std::move(label), std::move(config),
          std::move(overrides), keep_trace,       settle_time};
}

// Figs. 4-9: the hold-and-release sine with the captions' release times.
ExperimentSpec hold_release_figure(const std::string& id, const std::string& kind,
                                   const std::string& label, double release_time, double duration) {
  std::vector<std::string> overrides{"controller.kind=" + kind,
                                     "human.release_time=" + number(release_time),
                                     "sim.duration=" + number(duration)};
  return {id,
          label + ", sine held then released at " + number(release_time) + " s",
          {run(id + "_" + kind, label, "sine_hold_release.yaml", overrides)}};
}

}  // namespace

PeriodCounts period_counts(const PlanSettings& settings) {
  if (settings.quick) return {12, 4};
  return {120, 12};
}

SweepGrid sweep_grid(const PlanSettings& settings) {
  if (settings.quick) return {{0.1, 0.9}, {0.0, 0.05, 0.2}};
  return {{0.05, 0.1, 0.2, 0.4, 0.7, 0.9}, {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8}};
}

std::vector<ExperimentSpec> make_plan(const PlanSettings& settings) {
  std::vector<ExperimentSpec> plan;
  const PeriodCounts periods = period_counts(settings);
  const double sine_period = 0.25;  // 4 Hz [s]

  plan.push_back(hold_release_figure("fig4", "sm", "SM", 1.1, 3.0));
  plan.push_back(hold_release_figure("fig5", "ism", "ISM", 1.1, 3.0));
  plan.push_back(hold_release_figure("fig6", "ila", "ILA", 1.4, 3.0));
  plan.push_back(hold_release_figure("fig7", "ilar", "ILAR", 1.4, 3.0));
  plan.push_back(hold_release_figure("fig8", "ilar", "ILAR (long run)", 3.2, 6.0));
  plan.push_back(hold_release_figure("fig9", "stw", "STW", 1.4, 3.0));

  {
    ExperimentSpec e{"fig10", "steps of 0.5 and 1.0 Nm, held, SM / ISM / ILA", {}};
    for (const char* kind : {"sm", "ism", "ila"}) {
      for (const char* amplitude : {"0.5", "1.0"}) {
        std::string label = std::string(kind) + " " + amplitude + " Nm";
        e.runs.push_back(run(std::string("fig10_") + kind + "_" + amplitude, label, "step.yaml",
                             {std::string("controller.kind=") + kind,
                              std::string("reference.amplitude=") + amplitude}));
      }
    }
    // ERRATA 12: SM again with a few tenths of a Nm of motor friction.
    for (const char* amplitude : {"0.5", "1.0"}) {
      e.runs.push_back(run(std::string("fig10_sm_friction_") + amplitude,
                           std::string("sm ") + amplitude + " Nm, friction " + kErrataFriction,
                           "step.yaml",
                           {"controller.kind=sm", std::string("reference.amplitude=") + amplitude,
                            std::string("plant.motor_friction=") + kErrataFriction}));
    }
    plan.push_back(e);
  }

  {
    ExperimentSpec e{"zero_gain", "switching gain 0: SM vs ISM, with and without mismatch", {}};
    for (const char* kind : {"sm", "ism"}) {
      e.runs.push_back(run(std::string("zero_gain_") + kind + "_mismatch", kind,
                           "zero_gain_mismatch.yaml", {std::string("controller.kind=") + kind}));
      e.runs.push_back(run(std::string("zero_gain_") + kind + "_nominal", kind,
                           "zero_gain_mismatch.yaml",
                           {std::string("controller.kind=") + kind, "plant.torque_constant=0.42"}));
    }
    plan.push_back(e);
  }

  plan.push_back({"fig11",
                  "passive PID, sine held then released at 3.5 s",
                  {run("fig11_pid", "PID", "passive_pid.yaml", {})}});
  plan.push_back({"fig12",
                  "passive PD, sine held then released at 3 s",
                  {run("fig12_pd", "PD", "passive_pd.yaml", {})}});

  {
    ExperimentSpec e{"table4",
                     "per-period errors, " + std::to_string(periods.table4) +
                         " periods held and free: ILA / ILAR / AD / PID / PD",
                     {}};
    const double duration = kTable4SettleTime + periods.table4 * sine_period;
    for (const char* condition : {"held", "free"}) {
      for (const char* kind : {"ila", "ilar", "adaptive", "pid", "pd"}) {
        e.runs.push_back(
            run(std::string("table4_") + condition + "_" + kind, kind,
                std::string("sine_") + condition + ".yaml",
                {std::string("controller.kind=") + kind, "sim.duration=" + number(duration)}, false,
                kTable4SettleTime));
      }
    }
    plan.push_back(e);
  }

  plan.push_back({"fig14",
                  "intermittent impact: adaptive vs ILAR",
                  {run("fig14_adaptive", "Adaptive", "impact.yaml", {"controller.kind=adaptive"}),
                   run("fig14_ilar", "ILAR", "impact.yaml", {"controller.kind=ilar"})}});

  {
    const SweepGrid grid = sweep_grid(settings);
    ExperimentSpec e{"sweep",
                     "ILAR psi x k_r sweep (" + std::to_string(grid.resonator_damping.size()) +
                         " x " + std::to_string(grid.resonator_gain.size()) + ")",
                     {}};
    const double duration = kSweepSettleTime + periods.sweep * sine_period;
    for (double psi : grid.resonator_damping) {
      for (double k_r : grid.resonator_gain) {
        std::vector<std::string> overrides{"sim.duration=" + number(duration)};
        // k_r = 0 is ILA whatever psi is: one run serves the whole column.
        if (k_r == 0.0) {
          if (psi != grid.resonator_damping.front()) continue;
          overrides.push_back("controller.kind=ila");
          e.runs.push_back(
              run("sweep_ila", "ILA", "sine_free.yaml", overrides, false, kSweepSettleTime));
          continue;
        }
        overrides.push_back("controller.kind=ilar");
        overrides.push_back("controller.resonator.damping=" + number(psi));
        overrides.push_back("controller.resonator.gain=" + number(k_r));
        e.runs.push_back(run("sweep_psi" + number(psi) + "_kr" + number(k_r), "ILAR",
                             "sine_free.yaml", overrides, false, kSweepSettleTime));
      }
    }
    plan.push_back(e);
  }

  // The analyses need no simulation.
  plan.push_back({"margins", "Eq. (17) margins against human inertia (SM vs ISM)", {}});
  plan.push_back({"bode", "Eq. (25) disturbance-to-w response, ILA vs ILAR", {}});
  return plan;
}

}  // namespace seaforce::reproduce
