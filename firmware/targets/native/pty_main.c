/* The portable core on the host, behind a pseudo-terminal: the device without its hardware.
 *
 * usage: wristband_pty [-l LINK]
 *
 * Prints the pty's path as the first line, then serves wire protocol v1 on it until SIGINT or
 * SIGTERM, ticking the core every millisecond of CLOCK_MONOTONIC. Used to benchmark the link
 * (command -> ACK over a pty) with the same C code the AVR image runs, and by anyone wanting a
 * device to talk to without simavr.
 */
#define _XOPEN_SOURCE 600
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "wb_device.h"

static volatile sig_atomic_t g_stop;

static void on_stop(int sig) { (void)sig; g_stop = 1; }

static uint32_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u);
}

int main(int argc, char **argv)
{
    const char *link_path = NULL;
    int master, opt;
    struct termios tio;
    struct sigaction sa;
    wb_device dev;
    wb_outputs out;

    while ((opt = getopt(argc, argv, "l:")) != -1) {
        if (opt == 'l') {
            link_path = optarg;
        } else {
            fprintf(stderr, "usage: %s [-l LINK]\n", argv[0]);
            return 2;
        }
    }
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
        fprintf(stderr, "wristband_pty: cannot open a pty: %s\n", strerror(errno));
        return 1;
    }
    /* Raw mode on the slave side, so bytes pass untouched (no echo, no CR/LF mapping). */
    {
        int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
        if (slave >= 0 && tcgetattr(slave, &tio) == 0) {
            cfmakeraw(&tio);
            tcsetattr(slave, TCSANOW, &tio);
        }
        if (slave >= 0) close(slave);
    }
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    if (link_path != NULL) {
        unlink(link_path);
        if (symlink(ptsname(master), link_path) != 0) {
            fprintf(stderr, "wristband_pty: cannot link %s: %s\n", link_path, strerror(errno));
            return 1;
        }
    }
    printf("%s\n", ptsname(master));
    fflush(stdout);
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    wb_device_init(&dev, "native", now_ms());
    while (!g_stop) {
        struct pollfd pfd = {master, POLLIN, 0};
        uint8_t buf[256];
        ssize_t n;
        int byte;
        if (poll(&pfd, 1, 1) > 0) {
            if (pfd.revents & POLLIN) {
                n = read(master, buf, sizeof buf);
                for (ssize_t i = 0; i < n; i++) wb_device_rx(&dev, buf[i], now_ms());
            } else if (pfd.revents & POLLHUP) {
                usleep(1000); /* nobody has the port open: wait, do not spin */
            }
        }
        wb_device_tick(&dev, now_ms(), &out);
        while (wb_device_tx_pending(&dev) > 0u) {
            uint8_t chunk[WB_TX_CAP];
            size_t len = 0;
            while ((byte = wb_device_tx_next(&dev)) >= 0) chunk[len++] = (uint8_t)byte;
            if (write(master, chunk, len) < 0 && errno != EAGAIN) break;
        }
    }
    if (link_path != NULL) unlink(link_path);
    close(master);
    return 0;
}
