// Writes what hardware would log for a scenario: its closed-loop run with the measured
// (quantised, noisy) encoder angles, in the columns `seaforce identify --trace` reads. The worked
// example of docs/identification.md fits a log made this way.
//
//   seaforce_identification_log SCENARIO.yaml LOG.csv

#include <exception>
#include <iostream>

#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/identification/simulated_log.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: seaforce_identification_log SCENARIO.yaml LOG.csv\n";
    return 2;
  }
  try {
    const seaforce::Scenario scenario = seaforce::load_scenario(argv[1]);
    const seaforce::LoggedRun log = seaforce::simulate_logged_run(scenario);
    seaforce::write_logged_run_csv(argv[2], log);
    std::cout << "wrote " << log.size() << " rows of measured angles to " << argv[2] << "\n";
  } catch (const std::exception& error) {
    std::cerr << "seaforce_identification_log: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
