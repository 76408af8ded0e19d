/* The non-blocking pattern scheduler: tick(now_ms) -> motor outputs. No delay() anywhere.
 *
 * A pattern plays as phases: [release of an earlier squeeze] -> tighten (squeeze_ms, at most
 * WB_SQUEEZE_MAX_ON_MS) -> the table's steps rescaled to pattern_ms -> release (as long as it
 * tightened) -> done. Phase starts are chained exactly (each starts where the last ended), so
 * a late tick never makes the timeline drift. The squeeze motor is driven only while tightening
 * or releasing, never both pins at once, and never longer than WB_SQUEEZE_MAX_ON_MS per pin.
 */
#ifndef WB_SCHED_H
#define WB_SCHED_H
#include <stdint.h>

#include "wb_config.h"
#include "wb_table.h"

/** What the motors should do now. duty: per mille, 0 = off. tighten/loosen: H-bridge inputs. */
typedef struct {
    uint16_t duty[WB_MOTORS];
    uint8_t tighten;
    uint8_t loosen;
} wb_outputs;

typedef enum {
    WB_PH_IDLE = 0,
    WB_PH_PRE_RELEASE, /* releasing a squeeze left by a pre-empted pattern or a fail-safe */
    WB_PH_TIGHTEN,
    WB_PH_STEPS,
    WB_PH_RELEASE
} wb_phase;

typedef struct {
    wb_phase phase;
    uint32_t phase_start_ms;
    uint32_t phase_len_ms;
    const wb_pattern *pattern; /* NULL: no pattern (idle, or releasing after a fail-safe) */
    uint16_t duty;             /* per mille for the vibrotactors on in a step */
    uint16_t squeeze_ms;
    uint32_t pattern_ms;
    uint8_t step;              /* index within the pattern's steps */
    uint16_t tightened_ms;     /* how long the cord has been reeled in, still to release */
    uint16_t seq;              /* the command being played */
    uint8_t active;            /* a command is playing: it ends in DONE or is pre-empted */
    uint32_t drive_since_ms[2];
    uint8_t driving[2];        /* per H-bridge pin (0 tighten, 1 loosen): on since drive_since */
    uint8_t guard_tripped;     /* the hard maximum on-time cut the squeeze motor */
} wb_sched;

typedef enum { WB_EV_NONE = 0, WB_EV_DONE } wb_event;

void wb_sched_init(wb_sched *s);

/** Duty (per mille) of power 0..WB_POWER_MAX: power / WB_POWER_MAX, linear, rounded. */
uint16_t wb_duty_of_power(uint8_t power);

/** Start pattern p on the next millisecond tick, now_ms + 1 (the caller has pre-empted
 * whatever was active; see wb_sched_stop). */
void wb_sched_start(wb_sched *s, const wb_pattern *p, uint8_t power, uint16_t squeeze_ms,
                    uint32_t pattern_ms, uint16_t seq, uint32_t now_ms);

/** Stop the active pattern now: every vibrotactor off at once, the squeeze released (a bounded
 * loosening for as long as it was tightened), no DONE. Returns 1 if a command was active. */
uint8_t wb_sched_stop(wb_sched *s, uint32_t now_ms);

/** Advance to now_ms and fill out. Returns WB_EV_DONE (seq in s->seq) when a pattern ended. */
wb_event wb_sched_tick(wb_sched *s, uint32_t now_ms, wb_outputs *out);

/** Start of step k of p when the timeline is rescaled to pattern_ms, ms from the steps' start. */
uint32_t wb_step_start(const wb_pattern *p, uint8_t k, uint32_t pattern_ms);

#endif
