# Host build of the C reference: the test programs the Python tests also build.
#   make            build build/tl_vectors_test and build/tl_example_mcu (host BSP)
#   make check      cross-check against the Python codec (needs the venv python)
# On an MCU, compile tl_frame.c and tl_example_main.c with your BSP instead.
CC ?= gcc
CFLAGS ?= -std=c99 -Wall -Wextra -Werror -fsanitize=address,undefined -fno-sanitize-recover=all
PYTHON ?= python3
# build/ is ignored by git.
BUILD ?= build

all: $(BUILD)/tl_vectors_test $(BUILD)/tl_example_mcu

$(BUILD)/tl_vectors_test: tl_vectors_test.c tl_frame.c tl_frame.h tl_messages.h
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -o $@ tl_vectors_test.c tl_frame.c

$(BUILD)/tl_example_mcu: tl_example_main.c tl_host_bsp.c tl_frame.c tl_frame.h tl_bsp.h tl_messages.h
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -o $@ tl_example_main.c tl_host_bsp.c tl_frame.c

check: $(BUILD)/tl_vectors_test
	cd ../.. && $(PYTHON) -m firmware_link.cgen --check
	cd ../.. && $(PYTHON) -m firmware_link.vectors | firmware_link/c/$(BUILD)/tl_vectors_test decode

clean:
	rm -rf $(BUILD)

.PHONY: all check clean
