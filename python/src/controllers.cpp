/// Every controller of the paper, steppable from Python: the run-time choice
/// (make_controller / AnyController, configured from a scenario's controller section) and the
/// five law classes with their Parameters and State.
///
///   c = seaforce.make_controller(s.controller, 1 / 3000)
///   out = c.update(seaforce.ControllerInput(tau_d=0.2, theta_m=0.1))
///   ilar = seaforce.IntegralSlidingModeController(
///       seaforce.IntegralSlidingModeController.Parameters(boundary=seaforce.BoundaryKind.LINEAR_RESONATOR),
///       1 / 3000)

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <variant>

#include "bindings.hpp"
#include "declared_fields.hpp"
#include "scenario_access.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "struct_binder.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

/// The methods every law shares (the Controller concept), plus from_config to build a law from
/// a scenario's controller section whose kind has this law.
template <class C>
void bind_law_methods(py::class_<C>& cls) {
  using P = typename C::Parameters;
  cls.def(py::init<>(), "The default parameters at 3 kHz.")
      .def(py::init<const P&, double>(), py::arg("parameters"), py::arg("dt"),
           "Validates (ConfigError naming the field) and configures; dt: control period [s].")
      .def_static(
          "from_config",
          [](const py::object& config, double dt) {
            const ControllerConfig c = controller_config_of(config);
            const P* parameters = std::get_if<P>(&c.law());
            if (parameters == nullptr) {
              throw ConfigError("controller.kind = " + std::string(to_string(c.kind())) +
                                ": its law is not " +
                                py::str(py::type::of<C>().attr("__name__")).cast<std::string>());
            }
            return C(*parameters, dt);
          },
          py::arg("config"), py::arg("dt"),
          "From a scenario's controller section (or a Scenario, or a dict of controller fields) "
          "whose kind has this law.")
      // Lambdas, not member pointers: the laws inherit these from LawController<Law>, a base
      // that is not bound itself.
      .def(
          "configure", [](C& c, const P& p, double dt) { c.configure(p, dt); },
          py::arg("parameters"), py::arg("dt"))
      .def("reset", [](C& c) { c.reset(); })
      .def(
          "update", [](C& c, const ControllerInput& in) { return c.update(in); }, py::arg("input"),
          "One control period: finite |tau_m| <= torque_limit, whatever the input.")
      .def_property_readonly(
          "state", [](const C& c) { return c.state(); }, "a copy")
      .def_property_readonly(
          "parameters", [](const C& c) { return c.parameters(); }, "a copy, as configured")
      .def_property_readonly(
          "dt", [](const C& c) { return c.dt(); }, "control period [s]");
}

void bind_building_blocks(py::module_& m) {
  StructBinder<NominalModel> nominal(m, "NominalModel",
                                     "What a controller believes about the actuator.");
  bind_declared_fields(nominal, {NominalModel{}});
  nominal.finish().def("validate", &NominalModel::validate,
                       py::arg("prefix") = "controller.nominal");

  py::enum_<BoundaryKind>(m, "BoundaryKind", "The boundary function h(w) of the integral SMC.")
      .value("SIGN", BoundaryKind::kSign, "sign(w): ISM, Eq. (5)")
      .value("LINEAR", BoundaryKind::kLinear, "Eq. (7): ILA")
      .value("LINEAR_RESONATOR", BoundaryKind::kLinearResonator, "Eq. (21): ILAR");

  StructBinder<ResonatorConfig> resonator(m, "ResonatorConfig",
                                          "R(s) of Eq. (22) and its gain k_r.");
  bind_declared_fields(resonator, {ResonatorConfig{}});
  resonator.finish();

  StructBinder<IntegralSlidingSurface::State>(m, "SurfaceState", "The integral of Eq. (18).")
      .readonly("integral", &IntegralSlidingSurface::State::integral, "[Nm s]")
      .readonly("initialized", &IntegralSlidingSurface::State::initialized, "")
      .finish();
  StructBinder<Resonator::State>(m, "ResonatorState", "The resonator's two states.")
      .readonly("z1", &Resonator::State::z1, "")
      .readonly("z2", &Resonator::State::z2, "")
      .finish();
  StructBinder<ReferenceModel::State>(m, "ReferenceModelState", "Eq. (26)'s state.")
      .readonly("tau_r", &ReferenceModel::State::tau_r, "[Nm]")
      .readonly("tau_r_dot", &ReferenceModel::State::tau_r_dot, "[Nm/s]")
      .finish();
  StructBinder<EquivalentControlGains>(m, "EquivalentControlGains", "The PD of Eq. (19).")
      .readonly("k_p", &EquivalentControlGains::k_p, "[-]")
      .readonly("k_d", &EquivalentControlGains::k_d, "[s]")
      .finish();
}

