#include "seaforce/sim/streamed_run.hpp"

#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

const StreamedRun& StreamedRunner::run(const Scenario& scenario,
                                       const RunMetricsStreamSettings& settings) {
  if (settings.samples != scenario.sim.control_steps() ||
      settings.sample_period != scenario.sim.control_period()) {
    throw ConfigError("streamed run: the metric settings are for " +
                      std::to_string(settings.samples) + " samples every " +
                      format_number(settings.sample_period) + " s, the scenario runs " +
                      std::to_string(scenario.sim.control_steps()) + " every " +
                      format_number(scenario.sim.control_period()) + " s");
  }
  // SimulatedSea validates the scenario.
  SimulatedSea sea(scenario);
  reference_.tabulate(scenario.reference, scenario.sim.duration, settings.sample_period,
                      settings.samples);
  AnyController controller = make_controller(scenario.controller, scenario.sim.control_period());
  if (!stream_ || !(stream_->settings() == settings)) {
    stream_.reset();
    stream_.emplace(settings);
  }
  stream_->reset();
  // Periods inside the boundary layer count only for the laws that have one (ILA, ILAR).
  const double* boundary_layer = find_number(scenario.controller, "boundary_layer");
  StreamingTraceSink sink(*stream_, defined_columns(scenario.controller.kind()),
                          boundary_layer != nullptr ? *boundary_layer : kNaN);
  controller.reset();
  run_closed_loop(sea, controller, reference_, sink);
  sink.counts(result_);
  result_.metrics = stream_->finish();
  return result_;
}

}  // namespace seaforce
