// MuJoCo's soft contact standing in for the builtin unilateral spring-damper: placement of the
// obstacle, its calibrated stiffness, open-loop impacts and the closed-loop impact test of
// Fig. 14 on both engines.

#include "seaforce/mujoco/mujoco_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine_runs.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/model/builtin_plant_engine.hpp"
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

using testing::ConstantLoad;
using testing::EngineSample;
using testing::run_engine;

constexpr double kPeriod = 1.0 / 3000.0;
constexpr int kSubsteps = 4;

ContactParameters obstacle_at(double position, double side = 1.0) {
  ContactParameters c;
  c.enabled = true;
  c.position = position;
  c.side = side;
  return c;
}

SeaParameters frictionless() {
  SeaParameters p;
  p.motor_friction = 0.0;
  return p;
}

struct Impact {
  double peak_torque = 0.0;  // [Nm]
  double deepest = 0.0;      // largest penetration [rad]
  int periods_in_contact = 0;
};

Impact impact_of(const std::vector<EngineSample>& run, const ContactParameters& c) {
  Impact out;
  for (const EngineSample& s : run) {
    out.peak_torque = std::fmax(out.peak_torque, c.side * s.contact_torque);
    out.deepest = std::fmax(out.deepest, c.side * (s.state.theta_h - c.position));
    if (s.contact_torque != 0.0) ++out.periods_in_contact;
  }
  return out;
}

TEST(MujocoContact, ObstacleIsTurnedToTheContactPosition) {
  for (const ContactParameters& c :
       {obstacle_at(0.3), obstacle_at(0.8), obstacle_at(-0.4), obstacle_at(0.5, -1.0)}) {
    MujocoPlantEngine engine(SeaParameters{}, c, SimulationParameters{});
    EXPECT_NEAR(engine.contact_calibration().touch_angle, c.position, 1e-7) << c.position;
    // 2 mrad short of the body: free; 2 mrad into it: pushed back.
    engine.reset({c.position - 2e-3 * c.side, 0.0, c.position - 2e-3 * c.side, 0.0}, {});
    EXPECT_EQ(engine.contact_torque(), 0.0) << c.position;
    engine.reset({c.position + 2e-3 * c.side, 0.0, c.position + 2e-3 * c.side, 0.0}, {});
    EXPECT_GT(c.side * engine.contact_torque(), 0.0) << c.position;
  }
}

// A constant motor torque presses the link into the body: tau = k_contact p at rest. Measured:
// 30.01 Nm/rad at 0.1 Nm, 30.12 Nm/rad at 1 Nm (the distance is a sine of the angle).
TEST(MujocoContact, StaticPenetrationMatchesTheContactStiffness) {
  SeaParameters plant = frictionless();
  plant.link_viscous_friction = 0.05;  // settle within the 2 s
  plant.motor_viscous_friction = 0.01;
  const ContactParameters contact = obstacle_at(0.3);
  MujocoPlantEngine engine(plant, contact, SimulationParameters{});
  ConstantLoad load;
  for (double torque : {0.1, 1.0}) {
    const auto run = run_engine(engine, {0.3, 0.0, 0.3, 0.0}, load, 6000, kPeriod, kSubsteps,
                                [torque](double) { return torque; });
    const EngineSample& end = run.back();
    EXPECT_NEAR(end.contact_torque, torque, 1e-4 * torque);
    EXPECT_NEAR(end.state.theta_h - contact.position, torque / contact.stiffness,
                1e-2 * torque / contact.stiffness);
  }
}

// The link is thrown at the body with the spring untwisted and no torque: the peak contact
// torque, the depth and the duration of the impact match the builtin contact. Measured: peaks
// within 0.7 %, depths within 0.5 %, durations within one control period.
TEST(MujocoContact, ThrownLinkImpactMatchesBuiltinContact) {
  for (double damping : {0.02, 0.0}) {
    ContactParameters contact = obstacle_at(0.3);
    contact.damping = damping;
    BuiltinPlantEngine builtin(frictionless(), contact, PlantIntegrator::kRk4);
    MujocoPlantEngine mujoco(frictionless(), contact, SimulationParameters{});
    for (double inertia : {0.0, 0.0015}) {
      ConstantLoad hand(LinkLoad{0.0, 0.0, inertia, 0.0, 0.0});
      for (double speed : {2.0, 13.0}) {
        const SeaState start{0.29, speed, 0.29, speed};
        const auto zero = [](double) { return 0.0; };
        const Impact a =
            impact_of(run_engine(builtin, start, hand, 300, kPeriod, kSubsteps, zero), contact);
        const Impact b =
            impact_of(run_engine(mujoco, start, hand, 300, kPeriod, kSubsteps, zero), contact);
        const std::string where = "d " + std::to_string(damping) + ", J " +
                                  std::to_string(inertia) + ", v " + std::to_string(speed);
        ASSERT_GT(a.peak_torque, 0.0) << where;
        EXPECT_NEAR(b.peak_torque, a.peak_torque, 0.015 * a.peak_torque) << where;
        EXPECT_NEAR(b.deepest, a.deepest, 0.015 * a.deepest) << where;
        EXPECT_NEAR(b.periods_in_contact, a.periods_in_contact, 2) << where;
      }
    }
  }
}

