/// The compiled half of the `seaforce` package. python/seaforce/__init__.py re-exports it.

#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_seaforce, m) {
  m.doc() = "seaforce: robust force control of series elastic actuators (compiled core)";
  m.attr("__version__") = SEAFORCE_VERSION;
  seaforce::python::bind_errors(m);
  seaforce::python::bind_config(m);
  seaforce::python::bind_controller_io(m);
  seaforce::python::bind_controllers(m);
  seaforce::python::bind_metrics(m);
  seaforce::python::bind_sim(m);
  seaforce::python::bind_analysis(m);
  seaforce::python::bind_filters(m);
}
