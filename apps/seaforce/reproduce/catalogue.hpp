#pragma once
/// Every experiment of `seaforce reproduce`, once, in report order: plan, run and report iterate
/// this list.

#include <memory>
#include <vector>

#include "reproduce/experiment.hpp"

namespace seaforce::reproduce {

struct Catalogue {
  std::vector<std::unique_ptr<const Experiment>> experiments;
  std::vector<std::unique_ptr<const Comparison>> comparisons;  ///< drawn after every experiment
};

[[nodiscard]] Catalogue catalogue();

}  // namespace seaforce::reproduce
