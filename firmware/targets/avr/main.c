/* The AVR target (ATmega328P at 16 MHz: Arduino Nano/Uno): the portable core on bare avr-libc.
 *
 * Pins (see firmware/HARDWARE.md): vibrotactors 0..5 on the six hardware PWM outputs
 * OC0A PD6 (D6), OC0B PD5 (D5), OC1A PB1 (D9), OC1B PB2 (D10), OC2A PB3 (D11), OC2B PD3 (D3);
 * the squeeze motor's H-bridge on PD2 (D2, tighten) and PD4 (D4, loosen); the serial link on
 * USART0 (D0/D1: USB, or an HC-05/HC-06 module) at 115200 baud, 8N1.
 *
 * Timer 1 runs fast PWM with TOP = ICR1 = 15999 at 16 MHz: a 1 kHz PWM on OC1A/OC1B whose
 * overflow interrupt is also an exact 1 ms clock. Timers 0 and 2 give the other four PWM outputs
 * (fast PWM, /64: 977 Hz). A duty of 0 disconnects the output compare so the pin is held low
 * (fast PWM would still emit a one-count spike at OCR = 0). Receive and transmit are
 * interrupt-driven; the main loop sleeps (idle) between interrupts and never waits on the port.
 * The watchdog (120 ms) resets a hung firmware into its boot state: every motor off.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>
#include <stdint.h>

#include "wb_device.h"

#define BAUD_UBRR 16u /* U2X: 16 MHz / (8 * (16 + 1)) = 117647 baud, 2.1% from 115200 */
#define PWM1_TOP 15999u

static volatile uint32_t g_ms;
static volatile uint8_t rx_ring[64];
static volatile uint8_t rx_head, rx_tail;
static volatile uint8_t tx_ring[128];
static volatile uint8_t tx_head, tx_tail;
static wb_device g_dev;

/* After a watchdog reset the watchdog stays on: turn it off before anything else runs. */
void wdt_off_early(void) __attribute__((naked, used, section(".init3")));
void wdt_off_early(void)
{
    MCUSR = 0;
    wdt_disable();
}

ISR(TIMER1_OVF_vect) { g_ms++; }

ISR(USART_RX_vect)
{
    uint8_t byte = UDR0;
    uint8_t next = (uint8_t)((rx_head + 1u) & 63u);
    if (next != rx_tail) { /* a full ring drops the byte: the frame's CRC will catch it */
        rx_ring[rx_head] = byte;
        rx_head = next;
    }
}

ISR(USART_UDRE_vect)
{
    if (tx_tail == tx_head) {
        UCSR0B &= (uint8_t)~_BV(UDRIE0);
        return;
    }
    UDR0 = tx_ring[tx_tail];
    tx_tail = (uint8_t)((tx_tail + 1u) & 127u);
}

static uint32_t millis(void)
{
    uint32_t ms;
    uint8_t sreg = SREG;
    cli();
    ms = g_ms;
    SREG = sreg;
    return ms;
}

static void hw_init(void)
{
    /* Every motor pin an output, driven low, before any timer is connected. */
    PORTB &= (uint8_t)~(_BV(PB1) | _BV(PB2) | _BV(PB3));
    PORTD &= (uint8_t)~(_BV(PD2) | _BV(PD3) | _BV(PD4) | _BV(PD5) | _BV(PD6));
    DDRB |= _BV(PB1) | _BV(PB2) | _BV(PB3);
    DDRD |= _BV(PD2) | _BV(PD3) | _BV(PD4) | _BV(PD5) | _BV(PD6);
    OCR0A = OCR0B = 0;
    OCR1A = OCR1B = 0;
    OCR2A = OCR2B = 0;
    TCCR0A = _BV(WGM01) | _BV(WGM00); /* fast PWM, outputs disconnected until a duty is set */
    TCCR0B = _BV(CS01) | _BV(CS00);   /* /64 */
    TCCR2A = _BV(WGM21) | _BV(WGM20);
    TCCR2B = _BV(CS22);               /* /64 */
    ICR1 = PWM1_TOP;
    TCCR1A = _BV(WGM11);              /* mode 14: fast PWM, TOP = ICR1 */
    TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS10);
    TIMSK1 = _BV(TOIE1);
    UCSR0A = _BV(U2X0);
    UBRR0H = 0;
    UBRR0L = BAUD_UBRR;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

