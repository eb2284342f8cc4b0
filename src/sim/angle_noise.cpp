#include "seaforce/sim/angle_noise.hpp"

#include "seaforce/core/validation.hpp"
#include "seaforce/model/stream_seed.hpp"

namespace seaforce {

AngleNoise::AngleNoise(double standard_deviation, std::uint64_t seed)
    : standard_deviation_(standard_deviation), seed_(seed) {
  Validator("sensors")
      .in_range("angle_noise", standard_deviation, 0.0, 0.1, "rad")
      .throw_if_invalid();
  reset();
}

void AngleNoise::reset() noexcept { normal_.seed(stream_seed(seed_, RandomStream::kAngleNoise)); }

}  // namespace seaforce
