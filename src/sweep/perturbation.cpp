#include "seaforce/sweep/perturbation.hpp"

#include <charconv>
#include <cmath>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/portable_random.hpp"

namespace seaforce {
namespace {

[[noreturn]] void fail(std::string_view spec, const std::string& message) {
  throw ConfigError("--perturb '" + std::string(spec) + "': " + message);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view to_string(PerturbationDistribution d) noexcept {
  return d == PerturbationDistribution::kNormal ? "normal" : "uniform";
}

PerturbationDistribution parse_distribution(std::string_view name) {
  if (name == "uniform") return PerturbationDistribution::kUniform;
  if (name == "normal") return PerturbationDistribution::kNormal;
  throw ConfigError("--distribution '" + std::string(name) + "': expected uniform or normal");
}

Perturbation parse_perturbation(std::string_view spec) {
  Perturbation p;
  p.spec = std::string(spec);
  const std::size_t equals = spec.find('=');
  if (equals == std::string_view::npos)
    fail(spec, "expected dotted.key=REL%, e.g. plant.spring_stiffness=5%");
  p.key = std::string(trim(spec.substr(0, equals)));
  if (p.key.empty()) fail(spec, "the key before '=' is empty: expected dotted.key=REL%");
  const FieldInfo* field = find_field(p.key);
  if (field == nullptr) fail(spec, unknown_key_message(p.key));
  if (field->type != FieldType::kNumber && field->type != FieldType::kNumberOrAuto) {
    fail(spec, p.key + " is not a real number (it is " + std::string(to_string(field->type)) +
                   "): only real-valued fields can be perturbed");
  }
  std::string_view size = trim(spec.substr(equals + 1));
  if (size.empty() || size.back() != '%') {
    fail(spec, "the size '" + std::string(size) + "' must be a percentage, e.g. 5%");
  }
  size.remove_suffix(1);
  size = trim(size);
  double percent = 0.0;
  const auto [end, error] = std::from_chars(size.data(), size.data() + size.size(), percent);
  if (size.empty() || error != std::errc() || end != size.data() + size.size() ||
      !std::isfinite(percent)) {
    fail(spec, "the size '" + std::string(size) + "%' is not a number followed by %");
  }
  if (!(percent > 0.0 && percent < 100.0)) {
    fail(spec, "the size " + std::string(size) + "% is out of range: allowed (0, 100)%");
  }
  p.relative = percent / 100.0;
  return p;
}

double perturbation_factor(std::uint64_t seed, std::size_t sample, const Perturbation& p,
                           PerturbationDistribution distribution) noexcept {
  // A draw depends on the field's name, not on its place on the command line.
  const std::uint64_t field = fnv1a_64(p.key);
  const auto draw = [&](std::uint64_t k) { return keyed_uniform(seed, sample, field, k); };
  if (distribution == PerturbationDistribution::kUniform) {
    return 1.0 + p.relative * (2.0 * draw(0) - 1.0);
  }
  // Box-Muller on successive pairs of draws; the chance of 64 redraws in a row is nil (0.27 %
  // each), and the bound keeps the loop finite whatever happens.
  for (std::uint64_t pair = 0; pair < 64; ++pair) {
    const double z = box_muller(1.0 - draw(2 * pair), draw(2 * pair + 1)).first;
    if (std::abs(z) <= kNormalTruncation) return 1.0 + p.relative * z;
  }
  return 1.0;
}

}  // namespace seaforce
