/* tl_example_main.c: example arm-controller main loop for a generic MCU. C99.
 *
 * UART byte in -> parser state machine -> frame -> handled. No malloc: every
 * buffer is static. The board supplies the functions of tl_bsp.h.
 *
 * What it does:
 *   - answers every appliance HELLO with its own HELLO, and refuses TARGETS if
 *     the appliance's schema hash differs from the one it was built with;
 *   - ACKs every TARGETS; a resend (same seq as the last one) is ACKed again but
 *     not handed to the planner twice; count 0 clears the planner;
 *   - refuses (NACK bad_value) a TARGETS that is not plausible: a point outside
 *     the arm's work envelope, or a frame_seq or capture time that does not move
 *     forward within the session. CRC-16 lets about 2^-16 of corrupted frames
 *     through as valid ones; this gate catches most of those that would move
 *     the arm (see firmware_link/README.md for the measured odds);
 *   - clears the planner when the appliance reports FAULT or goes silent;
 *   - sends a HEARTBEAT every TL_HEARTBEAT_MS, and operator commands as COMMAND. */
#include "tl_bsp.h"
#include "tl_frame.h"

#ifndef TL_HEARTBEAT_MS
#define TL_HEARTBEAT_MS 200u
#endif
#ifndef TL_LINK_DOWN_MS
#define TL_LINK_DOWN_MS 1000u
#endif
/* The arm's work envelope, robot base frame, 0.1 mm: set it to the arm's reach. */
#ifndef TL_ENV_XY_MAX_TENTH_MM
#define TL_ENV_XY_MAX_TENTH_MM 20000 /* |x|, |y| <= 2 m */
#endif
#ifndef TL_ENV_Z_MIN_TENTH_MM
#define TL_ENV_Z_MIN_TENTH_MM (-20000)
#endif
#ifndef TL_ENV_Z_MAX_TENTH_MM
#define TL_ENV_Z_MAX_TENTH_MM 20000
#endif

static tl_parser_t parser;
static uint8_t tx_buf[TL_MAX_WIRE];
static uint16_t tx_seq;
static uint16_t heartbeat_count;

static int appliance_up;         /* a matching HELLO or any good frame lately */
static int appliance_compatible; /* its HELLO carried our schema hash */
static uint32_t last_rx_ms;
static uint32_t last_heartbeat_ms;
static int have_last_targets;
static uint16_t last_targets_seq;
static int have_last_frame;      /* a non-empty TARGETS was taken this session */
static uint32_t last_frame_seq;  /* its camera frame_seq ... */
static uint64_t last_capture_us; /* ... and capture time */

static void send_msg(tl_msg_t *m)
{
    size_t n;
    m->seq = tx_seq++;
    n = tl_encode_frame(m, tx_buf, sizeof tx_buf);
    if (n != 0) {
        bsp_uart_write(tx_buf, n);
    }
}

static void send_ack(uint8_t type, uint16_t seq)
{
    tl_msg_t m;
    m.type = TL_MSG_ACK;
    m.u.ack.acked_type = type;
    m.u.ack.acked_seq = seq;
    send_msg(&m);
}

static void send_nack(uint8_t type, uint16_t seq, uint8_t reason)
{
    tl_msg_t m;
    m.type = TL_MSG_NACK;
    m.u.nack.nacked_type = type;
    m.u.nack.nacked_seq = seq;
    m.u.nack.reason = reason;
    send_msg(&m);
}

static void send_hello(void)
{
    tl_msg_t m;
    m.type = TL_MSG_HELLO;
    m.u.hello.protocol_version = TL_PROTOCOL_VERSION;
    m.u.hello.role = TL_ROLE_CONTROLLER;
    m.u.hello.device_id = bsp_device_id();
    m.u.hello.schema_hash = TL_SCHEMA_HASH;
    send_msg(&m);
}

static int in_envelope(const tl_target_t *t)
{
    return t->x_tenth_mm >= -TL_ENV_XY_MAX_TENTH_MM && t->x_tenth_mm <= TL_ENV_XY_MAX_TENTH_MM &&
           t->y_tenth_mm >= -TL_ENV_XY_MAX_TENTH_MM && t->y_tenth_mm <= TL_ENV_XY_MAX_TENTH_MM &&
           t->z_tenth_mm >= TL_ENV_Z_MIN_TENTH_MM && t->z_tenth_mm <= TL_ENV_Z_MAX_TENTH_MM;
}

/* 1 if a TARGETS with count > 0 could have come from the appliance: every point
 * inside the envelope, and frame_seq and capture time past the last ones taken
 * (the appliance's camera counts frames up; its clock only moves forward; a
 * new session, after HELLO, starts both afresh). */
