#ifndef SEAFORCE_FIRMWARE_SEMIHOSTING_H
#define SEAFORCE_FIRMWARE_SEMIHOSTING_H
/* The one semihosting call the firmware makes: ending the emulation with an exit code (QEMU
 * runs with -semihosting-config enable=on,target=native). Returning from main() alone would
 * leave QEMU running. On a real board without a debugger this call would halt the core:
 * docs/embedded.md says what a port does instead. */

#include <stdint.h>

static inline void semihosting_exit(int code) {
  /* SYS_EXIT_EXTENDED (0x20) with ADP_Stopped_ApplicationExit and the code. */
  volatile uint32_t block[2] = {0x20026u, (uint32_t)code};
  register uint32_t r0 __asm("r0") = 0x20u;
  register volatile uint32_t* r1 __asm("r1") = block;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  for (;;) {
  }
}

#endif
