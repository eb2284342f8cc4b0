/// The robust tuner from Python (seaforce/tune/tuner.hpp): a Tuner built from a base scenario's
/// YAML and the options of `seaforce tune`, run whole in C++ (the GIL released) or generation by
/// generation through a Python callable that evaluates a batch of candidates (on a dask cluster,
/// python/seaforce/tuning.py), and the candidates' outcomes, which pickle so that a worker can
/// send them back.
///
///   t = seaforce._seaforce.Tuner(yaml, "configs/x.yaml", controller="ila",
///                                parameters=["controller.boundary_layer=5:40"], budget=12)
///   r = t.run()                                   # dict: every evaluation as numpy arrays
///   r = t.run_batched(lambda candidates, seed: [t.evaluate(c, seed) for c in candidates])

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/sweep/perturbation.hpp"
#include "seaforce/tune/tuner.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

// The fields of a CandidateOutcome, in the order of its pickled state.
py::tuple outcome_state(const CandidateOutcome& c) {
  return py::make_tuple(c.values, c.feasible, c.simulated, c.infeasible_reason, c.objective,
                        c.samples, c.diverged, c.sample_values, c.limit_violation);
}

CandidateOutcome outcome_from_state(const py::tuple& t) {
  if (t.size() != 9) throw py::value_error("TuneCandidate: a pickled state has 9 fields");
  CandidateOutcome c;
  c.values = t[0].cast<std::vector<double>>();
  c.feasible = t[1].cast<bool>();
  c.simulated = t[2].cast<bool>();
  c.infeasible_reason = t[3].cast<std::string>();
  c.objective = t[4].cast<double>();
  c.samples = t[5].cast<std::size_t>();
  c.diverged = t[6].cast<std::size_t>();
  c.sample_values = t[7].cast<std::vector<double>>();
  c.limit_violation = t[8].cast<double>();
  return c;
}

// The fields of a SampleOutcome, in the order of its pickled state.
py::tuple sample_state(const SampleOutcome& o) {
  return py::make_tuple(o.value, o.diverged, o.divergence_reason, o.limit_values);
}

SampleOutcome sample_from_state(const py::tuple& t) {
  if (t.size() != 4) throw py::value_error("TuneSample: a pickled state has 4 fields");
  SampleOutcome o;
  o.value = t[0].cast<double>();
  o.diverged = t[1].cast<bool>();
  o.divergence_reason = t[2].cast<std::string>();
  o.limit_values = t[3].cast<std::vector<double>>();
  return o;
}

py::array_t<double> numbers(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// Every evaluation as columns: index, values (evaluations x parameters), feasible, simulated,
// reason, objective, samples, diverged, limit_violation, best_so_far and sample_values
// (evaluations x samples, NaN for a candidate rejected before simulating).
py::dict evaluations_dict(const TuneResult& r, std::size_t parameters) {
  const auto n = static_cast<py::ssize_t>(r.evaluations.size());
  std::size_t samples = 0;
  for (const TuneEvaluation& e : r.evaluations) {
    samples = std::max(samples, e.outcome.sample_values.size());
  }
  py::array_t<std::int64_t> index(n);
  py::array_t<double> values({n, static_cast<py::ssize_t>(parameters)});
  py::array_t<bool> feasible(n);
  py::array_t<bool> simulated(n);
  py::array_t<double> objective(n);
  py::array_t<std::int64_t> sample_count(n);
  py::array_t<std::int64_t> diverged(n);
  py::array_t<double> violation(n);
  py::array_t<double> best_so_far(n);
  py::array_t<double> sample_values({n, static_cast<py::ssize_t>(samples)});
  py::list reasons;
  auto x = values.mutable_unchecked<2>();
  auto s = sample_values.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const TuneEvaluation& e = r.evaluations[static_cast<std::size_t>(i)];
    const CandidateOutcome& c = e.outcome;
    index.mutable_at(i) = static_cast<std::int64_t>(e.index);
    for (std::size_t k = 0; k < parameters; ++k) x(i, static_cast<py::ssize_t>(k)) = c.values[k];
    feasible.mutable_at(i) = c.feasible;
    simulated.mutable_at(i) = c.simulated;
    objective.mutable_at(i) = c.objective;
    sample_count.mutable_at(i) = static_cast<std::int64_t>(c.samples);
    diverged.mutable_at(i) = static_cast<std::int64_t>(c.diverged);
    violation.mutable_at(i) = c.limit_violation;
    best_so_far.mutable_at(i) = e.best_so_far;
    for (std::size_t k = 0; k < samples; ++k) {
      s(i, static_cast<py::ssize_t>(k)) = k < c.sample_values.size() ? c.sample_values[k] : kNaN;
    }
    reasons.append(c.infeasible_reason);
  }
  py::dict out;
  out["index"] = index;
  out["values"] = values;
  out["feasible"] = feasible;
  out["simulated"] = simulated;
  out["reason"] = reasons;
  out["objective"] = objective;
  out["samples"] = sample_count;
  out["diverged"] = diverged;
  out["limit_violation"] = violation;
  out["best_so_far"] = best_so_far;
  out["sample_values"] = sample_values;
  return out;
}

