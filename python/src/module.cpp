/// The compiled half of the `seaforce` package. python/seaforce/__init__.py re-exports it.

#include <pybind11/pybind11.h>

#include <string>

#include "bindings.hpp"
#include "seaforce/core/build_info.hpp"
#ifdef SEAFORCE_MUJOCO_AVAILABLE
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#endif

PYBIND11_MODULE(_seaforce, m) {
  m.doc() = "seaforce: robust force control of series elastic actuators (compiled core)";
#ifdef SEAFORCE_MUJOCO_AVAILABLE
  seaforce::register_mujoco_plant_engine();  // sim.engine = "mujoco" from Python
#endif
  const seaforce::BuildInfo build = seaforce::build_info();
  m.attr("__version__") = std::string(build.version);
  m.def(
      "build_info",
      [build] {
        pybind11::dict d;
        d["version"] = std::string(build.version);
        d["revision"] = std::string(build.revision);
        d["compiler"] = std::string(build.compiler);
        d["standard_library"] = std::string(build.standard_library);
        return d;
      },
      "The version, git revision, compiler and C++ standard library this module was built with.");
  seaforce::python::bind_errors(m);
  seaforce::python::bind_config(m);
  seaforce::python::bind_controller_io(m);
  seaforce::python::bind_controllers(m);
  seaforce::python::bind_metrics(m);
  seaforce::python::bind_sim(m);
  seaforce::python::bind_analysis(m);
  seaforce::python::bind_filters(m);
  seaforce::python::bind_sweep(m);
  seaforce::python::bind_tune(m);
  seaforce::python::bind_identify(m);
}
