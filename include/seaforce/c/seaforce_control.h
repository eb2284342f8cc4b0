#ifndef SEAFORCE_C_SEAFORCE_CONTROL_H
#define SEAFORCE_C_SEAFORCE_CONTROL_H
/* The seaforce controllers behind a stable C ABI: for C firmware on a drive's microcontroller
 * and for Python hardware SDKs through ctypes (docs/embedded.md).
 *
 * A controller lives in caller-owned storage (sf_controller, sized here at compile time: no
 * heap). It is set up from an image (sf_image): the numbers the host's configure() resolved and
 * computed, written by `seaforce export-firmware` into a C header, so that the target runs the
 * law bit for bit as the host does, without the host's validation code, exceptions or libm.
 *
 *   #include "seaforce/c/seaforce_control.h"
 *   #include "seaforce_params.h"              // seaforce export-firmware --out DIR
 *   static sf_controller controller;
 *   if (sf_controller_init(&controller, &seaforce_exported_image) != SF_OK) fault();
 *   ...                                        // each control period:
 *   sf_input in = {.tau_d = ..., .theta_m = ..., ...};
 *   sf_output out;
 *   sf_controller_update(&controller, &in, &out);   // out.tau_m: finite, |tau_m| <= limit
 *
 * sf_controller_update() is real-time safe: no allocation, lock, I/O or exception, bounded
 * time. Whatever the input (NaN, Inf, huge values) its tau_m is finite and within the torque
 * limit the image was configured with; a controller that was never initialised commands 0 Nm.
 *
 * On the desktop (libseaforce_control.so) sf_controller_configure() also builds the image
 * from a scenario's `controller:` section in YAML, with the same field-named errors as
 * `seaforce simulate`. */

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this ABI: bumped whenever a struct below or a function's meaning changes. */
#define SF_ABI_VERSION 1

/* What the controller measures each period (ControllerInput of controller.hpp). */
typedef struct sf_input {
  double tau_d;      /* desired spring torque [Nm] */
  double tau_d_dot;  /* its derivative [Nm/s] */
  double tau_d_ddot; /* its second derivative [Nm/s^2] */
  double theta_m;    /* motor angle, encoder E1 [rad] */
  double theta_h;    /* link (human joint) angle, encoder E2 [rad] */
  double omega_m;    /* motor velocity estimate [rad/s] */
  double omega_h;    /* link velocity estimate [rad/s] */
  double alpha_h;    /* link acceleration estimate [rad/s^2] */
} sf_input;

/* What one update returns (ControllerOutput). */
typedef struct sf_output {
  double tau_m;    /* motor torque command [Nm]: finite, |tau_m| <= torque limit */
  double w;        /* sliding variable [Nm/s]; NaN for controllers without one */
  double tau_r;    /* reference-model torque [Nm]; NaN but for the adaptive controller */
  uint16_t status; /* SF_STATUS_* bit flags */
} sf_output;

/* Bits of sf_output.status (StatusFlag of controller.hpp). */
#define SF_STATUS_SATURATED 0x0001u        /* the command was clamped to the torque limit */
#define SF_STATUS_INVALID_INPUT 0x0002u    /* an input was NaN/Inf: zero torque, state kept */
#define SF_STATUS_SURFACE_RESET 0x0004u    /* integral surface re-initialised (Eq. (20)) */
#define SF_STATUS_OUTSIDE_BOUNDARY 0x0008u /* |w| beyond the boundary layer */
#define SF_STATUS_NON_FINITE_OUTPUT 0x0010u /* the law produced NaN/Inf: zero torque */
#define SF_STATUS_STATE_CLAMPED 0x0020u    /* an internal state hit its safety bound */
#define SF_STATUS_NOT_INITIALISED 0x8000u  /* no image was restored: zero torque */

/* The most numbers an image holds (kLawImageCapacity of law_image.hpp). */
#define SF_IMAGE_CAPACITY 64

/* A configured controller as numbers: its kind (the row of `seaforce controllers`, from 0 in
 * its order), and the law's image (LawImage of law_image.hpp). */
typedef struct sf_image {
  uint32_t kind;     /* controller kind: 0 sm, 1 ism, 2 ila, 3 ilar, ... (registry order) */
  uint32_t count;    /* numbers in use */
  uint64_t layout;   /* hash of the law's field names, in order: refuses another build's image */
  uint64_t checksum; /* hash of the values' bits: refuses a corrupted image */
  double values[SF_IMAGE_CAPACITY];
} sf_image;

/* Storage for any controller kind, aligned for doubles; its contents are private. */
#define SF_CONTROLLER_STORAGE_SIZE 1024
typedef struct sf_controller {
  union {
    unsigned char bytes[SF_CONTROLLER_STORAGE_SIZE];
    double align_double;
    uint64_t align_u64;
  } storage;
} sf_controller;

typedef enum sf_status {
  SF_OK = 0,
  SF_ERROR_NULL_ARGUMENT = 1, /* a pointer argument was NULL */
  SF_ERROR_UNKNOWN_KIND = 2,  /* image.kind names no controller of this build */
  SF_ERROR_CORRUPTED = 3,     /* the checksum does not match, or count is too large */
  SF_ERROR_WRONG_LAYOUT = 4,  /* made for another kind or by a build with other fields */
  SF_ERROR_NOT_FINITE = 5,    /* a value of the image is NaN or Inf */
  SF_ERROR_INVALID_CONFIG = 6 /* sf_controller_configure: the message says which field */
} sf_status;

/* The ABI version this library was built with (SF_ABI_VERSION): check it at start-up. */
uint32_t sf_abi_version(void);

/* Restores the controller from an image and resets it. On an error the storage holds an
 * uninitialised controller, which commands zero torque. Not meant for the control loop. */
sf_status sf_controller_init(sf_controller* controller, const sf_image* image);

/* Back to the initial state (integrators, filters, estimates), keeping the configuration. */
void sf_controller_reset(sf_controller* controller);

/* One control period. Real-time safe. Always writes a finite *output (zero torque and
 * SF_STATUS_NOT_INITIALISED without an image, SF_ERROR_NULL_ARGUMENT's zero output for a NULL
 * input). */
sf_status sf_controller_update(sf_controller* controller, const sf_input* input,
                               sf_output* output);

/* The control period the image was configured with [s], 0 when not initialised. */
double sf_controller_period(const sf_controller* controller);

/* Desktop only (libseaforce_control.so): builds the image of the controller that a scenario
 * file's `controller:` section describes (YAML text, e.g. "kind: ilar\nswitching_gain: 0.4")
 * at the given control period [s]. On SF_ERROR_INVALID_CONFIG the message (naming the field,
 * the value and the allowed range) is written to error, cut to error_size bytes with a
 * terminating NUL. */
sf_status sf_image_from_yaml(const char* controller_yaml, double control_period,
                             sf_image* image, char* error, size_t error_size);

/* Desktop only: sf_image_from_yaml(), then sf_controller_init(). */
sf_status sf_controller_configure(sf_controller* controller, const char* controller_yaml,
                                  double control_period, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif

#endif /* SEAFORCE_C_SEAFORCE_CONTROL_H */
