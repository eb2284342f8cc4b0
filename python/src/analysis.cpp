/// The loop analyses: transfer functions and their state-space realisations, the PD loop of Eqs.
/// (15)-(17) with its margins, and the boundary-layer dynamics of Eq. (25) (corrected, ERRATA 5).
///
///   loop = seaforce.ism_equivalent_loop(s.controller.nominal, human_inertia=0.01)
///   seaforce.closed_loop_poles(loop)           # numpy complex array
///   d = seaforce.boundary_dynamics_from(s.controller)
///   seaforce.boundary_denominator(d).a
///   d = seaforce.discretize_zoh(seaforce.realize(g), 1.0 / 3000.0)   # d.a, d.b: numpy arrays

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "bindings.hpp"
#include "numpy_convert.hpp"
#include "scenario_access.hpp"
#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/pd_loop.hpp"
#include "seaforce/analysis/state_space.hpp"
#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "struct_binder.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

TransferFunction make_transfer(const std::vector<double>& numerator,
                               const std::vector<double>& denominator) {
  return TransferFunction{Polynomial{numerator}, Polynomial{denominator}};
}

py::dict frequency_dict(const std::vector<FrequencyPoint>& points) {
  py::array_t<double> omega(static_cast<py::ssize_t>(points.size()));
  py::array_t<double> magnitude(omega.size()), magnitude_db(omega.size()), phase(omega.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    omega.mutable_at(i) = points[i].omega;
    magnitude.mutable_at(i) = points[i].magnitude;
    magnitude_db.mutable_at(i) = points[i].magnitude_db;
    phase.mutable_at(i) = points[i].phase;
  }
  py::dict out;
  out["omega"] = omega;
  out["magnitude"] = magnitude;
  out["magnitude_db"] = magnitude_db;
  out["phase"] = phase;
  return out;
}

/// A NominalModel from a NominalModel, a Section of controller.nominal / plant, or a Scenario
/// (its controller's nominal model).
NominalModel nominal_of(py::handle object) {
  if (py::isinstance<NominalModel>(object)) return object.cast<NominalModel>();
  if (py::isinstance<Scenario>(object)) return scenario_of(object).controller.nominal();
  if (py::isinstance<ScenarioSection>(object)) {
    const auto& section = object.cast<ScenarioSection&>();
    const Scenario& s = scenario_of(object);
    if (section.prefix == "controller.nominal") return s.controller.nominal();
    if (section.prefix == "controller") return s.controller.nominal();
    if (section.prefix == "plant") return NominalModel::from(s.plant);
  }
  throw py::type_error(
      "expected a NominalModel, a Scenario or its controller.nominal / plant section, got " +
      py::repr(object).cast<std::string>());
}

py::array_t<double> matrix_array(const DenseMatrix& a) {
  py::array_t<double> out({static_cast<py::ssize_t>(a.rows), static_cast<py::ssize_t>(a.cols)});
  std::copy(a.values.begin(), a.values.end(), out.mutable_data());
  return out;
}

/// A DenseMatrix from a two-dimensional array (a copy).
DenseMatrix dense_matrix(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                         const char* name) {
  if (a.ndim() != 2) {
    throw py::value_error(std::string(name) + " must be two-dimensional, got " +
                          std::to_string(a.ndim()) + " dimensions");
  }
  DenseMatrix m = DenseMatrix::zeros(static_cast<std::size_t>(a.shape(0)),
                                     static_cast<std::size_t>(a.shape(1)));
  std::copy(a.data(), a.data() + a.size(), m.values.begin());
  return m;
}

std::vector<double> vector_of(const DoubleArray& a, const char* name) {
  const std::span<const double> values = as_span(a, name);
  return {values.begin(), values.end()};
}

/// The fields a, b, c, d of StateSpace and DiscreteStateSpace as numpy copies in and out.
template <class Model>
void bind_state_space_fields(py::class_<Model>& cls) {
  cls.def_property(
         "a", [](const Model& s) { return matrix_array(s.a); },
         [](Model& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
           s.a = dense_matrix(a, "a");
         },
         "n x n")
      .def_property(
          "b", [](const Model& s) { return to_array(s.b); },
          [](Model& s, const DoubleArray& b) { s.b = vector_of(b, "b"); }, "n")
      .def_property(
          "c", [](const Model& s) { return to_array(s.c); },
          [](Model& s, const DoubleArray& c) { s.c = vector_of(c, "c"); }, "n")
      .def_readwrite("d", &Model::d, "direct feed-through")
      .def_property_readonly("order", &Model::order);
}

