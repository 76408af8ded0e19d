/* Runs the AVR image under simavr with USART0 on a pseudo-terminal, and traces the motors.
 *
 * usage: wristband_emu [-t TRACE] [-l LINK] [-f | -s SPEED] wristband.elf
 *
 * The first line on stdout is the pty's path, printed and flushed before anything else is
 * written to either stream: simavr's loading messages are held back and go to stderr after it,
 * so a terminal shows the path first too. No link is made by default (simavr's own
 * uart_pty_connect() links the machine-global /tmp/simavr-uart0, which two emulators would
 * fight over; the harness wires the UART itself instead). -l makes LINK, a path of the
 * caller's, a symlink to the pty, so a host can reopen the same path after the emulator
 * restarts; it is removed on exit if it still points to this emulator's pty.
 * The harness paces the simulated CPU to the wall clock (-f: as fast as it can), because the
 * firmware's heartbeat timeout must mean the same on both sides of the link; -s SPEED runs it
 * at SPEED simulated seconds per wall second (tests use 0.5, so that a stall of a loaded
 * machine is not mistaken for a silent host; timing is checked in simulated time). It runs until
 * SIGINT/SIGTERM; SIGUSR1 resets the simulated CPU (a device reset mid-session).
 *
 * Trace: every 16 simulated instructions (at most ~2 us) the harness compares the six PWM compare registers
 * and the two H-bridge pins with their last values and writes each change as
 * "<cycle> <name> <value>" (names m0..m5, tighten, loosen; "<cycle> reset 1" on a reset),
 * after a header "# f_cpu <Hz>"; "<cycle> rx_eol 1" / "<cycle> tx_eol 1" mark the end of each line
 * the firmware receives / sends. Times are simulated CPU cycles, not the wall clock.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <simavr/avr_extint.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>

#define F_CPU_HZ 16000000u

/* ATmega328P data-space addresses: the registers the firmware drives the motors with, and the
 * UART control register whose RXEN0 bit says its receiver is on. */
enum {
    A_OCR0A = 0x47, A_OCR0B = 0x48,
    A_OCR1AL = 0x88, A_OCR1AH = 0x89, A_OCR1BL = 0x8A, A_OCR1BH = 0x8B,
    A_OCR2A = 0xB3, A_OCR2B = 0xB4,
    A_PORTD = 0x2B,
    A_UCSR0B = 0xC1, RXEN0_BIT = 4
};

static volatile sig_atomic_t g_stop, g_reset;
static FILE *g_trace;

/* Line ends on the serial link, so a trace relates outputs to frames in simulated time. */
static void on_uart(struct avr_irq_t *irq, uint32_t value, void *param)
{
    if (g_trace != NULL && value == '\n') {
        fprintf(g_trace, "%llu %s 1\n", (unsigned long long)((avr_t *)param)->cycle,
                irq->irq == UART_IRQ_INPUT ? "rx_eol" : "tx_eol");
    }
}

/* USART0 <-> a pseudo-terminal, served by the simulation loop itself.
 *
 * simavr 1.6's uart_pty part is not used: its thread stops reading the pty once one read
 * brought more bytes than its 512-byte fifo had room for, and moves the rest into the fifo only
 * when a later select() says the pty is ready, which it never does while the host waits for
 * the firmware and the firmware (in the middle of an overlong line) has nothing to say. On a
 * loaded machine, where the emulated CPU falls behind the host's writes, that stalled the link
 * for good after a few kilobytes. Here one loop does everything: every simulated millisecond
 * (and at once when the host writes while the loop waits for the wall clock) it reads what the
 * host wrote, as much as `rx` has room for (the rest waits in the kernel's pty buffer, and the
 * host's writes block when that is full, as on a real serial port), hands bytes to the UART
 * while the UART says it has room (XON) and writes what the firmware sent. */
typedef struct {
    avr_t *avr;
    avr_irq_t *to_uart;     /* the UART's receive line (UART_IRQ_INPUT) */
    int master, slave;      /* the slave stays open so the host may close and reopen it */
    char slavename[64];
    int xon;                /* the UART has room for another byte */
    uint8_t rx[512];        /* from the host, waiting for the UART */
    size_t rx_head, rx_tail;
    uint8_t tx[4096];       /* from the firmware, waiting for the host */
    size_t tx_len;
    unsigned long tx_dropped; /* bytes the host did not take in time (its buffer was full) */
} serial_pty_t;

