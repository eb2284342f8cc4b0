// libFuzzer target: the YAML scenario loader (load_scenario_string), fed arbitrary text.
//
// The loader may only ever accept a scenario or throw ConfigError: any other exception (a
// yaml-cpp exception that escaped, std::bad_alloc, std::out_of_range, ...), a crash, a leak or
// undefined behaviour is a finding. An accepted scenario must be valid and must survive the round
// trip through to_yaml(): loading the text written for it gives the same text again.
// Built and run by fuzz/run.sh; the seed corpus is configs/*.yaml.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace {

[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_yaml_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  seaforce::Scenario scenario;
  try {
    scenario = seaforce::load_scenario_string(text, "fuzz.yaml");
  } catch (const seaforce::ConfigError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  if (const auto problem = scenario.validate()) violated("accepted an invalid scenario", *problem);

  const std::string written = seaforce::to_yaml(scenario);
  std::string rewritten;
  try {
    rewritten = seaforce::to_yaml(seaforce::load_scenario_string(written, "to_yaml"));
  } catch (const seaforce::ConfigError& e) {
    violated("to_yaml() wrote a scenario that does not load back", e.what());
  }
  if (rewritten != written)
    violated("to_yaml() does not round-trip", written + "\n--\n" + rewritten);
  return 0;
}
