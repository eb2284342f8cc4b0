/// ControllerInput, ControllerOutput and ControllerStatus: the plain structs every controller's
/// update() takes and returns, so that a loop written in Python calls the C++ laws directly.

#include "controller_io.hpp"

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "bindings.hpp"
#include "repr.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/control/controller_config.hpp"
#include "seaforce/control/controller_registry.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

std::string status_names(ControllerStatus status) {
  static constexpr std::pair<StatusFlag, const char*> kNames[] = {
      {kStatusSaturated, "saturated"},
      {kStatusInvalidInput, "invalid_input"},
      {kStatusSurfaceReset, "surface_reset"},
      {kStatusOutsideBoundary, "outside_boundary"},
      {kStatusNonFiniteOutput, "non_finite_output"},
      {kStatusStateClamped, "state_clamped"},
  };
  std::string names;
  for (const auto& [flag, name] : kNames) {
    if (!status.has(flag)) continue;
    if (!names.empty()) names += "|";
    names += name;
  }
  return names.empty() ? "ok" : names;
}

// numpy scalars are not Python floats or ints: recognise them by their dtype kind.
bool is_numpy_number(py::handle value) {
  if (!py::hasattr(value, "dtype") || !py::hasattr(value, "shape")) return false;
  if (py::len(value.attr("shape")) != 0) return false;
  const auto kind = py::str(value.attr("dtype").attr("kind")).cast<std::string>();
  return kind == "f" || kind == "i" || kind == "u";
}

}  // namespace

ControllerOutput controller_output_from_python(py::handle returned, std::string_view method) {
  if (py::isinstance<ControllerOutput>(returned)) return returned.cast<ControllerOutput>();
  const bool number =
      !PyBool_Check(returned.ptr()) &&
      (PyFloat_Check(returned.ptr()) || PyLong_Check(returned.ptr()) || is_numpy_number(returned));
  if (number) {
    ControllerOutput out;
    out.tau_m = returned.cast<double>();
    return out;
  }
  std::string message = std::string(method) + " returned " +
                        py::repr(returned).cast<std::string>() + " (" +
                        py::str(py::type::of(returned).attr("__name__")).cast<std::string>() +
                        "): expected a seaforce.ControllerOutput or a torque in Nm (float)";
  if (returned.is_none()) message += "; is a return statement missing?";
  throw py::type_error(message);
}

