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

}  // namespace seaforce
