/* tl_vectors_test.c: cross-check the C framing against the Python codec.
 *
 *   tl_vectors_test decode < vectors.txt   feed each "<name> <hex>" stream to the
 *                                          parser byte by byte; print every event
 *                                          in canonical form, re-encode every good
 *                                          frame, and print the counters
 *   tl_vectors_test emit                   print frames built by the C encoder
 *
 * The Python tests run both modes and compare with firmware_link.vectors. */
#define TL_WITH_STDIO 1
#include "tl_frame.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#define LINE_MAX_CHARS 65536

static char line[LINE_MAX_CHARS];
static uint8_t stream[LINE_MAX_CHARS / 2];
static tl_parser_t parser;

static int hex_nibble(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

static void print_hex(const uint8_t *d, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        printf("%02x", d[i]);
    }
}

static int decode_line(char *text)
{
    char *space = strchr(text, ' ');
    const char *name = text;
    const char *hex;
    size_t n = 0;
    size_t i;
    tl_msg_t msg;
    tl_bad_reason_t why = TL_BAD_NONE;
    uint8_t wire[TL_MAX_WIRE];

    if (space == NULL) {
        fprintf(stderr, "bad vector line: %s\n", text);
        return 1;
    }
    *space = '\0';
    hex = space + 1;
    while (hex[0] && hex[1] && hex[0] != '\n') {
        int hi = hex_nibble(hex[0]);
        int lo = hex_nibble(hex[1]);
        if (hi < 0 || lo < 0 || n >= sizeof stream) {
            fprintf(stderr, "bad hex in vector %s\n", name);
            return 1;
        }
        stream[n++] = (uint8_t)(hi * 16 + lo);
        hex += 2;
    }

    tl_parser_init(&parser);
    for (i = 0; i < n; ++i) {
        switch (tl_parser_feed(&parser, stream[i], &msg, &why)) {
        case TL_RX_FRAME: {
            size_t len;
            printf("%s FRAME ", name);
            tl_print_msg(stdout, &msg);
            printf("\n%s REENC ", name);
            len = tl_encode_frame(&msg, wire, sizeof wire);
            print_hex(wire, len);
            printf("\n");
            break;
        }
        case TL_RX_BAD:
            printf("%s BAD %s\n", name, tl_bad_reason_name(why));
            break;
        case TL_RX_NONE:
            break;
        }
    }
    printf("%s END frames=%" PRIu32 " bad=%" PRIu32 "\n", name, parser.frames, parser.bad_total);
    return 0;
}

static void emit(const char *name, const tl_msg_t *m)
{
    uint8_t wire[TL_MAX_WIRE];
    size_t len = tl_encode_frame(m, wire, sizeof wire);
    printf("%s ", name);
    print_hex(wire, len);
    printf("\n");
}

static int emit_all(void)
{
    tl_msg_t m;

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_HELLO;
    m.seq = 0;
    m.u.hello.protocol_version = TL_PROTOCOL_VERSION;
    m.u.hello.role = TL_ROLE_CONTROLLER;
    m.u.hello.device_id = 0x0102u;
    m.u.hello.schema_hash = TL_SCHEMA_HASH;
    emit("c_hello", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_TARGETS;
    m.seq = 1;
    m.u.targets.frame_seq = 0xA5A5A5A5ul;
    m.u.targets.t_capture_us = 0x0123456789ABCDEFull;
    m.u.targets.count = 3;
    m.u.targets.targets[0].x_tenth_mm = -1;
    m.u.targets.targets[0].y_tenth_mm = INT32_MAX;
    m.u.targets.targets[0].z_tenth_mm = INT32_MIN;
    m.u.targets.targets[0].score_permille = 1000;
    m.u.targets.targets[0].flags = 0xFFFFu;
    m.u.targets.targets[0].track_id = UINT32_MAX;
    m.u.targets.targets[0].frames_fused = UINT8_MAX;
    m.u.targets.targets[1].x_tenth_mm = 100;
    m.u.targets.targets[1].y_tenth_mm = -200;
    m.u.targets.targets[1].z_tenth_mm = 300;
    m.u.targets.targets[1].track_id = 42u;
    m.u.targets.targets[1].frames_fused = 8u;
    m.u.targets.targets[2].x_tenth_mm = 5;
    m.u.targets.targets[2].y_tenth_mm = 6;
    m.u.targets.targets[2].z_tenth_mm = 7;
    m.u.targets.targets[2].score_permille = 8;
    m.u.targets.targets[2].flags = TL_TARGET_FLAGS_DEPTH_SECONDARY;
    emit("c_targets", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_TARGETS;
    m.seq = 2;
    m.u.targets.frame_seq = 99;
    emit("c_targets_empty", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_STATUS;
    m.seq = 3;
    m.u.status.state = TL_STATE_PAUSED;
    m.u.status.fault_bits = TL_FAULT_BITS_CAMERA | TL_FAULT_BITS_WATCHDOG;
    m.u.status.fps_centi = 1500;
    m.u.status.latency_us = 70000;
    m.u.status.heartbeat = 3;
    emit("c_status", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_HEARTBEAT;
    m.seq = 0xFFFFu;
    m.u.heartbeat.counter = 65535;
    m.u.heartbeat.uptime_ms = 123456789ul;
    emit("c_heartbeat", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_COMMAND;
    m.seq = 5;
    m.u.command.command = TL_COMMAND_REQUEST_TARGETS;
    emit("c_command", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_ACK;
    m.seq = 6;
    m.u.ack.acked_type = TL_MSG_TARGETS;
    m.u.ack.acked_seq = 1;
    emit("c_ack", &m);

    memset(&m, 0, sizeof m);
    m.type = TL_MSG_NACK;
    m.seq = 7;
    m.u.nack.nacked_type = 0x42;
    m.u.nack.nacked_seq = 9;
    m.u.nack.reason = TL_NACK_REASON_UNKNOWN_TYPE;
    emit("c_nack", &m);

    /* The encoder must refuse what breaks a limit rather than send it. */
    memset(&m, 0, sizeof m);
    m.type = TL_MSG_TARGETS;
    m.u.targets.count = 9;
    if (tl_encode_frame(&m, NULL, 0) != 0) return 1;
    {
        uint8_t wire[TL_MAX_WIRE];
        if (tl_encode_frame(&m, wire, sizeof wire) != 0) return 1;
        m.u.targets.count = 1;
        m.u.targets.targets[0].score_permille = 1001;
        if (tl_encode_frame(&m, wire, sizeof wire) != 0) return 1;
        memset(&m, 0, sizeof m);
        m.type = TL_MSG_COMMAND;
        m.u.command.command = 99;
        if (tl_encode_frame(&m, wire, sizeof wire) != 0) return 1;
        m.type = 0x42;
        if (tl_encode_frame(&m, wire, sizeof wire) != 0) return 1;
        if (tl_crc16((const uint8_t *)"123456789", 9) != 0x29B1u) return 1;
    }
    printf("REFUSALS ok\n");
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "emit") == 0) {
        return emit_all();
    }
    if (argc == 2 && strcmp(argv[1], "decode") == 0) {
        while (fgets(line, sizeof line, stdin) != NULL) {
            if (line[0] == '#' || line[0] == '\n') {
                continue;
            }
            if (decode_line(line) != 0) {
                return 1;
            }
        }
        return 0;
    }
    fprintf(stderr, "usage: %s decode|emit\n", argv[0]);
    return 2;
}
