#include "seaforce/control/integral_sliding_surface.hpp"

#include "seaforce/control/law_fields.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

void IntegralSlidingSurface::configure(const SurfaceGains& gains, double reset_threshold,
                                       bool reinitialize, double dt, const std::string& prefix) {
  Validator v(prefix);
  v.positive("lambda1", gains.lambda1, law_fields::kLambda1.range.hi, "rad/s")
      .positive("lambda2", gains.lambda2, law_fields::kLambda2.range.hi, "rad^2/s^2")
      .positive("reset_threshold", reset_threshold, law_fields::kResetThreshold.range.hi, "Nm/s");
  v.positive("dt", dt, law_fields::kControlPeriod.range.hi, "s");
  v.throw_if_invalid();
  gains_ = gains;
  inverse_lambda2_ = 1.0 / gains.lambda2;
  reset_threshold_ = reset_threshold;
  reinitialize_ = reinitialize;
  dt_ = dt;
}

}  // namespace seaforce
