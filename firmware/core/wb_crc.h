/* CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor). */
#ifndef WB_CRC_H
#define WB_CRC_H
#include <stddef.h>
#include <stdint.h>

uint16_t wb_crc16(const uint8_t *data, size_t len);

#endif
