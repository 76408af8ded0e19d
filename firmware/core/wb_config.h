/* Build-time constants of the wristband firmware that are not pattern data. */
#ifndef WB_CONFIG_H
#define WB_CONFIG_H

#define WB_FW_VERSION "1.0.0"
#define WB_PROTO_VERSION 1u
/* Longest line the device accepts from the host, bytes, without the '\n'. */
#define WB_LINE_MAX 64u
/* Tokens in one frame body: version, seq, command and up to 5 arguments. */
#define WB_MAX_TOKENS 8u
/* Bytes of outgoing frames the core buffers before a target drains them. */
#define WB_TX_CAP 256u
/* Duty cycles are per mille: 0 = off, WB_DUTY_FULL = always on. */
#define WB_DUTY_FULL 1000u

#endif
