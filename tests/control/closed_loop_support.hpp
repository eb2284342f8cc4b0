#pragma once
/// Scenarios and trace helpers for the closed-loop physics tests of the controllers.

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "seaforce/sim/closed_loop.hpp"

namespace seaforce::testing {

/// The plant and sensors as ideal as the simulator allows: Table 1 plant without friction or
/// bearing damping, the nominal model exact, encoders not quantised (true velocities), no
/// actuation delay, and a link acceleration estimate with a 1 kHz filter (near the true one).
inline Scenario ideal_scenario() {
  Scenario s;
  s.plant.motor_friction = 0.0;
  s.plant.motor_viscous_friction = 0.0;
  s.plant.link_viscous_friction = 0.0;
  s.plant.spring_damping = 0.0;
  s.controller.nominal() = NominalModel::from(s.plant);
  s.sensors.encoder_resolution_deg = 0.0;
  s.sensors.actuation_delay_samples = 0;
  s.sensors.acceleration_cutoff = 1000.0;
  s.sensors.angle_noise = 0.0;
  s.human.schedule = HumanSchedule::kHeld;
  return s;
}

/// A torque step of `amplitude` at start_time, simulated for `duration`.
inline Scenario with_step(Scenario s, double amplitude, double start_time, double duration) {
  s.reference.kind = ReferenceKind::kStep;
  s.reference.amplitude = amplitude;
  s.reference.offset = 0.0;
  s.reference.start_time = start_time;
  s.sim.duration = duration;
  return s;
}

/// tau_s - tau_d per row, with the true spring torque.
inline std::vector<double> tracking_error(const Trace& trace) {
  const std::span<const double> tau_s = trace.column("tau_s");
  const std::span<const double> tau_d = trace.column("tau_d");
  std::vector<double> e(tau_s.size());
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = tau_s[i] - tau_d[i];
  return e;
}

/// The first row whose time is at or after t.
inline std::size_t row_at(const Trace& trace, double t) {
  const std::span<const double> time = trace.column("t");
  const auto it = std::lower_bound(time.begin(), time.end(), t - 1e-12);
  return static_cast<std::size_t>(it - time.begin());
}

/// The first row at which tau_d has reached half of `amplitude`: where a step begins.
inline std::size_t step_row(const Trace& trace, double amplitude) {
  const std::span<const double> tau_d = trace.column("tau_d");
  for (std::size_t i = 0; i < tau_d.size(); ++i) {
    if (std::abs(tau_d[i]) >= 0.5 * std::abs(amplitude)) return i;
  }
  return tau_d.size();
}

/// max |x| over rows [begin, end).
inline double peak(const std::vector<double>& x, std::size_t begin, std::size_t end) {
  double m = 0.0;
  for (std::size_t i = begin; i < end && i < x.size(); ++i) m = std::max(m, std::abs(x[i]));
  return m;
}

}  // namespace seaforce::testing
