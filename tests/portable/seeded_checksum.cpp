/// Checksums of seeded random draws and of a seeded noisy simulation, compared with the values
/// committed below. Built with GCC/libstdc++ by CTest (portable.checksum) and with
/// Clang/libc++ by tests/portable/check_libcxx.sh (portable.checksum_libcxx): both must print
/// the same numbers, which is what "portable random numbers" means (core/portable_random.hpp).
///
///   seeded_checksum           compare, exit 1 on a mismatch
///   seeded_checksum --print   print the checksums only (to update the constants after a
///                             deliberate change of the draws)
///
/// A checksum is FNV-1a (64-bit) over the IEEE 754 bit patterns of the doubles, each taken as a
/// 64-bit integer and fed least significant byte first, so it does not depend on the host's
/// byte order or on any text formatting.

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>

#include "seaforce/core/portable_random.hpp"
#include "seaforce/model/human_model.hpp"
#include "seaforce/model/stream_seed.hpp"
#include "seaforce/sim/angle_noise.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using namespace seaforce;

class Checksum {
 public:
  void add(std::uint64_t bits) noexcept {
    for (int byte = 0; byte < 8; ++byte) {
      hash_ ^= (bits >> (8 * byte)) & 0xFFu;
      hash_ *= 0x100000001b3ull;
    }
  }
  void add(double x) noexcept { add(std::bit_cast<std::uint64_t>(x)); }
  [[nodiscard]] std::uint64_t value() const noexcept { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

// The generators themselves: sequential normals and uniforms, keyed (Monte Carlo) draws.
std::uint64_t draws_checksum() {
  Checksum sum;
  NormalStream stream(stream_seed(1, RandomStream::kVoluntary));
  for (int i = 0; i < 10000; ++i) {
    sum.add(stream.normal());
    if (i % 7 == 0) sum.add(stream.uniform());
  }
  const std::uint64_t field = fnv1a_64("plant.spring_stiffness");
  for (std::uint64_t sample = 0; sample < 1000; ++sample) {
    sum.add(keyed_uniform(1, sample, field, 0));
    sum.add(box_muller(1.0 - keyed_uniform(1, sample, field, 0), keyed_uniform(1, sample, field, 1))
                .first);
  }
  return sum.value();
}

// The human's voluntary torque and tremor (and its reflex) on a fixed link motion.
std::uint64_t human_checksum() {
  HumanParameters p;
  p.voluntary = VoluntaryKind::kRandom;
  p.voluntary_amplitude = 0.05;
  p.tremor_amplitude = 0.01;
  p.reflex_stiffness = 1.0;
  p.reflex_damping = 0.01;
  const double h = 1.0 / 12000.0;
  HumanModel human(p, h, 7);
  Checksum sum;
  SeaState s{};
  for (int k = 0; k < 24000; ++k) {
    const double t = k * h;
    s.theta_h = 0.01 * static_cast<double>(k % 97) / 97.0;
    sum.add(human.load(t, s).torque);
  }
  return sum.value();
}

std::uint64_t angle_noise_checksum() {
  AngleNoise noise(2e-4, 7);
  Checksum sum;
  for (int i = 0; i < 10000; ++i) sum.add(noise.sample());
  return sum.value();
}

// A whole closed-loop run with every random source on (ILAR, hold then release).
std::uint64_t closed_loop_checksum() {
  Scenario s;
  s.sim.duration = 0.5;
  s.sim.seed = 3;
  s.controller.set_kind(ControllerKind::kIlar);
  s.human.release_time = 0.25;
  s.human.release_duration = 0.05;
  s.human.voluntary = VoluntaryKind::kRandom;
  s.human.voluntary_amplitude = 0.05;
  s.human.tremor_amplitude = 0.01;
  s.human.reflex_stiffness = 1.0;
  s.human.reflex_damping = 0.01;
  s.sensors.angle_noise = 2e-4;
  const SimulationResult r = simulate(s);
  Checksum sum;
  for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
    for (const double x : r.trace.column(c)) sum.add(x);
  }
  for (const std::uint16_t status : r.trace.status()) sum.add(std::uint64_t{status});
  return sum.value();
}

struct Case {
  const char* name;
  std::uint64_t (*compute)();
  std::uint64_t expected;
};

}  // namespace

int main(int argc, char** argv) {
  const bool print_only = argc > 1 && std::strcmp(argv[1], "--print") == 0;
#if defined(_LIBCPP_VERSION)
  std::printf("standard library: libc++\n");
#elif defined(__GLIBCXX__)
  std::printf("standard library: libstdc++\n");
#endif
  const Case cases[] = {
      {"draws", draws_checksum, 0x209a17c083461d7dull},
      {"human", human_checksum, 0xc9c1d4e68bce71e6ull},
      {"angle_noise", angle_noise_checksum, 0xe947bfe65d82bbbbull},
      {"closed_loop", closed_loop_checksum, 0x7374e8dad9b20c4full},
  };
  int mismatches = 0;
  for (const Case& c : cases) {
    const std::uint64_t value = c.compute();
    const bool ok = value == c.expected;
    if (!ok) ++mismatches;
    if (print_only) {
      std::printf("%-12s 0x%016llx\n", c.name, static_cast<unsigned long long>(value));
    } else {
      std::printf("%-12s 0x%016llx %s (expected 0x%016llx)\n", c.name,
                  static_cast<unsigned long long>(value), ok ? "ok" : "MISMATCH",
                  static_cast<unsigned long long>(c.expected));
    }
  }
  return print_only || mismatches == 0 ? 0 : 1;
}
