/* libFuzzer target: arbitrary bytes into the device's input path (line assembly, frame parser,
 * command handling, scheduler), with the clock advancing as the input says.
 *
 * Each input byte b is fed to wb_device_rx; a 0xFF byte instead advances the clock by the next
 * byte's value in ms and ticks. If the first byte is odd, every line of the rest gets its valid
 * "*CRC" appended before its '\n' (so the fuzzer reaches the command handling and the scheduler
 * instead of stopping at the checksum). After every step the outputs must stay within their bounds:
 * duties at most WB_DUTY_FULL, never both H-bridge pins, no pin driven longer than the hard
 * maximum on-time, and the transmit ring never over-full. ASan/UBSan catch the rest. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "wb_crc.h"
#include "wb_device.h"

static void check(const wb_device *d, const wb_outputs *o, uint32_t now, uint32_t since[2])
{
    uint8_t pins[2] = {o->tighten, o->loosen};
    for (unsigned m = 0; m < WB_MOTORS; m++) {
        if (o->duty[m] > WB_DUTY_FULL) abort();
    }
    if (o->tighten && o->loosen) abort();
    for (unsigned i = 0; i < 2u; i++) {
        if (!pins[i]) since[i] = now;
        if (now - since[i] > WB_SQUEEZE_MAX_ON_MS) abort();
    }
    if (wb_device_tx_pending(d) >= WB_TX_CAP) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static wb_device d;
    wb_outputs o;
    uint32_t now = 1000u;
    uint32_t since[2] = {now, now};
    uint8_t line[160];
    size_t line_len = 0;
    int add_crc = size > 0u && (data[0] & 1u);
    wb_device_init(&d, "fuzz", now);
    for (size_t i = add_crc ? 1u : 0u; i < size; i++) {
        if (add_crc && data[i] != 0xFFu) {
            if (data[i] != '\n' && line_len < sizeof line - 8u) {
                line[line_len++] = data[i];
                continue;
            }
            if (data[i] == '\n') {
                static const char hex[] = "0123456789ABCDEF";
                uint16_t crc = wb_crc16(line, line_len);
                line[line_len++] = '*';
                for (int shift = 12; shift >= 0; shift -= 4) line[line_len++] = (uint8_t)hex[(crc >> shift) & 0xFu];
                line[line_len++] = '\n';
            }
            for (size_t k = 0; k < line_len; k++) wb_device_rx(&d, line[k], now);
            line_len = 0;
            continue;
        }
        if (data[i] == 0xFFu && i + 1u < size) {
            uint32_t step = data[++i];
            for (uint32_t k = 0; k < step; k++) {
                now++;
                wb_device_tick(&d, now, &o);
                check(&d, &o, now, since);
            }
        } else {
            wb_device_rx(&d, data[i], now);
        }
        while (wb_device_tx_pending(&d) > 64u) (void)wb_device_tx_next(&d);
    }
    wb_device_tick(&d, now, &o);
    check(&d, &o, now, since);
    return 0;
}
