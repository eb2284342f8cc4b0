// The shipped MJCF models on their own (MuJoCo only, no seaforce engine): they load, they hold
// Table 1, and their free oscillation has the two-mass frequency sqrt(k (1/Jm + 1/Jl)).

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/sea_parameters.hpp"
#include "seaforce/mujoco/mujoco_model.hpp"

namespace seaforce {
namespace {

struct FreeOscillation {
  double frequency;        // [Hz], from upward zero crossings of the spring twist
  double first_amplitude;  // [rad], largest twist in the first period
  double last_amplitude;   // [rad], largest twist in the last full period
};

// Releases the rotor from a twist with everything dissipative switched off and counts periods.
FreeOscillation free_oscillation(const std::string& file, int motor_dof, int link_dof, double twist,
                                 int periods) {
  MjModelPtr model = load_mjcf(resolve_mjcf_path(file, "model"), "model");
  MjDataPtr data = make_data(*model);
  mjModel& m = *model;
  mjData& d = *data;
  for (int i = 0; i < m.nv; ++i) {
    m.dof_damping[i] = 0.0;
    m.dof_frictionloss[i] = 0.0;
  }
  m.opt.disableflags |= mjDSBL_CONTACT | mjDSBL_GRAVITY;
  // Twist the spring: turn the rotor against the link, or bend the relative spring hinge.
  if (link_dof >= 0) {
    d.qpos[motor_dof] = twist;
  } else {
    d.qpos[1] = -twist;
  }
  double previous = twist;
  double first_crossing = -1.0;
  double last_crossing = -1.0;
  int crossings = 0;
  double peak = 0.0;
  FreeOscillation out{0.0, 0.0, 0.0};
  while (crossings <= periods && d.time < 10.0) {
    mj_step(&m, &d);
    // Twist across the spring: absolute hinges in sea_*.xml, a relative one in the exoskeleton.
    const double value = link_dof >= 0 ? d.qpos[motor_dof] - d.qpos[link_dof] : -d.qpos[1];
    peak = std::fmax(peak, std::fabs(value));
    if (previous < 0.0 && value >= 0.0) {
      last_crossing = d.time;
      if (first_crossing < 0.0) first_crossing = d.time;
      if (crossings == 1) out.first_amplitude = peak;
      out.last_amplitude = peak;
      peak = 0.0;
      ++crossings;
    }
    previous = value;
  }
  out.frequency = (crossings - 1) / (last_crossing - first_crossing);
  return out;
}

double two_mass_frequency(double k, double jm, double jl) {
  return std::sqrt(k * (1.0 / jm + 1.0 / jl)) / (2.0 * kPi);
}

TEST(MujocoModels, ShippedModelsLoadWithTheirNamedElements) {
  for (const char* file : {"sea_wood.xml", "sea_metal.xml"}) {
    MjModelPtr model = load_mjcf(resolve_mjcf_path(file, "model"), "model");
    ASSERT_NE(model, nullptr) << file;
    EXPECT_EQ(model->nv, 2) << file;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_JOINT, "motor"), 0) << file;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_JOINT, "link"), 0) << file;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_TENDON, "spring"), 0) << file;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, "hand"), 0) << file;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "obstacle"), 0) << file;
  }
}

TEST(MujocoModels, ShippedModelsHoldTableOneInertiasAndStiffness) {
  struct Case {
    const char* file;
    double link_inertia;
  };
  for (const Case& c :
       {Case{"sea_wood.xml", kWoodLoadInertia}, Case{"sea_metal.xml", kMetalLoadInertia}}) {
    MjModelPtr model = load_mjcf(resolve_mjcf_path(c.file, "model"), "model");
    MjDataPtr data = make_data(*model);
    mj_forward(model.get(), data.get());
    double full[4];
    mj_fullM(model.get(), full, data->qM);
    const SeaParameters table1;
    EXPECT_NEAR(full[0], table1.motor_inertia, 1e-12) << c.file;
    // The hand's 1e-6 kg at 0.08 m adds 6.4e-9 kg m^2.
    EXPECT_NEAR(full[3], c.link_inertia, 1e-8) << c.file;
    EXPECT_EQ(full[1], 0.0) << c.file;
    EXPECT_DOUBLE_EQ(model->tendon_stiffness[0], table1.spring_stiffness) << c.file;
  }
}

TEST(MujocoModels, WoodFrameOscillatesAtTheTwoMassFrequency) {
  const FreeOscillation f = free_oscillation("sea_wood.xml", 0, 1, 0.1, 20);
  const double expected = two_mass_frequency(1.040, 0.00041, kWoodLoadInertia + 6.4e-9);
  // 13.02 Hz; one 83 us step of crossing time over 20 periods (1.5 s) is 6e-5 relative.
  EXPECT_NEAR(f.frequency, expected, 1e-4 * expected);
  // RK4's numerical damping at omega h = 0.007 is far below this.
  EXPECT_NEAR(f.last_amplitude, f.first_amplitude, 1e-3 * f.first_amplitude);
}

TEST(MujocoModels, MetalSupportOscillatesAtTheTwoMassFrequency) {
  const FreeOscillation f = free_oscillation("sea_metal.xml", 0, 1, 0.1, 20);
  const double expected = two_mass_frequency(1.040, 0.00041, kMetalLoadInertia + 6.4e-9);
  EXPECT_NEAR(f.frequency, expected, 1e-4 * expected);
  EXPECT_NEAR(f.last_amplitude, f.first_amplitude, 1e-3 * f.first_amplitude);
}

TEST(MujocoModels, ExoskeletonKneeOscillatesAtTheTwoMassFrequency) {
  // Relative coordinates: the spring hinge's angle is the twist; gravity off for the check.
  const FreeOscillation f = free_oscillation("exoskeleton_knee.xml", 0, -1, 0.05, 20);
  const double expected = two_mass_frequency(100.0, 0.001 + 0.0099, 0.045 + 3.2 * 0.24 * 0.24);
  EXPECT_NEAR(f.frequency, expected, 1e-4 * expected);
}

}  // namespace
}  // namespace seaforce
