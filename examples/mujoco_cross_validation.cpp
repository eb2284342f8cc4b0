// Cross-validation of the MuJoCo plant engine against seaforce's builtin plant: prints the
// numbers quoted in docs/mujoco.md (free response, closed-loop tracking of the paper's 4 Hz
// hold-and-release run, impacts on the semi-rigid body, the contact calibration).
//
//   build-*/src/mujoco/seaforce_mujoco_cross_validation

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/model/builtin_plant_engine.hpp"
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using namespace seaforce;

class ConstantLoad final : public LinkLoadSource {
 public:
  explicit ConstantLoad(const LinkLoad& load = {}) : load_(load) {}
  LinkLoad load(double, const SeaState&) noexcept override { return load_; }

 private:
  LinkLoad load_;
};

struct Sample {
  double t;
  SeaState x;
  double tau_s;
  double contact;
};

template <class Torque>
std::vector<Sample> run(PlantEngine& engine, const SeaState& start, LinkLoadSource& load,
                        int periods, Torque torque) {
  const double period = 1.0 / 3000.0;
  std::vector<Sample> out;
  engine.reset(start, load.load(0.0, start));
  for (int i = 0; i <= periods; ++i) {
    const double t = i * period;
    out.push_back({t, engine.state(), engine.spring_torque(), engine.contact_torque()});
    if (i < periods) engine.advance(torque(t), t, period, 4, load);
  }
  return out;
}

double zero(double) { return 0.0; }

// Frequency from upward zero crossings of tau_s, and the largest |tau_s| of the last cycle.
void oscillation(const std::vector<Sample>& s, double& frequency, double& last_amplitude) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i - 1].tau_s < 0.0 && s[i].tau_s >= 0.0) {
      crossings.push_back(s[i - 1].t + (s[i].t - s[i - 1].t) * (-s[i - 1].tau_s) /
                                           (s[i].tau_s - s[i - 1].tau_s));
    }
  }
  frequency = static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  last_amplitude = 0.0;
  for (const Sample& x : s) {
    if (x.t >= crossings[crossings.size() - 2] && x.t < crossings.back()) {
      last_amplitude = std::max(last_amplitude, std::fabs(x.tau_s));
    }
  }
}

void free_response() {
  std::printf("Free response from a 0.3 rad twist (1 s, 3 kHz x 4 sub-steps)\n");
  for (double friction : {0.0, 0.1}) {
    SeaParameters plant;
    plant.motor_friction = friction;
    BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
    MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
    ConstantLoad none;
    const auto a = run(builtin, {0.3, 0.0, 0.0, 0.0}, none, 3000, zero);
    const auto b = run(mujoco, {0.3, 0.0, 0.0, 0.0}, none, 3000, zero);
    double fa, fb, aa, ab;
    oscillation(a, fa, aa);
    oscillation(b, fb, ab);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::fabs(a[i].tau_s - b[i].tau_s));
      scale = std::max(scale, std::fabs(a[i].tau_s));
    }
    std::printf(
        "  Coulomb %.1f Nm: f builtin %.5f Hz, mujoco %.5f Hz (analytic %.5f); last-cycle "
        "|tau_s| %.5f / %.5f Nm; max |d tau_s| %.2e Nm (%.3f %% of %.3f); rest theta_m "
        "%.5f / %.5f rad\n",
        friction, fa, fb,
        std::sqrt(plant.spring_stiffness * (1.0 / plant.motor_inertia + 1.0 / plant.link_inertia)) /
            (2.0 * kPi),
        aa, ab, worst, 100.0 * worst / scale, scale, a.back().x.theta_m, b.back().x.theta_m);
  }
}