void bind_sliding_mode(py::module_& m) {
  using C = SlidingModeController;
  py::class_<C> cls(m, "SlidingModeController",
                    "SM: standard surface (12), equivalent control (14), tau_m = tau_eq - g "
                    "sign(w).");
  {
    StructBinder<C::Parameters> parameters(cls, "Parameters", "SM parameters.");
    bind_declared_fields(parameters, law_presets<C>());
    parameters.finish().def("validate", &C::Parameters::validate, py::arg("prefix") = "controller");
  }
  StructBinder<C::State>(cls, "State", "The last update's values.")
      .readonly("w", &C::State::w, "[Nm/s]")
      .readonly("tau_eq", &C::State::tau_eq, "[Nm]")
      .finish();
  bind_law_methods(cls);
}

void bind_integral_sliding_mode(py::module_& m) {
  using C = IntegralSlidingModeController;
  py::class_<C> cls(m, "IntegralSlidingModeController",
                    "ISM, ILA and ILAR: integral surface (18), equivalent control (19), "
                    "tau_m = tau_eq - g h(w), re-initialisation (20).");
  {
    StructBinder<C::Parameters> parameters(cls, "Parameters", "ISM/ILA/ILAR parameters.");
    parameters.field("boundary", &C::Parameters::boundary,
                     "SIGN (ism), LINEAR (ila), LINEAR_RESONATOR (ilar): set by the kind");
    bind_declared_fields(parameters, law_presets<C>());
    parameters.finish().def("validate", &C::Parameters::validate, py::arg("prefix") = "controller");
  }
  StructBinder<C::State>(cls, "State", "Surface integral, resonator, last values.")
      .readonly("surface", &C::State::surface, "")
      .readonly("resonator", &C::State::resonator, "")
      .readonly("resonator_output", &C::State::resonator_output, "r [Nm/s]")
      .readonly("w", &C::State::w, "[Nm/s]")
      .readonly("tau_eq", &C::State::tau_eq, "[Nm]")
      .finish();
  bind_law_methods(cls);
  cls.def_property_readonly("equivalent_control_gains",
                            [](const C& c) { return c.equivalent_control_gains(); });
}

void bind_super_twisting(py::module_& m) {
  using C = SuperTwistingController;
  py::class_<C> cls(m, "SuperTwistingController",
                    "STW on the integral surface: tau_m = tau_eq - alpha |w|^(1/2) sign(w) + z, "
                    "z' = -beta sign(w), |z| <= z_max.");
  {
    StructBinder<C::Parameters> parameters(cls, "Parameters", "STW parameters.");
    bind_declared_fields(parameters, law_presets<C>());
    parameters.finish().def("validate", &C::Parameters::validate, py::arg("prefix") = "controller");
  }
  StructBinder<C::State>(cls, "State", "Surface integral, z, last values.")
      .readonly("surface", &C::State::surface, "")
      .readonly("z", &C::State::z, "[Nm]")
      .readonly("w", &C::State::w, "[Nm/s]")
      .readonly("tau_eq", &C::State::tau_eq, "[Nm]")
      .finish();
  bind_law_methods(cls);
  cls.def_property_readonly("equivalent_control_gains",
                            [](const C& c) { return c.equivalent_control_gains(); });
}

