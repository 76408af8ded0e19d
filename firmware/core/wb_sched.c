#include "wb_sched.h"

#include <stddef.h>

void wb_sched_init(wb_sched *s)
{
    s->phase = WB_PH_IDLE;
    s->phase_start_ms = 0;
    s->phase_len_ms = 0;
    s->pattern = NULL;
    s->duty = 0;
    s->squeeze_ms = 0;
    s->pattern_ms = 0;
    s->step = 0;
    s->tightened_ms = 0;
    s->seq = 0;
    s->active = 0;
    s->driving[0] = s->driving[1] = 0;
    s->drive_since_ms[0] = s->drive_since_ms[1] = 0;
    s->guard_tripped = 0;
}

uint16_t wb_duty_of_power(uint8_t power)
{
    if (power >= WB_POWER_MAX) return WB_DUTY_FULL;
    return (uint16_t)(((uint32_t)power * WB_DUTY_FULL + WB_POWER_MAX / 2u) / WB_POWER_MAX);
}

uint32_t wb_step_start(const wb_pattern *p, uint8_t k, uint32_t pattern_ms)
{
    if (k >= p->count) return pattern_ms;
    if (p->nominal_ms == 0u) return 0;
    /* start <= 65535 and pattern_ms <= WB_PATTERN_MAX_MS: the product fits in 32 bits. */
    return (uint32_t)wb_steps[p->first + k].start_ms * pattern_ms / p->nominal_ms;
}

static void enter(wb_sched *s, wb_phase phase, uint32_t start, uint32_t len)
{
    s->phase = phase;
    s->phase_start_ms = start;
    s->phase_len_ms = len;
}

/* The phase after a release of the cord (before a pattern) or after tightening. */
static void enter_pattern(wb_sched *s, uint32_t start)
{
    if (s->pattern == NULL) {
        enter(s, WB_PH_IDLE, start, 0);
    } else if (s->pattern->squeeze && s->squeeze_ms > 0u && s->phase != WB_PH_TIGHTEN) {
        uint16_t len = s->squeeze_ms > WB_SQUEEZE_MAX_ON_MS ? WB_SQUEEZE_MAX_ON_MS : s->squeeze_ms;
        enter(s, WB_PH_TIGHTEN, start, len);
    } else {
        s->step = 0;
        enter(s, WB_PH_STEPS, start, s->pattern_ms);
    }
}

void wb_sched_start(wb_sched *s, const wb_pattern *p, uint8_t power, uint16_t squeeze_ms,
                    uint32_t pattern_ms, uint16_t seq, uint32_t now_ms)
{
    s->pattern = p;
    s->duty = wb_duty_of_power(power);
    s->squeeze_ms = squeeze_ms;
    s->pattern_ms = pattern_ms == 0u ? p->nominal_ms : pattern_ms;
    s->seq = seq;
    s->active = 1;
    /* The timeline starts on the next millisecond tick, not part-way through this one: every
     * edge of the pattern then falls on the 1 ms grid, whatever time the command took. */
    if (s->tightened_ms > 0u) {
        enter(s, WB_PH_PRE_RELEASE, now_ms + 1u, s->tightened_ms);
    } else {
        s->phase = WB_PH_IDLE;
        enter_pattern(s, now_ms + 1u);
    }
}

uint8_t wb_sched_stop(wb_sched *s, uint32_t now_ms)
{
    uint8_t was_active = s->active;
    uint32_t elapsed = now_ms - s->phase_start_ms;
    uint32_t left;
    if ((int32_t)elapsed < 0) elapsed = 0; /* stopped before its first tick */
    switch (s->phase) {
    case WB_PH_TIGHTEN:
        /* The current millisecond has begun and the motor is still pulling: count it, so the
         * release is never shorter than the tightening (at most 1 ms longer). */
        elapsed += 1u;
        s->tightened_ms = (uint16_t)(s->tightened_ms +
                                     (elapsed < s->phase_len_ms ? elapsed : s->phase_len_ms));
        break;
    case WB_PH_PRE_RELEASE:
    case WB_PH_RELEASE:
        left = elapsed < s->phase_len_ms ? s->phase_len_ms - elapsed : 0u;
        s->tightened_ms = (uint16_t)left;
        break;
    default:
        break;
    }
    if (s->tightened_ms > WB_SQUEEZE_MAX_ON_MS) s->tightened_ms = WB_SQUEEZE_MAX_ON_MS;
    s->active = 0;
    s->pattern = NULL;
    if (s->tightened_ms > 0u) {
        enter(s, WB_PH_PRE_RELEASE, now_ms, s->tightened_ms);
    } else {
        enter(s, WB_PH_IDLE, now_ms, 0);
    }
    return was_active;
}

