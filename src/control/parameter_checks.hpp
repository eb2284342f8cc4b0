#pragma once
/// The allowed ranges of every controller parameter, in one place, so that the flat
/// ControllerConfig::validate() and each law's Parameters::validate() accept exactly the same
/// values and word their messages the same way. Internal to src/control.

#include <string>
#include <string_view>

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::control_checks {

inline constexpr double kMaxLambda1 = 1.0e5;        ///< [rad/s]
inline constexpr double kMaxLambda2 = 1.0e10;       ///< [rad^2/s^2]
inline constexpr double kMaxSwitchingGain = 100.0;  ///< [Nm]
inline constexpr double kMaxSurfaceRate = 1.0e9;    ///< Phi, w_th [Nm/s]
inline constexpr double kMaxTorqueLimit = 1.0e3;    ///< [Nm]
inline constexpr double kMaxFrequency = 1.0e3;      ///< resonator, bandwidths [Hz]
inline constexpr double kMaxCutoff = 1.0e5;         ///< derivative low-pass [Hz]
inline constexpr double kMaxPeriod = 0.1;           ///< dt [s]

/// A gain that may be NaN (= derived automatically) or a positive number up to hi.
inline void positive_or_auto(Validator& v, std::string_view field, double value, double hi,
                             std::string_view unit) {
  if (value != value) return;
  v.positive(field, value, hi, unit);
}

inline void surface_gains(Validator& v, std::string_view lambda1_field, double lambda1,
                          std::string_view lambda2_field, double lambda2) {
  positive_or_auto(v, lambda1_field, lambda1, kMaxLambda1, "rad/s");
  positive_or_auto(v, lambda2_field, lambda2, kMaxLambda2, "rad^2/s^2");
}

inline void torque_limit(Validator& v, double value) {
  v.positive("torque_limit", value, kMaxTorqueLimit, "Nm");
}

inline void resonator(Validator& v, const std::string& section, double frequency, double damping,
                      double gain) {
  v.positive(section + "frequency", frequency, kMaxFrequency, "Hz");
  v.positive(section + "damping", damping, 10.0);
  v.in_range(section + "gain", gain, 0.0, 100.0, "s/Nm");
}

inline void super_twisting(Validator& v, const std::string& section, double proportional_gain,
                           double integral_gain, double integral_limit) {
  v.in_range(section + "proportional_gain", proportional_gain, 0.0, 100.0, "Nm/(Nm/s)^0.5");
  v.in_range(section + "integral_gain", integral_gain, 0.0, 1.0e6, "Nm/s");
  v.in_range(section + "integral_limit", integral_limit, 0.0, 100.0, "Nm");
}

inline void passive_pid(Validator& v, const std::string& section, double p, double i, double d,
                        double rolloff, double cutoff, double feedforward) {
  v.in_range(section + "p_gain", p, 0.0, 1.0e3);
  v.in_range(section + "i_gain", i, 0.0, 1.0e5, "1/s");
  v.in_range(section + "d_gain", d, 0.0, 10.0, "s");
  v.in_range(section + "integral_rolloff", rolloff, 0.0, kMaxFrequency, "Hz");
  v.in_range(section + "derivative_cutoff", cutoff, 0.0, kMaxCutoff, "Hz");
  v.in_range(section + "feedforward_gain", feedforward, 0.0, 100.0);
}

struct AdaptiveValues {
  double reference_bandwidth, tracking_bandwidth, rate_b, rate_c, forgetting, robust_gain,
      initial_b, initial_c, estimate_limit;
};
inline void adaptive(Validator& v, const std::string& section, const AdaptiveValues& a) {
  v.positive(section + "reference_bandwidth", a.reference_bandwidth, kMaxFrequency, "Hz");
  v.positive(section + "tracking_bandwidth", a.tracking_bandwidth, kMaxFrequency, "Hz");
  v.in_range(section + "adaptation_rate_b", a.rate_b, 0.0, 1.0e9, "s^2/Nm^2");
  v.in_range(section + "adaptation_rate_c", a.rate_c, 0.0, 1.0e9, "1/Nm^2");
  v.in_range(section + "forgetting", a.forgetting, 0.0, 1.0e6);
  v.in_range(section + "robust_gain", a.robust_gain, 0.0, 1.0, "s^2/rad");
  v.positive(section + "estimate_limit", a.estimate_limit, 1.0e6);
  const double limit = is_finite(a.estimate_limit) && a.estimate_limit > 0 ? a.estimate_limit : 0;
  v.in_range(section + "initial_b", a.initial_b, -limit, limit, "s");
  v.in_range(section + "initial_c", a.initial_c, -limit, limit);
}

/// The control period, named as the field the caller reports it under.
inline void period(Validator& v, double dt) { v.positive("dt", dt, kMaxPeriod, "s"); }

/// The prefix under which a nominal model nested in a parameter struct is validated.
inline std::string nominal_prefix(const std::string& prefix) {
  return prefix.empty() ? std::string("nominal") : prefix + ".nominal";
}

}  // namespace seaforce::control_checks
