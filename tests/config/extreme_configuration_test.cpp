// Every valid extreme configuration either runs to a finite trace or is refused at
// configuration: the numerics never end a run in NaN with success (issue 9). Each numeric field
// of the field table is set, alone, to both ends of its documented range; the plant and
// simulation fields are run with every controller, the other fields with the default one, and
// a controller's own fields with that controller.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

// Runs are 2 s long (the release at 1.4 s included): an unstable integrator overflows within a few
// hundred sub-steps.
constexpr const char* kDuration = "2";

struct Range {
  double low;
  double high;
  bool open_low;
  bool open_high;
};

// "[0, 100]", "(0, 1e+06]", ...: the documented range of a numeric field, when it is one.
std::optional<Range> parse_range(const std::string& allowed) {
  static const std::regex pattern(R"(^([\[(])\s*([-+0-9.e]+)\s*,\s*([-+0-9.e]+)\s*([\])]))");
  std::smatch m;
  if (!std::regex_search(allowed, m, pattern)) return std::nullopt;
  return Range{std::stod(m[2]), std::stod(m[3]), m[1] == "(", m[4] == ")"};
}

std::vector<std::string> extremes(const FieldInfo& f, const Range& r) {
  const double span = r.high - r.low;
  const double low = r.open_low ? r.low + 1.0e-6 * span : r.low;
  const double high = r.open_high ? r.high - 1.0e-6 * span : r.high;
  if (f.type == FieldType::kInteger) {
    return {std::to_string(static_cast<long long>(std::ceil(low))),
            std::to_string(static_cast<long long>(std::floor(high)))};
  }
  return {format_number(low), format_number(high)};
}

// The controllers to run a field with.
// Every kind for the plant and the simulation; a controller field with the first kind that
// declares it (the field table's kinds, from the registry); the rest with ILA.
std::vector<std::string> kinds_for(const FieldInfo& f) {
  if (f.path.rfind("plant.", 0) == 0 || f.path.rfind("sim.", 0) == 0) {
    std::vector<std::string> all;
    for (const ControllerRow& row : kControllerRegistry) all.emplace_back(row.name);
    return all;
  }
  if (!f.kinds.empty()) return {f.kinds.front()};
  return {"ila"};
}

struct Outcome {
  std::size_t configurations = 0;
  std::size_t refused = 0;
  std::size_t finite = 0;
  std::vector<std::string> non_finite;  // "path=value with kind: where"
  // A refusal counts only for a reason that fits the field set to its extreme: its message names
  // that field, or it is one of the two refusals below, which name what to change instead. Any
  // other (an unrelated check firing on a valid configuration) is listed here.
  std::vector<std::string> refused_for_another_reason;  // "path=value with kind: message"
  std::size_t unstable_integrator = 0;
  // A run that ended finite but commanded more than the controller's torque limit.
  std::vector<std::string> unbounded;
};

