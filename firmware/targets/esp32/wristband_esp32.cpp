// The ESP32 target: the portable core behind BluetoothSerial (classic SPP) and LEDC PWM, as the
// original band's sketch (device name haptic_device2; 5 kHz, 13-bit PWM). Thin on purpose:
// every decision is in firmware/core; this file only moves bytes and applies outputs.
//
// Pins (the original's): vibrotactors 0..5 on GPIO 15, 25, 27, 33, 26, 12; the squeeze
// motor's H-bridge on GPIO 14 (tighten) and 32 (loosen).
//
// It cannot be compiled for the chip on this project's machines (no Xtensa ESP32 toolchain in
// Debian); CI compiles it against stub/ (a host stand-in for the Arduino-ESP32 calls it uses)
// and runs a HELLO and a PLAY through it. See firmware/README.md for what has run on hardware.
#include <Arduino.h>
#include <BluetoothSerial.h>

extern "C" {
#include "wb_device.h"
}

namespace {

const uint8_t kMotorPins[WB_MOTORS] = {15, 25, 27, 33, 26, 12};
const uint8_t kTightenPin = 14;
const uint8_t kLoosenPin = 32;
const uint32_t kPwmHz = 5000;
const uint8_t kPwmBits = 13;
const uint32_t kPwmMax = (1u << kPwmBits) - 1u;

BluetoothSerial link;
wb_device device;
wb_outputs applied;
uint32_t last_tick_ms;

void apply(const wb_outputs &out)
{
    for (uint8_t m = 0; m < WB_MOTORS; m++) {
        if (out.duty[m] != applied.duty[m]) {
            ledcWrite(m, (out.duty[m] * kPwmMax + WB_DUTY_FULL / 2u) / WB_DUTY_FULL);
            applied.duty[m] = out.duty[m];
        }
    }
    // Release before driving, so the H-bridge never has both inputs high.
    if (!out.tighten) digitalWrite(kTightenPin, LOW);
    if (!out.loosen) digitalWrite(kLoosenPin, LOW);
    if (out.tighten) digitalWrite(kTightenPin, HIGH);
    if (out.loosen) digitalWrite(kLoosenPin, HIGH);
    applied.tighten = out.tighten;
    applied.loosen = out.loosen;
}

}  // namespace

void setup()
{
    pinMode(kTightenPin, OUTPUT);
    pinMode(kLoosenPin, OUTPUT);
    digitalWrite(kTightenPin, LOW);
    digitalWrite(kLoosenPin, LOW);
    for (uint8_t m = 0; m < WB_MOTORS; m++) {
        ledcSetup(m, kPwmHz, kPwmBits);
        ledcAttachPin(kMotorPins[m], m);
        ledcWrite(m, 0);
        applied.duty[m] = 0;
    }
    applied.tighten = applied.loosen = 0;
    link.begin("haptic_device2");
    wb_device_init(&device, "esp32", millis());
    last_tick_ms = millis() - 1u;
}

void loop()
{
    uint8_t got = 0;
    while (link.available() > 0) {
        int byte = link.read();
        if (byte < 0) break;
        wb_device_rx(&device, static_cast<uint8_t>(byte), millis());
        got = 1;
    }
    uint32_t now = millis();
    if (got || now != last_tick_ms) {
        wb_outputs out;
        wb_device_tick(&device, now, &out);
        apply(out);
        last_tick_ms = now;
    }
    uint8_t chunk[64];
    size_t len = 0;
    int byte;
    while (len < sizeof chunk && (byte = wb_device_tx_next(&device)) >= 0) {
        chunk[len++] = static_cast<uint8_t>(byte);
    }
    if (len > 0) link.write(chunk, len);
}
