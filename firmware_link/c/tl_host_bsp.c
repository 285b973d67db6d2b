/* tl_host_bsp.c: tl_bsp.h over a POSIX tty, to run the example loop on a PC.
 *
 *   TL_UART=/dev/pts/3 ./tl_example_mcu
 *
 * stdout gets one line per event (READY, FRAME <canonical>, CLEAR, BAD <reason>,
 * and ARM frame_seq=N count=K x,y,z,track_id ... with x,y,z in 0.1 mm); stdin
 * takes operator commands, one per line: pause, resume, request_targets,
 * clear_fault; end of input (or "quit") stops the loop. */
#define _DEFAULT_SOURCE 1
#define TL_WITH_STDIO 1
#include "tl_bsp.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

static int uart_fd = -1;
static int running = 1;
static int pending_command;
static uint8_t rx_buf[256];
static size_t rx_len;
static size_t rx_pos;
static char in_line[128];
static size_t in_len;

static void open_uart(void)
{
    const char *path = getenv("TL_UART");
    struct termios tio;
    if (path == NULL) {
        fprintf(stderr, "set TL_UART to the serial device\n");
        exit(2);
    }
    uart_fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (uart_fd < 0) {
        fprintf(stderr, "open %s: %s\n", path, strerror(errno));
        exit(2);
    }
    if (tcgetattr(uart_fd, &tio) == 0) {
        cfmakeraw(&tio);
        tcsetattr(uart_fd, TCSANOW, &tio);
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    printf("READY\n");
}

static void handle_stdin_line(void)
{
    static const struct { const char *name; uint8_t code; } names[] = {
        {"pause", TL_COMMAND_PAUSE},
        {"resume", TL_COMMAND_RESUME},
        {"request_targets", TL_COMMAND_REQUEST_TARGETS},
        {"clear_fault", TL_COMMAND_CLEAR_FAULT},
    };
    size_t i;
    in_line[in_len] = '\0';
    if (strcmp(in_line, "quit") == 0) {
        running = 0;
    }
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        if (strcmp(in_line, names[i].name) == 0) {
            pending_command = names[i].code;
        }
    }
    in_len = 0;
}

/* Wait up to 5 ms for UART or stdin input; this is the host's "idle". */
static void poll_inputs(void)
{
    struct pollfd fds[2];
    fds[0].fd = uart_fd;
    fds[0].events = POLLIN;
    fds[1].fd = STDIN_FILENO;
    fds[1].events = POLLIN;
    if (poll(fds, 2, 5) <= 0) {
        return;
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
        ssize_t n = read(uart_fd, rx_buf, sizeof rx_buf);
        if (n > 0) {
            rx_len = (size_t)n;
            rx_pos = 0;
        } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
            printf("UART closed\n");
            running = 0;
        }
    }
    if (fds[1].revents & (POLLIN | POLLHUP)) {
        char c;
        ssize_t n = read(STDIN_FILENO, &c, 1);
        if (n <= 0) {
            running = 0;
        } else if (c == '\n') {
            handle_stdin_line();
        } else if (in_len + 1 < sizeof in_line) {
            in_line[in_len++] = c;
        }
    }
}

int bsp_uart_read(uint8_t *byte)
{
    if (uart_fd < 0) {
        open_uart();
    }
    if (rx_pos >= rx_len) {
        return 0;
    }
    *byte = rx_buf[rx_pos++];
    return 1;
}

void bsp_uart_write(const uint8_t *data, size_t n)
{
    while (n > 0) {
        ssize_t w = write(uart_fd, data, n);
        if (w > 0) {
            data += w;
            n -= (size_t)w;
        } else if (w < 0 && errno != EAGAIN && errno != EINTR) {
            running = 0;
            return;
        }
    }
}

uint32_t bsp_millis(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u);
}

uint16_t bsp_device_id(void)
{
    const char *id = getenv("TL_DEVICE_ID");
    return (uint16_t)(id ? strtoul(id, NULL, 0) : 7u);
}

void bsp_arm_targets(const tl_targets_msg_t *t)
{
    uint8_t i;
    printf("ARM frame_seq=%" PRIu32 " count=%u", t->frame_seq, (unsigned)t->count);
    for (i = 0; i < t->count; ++i) {
        printf(" %" PRIi32 ",%" PRIi32 ",%" PRIi32 ",%" PRIu32, t->targets[i].x_tenth_mm,
               t->targets[i].y_tenth_mm, t->targets[i].z_tenth_mm, t->targets[i].track_id);
    }
    printf("\n");
}

void bsp_arm_clear(void)
{
    printf("CLEAR\n");
}

int bsp_operator_command(uint8_t *command)
{
    if (pending_command == 0) {
        return 0;
    }
    *command = (uint8_t)pending_command;
    pending_command = 0;
    return 1;
}

int bsp_running(void)
{
    if (uart_fd < 0) {
        open_uart();
    }
    if (running && rx_pos >= rx_len) {
        poll_inputs();
    }
    return running;
}

void bsp_trace_frame(const tl_msg_t *msg)
{
    if (msg->type == TL_MSG_STATUS) {
        return; /* every heartbeat would flood the test's reader */
    }
    printf("FRAME ");
    tl_print_msg(stdout, msg);
    printf("\n");
}

void bsp_trace_bad(tl_bad_reason_t why)
{
    printf("BAD %s\n", tl_bad_reason_name(why));
}