// "path=value with kind"
std::string describe(const FieldInfo& f, const std::string& value, const std::string& kind) {
  return f.path + "=" + value + " with " + kind;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The RK4 plant integrator's stability check refuses a stiff or heavily damped plant and names
// the remedy: the same configuration with sim.integrator = exact must then run, finite.
bool remedy_runs(ScenarioBuilder builder) {
  builder.set("sim.integrator", "exact", "test");
  try {
    return !simulate(builder.build()).trace.first_non_finite().has_value();
  } catch (const ConfigError&) {
    return false;
  }
}

void count_refusal(Outcome& outcome, const FieldInfo& f, const std::string& value,
                   const std::string& kind, const ScenarioBuilder& builder, const ConfigError& e) {
  ++outcome.refused;
  const std::string message = e.what();
  if (contains(message, f.path)) return;
  if (contains(message, "the RK4 plant integrator (sim.integrator) is unstable") &&
      contains(message, "sim.integrator = exact")) {
    ++outcome.unstable_integrator;
    if (remedy_runs(builder)) return;
    outcome.refused_for_another_reason.push_back(describe(f, value, kind) +
                                                 ": the remedy named does not run: " + message);
    return;
  }
  // The adaptive law's feedback is too weak for the nominal model the plant field gave it
  // (controller.nominal.* follows plant.*); the message names both.
  const std::string leaf = f.path.substr(f.path.rfind('.') + 1);
  if (kind == "adaptive" && contains(message, "controller.tracking_bandwidth") &&
      contains(message, "controller.nominal." + leaf)) {
    return;
  }
  outcome.refused_for_another_reason.push_back(describe(f, value, kind) + ": " + message);
}

Outcome run_all_extremes() {
  Outcome outcome;
  for (const FieldInfo& f : scenario_fields()) {
    if (f.type != FieldType::kNumber && f.type != FieldType::kNumberOrAuto &&
        f.type != FieldType::kInteger) {
      continue;
    }
    const std::optional<Range> range = parse_range(f.allowed);
    if (!range) continue;  // a range relative to another field (e.g. "[0, sim.duration]")
    for (const std::string& value : extremes(f, *range)) {
      // An hour-long run holds 10.8 M trace rows (1.2 GB): its numerics are the 2 s run's.
      if (f.path == "sim.duration" && std::stod(value) > 2.0) continue;
      for (const std::string& kind : kinds_for(f)) {
        ++outcome.configurations;
        ScenarioBuilder builder;
        builder.set("controller.kind", kind, "test");
        if (f.path != "sim.duration") builder.set("sim.duration", kDuration, "test");
        Scenario scenario;
        try {
          builder.set(f.path, value, "test");
          scenario = builder.build();
        } catch (const ConfigError& e) {
          count_refusal(outcome, f, value, kind, builder, e);
          continue;
        }
        std::optional<SimulationResult> result;
        try {
          result.emplace(simulate(scenario));
        } catch (const ConfigError& e) {
          count_refusal(outcome, f, value, kind, builder, e);
          continue;
        }
        if (const auto bad = result->trace.first_non_finite()) {
          outcome.non_finite.push_back(describe(f, value, kind) + ": " +
                                       std::string(Trace::column_names()[bad->column]) +
                                       " at row " + std::to_string(bad->row));
          continue;
        }
        ++outcome.finite;
        const double limit = scenario.controller.torque_limit();
        for (const double tau : result->trace.column("tau_m")) {
          if (std::abs(tau) > limit) {
            outcome.unbounded.push_back(describe(f, value, kind) +
                                        ": tau_m = " + format_number(tau) + " Nm");
            break;
          }
        }
      }
    }
  }
  return outcome;
}

TEST(ExtremeConfigurations, EveryOneRunsFiniteOrIsRefused) {
  const Outcome o = run_all_extremes();
  std::string list;
  for (const std::string& s : o.non_finite) list += "\n  " + s;
  EXPECT_TRUE(o.non_finite.empty()) << o.non_finite.size() << " of " << o.configurations
                                    << " valid extreme configurations ended non-finite:" << list;
  std::string wrong;
  for (const std::string& r : o.refused_for_another_reason) wrong += "\n  " + r;
  EXPECT_TRUE(o.refused_for_another_reason.empty())
      << o.refused_for_another_reason.size() << " of " << o.refused
      << " refusals do not name the field set to its extreme:" << wrong;
  std::string unbounded;
  for (const std::string& u : o.unbounded) unbounded += "\n  " + u;
  EXPECT_TRUE(o.unbounded.empty()) << "commanded beyond the torque limit:" << unbounded;
  EXPECT_GT(o.unstable_integrator, 0u);
  // The sweep is broad, and both outcomes occur (k = 1e6 with RK4 is refused).
  EXPECT_GT(o.configurations, 200u);
  EXPECT_GT(o.refused, 0u);
  EXPECT_GT(o.finite, o.refused);
  std::cout << "[ extremes ] " << o.configurations << " configurations: " << o.finite << " finite, "
            << o.refused << " refused (" << o.unstable_integrator
            << " by the RK4 stability check, each running with its remedy), " << o.non_finite.size()
            << " non-finite\n";
}

TEST(ExtremeConfigurations, TheIssuesStiffSpringIsRefusedWithRk4AndRunsWithTheRemedies) {
  ScenarioBuilder builder;
  builder.apply_override("controller.kind=pd");
  builder.apply_override("plant.spring_stiffness=1e6");
  builder.apply_override("sim.duration=2");
  try {
    (void)builder.build();
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.integrator = exact"), std::string::npos) << e.what();
  }
  for (const char* remedy : {"sim.integrator=exact", "sim.plant_substeps=10"}) {
    ScenarioBuilder fixed = builder;
    fixed.apply_override(remedy);
    const SimulationResult r = simulate(fixed.build());
    EXPECT_FALSE(r.trace.first_non_finite().has_value()) << remedy;
  }
}

}  // namespace
}  // namespace seaforce
