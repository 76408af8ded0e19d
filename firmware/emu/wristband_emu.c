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
#define _DEFAULT_SOURCE
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/parts/uart_pty.h>

#define F_CPU_HZ 16000000u

/* The accessors of uart_pty's fifos (static inline functions, defined per file). */
DEFINE_FIFO(uint8_t, uart_pty_fifo);

/* ATmega328P data-space addresses of the registers the firmware drives the motors with. */
enum {
    A_OCR0A = 0x47, A_OCR0B = 0x48,
    A_OCR1AL = 0x88, A_OCR1AH = 0x89, A_OCR1BL = 0x8A, A_OCR1BH = 0x8B,
    A_OCR2A = 0xB3, A_OCR2B = 0xB4,
    A_PORTD = 0x2B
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

/* The UART's flow control, as simavr 1.6's uart_pty_connect() sets it up: bytes from the pty
 * wait in the part's fifo; while the UART has room (xon) they are handed over at once and then
 * every simulated millisecond, until the UART says it is full (xoff). */
static void hand_over(uart_pty_t *p)
{
    while (p->xon && !uart_pty_fifo_isempty(&p->pty.out)) {
        avr_raise_irq(p->irq + IRQ_UART_PTY_BYTE_OUT, uart_pty_fifo_read(&p->pty.out));
    }
}

static avr_cycle_count_t hand_over_timer(avr_t *avr, avr_cycle_count_t when, void *param)
{
    uart_pty_t *p = (uart_pty_t *)param;
    hand_over(p);
    return p->xon ? when + avr->frequency / 1000u : 0;
}

static void on_xon(struct avr_irq_t *irq, uint32_t value, void *param)
{
    uart_pty_t *p = (uart_pty_t *)param;
    (void)irq;
    (void)value;
    p->xon = 1;
    hand_over(p);
    if (p->xon) {
        avr_cycle_timer_register(p->avr, p->avr->frequency / 1000u, hand_over_timer, p);
    }
}

static void on_xoff(struct avr_irq_t *irq, uint32_t value, void *param)
{
    uart_pty_t *p = (uart_pty_t *)param;
    (void)irq;
    (void)value;
    p->xon = 0;
    avr_cycle_timer_cancel(p->avr, hand_over_timer, p);
}

/* USART0 <-> the pty: what uart_pty_connect(p, '0') does, without its /tmp/simavr-uart0 link
 * and without its note on stdout. */
static void connect_uart0(uart_pty_t *p)
{
    uint32_t flags = 0;
    avr_irq_t *src = avr_io_getirq(p->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT);
    avr_irq_t *dst = avr_io_getirq(p->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_t *xon = avr_io_getirq(p->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON);
    avr_irq_t *xoff = avr_io_getirq(p->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF);

    /* The UART must not also echo the binary stream on simavr's stdout. */
    avr_ioctl(p->avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(uint32_t)AVR_UART_FLAG_STDIO;
    avr_ioctl(p->avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_connect_irq(src, p->irq + IRQ_UART_PTY_BYTE_IN);
    avr_connect_irq(p->irq + IRQ_UART_PTY_BYTE_OUT, dst);
    avr_irq_register_notify(xon, on_xon, p);
    avr_irq_register_notify(xoff, on_xoff, p);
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
    uart_pty_t pty;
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
    uart_pty_init(avr, &pty);
    connect_uart0(&pty);
    fflush(stdout);
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
    if (pty.pty.slavename[0] == '\0') {
        release_held(held);
        fprintf(stderr, "wristband_emu: simavr could not open a pseudo-terminal\n");
        return 1;
    }
    if (link_path != NULL) {
        unlink(link_path);
        if (symlink(pty.pty.slavename, link_path) != 0) {
            release_held(held);
            fprintf(stderr, "wristband_emu: cannot link %s: %s; give -l a path in a folder "
                            "you can write\n", link_path, strerror(errno));
            return 1;
        }
        linked = 1;
    }
    printf("%s\n", pty.pty.slavename);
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
            /* avr_reset() drops every cycle timer, the hand-over's among them, and empties the
             * UART: bytes from the pty would wait for an XON that the firmware never causes. */
            pty.xon = 1;
            hand_over(&pty);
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
            if (trace != NULL) fflush(trace);
            if (!fast) {
                uint64_t sim_ns = (uint64_t)((double)(avr->cycle * 1000u / (F_CPU_HZ / 1000000u))
                                             / speed);
                uint64_t wall = wall_ns() - start_ns;
                if (sim_ns > wall + 1000000u) {
                    uint64_t ahead = sim_ns - wall;
                    struct timespec ts = {(time_t)(ahead / 1000000000u),
                                          (long)(ahead % 1000000000u)};
                    nanosleep(&ts, NULL);
                }
            }
        }
    }
    g_trace = NULL;
    if (trace != NULL) fclose(trace);
    fprintf(stderr, "wristband_emu: simulated %.0f ms in %.0f ms of wall time\n",
            (double)avr->cycle / (F_CPU_HZ / 1000u), (double)(wall_ns() - start_ns) / 1e6);
    /* No uart_pty_stop(): it stops its thread with SIGINT, which this harness catches, and
     * would then wait for it forever. Exiting ends the thread; the kernel closes the pty. */
    if (linked) {
        /* Only our own link: a newer emulator may have taken the path over since. */
        char target[sizeof pty.pty.slavename];
        ssize_t n = readlink(link_path, target, sizeof target - 1);
        if (n >= 0) {
            target[n] = '\0';
            if (strcmp(target, pty.pty.slavename) == 0) unlink(link_path);
        }
    }
    fflush(NULL);
    _exit(0);
}
