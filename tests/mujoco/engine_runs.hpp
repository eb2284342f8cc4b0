#pragma once
// Shared by the MuJoCo cross-validation tests: open-loop runs of any PlantEngine and the
// per-period statistics that the tests compare between the builtin and the MuJoCo engine.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "seaforce/model/link_load.hpp"
#include "seaforce/model/plant_engine.hpp"
#include "seaforce/model/sea_state.hpp"

namespace seaforce::testing {

/// A file of tests/mujoco/ (SEAFORCE_SOURCE_DIR comes from tests/CMakeLists.txt).
inline std::string test_file(const char* relative) {
  return (std::filesystem::path(SEAFORCE_SOURCE_DIR) / "tests" / "mujoco" / relative).string();
}

/// The same load at every sub-step.
class ConstantLoad final : public LinkLoadSource {
 public:
  explicit ConstantLoad(const LinkLoad& load = {}) : load_(load) {}
  LinkLoad load(double, const SeaState&) noexcept override { return load_; }

 private:
  LinkLoad load_;
};

struct EngineSample {
  double t;
  SeaState state;
  double spring_torque;
  double contact_torque;
  double human_torque;
  double link_acceleration;
};

/// Runs `periods` control periods from `initial` with motor_torque(t) held over each period.
inline std::vector<EngineSample> run_engine(PlantEngine& engine, const SeaState& initial,
                                            LinkLoadSource& load, std::size_t periods,
                                            double period, int substeps,
                                            const std::function<double(double)>& motor_torque) {
  std::vector<EngineSample> out;
  out.reserve(periods + 1);
  engine.reset(initial, load.load(0.0, initial));
  for (std::size_t i = 0; i <= periods; ++i) {
    const double t = static_cast<double>(i) * period;
    out.push_back({t, engine.state(), engine.spring_torque(), engine.contact_torque(),
                   engine.human_torque(), engine.link_acceleration()});
    if (i < periods) engine.advance(motor_torque(t), t, period, substeps, load);
  }
  return out;
}

/// Times of the upward zero crossings of a signal (linear interpolation between samples).
inline std::vector<double> upward_crossings(const std::vector<EngineSample>& run,
                                            double (*value)(const EngineSample&)) {
  std::vector<double> times;
  for (std::size_t i = 1; i < run.size(); ++i) {
    const double a = value(run[i - 1]);
    const double b = value(run[i]);
    if (a < 0.0 && b >= 0.0) {
      times.push_back(run[i - 1].t + (run[i].t - run[i - 1].t) * (-a / (b - a)));
    }
  }
  return times;
}

/// Largest |value| between consecutive crossing times (one entry per full cycle).
inline std::vector<double> cycle_amplitudes(const std::vector<EngineSample>& run,
                                            const std::vector<double>& crossings,
                                            double (*value)(const EngineSample&)) {
  std::vector<double> peaks;
  std::size_t i = 0;
  for (std::size_t c = 1; c < crossings.size(); ++c) {
    double peak = 0.0;
    for (; i < run.size() && run[i].t < crossings[c]; ++i) {
      if (run[i].t >= crossings[c - 1]) peak = std::fmax(peak, std::fabs(value(run[i])));
    }
    peaks.push_back(peak);
  }
  return peaks;
}

inline double spring_torque_of(const EngineSample& s) { return s.spring_torque; }

}  // namespace seaforce::testing
