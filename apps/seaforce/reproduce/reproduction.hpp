#pragma once
/// The experiments of the catalogue, planned for one reproduction and evaluated as their runs
/// finish (runner.hpp's ExperimentDone).
///
///   Reproduction reproduction(context, report);
///   run_plan(reproduction.plan(), runner, [&](ExperimentResult& e) { reproduction.evaluate(e); });
///   reproduction.finish();

#include <vector>

#include "reproduce/catalogue.hpp"
#include "reproduce/experiment.hpp"

namespace seaforce::reproduce {

class Reproduction {
 public:
  Reproduction(EvaluationContext context, Report& report);

  /// One ExperimentSpec per experiment of the catalogue, in its order.
  [[nodiscard]] const std::vector<ExperimentSpec>& plan() const noexcept { return plan_; }

  /// Writes the experiment's traces, lets the experiment add its figures, numbers, section and
  /// claims to the report, then releases its traces. `result.spec` points into plan().
  void evaluate(ExperimentResult& result);
  /// The comparisons across experiments; call once after the last experiment.
  void finish();

 private:
  void write_traces(const ExperimentResult& result) const;

  EvaluationContext context_;
  Report& report_;
  Catalogue catalogue_;
  std::vector<ExperimentSpec> plan_;
  Findings findings_;
};

}  // namespace seaforce::reproduce