void bind_state_space(py::module_& m) {
  py::class_<StateSpace> continuous(m, "StateSpace", "x' = A x + B u, y = C x + D u (SISO).");
  continuous.def(
      py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                  const DoubleArray& b, const DoubleArray& c, double d) {
        return StateSpace{dense_matrix(a, "a"), vector_of(b, "b"), vector_of(c, "c"), d};
      }),
      py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d") = 0.0);
  bind_state_space_fields(continuous);

  py::class_<DiscreteStateSpace> discrete(
      m, "DiscreteStateSpace", "x[n+1] = Ad x[n] + Bd u[n], y[n] = C x[n] + D u[n] (SISO).");
  bind_state_space_fields(discrete);
  discrete.def_readonly("sample_time", &DiscreteStateSpace::sample_time, "T [s]");

  m.def("realize", &realize, py::arg("g"),
        "A realisation of order deg D: the controllable canonical form, balanced.");
  m.def("discretize_zoh", &discretize_zoh, py::arg("model"), py::arg("sample_time"),
        "Exact zero-order-hold discretisation: Ad = exp(A T), Bd = int_0^T exp(A t) dt B.");
  m.def(
      "simulate_discrete",
      [](const DiscreteStateSpace& model, const DoubleArray& input) {
        return to_array(simulate(model, as_span(input, "input")));
      },
      py::arg("model"), py::arg("input"), "y[n] for the inputs u[n], from a zero state.");
}

void bind_transfer_function(py::module_& m) {
  py::class_<TransferFunction>(m, "TransferFunction",
                               "G(s) = N(s) / D(s), coefficients in descending powers of s.")
      .def(py::init(&make_transfer), py::arg("numerator"), py::arg("denominator"))
      .def_property_readonly(
          "numerator", [](const TransferFunction& g) { return to_array(g.numerator.coefficients); })
      .def_property_readonly(
          "denominator",
          [](const TransferFunction& g) { return to_array(g.denominator.coefficients); })
      .def(
          "__call__",
          [](const TransferFunction& g, std::complex<double> s) { return evaluate(g, s); },
          py::arg("s"), "G(s) at a complex s")
      .def(
          "frequency_response",
          [](const TransferFunction& g, const DoubleArray& omega) {
            const std::span<const double> w = as_span(omega, "omega");
            return frequency_dict(bode(g, w));
          },
          py::arg("omega"),
          "{'omega', 'magnitude', 'magnitude_db', 'phase'} as arrays on the grid omega [rad/s], "
          "the phase unwrapped along it [rad].")
      .def("poles", [](const TransferFunction& g) { return to_array(poles(g)); })
      .def("zeros", [](const TransferFunction& g) { return to_array(zeros(g)); })
      .def(
          "is_stable", [](const TransferFunction& g) { return is_stable(g); },
          "Routh-Hurwitz on the denominator (common factors not cancelled).")
      .def("dc_gain", [](const TransferFunction& g) { return dc_gain(g); })
      .def(
          "step_response",
          [](const TransferFunction& g, double duration, double sample_time) {
            const TimeResponse r = step_response(g, duration, sample_time);
            return py::make_tuple(to_array(r.time), to_array(r.value));
          },
          py::arg("duration"), py::arg("sample_time"),
          "(t, y): the exact unit-step response sampled every sample_time [s].")
      .def(
          "simulate",
          [](const TransferFunction& g, const DoubleArray& input, double sample_time) {
            return to_array(simulate(g, as_span(input, "input"), sample_time));
          },
          py::arg("input"), py::arg("sample_time"),
          "The response to an input held constant over each period [s], from rest.")
      .def("series",
           [](const TransferFunction& a, const TransferFunction& b) { return series(a, b); })
      .def(
          "feedback", [](const TransferFunction& l) { return unity_feedback(l); }, "L / (1 + L)")
      .def("__repr__", [](const TransferFunction& g) {
        return "TransferFunction(numerator=" +
               py::repr(py::cast(g.numerator.coefficients)).cast<std::string>() + ", denominator=" +
               py::repr(py::cast(g.denominator.coefficients)).cast<std::string>() + ")";
      });

  m.def(
      "log_grid", [](double lo, double hi, std::size_t n) { return to_array(log_grid(lo, hi, n)); },
      py::arg("lo"), py::arg("hi"), py::arg("n"), "n points from lo to hi, logarithmic.");
}

