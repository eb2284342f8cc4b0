// Every test of this program may run alone (CTest runs each in its own process) and may build
// the engine from a scenario (sim.engine = mujoco), so the engine is registered once before any
// test runs, as a program linking seaforce_mujoco does at start.

#include <gtest/gtest.h>

#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#include "seaforce/sim/plant_engine_factory.hpp"

namespace seaforce {
namespace {

class RegisterMujocoEngine final : public ::testing::Environment {
 public:
  void SetUp() override { register_mujoco_plant_engine(); }
};

[[maybe_unused]] ::testing::Environment* const kRegistration =
    ::testing::AddGlobalTestEnvironment(new RegisterMujocoEngine);

TEST(MujocoEngineRegistration, IsInPlaceBeforeAnyTest) {
  EXPECT_NE(registered_plant_engine_factory(PlantEngineKind::kMujoco), nullptr);
}

}  // namespace
}  // namespace seaforce
