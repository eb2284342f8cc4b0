/// Identification from Python (seaforce/identification/): fitting plant.* and human.* fields to a
/// logged run, and the logged run a simulation of the hardware would record. The log is a dict of
/// numpy arrays under the column names of logged_run_columns() (t or time, tau_m or
/// tau_command, theta_m, theta_h, optionally tau_d), or a CSV file of them.
/// python/seaforce/identification.py builds seaforce.identify() on these.
///
///   log = seaforce._seaforce.simulate_logged_run(truth)         # quantised, noisy angles
///   r = seaforce._seaforce.identify(start, log, ["plant.spring_stiffness=0.3:3"])

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/identification/identification.hpp"
#include "seaforce/identification/logged_run.hpp"
#include "seaforce/identification/simulated_log.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

py::array_t<double> numbers(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict log_dict(const LoggedRun& run) {
  py::dict out;
  const auto columns = logged_run_columns();
  for (std::size_t q = 0; q < columns.size(); ++q) {
    const std::vector<double>& column = logged_quantity(run, q);
    if (!columns[q].required && column.empty()) continue;
    out[py::str(std::string(columns[q].quantity))] = numbers(column);
  }
  return out;
}

// A log from a mapping of columns, each quantity under the first of its names that the mapping
// has (as read_logged_run_csv() does with a header), or from a CSV file.
LoggedRun log_from(const py::object& trace) {
  if (py::isinstance<py::str>(trace) || py::hasattr(trace, "__fspath__")) {
    const py::object path = py::module_::import("os").attr("fspath")(trace);
    return read_logged_run_csv(path.cast<std::string>());
  }
  if (!py::hasattr(trace, "keys") || !py::hasattr(trace, "__getitem__")) {
    throw py::type_error("trace: expected a path to a CSV log or a mapping of its columns");
  }
  LoggedRun run;
  const auto columns = logged_run_columns();
  for (std::size_t q = 0; q < columns.size(); ++q) {
    const LoggedColumn& c = columns[q];
    bool found = false;
    for (const std::string_view name : c.sources) {
      const py::str key{std::string(name)};
      if (!trace.attr("__contains__")(key).cast<bool>()) continue;
      const auto values =
          py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(trace[key]);
      if (!values || values.ndim() != 1) {
        throw py::value_error("trace['" + std::string(name) +
                              "']: expected a 1-D array of numbers");
      }
      logged_quantity(run, q).assign(values.data(), values.data() + values.size());
      found = true;
      break;
    }
    if (!found && c.required) {
      std::string names;
      for (const std::string_view n : c.sources) {
        names += (names.empty() ? "'" : " or '") + std::string(n) + "'";
      }
      throw py::value_error("trace: no column " + names);
    }
  }
  check_logged_run(run);
  return run;
}

py::dict estimate_dict(const ParameterEstimate& e) {
  py::dict d;
  d["path"] = e.parameter.path;
  d["unit"] = e.parameter.unit;
  d["initial"] = e.parameter.initial;
  d["lower"] = e.parameter.lower;
  d["upper"] = e.parameter.upper;
  d["estimate"] = e.estimate;
  d["standard_error"] = e.standard_error;
  d["interval"] = py::make_tuple(e.interval_lower, e.interval_upper);
  d["relative_sensitivity"] = e.relative_sensitivity;
  d["effect_counts"] = e.effect_counts;
  d["at_bound"] = e.at_bound;
  d["identifiability"] = std::string(to_string(e.identifiability));
  d["reason"] = e.reason;
  return d;
}

py::dict result_dict(const IdentificationResult& r, bool update_nominal) {
  py::list estimates;
  for (const ParameterEstimate& e : r.estimates) estimates.append(estimate_dict(e));
  py::list signals;
  for (const SignalFit& s : r.signals) {
    py::dict d;
    d["name"] = s.name;
    d["unit"] = s.unit;
    d["measured"] = numbers(s.measured);
    d["initial"] = numbers(s.initial);
    d["fitted"] = numbers(s.fitted);
    d["rms_initial"] = s.rms_initial;
    d["rms_fitted"] = s.rms_fitted;
    signals.append(d);
  }
  const SolverReport& solver = r.solver;
  py::dict report;
  report["converged"] = solver.converged;
  report["termination"] = solver.termination;
  report["message"] = solver.message;
  report["iterations"] = solver.iterations;
  report["initial_cost"] = solver.initial_cost;
  report["final_cost"] = solver.final_cost;
  report["residuals"] = solver.residuals;
  report["simulations"] = solver.simulations;
  report["jacobian_condition"] = solver.jacobian_condition;
  Scenario identified = r.identified;
  std::vector<std::string> nominal_set;
  if (update_nominal && solver.converged) {
    nominal_set = update_nominal_model(identified, r.estimates);
  }
  py::dict out;
  out["estimates"] = estimates;
  out["signals"] = signals;
  out["t"] = numbers(r.t);
  out["solver"] = report;
  out["identified"] = identified;
  out["nominal_updated"] = nominal_set;
  return out;
}

}  // namespace

void bind_identify(py::module_& m) {
  m.def(
      "logged_run_columns",
      [] {
        py::list out;
        for (const LoggedColumn& c : logged_run_columns()) {
          std::vector<std::string> sources(c.sources.begin(), c.sources.end());
          out.append(py::make_tuple(std::string(c.quantity), sources, c.required));
        }
        return out;
      },
      "(quantity, accepted column names, required) of a logged run, in order.");
  m.def(
      "simulate_logged_run",
      [](const Scenario& scenario) {
        LoggedRun run;
        {
          const py::gil_scoped_release unlocked;
          run = simulate_logged_run(scenario);
        }
        return log_dict(run);
      },
      py::arg("scenario"),
      "A closed-loop run recorded as hardware records it: {t, tau_m, theta_m, theta_h, tau_d}, "
      "the angles as the scenario's quantised, noisy encoders read them. Raises ConfigError.");
  m.def(
      "read_logged_run", [](const py::object& trace) { return log_dict(log_from(trace)); },
      py::arg("trace"),
      "The log identify() reads from a CSV file (or a mapping of columns), as a dict of numpy "
      "arrays under the quantities' names.");
  m.def(
      "identify_fields",
      [](const Scenario& scenario, const py::object& trace,
         const std::vector<std::string>& parameters, const std::string& output, int max_iterations,
         bool update_nominal) {
        std::vector<FittedParameter> fitted;
        for (const std::string& spec : parameters)
          fitted.push_back(fitted_parameter(scenario, spec));
        IdentificationOptions options;
        options.output = identification_output(output);
        if (max_iterations < 1 || max_iterations > 10000) {
          throw ConfigError("max_iterations = " + std::to_string(max_iterations) +
                            " is out of range: allowed 1 to 10000");
        }
        options.max_iterations = max_iterations;
        const LoggedRun log = log_from(trace);
        // With the GIL held: identify() allows one call at a time per process.
        return result_dict(identify(scenario, log, fitted, options), update_nominal);
      },
      py::arg("scenario"), py::arg("trace"), py::arg("parameters"), py::arg("output") = "angles",
      py::arg("max_iterations") = IdentificationOptions{}.max_iterations,
      py::arg("update_nominal") = false,
      "What `seaforce identify` computes: parameters are 'FIELD' or 'FIELD=LO:HI' (--param), "
      "output 'angles' or 'spring_torque'. Raises ConfigError for a bad option or a log that "
      "does not fit the scenario; a fit that does not converge is reported, not raised.");
}

}  // namespace seaforce::python