void bind_pd_loop(py::module_& m) {
  StructBinder<PdLoop>(m, "PdLoop",
                       "The SEA force loop closed by a PD against a pure-inertia human, "
                       "Eqs. (15)-(17).")
      .field("spring_stiffness", &PdLoop::spring_stiffness, "k [Nm/rad]")
      .field("motor_inertia", &PdLoop::motor_inertia, "Jm [kg m^2]")
      .field("link_inertia", &PdLoop::link_inertia, "Jl [kg m^2]")
      .field("human_inertia", &PdLoop::human_inertia, "J_h [kg m^2]")
      .field("proportional_gain", &PdLoop::proportional_gain, "k_p [-]")
      .field("derivative_gain", &PdLoop::derivative_gain, "k_d [s]")
      .finish()
      .def("load_coefficient", &PdLoop::load_coefficient, "c0 = 1 + Jm / (Jl + J_h) [-]")
      .def("validate", &PdLoop::validate, py::arg("prefix") = "pd_loop");

  m.def(
      "sm_equivalent_loop",
      [](const py::object& model, double human_inertia, double lambda) {
        return sm_equivalent_loop(nominal_of(model), human_inertia, lambda);
      },
      py::arg("model"), py::arg("human_inertia"), py::arg("lambda_"),
      "SM's equivalent control (14) as a PD: k_p = -1, k_d = Jm lambda / k.");
  m.def(
      "ism_equivalent_loop",
      [](const py::object& model, double human_inertia, double lambda1, double lambda2) {
        const NominalModel nominal = nominal_of(model);
        const SurfaceGains gains = resolve_surface_gains(lambda1, lambda2, nominal);
        return ism_equivalent_loop(nominal, human_inertia, gains.lambda1, gains.lambda2);
      },
      py::arg("model"), py::arg("human_inertia"), py::arg("lambda1") = kNaN,
      py::arg("lambda2") = kNaN,
      "ISM's equivalent control (19) as a PD: k_p = Jm lambda2 / k - 1, k_d = Jm lambda1 / k "
      "(NaN gains resolved as in the controller: lambda2 = k/Jm, lambda1 = 2 sqrt(lambda2)).");
  m.def("closed_loop_transfer", &closed_loop_transfer, py::arg("loop"), "F(s) of Eq. (17).");
  m.def("loop_transfer", &loop_transfer, py::arg("loop"),
        "L(s) = (k_p + s k_d) / ((Jm/k) s^2 + c0).");
  m.def(
      "closed_loop_poles", [](const PdLoop& loop) { return to_array(closed_loop_poles(loop)); },
      py::arg("loop"), "The two roots of F's denominator [1/s].");
  m.def("continuous_stable", &continuous_stable, py::arg("loop"), "k_p > -c0 and k_d > 0.");
  m.def("paper_gain_margin", &paper_gain_margin, py::arg("loop"), "mu_g = k_p + c0 [-].");
  m.def("classical_gain_margin", &classical_gain_margin, py::arg("loop"),
        "The factor on the loop gain that destabilises the continuous loop [-] (inf if none).");

  StructBinder<GainCrossover>(m, "GainCrossover", "|L(j omega)| = 1.")
      .readonly("omega", &GainCrossover::omega, "[rad/s]")
      .readonly("phase_margin", &GainCrossover::phase_margin, "[rad]")
      .readonly("delay", &GainCrossover::delay, "[s]")
      .finish();
  StructBinder<CrossoverAnalysis>(m, "CrossoverAnalysis", "Gain crossovers and delay margin.")
      .readonly("crossovers", &CrossoverAnalysis::crossovers, "ascending in omega")
      .readonly("delay_margin", &CrossoverAnalysis::delay_margin, "[s]")
      .finish();
  m.def("crossover_analysis", &crossover_analysis, py::arg("loop"));

  py::enum_<DerivativeKind>(m, "DerivativeKind")
      .value("BACKWARD_DIFFERENCE", DerivativeKind::kBackwardDifference)
      .value("SAMPLED_RATE", DerivativeKind::kSampledRate);
  StructBinder<SampledLoopSettings>(m, "SampledLoopSettings", "The sampled-data loop model.")
      .field("control_rate", &SampledLoopSettings::control_rate, "1 / T [Hz]")
      .field("delay_samples", &SampledLoopSettings::delay_samples, "N [-]")
      .field("derivative", &SampledLoopSettings::derivative, "how e' is formed")
      .finish();
  StructBinder<SampledStability>(m, "SampledStability", "Stability of the sampled loop.")
      .readonly("spectral_radius", &SampledStability::spectral_radius, "[-]")
      .readonly("stable", &SampledStability::stable, "spectral_radius < 1")
      .readonly("decay_rate", &SampledStability::decay_rate, "ln(radius) / T [1/s]")
      .finish();
  m.def(
      "sampled_state_matrix",
      [](const PdLoop& loop, const SampledLoopSettings& settings) {
        return matrix_array(sampled_state_matrix(loop, settings));
      },
      py::arg("loop"), py::arg("settings") = SampledLoopSettings{},
      "The discrete closed-loop state matrix as a 2-D array.");
  m.def("sampled_stability", &sampled_stability, py::arg("loop"),
        py::arg("settings") = SampledLoopSettings{});
  m.def("sampled_gain_margin", &sampled_gain_margin, py::arg("loop"),
        py::arg("settings") = SampledLoopSettings{});

  StructBinder<PdLoopMargins>(m, "PdLoopMargins", "Every margin of one PD loop.")
      .readonly("loop", &PdLoopMargins::loop, "")
      .readonly("continuous_stable", &PdLoopMargins::continuous_stable, "")
      .readonly("paper_gain_margin", &PdLoopMargins::paper_gain_margin, "mu_g [-]")
      .readonly("classical_gain_margin", &PdLoopMargins::classical_gain_margin, "[-]")
      .readonly("dominant_pole_real", &PdLoopMargins::dominant_pole_real, "[1/s]")
      .readonly("delay_margin", &PdLoopMargins::delay_margin, "[s]")
      .readonly("sampled", &PdLoopMargins::sampled, "")
      .readonly("sampled_gain_margin", &PdLoopMargins::sampled_gain_margin, "[-]")
      .finish();
  m.def("pd_loop_margins", &pd_loop_margins, py::arg("loop"),
        py::arg("settings") = SampledLoopSettings{});

  StructBinder<PdMarginSweepSettings>(m, "PdMarginSweepSettings",
                                      "SM (k_p = -1) against ISM (k_p = 0) over human inertia.")
      .field("model", &PdMarginSweepSettings::model, "k, Jm, Jl")
      .field("sm_lambda", &PdMarginSweepSettings::sm_lambda, "[rad/s]; NaN = lambda1")
      .field("lambda1", &PdMarginSweepSettings::lambda1, "[rad/s]; NaN = 2 sqrt(k/Jm)")
      .field("min_human_inertia", &PdMarginSweepSettings::min_human_inertia, "[kg m^2]")
      .field("max_human_inertia", &PdMarginSweepSettings::max_human_inertia, "[kg m^2]")
      .field("points", &PdMarginSweepSettings::points, "[-]")
      .field("sampling", &PdMarginSweepSettings::sampling, "")
      .finish();
  StructBinder<PdMarginPoint>(m, "PdMarginPoint", "One human inertia of the sweep.")
      .readonly("human_inertia", &PdMarginPoint::human_inertia, "[kg m^2]")
      .readonly("sm", &PdMarginPoint::sm, "")
      .readonly("ism", &PdMarginPoint::ism, "")
      .finish();
  m.def("pd_margin_sweep", &pd_margin_sweep, py::arg("settings") = PdMarginSweepSettings{});
}

