#pragma once
/// The result of one run of a sweep: where it sits and its summary metrics.

#include <cstddef>
#include <vector>

#include "seaforce/sweep/run_summary.hpp"

namespace seaforce {

struct SweepRow {
  std::size_t run = 0;            ///< index in the plan (SweepLayout::locate())
  std::vector<double> perturbed;  ///< the perturbed fields' values, one per perturbation
  RunSummary summary;
};

}  // namespace seaforce
