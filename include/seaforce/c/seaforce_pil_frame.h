#ifndef SEAFORCE_C_SEAFORCE_PIL_FRAME_H
#define SEAFORCE_C_SEAFORCE_PIL_FRAME_H
/* The frames of the processor-in-the-loop link between `seaforce pil` (the host, with the plant,
 * the human and the sensors) and the firmware on the emulated microcontroller (the controller),
 * over a UART. One header for both sides: the firmware's C and the host's C++ encode and decode
 * with these functions (docs/embedded.md).
 *
 *   byte 0..1        0xA5 0x5A                 sync
 *   byte 2           type                      SF_PIL_* below
 *   byte 3..4        payload length n          little-endian
 *   byte 5..5+n-1    payload                   numbers little-endian; doubles as IEEE 754 bits
 *   byte 5+n..8+n    CRC-32 (IEEE 802.3)       over bytes 2..5+n-1, little-endian
 *
 * Payloads, by type (offsets in bytes):
 *   SF_PIL_INIT       host -> target  sf_image: kind u32 @0, count u32 @4, layout u64 @8,
 *                                     checksum u64 @16, values f64[SF_IMAGE_CAPACITY] @24
 *   SF_PIL_INIT_REPLY target -> host  sf_status u32 @0
 *   SF_PIL_UPDATE     host -> target  sf_input: its 8 doubles in declaration order @0..56
 *   SF_PIL_UPDATE_REPLY               tau_m f64 @0, w f64 @8, tau_r f64 @16, status u16 @24,
 *                                     ticks u32 @28 (SysTick ticks of the update),
 *                                     stack u32 @32 (bytes of stack the update used)
 *   SF_PIL_CALIBRATE  host -> target  iterations u32 @0 of a loop of 2 instructions
 *   SF_PIL_CALIBRATE_REPLY            loop ticks u32 @0, empty-interval ticks u32 @4
 *   SF_PIL_EXIT       host -> target  (empty): the firmware ends the emulation, exit code 0
 */

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "seaforce/c/seaforce_control.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SF_PIL_SYNC0 0xA5u
#define SF_PIL_SYNC1 0x5Au
#define SF_PIL_HEADER_SIZE 5u
#define SF_PIL_CRC_SIZE 4u

enum {
  SF_PIL_INIT = 'I',
  SF_PIL_INIT_REPLY = 'i',
  SF_PIL_UPDATE = 'U',
  SF_PIL_UPDATE_REPLY = 'u',
  SF_PIL_CALIBRATE = 'C',
  SF_PIL_CALIBRATE_REPLY = 'c',
  SF_PIL_EXIT = 'X'
};

#define SF_PIL_IMAGE_SIZE (24u + 8u * SF_IMAGE_CAPACITY)
#define SF_PIL_INPUT_SIZE 64u
#define SF_PIL_UPDATE_REPLY_SIZE 36u
#define SF_PIL_MAX_PAYLOAD SF_PIL_IMAGE_SIZE
#define SF_PIL_MAX_FRAME (SF_PIL_HEADER_SIZE + SF_PIL_MAX_PAYLOAD + SF_PIL_CRC_SIZE)

/* CRC-32 (reflected 0xEDB88320, init and final XOR 0xFFFFFFFF), bit by bit: no table in RAM. */
static inline uint32_t sf_pil_crc32(const uint8_t* bytes, size_t n) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    crc ^= bytes[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (0xEDB88320u ^ (crc >> 1)) : (crc >> 1);
  }
  return crc ^ 0xFFFFFFFFu;
}

static inline void sf_pil_put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
}
static inline void sf_pil_put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}
static inline void sf_pil_put_u64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = (uint8_t)(v >> (8 * i));
}
static inline void sf_pil_put_f64(uint8_t* p, double v) {
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  sf_pil_put_u64(p, bits);
}
static inline uint16_t sf_pil_get_u16(const uint8_t* p) {
  return (uint16_t)(p[0] | (uint16_t)(p[1] << 8));
}
static inline uint32_t sf_pil_get_u32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= (uint32_t)p[i] << (8 * i);
  return v;
}
static inline uint64_t sf_pil_get_u64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= (uint64_t)p[i] << (8 * i);
  return v;
}
static inline double sf_pil_get_f64(const uint8_t* p) {
  const uint64_t bits = sf_pil_get_u64(p);
  double v;
  memcpy(&v, &bits, sizeof v);
  return v;
}

/* Writes a whole frame into out (SF_PIL_MAX_FRAME bytes); returns its length. */
static inline size_t sf_pil_encode(uint8_t* out, uint8_t type, const uint8_t* payload,
                                   uint16_t length) {
  out[0] = SF_PIL_SYNC0;
  out[1] = SF_PIL_SYNC1;
  out[2] = type;
  sf_pil_put_u16(out + 3, length);
  if (length > 0) memcpy(out + SF_PIL_HEADER_SIZE, payload, length);
  sf_pil_put_u32(out + SF_PIL_HEADER_SIZE + length,
                 sf_pil_crc32(out + 2, 3u + (size_t)length));
  return SF_PIL_HEADER_SIZE + length + SF_PIL_CRC_SIZE;
}

static inline void sf_pil_encode_image(uint8_t* p, const sf_image* image) {
  sf_pil_put_u32(p + 0, image->kind);
  sf_pil_put_u32(p + 4, image->count);
  sf_pil_put_u64(p + 8, image->layout);
  sf_pil_put_u64(p + 16, image->checksum);
  for (unsigned i = 0; i < SF_IMAGE_CAPACITY; ++i) sf_pil_put_f64(p + 24 + 8 * i, image->values[i]);
}
static inline void sf_pil_decode_image(const uint8_t* p, sf_image* image) {
  image->kind = sf_pil_get_u32(p + 0);
  image->count = sf_pil_get_u32(p + 4);
  image->layout = sf_pil_get_u64(p + 8);
  image->checksum = sf_pil_get_u64(p + 16);
  for (unsigned i = 0; i < SF_IMAGE_CAPACITY; ++i) image->values[i] = sf_pil_get_f64(p + 24 + 8 * i);
}

static inline void sf_pil_encode_input(uint8_t* p, const sf_input* in) {
  const double v[8] = {in->tau_d,   in->tau_d_dot, in->tau_d_ddot, in->theta_m,
                       in->theta_h, in->omega_m,   in->omega_h,    in->alpha_h};
  for (int i = 0; i < 8; ++i) sf_pil_put_f64(p + 8 * i, v[i]);
}
static inline void sf_pil_decode_input(const uint8_t* p, sf_input* in) {
  in->tau_d = sf_pil_get_f64(p + 0);
  in->tau_d_dot = sf_pil_get_f64(p + 8);
  in->tau_d_ddot = sf_pil_get_f64(p + 16);
  in->theta_m = sf_pil_get_f64(p + 24);
  in->theta_h = sf_pil_get_f64(p + 32);
  in->omega_m = sf_pil_get_f64(p + 40);
  in->omega_h = sf_pil_get_f64(p + 48);
  in->alpha_h = sf_pil_get_f64(p + 56);
}

#ifdef __cplusplus
}
#endif

#endif /* SEAFORCE_C_SEAFORCE_PIL_FRAME_H */
