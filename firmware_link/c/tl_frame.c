/* tl_frame.c: COBS framing, CRC and the parser state machine. C99, no malloc. */
#include "tl_frame.h"

#include <string.h>

uint16_t tl_crc16(const uint8_t *data, size_t n)
{
    uint16_t crc = 0xFFFFu;
    size_t i;
    int bit;
    for (i = 0; i < n; ++i) {
        crc ^= (uint16_t)((uint16_t)data[i] << 8);
        for (bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
        }
    }
    return crc;
}

size_t tl_cobs_encode(const uint8_t *in, size_t n, uint8_t *out, size_t cap)
{
    size_t o = 1;       /* next output byte */
    size_t code_at = 0; /* where the current run's code byte goes */
    uint8_t code = 1;   /* current run length + 1 */
    size_t i;
    /* Bounds are checked as the output grows (at most n + 1 + n / 254 bytes),
     * not by that formula: a division would pull a libgcc routine into a
     * Cortex-M0+ build, which has no divide instruction. */
    if (cap == 0u) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (o >= cap) {
            return 0;
        }
        if (in[i] == 0) {
            out[code_at] = code;
            code_at = o++;
            code = 1;
        } else {
            out[o++] = in[i];
            ++code;
            if (code == 0xFFu) { /* a full 254-byte run implies no zero */
                if (o >= cap) {
                    return 0;
                }
                out[code_at] = code;
                code_at = o++;
                code = 1;
            }
        }
    }
    out[code_at] = code;
    return o;
}

size_t tl_encode_frame(const tl_msg_t *m, uint8_t *wire, size_t cap)
{
    uint8_t raw[TL_MAX_RAW];
    size_t n;
    size_t len;
    uint16_t crc;
    if (cap < 2u) {
        return 0;
    }
    raw[0] = (uint8_t)TL_PROTOCOL_VERSION;
    raw[1] = m->type;
    tl_put_u16(raw + 2, m->seq);
    n = tl_pack_any(m, raw + TL_HEADER_SIZE);
    if (n == 0) { /* no message has an empty payload: 0 means refused */
        return 0;
    }
    n += TL_HEADER_SIZE;
    crc = tl_crc16(raw, n);
    tl_put_u16(raw + n, crc);
    n += TL_CRC_SIZE;
    wire[0] = 0x00; /* ends whatever garbage the receiver holds */
    len = tl_cobs_encode(raw, n, wire + 1, cap - 2u);
    if (len == 0) {
        return 0;
    }
    wire[1 + len] = 0x00;
    return len + 2u;
}

static void block_reset(tl_parser_t *p)
{
    p->state = TL_PS_IDLE;
    p->code = 0;
    p->remaining = 0;
    p->enc_len = 0;
    p->raw_len = 0;
}

void tl_parser_init(tl_parser_t *p)
{
    memset(p, 0, sizeof *p);
    block_reset(p);
}

static tl_rx_t refuse(tl_parser_t *p, tl_bad_reason_t reason, tl_bad_reason_t *why)
{
    p->bad_total++;
    p->bad[reason]++;
    *why = reason;
    return TL_RX_BAD;
}

static void push(tl_parser_t *p, uint8_t b)
{
    /* enc_len <= TL_MAX_BLOCK bounds raw_len below TL_MAX_RAW; the check keeps
     * the buffer safe even if that reasoning is ever broken. */
    if (p->raw_len < TL_MAX_RAW) {
        p->raw[p->raw_len++] = b;
    }
}

/* A block ended cleanly on a run boundary: check it, in the order of codec.py. */
static tl_rx_t finish(tl_parser_t *p, tl_msg_t *out, tl_bad_reason_t *why)
{
    size_t body;
    uint16_t crc;
    tl_bad_reason_t r;
    int foreign;
    if (p->raw_len < TL_HEADER_SIZE + TL_CRC_SIZE) {
        return refuse(p, TL_BAD_SHORT, why);
    }
    body = (size_t)p->raw_len - TL_CRC_SIZE;
    crc = tl_get_u16(p->raw + body);
    if (tl_crc16(p->raw, body) != crc) {
        return refuse(p, TL_BAD_CRC, why);
    }
    /* A HELLO keeps its layout in every protocol version: decode it whatever
     * its version, so a peer built from another spec is named and refused by
     * its schema hash; anything else from another version is refused here. */
    foreign = p->raw[0] != TL_PROTOCOL_VERSION;
    if (foreign && p->raw[1] != TL_MSG_HELLO) {
        return refuse(p, TL_BAD_VERSION, why);
    }
    out->seq = tl_get_u16(p->raw + 2);
    r = tl_unpack_any(p->raw[1], p->raw + TL_HEADER_SIZE, body - TL_HEADER_SIZE, out);
    if (r != TL_BAD_NONE) {
        return refuse(p, foreign ? TL_BAD_VERSION : r, why);
    }
    p->frames++;
    return TL_RX_FRAME;
}

static void start_run(tl_parser_t *p, uint8_t code)
{
    p->code = code;
    p->remaining = (uint8_t)(code - 1u);
    p->state = p->remaining ? TL_PS_DATA : TL_PS_CODE;
}

tl_rx_t tl_parser_feed(tl_parser_t *p, uint8_t byte, tl_msg_t *out, tl_bad_reason_t *why)
{
    tl_rx_t result = TL_RX_NONE;

    if (byte == 0x00) {
        switch (p->state) {
        case TL_PS_IDLE:    /* empty block: a delimiter run, ignored */
        case TL_PS_DISCARD: /* end of an oversized block, already counted */
            break;
        case TL_PS_DATA: /* the last run was cut short: a truncated frame */
            result = refuse(p, TL_BAD_COBS, why);
            break;
        case TL_PS_CODE:
            result = finish(p, out, why);
            break;
        }
        block_reset(p);
        return result;
    }

    if (p->state == TL_PS_DISCARD) {
        return TL_RX_NONE;
    }
    if (p->enc_len >= TL_MAX_BLOCK) {
        p->state = TL_PS_DISCARD;
        return refuse(p, TL_BAD_OVERSIZED, why);
    }
    p->enc_len++;

    switch (p->state) {
    case TL_PS_IDLE:
        start_run(p, byte);
        break;
    case TL_PS_CODE:
        if (p->code != 0xFFu) {
            push(p, 0x00); /* the zero this code byte stands for */
        }
        start_run(p, byte);
        break;
    case TL_PS_DATA:
        push(p, byte);
        if (--p->remaining == 0) {
            p->state = TL_PS_CODE;
        }
        break;
    case TL_PS_DISCARD:
        break;
    }
    return TL_RX_NONE;
}
