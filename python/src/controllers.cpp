/// Every controller, steppable from Python: the run-time choice (make_controller /
/// AnyController, configured from a scenario's controller section) and one class per law of
/// ControllerLaws (controller_registry.hpp) with its Parameters and State, all derived from the
/// registry and the laws' visit(): a law added there is here with nothing written for it.
///
///   c = seaforce.make_controller(s.controller, 1 / 3000)
///   out = c.update(seaforce.ControllerInput(tau_d=0.2, theta_m=0.1))
///   ilar = seaforce.IntegralSlidingModeController(
///       seaforce.IntegralSlidingModeController.Parameters(boundary=seaforce.BoundaryKind.LINEAR_RESONATOR),
///       1 / 3000)

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "declared_fields.hpp"
#include "declared_state.hpp"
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

/// A building block's state, its attributes from its visit().
template <class S>
void bind_state(py::handle scope, const char* name, const char* doc) {
  StructBinder<S> binder(scope, name, doc);
  bind_declared_state(binder);
  binder.finish();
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

  bind_state<IntegralSlidingSurface::State>(m, "SurfaceState", "The integral of Eq. (18).");
  bind_state<Resonator::State>(m, "ResonatorState", "The resonator's two states.");
  bind_state<ReferenceModel::State>(m, "ReferenceModelState", "Eq. (26)'s state.");
  StructBinder<EquivalentControlGains>(m, "EquivalentControlGains", "The PD of Eq. (19).")
      .readonly("k_p", &EquivalentControlGains::k_p, "[-]")
      .readonly("k_d", &EquivalentControlGains::k_d, "[s]")
      .finish();
}

/// The Python class of one law of ControllerLaws: its name and summary from the law, its
/// Parameters' attributes from Parameters::visit() (over every registry preset of the law, and
/// the fields a preset sets, visit_preset()), its State's from State::visit().
template <class C>
void bind_law(py::module_& m) {
  using Law = typename C::LawType;
  using P = typename C::Parameters;
  py::class_<C> cls(m, Law::kClassName, Law::kSummary);
  {
    const std::string doc = std::string(Law::kClassName) + "'s parameters.";
    StructBinder<P> parameters(cls, "Parameters", doc.c_str());
    std::vector<P> presets = law_presets<C>();
    if constexpr (requires(P & p, declared_detail::OffsetBinder<P> & v) { p.visit_preset(v); }) {
      std::vector<std::string> seen;
      declared_detail::OffsetBinder<P> visitor(parameters, presets.front(), seen);
      presets.front().visit_preset(visitor);
    }
    bind_declared_fields(parameters, presets);
    parameters.finish().def("validate", &P::validate, py::arg("prefix") = "controller");
  }
  bind_state<typename C::State>(cls, "State", "The law's state after the last update.");
  bind_law_methods(cls);
  if constexpr (requires(const C& c) { c.equivalent_control_gains(); }) {
    cls.def_property_readonly("equivalent_control_gains",
                              [](const C& c) { return c.equivalent_control_gains(); });
  }
}

template <std::size_t... I>
void bind_laws(py::module_& m, std::index_sequence<I...>) {
  (bind_law<std::variant_alternative_t<I, ControllerLaws::Variant>>(m), ...);
}

/// The Python class of the law with this index in ControllerLaws.
template <std::size_t... I>
py::object law_class(std::size_t law, std::index_sequence<I...>) {
  py::object cls = py::none();
  ((law == I ? (cls = py::type::of<std::variant_alternative_t<I, ControllerLaws::Variant>>(), true)
             : false) ||
   ...);
  return cls;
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

  m.def(
      "controller_class",
      [](const std::string& kind) {
        const std::optional<ControllerKind> parsed = parse_controller_kind(kind);
        if (!parsed) throw py::value_error("unknown controller kind '" + kind + "'");
        return law_class(controller_row(*parsed).law,
                         std::make_index_sequence<ControllerLaws::size>{});
      },
      py::arg("kind"),
      "The class of the law a controller kind runs: controller_class('ila') is "
      "IntegralSlidingModeController.");
}

}  // namespace

void bind_controllers(py::module_& m) {
  bind_building_blocks(m);
  bind_laws(m, std::make_index_sequence<ControllerLaws::size>{});
  bind_any_controller(m);
}

}  // namespace seaforce::python
