// A user's program built against the installed package. It uses every exported library:
//   1. seaforce::seaforce  one ILAR update against the law (tau_s = tau_d at rest: tau_m = tau_d)
//   2. seaforce::config    loads the YAML scenario given as argv[1]
//   3. seaforce::seaforce  simulates it: the held-frame sine (0.2 Nm) is tracked to within
//                          50 mNm RMS after its first period (28 mNm when this was written)
//   4. seaforce::io        writes the trace as CSV (to memory) and checks its header
//   5. seaforce::rt        runs the real-time loop against the simulated backend for 0.2 s
//                          (600 periods): no fault, the controller active, the error below
//                          half the reference's RMS
//   6. seaforce::mujoco    (when the package has it) registers the engine and simulates the
//                          scenario on MuJoCo
// Exits 0 when every check holds, else prints the failed one and exits 1.
#include <cmath>
#include <cstdio>
#include <seaforce/analysis/metrics.hpp>
#include <seaforce/config/scenario_yaml.hpp>
#include <seaforce/control/any_controller.hpp>
#include <seaforce/control/integral_sliding_mode_controller.hpp>
#include <seaforce/io/trace_writer.hpp>
#include <seaforce/rt/runner.hpp>
#include <seaforce/rt/sim_actuator.hpp>
#include <seaforce/sim/closed_loop.hpp>
#include <sstream>
#include <string>

#include "consumer_check.hpp"
#ifdef CONSUMER_WITH_MUJOCO
#include <seaforce/mujoco/mujoco_plant_engine.hpp>
#endif

namespace {

using consumer::check;

// After the first reference period, so that the start of the integral surface is left out.
double tracking_rms(const seaforce::SimulationResult& r) {
  const seaforce::ErrorSummary e =
      seaforce::error_summary(r.trace.column("t"), r.trace.column("tau_d"), r.trace.column("tau_s"),
                              seaforce::TimeWindow{0.25, 0.5});
  return e.rms;
}

void ilar_update() {
  seaforce::IntegralSlidingModeController ilar;
  seaforce::IntegralSlidingModeController::Parameters p;
  p.boundary = seaforce::BoundaryKind::kLinearResonator;
  ilar.configure(p, 1.0 / 3000.0);
  const double k = p.nominal.spring_stiffness;
  seaforce::ControllerInput in;
  in.tau_d = 0.1;
  in.theta_m = 0.1 / k;  // tau_s = k (theta_m - theta_h) = tau_d
  const seaforce::ControllerOutput out = ilar.update(in);
  std::printf("ILAR at rest: tau_m = %.6f Nm\n", out.tau_m);
  check(std::abs(out.tau_m - in.tau_d) < 1e-9, "ILAR's command at rest is the feed-forward tau_d");
}

void realtime_loop(const seaforce::Scenario& scenario) {
  using namespace seaforce::rt;
  SimActuator hardware(scenario, {});
  SupervisorConfig supervisor = supervisor_config_for(scenario, hardware.encoders());
  // Without a real-time kernel a loaded machine wakes up milliseconds late now and then: the
  // watchdog must not end this run (it is tested in the suite).
  supervisor.watchdog_timeout = 1.0;
  supervisor.overrun_limit = 1'000'000;
  supervisor.clean_samples = 30;
  RunnerOptions options;
  options.duration = 0.2;
  const double dt = scenario.sim.control_period();
  Runner<seaforce::AnyController> runner(
      hardware, scenario, supervisor,
      [dt](const seaforce::ControllerConfig& c) { return seaforce::make_controller(c, dt); },
      options);
  const RunReport report = runner.run();
  std::printf("real-time loop: %llu periods (%llu active), RMS error %.4f Nm, max %.4f Nm\n",
              static_cast<unsigned long long>(report.cycles),
              static_cast<unsigned long long>(report.active_cycles), report.rms_error,
              report.max_abs_error);
  check(report.cycles + report.skipped_periods == 600, "every period of 0.2 s run or skipped");
  check(!report.first_fault.has_value() && report.fault_periods == 0, "no fault");
  check(report.final_state == SupervisorState::kActive, "the supervisor ends active");
  check(report.active_cycles > report.cycles / 2, "the controller ran most periods");
  // Zero torque would leave the whole reference as error, RMS 0.2 / sqrt(2) = 141 mNm; the
  // first 0.2 s include the activation and the surface's start (46 mNm when this was written).
  check(report.rms_error < 0.07, "the loop's RMS tracking error is below half the reference's");
  check(!hardware.enabled(), "the power stage is off after the run");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO.yaml\n");
    return 2;
  }
  ilar_update();

  const seaforce::Scenario scenario = seaforce::load_scenario(argv[1]);
  check(scenario.controller.kind() == seaforce::ControllerKind::kIla, "the scenario asks for ILA");
  const seaforce::SimulationResult result = seaforce::simulate(scenario);
  std::printf("simulated %zu periods, RMS tracking error %.5f Nm\n", result.trace.size(),
              tracking_rms(result));
  check(result.trace.size() == 1500, "0.5 s at 3 kHz is 1500 periods");
  check(tracking_rms(result) < 0.05, "the simulated RMS tracking error is below 50 mNm");

  std::ostringstream csv;
  seaforce::io::write_trace_csv(csv, result.trace);
  check(csv.str().find("tau_s") != std::string::npos, "the CSV trace names the tau_s column");

  realtime_loop(scenario);

#ifdef CONSUMER_WITH_MUJOCO
  seaforce::register_mujoco_plant_engine();
  seaforce::Scenario on_mujoco = scenario;
  on_mujoco.sim.engine = seaforce::PlantEngineKind::kMujoco;
  const seaforce::SimulationResult mujoco = seaforce::simulate(on_mujoco);
  std::printf("MuJoCo: RMS tracking error %.5f Nm\n", tracking_rms(mujoco));
  check(tracking_rms(mujoco) < 0.05, "on MuJoCo too, the RMS tracking error is below 50 mNm");
#endif
  return consumer::exit_code();
}
