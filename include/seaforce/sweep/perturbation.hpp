#pragma once
/// Monte Carlo model mismatch for `seaforce sweep --monte-carlo N --perturb dotted.key=REL%`:
/// each sample multiplies the field by a random factor around 1, on a scenario whose controller
/// nominal model is already resolved, so the controller keeps its nominal belief while the plant
/// changes.
///
/// Factors (r = REL / 100):
///   uniform: 1 + r (2u - 1), u uniform in [0, 1)          -> within [1 - r, 1 + r)
///   normal:  1 + r z, z standard normal truncated to |z| <= 3 (redrawn beyond)
/// Each draw is keyed_uniform(seed, sample, FNV-1a of the field's name, draw number) and the
/// normal is Box-Muller (core/portable_random.hpp: the same on every standard library), so the
/// value a sample gets for a field depends on nothing else: not on the thread that runs it, the
/// controllers listed, the other --perturb options or their order. Sample k therefore gives every
/// controller (and every grid point) the same perturbed plant, which makes their comparison
/// paired.
///
///   Perturbation p = parse_perturbation("plant.spring_stiffness=5%");
///   double f = perturbation_factor(seed, sample, p, PerturbationDistribution::kUniform);

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace seaforce {

enum class PerturbationDistribution : std::uint8_t { kUniform, kNormal };

/// "uniform" / "normal"; parse throws ConfigError naming the option for anything else.
[[nodiscard]] std::string_view to_string(PerturbationDistribution d) noexcept;
[[nodiscard]] PerturbationDistribution parse_distribution(std::string_view name);

/// Normal draws beyond this many standard deviations are redrawn.
inline constexpr double kNormalTruncation = 3.0;

struct Perturbation {
  std::string spec;       ///< the --perturb text, for messages
  std::string key;        ///< a real-valued field (field_table.hpp)
  double relative = 0.0;  ///< r: REL / 100, 0 < r < 1 [-]
};

/// Parses and checks one --perturb. Throws ConfigError naming it: unknown key, a field that is
/// not a real number, a size that is not a percentage in (0, 100).
[[nodiscard]] Perturbation parse_perturbation(std::string_view spec);

/// The factor of sample `sample` for this perturbation (see above).
[[nodiscard]] double perturbation_factor(std::uint64_t seed, std::size_t sample,
                                         const Perturbation& perturbation,
                                         PerturbationDistribution distribution) noexcept;

}  // namespace seaforce
