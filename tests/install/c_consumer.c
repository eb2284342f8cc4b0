/* A C program built against the installed C ABI alone: with find_package(seaforce) (target
 * seaforce::control) and with `pkg-config --cflags --libs seaforce_control`. It configures ILAR
 * from a controller section in YAML, runs one update at rest (tau_s = tau_d: tau_m = tau_d
 * through the feed-forward) and checks that a bad field is named. Exits 0 when all holds. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "seaforce/c/seaforce_control.h"

int main(void) {
  sf_controller controller;
  char error[256];
  sf_input in = {0.1, 0.0, 0.0, 0.1 / 1.04, 0.0, 0.0, 0.0, 0.0};
  sf_output out;
  int ok = sf_abi_version() == SF_ABI_VERSION;
  ok = ok && sf_controller_configure(&controller, "kind: ilar\n", 1.0 / 3000.0, error,
                                     sizeof error) == SF_OK;
  ok = ok && sf_controller_update(&controller, &in, &out) == SF_OK && isfinite(out.tau_m) &&
       fabs(out.tau_m) <= 2.0;
  ok = ok && sf_controller_configure(&controller, "kind: ilar\ntorque_limit: -3\n", 1.0 / 3000.0,
                                     error, sizeof error) == SF_ERROR_INVALID_CONFIG &&
       strstr(error, "controller.torque_limit") != NULL;
  printf("C consumer: tau_m = %.6f Nm; bad field: %s; %s\n", out.tau_m, error, ok ? "ok" : "FAIL");
  return ok ? 0 : 1;
}
