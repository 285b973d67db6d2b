/* tl_bsp.h: what the example main loop needs from the board.
 *
 * A port to a real MCU implements these over its UART driver (a receive ring
 * filled from the RX interrupt), a millisecond tick, and the motion planner.
 * tl_host_bsp.c implements them over a POSIX tty for the tests. */
#ifndef TL_BSP_H
#define TL_BSP_H

#include <stddef.h>
#include <stdint.h>

#include "tl_messages.h"

/* Take one received byte if there is one: return 1 and set *byte, else 0. */
int bsp_uart_read(uint8_t *byte);

/* Queue n bytes for transmission (blocking until queued is fine). */
void bsp_uart_write(const uint8_t *data, size_t n);

/* Milliseconds since boot, wrapping at 2^32. */
uint32_t bsp_millis(void);

/* This controller's id, sent in HELLO. */
uint16_t bsp_device_id(void);

/* Hand a fresh, checked target set to the motion planner. */
void bsp_arm_targets(const tl_targets_msg_t *targets);

/* Drop every target the planner holds (fault, link loss, empty TARGETS). */
void bsp_arm_clear(void);

/* An operator input (pause button...): return 1 and set *command, else 0. */
int bsp_operator_command(uint8_t *command);

/* Nonzero while the loop should run (always 1 on an MCU). */
int bsp_running(void);

/* Called once per received event, for diagnostics (may do nothing). */
void bsp_trace_frame(const tl_msg_t *msg);
void bsp_trace_bad(tl_bad_reason_t why);

#endif /* TL_BSP_H */
