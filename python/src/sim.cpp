/// Simulation from Python: seaforce.simulate (the whole closed loop in C++, the GIL released),
/// SimulationResult (trace columns as read-only numpy views, by name, plus the metrics), and the
/// step-by-step plant SimulatedSea with ReferenceGenerator, so that a controller written in
/// Python can drive the C++ plant.
///
///   r = seaforce.simulate(s)
///   r["tau_s"], r.columns, r.metrics.periodic.rms_mean
///   sea = seaforce.SimulatedSea(s); inp = sea.measure(); sea.step(0.1)

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "controller_io.hpp"
#include "numpy_convert.hpp"
#include "scenario_access.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/run_memory.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/plant_engine_factory.hpp"
#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/simulated_sea.hpp"
#include "seaforce/sim/trace.hpp"
#include "struct_binder.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

/// A run and, once asked for, its default metrics.
struct PySimulationResult {
  SimulationResult result;
  std::optional<RunMetrics> metrics;
};

/// The scenario a Python argument stands for: a Scenario (copied), a path to a YAML file, or a
/// dict of fields.
Scenario scenario_argument(py::handle config) {
  if (py::isinstance<Scenario>(config)) return config.cast<const Scenario&>();
  if (py::isinstance<py::str>(config) ||
      py::isinstance(config, py::module_::import("os").attr("PathLike"))) {
    return load_scenario(config.cast<std::filesystem::path>());
  }
  if (py::isinstance(config, py::module_::import("collections.abc").attr("Mapping"))) {
    return scenario_from_dict(config, "");
  }
  throw py::type_error("expected a seaforce.Scenario, a path to a scenario file or a dict, got " +
                       py::repr(config).cast<std::string>());
}

