// libFuzzer target: `--set dotted.key=value` parsing (ScenarioBuilder::apply_override), then
// build() (the nominal-model rule and validation), fed arbitrary assignments.
//
// The input is a list of lines, each one assignment. When the first byte is odd, each line's
// first byte picks a field of the table and the rest of the line is its value, so that every
// field's parser is reached at once; otherwise the lines are passed as they are. Each assignment
// may only be accepted or throw ConfigError. An accepted value must read back as text that is
// accepted again and reads back the same; a built scenario must be valid and round-trip through
// to_yaml(). Anything else (another exception, a crash, undefined behaviour) is a finding.
// Built and run by fuzz/run.sh; the seed corpus is fuzz/seeds/scenario_override_fuzz/.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace {

using seaforce::ConfigError;

constexpr std::size_t kMaxAssignments = 32;

[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_override_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// A field's value, as the table writes it, must be accepted back and read back the same.
void check_reads_back(seaforce::ScenarioBuilder& builder, const seaforce::FieldInfo& field) {
  const std::string text = field.get(builder.current());
  try {
    builder.apply_override(field.path + "=" + text);
  } catch (const ConfigError& e) {
    violated("a value the table wrote is rejected", field.path + " = " + text + ": " + e.what());
  }
  if (const std::string again = field.get(builder.current()); again != text) {
    violated("setting a field to its own value changed it",
             field.path + ": " + text + " -> " + again);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool pick_fields = (data[0] & 1) != 0;
  const std::string_view input(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto& fields = seaforce::scenario_fields();

  seaforce::ScenarioBuilder builder;
  std::size_t start = 0;
  for (std::size_t n = 0; n < kMaxAssignments && start <= input.size(); ++n) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    std::string_view line = input.substr(start, end - start);
    start = end + 1;

    const seaforce::FieldInfo* field = nullptr;
    std::string assignment(line);
    if (pick_fields) {
      if (line.empty()) continue;
      field = &fields[static_cast<unsigned char>(line.front()) % fields.size()];
      assignment = field->path + "=" + std::string(line.substr(1));
    }
    try {
      builder.apply_override(assignment);
    } catch (const ConfigError&) {
      continue;
    }
    if (field != nullptr) check_reads_back(builder, *field);
  }

  seaforce::Scenario scenario;
  try {
    scenario = builder.build();
  } catch (const ConfigError&) {
    return 0;
  }
  if (const auto problem = scenario.validate()) violated("built an invalid scenario", *problem);
  const std::string written = seaforce::to_yaml(scenario);
  try {
    if (seaforce::to_yaml(seaforce::load_scenario_string(written, "to_yaml")) != written) {
      violated("to_yaml() does not round-trip", written);
    }
  } catch (const ConfigError& e) {
    violated("to_yaml() wrote a scenario that does not load back", e.what());
  }
  return 0;
}