void closed_loop() {
  std::printf("\nClosed loop, 4 Hz 0.2 Nm, held until 1.4 s: per-period RMS error [mNm]\n");
  std::printf("  %-9s %-28s %-28s %s\n", "law", "held 0.25-1.25 s (b / m)", "released 1.5-3 s",
              "worst period |d|/builtin");
  for (ControllerKind kind :
       {ControllerKind::kIsm, ControllerKind::kIla, ControllerKind::kIlar, ControllerKind::kPid,
        ControllerKind::kStw, ControllerKind::kPd, ControllerKind::kAdaptive}) {
    PeriodicErrorStatistics stats[2][2];  // [engine][window]
    for (int e = 0; e < 2; ++e) {
      Scenario s;
      s.controller.set_kind(kind);
      s.sim.engine = e == 0 ? PlantEngineKind::kBuiltin : PlantEngineKind::kMujoco;
      const SimulationResult r = simulate(s);
      const TimeWindow windows[2] = {{0.25, 1.25}, {1.5, 3.0}};
      for (int w = 0; w < 2; ++w) {
        stats[e][w] = periodic_error_statistics(r.trace.column("t"), r.trace.column("tau_d"),
                                                r.trace.column("tau_s"), 4.0, windows[w]);
      }
    }
    double worst = 0.0;
    for (int w = 0; w < 2; ++w) {
      for (std::size_t p = 0; p < stats[0][w].periods; ++p) {
        worst = std::max(worst,
                         std::fabs(stats[1][w].rms[p] - stats[0][w].rms[p]) / stats[0][w].rms[p]);
      }
    }
    std::printf("  %-9s %6.3f / %6.3f (+-%.3f)     %6.3f / %6.3f (+-%.3f)     %.2f %%\n",
                std::string(to_string(kind)).c_str(), 1e3 * stats[0][0].rms_mean,
                1e3 * stats[1][0].rms_mean, 1e3 * stats[0][0].rms_std, 1e3 * stats[0][1].rms_mean,
                1e3 * stats[1][1].rms_mean, 1e3 * stats[0][1].rms_std, 100.0 * worst);
  }
}

void impacts() {
  std::printf("\nContact at 0.3 rad, 30 Nm/rad, 0.02 Nm s/rad\n");
  ContactParameters contact;
  contact.enabled = true;
  contact.position = 0.3;
  SeaParameters plant;
  plant.motor_friction = 0.0;
  const MujocoPlantEngine probe(plant, contact, SimulationParameters{});
  const MujocoContactCalibration& c = probe.contact_calibration();
  std::printf(
      "  calibration: touch %.7f rad, lever %.5f m, m_e %.5f kg, m~ %.5f kg, I %.3e, eps %.4f, "
      "solref (%.2f, %.4f)\n",
      c.touch_angle, c.lever_arm, c.effective_mass, c.approximate_mass, c.impedance, c.inflation,
      c.solref[0], c.solref[1]);
  {
    // Static stiffness: a constant motor torque presses the link into the body until it rests.
    SeaParameters pressing = plant;
    pressing.link_viscous_friction = 0.05;
    pressing.motor_viscous_friction = 0.01;
    MujocoPlantEngine engine(pressing, contact, SimulationParameters{});
    ConstantLoad none;
    for (double torque : {0.1, 1.0}) {
      const auto end =
          run(engine, {0.3, 0.0, 0.3, 0.0}, none, 6000, [torque](double) { return torque; }).back();
      std::printf("  pressed with %.1f Nm: contact %.5f Nm, depth %.6f rad, k_static %.4f Nm/rad\n",
                  torque, end.contact, end.x.theta_h - 0.3, end.contact / (end.x.theta_h - 0.3));
    }
  }
  for (double inertia : {0.0, 0.0015}) {
    for (double speed : {2.0, 13.0}) {
      BuiltinPlantEngine builtin(plant, contact, PlantIntegrator::kRk4);
      MujocoPlantEngine mujoco(plant, contact, SimulationParameters{});
      ConstantLoad hand(LinkLoad{0.0, 0.0, inertia, 0.0, 0.0});
      const SeaState start{0.29, speed, 0.29, speed};
      double peak[2] = {0.0, 0.0}, depth[2] = {0.0, 0.0};
      int duration[2] = {0, 0};
      PlantEngine* engines[2] = {&builtin, &mujoco};
      for (int e = 0; e < 2; ++e) {
        for (const Sample& s : run(*engines[e], start, hand, 300, zero)) {
          peak[e] = std::max(peak[e], s.contact);
          depth[e] = std::max(depth[e], s.x.theta_h - 0.3);
          duration[e] += s.contact != 0.0;
        }
      }
      std::printf(
          "  thrown at %4.1f rad/s, hand J %.4f: peak %.4f / %.4f Nm (%+.2f %%), depth %.5f / "
          "%.5f rad, %d / %d periods in contact\n",
          speed, inertia, peak[0], peak[1], 100.0 * (peak[1] - peak[0]) / peak[0], depth[0],
          depth[1], duration[0], duration[1]);
    }
  }
  for (ControllerKind kind : {ControllerKind::kAdaptive, ControllerKind::kIlar}) {
    double steady[2] = {0.0, 0.0};
    double worst = 0.0;
    std::vector<double> peaks[2];
    for (int e = 0; e < 2; ++e) {
      Scenario s;
      s.controller.set_kind(kind);
      s.sim.engine = e == 0 ? PlantEngineKind::kBuiltin : PlantEngineKind::kMujoco;
      s.human.schedule = HumanSchedule::kHeld;
      s.human.stiffness = 0.5;
      s.human.damping = 0.002;
      s.human.inertia = 0.0;
      s.contact = contact;
      const SimulationResult r = simulate(s);
      const auto t = r.trace.column("t");
      const auto tau = r.trace.column("tau_contact");
      for (int p = 0; p < 12; ++p) {
        double peak = 0.0;
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (t[i] >= 0.25 * p && t[i] < 0.25 * (p + 1)) peak = std::max(peak, tau[i]);
        }
        peaks[e].push_back(peak);
        if (p >= 4) steady[e] += peak / 8.0;
      }
    }
    for (int p = 0; p < 12; ++p) {
      worst = std::max(worst, std::fabs(peaks[1][p] - peaks[0][p]) / peaks[0][p]);
    }
    std::printf(
        "  closed loop %-8s: steady peak contact torque %.4f / %.4f Nm (%+.2f %%), worst "
        "period %.2f %%\n",
        std::string(to_string(kind)).c_str(), steady[0], steady[1],
        100.0 * (steady[1] - steady[0]) / steady[0], 100.0 * worst);
  }
}

