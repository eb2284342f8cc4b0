#ifndef SEAFORCE_FIRMWARE_CYCLE_COUNTER_H
#define SEAFORCE_FIRMWARE_CYCLE_COUNTER_H
/* SysTick as a free-running 24-bit down-counter on the processor clock, to time one update.
 * Under QEMU's -icount every instruction advances virtual time by the same amount, so ticks are
 * proportional to instructions; `seaforce pil` calibrates the ratio with a loop of a known
 * number of instructions (SF_PIL_CALIBRATE). On a real Cortex-M7 use the DWT cycle counter
 * (DWT->CYCCNT) instead, which counts cycles, not instructions. */

#include <stdint.h>

#define SYST_CSR (*(volatile uint32_t*)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u)

static inline void cycle_counter_start(void) {
  SYST_RVR = 0x00FFFFFFu;
  SYST_CVR = 0u;
  SYST_CSR = 5u; /* enabled, processor clock, no interrupt */
}
static inline uint32_t cycle_counter_now(void) { return SYST_CVR; }
/* Ticks from `start` to `end` of a counter that counts down and wraps at 2^24. */
static inline uint32_t cycle_counter_elapsed(uint32_t start, uint32_t end) {
  return (start - end) & 0x00FFFFFFu;
}

#endif
