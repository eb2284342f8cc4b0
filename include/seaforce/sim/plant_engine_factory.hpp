#pragma once
/// Where another library's plant engine registers itself for SimulatedSea(scenario): the engine
/// interface is the model's (model/plant_engine.hpp), but building one from a whole scenario is
/// the simulator's business, so the registry lives here, above model/.

#include <atomic>
#include <memory>

#include "seaforce/model/plant_engine.hpp"
#include "seaforce/model/plant_integration.hpp"

namespace seaforce {

struct Scenario;

/// Builds an engine of another library for a scenario (throws ConfigError). The core library
/// cannot depend on such a library, so that library registers its factory here: a program linking
/// seaforce_mujoco calls register_mujoco_plant_engine(), and SimulatedSea(scenario) then honours
/// sim.engine = mujoco.
using PlantEngineFactory = std::unique_ptr<PlantEngine> (*)(const Scenario& scenario);

namespace detail {
inline std::atomic<PlantEngineFactory>& plant_engine_factory_slot(PlantEngineKind kind) noexcept {
  static std::atomic<PlantEngineFactory> slots[2] = {nullptr, nullptr};
  return slots[kind == PlantEngineKind::kMujoco ? 1 : 0];
}
}  // namespace detail

/// Sets (or, with nullptr, clears) the factory of an engine kind other than kBuiltin.
inline void register_plant_engine_factory(PlantEngineKind kind,
                                          PlantEngineFactory factory) noexcept {
  if (kind != PlantEngineKind::kBuiltin) detail::plant_engine_factory_slot(kind).store(factory);
}
/// The registered factory, or nullptr when no library provides that engine in this program.
[[nodiscard]] inline PlantEngineFactory registered_plant_engine_factory(
    PlantEngineKind kind) noexcept {
  return kind == PlantEngineKind::kBuiltin ? nullptr
                                           : detail::plant_engine_factory_slot(kind).load();
}

}  // namespace seaforce
