#include "wb_frame.h"

#include <stddef.h>

#include "wb_crc.h"

const char *wb_err_name(wb_err err)
{
    switch (err) {
    case WB_OK: return "OK";
    case WB_ERR_CRC: return "CRC";
    case WB_ERR_SYNTAX: return "SYNTAX";
    case WB_ERR_VERSION: return "VERSION";
    case WB_ERR_UNKNOWN: return "UNKNOWN";
    case WB_ERR_ARG: return "ARG";
    case WB_ERR_OVERSIZE: return "OVERSIZE";
    }
    return "SYNTAX";
}

void wb_line_init(wb_linebuf *lb)
{
    lb->len = 0;
    lb->discarding = 0;
    lb->buf[0] = '\0';
}

wb_line_status wb_line_push(wb_linebuf *lb, uint8_t byte)
{
    if (byte == '\n') {
        if (lb->discarding) {
            wb_line_init(lb);
            return WB_LINE_NONE;
        }
        if (lb->len > 0u && lb->buf[lb->len - 1u] == '\r') {
            lb->len--;
        }
        lb->buf[lb->len] = '\0';
        lb->len = 0;
        return WB_LINE_READY;
    }
    if (lb->discarding) {
        return WB_LINE_NONE;
    }
    if (lb->len >= WB_LINE_MAX) {
        lb->discarding = 1;
        lb->len = 0;
        return WB_LINE_OVERSIZE;
    }
    lb->buf[lb->len++] = (char)byte;
    return WB_LINE_NONE;
}

static int hex_value(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

int wb_parse_u32(const char *text, uint32_t max, uint32_t *value)
{
    uint32_t v = 0;
    uint8_t n = 0;
    if (text == NULL || text[0] == '\0') return -1;
    for (; text[n] != '\0'; n++) {
        if (n >= 5u || text[n] < '0' || text[n] > '9') return -1;
        v = v * 10u + (uint32_t)(text[n] - '0');
    }
    if (v > max) return -1;
    *value = v;
    return 0;
}

static int is_command(const char *s)
{
    uint8_t n = 0;
    for (; s[n] != '\0'; n++) {
        if (s[n] < 'A' || s[n] > 'Z' || n >= 8u) return 0;
    }
    return n > 0u;
}

wb_err wb_frame_parse(char *line, wb_frame *out)
{
    size_t len = 0;
    size_t star;
    const char *tokens[WB_MAX_TOKENS];
    uint8_t count = 0;
    uint32_t value;
    int h[4];

    out->version = 0;
    out->seq = 0;
    out->cmd = NULL;
    out->argc = 0;
    while (line[len] != '\0') len++;
    if (len < 6u || line[len - 5u] != '*') return WB_ERR_CRC;
    star = len - 5u;
    for (uint8_t i = 0; i < 4u; i++) {
        h[i] = hex_value(line[star + 1u + i]);
        if (h[i] < 0) return WB_ERR_CRC;
    }
    if (wb_crc16((const uint8_t *)line, star) !=
        (uint16_t)((h[0] << 12) | (h[1] << 8) | (h[2] << 4) | h[3])) {
        return WB_ERR_CRC;
    }
    line[star] = '\0';
    /* Split on single spaces; an empty token (two spaces, leading or trailing space) is bad. */
    tokens[count++] = line;
    for (size_t i = 0; i < star; i++) {
        if (line[i] == ' ') {
            line[i] = '\0';
            if (count >= WB_MAX_TOKENS) return WB_ERR_SYNTAX;
            tokens[count++] = &line[i + 1u];
        } else if ((unsigned char)line[i] < 0x21u || (unsigned char)line[i] > 0x7Eu) {
            return WB_ERR_SYNTAX;
        }
    }
    for (uint8_t t = 0; t < count; t++) {
        if (tokens[t][0] == '\0') return WB_ERR_SYNTAX;
    }
    if (count < 3u || !is_command(tokens[2])) return WB_ERR_SYNTAX;
    if (wb_parse_u32(tokens[0], 999u, &value) != 0) return WB_ERR_SYNTAX;
    out->version = (uint16_t)value;
    if (wb_parse_u32(tokens[1], 65535u, &value) != 0) return WB_ERR_SYNTAX;
    out->seq = (uint16_t)value;
    if (out->version != WB_PROTO_VERSION) return WB_ERR_VERSION;
    out->cmd = tokens[2];
    out->argc = (uint8_t)(count - 3u);
    for (uint8_t a = 0; a < out->argc; a++) out->argv[a] = tokens[3u + a];
    return WB_OK;
}