void bind_boundary(py::module_& m) {
  StructBinder<BoundaryDynamics>(m, "BoundaryDynamics",
                                 "The sliding variable inside the boundary layer of ILA/ILAR, "
                                 "Eqs. (23)-(25) derived again (ERRATA 5).")
      .field("switching_gain", &BoundaryDynamics::switching_gain, "g [Nm]")
      .field("boundary_layer", &BoundaryDynamics::boundary_layer, "Phi [Nm/s]")
      .field("spring_stiffness", &BoundaryDynamics::spring_stiffness, "nominal k [Nm/rad]")
      .field("motor_inertia", &BoundaryDynamics::motor_inertia, "nominal Jm [kg m^2]")
      .field("resonator_frequency", &BoundaryDynamics::resonator_frequency, "wr / 2 pi [Hz]")
      .field("resonator_damping", &BoundaryDynamics::resonator_damping, "psi [-]")
      .field("resonator_gain", &BoundaryDynamics::resonator_gain, "k_r [s/Nm]; 0 = ILA")
      .field("lambda1", &BoundaryDynamics::lambda1, "[rad/s]; NaN = 2 sqrt(k/Jm)")
      .field("lambda2", &BoundaryDynamics::lambda2, "[rad^2/s^2]; NaN = k/Jm")
      .finish()
      .def_property_readonly("omega_r", &BoundaryDynamics::omega_r, "[rad/s]")
      .def_property_readonly("alpha", &BoundaryDynamics::alpha, "g (k/Jm) / Phi [1/s]")
      .def_property_readonly("beta", &BoundaryDynamics::beta, "g (k/Jm) k_r [1/s]")
      .def("validate", &BoundaryDynamics::validate, py::arg("prefix") = "boundary");

  m.def(
      "boundary_dynamics_from",
      [](const py::object& controller) {
        return boundary_dynamics_from(controller_config_of(controller));
      },
      py::arg("controller"),
      "The boundary dynamics of a controller configuration (scenario.controller, a Scenario or "
      "a dict of controller fields).");
  StructBinder<CubicCoefficients>(m, "CubicCoefficients", "s^3 + a s^2 + b s + c")
      .readonly("a", &CubicCoefficients::a, "[1/s]")
      .readonly("b", &CubicCoefficients::b, "[1/s^2]")
      .readonly("c", &CubicCoefficients::c, "[1/s^3]")
      .finish();
  m.def("boundary_denominator", &boundary_denominator, py::arg("dynamics"),
        "a, b, c of Eq. (25) corrected: a = alpha + 2 psi wr, b = wr^2 + 2 psi wr alpha, "
        "c = wr^2 (alpha + beta).");
  m.def("boundary_transfer", &boundary_transfer, py::arg("dynamics"), "eta -> w, Eq. (25).");
  m.def("ila_boundary_transfer", &ila_boundary_transfer, py::arg("dynamics"), "1 / (s + alpha)");
  m.def("resonator_notch", &resonator_notch, py::arg("dynamics"), "N(s) alone.");
  m.def("notch_depth", &notch_depth, py::arg("dynamics"), "|N(j wr)| = 2 psi wr^2 [1/s^2].");
  m.def("boundary_error_transfer", &boundary_error_transfer, py::arg("dynamics"), "eta -> e.");
  StructBinder<ResonatorGainBound>(m, "ResonatorGainBound", "The stable interval of k_r.")
      .readonly("lower", &ResonatorGainBound::lower, "-1 / Phi [s/Nm]")
      .readonly("upper", &ResonatorGainBound::upper, "[s/Nm]")
      .finish();
  m.def("resonator_gain_bound", &resonator_gain_bound, py::arg("dynamics"));
  m.def("boundary_stable", &boundary_stable, py::arg("dynamics"));
  StructBinder<ResonanceGain>(m, "ResonanceGain", "|eta -> e| at wr, ILAR against ILA.")
      .readonly("ilar", &ResonanceGain::ilar, "")
      .readonly("ila", &ResonanceGain::ila, "")
      .readonly("relative", &ResonanceGain::relative, "ilar / ila [-]")
      .finish();
  m.def("error_gain_at_resonance", &error_gain_at_resonance, py::arg("dynamics"));
  StructBinder<BoundarySweepSettings>(m, "BoundarySweepSettings", "Peak search grid.")
      .field("min_frequency", &BoundarySweepSettings::min_frequency, "[Hz]")
      .field("max_frequency", &BoundarySweepSettings::max_frequency, "[Hz]")
      .field("points", &BoundarySweepSettings::points, "[-]")
      .finish();
  StructBinder<BoundarySweepPoint>(m, "BoundarySweepPoint", "One (psi, k_r) pair.")
      .readonly("resonator_damping", &BoundarySweepPoint::resonator_damping, "psi [-]")
      .readonly("resonator_gain", &BoundarySweepPoint::resonator_gain, "k_r [s/Nm]")
      .readonly("gain_bound", &BoundarySweepPoint::gain_bound, "[s/Nm]")
      .readonly("stable", &BoundarySweepPoint::stable, "")
      .readonly("at_resonance", &BoundarySweepPoint::at_resonance, "")
      .readonly("relative_peak", &BoundarySweepPoint::relative_peak, "[-]")
      .readonly("peak_frequency", &BoundarySweepPoint::peak_frequency, "[Hz]")
      .finish();
  m.def(
      "boundary_sweep",
      [](const BoundaryDynamics& base, const DoubleArray& damping, const DoubleArray& gain,
         const BoundarySweepSettings& settings) {
        return boundary_sweep(base, as_span(damping, "resonator_damping"),
                              as_span(gain, "resonator_gain"), settings);
      },
      py::arg("base"), py::arg("resonator_damping"), py::arg("resonator_gain"),
      py::arg("settings") = BoundarySweepSettings{}, "Every (psi, k_r) pair, psi outermost.");
}

}  // namespace

void bind_analysis(py::module_& m) {
  bind_transfer_function(m);
  bind_state_space(m);
  bind_pd_loop(m);
  bind_boundary(m);
}

}  // namespace seaforce::python
