#include "seaforce/model/human_model.hpp"

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/model/stream_seed.hpp"

namespace seaforce {

namespace {
const HumanParameters& validated(const HumanParameters& p, double substep) {
  if (const auto error = p.validate()) throw ConfigError(*error);
  Validator("sim").positive("substep", substep, 1.0, "s").throw_if_invalid();
  return p;
}
}  // namespace

HumanModel::HumanModel(const HumanParameters& parameters, double substep, std::uint64_t seed)
    : p_(validated(parameters, substep)),
      held_load_{p_.stiffness, p_.damping, p_.inertia, p_.rest_angle, 0.0},
      released_load_{p_.released_stiffness, p_.released_damping, p_.released_inertia, p_.rest_angle,
                     0.0},
      h_(substep),
      seed_(seed),
      reflex_enabled_(parameters.reflex_stiffness != 0.0 || parameters.reflex_damping != 0.0),
      passive_(
          !reflex_enabled_ && parameters.tremor_amplitude == 0.0 &&
          (parameters.voluntary == VoluntaryKind::kNone || parameters.voluntary_amplitude == 0.0)),
      voluntary_omega_(hz_to_rad_per_s(parameters.voluntary_frequency)),
      voluntary_filter_(hz_to_rad_per_s(parameters.voluntary_frequency), 1.0 / std::sqrt(2.0),
                        substep, "human.voluntary_filter"),
      tremor_omega_(hz_to_rad_per_s(parameters.tremor_frequency)),
      tremor_phase_rate_(2.0 * kPi * substep),
      tremor_decay_(std::exp(-substep / kTremorCorrelationTime)),
      tremor_innovation_(kTremorFrequencySpread * std::sqrt(1.0 - tremor_decay_ * tremor_decay_)) {
  reflex_delay_ = static_cast<int>(std::lround(p_.reflex_delay / h_));
  history_.assign(static_cast<std::size_t>(reflex_delay_) + 1, History{0.0, 0.0});
  // Unit-variance white input held per sub-step gives this output variance; scale to the RMS.
  voluntary_covariance_ = voluntary_filter_.stationary_covariance();
  voluntary_gain_ = p_.voluntary_amplitude / std::sqrt(voluntary_covariance_[0]);
  reset({});
}

void HumanModel::reset(const SeaState& initial) noexcept {
  for (History& entry : history_) entry = {initial.theta_h, initial.omega_h};
  write_ = 0;

  voluntary_noise_.seed(stream_seed(seed_, RandomStream::kVoluntary));
  // Start in the stationary distribution (x0 = L z with P = L L'), so the torque has its RMS
  // from t = 0 instead of growing over the filter's settling time.
  const double p00 = voluntary_covariance_[0];
  const double p01 = voluntary_covariance_[1];
  const double p11 = voluntary_covariance_[2];
  const double l00 = std::sqrt(p00);
  const double l10 = p01 / l00;
  const double l11 = std::sqrt(std::fmax(p11 - l10 * l10, 0.0));
  if (p_.voluntary == VoluntaryKind::kRandom) {
    const double z0 = voluntary_noise_.normal();
    const double z1 = voluntary_noise_.normal();
    voluntary_filter_.set_state(l00 * z0, l10 * z0 + l11 * z1);
  } else {
    voluntary_filter_.reset();
  }

  tremor_noise_.seed(stream_seed(seed_, RandomStream::kTremor));
  tremor_phase_ = 2.0 * kPi * tremor_noise_.uniform() - kPi;
  tremor_deviation_ = kTremorFrequencySpread * tremor_noise_.normal();
}

}  // namespace seaforce
