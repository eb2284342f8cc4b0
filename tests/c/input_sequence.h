#ifndef SEAFORCE_TESTS_C_INPUT_SEQUENCE_H
#define SEAFORCE_TESTS_C_INPUT_SEQUENCE_H
/* The fixed input sequence the C ABI tests drive a controller with, the same in C and C++: a
 * triangle reference and seeded noise computed with integer arithmetic and exact scalings only
 * (no libm), so that every compiler and C library gives the same doubles. */

#include <stdint.h>

#include "seaforce/c/seaforce_control.h"

/* Samples in the sequence: one second at 3 kHz. */
#define SF_TEST_SAMPLES 3000u

/* splitmix64 of x: well mixed bits from a counter. */
static inline uint64_t sf_test_mix(uint64_t x) {
  x += UINT64_C(0x9e3779b97f4a7c15);
  x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
  return x ^ (x >> 31);
}

/* A number in [-1, 1) from sample n and channel k. */
static inline double sf_test_noise(uint32_t n, uint32_t k) {
  const uint64_t bits = sf_test_mix(((uint64_t)n << 3) | k) >> 11; /* 53 bits */
  return (double)bits * (1.0 / 9007199254740992.0) * 2.0 - 1.0;
}

/* Input n: a 4 Hz triangle of 0.8 Nm (period 750 samples) with its slope, noisy sensors. */
static inline sf_input sf_test_input(uint32_t n) {
  const uint32_t phase = n % 750u;
  const double up = phase < 375u ? (double)phase / 375.0 : (double)(750u - phase) / 375.0;
  sf_input in;
  in.tau_d = 1.6 * up - 0.8;
  in.tau_d_dot = phase < 375u ? 6.4 : -6.4;
  in.tau_d_ddot = 100.0 * sf_test_noise(n, 0);
  in.theta_h = 0.2 * sf_test_noise(n, 1);
  in.theta_m = in.theta_h + in.tau_d / 1.04 + 0.002 * sf_test_noise(n, 2);
  in.omega_m = 3.0 * sf_test_noise(n, 3);
  in.omega_h = 3.0 * sf_test_noise(n, 4);
  in.alpha_h = 50.0 * sf_test_noise(n, 5);
  return in;
}

#endif /* SEAFORCE_TESTS_C_INPUT_SEQUENCE_H */