// ISM's chattering against the integrator: sea_wood.xml as shipped (RK4) and a copy with
// semi-implicit Euler, at 4 and 64 sub-steps per control period.
void integrator_study() {
  std::ifstream in(resolve_mjcf_path("", "sim.mujoco_model"));
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string rk4 = "integrator=\"RK4\"";
  xml.replace(xml.find(rk4), rk4.size(), "integrator=\"Euler\"");
  const std::filesystem::path euler =
      std::filesystem::temp_directory_path() / "seaforce_sea_wood_euler.xml";
  std::ofstream(euler) << xml;

  std::printf("\nISM against the integrator: mean per-period RMS error [mNm], held / released\n");
  for (int substeps : {4, 64}) {
    std::printf("  %2d sub-steps:", substeps);
    for (int variant = 0; variant < 3; ++variant) {
      Scenario s;
      s.controller.set_kind(ControllerKind::kIsm);
      s.sim.plant_substeps = substeps;
      s.sim.engine = variant == 0 ? PlantEngineKind::kBuiltin : PlantEngineKind::kMujoco;
      if (variant == 2) s.sim.mujoco_model = euler.string();
      const SimulationResult r = simulate(s);
      const auto held = periodic_error_statistics(r.trace.column("t"), r.trace.column("tau_d"),
                                                  r.trace.column("tau_s"), 4.0, {0.25, 1.25});
      const auto released = periodic_error_statistics(r.trace.column("t"), r.trace.column("tau_d"),
                                                      r.trace.column("tau_s"), 4.0, {1.5, 3.0});
      const char* names[3] = {"builtin RK4", "MuJoCo RK4", "MuJoCo Euler"};
      std::printf("  %s %.3f / %.3f", names[variant], 1e3 * held.rms_mean, 1e3 * released.rms_mean);
    }
    std::printf("\n");
  }
  std::filesystem::remove(euler);
}

}  // namespace

int main() {
  register_mujoco_plant_engine();  // simulate() honours sim.engine = mujoco
  std::printf("builtin / mujoco (%s)\n\n", resolve_mjcf_path("", "sim.mujoco_model").c_str());
  free_response();
  closed_loop();
  impacts();
  integrator_study();
  return 0;
}
