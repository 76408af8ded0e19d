// A host stand-in for the few Arduino-ESP32 calls wristband_esp32.cpp uses, so CI can compile
// and run the adapter without the chip. It records what the sketch does; it is not a simulator.
#ifndef WB_STUB_ARDUINO_H
#define WB_STUB_ARDUINO_H
#include <stddef.h>
#include <stdint.h>

#define LOW 0
#define HIGH 1
#define OUTPUT 1

uint32_t millis();
void pinMode(uint8_t pin, uint8_t mode);
void digitalWrite(uint8_t pin, uint8_t value);
void ledcSetup(uint8_t channel, uint32_t freq_hz, uint8_t resolution_bits);
void ledcAttachPin(uint8_t pin, uint8_t channel);
void ledcWrite(uint8_t channel, uint32_t duty);

#endif
