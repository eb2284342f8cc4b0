#include "seaforce/identification/simulated_log.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/simulated_sea.hpp"

namespace seaforce {

LoggedRun simulate_logged_run(const Scenario& scenario) {
  scenario.validate_or_throw();
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
  AnyController controller = make_controller(scenario.controller, scenario.sim.control_period());
  controller.reset();
  const std::size_t periods = scenario.sim.control_steps();
  LoggedRun log;
  for (std::vector<double>* column : {&log.t, &log.tau_m, &log.theta_m, &log.theta_h, &log.tau_d}) {
    column->reserve(periods);
  }
  for (std::size_t i = 0; i < periods; ++i) {
    const ReferenceSample r = reference.sample(sea.time());
    ControllerInput in = sea.measure();
    in.tau_d = r.tau_d;
    in.tau_d_dot = r.tau_d_dot;
    in.tau_d_ddot = r.tau_d_ddot;
    const double tau_m = controller.update(in).tau_m;
    log.t.push_back(sea.time());
    log.tau_m.push_back(tau_m);
    log.theta_m.push_back(in.theta_m);
    log.theta_h.push_back(in.theta_h);
    log.tau_d.push_back(r.tau_d);
    sea.step(tau_m);
  }
  return log;
}

namespace {
void append_number(std::string& line, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  line.append(buffer, result.ptr);
}
}  // namespace

void write_logged_run_csv(const std::filesystem::path& file, const LoggedRun& log) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  const bool reference = log.tau_d.size() == log.size();
  out << (reference ? "t,tau_m,theta_m,theta_h,tau_d\n" : "t,tau_m,theta_m,theta_h\n");
  std::string line;
  for (std::size_t i = 0; i < log.size(); ++i) {
    line.clear();
    append_number(line, log.t[i]);
    for (const double v : {log.tau_m[i], log.theta_m[i], log.theta_h[i]}) {
      line.push_back(',');
      append_number(line, v);
    }
    if (reference) {
      line.push_back(',');
      append_number(line, log.tau_d[i]);
    }
    line.push_back('\n');
    out << line;
  }
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

}  // namespace seaforce
