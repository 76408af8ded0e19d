# The wristband firmware: `make avr`, `make test`, `make fuzz`, `make emulate` (see README.md).
# Generated files and binaries go to build/ (git-ignored); patterns.json is the source of truth.

BUILD      := build
GEN        := $(BUILD)/gen
CORE_SRC   := core/wb_crc.c core/wb_frame.c core/wb_sched.c core/wb_device.c
CORE_HDR   := $(wildcard core/*.h) $(GEN)/wb_table.h
TABLE_C    := $(GEN)/wb_table.c
PYTHON     ?= python3
CC         ?= cc
CXX        ?= c++
CFLAGS_STD := -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror -Icore -I$(GEN)
FUZZ_SECONDS ?= 60

AVR_CC     := avr-gcc
AVR_MCU    := atmega328p
AVR_CFLAGS := -mmcu=$(AVR_MCU) -DF_CPU=16000000UL -Os -std=c99 -Wall -Wextra -Werror \
              -ffunction-sections -fdata-sections -Icore -I$(GEN)
AVR_ELF    := $(BUILD)/avr/wristband.elf

MAKEFLAGS += --no-print-directory

.PHONY: emu-build all avr native test fuzz fuzz-build emulate esp32-stub ci clean

all: avr test

$(GEN)/wb_table.h $(GEN)/wb_table.c: patterns.json tools/gen_patterns.py
	$(PYTHON) tools/gen_patterns.py patterns.json $(GEN)

# --- AVR (ATmega328P) -----------------------------------------------------------------------
avr: $(AVR_ELF) $(BUILD)/avr/wristband.hex

$(AVR_ELF): targets/avr/main.c $(CORE_SRC) $(TABLE_C) $(CORE_HDR)
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_CFLAGS) -Wl,--gc-sections -o $@ targets/avr/main.c $(CORE_SRC) $(TABLE_C)
	avr-size --format=avr --mcu=$(AVR_MCU) $@ | sed -n '/Program/p;/Data/p'

$(BUILD)/avr/wristband.hex: $(AVR_ELF)
	avr-objcopy -O ihex -R .eeprom $< $@

# --- The core on the host: unit tests, the pty device, the ESP32 adapter on its stub -------
native: $(BUILD)/native/wristband_pty

$(BUILD)/native/wristband_pty: targets/native/pty_main.c $(CORE_SRC) $(TABLE_C) $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_STD) -O2 -o $@ targets/native/pty_main.c $(CORE_SRC) $(TABLE_C)

$(BUILD)/native/test_core: tests/test_core.c $(CORE_SRC) $(TABLE_C) $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_STD) -Wno-conversion -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all \
	  -o $@ tests/test_core.c $(CORE_SRC) $(TABLE_C) -lcmocka

$(BUILD)/native/esp32_stub: targets/esp32/wristband_esp32.cpp targets/esp32/stub/stub_main.cpp $(CORE_SRC) $(TABLE_C) $(CORE_HDR)
	@mkdir -p $(@D)/esp32
	for f in $(CORE_SRC) $(TABLE_C); do \
	  $(CC) $(CFLAGS_STD) -c $$f -o $(@D)/esp32/$$(basename $$f .c).o || exit 1; done
	$(CXX) -std=c++17 -Wall -Wextra -Werror -Icore -I$(GEN) -Itargets/esp32/stub \
	  -o $@ targets/esp32/wristband_esp32.cpp targets/esp32/stub/stub_main.cpp $(@D)/esp32/*.o

esp32-stub: $(BUILD)/native/esp32_stub
	$(BUILD)/native/esp32_stub

test: $(BUILD)/native/test_core esp32-stub
	$(BUILD)/native/test_core

# --- Fuzzing the frame parser and the device's input path (libFuzzer, ASan + UBSan) ---------
$(BUILD)/fuzz/fuzz_device: fuzz/fuzz_device.c $(CORE_SRC) $(TABLE_C) $(CORE_HDR)
	@mkdir -p $(@D)
	clang -std=c99 -g -O1 -Icore -I$(GEN) -fsanitize=fuzzer,address,undefined \
	  -fno-sanitize-recover=all -o $@ fuzz/fuzz_device.c $(CORE_SRC) $(TABLE_C)

fuzz-build: $(BUILD)/fuzz/fuzz_device

# Runs for FUZZ_SECONDS on a copy of the seed corpus; any crash, leak, sanitizer report or a
# single input running longer than 2 s (a hang) stops it with a non-zero exit.
fuzz: $(BUILD)/fuzz/fuzz_device
	rm -rf $(BUILD)/fuzz/corpus && mkdir -p $(BUILD)/fuzz/corpus $(BUILD)/fuzz/artifacts
	cp fuzz/corpus/* $(BUILD)/fuzz/corpus/
	$(BUILD)/fuzz/fuzz_device -max_total_time=$(FUZZ_SECONDS) -timeout=2 -max_len=512 \
	  -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz/artifacts/ $(BUILD)/fuzz/corpus

# --- The AVR image under simavr, its UART on a pty ------------------------------------------
$(BUILD)/emu/wristband_emu: emu/wristband_emu.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -O2 -Wall -Wextra -I/usr/include/simavr -o $@ $< -lsimavr -lutil

emu-build: $(BUILD)/emu/wristband_emu $(AVR_ELF)

# Prints the pty's path as the first line (before simavr's messages, which go to stderr), then
# runs until stopped (Ctrl-C). It makes no machine-global link: each run has its own pty, so two
# emulators can run at once. EMU_ARGS: e.g. "-t build/emu/trace.txt -l $XDG_RUNTIME_DIR/wristband"
# (-l: a stable path of your choosing, linked to this run's pty).
# Any build output goes to stderr, so that stdout's first line is the path.
emulate:
	@$(MAKE) --no-print-directory emu-build >&2
	@exec $(BUILD)/emu/wristband_emu $(EMU_ARGS) $(AVR_ELF)

ci: avr native test emu-build fuzz

clean:
	rm -rf $(BUILD)
