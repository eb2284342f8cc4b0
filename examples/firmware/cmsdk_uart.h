#ifndef SEAFORCE_FIRMWARE_CMSDK_UART_H
#define SEAFORCE_FIRMWARE_CMSDK_UART_H
/* Polled driver of the ARM CMSDK APB UART (UART0 of the MPS2 boards, at 0x40004000): the
 * firmware's only link to the host. A real drive would use its own UART, SPI or EtherCAT
 * driver here; the controller does not depend on it. */

#include <stddef.h>
#include <stdint.h>

void uart_init(void);
void uart_write(const uint8_t* bytes, size_t n);
uint8_t uart_read_byte(void);

#endif
