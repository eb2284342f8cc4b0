#include "cmsdk_uart.h"

typedef struct {
  volatile uint32_t data;
  volatile uint32_t state; /* bit 0: TX buffer full, bit 1: RX buffer full */
  volatile uint32_t ctrl;  /* bit 0: TX enable, bit 1: RX enable */
  volatile uint32_t intstatus;
  volatile uint32_t bauddiv;
} CmsdkUart;

#define UART0 ((CmsdkUart*)0x40004000u)
#define UART_STATE_TX_FULL 1u
#define UART_STATE_RX_FULL 2u
#define UART_CTRL_RX_INTERRUPT 8u
#define UART_INT_RX 2u
/* UART0's receive interrupt on the MPS2 boards, and the NVIC's set-enable and clear-pending. */
#define UART0_RX_IRQ 0u
#define NVIC_ISER0 (*(volatile uint32_t*)0xE000E100u)
#define NVIC_ICPR0 (*(volatile uint32_t*)0xE000E280u)

void uart_init(void) {
  UART0->bauddiv = 16u; /* the smallest divider the UART accepts; the emulated link ignores it */
  UART0->ctrl = 3u | UART_CTRL_RX_INTERRUPT;
  /* The receive interrupt is enabled but masked (PRIMASK): it is never taken, it only wakes the
   * core from WFI. Waiting in WFI instead of spinning on the status register leaves the core
   * idle between frames, which is what a drive's main loop does between timer interrupts, and
   * lets QEMU deliver the next byte at once. */
  __asm volatile("cpsid i" ::: "memory");
  NVIC_ISER0 = 1u << UART0_RX_IRQ;
}

void uart_write(const uint8_t* bytes, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    while (UART0->state & UART_STATE_TX_FULL) {
    }
    UART0->data = bytes[i];
  }
}

uint8_t uart_read_byte(void) {
  while (!(UART0->state & UART_STATE_RX_FULL)) __asm volatile("wfi" ::: "memory");
  const uint8_t byte = (uint8_t)UART0->data;
  UART0->intstatus = UART_INT_RX;
  NVIC_ICPR0 = 1u << UART0_RX_IRQ;
  return byte;
}