/// A read-only numpy view of trace memory that keeps the result alive.
template <class T>
py::array column_view(std::span<const T> values, py::handle owner) {
  py::array_t<T> view({static_cast<py::ssize_t>(values.size())}, {sizeof(T)}, values.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::array column_of(py::handle self, const std::string& name) {
  const Trace& trace = self.cast<const PySimulationResult&>().result.trace;
  if (name == "status") return column_view(trace.status(), self);
  if (!Trace::is_double_column(name)) {
    std::string names;
    for (std::string_view n : Trace::column_names())
      names += (names.empty() ? "" : ", ") + std::string(n);
    throw py::key_error("no trace column '" + name + "': the columns are " + names);
  }
  return column_view(trace.column(name), self);
}

std::vector<std::string> column_names() {
  std::vector<std::string> names;
  for (std::string_view n : Trace::column_names()) names.emplace_back(n);
  return names;
}

/// The metrics settings that suit a scenario: periodic statistics at the reference frequency for
/// the periodic references, none otherwise.
RunMetricsSettings metrics_settings(const Scenario& s, const TimeWindow& window,
                                    std::optional<double> reference_frequency) {
  RunMetricsSettings settings;
  settings.window = window;
  const bool periodic =
      s.reference.kind == ReferenceKind::kSine || s.reference.kind == ReferenceKind::kSquare;
  settings.reference_frequency =
      reference_frequency.value_or(periodic ? s.reference.frequency : 0.0);
  return settings;
}

RunMetrics summarize(const SimulationResult& r, const RunMetricsSettings& settings) {
  const Trace& trace = r.trace;
  const RunSignals signals{trace.column("t"), trace.column("tau_d"), trace.column("tau_s"),
                           trace.column("tau_m"), trace.column("tau_contact")};
  return summarize_run(signals, settings);
}

/// A controller written in Python, as the Controller concept wants it. Its update() never throws:
/// the first Python exception is kept, the remaining periods get zero torque without calling
/// Python again, and simulate() re-raises it after the loop.
class PythonController {
 public:
  struct Parameters {};
  struct State {};

  explicit PythonController(py::object controller)
      : update_(controller.attr("update")),
        method_(py::str(py::type::of(controller).attr("__qualname__")).cast<std::string>() +
                ".update()"),
        controller_(std::move(controller)) {}

  void configure(const Parameters&, double) {}
  void reset() noexcept {}
  [[nodiscard]] ControllerOutput update(const ControllerInput& in) noexcept {
    if (error_) return {};
    try {
      return controller_output_from_python(update_(in), method_);
    } catch (...) {
      error_ = std::current_exception();
      return {};
    }
  }
  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Parameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] std::exception_ptr error() const noexcept { return error_; }

 private:
  py::object update_;
  std::string method_;  ///< "MyController.update()", for messages
  py::object controller_;
  std::exception_ptr error_;
  State state_;
  Parameters parameters_;
};

/// The body of seaforce::simulate() with a given controller.
template <Controller C>
SimulationResult run_with(const Scenario& scenario, C& controller) {
  scenario.validate_or_throw();
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
  Trace trace(scenario.sim);
  sea.reset();
  controller.reset();
  run_closed_loop(sea, controller, reference, trace);
  return {scenario, std::move(trace)};
}

void check_period(const Scenario& scenario, double dt) {
  const double period = scenario.sim.control_period();
  if (std::abs(dt - period) > 1e-9 * period) {
    throw ConfigError("controller dt = " + format_number(dt) +
                      " s does not match the scenario's control period 1 / sim.control_rate = " +
                      format_number(period) + " s");
  }
}

/// A copy of a C++ controller run with the GIL released, or nullopt when it is no C++ law.
template <class C>
std::optional<SimulationResult> try_native(const Scenario& scenario, py::handle controller) {
  if (!py::isinstance<C>(controller)) return std::nullopt;
  C copy = controller.cast<const C&>();
  check_period(scenario, copy.dt());
  py::gil_scoped_release release;
  return run_with(scenario, copy);
}

/// try_native for the law classes of ControllerLaws, in order.
template <std::size_t... I>
std::optional<SimulationResult> try_native_law(const Scenario& scenario, py::handle controller,
                                               std::index_sequence<I...>) {
  std::optional<SimulationResult> r;
  ((r = try_native<std::variant_alternative_t<I, ControllerLaws::Variant>>(scenario, controller))
       .has_value() ||
   ...);
  return r;
}

SimulationResult simulate_with(const Scenario& scenario, py::handle controller) {
  if (controller.is_none()) {
    py::gil_scoped_release release;
    return simulate(scenario);
  }
  if (auto r = try_native<AnyController>(scenario, controller)) return std::move(*r);
  if (auto r =
          try_native_law(scenario, controller, std::make_index_sequence<ControllerLaws::size>{})) {
    return std::move(*r);
  }
  if (!py::hasattr(controller, "update")) {
    throw py::type_error(
        "controller must have update(ControllerInput) returning a "
        "ControllerOutput or a torque [Nm], got " +
        py::repr(controller).cast<std::string>());
  }
  if (py::hasattr(controller, "reset")) controller.attr("reset")();
  PythonController adapter(py::reinterpret_borrow<py::object>(controller));
  SimulationResult result = run_with(scenario, adapter);
  if (adapter.error()) std::rethrow_exception(adapter.error());
  return result;
}

void bind_result(py::module_& m) {
  py::class_<PySimulationResult>(
      m, "SimulationResult",
      "One run: the scenario and the trace, one row per control period. Indexing by column name "
      "gives a read-only numpy view (result['tau_s']); it is a Mapping, so seaforce.plot takes it "
      "as a trace.")
      .def_property_readonly(
          "scenario", [](const PySimulationResult& r) { return r.result.scenario; },
          "A copy of the scenario that was run.")
      .def_property_readonly_static(
          "columns", [](py::handle) { return column_names(); }, "The column names, in trace order.")
      .def_property_readonly("rows",
                             [](const PySimulationResult& r) { return r.result.trace.size(); })
      .def("__getitem__", &column_of, py::arg("name"))
      .def("__contains__",
           [](const PySimulationResult&, const std::string& name) {
             return name == "status" || Trace::is_double_column(name);
           })
      .def(
          "__len__", [](const PySimulationResult&) { return Trace::kColumns; },
          "The number of columns (Mapping semantics); rows gives the number of rows.")
      .def("__iter__", [](const PySimulationResult&) { return py::iter(py::cast(column_names())); })
      .def("keys", [](const PySimulationResult&) { return column_names(); })
      .def(
          "get",
          [](py::handle self, const std::string& name, py::object fallback) -> py::object {
            if (name != "status" && !Trace::is_double_column(name)) return fallback;
            return column_of(self, name);
          },
          py::arg("name"), py::arg("default") = py::none())
      .def("items",
           [](py::handle self) {
             py::list items;
             for (const std::string& n : column_names()) {
               items.append(py::make_tuple(n, column_of(self, n)));
             }
             return items;
           })
      .def("values",
           [](py::handle self) {
             py::list values;
             for (const std::string& n : column_names()) values.append(column_of(self, n));
             return values;
           })
      .def(
          "to_dict",
          [](py::handle self) {
            py::dict out;
            for (const std::string& n : column_names()) {
              out[py::str(n)] = column_of(self, n).attr("copy")();
            }
            return out;
          },
          "The columns as a dict of writable numpy copies.")
      .def_property_readonly(
          "metrics",
          [](PySimulationResult& r) {
            if (!r.metrics) {
              r.metrics = summarize(r.result, metrics_settings(r.result.scenario, {}, {}));
            }
            return *r.metrics;
          },
          "Every metric of the whole run (summarize_run), periodic statistics at the reference "
          "frequency for sine and square references.")
      .def(
          "summarize",
          [](const PySimulationResult& r, const TimeWindow& window,
             std::optional<double> reference_frequency) {
            return summarize(r.result,
                             metrics_settings(r.result.scenario, window, reference_frequency));
          },
          py::arg("window") = TimeWindow{}, py::arg("reference_frequency") = py::none(),
          "The metrics over a time window (begin, end) [s]; reference_frequency [Hz] overrides "
          "the scenario's (0 = not periodic).")
      .def("__repr__", [](const PySimulationResult& r) {
        return "seaforce.SimulationResult(name=" +
               py::repr(py::str(r.result.scenario.name)).cast<std::string>() +
               ", controller=" + std::string(to_string(r.result.scenario.controller.kind())) +
               ", rows=" + std::to_string(r.result.trace.size()) + ")";
      });

  m.def(
      "simulate",
      [](const py::object& config, const py::object& controller) {
        const Scenario scenario = scenario_argument(config);
        // As `seaforce simulate`: a trace too large for the memory (ulimit -v included) is a
        // ConfigError with the numbers, not a MemoryError halfway through the run.
        check_memory_for_runs(scenario, 1, "the simulation");
        return PySimulationResult{simulate_with(scenario, controller), std::nullopt};
      },
      py::arg("config"), py::arg("controller") = py::none(),
      "Runs a scenario (a Scenario, a YAML path or a dict) and returns its SimulationResult. "
      "The C++ loop runs without the GIL. controller: None for the scenario's own, a C++ "
      "controller object (AnyController, SlidingModeController, ...; run without the GIL, its "
      "dt must be the control period), or any Python object with update(ControllerInput) "
      "returning a ControllerOutput or a torque [Nm] (called every period, with the GIL).");
}

void bind_plant(py::module_& m) {
  StructBinder<SeaState>(m, "SeaState", "Motor and link angles and velocities.")
      .field("theta_m", &SeaState::theta_m, "[rad]")
      .field("omega_m", &SeaState::omega_m, "[rad/s]")
      .field("theta_h", &SeaState::theta_h, "[rad]")
      .field("omega_h", &SeaState::omega_h, "[rad/s]")
      .finish();

  StructBinder<ReferenceSample>(m, "ReferenceSample", "tau_d and its derivatives.")
      .readonly("tau_d", &ReferenceSample::tau_d, "[Nm]")
      .readonly("tau_d_dot", &ReferenceSample::tau_d_dot, "[Nm/s]")
      .readonly("tau_d_ddot", &ReferenceSample::tau_d_ddot, "[Nm/s^2]")
      .finish();

  py::class_<ReferenceGenerator>(m, "ReferenceGenerator",
                                 "The desired spring torque tau_d(t) of a scenario, with exact "
                                 "derivatives.")
      .def(py::init([](const py::object& config) {
             const Scenario s = scenario_argument(config);
             return ReferenceGenerator(s.reference, s.sim.duration);
           }),
           py::arg("config"), "The reference of a Scenario (or YAML path, or dict).")
      .def("sample", &ReferenceGenerator::sample, py::arg("t"), "tau_d(t) [Nm] and derivatives")
      .def(
          "__call__",
          [](const ReferenceGenerator& g, const DoubleArray& t) {
            const std::span<const double> times = as_span(t, "t");
            py::array_t<double> out(static_cast<py::ssize_t>(times.size()));
            for (std::size_t i = 0; i < times.size(); ++i) {
              out.mutable_at(i) = g.sample(times[i]).tau_d;
            }
            return out;
          },
          py::arg("t"), "tau_d at each time of an array [Nm].");

  py::class_<SimulatedSea>(m, "SimulatedSea",
                           "The simulated actuator as a controller sees it, one control period "
                           "per step(): plant, human, contact, sensors, actuation delay.")
      .def(py::init(
               [](const py::object& config) { return SimulatedSea(scenario_argument(config)); }),
           py::arg("config"),
           "From a Scenario (or YAML path, or dict); validated (ConfigError). Starts at rest.")
      .def("reset", &SimulatedSea::reset, "Back to t = 0 at rest, random streams re-seeded.")
      .def("measure", &SimulatedSea::measure,
           "The sensor outputs at time as a ControllerInput (reference fields 0).")
      .def("step", &SimulatedSea::step, py::arg("tau_command"),
           "One control period with this motor torque command [Nm].")
      .def_property_readonly("time", &SimulatedSea::time, "[s]")
      .def_property_readonly("steps", &SimulatedSea::steps, "control periods since reset")
      .def_property_readonly("period", &SimulatedSea::period, "control period [s]")
      .def_property_readonly("true_state", &SimulatedSea::true_state, "a copy")
      .def_property_readonly("spring_torque", &SimulatedSea::spring_torque, "true tau_s [Nm]")
      .def_property_readonly("measured_spring_torque", &SimulatedSea::measured_spring_torque,
                             "k_nominal (theta_m_meas - theta_h_meas) [Nm]")
      .def_property_readonly("contact_torque", &SimulatedSea::contact_torque, "[Nm]")
      .def_property_readonly("human_torque", &SimulatedSea::human_torque, "[Nm]")
      .def_property_readonly("link_acceleration", &SimulatedSea::link_acceleration,
                             "true link acceleration [rad/s^2]")
      .def_property_readonly("delivered_motor_torque", &SimulatedSea::delivered_motor_torque,
                             "torque the motor delivered over the last period [Nm]")
      .def_property_readonly("applied_command", &SimulatedSea::applied_command,
                             "the command that left the delay line in the last period [Nm]")
      .def_property_readonly(
          "scenario", [](const SimulatedSea& s) { return s.scenario(); }, "a copy");
}

}  // namespace

void bind_sim(py::module_& m) {
  bind_result(m);
  bind_plant(m);
  m.def(
      "plant_engines",
      []() {
        std::vector<std::string> engines = {"builtin"};
        if (registered_plant_engine_factory(PlantEngineKind::kMujoco) != nullptr) {
          engines.emplace_back("mujoco");
        }
        return engines;
      },
      "The values of sim.engine this build can run ('mujoco' when built with libmujoco).");
}

}  // namespace seaforce::python
