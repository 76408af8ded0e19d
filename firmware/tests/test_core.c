/* Unit tests of the portable core (cmocka), in simulated milliseconds: the frame parser, the
 * scheduler's timelines against the pattern table, pre-emption, and every fail-safe trigger. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "wb_crc.h"
#include "wb_device.h"
#include "wb_frame.h"
#include "wb_sched.h"

/* ---- helpers ------------------------------------------------------------------------------ */

static void frame_of(const char *body, char *out, size_t cap)
{
    snprintf(out, cap, "%s*%04X\n", body, wb_crc16((const uint8_t *)body, strlen(body)));
}

static void send_raw(wb_device *d, const char *bytes, uint32_t now)
{
    for (const char *p = bytes; *p != '\0'; p++) wb_device_rx(d, (uint8_t)*p, now);
}

static void send_body(wb_device *d, const char *body, uint32_t now)
{
    char line[160];
    frame_of(body, line, sizeof line);
    send_raw(d, line, now);
}

/* Everything the device has transmitted since the last call, as one string. */
static const char *drain(wb_device *d)
{
    static char text[4096];
    size_t n = 0;
    int byte;
    while ((byte = wb_device_tx_next(d)) >= 0 && n + 1 < sizeof text) text[n++] = (char)byte;
    text[n] = '\0';
    return text;
}

static int all_off(const wb_outputs *o)
{
    for (unsigned m = 0; m < WB_MOTORS; m++) {
        if (o->duty[m] != 0u) return 0;
    }
    return !o->tighten && !o->loosen;
}

static const wb_pattern *pattern(const char *name)
{
    for (unsigned i = 0; i < WB_PATTERN_COUNT; i++) {
        if (strcmp(wb_patterns[i].name, name) == 0) return &wb_patterns[i];
    }
    fail_msg("no pattern %s", name);
    return NULL;
}

/* Every received line must carry a valid CRC; returns how many lines contain needle. */
static int count_frames(const char *text, const char *needle)
{
    int count = 0;
    char copy[4096];
    strncpy(copy, text, sizeof copy - 1);
    copy[sizeof copy - 1] = '\0';
    for (char *line = strtok(copy, "\n"); line != NULL; line = strtok(NULL, "\n")) {
        char crc[8];
        char *star = strrchr(line, '*');
        assert_non_null(star);
        snprintf(crc, sizeof crc, "*%04X",
                 wb_crc16((const uint8_t *)line, (size_t)(star - line)));
        assert_string_equal(star, crc);
        if (strstr(line, needle) != NULL) count++;
    }
    return count;
}

/* ---- CRC and framing ---------------------------------------------------------------------- */

static void test_crc_check_value(void **state)
{
    (void)state;
    /* The catalogue check value of CRC-16/CCITT-FALSE ("123456789" -> 0x29B1). */
    assert_int_equal(wb_crc16((const uint8_t *)"123456789", 9), 0x29B1);
    assert_int_equal(wb_crc16((const uint8_t *)"", 0), 0xFFFF);
}

static void test_line_assembly(void **state)
{
    wb_linebuf lb;
    (void)state;
    wb_line_init(&lb);
    const char *in = "ab\r\n";
    for (int i = 0; i < 3; i++) assert_int_equal(wb_line_push(&lb, (uint8_t)in[i]), WB_LINE_NONE);
    assert_int_equal(wb_line_push(&lb, '\n'), WB_LINE_READY);
    assert_string_equal(lb.buf, "ab");
}

static void test_line_oversize_reported_once_then_recovers(void **state)
{
    wb_linebuf lb;
    int oversize = 0;
    (void)state;
    wb_line_init(&lb);
    for (int i = 0; i < 300; i++) {
        wb_line_status st = wb_line_push(&lb, 'x');
        assert_true(st != WB_LINE_READY);
        if (st == WB_LINE_OVERSIZE) oversize++;
        assert_true(lb.len <= WB_LINE_MAX);
    }
    assert_int_equal(oversize, 1);
    assert_int_equal(wb_line_push(&lb, '\n'), WB_LINE_NONE); /* the oversized line's end */
    assert_int_equal(wb_line_push(&lb, 'o'), WB_LINE_NONE);
    assert_int_equal(wb_line_push(&lb, 'k'), WB_LINE_NONE);
    assert_int_equal(wb_line_push(&lb, '\n'), WB_LINE_READY);
    assert_string_equal(lb.buf, "ok");
}

