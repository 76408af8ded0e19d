// Runs the ESP32 adapter on the host against the stub: setup(), then loop() over simulated
// milliseconds while a HELLO and a PLAY arrive. Exits non-zero unless the adapter answered
// HELLO with target=esp32, acknowledged the PLAY, drove the LEDC channels and the H-bridge,
// and reported DONE with every output off at the end.
#include <Arduino.h>
#include <BluetoothSerial.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>

extern "C" {
#include "wb_crc.h"
}

void setup();
void loop();

namespace {
uint32_t g_ms = 0;
std::map<uint8_t, uint8_t> g_pins;
std::map<uint8_t, uint32_t> g_ledc;
uint32_t g_max_ledc = 0;
int g_tightened = 0;
BluetoothSerial *g_link = nullptr;

std::string frame(const std::string &body)
{
    char crc[8];
    std::snprintf(crc, sizeof crc, "*%04X\n",
                  wb_crc16(reinterpret_cast<const uint8_t *>(body.data()), body.size()));
    return body + crc;
}

int fail(const char *what)
{
    std::fprintf(stderr, "esp32 stub: %s\nfrom device:\n%s", what,
                 g_link != nullptr ? g_link->from_device.c_str() : "");
    return 1;
}
}  // namespace

uint32_t millis() { return g_ms; }
void pinMode(uint8_t, uint8_t) {}
void digitalWrite(uint8_t pin, uint8_t value)
{
    g_pins[pin] = value;
    if (pin == 14 && value == HIGH) g_tightened = 1;
}
void ledcSetup(uint8_t, uint32_t, uint8_t) {}
void ledcAttachPin(uint8_t, uint8_t) {}
void ledcWrite(uint8_t channel, uint32_t duty)
{
    g_ledc[channel] = duty;
    if (duty > g_max_ledc) g_max_ledc = duty;
}

bool BluetoothSerial::begin(const std::string &n)
{
    name = n;
    g_link = this;
    return true;
}
int BluetoothSerial::available() { return static_cast<int>(to_device.size()); }
int BluetoothSerial::read()
{
    if (to_device.empty()) return -1;
    int c = static_cast<unsigned char>(to_device[0]);
    to_device.erase(0, 1);
    return c;
}
size_t BluetoothSerial::write(const uint8_t *data, size_t len)
{
    from_device.append(reinterpret_cast<const char *>(data), len);
    return len;
}

int main()
{
    setup();
    if (g_link == nullptr || g_link->name != "haptic_device2") return fail("no BluetoothSerial");
    g_link->to_device += frame("1 1 HELLO");
    g_link->to_device += frame("1 2 PLAY up_down 9 200 500");
    for (g_ms = 1; g_ms < 1000; g_ms++) {
        if (g_ms % 200 == 0) g_link->to_device += frame("1 " + std::to_string(g_ms) + " PING");
        loop();
    }
    const std::string &out = g_link->from_device;
    if (out.find(" HELLO fw=") == std::string::npos) return fail("no HELLO reply");
    if (out.find("target=esp32") == std::string::npos) return fail("HELLO without target=esp32");
    if (out.find("1 2 ACK*") == std::string::npos) return fail("PLAY not acknowledged");
    if (out.find("1 2 DONE*") == std::string::npos) return fail("no DONE after the pattern");
    if (g_max_ledc != 8191u) return fail("power 9 did not give the full 13-bit LEDC duty");
    if (!g_tightened) return fail("the squeeze never tightened");
    for (const auto &kv : g_ledc) {
        if (kv.second != 0u) return fail("a vibrotactor left on after DONE");
    }
    if (g_pins[14] != LOW || g_pins[32] != LOW) return fail("the squeeze motor left powered");
    std::printf("esp32 adapter on the host stub: HELLO, ACK, DONE, outputs off at the end\n");
    return 0;
}
