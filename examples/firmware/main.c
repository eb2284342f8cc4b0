/* The processor-in-the-loop firmware: a seaforce controller on the microcontroller, driven by
 * `seaforce pil` over UART0 (docs/embedded.md). Each frame from the host is answered at once:
 * an image to restore the controller from, one control period's sensor values to update it
 * with, a timing calibration, or the end of the run. The controller is reached through the C
 * ABI alone (seaforce_control.h), as C firmware would.
 *
 * A firmware for a real drive keeps the controller part and replaces the rest: a timer
 * interrupt at the loop rate reads the encoders, fills sf_input, calls sf_controller_update()
 * and writes tau_m to the current loop; the image comes from `seaforce export-firmware`. */

#include <stdint.h>
#include <string.h>

#include "cmsdk_uart.h"
#include "cycle_counter.h"
#include "seaforce/c/seaforce_control.h"
#include "seaforce/c/seaforce_pil_frame.h"
#include "semihosting.h"

/* The stack below the caller that the update may use, painted before each update. */
#define PAINTED_STACK_BYTES 2048u
#define PAINT_WORD 0xC0FFEE11u

static sf_controller controller;
static uint8_t frame[SF_PIL_MAX_FRAME];
static uint8_t reply[SF_PIL_MAX_FRAME];

/* Reads one frame whose CRC is right; returns its type, its payload in frame[5..]. */
static uint8_t read_frame(uint16_t* length) {
  for (;;) {
    if (uart_read_byte() != SF_PIL_SYNC0) continue;
    if (uart_read_byte() != SF_PIL_SYNC1) continue;
    for (unsigned i = 2; i < SF_PIL_HEADER_SIZE; ++i) frame[i] = uart_read_byte();
    const uint16_t n = sf_pil_get_u16(frame + 3);
    if (n > SF_PIL_MAX_PAYLOAD) continue;
    for (unsigned i = 0; i < n + SF_PIL_CRC_SIZE; ++i) frame[SF_PIL_HEADER_SIZE + i] = uart_read_byte();
    const uint32_t crc = sf_pil_get_u32(frame + SF_PIL_HEADER_SIZE + n);
    if (crc != sf_pil_crc32(frame + 2, 3u + n)) continue;
    *length = n;
    return frame[2];
  }
}

static void send(uint8_t type, const uint8_t* payload, uint16_t length) {
  uart_write(reply, sf_pil_encode(reply, type, payload, length));
}

static void on_init(const uint8_t* payload, uint16_t length) {
  uint8_t out[4];
  sf_status status = SF_ERROR_CORRUPTED;
  if (length == SF_PIL_IMAGE_SIZE) {
    static sf_image image;
    sf_pil_decode_image(payload, &image);
    status = sf_controller_init(&controller, &image);
  }
  sf_pil_put_u32(out, (uint32_t)status);
  send(SF_PIL_INIT_REPLY, out, sizeof out);
}

/* Paints the stack below the current frame, runs the update, and counts the painted words it
 * overwrote: the deepest stack the update used. Not inlined, so that its frame is the caller's
 * boundary. */
__attribute__((noinline)) static uint32_t timed_update(const sf_input* in, sf_output* out,
                                                        uint32_t* ticks) {
  uint32_t* sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  uint32_t* const bottom = sp - PAINTED_STACK_BYTES / 4u;
  for (uint32_t* p = bottom; p < sp - 16; ++p) *p = PAINT_WORD;
  const uint32_t start = cycle_counter_now();
  sf_controller_update(&controller, in, out);
  const uint32_t end = cycle_counter_now();
  *ticks = cycle_counter_elapsed(start, end);
  uint32_t* p = bottom;
  while (p < sp - 16 && *p == PAINT_WORD) ++p;
  return (uint32_t)((uint8_t*)sp - (uint8_t*)p);
}

static void on_update(const uint8_t* payload, uint16_t length) {
  sf_input in;
  sf_output out;
  uint32_t ticks = 0;
  uint32_t stack = 0;
  if (length == SF_PIL_INPUT_SIZE) {
    sf_pil_decode_input(payload, &in);
    stack = timed_update(&in, &out, &ticks);
  } else {
    sf_controller_update(&controller, 0, &out); /* a malformed frame: the safe zero output */
  }
  uint8_t p[SF_PIL_UPDATE_REPLY_SIZE] = {0};
  sf_pil_put_f64(p + 0, out.tau_m);
  sf_pil_put_f64(p + 8, out.w);
  sf_pil_put_f64(p + 16, out.tau_r);
  sf_pil_put_u16(p + 24, out.status);
  sf_pil_put_u32(p + 28, ticks);
  sf_pil_put_u32(p + 32, stack);
  send(SF_PIL_UPDATE_REPLY, p, sizeof p);
}

/* A loop of exactly two instructions per iteration (subs, bne), and an empty interval: the
 * host derives ticks per instruction and the timing's own overhead from them. */
static void on_calibrate(const uint8_t* payload, uint16_t length) {
  uint32_t iterations = length == 4 ? sf_pil_get_u32(payload) : 0u;
  if (iterations == 0) iterations = 1;
  uint32_t start = cycle_counter_now();
  __asm volatile(
      "1: subs %0, %0, #1\n\t"
      "bne 1b"
      : "+r"(iterations)
      :
      : "cc");
  const uint32_t loop = cycle_counter_elapsed(start, cycle_counter_now());
  start = cycle_counter_now();
  const uint32_t empty = cycle_counter_elapsed(start, cycle_counter_now());
  uint8_t p[8];
  sf_pil_put_u32(p, loop);
  sf_pil_put_u32(p + 4, empty);
  send(SF_PIL_CALIBRATE_REPLY, p, sizeof p);
}

int main(void) {
  uart_init();
  cycle_counter_start();
  for (;;) {
    uint16_t length = 0;
    const uint8_t type = read_frame(&length);
    const uint8_t* payload = frame + SF_PIL_HEADER_SIZE;
    switch (type) {
      case SF_PIL_INIT:
        on_init(payload, length);
        break;
      case SF_PIL_UPDATE:
        on_update(payload, length);
        break;
      case SF_PIL_CALIBRATE:
        on_calibrate(payload, length);
        break;
      case SF_PIL_EXIT:
        return 0;
      default:
        break;
    }
  }
}