TEST(MujocoContact, CalibrationKeepsTheInertiaInflationSmall) {
  const MujocoPlantEngine engine(SeaParameters{}, obstacle_at(0.3), SimulationParameters{});
  const MujocoContactCalibration& c = engine.contact_calibration();
  EXPECT_EQ(c.rows, 1);
  EXPECT_NEAR(c.inflation, kMujocoContactInflation, 1e-12);
  EXPECT_GT(c.impedance, 1e-4);
  EXPECT_LT(c.impedance, 0.01);
  // The pad's centre is 0.1 m out, its radius 0.01 m: lever sqrt(0.1^2 - 0.01^2) at the touch.
  EXPECT_NEAR(c.lever_arm, std::sqrt(0.01 - 1e-4), 1e-4);
  EXPECT_NEAR(c.effective_mass, kWoodLoadInertia / (c.lever_arm * c.lever_arm), 1e-3);
}

TEST(MujocoContact, DisabledContactLetsTheLinkThrough) {
  MujocoPlantEngine engine(frictionless(), ContactParameters{}, SimulationParameters{});
  ConstantLoad load;
  const auto run = run_engine(engine, {0.29, 13.0, 0.29, 13.0}, load, 60, kPeriod, kSubsteps,
                              [](double) { return 0.0; });
  EXPECT_GT(run.back().state.theta_h, 0.5);
  for (const EngineSample& s : run) EXPECT_EQ(s.contact_torque, 0.0);
}

TEST(MujocoContact, ContactWithoutAnObstacleIsRejected) {
  SimulationParameters sim;
  sim.mujoco_obstacle_geom = "";
  try {
    const MujocoPlantEngine engine(SeaParameters{}, obstacle_at(0.3), sim);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.mujoco_obstacle_geom"), std::string::npos);
  }
}

// The impact test of Fig. 14 in closed loop: the frame tracks the 4 Hz sine while a weak grip
// (0.5 Nm/rad) centres it, so it hits the body at 0.3 rad once per period. The steady peaks
// agree within 1 % (measured) and both engines show the paper's ordering: the adaptive law
// hits more softly than ILAR.
TEST(MujocoContact, ClosedLoopImpactPeaksMatchBuiltinEngine) {
  double steady_peak[2][2] = {};  // [controller][engine]
  int k = 0;
  for (ControllerKind kind : {ControllerKind::kAdaptive, ControllerKind::kIlar}) {
    std::vector<double> peaks[2];
    for (PlantEngineKind engine : {PlantEngineKind::kBuiltin, PlantEngineKind::kMujoco}) {
      Scenario scenario;
      scenario.controller.set_kind(kind);
      scenario.sim.engine = engine;
      scenario.human.schedule = HumanSchedule::kHeld;
      scenario.human.stiffness = 0.5;
      scenario.human.damping = 0.002;
      scenario.human.inertia = 0.0;
      scenario.contact = obstacle_at(0.3);
      const SimulationResult r = simulate(scenario);
      const auto t = r.trace.column("t");
      const auto contact = r.trace.column("tau_contact");
      std::vector<double>& out = peaks[engine == PlantEngineKind::kMujoco ? 1 : 0];
      for (int p = 0; p < 12; ++p) {
        double peak = 0.0;
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (t[i] >= 0.25 * p && t[i] < 0.25 * (p + 1)) peak = std::fmax(peak, contact[i]);
        }
        out.push_back(peak);
      }
    }
    for (int p = 0; p < 12; ++p) {
      ASSERT_GT(peaks[0][p], 0.0) << to_string(kind) << " period " << p;
      EXPECT_NEAR(peaks[1][p], peaks[0][p], 0.03 * peaks[0][p])
          << to_string(kind) << " period " << p;
    }
    for (int e = 0; e < 2; ++e) {
      for (int p = 4; p < 12; ++p) steady_peak[k][e] += peaks[e][p] / 8.0;
    }
    EXPECT_NEAR(steady_peak[k][1], steady_peak[k][0], 0.01 * steady_peak[k][0]) << to_string(kind);
    ++k;
  }
  for (int e = 0; e < 2; ++e) EXPECT_LT(steady_peak[0][e], steady_peak[1][e]);
}

}  // namespace
}  // namespace seaforce