void bind_passive_pid(py::module_& m) {
  using C = PassivePidController;
  py::class_<C> cls(m, "PassivePidController",
                    "Passive PID/PD: tau_m = f tau_d + P e + D LP(s) e' + I / (s + 2 pi f_ro) e.");
  {
    StructBinder<C::Parameters> parameters(cls, "Parameters", "PID/PD parameters.");
    bind_declared_fields(parameters, law_presets<C>());
    parameters.finish().def("validate", &C::Parameters::validate, py::arg("prefix") = "controller");
  }
  StructBinder<C::State>(cls, "State", "Integrator and derivative filter.")
      .readonly("integral", &C::State::integral, "[Nm s]")
      .readonly("derivative", &C::State::derivative, "[Nm/s]")
      .readonly("initialized", &C::State::initialized, "")
      .finish();
  bind_law_methods(cls);
}

void bind_adaptive(py::module_& m) {
  using C = AdaptiveController;
  py::class_<C> cls(m, "AdaptiveController",
                    "Appendix B: reference model (26), control (27), adaptation (28).");
  {
    StructBinder<C::Parameters> parameters(cls, "Parameters", "Adaptive controller parameters.");
    bind_declared_fields(parameters, law_presets<C>());
    parameters.finish().def("validate", &C::Parameters::validate, py::arg("prefix") = "controller");
  }
  StructBinder<C::State>(cls, "State", "Reference model and estimates.")
      .readonly("reference", &C::State::reference, "")
      .readonly("b_hat", &C::State::b_hat, "[s]")
      .readonly("c_hat", &C::State::c_hat, "[-]")
      .readonly("s", &C::State::s, "[Nm/s]")
      .readonly("initialized", &C::State::initialized, "")
      .finish();
  bind_law_methods(cls);
}

/// The controller section of a default scenario holding config: its fields as a dict, named as
/// in the YAML.
py::dict controller_dict(const ControllerConfig& config) {
  Scenario scenario;
  scenario.controller = config;
  py::dict out = py::cast(scenario).attr("controller").attr("to_dict")();
  return out;
}

void bind_any_controller(py::module_& m) {
  py::class_<AnyController>(m, "AnyController",
                            "Any controller chosen at run time from controller.kind.")
      .def(py::init([](const py::object& config, double dt) {
             return AnyController(controller_config_of(config), dt);
           }),
           py::arg("config"), py::arg("dt"))
      .def(
          "configure",
          [](AnyController& c, const py::object& config, double dt) {
            c.configure(controller_config_of(config), dt);
          },
          py::arg("config"), py::arg("dt"))
      .def("reset", &AnyController::reset)
      .def("update", &AnyController::update, py::arg("input"),
           "One control period: finite |tau_m| <= torque_limit, whatever the input.")
      .def_property_readonly(
          "state",
          [](const AnyController& c) {
            return std::visit([](const auto& s) { return py::cast(s); }, c.state());
          },
          "A copy of the active law's State.")
      .def_property_readonly(
          "kind", [](const AnyController& c) { return std::string(to_string(c.kind())); })
      .def_property_readonly("dt", &AnyController::dt, "control period [s]")
      .def_property_readonly(
          "config", [](const AnyController& c) { return controller_dict(c.parameters()); },
          "The controller fields it was configured with, as a dict named as in the YAML.")
      .def("__repr__", [](const AnyController& c) {
        return "seaforce.AnyController(kind='" + std::string(to_string(c.kind())) +
               "', dt=" + py::repr(py::float_(c.dt())).cast<std::string>() + ")";
      });

  m.def(
      "make_controller",
      [](const py::object& config, double dt) {
        return make_controller(controller_config_of(config), dt);
      },
      py::arg("config"), py::arg("dt"),
      "The controller of a scenario's controller section (or a Scenario, or a dict of "
      "controller fields), configured for the control period dt [s]. Raises ConfigError.");
}

}  // namespace

void bind_controllers(py::module_& m) {
  bind_building_blocks(m);
  bind_sliding_mode(m);
  bind_integral_sliding_mode(m);
  bind_super_twisting(m);
  bind_passive_pid(m);
  bind_adaptive(m);
  bind_any_controller(m);
}

}  // namespace seaforce::python