/* Set one PWM channel: ocr = duty scaled to the timer's top; duty 0 holds the pin low. */
static void set_pwm(uint8_t motor, uint16_t duty)
{
    uint8_t on = duty > 0u;
    uint8_t ocr8 = (uint8_t)(((uint32_t)duty * 255u + WB_DUTY_FULL / 2u) / WB_DUTY_FULL);
    uint16_t ocr16 = (uint16_t)(((uint32_t)duty * PWM1_TOP + WB_DUTY_FULL / 2u) / WB_DUTY_FULL);
    if (on && ocr8 == 0u) ocr8 = 1u;
    if (on && ocr16 == 0u) ocr16 = 1u;
    switch (motor) {
    case 0:
        OCR0A = on ? ocr8 : 0u;
        TCCR0A = on ? (uint8_t)(TCCR0A | _BV(COM0A1)) : (uint8_t)(TCCR0A & ~_BV(COM0A1));
        break;
    case 1:
        OCR0B = on ? ocr8 : 0u;
        TCCR0A = on ? (uint8_t)(TCCR0A | _BV(COM0B1)) : (uint8_t)(TCCR0A & ~_BV(COM0B1));
        break;
    case 2:
        OCR1A = on ? ocr16 : 0u;
        TCCR1A = on ? (uint8_t)(TCCR1A | _BV(COM1A1)) : (uint8_t)(TCCR1A & ~_BV(COM1A1));
        break;
    case 3:
        OCR1B = on ? ocr16 : 0u;
        TCCR1A = on ? (uint8_t)(TCCR1A | _BV(COM1B1)) : (uint8_t)(TCCR1A & ~_BV(COM1B1));
        break;
    case 4:
        OCR2A = on ? ocr8 : 0u;
        TCCR2A = on ? (uint8_t)(TCCR2A | _BV(COM2A1)) : (uint8_t)(TCCR2A & ~_BV(COM2A1));
        break;
    default:
        OCR2B = on ? ocr8 : 0u;
        TCCR2A = on ? (uint8_t)(TCCR2A | _BV(COM2B1)) : (uint8_t)(TCCR2A & ~_BV(COM2B1));
        break;
    }
}

static void apply(const wb_outputs *out, wb_outputs *applied)
{
    for (uint8_t m = 0; m < WB_MOTORS; m++) {
        if (out->duty[m] != applied->duty[m]) {
            set_pwm(m, out->duty[m]);
            applied->duty[m] = out->duty[m];
        }
    }
    /* Release a pin before driving the other, so the H-bridge never sees both. */
    if (!out->tighten) PORTD &= (uint8_t)~_BV(PD2);
    if (!out->loosen) PORTD &= (uint8_t)~_BV(PD4);
    if (out->tighten) PORTD |= _BV(PD2);
    if (out->loosen) PORTD |= _BV(PD4);
    applied->tighten = out->tighten;
    applied->loosen = out->loosen;
}

static void pump_tx(void)
{
    int byte;
    uint8_t queued = 0;
    for (;;) {
        uint8_t next = (uint8_t)((tx_head + 1u) & 127u);
        if (next == tx_tail) break;
        byte = wb_device_tx_next(&g_dev);
        if (byte < 0) break;
        tx_ring[tx_head] = (uint8_t)byte;
        tx_head = next;
        queued = 1;
    }
    if (queued) UCSR0B |= _BV(UDRIE0);
}

int main(void)
{
    wb_outputs out, applied;
    uint32_t last_tick = 0;
    hw_init();
    for (uint8_t m = 0; m < WB_MOTORS; m++) applied.duty[m] = 0;
    applied.tighten = applied.loosen = 0;
    wdt_enable(WDTO_120MS);
    sei();
    wb_device_init(&g_dev, "avr", millis());
    last_tick = millis() - 1u;
    for (;;) {
        uint32_t now;
        uint8_t got = 0;
        wdt_reset();
        while (rx_tail != rx_head) {
            uint8_t byte = rx_ring[rx_tail];
            rx_tail = (uint8_t)((rx_tail + 1u) & 63u);
            wb_device_rx(&g_dev, byte, millis());
            got = 1;
        }
        now = millis();
        if (got || now != last_tick) {
            wb_device_tick(&g_dev, now, &out);
            apply(&out, &applied);
            last_tick = now;
        }
        pump_tx();
        cli();
        if (rx_tail == rx_head && millis() == last_tick) {
            sleep_enable();
            sei();
            sleep_cpu(); /* woken by the 1 ms timer, a received byte or the transmitter */
            sleep_disable();
        }
        sei();
    }
}