static void all_off(wb_outputs *out)
{
    for (uint8_t m = 0; m < WB_MOTORS; m++) out->duty[m] = 0;
    out->tighten = 0;
    out->loosen = 0;
}

/* The hard maximum on-time, enforced on the outputs whatever the phases say. */
static void guard(wb_sched *s, uint32_t now_ms, wb_outputs *out)
{
    uint8_t *pins[2] = {&out->tighten, &out->loosen};
    if (out->tighten && out->loosen) {
        out->tighten = out->loosen = 0; /* never short the H-bridge */
    }
    for (uint8_t i = 0; i < 2u; i++) {
        if (!*pins[i]) {
            s->driving[i] = 0;
        } else if (!s->driving[i]) {
            s->driving[i] = 1;
            s->drive_since_ms[i] = now_ms;
        } else if (now_ms - s->drive_since_ms[i] >= WB_SQUEEZE_MAX_ON_MS) {
            *pins[i] = 0;
            s->guard_tripped = 1;
        }
    }
}

wb_event wb_sched_tick(wb_sched *s, uint32_t now_ms, wb_outputs *out)
{
    wb_event event = WB_EV_NONE;
    all_off(out);
    for (;;) {
        uint32_t elapsed = now_ms - s->phase_start_ms;
        uint32_t end = s->phase_start_ms + s->phase_len_ms;
        if (s->phase == WB_PH_IDLE || (int32_t)elapsed < 0) break; /* idle, or not yet started */
        if (s->phase == WB_PH_STEPS) {
            const wb_pattern *p = s->pattern;
            if (elapsed >= s->phase_len_ms) {
                if (s->tightened_ms > 0u) {
                    enter(s, WB_PH_RELEASE, end, s->tightened_ms);
                } else {
                    enter(s, WB_PH_IDLE, end, 0);
                    s->active = 0;
                    s->pattern = NULL;
                    event = WB_EV_DONE;
                }
                continue;
            }
            while (s->step + 1u < p->count && elapsed >= wb_step_start(p, (uint8_t)(s->step + 1u),
                                                                         s->pattern_ms)) {
                s->step++;
            }
            if (p->count > 0u) {
                uint8_t mask = wb_steps[p->first + s->step].mask;
                for (uint8_t m = 0; m < WB_MOTORS; m++) {
                    out->duty[m] = (mask & (1u << m)) ? s->duty : 0u;
                }
            }
            break;
        }
        if (elapsed >= s->phase_len_ms) {
            if (s->phase == WB_PH_TIGHTEN) {
                s->tightened_ms = (uint16_t)(s->tightened_ms + s->phase_len_ms);
                enter_pattern(s, end);
            } else if (s->phase == WB_PH_PRE_RELEASE) {
                s->tightened_ms = 0;
                s->phase = WB_PH_IDLE;
                enter_pattern(s, end);
            } else { /* WB_PH_RELEASE: the pattern is over */
                s->tightened_ms = 0;
                enter(s, WB_PH_IDLE, end, 0);
                s->active = 0;
                s->pattern = NULL;
                event = WB_EV_DONE;
            }
            continue;
        }
        if (s->phase == WB_PH_TIGHTEN) {
            out->tighten = 1;
        } else {
            out->loosen = 1;
        }
        break;
    }
    guard(s, now_ms, out);
    return event;
}
