#include "seaforce/model/builtin_plant_engine.hpp"

namespace seaforce {

BuiltinPlantEngine::BuiltinPlantEngine(const SeaParameters& plant, const ContactParameters& contact,
                                       PlantIntegrator integrator)
    : plant_(plant, integrator), contact_(contact) {}

void BuiltinPlantEngine::reset(const SeaState& state, const LinkLoad& initial_load) noexcept {
  human_load_ = initial_load;
  plant_.reset(state,
               contact_.enabled() ? combine(initial_load, contact_.load(state)) : initial_load);
}

// tau_human = tau_load of the human's part, with its inertia's reaction J theta_h''.
double BuiltinPlantEngine::human_torque() const noexcept {
  const SeaState& s = plant_.state();
  return human_load_.torque_at(s.theta_h, s.omega_h) +
         human_load_.inertia * plant_.link_acceleration();
}

}  // namespace seaforce
