/* Framing of wire protocol v1: bounded line assembly and frame parsing (see firmware/PROTOCOL.md).
 *
 * A frame is one ASCII line: "<version> <seq> <COMMAND>[ <arg>]*<CRC>\n", CRC being four
 * upper-case hex digits of CRC-16/CCITT-FALSE over every byte before the '*'.
 */
#ifndef WB_FRAME_H
#define WB_FRAME_H
#include <stdint.h>

#include "wb_config.h"

typedef enum {
    WB_OK = 0,
    WB_ERR_CRC = 1,      /* checksum missing or wrong */
    WB_ERR_SYNTAX = 2,   /* not "<version> <seq> <COMMAND> ..." */
    WB_ERR_VERSION = 3,  /* a protocol version this firmware does not speak */
    WB_ERR_UNKNOWN = 4,  /* no such command */
    WB_ERR_ARG = 5,      /* wrong number or value of arguments (unknown pattern, out of range) */
    WB_ERR_OVERSIZE = 6  /* a line longer than WB_LINE_MAX */
} wb_err;

/** Name of an error code as sent on the wire ("CRC", "SYNTAX", ...). */
const char *wb_err_name(wb_err err);

typedef enum { WB_LINE_NONE = 0, WB_LINE_READY, WB_LINE_OVERSIZE } wb_line_status;

/** A line being assembled byte by byte; never holds more than WB_LINE_MAX bytes. */
typedef struct {
    char buf[WB_LINE_MAX + 1u];
    uint8_t len;
    uint8_t discarding; /* after an oversized line: drop bytes up to the next '\n' */
} wb_linebuf;

void wb_line_init(wb_linebuf *lb);

/** Add one received byte. READY: lb->buf holds the line NUL-terminated (no '\r' or '\n'),
 * valid until the next call. OVERSIZE: reported once per oversized line, whose remaining
 * bytes up to the next '\n' are dropped. */
wb_line_status wb_line_push(wb_linebuf *lb, uint8_t byte);

/** A parsed frame; the strings point into the line, which the parser splits in place. */
typedef struct {
    uint16_t version;
    uint16_t seq;
    const char *cmd;
    uint8_t argc;
    const char *argv[WB_MAX_TOKENS - 3u];
} wb_frame;

/** Check and split a line. On WB_ERR_VERSION, out->seq is valid; on CRC/SYNTAX errors it is 0. */
wb_err wb_frame_parse(char *line, wb_frame *out);

/** Parse a decimal number of at most 5 digits into *value; 0 on success, -1 otherwise. */
int wb_parse_u32(const char *text, uint32_t max, uint32_t *value);

#endif