/* Bytes go to the UART while it has room and its receiver is on. simavr's UART drops a byte
 * that comes while the receiver is off (before the firmware has set it up, and after a reset);
 * here the host's bytes wait for it instead, so a host may write as soon as the pty exists. */
static void pty_hand_over(serial_pty_t *p)
{
    if (!(p->avr->data[A_UCSR0B] & (1u << RXEN0_BIT))) return;
    while (p->xon && p->rx_head < p->rx_tail) {
        avr_raise_irq(p->to_uart, p->rx[p->rx_head++]);
    }
    if (p->rx_head == p->rx_tail) p->rx_head = p->rx_tail = 0;
}

static void pty_flush_tx(serial_pty_t *p)
{
    ssize_t n;
    if (p->tx_len == 0) return;
    n = write(p->master, p->tx, p->tx_len);
    if (n > 0) {
        memmove(p->tx, p->tx + n, p->tx_len - (size_t)n);
        p->tx_len -= (size_t)n;
    }
}

/* Once per simulated millisecond: the firmware's bytes out, the host's bytes in. */
static void pty_poll(serial_pty_t *p)
{
    pty_flush_tx(p);
    if (p->rx_head > 0) {
        memmove(p->rx, p->rx + p->rx_head, p->rx_tail - p->rx_head);
        p->rx_tail -= p->rx_head;
        p->rx_head = 0;
    }
    if (p->rx_tail < sizeof p->rx) {
        ssize_t n = read(p->master, p->rx + p->rx_tail, sizeof p->rx - p->rx_tail);
        if (n > 0) p->rx_tail += (size_t)n;
    }
    pty_hand_over(p);
}

/* Sleeps for `ts` of wall time, or until the host writes (when there is room to take it):
 * its bytes are then read at once, not a simulated millisecond later. */
static void pty_wait(serial_pty_t *p, const struct timespec *ts)
{
    struct pollfd pfd = {p->master, POLLIN, 0};
    if (p->rx_tail < sizeof p->rx) {
        ppoll(&pfd, 1, ts, NULL);
    } else {
        nanosleep(ts, NULL);
    }
}

static void on_uart_output(struct avr_irq_t *irq, uint32_t value, void *param)
{
    serial_pty_t *p = (serial_pty_t *)param;
    (void)irq;
    if (p->tx_len == sizeof p->tx) pty_flush_tx(p);
    if (p->tx_len < sizeof p->tx) {
        p->tx[p->tx_len++] = (uint8_t)value;
    } else {
        p->tx_dropped++;
    }
    if (value == '\n') pty_flush_tx(p);
}

static void on_xon(struct avr_irq_t *irq, uint32_t value, void *param)
{
    serial_pty_t *p = (serial_pty_t *)param;
    (void)irq;
    (void)value;
    p->xon = 1;
    pty_hand_over(p);
}

static void on_xoff(struct avr_irq_t *irq, uint32_t value, void *param)
{
    serial_pty_t *p = (serial_pty_t *)param;
    (void)irq;
    (void)value;
    p->xon = 0;
}

/* Opens the pty (raw, the master non-blocking) and wires it to USART0; 0 on success. */
static int pty_open(serial_pty_t *p, avr_t *avr)
{
    struct termios tio;
    uint32_t flags = 0;
    memset(p, 0, sizeof *p);
    p->avr = avr;
    p->xon = 1;
    if (openpty(&p->master, &p->slave, p->slavename, NULL, NULL) != 0) return -1;
    tcgetattr(p->slave, &tio);
    cfmakeraw(&tio);
    tcsetattr(p->slave, TCSANOW, &tio);
    fcntl(p->master, F_SETFL, fcntl(p->master, F_GETFL) | O_NONBLOCK);
    /* The UART must not also echo the binary stream on simavr's stdout. */
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(uint32_t)AVR_UART_FLAG_STDIO;
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    p->to_uart = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            on_uart_output, p);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                            on_xon, p);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                            on_xoff, p);
    return 0;
}

/* Copy what simavr printed while loading (held in `held`) to stderr, after the path. */
static void release_held(FILE *held)
{
    char buffer[512];
    size_t n;
    if (held == NULL) return;
    fflush(held);
    rewind(held);
    while ((n = fread(buffer, 1, sizeof buffer, held)) > 0) fwrite(buffer, 1, n, stderr);
    fclose(held);
    fflush(stderr);
}

static void on_stop(int sig) { (void)sig; g_stop = 1; }
static void on_reset(int sig) { (void)sig; g_reset = 1; }

