#include "wb_device.h"

#include <stddef.h>

#include "wb_crc.h"

/* An outgoing frame is assembled here, then queued whole or not at all. */
typedef struct {
    char buf[112];
    uint8_t len;
    uint8_t overflow;
} frame_out;

static void put(frame_out *f, const char *s)
{
    while (*s != '\0') {
        if (f->len >= sizeof f->buf - 7u) { /* room for "*XXXX\n" */
            f->overflow = 1;
            return;
        }
        f->buf[f->len++] = *s++;
    }
}

/* Decimal by repeated subtraction of powers of ten: an AVR has no divider, and a 32-bit
 * division in software costs ~600 cycles a digit, which made a reply take most of a ms. */
static void put_u32(frame_out *f, uint32_t v)
{
    static const uint32_t powers[] = {1000000000uL, 100000000uL, 10000000uL, 1000000uL,
                                      100000uL, 10000uL, 1000u, 100u, 10u, 1u};
    char text[11];
    uint8_t n = 0;
    for (uint8_t i = 0; i < 10u; i++) {
        char digit = '0';
        while (v >= powers[i]) {
            v -= powers[i];
            digit++;
        }
        if (digit != '0' || n > 0u || i == 9u) text[n++] = digit;
    }
    text[n] = '\0';
    put(f, text);
}

static void begin(frame_out *f, uint16_t seq, const char *cmd)
{
    f->len = 0;
    f->overflow = 0;
    put_u32(f, WB_PROTO_VERSION);
    put(f, " ");
    put_u32(f, seq);
    put(f, " ");
    put(f, cmd);
}

static void send(wb_device *d, frame_out *f)
{
    static const char hex[] = "0123456789ABCDEF";
    uint16_t crc;
    uint16_t free_bytes = (uint16_t)(WB_TX_CAP - wb_device_tx_pending(d));
    if (f->overflow) return;
    crc = wb_crc16((const uint8_t *)f->buf, f->len);
    f->buf[f->len++] = '*';
    f->buf[f->len++] = hex[(crc >> 12) & 0xFu];
    f->buf[f->len++] = hex[(crc >> 8) & 0xFu];
    f->buf[f->len++] = hex[(crc >> 4) & 0xFu];
    f->buf[f->len++] = hex[crc & 0xFu];
    f->buf[f->len++] = '\n';
    if (f->len > free_bytes) {
        d->tx_dropped++;
        return;
    }
    for (uint8_t i = 0; i < f->len; i++) {
        d->tx[d->tx_head] = (uint8_t)f->buf[i];
        d->tx_head = (uint16_t)((d->tx_head + 1u) % WB_TX_CAP);
    }
}

static void reply(wb_device *d, uint16_t seq, const char *cmd, const char *arg)
{
    frame_out f;
    begin(&f, seq, cmd);
    if (arg != NULL) {
        put(&f, " ");
        put(&f, arg);
    }
    send(d, &f);
}

static const char *safe_name(wb_safe_reason r)
{
    switch (r) {
    case WB_SAFE_SILENCE: return "silence";
    case WB_SAFE_BURST: return "burst";
    case WB_SAFE_OVERSIZE: return "oversize";
    default: return "boot";
    }
}

uint16_t wb_device_tx_pending(const wb_device *d)
{
    return (uint16_t)((d->tx_head + WB_TX_CAP - d->tx_tail) % WB_TX_CAP);
}

int wb_device_tx_next(wb_device *d)
{
    int byte;
    if (d->tx_head == d->tx_tail) return -1;
    byte = d->tx[d->tx_tail];
    d->tx_tail = (uint16_t)((d->tx_tail + 1u) % WB_TX_CAP);
    return byte;
}

void wb_device_init(wb_device *d, const char *target, uint32_t now_ms)
{
    frame_out f;
    wb_line_init(&d->line);
    wb_sched_init(&d->sched);
    d->target = target;
    d->boot_ms = now_ms;
    d->last_rx_ms = now_ms;
    d->host_seen = 0;
    d->silence_tripped = 0;
    d->bad_run = 0;
    d->last_safe = WB_SAFE_NONE;
    d->safe_count = 0;
    d->tx_dropped = 0;
    d->tx_head = d->tx_tail = 0;
    begin(&f, 0, "BOOT");
    put(&f, " fw=" WB_FW_VERSION " proto=");
    put_u32(&f, WB_PROTO_VERSION);
    send(d, &f);
}

void wb_device_failsafe(wb_device *d, wb_safe_reason reason, uint32_t now_ms)
{
    uint16_t seq = d->sched.active ? d->sched.seq : 0u;
    wb_sched_stop(&d->sched, now_ms);
    d->last_safe = reason;
    d->safe_count++;
    reply(d, seq, "SAFE", safe_name(reason));
}

static void bad_frame(wb_device *d, uint16_t seq, wb_err err, uint32_t now_ms)
{
    reply(d, seq, "ERR", wb_err_name(err));
    if (d->bad_run < 255u) d->bad_run++;
    if (d->bad_run == WB_BAD_FRAME_BURST) wb_device_failsafe(d, WB_SAFE_BURST, now_ms);
}

