#include "seaforce/control/reference_model.hpp"

#include <cmath>

#include "seaforce/control/law_fields.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

void ReferenceModel::configure(double bandwidth, double dt, const std::string& prefix) {
  Validator v(prefix);
  v.positive("reference_bandwidth", bandwidth, law_fields::kMaxFrequency, "Hz");
  v.positive("dt", dt, law_fields::kControlPeriod.range.hi, "s");
  v.throw_if_invalid();

  const double omega = hz_to_rad_per_s(bandwidth);
  lambda1_ = 2.0 * omega;
  lambda2_ = omega * omega;
  // exp(A dt) of the critically damped companion matrix A = [[0, 1], [-omega^2, -2 omega]].
  const double decay = std::exp(-omega * dt);
  phi11_ = decay * (1.0 + omega * dt);
  phi12_ = decay * dt;
  phi21_ = -decay * omega * omega * dt;
  phi22_ = decay * (1.0 - omega * dt);
}

}  // namespace seaforce
