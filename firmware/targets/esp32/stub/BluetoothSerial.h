// Host stand-in for the ESP32 core's BluetoothSerial (classic SPP): a byte queue each way.
#ifndef WB_STUB_BLUETOOTH_SERIAL_H
#define WB_STUB_BLUETOOTH_SERIAL_H
#include <stddef.h>
#include <stdint.h>
#include <string>

class BluetoothSerial {
public:
    bool begin(const std::string &name);
    int available();
    int read();
    size_t write(const uint8_t *data, size_t len);
    // Stub only: what the host "sent" and what the sketch wrote back.
    std::string to_device;
    std::string from_device;
    std::string name;
};

#endif
