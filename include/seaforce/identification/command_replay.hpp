#pragma once
/// The model's answer to a logged command, open loop: the logged tau_m drives the scenario's
/// plant and human (delay line, current loop, friction, the hand's impedance and schedule, all as
/// in a closed-loop run), and the angles it predicts are compared with the ones the encoders
/// measured. No controller runs: what the controller did is in the log already.
///
///   CommandReplay replay(scenario);              // validates (ConfigError)
///   replay.run(log.tau_m, theta_m, theta_h);     // the true angles at each log row
///
/// Row i of the prediction is the state at the start of period i, before tau_m[i] is applied,
/// which is when a logged row's angles were read. The prediction is the mean reading of the
/// scenario's encoders at the true angle (sensors.encoder_reading): a flooring encoder reads half
/// a count below the angle on average, one that reads the nearest count reads it on average, and
/// a perfect model leaves the zero-mean quantisation error (+-half a count) and the noise in the
/// residual.

#include <span>

#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/simulated_sea.hpp"

namespace seaforce {

class CommandReplay {
 public:
  /// Throws ConfigError for a scenario that cannot be simulated.
  explicit CommandReplay(const Scenario& scenario);

  /// From rest at t = 0, one period per command; theta_m and theta_h have tau_m.size() rows.
  void run(std::span<const double> tau_m, std::span<double> theta_m,
           std::span<double> theta_h) noexcept;

 private:
  SimulatedSea sea_;
  double mean_reading_offset_;  // EncoderQuantizer::mean_reading_offset() [rad]
};

}  // namespace seaforce
