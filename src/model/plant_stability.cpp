#include "seaforce/model/plant_stability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <vector>

#include "seaforce/core/validation.hpp"
#include "seaforce/model/link_load.hpp"
#include "seaforce/model/sea_plant.hpp"

namespace seaforce {

namespace {

// Blends of a release ramp checked besides its ends: the modes move continuously with the
// blend, and these cover a ramp finely enough to find its fastest one.
constexpr int kRampBlends = 10;

struct LoadCase {
  LinkLoad load;
  bool motor_stuck = false;
  std::string name;
};

LinkLoad blended(const HumanParameters& p, double s) {
  return {(1.0 - s) * p.stiffness + s * p.released_stiffness,
          (1.0 - s) * p.damping + s * p.released_damping,
          (1.0 - s) * p.inertia + s * p.released_inertia, 0.0, 0.0};
}

// Every impedance the run can put on the link, named for the message.
std::vector<LoadCase> load_cases(const SeaParameters& plant, const HumanParameters& human,
                                 const ContactParameters& contact) {
  std::vector<std::pair<LinkLoad, std::string>> humans;
  if (human.schedule != HumanSchedule::kFree) humans.emplace_back(blended(human, 0.0), "held");
  if (human.schedule != HumanSchedule::kHeld) {
    humans.emplace_back(blended(human, 1.0), "released");
  }
  if (human.schedule == HumanSchedule::kHoldRelease && human.release_duration > 0.0) {
    for (int i = 1; i < kRampBlends; ++i) {
      const double s = static_cast<double>(i) / kRampBlends;
      humans.emplace_back(blended(human, s), "releasing (blend " + format_number(s) + ")");
    }
  }
  std::vector<LoadCase> cases;
  for (const auto& [load, name] : humans) {
    std::vector<std::pair<LinkLoad, std::string>> contacts = {{load, name + " human"}};
    if (contact.enabled) {
      contacts.emplace_back(combine(load, {contact.stiffness, contact.damping, 0.0, 0.0, 0.0}),
                            name + " human, contact pushing");
    }
    for (const auto& [total, label] : contacts) {
      cases.push_back({total, false, label});
      if (plant.motor_friction > 0.0) cases.push_back({total, true, label + ", motor stuck"});
    }
  }
  return cases;
}

Eigen::Vector4cd eigenvalues(const PlantMatrix& rows) {
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) a(i, j) = rows[i][j];
  }
  return Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
}

double rk4_amplification(std::complex<double> z) {
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

double exact_amplification(std::complex<double> z) { return std::exp(z.real()); }

// Four significant digits: enough to act on, short enough to read.
std::string rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

PlantStability plant_stability(const SeaParameters& plant, const HumanParameters& human,
                               const ContactParameters& contact, const PlantIntegration& sim) {
  std::vector<std::complex<double>> modes;
  PlantStability s;
  for (const LoadCase& c : load_cases(plant, human, contact)) {
    const Eigen::Vector4cd lambda = eigenvalues(plant_system_matrix(plant, c.load, c.motor_stuck));
    for (int i = 0; i < 4; ++i) {
      modes.push_back(lambda[i]);
      if (std::abs(lambda[i]) > std::abs(s.fastest_mode)) {
        s.fastest_mode = lambda[i];
        s.fastest_load = c.name;
      }
    }
  }
  const auto worst = [&](double h, bool rk4) {
    double amplification = 0.0;
    for (const std::complex<double> lambda : modes) {
      const std::complex<double> z = h * lambda;
      amplification = std::fmax(amplification, rk4 ? rk4_amplification(z) : exact_amplification(z));
    }
    return amplification;
  };
  s.amplification = worst(sim.substep(), sim.integrator == PlantIntegrator::kRk4);
  for (int n = 1; n <= PlantIntegration::kMaxSubsteps; ++n) {
    if (worst(sim.control_period / n, true) <= 1.0 + PlantStability::kTolerance) {
      s.rk4_substeps_needed = n;
      break;
    }
  }
  return s;
}

std::optional<std::string> integrator_stability_error(const SeaParameters& plant,
                                                      const HumanParameters& human,
                                                      const ContactParameters& contact,
                                                      const PlantIntegration& sim) {
  if (sim.engine != PlantEngineKind::kBuiltin) return std::nullopt;
  const PlantStability s = plant_stability(plant, human, contact, sim);
  if (s.stable()) return std::nullopt;
  const double rate = std::abs(s.fastest_mode);
  std::string message =
      "sim.plant_substeps = " + std::to_string(sim.substeps) + ": the " +
      (sim.integrator == PlantIntegrator::kRk4 ? "RK4" : "exact") +
      " plant integrator (sim.integrator) is unstable for this plant at the sub-step h = " +
      rounded(sim.substep()) + " s: its fastest mode, |lambda| = " + rounded(rate) + " 1/s (" +
      rounded(rate / (2.0 * kPi)) + " Hz, " + s.fastest_load + "), is amplified by " +
      rounded(s.amplification) + " per sub-step and the run would end in NaN; ";
  if (s.rk4_substeps_needed > 0) {
    message += "use sim.plant_substeps >= " + std::to_string(s.rk4_substeps_needed) +
               " or sim.integrator = exact";
  } else {
    message += "use sim.integrator = exact (RK4 would need more than " +
               std::to_string(PlantIntegration::kMaxSubsteps) + " sub-steps)";
  }
  return message + " (docs/model.md, Integration)";
}

}  // namespace seaforce
