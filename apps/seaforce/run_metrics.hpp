#pragma once
/// metrics.json of `seaforce simulate`: the metrics of sim/run_metrics.hpp (the whole run
/// and the windows of the scenario's human schedule) as JSON.

#include <nlohmann/json.hpp>

#include "json_number.hpp"
#include "seaforce/sim/run_metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce::cli {

/// The metrics of a run as JSON (json_number(), NaN written as "nan": null is reserved for "not
/// applicable").
[[nodiscard]] nlohmann::json run_metrics_json(const Scenario& scenario, const Trace& trace);

}  // namespace seaforce::cli