/* simavr polls a level-triggered external interrupt (INT0, INT1) on every CPU cycle while its
 * pin is low, whether or not the firmware enabled it; the firmware enables no external
 * interrupt (EIMSK stays 0), but PD2 and PD3, their pins, are the H-bridge's tighten pin and a
 * motor's PWM output, which are low most of the time. That poll made every sleeping
 * millisecond ~8,000 steps of 2 cycles and the emulation cost ~75 % of a core at half speed; with
 * it off (its reset turns it on again) a sleeping CPU skips to its next timer, as it should. */
static void no_level_polling(avr_t *avr)
{
    avr_extint_set_strict_lvl_trig(avr, 0, 0);
    avr_extint_set_strict_lvl_trig(avr, 1, 0);
}

/* simavr's own sleep callback usleeps for as long as the simulated CPU sleeps, on top of the
 * time it takes to simulate the rest: the emulation then falls behind the wall clock. The
 * harness paces simulated time itself, so a sleeping CPU here costs nothing. */
static void no_sleep(avr_t *avr, avr_cycle_count_t how_long)
{
    (void)avr;
    (void)how_long;
}

static uint64_t wall_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

static void read_outputs(const avr_t *avr, unsigned v[8])
{
    const uint8_t *d = avr->data;
    v[0] = d[A_OCR0A];
    v[1] = d[A_OCR0B];
    v[2] = (unsigned)d[A_OCR1AL] | ((unsigned)d[A_OCR1AH] << 8);
    v[3] = (unsigned)d[A_OCR1BL] | ((unsigned)d[A_OCR1BH] << 8);
    v[4] = d[A_OCR2A];
    v[5] = d[A_OCR2B];
    v[6] = (d[A_PORTD] >> 2) & 1u; /* PD2: tighten */
    v[7] = (d[A_PORTD] >> 4) & 1u; /* PD4: loosen */
}

