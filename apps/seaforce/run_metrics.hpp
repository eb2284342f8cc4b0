#pragma once
/// metrics.json of `seaforce simulate`: the metrics of analysis/run_metrics.hpp (the whole run
/// and the windows of the scenario's human schedule) as JSON.

#include <nlohmann/json.hpp>

#include "seaforce/analysis/run_metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce::cli {

/// A number for the JSON files: finite values as numbers, NaN as the string "nan" and infinities
/// as "inf" / "-inf" (JSON has no such numbers). null is reserved for "not applicable".
[[nodiscard]] nlohmann::json json_number(double value);

/// The metrics of a run as JSON (json_number()).
[[nodiscard]] nlohmann::json run_metrics_json(const Scenario& scenario, const Trace& trace);

}  // namespace seaforce::cli
