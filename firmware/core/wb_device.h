/* The wristband's protocol engine: bytes in, frames out, the scheduler and the fail-safe.
 *
 * A target feeds every received byte to wb_device_rx(), calls wb_device_tick() at least once a
 * millisecond and applies the outputs, and drains wb_device_tx_next() into its serial port.
 * Nothing here blocks, allocates, or knows the hardware. Fail-safe (every vibrotactor and the
 * tightening off at once, the squeeze released): at init, when the host has been silent for
 * WB_HEARTBEAT_TIMEOUT_MS, after WB_BAD_FRAME_BURST bad frames in a row, on an oversized line.
 */
#ifndef WB_DEVICE_H
#define WB_DEVICE_H
#include <stdint.h>

#include "wb_config.h"
#include "wb_frame.h"
#include "wb_sched.h"

typedef enum {
    WB_SAFE_NONE = 0,
    WB_SAFE_SILENCE,
    WB_SAFE_BURST,
    WB_SAFE_OVERSIZE
} wb_safe_reason;

typedef struct {
    wb_linebuf line;
    wb_sched sched;
    const char *target;
    uint32_t boot_ms;
    uint32_t last_rx_ms;
    uint8_t host_seen;      /* a valid frame has arrived since boot */
    uint8_t silence_tripped;
    uint8_t bad_run;        /* bad frames since the last good one */
    wb_safe_reason last_safe;
    uint16_t safe_count;
    uint16_t tx_dropped;    /* frames not queued because the transmit buffer was full */
    uint8_t tx[WB_TX_CAP];
    uint16_t tx_head, tx_tail;
} wb_device;

/** Reset to the boot state (every motor off) and queue the BOOT frame. target: e.g. "avr". */
void wb_device_init(wb_device *d, const char *target, uint32_t now_ms);

/** One byte from the host. Frames are handled at once (ACK queued before the pattern runs). */
void wb_device_rx(wb_device *d, uint8_t byte, uint32_t now_ms);

/** Advance the scheduler and the heartbeat watch to now_ms; fill the outputs to apply. */
void wb_device_tick(wb_device *d, uint32_t now_ms, wb_outputs *out);

/** Next byte to transmit, or -1 when there is none. */
int wb_device_tx_next(wb_device *d);

/** Bytes waiting to be transmitted. */
uint16_t wb_device_tx_pending(const wb_device *d);

/** Turn everything off now (and release the squeeze) and report why with a SAFE frame. */
void wb_device_failsafe(wb_device *d, wb_safe_reason reason, uint32_t now_ms);

#endif