static void test_line_of_exactly_max_is_accepted(void **state)
{
    wb_linebuf lb;
    (void)state;
    wb_line_init(&lb);
    for (unsigned i = 0; i < WB_LINE_MAX; i++) assert_int_equal(wb_line_push(&lb, 'y'), WB_LINE_NONE);
    assert_int_equal(wb_line_push(&lb, '\n'), WB_LINE_READY);
    assert_int_equal(strlen(lb.buf), WB_LINE_MAX);
}

static wb_err parse_body(const char *body, wb_frame *fr)
{
    static char line[200];
    frame_of(body, line, sizeof line);
    line[strlen(line) - 1] = '\0'; /* the parser sees lines without '\n' */
    return wb_frame_parse(line, fr);
}

static void test_parse_valid_frame(void **state)
{
    wb_frame fr;
    (void)state;
    assert_int_equal(parse_body("1 42 PLAY up_down 7 1000 2000", &fr), WB_OK);
    assert_int_equal(fr.version, 1);
    assert_int_equal(fr.seq, 42);
    assert_string_equal(fr.cmd, "PLAY");
    assert_int_equal(fr.argc, 4);
    assert_string_equal(fr.argv[0], "up_down");
    assert_string_equal(fr.argv[3], "2000");
}

static void test_parse_rejects(void **state)
{
    wb_frame fr;
    char line[64];
    (void)state;
    strcpy(line, "1 1 PING*0000");
    assert_int_equal(wb_frame_parse(line, &fr), WB_ERR_CRC);
    strcpy(line, "1 1 PING");
    assert_int_equal(wb_frame_parse(line, &fr), WB_ERR_CRC);
    frame_of("1 1 PING", line, sizeof line);
    line[strlen(line) - 1] = '\0';
    for (char *p = strchr(line, '*'); *p != '\0'; p++) *p = (char)(*p >= 'A' ? *p + 32 : *p);
    assert_int_equal(wb_frame_parse(line, &fr), WB_ERR_CRC); /* lower-case hex is not the format */
    assert_int_equal(parse_body("1  1 PING", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 1 PING ", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 1", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 65536 PING", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 1 ping", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 1 PLAY a b c d e f", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("1 1 PING\t", &fr), WB_ERR_SYNTAX);
    assert_int_equal(parse_body("2 9 HELLO", &fr), WB_ERR_VERSION);
    assert_int_equal(fr.seq, 9);
}

/* ---- the scheduler ------------------------------------------------------------------------ */

static void test_duty_is_linear_in_power(void **state)
{
    static const uint16_t expected[10] = {0, 111, 222, 333, 444, 556, 667, 778, 889, 1000};
    (void)state;
    for (uint8_t p = 0; p <= 9; p++) assert_int_equal(wb_duty_of_power(p), expected[p]);
}

/* Plays p millisecond by millisecond and checks every output against the table's timeline. */
static void check_timeline(const wb_pattern *p, uint16_t squeeze_ms, uint32_t pattern_ms)
{
    wb_sched s;
    wb_outputs o;
    uint32_t tight = p->squeeze ? squeeze_ms : 0u;
    uint32_t len = pattern_ms == 0u ? p->nominal_ms : pattern_ms;
    uint32_t end = tight + len + tight;
    uint32_t done_at = UINT32_MAX;
    uint16_t duty = wb_duty_of_power(7);
    const uint32_t t0 = 4000000000u; /* close to the 32-bit wrap: differences must still hold */
    wb_sched_init(&s);
    wb_sched_start(&s, p, 7, squeeze_ms, pattern_ms, 5, t0);
    assert_int_equal(wb_sched_tick(&s, t0, &o), WB_EV_NONE); /* it starts on the next tick */
    assert_true(all_off(&o));
    for (uint32_t t = 0; t <= end + 5u; t++) {
        wb_event ev = wb_sched_tick(&s, t0 + 1u + t, &o);
        if (ev == WB_EV_DONE) {
            assert_int_equal(done_at, UINT32_MAX);
            done_at = t;
            assert_int_equal(s.seq, 5);
        }
        assert_int_equal(o.tighten, t < tight);
        assert_int_equal(o.loosen, t >= tight + len && t < end);
        uint8_t mask = 0;
        if (t >= tight && t < tight + len && p->count > 0u) {
            uint32_t e = t - tight;
            uint8_t k = 0;
            while (k + 1u < p->count && e >= wb_step_start(p, (uint8_t)(k + 1u), len)) k++;
            mask = wb_steps[p->first + k].mask;
        }
        for (unsigned m = 0; m < WB_MOTORS; m++) {
            assert_int_equal(o.duty[m], (mask >> m) & 1u ? duty : 0u);
        }
    }
    assert_int_equal(done_at, end);
    assert_false(s.active);
}

static void test_every_pattern_timeline(void **state)
{
    (void)state;
    for (unsigned i = 0; i < WB_PATTERN_COUNT; i++) {
        check_timeline(&wb_patterns[i], 1000, 0);    /* nominal length */
        check_timeline(&wb_patterns[i], 1000, 2000); /* the protocol's haptic: 1 s + 2 s */
        check_timeline(&wb_patterns[i], 0, 777);     /* no squeeze, odd scale */
    }
}

static void test_original_up_down_timeline(void **state)
{
    const wb_pattern *p = pattern("up_down");
    (void)state;
    /* DEVICES.md: all six on 1 s, off 0.5 s, pairs {0,5}/{2,3} alternating 250 ms x 8. */
    assert_int_equal(p->nominal_ms, 3500);
    assert_int_equal(wb_steps[p->first].mask, 0x3F);
    assert_int_equal(wb_step_start(p, 2, 3500), 1500);
    assert_int_equal(wb_steps[p->first + 2].mask, 0x21);
    assert_int_equal(wb_steps[p->first + 3].mask, 0x0C);
    assert_int_equal(wb_step_start(p, 2, 7000), 3000); /* pattern_ms doubles every start */
    assert_int_equal(pattern("circular")->nominal_ms, 1500 + 12 * 110);
}

static void test_late_ticks_do_not_drift(void **state)
{
    wb_sched s;
    wb_outputs o;
    const wb_pattern *p = pattern("left_right");
    (void)state;
    wb_sched_init(&s);
    wb_sched_start(&s, p, 9, 1000, 0, 1, 0);
    /* A tick 37 ms late lands in the right step; the end is still at 1 + 1000 + 3500 + 1000. */
    wb_sched_tick(&s, 1 + 1000 + 1537, &o);
    assert_int_equal(o.duty[4], 1000);
    assert_int_equal(o.duty[0], 0);
    assert_int_equal(wb_sched_tick(&s, 5500, &o), WB_EV_NONE);
    assert_int_equal(wb_sched_tick(&s, 5501, &o), WB_EV_DONE);
}

static void test_squeeze_hard_max_on_time(void **state)
{
    wb_sched s;
    wb_outputs o;
    uint32_t tightened = 0;
    (void)state;
    wb_sched_init(&s);
    /* The device refuses squeeze_ms > max; the scheduler clamps it anyway. */
    wb_sched_start(&s, pattern("squeeze"), 5, 60000, 100, 1, 0);
    for (uint32_t t = 0; t < 70000; t++) {
        wb_sched_tick(&s, t, &o);
        assert_false(o.tighten && o.loosen);
        tightened += o.tighten;
    }
    assert_int_equal(tightened, WB_SQUEEZE_MAX_ON_MS);
    assert_true(all_off(&o));
}

static void test_guard_cuts_a_pin_driven_too_long(void **state)
{
    wb_sched s;
    wb_outputs o;
    (void)state;
    wb_sched_init(&s);
    /* Force a phase longer than the max on-time (as corrupted state would): the guard cuts it. */
    wb_sched_start(&s, pattern("squeeze"), 5, 1000, 100, 1, 0);
    s.phase_len_ms = 5000;
    for (uint32_t t = 0; t < 3000; t++) {
        wb_sched_tick(&s, t, &o);
        if (t >= 1u + WB_SQUEEZE_MAX_ON_MS) assert_false(o.tighten);
    }
    assert_true(s.guard_tripped);
}

static void test_preemption_releases_squeeze_first(void **state)
{
    wb_sched s;
    wb_outputs o;
    uint32_t loosened = 0, first_tighten_after = 0;
    (void)state;
    wb_sched_init(&s);
    wb_sched_start(&s, pattern("up_down"), 9, 1000, 0, 1, 0);
    for (uint32_t t = 0; t < 601; t++) wb_sched_tick(&s, t, &o);
    assert_true(o.tighten);
    assert_true(wb_sched_stop(&s, 601));  /* tightened from t = 1 to 601: 600 ms, +1 begun */
    wb_sched_start(&s, pattern("left_right"), 9, 1000, 0, 2, 601);
    for (uint32_t t = 601; t < 602 + 600 + 1000 + 3500 + 1000 + 10; t++) {
        wb_event ev = wb_sched_tick(&s, t, &o);
        if (t == 602) assert_true(o.loosen && !o.tighten);
        assert_false(o.tighten && o.loosen);
        if (o.loosen && first_tighten_after == 0) loosened++;
        if (o.tighten && first_tighten_after == 0) first_tighten_after = t;
        for (unsigned m = 0; m < WB_MOTORS; m++) {
            if (t < 600 + 600 + 1000) assert_int_equal(o.duty[m], 0);
        }
        if (ev == WB_EV_DONE) assert_int_equal(s.seq, 2);
    }
    assert_int_equal(loosened, 601);          /* what had been reeled in, never less */
    assert_int_equal(first_tighten_after, 1203);
    assert_true(all_off(&o));
}

/* ---- the device: protocol and fail-safes ------------------------------------------------- */

static void test_boot_is_safe_and_announced(void **state)
{
    wb_device d;
    wb_outputs o;
    (void)state;
    wb_device_init(&d, "test", 0);
    assert_int_equal(count_frames(drain(&d), "1 0 BOOT fw=" WB_FW_VERSION " proto=1"), 1);
    wb_device_tick(&d, 0, &o);
    assert_true(all_off(&o));
    /* No host has spoken yet: silence does not trip (there is nothing to stop). */
    wb_device_tick(&d, 60000, &o);
    assert_int_equal(count_frames(drain(&d), "SAFE"), 0);
}

static void test_hello_and_ping(void **state)
{
    wb_device d;
    (void)state;
    wb_device_init(&d, "test", 100);
    drain(&d);
    send_body(&d, "1 7 HELLO", 150);
    const char *out = drain(&d);
    assert_int_equal(count_frames(out, "1 7 HELLO fw=" WB_FW_VERSION " proto=1 motors=6 "
                                       "caps=pwm,squeeze,stop hb=1000 table=" WB_TABLE_CRC_HEX
                                       " target=test*"), 1);
    send_body(&d, "1 8 PING", 1100);
    assert_int_equal(count_frames(drain(&d), "1 8 PONG 1000*"), 1);
}

static void test_play_ack_before_pattern_then_done(void **state)
{
    wb_device d;
    wb_outputs o;
    int done = 0;
    (void)state;
    wb_device_init(&d, "test", 0);
    drain(&d);
    send_body(&d, "1 3 PLAY all_on 9 0 100", 10);
    assert_int_equal(count_frames(drain(&d), "1 3 ACK*"), 1); /* before any tick */
    for (uint32_t t = 10; t < 200; t++) {
        wb_device_tick(&d, t, &o);
        assert_int_equal(o.duty[0], t >= 11 && t < 111 ? 1000 : 0);
        done += count_frames(drain(&d), "1 3 DONE*");
        if (t < 111) assert_int_equal(done, 0);
    }
    assert_int_equal(done, 1);
    assert_true(all_off(&o));
}

static void test_device_preemption_order(void **state)
{
    wb_device d;
    wb_outputs o;
    (void)state;
    wb_device_init(&d, "test", 0);
    drain(&d);
    send_body(&d, "1 1 PLAY up_down 9 1000 0", 0);
    for (uint32_t t = 0; t < 300; t++) wb_device_tick(&d, t, &o);
    drain(&d);
    send_body(&d, "1 2 PLAY circular 5 1000 0", 300);
    const char *out = drain(&d);
    const char *pre = strstr(out, "1 1 PRE 2*");
    const char *ack = strstr(out, "1 2 ACK*");
    assert_non_null(pre);
    assert_non_null(ack);
    assert_true(pre < ack);
    wb_device_tick(&d, 301, &o);
    assert_true(o.loosen && !o.tighten); /* the 299 (+1) ms squeeze is released first */
    for (uint32_t t = 302; t < 301 + 300 + 1000 + 2820 + 1000 + 5; t++) {
        if (t % 200u == 0u) send_body(&d, "1 3 PING", t); /* the host stays alive */
        wb_device_tick(&d, t, &o);
        int done = count_frames(drain(&d), "1 2 DONE");
        assert_int_equal(done, t == 301 + 300 + 1000 + 2820 + 1000 ? 1 : 0);
    }
    assert_true(all_off(&o));
}

static void test_stop_preempts_and_releases(void **state)
{
    wb_device d;
    wb_outputs o;
    (void)state;
    wb_device_init(&d, "test", 0);
    send_body(&d, "1 1 PLAY squeeze 9 800 500", 0);
    for (uint32_t t = 0; t < 400; t++) wb_device_tick(&d, t, &o);
    drain(&d);
    send_body(&d, "1 2 STOP", 400);
    const char *out = drain(&d);
    assert_int_equal(count_frames(out, "1 1 PRE 2*"), 1);
    assert_int_equal(count_frames(out, "1 2 ACK*"), 1);
    for (uint32_t t = 400; t < 800; t++) {
        wb_device_tick(&d, t, &o);
        assert_true(o.loosen); /* tightened from 1 to 400: 399 ms, +1 begun */
    }
    wb_device_tick(&d, 800, &o);
    assert_true(all_off(&o));
}

static void test_refused_commands(void **state)
{
    wb_device d;
    (void)state;
    wb_device_init(&d, "test", 0);
    drain(&d);
    send_body(&d, "1 4 PLAY nope 5 0 0", 0);
    assert_int_equal(count_frames(drain(&d), "1 4 ERR ARG*"), 1);
    send_body(&d, "1 5 PLAY up_down 10 0 0", 0);
    assert_int_equal(count_frames(drain(&d), "1 5 ERR ARG*"), 1);
    send_body(&d, "1 6 PLAY up_down 5 1501 0", 0);
    /* The third bad frame in a row is a burst: the fail-safe trips. */
    const char *out = drain(&d);
    assert_int_equal(count_frames(out, "1 6 ERR ARG*"), 1);
    assert_int_equal(count_frames(out, "1 0 SAFE burst*"), 1);
    send_body(&d, "1 7 FLY", 0);
    assert_int_equal(count_frames(drain(&d), "1 7 ERR UNKNOWN*"), 1);
    send_body(&d, "2 8 HELLO", 0);
    assert_int_equal(count_frames(drain(&d), "1 8 ERR VERSION*"), 1);
}

static void start_playing(wb_device *d, wb_outputs *o)
{
    wb_device_init(d, "test", 0);
    send_body(d, "1 1 PLAY up_down 9 1000 0", 0);
    for (uint32_t t = 0; t < 1200; t += 100) {
        send_body(d, "1 2 PING", t);
        wb_device_tick(d, t, o);
    }
    assert_int_equal(o->duty[0], 1000); /* all six on, the squeeze done */
    drain(d);
}

static void test_failsafe_on_bad_frame_burst(void **state)
{
    wb_device d;
    wb_outputs o;
    (void)state;
    start_playing(&d, &o);
    send_raw(&d, "1 3 PING*0000\n", 1200);
    send_raw(&d, "garbage\n", 1200);
    wb_device_tick(&d, 1200, &o);
    assert_false(all_off(&o)); /* two bad frames are not yet a burst */
    send_raw(&d, "1 4 PING*FFFF\n", 1201);
    const char *out = drain(&d);
    assert_int_equal(count_frames(out, "1 0 ERR CRC*"), 3);
    assert_int_equal(count_frames(out, "1 1 SAFE burst*"), 1);
    wb_device_tick(&d, 1201, &o);
    for (unsigned m = 0; m < WB_MOTORS; m++) assert_int_equal(o.duty[m], 0);
    assert_false(o.tighten);
    assert_true(o.loosen); /* the cord is released ... */
    for (uint32_t t = 1202; t < 1201 + 1000 + 1; t++) wb_device_tick(&d, t, &o);
    assert_true(all_off(&o)); /* ... for as long as it was tightened, then everything is off */
    assert_int_equal(count_frames(drain(&d), "DONE"), 0);
}

static void test_good_frame_resets_the_burst_count(void **state)
{
    wb_device d;
    (void)state;
    wb_device_init(&d, "test", 0);
    for (int i = 0; i < 10; i++) {
        send_raw(&d, "bad\n", 0);
        send_raw(&d, "bad\n", 0);
        send_body(&d, "1 1 PING", 0);
    }
    assert_int_equal(count_frames(drain(&d), "SAFE"), 0);
}

static void test_failsafe_on_oversized_line(void **state)
{
    wb_device d;
    wb_outputs o;
    char big[200];
    (void)state;
    start_playing(&d, &o);
    memset(big, 'A', sizeof big - 2);
    big[sizeof big - 2] = '\n';
    big[sizeof big - 1] = '\0';
    send_raw(&d, big, 1200);
    const char *out = drain(&d);
    assert_int_equal(count_frames(out, "1 0 ERR OVERSIZE*"), 1);
    assert_int_equal(count_frames(out, "1 1 SAFE oversize*"), 1);
    wb_device_tick(&d, 1200, &o);
    for (unsigned m = 0; m < WB_MOTORS; m++) assert_int_equal(o.duty[m], 0);
    /* The device reads on: the next frame is served. */
    send_body(&d, "1 9 PING", 1201);
    assert_int_equal(count_frames(drain(&d), "1 9 PONG"), 1);
}

static void test_failsafe_on_host_silence(void **state)
{
    wb_device d;
    wb_outputs o;
    (void)state;
    start_playing(&d, &o);   /* last frame at t = 1100 */
    for (uint32_t t = 1200; t <= 1100 + WB_HEARTBEAT_TIMEOUT_MS; t++) {
        wb_device_tick(&d, t, &o);
        assert_int_equal(count_frames(drain(&d), "SAFE"), 0);
    }
    wb_device_tick(&d, 1100 + WB_HEARTBEAT_TIMEOUT_MS + 1, &o);
    assert_int_equal(count_frames(drain(&d), "1 1 SAFE silence*"), 1);
    for (unsigned m = 0; m < WB_MOTORS; m++) assert_int_equal(o.duty[m], 0);
    assert_false(o.tighten);
    for (uint32_t t = 2102; t < 5000; t++) wb_device_tick(&d, t, &o);
    assert_true(all_off(&o));
    assert_int_equal(count_frames(drain(&d), "SAFE"), 0); /* once per silence */
    /* The host is back: commands work again, and silence is watched again. */
    send_body(&d, "1 10 PLAY all_on 3 0 100", 5000);
    assert_int_equal(count_frames(drain(&d), "1 10 ACK"), 1);
    wb_device_tick(&d, 5001, &o);
    assert_int_equal(o.duty[0], 333);
    for (uint32_t t = 5002; t < 7000; t++) wb_device_tick(&d, t, &o);
    assert_int_equal(count_frames(drain(&d), "1 0 SAFE silence"), 1);
}

static void test_tx_buffer_full_drops_whole_frames(void **state)
{
    wb_device d;
    (void)state;
    wb_device_init(&d, "test", 0);
    for (int i = 0; i < 40; i++) send_body(&d, "1 1 PING", 0);
    assert_true(d.tx_dropped > 0);
    assert_true(wb_device_tx_pending(&d) <= WB_TX_CAP);
    const char *out = drain(&d);
    assert_true(count_frames(out, "PONG") > 5); /* every queued line is whole and valid */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc_check_value),
        cmocka_unit_test(test_line_assembly),
        cmocka_unit_test(test_line_oversize_reported_once_then_recovers),
        cmocka_unit_test(test_line_of_exactly_max_is_accepted),
        cmocka_unit_test(test_parse_valid_frame),
        cmocka_unit_test(test_parse_rejects),
        cmocka_unit_test(test_duty_is_linear_in_power),
        cmocka_unit_test(test_every_pattern_timeline),
        cmocka_unit_test(test_original_up_down_timeline),
        cmocka_unit_test(test_late_ticks_do_not_drift),
        cmocka_unit_test(test_squeeze_hard_max_on_time),
        cmocka_unit_test(test_guard_cuts_a_pin_driven_too_long),
        cmocka_unit_test(test_preemption_releases_squeeze_first),
        cmocka_unit_test(test_boot_is_safe_and_announced),
        cmocka_unit_test(test_hello_and_ping),
        cmocka_unit_test(test_play_ack_before_pattern_then_done),
        cmocka_unit_test(test_device_preemption_order),
        cmocka_unit_test(test_stop_preempts_and_releases),
        cmocka_unit_test(test_refused_commands),
        cmocka_unit_test(test_failsafe_on_bad_frame_burst),
        cmocka_unit_test(test_good_frame_resets_the_burst_count),
        cmocka_unit_test(test_failsafe_on_oversized_line),
        cmocka_unit_test(test_failsafe_on_host_silence),
        cmocka_unit_test(test_tx_buffer_full_drops_whole_frames),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