void bind_controller_io(py::module_& m) {
  py::enum_<StatusFlag>(m, "StatusFlag", py::arithmetic(),
                        "Bit flags of ControllerStatus.flags (several can be set at once).")
      .value("OK", kStatusOk)
      .value("SATURATED", kStatusSaturated)
      .value("INVALID_INPUT", kStatusInvalidInput)
      .value("SURFACE_RESET", kStatusSurfaceReset)
      .value("OUTSIDE_BOUNDARY", kStatusOutsideBoundary)
      .value("NON_FINITE_OUTPUT", kStatusNonFiniteOutput)
      .value("STATE_CLAMPED", kStatusStateClamped);

  py::class_<ControllerStatus>(m, "ControllerStatus", "What happened in one update().")
      .def(py::init([](std::uint16_t flags) { return ControllerStatus{flags}; }),
           py::arg("flags") = 0)
      .def_readwrite("flags", &ControllerStatus::flags, "bit set of StatusFlag values")
      .def("has", &ControllerStatus::has, py::arg("flag"))
      .def_property_readonly("ok", &ControllerStatus::ok)
      .def_property_readonly("saturated",
                             [](ControllerStatus s) { return s.has(kStatusSaturated); })
      .def_property_readonly("invalid_input",
                             [](ControllerStatus s) { return s.has(kStatusInvalidInput); })
      .def_property_readonly("surface_reset",
                             [](ControllerStatus s) { return s.has(kStatusSurfaceReset); })
      .def_property_readonly("outside_boundary",
                             [](ControllerStatus s) { return s.has(kStatusOutsideBoundary); })
      .def_property_readonly("non_finite_output",
                             [](ControllerStatus s) { return s.has(kStatusNonFiniteOutput); })
      .def_property_readonly("state_clamped",
                             [](ControllerStatus s) { return s.has(kStatusStateClamped); })
      .def("__int__", [](ControllerStatus s) { return s.flags; })
      .def("__eq__", [](ControllerStatus a, ControllerStatus b) { return a.flags == b.flags; })
      .def("__repr__",
           [](ControllerStatus s) { return "ControllerStatus(" + status_names(s) + ")"; });

  py::class_<ControllerInput>(
      m, "ControllerInput",
      "What a controller measures each period (angles [rad], velocities "
      "[rad/s], link acceleration [rad/s^2], reference [Nm, Nm/s, Nm/s^2]).")
      .def(py::init([](double tau_d, double tau_d_dot, double tau_d_ddot, double theta_m,
                       double theta_h, double omega_m, double omega_h, double alpha_h) {
             return ControllerInput{tau_d,   tau_d_dot, tau_d_ddot, theta_m,
                                    theta_h, omega_m,   omega_h,    alpha_h};
           }),
           py::kw_only(), py::arg("tau_d") = 0.0, py::arg("tau_d_dot") = 0.0,
           py::arg("tau_d_ddot") = 0.0, py::arg("theta_m") = 0.0, py::arg("theta_h") = 0.0,
           py::arg("omega_m") = 0.0, py::arg("omega_h") = 0.0, py::arg("alpha_h") = 0.0)
      .def_readwrite("tau_d", &ControllerInput::tau_d, "desired spring torque [Nm]")
      .def_readwrite("tau_d_dot", &ControllerInput::tau_d_dot, "its derivative [Nm/s]")
      .def_readwrite("tau_d_ddot", &ControllerInput::tau_d_ddot, "its second derivative [Nm/s^2]")
      .def_readwrite("theta_m", &ControllerInput::theta_m, "motor angle [rad]")
      .def_readwrite("theta_h", &ControllerInput::theta_h, "link angle [rad]")
      .def_readwrite("omega_m", &ControllerInput::omega_m, "motor velocity estimate [rad/s]")
      .def_readwrite("omega_h", &ControllerInput::omega_h, "link velocity estimate [rad/s]")
      .def_readwrite("alpha_h", &ControllerInput::alpha_h, "link acceleration estimate [rad/s^2]")
      .def(
          "spring_torque",
          [](const ControllerInput& in, double nominal_stiffness) {
            const MeasuredSpringTorque t = measure_spring_torque(in, nominal_stiffness);
            return py::make_tuple(t.tau_s, t.tau_s_dot);
          },
          py::arg("nominal_stiffness"),
          "(tau_s [Nm], tau_s_dot [Nm/s]) measured through the given stiffness [Nm/rad]")
      .def("is_finite", [](const ControllerInput& in) { return input_is_finite(in); })
      .def("__repr__", [](const ControllerInput& in) {
        return Repr("ControllerInput")
            .field("tau_d", in.tau_d)
            .field("tau_d_dot", in.tau_d_dot)
            .field("tau_d_ddot", in.tau_d_ddot)
            .field("theta_m", in.theta_m)
            .field("theta_h", in.theta_h)
            .field("omega_m", in.omega_m)
            .field("omega_h", in.omega_h)
            .field("alpha_h", in.alpha_h)
            .str();
      });

  py::class_<ControllerOutput>(m, "ControllerOutput", "What update() returns.")
      .def(py::init([](double tau_m, double w, double tau_r, ControllerStatus status) {
             return ControllerOutput{tau_m, w, tau_r, status};
           }),
           py::kw_only(), py::arg("tau_m") = 0.0, py::arg("w") = kNaN, py::arg("tau_r") = kNaN,
           py::arg("status") = ControllerStatus{})
      .def_readwrite("tau_m", &ControllerOutput::tau_m, "motor torque command [Nm]")
      .def_readwrite("w", &ControllerOutput::w, "sliding variable [Nm/s]; NaN without one")
      .def_readwrite("tau_r", &ControllerOutput::tau_r,
                     "reference-model torque [Nm]; adaptive controller only, else NaN")
      .def_readwrite("status", &ControllerOutput::status)
      .def("__repr__", [](const ControllerOutput& out) {
        return Repr("ControllerOutput")
            .field("tau_m", out.tau_m)
            .field("w", out.w)
            .field("tau_r", out.tau_r)
            .raw("status", status_names(out.status))
            .str();
      });

  py::enum_<ControllerKind> kinds(m, "ControllerKind", "The control laws (names as in the YAML).");
  for (const ControllerRow& row : kControllerRegistry) {
    std::string name(row.name);
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    kinds.value(name.c_str(), row.kind, std::string(row.description).c_str());
  }

  m.def(
      "controller_kinds",
      []() {
        py::dict kinds;
        for (const ControllerRow& row : kControllerRegistry) {
          kinds[py::str(std::string(row.name))] = py::str(std::string(row.description));
        }
        return kinds;
      },
      "{name: one-line description} of every controller, names as in `controller.kind`.");
}

}  // namespace seaforce::python
