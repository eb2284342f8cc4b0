#include "reproduce/reproduction.hpp"

#include <stdexcept>

#include "seaforce/config/scenario_yaml.hpp"

namespace seaforce::reproduce {

Scenario EvaluationContext::load(const std::string& config) const {
  return load_run_scenario({"", "", config, {}}, configs_dir, model);
}

std::string EvaluationContext::trace_file(const RunSpec& run) const {
  return "traces/" + run.id + std::string(io::file_extension(trace_format));
}

Reproduction::Reproduction(EvaluationContext context, Report& report)
    : context_(std::move(context)), report_(report), catalogue_(catalogue()) {
  report_.quick = context_.plan.quick;
  for (const auto& experiment : catalogue_.experiments) {
    plan_.push_back(experiment->plan(context_.plan));
  }
}

void Reproduction::write_traces(const ExperimentResult& result) const {
  std::filesystem::create_directories(context_.out_dir / "traces");
  for (const RunResult& r : result.runs) {
    if (!r.trace) continue;
    io::write_trace(context_.out_dir / context_.trace_file(r.spec), *r.trace, context_.trace_format,
                    {to_yaml(r.scenario)});
  }
}

void Reproduction::evaluate(ExperimentResult& result) {
  std::size_t index = 0;
  while (index < plan_.size() && &plan_[index] != result.spec) ++index;
  if (index == plan_.size()) {
    throw std::logic_error("reproduce: the result of an experiment that is not in the plan");
  }
  write_traces(result);
  catalogue_.experiments[index]->evaluate(result, context_, findings_, report_);
  for (RunResult& r : result.runs) r.trace.reset();
}

void Reproduction::finish() {
  for (const auto& comparison : catalogue_.comparisons) comparison->conclude(findings_, report_);
}

}  // namespace seaforce::reproduce
