#pragma once
// Short sweeps for the tests: 0.5 s at 3 kHz, a 20 Hz reference (10 periods), released at
// 0.25 s, on the built-in defaults.

#include <cstring>
#include <string>
#include <vector>

#include "seaforce/sweep/sweep.hpp"

namespace seaforce::testing {

inline SweepSpec short_sweep_spec() {
  SweepSpec spec;
  spec.overrides = {"sim.duration=0.5", "human.release_time=0.25", "reference.frequency=20"};
  return spec;
}

/// Two controllers x two stiffnesses x three perturbed samples: 12 runs.
inline SweepSpec monte_carlo_spec() {
  SweepSpec spec = short_sweep_spec();
  spec.controllers = {"ila", "ilar"};
  spec.parameters = {"human.stiffness=50:500:2:log"};
  spec.monte_carlo = 3;
  spec.perturbations = {"plant.spring_stiffness=10%", "plant.motor_inertia=5%"};
  spec.seed = 7;
  return spec;
}

/// Bitwise equality of two rows' numbers (NaN equal to NaN).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace seaforce::testing
