/// The sweep library from Python (seaforce/sweep/sweep.hpp): a SweepPlan built from a base
/// scenario's YAML and the sweep's options, whose runs are simulated by index range with the GIL
/// released, and the statistics of its rows. python/seaforce/sweep.py builds seaforce.sweep() on
/// it, locally or on a dask cluster.
///
///   plan = seaforce.SweepPlan(yaml, "configs/x.yaml", controllers=["ila", "ilar"],
///                             parameters=["human.stiffness=10:1000:3:log"])
///   rows = plan.run(0, plan.runs, threads=2)   # dict of numpy arrays, one entry per run

#include "seaforce/sweep/sweep.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

template <typename T>
py::array_t<T> matrix(std::size_t rows, std::size_t columns) {
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
}

// The rows as columns: run, controller, grid_point, sample (indices), perturbed (runs x
// perturbations), diverged, divergence_reason, divergence_time, values and defined (runs x
// metrics; NaN where undefined).
py::dict rows_dict(const SweepLayout& layout, const std::vector<SweepRow>& rows) {
  const std::size_t n = rows.size();
  py::array_t<std::int64_t> run(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> controller(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> grid_point(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> sample(static_cast<py::ssize_t>(n));
  py::array_t<bool> diverged(static_cast<py::ssize_t>(n));
  py::array_t<double> divergence_time(static_cast<py::ssize_t>(n));
  auto perturbed = matrix<double>(n, layout.perturbations.size());
  auto values = matrix<double>(n, layout.metrics.size());
  auto defined = matrix<bool>(n, layout.metrics.size());
  py::list reasons;
  auto p = perturbed.mutable_unchecked<2>();
  auto v = values.mutable_unchecked<2>();
  auto d = defined.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const SweepRow& r = rows[i];
    const SweepRunIndex at = layout.locate(r.run);
    const auto row = static_cast<py::ssize_t>(i);
    run.mutable_at(row) = static_cast<std::int64_t>(r.run);
    controller.mutable_at(row) = static_cast<std::int64_t>(at.controller);
    grid_point.mutable_at(row) = static_cast<std::int64_t>(at.grid_point);
    sample.mutable_at(row) = static_cast<std::int64_t>(at.sample);
    diverged.mutable_at(row) = r.summary.diverged;
    divergence_time.mutable_at(row) = r.summary.divergence_time;
    reasons.append(r.summary.divergence_reason);
    for (std::size_t k = 0; k < r.perturbed.size(); ++k) {
      p(row, static_cast<py::ssize_t>(k)) = r.perturbed[k];
    }
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      v(row, static_cast<py::ssize_t>(m)) = r.summary.values[m];
      d(row, static_cast<py::ssize_t>(m)) = r.summary.defined[m];
    }
  }
  py::dict out;
  out["run"] = run;
  out["controller"] = controller;
  out["grid_point"] = grid_point;
  out["sample"] = sample;
  out["perturbed"] = perturbed;
  out["diverged"] = diverged;
  out["divergence_reason"] = reasons;
  out["divergence_time"] = divergence_time;
  out["values"] = values;
  out["defined"] = defined;
  return out;
}

py::dict point_dict(const SweepLayout& layout, std::size_t grid_point) {
  py::dict point;
  const std::vector<double> values = layout.grid.point(grid_point);
  for (std::size_t k = 0; k < values.size(); ++k)
    point[py::str(layout.grid.ranges()[k].key)] = values[k];
  return point;
}

// Statistics of rows given as run indices, divergence flags and metric values (the arrays of
// rows_dict(), concatenated in run order).
py::list statistics_list(const SweepLayout& layout, const py::array_t<std::int64_t>& run,
                         const py::array_t<bool>& diverged, const py::array_t<double>& values) {
  if (run.ndim() != 1 || diverged.ndim() != 1 || values.ndim() != 2 ||
      diverged.shape(0) != run.shape(0) || values.shape(0) != run.shape(0) ||
      values.shape(1) != static_cast<py::ssize_t>(layout.metrics.size())) {
    throw py::value_error("statistics: expected run and diverged of n entries and values of n x " +
                          std::to_string(layout.metrics.size()) + " (one column per metric)");
  }
  const auto r = run.unchecked<1>();
  const auto dv = diverged.unchecked<1>();
  const auto v = values.unchecked<2>();
  std::vector<SweepRow> rows(static_cast<std::size_t>(run.shape(0)));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto row = static_cast<py::ssize_t>(i);
    if (r(row) < 0 || static_cast<std::size_t>(r(row)) >= layout.runs()) {
      throw py::value_error("statistics: run " + std::to_string(r(row)) + " is not in the plan");
    }
    rows[i].run = static_cast<std::size_t>(r(row));
    rows[i].summary.diverged = dv(row);
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      rows[i].summary.values.push_back(v(row, static_cast<py::ssize_t>(m)));
    }
  }
  py::list out;
  for (const GroupStatistics& g : sweep_statistics(layout, rows)) {
    py::dict group;
    group["controller"] = layout.controllers[g.controller];
    group["parameters"] = point_dict(layout, g.grid_point);
    group["runs"] = g.runs;
    group["diverged"] = g.diverged;
    group["diverged_samples"] = g.diverged_samples;
    py::dict metrics;
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      const MetricStatistics& s = g.metrics[m];
      py::dict one;
      one["count"] = s.count;
      one["mean"] = s.mean;
      one["std"] = s.std;
      one["worst"] = s.worst;
      metrics[py::str(layout.metrics[m])] = one;
    }
    group["metrics"] = metrics;
    out.append(group);
  }
  return out;
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepPlan>(m, "SweepPlan",
                        "The runs of a sweep (seaforce/sweep/sweep_plan.hpp): every controller at "
                        "every grid point for every Monte Carlo sample, numbered in that order.")
      .def(py::init([](const std::string& yaml, const std::string& source_name,
                       std::vector<std::string> controllers, std::vector<std::string> overrides,
                       std::vector<std::string> parameters, std::size_t monte_carlo,
                       std::vector<std::string> perturbations, const std::string& distribution,
                       std::uint64_t seed) {
             ScenarioBuilder base;
             base.merge_yaml(yaml, source_name);
             SweepSpec spec;
             spec.controllers = std::move(controllers);
             spec.overrides = std::move(overrides);
             spec.parameters = std::move(parameters);
             spec.monte_carlo = monte_carlo;
             spec.perturbations = std::move(perturbations);
             spec.distribution = parse_distribution(distribution);
             spec.seed = seed;
             return SweepPlan(base, spec);
           }),
           py::arg("yaml"), py::arg("source_name") = "<string>",
           py::arg("controllers") = std::vector<std::string>{},
           py::arg("overrides") = std::vector<std::string>{},
           py::arg("parameters") = std::vector<std::string>{}, py::arg("monte_carlo") = 0,
           py::arg("perturbations") = std::vector<std::string>{},
           py::arg("distribution") = "uniform", py::arg("seed") = 1,
           "yaml: the base scenario as YAML text (source_name names it in messages); the other "
           "arguments are those of `seaforce sweep`: controllers (--controller), overrides "
           "('key=value', --set), parameters ('key=START:STOP:N[:log]', --param), monte_carlo, "
           "perturbations ('key=REL%', --perturb), distribution, seed. Raises ConfigError.")
      .def_property_readonly("runs", &SweepPlan::runs)
      .def_property_readonly("controllers",
                             [](const SweepPlan& p) { return p.layout().controllers; })
      .def_property_readonly("parameters",
                             [](const SweepPlan& p) {
                               std::vector<std::string> keys;
                               for (const ParameterRange& r : p.layout().grid.ranges())
                                 keys.push_back(r.key);
                               return keys;
                             })
      .def_property_readonly("grid_points",
                             [](const SweepPlan& p) { return p.layout().grid.size(); })
      .def(
          "grid_point", [](const SweepPlan& p, std::size_t g) { return p.layout().grid.point(g); },
          py::arg("index"), "The swept values of grid point index, one per parameter.")
      .def_property_readonly("monte_carlo",
                             [](const SweepPlan& p) { return p.layout().monte_carlo; })
      .def_property_readonly("perturbed",
                             [](const SweepPlan& p) {
                               std::vector<std::string> keys;
                               for (const Perturbation& q : p.layout().perturbations)
                                 keys.push_back(q.key);
                               return keys;
                             })
      .def_property_readonly("metrics", [](const SweepPlan& p) { return p.layout().metrics; })
      .def_property_readonly("units",
                             [](const SweepPlan& p) {
                               py::dict units;
                               for (const std::string& name : p.layout().metrics) {
                                 units[py::str(name)] = metric_unit(name);
                               }
                               return units;
                             })
      .def_property_readonly("warnings", &SweepPlan::warnings)
      .def_property_readonly(
          "fingerprint", &SweepPlan::fingerprint,
          "FNV-1a of everything that decides the runs: equal for parts of the same sweep.")
      .def("scenario", &SweepPlan::scenario, py::arg("run"), "The scenario of run index.")
      .def(
          "run",
          [](const SweepPlan& p, std::size_t begin, std::size_t end, unsigned threads) {
            std::vector<SweepRow> rows;
            {
              const py::gil_scoped_release release;
              rows = run_sweep(p, {begin, end}, threads);
            }
            return rows_dict(p.layout(), rows);
          },
          py::arg("begin"), py::arg("end"), py::arg("threads") = 2,
          "Simulates runs [begin, end) on threads threads and returns their rows as a dict of "
          "numpy arrays: run, controller, grid_point, sample, perturbed (runs x perturbed), "
          "diverged, divergence_reason (list), divergence_time, values and defined (runs x "
          "metrics).")
      .def(
          "statistics",
          [](const SweepPlan& p, const py::array_t<std::int64_t>& run,
             const py::array_t<bool>& diverged, const py::array_t<double>& values) {
            return statistics_list(p.layout(), run, diverged, values);
          },
          py::arg("run"), py::arg("diverged"), py::arg("values"),
          "Per controller and grid point, the count, mean, std and worst of every metric over "
          "the samples that did not diverge, from rows in run order (the arrays of run()).")
      .def("__repr__", [](const SweepPlan& p) {
        return "seaforce.SweepPlan(runs=" + std::to_string(p.runs()) +
               ", controllers=" + std::to_string(p.layout().controllers.size()) +
               ", grid_points=" + std::to_string(p.layout().grid.size()) +
               ", monte_carlo=" + std::to_string(p.layout().monte_carlo) + ")";
      });
}

}  // namespace seaforce::python
