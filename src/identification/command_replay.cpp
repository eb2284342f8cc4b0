#include "seaforce/identification/command_replay.hpp"

#include "seaforce/sim/encoder_quantizer.hpp"

namespace seaforce {

CommandReplay::CommandReplay(const Scenario& scenario)
    : sea_(scenario),
      mean_reading_offset_(EncoderQuantizer(scenario.sensors.encoder_resolution_deg,
                                            scenario.sensors.encoder_reading)
                               .mean_reading_offset()) {}

void CommandReplay::run(std::span<const double> tau_m, std::span<double> theta_m,
                        std::span<double> theta_h) noexcept {
  sea_.reset();
  for (std::size_t i = 0; i < tau_m.size(); ++i) {
    const SeaState& x = sea_.true_state();
    theta_m[i] = x.theta_m + mean_reading_offset_;
    theta_h[i] = x.theta_h + mean_reading_offset_;
    sea_.step(tau_m[i]);
  }
}

}  // namespace seaforce
