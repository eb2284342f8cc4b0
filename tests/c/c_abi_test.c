/* The C ABI from C (C99, -Wall -Werror -pedantic): ILAR initialised from the header that
 * `seaforce export-firmware` wrote (seaforce_params.h) against
 *   - ILAR configured by sf_controller_configure() from the controller.yaml of the same
 *     export: the same image, and bit-identical outputs for the fixed input sequence;
 *   - the C++ IntegralSlidingModeController's tau_m bits (seaforce_c_abi_reference);
 * and the safety of the ABI: zero torque before init, finite bounded output for NaN, Inf and
 * 1e308 inputs, a bad field named in the error buffer.
 * Usage: seaforce_c_abi_test EXPORT/controller.yaml REFERENCE_BITS.txt */

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input_sequence.h"
#include "seaforce/c/seaforce_control.h"
#include "seaforce_params.h"

static int failures = 0;

#define CHECK(cond, ...)                                        \
  do {                                                          \
    if (!(cond)) {                                              \
      ++failures;                                               \
      fprintf(stderr, "%s:%d: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                             \
      fputc('\n', stderr);                                      \
    }                                                           \
  } while (0)

static uint64_t bits_of(double x) {
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

static char* read_text(const char* path) {
  FILE* f = fopen(path, "rb");
  char* text = NULL;
  long size = 0;
  if (f == NULL || fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0) return NULL;
  rewind(f);
  text = malloc((size_t)size + 1);
  if (text != NULL && fread(text, 1, (size_t)size, f) == (size_t)size) {
    text[size] = '\0';
  } else {
    free(text);
    text = NULL;
  }
  fclose(f);
  return text;
}

/* A controller never initialised (zeroed, as a C static is) commands zero torque. */
static sf_controller never_initialised;
static void check_uninitialised(void) {
  const sf_input in = sf_test_input(10);
  sf_output out;
  CHECK(sf_controller_update(&never_initialised, &in, &out) == SF_OK, "update");
  CHECK(out.tau_m == 0.0 && (out.status & SF_STATUS_NOT_INITIALISED), "tau_m %g status %u",
        out.tau_m, (unsigned)out.status);
  CHECK(sf_controller_period(&never_initialised) == 0.0, "period");
}

static void check_same_image(const sf_image* a, const sf_image* b) {
  uint32_t i;
  CHECK(a->kind == b->kind && a->count == b->count, "kind %u/%u count %u/%u", (unsigned)a->kind,
        (unsigned)b->kind, (unsigned)a->count, (unsigned)b->count);
  CHECK(a->layout == b->layout && a->checksum == b->checksum, "layout or checksum");
  for (i = 0; i < SF_IMAGE_CAPACITY; ++i) {
    CHECK(bits_of(a->values[i]) == bits_of(b->values[i]), "value %u", (unsigned)i);
  }
}

/* Drives both controllers with the sequence: same bits as each other and as the C++ law. */
static unsigned compare_outputs(sf_controller* exported, sf_controller* configured, FILE* ref) {
  unsigned compared = 0;
  uint32_t n;
  for (n = 0; n < SF_TEST_SAMPLES; ++n) {
    const sf_input in = sf_test_input(n);
    sf_output a, b;
    uint64_t cpp = 0;
    sf_controller_update(exported, &in, &a);
    sf_controller_update(configured, &in, &b);
    CHECK(fscanf(ref, "%" SCNx64, &cpp) == 1, "reference line %u", (unsigned)n);
    CHECK(bits_of(a.tau_m) == bits_of(b.tau_m) && bits_of(a.w) == bits_of(b.w) &&
              a.status == b.status,
          "sample %u: exported %.17g, configured %.17g", (unsigned)n, a.tau_m, b.tau_m);
    CHECK(bits_of(a.tau_m) == cpp, "sample %u: C %.17g, C++ bits %016" PRIx64, (unsigned)n,
          a.tau_m, cpp);
    if (failures > 10) break;
    ++compared;
  }
  return compared;
}

/* Every input field NaN, +-Inf or +-1e308 in turn: finite tau_m within the limit. */
static void check_hostile_inputs(sf_controller* c) {
  const double bad[5] = {NAN, INFINITY, -INFINITY, 1e308, -1e308};
  unsigned field, k;
  for (field = 0; field < sizeof(sf_input) / sizeof(double); ++field) {
    for (k = 0; k < 5; ++k) {
      sf_input in = sf_test_input(field * 5 + k);
      sf_output out;
      ((double*)&in)[field] = bad[k];
      sf_controller_update(c, &in, &out);
      CHECK(isfinite(out.tau_m) && fabs(out.tau_m) <= SEAFORCE_TORQUE_LIMIT_NM,
            "field %u value %g: tau_m %g", field, bad[k], out.tau_m);
    }
  }
}

static void check_bad_field(void) {
  sf_controller c;
  char error[256];
  const sf_status s = sf_controller_configure(&c, "kind: ilar\nswitching_gain: -1\n",
                                              SEAFORCE_CONTROL_PERIOD_S, error, sizeof error);
  CHECK(s == SF_ERROR_INVALID_CONFIG, "status %d", (int)s);
  CHECK(strstr(error, "controller.switching_gain = -1") != NULL, "message '%s'", error);
}

int main(int argc, char** argv) {
  sf_controller exported, configured;
  sf_image from_yaml;
  char error[512];
  char* yaml;
  FILE* ref;
  unsigned compared;
  if (argc != 3 || (yaml = read_text(argv[1])) == NULL || (ref = fopen(argv[2], "r")) == NULL) {
    fprintf(stderr, "usage: %s EXPORT/controller.yaml REFERENCE_BITS.txt\n", argv[0]);
    return 2;
  }
  CHECK(sf_abi_version() == SF_ABI_VERSION, "ABI %u", (unsigned)sf_abi_version());
  check_uninitialised();
  CHECK(sf_controller_init(&exported, &seaforce_exported_image) == SF_OK, "init");
  CHECK(sf_controller_period(&exported) == SEAFORCE_CONTROL_PERIOD_S, "period");
  CHECK(sf_image_from_yaml(yaml, SEAFORCE_CONTROL_PERIOD_S, &from_yaml, error, sizeof error) ==
            SF_OK,
        "%s", error);
  check_same_image(&from_yaml, &seaforce_exported_image);
  CHECK(sf_controller_configure(&configured, yaml, SEAFORCE_CONTROL_PERIOD_S, error,
                                sizeof error) == SF_OK,
        "%s", error);
  compared = compare_outputs(&exported, &configured, ref);
  check_hostile_inputs(&exported);
  check_bad_field();
  printf("C ABI, %s from %s: %u numbers; %u samples bit-identical (exported image, "
         "sf_controller_configure, C++ law); %d failures\n",
         SEAFORCE_CONTROLLER_KIND, SEAFORCE_SOURCE_CONFIG, (unsigned)SEAFORCE_IMAGE_COUNT,
         failures == 0 ? compared : 0u, failures);
  fclose(ref);
  free(yaml);
  return failures == 0 ? 0 : 1;
}