static void hello(wb_device *d, uint16_t seq)
{
    frame_out f;
    begin(&f, seq, "HELLO");
    put(&f, " fw=" WB_FW_VERSION " proto=");
    put_u32(&f, WB_PROTO_VERSION);
    put(&f, " motors=");
    put_u32(&f, WB_MOTORS);
    put(&f, " caps=pwm,squeeze,stop hb=");
    put_u32(&f, WB_HEARTBEAT_TIMEOUT_MS);
    put(&f, " table=" WB_TABLE_CRC_HEX " target=");
    put(&f, d->target);
    send(d, &f);
}

static const wb_pattern *find_pattern(const char *name)
{
    for (uint8_t i = 0; i < WB_PATTERN_COUNT; i++) {
        const char *a = wb_patterns[i].name;
        const char *b = name;
        while (*a != '\0' && *a == *b) {
            a++;
            b++;
        }
        if (*a == '\0' && *b == '\0') return &wb_patterns[i];
    }
    return NULL;
}

static int same(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

/* Pre-empt whatever plays (its PRE names the command that replaced it), then ACK seq. */
static void preempt_and_ack(wb_device *d, uint16_t seq, uint32_t now_ms)
{
    uint16_t old = d->sched.seq;
    if (wb_sched_stop(&d->sched, now_ms)) {
        frame_out f;
        begin(&f, old, "PRE");
        put(&f, " ");
        put_u32(&f, seq);
        send(d, &f);
    }
    reply(d, seq, "ACK", NULL);
}

static wb_err handle(wb_device *d, const wb_frame *fr, uint32_t now_ms)
{
    uint32_t power, squeeze_ms, pattern_ms;
    const wb_pattern *p;
    if (same(fr->cmd, "PING")) {
        frame_out f;
        if (fr->argc != 0u) return WB_ERR_ARG;
        begin(&f, fr->seq, "PONG");
        put(&f, " ");
        put_u32(&f, now_ms - d->boot_ms);
        send(d, &f);
    } else if (same(fr->cmd, "HELLO")) {
        if (fr->argc != 0u) return WB_ERR_ARG;
        hello(d, fr->seq);
    } else if (same(fr->cmd, "PLAY")) {
        /* PLAY <pattern> <power 0..9> <squeeze_ms> <pattern_ms> */
        if (fr->argc != 4u) return WB_ERR_ARG;
        p = find_pattern(fr->argv[0]);
        if (p == NULL || wb_parse_u32(fr->argv[1], WB_POWER_MAX, &power) != 0 ||
            wb_parse_u32(fr->argv[2], WB_SQUEEZE_MAX_ON_MS, &squeeze_ms) != 0 ||
            wb_parse_u32(fr->argv[3], WB_PATTERN_MAX_MS, &pattern_ms) != 0) {
            return WB_ERR_ARG;
        }
        preempt_and_ack(d, fr->seq, now_ms);
        wb_sched_start(&d->sched, p, (uint8_t)power, (uint16_t)squeeze_ms, pattern_ms, fr->seq,
                       now_ms);
    } else if (same(fr->cmd, "STOP")) {
        if (fr->argc != 0u) return WB_ERR_ARG;
        preempt_and_ack(d, fr->seq, now_ms);
    } else {
        return WB_ERR_UNKNOWN;
    }
    return WB_OK;
}

void wb_device_rx(wb_device *d, uint8_t byte, uint32_t now_ms)
{
    wb_frame fr;
    wb_err err;
    wb_line_status st = wb_line_push(&d->line, byte);
    if (st == WB_LINE_OVERSIZE) {
        reply(d, 0, "ERR", wb_err_name(WB_ERR_OVERSIZE));
        wb_device_failsafe(d, WB_SAFE_OVERSIZE, now_ms);
        return;
    }
    if (st != WB_LINE_READY) return;
    if (d->line.buf[0] == '\0') return; /* an empty line is ignored (lets a host resync) */
    err = wb_frame_parse(d->line.buf, &fr);
    if (err != WB_ERR_CRC && err != WB_ERR_SYNTAX) {
        /* An intact frame, even one refused, shows the host is alive. */
        d->host_seen = 1;
        d->silence_tripped = 0;
        d->last_rx_ms = now_ms;
    }
    if (err == WB_OK) err = handle(d, &fr, now_ms);
    if (err != WB_OK) {
        bad_frame(d, fr.seq, err, now_ms);
        return;
    }
    d->bad_run = 0;
}

void wb_device_tick(wb_device *d, uint32_t now_ms, wb_outputs *out)
{
    if (d->host_seen && !d->silence_tripped &&
        now_ms - d->last_rx_ms > WB_HEARTBEAT_TIMEOUT_MS) {
        d->silence_tripped = 1;
        wb_device_failsafe(d, WB_SAFE_SILENCE, now_ms);
    }
    if (wb_sched_tick(&d->sched, now_ms, out) == WB_EV_DONE) {
        reply(d, d->sched.seq, "DONE", NULL);
    }
}
