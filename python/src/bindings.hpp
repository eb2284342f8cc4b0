#pragma once
/// The parts of the extension module `seaforce._seaforce`, one per library area. module.cpp calls
/// them in dependency order: a type used as a default argument must be registered first.

#include <pybind11/pybind11.h>

namespace seaforce::python {

void bind_errors(pybind11::module_& m);         ///< ConfigError
void bind_config(pybind11::module_& m);         ///< Scenario, Section, load_config
void bind_controller_io(pybind11::module_& m);  ///< ControllerInput/Output/Status, kinds
void bind_controllers(pybind11::module_& m);    ///< the laws, AnyController, make_controller
void bind_metrics(pybind11::module_& m);        ///< metrics on numpy arrays
void bind_sim(pybind11::module_& m);            ///< simulate, SimulationResult, SimulatedSea
void bind_analysis(pybind11::module_& m);       ///< transfer functions, Eq. (17), Eq. (25)
void bind_filters(pybind11::module_& m);        ///< the discrete filters of the laws and sensors
void bind_sweep(pybind11::module_& m);          ///< SweepPlan: the runs of a sweep
void bind_tune(pybind11::module_& m);           ///< Tuner, TuneCandidate: robust tuning
void bind_identify(pybind11::module_& m);       ///< identify_fields, simulate_logged_run

}  // namespace seaforce::python