int main(int argc, char **argv)
{
    static const char *names[8] = {"m0", "m1", "m2", "m3", "m4", "m5", "tighten", "loosen"};
    const char *trace_path = NULL, *link_path = NULL;
    int fast = 0, opt, saved_stdout, linked = 0;
    double speed = 1.0;
    elf_firmware_t fw;
    avr_t *avr;
    serial_pty_t pty;
    FILE *trace = NULL, *held;
    unsigned last[8], now_v[8];
    uint64_t start_ns, next_pace = 0;
    unsigned steps = 0;
    struct sigaction sa;

    while ((opt = getopt(argc, argv, "t:l:fs:")) != -1) {
        switch (opt) {
        case 't': trace_path = optarg; break;
        case 'l': link_path = optarg; break;
        case 'f': fast = 1; break;
        case 's': speed = atof(optarg); break;
        default:
            fprintf(stderr, "usage: %s [-t TRACE] [-l LINK] [-f | -s SPEED] wristband.elf\n",
                    argv[0]);
            return 2;
        }
    }
    if (optind != argc - 1 || !(speed > 0.0)) {
        fprintf(stderr, "usage: %s [-t TRACE] [-l LINK] [-f | -s SPEED] wristband.elf "
                        "(SPEED > 0)\n", argv[0]);
        return 2;
    }
    /* simavr prints to stdout while loading: hold that back in a temporary file until the
     * pty's path is out (or, on a failure, until the error), so the path comes first. */
    fflush(stdout);
    saved_stdout = dup(STDOUT_FILENO);
    held = tmpfile();
    dup2(held != NULL ? fileno(held) : STDERR_FILENO, STDOUT_FILENO);
    memset(&fw, 0, sizeof fw);
    if (elf_read_firmware(argv[optind], &fw) != 0) {
        fflush(stdout);
        release_held(held);
        fprintf(stderr, "wristband_emu: cannot read the firmware %s; build it with "
                        "`make -C firmware avr`\n", argv[optind]);
        return 1;
    }
    strcpy(fw.mmcu, "atmega328p");
    fw.frequency = F_CPU_HZ;
    avr = avr_make_mcu_by_name(fw.mmcu);
    if (avr == NULL) {
        fflush(stdout);
        release_held(held);
        fprintf(stderr, "wristband_emu: this simavr has no atmega328p core\n");
        return 1;
    }
    avr_init(avr);
    avr->sleep = no_sleep;
    no_level_polling(avr);
    avr_load_firmware(avr, &fw);
    if (trace_path != NULL) {
        trace = fopen(trace_path, "w");
        if (trace == NULL) {
            fflush(stdout);
            release_held(held);
            fprintf(stderr, "wristband_emu: cannot write the trace %s: %s\n", trace_path,
                    strerror(errno));
            return 1;
        }
        fprintf(trace, "# f_cpu %u\n", F_CPU_HZ);
        fflush(trace);
        g_trace = trace;
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT),
                                on_uart, avr);
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                                on_uart, avr);
    }
    if (pty_open(&pty, avr) != 0) {
        fflush(stdout);
        release_held(held);
        fprintf(stderr, "wristband_emu: cannot open a pseudo-terminal: %s\n", strerror(errno));
        return 1;
    }
    fflush(stdout);
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
    if (pty.slavename[0] == '\0') {
        release_held(held);
        fprintf(stderr, "wristband_emu: simavr could not open a pseudo-terminal\n");
        return 1;
    }
    if (link_path != NULL) {
        unlink(link_path);
        if (symlink(pty.slavename, link_path) != 0) {
            release_held(held);
            fprintf(stderr, "wristband_emu: cannot link %s: %s; give -l a path in a folder "
                            "you can write\n", link_path, strerror(errno));
            return 1;
        }
        linked = 1;
    }
    printf("%s\n", pty.slavename);
    fflush(stdout);
    release_held(held);

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sa.sa_handler = on_reset;
    sigaction(SIGUSR1, &sa, NULL);

    read_outputs(avr, last);
    start_ns = wall_ns();
    while (!g_stop) {
        int state;
        if (g_reset) {
            g_reset = 0;
            avr_reset(avr);
            no_level_polling(avr);
            /* avr_reset() empties the UART: bytes from the pty would otherwise wait for an XON
             * that the restarted firmware never causes. */
            pty.xon = 1;
            pty_hand_over(&pty);
            next_pace = avr->cycle; /* some simavr versions restart the cycle count at 0 */
            if (trace != NULL) fprintf(trace, "%llu reset 1\n", (unsigned long long)avr->cycle);
        }
        state = avr_run(avr);
        if (state == cpu_Done || state == cpu_Crashed) {
            fprintf(stderr, "wristband_emu: the firmware stopped (state %d)\n", state);
            break;
        }
        /* Every 16th step, and whenever the CPU goes to sleep (before simavr skips the idle
         * cycles): reading the registers after every instruction made the simulation 3.5 times
         * slower; 16 instructions are at most ~2 us of simulated time. */
        if ((++steps & 15u) != 0u && state == cpu_Running) continue;
        read_outputs(avr, now_v);
        for (int i = 0; i < 8; i++) {
            if (now_v[i] != last[i]) {
                last[i] = now_v[i];
                if (trace != NULL) {
                    fprintf(trace, "%llu %s %u\n", (unsigned long long)avr->cycle, names[i],
                            now_v[i]);
                }
            }
        }
        if (avr->cycle >= next_pace) {
            next_pace = avr->cycle + F_CPU_HZ / 1000u;
            /* simavr resets the CPU itself when the watchdog fires, and its reset turns the
             * level polling on again. */
            if (avr_extint_is_strict_lvl_trig(avr, 0) == 1) no_level_polling(avr);
            if (trace != NULL) fflush(trace);
            if (!fast) {
                uint64_t sim_ns = (uint64_t)((double)(avr->cycle * 1000u / (F_CPU_HZ / 1000000u))
                                             / speed);
                uint64_t wall = wall_ns() - start_ns;
                if (sim_ns > wall + 1000000u) {
                    uint64_t ahead = sim_ns - wall;
                    struct timespec ts = {(time_t)(ahead / 1000000000u),
                                          (long)(ahead % 1000000000u)};
                    pty_wait(&pty, &ts);
                }
            }
            pty_poll(&pty);
        }
    }
    g_trace = NULL;
    if (trace != NULL) fclose(trace);
    fprintf(stderr, "wristband_emu: simulated %.0f ms in %.0f ms of wall time\n",
            (double)avr->cycle / (F_CPU_HZ / 1000u), (double)(wall_ns() - start_ns) / 1e6);
    pty_flush_tx(&pty);
    if (pty.tx_dropped > 0) {
        fprintf(stderr, "wristband_emu: the host did not read %lu bytes the firmware sent "
                        "(its side of the pty was full)\n", pty.tx_dropped);
    }
    if (linked) {
        /* Only our own link: a newer emulator may have taken the path over since. */
        char target[sizeof pty.slavename];
        ssize_t n = readlink(link_path, target, sizeof target - 1);
        if (n >= 0) {
            target[n] = '\0';
            if (strcmp(target, pty.slavename) == 0) unlink(link_path);
        }
    }
    fflush(NULL);
    _exit(0);
}