static int plausible(const tl_targets_msg_t *t)
{
    uint8_t i;
    for (i = 0; i < t->count; ++i) {
        if (!in_envelope(&t->targets[i])) {
            return 0;
        }
    }
    /* Serial-number arithmetic: frame_seq may wrap at 2^32. */
    if (have_last_frame &&
        ((int32_t)(t->frame_seq - last_frame_seq) <= 0 || t->t_capture_us <= last_capture_us)) {
        /* Refused, and the baseline forgotten: if the frame taken last was the
         * corrupted one (its frame_seq pushed forward), this costs one good
         * frame, not every frame until the next session. */
        have_last_frame = 0;
        return 0;
    }
    return 1;
}

static void handle_targets(const tl_msg_t *m)
{
    const tl_targets_msg_t *t = &m->u.targets;
    if (!appliance_compatible) {
        send_nack(m->type, m->seq, TL_NACK_REASON_SCHEMA_MISMATCH);
        return;
    }
    if (have_last_targets && m->seq == last_targets_seq) {
        send_ack(m->type, m->seq); /* a resend of a frame we already took */
        return;
    }
    if (t->count != 0u && !plausible(t)) {
        send_nack(m->type, m->seq, TL_NACK_REASON_BAD_VALUE);
        return;
    }
    send_ack(m->type, m->seq);
    have_last_targets = 1;
    last_targets_seq = m->seq;
    if (t->count == 0u) {
        bsp_arm_clear(); /* a clear is always safe, whatever it carries */
        return;
    }
    have_last_frame = 1;
    last_frame_seq = t->frame_seq;
    last_capture_us = t->t_capture_us;
    bsp_arm_targets(t);
}

static void handle(const tl_msg_t *m, uint32_t now)
{
    last_rx_ms = now;
    bsp_trace_frame(m);
    switch (m->type) {
    case TL_MSG_HELLO:
        if (m->u.hello.role != TL_ROLE_APPLIANCE) {
            break;
        }
        appliance_compatible = m->u.hello.protocol_version == TL_PROTOCOL_VERSION &&
                               m->u.hello.schema_hash == TL_SCHEMA_HASH;
        appliance_up = 1;
        /* A new HELLO means a new session: nothing from the old one stands. */
        have_last_targets = 0;
        have_last_frame = 0;
        bsp_arm_clear();
        send_hello();
        break;
    case TL_MSG_TARGETS:
        handle_targets(m);
        break;
    case TL_MSG_STATUS:
        if (m->u.status.state == TL_STATE_FAULT) {
            bsp_arm_clear();
        }
        break;
    case TL_MSG_ACK:
    case TL_MSG_NACK:
        break; /* replies to our COMMANDs; a real port would retry on NACK BUSY */
    default:
        /* HEARTBEAT or COMMAND from the appliance side: not ours to take. */
        send_nack(m->type, m->seq, TL_NACK_REASON_UNSUPPORTED);
        break;
    }
}

int main(void)
{
    tl_parser_init(&parser);
    last_heartbeat_ms = bsp_millis();
    while (bsp_running()) {
        uint8_t byte;
        uint8_t command;
        uint32_t now = bsp_millis();
        tl_msg_t msg;
        tl_bad_reason_t why;

        while (bsp_uart_read(&byte)) {
            switch (tl_parser_feed(&parser, byte, &msg, &why)) {
            case TL_RX_FRAME:
                handle(&msg, now);
                break;
            case TL_RX_BAD:
                bsp_trace_bad(why); /* counted in parser.bad[why] */
                break;
            case TL_RX_NONE:
                break;
            }
        }

        if ((uint32_t)(now - last_heartbeat_ms) >= TL_HEARTBEAT_MS) {
            tl_msg_t hb;
            last_heartbeat_ms = now;
            hb.type = TL_MSG_HEARTBEAT;
            hb.u.heartbeat.counter = heartbeat_count++;
            hb.u.heartbeat.uptime_ms = now;
            send_msg(&hb);
        }
        if (appliance_up && (uint32_t)(now - last_rx_ms) > TL_LINK_DOWN_MS) {
            /* The appliance went silent: its targets are stale from now on. */
            appliance_up = 0;
            have_last_targets = 0;
            bsp_arm_clear();
        }
        if (bsp_operator_command(&command)) {
            tl_msg_t c;
            c.type = TL_MSG_COMMAND;
            c.u.command.command = command;
            send_msg(&c);
        }
    }
    return 0;
}
