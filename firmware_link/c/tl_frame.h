/* tl_frame.h: framing for the tomato-edge link, C99, no malloc.
 *
 * Wire format (see firmware_link/codec.py for the full diagram):
 *
 *   0x00 | COBS( version u8 | msg_type u8 | seq u16 | payload | crc16 u16 ) | 0x00
 *
 * crc16 is CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) over header and payload.
 * All integers are little-endian.
 *
 * The parser is an explicit state machine fed one byte at a time: call
 * tl_parser_feed() from the UART receive path (it never blocks and holds one
 * static frame buffer). The encoder writes a whole frame into a caller buffer
 * of TL_MAX_WIRE bytes. */
#ifndef TL_FRAME_H
#define TL_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "tl_messages.h"

/* Parser states. A block is the bytes between two 0x00 delimiters. */
typedef enum {
    TL_PS_IDLE = 0, /* no block started: waiting for its first code byte */
    TL_PS_CODE,     /* a run just ended: the next byte is a code byte (or 0x00) */
    TL_PS_DATA,     /* inside a run: `remaining` data bytes to go */
    TL_PS_DISCARD   /* block too long: drop bytes up to the next 0x00 */
} tl_parser_state_t;

typedef struct {
    tl_parser_state_t state;
    uint8_t code;      /* code byte of the current run */
    uint8_t remaining; /* data bytes left in the current run */
    uint16_t enc_len;  /* stuffed bytes seen in this block */
    uint16_t raw_len;  /* un-stuffed bytes in raw[] */
    uint8_t raw[TL_MAX_RAW];
    /* Counters; never reset by the parser itself. */
    uint32_t frames;
    uint32_t bad_total;
    uint32_t bad[TL_BAD_COUNT];
} tl_parser_t;

typedef enum {
    TL_RX_NONE = 0, /* byte taken, nothing completed */
    TL_RX_FRAME,    /* *out holds a good frame */
    TL_RX_BAD       /* a block was refused; *why says why (also counted) */
} tl_rx_t;

void tl_parser_init(tl_parser_t *p);

/* Feed one received byte. On TL_RX_FRAME, *out holds the message; on TL_RX_BAD,
 * *why holds the reason. Both out and why must be valid pointers. */
tl_rx_t tl_parser_feed(tl_parser_t *p, uint8_t byte, tl_msg_t *out, tl_bad_reason_t *why);

/* CRC-16/CCITT-FALSE of n bytes. tl_crc16("123456789", 9) == 0x29B1. */
uint16_t tl_crc16(const uint8_t *data, size_t n);

/* COBS-encode n bytes into out (cap bytes); return the length, 0 if cap is short.
 * The output holds no 0x00 and is at most n + 1 + n / 254 bytes. */
size_t tl_cobs_encode(const uint8_t *in, size_t n, uint8_t *out, size_t cap);

/* Encode m (its type, seq and payload) as 0x00 COBS(...) 0x00 into wire; return
 * the length, or 0 if a field breaks its limit or cap < TL_MAX_WIRE is too small. */
size_t tl_encode_frame(const tl_msg_t *m, uint8_t *wire, size_t cap);

#endif /* TL_FRAME_H */