py::dict result_dict(const Tuner& tuner, const TuneResult& r) {
  py::dict out;
  out["start"] = r.start;
  out["evaluations"] = evaluations_dict(r, tuner.parameters().size());
  out["best"] = r.best ? py::object(py::int_(*r.best)) : py::object(py::none());
  out["held_out_seed"] = r.held_out_seed;
  out["held_out_start"] = r.held_out_start;
  out["held_out_tuned"] = r.best ? py::cast(r.held_out_tuned) : py::object(py::none());
  out["population"] = r.population;
  out["generations"] = r.generations;
  out["trustworthy"] = r.tuned_is_trustworthy();
  return out;
}

}  // namespace

void bind_tune(py::module_& m) {
  py::class_<CandidateOutcome>(m, "TuneCandidate",
                               "One tuning candidate on one set of Monte Carlo samples "
                               "(seaforce/tune/tuner.hpp's CandidateOutcome).")
      .def_property_readonly(
          "values", [](const CandidateOutcome& c) { return numbers(c.values); },
          "One value per tuned parameter, in the fields' units.")
      .def_readonly("feasible", &CandidateOutcome::feasible)
      .def_readonly("simulated", &CandidateOutcome::simulated,
                    "False when rejected before simulating (invalid, or an analytic check).")
      .def_readonly("reason", &CandidateOutcome::infeasible_reason,
                    "Why it is infeasible; empty when it is feasible.")
      .def_readonly("objective", &CandidateOutcome::objective,
                    "The statistic of the metric over the samples; NaN unless every sample ran "
                    "without diverging to a finite value.")
      .def_readonly("samples", &CandidateOutcome::samples)
      .def_readonly("diverged", &CandidateOutcome::diverged)
      .def_property_readonly(
          "sample_values", [](const CandidateOutcome& c) { return numbers(c.sample_values); },
          "The metric per sample.")
      .def_readonly("limit_violation", &CandidateOutcome::limit_violation)
      .def(py::pickle(&outcome_state, &outcome_from_state))
      .def("__repr__", [](const CandidateOutcome& c) {
        return "seaforce.TuneCandidate(feasible=" + std::string(c.feasible ? "True" : "False") +
               ", objective=" + py::repr(py::float_(c.objective)).cast<std::string>() +
               ", samples=" + std::to_string(c.samples) + ")";
      });

  py::class_<SampleOutcome>(m, "TuneSample",
                            "What a tuning candidate keeps of one Monte Carlo sample "
                            "(seaforce/tune/tuner.hpp's SampleOutcome): the pieces "
                            "Tuner.simulate_samples() returns and Tuner.combine() takes.")
      .def_readonly("value", &SampleOutcome::value, "The metric.")
      .def_readonly("diverged", &SampleOutcome::diverged)
      .def_readonly("divergence_reason", &SampleOutcome::divergence_reason)
      .def_readonly("limit_values", &SampleOutcome::limit_values,
                    "Each limit's metric, in the order the limits were given.")
      .def(py::pickle(&sample_state, &sample_from_state))
      .def("__repr__", [](const SampleOutcome& o) {
        return "seaforce.TuneSample(value=" + py::repr(py::float_(o.value)).cast<std::string>() +
               ", diverged=" + std::string(o.diverged ? "True" : "False") + ")";
      });

  py::class_<Tuner>(m, "Tuner",
                    "A robust tuning problem (seaforce/tune/tuner.hpp), checked when built. "
                    "seaforce.tune() is the way to use it.")
      .def(py::init([](const std::string& yaml, const std::string& source_name,
                       const std::string& controller, std::vector<std::string> overrides,
                       std::vector<std::string> parameters, std::size_t monte_carlo,
                       std::vector<std::string> perturbations, const std::string& distribution,
                       std::uint64_t seed, std::uint64_t held_out_seed, std::string metric,
                       const std::string& statistic, std::vector<std::string> limits,
                       std::size_t budget, unsigned threads) {
             ScenarioBuilder base;
             base.merge_yaml(yaml, source_name);
             TuneSpec spec;
             spec.controller = controller;
             spec.overrides = std::move(overrides);
             spec.parameters = std::move(parameters);
             spec.monte_carlo = monte_carlo;
             spec.perturbations = std::move(perturbations);
             spec.distribution = parse_distribution(distribution);
             spec.seed = seed;
             spec.held_out_seed = held_out_seed;
             spec.metric = std::move(metric);
             spec.statistic = parse_tune_statistic(statistic);
             spec.limits = std::move(limits);
             spec.budget = budget;
             spec.threads = threads;
             return Tuner(base, std::move(spec));
           }),
           py::arg("yaml"), py::arg("source_name") = "<string>", py::arg("controller") = "",
           py::arg("overrides") = std::vector<std::string>{},
           py::arg("parameters") = std::vector<std::string>{}, py::arg("monte_carlo") = 0,
           py::arg("perturbations") = std::vector<std::string>{},
           py::arg("distribution") = "uniform", py::arg("seed") = 1, py::arg("held_out_seed") = 0,
           py::arg("metric") = "whole_run.rms", py::arg("statistic") = "mean",
           py::arg("limits") = std::vector<std::string>{}, py::arg("budget") = 60,
           py::arg("threads") = 2,
           "yaml: the base scenario as YAML text (source_name names it in messages); the other "
           "arguments are the options of `seaforce tune`: controller (--controller, '' for the "
           "scenario's), overrides ('key=value', --set), parameters ('key=LO:HI[:log]', "
           "--param), monte_carlo, perturbations ('key=REL%'), distribution, seed, "
           "held_out_seed (0: seed + 1), metric, statistic, limits ('metric<=bound'), budget, "
           "threads. Raises ConfigError naming the option.")
      .def_property_readonly("parameters",
                             [](const Tuner& t) {
                               std::vector<std::string> keys;
                               for (const TunedParameter& p : t.parameters()) keys.push_back(p.key);
                               return keys;
                             })
      .def_property_readonly("start", &Tuner::start)
      .def_property_readonly("population", &Tuner::population)
      .def_property_readonly("generations", &Tuner::generations)
      .def_property_readonly("held_out_seed", &Tuner::held_out_seed)
      .def_property_readonly("higher_is_better", &Tuner::higher_is_better)
      .def_property_readonly("metric", [](const Tuner& t) { return t.spec().metric; })
      .def_property_readonly(
          "statistic", [](const Tuner& t) { return std::string(to_string(t.spec().statistic)); })
      .def_property_readonly("seed", [](const Tuner& t) { return t.spec().seed; })
      .def(
          "scenario_at",
          [](const Tuner& t, const std::vector<double>& values) { return t.scenario_at(values); },
          py::arg("values"),
          "The unperturbed scenario with these parameter values. Raises ConfigError.")
      .def(
          "evaluate",
          [](const Tuner& t, const std::vector<double>& values, std::uint64_t seed) {
            return t.evaluate(values, seed);
          },
          py::arg("values"), py::arg("seed"), py::call_guard<py::gil_scoped_release>(),
          "One candidate on the Monte Carlo samples of seed: a TuneCandidate.")
      .def_property_readonly("samples_per_candidate", &Tuner::samples_per_candidate)
      .def(
          "rejection",
          [](const Tuner& t, const std::vector<double>& values, std::uint64_t seed) {
            return t.rejection(values, seed);
          },
          py::arg("values"), py::arg("seed"),
          "The TuneCandidate of a candidate rejected before simulating, else None. evaluate() "
          "is rejection(), else combine() of simulate_samples() over all samples.")
      .def(
          "simulate_samples",
          [](const Tuner& t, const std::vector<double>& values, std::uint64_t seed,
             std::size_t first,
             std::size_t count) { return t.simulate_samples(values, seed, first, count); },
          py::arg("values"), py::arg("seed"), py::arg("first"), py::arg("count"),
          py::call_guard<py::gil_scoped_release>(),
          "Samples [first, first + count) of a candidate: a list of TuneSample. Raises "
          "ConfigError for an invalid candidate or range.")
      .def(
          "combine",
          [](const Tuner& t, const std::vector<double>& values,
             const std::vector<SampleOutcome>& samples) { return t.combine(values, samples); },
          py::arg("values"), py::arg("samples"),
          "The TuneCandidate of a simulated candidate from all its TuneSamples in order "
          "(evaluate()'s outcome). Raises ConfigError for another number of samples.")
      .def(
          "run",
          [](const Tuner& t) {
            TuneResult r;
            {
              const py::gil_scoped_release unlocked;
              r = t.run();
            }
            return result_dict(t, r);
          },
          "The whole search and the held-out check, in C++ on `threads` threads.")
      .def(
          "run_batched",
          [](const Tuner& t, const py::function& evaluate_batch) {
            // Called with the GIL held: the optimiser's work between two batches is small.
            const BatchEvaluation batch = [&](const std::vector<std::vector<double>>& candidates,
                                              std::uint64_t seed) {
              return evaluate_batch(candidates, seed).cast<std::vector<CandidateOutcome>>();
            };
            return result_dict(t, t.run_batched(batch));
          },
          py::arg("evaluate_batch"),
          "The search with every evaluation done by evaluate_batch(candidates, seed), a list of "
          "lists of parameter values, which returns one TuneCandidate per candidate, in order, "
          "equal to evaluate(candidate, seed): a generation per call, then the held-out start "
          "and choice. The result equals run()'s.");
}

}  // namespace seaforce::python
