#include "seaforce/control/integral_sliding_surface.hpp"

#include "parameter_checks.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

void IntegralSlidingSurface::configure(const SurfaceGains& gains, double reset_threshold,
                                       bool reinitialize, double dt, const std::string& prefix) {
  Validator v(prefix);
  v.positive("lambda1", gains.lambda1, control_checks::kMaxLambda1, "rad/s")
      .positive("lambda2", gains.lambda2, control_checks::kMaxLambda2, "rad^2/s^2")
      .positive("reset_threshold", reset_threshold, control_checks::kMaxSurfaceRate, "Nm/s");
  control_checks::period(v, dt);
  v.throw_if_invalid();
  gains_ = gains;
  inverse_lambda2_ = 1.0 / gains.lambda2;
  reset_threshold_ = reset_threshold;
  reinitialize_ = reinitialize;
  dt_ = dt;
}

}  // namespace seaforce
